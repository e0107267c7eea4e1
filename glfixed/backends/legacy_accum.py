"""The legacy backend's accumulation buffer, in numpy.

The compatibility context renders into a framebuffer object, and framebuffer objects
have no accumulation buffer, so Mesa's own glAccum cannot run there.  The replay keeps
a float32 buffer itself: GL_ACCUM and GL_LOAD read the command's read buffer with
glReadPixels, GL_RETURN writes the result back with glDrawPixels into the command's
draw buffers through Mesa's colour mask and scissor test (every other fragment
operation off); every operation changes the buffer inside the scissor box only.
Mesa's accumulation buffer is compared with glfixed's through GLX windows instead
(tests/test_accum.py, the freeglut programs of tests/glut_programs).
"""

from __future__ import annotations

import numpy as np

from glfixed import constants as C
from glfixed.frame import Accum

#: what a glDrawPixels must not meet on its way into the colour buffer
_OFF = (C.GL_DEPTH_TEST, C.GL_BLEND, C.GL_ALPHA_TEST, C.GL_FOG, C.GL_LIGHTING, C.GL_STENCIL_TEST,
        C.GL_COLOR_LOGIC_OP, C.GL_COLOR_SUM, C.GL_SAMPLE_ALPHA_TO_COVERAGE, C.GL_SAMPLE_ALPHA_TO_ONE,
        C.GL_SAMPLE_COVERAGE)
_TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP)


class LegacyAccum:
    """A float32 RGBA accumulation buffer beside a legacy backend's framebuffer."""

    def __init__(self, backend) -> None:
        self.backend = backend
        self.GL = backend.GL
        self.buffer = np.zeros((backend.height, backend.width, 4), np.float32)

    def clear(self, value, scissor: tuple[int, int, int, int] | None = None) -> None:
        """glClear(GL_ACCUM_BUFFER_BIT) inside the scissor box (None: all)."""
        self.buffer[_region(scissor)] = np.asarray(value, np.float32)

    def _read(self, buffer: int | None) -> np.ndarray:
        b = self.backend
        color = b.read_color(buffer if buffer is not None else b.config.default_buffer)
        return color.astype(np.float32) / np.float32(255.0)

    def run(self, command: Accum) -> None:
        value = np.float32(command.value)
        region = _region(command.scissor)
        accum = self.buffer[region]  # a view
        if command.op == C.GL_LOAD:
            accum[:] = value * self._read(command.read_buffer)[region]
        elif command.op == C.GL_ACCUM:
            accum += value * self._read(command.read_buffer)[region]
        elif command.op == C.GL_ADD:
            accum += value
        elif command.op == C.GL_MULT:
            accum *= value
        elif command.op == C.GL_RETURN:
            self._write(np.floor(np.clip(value * self.buffer.astype(np.float64), 0.0, 1.0) * 255.0 + 0.5)
                        .astype(np.uint8), command)
        else:
            raise ValueError(f"unknown accumulation operation {command.op:#x}")

    def _write(self, pixels: np.ndarray, command: Accum) -> None:
        """The whole buffer drawn at (0, 0); Mesa's scissor test and colour mask keep what GL_RETURN writes."""
        GL = self.GL
        h, w = pixels.shape[:2]
        for cap in _OFF:
            GL.glDisable(cap)
        for unit in range(8):
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            for target in _TARGETS:
                GL.glDisable(target)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        self.backend._draw_buffers(command.draw_buffers)
        GL.glColorMask(*(bool(m) for m in command.color_mask))
        if command.scissor is not None:
            GL.glEnable(GL.GL_SCISSOR_TEST)
            GL.glScissor(*command.scissor)
        else:
            GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glPixelZoom(1.0, 1.0)
        GL.glWindowPos2i(0, 0)
        GL.glDrawPixels(w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(pixels))


def _region(scissor: tuple[int, int, int, int] | None) -> tuple[slice, slice]:
    if scissor is None:
        return np.s_[:, :]
    x, y, w, h = scissor
    return np.s_[max(y, 0):max(y + h, 0), max(x, 0):max(x + w, 0)]
