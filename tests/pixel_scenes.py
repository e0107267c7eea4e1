"""Running one scene on Mesa's own GL and on glfixed, for the raster and pixel tests.

A scene is a function of a GL namespace ``g`` (``g.glBitmap(...)``), so the very
same code runs on PyOpenGL's ``OpenGL.GL`` against a compatibility context (Mesa's
own glBitmap/glDrawPixels/glCopyPixels: an oracle that shares nothing with
glfixed's unpacking, conversion or placement) and on ``glfixed.gl`` with any
glfixed backend.  Scenes start with ``g.glViewport`` (a surfaceless compatibility
context starts with an empty viewport).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from glfixed.contexts.compat import create_compat_context  # before OpenGL.GL

Scene = Callable[[object], object]


def mesa(scene: Scene, size: tuple[int, int]) -> tuple[np.ndarray, object]:
    """(image, the scene's return value) from PyOpenGL on Mesa's compatibility
    context; image (H, W, 4) uint8, row 0 at the top."""
    w, h = size
    ctx = create_compat_context(w, h)
    try:
        with ctx.current():
            GL = ctx.GL
            result = scene(GL)
            GL.glFinish()
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            raw = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            image = np.frombuffer(bytes(raw), np.uint8).reshape(h, w, 4)[::-1].copy()
    finally:
        ctx.release()
    return image, result


def glfixed_run(contexts, backend: str, scene: Scene, size: tuple[int, int]) -> tuple[np.ndarray, object]:
    """(image, the scene's return value) from glfixed on ``backend`` (a pooled context,
    reset to GL's defaults first)."""
    import glfixed.gl as g

    ctx = contexts.get(backend, *size)
    ctx.make_current()
    ctx.reset_state()
    result = scene(g)
    return ctx.image(), result
