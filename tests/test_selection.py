"""GL_SELECT: hit records against Mesa's fixed function, value by value, and GL's rules
by hand (GL 2.1 section 5.2).

Each scene draws named objects in selection mode on Mesa (PyOpenGL, compatibility
context) and on glfixed; the raw selection buffers must hold the same records: the
same name counts and names exactly, min and max depth within 2^32 * 2e-6 (Mesa
computes window z in float32; GL scales z in [0, 1] by 2^32 - 1).
"""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.constants import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR
from glfixed.constants import GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW
from glfixed.errors import GLError
from mesa_direct import on_glfixed, on_mesa

W, H = 80, 60
DEPTH_ATOL = 2**32 * 2e-6


def _camera(gl, glu, pick=None):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if pick is not None:
        glu.gluPickMatrix(pick[0], pick[1], pick[2], pick[3], (0, 0, W, H))
    glu.gluPerspective(45.0, W / H, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -6.0)


def _square(gl, x, y, z, size=0.5):
    gl.glBegin(gl.GL_QUADS)
    for dx, dy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex3f(x + dx * size, y + dy * size, z)
    gl.glEnd()


def objects(gl, glu, pick=None):
    """Nine named squares at different depths, a tilted one, nested names, a culled
    back face, a point and a line: every name command GL has."""
    _camera(gl, glu, pick)
    gl.glInitNames()
    gl.glPushName(0)
    for i in range(3):
        for j in range(3):
            gl.glLoadName(10 * i + j)
            _square(gl, -1.6 + 1.6 * i, -1.2 + 1.2 * j, -0.8 * i + 0.5 * j)
    gl.glLoadName(100)
    gl.glPushName(7)
    gl.glBegin(gl.GL_TRIANGLES)  # crosses the near plane: clipped, its hit is the clipped part's depths
    gl.glVertex3f(1.5, -0.5, 5.5)
    gl.glVertex3f(2.5, -0.5, 4.0)
    gl.glVertex3f(2.0, 0.5, 0.0)
    gl.glEnd()
    gl.glPopName()
    gl.glLoadName(200)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glBegin(gl.GL_TRIANGLES)  # clockwise: culled, no hit
    gl.glVertex3f(0.0, 0.0, 1.0)
    gl.glVertex3f(0.0, 1.0, 1.0)
    gl.glVertex3f(1.0, 0.0, 1.0)
    gl.glEnd()
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glLoadName(300)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.3, 0.2, 2.0)
    gl.glVertex3f(30.0, 0.0, 0.0)
    gl.glEnd()
    gl.glLoadName(400)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-5.0, 1.7, -1.0)
    gl.glVertex3f(5.0, 1.9, 1.0)
    gl.glEnd()
    gl.glLoadName(500)
    gl.glBegin(gl.GL_LINES)  # outside the view volume
    gl.glVertex3f(-5.0, 9.0, 0.0)
    gl.glVertex3f(5.0, 9.0, 0.0)
    gl.glEnd()
    gl.glPopName()


def raster_positions(gl, glu, pick=None):
    """Named raster positions: valid ones hit at their window z, an invalid one does not,
    glWindowPos always does; glBitmap, glDrawPixels and glCopyPixels make no hit of their
    own (GL 2.1 section 5.2), beside a drawn square."""
    _camera(gl, glu, pick)
    gl.glInitNames()
    gl.glPushName(1)
    gl.glRasterPos3f(0.5, 0.25, 0.5)
    gl.glRasterPos3f(-1.0, 0.75, -1.5)
    gl.glLoadName(2)
    gl.glRasterPos3f(50.0, 0.0, 0.0)  # outside the view volume
    gl.glLoadName(3)
    gl.glWindowPos3f(3.0, 4.0, 0.25)
    gl.glLoadName(4)
    gl.glRasterPos3f(0.0, 0.0, 0.0)
    gl.glLoadName(5)
    gl.glBitmap(8, 1, 0.0, 0.0, 40.0, 0.0, b"\xff")  # moves the raster position, no hit
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\x01\x02\x03\x04")
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glLoadName(6)
    _square(gl, 1.0, 1.0, -1.0)
    gl.glPushName(7)
    gl.glWindowPos2f(3.0, 4.0)
    gl.glPopName()
    gl.glPopName()


