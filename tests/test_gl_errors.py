"""GL's error rules: a bad enum or value sets the right error, the command is
ignored (queried state unchanged) and glGetError returns and clears the first error."""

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


def assert_error(code: int) -> None:
    assert glGetError() == code
    assert glGetError() == GL_NO_ERROR  # read once, then cleared


def light_param(pname: int) -> np.ndarray:
    return glGetLightfv(GL_LIGHT0, pname).copy()


@pytest.mark.parametrize(
    "pname, value",
    [
        (GL_SPOT_EXPONENT, -0.5),
        (GL_SPOT_EXPONENT, 128.5),
        (GL_SPOT_CUTOFF, -1.0),
        (GL_SPOT_CUTOFF, 90.5),
        (GL_SPOT_CUTOFF, 179.0),
        (GL_CONSTANT_ATTENUATION, -1.0),
        (GL_LINEAR_ATTENUATION, -0.001),
        (GL_QUADRATIC_ATTENUATION, -2.0),
    ],
)
def test_light_range_errors_leave_state(gl, pname, value):
    before = light_param(pname)
    glLightf(GL_LIGHT0, pname, value)
    assert_error(GL_INVALID_VALUE)
    assert np.array_equal(light_param(pname), before)


@pytest.mark.parametrize("value", [0.0, 90.0, 180.0])
def test_spot_cutoff_accepts_its_range_and_180(gl, value):
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, value)
    assert glGetError() == GL_NO_ERROR
    assert glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF) == value


def test_shininess_range(gl):
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    for bad in (-1.0, 128.01):
        glMaterialf(GL_FRONT, GL_SHININESS, bad)
        assert_error(GL_INVALID_VALUE)
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 20.0
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0)
    assert glGetError() == GL_NO_ERROR


@pytest.mark.parametrize(
    "call",
    [
        lambda: glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, (1, 0, 0, 1)),  # no ninth light
        lambda: glLightfv(GL_LIGHT0, GL_SHININESS, (1, 0, 0, 1)),  # not a light parameter
        lambda: glLightf(GL_LIGHT0, GL_DIFFUSE, 1.0),  # a vector parameter through the scalar form
        lambda: glMaterialfv(GL_LIGHT0, GL_DIFFUSE, (1, 0, 0, 1)),  # not a face
        lambda: glMaterialfv(GL_FRONT, GL_POSITION, (1, 0, 0, 1)),  # not a material parameter
        lambda: glMaterialf(GL_FRONT, GL_DIFFUSE, 0.5),
        lambda: glLightModelfv(GL_LIGHT0, (1, 1, 1, 1)),
        lambda: glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5),
        lambda: glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT),
        lambda: glColorMaterial(GL_FRONT, GL_POSITION),
        lambda: glColorMaterial(GL_LIGHT0, GL_DIFFUSE),
        lambda: glEnable(0x1234),
        lambda: glDisable(GL_TRIANGLES + 0x7777),
        lambda: glShadeModel(GL_LINE),
        lambda: glMatrixMode(GL_LIGHTING),
        lambda: glBegin(GL_POLYGON + 1),
        lambda: glCullFace(GL_CCW),
        lambda: glFrontFace(GL_FRONT),
        lambda: glDepthFunc(GL_FRONT),
        lambda: glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE),  # queries name one face
        lambda: glGetLightfv(GL_LIGHT0, GL_EMISSION),
    ],
)
def test_invalid_enum(gl, call):
    diffuse = light_param(GL_DIFFUSE)
    material = glGetMaterialfv(GL_FRONT, GL_DIFFUSE).copy()
    call()
    assert_error(GL_INVALID_ENUM)
    assert np.array_equal(light_param(GL_DIFFUSE), diffuse)
    assert np.array_equal(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), material)
    assert glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH
    assert glGetIntegerv(GL_MATRIX_MODE) == GL_MODELVIEW


@pytest.mark.parametrize(
    "call",
    [
        lambda: glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 0, 0, 1)),
        lambda: glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (1, 1, 1, 1)),
        lambda: glEnable(GL_LIGHTING),
        lambda: glShadeModel(GL_FLAT),
        lambda: glMatrixMode(GL_PROJECTION),
        lambda: glLoadIdentity(),
        lambda: glTranslatef(1, 2, 3),
        lambda: glPushMatrix(),
        lambda: glBegin(GL_TRIANGLES),
        lambda: glClear(GL_COLOR_BUFFER_BIT),
        lambda: glViewport(0, 0, 4, 4),
        lambda: glColorMaterial(GL_FRONT, GL_DIFFUSE),
        lambda: glGetLightfv(GL_LIGHT0, GL_DIFFUSE),
    ],
)
def test_invalid_operation_between_begin_and_end(gl, call):
    glBegin(GL_TRIANGLES)
    call()
    glEnd()
    assert_error(GL_INVALID_OPERATION)
    assert not glIsEnabled(GL_LIGHTING)
    assert np.array_equal(light_param(GL_DIFFUSE), (1, 1, 1, 1))
    assert glGetIntegerv(GL_MATRIX_MODE) == GL_MODELVIEW
    assert np.array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), np.eye(4))
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == 1
    assert tuple(glGetIntegerv(GL_VIEWPORT)) == (0, 0, 8, 8)


