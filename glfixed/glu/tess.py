"""The GLU polygon tessellator: gluNewTess, gluTessCallback, gluTessProperty, gluTessNormal,
gluTessBeginPolygon ... gluTessEndPolygon and the GLU 1.1 names (gluBeginPolygon,
gluNextContour, gluEndPolygon), with PyOpenGL's signatures and libGLU's rules.

Contours are projected onto a plane as libGLU does: along the normal given by
gluTessNormal, else along a computed one (the direction of the largest component of
the polygon's area vector), whose sign is then chosen so that the polygon's area is
positive.  The winding rule picks the regions (GLU_TESS_WINDING_ODD by default);
:mod:`glfixed.glu.triangulate` finds their boundary and cuts it into triangles.

What the callbacks see:

* ``GLU_TESS_BOUNDARY_ONLY`` false: one ``GL_TRIANGLES`` primitive (BEGIN, VERTEX per
  corner, END) holding every triangle, counter-clockwise about the normal.  libGLU
  also uses fans and strips; triangles alone are allowed by the GLU specification
  and are what libGLU sends when an edge-flag callback is set.  With an edge-flag
  callback, EDGE_FLAG(GL_TRUE/GL_FALSE) comes before a vertex whenever the flag
  changes: true when the edge from that vertex to the next one is on the boundary.
* ``GLU_TESS_BOUNDARY_ONLY`` true: one ``GL_LINE_LOOP`` per boundary loop, outlines
  counter-clockwise and holes clockwise about the normal.
* COMBINE(coords, four vertex data, four weights) -> new data, where two edges cross
  (coordinates and weights as libGLU computes them) and where two vertices are at the
  same point (weights 0.5, 0.5, 0, 0; not needed then: the first one's data stays if
  there is no callback).  A crossing without a combine callback is the error
  GLU_TESS_NEED_COMBINE_CALLBACK and the polygon is not drawn.
* The _DATA forms get the polygon data of gluTessBeginPolygon as their last argument
  and win over the plain forms.  Calls out of order call ERROR with
  GLU_TESS_MISSING_BEGIN_POLYGON/_CONTOUR or _END_POLYGON/_CONTOUR and carry on as
  libGLU does.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from glfixed.constants import GL_FALSE, GL_LINE_LOOP, GL_TRIANGLES, GL_TRUE
from glfixed.constants import (
    GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, GLU_TESS_BOUNDARY_ONLY,
    GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA, GLU_TESS_COORD_TOO_LARGE, GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA,
    GLU_TESS_END, GLU_TESS_END_DATA, GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, GLU_TESS_MAX_COORD,
    GLU_TESS_MISSING_BEGIN_CONTOUR, GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_END_CONTOUR,
    GLU_TESS_MISSING_END_POLYGON, GLU_TESS_NEED_COMBINE_CALLBACK, GLU_TESS_TOLERANCE, GLU_TESS_VERTEX,
    GLU_TESS_VERTEX_DATA, GLU_TESS_WINDING_ABS_GEQ_TWO, GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_NONZERO,
    GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_RULE,
)
from glfixed.glu import triangulate
from glfixed.glu.objects import check_first_arguments

__all__ = [
    "GLUtesselator", "GLUtesselatorObj", "GLUtriangulatorObj", "gluNewTess", "gluDeleteTess", "gluTessCallback",
    "gluTessProperty", "gluGetTessProperty", "gluTessNormal", "gluTessBeginPolygon", "gluTessBeginContour",
    "gluTessVertex", "gluTessEndContour", "gluTessEndPolygon", "gluBeginPolygon", "gluNextContour",
    "gluEndPolygon",
]

_WINDING_RULES = (GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                  GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO)
#: callback slots; the GLU 1.1 names GLU_BEGIN ... share the values of GLU_TESS_BEGIN ...
_CALLBACKS = (GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, GLU_TESS_END,
              GLU_TESS_END_DATA, GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA,
              GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA)
_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2


class GLUtesselator:
    """One tessellator object: its properties, callbacks and the polygon being given."""

    def __init__(self) -> None:
        self.callbacks: dict[int, Callable | None] = {}
        self.winding_rule = GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.tolerance = 0.0
        self.normal = (0.0, 0.0, 0.0)
        self.state = _DORMANT
        self.polygon_data: Any = None
        self.contours: list[list[tuple[tuple[float, float, float], Any]]] = []

    # -- callbacks -----------------------------------------------------------------------
    def _call(self, which: int, *args) -> Any:
        data_form = self.callbacks.get(which + _DATA_OFFSET.get(which, 0)) if which in _DATA_OFFSET else None
        if data_form is not None:
            return data_form(*args, self.polygon_data)
        plain = self.callbacks.get(which)
        if plain is not None:
            return plain(*args)
        return None

    def has(self, which: int) -> bool:
        return self.callbacks.get(which) is not None or self.callbacks.get(which + _DATA_OFFSET[which]) is not None

    def error(self, code: int) -> None:
        self._call(GLU_TESS_ERROR, code)

    # -- the state machine (libGLU's GotoState) ------------------------------------------------
    def goto(self, state: int) -> None:
        while self.state != state:
            if self.state < state:
                if self.state == _DORMANT:
                    self.error(GLU_TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon(None)
                else:
                    self.error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            elif self.state == _IN_CONTOUR:
                self.error(GLU_TESS_MISSING_END_CONTOUR)
                self.end_contour()
            else:
                self.error(GLU_TESS_MISSING_END_POLYGON)
                self.state, self.contours = _DORMANT, []

    def begin_polygon(self, data: Any) -> None:
        self.goto(_DORMANT)
        self.state, self.polygon_data, self.contours = _IN_POLYGON, data, []

    def begin_contour(self) -> None:
        self.goto(_IN_POLYGON)
        self.state = _IN_CONTOUR
        self.contours.append([])

    def vertex(self, location, data: Any) -> None:
        self.goto(_IN_CONTOUR)
        coords = tuple(float(c) for c in np.asarray(location, np.float64).reshape(-1)[:3])
        if len(coords) < 3:
            coords = coords + (0.0,) * (3 - len(coords))
        if any(abs(c) > GLU_TESS_MAX_COORD for c in coords):
            self.error(GLU_TESS_COORD_TOO_LARGE)
            coords = tuple(min(max(c, -GLU_TESS_MAX_COORD), GLU_TESS_MAX_COORD) for c in coords)
        self.contours[-1].append((coords, data))

    def end_contour(self) -> None:
        self.goto(_IN_CONTOUR)
        self.state = _IN_POLYGON

    def end_polygon(self) -> None:
        self.goto(_IN_POLYGON)
        self.state = _DORMANT
        contours, self.contours = [c for c in self.contours if c], []
        if contours:
            _tessellate(self, contours)


_DATA_OFFSET = {GLU_TESS_BEGIN: 6, GLU_TESS_VERTEX: 6, GLU_TESS_END: 6, GLU_TESS_ERROR: 6, GLU_TESS_EDGE_FLAG: 6,
                GLU_TESS_COMBINE: 6}

GLUtesselatorObj = GLUtriangulatorObj = GLUtesselator


def _projection(tess: GLUtesselator, coords: np.ndarray) -> tuple[np.ndarray, bool]:
    """(n, 2) plane coordinates, as libGLU's __gl_projectPolygon makes them, and whether
    the normal was computed."""
    normal = np.asarray(tess.normal, np.float64)
    computed = not normal.any()
    if computed:
        normal = _computed_normal(coords)
    i = int(np.argmax(np.abs(normal)))
    s_axis, t_axis = (i + 1) % 3, (i + 2) % 3
    st = np.stack([coords[:, s_axis], coords[:, t_axis] * (1.0 if normal[i] > 0 else -1.0)], axis=1)
    return st, computed


def _computed_normal(coords: np.ndarray) -> np.ndarray:
    """libGLU's ComputeNormal: from the two vertices farthest apart along the axis of
    largest extent, the third vertex making the largest triangle with them."""
    lo, hi = coords.argmin(axis=0), coords.argmax(axis=0)
    extent = coords[hi, range(3)] - coords[lo, range(3)]
    axis = int(np.argmax(extent))
    if extent[axis] <= 0.0:
        return np.array([0.0, 0.0, 1.0])
    v1, v2 = coords[lo[axis]], coords[hi[axis]]
    d1 = v1 - v2
    crosses = np.cross(d1[None, :], coords - v2[None, :])
    area2 = (crosses**2).sum(axis=1)
    best = int(np.argmax(area2))
    if area2[best] <= 0.0:
        normal = np.zeros(3)
        normal[int(np.argmin(np.abs(d1)))] = 1.0  # all points on a line: any normal
        return normal
    return crosses[best]


def _tessellate(tess: GLUtesselator, contours) -> None:
    coords = np.array([c for contour in contours for c, _ in contour], np.float64)
    data: list[Any] = [d for contour in contours for _, d in contour]
    st, computed = _projection(tess, coords)
    if computed:
        # libGLU's CheckOrientation: a computed normal points so that the area is positive
        area, start = 0.0, 0
        for contour in contours:
            ids = list(range(start, start + len(contour)))
            area += triangulate.loop_area(st, ids) if len(ids) >= 3 else 0.0
            start += len(contour)
        if area < 0.0:
            st[:, 1] = -st[:, 1]
    index_contours, start = [], 0
    for contour in contours:
        index_contours.append(list(range(start, start + len(contour))))
        start += len(contour)
    found = triangulate.region(st, index_contours, tess.winding_rule)
    # vertices at one point: combine them (not needed: without a callback the first stays)
    vertex_data = list(data)
    all_coords = [tuple(c) for c in coords]
    if tess.has(GLU_TESS_COMBINE):
        for i, rep in enumerate(found.merged):
            if rep != i:
                new = tess._call(GLU_TESS_COMBINE, list(all_coords[rep]), [vertex_data[rep], data[i], None, None],
                                 [0.5, 0.5, 0.0, 0.0])
                if new is not None:
                    vertex_data[rep] = new
    for isect in found.intersections:
        weights = isect.weights
        point = tuple(float(sum(w * coords[s][k] for w, s in zip(weights, isect.sources))) for k in range(3))
        all_coords.append(point)
        if not tess.has(GLU_TESS_COMBINE):
            tess.error(GLU_TESS_NEED_COMBINE_CALLBACK)
            return
        vertex_data.append(tess._call(GLU_TESS_COMBINE, list(point), [vertex_data[s] for s in isect.sources],
                                      list(weights)))
    if tess.boundary_only:
        for loop in found.loops:
            tess._call(GLU_TESS_BEGIN, GL_LINE_LOOP)
            for v in loop:
                tess._call(GLU_TESS_VERTEX, vertex_data[v])
            tess._call(GLU_TESS_END)
        return
    triangles = triangulate.triangulate(found.points, found.loops)
    if not triangles:
        return
    flags = tess.has(GLU_TESS_EDGE_FLAG)
    tess._call(GLU_TESS_BEGIN, GL_TRIANGLES)
    flag_state = None
    for tri in triangles:
        for k in range(3):
            v = tri[k]
            if flags:
                on_boundary = (v, tri[(k + 1) % 3]) in found.boundary
                if on_boundary != flag_state:
                    flag_state = on_boundary
                    tess._call(GLU_TESS_EDGE_FLAG, GL_TRUE if on_boundary else GL_FALSE)
            tess._call(GLU_TESS_VERTEX, vertex_data[v])
    tess._call(GLU_TESS_END)


# -- the API -----------------------------------------------------------------------------------


def gluNewTess() -> GLUtesselator:
    """A tessellator: winding rule GLU_TESS_WINDING_ODD, no callbacks, normal (0, 0, 0)."""
    return GLUtesselator()


def gluDeleteTess(tess: GLUtesselator) -> None:
    """Delete a tessellator (nothing to free in Python)."""


def gluTessCallback(tess: GLUtesselator, which: int, function: Callable | None) -> None:
    """Set (or, with None, clear) callback ``which`` (GLU_TESS_BEGIN ... GLU_TESS_COMBINE_DATA)."""
    if which not in _CALLBACKS:
        tess.error(GLU_INVALID_ENUM)
        return
    if function is not None and not callable(function):
        raise TypeError(f"gluTessCallback: {function!r} is not callable")
    tess.callbacks[int(which)] = function


def gluTessProperty(tess: GLUtesselator, which: int, value: float) -> None:
    """GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY or GLU_TESS_TOLERANCE (in [0, 1];
    glfixed, like libGLU, merges only vertices at exactly the same point)."""
    if which == GLU_TESS_WINDING_RULE:
        if int(value) != value or int(value) not in _WINDING_RULES:
            tess.error(GLU_INVALID_VALUE)
            return
        tess.winding_rule = int(value)
    elif which == GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = bool(value)
    elif which == GLU_TESS_TOLERANCE:
        if not 0.0 <= float(value) <= 1.0:
            tess.error(GLU_INVALID_VALUE)
            return
        tess.tolerance = float(value)
    else:
        tess.error(GLU_INVALID_ENUM)


def gluGetTessProperty(tess: GLUtesselator, which: int, data=None) -> float:
    """A property's value (a float, as PyOpenGL returns it)."""
    values = {GLU_TESS_WINDING_RULE: float(tess.winding_rule), GLU_TESS_BOUNDARY_ONLY: float(tess.boundary_only),
              GLU_TESS_TOLERANCE: tess.tolerance}
    if which not in values:
        tess.error(GLU_INVALID_ENUM)
        return 0.0
    return values[which]


