"""GLU 1.3 quadrics and matrix helpers, PyOpenGL-compatible names and signatures.

Quadrics are tessellated by :mod:`glfixed.shapes` exactly as SGI/Mesa libGLU 9.0
does and drawn through the current tracker; the matrix helpers multiply the
current matrix the way libGLU's ``project.c`` builds them.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

GLU_FALSE = 0
GLU_TRUE = 1

GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902
GLU_INVALID_OPERATION = 100904
GLU_ERROR = 100103

GLU_POINT = 100010
GLU_LINE = 100011
GLU_FILL = 100012
GLU_SILHOUETTE = 100013

GLU_SMOOTH = 100000
GLU_FLAT = 100001
GLU_NONE = 100002

GLU_OUTSIDE = 100020
GLU_INSIDE = 100021

__all__ = [
    "GLU_FALSE", "GLU_TRUE", "GLU_INVALID_ENUM", "GLU_INVALID_VALUE",
    "GLU_OUT_OF_MEMORY", "GLU_INVALID_OPERATION", "GLU_ERROR",
    "GLU_POINT", "GLU_LINE", "GLU_FILL", "GLU_SILHOUETTE",
    "GLU_SMOOTH", "GLU_FLAT", "GLU_NONE", "GLU_OUTSIDE", "GLU_INSIDE",
    "GLUquadric", "gluNewQuadric", "gluDeleteQuadric", "gluQuadricCallback",
    "gluQuadricNormals", "gluQuadricOrientation", "gluQuadricTexture",
    "gluQuadricDrawStyle", "gluSphere", "gluCylinder", "gluDisk",
    "gluPartialDisk", "gluLookAt", "gluPerspective", "gluOrtho2D",
    "gluBuild1DMipmaps", "gluBuild2DMipmaps",
]


class GLUquadric:
    """The state of one quadric object (libGLU's defaults)."""

    def __init__(self) -> None:
        self.normals: int = GLU_SMOOTH
        self.texture: bool = False
        self.orientation: int = GLU_OUTSIDE
        self.draw_style: int = GLU_FILL
        self.error_callback: Callable[[int], None] | None = None

    def _error(self, which: int) -> None:
        if self.error_callback is not None:
            self.error_callback(which)


GLUquadricObj = GLUquadric


def gluNewQuadric() -> GLUquadric:
    """Create a quadric: smooth normals, outside, fill, no texture coordinates."""
    return GLUquadric()


def _quadric(quad, command: str) -> GLUquadric:
    """``quad`` itself, or TypeError: libGLU would dereference whatever it was given."""
    if not isinstance(quad, GLUquadric):
        raise TypeError(f"{command}: the first argument must be a quadric from gluNewQuadric(), not {type(quad).__name__}")
    return quad


def gluDeleteQuadric(quad: GLUquadric) -> None:
    """Delete a quadric (nothing to free in Python)."""


def gluQuadricCallback(quad: GLUquadric, which: int, fn: Callable[[int], None] | None) -> None:
    """Set the GLU_ERROR callback, called with the GLU error code."""
    _quadric(quad, "gluQuadricCallback")
    if which != GLU_ERROR:
        quad._error(GLU_INVALID_ENUM)
        return
    quad.error_callback = fn


def gluQuadricNormals(quad: GLUquadric, normals: int) -> None:
    """GLU_SMOOTH, GLU_FLAT or GLU_NONE."""
    _quadric(quad, "gluQuadricNormals")
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.normals = int(normals)


def gluQuadricTexture(quad: GLUquadric, texture: bool) -> None:
    """Generate texture coordinates or not."""
    _quadric(quad, "gluQuadricTexture")
    quad.texture = bool(texture)


def gluQuadricOrientation(quad: GLUquadric, orientation: int) -> None:
    """GLU_OUTSIDE or GLU_INSIDE."""
    _quadric(quad, "gluQuadricOrientation")
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricDrawStyle(quad: GLUquadric, draw_style: int) -> None:
    """GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT."""
    _quadric(quad, "gluQuadricDrawStyle")
    if draw_style not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.draw_style = int(draw_style)


def _tracker():
    from glfixed.gl._current import tracker

    return tracker()


def _draw(quad: GLUquadric, build: Callable[..., list]) -> None:
    """Tessellate with the quadric's state and the current normal, then draw."""
    from glfixed.errors import GLError

    t = _tracker()
    _quadric(quad, "a GLU quadric")
    try:
        prims = build(
            normals=quad.normals,
            orientation=quad.orientation,
            texture=quad.texture,
            draw_style=quad.draw_style,
            current_normal=tuple(t.current_normal),
        )
    except ValueError:
        quad._error(GLU_INVALID_VALUE)
        return
    if t.lists.intercept(t.draw_primitives, (prims,)):  # compiled with this tessellation
        return
    try:
        t.draw_primitives(prims)
    except GLError as error:  # e.g. called between glBegin and glEnd
        t.record_error(error)


def _multiply(*matrices: np.ndarray) -> None:
    """Post-multiply the current matrix, with GL's error rule between glBegin/glEnd."""
    from glfixed.errors import GLError

    t = _tracker()
    if t.lists.intercept(_multiply, matrices):
        return
    try:
        t.check_outside_begin_end("glMultMatrix")
        for m in matrices:
            t.matrices.multiply(m)
    except GLError as error:
        t.record_error(error)


def gluSphere(quad: GLUquadric, radius: float, slices: int, stacks: int) -> None:
    """A sphere around the z axis, centred at the origin."""
    from glfixed import shapes

    _draw(quad, lambda **kw: shapes.sphere(radius, slices, stacks, **kw))


def gluCylinder(quad: GLUquadric, base: float, top: float, height: float,
                slices: int, stacks: int) -> None:
    """A (truncated) cone along +z from z=0 (radius base) to z=height (radius top)."""
    from glfixed import shapes

    _draw(quad, lambda **kw: shapes.cylinder(base, top, height, slices, stacks, **kw))


def gluDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int) -> None:
    """A disk in the z=0 plane."""
    from glfixed import shapes

    _draw(quad, lambda **kw: shapes.disk(inner, outer, slices, loops, **kw))


def gluPartialDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int,
                   start: float, sweep: float) -> None:
    """A disk sector; angles in degrees, clockwise from +y (libGLU's convention)."""
    from glfixed import shapes

    _draw(quad, lambda **kw: shapes.partial_disk(inner, outer, slices, loops, start, sweep, **kw))


# -- matrices -----------------------------------------------------------------


def _f32(x: float) -> float:
    return float(np.float32(x))


def _normalize_f(v: list[float]) -> None:
    # libGLU's normalize() on float[3]: float squares, sqrt in double, stored in float
    r = _f32(math.sqrt(_f32(_f32(_f32(v[0] * v[0]) + _f32(v[1] * v[1])) + _f32(v[2] * v[2]))))
    if r == 0.0:
        return
    for i in range(3):
        v[i] = _f32(v[i] / r)


def _cross_f(a: list[float], b: list[float]) -> list[float]:
    return [
        _f32(_f32(a[1] * b[2]) - _f32(a[2] * b[1])),
        _f32(_f32(a[2] * b[0]) - _f32(a[0] * b[2])),
        _f32(_f32(a[0] * b[1]) - _f32(a[1] * b[0])),
    ]


def look_at_matrices(eye, center, up) -> tuple[np.ndarray, np.ndarray]:
    """The two matrices gluLookAt multiplies by, in order: rotation, then translate(-eye)."""
    ex, ey, ez = (float(c) for c in eye)
    forward = [_f32(float(center[0]) - ex), _f32(float(center[1]) - ey), _f32(float(center[2]) - ez)]
    upv = [_f32(float(c)) for c in up]
    _normalize_f(forward)
    side = _cross_f(forward, upv)
    _normalize_f(side)
    upv = _cross_f(side, forward)
    rot = np.eye(4)
    rot[0, :3] = side
    rot[1, :3] = upv
    rot[2, :3] = [-forward[0], -forward[1], -forward[2]]
    trans = np.eye(4)
    trans[:3, 3] = (-ex, -ey, -ez)
    return rot, trans


def perspective_matrix(fovy: float, aspect: float, z_near: float, z_far: float) -> np.ndarray | None:
    """gluPerspective's matrix, or None where libGLU returns without effect."""
    radians = fovy / 2 * math.pi / 180
    delta_z = z_far - z_near
    sine = math.sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return None
    cotangent = math.cos(radians) / sine
    m = np.eye(4)
    m[0, 0] = cotangent / aspect
    m[1, 1] = cotangent
    m[2, 2] = -(z_far + z_near) / delta_z
    m[3, 2] = -1.0
    m[2, 3] = -2 * z_near * z_far / delta_z
    m[3, 3] = 0.0
    return m


def ortho_matrix(left: float, right: float, bottom: float, top: float,
                 z_near: float, z_far: float) -> np.ndarray:
    """glOrtho's matrix (column-vector convention)."""
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (z_far - z_near)
    m[0, 3] = -(right + left) / (right - left)
    m[1, 3] = -(top + bottom) / (top - bottom)
    m[2, 3] = -(z_far + z_near) / (z_far - z_near)
    return m


def gluLookAt(eyeX: float, eyeY: float, eyeZ: float, centerX: float, centerY: float,
              centerZ: float, upX: float, upY: float, upZ: float) -> None:
    """Multiply the current matrix by a viewing transform looking from eye to center."""
    rot, trans = look_at_matrices((eyeX, eyeY, eyeZ), (centerX, centerY, centerZ), (upX, upY, upZ))
    _multiply(rot, trans)


def gluPerspective(fovy: float, aspect: float, zNear: float, zFar: float) -> None:
    """Multiply the current matrix by a perspective projection (fovy in degrees)."""
    mat = perspective_matrix(float(fovy), float(aspect), float(zNear), float(zFar))
    if mat is not None:
        _multiply(mat)


