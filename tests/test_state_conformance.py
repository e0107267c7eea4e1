"""glfixed's GL state machine where the differential fuzzer (tests/fuzz) found it parting from Mesa.

One test per finding, with the expected values from the GL 2.1 specification
(and Mesa's measured behaviour where the specification leaves the choice open),
so each fix stays fixed without the fuzzer finding it again.
"""

from __future__ import annotations

import numpy as np
import pytest

from glfixed.context import Context
from glfixed.gl import *  # noqa: F403
from glfixed.gl import _current

BACKENDS = ("egl", "cpu", "legacy")  # as in tests/conftest.py

INT_MAX = 2**31 - 1


@pytest.fixture
def gl():
    """The tracker alone: these are state queries."""
    context = Context(None, "none", 8, 8)  # type: ignore[arg-type]
    context.make_current()
    yield context
    _current.make_current(None)


def test_integer_normals_map_to_unit_range(gl):
    # GL 2.1 table 2.9: a signed b-bit integer c becomes (2c + 1) / (2^b - 1)
    glNormal3s(6858, -29219, 32767)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL),
                               [(2 * 6858 + 1) / 65535, (2 * -29219 + 1) / 65535, 1.0], rtol=1e-6)
    glNormal3iv((INT_MAX, 0, -(2**31)))
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), [1.0, 1 / (2**32 - 1), -1.0], rtol=1e-6)


def test_get_integer_maps_normals_colours_and_depth_clear(gl):
    # GL 2.1 6.1.2: colour components, normal coordinates and the depth clear value map
    # to the integer range; Mesa truncates the single-precision value times 2^31 - 1
    assert list(glGetIntegerv(GL_CURRENT_NORMAL)) == [0, 0, INT_MAX]
    assert list(glGetIntegerv(GL_LIGHT_MODEL_AMBIENT)) == [int(np.float32(0.2) * np.float64(INT_MAX))] * 3 + [INT_MAX]
    glClearColor(0.5, 0.0, 1.0, 0.25)
    assert list(glGetIntegerv(GL_COLOR_CLEAR_VALUE)) == [INT_MAX // 2, 0, INT_MAX, int(0.25 * INT_MAX)]
    glClearDepth(0.3)  # kept in double precision
    assert glGetIntegerv(GL_DEPTH_CLEAR_VALUE) == int(0.3 * INT_MAX)


def test_get_integer_rounds_halves_away_from_zero(gl):
    # GL 2.1 6.1.2: other values round to the nearest integer; Mesa sends halves away from zero
    for value, expected in ((2.5, 3), (3.5, 4), (-2.5, -3), (2.49, 2)):
        glFogf(GL_FOG_START, value)
        assert glGetIntegerv(GL_FOG_START) == expected


def test_pixel_store_float_rounds(gl):
    # glPixelStoref rounds to the nearest integer (Mesa: halves away from zero), it does not truncate
    for value, expected in ((1.5, 2), (2.5, 3), (0.49, 0), (3.6, 4)):
        glPixelStoref(GL_UNPACK_ROW_LENGTH, value)
        assert glGetIntegerv(GL_UNPACK_ROW_LENGTH) == expected


def test_pixel_store_reads_back(gl):
    # glGet of a pixel store parameter reads what glPixelStore set, not the default
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glPixelStorei(GL_PACK_SKIP_ROWS, 2)
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == 1
    assert glGetIntegerv(GL_PACK_SKIP_ROWS) == 2


def test_light_model_flags_are_booleans(gl):
    # LOCAL_VIEWER and TWO_SIDE are booleans: any non-zero value reads back as 1 (GL_TRUE)
    glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, (-1,))
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.5)
    assert glGetFloatv(GL_LIGHT_MODEL_TWO_SIDE) == 1.0
    assert glGetFloatv(GL_LIGHT_MODEL_LOCAL_VIEWER) == 1.0
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0)
    assert glGetFloatv(GL_LIGHT_MODEL_TWO_SIDE) == 0.0


