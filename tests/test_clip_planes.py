"""User clip planes (glClipPlane, GL 2.1 section 2.12) on every backend.

* By hand, in a pixel-aligned view: a plane keeps the pixels whose centre's eye
  coordinates give dot(plane, eye) >= 0; the plane is multiplied by the inverse
  of the modelview current at glClipPlane (eye space, like a light position) and
  later matrix changes do not move it; glGetClipPlane returns that eye-space
  plane; points, lines and polygons are all clipped; the eight planes Mesa
  offers all work together; an outline cut by a user plane gets an edge along
  it, one cut by the view volume does not.
* Images: clipped lit objects, filled, outlined and as points, GPU against Mesa
  (1 LSB) and against the CPU reference.
"""

from __future__ import annotations

import numpy as np
import pytest

from geometry import MESA_TOL, assert_lines_close, image_of, line_pixels, lit, pixel_view
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluDeleteQuadric, gluLookAt, gluNewQuadric, gluPerspective, gluSphere

BACKENDS = ("egl", "cpu", "legacy")
SIZE = 32


def _cover(z: float = 0.0) -> None:
    """A quad over the whole view."""
    glBegin(GL_QUADS)
    for x, y in ((0.0, 0.0), (SIZE, 0.0), (SIZE, SIZE), (0.0, SIZE)):
        glVertex3f(x, y, z)
    glEnd()


def _all() -> set[tuple[int, int]]:
    return {(x, y) for x in range(SIZE) for y in range(SIZE)}


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_plane_keeps_one_side(render, backend):
    def scene():
        pixel_view(SIZE)
        glClipPlane(GL_CLIP_PLANE0, (1.0, 0.0, 0.0, -12.0))  # x >= 12
        glEnable(GL_CLIP_PLANE0)
        _cover()

    assert lit(image_of(render(backend, scene, SIZE))) == {(x, y) for x, y in _all() if x >= 12}


@pytest.mark.parametrize("backend", BACKENDS)
def test_the_plane_is_kept_in_eye_space(render, backend):
    """glClipPlane under a 90 degree turn about the window centre: the turn takes object +x to
    eye +y, so object x <= 0 is eye y <= 16; the modelview then changes, and the plane stays."""

    def scene():
        pixel_view(SIZE)
        glTranslatef(16.0, 16.0, 0.0)
        glRotatef(90.0, 0.0, 0.0, 1.0)
        glClipPlane(GL_CLIP_PLANE2, (-1.0, 0.0, 0.0, 0.0))  # object x <= 0: eye y <= 16
        glLoadIdentity()
        glEnable(GL_CLIP_PLANE2)
        glTranslatef(3.0, 0.0, 0.0)  # moves the quad, not the plane
        glTranslatef(-3.0, 0.0, 0.0)
        _cover()

    assert lit(image_of(render(backend, scene, SIZE))) == {(x, y) for x, y in _all() if y < 16}


def test_get_clip_plane_returns_the_eye_space_plane(contexts):
    ctx = contexts.get("cpu", 8, 8)
    ctx.make_current()
    ctx.reset_state()
    glTranslatef(2.0, 3.0, 4.0)
    glScalef(2.0, 1.0, 1.0)
    glClipPlane(GL_CLIP_PLANE5, (1.0, 1.0, 0.0, 1.0))
    # M = T(2, 3, 4) S(2, 1, 1); p M^-1 = (1/2, 1, 0, 1 - 2/2 - 3) = (0.5, 1, 0, -3)
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE5), (0.5, 1.0, 0.0, -3.0))
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE0), (0.0, 0.0, 0.0, 0.0))
    assert glGetError() == GL_NO_ERROR


