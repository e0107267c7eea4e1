"""Polygon modes, polygon offset and line stipple for the CPU reference (float64).

The conventions are the frame's (:mod:`glfixed.frame`); this module implements
them on its own, from the equations:

* a polygon is clipped with its edge flags (Sutherland-Hodgman, planes right,
  left, top, bottom, near, far, then the user planes): the edge that starts
  where the polygon leaves a user plane is a boundary edge, one along the view
  volume is not, and the edge that starts where it comes back in keeps the flag
  of the edge it cuts; a cut triangle becomes a fan from its first remaining
  corner, whose outline starts there and restarts the stipple counter;
* facing is the sign of the window-space area; a zero-area triangle counts as
  front-facing (its outline and corners are drawn) unless culling is on, which
  removes it;
* the offset o = factor * max(|dz/dx|, |dz/dy|) + units * r is added to every
  fragment of a polygon whose mode has offset enabled, then clamped to [0, 1];
* a line's fragment is kept when bit ((c + ceil(d) - 1) / factor) mod 16 of the
  pattern is set, c the stipple counter at the line's start and d the distance
  along the major axis from the start to where the line leaves the fragment's
  diamond; c advances by ceil(max(|dx|, |dy|)) per line and restarts as the
  frame says.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glfixed.constants import GL_BACK, GL_CCW, GL_FILL, GL_FRONT, GL_FRONT_AND_BACK, GL_LINE, GL_POINT
from glfixed.frame import LINES, POINTS, POLYGON_OFFSET_R, TRIANGLES, Draw, RenderState

from . import raster

#: right, left, top, bottom, near, far: (component, sign) of w + sign * component >= 0
_VIEW_PLANES = [(0, -1.0), (0, 1.0), (1, -1.0), (1, 1.0), (2, 1.0), (2, -1.0)]


@dataclass
class Primitives:
    """A draw's primitives in drawing order: (Q, 3, K) corner vectors (a line's corner 2
    repeats corner 1, a point's all three are the point), their kind, facing, depth
    offset and, for lines, the stipple counter at the line's start."""

    corners: np.ndarray
    kind: np.ndarray
    front: np.ndarray
    offset: np.ndarray
    counter: np.ndarray


def window(clip: np.ndarray, viewport: tuple[int, int, int, int]) -> np.ndarray:
    """Window x, y, z of clip coordinates, unsnapped (what the stipple measures)."""
    vx, vy, vw, vh = viewport
    ndc = clip[..., :3] / clip[..., 3:4]
    return np.stack([(ndc[..., 0] + 1) * 0.5 * vw + vx, (ndc[..., 1] + 1) * 0.5 * vh + vy,
                     (ndc[..., 2] + 1) * 0.5], axis=-1)


def _distances(v: np.ndarray, user: slice | None) -> np.ndarray:
    view = [v[..., 3] + s * v[..., a] for a, s in _VIEW_PLANES]
    d = np.stack(view, axis=-1)
    return d if user is None else np.concatenate([d, v[..., user]], axis=-1)


