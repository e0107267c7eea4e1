"""glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL) (GL 2.1 sections 3.6.4,
4.3.1, 4.3.3) on every backend.

The scenes read the stencil buffer back (glReadPixels(GL_STENCIL_INDEX), pixel transfer at
its defaults), so the comparisons are of indices, exactly:

* against Mesa: the same scene on PyOpenGL + Mesa's compatibility context, and on glfixed's
  GPU, legacy and CPU backends (zooms chosen so that no pixel centre falls on the edge
  between two zoomed pixels, which either side may take);
* by hand: GL_INDEX_SHIFT/OFFSET and GL_MAP_STENCIL, which Mesa 22.3.6 ignores for these
  two commands (measured below), and a multisampled framebuffer, where Mesa writes one
  sample of each pixel (measured below), computed from the equations and compared with the
  GPU and CPU backends;
* GL's error rules.
"""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
import glfixed.gl as G
from glfixed.testing import assert_images_close
from pixel_scenes import glfixed_run, mesa

SIZE = (40, 32)
W, H = SIZE
RNG = np.random.default_rng(29)
IMAGE = RNG.integers(0, 256, (5, 4), dtype=np.uint8)  # 4 wide, 5 high, row 0 at the bottom

pytestmark = pytest.mark.needs("legacy", "egl", "cpu")


def _read_stencil(g) -> np.ndarray:
    """The stencil buffer, (H, W), row 0 at the bottom, read with the transfer at its defaults."""
    for pname in (g.GL_INDEX_SHIFT, g.GL_INDEX_OFFSET, g.GL_MAP_STENCIL):
        g.glPixelTransferi(pname, 0)
    g.glDisable(g.GL_SCISSOR_TEST)
    g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
    raw = g.glReadPixels(0, 0, W, H, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE)
    flat = np.frombuffer(raw, np.uint8) if isinstance(raw, bytes) else np.asarray(raw, np.uint8)
    return flat.reshape(H, W).copy()


def _begin(g, clear: int = 0x5A) -> None:
    g.glViewport(0, 0, W, H)
    g.glClearStencil(clear)
    g.glClearColor(0.0, 0.0, 0.0, 0.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)


def _draw(g, x: int, y: int, image: np.ndarray = IMAGE, type_=None) -> None:
    g.glWindowPos2i(x, y)
    g.glDrawPixels(image.shape[1], image.shape[0], g.GL_STENCIL_INDEX,
                   type_ if type_ is not None else g.GL_UNSIGNED_BYTE, np.ascontiguousarray(image))


# -- scenes Mesa draws as GL says (no index transfer, one sample per pixel) ---------------------

def _plain(g):
    _begin(g)
    _draw(g, 3, 4)


def _types(g):
    _begin(g)
    for k, (type_, values) in enumerate((
            (g.GL_BYTE, np.array([[-1, 5, 127, -128]], np.int8)),
            (g.GL_UNSIGNED_SHORT, np.array([[257, 65535, 7, 300]], np.uint16)),
            (g.GL_SHORT, np.array([[-2, 700, 255, -300]], np.int16)),
            (g.GL_UNSIGNED_INT, np.array([[4294967295, 256, 511, 9]], np.uint32)),
            (g.GL_INT, np.array([[70000, -1, 1023, -256]], np.int32)),
            (g.GL_FLOAT, np.array([[2.7, 300.2, -1.5, 0.99]], np.float32)))):
        _draw(g, 2, 2 + 2 * k, values, type_)


def _unpack(g):
    _begin(g)
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 7)
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 2)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 1)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 4)
    g.glWindowPos2i(5, 6)
    g.glDrawPixels(4, 3, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE, UNPACKED)
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 0)
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 0)
    g.glPixelStorei(g.GL_UNPACK_SWAP_BYTES, 1)
    _draw(g, 20, 6, np.array([[0x0102, 0x03FF, 0x7F00, 0x0080]], np.uint16), g.GL_UNSIGNED_SHORT)
    g.glPixelStorei(g.GL_UNPACK_SWAP_BYTES, 0)


UNPACKED = np.random.default_rng(3).integers(0, 256, 64, dtype=np.uint8)  # 4 of 7 per 8-byte row


