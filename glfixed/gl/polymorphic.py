"""PyOpenGL's short names, with PyOpenGL's argument handling.

PyOpenGL exports these beside the C names (``OpenGL/GL/__init__.py`` and
``OpenGL/GL/exceptional.py``):

* plain aliases: ``glRotate`` = glRotated, ``glTranslate`` = glTranslated, ``glScale`` =
  glScaled, ``glLight`` = glLightfv, ``glNormal`` = glNormal3d, ``glTexCoord`` = glTexCoord2d,
  ``glGetBoolean``/``glGetDouble``/``glGetFloat``/``glGetInteger`` = the ``v`` queries;
* ``glColor(r, g, b[, a])`` or ``glColor(sequence of 3 or 4)``;
* ``glVertex(x, y[, z[, w]])`` or ``glVertex(sequence of 2 to 4)``;
* ``glMaterial(face, pname, value)``: a sequence goes to glMaterialfv, a number to glMaterialf;
* ``glTexParameter(target, pname, value)``: a float to glTexParameterf, an int to
  glTexParameteri, a sequence to glTexParameterfv.

PyOpenGL has no short glLightModel, glFog, glTexEnv, glLoadMatrix, glMultMatrix or glRect;
neither has glfixed, so a program that runs here runs on PyOpenGL.
"""

from __future__ import annotations

import numpy as np

from glfixed.gl import lighting, matrices, state, texture, vertices

__all__ = [
    "glRotate", "glTranslate", "glScale", "glLight", "glNormal", "glTexCoord",
    "glGetBoolean", "glGetDouble", "glGetFloat", "glGetInteger",
    "glColor", "glVertex", "glMaterial", "glTexParameter",
]

glRotate = matrices.glRotated
glTranslate = matrices.glTranslated
glScale = matrices.glScaled
glLight = lighting.glLightfv
glNormal = vertices.glNormal3d
glTexCoord = vertices.glTexCoord2d
glGetBoolean = state.glGetBooleanv
glGetDouble = state.glGetDoublev
glGetFloat = state.glGetFloatv
glGetInteger = state.glGetIntegerv


class DispatchError(TypeError, KeyError):
    """A value count PyOpenGL's dispatch table has no entry for: a KeyError there, and a
    TypeError (the wrong arguments) as glfixed's bad-input contract documents."""


def glColor(*args) -> None:
    """glColor3d/glColor4d for three or four numbers, glColor3fv/glColor4fv for one sequence of 3 or 4."""
    if len(args) == 1:
        values = np.asarray(args[0], dtype=np.float32).reshape(-1)
        if values.size not in (3, 4):  # PyOpenGL's dispatch table has only 3 and 4 (a KeyError there)
            raise DispatchError(f"glColor takes a sequence of 3 or 4 values, not {values.size}")
        return (vertices.glColor3fv if values.size == 3 else vertices.glColor4fv)(values)
    if len(args) == 3:
        return vertices.glColor3d(*args)
    if len(args) == 4:
        return vertices.glColor4d(*args)
    raise ValueError(f"Don't know how to handle arguments: {args}")


def glVertex(*args) -> None:
    """glVertex2d/3d/4d by the number of values, given separately or as one sequence."""
    if len(args) == 1:
        args = tuple(np.asarray(args[0]).reshape(-1)) if isinstance(args[0], np.ndarray) else tuple(args[0])
    command = {2: vertices.glVertex2d, 3: vertices.glVertex3d, 4: vertices.glVertex4d}.get(len(args))
    if command is None:  # PyOpenGL's dispatch table has only 2, 3 and 4 (a KeyError there)
        raise DispatchError(f"glVertex takes 2, 3 or 4 values, not {len(args)}")
    return command(*args)


def glMaterial(faces: int, constant: int, *args) -> None:
    """glMaterialfv for one sequence, glMaterialf for a number."""
    if len(args) == 1 and not np.isscalar(args[0]):
        return lighting.glMaterialfv(faces, constant, np.asarray(args[0], dtype=np.float32))
    return lighting.glMaterialf(faces, constant, *args)


def glTexParameter(target: int, pname: int, parameter) -> None:
    """glTexParameterf for a float, glTexParameteri for an int, glTexParameterfv for a sequence."""
    if isinstance(parameter, float):
        return texture.glTexParameterf(target, pname, parameter)
    if isinstance(parameter, int):
        return texture.glTexParameteri(target, pname, parameter)
    return texture.glTexParameterfv(target, pname, np.asarray(parameter, dtype=np.float32))
