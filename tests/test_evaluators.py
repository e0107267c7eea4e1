"""Evaluators (GL 2.1 section 5.1): images against Mesa's own glMap/glEvalMesh and the CPU
reference, glGetMap against Mesa, Bezier values, normals and the grid by hand, GL's
error rules, display lists and GL_EVAL_BIT.

Feedback comparisons of evaluated vertices with Mesa (positions, lit colours, texture
coordinates of EvalMesh1/2, EvalCoord and EvalPoint) are in ``test_feedback.py``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
from glfixed.constants import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR
from mesa_direct import compare_three_ways, on_glfixed, on_mesa

SIZE = 96


def _camera(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(40.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glRotatef(-55.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)


def _hill() -> np.ndarray:
    ctrl = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            ctrl[i, j] = (2.0 * (i - 1.5) / 1.5 * 0.7, 2.0 * (j - 1.5) / 1.5 * 0.7,
                          1.2 if (i in (1, 2) and j in (1, 2)) else -0.4 * (i == 3))
    return ctrl


def _lights(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glPushMatrix()
    gl.glLoadIdentity()  # the light in eye space: from above right, towards the viewer
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 0.0))
    gl.glPopMatrix()
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.6, 0.3, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glFrontFace(gl.GL_CW)  # the side we see winds clockwise, its normals towards us (as in the Red Book)
    gl.glEnable(gl.GL_DEPTH_TEST)


def lit_patch(gl, glu):
    """The Red Book's bezmesh: a lit bicubic patch, normals from GL_AUTO_NORMAL."""
    _camera(gl, glu)
    _lights(gl)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _hill())
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(12, 0.0, 1.0, 10, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 12, 0, 10)


def textured_patch(gl, glu):
    """Texture coordinates from GL_MAP2_TEXTURE_COORD_2, a checker texture, colour from a map."""
    _camera(gl, glu)
    gl.glEnable(gl.GL_DEPTH_TEST)
    checker = np.zeros((8, 8, 4), np.uint8)
    checker[...] = 255
    checker[(np.add.outer(np.arange(8), np.arange(8)) % 2) == 1, :3] = (40, 90, 200)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, checker.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _hill())
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0,
               np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], np.float32))
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0,
               np.array([[[1, 0.6, 0.6, 1], [0.6, 1, 0.6, 1]], [[0.6, 0.6, 1, 1], [1, 1, 0.5, 1]]], np.float32))
    for cap in (gl.GL_MAP2_VERTEX_3, gl.GL_MAP2_TEXTURE_COORD_2, gl.GL_MAP2_COLOR_4):
        gl.glEnable(cap)
    gl.glMapGrid2f(10, 0.0, 1.0, 10, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 10, 0, 10)


def normal_map_patch(gl, glu):
    """Normals from GL_MAP2_NORMAL (no AUTO_NORMAL), a rational (MAP2_VERTEX_4) quarter cylinder."""
    _camera(gl, glu)
    _lights(gl)
    r = math.sqrt(0.5)
    ctrl = np.array([[[1, 0, -1, 1], [1, 0, 1, 1]], [[r, r, -r, r], [r, r, r, r]], [[0, 1, -1, 1], [0, 1, 1, 1]]],
                    np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, ctrl)
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0,
               np.array([[[1, 0, 0], [1, 0, 0]], [[1, 1, 0], [1, 1, 0]], [[0, 1, 0], [0, 1, 0]]], np.float32))
    gl.glEnable(gl.GL_MAP2_VERTEX_4)
    gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glMapGrid2f(8, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 4)