def gluTessNormal(tess: GLUtesselator, valueX: float, valueY: float, valueZ: float) -> None:
    """The plane's normal; (0, 0, 0) (the default) computes one from the polygon."""
    tess.normal = (float(valueX), float(valueY), float(valueZ))


def gluTessBeginPolygon(tess: GLUtesselator, data: Any = None) -> None:
    """Start a polygon; ``data`` goes to the _DATA callbacks."""
    tess.begin_polygon(data)


def gluTessBeginContour(tess: GLUtesselator) -> None:
    tess.begin_contour()


def gluTessVertex(tess: GLUtesselator, location, data: Any = None) -> None:
    """A vertex at ``location`` (x, y, z); ``data`` is what the vertex callback gets."""
    tess.vertex(location, data)


def gluTessEndContour(tess: GLUtesselator) -> None:
    tess.end_contour()


def gluTessEndPolygon(tess: GLUtesselator) -> None:
    """Tessellate the polygon given since gluTessBeginPolygon; the callbacks run now."""
    tess.end_polygon()


def gluBeginPolygon(tess: GLUtesselator) -> None:
    """GLU 1.1: gluTessBeginPolygon(tess, None) and the first contour."""
    gluTessBeginPolygon(tess, None)
    gluTessBeginContour(tess)


def gluNextContour(tess: GLUtesselator, type: int) -> None:  # noqa: A002 (GLU's name)
    """GLU 1.1: end a contour and start the next (its ``type`` GLU_CW, GLU_CCW,
    GLU_INTERIOR, GLU_EXTERIOR or GLU_UNKNOWN is a hint GLU 1.2 and later ignore)."""
    gluTessEndContour(tess)
    gluTessBeginContour(tess)


def gluEndPolygon(tess: GLUtesselator) -> None:
    """GLU 1.1: the last contour and the polygon end."""
    gluTessEndContour(tess)
    gluTessEndPolygon(tess)



check_first_arguments(globals(), GLUtesselator, "gluNewTess")
