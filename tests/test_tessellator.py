"""The GLU tessellator against the system libGLU, through GL feedback, and by hand.

Each case hands the same contours to libGLU (PyOpenGL, drawing with Mesa) and to
glfixed.glu (drawing with glfixed), both with glBegin/glVertex3dv/glEnd as callbacks and
GL in feedback mode, so what is compared is what reaches GL.  libGLU's sweep makes fans,
strips and triangles in an order of its own; glfixed makes one GL_TRIANGLES list, so
the comparison is of what the triangles cover, not of the order:

* the same number of triangles (neither invents vertices, so n + 2h - 2 of them);
* the same set of vertex positions (1e-4 pixel);
* at every point of a 97 x 83 grid over the window the same signed coverage (each
  counter-clockwise triangle containing the point counts +1, a clockwise one -1), grid
  points within 1e-3 pixel of an edge left out.

Boundary-only tessellations compare their directed edges, edge-flag callbacks the
edges flagged as boundary.  A filled image of some cases must match too (1 LSB): the
union of the triangles covers the same pixels whatever the triangulation.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
from glfixed.constants import (
    GL_LINE_LOOP, GL_TRIANGLES, GLU_TESS_WINDING_ABS_GEQ_TWO, GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_NONZERO,
    GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_POSITIVE,
)
from mesa_direct import MESA_TOL, on_glfixed, on_mesa

pytestmark = pytest.mark.needs("legacy", "glu")

W, H = 96, 80
RULES = {"odd": GLU_TESS_WINDING_ODD, "nonzero": GLU_TESS_WINDING_NONZERO, "positive": GLU_TESS_WINDING_POSITIVE,
         "negative": GLU_TESS_WINDING_NEGATIVE, "abs_geq_two": GLU_TESS_WINDING_ABS_GEQ_TWO}


def _circle(cx, cy, r, n, start=0.0, clockwise=False):
    step = -1 if clockwise else 1
    return [(cx + r * math.cos(start + step * 2 * math.pi * k / n), cy + r * math.sin(start + step * 2 * math.pi * k / n))
            for k in range(n)]


def _map_outline(n=60, seed=3):
    rng = np.random.default_rng(seed)
    radii = 2.0 + 1.2 * rng.random(n)
    return [(radii[k] * math.cos(2 * math.pi * k / n), 0.8 * radii[k] * math.sin(2 * math.pi * k / n)) for k in range(n)]


def _letter_b():
    """A text outline: the letter B (outline counter-clockwise, two counters clockwise)."""
    outer = [(-2, -3), (0.8, -3), (2, -2.2), (2.2, -0.8), (1.3, 0), (2, 0.9), (1.8, 2.3), (0.6, 3), (-2, 3)]
    upper = [(-1, 0.6), (-1, 2.1), (0.4, 2.1), (0.9, 1.6), (0.8, 0.9), (0.3, 0.6)]
    lower = [(-1, -2.1), (-1, -0.5), (0.5, -0.5), (1.1, -1.0), (1.1, -1.7), (0.6, -2.1)]
    return [outer, upper[::-1], lower[::-1]]


CASES = {
    "convex": [_circle(0, 0, 3, 9)],
    "concave_arrow": [[(-3, -1), (1, -1), (1, -2.5), (3.5, 0), (1, 2.5), (1, 1), (-3, 1), (-2, 0)]],
    "comb": [[(-3, -2), (3, -2), (3, 2), (2, 2), (1.5, -1), (1, 2), (0, 2), (-0.5, -1), (-1, 2), (-2, 2),
              (-2.5, -1), (-3, 2)]],
    "square_two_holes": [[(-3, -2.5), (3, -2.5), (3, 2.5), (-3, 2.5)], _circle(-1.4, 0, 0.9, 7, clockwise=True),
                         [(0.5, -1), (0.8, 1.5), (2.2, 1.2), (2.4, -1.5)][::-1]],
    "letter_b": _letter_b(),
    "map_outline": [_map_outline()],
    "island_in_lake": [_circle(0, 0, 3.2, 12), _circle(0, 0, 2.2, 10, clockwise=True), _circle(0.1, -0.2, 1.1, 6)],
    "clockwise_auto_normal": [_circle(0, 0, 3, 7, clockwise=True), _circle(0.5, 0, 1, 5)],
}
#: self-intersecting and overlapping contours, one case per winding rule
CROSSING = {
    "star": [[(0, 3), (-2, -3), (3, 1), (-3, 1), (2, -3)]],
    "overlapping_squares": [[(-3, -2), (1, -2), (1, 2), (-3, 2)], [(-1, -1), (3, -1), (3, 2.5), (-1, 2.5)]],
    "opposite_squares": [[(-3, -2), (1, -2), (1, 2), (-3, 2)], [(-1, -1), (-1, 2.5), (3, 2.5), (3, -1)]],
}
for name, contours in CROSSING.items():
    for rule in RULES:
        CASES[f"{name}_{rule}"] = contours


def _rule_of(name: str) -> int:
    for rule, value in RULES.items():
        if name.endswith("_" + rule):
            return value
    return GLU_TESS_WINDING_ODD


def tessellate(contours, rule=GLU_TESS_WINDING_ODD, normal=None, boundary_only=False, z=0.0, tilt=False):
    """A scene: the contours through each GL's tessellator, drawn in feedback mode (GL_3D)."""

    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-4.0, 4.0, -3.5, 3.5, -5.0, 5.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        if tilt:
            gl.glRotatef(35.0, 1.0, 0.3, 0.0)
        buf = gl.glFeedbackBuffer(1 << 16, gl.GL_3D)
        gl.glRenderMode(gl.GL_FEEDBACK)
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
        glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)
        glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, lambda coords, data, weights: coords)
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, rule)
        glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, boundary_only)
        if normal is not None:
            glu.gluTessNormal(tess, *normal)
        glu.gluTessBeginPolygon(tess, None)
        keep = []
        for contour in contours:
            glu.gluTessBeginContour(tess)
            for x, y in contour:
                v = np.array([x, y, z], np.float64)
                keep.append(v)
                glu.gluTessVertex(tess, v, v)
            glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
        glu.gluDeleteTess(tess)
        gl.glRenderMode(gl.GL_RENDER)
        return np.array(buf, np.float64), keep

    return scene


