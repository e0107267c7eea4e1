"""glLineStipple (GL 2.1 section 3.4.2) and glPolygonStipple (3.5.6) on every backend.

* Line stipple by hand, in a pixel-aligned view: fragment i of a line is drawn
  where bit ((counter + i) / factor) mod 16 of the pattern is set; the counter
  restarts at each glBegin and each GL_LINES segment, and runs on along strips,
  loops and a polygon's outline in LINE mode, by ceil(max(|dx|, |dy|)) per segment
  (how Mesa counts, measured: a strip of 5.3-pixel segments advances 6 a segment).
* Polygon stipple by hand: filled polygons keep the fragments whose window
  (x mod 32, y mod 32) bit is set, with the pattern read through the unpack pixel
  store; lines, points and polygons drawn as lines are not stippled.
* Images: the GPU against Mesa's fixed function (1 LSB; Mesa cuts stippled lines
  into dashes on the CPU, the GPU backend the same way), and against the CPU
  reference, which tests each fragment against the pattern instead.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from geometry import MESA_TOL, assert_lines_close, image_of, line_pixels, lit, pixel_view, stipple_bit
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluPerspective

BACKENDS = ("egl", "cpu", "legacy")
SIZE = 64


def _hline(x0: float, x1: float, y: float) -> None:
    glVertex2f(x0, y)
    glVertex2f(x1, y)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("factor, pattern", [(1, 0x0F0F), (1, 0x00FF), (2, 0x3F07), (3, 0xAAAA), (1, 0x8001)])
def test_pattern_and_factor(render, backend, factor, pattern):
    """Lines 32 pixels long, so that Mesa's dash ends (i / 32 of the way) are exact in float32."""

    def scene():
        pixel_view(SIZE)
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(factor, pattern)
        glBegin(GL_LINES)
        _hline(2.5, 34.5, 10.5)  # rightwards: pixels 2 .. 33
        _hline(61.5, 29.5, 20.5)  # leftwards: pixels 61 .. 30, counted from 61
        glEnd()

    expected = line_pixels(2, 34, 10, stipple_bit(pattern, factor)) | line_pixels(61, 29, 20, stipple_bit(pattern, factor))
    assert lit(image_of(render(backend, scene, SIZE))) == expected


@pytest.mark.parametrize("backend", BACKENDS)
def test_counter_restarts_and_runs_on(render, backend):
    p = 0x0F3F

    def scene():
        pixel_view(SIZE)
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(1, p)
        glBegin(GL_LINES)  # every segment restarts
        _hline(2.5, 22.5, 4.5)
        _hline(30.5, 50.5, 4.5)
        glEnd()
        glBegin(GL_LINE_STRIP)  # runs on: 5, 7 then 9 pixels
        for x in (2.5, 7.5, 14.5, 23.5):
            glVertex2f(x, 10.5)
        glEnd()
        glBegin(GL_LINE_STRIP)  # a new glBegin restarts
        glVertex2f(30.5, 10.5)
        glVertex2f(50.5, 10.5)
        glEnd()
        glBegin(GL_LINE_LOOP)  # the closing segment runs on: 18 right, then 18 back left
        glVertex2f(2.5, 16.5)
        glVertex2f(20.5, 16.5)
        glEnd()

    bits = stipple_bit(p)
    expected = line_pixels(2, 22, 4, bits) | line_pixels(30, 50, 4, bits)
    expected |= line_pixels(2, 23, 10, bits) | line_pixels(30, 50, 10, bits)
    expected |= line_pixels(2, 20, 16, bits) | line_pixels(20, 2, 16, stipple_bit(p, 1, 18))
    assert lit(image_of(render(backend, scene, SIZE))) == expected


