"""The GLU NURBS renderer: gluNewNurbsRenderer, gluNurbsProperty, gluBeginCurve/gluNurbsCurve,
gluBeginSurface/gluNurbsSurface, trimming (gluBeginTrim, gluPwlCurve, gluNurbsCurve of
GLU_MAP1_TRIM_2/3), gluNurbsCallback and the tessellator mode, with PyOpenGL's signatures
(``gluNurbsCurve(nurb, knots, control, type)``, ``gluNurbsSurface(nurb, sKnots, tKnots,
control, type)``, ``gluPwlCurve(nurb, data, type)``; the C forms with counts, strides and
orders work too).

Each curve or surface is cut into Bezier pieces (:mod:`glfixed.glu.nurbs_geometry`; all
the maps of one gluBeginSurface/gluEndSurface at the union of their breakpoints), and
each piece is drawn, as libGLU draws it, through GL's evaluators: inside
glPushAttrib(GL_EVAL_BIT), the piece's glMap1f/glMap2f, then ``glMapGrid1f(n, u0, u1)``
and ``glEvalMesh1(GL_LINE, 0, n)`` for a curve, ``glMapGrid2f(nu, u0, u1, nv, v1, v0)``
(v from top to bottom) and glEvalMesh2(GL_FILL) for the untrimmed cells of a patch.  So
GL_AUTO_NORMAL, lighting, texturing and display lists apply as to any evaluated
surface.  A trimmed patch's cells that the trimming loops cut are triangulated in the
parameter plane (the loops clipped to the cell, the region of positive winding, by
:mod:`glfixed.glu.triangulate`) and drawn with glEvalCoord2f.

Sampling (the number of steps of each piece), per GLU_SAMPLING_METHOD:

* ``GLU_DOMAIN_DISTANCE`` (U_STEP, V_STEP per unit of parameter): libGLU's counts,
  measured against Mesa's libGLU 9.0: a curve span of range r gets int(r / s) + 1 steps
  with s = r / (U_STEP r) (r when U_STEP r < 1), in float32; a surface patch
  max(1, int(U_STEP r)) steps across (and so for v).  Untrimmed, the feedback stream is
  libGLU's, value for value.
* ``GLU_PATH_LENGTH`` (the default, GLU_SAMPLING_TOLERANCE pixels, 50): with d the bound
  (order - 1) max |P_i+1 - P_i| on the speed of the piece in window pixels (control
  points through the sampling matrices, divided by w), a curve gets int(d / tol) + 1
  steps (libGLU's count for curves), a patch ceil(d / tol) steps along each parameter
  (libGLU samples surfaces adaptively, its boundary and interior differently: glfixed
  uses this uniform grid, and the tests compare pictures).
* ``GLU_PARAMETRIC_ERROR`` (GLU_PARAMETRIC_TOLERANCE pixels, 0.5): the chord error of a
  step h is at most h^2 M / 8 with M = p (p - 1) max |P_i+2 - 2 P_i+1 + P_i| (pixels), so
  ceil(1 / sqrt(8 tol / M)) steps.
* ``GLU_OBJECT_PATH_LENGTH``, ``GLU_OBJECT_PARAMETRIC_ERROR``: the same in object units.

The sampling matrices are GL's current modelview, projection and viewport
(GLU_AUTO_LOAD_MATRIX, the default) or those of gluLoadSamplingMatrices.  A trimming
NURBS curve's pieces are sampled with twice as many steps as the patch grid has cells
along their control polygon.  GLU_CULLING skips patches whose control points all lie
outside one clip plane.  GLU_DISPLAY_MODE: GLU_FILL; GLU_OUTLINE_POLYGON draws the same
tessellation as lines; GLU_OUTLINE_PATCH the boundary of each patch, or the trimming
loops of a trimmed surface.  GLU_NURBS_MODE GLU_NURBS_TESSELLATOR sends the vertices
(and normals, colours and texture coordinates where the surface has them, normals also
under GL_AUTO_NORMAL) to the GLU_NURBS_* callbacks instead of GL: triangle strips for
untrimmed cells, triangles for cut cells, line strips for curves.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.constants import (
    GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_DISPLAY_MODE, GLU_DOMAIN_DISTANCE, GLU_FILL, GLU_INVALID_ENUM,
    GLU_INVALID_VALUE, GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3, GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA, GLU_NURBS_COLOR,
    GLU_NURBS_COLOR_DATA, GLU_NURBS_END, GLU_NURBS_END_DATA, GLU_NURBS_ERROR, GLU_NURBS_MODE, GLU_NURBS_NORMAL,
    GLU_NURBS_NORMAL_DATA, GLU_NURBS_RENDERER, GLU_NURBS_TESSELLATOR, GLU_NURBS_TEXTURE_COORD,
    GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_VERTEX, GLU_NURBS_VERTEX_DATA, GLU_OBJECT_PARAMETRIC_ERROR,
    GLU_OBJECT_PATH_LENGTH, GLU_OUTLINE_PATCH, GLU_OUTLINE_POLYGON, GLU_PARAMETRIC_ERROR, GLU_PARAMETRIC_TOLERANCE,
    GLU_PATH_LENGTH, GLU_SAMPLING_METHOD, GLU_SAMPLING_TOLERANCE, GLU_TESS_WINDING_POSITIVE, GLU_U_STEP, GLU_V_STEP,
)
from glfixed import gl
from glfixed.errors import NoCurrentContextError
from glfixed.gl._current import tracker
from glfixed.glu import nurbs_geometry as geometry
from glfixed.glu import triangulate
from glfixed.glu.objects import check_first_arguments
from glfixed.tracker.evaluators import Evaluators, Map, bernstein
from glfixed.transforms import from_gl

__all__ = [
    "GLUnurbs", "GLUnurbsObj", "gluNewNurbsRenderer", "gluDeleteNurbsRenderer", "gluNurbsProperty",
    "gluGetNurbsProperty", "gluLoadSamplingMatrices", "gluNurbsCallback", "gluNurbsCallbackData",
    "gluNurbsCallbackDataEXT", "gluBeginCurve", "gluEndCurve", "gluNurbsCurve", "gluBeginSurface",
    "gluEndSurface", "gluNurbsSurface", "gluBeginTrim", "gluEndTrim", "gluPwlCurve",
]

#: libGLU's initial properties (measured: gluGetNurbsProperty of a new renderer)
DEFAULTS = {
    GLU_SAMPLING_TOLERANCE: 50.0, GLU_PARAMETRIC_TOLERANCE: 0.5, GLU_SAMPLING_METHOD: float(GLU_PATH_LENGTH),
    GLU_U_STEP: 100.0, GLU_V_STEP: 100.0, GLU_DISPLAY_MODE: float(GLU_FILL), GLU_CULLING: 0.0,
    GLU_AUTO_LOAD_MATRIX: 1.0, GLU_NURBS_MODE: float(GLU_NURBS_RENDERER),
}
_ENUM_VALUES = {
    GLU_SAMPLING_METHOD: (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE, GLU_OBJECT_PATH_LENGTH,
                          GLU_OBJECT_PARAMETRIC_ERROR),
    GLU_DISPLAY_MODE: (GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH),
    GLU_NURBS_MODE: (GLU_NURBS_RENDERER, GLU_NURBS_TESSELLATOR),
}
_CALLBACKS = (GLU_NURBS_ERROR, GLU_NURBS_BEGIN, GLU_NURBS_VERTEX, GLU_NURBS_NORMAL, GLU_NURBS_COLOR,
              GLU_NURBS_TEXTURE_COORD, GLU_NURBS_END, GLU_NURBS_BEGIN_DATA, GLU_NURBS_VERTEX_DATA,
              GLU_NURBS_NORMAL_DATA, GLU_NURBS_COLOR_DATA, GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_END_DATA)
_DATA_FORM = {GLU_NURBS_BEGIN: GLU_NURBS_BEGIN_DATA, GLU_NURBS_VERTEX: GLU_NURBS_VERTEX_DATA,
              GLU_NURBS_NORMAL: GLU_NURBS_NORMAL_DATA, GLU_NURBS_COLOR: GLU_NURBS_COLOR_DATA,
              GLU_NURBS_TEXTURE_COORD: GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_END: GLU_NURBS_END_DATA}
_CURVE_TYPES = {GL_MAP1_VERTEX_3: 3, GL_MAP1_VERTEX_4: 4, GL_MAP1_INDEX: 1, GL_MAP1_COLOR_4: 4, GL_MAP1_NORMAL: 3,
                GL_MAP1_TEXTURE_COORD_1: 1, GL_MAP1_TEXTURE_COORD_2: 2, GL_MAP1_TEXTURE_COORD_3: 3,
                GL_MAP1_TEXTURE_COORD_4: 4}
_SURFACE_TYPES = {target + (GL_MAP2_COLOR_4 - GL_MAP1_COLOR_4): k for target, k in _CURVE_TYPES.items()}
_TRIM_TYPES = {GLU_MAP1_TRIM_2: 2, GLU_MAP1_TRIM_3: 3}
MAX_STEPS = 1024


@dataclass
class _Spline:
    """One gluNurbsCurve or gluNurbsSurface: ``type``, knots, control points (n[, m], k), orders."""

    type: int
    knots: tuple[np.ndarray, ...]
    points: np.ndarray
    orders: tuple[int, ...]


@dataclass
class GLUnurbs:
    """A NURBS renderer: its properties, callbacks and what gluBegin*/gluEnd* collect."""

    properties: dict[int, float] = field(default_factory=lambda: dict(DEFAULTS))
    callbacks: dict[int, Callable | None] = field(default_factory=dict)
    user_data: Any = None
    state: str = ""  # "", "curve", "surface", "trim"
    splines: list[_Spline] = field(default_factory=list)
    trims: list[list[tuple[str, Any]]] = field(default_factory=list)
    sampling_matrices: tuple[np.ndarray, np.ndarray, tuple[int, int, int, int]] | None = None

    def call(self, which: int, *args) -> None:
        data_form = _DATA_FORM.get(which)
        if data_form is not None and self.callbacks.get(data_form) is not None:
            self.callbacks[data_form](*args, self.user_data)
        elif self.callbacks.get(which) is not None:
            self.callbacks[which](*args)

    def error(self, number: int) -> None:
        """libGLU's NURBS error ``number`` (1-37): GLU_NURBS_ERROR1 + number - 1."""
        self.call(GLU_NURBS_ERROR, 100250 + number)

    def mode(self, prop: int) -> int:
        return int(self.properties[prop])