def unfilled(gl, glu, pick=None):
    """Named polygons drawn as lines and points: their hits are those of the lines and
    points drawing makes (clipped, culled; no per-vertex edge flags, which Mesa loses
    in selection mode: test_mesa_loses_per_vertex_edge_flags)."""
    _camera(gl, glu, pick)
    gl.glInitNames()
    gl.glPushName(0)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    for i in range(3):
        for j in range(3):
            gl.glLoadName(10 * i + j)
            if (i + j) % 2:
                gl.glFrontFace(gl.GL_CW)  # a back face: its corners
            _square(gl, -1.6 + 1.6 * i, -1.2 + 1.2 * j, -0.8 * i + 0.5 * j)
            gl.glFrontFace(gl.GL_CCW)
    gl.glLoadName(100)
    gl.glBegin(gl.GL_TRIANGLES)  # crosses the near plane: the clipped outline's depths
    gl.glVertex3f(1.5, -0.5, 5.5)
    gl.glVertex3f(2.5, -0.5, 4.0)
    gl.glVertex3f(2.0, 0.5, 0.0)
    gl.glEnd()
    gl.glLoadName(200)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_FRONT)
    _square(gl, 0.0, 0.0, 1.0)  # front-facing, culled: no hit
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glLoadName(300)
    gl.glEdgeFlag(gl.GL_FALSE)  # the current flag, off for every vertex: no edge, no corner, no hit
    _square(gl, 0.0, 0.0, 1.0)
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glPopName()


def clip_planes(gl, glu):
    """A user clip plane cuts the scene: the squares wholly beyond it make no hit, those it
    cuts hit at the depths of their part inside (the plane tilts in depth)."""
    _camera(gl, glu)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (-1.0, 0.0, 0.4, 0.3))  # keeps x <= 0.3 + 0.4 z (these coordinates)
    gl.glEnable(gl.GL_CLIP_PLANE1)
    gl.glInitNames()
    gl.glPushName(0)
    for i in range(3):
        gl.glLoadName(i)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y, z in ((-1.6 + 1.4 * i, -0.5, 0.6), (-0.6 + 1.4 * i, -0.5, -0.6), (-1.1 + 1.4 * i, 0.7, 0.0)):
            gl.glVertex3f(x, y, z)
        gl.glEnd()
    gl.glLoadName(10)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-2.0, 1.0, 0.5)
    gl.glVertex3f(2.0, 1.2, -0.5)
    gl.glEnd()
    gl.glLoadName(11)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(1.5, 0.0, 0.0)  # beyond the plane
    gl.glEnd()
    gl.glPopName()


def picked_at(x, y, size=3.0):
    return lambda gl, glu: objects(gl, glu, (x, y, size, size))


SCENES = {
    "everything": objects,
    "pick_centre": picked_at(W / 2, H / 2),
    "pick_corner_square": picked_at(20, 15),
    "pick_line": picked_at(30, 52),
    "pick_nothing": picked_at(76, 56, 1.0),
    "raster_positions": raster_positions,
    "pick_raster_position": lambda gl, glu: raster_positions(gl, glu, (40.0, 30.0, 4.0, 4.0)),
    "unfilled": unfilled,
    "clip_planes": clip_planes,
    # inside the centre square (x 34.25 .. 45.75) but off its outline: no hit; on its left edge: a hit
    "pick_inside_an_outline": lambda gl, glu: unfilled(gl, glu, (40.0, 30.0, 2.0, 2.0)),
    "pick_an_outline": lambda gl, glu: unfilled(gl, glu, (34.3, 30.0, 2.0, 2.0)),
}


def select_of(scene, size=512):
    def run(gl, glu):
        buf = gl.glSelectBuffer(size)
        gl.glRenderMode(gl.GL_SELECT)
        scene(gl, glu)
        records = gl.glRenderMode(gl.GL_RENDER)
        return np.array(buf, np.int64), [(r.near, r.far, list(r.names)) for r in records]

    return run