def clip_with_edges(corners: np.ndarray, flags: np.ndarray, restart: np.ndarray,
                    user: slice | None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Clip (P, 3, K) triangles with their edge flags (P, 3); returns triangles, flags,
    restarts and the source triangle of each, in drawing order."""
    d = _distances(corners, user)  # (P, 3, planes)
    out = d < 0
    inside = ~out.any(axis=(1, 2))
    rejected = out.all(axis=1).any(axis=1)
    tris, tflags, trestart, parent = [corners[inside]], [flags[inside]], [restart[inside]], [np.nonzero(inside)[0]]
    for p in np.nonzero(~inside & ~rejected)[0]:
        poly = [(corners[p, k], bool(flags[p, k])) for k in range(3)]
        for plane in range(d.shape[2]):
            if len(poly) < 3:
                break
            dist = [_distances(v, user)[plane] for v, _ in poly]
            if min(dist) >= 0:
                continue
            clipped = []
            for i in range(len(poly)):
                (v0, e0), (v1, _) = poly[i], poly[(i + 1) % len(poly)]
                d0, d1 = dist[i], dist[(i + 1) % len(poly)]
                if d0 >= 0:
                    clipped.append((v0, e0))
                if (d0 >= 0) != (d1 >= 0):
                    new = v0 + d0 / (d0 - d1) * (v1 - v0)
                    # leaving: the edge along the plane (a user plane's is a boundary edge);
                    # entering: the rest of the edge that was cut
                    clipped.append((new, plane >= 6 if d0 >= 0 else e0))
            poly = clipped
        n = len(poly)
        if n < 3:
            continue
        verts = [v for v, _ in poly]
        edges = [e for _, e in poly]
        tris.append(np.array([[verts[i - 1], verts[i], verts[0]] for i in range(2, n)]))
        fan = np.zeros((n - 2, 3), bool)
        fan[:, 0] = edges[1:-1]
        fan[-1, 1] = edges[-1]
        fan[0, 2] = edges[0]
        tflags.append(fan)
        trestart.append(np.arange(n - 2) == 0)
        parent.append(np.full(n - 2, p))
    order = np.argsort(np.concatenate(parent), kind="stable")
    return (np.concatenate(tris)[order], np.concatenate(tflags)[order], np.concatenate(trestart)[order],
            np.concatenate(parent)[order])


def _slopes(win: np.ndarray) -> np.ndarray:
    """max(|dz/dx|, |dz/dy|) of (T, 3, 3) window-space triangles."""
    e, f = win[:, 1] - win[:, 0], win[:, 2] - win[:, 0]
    n = np.cross(e, f)
    with np.errstate(divide="ignore", invalid="ignore"):
        dzdx, dzdy = -n[:, 0] / n[:, 2], -n[:, 1] / n[:, 2]
    return np.nan_to_num(np.maximum(np.abs(dzdx), np.abs(dzdy)))


def polygon_offsets(win: np.ndarray, modes: np.ndarray, state: RenderState) -> np.ndarray:
    """The depth offset of each window-space triangle (0 where its mode's offset is off)."""
    on = np.array([state.offset_enabled(int(m)) for m in modes], bool)
    o = state.polygon_offset_factor * _slopes(win) + state.polygon_offset_units * POLYGON_OFFSET_R
    return np.where(on, o, 0.0)


def stipple_counters(lengths: np.ndarray, restart: np.ndarray) -> np.ndarray:
    """The counter at each line's start: ceil(length) summed since the last restart."""
    steps = np.ceil(lengths.astype(np.float32)).astype(np.int64)
    total = np.cumsum(steps) - steps
    last = np.maximum.accumulate(np.where(restart, np.arange(len(steps)), 0))
    return total - total[last]


def line_lengths(lines: np.ndarray, viewport) -> np.ndarray:
    """max(|dx|, |dy|) of (S, 2, K) clip-space lines in window space."""
    w = window(lines[:, :, :4], viewport)
    return np.max(np.abs(w[:, 1, :2] - w[:, 0, :2]), axis=1)


def stipple_keeps(counter: np.ndarray, exits: np.ndarray, factor: int, pattern: int) -> np.ndarray:
    """Which line fragments the pattern keeps, from the counter at their line's start and
    their diamond-exit distance."""
    k = np.maximum(np.ceil(exits).astype(np.int64) - 1, 0)
    return ((pattern >> (((counter + k) // factor) & 15)) & 1).astype(bool)


def unfilled_primitives(corners: np.ndarray, draw: Draw, user: slice | None) -> Primitives:
    """The triangles of a draw whose polygons are not all filled, clipped and turned into
    triangles, boundary edges and corners by the mode of their facing."""
    st = draw.state
    m = len(corners)
    flags = np.ones((m, 3), bool) if draw.edge_flags is None else np.asarray(draw.edge_flags, bool).reshape(m, 3)
    restart = np.ones(m, bool) if draw.stipple_restart is None else np.asarray(draw.stipple_restart, bool)
    tris, flags, restart, _ = clip_with_edges(corners, flags, restart, user)
    win, _ = raster.to_window(tris[:, :, :4], st.viewport)
    area = raster.signed_area2(win)
    front = ((area > 0) == (st.front_face == GL_CCW)) | (area == 0)
    keep = np.ones(len(area), bool)
    if st.cull_face:
        keep = area != 0
        keep &= {GL_FRONT: ~front, GL_BACK: front, GL_FRONT_AND_BACK: np.zeros_like(front)}[st.cull_face_mode]
    tris, flags, restart, front = tris[keep], flags[keep], restart[keep], front[keep]
    modes = np.where(front, st.polygon_mode_front, st.polygon_mode_back)
    offsets = polygon_offsets(window(tris[:, :, :4], st.viewport), modes, st)
    items: list[tuple[int, int, int, np.ndarray]] = []  # (triangle, order, kind, corners)
    line_meta: list[tuple[int, bool]] = []
    reset_pending = True
    for t in range(len(tris)):
        mode = modes[t]
        if mode == GL_FILL:
            items.append((t, 0, TRIANGLES, tris[t]))
            reset_pending = True
        elif mode == GL_POINT:
            for k in range(3):
                if flags[t, k]:
                    items.append((t, k, POINTS, tris[t, [k, k, k]]))
            reset_pending = True
        elif mode == GL_LINE:
            reset_pending |= bool(restart[t])
            for j, k in enumerate((2, 0, 1)):
                if flags[t, k]:
                    b = (k + 1) % 3
                    items.append((t, j, LINES, tris[t, [k, b, b]]))
                    line_meta.append((len(items) - 1, reset_pending))
                    reset_pending = False
    if not items:
        k = corners.shape[2]
        empty = np.zeros(0)
        return Primitives(np.zeros((0, 3, k)), empty.astype(int), empty.astype(bool), empty, empty.astype(int))
    prim_corners = np.array([c for *_, c in items])
    kind = np.array([kd for _, _, kd, _ in items])
    source = np.array([t for t, *_ in items])
    counter = np.zeros(len(items), np.int64)
    if line_meta and st.line_stipple is not None:
        which = np.array([i for i, _ in line_meta])
        counter[which] = stipple_counters(line_lengths(prim_corners[which][:, :2], st.viewport),
                                          np.array([r for _, r in line_meta]))
    return Primitives(prim_corners, kind, front[source], offsets[source], counter)


def line_counters(lines: np.ndarray, parents: np.ndarray, draw: Draw) -> np.ndarray:
    """The stipple counter at the start of each clipped line of a LINES draw; a restart
    on a line clipping removed passes to the next line drawn."""
    n = draw.primitive_count
    restart = np.ones(n, bool) if draw.stipple_restart is None else np.asarray(draw.stipple_restart, bool)
    seen = np.cumsum(restart)
    previous = np.concatenate([[-1], parents[:-1]])
    kept_restart = (seen[parents] - np.where(previous >= 0, seen[np.maximum(previous, 0)], 0)) > 0
    return stipple_counters(line_lengths(lines, draw.state.viewport), kept_restart)
