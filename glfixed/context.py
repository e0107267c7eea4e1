"""A glfixed context: one state tracker bound to one backend and its framebuffer."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from glfixed.backends.base import Backend
from glfixed.frame import Frame
from glfixed.gl import _current
from glfixed.tracker.state import Tracker

#: backend names create_context accepts
BACKENDS = ("auto", "egl", "osmesa", "cpu", "legacy")


class Context:
    """State tracker + backend.  GL commands act on the current one."""

    def __init__(self, backend: Backend, backend_name: str, width: int, height: int, alpha: bool = True) -> None:
        self.backend = backend
        self.backend_name = backend_name
        self.width, self.height = width, height
        #: the framebuffer has an alpha channel; without one GL reads alpha as 1
        #: (a GLUT window opened without GLUT_ALPHA)
        self.alpha = alpha
        self.tracker = Tracker(width, height)

    def reset_state(self) -> None:
        """Forget all GL state (back to GL's defaults); pending draws are dropped."""
        self.tracker = Tracker(self.width, self.height)

    def make_current(self) -> None:
        _current.make_current(self)

    def flush(self) -> None:
        """Hand the commands recorded since the last flush to the backend."""
        commands = self.tracker.take_commands()
        deleted = self.tracker.textures.take_deleted()
        if commands or deleted:
            self.backend.execute(Frame(self.width, self.height, commands, deleted_textures=deleted))

    def finish(self) -> None:
        """Hand over the pending commands and wait until they have all completed (glFinish)."""
        self.flush()
        self.backend.finish()

    def read_color(self) -> np.ndarray:
        """The colour buffer, (height, width, 4) uint8, row 0 at the bottom (GL order)."""
        self.flush()
        color = self.backend.read_color()
        if not self.alpha:
            color[..., 3] = 255
        return color

    def read_depth(self) -> np.ndarray:
        """The depth buffer, (height, width) float32, row 0 at the bottom."""
        self.flush()
        return self.backend.read_depth()

    def image(self) -> np.ndarray:
        """The colour buffer as an image: (height, width, 4) uint8, row 0 at the top."""
        return np.ascontiguousarray(self.read_color()[::-1])

    def save(self, path: str | Path) -> Path:
        """Write the colour buffer to a PNG (or any format Pillow knows by the suffix), atomically."""
        from glfixed.image import save_image

        return save_image(self.image(), path, "RGBA")

    def resize(self, width: int, height: int) -> None:
        self.flush()
        self.width, self.height = width, height
        self.backend.resize(width, height)

    def info(self) -> dict[str, str]:
        return self.backend.info()

    def release(self) -> None:
        self.tracker.take_commands()
        self.backend.release()
        if _current._current is self:
            _current.make_current(None)

    def __enter__(self) -> Context:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def create_backend(width: int, height: int, backend: str = "auto") -> tuple[Backend, str]:
    """Make the backend called ``backend`` (see :data:`BACKENDS`) and its framebuffer.

    Raises ValueError, before allocating anything, for a size beyond GL_MAX_VIEWPORT_DIMS.
    """
    from glfixed.tracker.defaults import MAX_VIEWPORT_DIMS

    if not 0 < int(width) <= MAX_VIEWPORT_DIMS[0] or not 0 < int(height) <= MAX_VIEWPORT_DIMS[1]:
        raise ValueError(f"framebuffer size {width}x{height} is outside 1..{MAX_VIEWPORT_DIMS[0]} x "
                         f"1..{MAX_VIEWPORT_DIMS[1]} (GL_MAX_VIEWPORT_DIMS)")
    if backend == "cpu":
        from glfixed.backends.cpu import CpuBackend

        return CpuBackend(width, height), "cpu"
    if backend == "legacy":
        from glfixed.backends.legacy import LegacyBackend

        return LegacyBackend(width, height), "legacy"
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}: choose one of {', '.join(BACKENDS)}")
    from glfixed.backends.gpu import GpuBackend
    from glfixed.contexts.headless import create_headless

    ctx, platform = create_headless(backend)
    return GpuBackend(ctx, width, height, owns_context=True), platform


def create_context(width: int, height: int, backend: str = "auto", alpha: bool = True) -> Context:
    """Create a context with a ``width`` x ``height`` framebuffer and make it current.

    ``backend``: ``"auto"`` (EGL, else OSMesa), ``"egl"``, ``"osmesa"`` (GPU
    shaders on Mesa), ``"cpu"`` (the numpy reference renderer, no GL needed) or
    ``"legacy"`` (Mesa's own fixed function through PyOpenGL, for comparisons).
    ``alpha=False``: the framebuffer has no alpha channel, so alpha reads as 1.
    """
    if width <= 0 or height <= 0:
        raise ValueError(f"framebuffer size must be positive, got {width}x{height}")
    impl, name = create_backend(width, height, backend)
    context = Context(impl, name, width, height, alpha=alpha)
    context.make_current()
    return context
