"""glPolygonMode per face and edge flags (GL 2.1 section 3.5.4) on every backend.

* By hand, in a pixel-aligned view: a polygon drawn as lines covers its own
  sides and never the diagonal of its triangulation; GL_FRONT and GL_BACK take
  their own modes, culling comes first, glFrontFace decides the facing; points
  land on the vertices; an edge whose starting vertex's edge flag is false is not
  drawn (immediate mode, the edge flag array, display lists), strips and fans
  ignore the flags; lines and points of back-facing polygons take the back
  material with two-sided lighting, and flat shading the polygon's provoking
  vertex.
* Images: the GPU against Mesa's own fixed function (the same llvmpipe, 1 LSB),
  and against the CPU reference (line pixels may move by one pixel, colours of
  the pixels both cover within 2 LSB).
"""

from __future__ import annotations

import numpy as np
import pytest

from geometry import MESA_TOL, assert_lines_close, image_of, lit, pixel_view
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluDeleteQuadric, gluLookAt, gluNewQuadric, gluPerspective, gluSphere

BACKENDS = ("egl", "cpu", "legacy")
SIZE = 32


def _square(x0: float, y0: float, x1: float, y1: float, ccw: bool = True, mode: int = GL_QUADS) -> None:
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    glBegin(mode)
    for v in corners if ccw else corners[::-1]:
        glVertex2f(*v)
    glEnd()


def _outline(x0: int, y0: int, x1: int, y1: int) -> tuple[set, set]:
    """(pixels that may be lit, pixels that must be lit) of a rectangle's sides drawn between
    pixel centres: the sides' rows and columns; their corners depend on which end of each
    side the rasterizer draws, the rest is covered."""
    may = {(x, y) for x in range(x0, x1 + 1) for y in (y0, y1)} | {(x, y) for x in (x0, x1) for y in range(y0, y1 + 1)}
    must = {(x, y) for x in range(x0 + 1, x1) for y in (y0, y1)} | {(x, y) for x in (x0, x1) for y in range(y0 + 1, y1)}
    return may, must


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("mode", [GL_QUADS, GL_POLYGON])
def test_lines_are_the_polygons_own_sides(render, backend, mode):
    def scene():
        pixel_view(SIZE)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        _square(4.5, 4.5, 20.5, 20.5, mode=mode)

    pixels = lit(image_of(render(backend, scene, SIZE)))
    may, must = _outline(4, 4, 20, 20)
    assert must <= pixels <= may, f"extra {sorted(pixels - may)[:8]}, missing {sorted(must - pixels)[:8]}"
    assert not {(k, k) for k in range(6, 19)} & pixels, "the diagonal a-c was drawn"
    assert not {(k, 24 - k) for k in range(6, 19)} & pixels, "the diagonal b-d was drawn"


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("front_face", [GL_CCW, GL_CW])
def test_each_face_takes_its_own_mode(render, backend, front_face):
    """Front faces outlined, back faces filled: the counter-clockwise square is front for
    GL_CCW, the clockwise one for GL_CW."""

    def scene():
        pixel_view(SIZE)
        glFrontFace(front_face)
        glPolygonMode(GL_FRONT, GL_LINE)
        glPolygonMode(GL_BACK, GL_FILL)
        _square(2.5, 2.5, 12.5, 12.5, ccw=True)
        _square(18.5, 18.5, 28.5, 28.5, ccw=False)

    image = image_of(render(backend, scene, SIZE))
    ccw_filled = image[7, 7, 3] != 0
    cw_filled = image[23, 23, 3] != 0
    assert (ccw_filled, cw_filled) == ((False, True) if front_face == GL_CCW else (True, False))
    outlined = (2, 2, 12, 12) if front_face == GL_CCW else (18, 18, 28, 28)
    may, must = _outline(*outlined)
    x0, y0 = outlined[:2]
    assert must <= lit(image) and not (lit(image) & {(x, y) for x in range(x0 + 1, x0 + 10) for y in range(y0 + 1, y0 + 10)})