def wire_and_points(gl, glu):
    """EvalMesh2 GL_LINE and GL_POINT, a 1D curve with EvalMesh1 and EvalCoord1 in glBegin."""
    _camera(gl, glu)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _hill())
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(8, 0.0, 1.0, 6, 0.0, 1.0)
    gl.glColor3f(1.0, 0.8, 0.2)
    gl.glEvalMesh2(gl.GL_LINE, 0, 8, 0, 6)
    gl.glPointSize(3.0)
    gl.glColor3f(0.2, 1.0, 0.4)
    gl.glEvalMesh2(gl.GL_POINT, 0, 8, 0, 6)
    curve = np.array([[-1.5, -1.5, 0.3], [-0.5, 1.5, 1.5], [0.5, -1.5, 1.5], [1.5, 1.5, 0.3]], np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, curve)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(20, 0.0, 1.0)
    gl.glColor3f(1.0, 0.3, 0.9)
    gl.glEvalMesh1(gl.GL_LINE, 0, 20)
    gl.glBegin(gl.GL_POINTS)
    for i in range(7):
        gl.glEvalCoord1f(i / 6.0)
    gl.glEnd()


def in_display_list(gl, glu):
    """Maps and meshes compiled into a list keep the control points given at compile time."""
    _camera(gl, glu)
    _lights(gl)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    hill = _hill()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, hill)
    gl.glMapGrid2f(9, 0.0, 1.0, 9, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 9, 0, 9)
    gl.glEndList()
    hill[:, :, 2] = 0.0  # changing the array afterwards changes nothing
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, hill)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glCallList(lst)
    gl.glDeleteLists(lst, 1)


SCENES = {f.__name__: f for f in (lit_patch, textured_patch, normal_map_patch, wire_and_points, in_display_list)}


@pytest.mark.needs("legacy", "egl", "cpu")
@pytest.mark.parametrize("name", list(SCENES))
def test_images_match_mesa_and_the_cpu_reference(image_compare, contexts, name):
    wire = name == "wire_and_points"
    compare_three_ways(image_compare, contexts, SCENES[name], SIZE, SIZE, min_covered=0.02 if wire else 0.05,
                       min_compared=0.0 if wire else 0.5)


def flat_patch(gl, glu):
    gl.glShadeModel(gl.GL_FLAT)
    lit_patch(gl, glu)


@pytest.mark.needs("egl", "cpu")
def test_flat_patch_is_coloured_by_quad(image_compare, contexts):
    """GL_FLAT: EvalMesh2(GL_FILL) is GL's quad strip, each quad coloured by its last
    vertex.  (Mesa draws triangle strips, so half of its triangles take another
    vertex's colour: the picture is compared with the CPU reference only.)"""
    compare_three_ways(image_compare, contexts, flat_patch, SIZE, SIZE, mesa=False)
    import glfixed.gl as gl
    import glfixed.glu as glu

    ctx = contexts.get("cpu", SIZE, SIZE)
    ctx.make_current()
    ctx.reset_state()
    flat_patch(gl, glu)
    draws = ctx.tracker.take_commands()
    tris = np.concatenate([d.indices.reshape(-1, 3) for d in draws if hasattr(d, "indices")])
    assert len(tris) == 2 * 12 * 10
    # the two triangles of each quad end on the same vertex (the quad's provoking vertex)
    np.testing.assert_array_equal(tris[0::2, 2], tris[1::2, 2])
    smooth = contexts.get("cpu", SIZE, SIZE)
    smooth.reset_state()
    lit_patch(gl, glu)
    tris = np.concatenate([d.indices.reshape(-1, 3) for d in smooth.tracker.take_commands() if hasattr(d, "indices")])
    assert (tris[0::2, 2] != tris[1::2, 2]).all()  # smooth: the triangle strip Mesa draws


# -- values by hand ------------------------------------------------------------------------------


@pytest.fixture
def gl():
    import glfixed.gl as gl

    ctx = glfixed.create_context(16, 16, backend="cpu")
    yield gl
    assert gl.glGetError() == GL_NO_ERROR
    ctx.release()


def _drawn(gl):
    from glfixed.gl._current import current_context

    return current_context().tracker.take_commands()


def test_bezier_values_and_grid(gl):
    points = np.array([[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0]], np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 2.0, 4.0, points)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(4, 2.0, 4.0)
    gl.glEvalMesh1(gl.GL_POINT, 0, 4)
    (draw,) = _drawn(gl)
    for k, u in enumerate((2.0, 2.5, 3.0, 3.5, 4.0)):
        t = (u - 2.0) / 2.0
        b = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t**3]
        np.testing.assert_allclose(draw.position[k, :3], np.dot(b, points), atol=1e-6)
        np.testing.assert_allclose(draw.position[k, 3], 1.0)