GLUnurbsObj = GLUnurbs


def gluNewNurbsRenderer() -> GLUnurbs:
    """A NURBS renderer with libGLU's defaults (GLU_PATH_LENGTH sampling at 50 pixels, GLU_FILL)."""
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb: GLUnurbs) -> None:
    """Delete a NURBS renderer (nothing to free in Python)."""


def gluNurbsProperty(nurb: GLUnurbs, property: int, value: float) -> None:  # noqa: A002 (GLU's name)
    """Set a property (GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD, ...)."""
    if property not in DEFAULTS:
        nurb.call(GLU_NURBS_ERROR, GLU_INVALID_ENUM)
        return
    if property in _ENUM_VALUES and int(value) not in _ENUM_VALUES[property]:
        nurb.call(GLU_NURBS_ERROR, GLU_INVALID_VALUE)
        return
    if property in (GLU_SAMPLING_TOLERANCE, GLU_PARAMETRIC_TOLERANCE, GLU_U_STEP, GLU_V_STEP) and value <= 0:
        nurb.call(GLU_NURBS_ERROR, GLU_INVALID_VALUE)
        return
    if property in (GLU_CULLING, GLU_AUTO_LOAD_MATRIX):
        value = 1.0 if value else 0.0
    nurb.properties[int(property)] = float(value)