@pytest.mark.parametrize("backend", BACKENDS)
def test_points_lines_and_polygons_are_clipped(render, backend):
    def scene():
        pixel_view(SIZE)
        glClipPlane(GL_CLIP_PLANE1, (1.0, 0.0, 0.0, -12.0))  # x >= 12
        glEnable(GL_CLIP_PLANE1)
        glBegin(GL_POINTS)
        glVertex2f(8.5, 28.5)
        glVertex2f(20.5, 28.5)
        glEnd()
        glBegin(GL_LINES)
        glVertex2f(2.5, 20.5)
        glVertex2f(29.5, 20.5)
        glEnd()
        glBegin(GL_TRIANGLES)
        glVertex2f(2.0, 2.0)
        glVertex2f(30.0, 2.0)
        glVertex2f(2.0, 10.0)
        glEnd()

    pixels = lit(image_of(render(backend, scene, SIZE)))
    assert {(x, y) for x, y in pixels if y > 24} == {(20, 28)}
    assert {(x, y) for x, y in pixels if 16 < y < 24} == line_pixels(12, 29, 20)
    assert min(x for x, y in pixels if y < 12) == 12


@pytest.mark.parametrize("backend", BACKENDS)
def test_eight_planes_at_once(render, backend):
    """GL_CLIP_PLANE0 .. 7 (Mesa's GL_MAX_CLIP_PLANES) cut a square to an octagon."""

    def scene():
        pixel_view(SIZE)
        c = 15.5  # around pixel centre (15, 15)
        planes = [(1, 0, 0, -(c - 10)), (-1, 0, 0, c + 10), (0, 1, 0, -(c - 10)), (0, -1, 0, c + 10),
                  (1, 1, 0, -(2 * c - 14)), (-1, -1, 0, 2 * c + 14), (1, -1, 0, 14), (-1, 1, 0, 14)]
        for i, p in enumerate(planes):
            glClipPlane(GL_CLIP_PLANE0 + i, p)
            glEnable(GL_CLIP_PLANE0 + i)
        _cover()

    def inside(x, y):
        u, v = x + 0.5 - 15.5, y + 0.5 - 15.5
        return abs(u) <= 10 and abs(v) <= 10 and abs(u + v) <= 14 and abs(u - v) <= 14

    expected = {(x, y) for x, y in _all() if inside(x, y)}
    assert glGetIntegerv(GL_MAX_CLIP_PLANES) == 8
    pixels = lit(image_of(render(backend, scene, SIZE)))
    # pixel centres on a plane are a matter of the rasterizer's fill rule; none lies farther off
    boundary = {(x, y) for x, y in _all() if inside(x, y) != inside(x + 0.01, y + 0.01) or
                inside(x, y) != inside(x - 0.01, y - 0.01) or inside(x, y) != inside(x + 0.01, y - 0.01)
                or inside(x, y) != inside(x - 0.01, y + 0.01)}
    assert pixels - boundary == expected - boundary


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("mode", [GL_LINE, GL_POINT])
def test_outlines_get_an_edge_along_a_user_plane(render, backend, mode):
    """A square cut at x = 12.5 by a user plane: the cut is a boundary edge, and its new vertices
    are drawn as points.  Cut by the window's left side, the outline gets no edge there; the
    vertex where it comes back into the window keeps the flag of the edge it cuts (a point).

    Polygons are clipped triangle by triangle (as in Mesa): the diagonal b-d crosses the plane
    at (12.5, 9.5), which becomes a vertex of both halves, where the two pieces of the cut meet."""

    def scene():
        pixel_view(SIZE)
        glPolygonMode(GL_FRONT_AND_BACK, mode)
        glClipPlane(GL_CLIP_PLANE0, (1.0, 0.0, 0.0, -12.5))
        glEnable(GL_CLIP_PLANE0)
        glBegin(GL_QUADS)
        for v in ((4.5, 4.5), (20.5, 4.5), (20.5, 14.5), (4.5, 14.5)):
            glVertex2f(*v)
        glEnd()
        glDisable(GL_CLIP_PLANE0)
        glBegin(GL_QUADS)  # runs out of the window on the left
        for v in ((-10.5, 18.5), (20.5, 18.5), (20.5, 28.5), (-10.5, 28.5)):
            glVertex2f(*v)
        glEnd()

    pixels = lit(image_of(render(backend, scene, SIZE)))
    if mode == GL_LINE:
        assert {(12, y) for y in (5, 6, 7, 8, 10, 11, 12, 13)} <= pixels  # row 9: where the pieces meet
        assert not {(x, 9) for x in range(4, 12)} & pixels  # nothing left of the cut
        assert not {(0, y) for y in range(20, 27)} & pixels
    else:
        assert {(x, y) for x, y in pixels if y < 16} == {(12, 4), (20, 4), (20, 14), (12, 14), (12, 9)}
        assert {(x, y) for x, y in pixels if y > 16} == {(20, 18), (20, 28), (0, 18)}


