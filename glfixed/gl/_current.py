"""The current context, as GL has one, and GL's error rule for commands."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import TYPE_CHECKING, TypeVar

from glfixed.errors import GLError, NoCurrentContextError

if TYPE_CHECKING:
    from glfixed.context import Context
    from glfixed.tracker.state import Tracker

_current: Context | None = None

F = TypeVar("F", bound=Callable)


def make_current(context: Context | None) -> None:
    global _current
    _current = context


def current_context() -> Context:
    if _current is None:
        raise NoCurrentContextError()
    return _current


def tracker() -> Tracker:
    if _current is None:
        raise NoCurrentContextError()
    return _current.tracker


#: commands GL runs at once even while a display list compiles (GL 2.1 section 5.4;
#: glGenerateMipmap with the framebuffer object commands, GL 3.0 section 5.4)
NOT_COMPILED = frozenset({
    "glGenerateMipmap",
    "glNewList", "glEndList", "glGenLists", "glDeleteLists", "glIsList", "glFinish", "glFlush",
    "glReadPixels", "glPixelStorei", "glPixelStoref", "glGetError", "glGenTextures", "glDeleteTextures",
    "glIsTexture", "glIsEnabled", "glGetString", "glEnableClientState", "glDisableClientState",
    "glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer", "glVertexPointerf",
    "glNormalPointerf", "glColorPointerf", "glTexCoordPointerf", "glDrawArrays", "glDrawElements",
})


def _compiled(name: str) -> bool:
    return name not in NOT_COMPILED and not name.startswith(("glGet", "gluNew", "gluDelete"))


def _command(fn: F, forbidden_in_begin_end: bool) -> F:
    """Wrap a GL command with GL's rules.

    A command that fails records its error, changes nothing and returns None.
    Between glNewList and glEndList it is recorded into the list (and, but for
    GL_COMPILE_AND_EXECUTE, not run now) unless GL runs it at once.
    """
    compiled = _compiled(fn.__name__)

    @functools.wraps(fn)
    def command(*args, **kwargs):
        t = tracker()
        if compiled and t.lists.compiling is not None and t.lists.intercept(command, args, kwargs):
            return None
        try:
            if forbidden_in_begin_end:
                t.check_outside_begin_end(fn.__name__)
            return fn(*args, **kwargs)
        except GLError as error:
            t.record_error(error)
            return None

    return command  # type: ignore[return-value]


def gl_command(fn: F) -> F:
    """A GL command allowed anywhere (glBegin, glMaterial, glCallList, ...)."""
    return _command(fn, forbidden_in_begin_end=False)


def outside_begin_end(fn: F) -> F:
    """A GL command GL forbids between glBegin and glEnd (GL_INVALID_OPERATION there)."""
    return _command(fn, forbidden_in_begin_end=True)