def primitives(buf: np.ndarray) -> tuple[list[np.ndarray], list[tuple[np.ndarray, np.ndarray]]]:
    """Triangles ((3, 2) window x, y) and line segments of a GL_3D feedback stream."""
    tris, lines, i = [], [], 0
    while i < len(buf) and buf[i] != 0:
        token = int(buf[i])
        if token == 0x0703:
            n = int(buf[i + 1])
            v = buf[i + 2:i + 2 + 3 * n].reshape(n, 3)
            assert n == 3
            tris.append(v[:, :2])
            i += 2 + 3 * n
        elif token in (0x0702, 0x0707):
            v = buf[i + 1:i + 7].reshape(2, 3)
            lines.append((v[0, :2], v[1, :2]))
            i += 7
        else:
            raise AssertionError(f"unexpected token {token:#x}")
    return tris, lines


def coverage(tris: list[np.ndarray], points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed coverage of each point, and which points lie within 1e-3 of an edge."""
    count = np.zeros(len(points), np.int64)
    near = np.zeros(len(points), bool)
    for t in tris:
        a, b, c = t
        d = [(q2[0] - q1[0]) * (points[:, 1] - q1[1]) - (q2[1] - q1[1]) * (points[:, 0] - q1[0])
             for q1, q2 in ((a, b), (b, c), (c, a))]
        area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        sign = 1 if area > 0 else -1
        lengths = [max(np.hypot(*(q2 - q1)), 1e-12) for q1, q2 in ((a, b), (b, c), (c, a))]
        inside = np.all([sign * di >= 0 for di in d], axis=0)
        count += np.where(inside, sign, 0)
        for di, length in zip(d, lengths):
            near |= inside & (np.abs(di) / length < 1e-3)
    return count, near


@pytest.fixture(scope="module")
def glfixed_context():
    ctx = glfixed.create_context(W, H, backend="cpu")
    yield ctx
    ctx.release()


def _both(glfixed_context, scene):
    return on_mesa(scene, W, H)[0], on_glfixed(glfixed_context, scene)[0]


def compare_triangles(expected_buf, actual_buf, overlapping: bool = False) -> int:
    """``overlapping``: contours that overlap, where libGLU keeps the vertices and edges
    inside the region (between two inside windings) and glfixed drops them, so glfixed
    has fewer triangles, on a subset of libGLU's vertices."""
    expected, _ = primitives(expected_buf)
    actual, _ = primitives(actual_buf)
    ev = np.unique(np.round(np.concatenate(expected) if expected else np.zeros((0, 2)), 4), axis=0)
    av = np.unique(np.round(np.concatenate(actual) if actual else np.zeros((0, 2)), 4), axis=0)
    if overlapping:
        assert len(actual) <= len(expected)
        assert all(np.abs(ev - v).max(axis=1).min() <= 2e-4 for v in av), "a vertex libGLU does not have"
    else:
        assert len(actual) == len(expected), f"{len(actual)} triangles, libGLU {len(expected)}"
        assert ev.shape == av.shape and np.allclose(ev, av, atol=2e-4), "the triangles use other vertices than libGLU's"
    gx, gy = np.meshgrid(np.linspace(0.5, W - 0.5, 97), np.linspace(0.5, H - 0.5, 83))
    points = np.stack([gx.ravel(), gy.ravel()], axis=1)
    ce, ne = coverage(expected, points)
    ca, na = coverage(actual, points)
    keep = ~(ne | na)
    bad = np.nonzero((ce != ca) & keep)[0]
    assert len(bad) == 0, f"{len(bad)} points covered differently, e.g. {points[bad[0]]}: ours {ca[bad[0]]}, libGLU {ce[bad[0]]}"
    return int((ca[keep] != 0).sum())


#: cases whose winding rule leaves nothing inside (after a computed normal makes the area positive)
EMPTY = {"star_negative", "overlapping_squares_negative", "opposite_squares_abs_geq_two"}


@pytest.mark.parametrize("name", list(CASES))
def test_triangles_cover_what_libglu_covers(glfixed_context, name):
    (expected, _), (actual, _) = _both(glfixed_context, tessellate(CASES[name], _rule_of(name)))
    covered = compare_triangles(expected, actual, overlapping="squares" in name)
    assert (covered == 0) == (name in EMPTY), f"{covered} grid points covered"


@pytest.mark.parametrize("normal, tilt", [((0, 0, -1), False), ((0, 0, 1), False), (None, True), ((0.2, -0.3, 1.0), True)])
def test_normal_and_tilted_planes(glfixed_context, normal, tilt):
    scene = tessellate(CASES["square_two_holes"], normal=normal, tilt=tilt, z=0.5)
    (expected, _), (actual, _) = _both(glfixed_context, scene)
    compare_triangles(expected, actual)


@pytest.mark.parametrize("name", ["square_two_holes", "letter_b", "star_nonzero", "overlapping_squares_odd"])
def test_boundary_only_matches_libglu(glfixed_context, name):
    (expected, _), (actual, _) = _both(glfixed_context, tessellate(CASES[name], _rule_of(name), boundary_only=True))
    _, e_lines = primitives(expected)
    _, a_lines = primitives(actual)

    def edges(lines):
        return sorted((round(a[0], 3), round(a[1], 3), round(b[0], 3), round(b[1], 3)) for a, b in lines)

    assert len(e_lines) > 4 and edges(a_lines) == edges(e_lines)


def test_edge_flags_mark_the_same_boundary(glfixed_context):
    def run(gl, glu):
        out = []
        tess = glu.gluNewTess()
        state = [None]
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, lambda f: state.__setitem__(0, bool(f)))
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda mode: out.append(("begin", int(mode))))
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, lambda v: out.append((tuple(np.round(v[:2], 6)), state[0])))
        glu.gluTessCallback(tess, glu.GLU_TESS_END, lambda: out.append(("end", None)))
        glu.gluTessBeginPolygon(tess, None)
        for contour in CASES["square_two_holes"]:
            glu.gluTessBeginContour(tess)
            for x, y in contour:
                v = np.array([x, y, 0.0])
                glu.gluTessVertex(tess, v, v)
            glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
        return out

    expected, actual = _both(glfixed_context, run)
    assert [e for e in expected if e[0] == "begin"] == [("begin", GL_TRIANGLES)]  # triangles only with edge flags
    assert [a for a in actual if a[0] == "begin"] == [("begin", GL_TRIANGLES)]

    def flagged(out):
        verts = [o for o in out if o[0] not in ("begin", "end")]
        edges = set()
        for k in range(0, len(verts), 3):
            tri = verts[k:k + 3]
            for j in range(3):
                if tri[j][1]:
                    edges.add((tri[j][0], tri[(j + 1) % 3][0]))
        return edges

    assert len(flagged(expected)) == 4 + 7 + 4
    assert flagged(actual) == flagged(expected)


