"""Selection and feedback (GL 2.1 sections 5.2 and 5.3): what the primitives of a draw
become after transformation, lighting, primitive assembly, clipping, culling and the
viewport transform, without rasterizing them.

The vertex stage is the CPU reference's (same lighting, same texgen), and primitives
are those the tracker assembled for drawing, so selection hits what the picture shows.
Nothing here draws, so every backend uses it: a context in GL_SELECT or GL_FEEDBACK
mode hands its draws here instead of to its backend.

Clipping follows Mesa's draw module, whose order of vertices the feedback buffer
shows (measured on Mesa 22.3.6): a triangle that needs clipping is clipped against
x <= w, x >= -w, y <= w, y >= -w, z >= -w, z <= w, then the enabled user clip planes,
in turn (a vertex on a plane is inside), each pass walking the polygon from its first
vertex, and the polygon left is sent as the fan (v[i-1], v[i], v[0]), i = 2 .. n - 1.  The clipped vertices
interpolate position, colour and texture coordinates linearly in clip space.
Culling uses the window-space area of the clipped triangle, as Mesa culls after
clipping.  Window coordinates are not snapped to the rasterizer's subpixel grid.

Polygons whose face is drawn as lines or points (glPolygonMode) are fed back as what
drawing makes of them (:mod:`glfixed.frame`'s conventions, measured on Mesa 22.3.6): each
triangle is clipped with its edge flags, culled and faced, then becomes its boundary
edges c2->c0, c0->c1, c1->c2 (GL_LINE_RESET_TOKEN where the stipple counter restarts:
the first edge of each polygon's outline) or its flagged corners c0, c1, c2 (points);
a triangle drawn filled stays a polygon.  Selection takes its depths from the same
primitives, so a polygon whose flagged edges are all off makes no hit in GL_LINE mode.

Colours are the primary colour of each vertex (the front or, with two-sided lighting,
the back one as the primitive faces), clamped, the provoking vertex's for the whole
primitive under GL_FLAT.  Texture coordinates are those after texgen and the texture
matrix, whether texturing is enabled or not.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from glfixed.constants import (
    GL_2D,
    GL_3D,
    GL_3D_COLOR,
    GL_3D_COLOR_TEXTURE,
    GL_4D_COLOR_TEXTURE,
    GL_BACK,
    GL_CCW,
    GL_FLAT,
    GL_FRONT,
    GL_LINE,
    GL_LINE_RESET_TOKEN,
    GL_LINE_TOKEN,
    GL_PASS_THROUGH_TOKEN,
    GL_POINT,
    GL_POINT_TOKEN,
    GL_POLYGON_TOKEN,
)
from glfixed.frame import LINES, POINTS, TRIANGLES, Draw

from .pipeline import _vertex_stage
from .polygons import clip_with_edges
from .texturing import texgen

#: Mesa's clip planes in the order it clips: (axis, sign) of w + sign * coord >= 0
_PLANES = ((0, -1.0), (0, 1.0), (1, -1.0), (1, 1.0), (2, 1.0), (2, -1.0))
#: corner vector columns from here on: the distances to the enabled user clip planes,
#: clipped against after the view volume (as Mesa does)
_USER = 16

#: values per vertex of each feedback type: (position values, colour, texture)
FEEDBACK_TYPES = {
    GL_2D: (2, False, False), GL_3D: (3, False, False), GL_3D_COLOR: (3, True, False),
    GL_3D_COLOR_TEXTURE: (3, True, True), GL_4D_COLOR_TEXTURE: (4, True, True),
}


@dataclass(frozen=True)
class PassThrough:
    """A glPassThrough marker between draws in feedback mode."""

    value: float


@dataclass(frozen=True)
class RasterToken:
    """glBitmap, glDrawPixels or glCopyPixels in feedback mode: ``token`` and the raster
    position's window x, y, z and clip w, colour and texture coordinates (unit 0)."""

    token: int
    position: tuple[float, float, float, float]
    color: tuple[float, float, float, float]
    texcoord: tuple[float, float, float, float]


