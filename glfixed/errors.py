"""Exceptions: GL errors raised inside the tracker, and set-up errors for users."""

from __future__ import annotations

from glfixed.constants import (
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_OUT_OF_MEMORY,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
)

ERROR_NAMES = {
    GL_INVALID_ENUM: "GL_INVALID_ENUM",
    GL_INVALID_VALUE: "GL_INVALID_VALUE",
    GL_INVALID_OPERATION: "GL_INVALID_OPERATION",
    GL_STACK_OVERFLOW: "GL_STACK_OVERFLOW",
    GL_STACK_UNDERFLOW: "GL_STACK_UNDERFLOW",
    GL_OUT_OF_MEMORY: "GL_OUT_OF_MEMORY",
}


class GLError(Exception):
    """A GL error: the command that raised it changed no state.

    The tracker raises it *before* it mutates anything.  The ``glfixed.gl``
    layer catches it and records ``code`` for ``glGetError`` (GL semantics);
    the scene API lets it propagate (Python semantics).
    """

    def __init__(self, code: int, message: str = "") -> None:
        self.code = code
        self.message = message
        super().__init__(f"{ERROR_NAMES.get(code, hex(code))}: {message}" if message else ERROR_NAMES.get(code, hex(code)))


class ContextError(RuntimeError):
    """No usable GL context: the message says what is missing and how to fix it."""


class NoCurrentContextError(RuntimeError):
    """A GL command was called with no current context."""

    def __init__(self) -> None:
        super().__init__(
            "no current glfixed context in this thread: call glfixed.create_context(width, height) first "
            "(or ctx.make_current() in this thread, or glutCreateWindow in a GLUT program)"
        )


class GLUTError(RuntimeError):
    """A GLUT failure (PyOpenGL's name for GLUT's errors)."""


class GlutError(GLUTError):
    """A GLUT call made in the wrong order (no window, no display callback, ...)."""