@pytest.mark.parametrize("name", ["letter_b", "square_two_holes", "star_odd", "map_outline"])
def test_filled_image_matches_libglu(glfixed_context, image_compare, name):
    def scene(gl, glu):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-4.0, 4.0, -3.5, 3.5, -5.0, 5.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glColor3f(0.9, 0.6, 0.2)
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
        glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)
        glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, lambda coords, data, weights: coords)
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, _rule_of(name))
        glu.gluTessBeginPolygon(tess, None)
        for contour in CASES[name]:
            glu.gluTessBeginContour(tess)
            for x, y in contour:
                v = np.array([x, y, 0.0])
                glu.gluTessVertex(tess, v, v)
            glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)

    ctx = glfixed.create_context(W, H, backend="egl")
    try:
        actual = on_glfixed(ctx, scene)[1]
    finally:
        ctx.release()
    expected = on_mesa(scene, W, H)[1]
    assert (expected[..., 3] > 0).mean() > 0.1
    image_compare(expected, actual, **MESA_TOL)


# -- by hand -------------------------------------------------------------------------------------


def _collect(contours, **properties):
    from glfixed import glu

    out, errors, combined = [], [], []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN_DATA, lambda mode, data: out.append(("begin", mode, data)))
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX_DATA, lambda v, data: out.append(v))
    glu.gluTessCallback(tess, glu.GLU_TESS_END_DATA, lambda data: out.append(("end", data)))
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, errors.append)
    if properties.pop("combine", True):
        def combine(coords, data, weights):
            combined.append((tuple(coords), data, tuple(weights)))
            return ("new", len(combined))
        glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, combine)
    for key, value in properties.items():
        glu.gluTessProperty(tess, getattr(glu, key), value)
    glu.gluTessBeginPolygon(tess, "poly")
    for contour in contours:
        glu.gluTessBeginContour(tess)
        for v in contour:
            glu.gluTessVertex(tess, (v[0], v[1], 0.0), v)
        glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    return out, errors, combined