def gluGetNurbsProperty(nurb: GLUnurbs, property: int, value=None) -> float:  # noqa: A002
    """A property's value, as a float (PyOpenGL's form)."""
    if property not in nurb.properties:
        nurb.call(GLU_NURBS_ERROR, GLU_INVALID_ENUM)
        return 0.0
    return nurb.properties[int(property)]


def gluLoadSamplingMatrices(nurb: GLUnurbs, model, perspective, view) -> None:
    """The matrices sampling uses when GLU_AUTO_LOAD_MATRIX is false (GL's column-major 16
    values each, and the viewport)."""
    viewport = tuple(int(v) for v in np.asarray(view).reshape(-1)[:4])
    nurb.sampling_matrices = (from_gl(model), from_gl(perspective), viewport)  # type: ignore[assignment]


def gluNurbsCallback(nurb: GLUnurbs, which: int, CallBackFunc: Callable | None) -> None:  # noqa: N803 (GLU's name)
    """GLU_NURBS_ERROR (gets the error code), and the GLU_NURBS_TESSELLATOR mode's BEGIN,
    VERTEX, NORMAL, COLOR, TEXTURE_COORD, END callbacks (and their _DATA forms)."""
    if which not in _CALLBACKS:
        nurb.call(GLU_NURBS_ERROR, GLU_INVALID_ENUM)
        return
    nurb.callbacks[int(which)] = CallBackFunc


def gluNurbsCallbackData(nurb: GLUnurbs, userData: Any) -> None:  # noqa: N803
    """What the _DATA callbacks get as their last argument."""
    nurb.user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


# -- curves ---------------------------------------------------------------------------------


def gluBeginCurve(nurb: GLUnurbs) -> None:
    if nurb.state:
        nurb.error(6 if nurb.state == "curve" else 27)
        return
    nurb.state, nurb.splines = "curve", []


