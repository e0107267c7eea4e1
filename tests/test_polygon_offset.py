"""glPolygonOffset (GL 2.1 section 3.5.5) on every backend.

* By hand, from the depth buffer: a polygon rasterized in a mode whose offset is
  enabled has depth z + factor * m + units * r, m the larger of |dz/dx| and
  |dz/dy| in window coordinates and r = glfixed.frame.POLYGON_OFFSET_R; lines and
  points that are not polygons are never offset; a draw mixing modes offsets each
  polygon by its own mode.
* r is Mesa's: measured on Mesa's own fixed function through PyOpenGL.
* Images: wireframe over a solid (a LINE pass over an offset FILL pass) and
  offset outlines, GPU against Mesa (1 LSB) and against the CPU reference.
"""

from __future__ import annotations

import numpy as np
import pytest

from geometry import MESA_TOL, assert_lines_close, image_of, lit, pixel_view
from glfixed.frame import POLYGON_OFFSET_R
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluLookAt, gluPerspective

BACKENDS = ("egl", "cpu", "legacy")
SIZE = 64
#: the depth buffer has 24 bits: a depth read back may be off by half a step each way
STEP = 1.0 / (2**24 - 1)


def _depth(contexts, backend: str, scene) -> np.ndarray:
    """The depth buffer (row 0 at the bottom) after ``scene``; the legacy backend is skipped
    when Mesa cannot draw the scene (it always can here)."""
    from conftest import draw_scene, mesa_reason

    ctx = contexts.get(backend, SIZE, SIZE)
    result = draw_scene(ctx, scene, mesa_reason if backend == "legacy" else None)
    if isinstance(result, str):
        pytest.skip(result)
    return ctx.read_depth()


def _quad(z_of, mode: int = GL_QUADS) -> None:
    """A quad over the whole view, z_of(x, y) giving each corner's depth coordinate."""
    glBegin(mode)
    for x, y in ((0.0, 0.0), (SIZE, 0.0), (SIZE, SIZE), (0.0, SIZE)):
        glVertex3f(x, y, z_of(x, y))
    glEnd()


def _window_depth(z_eye: float) -> float:
    """pixel_view's window depth of an eye-space z (glOrtho near -1, far 1)."""
    return (1.0 - z_eye) / 2.0


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("units", [1.0, 10.0, 1000.0, -1000.0])
def test_units_move_by_r(contexts, backend, units):
    def scene():
        pixel_view(SIZE, depth=True)
        glDepthFunc(GL_ALWAYS)
        glEnable(GL_POLYGON_OFFSET_FILL)
        glPolygonOffset(0.0, units)
        _quad(lambda x, y: 0.0)

    depth = _depth(contexts, backend, scene)
    assert abs(depth[32, 32] - (0.5 + units * POLYGON_OFFSET_R)) <= 1.5 * STEP


@pytest.mark.parametrize("backend", BACKENDS)
def test_factor_scales_the_larger_slope(contexts, backend):
    """dz/dx = -0.004 and dz/dy = -0.003 per pixel: m = 0.004 (the gradient's length would be
    0.005, 16777 depth steps away)."""
    sx, sy, factor = 0.008, 0.006, 2.0

    def scene():
        pixel_view(SIZE, depth=True)
        glDepthFunc(GL_ALWAYS)
        glEnable(GL_POLYGON_OFFSET_FILL)
        glPolygonOffset(factor, 0.0)
        _quad(lambda x, y: sx * (x - 32) + sy * (y - 32))

    depth = _depth(contexts, backend, scene)
    for x, y in ((10, 20), (32, 32), (50, 40)):
        plain = _window_depth(sx * (x + 0.5 - 32) + sy * (y + 0.5 - 32))
        assert abs(depth[y, x] - (plain + factor * max(sx, sy) / 2)) <= 2 * STEP, (x, y)