@pytest.mark.parametrize("backend", BACKENDS)
def test_culling_comes_first(render, backend):
    def scene():
        pixel_view(SIZE)
        glEnable(GL_CULL_FACE)
        glCullFace(GL_FRONT)
        glPolygonMode(GL_FRONT, GL_POINT)
        glPolygonMode(GL_BACK, GL_LINE)
        _square(2.5, 2.5, 12.5, 12.5, ccw=True)  # front: culled, no points
        _square(18.5, 18.5, 28.5, 28.5, ccw=False)  # back: outlined

    pixels = lit(image_of(render(backend, scene, SIZE)))
    may, must = _outline(18, 18, 28, 28)
    assert must <= pixels <= may


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("front, back, cull, drawn", [
    (GL_LINE, GL_FILL, False, True), (GL_FILL, GL_LINE, False, False), (GL_LINE, GL_LINE, True, False)])
def test_zero_area_triangles_count_as_front_facing(render, backend, front, back, cull, drawn):
    """A triangle with two equal vertices (as triangle strips make at a sphere's poles) draws
    its edges in the front face's mode, unless culling removes it (measured on Mesa 22.3.6:
    GL leaves the facing of a zero-area polygon open)."""

    def scene():
        pixel_view(SIZE)
        glPolygonMode(GL_FRONT, front)
        glPolygonMode(GL_BACK, back)
        if cull:
            glEnable(GL_CULL_FACE)
        glBegin(GL_TRIANGLES)
        for v in ((4.5, 6.5), (4.5, 6.5), (26.5, 6.5)):
            glVertex2f(*v)
        glEnd()

    pixels = lit(image_of(render(backend, scene, SIZE)))
    if drawn:  # the edges run along row 6 both ways; which ends they include is the line rule's
        assert {(x, 6) for x in range(5, 26)} <= pixels <= {(x, 6) for x in range(4, 27)}
    else:
        assert not pixels


@pytest.mark.parametrize("backend", BACKENDS)
def test_points_land_on_the_vertices(render, backend):
    def scene():
        pixel_view(SIZE)
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
        glBegin(GL_QUADS)
        for x, y in ((3.5, 4.5), (20.5, 6.5), (25.5, 27.5), (8.5, 22.5)):
            glVertex2f(x, y)
        glEnd()
        glBegin(GL_POLYGON)
        for i, (x, y) in enumerate(((2.5, 29.5), (6.5, 29.5), (9.5, 27.5), (12.5, 30.5))):
            glEdgeFlag(i != 2)  # vertex 2 starts no boundary edge: no point
            glVertex2f(x, y)
        glEnd()

    assert lit(image_of(render(backend, scene, SIZE))) == {(3, 4), (20, 6), (25, 27), (8, 22), (2, 29), (6, 29), (12, 30)}


def _emissive_two_side() -> None:
    """Lighting without lights: a polygon's colour is its face's emission (front red, back blue)."""
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_EMISSION, (1.0, 0.0, 0.0, 1.0))
    glMaterialfv(GL_BACK, GL_EMISSION, (0.0, 0.0, 1.0, 1.0))


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("mode", [GL_LINE, GL_POINT])
def test_back_faces_light_their_lines_and_points_with_the_back_material(render, backend, mode):
    def scene():
        pixel_view(SIZE)
        _emissive_two_side()
        glPolygonMode(GL_FRONT_AND_BACK, mode)
        _square(2.5, 2.5, 12.5, 12.5, ccw=True)
        _square(18.5, 18.5, 28.5, 28.5, ccw=False)

    image = image_of(render(backend, scene, SIZE))
    front = {tuple(image[y, x, :3]) for x, y in lit(image) if x < 16}
    back = {tuple(image[y, x, :3]) for x, y in lit(image) if x >= 16}
    assert front == {(255, 0, 0)} and back == {(0, 0, 255)}


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("mode, provoking", [(GL_POLYGON, 0), (GL_QUADS, 3), (GL_TRIANGLES, 2)])
def test_flat_lines_take_the_polygons_provoking_vertex(render, backend, mode, provoking):
    colours = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0)]
    corners = [(3.5, 3.5), (27.5, 5.5), (25.5, 27.5), (5.5, 24.5)][: 3 if mode == GL_TRIANGLES else 4]

    def scene():
        pixel_view(SIZE)
        glShadeModel(GL_FLAT)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glBegin(mode)
        for colour, corner in zip(colours, corners):
            glColor3f(*colour)
            glVertex2f(*corner)
        glEnd()

    image = image_of(render(backend, scene, SIZE))
    expected = tuple(int(255 * c) for c in colours[provoking])
    assert {tuple(image[y, x, :3]) for x, y in lit(image)} == {expected}