def gluOrtho2D(left: float, right: float, bottom: float, top: float) -> None:
    """glOrtho(left, right, bottom, top, -1, 1)."""
    if left == right or bottom == top:
        from glfixed.constants import GL_INVALID_VALUE
        from glfixed.errors import GLError

        _tracker().record_error(GLError(GL_INVALID_VALUE, "gluOrtho2D: empty volume"))
        return
    _multiply(ortho_matrix(float(left), float(right), float(bottom), float(top), -1.0, 1.0))


# -- mipmaps (libGLU's mipmap.c: scale to a power of two, then 2x2 box filters) --

from glfixed.constants import GL_INVALID_VALUE, GL_TEXTURE_1D, GL_TEXTURE_2D  # noqa: E402
from glfixed.errors import GLError  # noqa: E402
from glfixed.gl._current import tracker  # noqa: E402
from glfixed.tracker import defaults  # noqa: E402
from glfixed.tracker.textures import PIXEL_DTYPES, box_downsample, to_base_format, unpack_pixels  # noqa: E402


def _nearest_power(value: int) -> int:
    """libGLU's nearestPower: the power of two nearest ``value`` (3 -> 4, 5 -> 4, 6 -> 8)."""
    p = 1
    while value not in (1, 3):
        value >>= 1
        p *= 2
    return p * 4 if value == 3 else p


def _to_type(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """C's float -> integer conversion (truncation toward zero); floats stay floats."""
    if dtype.kind == "f":
        return values.astype(dtype)
    return np.trunc(values).astype(dtype)


def _glu_scale(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """libGLU's scale_internal_<type>: an area-weighted box filter, truncated for integer types.

    Computed in exact arithmetic; libGLU accumulates in single precision, which can
    move a truncated texel of a non-power-of-two image by 1.
    """
    out = box_downsample(image.astype(np.float64), width, height)
    if image.dtype.kind != "f":
        out += 1e-7  # exact averages (a uniform area) must not truncate to one below through rounding
    return _to_type(out, image.dtype)


def _glu_halve(image: np.ndarray) -> np.ndarray:
    """libGLU's halveImage_<type>: 2x2 boxes ((a+b+c+d+2)/4 for integers); 1-wide images by (a+b)/2."""
    h, w = image.shape[:2]
    v = image.astype(np.float64)
    integer = image.dtype.kind != "f"
    if w > 1 and h > 1:
        s = v[0:h:2, 0:w:2] + v[0:h:2, 1:w:2] + v[1:h:2, 0:w:2] + v[1:h:2, 1:w:2]
        return _to_type((s + 2.0) / 4.0 if integer else s / 4.0, image.dtype)
    if w > 1:
        s = v[:, 0:w:2] + v[:, 1:w:2]
    else:
        s = v[0:h:2] + v[1:h:2]
    return _to_type(s / 2.0, image.dtype)


def _build_mipmaps(target, internal_format, width, height, fmt, type_, data, dims: int) -> int:
    t = tracker()
    t.check_outside_begin_end("gluBuild%dDMipmaps" % dims)
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    fmt, type_, ifmt = int(fmt), int(type_), int(internal_format)
    if fmt not in defaults.PIXEL_FORMATS or type_ not in PIXEL_DTYPES:
        return GLU_INVALID_ENUM
    if int(target) != (GL_TEXTURE_1D if dims == 1 else GL_TEXTURE_2D):
        return GLU_INVALID_ENUM
    if ifmt not in defaults.INTERNAL_FORMATS:
        return GLU_INVALID_VALUE
    raw = unpack_pixels(data, width, height, fmt, type_, t.pixel_store)
    new_w, new_h = _nearest_power(width), _nearest_power(height)
    while max(new_w, new_h) > defaults.MAX_TEXTURE_SIZE:  # closestFit: halve both until a proxy fits
        new_w, new_h = max(1, new_w >> 1), max(1, new_h >> 1)
    image = raw if (new_w, new_h) == (width, height) else _glu_scale(raw, new_w, new_h)
    raws = [image]
    while image.shape[0] > 1 or image.shape[1] > 1:
        image = _glu_halve(image)
        raws.append(image)
    base = defaults.INTERNAL_FORMATS[ifmt]
    t.textures.set_levels(int(target), [to_base_format(r, fmt, base) for r in raws], ifmt)
    return 0


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data) -> int:  # noqa: A002
    """Scale to the nearest powers of two (box filter), then halve by 2x2 boxes to 1x1; 0 or a GLU error."""
    try:
        return _build_mipmaps(target, internalFormat, width, height, format, type, data, dims=2)
    except GLError as error:
        tracker().record_error(error)
        return GLU_INVALID_VALUE if error.code == GL_INVALID_VALUE else GLU_INVALID_ENUM


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data) -> int:  # noqa: A002
    """The 1D form of :func:`gluBuild2DMipmaps`."""
    try:
        return _build_mipmaps(target, internalFormat, width, 1, format, type, data, dims=1)
    except GLError as error:
        tracker().record_error(error)
        return GLU_INVALID_VALUE if error.code == GL_INVALID_VALUE else GLU_INVALID_ENUM