def _spline_args(args, dims: int):
    """(knots..., points, orders) from the PyOpenGL or the C form of the arguments."""
    if dims == 1:
        if len(args) == 2:  # knots, control (n, k)
            knots = np.asarray(args[0], np.float64).reshape(-1)
            points = np.asarray(args[1], np.float64)
            points = points.reshape(len(points), -1)
            return (knots,), points, (len(knots) - len(points),)
        count, knots, stride, control, order = args
        knots = np.asarray(knots, np.float64).reshape(-1)[: int(count)]
        order = int(order)
        flat = np.asarray(control, np.float64).reshape(-1)
        n = max(len(knots) - order, 0)
        points = np.array([flat[i * int(stride):i * int(stride) + int(stride)] for i in range(n)], np.float64)
        return (knots,), points.reshape(n, int(stride)), (order,)
    if len(args) == 3:
        sknots = np.asarray(args[0], np.float64).reshape(-1)
        tknots = np.asarray(args[1], np.float64).reshape(-1)
        points = np.asarray(args[2], np.float64)
        return (sknots, tknots), points, (len(sknots) - points.shape[0], len(tknots) - points.shape[1])
    scount, sknots, tcount, tknots, sstride, tstride, control, sorder, torder = args
    sknots = np.asarray(sknots, np.float64).reshape(-1)[: int(scount)]
    tknots = np.asarray(tknots, np.float64).reshape(-1)[: int(tcount)]
    ns, nt = max(len(sknots) - int(sorder), 0), max(len(tknots) - int(torder), 0)
    flat = np.asarray(control, np.float64).reshape(-1)
    k = min(int(sstride), int(tstride)) or 1
    points = np.array([[flat[i * int(sstride) + j * int(tstride):i * int(sstride) + j * int(tstride) + k]
                        for j in range(nt)] for i in range(ns)], np.float64).reshape(ns, nt, k)
    return (sknots, tknots), points, (int(sorder), int(torder))


def gluNurbsCurve(nurb: GLUnurbs, *args) -> None:
    """``gluNurbsCurve(nurb, knots, control, type)`` (control (n, k); order = len(knots) - n),
    or the C form ``(nurb, nknots, knots, stride, control, order, type)``.  Inside
    gluBeginTrim/gluEndTrim, a trimming curve of type GLU_MAP1_TRIM_2 or _3."""
    *spline_args, type_ = args
    knots, points, orders = _spline_args(spline_args, 1)
    error = geometry.validate(knots[0], len(points), orders[0])
    if error:
        nurb.error(error)
        return
    if nurb.state == "trim":
        if type_ not in _TRIM_TYPES:
            nurb.error(14)
            return
        nurb.trims[-1].append(("nurbs", _Spline(int(type_), knots, points[:, :_TRIM_TYPES[type_]], orders)))
        return
    if nurb.state != "curve":
        nurb.error(7 if not nurb.state else 8)
        return
    if type_ not in _CURVE_TYPES:
        nurb.error(35)
        return
    nurb.splines.append(_Spline(int(type_), knots, points[:, :_CURVE_TYPES[type_]], orders))


def gluEndCurve(nurb: GLUnurbs) -> None:
    if nurb.state != "curve":
        nurb.error(7)
        return
    splines, nurb.state, nurb.splines = nurb.splines, "", []
    vertex = [s for s in splines if s.type in (GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4)]
    if len(vertex) != 1:
        nurb.error(8)
        return
    _draw_curve(nurb, vertex[0], [s for s in splines if s is not vertex[0]])


# -- surfaces -------------------------------------------------------------------------------


def gluBeginSurface(nurb: GLUnurbs) -> None:
    if nurb.state:
        nurb.error(27 if nurb.state == "surface" else 6)
        return
    nurb.state, nurb.splines, nurb.trims = "surface", [], []


def gluNurbsSurface(nurb: GLUnurbs, *args) -> None:
    """``gluNurbsSurface(nurb, sKnots, tKnots, control, type)`` (control (ns, nt, k)), or the
    C form ``(nurb, sKnotCount, sKnots, tKnotCount, tKnots, sStride, tStride, control,
    sOrder, tOrder, type)``."""
    *spline_args, type_ = args
    knots, points, orders = _spline_args(spline_args, 2)
    if nurb.state != "surface":
        nurb.error(13)
        return
    if type_ not in _SURFACE_TYPES:
        nurb.error(35)
        return
    for axis in (0, 1):
        error = geometry.validate(knots[axis], points.shape[axis], orders[axis])
        if error:
            nurb.error(error)
            return
    nurb.splines.append(_Spline(int(type_), knots, points[..., :_SURFACE_TYPES[type_]], orders))


def gluBeginTrim(nurb: GLUnurbs) -> None:
    if nurb.state != "surface":
        nurb.error(15 if nurb.state != "trim" else 16)
        return
    nurb.state = "trim"
    nurb.trims.append([])


def gluPwlCurve(nurb: GLUnurbs, *args) -> None:
    """``gluPwlCurve(nurb, data, type)`` ((n, 2) or (n, 3) points of GLU_MAP1_TRIM_2/_3), or the
    C form ``(nurb, count, data, stride, type)``: a piecewise linear trimming curve."""
    *data_args, type_ = args
    if nurb.state != "trim":
        nurb.error(19)
        return
    if type_ not in _TRIM_TYPES:
        nurb.error(22)
        return
    k = _TRIM_TYPES[type_]
    if len(data_args) == 1:
        points = np.asarray(data_args[0], np.float64).reshape(-1, k)
    else:
        count, data, stride = data_args
        flat = np.asarray(data, np.float64).reshape(-1)
        points = np.stack([flat[i * int(stride):i * int(stride) + k] for i in range(int(count))])
    nurb.trims[-1].append(("pwl", points))


