"""A glfixed context: one state tracker bound to one backend and its framebuffer."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from glfixed.backends.base import Backend
from glfixed.frame import Frame, FramebufferConfig
from glfixed.gl import _current
from glfixed.tracker.state import Tracker

#: backend names create_context accepts
BACKENDS = ("auto", "egl", "osmesa", "cpu", "legacy")
#: glBegin/glEnd vertices after which a context hands its commands to a GPU backend
#: while the program goes on making more (see :attr:`Context.submit_vertices`)
SUBMIT_VERTICES = 512


class Context:
    """State tracker + backend.  GL commands act on the current one."""

    def __init__(self, backend: Backend, backend_name: str, width: int, height: int, alpha: bool = True,
                 config: FramebufferConfig | None = None) -> None:
        self.backend = backend
        self.backend_name = backend_name
        self.width, self.height = width, height
        #: the buffers the framebuffer has (``alpha`` is its alpha channel's, used when no config is given)
        self.config = config if config is not None else FramebufferConfig(alpha=alpha)
        #: the framebuffer has an alpha channel; without one GL reads alpha as 1
        #: (a GLUT window opened without GLUT_ALPHA)
        self.alpha = self.config.alpha
        self.tracker = self._new_tracker()
        # a backend that runs on the calling thread gains nothing from early submission
        self._submit_vertices = SUBMIT_VERTICES if getattr(backend, "asynchronous", False) else None
        #: after this many glBegin/glEnd vertices glEnd submits the commands recorded so
        #: far (:meth:`submit`), so that the GPU draws them while Python computes the next
        #: ones; None: only flushes, finishes and reads hand commands over
        self.submit_vertices: int | None = self._submit_vertices

    @property
    def accum(self) -> bool:
        """The framebuffer has an accumulation buffer (float32 RGBA; glAccum needs one)."""
        return self.config.accum

    def _new_tracker(self) -> Tracker:
        from glfixed.backends.cpu.feedback import FeedbackStage

        tracker = Tracker(self.width, self.height, self.config)
        # GL_SELECT and GL_FEEDBACK run the CPU reference's primitive stage, whatever draws
        tracker.render_modes.stage = FeedbackStage()
        return tracker

    def reset_state(self) -> None:
        """Forget all GL state (back to GL's defaults); pending draws are dropped."""
        self.tracker = self._new_tracker()

    def make_current(self) -> None:
        _current.make_current(self)

    def flush(self) -> None:
        """Hand the commands recorded since the last flush to the backend."""
        commands = self.tracker.take_commands()
        deleted = self.tracker.textures.take_deleted()
        if commands or deleted:
            self.backend.execute(Frame(self.width, self.height, commands, deleted_textures=deleted))

    def submit(self) -> None:
        """Hand the pending commands to the backend and have it start on them now,
        without waiting (glFlush)."""
        self.flush()
        self.backend.flush()

    def hold_commands(self, hold: bool = True) -> None:
        """While held, commands reach the backend only at a flush, a finish or a read,
        not early at glEnd: for a caller that reads or edits a whole frame's commands
        before they are drawn (the viewer's pivot, from its first frame)."""
        self.submit_vertices = None if hold else self._submit_vertices

    def finish(self) -> None:
        """Hand over the pending commands and wait until they have all completed (glFinish)."""
        self.flush()
        self.backend.finish()

    def swap_buffers(self) -> None:
        """Show the back buffer: its colour becomes the front buffer's (nothing happens
        when single-buffered).  Pending commands are flushed."""
        self.tracker.swap_buffers()
        self.flush()

    def _color_buffer(self, buffer: int | None) -> int:
        if buffer is None:
            return self.tracker.read_buffer()
        if buffer not in self.config.color_buffers:
            raise ValueError(f"this framebuffer has no colour buffer {buffer:#x} (it has {self.config.color_buffers})")
        return buffer

    def read_color(self, buffer: int | None = None, *, region: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """A colour buffer, (height, width, 4) uint8, row 0 at the bottom (GL order):
        ``buffer`` ``glfixed.FRONT`` or ``glfixed.BACK``, by default GL_READ_BUFFER's; or
        only the rectangle ``region`` = (x, y, width, height), which lies inside it."""
        buffer = self._color_buffer(buffer)
        self.flush()
        color = self.backend.read_color(buffer, region=region)
        if not self.alpha:
            color[..., 3] = 255
        return color

    def read_color_bytes(self, region: tuple[int, int, int, int], buffer: int | None = None) -> bytes:
        """The rectangle ``region`` (inside the framebuffer) of a colour buffer as RGBA
        bytes, bottom row first, rows unpadded, as the backend reads them."""
        if not self.alpha:
            return self.read_color(buffer, region=region).tobytes()
        buffer = self._color_buffer(buffer)
        self.flush()
        return self.backend.read_color_bytes(region, buffer)

    def read_depth(self) -> np.ndarray:
        """The depth buffer, (height, width) float32, row 0 at the bottom."""
        self.flush()
        return self.backend.read_depth()

    def read_stencil(self) -> np.ndarray:
        """The stencil buffer, (height, width) uint8, row 0 at the bottom."""
        self.flush()
        return self.backend.read_stencil()

    def image(self, buffer: int | None = None) -> np.ndarray:
        """A colour buffer as an image: (height, width, 4) uint8, row 0 at the top
        (``buffer`` as for :meth:`read_color`).  One copy: the read lands in an array,
        which is turned over into the result."""
        return np.ascontiguousarray(self.read_color(buffer)[::-1])

    def save(self, path: str | Path, buffer: int | None = None) -> Path:
        """Write a colour buffer to a PNG (or any format Pillow knows by the suffix), atomically."""
        from glfixed.image import save_image

        return save_image(self.image(buffer), path, "RGBA")

    def resize(self, width: int, height: int) -> None:
        self.flush()
        self.width, self.height = width, height
        self.backend.resize(width, height)

    def info(self) -> dict[str, str]:
        return self.backend.info()

    def release(self) -> None:
        self.tracker.take_commands()
        self.backend.release()
        if _current.current_or_none() is self:
            _current.make_current(None)

    def __enter__(self) -> Context:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


def create_backend(width: int, height: int, backend: str = "auto",
                   config: FramebufferConfig | None = None) -> tuple[Backend, str]:
    """Make the backend called ``backend`` (see :data:`BACKENDS`) and its framebuffer
    with the buffers ``config`` names (default: :class:`FramebufferConfig`'s).

    Raises ValueError, before allocating anything, for a size beyond GL_MAX_VIEWPORT_DIMS.
    """
    from glfixed.tracker.defaults import MAX_VIEWPORT_DIMS

    if not 0 < int(width) <= MAX_VIEWPORT_DIMS[0] or not 0 < int(height) <= MAX_VIEWPORT_DIMS[1]:
        raise ValueError(f"framebuffer size {width}x{height} is outside 1..{MAX_VIEWPORT_DIMS[0]} x "
                         f"1..{MAX_VIEWPORT_DIMS[1]} (GL_MAX_VIEWPORT_DIMS)")
    config = config if config is not None else FramebufferConfig()
    if backend == "cpu":
        from glfixed.backends.cpu import CpuBackend

        return CpuBackend(width, height, config), "cpu"
    if backend == "legacy":
        from glfixed.backends.legacy import LegacyBackend

        return LegacyBackend(width, height, config), "legacy"
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}: choose one of {', '.join(BACKENDS)}")
    from glfixed.backends.gpu import GpuBackend
    from glfixed.contexts.headless import create_headless

    ctx, platform = create_headless(backend)
    return GpuBackend(ctx, width, height, owns_context=True, config=config), platform


def create_context(width: int, height: int, backend: str = "auto", alpha: bool = True, *,
                   depth: bool | int = True, stencil: bool | int = True, samples: int = 0,
                   double_buffer: bool = False, accum: bool = False) -> Context:
    """Create a context with a ``width`` x ``height`` framebuffer and make it current.

    ``backend``: ``"auto"`` (EGL, else OSMesa), ``"egl"``, ``"osmesa"`` (GPU
    shaders on Mesa), ``"cpu"`` (the numpy reference renderer, no GL needed) or
    ``"legacy"`` (Mesa's own fixed function through PyOpenGL, for comparisons).

    The framebuffer's buffers: ``alpha=False`` has no alpha channel (alpha reads as
    1, GL_DST_ALPHA blends as 1); ``depth`` a 24-bit depth buffer (``False``: none, so
    the depth test always passes; ``32``: 32 bits); ``stencil`` an 8-bit stencil
    buffer (``False``: none); ``samples=4`` 4x multisampling; ``double_buffer`` a back
    buffer beside the front one (draws go to GL_BACK; :meth:`Context.swap_buffers`);
    ``accum`` an accumulation buffer (float32 RGBA) for glAccum.
    """
    if width <= 0 or height <= 0:
        raise ValueError(f"framebuffer size must be positive, got {width}x{height}")
    config = framebuffer_config(alpha=alpha, depth=depth, stencil=stencil, samples=samples,
                                double_buffer=double_buffer, accum=accum)
    impl, name = create_backend(width, height, backend, config)
    context = Context(impl, name, width, height, config=config)
    context.make_current()
    return context


def framebuffer_config(alpha: bool = True, depth: bool | int = True, stencil: bool | int = True,
                       samples: int = 0, double_buffer: bool = False, accum: bool = False) -> FramebufferConfig:
    """create_context's buffer arguments as a :class:`FramebufferConfig` (True: 24 depth
    bits, 8 stencil bits; a number: that many bits)."""
    depth_bits = 24 if depth is True else int(depth or 0)
    stencil_bits = 8 if stencil is True else int(stencil or 0)
    return FramebufferConfig(double=bool(double_buffer), alpha=bool(alpha), depth_bits=depth_bits,
                             stencil_bits=stencil_bits, samples=int(samples), accum=bool(accum))
