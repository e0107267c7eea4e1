"""The multisample fragment operations (GL 2.1 section 4.1.3) on 4x framebuffers:
GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE with glSampleCoverage.

* Against Mesa: each scene is the same code on PyOpenGL + Mesa's compatibility context
  with a 4x framebuffer object and on glfixed's GPU and legacy backends, within 1 LSB;
* against the CPU reference, which samples where llvmpipe does and selects the samples a
  coverage value or an alpha covers as llvmpipe does (measured here: glSampleCoverage keeps
  the lowest floor(4 value) samples, alpha-to-coverage sample i where alpha > i/4);
* by hand: the resolved value of a window of samples, and the cases where Mesa 22.3.6
  departs from GL (the alpha test after alpha-to-one, pixel rectangles), measured below.
"""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
import glfixed.gl as G
from glfixed.contexts.compat import create_compat_context  # before OpenGL.GL
from glfixed.frame import FRONT, FramebufferConfig
from glfixed.testing import assert_images_close

SIZE = (48, 32)
W, H = SIZE
MESA_TOL = {"atol": 1, "max_fraction": 0.001}
#: the CPU reference tests coverage at llvmpipe's positions exactly; an interpolated alpha
#: within rounding of a threshold i/4 may cover a sample on one side only
CPU_TOL = {"atol": 2, "max_fraction": 0.002}

pytestmark = pytest.mark.needs("legacy", "egl", "cpu")


def mesa_image(scene, samples: int = 4, size=SIZE) -> np.ndarray:
    """The scene on PyOpenGL + Mesa (a framebuffer object with ``samples``), (H, W, 4) uint8, row 0 at the top."""
    w, h = size
    ctx = create_compat_context(w, h, FramebufferConfig(samples=samples))
    try:
        with ctx.current():
            GL = ctx.GL
            scene(GL)
            GL.glFinish()
            ctx.bind_for_reading(FRONT, GL.GL_COLOR_BUFFER_BIT)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            raw = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            ctx.rebind()
            return np.frombuffer(bytes(raw), np.uint8).reshape(h, w, 4)[::-1].copy()
    finally:
        ctx.release()


def glfixed_image(backend: str, scene, samples: int = 4, size=SIZE) -> np.ndarray:
    ctx = glfixed.create_context(*size, backend=backend, samples=samples)
    try:
        scene(G)
        assert G.glGetError() == G.GL_NO_ERROR
        return ctx.image()
    finally:
        ctx.release()


def _begin(g, size=SIZE) -> None:
    g.glViewport(0, 0, *size)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, size[0], 0, size[1], -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(0.1, 0.2, 0.3, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)


def _on(g, cap: int, ops: bool) -> None:
    """glEnable one of the three operations, unless the scene is drawn without them."""
    if ops:
        g.glEnable(cap)


def _triangle(g, x: float, y: float, color, size: float = 10.0, z: float = 0.0) -> None:
    """A triangle with slanted edges (every coverage count on its edge pixels)."""
    g.glBegin(g.GL_TRIANGLES)
    g.glColor4f(*color)
    for dx, dy in ((0.3, 0.2), (size, 1.7), (2.4, size - 0.6)):
        g.glVertex3f(x + dx, y + dy, z)
    g.glEnd()


def _quad(g, x0, y0, x1, y1, colors, z: float = 0.0) -> None:
    """A quad, a colour per corner (x0 y0, x1 y0, x1 y1, x0 y1)."""
    g.glBegin(g.GL_QUADS)
    for (x, y), c in zip(((x0, y0), (x1, y0), (x1, y1), (x0, y1)), colors):
        g.glColor4f(*c)
        g.glVertex3f(x, y, z)
    g.glEnd()


COVERAGES = ((0.0, False), (0.2, False), (0.25, True), (0.5, False), (0.6, True), (0.75, False), (0.99, True),
             (1.0, False))


