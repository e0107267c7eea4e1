"""The framebuffer's buffers: glDrawBuffer / glReadBuffer, front and back, swaps, and the
framebuffer a context or a GLUT window asked for (depth, stencil, alpha, 4x multisampling).

* glDrawBuffer / glReadBuffer accept what GL 2.1 section 4.2.1 and the reference pages
  say, by hand: a name none of whose buffers exists is GL_INVALID_OPERATION (no
  stereo, no aux buffers; GL_BACK on a single-buffered framebuffer), glReadBuffer takes
  neither GL_NONE nor GL_FRONT_AND_BACK.
* Draws and clears go to the draw buffers, glReadPixels reads GL_READ_BUFFER, a swap
  copies the back buffer to the front, on every backend (pixels by hand).
* Without a depth (stencil) buffer the depth (stencil) test always passes, against
  Mesa's own fixed function on a framebuffer object without one; without alpha,
  GL_DST_ALPHA blends as 1 (Mesa on an RGB8 buffer, and by hand).
* 4x multisampling: the GPU against Mesa at 1 LSB, against the CPU reference (which
  samples at llvmpipe's four positions) exactly on flat polygons; GL_MULTISAMPLE off
  draws as a single-sampled framebuffer does.
* GLUT: the buffers of each display mode match what freeglut gets from Mesa under
  Xvfb, glutGet and glGet report them, and a frame is recorded from the buffer a
  user sees, as ``tests/freeglut_driver.py`` records freeglut's.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import glfixed
from _fb_helpers import BACKENDS, CPU_TOL, MESA_TOL, draw, pool, rgba8  # noqa: F401 (pool: a fixture)
from _glut_helpers import Xvfb, load_png, run
from glfixed.frame import FramebufferConfig
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluDeleteQuadric, gluNewQuadric, gluPerspective, gluSphere
from glfixed.glut import display_mode_config

SIZE = 16
FRONT, BACK = glfixed.FRONT, glfixed.BACK


def _ortho() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def _quad(x0=-1.0, y0=-1.0, x1=1.0, y1=1.0, z=0.0) -> None:
    glBegin(GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        glVertex3f(x, y, z)
    glEnd()


# -- glDrawBuffer / glReadBuffer validation ------------------------------------------------------

NAMES = {
    "NONE": GL_NONE, "FRONT_LEFT": GL_FRONT_LEFT, "FRONT_RIGHT": GL_FRONT_RIGHT, "BACK_LEFT": GL_BACK_LEFT,
    "BACK_RIGHT": GL_BACK_RIGHT, "FRONT": GL_FRONT, "BACK": GL_BACK, "LEFT": GL_LEFT, "RIGHT": GL_RIGHT,
    "FRONT_AND_BACK": GL_FRONT_AND_BACK, "AUX0": GL_AUX0, "AUX3": GL_AUX3, "DEPTH": GL_DEPTH, "BOGUS": 0x1234,
}
OK, OP, ENUM = GL_NO_ERROR, GL_INVALID_OPERATION, GL_INVALID_ENUM
#: by hand from GL 2.1 section 4.2.1 and the glDrawBuffer / glReadBuffer reference pages:
#: (single-buffered, double-buffered) error of each name
DRAW_ERRORS = {
    "NONE": (OK, OK), "FRONT_LEFT": (OK, OK), "FRONT_RIGHT": (OP, OP), "BACK_LEFT": (OP, OK),
    "BACK_RIGHT": (OP, OP), "FRONT": (OK, OK), "BACK": (OP, OK), "LEFT": (OK, OK), "RIGHT": (OP, OP),
    "FRONT_AND_BACK": (OK, OK), "AUX0": (OP, OP), "AUX3": (OP, OP), "DEPTH": (ENUM, ENUM), "BOGUS": (ENUM, ENUM),
}
READ_ERRORS = {**DRAW_ERRORS, "NONE": (ENUM, ENUM), "FRONT_AND_BACK": (ENUM, ENUM)}


@pytest.mark.parametrize("double", [False, True], ids=["single", "double"])
@pytest.mark.parametrize("command, query, errors", [
    (glDrawBuffer, GL_DRAW_BUFFER, DRAW_ERRORS), (glReadBuffer, GL_READ_BUFFER, READ_ERRORS)],
    ids=["glDrawBuffer", "glReadBuffer"])
@pytest.mark.parametrize("name", list(NAMES))
def test_buffer_names(pool, double, command, query, errors, name):
    ctx = pool.get("cpu", 4, double_buffer=double)
    ctx.make_current()
    ctx.reset_state()
    initial = GL_BACK if double else GL_FRONT
    assert glGetIntegerv(query) == initial
    command(NAMES[name])
    error = errors[name][double]
    assert glGetError() == error
    assert glGetIntegerv(query) == (NAMES[name] if error == GL_NO_ERROR else initial)


def test_buffer_commands_between_begin_end_and_in_display_lists(pool):
    ctx = pool.get("cpu", 4, double_buffer=True)
    ctx.make_current()
    ctx.reset_state()
    glBegin(GL_TRIANGLES)
    glDrawBuffer(GL_FRONT)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION and glGetIntegerv(GL_DRAW_BUFFER) == GL_BACK
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glDrawBuffer(GL_FRONT_AND_BACK)
    glReadBuffer(GL_FRONT)
    glEndList()
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_BACK and glGetIntegerv(GL_READ_BUFFER) == GL_BACK
    glCallList(name)
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_FRONT_AND_BACK and glGetIntegerv(GL_READ_BUFFER) == GL_FRONT
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT)
    glDrawBuffer(GL_NONE)
    glReadBuffer(GL_BACK)
    glPopAttrib()
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_FRONT_AND_BACK and glGetIntegerv(GL_READ_BUFFER) == GL_FRONT
    assert glGetError() == GL_NO_ERROR


# -- drawing into the buffers ----------------------------------------------------------------

RED, GREEN, BLUE, WHITE = (255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 255, 255)


def _front_back_scene():
    """Front cleared red, back green; blue drawn into the back's left half, white into both
    buffers' top half; GL_NONE draws nothing but depth: the bottom-right quarter drawn
    near through it hides the yellow quad drawn farther into the back afterwards."""
    _ortho()
    glDrawBuffer(GL_FRONT)
    glClearColor(1.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glDrawBuffer(GL_BACK)
    glClearColor(0.0, 1.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.0, 0.0, 1.0)
    _quad(-1.0, -1.0, 0.0, 1.0)
    glDrawBuffer(GL_FRONT_AND_BACK)
    glColor3f(1.0, 1.0, 1.0)
    _quad(-1.0, 0.0, 1.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glDrawBuffer(GL_NONE)
    _quad(0.0, -1.0, 1.0, 0.0, z=0.5)
    glDrawBuffer(GL_BACK_LEFT)
    glColor3f(1.0, 1.0, 0.0)
    _quad(0.0, -1.0, 1.0, -0.5, z=-0.5)


def _quarters(image: np.ndarray) -> dict[str, tuple]:
    """The colour at the centre of each quarter of an upright image."""
    h = SIZE // 4
    return {"top_left": tuple(image[h, h]), "top_right": tuple(image[h, 3 * h]),
            "bottom_left": tuple(image[3 * h, h]), "bottom_right": tuple(image[3 * h, 3 * h])}


@pytest.mark.parametrize("backend", BACKENDS)
def test_draw_buffers_front_back_both_none(pool, backend):
    ctx = draw(pool.get(backend, SIZE, double_buffer=True), _front_back_scene)
    assert _quarters(ctx.image(FRONT)) == {"top_left": WHITE, "top_right": WHITE, "bottom_left": RED,
                                           "bottom_right": RED}
    assert _quarters(ctx.image(BACK)) == {"top_left": WHITE, "top_right": WHITE, "bottom_left": BLUE,
                                          "bottom_right": GREEN}
    # the yellow quad shows only below the GL_NONE quad's depth
    assert tuple(ctx.image(BACK)[SIZE - 1, 3 * SIZE // 4]) == GREEN


@pytest.mark.parametrize("backend", BACKENDS)
def test_read_pixels_reads_the_read_buffer(pool, backend):
    ctx = draw(pool.get(backend, SIZE, double_buffer=True), _front_back_scene)
    ctx.make_current()

    def pixel() -> tuple:
        return tuple(np.frombuffer(glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8))

    assert pixel() == BLUE  # GL_BACK, the initial read buffer of a double-buffered framebuffer
    glReadBuffer(GL_FRONT)
    assert pixel() == RED
    glReadBuffer(GL_BACK_LEFT)
    assert pixel() == BLUE
    assert glGetError() == GL_NO_ERROR


@pytest.mark.parametrize("backend", BACKENDS)
def test_swap_copies_the_back_buffer_to_the_front(pool, backend):
    ctx = draw(pool.get(backend, SIZE, double_buffer=True), _front_back_scene)
    back = ctx.image(BACK)
    ctx.swap_buffers()
    np.testing.assert_array_equal(ctx.image(FRONT), back)
    np.testing.assert_array_equal(ctx.image(BACK), back)  # as Mesa keeps it (GL leaves it undefined)


@pytest.mark.parametrize("backend", BACKENDS)
def test_single_buffered_draws_the_front(pool, backend):
    def scene():
        _ortho()
        glClearColor(1.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glDrawBuffer(GL_FRONT_AND_BACK)  # front and back indicated; the front exists
        glColor3f(0.0, 0.0, 1.0)
        _quad(-1.0, -1.0, 0.0, 1.0)
        glDrawBuffer(GL_BACK)  # GL_INVALID_OPERATION: the draw buffer stays FRONT_AND_BACK
        glColor3f(0.0, 1.0, 0.0)
        _quad(0.0, -1.0, 1.0, 1.0)

    ctx = draw(pool.get(backend, SIZE), scene)
    assert glGetError() == GL_INVALID_OPERATION
    assert _quarters(ctx.image()) == {"top_left": BLUE, "top_right": GREEN, "bottom_left": BLUE, "bottom_right": GREEN}
    ctx.swap_buffers()  # nothing to swap
    assert tuple(ctx.image()[2, 2]) == BLUE
    with pytest.raises(ValueError, match="no colour buffer"):
        ctx.image(BACK)


# -- what the framebuffer has --------------------------------------------------------------------

@pytest.mark.parametrize("buffers, expected", [
    ({}, (8, 24, 8, 0, 0, 0, GL_FRONT)),
    ({"alpha": False, "depth": False, "stencil": False}, (0, 0, 0, 0, 0, 0, GL_FRONT)),
    ({"depth": 32, "stencil": False, "samples": 4}, (8, 32, 0, 4, 1, 0, GL_FRONT)),
    ({"double_buffer": True, "depth": False}, (8, 0, 8, 0, 0, 1, GL_BACK)),
], ids=["default", "bare", "depth32-msaa", "double-stencil-only"])
def test_queries_report_the_buffers(pool, buffers, expected):
    ctx = pool.get("cpu", 4, **buffers)
    ctx.make_current()
    ctx.reset_state()
    got = tuple(glGetIntegerv(p) for p in (GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS, GL_SAMPLES,
                                           GL_SAMPLE_BUFFERS, GL_DOUBLEBUFFER, GL_DRAW_BUFFER))
    assert got == expected
    assert (glGetIntegerv(GL_RED_BITS), glGetIntegerv(GL_GREEN_BITS), glGetIntegerv(GL_BLUE_BITS)) == (8, 8, 8)
    assert (glGetIntegerv(GL_STEREO), glGetIntegerv(GL_AUX_BUFFERS)) == (0, 0)
    assert glGetIntegerv(GL_READ_BUFFER) == expected[-1]


@pytest.mark.parametrize("buffers", [{"samples": 2}, {"depth": 16}, {"depth": 32, "stencil": True}, {"stencil": 4}])
def test_unavailable_buffers_raise(buffers):
    with pytest.raises(ValueError):
        glfixed.create_context(4, 4, backend="cpu", **buffers)


def _depth_never_scene():
    """The depth test on with GL_NEVER: with a depth buffer nothing is drawn."""
    _ortho()
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_NEVER)
    glColor3f(1.0, 0.0, 0.0)
    _quad(-1.0, -1.0, 0.0, 1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 0, 0xFF)
    glColor3f(0.0, 1.0, 0.0)
    _quad(0.0, -1.0, 1.0, 1.0)


def _mesa_without_depth_and_stencil() -> np.ndarray:
    """Mesa's own fixed function (direct PyOpenGL) on a framebuffer object with neither a
    depth nor a stencil buffer, drawing what _depth_never_scene draws."""
    from glfixed.contexts.compat import create_compat_context

    ctx = create_compat_context(SIZE, SIZE, FramebufferConfig(depth_bits=0, stencil_bits=0))
    GL = ctx.GL
    try:
        with ctx.current():
            assert GL.glGetIntegerv(GL.GL_DEPTH_BITS) == 0 and GL.glGetIntegerv(GL.GL_STENCIL_BITS) == 0
            GL.glViewport(0, 0, SIZE, SIZE)
            GL.glClearColor(0.0, 0.0, 0.0, 1.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
            GL.glEnable(GL.GL_DEPTH_TEST)
            GL.glDepthFunc(GL.GL_NEVER)
            GL.glColor3f(1.0, 0.0, 0.0)
            GL.glRectf(-1.0, -1.0, 0.0, 1.0)
            GL.glDepthFunc(GL.GL_LESS)
            GL.glEnable(GL.GL_STENCIL_TEST)
            GL.glStencilFunc(GL.GL_NEVER, 0, 0xFF)
            GL.glColor3f(0.0, 1.0, 0.0)
            GL.glRectf(0.0, -1.0, 1.0, 1.0)
            GL.glFinish()
            raw = GL.glReadPixels(0, 0, SIZE, SIZE, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    finally:
        ctx.release()
    return np.frombuffer(bytes(raw), np.uint8).reshape(SIZE, SIZE, 4)[::-1]


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
def test_no_depth_or_stencil_buffer_tests_always_pass(pool, backend):
    expected = _mesa_without_depth_and_stencil()
    assert _quarters(expected) == {"top_left": RED, "top_right": GREEN, "bottom_left": RED, "bottom_right": GREEN}
    ctx = draw(pool.get(backend, SIZE, depth=False, stencil=False), _depth_never_scene)
    np.testing.assert_array_equal(ctx.image(), expected)
    assert glIsEnabled(GL_DEPTH_TEST) and glIsEnabled(GL_STENCIL_TEST)  # enabled; they just always pass
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT)
    assert glGetError() == GL_INVALID_OPERATION
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)
    assert glGetError() == GL_INVALID_OPERATION
    # with the buffers the same scene draws nothing
    with_buffers = draw(pool.get(backend, SIZE), _depth_never_scene).image()
    assert (with_buffers == (0, 0, 0, 255)).all()


@pytest.mark.parametrize("backend", BACKENDS)
def test_no_alpha_channel_reads_and_blends_as_one(pool, backend):
    """Cleared to alpha 0: without an alpha channel the destination alpha is still 1,
    so glBlendFunc(GL_DST_ALPHA, GL_ZERO) keeps the source colour (with one: black)."""
    color = (0.8, 0.4, 0.2, 0.5)

    def scene():
        _ortho()
        glClearColor(0.5, 0.5, 0.5, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_BLEND)
        glBlendFunc(GL_DST_ALPHA, GL_ZERO)
        glColor4f(*color)
        _quad(-1.0, -1.0, 0.0, 1.0)

    without = draw(pool.get(backend, SIZE, alpha=False), scene).image().astype(np.int64)
    assert tuple(without[2, 2]) == tuple(rgba8(color[:3])) + (255,)
    assert tuple(without[2, SIZE - 2]) == (128, 128, 128, 255)
    with_alpha = draw(pool.get(backend, SIZE), scene).image()
    assert tuple(with_alpha[2, 2]) == (0, 0, 0, 0)


# -- multisampling -------------------------------------------------------------------------------

MS_SIZE = 48


def flat_polygons():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_TRIANGLES)
    for x, y, z in ((-0.9, -0.7, 0.0), (0.85, -0.9, 0.0), (0.1, 0.93, 0.0)):
        glVertex3f(x, y, z)
    glColor3f(1.0, 0.2, 0.0)
    for x, y, z in ((-0.9, 0.7, -0.5), (0.85, 0.2, 0.5), (-0.3, -0.93, 0.5)):
        glVertex3f(x, y, z)
    glEnd()


def lit_sphere():
    glMatrixMode(GL_PROJECTION)
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glClearColor(0.1, 0.15, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.4, 0.6, 1.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.6, 0.3, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glTranslatef(0.0, 0.0, -6.0)
    quad = gluNewQuadric()
    gluSphere(quad, 1.6, 24, 16)
    gluDeleteQuadric(quad)


MS_SCENES = {"flat_polygons": flat_polygons, "lit_sphere": lit_sphere}


@pytest.fixture(scope="module")
def ms_drawn(pool):
    cache: dict = {}

    def get(backend: str, name: str, samples: int = 4, multisample: bool = True) -> np.ndarray:
        key = (backend, name, samples, multisample)
        if key not in cache:
            def scene():
                if not multisample:
                    glDisable(GL_MULTISAMPLE)
                MS_SCENES[name]()

            cache[key] = draw(pool.get(backend, MS_SIZE, samples=samples), scene).image()
            assert glGetError() == GL_NO_ERROR
        return cache[key]

    return get


def _edge_levels(image: np.ndarray) -> int:
    return len(np.unique(image[..., 0]))


@pytest.mark.parametrize("name", list(MS_SCENES))
def test_multisampled_gpu_matches_mesa(ms_drawn, image_compare, name):
    expected, actual = ms_drawn("legacy", name), ms_drawn("egl", name)
    assert _edge_levels(expected) > _edge_levels(ms_drawn("legacy", name, samples=0)), "Mesa did not antialias"
    image_compare(expected, actual, name="mesa", **MESA_TOL)


def test_multisampled_cpu_reference_samples_where_llvmpipe_does(ms_drawn, image_compare):
    """Flat polygons: coverage alone decides each pixel, so the same four sample positions
    and the same resolve give the same image, edges included."""
    expected, actual = ms_drawn("cpu", "flat_polygons"), ms_drawn("egl", "flat_polygons")
    assert _edge_levels(actual) >= 5
    image_compare(expected, actual, name="cpu", atol=0, max_fraction=0.0)


def test_multisampled_lit_sphere_matches_the_cpu_reference(ms_drawn, image_compare):
    """Shaded: the CPU reference takes coverage and depth at each sample and the colour at
    the pixel centre, as llvmpipe does, so edges are compared too (2 LSB)."""
    expected, actual = ms_drawn("cpu", "lit_sphere"), ms_drawn("egl", "lit_sphere")
    image_compare(expected, actual, name="cpu", **CPU_TOL)


@pytest.mark.parametrize("backend", BACKENDS)
def test_multisample_disabled_draws_aliased(ms_drawn, backend):
    """glDisable(GL_MULTISAMPLE) on a multisampled framebuffer: every sample takes the
    pixel centre's fragment, so the picture is the single-sampled one."""
    aliased, single = ms_drawn(backend, "flat_polygons", multisample=False), ms_drawn(backend, "flat_polygons", samples=0)
    np.testing.assert_array_equal(aliased, single)


