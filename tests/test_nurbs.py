"""GLU NURBS against the system libGLU (through GL feedback and images) and by hand.

libGLU's sampling is reproduced where it is not adaptive: curves under
GLU_DOMAIN_DISTANCE and GLU_PATH_LENGTH, untrimmed surfaces under GLU_DOMAIN_DISTANCE.
There the feedback streams must be libGLU's item for item and value for value (window
x, y to 1e-3 pixel, z to 1e-5, colours and texture coordinates to 3e-5), the line
tokens compared as one (Mesa never writes GL_LINE_RESET_TOKEN; see test_feedback.py).
Surfaces under GLU_PATH_LENGTH (libGLU samples them adaptively) and trimmed surfaces
(libGLU triangulates trimmed regions its own way) are compared as pictures: at most 1%
of pixels more than 2 LSB apart, the whole-program bound.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
from glfixed.constants import GL_LINE_RESET_TOKEN, GL_LINE_TOKEN
from mesa_direct import on_glfixed, on_mesa

W = H = 120
CLAMPED = [0, 0, 0, 0, 1, 1, 1, 1]


def _ortho(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _props(glu, nurb, props):
    for name, value in props.items():
        glu.gluNurbsProperty(nurb, getattr(glu, name), value)


def _hill(n_u=4, n_v=4):
    pts = np.zeros((n_u, n_v, 3), np.float32)
    for i in range(n_u):
        for j in range(n_v):
            pts[i, j] = (3.0 * i / (n_u - 1) - 1.5, 3.0 * j / (n_v - 1) - 1.5,
                         0.8 if 0 < i < n_u - 1 and 0 < j < n_v - 1 else -0.3 * (i == 0))
    return pts


def curve_scene(props, *, span=1, rational=False, colour=False):
    def draw(gl, glu):
        _ortho(gl)
        nurb = glu.gluNewNurbsRenderer()
        _props(glu, nurb, props)
        glu.gluBeginCurve(nurb)
        if rational:  # a quarter circle of radius 1.5, exactly
            w = math.sqrt(0.5)
            ctrl = np.array([[1.5, 0, 0, 1], [1.5 * w, 1.5 * w, 0, w], [0, 1.5, 0, 1]], np.float32)
            glu.gluNurbsCurve(nurb, [0, 0, 0, 1, 1, 1], ctrl, gl.GL_MAP1_VERTEX_4)
        else:
            ctrl = np.array([[-1.5, -1, 0], [-1, 1, 0.2], [0, -1, 0], [0.5, 1, -0.3], [1, 0, 0], [1.5, 1, 0]], np.float32)
            knots = [0, 0, 0, 0, span, 2 * span, 3 * span, 3 * span, 3 * span, 3 * span]
            glu.gluNurbsCurve(nurb, knots, ctrl, gl.GL_MAP1_VERTEX_3)
            if colour:
                colours = np.array([[1, 0, 0, 1], [1, 1, 0, 1], [0, 1, 0, 1], [0, 1, 1, 1], [0, 0, 1, 1], [1, 0, 1, 1]],
                                   np.float32)
                glu.gluNurbsCurve(nurb, knots, colours, gl.GL_MAP1_COLOR_4)
        glu.gluEndCurve(nurb)
    return draw


def surface_scene(props, *, rational=False, patches=1, textured=False):
    def draw(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(45.0, 1.0, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -5.0)
        gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if textured:
            gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glEnable(gl.GL_TEXTURE_2D)
        nurb = glu.gluNewNurbsRenderer()
        _props(glu, nurb, props)
        glu.gluBeginSurface(nurb)
        if rational:
            pts = np.concatenate([_hill(), np.ones((4, 4, 1), np.float32)], axis=2)
            pts[1:3, 1:3] *= 2.0  # weights 2 in the middle
            glu.gluNurbsSurface(nurb, CLAMPED, CLAMPED, pts, gl.GL_MAP2_VERTEX_4)
        elif patches > 1:
            glu.gluNurbsSurface(nurb, [0, 0, 0, 0, 1, 2, 2, 2, 2], [0, 0, 0, 0, 1.5, 1.5, 1.5, 1.5], _hill(5, 4),
                                gl.GL_MAP2_VERTEX_3)
        else:
            glu.gluNurbsSurface(nurb, CLAMPED, CLAMPED, _hill(), gl.GL_MAP2_VERTEX_3)
        if textured:
            glu.gluNurbsSurface(nurb, [0, 0, 1, 1], [0, 0, 1, 1], np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], np.float32),
                                gl.GL_MAP2_TEXTURE_COORD_2)
        glu.gluEndSurface(nurb)
    return draw


DOMAIN = {"GLU_SAMPLING_METHOD": 100217}
FEEDBACK_CASES = {
    "curve_domain_4": (curve_scene({**DOMAIN, "GLU_U_STEP": 4}), 0x0602),
    "curve_domain_7_spans_2": (curve_scene({**DOMAIN, "GLU_U_STEP": 7}, span=2), 0x0602),
    "curve_domain_2.5_half_spans": (curve_scene({**DOMAIN, "GLU_U_STEP": 2.5}, span=0.5), 0x0602),
    "curve_path_length": (curve_scene({}), 0x0602),
    "curve_path_length_10": (curve_scene({"GLU_SAMPLING_TOLERANCE": 10.0}), 0x0602),
    "curve_rational": (curve_scene({"GLU_SAMPLING_TOLERANCE": 5.0}, rational=True), 0x0602),
    "curve_with_colour": (curve_scene({**DOMAIN, "GLU_U_STEP": 5}, colour=True), 0x0602),
    "surface_domain": (surface_scene({**DOMAIN, "GLU_U_STEP": 5, "GLU_V_STEP": 3.5}), 0x0602),
    "surface_domain_patches": (surface_scene({**DOMAIN, "GLU_U_STEP": 3, "GLU_V_STEP": 2}, patches=2), 0x0602),
    "surface_domain_rational": (surface_scene({**DOMAIN, "GLU_U_STEP": 6, "GLU_V_STEP": 6}, rational=True), 0x0602),
    "surface_domain_textured": (surface_scene({**DOMAIN, "GLU_U_STEP": 4, "GLU_V_STEP": 4}, textured=True), 0x0604),
}


def feedback_of(scene, kind):
    def run(gl, glu):
        buf = gl.glFeedbackBuffer(1 << 18, kind)
        gl.glRenderMode(gl.GL_FEEDBACK)
        scene(gl, glu)
        gl.glRenderMode(gl.GL_RENDER)
        return np.array(buf, np.float64)

    return run


@pytest.fixture(scope="module")
def glfixed_context():
    ctx = glfixed.create_context(W, H, backend="cpu")
    yield ctx
    ctx.release()


def _items(buf: np.ndarray, size: int) -> list[tuple[int, np.ndarray]]:
    items, i = [], 0
    while i < len(buf) and buf[i] != 0:
        token = int(buf[i])
        token = GL_LINE_TOKEN if token == GL_LINE_RESET_TOKEN else token
        if token == 0x0703:
            n = int(buf[i + 1])
            items.append((token, buf[i + 2:i + 2 + n * size].reshape(n, size)))
            i += 2 + n * size
        else:
            n = {0x0701: 1, GL_LINE_TOKEN: 2}[token]
            items.append((token, buf[i + 1:i + 1 + n * size].reshape(n, size)))
            i += 1 + n * size
    return items


@pytest.mark.needs("legacy", "glu")
@pytest.mark.parametrize("name", list(FEEDBACK_CASES))
def test_feedback_matches_libglu(glfixed_context, name):
    scene, kind = FEEDBACK_CASES[name]
    size = {0x0602: 7, 0x0604: 12}[kind]
    n_pos = 4 if kind == 0x0604 else 3
    expected = _items(on_mesa(feedback_of(scene, kind), W, H)[0], size)
    actual = _items(on_glfixed(glfixed_context, feedback_of(scene, kind))[0], size)
    assert len(expected) > 3
    assert [t for t, _ in actual] == [t for t, _ in expected], f"{len(actual)} items, libGLU {len(expected)}"
    for k, ((_, e), (_, a)) in enumerate(zip(expected, actual)):
        np.testing.assert_allclose(a[:, :2], e[:, :2], atol=1e-3, rtol=0, err_msg=f"item {k} x, y")
        np.testing.assert_allclose(a[:, 2:n_pos], e[:, 2:n_pos], atol=1e-5, rtol=0, err_msg=f"item {k} z, w")
        np.testing.assert_allclose(a[:, n_pos:], e[:, n_pos:], atol=3e-5, rtol=0, err_msg=f"item {k} colour, texture")


# -- pictures where libGLU samples (or triangulates) its own way ------------------------------------


def _fine_square(n: int) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n + 1)[:-1]
    return np.concatenate([np.stack([t, 0 * t], 1), np.stack([1 + 0 * t, t], 1), np.stack([1 - t, 1 + 0 * t], 1),
                           np.stack([0 * t, 1 - t], 1), [[0.0, 0.0]]]).astype(np.float32)


def trimmed_scene(props, trims=True, fine=32):
    """The Red Book's trim.c: a hill with a hole of a NURBS curve and a polyline, its
    polylines sampled finely (libGLU joins trimming vertices by straight chords)."""

    def draw(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        glu.gluPerspective(45.0, 1.0, 3.0, 8.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0.0, 0.0, -5.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
        for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_DEPTH_TEST, gl.GL_AUTO_NORMAL, gl.GL_NORMALIZE):
            gl.glEnable(cap)
        pts = np.zeros((4, 4, 3), np.float32)
        for u in range(4):
            for v in range(4):
                pts[u, v] = (2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0)
        nurb = glu.gluNewNurbsRenderer()
        _props(glu, nurb, props)
        gl.glRotatef(330.0, 1.0, 0.0, 0.0)
        gl.glScalef(0.5, 0.5, 0.5)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, CLAMPED, CLAMPED, pts, gl.GL_MAP2_VERTEX_3)
        if trims:
            glu.gluBeginTrim(nurb)
            glu.gluPwlCurve(nurb, _fine_square(fine), glu.GLU_MAP1_TRIM_2)
            glu.gluEndTrim(nurb)
            a, b, c = np.array([0.75, 0.5]), np.array([0.5, 0.25]), np.array([0.25, 0.5])
            t = np.linspace(0.0, 1.0, fine // 2 + 1)[:, None]
            glu.gluBeginTrim(nurb)
            glu.gluNurbsCurve(nurb, CLAMPED, np.array([[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]], np.float32),
                              glu.GLU_MAP1_TRIM_2)
            glu.gluPwlCurve(nurb, np.concatenate([a + t[:-1] * (b - a), b + t * (c - b)]).astype(np.float32),
                            glu.GLU_MAP1_TRIM_2)
            glu.gluEndTrim(nurb)
        glu.gluEndSurface(nurb)
    return draw


IMAGE_CASES = {
    "untrimmed_path_length_5": trimmed_scene({"GLU_SAMPLING_TOLERANCE": 5.0}, trims=False),
    "trimmed_path_length_10": trimmed_scene({"GLU_SAMPLING_TOLERANCE": 10.0}),
    "trimmed_domain_30": trimmed_scene({**DOMAIN, "GLU_U_STEP": 30, "GLU_V_STEP": 30}),
}


@pytest.mark.needs("legacy", "glu", "egl")
@pytest.mark.parametrize("name", list(IMAGE_CASES))
def test_pictures_match_libglu(image_compare, name):
    size = 200
    ctx = glfixed.create_context(size, size, backend="egl")
    try:
        actual = on_glfixed(ctx, IMAGE_CASES[name])[1]
    finally:
        ctx.release()
    expected = on_mesa(IMAGE_CASES[name], size, size)[1]
    covered = expected[..., 3] > 0
    assert covered.mean() > 0.15
    if "trimmed" in name:  # the hole is there, where the trimming curves put it
        assert not covered[75, 100] and covered[150, 100]
    image_compare(expected, actual, atol=2, max_fraction=0.01)


# -- by hand --------------------------------------------------------------------------------------


def de_boor(knots, points, order, u):
    """A B-spline's point at u by de Boor's algorithm, written out for the tests."""
    knots = np.asarray(knots, float)
    p = order - 1
    k = int(np.searchsorted(knots, u, side="right") - 1)
    k = min(max(k, p), len(points) - 1)
    d = [np.array(points[j + k - p], float) for j in range(p + 1)]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = j + k - p
            alpha = (u - knots[i]) / (knots[i + p - r + 1] - knots[i])
            d[j] = (1 - alpha) * d[j - 1] + alpha * d[j]
    return d[p]


def test_bezier_pieces_are_the_spline():
    from glfixed.glu.nurbs_geometry import bezier_pieces
    from glfixed.tracker.evaluators import bernstein

    knots = [0, 0, 0, 0.7, 1.5, 2.2, 3, 3, 3]  # order 3, unevenly spaced, interior knots
    points = np.array([[0, 0, 1], [1, 2, 1], [2, -1, 2], [3, 1, 1], [4, 0, 0.5], [5, 2, 1]], float)
    pieces = bezier_pieces(knots, points, 3)
    assert [(p[0], p[1]) for p in pieces] == [(0, 0.7), (0.7, 1.5), (1.5, 2.2), (2.2, 3)]
    for u0, u1, bez in pieces:
        for t in (0.0, 0.3, 0.8):
            u = u0 + t * (u1 - u0)
            np.testing.assert_allclose(bernstein(3, np.array([t]))[0] @ bez, de_boor(knots, points, 3, u), atol=1e-12)


def _tessellated(props, trims, n=8):
    """A flat patch x = u, y = v in GLU_NURBS_TESSELLATOR mode: the triangles in the plane."""
    from glfixed import glu

    out = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_METHOD, glu.GLU_DOMAIN_DISTANCE)
    glu.gluNurbsProperty(nurb, glu.GLU_U_STEP, n)
    glu.gluNurbsProperty(nurb, glu.GLU_V_STEP, n)
    for key, value in props.items():
        glu.gluNurbsProperty(nurb, getattr(glu, key), value)
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_BEGIN, lambda mode: out.append([int(mode)]))
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_VERTEX, lambda v: out[-1].append(np.array(v[:2], float)))
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_END, lambda: None)
    flat = np.array([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]], np.float32)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, [0, 0, 1, 1], [0, 0, 1, 1], flat, 0x0DB7)
    for loop in trims:
        glu.gluBeginTrim(nurb)
        glu.gluPwlCurve(nurb, np.array(loop, np.float32), glu.GLU_MAP1_TRIM_2)
        glu.gluEndTrim(nurb)
    glu.gluEndSurface(nurb)
    triangles = []
    for prim in out:
        mode, verts = prim[0], prim[1:]
        if mode == 0x0004:
            triangles += [verts[k:k + 3] for k in range(0, len(verts), 3)]
        elif mode == 0x0005:
            triangles += [[verts[k], verts[k + 1], verts[k + 2]] if k % 2 == 0 else [verts[k + 1], verts[k], verts[k + 2]]
                          for k in range(len(verts) - 2)]
    return np.array(triangles)


def _area(tris):
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def test_trimmed_region_by_hand():
    outer = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
    hole = [(0.3, 0.3), (0.3, 0.65), (0.72, 0.65), (0.72, 0.3), (0.3, 0.3)]  # clockwise: a hole
    untrimmed = _tessellated({}, [])
    assert len(untrimmed) == 2 * 8 * 8 and (_area(untrimmed) > 0).all()
    assert _area(untrimmed).sum() == pytest.approx(1.0)
    trimmed = _tessellated({}, [outer, hole])
    assert (_area(trimmed) > 0).all(), "every triangle counter-clockwise in the parameter plane"
    assert _area(trimmed).sum() == pytest.approx(1.0 - 0.42 * 0.35)
    centres = trimmed.mean(axis=1)
    in_hole = (centres[:, 0] > 0.3) & (centres[:, 0] < 0.72) & (centres[:, 1] > 0.3) & (centres[:, 1] < 0.65)
    assert not in_hole.any()
    island = _tessellated({}, [[(0.2, 0.2), (0.6, 0.2), (0.4, 0.5), (0.2, 0.2)]])  # only a triangle is kept
    assert _area(island).sum() == pytest.approx(0.5 * 0.4 * 0.3)


def test_properties_errors_and_defaults(glfixed_context):
    from glfixed import glu
    from glfixed.constants import GLU_INVALID_ENUM, GLU_INVALID_VALUE

    glfixed_context.make_current()
    errors = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_ERROR, errors.append)
    assert glu.gluGetNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE) == 50.0
    assert glu.gluGetNurbsProperty(nurb, glu.GLU_SAMPLING_METHOD) == glu.GLU_PATH_LENGTH
    assert glu.gluGetNurbsProperty(nurb, glu.GLU_DISPLAY_MODE) == glu.GLU_FILL
    assert glu.gluGetNurbsProperty(nurb, glu.GLU_AUTO_LOAD_MATRIX) == 1.0
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_PATCH)
    assert glu.gluGetNurbsProperty(nurb, glu.GLU_DISPLAY_MODE) == glu.GLU_OUTLINE_PATCH
    glu.gluNurbsProperty(nurb, 12345, 1.0)
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, 7)
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, -1.0)
    assert errors == [GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_INVALID_VALUE]
    errors.clear()
    ctrl = np.zeros((2, 3), np.float32)
    glu.gluEndCurve(nurb)  # without gluBeginCurve
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, 2, [0.0, 1.0], 3, ctrl, 4, 0x0D97)  # the C form: order 4 needs 8 knots
    glu.gluNurbsCurve(nurb, [0.0, 1.0, 0.5, 2.0], ctrl, 0x0D97)  # decreasing knots
    glu.gluNurbsCurve(nurb, [0.0, 0.0, 1.0, 1.0], ctrl, 0x1234)  # not a curve type
    glu.gluEndCurve(nurb)  # and no curve made it: missing geometric data
    glu.gluBeginSurface(nurb)
    glu.gluBeginCurve(nurb)  # inside a surface
    glu.gluPwlCurve(nurb, [[0, 0], [1, 1]], glu.GLU_MAP1_TRIM_2)  # outside gluBeginTrim
    glu.gluEndSurface(nurb)
    assert errors == [glu.GLU_NURBS_ERROR7, glu.GLU_NURBS_ERROR2, glu.GLU_NURBS_ERROR4, glu.GLU_NURBS_ERROR35,
                      glu.GLU_NURBS_ERROR8, glu.GLU_NURBS_ERROR27, glu.GLU_NURBS_ERROR19, glu.GLU_NURBS_ERROR8]
    assert glfixed_context.tracker.take_commands() == []


def test_outline_modes_and_display_lists(glfixed_context):
    """GLU_OUTLINE_POLYGON draws the tessellation's edges, GLU_OUTLINE_PATCH the patch's
    boundary; a surface compiled into a display list replays the same primitives."""
    import glfixed.gl as gl

    counts = {}
    for mode in ("GLU_FILL", "GLU_OUTLINE_POLYGON", "GLU_OUTLINE_PATCH"):
        def scene(gl_, glu, mode=mode):
            surface_scene({**DOMAIN, "GLU_U_STEP": 3, "GLU_V_STEP": 2, "GLU_DISPLAY_MODE": getattr(glu, mode)})(gl_, glu)
        items = _items(on_glfixed(glfixed_context, feedback_of(scene, 0x0602))[0], 7)
        counts[mode] = [t for t, _ in items]
    assert set(counts["GLU_FILL"]) == {0x0703} and len(counts["GLU_FILL"]) == 2 * 3 * 2
    assert set(counts["GLU_OUTLINE_POLYGON"]) == {GL_LINE_TOKEN} and len(counts["GLU_OUTLINE_POLYGON"]) == 3 * 3 + 2 * 4
    assert set(counts["GLU_OUTLINE_PATCH"]) == {GL_LINE_TOKEN} and len(counts["GLU_OUTLINE_PATCH"]) == 2 * (3 + 2)

    def listed(gl_, glu):
        lst = gl_.glGenLists(1)
        gl_.glNewList(lst, gl_.GL_COMPILE)
        surface_scene({**DOMAIN, "GLU_U_STEP": 3, "GLU_V_STEP": 2})(gl_, glu)
        gl_.glEndList()
        gl_.glMatrixMode(gl_.GL_PROJECTION)
        gl_.glLoadIdentity()
        gl_.glMatrixMode(gl_.GL_MODELVIEW)
        gl_.glLoadIdentity()
        gl_.glPushAttrib(gl_.GL_ENABLE_BIT)
        gl_.glCallList(lst)
        gl_.glPopAttrib()

    direct = on_glfixed(glfixed_context, feedback_of(surface_scene({**DOMAIN, "GLU_U_STEP": 3, "GLU_V_STEP": 2}), 0x0602))[0]
    replayed = on_glfixed(glfixed_context, feedback_of(listed, 0x0602))[0]
    np.testing.assert_allclose(replayed, direct, atol=1e-6)
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_tessellator_mode_sends_normals_and_leaves_gl_alone(glfixed_context):
    import glfixed.gl as gl
    from glfixed import glu

    glfixed_context.make_current()
    glfixed_context.reset_state()
    gl.glEnable(gl.GL_AUTO_NORMAL)
    seen = {"begin": [], "vertex": 0, "normal": 0, "end": 0}
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_METHOD, glu.GLU_DOMAIN_DISTANCE)
    glu.gluNurbsProperty(nurb, glu.GLU_U_STEP, 4)
    glu.gluNurbsProperty(nurb, glu.GLU_V_STEP, 3)
    glu.gluNurbsCallbackData(nurb, "mine")
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_BEGIN_DATA, lambda mode, data: seen["begin"].append((int(mode), data)))
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_VERTEX, lambda v: seen.__setitem__("vertex", seen["vertex"] + 1))
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_NORMAL,
                         lambda n: seen.__setitem__("normal", seen["normal"] + int(abs(np.linalg.norm(n) - 1) < 1e-6)))
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_END, lambda: seen.__setitem__("end", seen["end"] + 1))
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, CLAMPED, CLAMPED, _hill(), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)
    assert seen["begin"] == [(gl.GL_TRIANGLE_STRIP, "mine")] * 3 and seen["end"] == 3
    assert seen["vertex"] == seen["normal"] == 3 * 2 * 5
    assert glfixed_context.tracker.take_commands() == []


def test_sampling_matrices_when_not_loaded_automatically(glfixed_context):
    """With GLU_AUTO_LOAD_MATRIX off, path-length sampling measures through the given matrices."""
    def run(scale):
        def scene(gl, glu):
            _ortho(gl)
            nurb = glu.gluNewNurbsRenderer()
            glu.gluNurbsProperty(nurb, glu.GLU_AUTO_LOAD_MATRIX, 0)
            model = np.diag([scale, scale, 1.0, 1.0])
            projection = np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX))
            glu.gluLoadSamplingMatrices(nurb, model.T.reshape(-1), projection.reshape(-1), (0, 0, W, H))
            glu.gluBeginCurve(nurb)
            glu.gluNurbsCurve(nurb, CLAMPED, np.array([[-1.5, -1, 0], [-0.5, 1, 0], [0.5, -1, 0], [1.5, 1, 0]], np.float32),
                              gl.GL_MAP1_VERTEX_3)
            glu.gluEndCurve(nurb)
        return len(_items(on_glfixed(glfixed_context, feedback_of(scene, 0x0602))[0], 7))

    assert run(4.0) > 3 * run(1.0) > 0
