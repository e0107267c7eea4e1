"""glBegin/glEnd primitives are kept as one run while state and matrices stay, and the
run becomes one draw: the vertices each primitive gave, in order, and its indices
(tracker/assembly.py's) moved by the vertices before it.  Expected values are
the vertices the test issued; a change of state, of a matrix or of the kind of
primitive starts a new draw."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.frame import LINES, TRIANGLES, Draw
from glfixed.gl import *  # noqa: F403
from glfixed.tracker.assembly import assemble


@pytest.fixture
def ctx():
    context = glfixed.create_context(16, 16, backend="cpu")
    yield context
    context.release()


def _strip(y: float, n: int = 3) -> list[tuple[float, float, float]]:
    return [(x, y + dy, 0.5) for x in range(n) for dy in (0.0, 1.0)]


def _quad_strip(vertices, normal=None) -> None:
    glBegin(GL_QUAD_STRIP)
    for k, v in enumerate(vertices):
        if normal is not None:
            glNormal3f(*normal(k))
        glVertex3f(*v)
    glEnd()


def _draws(ctx) -> list[Draw]:
    return [c for c in ctx.tracker.take_commands() if isinstance(c, Draw)]


def test_primitives_with_one_state_are_one_draw(ctx):
    strips = [_strip(2.0 * s) for s in range(3)]
    for s, strip in enumerate(strips):
        _quad_strip(strip, normal=lambda k, s=s: (0.0, 0.1 * s, 1.0 + k))
    glBegin(GL_TRIANGLES)  # two triangles and a stray vertex, dropped
    for v in ((0, 0, 1), (1, 0, 1), (0, 1, 1), (2, 0, 1), (3, 0, 1), (2, 1, 1), (9, 9, 9)):
        glVertex3f(*v)
    glEnd()
    (draw,) = _draws(ctx)
    assert draw.vertices_per_primitive == TRIANGLES
    expected_positions = [(*v, 1.0) for strip in strips for v in strip] + [
        (0, 0, 1, 1), (1, 0, 1, 1), (0, 1, 1, 1), (2, 0, 1, 1), (3, 0, 1, 1), (2, 1, 1, 1), (9, 9, 9, 1)]
    np.testing.assert_array_equal(draw.position, np.array(expected_positions, np.float32))
    expected_normals = [(0.0, 0.1 * s, 1.0 + k) for s in range(3) for k in range(6)]
    np.testing.assert_array_equal(draw.normal[:18], np.array(expected_normals, np.float32))
    assert (draw.normal[18:] == draw.normal[17]).all()  # the current normal stays
    indices = [assemble(GL_QUAD_STRIP, 6, GL_SMOOTH) + 6 * s for s in range(3)] + [assemble(GL_TRIANGLES, 7, GL_SMOOTH) + 18]
    np.testing.assert_array_equal(draw.indices, np.concatenate(indices))
    assert draw.indices.max() == 23  # the stray vertex is there but drawn by no triangle
    np.testing.assert_array_equal(draw.color, np.tile(np.float32((1, 1, 1, 1)), (25, 1)))


def test_a_state_matrix_or_kind_change_starts_a_new_draw(ctx):
    _quad_strip(_strip(0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))  # a new snapshot
    _quad_strip(_strip(1.0))
    glTranslatef(1.0, 0.0, 0.0)
    _quad_strip(_strip(2.0))
    glBegin(GL_LINES)
    glVertex3f(0.0, 0.0, 0.0)
    glVertex3f(1.0, 1.0, 1.0)
    glEnd()
    _quad_strip(_strip(3.0))
    draws = _draws(ctx)
    assert [len(d.position) for d in draws] == [6, 6, 6, 2, 6]
    assert [d.vertices_per_primitive for d in draws] == [TRIANGLES, TRIANGLES, TRIANGLES, LINES, TRIANGLES]
    assert draws[0].state is not draws[1].state and draws[1].state is draws[2].state
    assert draws[1].modelview is not draws[2].modelview
    for draw, y in zip([draws[0], draws[1], draws[2], draws[4]], (0.0, 1.0, 2.0, 3.0)):
        np.testing.assert_array_equal(draw.position[:, 1], np.float32([y, y + 1] * 3))
        np.testing.assert_array_equal(draw.indices, assemble(GL_QUAD_STRIP, 6, GL_SMOOTH))


def test_a_primitive_open_while_commands_are_read_keeps_its_vertices(ctx):
    _quad_strip(_strip(0.0))
    glBegin(GL_TRIANGLES)
    glVertex3f(5.0, 5.0, 5.0)
    (first,) = ctx.tracker.pending_commands()  # the closed run is a draw; the open triangle is not in it
    assert len(first.position) == 6
    glVertex3f(6.0, 5.0, 5.0)
    glVertex3f(5.0, 6.0, 5.0)
    glEnd()
    draws = _draws(ctx)
    assert [len(d.position) for d in draws] == [6, 3]
    np.testing.assert_array_equal(draws[1].position[:, :2], np.float32([(5, 5), (6, 5), (5, 6)]))
    np.testing.assert_array_equal(draws[1].indices, [0, 1, 2])


def test_a_clear_between_primitives_keeps_the_order(ctx):
    _quad_strip(_strip(0.0))
    glClear(GL_COLOR_BUFFER_BIT)
    _quad_strip(_strip(1.0))
    commands = ctx.tracker.take_commands()
    assert [type(c).__name__ for c in commands] == ["Draw", "Clear", "Draw"]
    assert commands[0].position[0, 1] == 0.0 and commands[2].position[0, 1] == 1.0


def test_display_lists_and_empty_primitives(ctx):
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    _quad_strip(_strip(0.0))
    glEndList()
    glBegin(GL_TRIANGLES)  # nothing drawn: two vertices only
    glVertex3f(0.0, 0.0, 0.0)
    glVertex3f(1.0, 0.0, 0.0)
    glEnd()
    glCallList(lst)
    glCallList(lst)
    (draw,) = _draws(ctx)
    assert len(draw.position) == 12 and draw.position[0, 0] == 0.0 and draw.position[6, 1] == 0.0
    np.testing.assert_array_equal(draw.indices[len(draw.indices) // 2:], assemble(GL_QUAD_STRIP, 6, GL_SMOOTH) + 6)
    assert ctx.tracker.vertices.pending == 0
