"""The three GL matrix stacks and the current matrix mode."""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_INVALID_ENUM,
    GL_MODELVIEW,
    GL_PROJECTION,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
    GL_TEXTURE,
)
from glfixed.errors import GLError
from glfixed.tracker import defaults

_MAX_DEPTH = {
    GL_MODELVIEW: defaults.MAX_MODELVIEW_STACK_DEPTH,
    GL_PROJECTION: defaults.MAX_PROJECTION_STACK_DEPTH,
    GL_TEXTURE: defaults.MAX_TEXTURE_STACK_DEPTH,
}


def _frozen(m: np.ndarray) -> np.ndarray:
    m.flags.writeable = False
    return m


_IDENTITY = _frozen(np.eye(4))


class MatrixStacks:
    """MODELVIEW, PROJECTION and one TEXTURE stack per texture unit; operations act on
    ``mode``'s top (GL_TEXTURE: the active texture unit's stack)."""

    def __init__(self) -> None:
        # Every matrix on a stack is read-only and replaced, never changed in place: draws
        # hold references to the tops they were drawn with, and glPushMatrix pushes the
        # top itself, no copy.
        self.stacks: dict[int, list[np.ndarray]] = {mode: [_IDENTITY] for mode in _MAX_DEPTH}
        self.texture_stacks: list[list[np.ndarray]] = [self.stacks[GL_TEXTURE]] + [
            [_IDENTITY] for _ in range(1, defaults.MAX_TEXTURE_UNITS)]
        self.mode = defaults.RASTER_DEFAULTS[defaults.GL_MATRIX_MODE]

    def select_texture_unit(self, unit: int) -> None:
        """glActiveTexture: GL_TEXTURE now names ``unit``'s stack."""
        self.stacks[GL_TEXTURE] = self.texture_stacks[unit]

    def texture_matrix(self, unit: int) -> np.ndarray:
        """The top of ``unit``'s texture matrix stack."""
        return self.texture_stacks[unit][-1]

    def set_mode(self, mode: int) -> None:
        if mode not in self.stacks:
            raise GLError(GL_INVALID_ENUM, f"glMatrixMode({mode:#x})")
        self.mode = mode

    @property
    def current(self) -> np.ndarray:
        return self.stacks[self.mode][-1]

    def top(self, mode: int) -> np.ndarray:
        return self.stacks[mode][-1]

    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[GL_MODELVIEW][-1]

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[GL_PROJECTION][-1]

    @property
    def texture(self) -> np.ndarray:
        """The active texture unit's texture matrix."""
        return self.stacks[GL_TEXTURE][-1]

    def depth(self, mode: int) -> int:
        return len(self.stacks[mode])

    def load(self, m: np.ndarray) -> None:
        self.stacks[self.mode][-1] = _frozen(np.array(m, dtype=np.float64))

    def multiply(self, m: np.ndarray) -> None:
        """current = current @ m (GL post-multiplies)."""
        stack = self.stacks[self.mode]
        top = stack[-1] @ m
        top.flags.writeable = False
        stack[-1] = top

    def push(self) -> None:
        stack = self.stacks[self.mode]
        if len(stack) >= _MAX_DEPTH[self.mode]:
            raise GLError(GL_STACK_OVERFLOW, "glPushMatrix: the stack is full")
        stack.append(stack[-1])

    def pop(self) -> None:
        stack = self.stacks[self.mode]
        if len(stack) <= 1:
            raise GLError(GL_STACK_UNDERFLOW, "glPopMatrix: the stack has one matrix")
        stack.pop()