def gluEndTrim(nurb: GLUnurbs) -> None:
    if nurb.state != "trim":
        nurb.error(17)
        return
    nurb.state = "surface"


def gluEndSurface(nurb: GLUnurbs) -> None:
    if nurb.state != "surface":
        nurb.error(12 if nurb.state == "trim" else 13)
        if nurb.state == "trim":
            nurb.state = "surface"
        else:
            return
    splines, trims = nurb.splines, nurb.trims
    nurb.state, nurb.splines, nurb.trims = "", [], []
    vertex = [s for s in splines if s.type in (GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4)]
    if len(vertex) != 1:
        nurb.error(8)
        return
    _draw_surface(nurb, vertex[0], [s for s in splines if s is not vertex[0]], trims)


# -- sampling -------------------------------------------------------------------------------


def _matrices(nurb: GLUnurbs):
    if nurb.mode(GLU_AUTO_LOAD_MATRIX) or nurb.sampling_matrices is None:
        t = tracker()
        return t.matrices.modelview, t.matrices.projection, t.raster[GL_VIEWPORT]
    return nurb.sampling_matrices


def _homogeneous(points: np.ndarray) -> np.ndarray:
    """Control points (..., 3 or 4) as (..., 4)."""
    if points.shape[-1] == 4:
        return points
    out = np.ones(points.shape[:-1] + (4,))
    out[..., :3] = points
    return out


def _measure_space(nurb: GLUnurbs, points: np.ndarray) -> np.ndarray:
    """Control points where sampling measures them: window pixels, or object units."""
    h = _homogeneous(points)
    if nurb.mode(GLU_SAMPLING_METHOD) in (GLU_OBJECT_PATH_LENGTH, GLU_OBJECT_PARAMETRIC_ERROR):
        w = np.where(h[..., 3:4] == 0.0, 1.0, h[..., 3:4])
        return h[..., :3] / w
    modelview, projection, viewport = _matrices(nurb)
    clip = h @ (np.asarray(projection) @ np.asarray(modelview)).T
    w = np.where(clip[..., 3:4] == 0.0, 1.0, clip[..., 3:4])
    ndc = clip[..., :2] / w
    return np.stack([(ndc[..., 0] + 1.0) * 0.5 * viewport[2], (ndc[..., 1] + 1.0) * 0.5 * viewport[3]], axis=-1)


def _steps(nurb: GLUnurbs, points: np.ndarray, axis: int, span: float, curve: bool) -> int:
    """Steps across a Bezier piece along ``axis`` of its control ``points``."""
    method = nurb.mode(GLU_SAMPLING_METHOD)
    order = points.shape[axis]
    if method == GLU_DOMAIN_DISTANCE:
        f = np.float32
        rate = f(nurb.properties[GLU_U_STEP if axis == 0 else GLU_V_STEP])
        rng = f(span)
        if curve:
            most = rate * rng
            step = rng / most if most >= f(1.0) else rng
            return min(int(rng / step) + 1, MAX_STEPS)
        return min(max(1, int(rate * rng)), MAX_STEPS)
    measured = np.moveaxis(_measure_space(nurb, points), axis, 0)
    if method in (GLU_PATH_LENGTH, GLU_OBJECT_PATH_LENGTH):
        if order < 2:
            return 1
        d = (order - 1) * float(np.linalg.norm(np.diff(measured, axis=0), axis=-1).max())
        ratio = d / nurb.properties[GLU_SAMPLING_TOLERANCE]
        return min(int(ratio) + 1 if curve else max(1, math.ceil(ratio)), MAX_STEPS)
    if order < 3:
        return 1
    second = np.linalg.norm(np.diff(measured, n=2, axis=0), axis=-1).max()
    m = (order - 1) * (order - 2) * float(second)
    if m <= 0.0:
        return 1
    return min(max(1, math.ceil(1.0 / math.sqrt(8.0 * nurb.properties[GLU_PARAMETRIC_TOLERANCE] / m))), MAX_STEPS)


def _culled(nurb: GLUnurbs, points: np.ndarray) -> bool:
    if not nurb.mode(GLU_CULLING):
        return False
    modelview, projection, _ = _matrices(nurb)
    clip = _homogeneous(points).reshape(-1, 4) @ (np.asarray(projection) @ np.asarray(modelview)).T
    w = clip[:, 3]
    return any(bool(np.all(w + sign * clip[:, axis] < 0.0)) for axis in range(3) for sign in (1.0, -1.0))


# -- drawing ---------------------------------------------------------------------------------------


def _union_breaks(splines: list[_Spline], axis: int, lo: float, hi: float) -> np.ndarray:
    values = set()
    for s in splines:
        values.update(float(v) for v in geometry.breakpoints(s.knots[axis], s.points.shape[axis], s.orders[axis]))
    return np.array(sorted(v for v in values if lo <= v <= hi))


