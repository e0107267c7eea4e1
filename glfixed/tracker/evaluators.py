"""Evaluators (GL 2.1 section 5.1): Bezier maps of one and two parameters that generate
vertices, normals, colours and texture coordinates.

A map holds its domain, order and control points (stored as floats, as GL keeps them).
Evaluating the enabled maps at (u, v) gives the attributes of one vertex; the
attributes a map does not give are the current ones, and evaluation leaves the
current values unchanged.  Without an enabled vertex map nothing is generated.

Rules followed (GL 2.1 section 5.1):

* The parameter is mapped to [0, 1] by u' = (u - u1) / (u2 - u1); the map is the
  Bernstein polynomial of its order - 1 over the control points.
* ``MAP*_VERTEX_4`` wins over ``MAP*_VERTEX_3``, the texture map of most coordinates
  over the others.  ``MAP*_INDEX`` is kept (glGetMap reads it) but colour index has
  no effect in RGBA mode.
* ``GL_AUTO_NORMAL`` with a 2D vertex map: n = (dp/du x dp/dv) / |...|, the derivatives
  with respect to u and v (so a reversed domain, u2 < u1, turns the normal round);
  for ``MAP2_VERTEX_4``, p = (x, y, z) / w.  It wins over ``MAP2_NORMAL``.
* EvalMesh1/2 and EvalPoint1/2 step through the grid of glMapGrid: u = i (u2 - u1) / n + u1,
  exactly u2 at i = n.  EvalMesh2(GL_FILL) draws a strip per grid row, vertices
  (u_i, v_j), (u_i, v_j+1) for each i, as GL's QUAD_STRIP; smooth-shaded it is drawn as
  the triangle strip of the same vertices, which is how Mesa draws it (the quads split
  along the other diagonal), flat-shaded as quads, whose colour GL defines.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from math import comb

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError

MAX_EVAL_ORDER = 30  # Mesa's GL_MAX_EVAL_ORDER (GL's minimum is 8)

#: components per control point of each map target (GL 2.1 table 5.1)
MAP1_SIZES = {
    GL_MAP1_VERTEX_3: 3, GL_MAP1_VERTEX_4: 4, GL_MAP1_INDEX: 1, GL_MAP1_COLOR_4: 4, GL_MAP1_NORMAL: 3,
    GL_MAP1_TEXTURE_COORD_1: 1, GL_MAP1_TEXTURE_COORD_2: 2, GL_MAP1_TEXTURE_COORD_3: 3, GL_MAP1_TEXTURE_COORD_4: 4,
}
_TO_MAP2 = GL_MAP2_COLOR_4 - GL_MAP1_COLOR_4
MAP2_SIZES = {target + _TO_MAP2: k for target, k in MAP1_SIZES.items()}
MAP_CAPABILITIES = (*MAP1_SIZES, *MAP2_SIZES)

#: the value of a map's single initial control point (GL 2.1 table 6.x: order 1, domain [0, 1])
_INITIAL_POINT = {
    GL_MAP1_VERTEX_3: (0.0, 0.0, 0.0), GL_MAP1_VERTEX_4: (0.0, 0.0, 0.0, 1.0), GL_MAP1_INDEX: (1.0,),
    GL_MAP1_COLOR_4: (1.0, 1.0, 1.0, 1.0), GL_MAP1_NORMAL: (0.0, 0.0, 1.0),
    GL_MAP1_TEXTURE_COORD_1: (0.0,), GL_MAP1_TEXTURE_COORD_2: (0.0, 0.0),
    GL_MAP1_TEXTURE_COORD_3: (0.0, 0.0, 0.0), GL_MAP1_TEXTURE_COORD_4: (0.0, 0.0, 0.0, 1.0),
}
_TEXTURE_MAPS_1 = (GL_MAP1_TEXTURE_COORD_4, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_1)

GRID_DEFAULTS = {
    GL_MAP1_GRID_DOMAIN: (0.0, 1.0), GL_MAP1_GRID_SEGMENTS: (1,),
    GL_MAP2_GRID_DOMAIN: (0.0, 1.0, 0.0, 1.0), GL_MAP2_GRID_SEGMENTS: (1, 1),
}


@dataclass
class Map:
    """One map: ``domain`` (u1, u2) or (u1, u2, v1, v2), ``order`` (u) or (u, v) and
    ``points`` (order, k) or (uorder, vorder, k), float32 values as float64."""

    domain: tuple[float, ...]
    order: tuple[int, ...]
    points: np.ndarray


def _f32(x: float) -> float:
    return float(np.float32(x))


def control_points(points, stride: int, order: int, k: int, vstride: int = 0, vorder: int = 0) -> np.ndarray:
    """Control points from a flat array read with GL's strides: (order, k) or (order, vorder, k)."""
    flat = np.asarray(points, np.float64).reshape(-1)
    i = np.arange(order)[:, None] * stride
    if vorder:
        i = i[:, :, None] + np.arange(vorder)[None, :, None] * vstride + np.arange(k)[None, None, :]
    else:
        i = i + np.arange(k)[None, :]
    if i.max(initial=0) >= flat.size:
        raise GLError(GL_INVALID_VALUE, f"glMap: {flat.size} control values given, {int(i.max()) + 1} needed")
    return flat[i].astype(np.float32).astype(np.float64)