def records_of(buf: np.ndarray, count: int) -> list[tuple[int, int, list[int]]]:
    out, i = [], 0
    for _ in range(count):
        n = int(buf[i])
        out.append((int(buf[i + 1]), int(buf[i + 2]), [int(v) for v in buf[i + 3:i + 3 + n]]))
        i += 3 + n
    return out


@pytest.fixture(scope="module")
def glfixed_context():
    ctx = glfixed.create_context(W, H, backend="cpu")
    yield ctx
    ctx.release()


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", list(SCENES))
def test_hit_records_match_mesa(glfixed_context, name):
    (mesa_buf, mesa_records), _ = on_mesa(select_of(SCENES[name]), W, H)
    (our_buf, our_records), image = on_glfixed(glfixed_context, select_of(SCENES[name]))
    assert [r[2] for r in our_records] == [r[2] for r in mesa_records]
    expected, actual = records_of(mesa_buf, len(mesa_records)), records_of(our_buf, len(our_records))
    for e, a in zip(expected, actual):
        assert a[2] == e[2]
        assert abs(a[0] - e[0]) <= DEPTH_ATOL and abs(a[1] - e[1]) <= DEPTH_ATOL, f"{a} vs Mesa {e}"
    # PyOpenGL's records: depths as floats
    for (near, far, _), (zmin, zmax, _) in zip(our_records, actual):
        assert near == pytest.approx(zmin / (2**32 - 1)) and far == pytest.approx(zmax / (2**32 - 1))
    assert not image[..., :3].any(), "selection drew something"
    if name == "everything":
        assert len(mesa_records) == 12, "the scene exercises fewer cases than it means to"
    if name == "pick_nothing":
        assert mesa_records == []
    if name == "raster_positions":
        assert [r[2] for r in mesa_records] == [[1], [3], [4], [6], [6, 7]]
    if name == "clip_planes":
        assert [r[2] for r in mesa_records] == [[0], [1], [10]]
    if name == "unfilled":
        assert [r[2] for r in mesa_records] == [[n] for n in (0, 1, 2, 10, 11, 12, 20, 21, 22, 100)]
    if name == "pick_inside_an_outline":
        assert mesa_records == []
    if name == "pick_an_outline":
        assert [r[2] for r in mesa_records] == [[11]]
    if name == "pick_raster_position":  # the pick matrix moves the raster positions out but the centre one
        assert [r[2] for r in mesa_records] == [[3], [4], [6, 7]]


def test_comparison_is_not_vacuous():
    """The scenes pick different things, so matching Mesa on each means something."""
    names = {n: [r[2] for r in on_glfixed_records(SCENES[n])] for n in SCENES}
    assert names["pick_centre"] == [[11]]
    assert names["pick_corner_square"] == [[0]]
    assert names["pick_line"] == [[400]]


def on_glfixed_records(scene):
    ctx = glfixed.create_context(W, H, backend="cpu")
    try:
        return on_glfixed(ctx, select_of(scene))[0][1]
    finally:
        ctx.release()


# -- GL's rules, by hand ---------------------------------------------------------------------------


@pytest.fixture
def gl(glfixed_context):
    import glfixed.gl as gl

    glfixed_context.make_current()
    glfixed_context.reset_state()
    gl.glViewport(0, 0, W, H)
    yield gl
    assert gl.glGetError() == GL_NO_ERROR


def _points(gl, *zs):
    gl.glBegin(gl.GL_POINTS)
    for z in zs:
        gl.glVertex3f(0.0, 0.0, z)
    gl.glEnd()


def test_hit_depths_are_scaled_by_2_32_minus_1(gl):
    buf = gl.glSelectBuffer(32)
    assert gl.glRenderMode(gl.GL_SELECT) == 0
    gl.glPushName(5)
    _points(gl, 0.5, -0.25)  # window z 0.75 and 0.375 (identity matrices, depth range [0, 1])
    gl.glLoadName(6)
    _points(gl, 1.0)  # on the far plane: inside, depth exactly 1 (Mesa writes 0 here)
    gl.glLoadName(7)
    _points(gl, -1.0, 3.0)  # the second point is outside: only z = 0 counts
    records = gl.glRenderMode(gl.GL_RENDER)
    scale = 2**32 - 1
    assert list(buf[:15]) == [1, round(0.375 * scale), round(0.75 * scale), 5,
                              1, scale, scale, 6,
                              1, 0, 0, 7, 0, 0, 0]
    assert len(records) == 3 and records[0].names == [5] and records[1].near == 1.0
    assert tuple(records[0]) == (round(0.375 * scale) / scale, round(0.75 * scale) / scale, [5])