def _draw_curve(nurb: GLUnurbs, vertex: _Spline, others: list[_Spline]) -> None:
    lo, hi = geometry.breakpoints(vertex.knots[0], len(vertex.points), vertex.orders[0])[[0, -1]]
    breaks = _union_breaks([vertex, *others], 0, lo, hi)
    pieces = {id(s): geometry.bezier_pieces(s.knots[0], s.points, s.orders[0], breaks) for s in (vertex, *others)}
    tessellator = nurb.mode(GLU_NURBS_MODE) == GLU_NURBS_TESSELLATOR
    if not tessellator:
        gl.glPushAttrib(GL_EVAL_BIT)
        for s in (vertex, *others):
            gl.glEnable(s.type)
    for k, (u0, u1, points) in enumerate(pieces[id(vertex)]):
        if _culled(nurb, points):
            continue
        n = _steps(nurb, points, 0, u1 - u0, curve=True)
        if tessellator:
            _tessellate_curve(nurb, vertex, others, pieces, k, u0, u1, n)
            continue
        for s in (vertex, *others):
            gl.glMap1f(s.type, u0, u1, pieces[id(s)][k][2])
        gl.glMapGrid1f(n, u0, u1)
        gl.glEvalMesh1(GL_LINE, 0, n)
    if not tessellator:
        gl.glPopAttrib()


def _tessellate_curve(nurb, vertex, others, pieces, k, u0, u1, n) -> None:
    u = np.array([u0 + (u1 - u0) * i / n for i in range(n + 1)])
    t = (u - u0) / (u1 - u0)
    nurb.call(GLU_NURBS_BEGIN, GL_LINE_STRIP)
    values = {id(s): bernstein(len(pieces[id(s)][k][2]), t) @ pieces[id(s)][k][2] for s in (vertex, *others)}
    for i in range(len(u)):
        for s in others:
            _attribute_callback(nurb, s.type - GL_MAP1_COLOR_4 + GL_MAP2_COLOR_4, values[id(s)][i])
        nurb.call(GLU_NURBS_VERTEX, np.asarray(values[id(vertex)][i], np.float32))
    nurb.call(GLU_NURBS_END)


def _attribute_callback(nurb: GLUnurbs, map2_type: int, value: np.ndarray) -> None:
    value = np.asarray(value, np.float32)
    if map2_type == GL_MAP2_NORMAL:
        nurb.call(GLU_NURBS_NORMAL, value)
    elif map2_type == GL_MAP2_COLOR_4:
        nurb.call(GLU_NURBS_COLOR, value)
    elif map2_type in (GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3,
                       GL_MAP2_TEXTURE_COORD_4):
        nurb.call(GLU_NURBS_TEXTURE_COORD, value)


def _trim_loops(nurb: GLUnurbs, trims, density: float) -> list[np.ndarray]:
    """The trimming loops as closed polylines (m, 2) in the parameter plane."""
    loops = []
    for pieces in trims:
        points: list[np.ndarray] = []
        for kind, item in pieces:
            if kind == "pwl":
                pts = item
            else:
                pts = []
                for u0, u1, bez in geometry.bezier_pieces(item.knots[0], item.points, item.orders[0]):
                    plane = bez[:, :2] / (bez[:, 2:3] if bez.shape[1] == 3 else 1.0)
                    length = float(np.linalg.norm(np.diff(plane, axis=0), axis=1).sum())
                    n = max(2, min(MAX_STEPS, math.ceil(2.0 * length * density)))
                    values = bernstein(len(bez), np.linspace(0.0, 1.0, n + 1)) @ bez
                    pts.append(values)
                pts = np.concatenate(pts) if pts else np.zeros((0, item.points.shape[1]))
            pts = np.asarray(pts, np.float64)
            if pts.shape[1] == 3:
                pts = pts[:, :2] / pts[:, 2:3]
            points.append(pts[:, :2])
        if not points:
            continue
        loop = np.concatenate(points)
        keep = np.ones(len(loop), bool)
        keep[1:] = np.any(loop[1:] != loop[:-1], axis=1)
        loop = loop[keep]
        if len(loop) > 1 and np.all(loop[0] == loop[-1]):
            loop = loop[:-1]
        if len(loop) >= 3:
            loops.append(loop)
        else:
            nurb.error(18)
    return loops


@dataclass
class _Patch:
    s0: float
    s1: float
    t0: float
    t1: float
    nu: int
    nv: int
    maps: dict[int, np.ndarray]  # type -> Bezier points (sorder, torder, k)


