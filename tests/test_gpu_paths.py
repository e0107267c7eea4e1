"""The GPU backend's upload and readback paths give the pictures and pixels the plain
paths give: uniform blocks found by content and recycled, streamed vertex buffers,
reads of a rectangle, glReadPixels without copies.  Expected values come from the
equations (an unlit colour is the colour) or from the whole-buffer read."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.backends.gpu import GpuBackend
from glfixed.constants import *  # noqa: F403
from glfixed.frame import Clear, Frame
from glfixed.gl import glReadPixels, glPixelStorei

from test_gpu_backend import H, W, centre, expect, light, material, quad, render, state

moderngl = pytest.importorskip("moderngl")
pytestmark = pytest.mark.needs("egl")


@pytest.fixture(scope="module")
def ctx():
    c = moderngl.create_context(standalone=True, backend="egl")
    yield c
    c.release()


def test_recycled_uniform_blocks_keep_their_own_colours(ctx):
    backend = GpuBackend(ctx, W, H)
    backend.block_cache_size = 2  # every third new block recycles the oldest buffer
    try:
        lit = light(0, position=(0, 0, 1, 0), specular=(0, 0, 0, 1))
        states = [state(lights=(lit,), front_material=material(diffuse=(0.1 * k, 0.5, 1 - 0.1 * k, 1)))
                  for k in range(6)]
        for _ in range(2):  # the second pass finds some blocks recycled away, some kept
            for k, st in enumerate(states):
                # ambient 0.2 x 0.2 from the light model, diffuse d x 1 (n.L = 1)
                expect(centre(render(backend, quad(st))), (0.04 + 0.1 * k, 0.54, 0.04 + 1 - 0.1 * k, 1))
        assert len(backend._blocks) == 2
        # several states in one frame, more than the cache holds: each draw keeps its block
        draws = [quad(st, modelview=_strip(-0.75 + 0.3 * k, 0.15)) for k, st in enumerate(states)]
        img = render(backend, *draws)
        for k in range(6):
            col = int((0.25 + 0.3 * k) / 2 * W)  # a pixel inside strip k
            expect(img[H // 2, col], (0.04 + 0.1 * k, 0.54, 0.04 + 1 - 0.1 * k, 1))
    finally:
        backend.release()


def _strip(x: float, half_width: float) -> np.ndarray:
    """A modelview that squeezes the window-filling quad into a strip around x."""
    m = np.diag([half_width, 1.0, 1.0, 1.0])
    m[0, 3] = x
    return m


def test_streamed_vertex_data_of_every_size(ctx):
    backend = GpuBackend(ctx, W, H)
    try:
        st = state(lighting=False)
        small = quad(st, color=(0.2, 0.4, 0.6, 1))
        # a big uncached draw: the quad's two triangles repeated, so the stream grows
        big = quad(st, color=(0.8, 0.6, 0.4, 1))
        big.position = np.tile(big.position, (5000, 1))
        big.normal, big.color, big.texcoord = (np.tile(a, (5000, 1)) for a in (big.normal, big.color, big.texcoord))
        big.indices = (np.arange(5000, dtype=np.uint32)[:, None] * 4 + big.indices[None, :]).reshape(-1)
        for draw, colour in ((small, (0.2, 0.4, 0.6, 1)), (big, (0.8, 0.6, 0.4, 1)), (small, (0.2, 0.4, 0.6, 1))):
            expect(centre(render(backend, draw)), colour)
        # two uncached draws in one frame: the second must not overwrite the first's data
        left = quad(st, color=(1, 0, 0, 1), modelview=_strip(-0.5, 0.5))
        right = quad(st, color=(0, 0, 1, 1), modelview=_strip(0.5, 0.5))
        img = render(backend, left, right)
        expect(img[H // 2, W // 4], (1, 0, 0, 1))
        expect(img[H // 2, 3 * W // 4], (0, 0, 1, 1))
    finally:
        backend.release()


def test_a_region_reads_what_the_whole_buffer_holds(ctx):
    backend = GpuBackend(ctx, W, H)
    try:
        st = state(lighting=False)
        frame = Frame(W, H, [Clear((0.1, 0.2, 0.3, 0.4), 1.0),
                             quad(st, color=(0.9, 0.5, 0.1, 1), modelview=np.diag([0.5, 0.25, 1, 1]))])
        backend.execute(frame)
        whole = backend.read_color()
        for region in ((0, 0, W, H), (3, 5, 7, 2), (W // 2, H // 2, 1, 1), (0, H - 1, W, 1)):
            x, y, w, h = region
            np.testing.assert_array_equal(backend.read_color(region=region), whole[y:y + h, x:x + w])
            assert backend.read_color_bytes(region) == whole[y:y + h, x:x + w].tobytes()
        assert backend.read_color(region=region).flags.writeable
    finally:
        backend.release()


@pytest.mark.parametrize("backend_name", ["egl", "cpu"])
def test_glreadpixels_fast_path_matches_the_general_one(backend_name):
    context = glfixed.create_context(10, 6, backend=backend_name)
    try:
        from glfixed.gl import glClear, glClearColor, glColor3f, glBegin, glEnd, glVertex2f

        glClearColor(0.25, 0.5, 0.75, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glColor3f(1.0, 0.0, 0.5)
        glBegin(GL_TRIANGLES)
        for x, y in ((-1, -1), (1, -1), (-1, 1)):
            glVertex2f(x, y)
        glEnd()
        whole = context.read_color()
        rgba = glReadPixels(2, 1, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE)  # the fast path: GL's bytes
        assert isinstance(rgba, bytes) and rgba == whole[1:4, 2:7].tobytes()
        bgra = np.frombuffer(glReadPixels(2, 1, 5, 3, GL_BGRA, GL_UNSIGNED_BYTE), np.uint8).reshape(3, 5, 4)
        np.testing.assert_array_equal(bgra[..., [2, 1, 0, 3]], whole[1:4, 2:7])
        # a rectangle reaching outside reads 0 there (the general path)
        outside = np.frombuffer(glReadPixels(8, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(4, 4, 4)
        np.testing.assert_array_equal(outside[:2, :2], whole[4:6, 8:10])
        assert not outside[2:].any() and not outside[:, 2:].any()
        # PyOpenGL's glReadPixels packs rows tightly whatever GL_PACK_ALIGNMENT says (it
        # sets it to 1 first), and so does glfixed's, fast path included
        glPixelStorei(GL_PACK_ALIGNMENT, 8)
        packed = glReadPixels(0, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE)
        assert packed == whole[0:2, :3].tobytes()
    finally:
        context.release()


def test_a_context_without_alpha_reads_alpha_1_on_the_fast_path():
    context = glfixed.create_context(4, 4, backend="egl", alpha=False)
    try:
        from glfixed.gl import glClear, glClearColor

        glClearColor(0.5, 0.5, 0.5, 0.25)
        glClear(GL_COLOR_BUFFER_BIT)
        pixels = np.frombuffer(glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(4, 4, 4)
        assert (pixels[..., 3] == 255).all() and (pixels[..., 0] == 128).all()
    finally:
        context.release()


def test_image_is_the_read_turned_over():
    context = glfixed.create_context(6, 4, backend="egl")
    try:
        from glfixed.gl import glBegin, glClear, glColor3f, glEnd, glVertex2f

        glClear(GL_COLOR_BUFFER_BIT)
        glColor3f(1.0, 1.0, 1.0)
        glBegin(GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 0), (-1, 0)):  # the bottom half
            glVertex2f(x, y)
        glEnd()
        image = context.image()
        np.testing.assert_array_equal(image, context.read_color()[::-1])
        assert image[-1, 0, 0] == 255 and image[0, 0, 0] == 0 and image.flags.c_contiguous
    finally:
        context.release()

