"""The accumulation buffer of the CPU reference: float32 RGBA beside the framebuffer."""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_ACCUM, GL_ADD, GL_LOAD, GL_MULT, GL_RETURN
from glfixed.frame import Accum

from .framebuffer import Framebuffer, masked, quantize, scissor_region


def accumulate(fb: Framebuffer, command: Accum) -> None:
    """One glAccum on ``fb`` (its ``accum`` array is made, zero, on first use), on the
    pixels inside the command's scissor box."""
    if fb.accum is None:
        fb.accum = np.zeros((fb.height, fb.width, 4), np.float32)
    region = scissor_region(command.scissor)
    value = np.float32(command.value)
    accum = fb.accum[region]  # a view: writing it writes the buffer
    if command.op in (GL_ACCUM, GL_LOAD):
        source = fb.colors[command.read_buffer if command.read_buffer is not None else fb.config.default_buffer]
        color = source[region].astype(np.float32) / np.float32(255.0)
        if command.op == GL_LOAD:
            accum[:] = value * color
        else:
            accum += value * color
    elif command.op == GL_ADD:
        accum += value
    elif command.op == GL_MULT:
        accum *= value
    elif command.op == GL_RETURN:
        result = quantize((value * accum).astype(np.float64))
        for color in fb.buffers(command.draw_buffers):
            color[region] = masked(result, color[region], command.color_mask, fb.alpha)
    else:
        raise ValueError(f"unknown accumulation operation {command.op:#x}")


def clear(fb: Framebuffer, value, scissor: tuple[int, int, int, int] | None = None) -> None:
    """glClear(GL_ACCUM_BUFFER_BIT) inside the scissor box (None: all)."""
    if fb.accum is None:
        fb.accum = np.zeros((fb.height, fb.width, 4), np.float32)
    fb.accum[scissor_region(scissor)] = np.asarray(value, np.float32)
