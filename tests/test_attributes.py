"""glPushAttrib / glPopAttrib restore exactly the groups they saved."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.gl import *  # noqa: F403


@pytest.fixture
def gl():
    ctx = glfixed.create_context(8, 8, backend="cpu")
    yield ctx
    ctx.release()


def test_lighting_bit(gl):
    glEnable(GL_LIGHTING)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    glPushAttrib(GL_LIGHTING_BIT)
    glDisable(GL_LIGHTING)
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1, 0, 0, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 77.0)
    glShadeModel(GL_FLAT)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glDepthFunc(GL_GREATER)  # not in the lighting group
    glPopAttrib()
    assert glIsEnabled(GL_LIGHTING) and not glIsEnabled(GL_LIGHT1)
    assert np.allclose(glGetLightfv(GL_LIGHT1, GL_DIFFUSE), (0.5, 0.5, 0.5, 1))
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 0.0
    assert glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH
    assert not glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE)
    assert glGetIntegerv(GL_DEPTH_FUNC) == GL_GREATER


def test_enable_current_and_nesting(gl):
    glColor3f(0.1, 0.2, 0.3)
    glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_TEXTURE_2D)
    glColor3f(1, 1, 1)
    glPushAttrib(GL_VIEWPORT_BIT | GL_TRANSFORM_BIT)
    glViewport(1, 2, 3, 4)
    glMatrixMode(GL_PROJECTION)
    glEnable(GL_NORMALIZE)
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 2
    glPopAttrib()
    assert tuple(glGetIntegerv(GL_VIEWPORT)) == (0, 0, 8, 8)
    assert glGetIntegerv(GL_MATRIX_MODE) == GL_MODELVIEW and not glIsEnabled(GL_NORMALIZE)
    assert glIsEnabled(GL_DEPTH_TEST)
    glPopAttrib()
    assert not glIsEnabled(GL_DEPTH_TEST) and not glIsEnabled(GL_TEXTURE_2D)
    assert np.allclose(glGetFloatv(GL_CURRENT_COLOR), (0.1, 0.2, 0.3, 1))


def test_texture_bit(gl):
    a, b = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, a)
    glPushAttrib(GL_TEXTURE_BIT)
    glBindTexture(GL_TEXTURE_2D, b)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glPopAttrib()
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == a
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE
    assert glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR


def test_the_popped_state_renders(gl):
    glPushAttrib(GL_COLOR_BUFFER_BIT)
    glClearColor(1, 0, 0, 1)
    glPopAttrib()
    glClear(GL_COLOR_BUFFER_BIT)
    assert tuple(gl.read_color()[0, 0]) == (0, 0, 0, 0)
    glEnable(GL_LIGHTING)
    glPushAttrib(GL_LIGHTING_BIT)
    glDisable(GL_LIGHTING)
    glPopAttrib()
    glColor3f(1, 0, 0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-1, -1); glVertex2f(3, -1); glVertex2f(-1, 3)  # noqa: E702
    glEnd()
    # lit (no light on: scene ambient 0.2 x material ambient 0.2), not the red vertex colour
    assert tuple(gl.read_color()[4, 4]) == (10, 10, 10, 255)


def test_stack_errors(gl):
    glPopAttrib()
    assert glGetError() == GL_STACK_UNDERFLOW
    for _ in range(glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH)):
        glPushAttrib(GL_ALL_ATTRIB_BITS)
    assert glGetError() == GL_NO_ERROR
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    assert glGetError() == GL_STACK_OVERFLOW
    glBegin(GL_POINTS)
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