def test_texture_limits_and_error_order_are_mesas(gl):
    # GL_MAX_TEXTURE_SIZE is Mesa's 16384, so levels 0..14 exist; each level's limit halves
    assert glGetIntegerv(GL_MAX_TEXTURE_SIZE) == 16384
    glBindTexture(GL_TEXTURE_2D, 1)
    glTexImage2D(GL_TEXTURE_2D, 14, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None)
    assert glGetError() == GL_NO_ERROR
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGB, 2049, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None)
    assert glGetError() == GL_INVALID_VALUE
    # GL does not rank errors; Mesa checks the level before the type, the size before the format
    glTexImage2D(GL_TEXTURE_2D, 15, GL_RGB, 1, 1, 0, GL_RGB, GL_DOUBLE, None)
    assert glGetError() == GL_INVALID_VALUE
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, -1, 1, 0, 0x1234, GL_UNSIGNED_BYTE, None)
    assert glGetError() == GL_INVALID_VALUE
    # glTexSubImage: a missing level (GL_INVALID_OPERATION) before a bad format
    glTexSubImage2D(GL_TEXTURE_2D, 5, 0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, bytes(4))
    assert glGetError() == GL_INVALID_OPERATION


def test_get_reads_client_array_enables(gl):
    # the glGet reference page lists GL_VERTEX_ARRAY ... GL_TEXTURE_COORD_ARRAY among its pnames
    assert glGetBooleanv(GL_COLOR_ARRAY) is False
    glEnableClientState(GL_COLOR_ARRAY)
    assert glGetBooleanv(GL_COLOR_ARRAY) is True
    assert glGetIntegerv(GL_COLOR_ARRAY) == 1
    assert glGetError() == GL_NO_ERROR


def test_read_pixels_packs_as_pyopengl_does():
    import glfixed

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        glClearColor(1.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        assert glReadPixels(0, 0, 0, 0, GL_RGB, GL_UNSIGNED_BYTE) == b""  # an empty block, not an exception
        assert glReadPixels(0, 0, 2, 1, GL_RGB, GL_UNSIGNED_BYTE) == bytes([255, 0, 0] * 2)
        glPixelStorei(GL_PACK_ALIGNMENT, 4)
        glPixelStorei(GL_PACK_ROW_LENGTH, 5)
        glPixelStorei(GL_PACK_SKIP_ROWS, 1)
        glPixelStorei(GL_PACK_SKIP_PIXELS, 1)
        # PyOpenGL's glReadPixels sets the alignment to 1 (and the swap, LSB-first and 3D
        # parameters to 0) before the call and leaves the row length and skips: rows 15 bytes
        # apart (5 pixels of 3 bytes), one row and one pixel skipped (GL 2.1 section 4.3.2)
        data = glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE)
        assert [glGetIntegerv(p) for p in (GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
                                          GL_PACK_SKIP_PIXELS)] == [1, 5, 1, 1]
        assert len(data) == 3 * 15
        for row in range(2):
            start = (1 + row) * 15 + 3
            assert data[start : start + 9] == bytes([255, 0, 0] * 3)
            assert data[(1 + row) * 15 : start] == bytes(3)
        assert data[:15] == bytes(15)
    finally:
        ctx.release()


def test_integer_queries_map_secondary_colours(gl):
    # GL 2.1 6.1.2: colours map to the integer range, 1.0 to 2^31 - 1 (Mesa: the same)
    assert list(glGetIntegerv(GL_CURRENT_SECONDARY_COLOR)) == [0, 0, 0, 2**31 - 1]
    assert list(glGetIntegerv(GL_CURRENT_RASTER_SECONDARY_COLOR)) == [0, 0, 0, 2**31 - 1]


def test_polygon_offset_with_a_bad_value_changes_nothing(gl):
    glPolygonOffset(2.0, 3.0)
    with pytest.raises(ValueError):
        glPolygonOffset(5.0, "x")
    assert glGetFloatv(GL_POLYGON_OFFSET_FACTOR) == 2.0 and glGetFloatv(GL_POLYGON_OFFSET_UNITS) == 3.0


def test_glu_objects_are_checked(gl):
    from glfixed.glu import gluBeginCurve, gluTessVertex

    with pytest.raises(TypeError, match="gluNewTess"):
        gluTessVertex(None, (0.0, 0.0, 0.0))
    with pytest.raises(TypeError, match="gluNewNurbsRenderer"):
        gluBeginCurve("a nurbs")


def test_names_continue_after_the_largest_like_mesa(gl):
    # GL asks only for unused names; Mesa (hence glfixed) never hands out a deleted one again
    assert glGenTextures(1) == 1
    assert list(glGenTextures(3)) == [2, 3, 4]
    glDeleteTextures([1, 2])
    assert glGenTextures(1) == 5
    glBindTexture(GL_TEXTURE_2D, 9)  # binding a new name uses it too
    assert glGenTextures(1) == 10
    first = glGenLists(2)
    assert (first, glIsList(first), glIsList(first + 1)) == (1, True, True)  # GL 2.1 5.4: empty lists exist
    glDeleteLists(first, 2)
    glNewList(7, GL_COMPILE)
    glEndList()
    assert glGenLists(1) == 8


