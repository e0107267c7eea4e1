"""The current context, as GL has one (one per thread), and GL's error rule for commands."""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, TypeVar

from glfixed.errors import GLError, NoCurrentContextError

if TYPE_CHECKING:
    from glfixed.context import Context
    from glfixed.tracker.state import Tracker

class _PerThread(threading.local):
    """The current context is per thread, as GL's is (GL 2.1 section 2.1)."""

    context: Context | None = None


_local = _PerThread()

F = TypeVar("F", bound=Callable)


def make_current(context: Context | None) -> None:
    """Make ``context`` current in the calling thread (None: no context)."""
    _local.context = context


def current_or_none() -> Context | None:
    """The calling thread's current context, or None."""
    return _local.context


def current_context() -> Context:
    context = _local.context
    if context is None:
        raise NoCurrentContextError()
    return context


def tracker() -> Tracker:
    context = _local.context
    if context is None:
        raise NoCurrentContextError()
    return context.tracker


#: commands GL runs at once even while a display list compiles (GL 2.1 section 5.4;
#: glGenerateMipmap with the framebuffer object commands, GL 3.0 section 5.4)
NOT_COMPILED = frozenset({
    "glGenerateMipmap",
    "glNewList", "glEndList", "glGenLists", "glDeleteLists", "glIsList", "glFinish", "glFlush",
    "glReadPixels", "glPixelStorei", "glPixelStoref", "glGetError", "glGenTextures", "glDeleteTextures",
    "glIsTexture", "glIsEnabled", "glGetString", "glEnableClientState", "glDisableClientState",
    "glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer", "glVertexPointerf",
    "glNormalPointerf", "glColorPointerf", "glTexCoordPointerf", "glDrawArrays", "glDrawElements",
    "glPushClientAttrib", "glPopClientAttrib", "glInterleavedArrays", "glAreTexturesResident",
    "glDrawRangeElements", "glArrayElement",
    "glEdgeFlagPointer", "glEdgeFlagPointerb",
    # records itself: a list keeps the pattern as client memory held it at compile time
    "glPolygonStipple",
    "glRenderMode", "glSelectBuffer", "glFeedbackBuffer",
    "glClientActiveTexture", "glClientActiveTextureARB",
})


def _compiled(name: str) -> bool:
    # every glXPointer* form and every glReadPixels* form is client state or a read
    return (name not in NOT_COMPILED and not name.startswith(("glGet", "gluNew", "gluDelete", "glReadPixels"))
            and "Pointer" not in name and not name.startswith("glDrawElements"))


def _command(fn: F, forbidden_in_begin_end: bool) -> F:
    """Wrap a GL command with GL's rules.

    A command that fails records its error, changes nothing and returns None.
    Between glNewList and glEndList it is recorded into the list (and, but for
    GL_COMPILE_AND_EXECUTE, not run now) unless GL runs it at once.
    """
    compiled = _compiled(fn.__name__)
    name = fn.__name__

    @functools.wraps(fn)
    def command(*args, **kwargs):
        context = _local.context
        if context is None:
            raise NoCurrentContextError()
        t = context.tracker
        if compiled and t.lists.compiling is not None and t.lists.intercept(command, args, kwargs):
            return None
        try:
            if forbidden_in_begin_end and t.vertices.mode is not None:
                t.check_outside_begin_end(name)  # records GL_INVALID_OPERATION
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
