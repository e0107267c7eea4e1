"""glLight(POSITION / SPOT_DIRECTION) is transformed by the modelview current at
the call and stored in eye space; later matrix changes do not move the light."""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
from glfixed.gl import *  # noqa: F403


@pytest.fixture
def gl():
    ctx = glfixed.create_context(32, 32, backend="cpu")
    yield ctx
    ctx.release()


def test_light_then_rotate_does_not_move_the_light(gl):
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 0.0, 0.0, 0.0))
    glRotatef(90.0, 0.0, 0.0, 1.0)
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (1, 0, 0, 0))


def test_rotate_then_light_does(gl):
    glRotatef(90.0, 0.0, 0.0, 1.0)  # x -> y
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 0.0, 0.0, 0.0))
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (0, 1, 0, 0), atol=1e-12)


def test_positional_light_is_translated_and_spot_direction_only_rotated(gl):
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(90.0, 1.0, 0.0, 0.0)  # y -> z, z -> -y
    glLightfv(GL_LIGHT2, GL_POSITION, (0.0, 1.0, 0.0, 1.0))
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, (0.0, 0.0, -1.0))
    assert np.allclose(glGetLightfv(GL_LIGHT2, GL_POSITION), (0, 0, -4, 1), atol=1e-12)
    assert np.allclose(glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION), (0, 1, 0), atol=1e-12)


def _centre_brightness(ctx, light_first: bool) -> int:
    """A quad facing +z lit by a directional light along +x; the rotation about y
    either comes after glLight (light stays on +x: dark) or before it (the light
    turns to +z: bright)."""
    ctx.reset_state()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glClear(GL_COLOR_BUFFER_BIT)
    if light_first:
        glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 0.0, 0.0, 0.0))
        glRotatef(-90.0, 0.0, 1.0, 0.0)
    else:
        glRotatef(-90.0, 0.0, 1.0, 0.0)
        glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 0.0, 0.0, 0.0))
    glLoadIdentity()
    glNormal3f(0, 0, 1)
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex2f(x, y)
    glEnd()
    return int(ctx.image()[16, 16, 0])


@pytest.mark.parametrize("backend", ["egl", "cpu"])
def test_both_orders_render_as_placed(backend):
    ctx = glfixed.create_context(32, 32, backend=backend)
    try:
        # light first: n.L = 0, scene ambient only 0.2*0.2; rotate first: 0.04 + 0.8
        assert _centre_brightness(ctx, light_first=True) == round(0.04 * 255)
        assert _centre_brightness(ctx, light_first=False) == round(0.84 * 255)
    finally:
        ctx.release()


def test_rotation_matrix_is_glrotate(gl):
    glRotatef(30.0, 0.0, 0.0, 2.0)  # the axis is normalised
    m = glGetFloatv(GL_MODELVIEW_MATRIX)  # GL memory layout: m[column][row]
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    assert np.allclose(m[0][:2], (c, s)) and np.allclose(m[1][:2], (-s, c))