@pytest.mark.parametrize("backend", BACKENDS)
def test_counter_advances_by_whole_pixels_per_segment(render, backend):
    """Segments 5.3 pixels long: each advances the counter by ceil(5.3) = 6, and pixel x of
    a segment starting at s is fragment ceil(x + 1 - s) - 1 of it (it leaves the pixel's
    diamond at x + 1)."""
    p, step, start = 0x0F0F, 5.3, 2.5

    def scene():
        pixel_view(SIZE)
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(1, p)
        glBegin(GL_LINE_STRIP)
        for k in range(8):
            glVertex2f(start + step * k, 30.5)
        glEnd()

    expected = set()
    for k in range(7):
        s, e = start + step * k, start + step * (k + 1)
        for x in range(int(s) - 1, int(e) + 1):
            if s < x + 1.0 <= e and stipple_bit(p, 1, 6 * k)(math.ceil(x + 1.0 - s) - 1):
                expected.add((x, 30))
    assert lit(image_of(render(backend, scene, SIZE))) == expected


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("mode", [GL_POLYGON, GL_QUADS])
def test_polygon_outline_is_one_stippled_line(render, backend, mode):
    """A square's sides, 16 pixels each, are stippled as one connected line: a GL_POLYGON's
    outline starts at its first vertex (a->b, b->c, c->d, d->a), a quad's at d (d->a first)."""
    p = 0x0F3F

    def scene():
        pixel_view(SIZE)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(1, p)
        glBegin(mode)
        for v in ((4.5, 4.5), (20.5, 4.5), (20.5, 20.5), (4.5, 20.5)):
            glVertex2f(*v)
        glEnd()

    pixels = lit(image_of(render(backend, scene, SIZE)))
    first = 0 if mode == GL_POLYGON else 16
    on = stipple_bit(p, 1, first)  # fragment i counted from the outline's start
    sides = {  # the pixels strictly between the corners, and their fragment number along the outline
        "a->b": {(x, 4): x - 4 for x in range(5, 20)},
        "b->c": {(20, y): 16 + y - 4 for y in range(5, 20)},
        "c->d": {(x, 20): 32 + 20 - x for x in range(5, 20)},
    }
    for name, side in sides.items():
        assert pixels & side.keys() == {q for q, i in side.items() if on(i)}, name


@pytest.mark.parametrize("backend", ["egl", "cpu", pytest.param("legacy", marks=pytest.mark.xfail(strict=True, reason=(
    "measured Mesa quirk: when clipping removes a strip's first segment, the restart it carried is "
    "lost and Mesa's counter runs on from the line drawn before (here by 5)")))])
def test_a_strip_restarts_even_when_its_first_segment_is_clipped_away(render, backend):
    p = 0x00FF

    def scene():
        pixel_view(SIZE)
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(1, p)
        glBegin(GL_LINE_STRIP)  # 5 pixels: the counter stands at 5 after it
        glVertex2f(2.5, 10.5)
        glVertex2f(7.5, 10.5)
        glEnd()
        glBegin(GL_LINE_STRIP)
        glVertex2f(-20.5, 30.5)  # two segments off the window, clipped away
        glVertex2f(-4.5, 30.5)
        glVertex2f(-0.5, 30.5)  # clipped to start at the window's left side, counter 0
        glVertex2f(40.5, 30.5)
        glEnd()

    row = {x for x, y in lit(image_of(render(backend, scene, SIZE))) if y == 30}
    assert row == {x for x, _ in line_pixels(0, 40, 30, stipple_bit(p))}


@pytest.mark.parametrize("backend", BACKENDS)
def test_disabled_stipple_draws_solid_lines(render, backend):
    def scene():
        pixel_view(SIZE)
        glLineStipple(1, 0x0101)
        glEnable(GL_LINE_STIPPLE)
        glDisable(GL_LINE_STIPPLE)
        glBegin(GL_LINES)
        _hline(2.5, 60.5, 10.5)
        glEnd()

    assert lit(image_of(render(backend, scene, SIZE))) == line_pixels(2, 60, 10)


# -- polygon stipple -------------------------------------------------------------------------

ROWS = [int(v) for v in np.random.default_rng(7).integers(0, 2**32, 32, dtype=np.uint64)]


def _pattern_bytes(rows, lsb_first: bool = False) -> bytes:
    out = bytearray()
    for row in rows:
        for byte in range(4):
            bits = [(row >> (8 * byte + b)) & 1 for b in range(8)]
            out.append(sum(bit << (b if lsb_first else 7 - b) for b, bit in enumerate(bits)))
    return bytes(out)


def _expected_stipple(rows, x0: int, y0: int, x1: int, y1: int) -> set[tuple[int, int]]:
    return {(x, y) for y in range(y0, y1) for x in range(x0, x1) if rows[y % 32] >> (x % 32) & 1}