def _writemask_scissor(g):
    """The front writemask applies (the back one does not, even mirrored), the scissor box
    clips, and the stencil test, the depth test and the colour mask do not matter."""
    _begin(g)
    g.glStencilMaskSeparate(g.GL_FRONT, 0x3C)
    g.glStencilMaskSeparate(g.GL_BACK, 0xC3)
    _draw(g, 2, 2)
    g.glPixelZoom(-1.0, 1.0)
    _draw(g, 14, 2)  # mirrored: a back-facing quad on the GPU
    g.glPixelZoom(1.0, 1.0)
    g.glStencilMask(0xFF)
    g.glEnable(g.GL_SCISSOR_TEST)
    g.glScissor(17, 9, 3, 3)
    _draw(g, 16, 8)
    g.glDisable(g.GL_SCISSOR_TEST)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glStencilFunc(g.GL_NEVER, 0, 0xFF)
    g.glStencilOp(g.GL_ZERO, g.GL_ZERO, g.GL_ZERO)
    g.glClearDepth(0.0)
    g.glClear(g.GL_DEPTH_BUFFER_BIT)
    g.glClearDepth(1.0)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glColorMask(g.GL_FALSE, g.GL_FALSE, g.GL_FALSE, g.GL_FALSE)
    _draw(g, 24, 18)


def _zooms(g):
    _begin(g)
    g.glPixelZoom(2.0, 3.0)
    _draw(g, 1, 1)
    g.glPixelZoom(1.7, 1.0)
    _draw(g, 12, 1)
    g.glPixelZoom(-1.7, 2.0)
    _draw(g, 33, 12)
    g.glPixelZoom(0.6, -1.0)
    _draw(g, 4, 30)


def _copies(g):
    _begin(g, clear=0x11)
    _draw(g, 2, 2)
    g.glWindowPos2i(12, 3)
    g.glCopyPixels(2, 2, 4, 5, g.GL_STENCIL)  # a copy
    g.glWindowPos2i(3, 4)
    g.glCopyPixels(2, 2, 4, 5, g.GL_STENCIL)  # overlapping its source
    g.glStencilMask(0x0F)
    g.glEnable(g.GL_SCISSOR_TEST)
    g.glScissor(19, 2, 3, 20)
    g.glWindowPos2i(18, 2)
    g.glCopyPixels(12, 3, 4, 5, g.GL_STENCIL)  # through the mask and the scissor box
    g.glDisable(g.GL_SCISSOR_TEST)
    g.glStencilMask(0xFF)
    g.glPixelZoom(2.0, 2.0)
    g.glWindowPos2i(26, 12)
    g.glCopyPixels(12, 3, 4, 5, g.GL_STENCIL)


MESA_SCENES = {"plain": _plain, "types": _types, "unpack": _unpack, "writemask-scissor": _writemask_scissor,
               "zooms": _zooms, "copies": _copies}


def _run(contexts, backend, scene):
    def with_read(g):
        scene(g)
        return _read_stencil(g)

    return glfixed_run(contexts, backend, with_read, SIZE)[1]


@pytest.mark.parametrize("name", list(MESA_SCENES))
def test_stencil_rectangles_match_mesa(contexts, name):
    scene = MESA_SCENES[name]
    _, expected = mesa(lambda g: (scene(g), _read_stencil(g))[1], SIZE)
    assert len(np.unique(expected)) > 2, "the scene wrote nothing"
    for backend in ("egl", "legacy", "cpu"):
        got = _run(contexts, backend, scene)
        assert G.glGetError() == G.GL_NO_ERROR
        bad = np.argwhere(got != expected)
        assert len(bad) == 0, f"{backend}: {len(bad)} indices differ, first at (y, x) {bad[:4].tolist()}"


def test_stencil_rectangles_by_hand(contexts):
    """Where the indices land and what they become, from GL's rules: zoomed column n covers
    the pixels whose centres lie in [x + zoom n, x + zoom (n+1)); indices are masked to the
    buffer's 8 bits (floats truncated, as Mesa does) and written through the front writemask."""
    def scene(g):
        _begin(g)
        g.glStencilMask(0xF0)
        g.glPixelZoom(1.7, 2.0)
        _draw(g, 3, 5, IMAGE)
        g.glStencilMask(0xFF)
        g.glPixelZoom(1.0, 1.0)
        _draw(g, 30, 1, np.array([[-1.5, 2.7, 300.2, 511.0]], np.float32), g.GL_FLOAT)

    expected = np.full((H, W), 0x5A, np.uint8)
    for y in range(H):
        for x in range(W):
            col, row = int(np.floor((x + 0.5 - 3) / 1.7)), int(np.floor((y + 0.5 - 5) / 2.0))
            if 0 <= col < 4 and 0 <= row < 5:
                expected[y, x] = (0x5A & 0x0F) | (int(IMAGE[row, col]) & 0xF0)
    expected[1, 30:34] = [255, 2, 300 & 255, 511 & 255]
    for backend in ("egl", "legacy", "cpu"):
        got = _run(contexts, backend, scene)
        np.testing.assert_array_equal(got, expected, err_msg=backend)


# -- the index transfer: GL applies it, Mesa 22.3.6 does not ------------------------------------

S_TO_S = (np.arange(16) * 7 + 1) % 256


def _transfer(g):
    g.glPixelTransferi(g.GL_INDEX_SHIFT, 1)
    g.glPixelTransferi(g.GL_INDEX_OFFSET, 3)