_MODE_ENABLES = [(GL_FILL, GL_POLYGON_OFFSET_FILL), (GL_LINE, GL_POLYGON_OFFSET_LINE), (GL_POINT, GL_POLYGON_OFFSET_POINT)]
_FILL_QUIRK = pytest.mark.xfail(strict=True, reason=(
    "measured Mesa quirk: with GL_POLYGON_OFFSET_LINE or _POINT enabled, Mesa 22.3.6 offsets filled "
    "polygons too, GL_POLYGON_OFFSET_FILL or not"))


@pytest.mark.parametrize("backend, mode, enable", [
    pytest.param(b, m, e, marks=[_FILL_QUIRK] if (b, m) == ("legacy", GL_FILL) else [])
    for b in BACKENDS for m, e in _MODE_ENABLES])
def test_each_mode_has_its_own_enable(contexts, backend, mode, enable):
    """Offset applies to polygons rasterized in ``mode`` only when ``enable`` is on; never to
    GL_LINES or GL_POINTS."""
    units = 10000.0

    def scene():
        pixel_view(SIZE, depth=True)
        glDepthFunc(GL_ALWAYS)
        glPolygonOffset(0.0, units)
        for cap in (GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT):
            if cap != enable:
                glEnable(cap)  # the other modes' enables do nothing here
        glPolygonMode(GL_FRONT_AND_BACK, mode)
        glBegin(GL_QUADS)  # offset off: its own mode's enable is off
        for v in ((4.5, 4.5), (20.5, 4.5), (20.5, 20.5), (4.5, 20.5)):
            glVertex2f(*v)
        glEnd()
        glEnable(enable)
        glBegin(GL_QUADS)  # offset on
        for v in ((34.5, 4.5), (50.5, 4.5), (50.5, 20.5), (34.5, 20.5)):
            glVertex2f(*v)
        glEnd()
        glBegin(GL_LINES)  # never offset
        glVertex2f(4.5, 40.5)
        glVertex2f(50.5, 40.5)
        glEnd()
        glBegin(GL_POINTS)
        glVertex2f(60.5, 60.5)
        glEnd()

    depth = _depth(contexts, backend, scene)
    off, on = depth[4, 4:21], depth[4, 34:51]
    drawn = on < 1.0
    assert drawn.any() and abs(on[drawn] - (0.5 + units * POLYGON_OFFSET_R)).max() <= 1.5 * STEP
    assert abs(off[off < 1.0] - 0.5).max() <= STEP
    assert abs(depth[40, 10] - 0.5) <= STEP and abs(depth[60, 60] - 0.5) <= STEP


def _mixed_scene() -> None:
    """Front faces as lines (offset off), back faces filled (offset on); a front triangle first."""
    pixel_view(SIZE, depth=True)
    glDepthFunc(GL_ALWAYS)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_FILL)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(0.0, 10000.0)
    glBegin(GL_TRIANGLES)
    for v in ((2.0, 2.0), (30.0, 2.0), (16.0, 30.0), (34.0, 2.0), (48.0, 30.0), (62.0, 2.0)):
        glVertex2f(*v)
    glEnd()


@pytest.mark.parametrize("backend", BACKENDS)
def test_mixed_modes_offset_each_polygon_by_its_own_mode(contexts, backend):
    """(Mesa's draw module decides the offset of a whole glDrawArrays by the mode of its first
    triangle, draw_pipe_offset.c; the legacy replay gives Mesa each polygon as its own draw.)"""
    depth = _depth(contexts, backend, _mixed_scene)
    assert abs(depth[10, 48] - (0.5 + 10000.0 * POLYGON_OFFSET_R)) <= 1.5 * STEP


