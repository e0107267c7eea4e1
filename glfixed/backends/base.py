"""The interface every backend implements."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from glfixed.frame import Frame


class Backend(Protocol):
    """Executes frames into an offscreen (or window) framebuffer.

    Pixel arrays are in GL order: row 0 is the bottom row of the image.
    """

    name: str
    width: int
    height: int
    #: :meth:`execute` may return before the work is done (a GPU's threads do it), so
    #: commands handed over early overlap with the program making more
    asynchronous: bool

    def execute(self, frame: Frame) -> None:
        """Run the frame's commands, in order, on the framebuffer."""

    def flush(self) -> None:
        """Start on every command executed so far, without waiting for them (glFlush)."""

    def finish(self) -> None:
        """Return once every command executed so far has completed (glFinish)."""

    def read_color(self, buffer: int | None = None, *, region: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """A colour buffer (``FRONT`` or ``BACK`` of :mod:`glfixed.frame`; None: the default
        one) as (height, width, 4) uint8, row 0 at the bottom, a multisampled one resolved;
        or only the rectangle ``region`` = (x, y, width, height), which lies inside it."""

    def read_color_bytes(self, region: tuple[int, int, int, int], buffer: int | None = None) -> bytes:
        """The rectangle ``region`` (inside the framebuffer) of a colour buffer as RGBA
        bytes, bottom row first, rows unpadded: what glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE) returns."""

    def read_depth(self) -> np.ndarray:
        """The depth buffer as (height, width) float32 in [0, 1], row 0 at the bottom."""

    def read_stencil(self) -> np.ndarray:
        """The stencil buffer as (height, width) uint8, row 0 at the bottom."""

    def resize(self, width: int, height: int) -> None:
        """Reallocate the framebuffer (contents become undefined)."""

    def info(self) -> dict[str, str]:
        """GL_VENDOR, GL_RENDERER and GL_VERSION strings of what renders."""

    def release(self) -> None:
        """Free every resource; the backend is unusable afterwards."""