# -- GLUT ------------------------------------------------------------------------------------------

GLUT_MODES = {
    "RGB": "GLUT_RGB", "RGB|DOUBLE": "GLUT_RGB | GLUT_DOUBLE", "DEPTH": "GLUT_RGB | GLUT_DEPTH",
    "STENCIL": "GLUT_RGB | GLUT_STENCIL", "DEPTH|STENCIL": "GLUT_DEPTH | GLUT_STENCIL",
    "ALPHA": "GLUT_RGBA | GLUT_ALPHA", "MULTISAMPLE": "GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_MULTISAMPLE",
    "ALL": "GLUT_RGBA | GLUT_ALPHA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL | GLUT_MULTISAMPLE",
}

PROBE = """
import json, sys
from OpenGL.GL import *
from OpenGL.GLUT import *
glutInit(sys.argv)
out = {}
for name, mode in MODES.items():
    glutInitDisplayMode(eval(mode))
    glutInitWindowSize(16, 16)
    window = glutCreateWindow(name.encode())
    glutDisplayFunc(lambda: None)
    out[name] = [int(glGetIntegerv(p)) for p in (GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS, GL_SAMPLES)] + [
        int(glGetBooleanv(GL_DOUBLEBUFFER))] + [glutGet(s) for s in (
            GLUT_WINDOW_ALPHA_SIZE, GLUT_WINDOW_DEPTH_SIZE, GLUT_WINDOW_STENCIL_SIZE, GLUT_WINDOW_NUM_SAMPLES,
            GLUT_WINDOW_DOUBLEBUFFER)]
    glutDestroyWindow(window)
print(json.dumps(out))
"""