def bernstein(order: int, t: np.ndarray) -> np.ndarray:
    """(N, order) Bernstein basis of degree order - 1 at t."""
    n = order - 1
    t = np.asarray(t, np.float64)[:, None]
    i = np.arange(order)[None, :]
    coefficients = np.array([comb(n, j) for j in range(order)], np.float64)[None, :]
    return coefficients * t**i * (1.0 - t) ** (n - i)


def bernstein_derivative(order: int, t: np.ndarray) -> np.ndarray:
    """(N, order) d/dt of the Bernstein basis."""
    n = order - 1
    if n == 0:
        return np.zeros((len(np.atleast_1d(t)), 1))
    lower = bernstein(order - 1, t)  # degree n - 1
    out = np.zeros((lower.shape[0], order))
    out[:, 1:] += n * lower
    out[:, :-1] -= n * lower
    return out


class Evaluators:
    """The maps, the grids, and evaluation."""

    def __init__(self) -> None:
        self.maps: dict[int, Map] = {}
        for target, point in _INITIAL_POINT.items():
            self.maps[target] = Map((0.0, 1.0), (1,), np.array([point], np.float64))
            self.maps[target + _TO_MAP2] = Map((0.0, 1.0, 0.0, 1.0), (1, 1), np.array([[point]], np.float64))
        self.grid: dict[int, tuple] = dict(GRID_DEFAULTS)

    # -- defining maps and grids --------------------------------------------------------
    def map1(self, target: int, u1: float, u2: float, stride: int, order: int, points) -> None:
        if target not in MAP1_SIZES:
            raise GLError(GL_INVALID_ENUM, f"glMap1: not a 1D map target: {int(target):#x}")
        k = MAP1_SIZES[target]
        if u1 == u2:
            raise GLError(GL_INVALID_VALUE, "glMap1: u1 == u2")
        if stride < k:
            raise GLError(GL_INVALID_VALUE, f"glMap1: stride {stride} < {k} components")
        if not 1 <= order <= MAX_EVAL_ORDER:
            raise GLError(GL_INVALID_VALUE, f"glMap1: order {order} not in 1..{MAX_EVAL_ORDER}")
        pts = control_points(points, stride, order, k)
        self.maps[target] = Map((_f32(u1), _f32(u2)), (int(order),), pts)

    def map2(self, target: int, u1: float, u2: float, ustride: int, uorder: int,
             v1: float, v2: float, vstride: int, vorder: int, points) -> None:
        if target not in MAP2_SIZES:
            raise GLError(GL_INVALID_ENUM, f"glMap2: not a 2D map target: {int(target):#x}")
        k = MAP2_SIZES[target]
        if u1 == u2 or v1 == v2:
            raise GLError(GL_INVALID_VALUE, "glMap2: u1 == u2 or v1 == v2")
        if ustride < k or vstride < k:
            raise GLError(GL_INVALID_VALUE, f"glMap2: a stride is less than the {k} components")
        if not (1 <= uorder <= MAX_EVAL_ORDER and 1 <= vorder <= MAX_EVAL_ORDER):
            raise GLError(GL_INVALID_VALUE, f"glMap2: orders ({uorder}, {vorder}) not in 1..{MAX_EVAL_ORDER}")
        pts = control_points(points, ustride, uorder, k, vstride, vorder)
        self.maps[target] = Map((_f32(u1), _f32(u2), _f32(v1), _f32(v2)), (int(uorder), int(vorder)), pts)

    def map_grid1(self, n: int, u1: float, u2: float) -> None:
        if n <= 0:
            raise GLError(GL_INVALID_VALUE, f"glMapGrid1: {n} segments")
        self.grid[GL_MAP1_GRID_SEGMENTS] = (int(n),)
        self.grid[GL_MAP1_GRID_DOMAIN] = (_f32(u1), _f32(u2))

    def map_grid2(self, un: int, u1: float, u2: float, vn: int, v1: float, v2: float) -> None:
        if un <= 0 or vn <= 0:
            raise GLError(GL_INVALID_VALUE, f"glMapGrid2: ({un}, {vn}) segments")
        self.grid[GL_MAP2_GRID_SEGMENTS] = (int(un), int(vn))
        self.grid[GL_MAP2_GRID_DOMAIN] = (_f32(u1), _f32(u2), _f32(v1), _f32(v2))

    def get_map(self, target: int, query: int) -> tuple[float, ...]:
        """glGetMap: GL_COEFF (control points in order), GL_ORDER or GL_DOMAIN."""
        m = self.maps.get(target)
        if m is None or query not in (GL_COEFF, GL_ORDER, GL_DOMAIN):
            raise GLError(GL_INVALID_ENUM, f"glGetMap: target {int(target):#x}, query {int(query):#x}")
        if query == GL_COEFF:
            return tuple(float(v) for v in m.points.reshape(-1))
        if query == GL_ORDER:
            return tuple(float(v) for v in m.order)
        return m.domain

    def snapshot(self) -> dict:
        """What GL_EVAL_BIT saves besides the enables: the grids."""
        return copy.deepcopy(self.grid)

    def restore(self, grid: dict) -> None:
        self.grid = grid

    # -- grids ----------------------------------------------------------------------------
    def grid1(self, i: np.ndarray) -> np.ndarray:
        (n,), (u1, u2) = self.grid[GL_MAP1_GRID_SEGMENTS], self.grid[GL_MAP1_GRID_DOMAIN]
        return _grid_values(i, n, u1, u2)

    def grid2(self, i: np.ndarray, j: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        (nu, nv), (u1, u2, v1, v2) = self.grid[GL_MAP2_GRID_SEGMENTS], self.grid[GL_MAP2_GRID_DOMAIN]
        return _grid_values(i, nu, u1, u2), _grid_values(j, nv, v1, v2)

    # -- evaluation -------------------------------------------------------------------------
    def evaluate1(self, enabled, u: np.ndarray) -> dict[str, np.ndarray] | None:
        """The attributes the enabled 1D maps give at ``u`` ((N,) array): a dict with
        "position" (N, 4) and any of "normal", "color", "texcoord"; None without a vertex map."""
        u = np.asarray(u, np.float64).reshape(-1)
        vertex = next((t for t in (GL_MAP1_VERTEX_4, GL_MAP1_VERTEX_3) if enabled(t)), None)
        if vertex is None:
            return None

        def value(target: int) -> np.ndarray:
            m = self.maps[target]
            t = (u - m.domain[0]) / (m.domain[1] - m.domain[0])
            return bernstein(m.order[0], t) @ m.points

        out = {"position": _padded(value(vertex), (0.0, 0.0, 0.0, 1.0))}
        self._attributes(enabled, value, out, 0)
        return out

    def evaluate2(self, enabled, u: np.ndarray, v: np.ndarray, auto_normal: bool) -> dict[str, np.ndarray] | None:
        """The attributes the enabled 2D maps give at (u, v) (two (N,) arrays); see :meth:`evaluate1`."""
        u = np.asarray(u, np.float64).reshape(-1)
        v = np.asarray(v, np.float64).reshape(-1)
        vertex = next((t for t in (GL_MAP2_VERTEX_4, GL_MAP2_VERTEX_3) if enabled(t)), None)
        if vertex is None:
            return None

        def params(m: Map) -> tuple[np.ndarray, np.ndarray, float, float]:
            du, dv = m.domain[1] - m.domain[0], m.domain[3] - m.domain[2]
            return (u - m.domain[0]) / du, (v - m.domain[2]) / dv, du, dv

        def value(target: int) -> np.ndarray:
            m = self.maps[target]
            s, t, _, _ = params(m)
            bu, bv = bernstein(m.order[0], s), bernstein(m.order[1], t)
            return np.einsum("ni,nj,ijk->nk", bu, bv, m.points)

        p = value(vertex)
        out = {"position": _padded(p, (0.0, 0.0, 0.0, 1.0))}
        self._attributes(enabled, value, out, _TO_MAP2)
        if auto_normal:
            m = self.maps[vertex]
            s, t, du, dv = params(m)
            bu, bv = bernstein(m.order[0], s), bernstein(m.order[1], t)
            pu = np.einsum("ni,nj,ijk->nk", bernstein_derivative(m.order[0], s), bv, m.points) / du
            pv = np.einsum("ni,nj,ijk->nk", bu, bernstein_derivative(m.order[1], t), m.points) / dv
            if vertex == GL_MAP2_VERTEX_4:
                # d(x/w) = (dx w - x dw) / w^2: the w^2 does not change the direction
                w = p[:, 3:4]
                pu = pu[:, :3] * w - p[:, :3] * pu[:, 3:4]
                pv = pv[:, :3] * w - p[:, :3] * pv[:, 3:4]
            m_vec = np.cross(pu[:, :3], pv[:, :3])
            length = np.linalg.norm(m_vec, axis=1, keepdims=True)
            out["normal"] = np.where(length > 0.0, m_vec / np.where(length > 0.0, length, 1.0), m_vec)
        return out

    def _attributes(self, enabled, value, out: dict, offset: int) -> None:
        if enabled(GL_MAP1_NORMAL + offset):
            out["normal"] = value(GL_MAP1_NORMAL + offset)
        if enabled(GL_MAP1_COLOR_4 + offset):
            out["color"] = value(GL_MAP1_COLOR_4 + offset)
        texture = next((t + offset for t in _TEXTURE_MAPS_1 if enabled(t + offset)), None)
        if texture is not None:
            out["texcoord"] = _padded(value(texture), (0.0, 0.0, 0.0, 1.0))


def _grid_values(i: np.ndarray, n: int, a: float, b: float) -> np.ndarray:
    i = np.asarray(i, np.float64)
    return np.where(i == n, b, i * ((b - a) / n) + a)


def _padded(values: np.ndarray, pad: tuple[float, ...]) -> np.ndarray:
    out = np.tile(np.array(pad, np.float64), (len(values), 1))
    out[:, : values.shape[1]] = values
    return out


# -- evaluation into the vertex path (the tracker's glBegin/glEnd and draws) ----------------


def _vertex_rows(tracker, out: dict[str, np.ndarray]):
    """Position, normal, colour and texcoord arrays (float32) of evaluated vertices,
    the current value where no map gave one."""
    n = len(out["position"])
    v = tracker.vertices

    def rows(name: str, current) -> np.ndarray:
        values = out.get(name)
        if values is None:
            return np.tile(np.array(current, np.float32), (n, 1))
        return values.astype(np.float32)

    return (out["position"].astype(np.float32), rows("normal", v.normal), rows("color", v.color),
            rows("texcoord", v.texcoord))


def eval_coords(tracker, u, v=None) -> None:
    """glEvalCoord1/2 (and glEvalPoint): one vertex per (u[, v]) into the open glBegin
    primitive; outside glBegin/glEnd nothing happens, as for glVertex."""
    if not tracker.vertices.inside_begin_end:
        return
    e, enabled = tracker.evaluators, tracker.is_enabled
    out = e.evaluate1(enabled, u) if v is None else e.evaluate2(enabled, u, v, tracker.caps[GL_AUTO_NORMAL])
    if out is None:
        return
    for row in zip(*_vertex_rows(tracker, out)):
        tracker.vertices.add_vertex(*(tuple(float(c) for c in a) for a in row))


def eval_mesh1(tracker, mode: int, i1: int, i2: int) -> None:
    """glEvalMesh1(GL_POINT or GL_LINE, i1, i2): points or a line strip over the grid."""
    tracker.check_outside_begin_end("glEvalMesh1")
    if mode not in (GL_POINT, GL_LINE):
        raise GLError(GL_INVALID_ENUM, f"glEvalMesh1: mode {int(mode):#x}")
    i = np.arange(int(i1), int(i2) + 1)
    out = tracker.evaluators.evaluate1(tracker.is_enabled, tracker.evaluators.grid1(i))
    if out is None or len(i) == 0:
        return
    tracker.emit_vertices(GL_POINTS if mode == GL_POINT else GL_LINE_STRIP, *_vertex_rows(tracker, out))


def eval_mesh2(tracker, mode: int, i1: int, i2: int, j1: int, j2: int) -> None:
    """glEvalMesh2(GL_POINT, GL_LINE or GL_FILL, i1, i2, j1, j2) over the 2D grid."""
    tracker.check_outside_begin_end("glEvalMesh2")
    if mode not in (GL_POINT, GL_LINE, GL_FILL):
        raise GLError(GL_INVALID_ENUM, f"glEvalMesh2: mode {int(mode):#x}")
    e = tracker.evaluators
    i = np.arange(int(i1), int(i2) + 1)
    j = np.arange(int(j1), int(j2) + 1)
    if len(i) == 0 or len(j) == 0:
        return
    us, vs = e.grid2(i, j)

    def evaluate(uu: np.ndarray, vv: np.ndarray):
        out = e.evaluate2(tracker.is_enabled, uu, vv, tracker.caps[GL_AUTO_NORMAL])
        return None if out is None else _vertex_rows(tracker, out)

    if mode == GL_POINT:
        grid = evaluate(np.tile(us, len(vs)), np.repeat(vs, len(us)))
        if grid is not None:
            tracker.emit_vertices(GL_POINTS, *grid)
        return
    if mode == GL_LINE:
        rows = evaluate(np.tile(us, len(vs)), np.repeat(vs, len(us)))
        if rows is None:
            return
        for r in range(len(vs)):
            tracker.emit_vertices(GL_LINE_STRIP, *(a[r * len(us):(r + 1) * len(us)] for a in rows))
        by_column = [a.reshape(len(vs), len(us), -1).transpose(1, 0, 2) for a in rows]
        for c in range(len(us)):
            tracker.emit_vertices(GL_LINE_STRIP, *(a[c] for a in by_column))
        return
    if len(vs) < 2:
        return
    # one strip per grid row: (u_0, v_j), (u_0, v_j+1), (u_1, v_j), ...
    strip_mode = GL_QUAD_STRIP if tracker.render_state().shade_model == GL_FLAT else GL_TRIANGLE_STRIP
    grid = evaluate(np.tile(us, len(vs)), np.repeat(vs, len(us)))
    if grid is None:
        return
    grid = [a.reshape(len(vs), len(us), -1) for a in grid]
    for r in range(len(vs) - 1):
        strip = [np.stack([a[r], a[r + 1]], axis=1).reshape(2 * len(us), -1) for a in grid]
        tracker.emit_vertices(strip_mode, *strip)
