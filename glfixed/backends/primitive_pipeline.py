"""The primitive pipeline of GL's polygon modes and line stipple, on lit vertices.

Core-profile GL fills every polygon the same way and has no line stipple, so the
GPU backend captures what its vertex stage wrote (transform feedback) and runs
these steps on the CPU, as Mesa's draw module does for its fixed function
(``src/gallium/auxiliary/draw/draw_pipe_*.c``, whose order and conventions this
follows, so that the result matches Mesa's fragments):

1. clip against the view volume and the user clip planes (Sutherland-Hodgman;
   edges along a user plane are boundary edges, edges along the view volume are
   not; a clipped triangle becomes a fan from its first remaining corner, which
   restarts the stipple counter);
2. facing from the window-space signed area (a zero-area triangle counts as
   front-facing, and culling either face removes it), culling, two-sided colour
   selection;
3. polygon offset, per vertex, for the triangles whose mode has it enabled;
4. flat shading: the provoking (last) corner's colours on every corner;
5. polygon mode: a triangle is kept, or becomes its boundary edges (c2->c0,
   c0->c1, c1->c2) or its flagged corners;
6. line stipple: each line is cut into the sub-segments whose pixels the pattern
   keeps, in window space, the counter advancing by ceil(max(|dx|, |dy|)).

Vertices are float32 rows ``[clip x y z w | window x y z 1/w | attributes]``;
attributes are interpolated linearly in clip space when clipping (perspective-
correct) and in window space when stippling, as Mesa does.  The output is a list
of runs (kind, vertices) in draw order for the caller to rasterize.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from glfixed.constants import GL_BACK, GL_CCW, GL_FILL, GL_FLAT, GL_FRONT, GL_FRONT_AND_BACK, GL_LINE, GL_POINT
from glfixed.frame import LINES, POINTS, POLYGON_OFFSET_R, TRIANGLES, RenderState

CLIP, WIN = slice(0, 4), slice(4, 8)
ATTR0 = 8
#: the view volume as planes p with p . clip >= 0 inside, in Mesa's order
VIEW_PLANES = np.array([
    (-1, 0, 0, 1), (1, 0, 0, 1), (0, -1, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (0, 0, -1, 1)], np.float32)
_MODE_KIND = {GL_FILL: TRIANGLES, GL_LINE: LINES, GL_POINT: POINTS}


@dataclass
class Layout:
    """Which attribute columns (relative to the attributes) mean what."""

    size: int
    #: (front, back) column slices swapped in for back-facing polygons (two-sided lighting)
    two_side: list[tuple[slice, slice]] = field(default_factory=list)
    #: columns flat shading takes from the provoking vertex
    flat: list[slice] = field(default_factory=list)
    #: a column set to 1 on back-facing polygons (per-fragment two-sided lighting), or None
    back_facing: int | None = None


@dataclass
class Run:
    """Consecutive primitives of one kind: (n * kind, 8 + attributes) float32 vertices."""

    kind: int
    vertices: np.ndarray


class Viewport:
    """GL's viewport transform as Mesa's draw module applies it (float32)."""

    def __init__(self, viewport: tuple[int, int, int, int]) -> None:
        x, y, w, h = (float(v) for v in viewport)
        self.scale = np.array([w / 2, h / 2, 0.5], np.float32)
        self.translate = np.array([x + w / 2, y + h / 2, 0.5], np.float32)

    def window(self, clip: np.ndarray) -> np.ndarray:
        """(..., 4) window x, y, z and 1/w of clip coordinates (vertices at w = 0, which
        clipping removes, get infinities)."""
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            oow = np.float32(1.0) / clip[..., 3:4]
            xyz = clip[..., :3] * oow * self.scale + self.translate
        return np.concatenate([xyz, oow], axis=-1).astype(np.float32)

    def clip(self, win: np.ndarray) -> np.ndarray:
        """Clip coordinates of window coordinates (the inverse of :meth:`window`)."""
        w = 1.0 / win[..., 3:4].astype(np.float64)
        ndc = (win[..., :3].astype(np.float64) - self.translate) / self.scale
        return np.concatenate([ndc * w, w], axis=-1).astype(np.float32)


# ---------------------------------------------------------------------------
# clipping


def _plane_distances(rows: np.ndarray, user: np.ndarray, dist_cols: slice) -> np.ndarray:
    """(..., 6 + P) distances: the view volume from the clip position, then the user planes."""
    view = np.einsum("...k,pk->...p", rows[..., CLIP], VIEW_PLANES)
    return np.concatenate([view, rows[..., dist_cols]], axis=-1) if user else view


def _lerp(t: float, a: np.ndarray, b: np.ndarray, vp: Viewport) -> np.ndarray:
    """The vertex at ``t`` from ``a`` to ``b``, interpolated in clip space; window recomputed."""
    t = np.float32(t)
    with np.errstate(invalid="ignore", over="ignore"):  # an end behind the eye has no window position
        v = (a + t * (b - a)).astype(np.float32)
    v[WIN] = vp.window(v[CLIP])
    return v


def clip_polygon(corners: np.ndarray, flags: np.ndarray, user: int, dist_cols: slice,
                 vp: Viewport) -> tuple[list[np.ndarray], list[bool]]:
    """Clip one triangle (3, C) with edge flags (3,) against the planes it crosses.

    Returns the clipped polygon's vertices and the flag of the edge starting at
    each (Mesa's ``do_clip_tri``: a vertex where the polygon leaves a user plane
    starts a boundary edge, one where it leaves the view volume does not; one
    where it comes back in takes the flag of the edge it cuts).
    """
    verts = [corners[k] for k in range(3)]
    edges = [bool(f) for f in flags]
    dist = _plane_distances(corners, user, dist_cols)
    for p in [p for p in range(dist.shape[1]) if (dist[:, p] < 0).any()]:
        if len(verts) < 3:
            break
        d = [_plane_distances(v, user, dist_cols)[p] for v in verts]
        out_v, out_e = [], []
        n = len(verts)
        for i in range(n):
            prev, cur = i, (i + 1) % n
            dp_prev, dp = d[prev], d[cur]
            if dp_prev >= 0:
                out_v.append(verts[prev])
                out_e.append(edges[prev])
                crossing = dp < 0
            else:
                crossing = not dp < 0
            if not crossing:
                continue
            denom = dp - dp_prev
            if dp < 0:  # going out: interpolate from the nearer end, as Mesa does
                t, a, b = (dp / denom, verts[cur], verts[prev]) if -dp < dp_prev else (-dp_prev / denom, verts[prev], verts[cur])
                edge = p >= 6  # an edge along a user plane is drawn, along the view volume not
            else:  # coming back in
                t, a, b = (-dp_prev / denom, verts[prev], verts[cur]) if -dp_prev < dp else (dp / denom, verts[cur], verts[prev])
                edge = edges[prev]
            out_v.append(_lerp(t, a, b, vp))
            out_e.append(edge)
        verts, edges = out_v, out_e
    return verts, edges


def _clip_triangles(rows: np.ndarray, flags: np.ndarray, restart: np.ndarray, user: int, dist_cols: slice,
                    vp: Viewport) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(T, 3, C) triangles in draw order after clipping, their flags and restarts."""
    dist = _plane_distances(rows, user, dist_cols)  # (M, 3, 6 + P)
    outside = dist < 0
    inside = ~outside.any(axis=(1, 2))
    rejected = outside.all(axis=1).any(axis=1)
    partial = np.nonzero(~inside & ~rejected)[0]
    if len(partial) == 0:
        keep = np.nonzero(inside)[0]
        return rows[keep], flags[keep], restart[keep]
    tris, tflags, trestart, parent = [rows[inside]], [flags[inside]], [restart[inside]], [np.nonzero(inside)[0]]
    for m in partial:
        poly, edges = clip_polygon(rows[m], flags[m], user, dist_cols, vp)
        n = len(poly)
        if n < 3:
            continue
        # Mesa's emit_poly: a fan (v[i-1], v[i], v[0]) with v[0] the provoking corner,
        # the polygon's outline starting at v[0] and the stipple counter restarting
        fan = np.array([[poly[i - 1], poly[i], poly[0]] for i in range(2, n)], np.float32)
        fan_flags = np.zeros((n - 2, 3), bool)
        for k, i in enumerate(range(2, n)):
            fan_flags[k, 0] = edges[i - 1]
            fan_flags[k, 1] = i == n - 1 and edges[i]
            fan_flags[k, 2] = i == 2 and edges[0]
        fan_restart = np.zeros(n - 2, bool)
        fan_restart[0] = True
        tris.append(fan)
        tflags.append(fan_flags)
        trestart.append(fan_restart)
        parent.append(np.full(n - 2, m))
    order = np.argsort(np.concatenate(parent), kind="stable")
    return (np.concatenate(tris)[order], np.concatenate(tflags)[order], np.concatenate(trestart)[order])