def test_color_material_face_and_mode_read_back(gl):
    glColorMaterial(GL_BACK, GL_DIFFUSE)
    assert glGetIntegerv(GL_COLOR_MATERIAL_FACE) == GL_BACK
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_DIFFUSE


def test_hints_are_validated_and_recorded(gl):
    # GL_INVALID_ENUM for an unknown target or mode (the glHint page); the value reads back
    glHint(GL_FRONT, GL_NICEST)
    assert glGetError() == GL_INVALID_ENUM
    glHint(GL_FOG_HINT, GL_FRONT)
    assert glGetError() == GL_INVALID_ENUM
    assert glGetIntegerv(GL_FOG_HINT) == GL_DONT_CARE
    glPushAttrib(GL_HINT_BIT)
    glHint(GL_FOG_HINT, GL_NICEST)
    assert glGetIntegerv(GL_FOG_HINT) == GL_NICEST
    glPopAttrib()
    assert glGetIntegerv(GL_FOG_HINT) == GL_DONT_CARE
    assert glGetError() == GL_NO_ERROR


def test_drawing_arrays_without_the_vertex_array_draws_nothing(gl):
    # no vertex array: no vertices, no error (GL 2.1 section 2.8, as Mesa does)
    glColorPointer(4, GL_FLOAT, 0, np.full((3, 4), 0.5, np.float32))
    glEnableClientState(GL_COLOR_ARRAY)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, np.arange(3, dtype=np.uint32))
    assert glGetError() == GL_NO_ERROR
    assert gl.tracker.take_commands() == []
    glDrawArrays(0x99, 0, 3)  # the mode is still checked
    assert glGetError() == GL_INVALID_ENUM


def test_pointer_errors_in_mesas_order(gl):
    # GL does not rank errors; Mesa checks a gl*Pointer's stride before its type before its size
    glColorPointer(3, 0x1234, -1, bytes(64))
    assert glGetError() == GL_INVALID_VALUE
    glColorPointer(5, 0x1234, 0, bytes(64))
    assert glGetError() == GL_INVALID_ENUM


def test_call_lists_with_negative_n_is_invalid_value(gl):
    glCallLists(-1, GL_UNSIGNED_BYTE, bytes(4))
    assert glGetError() == GL_INVALID_VALUE
    glCallLists(-1, GL_DOUBLE, bytes(4))  # the type is checked first (Mesa's order)
    assert glGetError() == GL_INVALID_ENUM


def test_get_error_between_begin_and_end(gl):
    # GL 2.1 section 2.5: glGetError there records GL_INVALID_OPERATION and returns 0
    glBegin(GL_POINTS)
    assert glGetError() == GL_NO_ERROR
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION


def test_generate_mipmap_runs_at_once_while_a_list_compiles(gl):
    # GL 3.0 section 5.4: glGenerateMipmap is not compiled into display lists
    glNewList(1, GL_COMPILE)
    glGenerateMipmap(GL_TEXTURE_2D)  # texture 0 has no image: the error comes now
    assert glGetError() == GL_INVALID_OPERATION
    glEndList()


def test_material_color_indexes_read_back(gl):
    # glGetMaterial answers GL_COLOR_INDEXES (initially 0, 1, 1) like the other material parameters
    assert list(glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES)) == [0.0, 1.0, 1.0]
    glMaterialfv(GL_BACK, GL_COLOR_INDEXES, (2.0, 3.0, 4.0))
    assert list(glGetMaterialfv(GL_BACK, GL_COLOR_INDEXES)) == [2.0, 3.0, 4.0]
    assert list(glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES)) == [0.0, 1.0, 1.0]
    assert glGetError() == GL_NO_ERROR