def _expected(config: FramebufferConfig) -> list[int]:
    bits = [8 if config.alpha else 0, config.depth_bits, config.stencil_bits, config.samples, int(config.double)]
    return bits + bits


@pytest.mark.needs("glut", "xvfb", "legacy")
def test_display_modes_match_freeglut_on_mesa(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text(f"MODES = {GLUT_MODES!r}\n" + PROBE)
    server = Xvfb()
    try:
        result = run([str(probe)], tmp_path, DISPLAY=server.display, PYOPENGL_PLATFORM=None)
    finally:
        server.stop()
    assert result.returncode == 0, result.stderr
    measured = json.loads(result.stdout.strip().splitlines()[-1])
    from glfixed import glut

    for name, mode in GLUT_MODES.items():
        config = display_mode_config(eval(mode, vars(glut)))  # noqa: S307 - our own table
        assert measured[name] == _expected(config), name


HEADLESS_PROBE = """
import json
from glfixed.gl import *
from glfixed.glut import *
glutInit()
glutInitDisplayMode(MODE)
glutInitWindowSize(16, 16)
glutCreateWindow(b"probe")
print(json.dumps([int(glGetIntegerv(p)) for p in (GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS, GL_SAMPLES)] + [
    int(glGetBooleanv(GL_DOUBLEBUFFER))] + [glutGet(s) for s in (
        GLUT_WINDOW_ALPHA_SIZE, GLUT_WINDOW_DEPTH_SIZE, GLUT_WINDOW_STENCIL_SIZE, GLUT_WINDOW_NUM_SAMPLES,
        GLUT_WINDOW_DOUBLEBUFFER)]))
"""


@pytest.mark.parametrize("name", ["RGB", "DEPTH", "STENCIL", "ALL"])
def test_headless_glut_reports_its_buffers(tmp_path, name):
    from glfixed import glut

    mode = eval(GLUT_MODES[name], vars(glut))  # noqa: S307
    probe = tmp_path / "probe.py"
    probe.write_text(f"MODE = {mode}\n" + HEADLESS_PROBE)
    result = run([str(probe)], tmp_path, GLFIXED_GLUT="headless")
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout.strip().splitlines()[-1]) == _expected(display_mode_config(mode))