def _transfer_draws(g):
    _begin(g)
    _transfer(g)
    _draw(g, 2, 2)
    g.glPixelTransferi(g.GL_INDEX_SHIFT, -2)
    g.glPixelTransferi(g.GL_INDEX_OFFSET, -1)
    _draw(g, 10, 2)
    g.glPixelTransferi(g.GL_INDEX_SHIFT, 0)
    g.glPixelTransferi(g.GL_INDEX_OFFSET, 2)
    g.glPixelMapuiv(g.GL_PIXEL_MAP_S_TO_S, 16, S_TO_S.astype(np.uint32))
    g.glPixelTransferi(g.GL_MAP_STENCIL, g.GL_TRUE)
    _draw(g, 18, 2)
    g.glPixelTransferi(g.GL_MAP_STENCIL, g.GL_FALSE)
    g.glPixelTransferi(g.GL_INDEX_OFFSET, 0)
    _draw(g, 26, 2)
    _transfer(g)
    g.glWindowPos2i(26, 12)
    g.glCopyPixels(26, 2, 4, 5, g.GL_STENCIL)


def _transfer_expected() -> np.ndarray:
    v = IMAGE.astype(np.int64)
    expected = np.full((H, W), 0x5A, np.int64)
    expected[2:7, 2:6] = (v << 1) + 3
    expected[2:7, 10:14] = (v >> 2) - 1
    expected[2:7, 18:22] = S_TO_S[(v + 2) & 15]
    expected[2:7, 26:30] = v
    expected[12:17, 26:30] = (v << 1) + 3
    return (expected & 0xFF).astype(np.uint8)


def test_stencil_index_transfer_by_hand(contexts):
    """GL_INDEX_SHIFT (left for positive, right with sign extension for negative),
    GL_INDEX_OFFSET and GL_MAP_STENCIL (the index masked to the table's size), then the mask
    to 8 bits, for glDrawPixels and glCopyPixels alike; the legacy replay hands Mesa the
    indices glfixed transferred, so its draws agree too (its copies do not: Mesa's own)."""
    expected = _transfer_expected()
    for backend in ("egl", "cpu"):
        np.testing.assert_array_equal(_run(contexts, backend, _transfer_draws), expected, err_msg=backend)
    legacy = _run(contexts, "legacy", _transfer_draws)
    np.testing.assert_array_equal(legacy[:10], expected[:10])


def test_mesa_ignores_the_stencil_index_transfer():
    """Measured, Mesa 22.3.6: glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL)
    write the indices untransferred (glReadPixels does apply the transfer); README lists it."""
    _, got = mesa(lambda g: (_transfer_draws(g), _read_stencil(g))[1], SIZE)
    v = IMAGE
    for x in (2, 10, 18, 26):
        np.testing.assert_array_equal(got[2:7, x:x + 4], v)
    np.testing.assert_array_equal(got[12:17, 26:30], v)


# -- multisampled framebuffers --------------------------------------------------------------------