def sample_coverage_scene(g, ops: bool = True):
    _begin(g)
    _on(g, g.GL_SAMPLE_COVERAGE, ops)
    for i, (value, invert) in enumerate(COVERAGES):
        g.glSampleCoverage(value, invert)
        _triangle(g, 12 * (i % 4), 16 * (i // 4), (1.0, 0.8, 0.2, 1.0))
        _triangle(g, 12 * (i % 4) + 3, 16 * (i // 4) + 4, (0.2, 0.9, 1.0, 1.0), size=7.0)


def alpha_to_coverage_scene(g, ops: bool = True):
    _begin(g)
    _on(g, g.GL_SAMPLE_ALPHA_TO_COVERAGE, ops)
    for i, alpha in enumerate((0.05, 0.3, 0.45, 0.6, 0.9)):
        _triangle(g, 9 * i, 0, (1.0, 1.0, 0.4, alpha))
    # an alpha ramp across the window, and one with blending
    _quad(g, 0, 12, W, 20, ((1, 0, 0, 0.0), (1, 0, 0, 1.0), (1, 0, 0, 1.0), (1, 0, 0, 0.0)))
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    _quad(g, 0, 22, W, 30, ((0, 1, 0, 1.0), (0, 1, 0, 0.0), (0, 1, 0, 0.0), (0, 1, 0, 1.0)))


def alpha_to_one_scene(g, ops: bool = True):
    """Alpha-to-one: blending and the stored alpha see 1; with alpha-to-coverage, the
    coverage is still the original alpha's."""
    _begin(g)
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    _on(g, g.GL_SAMPLE_ALPHA_TO_ONE, ops)
    _triangle(g, 0, 0, (1.0, 0.5, 0.0, 0.3), size=14)
    _quad(g, 16, 0, 30, 14, ((0, 0, 1, 0.2), (0, 1, 1, 0.9), (1, 1, 1, 0.5), (1, 0, 1, 0.1)))
    _on(g, g.GL_SAMPLE_ALPHA_TO_COVERAGE, ops)
    _triangle(g, 32, 0, (1.0, 0.5, 0.0, 0.3), size=14)
    _quad(g, 0, 16, W, 30, ((1, 1, 0, 0.0), (1, 1, 0, 1.0), (0, 1, 1, 1.0), (0, 1, 1, 0.0)))


def depth_stencil_scene(g, ops: bool = True):
    """Coverage limits the samples that depth and stencil are written to, and the samples
    tested: a near half-covered quad, a far full one behind it, then stencil-tested colour."""
    _begin(g)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glStencilFunc(g.GL_ALWAYS, 1, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_REPLACE)
    _on(g, g.GL_SAMPLE_COVERAGE, ops)
    g.glSampleCoverage(0.5, False)
    _quad(g, 4, 4, 30, 28, [(1, 0, 0, 1)] * 4, z=0.5)
    g.glSampleCoverage(0.25, True)
    _triangle(g, 20, 2, (0, 0, 1, 1), size=24, z=0.3)
    g.glDisable(g.GL_SAMPLE_COVERAGE)
    g.glStencilFunc(g.GL_EQUAL, 0, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_KEEP)
    _quad(g, 0, 0, W, H, [(0, 1, 0, 1)] * 4, z=-0.5)


def combined_scene(g, ops: bool = True):
    """All three, with fog and a texture: the coverage and alpha of the fragment's final
    colour, ANDed with the coverage mask."""
    _begin(g)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    texels = np.array([[255, 255, 255, 40], [255, 200, 100, 250], [100, 255, 255, 140], [255, 255, 255, 200]],
                      np.uint8)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 2, 2, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, texels.tobytes())
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    _on(g, g.GL_SAMPLE_ALPHA_TO_COVERAGE, ops)
    _on(g, g.GL_SAMPLE_COVERAGE, ops)
    g.glSampleCoverage(0.75, False)
    g.glBegin(g.GL_QUADS)
    for (x, y), (s, t) in zip(((2, 2), (46, 3), (44, 30), (3, 29)), ((0, 0), (1, 0), (1, 1), (0, 1))):
        g.glColor4f(1.0, 1.0, 1.0, 0.95)
        g.glTexCoord2f(s, t)
        g.glVertex2f(x, y)
    g.glEnd()


SCENES = {"sample-coverage": sample_coverage_scene, "alpha-to-coverage": alpha_to_coverage_scene,
          "alpha-to-one": alpha_to_one_scene, "depth-stencil": depth_stencil_scene, "combined": combined_scene}


@pytest.mark.parametrize("name", list(SCENES))
def test_coverage_operations_match_mesa(name):
    scene = SCENES[name]
    expected = mesa_image(scene)
    plain = mesa_image(lambda g: scene(g, ops=False))
    assert np.abs(expected.astype(int) - plain).max() > 40, "the operations changed nothing on Mesa"
    gpu = glfixed_image("egl", scene)
    assert_images_close(expected, gpu, name=f"coverage-{name}-egl", **MESA_TOL)
    assert_images_close(expected, glfixed_image("legacy", scene), name=f"coverage-{name}-legacy", **MESA_TOL)
    assert_images_close(gpu, glfixed_image("cpu", scene), name=f"coverage-{name}-cpu", **CPU_TOL)


@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
@pytest.mark.parametrize("setup", ["multisample-disabled", "single-sampled"])
def test_coverage_operations_need_multisampling(backend, setup):
    """GL applies them only with GL_MULTISAMPLE enabled on a multisampled framebuffer."""
    def scene(g, ops=True):
        if setup == "multisample-disabled":
            g.glDisable(g.GL_MULTISAMPLE)
        combined_scene(g, ops)
        _on(g, g.GL_SAMPLE_ALPHA_TO_ONE, ops)
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        _triangle(g, 4, 4, (1.0, 0.0, 0.0, 0.3), size=20)

    samples = 4 if setup == "multisample-disabled" else 0
    with_ops = glfixed_image(backend, scene, samples=samples)
    without = glfixed_image(backend, lambda g: scene(g, ops=False), samples=samples)
    np.testing.assert_array_equal(with_ops, without)


# -- by hand ---------------------------------------------------------------------------------------

#: the scenes' clear colour (0.1, 0.2, 0.3, 1) in 8 bits (0.3 gives 76 or 77)
CLEAR = np.array([26, 51, 76.5, 255])
#: llvmpipe's resolve of n samples of 255 among 4 of 0: 255 n / 4, halves to even
RESOLVED = {0: 0, 1: 64, 2: 128, 3: 191, 4: 255}


@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
def test_coverage_counts_by_hand(backend):
    """Whole-pixel quads: glSampleCoverage(v) keeps floor(4 v) samples (4 - that when
    inverted), alpha-to-coverage ceil(4 alpha) of them; GL leaves the count's rounding to
    the implementation, and these are llvmpipe's."""
    values = (0.0, 0.24, 0.25, 0.49, 0.5, 0.74, 0.75, 0.99, 1.0)

    def scene(g):
        _begin(g)
        g.glClearColor(0.0, 0.0, 0.0, 1.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glEnable(g.GL_SAMPLE_COVERAGE)
        for i, v in enumerate(values):
            for invert in (False, True):
                g.glSampleCoverage(v, invert)
                _quad(g, 2 * i, 2 * invert, 2 * i + 2, 2 * invert + 2, [(1, 1, 1, 1)] * 4)
        g.glDisable(g.GL_SAMPLE_COVERAGE)
        g.glEnable(g.GL_SAMPLE_ALPHA_TO_COVERAGE)
        for i, a in enumerate((0.0, 0.01, 0.25, 0.26, 0.5, 0.51, 0.75, 0.76, 1.0)):
            _quad(g, 2 * i, 6, 2 * i + 2, 8, [(1, 1, 1, a)] * 4)

    image = glfixed_image(backend, scene)[::-1, :, 0]
    for i, v in enumerate(values):
        n = int(np.floor(np.float32(v) * 4))
        assert image[1, 2 * i] == RESOLVED[n], (v, False)
        assert image[3, 2 * i] == RESOLVED[4 - n], (v, True)
    for i, n in enumerate((0, 1, 1, 2, 2, 3, 3, 4, 4)):
        assert image[7, 2 * i] == RESOLVED[n], ("alpha", i)


def _edges_scene(g):
    """Half-pixel edges: x < 2.5 covers samples 0 and 2 of pixel 2, y < 2.5 samples 0 and 1."""
    g.glViewport(0, 0, 8, 8)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, 8, 0, 8, -1, 1)
    g.glClearColor(0.0, 0.0, 0.0, 1.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT)
    g.glEnable(g.GL_SAMPLE_COVERAGE)
    g.glSampleCoverage(0.5, True)  # samples 2 and 3
    _quad(g, 0, 4, 2.5, 8, [(1, 1, 1, 1)] * 4)  # samples 0, 2 of column 2 -> 2: one sample
    _quad(g, 4, 0, 8, 2.5, [(1, 1, 1, 1)] * 4)  # samples 0, 1 of row 2 -> none
    g.glDisable(g.GL_SAMPLE_COVERAGE)
    g.glEnable(g.GL_SAMPLE_ALPHA_TO_COVERAGE)
    _quad(g, 0, 0, 2.5, 4, [(1, 1, 1, 0.6)] * 4)  # samples 0, 1, 2 and 0, 2 -> two samples


@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
def test_which_samples_by_hand(backend):
    """Which samples the mask and the alpha select (sample i at llvmpipe's position i)."""
    image = glfixed_image(backend, _edges_scene, size=(8, 8))[::-1, :, 0]
    assert image[5, 2] == RESOLVED[1] and image[5, 1] == RESOLVED[2]
    assert image[2, 5] == RESOLVED[0] and image[1, 5] == RESOLVED[2]
    assert image[1, 2] == RESOLVED[2] and image[1, 1] == RESOLVED[3]


def _alpha_test_scene(g):
    _begin(g)
    g.glEnable(g.GL_SAMPLE_ALPHA_TO_ONE)
    g.glEnable(g.GL_ALPHA_TEST)
    g.glAlphaFunc(g.GL_GREATER, 0.5)
    _quad(g, 2, 2, 20, 20, [(1, 1, 1, 0.3)] * 4)  # GL: alpha 1 > 0.5, kept
    g.glAlphaFunc(g.GL_LESS, 0.5)
    _quad(g, 24, 2, 44, 20, [(1, 1, 1, 0.3)] * 4)  # GL: alpha 1 < 0.5 fails


@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
def test_alpha_test_sees_alpha_to_one_by_hand(backend):
    """GL 2.1 section 4.1: the multisample operations (4.1.3) come before the alpha test
    (4.1.4), so with alpha-to-one it compares alpha 1."""
    image = glfixed_image(backend, _alpha_test_scene)[::-1].astype(int)
    assert image[10, 10].tolist() == [255, 255, 255, 255]
    assert np.abs(image[10, 30] - CLEAR).max() <= 1


def test_mesa_alpha_tests_before_alpha_to_one():
    """Measured, Mesa 22.3.6: its alpha test sees the fragment's own alpha (README lists it)."""
    image = mesa_image(_alpha_test_scene)[::-1].astype(int)
    assert np.abs(image[10, 10] - CLEAR).max() <= 1
    assert image[10, 30].tolist() == [255, 255, 255, 255]


def _pixel_rect_scene(g):
    _begin(g)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glEnable(g.GL_SAMPLE_ALPHA_TO_COVERAGE)
    g.glWindowPos2i(2, 2)
    g.glDrawPixels(8, 8, g.GL_RGBA, g.GL_FLOAT, np.tile(np.float32([1.0, 1.0, 1.0, 0.3]), 64))
    g.glDisable(g.GL_SAMPLE_ALPHA_TO_COVERAGE)
    g.glEnable(g.GL_SAMPLE_COVERAGE)
    g.glSampleCoverage(0.75, False)
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glWindowPos2i(14, 2)
    g.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, bytes([0xFF] * 8))


@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
def test_pixel_rectangles_meet_the_coverage_operations_by_hand(backend):
    """Pixel rectangle fragments cover their pixels' samples and go through the multisample
    operations like a primitive's: alpha 0.3 covers samples 0 and 1, coverage 0.75 three."""
    image = glfixed_image(backend, _pixel_rect_scene)[::-1]
    clear = CLEAR[:3]
    half = np.rint((2 * 255 + 2 * clear) / 4)
    three = np.rint((3 * 255 + clear) / 4)
    if backend == "legacy":  # Mesa's own (measured): alpha > 0.5 for all samples or none; no mask
        half, three = clear, np.array([255, 255, 255])
    assert np.abs(image[5, 5, :3] - half).max() <= 1
    assert np.abs(image[5, 17, :3] - three).max() <= 1


def test_clears_ignore_the_coverage_operations():
    """glClear writes every sample whatever the multisample operations say."""
    def scene(g):
        _begin(g)
        g.glEnable(g.GL_SAMPLE_COVERAGE)
        g.glSampleCoverage(0.25, False)
        g.glEnable(g.GL_SAMPLE_ALPHA_TO_COVERAGE)
        g.glColor4f(1.0, 1.0, 1.0, 0.1)
        _quad(g, 0, 0, 4, 4, [(1, 1, 1, 0.1)] * 4)
        g.glEnable(g.GL_SCISSOR_TEST)
        g.glScissor(8, 8, 8, 8)
        g.glClearColor(1.0, 1.0, 1.0, 1.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)

    expected = mesa_image(scene)
    assert expected[H - 12, 12].tolist() == [255, 255, 255, 255]
    for backend in ("egl", "cpu", "legacy"):
        assert_images_close(expected, glfixed_image(backend, scene), name=f"coverage-clear-{backend}", **MESA_TOL)


# -- what llvmpipe does without GL_MULTISAMPLE --------------------------------------------------------

def _depth_without_multisample(g):
    """A depth-only quad drawn with GL_MULTISAMPLE disabled, then red behind it."""
    _begin(g)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glDisable(g.GL_MULTISAMPLE)
    g.glColorMask(g.GL_FALSE, g.GL_FALSE, g.GL_FALSE, g.GL_FALSE)
    _quad(g, 4, 4, 20, 20, [(1, 1, 1, 1)] * 4, z=0.5)
    g.glColorMask(g.GL_TRUE, g.GL_TRUE, g.GL_TRUE, g.GL_TRUE)
    g.glEnable(g.GL_MULTISAMPLE)
    _quad(g, 0, 0, W, H, [(1, 0, 0, 1)] * 4, z=0.0)


def test_multisample_disabled_depth_writes_every_sample_on_the_cpu_reference():
    """GL 2.1 section 3.2.1: with GL_MULTISAMPLE disabled a fragment writes every sample."""
    image = glfixed_image("cpu", _depth_without_multisample)[::-1].astype(int)
    assert np.abs(image[10, 10] - CLEAR).max() <= 1 and image[30, 30].tolist() == [255, 0, 0, 255]


@pytest.mark.xfail(strict=True, reason="with GL_MULTISAMPLE disabled on a 4x framebuffer llvmpipe writes a "
                   "fragment's depth and stencil to one sample (measured), where GL and the CPU reference write "
                   "every sample (README, Known limits)")
def test_multisample_disabled_depth_writes_every_sample_on_the_gpu():
    reference = glfixed_image("cpu", _depth_without_multisample)
    assert_images_close(reference, glfixed_image("egl", _depth_without_multisample), name="ms-disabled-depth",
                        atol=2, max_fraction=0.0)