@dataclass
class Primitive:
    """One primitive after clipping: ``kind`` POINTS, LINES or TRIANGLES and its vertices,
    ``window`` (n, 4) x, y, z, w (the clip w), ``color`` (n, 4), ``texcoord`` (n, 4);
    ``reset`` for a line that starts a strip (GL_LINE_RESET_TOKEN)."""

    kind: int
    window: np.ndarray
    color: np.ndarray
    texcoord: np.ndarray
    reset: bool = False


def _attributes(draw: Draw) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray]:
    """Per vertex: clip position, front colour, back colour (None without two-sided
    lighting), texture coordinates."""
    st = draw.state
    two_side = st.lighting and st.two_side and draw.vertices_per_primitive == TRIANGLES
    lay, verts = _vertex_stage(draw, False, two_side)
    clip = verts[:, lay.slots["clip"]]
    front = np.clip(verts[:, lay.slots["pf"]], 0.0, 1.0)
    back = np.clip(verts[:, lay.slots["pb"]], 0.0, 1.0) if "pb" in lay.slots else None
    if "tex" in lay.slots:
        tex = verts[:, lay.slots["tex"]]
    else:
        tex = np.asarray(draw.texcoord, np.float64)
        if any(g.enabled for g in st.texgen):
            obj = np.asarray(draw.position, np.float64)
            mv = np.asarray(draw.modelview, np.float64)
            eye = obj @ mv.T
            nrm = np.asarray(draw.normal, np.float64) @ np.linalg.pinv(mv[:3, :3])
            length = np.linalg.norm(nrm, axis=1, keepdims=True)
            tex = texgen(st.texgen, tex, obj, eye, nrm / np.where(length > 0.0, length, 1.0))
        tex = tex @ np.asarray(draw.texture_matrix, np.float64).T
    return clip, front, back, tex


def _distance(v: np.ndarray, plane: int) -> float:
    """The signed distance of corner vector ``v`` to plane ``plane`` (inside: >= 0): the
    view volume's six, then the user clip planes."""
    if plane < len(_PLANES):
        axis, sign = _PLANES[plane]
        return v[3] + sign * v[axis]
    return v[_USER + plane - len(_PLANES)]


def _planes(v: np.ndarray) -> range:
    return range(len(_PLANES) + len(v) - _USER)


def _clip_polygon(poly: list[np.ndarray]) -> list[np.ndarray]:
    """Clip a polygon of corner vectors (clip position first) against the view volume and
    the user clip planes."""
    for plane in _planes(poly[0]):
        if len(poly) < 3:
            return []
        dist = [_distance(v, plane) for v in poly]
        if min(dist) >= 0.0:
            continue
        out = []
        prev, d_prev = poly[0], dist[0]
        for k in range(1, len(poly) + 1):
            vert, d = poly[k % len(poly)], dist[k % len(poly)]
            if d_prev >= 0.0:
                out.append(prev)
            if (d < 0.0) != (d_prev < 0.0):
                if d < 0.0:  # going out
                    t = d / (d - d_prev)
                    out.append(vert + t * (prev - vert))
                else:  # coming back in
                    t = d_prev / (d_prev - d)
                    out.append(prev + t * (vert - prev))
            prev, d_prev = vert, d
        poly = out
    return poly if len(poly) >= 3 else []