def test_grid_end_is_exactly_u2(gl):
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.array([[0, 0, 0], [1, 0, 0]], np.float32))
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(3, 0.1, 0.7)
    gl.glEvalMesh1(gl.GL_POINT, 3, 3)
    (draw,) = _drawn(gl)
    assert float(draw.position[0, 0]) == np.float32(0.7)


def test_auto_normal_by_hand_and_reversed_domain(gl):
    # the plane z = x + 2y: dp/du x dp/dv points along (-1, -2, 1)
    ctrl = np.array([[[0, 0, 0], [0, 1, 2]], [[1, 0, 1], [1, 1, 3]]], np.float32)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    for (u1, u2), sign in (((0.0, 1.0), 1.0), ((1.0, 0.0), -1.0)):
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, u1, u2, 0.0, 1.0, ctrl)
        gl.glBegin(gl.GL_POINTS)
        gl.glEvalCoord2f(0.3, 0.6)
        gl.glEnd()
        (draw,) = _drawn(gl)
        np.testing.assert_allclose(draw.normal[0], sign * np.array([-1, -2, 1]) / math.sqrt(6), atol=1e-6)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalCoord2f(0.3, 0.6)
    gl.glEnd()
    assert _drawn(gl)[0].normal[0].tolist() == [0.0, 1.0, 0.0]  # the current normal, unmapped


def test_evaluation_leaves_current_values(gl):
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, np.array([[0, 0, 0, 1], [2, 2, 2, 2]], np.float32))
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.array([[1, 0, 0, 1], [0, 0, 1, 1]], np.float32))
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_1, 0.0, 1.0, np.array([[0], [1]], np.float32))
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, np.array([[5, 6], [7, 8]], np.float32))
    for cap in (gl.GL_MAP1_VERTEX_3, gl.GL_MAP1_VERTEX_4, gl.GL_MAP1_COLOR_4, gl.GL_MAP1_TEXTURE_COORD_1,
                gl.GL_MAP1_TEXTURE_COORD_2):
        gl.glEnable(cap)
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalCoord1f(0.5)
    gl.glVertex3f(9.0, 9.0, 9.0)
    gl.glEnd()
    (draw,) = _drawn(gl)
    np.testing.assert_allclose(draw.position[0], [1, 1, 1, 1.5])  # VERTEX_4 wins over VERTEX_3
    np.testing.assert_allclose(draw.color[0], [0.5, 0, 0.5, 1])
    np.testing.assert_allclose(draw.texcoord[0], [6, 7, 0, 1])  # TEXTURE_COORD_2 wins over _1
    np.testing.assert_allclose(draw.color[1], [0.1, 0.2, 0.3, 0.4])  # glVertex: the current colour
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), [0.1, 0.2, 0.3, 0.4])


def test_nothing_without_a_vertex_map(gl):
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.array([[1, 0, 0, 1], [0, 0, 1, 1]], np.float32))
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glEvalMesh1(gl.GL_LINE, 0, 1)
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalCoord1f(0.5)
    gl.glEnd()
    gl.glEvalCoord1f(0.5)  # outside glBegin/glEnd: nothing, as for glVertex
    assert _drawn(gl) == []


