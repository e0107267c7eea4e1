"""The accumulation buffer's commands (GL 2.1 section 4.2.4): glAccum and glClearAccum's value.

The tracker validates and records; the backends keep the buffer (float32 RGBA, so ten
passes of glAccum(GL_ACCUM, 0.1) average without the rounding of an integer buffer).
A context has an accumulation buffer when it was made with one (``GLUT_ACCUM`` in the
display mode, ``create_context(..., accum=True)``); without one glAccum is
GL_INVALID_OPERATION and glClear's GL_ACCUM_BUFFER_BIT clears nothing.
"""

from __future__ import annotations

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import Accum

ACCUM_OPS = (GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD)
ACCUM_BITS = 32  # per component: a float32 buffer
ACCUM_CLEAR_DEFAULT = (0.0, 0.0, 0.0, 0.0)
BITS_QUERIES = (GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS)


def clear_value(red: float, green: float, blue: float, alpha: float) -> tuple[float, float, float, float]:
    """glClearAccum's value, clamped to [-1, 1] as GL does."""
    return tuple(min(max(float(v), -1.0), 1.0) for v in (red, green, blue, alpha))  # type: ignore[return-value]


def accum_command(op: int, value: float, has_buffer: bool, *, read_buffer: int | None = None,
                  draw_buffers: tuple[int, ...] | None = None,
                  color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True),
                  scissor: tuple[int, int, int, int] | None = None) -> Accum:
    """The frame command of glAccum(op, value), after GL's checks, with the framebuffer
    state it obeys: the colour buffer GL_ACCUM and GL_LOAD read, the buffers and mask
    GL_RETURN writes, the scissor box (None: the test is off) that limits them all."""
    if op not in ACCUM_OPS:
        raise GLError(GL_INVALID_ENUM, f"glAccum: {int(op):#x} is not an accumulation operation")
    if not has_buffer:
        raise GLError(GL_INVALID_OPERATION, "glAccum: the framebuffer has no accumulation buffer "
                      "(GLUT_ACCUM in glutInitDisplayMode, or create_context(..., accum=True))")
    return Accum(int(op), float(value), read_buffer=read_buffer, draw_buffers=draw_buffers,
                 color_mask=tuple(bool(m) for m in color_mask),  # type: ignore[arg-type]
                 scissor=tuple(int(v) for v in scissor) if scissor is not None else None)  # type: ignore[arg-type]