def _clip_line(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    t0, t1 = 0.0, 1.0
    for plane in _planes(a):
        da, db = _distance(a, plane), _distance(b, plane)
        if da < 0.0 and db < 0.0:
            return None
        if da < 0.0:
            t0 = max(t0, da / (da - db))
        elif db < 0.0:
            t1 = min(t1, da / (da - db))
    if t0 > t1:
        return None
    e = b - a
    return (a + t0 * e if t0 > 0.0 else a), (a + t1 * e if t1 < 1.0 else b)


def _inside(v: np.ndarray) -> bool:
    return all(_distance(v, plane) >= 0.0 for plane in _planes(v))


def _window(corners: np.ndarray, viewport) -> np.ndarray:
    """(n, K) corner vectors -> (n, 4) window x, y, z and clip w."""
    vx, vy, vw, vh = viewport
    w = corners[:, 3]
    ndc = corners[:, :3] / w[:, None]
    out = np.empty((len(corners), 4))
    out[:, 0] = (ndc[:, 0] + 1.0) * 0.5 * vw + vx
    out[:, 1] = (ndc[:, 1] + 1.0) * 0.5 * vh + vy
    out[:, 2] = (ndc[:, 2] + 1.0) * 0.5
    out[:, 3] = w
    return out


def primitives(draw: Draw) -> list[Primitive]:
    """The primitives of ``draw`` that survive clipping and culling, in order."""
    st = draw.state
    vpp = draw.vertices_per_primitive
    if draw.primitive_count == 0 or len(draw.position) == 0:
        return []
    clip, front, back, tex = _attributes(draw)
    # corner vector: clip (4), front colour (4), back colour (4), texcoord (4), user-plane distances
    corner = np.concatenate([clip, front, front if back is None else back, tex, _user_distances(draw)], axis=1)
    idx = np.asarray(draw.indices, np.int64)[: draw.primitive_count * vpp].reshape(-1, vpp)
    flat = st.shade_model == GL_FLAT
    if vpp == TRIANGLES and st.unfilled:
        return _unfilled(draw, corner, idx, flat)
    out: list[Primitive] = []
    previous_end = -1
    for prim in idx:
        c = corner[prim].copy()
        if flat:
            c[:, 4:12] = c[-1, 4:12]
        if vpp == POINTS:
            if _inside(c[0]):
                out.append(_make(POINTS, c, st.viewport, False))
            continue
        if vpp == LINES:
            reset = int(prim[0]) != previous_end
            previous_end = int(prim[1])
            clipped = _clip_line(c[0], c[1])
            if clipped is not None:
                out.append(_make(LINES, np.stack(clipped), st.viewport, False, reset))
            continue
        # clip, then the fan (v[i-1], v[i], v[0])
        poly = _clip_polygon([c[0], c[1], c[2]]) if not all(_inside(v) for v in c) else None
        fans = [c] if poly is None else [np.stack([poly[i - 1], poly[i], poly[0]]) for i in range(2, len(poly))]
        for tri in fans:
            win = _window(tri, st.viewport)
            area2 = (win[1, 0] - win[0, 0]) * (win[2, 1] - win[0, 1]) - (win[2, 0] - win[0, 0]) * (win[1, 1] - win[0, 1])
            is_front = (area2 > 0.0) == (st.front_face == GL_CCW)
            if st.cull_face and (st.cull_face_mode != (GL_BACK if is_front else GL_FRONT)):
                continue
            out.append(_make(TRIANGLES, tri, st.viewport, not is_front))
    return out


def _user_distances(draw: Draw) -> np.ndarray:
    """(N, planes) distances of the vertices to the enabled user clip planes (in eye space)."""
    planes = np.asarray(draw.state.clip_planes, np.float64).reshape(-1, 4)
    eye = np.asarray(draw.position, np.float64) @ np.asarray(draw.modelview, np.float64).T
    return eye @ planes.T


def _unfilled(draw: Draw, corner: np.ndarray, idx: np.ndarray, flat: bool) -> list[Primitive]:
    """The primitives of a TRIANGLES draw whose polygon modes are not all GL_FILL: each
    triangle clipped with its edge flags, culled (a zero-area one counts as front-facing
    unless culling is on, which removes it), then kept, cut into its flagged edges or
    reduced to its flagged corners by its face's mode, as drawing does."""
    st = draw.state
    corners = corner[idx].copy()  # (P, 3, 16 + user planes)
    if flat:
        corners[:, :, 4:12] = corners[:, 2:3, 4:12]
    count = len(idx)
    flags = (np.ones((count, 3), bool) if draw.edge_flags is None
             else np.asarray(draw.edge_flags, bool)[: count * 3].reshape(count, 3))
    restart = (np.ones(count, bool) if draw.stipple_restart is None
               else np.asarray(draw.stipple_restart, bool)[:count])
    user = slice(_USER, corner.shape[1]) if corner.shape[1] > _USER else None
    tris, flags, restart, _ = clip_with_edges(corners, flags, restart, user)
    out: list[Primitive] = []
    reset = True  # the stipple counter restarts at a polygon's outline, and after a filled or point triangle
    for tri, tri_flags, starts in zip(tris, flags, restart):
        win = _window(tri, st.viewport)
        area2 = (win[1, 0] - win[0, 0]) * (win[2, 1] - win[0, 1]) - (win[2, 0] - win[0, 0]) * (win[1, 1] - win[0, 1])
        is_front = area2 == 0.0 or (area2 > 0.0) == (st.front_face == GL_CCW)
        if st.cull_face and (area2 == 0.0 or st.cull_face_mode != (GL_BACK if is_front else GL_FRONT)):
            continue
        mode = st.polygon_mode(back=not is_front)
        if mode == GL_LINE:
            reset |= bool(starts)
            for k in (2, 0, 1):
                if tri_flags[k]:
                    out.append(_make(LINES, tri[[k, (k + 1) % 3]], st.viewport, not is_front, reset))
                    reset = False
            continue
        reset = True
        if mode == GL_POINT:
            out.extend(_make(POINTS, tri[[k]], st.viewport, not is_front) for k in range(3) if tri_flags[k])
        else:
            out.append(_make(TRIANGLES, tri, st.viewport, not is_front))
    return out


def _make(kind: int, corners: np.ndarray, viewport, back: bool, reset: bool = False) -> Primitive:
    color = corners[:, 8:12] if back else corners[:, 4:8]
    return Primitive(kind, _window(corners, viewport), np.clip(color, 0.0, 1.0), corners[:, 12:16], reset)


def depth_range(draws: Iterable[Draw]) -> tuple[float, float] | None:
    """(min, max) window z over every vertex of the draws' surviving primitives (a
    selection hit), or None when no primitive survives."""
    low, high, hit = 1.0, 0.0, False
    for draw in draws:
        for p in primitives(draw):
            z = p.window[:, 2]
            low, high, hit = min(low, float(z.min())), max(high, float(z.max())), True
    return (low, high) if hit else None


def feedback_values(items: Iterable[Draw | PassThrough | RasterToken], feedback_type: int) -> list[float]:
    """The feedback stream (tokens and vertex values, as floats) of ``items``."""
    n_position, color, texture = FEEDBACK_TYPES[feedback_type]
    values: list[float] = []

    def vertex(p: Primitive, i: int) -> None:
        values.extend(float(v) for v in p.window[i, :n_position])
        if color:
            values.extend(float(v) for v in p.color[i])
        if texture:
            values.extend(float(v) for v in p.texcoord[i])

    for item in items:
        if isinstance(item, PassThrough):
            values.extend((float(GL_PASS_THROUGH_TOKEN), float(item.value)))
            continue
        if isinstance(item, RasterToken):
            values.append(float(item.token))
            values.extend(float(v) for v in item.position[:n_position])
            if color:
                values.extend(float(v) for v in item.color)
            if texture:
                values.extend(float(v) for v in item.texcoord)
            continue
        for p in primitives(item):
            if p.kind == POINTS:
                values.append(float(GL_POINT_TOKEN))
            elif p.kind == LINES:
                values.append(float(GL_LINE_RESET_TOKEN if p.reset else GL_LINE_TOKEN))
            else:
                values.extend((float(GL_POLYGON_TOKEN), 3.0))
            for i in range(len(p.window)):
                vertex(p, i)
    return values


class FeedbackStage:
    """The stage a context gives its tracker's render modes (:mod:`glfixed.tracker.selection`)."""

    depth_range = staticmethod(depth_range)
    feedback_values = staticmethod(feedback_values)
    pass_through = PassThrough
    raster_token = RasterToken