@pytest.mark.parametrize("backend", BACKENDS)
def test_polygon_stipple_is_window_aligned(render, backend):
    """The pattern repeats every 32 window pixels from the window's corner, whatever the viewport."""

    def scene():
        glViewport(0, 0, SIZE, SIZE)
        pixel_view(SIZE)
        glPolygonStipple(_pattern_bytes(ROWS))
        glEnable(GL_POLYGON_STIPPLE)
        glViewport(5, 3, SIZE - 10, SIZE - 6)
        glBegin(GL_QUADS)  # covers the whole viewport
        for v in ((0, 0), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
            glVertex2f(*v)
        glEnd()

    assert lit(image_of(render(backend, scene, SIZE))) == _expected_stipple(ROWS, 5, 3, SIZE - 5, SIZE - 3)


@pytest.mark.parametrize("backend", BACKENDS)
def test_polygon_stipple_reads_the_unpack_state(render, backend):
    """GL_UNPACK_LSB_FIRST, GL_UNPACK_ALIGNMENT 8 with GL_UNPACK_ROW_LENGTH 40 (8-byte rows) and
    GL_UNPACK_SKIP_ROWS / GL_UNPACK_SKIP_PIXELS pick the 32x32 pattern out of a larger bitmap."""
    packed = bytearray(8 * 40)
    for y, row in enumerate(ROWS):
        for x in range(32):
            if row >> x & 1:
                bit = x + 8  # skip 8 pixels
                packed[(y + 2) * 8 + bit // 8] |= 1 << (bit % 8)  # LSB first, 2 rows skipped

    def scene():
        pixel_view(SIZE)
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8)
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 40)
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 2)
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8)
        glPolygonStipple(bytes(packed))
        for pname, value in ((GL_UNPACK_LSB_FIRST, 0), (GL_UNPACK_ALIGNMENT, 4), (GL_UNPACK_ROW_LENGTH, 0),
                             (GL_UNPACK_SKIP_ROWS, 0), (GL_UNPACK_SKIP_PIXELS, 0)):
            glPixelStorei(pname, value)
        glEnable(GL_POLYGON_STIPPLE)
        glBegin(GL_TRIANGLES)
        for v in ((0, 0), (SIZE, 0), (0, SIZE), (SIZE, 0), (SIZE, SIZE), (0, SIZE)):
            glVertex2f(*v)
        glEnd()

    assert lit(image_of(render(backend, scene, SIZE))) == _expected_stipple(ROWS, 0, 0, SIZE, SIZE)


@pytest.mark.parametrize("backend", BACKENDS)
def test_polygon_stipple_leaves_lines_and_points_alone(render, backend):
    def scene():
        pixel_view(SIZE)
        glPolygonStipple(bytes(128))  # nothing passes
        glEnable(GL_POLYGON_STIPPLE)
        glBegin(GL_LINES)
        _hline(2.5, 60.5, 10.5)
        glEnd()
        glBegin(GL_POINTS)
        glVertex2f(30.5, 30.5)
        glEnd()
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glBegin(GL_TRIANGLES)  # its edges are lines
        glVertex2f(2.5, 40.5)
        glVertex2f(40.5, 40.5)
        glVertex2f(2.5, 60.5)
        glEnd()
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
        glBegin(GL_TRIANGLES)  # filled: stippled away
        glVertex2f(44.5, 40.5)
        glVertex2f(62.5, 40.5)
        glVertex2f(62.5, 60.5)
        glEnd()

    pixels = lit(image_of(render(backend, scene, SIZE)))
    assert line_pixels(2, 60, 10) | {(30, 30)} <= pixels
    assert line_pixels(2, 40, 40) <= pixels
    assert not {(x, y) for x, y in pixels if x > 44 and y > 41}


# -- images -----------------------------------------------------------------------------------

IMAGE = 96


def _ortho() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)


def dashed_grid() -> None:
    _ortho()
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x00FF)
    glBegin(GL_LINES)
    for i in range(-8, 9):
        glColor3f(1.0, i / 16 + 0.5, 0.3)
        glVertex2f(i / 9, -0.95)
        glVertex2f(i / 9.3, 0.95)
        glVertex2f(-0.95, i / 9)
        glVertex2f(0.93, i / 9.7)
    glEnd()
    glLineStipple(3, 0xAAAA)
    glColor3f(0.0, 1.0, 1.0)
    glBegin(GL_LINE_STRIP)
    for k in range(30):
        glVertex2f(-0.9 + k * 0.06, 0.5 * math.sin(k * 0.5))
    glEnd()
    glLineStipple(2, 0x1C47)
    glBegin(GL_LINE_LOOP)
    for k in range(7):
        glColor3f(1.0, k / 7, 1.0)
        glVertex2f(0.6 * math.cos(k * 0.9), 0.6 * math.sin(k * 0.9))
    glEnd()


