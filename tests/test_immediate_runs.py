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
    for _ in range(3):
        glCallList(lst)
    # the first call replays the strip (one run, no draw for the empty triangle); from the
    # second the list keeps it as a shape (glfixed/gl/list_geometry.py): a cached draw per call
    replayed, second, third = _draws(ctx)
    assert replayed.cache_key is None and second.cache_key is not None and second.cache_key == third.cache_key
    for draw in (replayed, second, third):
        assert len(draw.position) == 6 and draw.position[0, 0] == 0.0 and draw.position[1, 1] == 1.0
        np.testing.assert_array_equal(draw.indices, assemble(GL_QUAD_STRIP, 6, GL_SMOOTH))
    assert ctx.tracker.vertices.pending == 0


def _recorded(ctx, vertex) -> list[Draw]:
    """A strip and a triangle fan (different index arrays in one run), with a secondary
    colour set midway (GL 1.4 attributes from there on), each vertex given by ``vertex``."""
    glBegin(GL_QUAD_STRIP)
    for k, v in enumerate(_strip(0.0)):
        glNormal3f(0.0, 0.6, 0.8 * k)
        glColor3f(0.1 * k, 0.2, 0.3)
        glTexCoord2f(0.5, 0.1 * k)
        vertex(*v)
    glEnd()
    glBegin(GL_TRIANGLE_FAN)
    for v in _strip(2.0, 2):
        vertex(*v)
    glEnd()
    glBegin(GL_TRIANGLES)
    vertex(0.0, 0.0, 0.25)
    glSecondaryColor3f(0.5, 0.25, 0.125)
    vertex(1.0, 0.0, 0.25)
    vertex(0.0, 1.0, 0.25)
    glEnd()
    return _draws(ctx)


def test_glvertex3f_records_what_the_general_vertex_path_records(ctx):
    """glVertex3f appends to the pending vertices itself (the hot path); glVertex4f goes
    through Vertices.vertex.  Both must record the same draws, field for field."""
    ours = _recorded(ctx, glVertex3f)
    other = glfixed.create_context(16, 16, backend="cpu")  # GL's defaults again
    try:
        other.make_current()
        general = _recorded(other, lambda x, y, z: glVertex4f(x, y, z, 1.0))
    finally:
        other.release()
        ctx.make_current()
    assert len(ours) == len(general) == 2  # the strip and the fan one run; the triangle apart
    for a, b in zip(ours, general):
        for name in ("position", "normal", "color", "texcoord", "indices", "secondary_color"):
            x, y = getattr(a, name), getattr(b, name)
            assert (x is None) == (y is None), name
            if x is not None:
                assert x.dtype == y.dtype and np.array_equal(x, y), name
    # the run's indices: the strip's, then the fan's moved past the strip's 6 vertices
    assert np.array_equal(ours[0].indices, np.concatenate([assemble(GL_QUAD_STRIP, 6, GL_SMOOTH),
                                                           assemble(GL_TRIANGLE_FAN, 4, GL_SMOOTH) + 6]))


def test_repeated_primitives_get_their_offsets(ctx):
    """A run of primitives with one index array (one band after another) is offset in one
    pass: the same indices as assembling each band and moving it by the vertices before it."""
    for band in range(4):
        _quad_strip(_strip(float(band), 4))
    (draw,) = _draws(ctx)
    band = assemble(GL_QUAD_STRIP, 8, GL_SMOOTH)
    assert draw.indices.dtype == np.uint32
    assert np.array_equal(draw.indices, np.concatenate([band + 8 * k for k in range(4)]))


def test_pending_vertices_convert_as_numpy_does():
    """Vertices.take packs positions as doubles before the float32 cast: the same values
    as numpy's own conversion of the list, for numbers of every kind glVertex takes."""
    from glfixed.tracker.vertices import _floats

    rng = np.random.default_rng(7)
    values = [*rng.uniform(-1e4, 1e4, 4000).tolist(), 1e300, -1e300, 1e-320, 0.1, 3, 2**60, True,
              np.float64(0.3), np.float32(0.7), np.int32(-5)]
    values += [0.0] * (-len(values) % 4)
    with np.errstate(over="ignore"):
        expected = np.array(values, dtype=np.float32).reshape(-1, 4)
        got = _floats(values, 4)
    assert got.dtype == np.float32 and got.tobytes() == expected.tobytes()


def test_each_vertex_keeps_the_colour_and_texture_coordinates_current_at_it(ctx):
    """Colours and texture coordinates are kept per vertex only from the first change
    while vertices are pending (tracker/vertices.py): the vertices before a change keep
    the old value, those after take the new one, through glEnd, between primitives of one
    run, a primitive still open when the commands are read, and an evaluated vertex."""
    red, green, blue = (1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)
    st = [(0.0, 0.0, 0.0, 1.0), (0.5, 0.25, 0.0, 1.0)]
    expected_color, expected_texcoord = [], []

    def vertex(x: float, y: float) -> None:
        glVertex3f(x, y, 0.5)
        expected_color.append(ctx.tracker.vertices.color)
        expected_texcoord.append(ctx.tracker.vertices.texcoord)

    glColor3f(*red[:3])  # nothing pending: no vertex keeps anything
    glBegin(GL_TRIANGLES)
    vertex(0, 0)
    vertex(1, 0)
    glColor3f(*red[:3])  # the same colour again: nothing changes
    glColor3f(*green[:3])  # within a triangle
    vertex(0, 1)
    glEnd()
    glBegin(GL_TRIANGLES)
    glTexCoord2f(*st[1][:2])
    vertex(2, 0)
    vertex(3, 0)
    vertex(2, 1)
    glEnd()
    glColor4f(*blue)  # between primitives of one run: the earlier ones stay green
    glBegin(GL_TRIANGLES)
    vertex(4, 0)
    vertex(5, 0)
    draws = _draws(ctx)  # read while the primitive is open: it keeps its vertices
    vertex(4, 1)
    glEnd()
    draws += _draws(ctx)
    assert len(draws) == 2
    np.testing.assert_array_equal(np.concatenate([d.color for d in draws]), np.float32(expected_color))
    np.testing.assert_array_equal(np.concatenate([d.texcoord for d in draws]), np.float32(expected_texcoord))
    assert expected_color[:2] == [red, red] and expected_color[2:6] == [green] * 4 and expected_color[6:] == [blue] * 3
    assert expected_texcoord[:3] == [st[0]] * 3 and expected_texcoord[3:] == [st[1]] * 6

    # an evaluated vertex (its own colour and coordinates) in the middle of current ones
    glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, 4, 2, [0.2, 0.4, 0.6, 1.0, 0.2, 0.4, 0.6, 1.0])
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, [0.0, 0.0, 0.5, 1.0, 0.0, 0.5])
    glEnable(GL_MAP1_COLOR_4)
    glEnable(GL_MAP1_VERTEX_3)
    glBegin(GL_POINTS)
    glVertex3f(0, 0, 0.5)
    glEvalCoord1f(0.5)
    glVertex3f(1, 1, 0.5)
    glEnd()
    (draw,) = _draws(ctx)
    np.testing.assert_allclose(draw.color, np.float32([blue, (0.2, 0.4, 0.6, 1.0), blue]), atol=1e-6)