@pytest.mark.parametrize("backend", BACKENDS)
def test_edge_flags_hide_edges(render, backend):
    """Right side hidden by vertex b's flag (immediate mode), bottom by a's (edge flag
    array); a list replays the array as compiled; strips and fans draw every edge."""

    def scene():
        pixel_view(SIZE)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glBegin(GL_POLYGON)
        for flag, v in zip((True, False, True, True), ((2.5, 2.5), (12.5, 2.5), (12.5, 12.5), (2.5, 12.5))):
            glEdgeFlag(flag)
            glVertex2f(*v)
        glEnd()
        glEdgeFlag(GL_TRUE)
        square = np.array([(18.5, 2.5), (28.5, 2.5), (28.5, 12.5), (18.5, 12.5)], np.float32)
        glEnableClientState(GL_VERTEX_ARRAY)
        glVertexPointer(2, GL_FLOAT, 0, square)
        glEnableClientState(GL_EDGE_FLAG_ARRAY)
        glEdgeFlagPointer(0, np.array([0, 1, 1, 1], np.uint8))
        glNewList(1, GL_COMPILE)
        glDrawArrays(GL_QUADS, 0, 4)
        glEndList()
        glEdgeFlagPointer(0, np.ones(4, np.uint8))  # the list keeps the flags of compile time
        glCallList(1)
        glEdgeFlagPointer(0, np.zeros(4, np.uint8))
        strip = np.array([(2.5, 18.5), (2.5, 28.5), (12.5, 18.5), (12.5, 28.5)], np.float32)
        glVertexPointer(2, GL_FLOAT, 0, strip)
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4)  # flags do not apply: the diagonal is an edge
        glDisableClientState(GL_EDGE_FLAG_ARRAY)

    pixels = lit(image_of(render(backend, scene, SIZE)))
    assert not {(12, y) for y in range(4, 11)} & pixels and {(x, 2) for x in range(4, 11)} <= pixels
    assert not {(x, 2) for x in range(20, 27)} & pixels and {(28, y) for y in range(4, 11)} <= pixels
    assert {(7, 23), (8, 23)} & pixels, "the strip's shared edge (its diagonal) was not drawn"


@pytest.mark.parametrize("backend", BACKENDS)
def test_current_edge_flag_false_hides_every_edge_of_arrays(render, backend):
    def scene():
        pixel_view(SIZE)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glEdgeFlag(GL_FALSE)
        glEnableClientState(GL_VERTEX_ARRAY)
        glVertexPointer(2, GL_FLOAT, 0, np.array([(4.5, 4.5), (20.5, 4.5), (20.5, 20.5), (4.5, 20.5)], np.float32))
        glDrawArrays(GL_POLYGON, 0, 4)
        glDrawArrays(GL_TRIANGLE_FAN, 12, 0)
        glColor3f(0.0, 1.0, 0.0)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)  # fans ignore flags

    image = image_of(render(backend, scene, SIZE))
    assert {tuple(image[y, x, :3]) for x, y in lit(image)} == {(0, 255, 0)}


