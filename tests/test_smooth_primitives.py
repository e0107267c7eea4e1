"""GL_LINE_SMOOTH and GL_POINT_SMOOTH: antialiased lines and points as Mesa 22.3.6 draws
them (glfixed/backends/antialias.py, glfixed/backends/cpu/smooth.py), and
GL_POLYGON_SMOOTH, which changes nothing in Mesa's picture (measured here).

Each scene is a ``scene(gl, glu)`` function run on Mesa's own fixed function (direct
PyOpenGL), glfixed's GPU backend and the CPU reference.  The GPU backend must match Mesa
at 1 LSB; the CPU reference (its own rasterizer, exact instead of fixed-point) the GPU at
2 LSB on the pixels both cover with coverage above 1% (a pixel at a quad's boundary,
whose coverage is about 0, may be inside one rasterizer's quad and not the other's:
without blending it still takes the colour).  Some values are computed by hand from
the equations as well.
"""

from __future__ import annotations

import numpy as np
import pytest

from mesa_direct import CPU_TOL, MESA_TOL, on_glfixed, on_mesa
from glfixed.testing import assert_images_close

SIZE = 48


def _ortho(gl) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, SIZE, 0, SIZE, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _blend(gl) -> None:
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


def star(width: float, blend: bool, stipple: tuple[int, int] | None = None, two_colours: bool = False,
         alpha: float = 1.0, angles=(0.0, 45.0, 17.3, 90.0, 123.7, 200.1, 251.0, 315.0)):
    """Smooth lines from near a centre outwards at ``angles`` (degrees)."""

    def scene(gl, glu):
        _ortho(gl)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glHint(gl.GL_LINE_SMOOTH_HINT, gl.GL_NICEST)
        if blend:
            _blend(gl)
        if stipple:
            gl.glEnable(gl.GL_LINE_STIPPLE)
            gl.glLineStipple(*stipple)
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        for i, a in enumerate(angles):
            t = np.radians(a)
            cx, cy = 24.3 + 0.1 * i, 23.7 - 0.13 * i
            gl.glColor4f(1.0, 0.5, 0.2, alpha)
            gl.glVertex2f(cx + 3 * np.cos(t), cy + 3 * np.sin(t))
            if two_colours:
                gl.glColor4f(0.1, 0.9, 0.6, alpha)
            gl.glVertex2f(cx + 20 * np.cos(t), cy + 20 * np.sin(t))
        gl.glEnd()

    return scene


