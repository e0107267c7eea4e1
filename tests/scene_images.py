"""Images of a scene corpus (tests/texture_scenes.py, tests/multitexture_scenes.py) on each
backend, and the same scene's GL calls issued directly on Mesa.

A corpus scene is ``scene(g)``: ``g`` holds the GL/GLU names, glfixed's
(``glfixed_namespace()``) or PyOpenGL's (``pyopengl_namespace()``), so one function draws on
glfixed and on a Mesa compatibility context where Mesa, not glfixed's tracker, keeps the state.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from functools import partial

import glfixed.contexts.compat  # noqa: F401  (before anything imports OpenGL.GL)
import oracles

import numpy as np

import glfixed
from glfixed.errors import ContextError


class SceneImages:
    """One ``size`` x ``size`` context per backend, images cached per (backend, key)."""

    def __init__(self, size: int, cases: Mapping, namespace) -> None:
        self.size = size
        self.cases = cases
        self.g = namespace
        self.contexts: dict[str, glfixed.Context] = {}
        self.failures: dict[str, str] = {}
        self.images: dict[tuple[str, str], np.ndarray] = {}

    def context(self, backend: str) -> glfixed.Context:
        if backend in self.failures:
            oracles.unavailable(backend, self.failures[backend])
        if backend not in self.contexts:
            try:
                self.contexts[backend] = glfixed.create_context(self.size, self.size, backend=backend)
            except (ContextError, ImportError) as error:
                self.failures[backend] = str(error)
                oracles.unavailable(backend, str(error))
        return self.contexts[backend]

    def draw(self, backend: str, key: str, draw_fn: Callable[[], object]) -> np.ndarray:
        """``draw_fn()`` (glfixed.gl calls) on ``backend`` from GL's defaults; (H, W, 4), row 0 at the bottom."""
        if (backend, key) not in self.images:
            ctx = self.context(backend)
            ctx.make_current()
            ctx.reset_state()
            draw_fn()
            error = glfixed.gl.glGetError()
            assert error == glfixed.gl.GL_NO_ERROR, f"{key} on {backend}: GL error {error:#x}"
            self.images[backend, key] = ctx.read_color()
        return self.images[backend, key]

    def scene(self, backend: str, name: str) -> np.ndarray:
        return self.draw(backend, name, partial(self.cases[name].scene, self.g))

    def release(self) -> None:
        for ctx in self.contexts.values():
            ctx.release()
        self.contexts.clear()
        glfixed.gl._current.make_current(None)


def on_fresh_mesa(scene: Callable, size: int, namespace) -> np.ndarray:
    """``scene(namespace)`` as real GL calls on a fresh Mesa compatibility context, which
    must record no error; (H, W, 4), row 0 at the bottom."""
    from glfixed.contexts.compat import create_compat_context

    oracle = create_compat_context(size, size)
    try:
        with oracle.current():
            scene(namespace)
            namespace.glFinish()
            error = namespace.glGetError()
            assert error == 0, f"Mesa recorded GL error {error:#x}"
            raw = namespace.glReadPixels(0, 0, size, size, namespace.GL_RGBA, namespace.GL_UNSIGNED_BYTE)
            data = bytes(raw) if isinstance(raw, (bytes, bytearray)) else np.ascontiguousarray(raw).tobytes()
            return np.frombuffer(data, np.uint8).reshape(size, size, 4).copy()
    finally:
        oracle.release()
