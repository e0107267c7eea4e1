"""glClear(GL_DEPTH_BUFFER_BIT) leaves the stencil buffer alone (GL 2.1 section 4.2.3),
whatever wrote it: a stencil pixel rectangle, a draw through the stencil test, in the same
frame or an earlier one.

The GPU backend clears a packed depth-stencil buffer whole while it knows the stencil
holds 0 (llvmpipe clears the packed buffer at once, where a depth-only clear reads and
writes every pixel); these scenes run on fresh contexts, where that shortcut is in
effect, and compare the stencil indices against Mesa and against the indices by hand.
"""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
import glfixed.gl as G
from pixel_scenes import mesa

W, H = 24, 16
IMAGE = np.arange(1, 13, dtype=np.uint8).reshape(3, 4)  # 4 wide, 3 high, no 0

pytestmark = pytest.mark.needs("legacy", "egl", "cpu")


def _read_stencil(g) -> np.ndarray:
    g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
    raw = g.glReadPixels(0, 0, W, H, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE)
    flat = np.frombuffer(raw, np.uint8) if isinstance(raw, bytes) else np.asarray(raw, np.uint8)
    return flat.reshape(H, W).copy()


def _clear_all(g) -> None:
    g.glViewport(0, 0, W, H)
    g.glClearStencil(0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)


def _pixels(g) -> None:
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glWindowPos2i(3, 2)
    g.glDrawPixels(4, 3, g.GL_STENCIL_INDEX, g.GL_UNSIGNED_BYTE, np.ascontiguousarray(IMAGE))


def _stencil_draw(g) -> None:
    """A quad over x in [10, 20), y in [4, 12) that writes 7 through the stencil test."""
    g.glEnable(g.GL_STENCIL_TEST)
    g.glStencilFunc(g.GL_ALWAYS, 7, 0xFF)
    g.glStencilOp(g.GL_KEEP, g.GL_KEEP, g.GL_REPLACE)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, W, 0, H, -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glRectf(10, 4, 20, 12)
    g.glDisable(g.GL_STENCIL_TEST)


def _depth_clear(g) -> None:
    g.glClearDepth(0.5)
    g.glClear(g.GL_DEPTH_BUFFER_BIT)
    g.glClear(g.GL_DEPTH_BUFFER_BIT | g.GL_COLOR_BUFFER_BIT)


def _expected(pixels: bool, draw: bool) -> np.ndarray:
    stencil = np.zeros((H, W), np.uint8)
    if pixels:
        stencil[2:5, 3:7] = IMAGE
    if draw:
        stencil[4:12, 10:20] = 7
    return stencil


SCENES = {"pixels": (True, False), "stencil test": (False, True), "both": (True, True)}


@pytest.mark.parametrize("between_frames", [False, True], ids=["same frame", "next frame"])
@pytest.mark.parametrize("name", list(SCENES))
def test_depth_clear_keeps_the_stencil(name, between_frames):
    pixels, draw = SCENES[name]

    def write(g):
        _clear_all(g)
        if pixels:
            _pixels(g)
        if draw:
            _stencil_draw(g)

    def scene(g):
        write(g)
        _depth_clear(g)
        return _read_stencil(g)

    expected = _expected(pixels, draw)
    _, from_mesa = mesa(scene, (W, H))
    np.testing.assert_array_equal(from_mesa, expected)
    for backend in ("egl", "legacy", "cpu"):
        ctx = glfixed.create_context(W, H, backend=backend)
        try:
            write(G)
            if between_frames:
                ctx.image()  # ends the frame: the clear comes in the next one
            _depth_clear(G)
            got = _read_stencil(G)
            assert G.glGetError() == G.GL_NO_ERROR
        finally:
            ctx.release()
        bad = np.argwhere(got != expected)
        assert len(bad) == 0, f"{backend}: {len(bad)} indices differ, first at (y, x) {bad[:4].tolist()}"