def _multisample_scene(g, copy: bool = True):
    """Stencil indices at a fractional zoom, a copy of them, then a quad of colour where
    the stencil holds 9."""
    g.glViewport(0, 0, 24, 16)
    g.glClearStencil(0)
    g.glClearColor(0.0, 0.0, 0.0, 0.0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glPixelZoom(1.7, 1.0)
    g.glWindowPos2i(2, 2)
    g.glDrawPixels(3, 3, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE, np.array([9, 9, 4, 9, 4, 9, 4, 9, 9], np.uint8))
    g.glPixelZoom(1.0, 1.0)
    if copy:
        g.glWindowPos2i(12, 8)
        g.glCopyPixels(2, 2, 6, 3, g.GL_STENCIL)
    g.glEnable(g.GL_STENCIL_TEST)
    g.glStencilFunc(g.GL_EQUAL, 9, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_KEEP)
    g.glColor4f(1.0, 1.0, 1.0, 1.0)
    g.glRectf(-1.0, -1.0, 1.0, 1.0)


def _multisample_expected(copy: bool = True) -> np.ndarray:
    """255 where the stencil holds 9 at every sample: the pixels whose centres the zoomed
    image's 9s cover, and their copy; row 0 at the bottom."""
    image = np.array([9, 9, 4, 9, 4, 9, 4, 9, 9]).reshape(3, 3)
    stencil = np.zeros((16, 24), np.int64)
    for y in range(16):
        for x in range(24):
            col = int(np.floor((x + 0.5 - 2) / 1.7))
            if 0 <= col < 3 and 2 <= y < 5:
                stencil[y, x] = image[y - 2, col]
    if copy:
        stencil[8:11, 12:18] = stencil[2:5, 2:8]
    return np.where(stencil == 9, 255, 0).astype(np.uint8)


@pytest.mark.parametrize("backend", ["egl", "cpu"])
def test_multisampled_stencil_rectangles_write_every_sample(backend):
    """GL: a pixel rectangle's fragment writes every sample of its pixel (the README's pixel
    rectangles on 4x framebuffers); the GPU and CPU backends by hand."""
    ctx = glfixed.create_context(24, 16, backend=backend, samples=4)
    try:
        _multisample_scene(G)
        assert G.glGetError() == G.GL_NO_ERROR
        red = ctx.image()[::-1, :, 0]
    finally:
        ctx.release()
    np.testing.assert_array_equal(red, _multisample_expected())


def test_mesa_writes_one_sample_of_multisampled_stencil_rectangles():
    """Measured, Mesa 22.3.6: on a 4x framebuffer glDrawPixels(GL_STENCIL_INDEX) writes one
    sample of each pixel (a quarter of the colour shows; glCopyPixels from a multisampled
    framebuffer object is GL_INVALID_OPERATION there); the legacy replay shows it, README
    lists it."""
    ctx = glfixed.create_context(24, 16, backend="legacy", samples=4)
    try:
        _multisample_scene(G, copy=False)
        red = ctx.image()[::-1, :, 0]
    finally:
        ctx.release()
    expected = _multisample_expected(copy=False)
    np.testing.assert_array_equal(red[expected == 0], 0)
    assert set(np.unique(red[expected == 255]).tolist()) == {64}


def test_multisampled_colour_rectangles_cover_whole_pixels():
    """On a 4x framebuffer a colour rectangle at a fractional zoom covers every sample of
    the pixels whose centres it covers, as Mesa draws it (x from 2 to 5.6: pixel 5's centre is
    inside, two of its samples are not)."""
    def scene(g):
        g.glViewport(0, 0, 12, 8)
        g.glClearColor(0.0, 0.0, 0.0, 0.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelZoom(1.2, 1.0)
        g.glWindowPos2i(2, 2)
        g.glDrawPixels(3, 3, g.GL_RGBA, g.GL_UNSIGNED_BYTE, np.full(36, 255, np.uint8))

    images = {}
    for backend in ("egl", "cpu", "legacy"):
        ctx = glfixed.create_context(12, 8, backend=backend, samples=4)
        try:
            scene(G)
            images[backend] = ctx.image()
        finally:
            ctx.release()
    expected = np.zeros((8, 12, 4), np.uint8)
    expected[8 - 5:8 - 2, 2:6] = 255
    for backend, image in images.items():
        assert_images_close(expected, image, name=f"ms-colour-rect-{backend}", atol=1, max_fraction=0.0)


# -- GL_BITMAP indices, errors ---------------------------------------------------------------------

@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
def test_bitmap_stencil_indices_by_hand(contexts, backend):
    """GL_BITMAP with GL_STENCIL_INDEX: each bit is an index 0 or 1 (then shifted and offset).
    Mesa 22.3.6 draws none (it reports an unsupported format and loops), so by hand only."""
    def scene(g):
        _begin(g, clear=0)
        g.glPixelTransferi(g.GL_INDEX_OFFSET, 4)
        g.glWindowPos2i(3, 3)
        g.glDrawPixels(9, 2, g.GL_STENCIL_INDEX, g.GL_BITMAP, bytes([0b10110001, 0b10000000, 0b01000000, 0]))

    got = _run(contexts, backend, scene)
    expected = np.zeros((H, W), np.uint8)
    expected[3, 3:12] = np.array([1, 0, 1, 1, 0, 0, 0, 1, 1]) + 4
    expected[4, 3:12] = np.array([0, 1, 0, 0, 0, 0, 0, 0, 0]) + 4
    np.testing.assert_array_equal(got, expected)


def test_stencil_rectangles_need_a_stencil_buffer():
    ctx = glfixed.create_context(8, 8, backend="cpu", stencil=False)
    try:
        G.glDrawPixels(1, 1, G.GL_STENCIL_INDEX, G.GL_UNSIGNED_BYTE, bytes(4))
        assert G.glGetError() == G.GL_INVALID_OPERATION
        G.glCopyPixels(0, 0, 1, 1, G.GL_STENCIL)
        assert G.glGetError() == G.GL_INVALID_OPERATION
        assert ctx.tracker.take_commands() == []
    finally:
        ctx.release()
    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        G.glDrawPixels(1, 1, G.GL_STENCIL_INDEX, G.GL_UNSIGNED_BYTE, bytes(4))
        G.glCopyPixels(0, 0, 1, 1, G.GL_STENCIL)
        assert G.glGetError() == G.GL_NO_ERROR
        assert [type(c).__name__ for c in ctx.tracker.take_commands()] == ["PixelRect", "CopyPixels"]
    finally:
        ctx.release()
