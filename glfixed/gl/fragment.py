"""Per-fragment operations: the colour mask, the scissor test, the stencil test and
the logic op (GL 2.1 sections 4.1.2, 4.1.5, 4.1.10, 4.2.2).

Enable them with ``glEnable(GL_SCISSOR_TEST)``, ``GL_STENCIL_TEST`` and
``GL_COLOR_LOGIC_OP``; the colour mask and the stencil mask also limit glClear.
"""

from __future__ import annotations

from glfixed.constants import *  # noqa: F403
from glfixed.gl._current import gl_command, tracker


@gl_command
def glColorMask(red: bool, green: bool, blue: bool, alpha: bool) -> None:
    """Which colour channels draws and clears write."""
    tracker().set_color_mask(red, green, blue, alpha)


@gl_command
def glScissor(x: int, y: int, width: int, height: int) -> None:
    """The scissor box in window pixels (used while GL_SCISSOR_TEST is enabled)."""
    tracker().set_scissor(int(x), int(y), int(width), int(height))


@gl_command
def glStencilFunc(func: int, ref: int, mask: int) -> None:
    """The stencil test, for both faces: (ref & mask) func (stencil & mask)."""
    tracker().set_stencil_func(GL_FRONT_AND_BACK, func, int(ref), int(mask))


@gl_command
def glStencilFuncSeparate(face: int, func: int, ref: int, mask: int) -> None:
    """glStencilFunc for GL_FRONT, GL_BACK or GL_FRONT_AND_BACK facing polygons (GL 2.0)."""
    tracker().set_stencil_func(face, func, int(ref), int(mask))


@gl_command
def glStencilOp(fail: int, zfail: int, zpass: int) -> None:
    """What the stencil test failing, the depth test failing and both passing do to the
    stencil value: GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR (saturating), GL_INVERT,
    GL_INCR_WRAP, GL_DECR_WRAP."""
    tracker().set_stencil_op(GL_FRONT_AND_BACK, fail, zfail, zpass)


@gl_command
def glStencilOpSeparate(face: int, fail: int, zfail: int, zpass: int) -> None:
    tracker().set_stencil_op(face, fail, zfail, zpass)


@gl_command
def glStencilMask(mask: int) -> None:
    """The stencil bits draws and glClear may write, for both faces."""
    tracker().set_stencil_mask(GL_FRONT_AND_BACK, int(mask))


@gl_command
def glStencilMaskSeparate(face: int, mask: int) -> None:
    tracker().set_stencil_mask(face, int(mask))


@gl_command
def glLogicOp(opcode: int) -> None:
    """The logical operation on the colour (GL_XOR, GL_INVERT, ...) while GL_COLOR_LOGIC_OP is on."""
    tracker().set_logic_op(opcode)
