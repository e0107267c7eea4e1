"""glRect (GL 2.1 section 2.10) and glDepthRange (section 2.11.1) on every backend.

* glRect is a polygon: its corners in GL's order (x1,y1), (x2,y1), (x2,y2), (x1,y2) at
  z = 0, lit, culled and flat-shaded like glBegin(GL_POLYGON) (the provoking vertex of a
  polygon is its first corner).
* glDepthRange maps window z to near + (far - near) (z_ndc + 1) / 2: read back by hand
  values, and drawn so that it decides which object is in front.
* Images: GPU vs Mesa's fixed function (1 LSB), GPU vs the CPU reference (2 LSB away from
  edges); the GL state rules (clamping, errors, glPushAttrib, display lists).
"""

from __future__ import annotations

import numpy as np
import pytest

from glfixed.gl import *  # noqa: F403

BACKENDS = ("egl", "cpu", "legacy")
SIZE = 64
MESA_TOL = {"atol": 1, "max_fraction": 0.001}
CPU_TOL = {"atol": 2, "max_fraction": 0.005}


@pytest.fixture
def gl(contexts):
    ctx = contexts.get("cpu", 8, 8)
    ctx.make_current()
    ctx.reset_state()
    yield ctx
    ctx.reset_state()


def _ortho(near: float = -1.0, far: float = 1.0) -> None:
    glViewport(0, 0, SIZE, SIZE)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)


def _pixel(rendered, x: int, y: int) -> np.ndarray:
    """Pixel (x, y) in GL's window coordinates (row 0 at the bottom)."""
    if isinstance(rendered, str):
        pytest.skip(rendered)
    return rendered.image[SIZE - 1 - y, x].astype(int)