def test_records_are_written_when_names_change_and_at_the_end(gl):
    buf = gl.glSelectBuffer(64)
    gl.glRenderMode(gl.GL_SELECT)
    _points(gl, 0.0)  # empty name stack: a record with no names
    gl.glInitNames()
    gl.glPushName(1)
    gl.glPushName(2)
    _points(gl, 0.0)
    gl.glPopName()  # record [1, 2]
    gl.glPushName(3)  # no hit since the pop: no record
    gl.glLoadName(4)
    _points(gl, 0.0)
    assert gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH) == 2
    records = gl.glRenderMode(gl.GL_RENDER)  # record [1, 4]
    assert [r.names for r in records] == [[], [1, 2], [1, 4]]
    half = round(0.5 * (2**32 - 1))
    assert list(buf[:14]) == [0, half, half, 2, half, half, 1, 2, 2, half, half, 1, 4, 0]
    assert gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH) == 0 and gl.glGetIntegerv(gl.GL_RENDER_MODE) == gl.GL_RENDER


def test_overflow_returns_minus_one_and_keeps_what_fitted(gl, glfixed_context):
    buf = gl.glSelectBuffer(5, np.full(5, 99, np.uint32))
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(1)
    gl.glPushName(2)
    _points(gl, 0.0)
    gl.glLoadName(3)
    _points(gl, 0.0)
    with pytest.raises(GLError) as error:
        gl.glRenderMode(gl.GL_RENDER)
    assert error.value.code == GL_STACK_OVERFLOW
    half = round(0.5 * (2**32 - 1))
    assert list(buf) == [2, half, half, 1, 2]
    gl.glSelectBuffer(5, buf)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(1)
    _points(gl, 0.0)
    assert glfixed_context.tracker.set_render_mode(gl.GL_RENDER) == 1  # what GL's glRenderMode returns


def test_selection_draws_nothing_not_even_clears(gl, glfixed_context):
    gl.glClearColor(1.0, 0.0, 0.0, 1.0)
    gl.glSelectBuffer(16)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in ((-1, -1), (1, -1), (0, 1)):
        gl.glVertex2f(*v)
    gl.glEnd()
    assert len(gl.glRenderMode(gl.GL_RENDER)) == 1
    assert not glfixed_context.image()[..., :3].any()


def test_name_stack_commands_outside_select_mode_do_nothing(gl):
    gl.glPopName()
    gl.glLoadName(3)
    gl.glPushName(1)
    gl.glInitNames()
    assert gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH) == 0


@pytest.mark.parametrize("call, error", [
    (lambda gl: gl.glPopName(), GL_STACK_UNDERFLOW),
    (lambda gl: gl.glLoadName(3), GL_INVALID_OPERATION),
    (lambda gl: [gl.glPushName(i) for i in range(65)], GL_STACK_OVERFLOW),
    (lambda gl: gl.glSelectBuffer(8), GL_INVALID_OPERATION),
    (lambda gl: gl.glRenderMode(0x1234), GL_INVALID_ENUM),
    (lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glPushName(1), gl.glEnd()), GL_INVALID_OPERATION),
])
def test_errors_in_select_mode(gl, call, error):
    gl.glSelectBuffer(16)
    gl.glRenderMode(gl.GL_SELECT)
    call(gl)
    assert gl.glGetError() == error
    assert gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH) == (64 if error == GL_STACK_OVERFLOW else 0)
    gl.glRenderMode(gl.GL_RENDER)


