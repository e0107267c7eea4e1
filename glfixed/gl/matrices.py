"""Matrix stacks: glMatrixMode, glLoadMatrix, glRotate, glFrustum, ..."""

from __future__ import annotations

import numpy as np

from glfixed import transforms
from glfixed.constants import GL_INVALID_VALUE
from glfixed.errors import GLError
from glfixed.gl._current import outside_begin_end, tracker


@outside_begin_end
def glMatrixMode(mode: int) -> None:
    tracker().matrices.set_mode(mode)


@outside_begin_end
def glLoadIdentity() -> None:
    tracker().matrices.load(np.eye(4))


@outside_begin_end
def glLoadMatrixf(m) -> None:
    """Load 16 values in GL's column-major order (or a 4x4 array laid out as GL's memory)."""
    tracker().matrices.load(transforms.from_gl(m))


@outside_begin_end
def glMultMatrixf(m) -> None:
    tracker().matrices.multiply(transforms.from_gl(m))


glLoadMatrixd = glLoadMatrixf
glMultMatrixd = glMultMatrixf


@outside_begin_end
def glPushMatrix() -> None:
    tracker().matrices.push()


@outside_begin_end
def glPopMatrix() -> None:
    tracker().matrices.pop()


@outside_begin_end
def glRotatef(angle: float, x: float, y: float, z: float) -> None:
    tracker().matrices.multiply(transforms.rotate(angle, x, y, z))


@outside_begin_end
def glTranslatef(x: float, y: float, z: float) -> None:
    tracker().matrices.multiply(transforms.translate(x, y, z))


@outside_begin_end
def glScalef(x: float, y: float, z: float) -> None:
    tracker().matrices.multiply(transforms.scale(x, y, z))


glRotated, glTranslated, glScaled = glRotatef, glTranslatef, glScalef


@outside_begin_end
def glFrustum(left: float, right: float, bottom: float, top: float, near: float, far: float) -> None:
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        raise GLError(GL_INVALID_VALUE, "glFrustum: near and far must be > 0 and each pair distinct")
    tracker().matrices.multiply(transforms.frustum(left, right, bottom, top, near, far))


@outside_begin_end
def glOrtho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> None:
    if left == right or bottom == top or near == far:
        raise GLError(GL_INVALID_VALUE, "glOrtho: each pair of planes must be distinct")
    tracker().matrices.multiply(transforms.ortho(left, right, bottom, top, near, far))


@outside_begin_end
def glLoadTransposeMatrixf(m) -> None:
    """Load 16 values in row-major order (GL 1.3): glLoadMatrix of the transpose."""
    tracker().matrices.load(transforms.from_gl(m).T.copy())


@outside_begin_end
def glMultTransposeMatrixf(m) -> None:
    """Multiply by 16 values in row-major order (GL 1.3): glMultMatrix of the transpose."""
    tracker().matrices.multiply(transforms.from_gl(m).T.copy())


glLoadTransposeMatrixd = glLoadTransposeMatrixf
glMultTransposeMatrixd = glMultTransposeMatrixf