def test_material_and_vertex_commands_are_allowed_inside_begin_end(gl):
    glBegin(GL_TRIANGLES)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    glColor3f(1, 0, 0)
    glNormal3f(0, 1, 0)
    glVertex3f(0, 0, 0)
    glEnd()
    assert glGetError() == GL_NO_ERROR


def test_end_without_begin(gl):
    glEnd()
    assert_error(GL_INVALID_OPERATION)


def test_stack_overflow_and_underflow(gl):
    glPopMatrix()
    assert_error(GL_STACK_UNDERFLOW)
    depth = glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH)
    for _ in range(depth - 1):
        glPushMatrix()
    assert glGetError() == GL_NO_ERROR
    glTranslatef(1, 0, 0)
    top = glGetFloatv(GL_MODELVIEW_MATRIX).copy()
    glPushMatrix()
    assert_error(GL_STACK_OVERFLOW)
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == depth
    assert np.array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), top)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    assert_error(GL_STACK_UNDERFLOW)
    glMatrixMode(GL_TEXTURE)
    for _ in range(glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH) - 1):
        glPushMatrix()
    glPushMatrix()
    assert_error(GL_STACK_OVERFLOW)


@pytest.mark.parametrize(
    "call",
    [
        lambda: glFrustum(-1, 1, -1, 1, 0, 10),
        lambda: glFrustum(-1, 1, -1, 1, -1, 10),
        lambda: glFrustum(-1, -1, -1, 1, 1, 10),
        lambda: glFrustum(-1, 1, -1, 1, 5, 5),
        lambda: glOrtho(0, 0, -1, 1, -1, 1),
        lambda: glOrtho(-1, 1, 2, 2, -1, 1),
        lambda: glViewport(0, 0, -1, 4),
        lambda: glPointSize(0.0),
        lambda: glLineWidth(-1.0),
        lambda: glPixelStorei(GL_UNPACK_ALIGNMENT, 3),
        lambda: glClear(0x1),
    ],
)
def test_invalid_value(gl, call):
    call()
    assert_error(GL_INVALID_VALUE)
    assert np.array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), np.eye(4))
    assert np.array_equal(glGetFloatv(GL_PROJECTION_MATRIX), np.eye(4))
    assert glGetFloatv(GL_POINT_SIZE) == 1.0 and glGetFloatv(GL_LINE_WIDTH) == 1.0
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == 4


def test_first_error_is_kept_until_read(gl):
    glEnable(0x1234)  # INVALID_ENUM
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100.0)  # INVALID_VALUE, not recorded over the first
    assert_error(GL_INVALID_ENUM)


def test_defaults_match_table_7_1(gl):
    assert np.array_equal(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), (1, 1, 1, 1))
    assert np.array_equal(glGetLightfv(GL_LIGHT0, GL_SPECULAR), (1, 1, 1, 1))
    assert np.array_equal(glGetLightfv(GL_LIGHT3, GL_DIFFUSE), (0, 0, 0, 1))
    assert np.array_equal(glGetLightfv(GL_LIGHT3, GL_AMBIENT), (0, 0, 0, 1))
    assert np.array_equal(glGetLightfv(GL_LIGHT5, GL_POSITION), (0, 0, 1, 0))
    assert np.array_equal(glGetLightfv(GL_LIGHT5, GL_SPOT_DIRECTION), (0, 0, -1))
    assert glGetLightfv(GL_LIGHT5, GL_SPOT_CUTOFF) == 180
    assert glGetLightfv(GL_LIGHT5, GL_SPOT_EXPONENT) == 0
    assert glGetLightfv(GL_LIGHT5, GL_CONSTANT_ATTENUATION) == 1
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_AMBIENT), (0.2, 0.2, 0.2, 1))
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0.8, 0.8, 0.8, 1))
    assert np.array_equal(glGetMaterialfv(GL_FRONT, GL_SPECULAR), (0, 0, 0, 1))
    assert np.allclose(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), (0.2, 0.2, 0.2, 1))
    assert glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SINGLE_COLOR
    assert not glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE) and not glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER)
    assert glGetIntegerv(GL_MAX_LIGHTS) == 8
    assert glIsEnabled(GL_DITHER) and not glIsEnabled(GL_LIGHTING)


def test_color_material_tracks_and_keeps_last_value(gl):
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glColor4f(0.1, 0.2, 0.3, 0.4)
    glEnable(GL_COLOR_MATERIAL)
    glColor4f(0.5, 0.6, 0.7, 0.8)
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.5, 0.6, 0.7, 0.8))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))  # ignored while tracked
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.5, 0.6, 0.7, 0.8))
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0.8, 0.8, 0.8, 1))  # back not tracked
    glDisable(GL_COLOR_MATERIAL)
    glColor4f(0, 0, 0, 0)
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.5, 0.6, 0.7, 0.8))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (1, 1, 1, 1))