@pytest.mark.parametrize("backend", ["egl", "cpu"])
def test_viewer_wireframe_override_outlines_polygons(contexts, backend):
    ctx = contexts.get(backend, SIZE, SIZE)
    ctx.make_current()
    ctx.reset_state()
    ctx.tracker.overrides.wireframe = True
    ctx.tracker.changed()
    pixel_view(SIZE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)  # the override draws lines anyway
    _square(4.5, 4.5, 20.5, 20.5)
    ctx.flush()
    pixels = lit(np.flipud(ctx.image()))
    ctx.reset_state()
    may, must = _outline(4, 4, 20, 20)
    assert must <= pixels <= may


# -- images: the GPU against Mesa and against the CPU reference --------------------------------

IMAGE = 96


def _lit_view() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.6, 0.2, 1.0))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))


def _sphere(slices: int = 16, stacks: int = 12) -> None:
    q = gluNewQuadric()
    gluSphere(q, 1.3, slices, stacks)
    gluDeleteQuadric(q)


def cut_sphere() -> None:
    """A clip plane opens the sphere: outer faces outlined, inner (back) faces filled."""
    _lit_view()
    glClipPlane(GL_CLIP_PLANE0, (0.0, -1.0, 0.4, 0.3))
    glEnable(GL_CLIP_PLANE0)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_FILL)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    _sphere()


def culled_flat_wire() -> None:
    """Flat-shaded outlines of the front faces.  No depth test: neighbours share edges at
    equal depth, where the depth test's outcome hangs on the last bit of interpolation."""
    _lit_view()
    glDisable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glEnable(GL_CULL_FACE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glRotatef(25.0, 1.0, 1.0, 0.0)
    _sphere(12, 8)


def point_sphere() -> None:
    """Front faces as points over back faces as lines.  No depth test, for the same reason
    (the silhouette's vertices belong to both)."""
    _lit_view()
    glDisable(GL_DEPTH_TEST)
    glPointSize(3.0)
    glPolygonMode(GL_FRONT, GL_POINT)
    glPolygonMode(GL_BACK, GL_LINE)
    glRotatef(20.0, 1.0, 1.0, 0.0)
    _sphere(12, 8)


def smooth_quads_half_filled() -> None:
    """Smooth colours on quads of both windings: front ones outlined, back ones filled
    (split along b-d, as Mesa's draw module splits polygons it does not fill)."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_FILL)
    glBegin(GL_QUADS)
    for i in range(4):
        for j in range(4):
            x, y = -0.9 + 0.45 * i, -0.9 + 0.45 * j
            corners = [(x, y), (x + 0.4, y + 0.03), (x + 0.37, y + 0.41), (x + 0.02, y + 0.38)]
            if (i + j) % 2:
                corners = corners[::-1]
            for k, (cx, cy) in enumerate(corners):
                glColor3f(k == 0 or k == 3, k == 1 or k == 3, k == 2)
                glVertex2f(cx, cy)
    glEnd()


def blended_mixed_modes() -> None:
    """No depth test, blending on: lines, fills and points in drawing order."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_FILL)
    glBegin(GL_TRIANGLES)
    for k in range(6):
        x = 0.1 + 0.12 * k
        glColor4f(1.0, 0.2 * k, 0.0, 0.6)
        corners = [(x, 0.1), (x + 0.3, 0.2), (x + 0.1, 0.8)]
        for cx, cy in corners if k % 2 else corners[::-1]:
            glVertex2f(cx, cy)
    glEnd()
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    glPointSize(3.0)
    glBegin(GL_QUAD_STRIP)
    for k in range(6):
        glColor4f(0.0, 1.0, 0.2 * k, 0.5)
        glVertex2f(0.1 + 0.15 * k, 0.85)
        glVertex2f(0.1 + 0.15 * k, 0.95)
    glEnd()


def polygon_edge_flags() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    ring = np.array([(0.8 * np.cos(a), 0.8 * np.sin(a)) for a in np.linspace(0.0, 2 * np.pi, 10)[:-1]], np.float32)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, ring)
    glEnableClientState(GL_EDGE_FLAG_ARRAY)
    glEdgeFlagPointer(0, np.array([1, 0, 1, 1, 0, 1, 1, 0, 1], np.uint8))
    glColor3f(1.0, 1.0, 0.0)
    glDrawArrays(GL_POLYGON, 0, 9)
    glDisableClientState(GL_EDGE_FLAG_ARRAY)
    glScalef(0.6, 0.6, 1.0)
    glColor3f(0.0, 1.0, 1.0)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 9)


