"""Evaluators: glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalMesh1/2, glEvalPoint1/2, glGetMap.

``glMap1f(target, u1, u2, points)`` and ``glMap2f(target, u1, u2, v1, v2, points)``
take PyOpenGL's forms, the orders and strides from the shape of ``points``
((order, k) and (uorder, vorder, k)); the C forms with explicit strides and orders
(``glMap1f(target, u1, u2, stride, order, points)``, ten arguments for glMap2f) work
too.  A display list keeps the control points given at compile time.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import gl_command, outside_begin_end, tracker
from glfixed.tracker import evaluators

__all__ = [
    "glMap1f", "glMap1d", "glMap2f", "glMap2d", "glMapGrid1f", "glMapGrid1d", "glMapGrid2f", "glMapGrid2d",
    "glEvalCoord1f", "glEvalCoord1d", "glEvalCoord1fv", "glEvalCoord1dv",
    "glEvalCoord2f", "glEvalCoord2d", "glEvalCoord2fv", "glEvalCoord2dv",
    "glEvalMesh1", "glEvalMesh2", "glEvalPoint1", "glEvalPoint2",
    "glGetMapfv", "glGetMapdv", "glGetMapiv",
]


@outside_begin_end
def _map1(target: int, u1: float, u2: float, stride: int, order: int, points: np.ndarray) -> None:
    tracker().evaluators.map1(int(target), float(u1), float(u2), int(stride), int(order), points)


@outside_begin_end
def _map2(target: int, u1: float, u2: float, ustride: int, uorder: int, v1: float, v2: float,
          vstride: int, vorder: int, points: np.ndarray) -> None:
    tracker().evaluators.map2(int(target), float(u1), float(u2), int(ustride), int(uorder),
                              float(v1), float(v2), int(vstride), int(vorder), points)


def _copy(points) -> np.ndarray:
    # a copy: the map (and a display list compiling it) keeps the values of the call
    return np.array(points, dtype=np.float64, copy=True)


def glMap1f(target: int, u1: float, u2: float, *args) -> None:
    """Define a 1D map: ``points`` (order, k), or the C form ``stride, order, points``."""
    if len(args) == 1:
        points = _copy(args[0])
        if points.ndim != 2:
            return _error(GL_INVALID_VALUE, "glMap1: points must be (order, components)")
        order, stride = points.shape
        return _map1(target, u1, u2, stride, order, points)
    stride, order, points = args
    return _map1(target, u1, u2, stride, order, _copy(points))


def glMap2f(target: int, u1: float, u2: float, *args) -> None:
    """Define a 2D map: ``v1, v2, points`` (uorder, vorder, k), or the C form
    ``ustride, uorder, v1, v2, vstride, vorder, points``."""
    if len(args) == 3:
        v1, v2, points = args
        points = _copy(points)
        if points.ndim != 3:
            return _error(GL_INVALID_VALUE, "glMap2: points must be (uorder, vorder, components)")
        uorder, vorder, k = points.shape
        return _map2(target, u1, u2, k * vorder, uorder, v1, v2, k, vorder, points)
    ustride, uorder, v1, v2, vstride, vorder, points = args
    return _map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, _copy(points))


glMap1d, glMap2d = glMap1f, glMap2f


def _error(code: int, message: str) -> None:
    t = tracker()
    if t.lists.compiling is None or t.lists.execute:
        t.record_error(GLError(code, message))


@outside_begin_end
def glMapGrid1f(un: int, u1: float, u2: float) -> None:
    """The grid of glEvalMesh1/glEvalPoint1: ``un`` steps from u1 to u2."""
    tracker().evaluators.map_grid1(int(un), float(u1), float(u2))


@outside_begin_end
def glMapGrid2f(un: int, u1: float, u2: float, vn: int, v1: float, v2: float) -> None:
    """The grid of glEvalMesh2/glEvalPoint2."""
    tracker().evaluators.map_grid2(int(un), float(u1), float(u2), int(vn), float(v1), float(v2))


glMapGrid1d, glMapGrid2d = glMapGrid1f, glMapGrid2f


@gl_command
def glEvalCoord1f(u: float) -> None:
    """Evaluate the enabled 1D maps at u: a vertex (inside glBegin/glEnd)."""
    t = tracker()
    evaluators.eval_coords(t, np.array([float(u)]))


@gl_command
def glEvalCoord2f(u: float, v: float) -> None:
    """Evaluate the enabled 2D maps at (u, v): a vertex (inside glBegin/glEnd)."""
    evaluators.eval_coords(tracker(), np.array([float(u)]), np.array([float(v)]))


def glEvalCoord1fv(u) -> None:
    glEvalCoord1f(*np.asarray(u, np.float64).reshape(-1)[:1])


def glEvalCoord2fv(uv) -> None:
    glEvalCoord2f(*np.asarray(uv, np.float64).reshape(-1)[:2])


glEvalCoord1d, glEvalCoord2d, glEvalCoord1dv, glEvalCoord2dv = glEvalCoord1f, glEvalCoord2f, glEvalCoord1fv, glEvalCoord2fv


@gl_command
def glEvalPoint1(i: int) -> None:
    """glEvalCoord1 at grid point ``i`` of glMapGrid1."""
    t = tracker()
    evaluators.eval_coords(t, t.evaluators.grid1(np.array([int(i)])))


@gl_command
def glEvalPoint2(i: int, j: int) -> None:
    """glEvalCoord2 at grid point (i, j) of glMapGrid2."""
    t = tracker()
    u, v = t.evaluators.grid2(np.array([int(i)]), np.array([int(j)]))
    evaluators.eval_coords(t, u, v)


@gl_command
def glEvalMesh1(mode: int, i1: int, i2: int) -> None:
    """Points (GL_POINT) or a line strip (GL_LINE) through grid points i1..i2."""
    evaluators.eval_mesh1(tracker(), int(mode), i1, i2)


@gl_command
def glEvalMesh2(mode: int, i1: int, i2: int, j1: int, j2: int) -> None:
    """The grid (i1..i2) x (j1..j2) as points, lines or filled strips."""
    evaluators.eval_mesh2(tracker(), int(mode), i1, i2, j1, j2)


def _get_map(dtype, name: str):
    def get(target: int, query: int, v=None):
        values = np.array(tracker().evaluators.get_map(int(target), int(query)), np.float64)
        if dtype == np.int32:
            values = np.floor(values + 0.5)  # GL rounds to the nearest integer
        result = values.astype(dtype)
        if v is not None:
            np.asarray(v).reshape(-1)[: len(result)] = result
            return v
        return result

    get.__name__ = get.__qualname__ = name
    get.__doc__ = f"{name}(target, query[, v]): GL_COEFF, GL_ORDER or GL_DOMAIN of a map (fills ``v`` if given)."
    return outside_begin_end(get)


glGetMapfv = _get_map(np.float32, "glGetMapfv")
glGetMapdv = _get_map(np.float64, "glGetMapdv")
glGetMapiv = _get_map(np.int32, "glGetMapiv")