def _draw_surface(nurb: GLUnurbs, vertex: _Spline, others: list[_Spline], trims) -> None:
    s_lo, s_hi = geometry.breakpoints(vertex.knots[0], vertex.points.shape[0], vertex.orders[0])[[0, -1]]
    t_lo, t_hi = geometry.breakpoints(vertex.knots[1], vertex.points.shape[1], vertex.orders[1])[[0, -1]]
    splines = [vertex, *others]
    sbreaks = _union_breaks(splines, 0, s_lo, s_hi)
    tbreaks = _union_breaks(splines, 1, t_lo, t_hi)
    all_patches = {id(s): geometry.surface_patches(s.knots[0], s.knots[1], s.points, s.orders[0], s.orders[1],
                                                   sbreaks, tbreaks) for s in splines}
    patches = []
    for key, (s0, s1, t0, t1, points) in sorted(all_patches[id(vertex)].items()):
        if _culled(nurb, points):
            continue
        nu = _steps(nurb, points, 0, s1 - s0, curve=False)
        nv = _steps(nurb, points, 1, t1 - t0, curve=False)
        maps = {s.type: all_patches[id(s)][key][4] for s in splines if key in all_patches[id(s)]}
        patches.append(_Patch(s0, s1, t0, t1, nu, nv, maps))
    if not patches:
        return
    density = max(max(p.nu / (p.s1 - p.s0), p.nv / (p.t1 - p.t0)) for p in patches)
    loops = _trim_loops(nurb, trims, density) if trims else None
    mode = nurb.mode(GLU_DISPLAY_MODE)
    tessellator = nurb.mode(GLU_NURBS_MODE) == GLU_NURBS_TESSELLATOR
    emit = _CallbackSurface(nurb) if tessellator else _GLSurface([s.type for s in splines])
    emit.start()
    for patch in patches:
        emit.patch(patch)
        if mode == GLU_OUTLINE_PATCH:
            _outline(emit, patch, loops)
            continue
        full, cut = _cells(patch, loops)
        emit.grid_runs(patch, full, lines=mode == GLU_OUTLINE_POLYGON)
        for triangles in cut:
            emit.triangles(triangles, lines=mode == GLU_OUTLINE_POLYGON)
    emit.stop()


def _cells(patch: _Patch, loops: list[np.ndarray] | None):
    """Grid cells (column i, row j, rows counted from the top, as glMapGrid2f(nu, s0, s1,
    nv, t1, t0) orders them) that are whole, and the triangles (m, 3, 2) of those the
    trimming loops cut."""
    nu, nv = patch.nu, patch.nv
    full = np.ones((nv, nu), bool)
    cut = []
    if loops is None:
        return full, cut
    us = np.array([patch.s0 + (patch.s1 - patch.s0) * i / nu for i in range(nu + 1)])
    us[-1] = patch.s1
    vs = np.array([patch.t1 - (patch.t1 - patch.t0) * j / nv for j in range(nv + 1)])
    vs[-1] = patch.t0
    a = np.concatenate(loops)
    b = np.concatenate([np.roll(loop, -1, axis=0) for loop in loops])
    for j in range(nv):
        for i in range(nu):
            box = (us[i], us[i + 1], vs[j + 1], vs[j])
            if not geometry.segments_cross_open_box(a, b, box):
                centre = (0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]))
                full[j, i] = geometry.winding_at(loops, centre) > 0
                continue
            full[j, i] = False
            clipped = [c for c in (geometry.clip_to_rectangle(loop, *box) for loop in loops) if len(c) >= 3]
            if not clipped:
                continue
            points = np.concatenate(clipped)
            contours, start = [], 0
            for c in clipped:
                contours.append(list(range(start, start + len(c))))
                start += len(c)
            found = triangulate.region(points, contours, GLU_TESS_WINDING_POSITIVE)
            tris = triangulate.triangulate(found.points, found.loops)
            if tris:
                cut.append(found.points[np.array(tris)])
    return full, cut


def _outline(emit, patch: _Patch, loops) -> None:
    if loops is None:
        s = np.linspace(patch.s0, patch.s1, patch.nu + 1)
        t = np.linspace(patch.t0, patch.t1, patch.nv + 1)
        border = np.concatenate([np.stack([s, np.full_like(s, patch.t0)], 1),
                                 np.stack([np.full_like(t, patch.s1), t], 1)[1:],
                                 np.stack([s[::-1], np.full_like(s, patch.t1)], 1)[1:],
                                 np.stack([np.full_like(t, patch.s0), t[::-1]], 1)[1:]])
        emit.line_loops([border[:-1]])
        return
    inside = [loop[(loop[:, 0] >= patch.s0) & (loop[:, 0] <= patch.s1) & (loop[:, 1] >= patch.t0)
                   & (loop[:, 1] <= patch.t1)] for loop in loops]
    emit.line_loops([loop for loop in inside if len(loop) >= 2])