def test_nan_is_accepted_where_mesa_accepts_it(gl):
    # GL 2.1 2.1.1: non-numbers give unspecified results but must not stop the GL; the range
    # checks are the reference pages' comparisons, which NaN passes, as in Mesa
    nan = float("nan")
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, nan)
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, nan)
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, nan)
    glMaterialf(GL_FRONT, GL_SHININESS, nan)
    glPointSize(nan)
    glLineWidth(nan)
    assert glGetError() == GL_NO_ERROR
    assert np.isnan(glGetFloatv(GL_POINT_SIZE)) and np.isnan(glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF))
    assert gl.tracker.render_state().point_size == 1.0  # what the backends draw with
    # clamped values: NaN becomes 0, as Mesa stores it
    glClearColor(nan, 0.5, 2.0, -1.0)
    assert list(glGetFloatv(GL_COLOR_CLEAR_VALUE)) == [0.0, 0.5, 1.0, 0.0]
    glClearDepth(nan)
    glAlphaFunc(GL_LESS, nan)
    assert glGetFloatv(GL_DEPTH_CLEAR_VALUE) == 0.0 and glGetFloatv(GL_ALPHA_TEST_REF) == 0.0
    glPointSize(0.0)
    assert glGetError() == GL_INVALID_VALUE


def test_call_list_zero(gl):
    # GL_INVALID_VALUE called directly, as in Mesa; compiled, it is recorded and replays silently
    glCallList(0)
    assert glGetError() == GL_INVALID_VALUE
    glNewList(3, GL_COMPILE)
    glCallList(0)
    glEndList()
    assert glGetError() == GL_NO_ERROR
    glCallList(3)
    assert glGetError() == GL_NO_ERROR


def test_list_base_is_not_allowed_between_begin_and_end(gl):
    # GL 2.1 2.6.3 lists what may come between glBegin and glEnd; glListBase is not there
    glBegin(GL_POINTS)
    glListBase(3)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert gl.tracker.lists.base == 0


@pytest.mark.xfail(strict=True, reason="README Known limits: glMaterial between glBegin and glEnd applies to the "
                                       "whole primitive (GL lights each vertex with the material current at it)")