def test_combine_gets_crossing_vertices_and_weights():
    out, errors, combined = _collect([[(0, 0), (2, 2), (2, 0), (0, 2)]])  # a bow tie crossing at (1, 1)
    assert errors == []
    assert len(combined) == 1
    coords, data, weights = combined[0]
    np.testing.assert_allclose(coords, (1.0, 1.0, 0.0))
    assert sorted(data) == sorted([(0, 0), (2, 2), (2, 0), (0, 2)])
    np.testing.assert_allclose(weights, [0.25] * 4)  # the crossing halves both edges
    assert out[0] == ("begin", GL_TRIANGLES, "poly") and out[-1] == ("end", "poly")
    assert out.count(("new", 1)) == 2  # both triangles of the bow tie end at the crossing


def test_crossing_without_combine_is_an_error():
    out, errors, _ = _collect([[(0, 0), (2, 2), (2, 0), (0, 2)]], combine=False)
    from glfixed.constants import GLU_TESS_NEED_COMBINE_CALLBACK

    assert errors == [GLU_TESS_NEED_COMBINE_CALLBACK] and out == []


def test_boundary_only_loops_and_orientation():
    out, _, _ = _collect([[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (3, 1), (3, 3), (1, 3)]],
                         GLU_TESS_BOUNDARY_ONLY=True)
    loops, current = [], None
    for item in out:
        if isinstance(item, tuple) and item and item[0] == "begin":
            assert item[1] == GL_LINE_LOOP
            current = []
        elif isinstance(item, tuple) and item and item[0] == "end":
            loops.append(current)
        else:
            current.append(item)
    areas = sorted(0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(loop, loop[1:] + loop[:1])) for loop in loops)
    assert areas == [-4.0, 16.0]  # the outline counter-clockwise, the hole (drawn CCW, odd rule) clockwise