# -- glRect ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("backend", BACKENDS)
def test_rect_covers_its_corners_at_z_zero(render, backend):
    def scene():
        _ortho()
        glEnable(GL_DEPTH_TEST)
        glDepthFunc(GL_LESS)
        glColor3f(1.0, 0.5, 0.0)
        glRectf(-0.5, -0.25, 0.5, 0.75)  # window x 16..48, y 24..56
        # a quad at z_eye = +0.5 (window z 0.25) in front: hides the rect's left half only
        glColor3f(0.0, 0.0, 1.0)
        glBegin(GL_TRIANGLES)
        for x, y in ((-1.0, -1.0), (0.0, -1.0), (0.0, 1.0), (-1.0, -1.0), (0.0, 1.0), (-1.0, 1.0)):
            glVertex3f(x, y, 0.5)
        glEnd()
        # one at z_eye = -0.5 (window z 0.75) behind the rect (z = 0, window 0.5): hidden by it
        glColor3f(0.0, 1.0, 0.0)
        glBegin(GL_TRIANGLES)
        for x, y in ((0.0, -1.0), (1.0, -1.0), (1.0, 1.0), (0.0, -1.0), (1.0, 1.0), (0.0, 1.0)):
            glVertex3f(x, y, -0.5)
        glEnd()

    r = render(backend, scene, SIZE)
    assert tuple(_pixel(r, 40, 40)[:3]) == (255, 128, 0)  # rect over the far quad
    assert tuple(_pixel(r, 20, 40)[:3]) == (0, 0, 255)  # near quad over the rect
    assert tuple(_pixel(r, 40, 10)[:3]) == (0, 255, 0)  # below the rect
    assert tuple(_pixel(r, 40, 60)[:3]) == (0, 255, 0)  # above: y2 = 0.75 is window 56
    assert tuple(_pixel(r, 40, 55)[:3]) == (255, 128, 0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_rect_winding_is_culled_like_a_polygon(render, backend):
    """(x1, y1) below-left of (x2, y2): counter-clockwise, front; swapped x: clockwise, back."""

    def scene():
        _ortho()
        glEnable(GL_CULL_FACE)
        glCullFace(GL_BACK)
        glColor3f(1.0, 1.0, 1.0)
        glRecti(-1, -1, 0, 0)  # CCW: drawn
        glRectd(1.0, -1.0, 0.0, 0.0)  # CW: culled
        glRectsv((0, 0), (1, 1))  # CCW: drawn
        glRectfv((0.0, 0.0), (-1.0, 1.0))  # CW: culled

    r = render(backend, scene, SIZE)
    assert _pixel(r, 16, 16)[0] == 255 and _pixel(r, 48, 48)[0] == 255
    assert _pixel(r, 48, 16)[3] == 0 and _pixel(r, 16, 48)[3] == 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_flat_rect_takes_its_first_corners_colour(render, backend):
    """The provoking vertex of a polygon is its first vertex: (x1, y1)."""

    def scene():
        _ortho()
        glShadeModel(GL_FLAT)
        # glRect takes one colour (the current one) for all four corners: in a display list
        # of glRect calls the colour set before each is the one used
        glColor3f(0.25, 0.5, 0.75)
        glRectf(-1.0, -1.0, 1.0, 1.0)

    r = render(backend, scene, SIZE)
    assert tuple(_pixel(r, 5, 5)[:3]) == (64, 128, 191) and tuple(_pixel(r, 60, 60)[:3]) == (64, 128, 191)


def test_rect_is_the_polygon_gl_defines(gl):
    """The draw glRect records equals glBegin(GL_POLYGON) with its four corners."""
    glColor3f(0.2, 0.4, 0.6)
    glNormal3f(0.0, 0.6, 0.8)
    glRectf(0.5, 1.5, -2.0, 3.0)
    (ours,) = gl.tracker.take_commands()
    glBegin(GL_POLYGON)
    for x, y in ((0.5, 1.5), (-2.0, 1.5), (-2.0, 3.0), (0.5, 3.0)):
        glVertex2f(x, y)
    glEnd()
    (theirs,) = gl.tracker.take_commands()
    for attribute in ("position", "normal", "color", "texcoord", "indices"):
        np.testing.assert_array_equal(getattr(ours, attribute), getattr(theirs, attribute))
    np.testing.assert_array_equal(ours.position[:, 2:], [[0.0, 1.0]] * 4)


def test_rect_errors_and_display_lists(gl):
    glBegin(GL_TRIANGLES)
    glRectf(0.0, 0.0, 1.0, 1.0)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert gl.tracker.take_commands() == []
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glRecti(0, 0, 1, 1)
    glEndList()
    assert gl.tracker.take_commands() == []
    glCallList(name)
    glCallList(name)
    draws = gl.tracker.take_commands()
    assert sum(d.primitive_count for d in draws) == 4  # two triangles a rect, twice
    assert glGetError() == GL_NO_ERROR


# -- glDepthRange -------------------------------------------------------------------------------------


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("near, far", [(0.0, 1.0), (0.2, 0.6), (0.75, 0.25), (1.0, 0.0), (0.5, 0.5)])
def test_depth_range_maps_window_z(contexts, backend, near, far):
    """A quad at z_eye = -0.5 under glOrtho(.., -1, 1): z_ndc = 0.5, window z = near + (far - near) 3/4."""
    ctx = contexts.get(backend, SIZE, SIZE)
    ctx.make_current()
    ctx.reset_state()
    _ortho()
    glEnable(GL_DEPTH_TEST)  # depth is written only with the test on
    glDepthFunc(GL_ALWAYS)
    glDepthRange(near, far)
    glBegin(GL_TRIANGLES)
    for x, y in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
        glVertex3f(x, y, -0.5)
    glEnd()
    depth = glReadPixels(0, 0, SIZE, SIZE, GL_DEPTH_COMPONENT, GL_FLOAT)
    expected = near + (far - near) * 0.75
    assert glGetError() == GL_NO_ERROR
    np.testing.assert_allclose(depth, expected, atol=2**-22)  # a 24-bit depth buffer


def _overlap_scene(ranges):
    def scene():
        glViewport(0, 0, SIZE, SIZE)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 10.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glClearColor(0.0, 0.0, 0.0, 0.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glEnable(GL_COLOR_MATERIAL)
        glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 0.5, 1.0, 0.0))
        from glfixed.glu import gluDeleteQuadric, gluNewQuadric, gluSphere

        quad = gluNewQuadric()
        for (near, far), (colour, z, x) in zip(ranges, (((0.9, 0.3, 0.2), -6.0, -0.6), ((0.2, 0.8, 0.3), -3.0, 0.5),
                                                         ((0.3, 0.4, 0.9), -4.5, 0.0))):
            glDepthRange(near, far)
            glColor3f(*colour)
            glPushMatrix()
            glTranslatef(x, 0.0, z)
            gluSphere(quad, 1.2 if z < -4 else 0.7, 24, 16)
            glPopMatrix()
        gluDeleteQuadric(quad)

    return scene