# -- images -----------------------------------------------------------------------------------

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
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))


def clipped_teapot() -> None:
    from glfixed.glut import glutSolidTeapot

    _lit_view()
    glPushMatrix()
    glRotatef(40.0, 0.0, 0.0, 1.0)
    glClipPlane(GL_CLIP_PLANE1, (1.0, 0.0, 0.0, 0.1))
    glPopMatrix()
    glClipPlane(GL_CLIP_PLANE3, (0.0, 0.0, -1.0, 0.6))
    glEnable(GL_CLIP_PLANE1)
    glEnable(GL_CLIP_PLANE3)
    glFrontFace(GL_CW)
    glRotatef(20.0, 1.0, 1.0, 0.0)
    glutSolidTeapot(1.0)


def sliced_spheres() -> None:
    """The same sliced sphere filled, outlined and as points, side by side, back faces culled.
    No depth test: a silhouette's front and back edges lie at equal depth, where the test's
    outcome hangs on the last bit of interpolation."""
    _lit_view()
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)
    glClipPlane(GL_CLIP_PLANE4, (0.3, -1.0, 0.2, 0.25))
    glEnable(GL_CLIP_PLANE4)
    glPointSize(2.0)
    q = gluNewQuadric()
    for x, mode in ((-1.3, GL_FILL), (0.0, GL_LINE), (1.3, GL_POINT)):
        glPushMatrix()
        glTranslatef(x, 0.0, 0.0)
        glRotatef(30.0, 1.0, 0.0, 0.0)
        glPolygonMode(GL_FRONT_AND_BACK, mode)
        gluSphere(q, 0.6, 12, 9)
        glPopMatrix()
    gluDeleteQuadric(q)


SCENES = {f.__name__: f for f in (clipped_teapot, sliced_spheres)}


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", SCENES)
def test_gpu_matches_mesa(render, image_compare, name):
    mesa = image_of(render("legacy", SCENES[name], IMAGE))
    gpu = image_of(render("egl", SCENES[name], IMAGE))
    assert (gpu[..., 3] != 0).any()
    image_compare(mesa, gpu, name="mesa-vs-gpu", **MESA_TOL)


def test_clipped_teapot_matches_the_cpu_reference(render, image_compare):
    cpu = image_of(render("cpu", clipped_teapot, IMAGE))
    gpu = image_of(render("egl", clipped_teapot, IMAGE))
    image_compare(cpu, gpu, name="cpu-vs-gpu", mask_edges=True, coverage=(cpu[..., 3] != 0, gpu[..., 3] != 0),
                  mask=(cpu[..., 3] == 0) & (gpu[..., 3] == 0), atol=2, max_fraction=0.005)


def test_sliced_spheres_match_the_cpu_reference(render, image_compare):
    """The outlined sphere's poles and cut end a dozen lines on single pixels; which one the
    rasterizer draws last there depends on its line-end rule, the CPU's diamond exit or
    llvmpipe's (raster.py): measured, 6 of the 911 pixels both cover differ by 3-5 LSB."""
    cpu = image_of(render("cpu", sliced_spheres, IMAGE))
    gpu = image_of(render("egl", sliced_spheres, IMAGE))
    assert_lines_close(image_compare, cpu, gpu, 0, max_fraction=0.01)