def strip_and_outline(gl, glu):
    """A line strip and a polygon drawn as smooth lines (GL_LINE mode), stippled, blended."""
    _ortho(gl)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    _blend(gl)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0xF3CF)
    gl.glLineWidth(1.5)
    gl.glColor4f(0.9, 0.9, 0.2, 1.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for x, y in ((4.2, 40.1), (20.7, 44.3), (30.2, 30.9), (44.6, 42.2)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.2, 0.2, 1.0)
    gl.glVertex2f(5.3, 4.1)
    gl.glColor4f(0.2, 1.0, 0.2, 1.0)
    gl.glVertex2f(40.2, 9.7)
    gl.glColor4f(0.2, 0.2, 1.0, 1.0)
    gl.glVertex2f(17.6, 27.4)
    gl.glEnd()


def perspective(gl, glu):
    """Smooth lines and a point under a perspective projection, one line clipped by the
    view volume: the coverage attribute is interpolated perspective-correctly over each of
    the quad's two triangles."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(60.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    _blend(gl)
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    for (a, b), (ca, cb) in (
            (((-1.5, -0.7, -1.2), (1.2, 0.9, -9.0)), ((1, 0, 0, 1), (0, 0, 1, 1))),
            (((-1.5, 0.7, -1.2), (0.2, -0.9, -7.0)), ((1, 1, 0, 1), (0, 1, 1, 1)))):
        gl.glColor4f(*ca)
        gl.glVertex3f(*a)
        gl.glColor4f(*cb)
        gl.glVertex3f(*b)
    gl.glEnd()
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glPointSize(5.5)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor4f(0.0, 1.0, 0.0, 0.5)
    gl.glVertex3f(0.3, 0.3, -2.0)
    gl.glEnd()


def alpha_tested(gl, glu):
    """The coverage multiplies alpha before the alpha test."""
    _ortho(gl)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    gl.glLineWidth(2.5)
    gl.glBegin(gl.GL_LINES)
    gl.glColor4f(1.0, 1.0, 0.0, 1.0)
    gl.glVertex2f(3.3, 4.1)
    gl.glVertex2f(44.2, 30.7)
    gl.glVertex2f(4.3, 40.1)
    gl.glVertex2f(40.2, 38.7)
    gl.glEnd()


def polygon_points(gl, glu):
    """A triangle drawn as smooth points (GL_POINT mode), translucent."""
    _ortho(gl)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    _blend(gl)
    gl.glPointSize(6.5)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glBegin(gl.GL_TRIANGLES)
    for color, (x, y) in (((1, 0, 0, 0.7), (5.3, 4.1)), ((0, 1, 0, 0.7), (40.2, 9.7)), ((0, 0, 1, 0.7), (17.6, 37.4))):
        gl.glColor4f(*color)
        gl.glVertex2f(x, y)
    gl.glEnd()


def lit_fogged_loop(gl, glu):
    """A lit, fogged smooth line loop, added (GL_SRC_ALPHA, GL_ONE)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, -1.0)
    gl.glFogf(gl.GL_FOG_END, 1.5)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
    gl.glLineWidth(1.7)
    gl.glBegin(gl.GL_LINE_LOOP)
    for i in range(7):
        t = i * 2 * np.pi / 7
        gl.glNormal3f(np.cos(t), np.sin(t), 0.5)
        gl.glVertex3f(0.8 * np.cos(t), 0.8 * np.sin(t), 0.3 * np.sin(2 * t))
    gl.glEnd()


POINT_SIZES = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 1.5, 2.5, 4.5, 6.3)