@pytest.mark.parametrize("call, error", [
    (lambda gl: gl.glMap1f(0x1234, 0.0, 1.0, np.zeros((2, 3), np.float32)), GL_INVALID_ENUM),
    (lambda gl: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 1.0, 1.0, np.zeros((2, 3), np.float32)), GL_INVALID_VALUE),
    (lambda gl: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((31, 3), np.float32)), GL_INVALID_VALUE),
    (lambda gl: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, 2, 2, np.zeros(6, np.float32)), GL_INVALID_VALUE),
    (lambda gl: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.5, 0.5, np.zeros((2, 2, 3), np.float32)), GL_INVALID_VALUE),
    (lambda gl: gl.glMap2f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, 0.0, 1.0, np.zeros((2, 2, 3), np.float32)), GL_INVALID_ENUM),
    (lambda gl: gl.glMapGrid1f(0, 0.0, 1.0), GL_INVALID_VALUE),
    (lambda gl: gl.glMapGrid2f(2, 0.0, 1.0, -1, 0.0, 1.0), GL_INVALID_VALUE),
    (lambda gl: gl.glEvalMesh1(gl.GL_FILL, 0, 1), GL_INVALID_ENUM),
    (lambda gl: gl.glEvalMesh2(0x1234, 0, 1, 0, 1), GL_INVALID_ENUM),
    (lambda gl: gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, 0x1234), GL_INVALID_ENUM),
    (lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glEvalMesh1(gl.GL_POINT, 0, 1), gl.glEnd()), GL_INVALID_OPERATION),
    (lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glMapGrid1f(2, 0.0, 1.0), gl.glEnd()), GL_INVALID_OPERATION),
])
def test_errors_change_nothing(gl, call, error):
    before = [gl.glGetMapfv(t, q) for t in (gl.GL_MAP1_VERTEX_3, gl.GL_MAP2_VERTEX_3)
              for q in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN)]
    grid = (gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN), gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS))
    call(gl)
    assert gl.glGetError() == error
    after = [gl.glGetMapfv(t, q) for t in (gl.GL_MAP1_VERTEX_3, gl.GL_MAP2_VERTEX_3)
             for q in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN)]
    assert all(np.array_equal(a, b) for a, b in zip(before, after))
    np.testing.assert_array_equal(grid[0], gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN))
    np.testing.assert_array_equal(grid[1], gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS))
    assert _drawn(gl) == []


def test_eval_bit_saves_enables_and_grids_not_maps(gl):
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(4, 0.0, 2.0, 3, -1.0, 1.0)
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    gl.glDisable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(1, 0.0, 1.0, 1, 0.0, 1.0)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 5.0, np.zeros((3, 3), np.float32))
    gl.glPopAttrib()
    assert gl.glIsEnabled(gl.GL_MAP2_VERTEX_3) and not gl.glIsEnabled(gl.GL_AUTO_NORMAL)
    np.testing.assert_array_equal(gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS), [4, 3])
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN), [0, 2, -1, 1])
    assert gl.glGetMapiv(gl.GL_MAP1_VERTEX_3, gl.GL_ORDER).tolist() == [3]


def _map_queries(gl, glu):
    out = {}
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_3, -1.0, 3.0, np.arange(12, dtype=np.float32).reshape(4, 3) / 7)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.5, 1.5, -2.0, 2.0, np.arange(24, dtype=np.float32).reshape(2, 3, 4) / 5)
    for target in (gl.GL_MAP1_TEXTURE_COORD_3, gl.GL_MAP2_COLOR_4, gl.GL_MAP1_VERTEX_4, gl.GL_MAP2_NORMAL,
                   gl.GL_MAP1_INDEX, gl.GL_MAP2_TEXTURE_COORD_1):
        for query in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN):
            size = {gl.GL_ORDER: 2, gl.GL_DOMAIN: 4}.get(query, 64)
            v = np.zeros(size, np.float64)
            gl.glGetMapdv(target, query, v)
            out[(target, query, "d")] = v.copy()
            i = np.zeros(size, np.int32)
            gl.glGetMapiv(target, query, i)
            out[(target, query, "i")] = i.copy()
    out["grid"] = (np.array(gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN)), np.array(gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)))
    out["max"] = gl.glGetIntegerv(gl.GL_MAX_EVAL_ORDER)
    return out


@pytest.mark.needs("legacy")
def test_get_map_matches_mesa():
    ctx = glfixed.create_context(16, 16, backend="cpu")
    try:
        ours = on_glfixed(ctx, _map_queries)[0]
    finally:
        ctx.release()
    mesa = on_mesa(_map_queries, 16, 16)[0]
    for key, expected in mesa.items():
        if isinstance(expected, tuple):
            for e, a in zip(expected, ours[key]):
                np.testing.assert_array_equal(a, e)
        else:
            np.testing.assert_allclose(ours[key], expected, rtol=0, atol=1e-7, err_msg=str(key))