#: the far sphere drawn in the front of the depth range hides the nearer ones ("always in front")
DEPTH_SCENES = {
    "default": _overlap_scene([(0.0, 1.0)] * 3),
    "far_in_front": _overlap_scene([(0.0, 0.3), (0.3, 1.0), (0.3, 1.0)]),
    "reversed": _overlap_scene([(1.0, 0.0)] * 3),
    "squeezed": _overlap_scene([(0.4, 0.45), (0.45, 0.5), (0.0, 1.0)]),
}


@pytest.fixture(scope="module")
def depth_images(render):
    cache = {}

    def get(backend, name):
        if (backend, name) not in cache:
            def scene():
                if name == "reversed":
                    glClearDepth(0.0)
                    glDepthFunc(GL_GREATER)
                DEPTH_SCENES[name]()

            r = render(backend, scene, SIZE)
            if isinstance(r, str):
                pytest.skip(r)
            cache[backend, name] = r.image
        return cache[backend, name]

    return get


def test_depth_range_changes_the_picture(depth_images):
    default, far_in_front = depth_images("egl", "default"), depth_images("egl", "far_in_front")
    assert (np.abs(default.astype(int) - far_in_front).max(axis=2) > 40).mean() > 0.05


@pytest.mark.parametrize("name", list(DEPTH_SCENES))
def test_depth_range_gpu_matches_mesa(depth_images, image_compare, name):
    image_compare(depth_images("legacy", name), depth_images("egl", name), name=f"depth_range_{name}", **MESA_TOL)


@pytest.mark.parametrize("name", list(DEPTH_SCENES))
def test_depth_range_gpu_matches_cpu_reference(depth_images, image_compare, name):
    expected, actual = depth_images("cpu", name), depth_images("egl", name)
    cov = (expected[..., 3] != 0, actual[..., 3] != 0)
    image_compare(expected, actual, name=f"depth_range_cpu_{name}", mask_edges=True, coverage=cov,
                  mask=~(cov[0] & cov[1]), **CPU_TOL)


def test_depth_range_state(gl):
    assert np.allclose(glGetDoublev(GL_DEPTH_RANGE), (0.0, 1.0))
    glDepthRange(-0.5, 2.0)  # GLclampd: clamped
    assert np.allclose(glGetDoublev(GL_DEPTH_RANGE), (0.0, 1.0))
    glDepthRange(0.25, 0.5)
    assert list(glGetIntegerv(GL_DEPTH_RANGE)) == [int(0.25 * (2**31 - 1)), int(0.5 * (2**31 - 1))]
    glPushAttrib(GL_VIEWPORT_BIT)
    glDepthRange(0.9, 0.1)
    assert gl.tracker.render_state().depth_range == (0.9, 0.1)
    glPopAttrib()
    assert np.allclose(glGetFloatv(GL_DEPTH_RANGE), (0.25, 0.5))
    glBegin(GL_POINTS)
    glDepthRange(0.0, 0.0)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glDepthRange(0.3, 0.4)
    glEndList()
    assert np.allclose(glGetFloatv(GL_DEPTH_RANGE), (0.25, 0.5))
    glCallList(name)
    assert np.allclose(glGetFloatv(GL_DEPTH_RANGE), (0.3, 0.4))
    assert glGetError() == GL_NO_ERROR


def test_depth_range_compiles_no_program_variant():
    """The GPU backend sets glDepthRange itself: a range is a number, not a program."""
    from glfixed.backends.gpu import program_key

    import glfixed

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        default = program_key(ctx.tracker.render_state())
        glDepthRange(0.1, 0.9)
        assert program_key(ctx.tracker.render_state()) == default
    finally:
        ctx.release()