def test_material_between_begin_and_end_changes_only_later_vertices():
    import glfixed

    ctx = glfixed.create_context(4, 1, backend="cpu")
    try:
        glEnable(GL_LIGHTING)  # no lights: colour = scene ambient (0.2) x material ambient
        glBegin(GL_POINTS)
        glVertex2f(-0.75, 0.0)  # pixel 0: ambient 0.2 -> 0.04 -> 10
        glMaterialfv(GL_FRONT, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        glVertex2f(0.75, 0.0)  # pixel 3: ambient 0 -> 0
        glEnd()
        row = ctx.read_color()[0]
        assert (int(row[0, 0]), int(row[3, 0])) == (10, 0)
    finally:
        ctx.release()


def test_call_lists_takes_every_gl_name_type(gl):
    # GL 2.1 5.4: GL_FLOAT names, and GL_2_BYTES .. GL_4_BYTES (big-endian bytes per name)
    glNewList(258, GL_COMPILE)
    glShadeModel(GL_FLAT)
    glEndList()
    for type_, data in ((GL_FLOAT, np.array([258.0], np.float32).tobytes()), (GL_2_BYTES, bytes([1, 2])),
                        (GL_3_BYTES, bytes([0, 1, 2])), (GL_4_BYTES, bytes([0, 0, 1, 2]))):
        glShadeModel(GL_SMOOTH)
        glCallLists(1, type_, data)
        assert glGetError() == GL_NO_ERROR
        assert glGetIntegerv(GL_SHADE_MODEL) == GL_FLAT, type_
    glCallLists(0, GL_TEXTURE_2D, b"")
    assert glGetError() == GL_INVALID_ENUM


def test_an_infinite_rotation_angle_is_no_exception(gl):
    # GL 2.1 2.1.1: non-numbers give unspecified results but must not stop the GL
    glRotatef(float("inf"), 0.0, 0.0, 1.0)
    assert glGetError() == GL_NO_ERROR
    assert np.isnan(glGetFloatv(GL_MODELVIEW_MATRIX)[0, 0])


def test_attributes_after_the_last_vertex_of_a_listed_primitive_become_current(gl):
    # GL 2.1 2.7: glColor/glNormal/glTexCoord set the current values wherever they come, so a
    # called list leaves the last ones current (Mesa 22.3.6 keeps those of the last vertex, or
    # answers with memory it never wrote where the primitive has no vertex: README Known limits)
    glNewList(1, GL_COMPILE)
    glBegin(GL_TRIANGLES)
    glColor4f(0.0, 1.0, 0.0, 1.0)
    glVertex3f(0.0, 0.0, 0.0)
    glColor4f(0.25, 0.5, 0.75, 0.5)
    glNormal3f(1.0, 0.0, 0.0)
    glEnd()
    glBegin(GL_POINTS)
    glTexCoord2f(0.5, 0.25)
    glEnd()
    glEndList()
    assert list(glGetFloatv(GL_CURRENT_COLOR)) == [1.0, 1.0, 1.0, 1.0]  # compiled, not executed
    glCallList(1)
    assert list(glGetFloatv(GL_CURRENT_COLOR)) == [0.25, 0.5, 0.75, 0.5]
    assert list(glGetFloatv(GL_CURRENT_NORMAL)) == [1.0, 0.0, 0.0]
    assert list(glGetFloatv(GL_CURRENT_TEXTURE_COORDS)) == [0.5, 0.25, 0.0, 1.0]


@pytest.mark.parametrize("backend", BACKENDS)
def test_points_snap_to_the_subpixel_grid_before_the_centre_rule(render, backend):
    # GL 2.1 3.4 centres a width-1 point on floor(yw) + 1/2, with yw carrying GL_SUBPIXEL_BITS
    # (8 on llvmpipe) of fraction: yw = 11.5 + 11.5 * 0.8260635 = 20.99973 snaps to 21.0
    y = float(np.float32(0.8260635))

    def scene():
        glColor4f(1.0, 1.0, 1.0, 1.0)
        glBegin(GL_POINTS)
        glVertex2f(0.0, y)
        glEnd()

    image = render(backend, scene, (31, 23)).image
    lit = np.argwhere(image[..., 3] != 0)
    assert lit.tolist() == [[23 - 1 - 21, 15]], lit  # image row 0 is the top


@pytest.mark.parametrize("mode, now", [(GL_COMPILE, False), (GL_COMPILE_AND_EXECUTE, True)])
def test_a_compiled_array_draw_reports_its_errors_when_the_list_is_called(gl, mode, now):
    # GL 2.1 5.4: a compiled command's errors are the list's (Mesa: and at once under COMPILE_AND_EXECUTE),
    # in Mesa's order (the mode before the count); glDrawElements' bad index type is GL_INVALID_ENUM
    # (the glDrawElements page; Mesa says GL_INVALID_VALUE there: README Known limits)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, np.zeros(12, np.float32))
    for draw, code in ((lambda: glDrawArrays(GL_FRONT, 0, -1), GL_INVALID_ENUM),
                       (lambda: glDrawArrays(GL_POINTS, 0, -1), GL_INVALID_VALUE),
                       (lambda: glDrawElements(GL_POINTS, 1, GL_FLOAT, np.zeros(1, np.uint32)), GL_INVALID_ENUM),
                       (lambda: (glBegin(GL_POINTS), glDrawArrays(GL_POINTS, 0, 1), glEnd()), GL_INVALID_OPERATION)):
        glNewList(1, mode)
        draw()
        assert glGetError() == (code if now else GL_NO_ERROR)
        glEndList()
        glCallList(1)
        assert (glGetError(), glGetError()) == (code, GL_NO_ERROR)


def test_a_compiled_array_draw_keeps_the_arrays_of_compile_time():
    # GL 2.1 5.4: the arrays are dereferenced when the draw is compiled, not when the list is called
    import glfixed

    ctx = glfixed.create_context(4, 1, backend="cpu")
    try:
        positions = np.array([-0.75, 0.0, 0.0], np.float32)  # pixel 0 of 4
        glEnableClientState(GL_VERTEX_ARRAY)
        glVertexPointer(3, GL_FLOAT, 0, positions)
        glNewList(1, GL_COMPILE)
        glDrawArrays(GL_POINTS, 0, 1)
        glEndList()
        positions[0] = 0.75  # pixel 3
        glCallList(1)
        assert glGetError() == GL_NO_ERROR
        lit = ctx.read_color()[0, :, 0] > 0
        assert lit.tolist() == [True, False, False, False]
    finally:
        ctx.release()


_NON_FINITE_MODELVIEW = """
import sys, glfixed
from glfixed.gl import *
for backend in sys.argv[1:]:
    for m in ([float("nan")] + [0.0] * 15, [float("inf")] + [0.0] * 15, [float("inf")] * 16):
        ctx = glfixed.create_context(8, 8, backend=backend)
        glLoadMatrixf(m)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glBegin(GL_TRIANGLES)
        glVertex2f(0, 0); glVertex2f(1, 0); glVertex2f(0, 1)
        glEnd()
        ctx.read_color()
        assert glGetError() == GL_NO_ERROR
        ctx.release()
"""


@pytest.mark.needs("egl", "legacy")
def test_a_non_finite_modelview_draws_lit_without_stopping():
    # GL 2.1 2.1.1: non-finite values give unspecified results but must not interrupt the GL (the
    # normal matrix's pseudo-inverse of an infinite matrix never returned); a subprocess, so a hang fails
    import subprocess
    import sys

    result = subprocess.run([sys.executable, "-c", _NON_FINITE_MODELVIEW, "egl", "cpu", "legacy"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_singular_modelview_lights_with_the_identity_normal_matrix(render, backend):
    # GL 2.1 2.11.3 transforms normals by the inverse of the modelview's 3x3, which a zero scale
    # does not have; Mesa then uses the identity.  n = (0.6, 0, 0.8), L = (1, 0.3, 1)/|.|:
    # ambient 0.2 * 0.2 + diffuse 0.8 * n.L = 0.04 + 0.8 * 1.4 / 1.44568 = 0.8147 -> 207.7
    def scene():
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 0.3, 1.0, 0.0))
        glScalef(1.0, 1.0, 0.0)
        glNormal3f(0.6, 0.0, 0.8)
        glBegin(GL_POINTS)
        glVertex2f(0.0625, 0.0625)  # pixel (4, 4) of 8
        glEnd()

    image = render(backend, scene, 8).image
    expected = round((0.04 + 0.8 * 1.4 / np.sqrt(2.09)) * 255)
    assert np.abs(image[8 - 1 - 4, 4, :3].astype(int) - expected).max() <= 1, image[3, 4]


def test_a_shorter_tex_coord_fills_in_zero_zero_one(gl):
    # GL 2.1 2.7: glTexCoord1/2/3 set the missing coordinates to 0, 0, 1 every time (Mesa 22.3.6 keeps
    # the earlier ones after a primitive with 4-component coordinates: README Known limits)
    for _ in range(2):
        glBegin(GL_POINTS)
        glTexCoord4f(0.1, 0.2, 0.3, 0.4)
        glVertex2f(0.0, 0.0)
        glEnd()
        glTexCoord4f(0.1, 0.2, 0.3, 0.4)
        glTexCoord1f(0.25)
        assert list(glGetFloatv(GL_CURRENT_TEXTURE_COORDS)) == [0.25, 0.0, 0.0, 1.0]
        glTexCoord3f(0.5, 0.5, 0.5)
        assert list(glGetFloatv(GL_CURRENT_TEXTURE_COORDS)) == [0.5, 0.5, 0.5, 1.0]


def test_polygon_stipple_rows_overlapping_in_client_memory_overwrite(gl):
    # a pack row length of 5 bits puts the 32-bit rows 1 byte apart: each row is written as
    # whole bytes, bottom row first, and replaces what the rows before it wrote (Mesa 22.3.6,
    # measured by the state fuzzer; counted here by hand)
    glPixelStorei(GL_PACK_ROW_LENGTH, 5)
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1)
    glPixelStorei(GL_PACK_SKIP_ROWS, 1)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    data = bytes(np.asarray(glGetPolygonStipple(), dtype=np.uint8))  # the default pattern: all ones
    # row y covers bytes 1 + y .. 5 + y: 0x7F (the skipped bit is 0), 0xFF, 0xFF, 0xFF, 0x80
    assert data == bytes([0]) + bytes([0x7F] * 32) + bytes([0xFF, 0xFF, 0xFF, 0x80])


def test_bitmap_with_a_negative_size_is_an_error(gl):
    # the glBitmap page: GL_INVALID_VALUE for a negative width or height, and nothing changes
    # (it raised ValueError from the unpacking; found by the state fuzzer)
    glRasterPos2f(0.0, 0.0)
    before = glGetFloatv(GL_CURRENT_RASTER_POSITION)
    glBitmap(1, -1, 0.0, 0.0, 3.0, 0.0, bytes(16))
    assert glGetError() == GL_INVALID_VALUE
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_RASTER_POSITION), before)
    glBegin(GL_POINTS)
    glBitmap(-1, 1, 0.0, 0.0, 3.0, 0.0, bytes(16))
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION


def test_glget_knows_every_framebuffer_pname(gl):
    # glGet builds the framebuffer answers only for FRAMEBUFFER_PNAMES: the set must be their keys
    from glfixed.tracker.buffers import FRAMEBUFFER_PNAMES

    assert set(gl.tracker.framebuffer_queries()) == set(FRAMEBUFFER_PNAMES)