def dots(alpha: float, blend: bool, sizes=POINT_SIZES):
    """One smooth point of each size, at assorted sub-pixel positions."""

    def scene(gl, glu):
        _ortho(gl)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        if blend:
            _blend(gl)
        for i, s in enumerate(sizes):
            gl.glPointSize(s)
            gl.glColor4f(1.0, 0.7, 0.3, alpha)
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex2f(6 + (i % 4) * 11 + 0.13 * i, 6 + (i // 4) * 11 + 0.29 * i)
            gl.glEnd()

    return scene


SCENES = {
    **{f"lines_w{w}_{'blend' if b else 'opaque'}": star(w, b) for w in (1.0, 1.5, 2.0, 3.0) for b in (False, True)},
    "lines_two_colours": star(1.5, True, two_colours=True),
    "lines_translucent": star(2.0, True, alpha=0.6),
    "lines_stippled": star(1.0, True, stipple=(2, 0x3F3F)),
    "lines_stippled_opaque": star(2.0, False, stipple=(1, 0x0F0F)),
    "strip_and_outline": strip_and_outline,
    "perspective": perspective,
    "alpha_tested": alpha_tested,
    "polygon_points": polygon_points,
    "lit_fogged_loop": lit_fogged_loop,
    "points_blend": dots(1.0, True),
    "points_translucent": dots(0.4, True),
    "points_opaque_translucent": dots(0.4, False),
}


@pytest.fixture(scope="module")
def images(contexts):
    """name -> {"egl": image, "cpu": image}, drawn once."""
    out = {}
    for name, scene in SCENES.items():
        out[name] = {b: on_glfixed(contexts.get(b, SIZE, SIZE), scene)[1] for b in ("egl", "cpu")}
    return out


@pytest.mark.needs("legacy", "egl", "cpu")
@pytest.mark.parametrize("name", list(SCENES))
def test_gpu_matches_mesa(images, name):
    mesa = on_mesa(SCENES[name], SIZE, SIZE)[1]
    gpu = images[name]["egl"]
    assert (mesa[..., 3] > 0).sum() > 100
    if name != "points_blend":  # opaque smooth points are hard-edged discs in Mesa 22.3.6
        # antialiased: many pixels take fractions of the colour
        assert ((mesa[..., 3] > 10) & (mesa[..., 3] < 245)).sum() > 20
    assert_images_close(mesa, gpu, name=f"mesa-vs-gpu-{name}", **MESA_TOL)


@pytest.mark.needs("egl", "cpu")
@pytest.mark.parametrize("name", list(SCENES))
def test_gpu_matches_cpu_reference(images, name):
    cpu, gpu = images[name]["cpu"], images[name]["egl"]
    both = (cpu[..., 3] > 2) & (gpu[..., 3] > 2)
    assert both.sum() >= 0.8 * (gpu[..., 3] > 2).sum()
    assert_images_close(cpu, gpu, name=f"cpu-vs-gpu-{name}", mask=~both, **CPU_TOL)


@pytest.mark.needs("legacy", "egl")
@pytest.mark.parametrize("name", ["lines_w1.5_blend", "lines_stippled", "points_translucent"])
def test_legacy_replay_draws_them_smooth(render, name):
    import glfixed.gl as gl
    import glfixed.glu as glu

    def scene():
        scene_fn = SCENES[name]
        gl.glViewport(0, 0, SIZE, SIZE)
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        scene_fn(gl, glu)

    legacy = render("legacy", scene, SIZE)
    gpu = render("egl", scene, SIZE)
    assert not isinstance(legacy, str), legacy
    assert_images_close(legacy.image, gpu.image, name=f"legacy-vs-gpu-{name}", **MESA_TOL)


def _alpha_at(backend, contexts, scene, x: int, y: int) -> int:
    """Alpha of window pixel (x, y) (row 0 at the bottom)."""
    if backend == "mesa":
        image = on_mesa(scene, SIZE, SIZE)[1]
    else:
        image = on_glfixed(contexts.get(backend, SIZE, SIZE), scene)[1]
    return int(image[SIZE - 1 - y, x, 3])


def _line(x0, y0, x1, y1, width=1.0, color=(1.0, 1.0, 1.0, 1.0)):
    def scene(gl, glu):
        _ortho(gl)
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glLineWidth(width)
        gl.glColor4f(*color)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(x0, y0)
        gl.glVertex2f(x1, y1)
        gl.glEnd()

    return scene


def _point(x, y, size, alpha):
    def scene(gl, glu):
        _ortho(gl)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        gl.glPointSize(size)
        gl.glColor4f(1.0, 1.0, 1.0, alpha)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(x, y)
        gl.glEnd()

    return scene


#: (scene, pixel, coverage by the equations); blending off, so alpha = 255 * coverage
HAND = {
    # width 1.5: h = 1.25; row 10's centre is 0.25 from the line, row 9's 0.75
    "w1.5_on_line": (_line(5, 10.25, 20, 10.25, 1.5), (10, 10), 1.0),
    "w1.5_beside": (_line(5, 10.25, 20, 10.25, 1.5), (10, 9), 0.5),
    "w1.5_outside": (_line(5, 10.25, 20, 10.25, 1.5), (10, 11), 0.0),
    # width 3: h = 2; rows 9 and 11 are 1 from the line
    "w3_beside": (_line(5, 10.5, 20, 10.5, 3.0), (10, 11), 1.0),
    # the ends: x from 2.25, the ramp reaches 0 0.5 before it: pixel 2 (centre 2.5) 0.75
    "start_ramp": (_line(2.25, 10.5, 30.25, 10.5), (2, 10), 0.75),
    "end_ramp": (_line(2.25, 10.5, 30.25, 10.5), (30, 10), 0.25),
    # a vertical line at x = 4: column 4's centre is 0.5 beside it
    "vertical_half": (_line(4, 10.5, 4, 13.1), (4, 11), 0.5),
    # shorter than a pixel, L = 0.6: L * (L/2 + 0.5 - |a - L/2|) / (L/2 + 0.5) = 0.6 * 0.6 / 0.8
    "short": (_line(4, 10.5, 4.6, 10.5), (4, 10), 0.45),
    # point size 8, alpha 0.25: r = 4, k = (1 - 1/4)^2, the centre pixel d = 2 (0.5/4)^2
    "point_centre": (_point(16, 16, 8, 0.25), (15, 15), 0.25 * (1 - 0.03125) / (1 - 0.5625)),
    # ... d > k near the rim: alpha unchanged; outside the disc nothing
    "point_rim": (_point(16, 16, 8, 0.25), (12, 15), 0.25),
    "point_outside": (_point(16, 16, 8, 0.25), (12, 12), 0.0),
    # size <= 2: r = 1, k = 0 -- the 2 x 2 pixels around the point, full alpha
    "point_size_1": (_point(16, 16, 1, 1.0), (16, 16), 1.0),
    "point_size_1_outside": (_point(16, 16, 1, 1.0), (17, 16), 0.0),
}


@pytest.mark.parametrize("backend", ["mesa", "egl", "cpu"])
@pytest.mark.parametrize("case", list(HAND))
def test_coverage_by_hand(contexts, backend, case):
    if backend == "mesa":
        import oracles

        oracles.need("legacy")
    scene, (x, y), coverage = HAND[case]
    assert abs(_alpha_at(backend, contexts, scene, x, y) - 255 * coverage) <= 1


def _polygon(smooth: bool):
    def scene(gl, glu):
        _ortho(gl)
        if smooth:
            gl.glEnable(gl.GL_POLYGON_SMOOTH)
            gl.glHint(gl.GL_POLYGON_SMOOTH_HINT, gl.GL_NICEST)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(1.0, 0.5, 0.25, 0.8)
        gl.glVertex2f(3.3, 2.7)
        gl.glVertex2f(44.1, 9.4)
        gl.glVertex2f(11.6, 45.2)
        gl.glEnd()

    return scene


@pytest.mark.needs("legacy", "egl")
def test_polygon_smooth_changes_nothing_on_mesa_nor_here(contexts):
    """Mesa 22.3.6 draws the same picture with GL_POLYGON_SMOOTH as without (measured), and
    so does glfixed."""
    mesa_off, mesa_on = on_mesa(_polygon(False), SIZE, SIZE)[1], on_mesa(_polygon(True), SIZE, SIZE)[1]
    assert (mesa_off[..., 3] > 0).sum() > 200
    assert np.array_equal(mesa_off, mesa_on)
    gpu_on = on_glfixed(contexts.get("egl", SIZE, SIZE), _polygon(True))[1]
    assert_images_close(mesa_on, gpu_on, name="polygon-smooth", **MESA_TOL)


@pytest.mark.needs("cpu")
def test_multisampling_turns_smoothing_off(contexts):
    """On a multisampled framebuffer with GL_MULTISAMPLE, Mesa's antialiasing stages stand
    aside; the snapshot says so."""
    import glfixed
    import glfixed.gl as gl

    ctx = glfixed.create_context(8, 8, backend="cpu", samples=4)
    try:
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glEnable(gl.GL_POINT_SMOOTH)
        state = ctx.tracker.render_state()
        assert not state.line_smooth and not state.point_smooth
        gl.glDisable(gl.GL_MULTISAMPLE)
        state = ctx.tracker.render_state()
        assert state.line_smooth and state.point_smooth
    finally:
        ctx.release()