def clip_lines(rows: np.ndarray, user: int, dist_cols: slice, vp: Viewport) -> tuple[np.ndarray, np.ndarray]:
    """Clip (S, 2, C) lines as Mesa's ``do_clip_line``; returns the kept lines and their indices."""
    dist = _plane_distances(rows, user, dist_cols)  # (S, 2, 6 + P)
    outside = dist < 0
    mask0, mask1 = outside[:, 0].any(axis=1), outside[:, 1].any(axis=1)
    keep = ~(outside[:, 0] & outside[:, 1]).any(axis=1)
    d0, d1 = dist[:, 0], dist[:, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(d1 < 0, d1 / (d1 - d0), 0.0).max(axis=1, initial=0.0).astype(np.float32)
        t0 = np.where(d0 < 0, d0 / (d0 - d1), 0.0).max(axis=1, initial=0.0).astype(np.float32)
    keep &= (t0 + t1) < 1.0
    out = rows.copy()
    v0, v1 = rows[:, 0], rows[:, 1]
    new0 = (v0 + t0[:, None] * (v1 - v0)).astype(np.float32)
    new1 = (v1 + t1[:, None] * (v0 - v1)).astype(np.float32)
    out[mask0, 0] = new0[mask0]
    out[mask1, 1] = new1[mask1]
    changed = mask0 | mask1
    out[changed, :, WIN] = vp.window(out[changed, :, CLIP])
    idx = np.nonzero(keep)[0]
    return out[idx], idx


# ---------------------------------------------------------------------------
# line stipple


def stipple(lines: np.ndarray, restart: np.ndarray, factor: int, pattern: int,
            vp: Viewport) -> tuple[np.ndarray, np.ndarray]:
    """(S, 2, C) window-space lines -> (D, 2, C) the sub-segments the pattern keeps, and
    (D,) the line each came from.

    The counter restarts where ``restart`` says, advances by ceil(length) per line,
    length = max(|dx|, |dy|); pixel i of a line is kept where bit
    ((counter + i) / factor) mod 16 of the pattern is set, and each run of kept
    pixels [s, e) becomes the sub-segment from t = s / length to e / length
    (Mesa's draw_pipe_stipple.c, Mesa 22).
    """
    if len(lines) == 0:
        return lines, np.zeros(0, np.int64)
    a, b = lines[:, 0, WIN], lines[:, 1, WIN]
    length = np.maximum(np.abs(b[:, 0] - a[:, 0]), np.abs(b[:, 1] - a[:, 1])).astype(np.float32)
    finite = np.isfinite(length)
    steps = np.where(finite, np.ceil(length), 0).astype(np.int64)
    # the counter at each line's start: a cumulative sum of steps, restarting
    total = np.cumsum(steps) - steps
    starts = np.maximum.accumulate(np.where(restart, np.arange(len(lines)), 0))
    counter0 = total - total[starts]
    line = np.repeat(np.arange(len(lines)), steps)
    i = np.arange(len(line)) - np.repeat(np.cumsum(steps) - steps, steps)
    on = ((pattern >> (((counter0[line] + i) // factor) & 15)) & 1).astype(bool)
    # runs of kept pixels within each line
    prev_on = np.concatenate([[False], on[:-1]]) & (np.concatenate([[-1], line[:-1]]) == line)
    next_on = np.concatenate([on[1:], [False]]) & (np.concatenate([line[1:], [-1]]) == line)
    run_start = np.nonzero(on & ~prev_on)[0]
    run_end = np.nonzero(on & ~next_on)[0]
    which = line[run_start]
    s = i[run_start].astype(np.float32)
    e = (i[run_end] + 1).astype(np.float32)
    ln = length[which]
    t0 = (s / ln).astype(np.float32)
    last = e >= steps[which]
    t1 = np.where(last, np.float32(1.0), (e / ln).astype(np.float32)).astype(np.float32)
    v0, v1 = lines[which, 0], lines[which, 1]
    out = np.empty((len(which), 2, lines.shape[2]), np.float32)
    out[:, 0] = np.where((t0 > 0)[:, None], v0 + t0[:, None] * (v1 - v0), v0)
    out[:, 1] = np.where((t1 < 1)[:, None], v0 + t1[:, None] * (v1 - v0), v1)
    moved = np.stack([t0 > 0, t1 < 1], axis=1)
    out[:, :, CLIP] = np.where(moved[..., None], vp.clip(out[:, :, WIN]), out[:, :, CLIP])
    return out, which


# ---------------------------------------------------------------------------
# the pipeline


def _flat(rows: np.ndarray, layout: Layout) -> None:
    """Copy the provoking (last) corner's flat columns onto the others, in place."""
    for s in layout.flat:
        cols = slice(ATTR0 + s.start, ATTR0 + s.stop)
        rows[:, :-1, cols] = rows[:, -1:, cols]


def _user_distances(eye: np.ndarray, state: RenderState) -> np.ndarray:
    planes = np.asarray(state.clip_planes, np.float32).reshape(-1, 4)
    return (eye.astype(np.float32) @ planes.T).astype(np.float32)


def vertex_rows(clip: np.ndarray, attrs: np.ndarray, eye: np.ndarray, state: RenderState,
                vp: Viewport) -> tuple[np.ndarray, slice]:
    """Per-vertex rows, with the user-plane distances as trailing columns (and their slice)."""
    clip = np.asarray(clip, np.float32)
    dist = _user_distances(eye, state)
    rows = np.concatenate([clip, vp.window(clip), np.asarray(attrs, np.float32), dist], axis=1)
    start = rows.shape[1] - dist.shape[1]
    return rows, slice(start, rows.shape[1])


def triangle_runs(rows: np.ndarray, dist_cols: slice, indices: np.ndarray, edge_flags: np.ndarray | None,
                  restart: np.ndarray | None, state: RenderState, layout: Layout) -> list[Run]:
    """A TRIANGLES draw whose polygons are not all filled, as runs of triangles, lines and points."""
    vp = Viewport(state.viewport)
    tris = np.asarray(indices, np.int64).reshape(-1, 3)
    m = len(tris)
    flags = np.ones((m, 3), bool) if edge_flags is None else np.asarray(edge_flags, bool).reshape(m, 3)
    restart = np.ones(m, bool) if restart is None else np.asarray(restart, bool)
    corners = rows[tris]  # (M, 3, C)
    if state.shade_model == GL_FLAT:  # the provoking corner's colours, through clipping too
        _flat(corners, layout)
    corners, flags, restart = _clip_triangles(corners, flags, restart, len(state.clip_planes), dist_cols, vp)
    win = corners[:, :, WIN]
    ex, ey = win[:, 0, 0] - win[:, 2, 0], win[:, 0, 1] - win[:, 2, 1]
    fx, fy = win[:, 1, 0] - win[:, 2, 0], win[:, 1, 1] - win[:, 2, 1]
    det = (ex * fy - ey * fx).astype(np.float32)
    front = ((det > 0) == (state.front_face == GL_CCW)) | (det == 0)
    keep = np.ones(len(det), bool)
    if state.cull_face:
        keep = det != 0
        keep &= {GL_FRONT: ~front, GL_BACK: front, GL_FRONT_AND_BACK: np.zeros_like(front)}[state.cull_face_mode]
    corners, flags, restart, front, det = corners[keep], flags[keep], restart[keep], front[keep], det[keep]
    back = ~front
    for f, b in layout.two_side:
        fc, bc = slice(ATTR0 + f.start, ATTR0 + f.stop), slice(ATTR0 + b.start, ATTR0 + b.stop)
        corners[back, :, fc] = corners[back, :, bc]
    if layout.back_facing is not None:
        corners[:, :, ATTR0 + layout.back_facing] = back[:, None]
    modes = np.where(front, state.polygon_mode_front, state.polygon_mode_back)
    _offset(corners, det, modes, state, vp)
    return _unfilled(corners, flags, restart, modes, state, vp)


def _offset(corners: np.ndarray, det: np.ndarray, modes: np.ndarray, state: RenderState, vp: Viewport) -> None:
    """Polygon offset per vertex (Mesa's draw_pipe_offset.c), in place: o = factor * max(|dz/dx|,
    |dz/dy|) + units * r, the window depth clamped to [0, 1]."""
    on = np.array([state.offset_enabled(int(mode)) for mode in modes], bool) if len(modes) else np.zeros(0, bool)
    if not on.any():
        return
    v = corners[on][:, :, WIN]
    e, f = v[:, 0, :3] - v[:, 2, :3], v[:, 1, :3] - v[:, 2, :3]
    a = e[:, 1] * f[:, 2] - e[:, 2] * f[:, 1]
    b = e[:, 2] * f[:, 0] - e[:, 0] * f[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_det = np.float32(1.0) / det[on]
        slope = np.nan_to_num(np.maximum(np.abs(a * inv_det), np.abs(b * inv_det)), nan=0.0, posinf=0.0)
    offset = (np.float32(state.polygon_offset_units * POLYGON_OFFSET_R) + slope * np.float32(state.polygon_offset_factor))
    z = np.clip(v[:, :, 2] + offset[:, None], 0.0, 1.0).astype(np.float32)
    rows = corners[on]
    rows[:, :, WIN.start + 2] = z
    rows[:, :, CLIP.start + 2] = vp.clip(rows[:, :, WIN])[:, :, 2]
    corners[on] = rows


def _unfilled(corners: np.ndarray, flags: np.ndarray, restart: np.ndarray, modes: np.ndarray,
              state: RenderState, vp: Viewport) -> list[Run]:
    """Triangles, edges (c2->c0, c0->c1, c1->c2) or flagged corners (c0, c1, c2) by mode."""
    kinds = np.vectorize(_MODE_KIND.get, otypes=[np.int64])(modes) if len(modes) else np.zeros(0, np.int64)
    line_tris = np.nonzero(kinds == LINES)[0]
    order = (2, 0, 1)
    edge_on = flags[line_tris][:, order]  # (L, 3)
    tri_of_edge = np.repeat(line_tris, 3)[edge_on.reshape(-1)]
    ends = np.array([[k, (k + 1) % 3] for k in order])
    pairs = corners[line_tris][:, ends]  # (L, 3, 2, C)
    lines = pairs.reshape(-1, 2, corners.shape[2])[edge_on.reshape(-1)]
    first_of_tri = np.ones(len(tri_of_edge), bool)
    first_of_tri[1:] = tri_of_edge[1:] != tri_of_edge[:-1]
    if state.line_stipple is not None and len(lines):
        # the counter restarts at a restarting triangle's first edge, and after any
        # triangle drawn filled or as points (Mesa's stipple stage resets on those)
        event = restart | (kinds != LINES)
        seen = np.cumsum(event)
        prev_tri = np.concatenate([[-1], tri_of_edge[:-1]])
        before = np.where(prev_tri >= 0, seen[np.maximum(prev_tri, 0)], 0)
        line_restart = first_of_tri & ((seen[tri_of_edge] - before) > 0)
        line_restart[0] = True
        factor, pattern = state.line_stipple
        lines, owner = stipple(lines, line_restart, factor, pattern, vp)
        line_tri = tri_of_edge[owner]
    else:
        line_tri = tri_of_edge
    point_tris = np.nonzero(kinds == POINTS)[0]
    point_on = flags[point_tris]
    points = corners[point_tris][point_on]
    point_tri = np.repeat(point_tris, 3)[point_on.reshape(-1)]
    fill_tri = np.nonzero(kinds == TRIANGLES)[0]
    return _runs(kinds, {TRIANGLES: (corners[fill_tri], fill_tri), LINES: (lines, line_tri), POINTS: (points, point_tri)})


def _runs(kinds: np.ndarray, parts: dict[int, tuple[np.ndarray, np.ndarray]]) -> list[Run]:
    """Consecutive triangles of one kind become one run, in draw order."""
    runs: list[Run] = []
    if len(kinds) == 0:
        return runs
    change = np.nonzero(np.diff(kinds))[0] + 1
    bounds = np.concatenate([[0], change, [len(kinds)]])
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        kind = int(kinds[lo])
        prims, owner = parts[kind]
        sel = (owner >= lo) & (owner < hi)
        chosen = prims[sel]
        if len(chosen):
            runs.append(Run(kind, chosen.reshape(-1, chosen.shape[-1])))
    return runs


def line_runs(rows: np.ndarray, dist_cols: slice, indices: np.ndarray, restart: np.ndarray | None,
              state: RenderState, layout: Layout) -> list[Run]:
    """A stippled LINES draw: clipped, flat-shaded, cut into its kept sub-segments."""
    vp = Viewport(state.viewport)
    segs = np.asarray(indices, np.int64).reshape(-1, 2)
    restart = np.ones(len(segs), bool) if restart is None else np.asarray(restart, bool)
    lines = rows[segs]
    if state.shade_model == GL_FLAT:  # the segment's last vertex
        _flat(lines, layout)
    lines, kept = clip_lines(lines, len(state.clip_planes), dist_cols, vp)
    # a restart on a line clipping removed passes to the next kept line
    before = np.zeros(len(segs) + 1, np.int64)  # restarts among the first j segments
    before[1:] = np.cumsum(restart)
    kept_restart = restart[kept].copy()
    if len(kept):
        previous = np.concatenate([[-1], kept[:-1]])
        kept_restart |= before[kept] - before[previous + 1] > 0
        kept_restart[0] = True
    factor, pattern = state.line_stipple
    pieces, _ = stipple(lines, kept_restart, factor, pattern, vp)
    return [Run(LINES, pieces.reshape(-1, pieces.shape[-1]))] if len(pieces) else []