CAPTURE_PROGRAM = """
# frames: 1
from OpenGL.GL import *
from OpenGL.GLUT import *

MODE, SWAP = {mode}, {swap}

def display():
    glClearColor(1.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    if SWAP:
        glutSwapBuffers()
    glClearColor(0.0, 0.0, 1.0, 1.0)  # after the swap: not what the window shows now
    glClear(GL_COLOR_BUFFER_BIT)
    glFlush()

glutInit()
glutInitDisplayMode(MODE)
glutInitWindowSize(16, 16)
glutCreateWindow(b"capture")
glutDisplayFunc(display)
glutMainLoop()
"""


@pytest.mark.needs("glut", "xvfb", "legacy")
@pytest.mark.parametrize("mode, swap, expected", [
    ("GLUT_RGB | GLUT_DOUBLE", True, RED),  # the back buffer at the swap
    ("GLUT_RGB | GLUT_DOUBLE", False, (0, 0, 0, 255)),  # never swapped: the front is as it started
    ("GLUT_RGB", False, BLUE),  # single-buffered: the front, drawn to the end
    ("GLUT_RGB", True, RED),  # glutSwapBuffers of a single-buffered window: the front at that call
], ids=["double-swap", "double-no-swap", "single", "single-swap"])
def test_glut_records_what_the_window_shows_as_the_driver_does(tmp_path, mode, swap, expected):
    from test_glut_programs import DRIVER, swap_imports

    program = tmp_path / "capture.py"
    program.write_text(CAPTURE_PROGRAM.format(mode=mode, swap=swap))
    server = Xvfb()
    try:
        real = run([str(DRIVER), str(program), str(tmp_path / "freeglut"), "1"], tmp_path,
                   DISPLAY=server.display, PYOPENGL_PLATFORM=None)
    finally:
        server.stop()
    assert real.returncode == 0, real.stderr
    swapped = tmp_path / "capture_glfixed.py"
    swapped.write_text(swap_imports(program.read_text()))
    ours = run([str(swapped)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_OUT=str(tmp_path / "glfixed"))
    assert ours.returncode == 0, ours.stderr
    freeglut = load_png(tmp_path / "freeglut" / "frame_000.png")
    glfixed_frame = load_png(tmp_path / "glfixed" / "capture_glfixed_000.png")
    assert (freeglut == expected).all()
    assert (glfixed_frame == expected).all()


DEPTH_PROGRAM = """
from OpenGL.GL import *
from OpenGL.GLUT import *

def display():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    for color, x0, z in (((1.0, 0.0, 0.0), -1.0, 0.0), ((0.0, 1.0, 0.0), 0.0, 0.5)):
        glColor3f(*color)  # red over the view at depth 0.5, then green behind it (0.75) on the right
        glBegin(GL_QUADS)
        for x, y in ((x0, -1.0), (1.0, -1.0), (1.0, 1.0), (x0, 1.0)):
            glVertex3f(x, y, z)
        glEnd()
    glutSwapBuffers()

glutInit()
glutInitDisplayMode({mode})
glutInitWindowSize(16, 16)
glutCreateWindow(b"depth")
glutDisplayFunc(display)
glutMainLoop()
"""


@pytest.mark.needs("glut", "xvfb", "legacy")
@pytest.mark.parametrize("mode, right", [("GLUT_RGB | GLUT_DOUBLE", GREEN), ("GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH", RED)],
                         ids=["no-depth-buffer", "depth-buffer"])
def test_glut_program_without_glut_depth_draws_without_depth_test(tmp_path, mode, right):
    """Without GLUT_DEPTH, glEnable(GL_DEPTH_TEST) changes nothing: the quad drawn behind
    shows, on freeglut + Mesa and headless alike; with GLUT_DEPTH it is hidden."""
    from test_glut_programs import DRIVER, swap_imports

    program = tmp_path / "depth.py"
    program.write_text(DEPTH_PROGRAM.format(mode=mode))
    server = Xvfb()
    try:
        real = run([str(DRIVER), str(program), str(tmp_path / "freeglut"), "1"], tmp_path,
                   DISPLAY=server.display, PYOPENGL_PLATFORM=None)
    finally:
        server.stop()
    assert real.returncode == 0, real.stderr
    swapped = tmp_path / "depth_glfixed.py"
    swapped.write_text(swap_imports(program.read_text()))
    ours = run([str(swapped)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_OUT=str(tmp_path / "glfixed"))
    assert ours.returncode == 0, ours.stderr
    for image in (load_png(tmp_path / "freeglut" / "frame_000.png"), load_png(tmp_path / "glfixed" / "depth_glfixed_000.png")):
        assert tuple(image[8, 2]) == RED and tuple(image[8, 13]) == right


REFLECTION = Path(__file__).parent / "glut_programs" / "stencil_reflection.py"
MULTISAMPLED = ("GLUT_DEPTH | GLUT_STENCIL)", "GLUT_DEPTH | GLUT_STENCIL | GLUT_MULTISAMPLE)")


@pytest.mark.needs("xvfb", "window")
def test_window_framebuffer_has_the_display_modes_buffers(tmp_path):
    """In a window too the framebuffer is the display mode's (here with stencil and 4
    samples): the stencil reflection program draws there what it draws headless."""
    from test_glut_programs import swap_imports

    source = REFLECTION.read_text()
    assert MULTISAMPLED[0] in source
    program = tmp_path / "stencil_reflection.py"
    program.write_text(swap_imports(source.replace(*MULTISAMPLED)))
    server = Xvfb()
    try:
        window = run([str(program)], tmp_path, DISPLAY=server.display, GLFIXED_GLUT_FRAMES="1",
                     GLFIXED_GLUT_OUT=str(tmp_path / "window"), GLFIXED_GLUT_NAME="w")
    finally:
        server.stop()
    assert window.returncode == 0, window.stderr
    headless = run([str(program)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_FRAMES="1",
                   GLFIXED_GLUT_OUT=str(tmp_path / "headless"), GLFIXED_GLUT_NAME="h")
    assert headless.returncode == 0, headless.stderr
    expected, actual = load_png(tmp_path / "headless" / "h_000.png"), load_png(tmp_path / "window" / "w_000.png")
    from glfixed.testing import assert_images_close

    assert_images_close(expected, actual, name="window", atol=2, max_fraction=0.001)
    assert "stencil 8 samples 4" in window.stdout and "stencil 8 samples 4" in headless.stdout


@pytest.mark.needs("legacy", "glut", "xvfb")
@pytest.mark.xfail(strict=True, reason=(
    "Mesa 22.3.6 samples a multisampled window at the four positions of a framebuffer object "
    "mirrored in y (measured: the window's resolved image is the FBO's image of the mirrored "
    "scene, mirrored back); glfixed renders GLUT windows into framebuffer objects, so "
    "GLUT_MULTISAMPLE edges differ from freeglut's (README, Known limits)"))
def test_multisampled_glut_program_matches_freeglut(tmp_path):
    from test_glut_programs import DRIVER, swap_imports

    program = tmp_path / "reflection_ms.py"
    program.write_text(REFLECTION.read_text().replace(*MULTISAMPLED))
    server = Xvfb()
    try:
        real = run([str(DRIVER), str(program), str(tmp_path / "freeglut"), "1"], tmp_path,
                   DISPLAY=server.display, PYOPENGL_PLATFORM=None)
    finally:
        server.stop()
    assert real.returncode == 0, real.stderr
    swapped = tmp_path / "reflection_ms_glfixed.py"
    swapped.write_text(swap_imports(program.read_text()))
    ours = run([str(swapped)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_FRAMES="1",
               GLFIXED_GLUT_OUT=str(tmp_path / "glfixed"))
    assert ours.returncode == 0, ours.stderr
    expected = load_png(tmp_path / "freeglut" / "frame_000.png")
    actual = load_png(tmp_path / "glfixed" / "reflection_ms_glfixed_000.png")
    assert len(np.unique(expected[..., 0])) > 100, "the freeglut frame is not antialiased"
    from glfixed.testing import assert_images_close

    assert_images_close(expected, actual, name="reflection_ms", atol=2, max_fraction=0.01)


@pytest.mark.parametrize("backend", ["egl", "cpu"])
def test_renderer_samples_antialiases_scenes(backend):
    """The scene API's Renderer(samples=4): edge pixels blend the sphere into the
    background; the GPU and the CPU reference agree within 2 LSB, edges included."""
    from glfixed.renderer import Renderer
    from glfixed.scene import Camera, Light, Mesh, Scene

    scene = Scene(meshes=[Mesh.sphere(1.0, 32, 16)], lights=[Light.directional((1, 1, 1))],
                  camera=Camera(eye=(0, 0, 4)), background=(0.0, 0.0, 0.0, 1.0))
    with Renderer(48, 48, backend=backend, samples=4) as smooth, Renderer(48, 48, backend=backend) as aliased:
        assert smooth.context.config.samples == 4
        image, plain = smooth.render(scene), aliased.render(scene)
    diff = np.abs(image.astype(int) - plain).max(axis=2)
    covered = plain[..., :3].max(axis=2) > 0
    inside = covered[1:-1, 1:-1] & covered[:-2, 1:-1] & covered[2:, 1:-1] & covered[1:-1, :-2] & covered[1:-1, 2:]
    assert (diff > 8).sum() > 40, "multisampling changed no edge"
    assert diff[1:-1, 1:-1][inside].max() <= 1, "multisampling changed the interior"
    if backend == "cpu":
        with Renderer(48, 48, backend="egl", samples=4) as gpu:
            from glfixed.testing import assert_images_close

            assert_images_close(gpu.render(scene), image, name="renderer_msaa", **CPU_TOL)