def textured_fogged_outlines() -> None:
    """Texture coordinates and the fog coordinate pass through the primitive stage: quads of
    both windings under a checker texture and linear fog, front ones outlined."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    texture = np.zeros((8, 8, 3), np.uint8)
    texture[::2, ::2] = 255
    texture[1::2, 1::2] = (255, 64, 0)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texture.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 4.0)
    glFogf(GL_FOG_END, 7.0)
    glFogfv(GL_FOG_COLOR, (0.2, 0.3, 0.4, 1.0))
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_FILL)
    glRotatef(65.0, 1.0, 0.0, 0.0)
    glBegin(GL_QUADS)
    for i in range(-2, 2):
        for j in range(-2, 2):
            corners = ((0, 0), (1, 0), (1, 1), (0, 1)) if (i + j) % 2 else ((0, 0), (0, 1), (1, 1), (1, 0))
            for a, b in corners:
                # texel centres, not boundaries, along the edges: nearest sampling stays put
                glTexCoord2f((i + a + 2) / 4 + 1 / 16, (j + b + 2) / 4 + 1 / 16)
                glVertex3f((i + a) * 0.6, (j + b) * 0.6, 0.0)
    glEnd()


def per_fragment_two_side_outlines() -> None:
    """Per-fragment lighting (glfixed's own): the lines of back faces take the back material."""
    _lit_view()
    glShadeModel(GL_PER_FRAGMENT_GLFIXED)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    glClipPlane(GL_CLIP_PLANE0, (0.2, 0.3, -1.0, 0.4))  # opens the side facing the eye
    glEnable(GL_CLIP_PLANE0)
    glPolygonMode(GL_FRONT, GL_FILL)
    glPolygonMode(GL_BACK, GL_LINE)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    _sphere()


SCENES = {f.__name__: f for f in (cut_sphere, culled_flat_wire, point_sphere, smooth_quads_half_filled,
                                   blended_mixed_modes, polygon_edge_flags, textured_fogged_outlines)}
#: pixels the CPU reference's lines may cover where the GPU's do not, or the reverse: none
#: here (measured).  The CPU's diamond-exit rule and llvmpipe's line setup disagree only on
#: some line ends (lines running down from a pixel centre, wide lines), which these avoid.
CPU_MOVED = 0


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", SCENES)
def test_gpu_matches_mesa(render, image_compare, name):
    mesa = image_of(render("legacy", SCENES[name], IMAGE))
    gpu = image_of(render("egl", SCENES[name], IMAGE))
    assert (gpu[..., 3] != 0).any()
    image_compare(mesa, gpu, name="mesa-vs-gpu", **MESA_TOL)


@pytest.mark.parametrize("name", [*SCENES, "per_fragment_two_side_outlines"])
def test_gpu_matches_cpu_reference(render, image_compare, name):
    scene = SCENES.get(name, per_fragment_two_side_outlines)
    cpu = image_of(render("cpu", scene, IMAGE))
    gpu = image_of(render("egl", scene, IMAGE))
    assert_lines_close(image_compare, cpu, gpu, CPU_MOVED)