@pytest.mark.needs("legacy")
def test_r_is_what_mesa_uses():
    """On Mesa's own fixed function (PyOpenGL): units = 1000 on a flat quad moves its depth by
    1000 r, r = 2 / (2^24 - 1), two depth steps a unit."""
    from glfixed.contexts.compat import create_compat_context

    ctx = create_compat_context(8, 8)
    GL = ctx.GL
    try:
        with ctx.current():
            GL.glViewport(0, 0, 8, 8)
            depths = []
            for units in (0.0, 1000.0):
                GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
                GL.glEnable(GL.GL_DEPTH_TEST)
                GL.glDepthFunc(GL.GL_ALWAYS)
                GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
                GL.glPolygonOffset(0.0, units)
                GL.glBegin(GL.GL_QUADS)
                for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                    GL.glVertex3f(x, y, 0.0)
                GL.glEnd()
                raw = GL.glReadPixels(4, 4, 1, 1, GL.GL_DEPTH_COMPONENT, GL.GL_UNSIGNED_INT)
                depths.append(int(np.frombuffer(bytes(raw), np.uint32)[0] >> 8))
    finally:
        ctx.release()
    steps = depths[1] - depths[0]
    assert abs(steps - 2000) <= 1
    assert abs(steps / 1000.0 * STEP - POLYGON_OFFSET_R) <= 0.001 * STEP


@pytest.mark.parametrize("backend", BACKENDS)
def test_wireframe_over_solid(render, backend):
    """A LINE pass over a FILL pass pushed back by glPolygonOffset(1, 1): every line pixel
    inside the solid shows the line's colour (without the offset, equal depths would fight)."""

    def scene():
        pixel_view(SIZE, depth=True)
        glColor3f(0.0, 0.0, 1.0)
        glEnable(GL_POLYGON_OFFSET_FILL)
        glPolygonOffset(1.0, 1.0)
        _quad(lambda x, y: 0.01 * (x - 32) - 0.007 * (y - 32), GL_TRIANGLE_FAN)
        glDisable(GL_POLYGON_OFFSET_FILL)
        glColor3f(1.0, 1.0, 0.0)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        _quad(lambda x, y: 0.01 * (x - 32) - 0.007 * (y - 32), GL_TRIANGLE_FAN)

    image = image_of(render(backend, scene, SIZE))
    yellow = {(x, y) for x, y in lit(image) if tuple(image[y, x, :3]) == (255, 255, 0)}
    diagonal = {(k, k) for k in range(2, 62)}
    assert len(diagonal & yellow) >= 58, "the fan's inner edge (the diagonal) lost pixels to the solid"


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


def wire_over_solid() -> None:
    from glfixed.glut import glutSolidCube, glutSolidTorus

    _lit_view()
    glRotatef(25.0, 1.0, 1.0, 0.0)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(1.0, 1.0)
    glutSolidTorus(0.35, 1.0, 10, 16)
    glutSolidCube(0.8)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glutSolidTorus(0.35, 1.0, 10, 16)
    glutSolidCube(0.8)


def offset_outlines_on_a_plane() -> None:
    """Outlines pulled forward (GL_POLYGON_OFFSET_LINE) over the plane they lie in."""
    _lit_view()
    glDisable(GL_LIGHTING)
    glRotatef(50.0, 1.0, 0.3, 0.0)
    glColor3f(0.3, 0.3, 0.8)
    glBegin(GL_QUADS)
    for v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex3f(v[0], v[1], 0.0)
    glEnd()
    glEnable(GL_POLYGON_OFFSET_LINE)
    glPolygonOffset(-1.0, -2.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_QUADS)
    for i in range(4):
        for j in range(4):
            x, y = -1 + i * 0.5, -1 + j * 0.5
            for vx, vy in ((x, y), (x + 0.5, y), (x + 0.5, y + 0.5), (x, y + 0.5)):
                glVertex3f(vx, vy, 0.0)
    glEnd()


SCENES = {f.__name__: f for f in (wire_over_solid, offset_outlines_on_a_plane)}


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", SCENES)
def test_gpu_matches_mesa(render, image_compare, name):
    mesa = image_of(render("legacy", SCENES[name], IMAGE))
    gpu = image_of(render("egl", SCENES[name], IMAGE))
    image_compare(mesa, gpu, name="mesa-vs-gpu", **MESA_TOL)


@pytest.mark.parametrize("name", SCENES)
def test_gpu_matches_cpu_reference(render, image_compare, name):
    cpu = image_of(render("cpu", SCENES[name], IMAGE))
    gpu = image_of(render("egl", SCENES[name], IMAGE))
    assert_lines_close(image_compare, cpu, gpu, 0)
