"""GLU's matrix helpers: gluLookAt, gluPerspective, gluOrtho2D, gluPickMatrix (libGLU's
``project.c`` arithmetic), gluProject, gluUnProject and gluUnProject4."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["gluLookAt", "gluPerspective", "gluOrtho2D", "gluPickMatrix", "gluProject", "gluUnProject", "gluUnProject4"]


def _tracker():
    from glfixed.gl._current import tracker

    return tracker()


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


# -- gluProject / gluUnProject (libGLU's project.c, in double precision) ---------------------------


def _gl16(m) -> list[float]:
    """A matrix as glGetDoublev returns it (or 16 values) -> 16 floats in GL's memory order."""
    flat = np.asarray(m, dtype=np.float64).reshape(-1)
    if flat.size != 16:
        raise ValueError(f"a GL matrix has 16 values, got {flat.size}")
    return [float(v) for v in flat]


def _times(m: list[float], v: list[float]) -> list[float]:
    """M v for a GL-memory-order matrix, summed in libGLU's order."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i] for i in range(4)]


def _current(model, proj, view):
    from glfixed.gl.state import glGetDoublev, glGetIntegerv
    from glfixed.constants import GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_VIEWPORT

    model = glGetDoublev(GL_MODELVIEW_MATRIX) if model is None else model
    proj = glGetDoublev(GL_PROJECTION_MATRIX) if proj is None else proj
    view = glGetIntegerv(GL_VIEWPORT) if view is None else view
    return _gl16(model), _gl16(proj), [float(v) for v in np.asarray(view).reshape(-1)[:4]]


def _inverse_product(model: list[float], proj: list[float]) -> list[float] | None:
    """(proj x model)^-1 in GL memory order, None when singular (libGLU returns GL_FALSE)."""
    product = np.asarray(proj).reshape(4, 4).T @ np.asarray(model).reshape(4, 4).T  # column-vector matrices
    try:
        inverse = np.linalg.inv(product)
    except np.linalg.LinAlgError:
        return None
    return [float(v) for v in inverse.T.reshape(-1)]


def gluProject(objX: float, objY: float, objZ: float, model=None, proj=None, view=None) -> tuple[float, float, float]:
    """Window coordinates of an object point (PyOpenGL's form: the matrices and viewport
    default to the current ones); ValueError where libGLU fails (clip w = 0)."""
    model, proj, view = _current(model, proj, view)
    clip = _times(proj, _times(model, [float(objX), float(objY), float(objZ), 1.0]))
    if clip[3] == 0.0:
        raise ValueError("Projection failed!")
    x, y, z = (clip[i] / clip[3] * 0.5 + 0.5 for i in range(3))
    return x * view[2] + view[0], y * view[3] + view[1], z


def gluUnProject(winX: float, winY: float, winZ: float, model=None, proj=None, view=None) -> tuple[float, float, float]:
    """Object coordinates of a window point; ValueError where libGLU fails (singular matrices)."""
    model, proj, view = _current(model, proj, view)
    inverse = _inverse_product(model, proj)
    if inverse is None:
        raise ValueError("Projection failed!")
    ndc = [(float(winX) - view[0]) / view[2] * 2 - 1, (float(winY) - view[1]) / view[3] * 2 - 1,
           float(winZ) * 2 - 1, 1.0]
    out = _times(inverse, ndc)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX: float, winY: float, winZ: float, clipW: float, model=None, proj=None, view=None,
                  near: float = 0.0, far: float = 1.0) -> tuple[float, float, float, float]:
    """gluUnProject with a clip w and a depth range: (x, y, z, w) in object space, not divided."""
    model, proj, view = _current(model, proj, view)
    inverse = _inverse_product(model, proj)
    if inverse is None:
        raise ValueError("Projection failed!")
    ndc = [(float(winX) - view[0]) / view[2] * 2 - 1, (float(winY) - view[1]) / view[3] * 2 - 1,
           (float(winZ) - near) / (far - near) * 2 - 1, float(clipW)]
    out = _times(inverse, ndc)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out[0], out[1], out[2], out[3]


def pick_matrices(x: float, y: float, delta_x: float, delta_y: float, viewport) -> tuple[np.ndarray, np.ndarray] | None:
    """The translation and scale gluPickMatrix multiplies by, in order (None where
    libGLU returns without effect: a region of no positive size).  libGLU passes
    them through glTranslatef and glScalef, so the factors are floats."""
    if delta_x <= 0 or delta_y <= 0:
        return None
    vx, vy, vw, vh = (int(v) for v in np.asarray(viewport).reshape(-1)[:4])
    translate = np.eye(4)
    translate[:2, 3] = (_f32((vw - 2 * (x - vx)) / delta_x), _f32((vh - 2 * (y - vy)) / delta_y))
    scale = np.diag([_f32(vw / delta_x), _f32(vh / delta_y), 1.0, 1.0])
    return translate, scale


def gluPickMatrix(x: float, y: float, delX: float, delY: float, viewport) -> None:
    """Multiply the current matrix (the projection, before the program's own) so that
    the ``delX`` x ``delY`` window region centred on (x, y) fills the viewport:
    selection then hits only what is drawn there.  ``viewport`` is (x, y, width, height)."""
    matrices = pick_matrices(float(x), float(y), float(delX), float(delY), viewport)
    if matrices is not None:
        _multiply(*matrices)