def test_state_errors_and_properties():
    from glfixed import glu
    from glfixed.constants import (
        GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_TESS_MISSING_BEGIN_CONTOUR, GLU_TESS_MISSING_BEGIN_POLYGON,
        GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_MISSING_END_POLYGON,
    )

    errors, out = [], []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, errors.append)
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, out.append)
    glu.gluTessVertex(tess, (0, 0, 0), "a")  # no polygon, no contour: both begun for us
    assert errors == [GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_CONTOUR]
    glu.gluTessVertex(tess, (1, 0, 0), "b")
    glu.gluTessVertex(tess, (0, 1, 0), "c")
    glu.gluTessEndPolygon(tess)  # the contour is ended for us, then the triangle is made
    assert errors[-1] == GLU_TESS_MISSING_END_CONTOUR and sorted(out) == ["a", "b", "c"]
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginPolygon(tess, None)
    assert errors[-1] == GLU_TESS_MISSING_END_POLYGON
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, 12345)
    glu.gluTessProperty(tess, glu.GLU_TESS_TOLERANCE, 2.0)
    glu.gluTessProperty(tess, 999, 1.0)
    assert errors[-3:] == [GLU_INVALID_VALUE, GLU_INVALID_VALUE, GLU_INVALID_ENUM]
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE)
    assert glu.gluGetTessProperty(tess, glu.GLU_TESS_WINDING_RULE) == glu.GLU_TESS_WINDING_POSITIVE
    assert glu.gluGetTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY) == 0.0


def test_glu_1_1_names():
    from glfixed import glu

    out = []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_BEGIN, lambda mode: out.append(mode))
    glu.gluTessCallback(tess, glu.GLU_VERTEX, out.append)
    glu.gluTessCallback(tess, glu.GLU_END, lambda: out.append("end"))
    glu.gluBeginPolygon(tess)
    for v in ((0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)):
        glu.gluTessVertex(tess, v, v[:2])
    glu.gluNextContour(tess, glu.GLU_INTERIOR)
    for v in ((1, 1, 0), (1, 3, 0), (3, 3, 0), (3, 1, 0)):
        glu.gluTessVertex(tess, v, v[:2])
    glu.gluEndPolygon(tess)
    assert out[0] == GL_TRIANGLES and out[-1] == "end" and len(out) == 2 + 3 * 8


def test_tessellation_in_a_display_list(glfixed_context):
    """The tessellator's callbacks call GL: compiled into a list, the triangles replay."""
    import glfixed.gl as gl
    from glfixed import glu

    glfixed_context.make_current()
    glfixed_context.reset_state()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
    glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginContour(tess)
    for v in ((-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (0, 0, 0), (-0.5, 0.5, 0)):
        glu.gluTessVertex(tess, v, v)
    glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    gl.glEndList()
    assert glfixed_context.tracker.take_commands() == []
    gl.glCallList(lst)
    (draw,) = glfixed_context.tracker.take_commands()
    assert draw.primitive_count == 3
