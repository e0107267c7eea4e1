"""Mesa's own fixed function drawing a benchmark scene: the baseline of ``make bench``.

The scene code is :mod:`glfixed.bench_scenes`, run here on PyOpenGL's ``OpenGL.GL``
and the system libGLU (``OpenGL.GLU``) on the compatibility context of
:mod:`glfixed.contexts.compat`: Mesa's fixed function (llvmpipe's vertex program
generated from the state, as ``ffvertex_prog.c`` builds it), with per-vertex
lighting wherever glfixed lights per fragment.  The same functions set up and
draw glfixed's side, so both sides draw the same picture.
"""

from __future__ import annotations

import ctypes

import numpy as np

from glfixed.bench_scenes import Case, Scene
from glfixed.contexts.compat import create_compat_context


class MesaScene:
    """A benchmark case on Mesa's fixed function; :meth:`frame` draws one frame and reads it back.

    Raises:
        ContextError: no compatibility context (PyOpenGL or Mesa's EGL missing).
    """

    def __init__(self, case: Case, width: int, height: int) -> None:
        from OpenGL import GLU

        self.ctx = create_compat_context(width, height)
        self.GL = self.ctx.GL
        with self.ctx.current():
            self.scene = Scene(self.GL, GLU, case, width, height, per_fragment_shade=None)

    def frame(self, full: bool = False) -> object:
        """Draw one frame and end it in a readback (1x1, or the whole frame when ``full``).

        The context is made current when it is not, and left so: a run of frames pays no
        context switch per frame (glfixed's side makes its own context current the same way).
        """
        self._make_current()
        self.scene.draw()
        return self.scene.read(full)

    def _make_current(self) -> None:
        EGL, ctx = self.ctx.EGL, self.ctx
        current = ctypes.cast(EGL.eglGetCurrentContext(), ctypes.c_void_p).value or 0
        if current != (ctypes.cast(ctx.context, ctypes.c_void_p).value or 0):
            EGL.eglMakeCurrent(ctx.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx.context)

    def renderer(self) -> str:
        return self.ctx.info()["GL_RENDERER"]

    def read_color(self) -> np.ndarray:
        """The last frame, (height, width, 4) uint8, row 0 at the bottom."""
        with self.ctx.current():
            GL = self.GL
            data = GL.glReadPixels(0, 0, self.ctx.width, self.ctx.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        raw = data if isinstance(data, (bytes, bytearray)) else np.ascontiguousarray(data).tobytes()
        return np.frombuffer(raw, dtype=np.uint8).reshape(self.ctx.height, self.ctx.width, 4)

    def close(self) -> None:
        with self.ctx.current():
            self.scene.close()
        self.ctx.release()