def test_buffer_errors_and_queries(gl):
    gl.glRenderMode(gl.GL_SELECT)
    assert gl.glGetError() == GL_INVALID_OPERATION  # no select buffer yet
    gl.glRenderMode(gl.GL_FEEDBACK)
    assert gl.glGetError() == GL_INVALID_OPERATION
    gl.glSelectBuffer(-1)
    assert gl.glGetError() == GL_INVALID_VALUE
    gl.glFeedbackBuffer(8, 0x1234)
    assert gl.glGetError() == GL_INVALID_ENUM
    gl.glSelectBuffer(24)
    gl.glFeedbackBuffer(7, gl.GL_3D_COLOR)
    assert gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE) == 24
    assert gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_SIZE) == 7
    assert gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_TYPE) == gl.GL_3D_COLOR
    assert gl.glGetIntegerv(gl.GL_MAX_NAME_STACK_DEPTH) == 64
    gl.glRenderMode(gl.GL_FEEDBACK)
    assert gl.glGetIntegerv(gl.GL_RENDER_MODE) == gl.GL_FEEDBACK
    gl.glFeedbackBuffer(7, gl.GL_2D)
    assert gl.glGetError() == GL_INVALID_OPERATION
    gl.glRenderMode(gl.GL_RENDER)


def test_name_commands_compile_into_display_lists(gl):
    buf = gl.glSelectBuffer(32)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glRenderMode(gl.GL_SELECT)  # not compiled: runs now
    gl.glPushName(9)
    _points(gl, 0.0)
    gl.glPopName()
    gl.glEndList()
    assert gl.glGetIntegerv(gl.GL_RENDER_MODE) == gl.GL_SELECT
    gl.glCallList(lst)
    records = gl.glRenderMode(gl.GL_RENDER)
    assert [r.names for r in records] == [[9]]
    assert buf[3] == 9


def test_pick_matrix_by_hand(gl):
    from glfixed.glu import gluPickMatrix

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gluPickMatrix(30.0, 20.0, 4.0, 2.0, (10, 5, 80, 60))
    m = np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)).T
    # window (30, 20) maps to the centre; a 4 x 2 region fills the viewport
    sx, sy = 80 / 4.0, 60 / 2.0
    tx, ty = (80 - 2 * (30 - 10)) / 4.0, (60 - 2 * (20 - 5)) / 2.0
    np.testing.assert_allclose(m, [[sx, 0, 0, tx], [0, sy, 0, ty], [0, 0, 1, 0], [0, 0, 0, 1]], atol=1e-6)
    gluPickMatrix(30.0, 20.0, 0.0, 2.0, (10, 5, 80, 60))  # no region: no change, no error
    np.testing.assert_allclose(np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)).T, m)
    gl.glMatrixMode(gl.GL_MODELVIEW)


@pytest.mark.needs("legacy", "glu")
def test_pick_matrix_matches_libglu():
    def run(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPickMatrix(33.5, 21.25, 5.0, 3.0, (2, 3, 70, 50))
        return np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), np.float64)

    ctx = glfixed.create_context(W, H, backend="cpu")
    try:
        ours = on_glfixed(ctx, run)[0]
    finally:
        ctx.release()
    np.testing.assert_allclose(ours, on_mesa(run, W, H)[0], rtol=0, atol=1e-6)


def test_evaluated_surfaces_and_nurbs_are_picked(gl):
    """Evaluated vertices take the same path as glVertex: a pick hits a glEvalMesh2 patch and
    a GLU NURBS surface where they are drawn, and misses them elsewhere."""
    from glfixed import glu

    def pick(x, y):
        buf = gl.glSelectBuffer(64)
        gl.glRenderMode(gl.GL_SELECT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPickMatrix(x, y, 2.0, 2.0, (0, 0, W, H))
        gl.glOrtho(-2.0, 2.0, -1.5, 1.5, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glInitNames()
        gl.glPushName(1)
        ctrl = np.array([[[-1.9, -1.4, 0], [-1.9, -0.2, 0]], [[-0.2, -1.4, 0], [-0.2, -0.2, 0]]], np.float32)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, ctrl)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glMapGrid2f(3, 0.0, 1.0, 3, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 3, 0, 3)
        gl.glLoadName(2)
        nurb = glu.gluNewNurbsRenderer()
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, [0, 0, 1, 1], [0, 0, 1, 1], -ctrl[::-1, ::-1], gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)
        return [r.names for r in gl.glRenderMode(gl.GL_RENDER)]

    assert pick(10, 10) == [[1]]
    assert pick(W - 10, H - 10) == [[2]]
    assert pick(W - 10, 10) == []