class _GLSurface:
    """Draws through GL's evaluators, in a glPushAttrib(GL_EVAL_BIT) of its own."""

    def __init__(self, types: list[int]) -> None:
        self.gl, self.types = gl, types

    def start(self) -> None:
        gl = self.gl
        gl.glPushAttrib(GL_EVAL_BIT)
        for t in self.types:
            gl.glEnable(t)

    def stop(self) -> None:
        self.gl.glPopAttrib()

    def patch(self, p: _Patch) -> None:
        gl = self.gl
        for t, points in p.maps.items():
            gl.glMap2f(t, p.s0, p.s1, p.t0, p.t1, points)
        gl.glMapGrid2f(p.nu, p.s0, p.s1, p.nv, p.t1, p.t0)

    def grid_runs(self, p: _Patch, full: np.ndarray, lines: bool) -> None:
        gl = self.gl
        mode = gl.GL_LINE if lines else gl.GL_FILL
        if full.all():
            gl.glEvalMesh2(mode, 0, p.nu, 0, p.nv)
            return
        for j in range(p.nv):
            row = np.concatenate([[False], full[j], [False]])
            starts = np.nonzero(row[1:] & ~row[:-1])[0]
            ends = np.nonzero(~row[1:] & row[:-1])[0]
            for i1, i2 in zip(starts, ends):
                gl.glEvalMesh2(mode, int(i1), int(i2), j, j + 1)

    def triangles(self, tris: np.ndarray, lines: bool) -> None:
        gl = self.gl
        if lines:
            for tri in tris:
                gl.glBegin(gl.GL_LINE_LOOP)
                for u, v in tri:
                    gl.glEvalCoord2f(u, v)
                gl.glEnd()
            return
        gl.glBegin(gl.GL_TRIANGLES)
        for u, v in tris.reshape(-1, 2):
            gl.glEvalCoord2f(u, v)
        gl.glEnd()

    def line_loops(self, loops) -> None:
        gl = self.gl
        for loop in loops:
            gl.glBegin(gl.GL_LINE_LOOP)
            for u, v in loop:
                gl.glEvalCoord2f(u, v)
            gl.glEnd()


class _CallbackSurface:
    """GLU_NURBS_TESSELLATOR: the same pieces, evaluated here and sent to the callbacks."""

    def __init__(self, nurb: GLUnurbs) -> None:
        self.nurb = nurb
        try:
            self.auto_normal = bool(tracker().caps[GL_AUTO_NORMAL])
        except NoCurrentContextError:  # the tessellator mode needs no context
            self.auto_normal = False

    def start(self) -> None:
        pass

    def stop(self) -> None:
        pass

    def patch(self, p: _Patch) -> None:
        self.p = p
        self.evaluators = Evaluators()
        for t, points in p.maps.items():
            self.evaluators.maps[t] = Map((p.s0, p.s1, p.t0, p.t1), points.shape[:2], points)
        self.enabled = set(p.maps)

    def _emit(self, mode: int, u: np.ndarray, v: np.ndarray) -> None:
        out = self.evaluators.evaluate2(lambda t: t in self.enabled, u, v, self.auto_normal)
        if out is None:
            return
        nurb = self.nurb
        nurb.call(GLU_NURBS_BEGIN, mode)
        vertex_type = GL_MAP2_VERTEX_4 if GL_MAP2_VERTEX_4 in self.enabled else GL_MAP2_VERTEX_3
        for i in range(len(u)):
            if "normal" in out:
                nurb.call(GLU_NURBS_NORMAL, out["normal"][i].astype(np.float32))
            if "color" in out:
                nurb.call(GLU_NURBS_COLOR, out["color"][i].astype(np.float32))
            if "texcoord" in out:
                nurb.call(GLU_NURBS_TEXTURE_COORD, out["texcoord"][i].astype(np.float32))
            position = out["position"][i]
            nurb.call(GLU_NURBS_VERTEX, (position if vertex_type == GL_MAP2_VERTEX_4 else position[:3]).astype(np.float32))
        nurb.call(GLU_NURBS_END)

    def grid_runs(self, p: _Patch, full: np.ndarray, lines: bool) -> None:
        us = np.array([p.s0 + (p.s1 - p.s0) * i / p.nu for i in range(p.nu + 1)])
        us[-1] = p.s1
        vs = np.array([p.t1 - (p.t1 - p.t0) * j / p.nv for j in range(p.nv + 1)])
        vs[-1] = p.t0
        for j in range(p.nv):
            row = np.concatenate([[False], full[j], [False]])
            for i1, i2 in zip(np.nonzero(row[1:] & ~row[:-1])[0], np.nonzero(~row[1:] & row[:-1])[0]):
                u = np.repeat(us[i1:i2 + 1], 2)
                v = np.tile([vs[j], vs[j + 1]], i2 - i1 + 1)
                self._emit(GL_LINE_STRIP if lines else GL_TRIANGLE_STRIP, u, v)

    def triangles(self, tris: np.ndarray, lines: bool) -> None:
        if lines:
            for tri in tris:
                self._emit(GL_LINE_LOOP, tri[:, 0], tri[:, 1])
            return
        flat = tris.reshape(-1, 2)
        self._emit(GL_TRIANGLES, flat[:, 0], flat[:, 1])

    def line_loops(self, loops) -> None:
        for loop in loops:
            self._emit(GL_LINE_LOOP, loop[:, 0], loop[:, 1])


check_first_arguments(globals(), GLUnurbs, "gluNewNurbsRenderer")
