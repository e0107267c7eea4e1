"""4x4 matrices as GL 1.x builds them (glRotate, glFrustum, ...), in float64.

Column-vector convention: ``eye = M @ v``.  GL stores the same matrix column-major,
so ``M.T.ravel()`` is the 16 floats glLoadMatrix takes.
"""

from __future__ import annotations

import math

import numpy as np


def identity() -> np.ndarray:
    return np.eye(4)


def from_gl(values) -> np.ndarray:
    """16 values in GL's column-major order (glLoadMatrix) -> matrix."""
    m = np.asarray(values, dtype=np.float64).reshape(-1)
    if m.size != 16:
        raise ValueError(f"a GL matrix has 16 values, got {m.size}")
    return m.reshape(4, 4).T.copy()


def to_gl(m: np.ndarray) -> np.ndarray:
    """Matrix -> 16 values in GL's column-major order (glGetFloatv)."""
    return np.ascontiguousarray(m.T).reshape(16)


_IDENTITY = np.eye(4)


def translate(x: float, y: float, z: float) -> np.ndarray:
    m = _IDENTITY.copy()  # four times faster than np.eye and a slice (glTranslate is per object)
    m[0, 3] = x
    m[1, 3] = y
    m[2, 3] = z
    return m


def scale(x: float, y: float, z: float) -> np.ndarray:
    return np.diag((x, y, z, 1.0))


def rotate(angle_degrees: float, x: float, y: float, z: float) -> np.ndarray:
    """glRotate: counter-clockwise about (x, y, z), which GL normalises."""
    length = math.sqrt(x * x + y * y + z * z)
    if length == 0.0:
        return np.eye(4)
    x, y, z = x / length, y / length, z / length
    a = math.radians(angle_degrees)
    # an infinite angle has no sine (math raises); GL must go on (GL 2.1 2.1.1): a NaN matrix, as Mesa's
    c, s = (math.cos(a), math.sin(a)) if math.isfinite(a) else (math.nan, math.nan)
    t = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = (
        (x * x * t + c, x * y * t - z * s, x * z * t + y * s),
        (y * x * t + z * s, y * y * t + c, y * z * t - x * s),
        (x * z * t - y * s, y * z * t + x * s, z * z * t + c),
    )
    return m


def frustum(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 * near / (right - left)
    m[0, 2] = (right + left) / (right - left)
    m[1, 1] = 2.0 * near / (top - bottom)
    m[1, 2] = (top + bottom) / (top - bottom)
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2.0 * far * near / (far - near)
    m[3, 2] = -1.0
    return m


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom), -(far + near) / (far - near))
    return m


def perspective(fovy_degrees: float, aspect: float, near: float, far: float) -> np.ndarray:
    """gluPerspective."""
    f = 1.0 / math.tan(math.radians(fovy_degrees) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def look_at(eye, center, up) -> np.ndarray:
    """gluLookAt: forward/side/up from cross products, then translate by -eye."""
    eye = np.asarray(eye, dtype=np.float64)
    forward = np.asarray(center, dtype=np.float64) - eye
    forward /= np.linalg.norm(forward)
    side = np.cross(forward, np.asarray(up, dtype=np.float64))
    side /= np.linalg.norm(side)
    new_up = np.cross(side, forward)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = side, new_up, -forward
    return m @ translate(*(-eye))


def normal_matrix(modelview: np.ndarray) -> np.ndarray:
    """Inverse transpose of the upper-left 3x3 (what normals are multiplied by)."""
    return np.linalg.inv(modelview[:3, :3]).T