def test_raster_positions_hit_and_pixel_commands_draw_nothing(gl, glfixed_context):
    """glRasterPos (valid) and glWindowPos hit at the raster position's window z; glBitmap,
    glDrawPixels and glCopyPixels draw nothing and hit nothing; glBitmap still moves the
    raster position."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    buf = gl.glSelectBuffer(32)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(1)
    gl.glRasterPos3f(0.0, 0.0, 0.5)  # identity matrices: window z 0.75
    gl.glRasterPos3f(0.5, 0.5, -0.5)  # 0.25
    gl.glLoadName(2)
    gl.glRasterPos3f(0.0, 0.0, 1.5)  # invalid: no hit
    gl.glBitmap(8, 1, 0.0, 0.0, 1.0, 1.0, b"\xff")
    gl.glLoadName(3)
    gl.glWindowPos3f(10.0, 10.0, 0.5)
    gl.glLoadName(4)
    gl.glBitmap(8, 1, 0.0, 0.0, 2.5, -1.0, b"\xff")
    gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_FLOAT, np.ones(16, np.float32))
    gl.glCopyPixels(0, 0, 4, 4, gl.GL_COLOR)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION), [12.5, 9.0, 0.5, 1.0])
    records = gl.glRenderMode(gl.GL_RENDER)
    scale = 2**32 - 1
    assert list(buf[:9]) == [1, round(0.25 * scale), round(0.75 * scale), 1, 1, round(0.5 * scale),
                             round(0.5 * scale), 3, 0]
    assert [r.names for r in records] == [[1], [3]]
    assert not glfixed_context.image().any(), "a pixel command drew in selection mode"


def test_unfilled_polygons_hit_by_their_flagged_edges_and_corners(gl):
    """A polygon drawn as points hits at its flagged corners' depths only; one drawn as
    lines whose edges are all flagged off makes no hit (GL 2.1 sections 3.5.4, 5.2)."""
    buf = gl.glSelectBuffer(32)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(1)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glBegin(gl.GL_TRIANGLES)
    for flag, (x, y, z) in zip((True, False, True), ((0, 0, 0.5), (0.5, 0, -0.5), (0, 0.5, 0.0))):
        gl.glEdgeFlag(flag)
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glLoadName(2)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in ((0, 0), (0.5, 0), (0, 0.5)):
        gl.glEdgeFlag(False)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEdgeFlag(True)
    gl.glLoadName(3)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glBegin(gl.GL_TRIANGLES)  # filled: every corner counts, whatever the flags
    for x, y, z in ((0, 0, 0.5), (0.5, 0, -0.5), (0, 0.5, 0.0)):
        gl.glEdgeFlag(False)
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glEdgeFlag(True)
    records = gl.glRenderMode(gl.GL_RENDER)
    scale = 2**32 - 1
    # window z = (z + 1) / 2: the corners at z 0.5 and 0 (0.75, 0.5); the unflagged one at -0.5 is no point
    assert [r.names for r in records] == [[1], [3]]
    assert list(buf[:8]) == [1, round(0.5 * scale), round(0.75 * scale), 1, 1, round(0.25 * scale),
                             round(0.75 * scale), 3]


@pytest.mark.needs("legacy")
def test_mesa_loses_per_vertex_edge_flags(glfixed_context):
    """Measured on Mesa 22.3.6: in selection mode, as in feedback mode, edge flags given per
    vertex count as off (even all on): a polygon drawn as lines with them makes no hit.
    glfixed hits by the flagged edges, as GL says."""
    def scene(gl, glu):
        _camera(gl, glu)
        gl.glPushName(1)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_QUADS)
        for dx, dy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            gl.glEdgeFlag(gl.GL_TRUE)
            gl.glVertex3f(0.5 * dx, 0.5 * dy, 0.0)
        gl.glEnd()
        gl.glPopName()

    (_, mesa_records), _ = on_mesa(select_of(scene), W, H)
    (_, our_records), _ = on_glfixed(glfixed_context, select_of(scene))
    assert mesa_records == []
    assert [r[2] for r in our_records] == [[1]]
