"""Display lists (GL 2.1 section 5.4): recorded calls run again with the state of
the glCallList; some commands run at once; errors follow GL's rules."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluNewQuadric, gluPerspective, gluSphere
from glfixed.glut.shapes import glutSolidTeapot


@pytest.fixture
def gl():
    ctx = glfixed.create_context(48, 48, backend="cpu")
    yield ctx
    ctx.release()


def lit_scene_setup():
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(40.0, 1.0, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, 0, -4)


def object_calls():
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.4, 0.1, 1))
    glPushMatrix()
    glRotatef(30, 1, 1, 0)
    glutSolidTeapot(0.8)
    glPopMatrix()
    glBegin(GL_TRIANGLES)
    glNormal3f(0, 0, 1)
    glColor3f(1, 0, 0)
    glVertex3f(-1.5, -1.5, 0)
    glVertex3f(-0.5, -1.5, 0)
    glVertex3f(-1.0, -0.5, 0)
    glEnd()
    gluSphere(gluNewQuadric(), 0.3, 12, 8)


def test_a_list_draws_what_its_calls_draw(gl):
    lit_scene_setup()
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    object_calls()
    direct = gl.image()

    gl.reset_state()
    lit_scene_setup()
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    object_calls()
    glEndList()
    assert glGetError() == GL_NO_ERROR
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glCallList(name)
    assert (direct[..., 0] > 0).sum() > 200
    assert np.array_equal(gl.image(), direct)


def test_compile_changes_nothing_compile_and_execute_does(gl):
    name = glGenLists(2)
    glNewList(name, GL_COMPILE)
    glEnable(GL_LIGHTING)
    glTranslatef(1, 2, 3)
    glNewList_error = glGetError()  # glGetError runs at once, even while compiling
    glEndList()
    assert glNewList_error == GL_NO_ERROR
    assert not glIsEnabled(GL_LIGHTING)
    assert np.array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), np.eye(4))
    glCallList(name)
    assert glIsEnabled(GL_LIGHTING)
    assert np.allclose(glGetFloatv(GL_MODELVIEW_MATRIX)[3][:3], (1, 2, 3))

    glLoadIdentity()
    glNewList(name + 1, GL_COMPILE_AND_EXECUTE)
    glScalef(2, 2, 2)
    glEndList()
    assert np.allclose(np.diag(glGetFloatv(GL_MODELVIEW_MATRIX)), (2, 2, 2, 1))
    glCallList(name + 1)
    assert np.allclose(np.diag(glGetFloatv(GL_MODELVIEW_MATRIX)), (4, 4, 4, 1))


def test_a_light_in_a_list_takes_the_modelview_of_the_call(gl):
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 0, 0, 0))
    glEndList()
    glRotatef(90, 0, 0, 1)
    glCallList(name)
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (0, 1, 0, 0), atol=1e-12)


def test_nested_lists_and_call_lists(gl):
    inner, outer = glGenLists(2), 0
    outer = inner + 1
    glNewList(inner, GL_COMPILE)
    glTranslatef(1, 0, 0)
    glEndList()
    glNewList(outer, GL_COMPILE)
    glCallList(inner)
    glCallList(inner)
    glEndList()
    assert np.array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), np.eye(4))  # compiling did not run inner
    glCallList(outer)
    assert glGetFloatv(GL_MODELVIEW_MATRIX)[3][0] == 2
    glListBase(inner)
    glCallLists(3, GL_UNSIGNED_BYTE, bytes([0, 1, 0]))  # inner, outer, inner
    assert glGetFloatv(GL_MODELVIEW_MATRIX)[3][0] == 6


def test_client_arrays_are_read_at_compile_time(gl):
    vertices = np.array([(-1, -1, 0), (1, -1, 0), (-1, 1, 0)], dtype=np.float32)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, vertices)
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    glEndList()
    vertices[:] = 5.0  # moved out of view: the list keeps its copy
    glClear(GL_COLOR_BUFFER_BIT)
    glCallList(name)
    assert tuple(gl.read_color()[5, 5]) == (255, 255, 255, 255)


def test_errors(gl):
    glNewList(0, GL_COMPILE)
    assert glGetError() == GL_INVALID_VALUE
    glNewList(1, GL_LINE)
    assert glGetError() == GL_INVALID_ENUM
    glEndList()
    assert glGetError() == GL_INVALID_OPERATION
    glNewList(1, GL_COMPILE)
    glNewList(2, GL_COMPILE)
    assert glGetError() == GL_INVALID_OPERATION
    glEndList()
    assert glIsList(1) and not glIsList(2)
    glCallList(12345)  # an unknown list: ignored
    assert glGetError() == GL_NO_ERROR
    glGenLists(-1)
    assert glGetError() == GL_INVALID_VALUE
    # errors of recorded commands happen when the list runs
    glNewList(3, GL_COMPILE)
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100.0)
    glEndList()
    assert glGetError() == GL_NO_ERROR
    glCallList(3)
    assert glGetError() == GL_INVALID_VALUE
    glDeleteLists(1, 3)
    assert not glIsList(1) and not glIsList(3)


def test_gen_lists_gives_unused_consecutive_names(gl):
    first = glGenLists(3)
    glNewList(first + 1, GL_COMPILE)
    glEndList()
    second = glGenLists(2)
    assert first >= 1 and {second, second + 1}.isdisjoint({first, first + 1, first + 2})
    assert glGenLists(0) == 0