def stippled_outlines_in_perspective() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_POINT)
    glPointSize(2.0)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x3F07)
    glRotatef(60.0, 1.0, 0.0, 0.0)
    glBegin(GL_QUADS)
    for i in range(-3, 3):
        for j in range(-3, 3):
            glColor3f((i + 3) / 6, (j + 3) / 6, 0.5)
            x, y = i * 0.5, j * 0.5
            corners = [(x, y), (x + 0.5, y), (x + 0.5, y + 0.5), (x, y + 0.5)]
            for cx, cy in corners if (i + j) % 2 else corners[::-1]:
                glVertex3f(cx, cy, 0.0)
    glEnd()


def stipple_through_the_near_plane() -> None:
    """Lines and outlines cut by the near plane: the counter starts where clipping left them."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, 1.0, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(2, 0x33FF)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glColor3f(1.0, 0.5, 0.0)
    glBegin(GL_TRIANGLES)
    for v in ((-1, -0.5, -0.5), (1, -0.7, -4), (0.2, 1, -3), (-3, -1, -2), (-0.5, -1.5, -3), (-1, 0.8, -3)):
        glVertex3f(*v)
    glEnd()
    glColor3f(0.0, 1.0, 0.0)
    glBegin(GL_LINE_STRIP)
    for v in ((-2, 0.2, -0.2), (1, 0.3, -5), (2, -1, -3)):
        glVertex3f(*v)
    glEnd()


def outlines_behind_the_eye() -> None:
    """Vertices behind the eye (w < 0) and at it (w = 0): clipping, not the divide, decides.
    The triangle with a corner at the eye is drawn unstippled: clipping leaves its edges from
    that corner along view rays, zero pixels long but for the last bit, and the stipple
    counter advances by ceil(length) there.  Nor is any stippled edge a whole number of
    pixels long once clipped (as one from the window's centre column to its side would be)."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, 1.0, 0.5, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x0F0F)
    glBegin(GL_TRIANGLES)
    for v in ((-1, -1, 2), (1, -1, -3), (0.07, 1, -3)):
        glVertex3f(*v)
    glEnd()
    glBegin(GL_LINES)
    glVertex3f(0.0, 0.0, 1.0)
    glVertex3f(0.5, 0.4, -3.0)
    glEnd()
    glDisable(GL_LINE_STIPPLE)
    glColor3f(0.0, 1.0, 0.5)
    glBegin(GL_TRIANGLES)
    for v in ((0, 0, 0), (1, 0.1, -2.1), (0.13, 1, -1.9)):
        glVertex3f(*v)
    glEnd()


def stippled_teapot_sides() -> None:
    """A polygon stipple on a lit, depth-tested object."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(30.0, 1.0, 1.0, 0.0)
    glPolygonStipple(_pattern_bytes(ROWS))
    glEnable(GL_POLYGON_STIPPLE)
    from glfixed.glut import glutSolidTorus
    glutSolidTorus(0.4, 1.1, 16, 24)


SCENES = {f.__name__: f for f in (dashed_grid, stippled_outlines_in_perspective, stipple_through_the_near_plane,
                                   outlines_behind_the_eye, stippled_teapot_sides)}
#: line pixels the CPU reference may cover where the GPU does not, or the reverse (measured).
#: llvmpipe's line setup (which decides a line's end pixels by the diamond test in float32
#: and shifts the line's end planes) and the CPU's exact diamond-exit rule disagree on some
#: ends: a line starting on a pixel centre and running down, and in outlines_behind_the_eye
#: one dash that ends a pixel apart (two pixels: one drawn by each rasterizer only).
CPU_MOVED = {"outlines_behind_the_eye": 2}


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", SCENES)
def test_gpu_matches_mesa(render, image_compare, name):
    mesa = image_of(render("legacy", SCENES[name], IMAGE))
    gpu = image_of(render("egl", SCENES[name], IMAGE))
    assert (gpu[..., 3] != 0).any()
    image_compare(mesa, gpu, name="mesa-vs-gpu", **MESA_TOL)


@pytest.mark.parametrize("name", SCENES)
def test_gpu_matches_cpu_reference(render, image_compare, name):
    cpu = image_of(render("cpu", SCENES[name], IMAGE))
    gpu = image_of(render("egl", SCENES[name], IMAGE))
    assert_lines_close(image_compare, cpu, gpu, CPU_MOVED.get(name, 0))
