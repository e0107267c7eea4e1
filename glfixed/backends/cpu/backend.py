"""``CpuBackend``: the Backend protocol on a numpy framebuffer."""

from __future__ import annotations

import numpy as np

from glfixed.frame import Accum, Clear, CopyPixels, Draw, Frame, FramebufferConfig, PixelRect, SwapBuffers

from . import accum
from .framebuffer import Framebuffer
from .pipeline import DrawRenderer
from .pixels import draw_rect, read_copy

#: llvmpipe's 4x sample positions within a pixel, from its lower-left corner (GL's
#: GL_SAMPLE_POSITION of a framebuffer object, measured on Mesa 22.3.6); the CPU
#: reference tests coverage, depth and stencil at each, shades at the pixel centre (as
#: llvmpipe does without centroid interpolation) and resolves by the mean, halves to even
SAMPLE_POSITIONS_4X = ((0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875))


class CpuBackend:
    """A pure-numpy reference renderer (``backend="cpu"``).

    A multisampled framebuffer is four single-sample ones, one per sample position:
    each draw is rasterized into each with its primitives moved by
    (0.5, 0.5) - position, so that the sample falls on the pixel centre (colours are
    interpolated back at the real pixel centre).  With GL_MULTISAMPLE disabled every
    sample takes the pixel centre's fragment.  Lines and points are rasterized per
    sample as aliased ones moved the same way (GL rasterizes multisampled lines and
    points as rectangles and discs; the tests compare them with Mesa only).
    """

    name = "cpu"
    asynchronous = False  # execute renders before it returns

    def __init__(self, width: int, height: int, config: FramebufferConfig | None = None) -> None:
        self.width = width
        self.height = height
        self.config = config if config is not None else FramebufferConfig()
        self._make_buffers()

    def _make_buffers(self) -> None:
        count = max(1, self.config.samples)
        self._samples = [Framebuffer(self.width, self.height, self.config) for _ in range(count)]
        self._renderers = [DrawRenderer(fb, i, count) for i, fb in enumerate(self._samples)]
        positions = SAMPLE_POSITIONS_4X if self.config.samples else ((0.5, 0.5),)
        self._offsets = [(0.5 - x, 0.5 - y) for x, y in positions]

    @property
    def _fb(self) -> Framebuffer:
        return self._samples[0]

    def execute(self, frame: Frame) -> None:
        """Run the frame's clears, draws, swaps and pixel rectangles, in order."""
        if (frame.width, frame.height) != (self.width, self.height):
            self.resize(frame.width, frame.height)
        for renderer in self._renderers:
            renderer.forget_textures(frame.deleted_textures)
        for cmd in frame.commands:
            if isinstance(cmd, Clear):
                for fb in self._samples:  # a multisampled buffer: each sample keeps its own
                    fb.clear(cmd)
                    if cmd.accum is not None:
                        accum.clear(fb, cmd.accum, cmd.scissor)
            elif isinstance(cmd, Accum):
                for fb in self._samples:
                    accum.accumulate(fb, cmd)
            elif isinstance(cmd, Draw):
                for renderer, offset in zip(self._renderers, self._offsets):
                    renderer.render(cmd, offset if cmd.state.multisample else (0.0, 0.0))
            elif isinstance(cmd, SwapBuffers):
                for fb in self._samples:
                    fb.swap()
            elif isinstance(cmd, PixelRect):
                for renderer in self._renderers:  # a pixel's fragment covers all its samples
                    draw_rect(renderer, cmd)
            elif isinstance(cmd, CopyPixels):
                rect = read_copy(self._fb, cmd)
                for renderer in self._renderers:
                    draw_rect(renderer, rect)
            else:
                raise TypeError(f"unknown frame command {type(cmd).__name__}")

    def flush(self) -> None:
        """Nothing to start: :meth:`execute` renders before it returns."""

    def finish(self) -> None:
        """Nothing to wait for: :meth:`execute` renders before it returns."""

    def read_color(self, buffer: int | None = None, *, region: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """(height, width, 4) uint8, row 0 at the bottom (or the rectangle ``region``);
        samples resolved by their mean."""
        buffer = self.config.default_buffer if buffer is None else buffer
        x, y, w, h = region if region is not None else (0, 0, self.width, self.height)
        if len(self._samples) == 1:
            return self._fb.colors[buffer][y : y + h, x : x + w].copy()
        total = np.sum([fb.colors[buffer][y : y + h, x : x + w].astype(np.int32) for fb in self._samples], axis=0)
        # the mean, halves to even, as llvmpipe resolves (measured: samples 0, 51, 0, 255 -> 76)
        return np.rint(total / len(self._samples)).astype(np.uint8)

    def read_color_bytes(self, region: tuple[int, int, int, int], buffer: int | None = None) -> bytes:
        """The rectangle ``region`` as RGBA bytes, bottom row first."""
        return self.read_color(buffer, region=region).tobytes()

    def read_depth(self) -> np.ndarray:
        """(height, width) float32 in [0, 1], row 0 at the bottom (sample 0's of a multisampled one)."""
        return self._fb.depth.copy()

    def read_stencil(self) -> np.ndarray:
        """(height, width) uint8, row 0 at the bottom (sample 0's of a multisampled one)."""
        return self._fb.stencil.copy()

    def resize(self, width: int, height: int) -> None:
        self.width, self.height = width, height
        self._make_buffers()

    def info(self) -> dict[str, str]:
        return {
            "GL_VENDOR": "glfixed",
            "GL_RENDERER": "glfixed CPU reference (numpy)",
            "GL_VERSION": "1.5 (fixed-function semantics, software)",
        }

    def release(self) -> None:
        self._samples = []  # type: ignore[assignment]
        self._renderers = []  # type: ignore[assignment]
