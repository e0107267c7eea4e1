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


def gl_command(fn: F) -> F:
    """GL's rule: a command that fails records its error, changes nothing, returns None."""

    @functools.wraps(fn)
    def command(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except GLError as error:
            tracker().record_error(error)
            return None

    return command  # type: ignore[return-value]


def outside_begin_end(fn: F) -> F:
    """A command GL forbids between glBegin and glEnd (GL_INVALID_OPERATION there)."""

    @functools.wraps(fn)
    def command(*args, **kwargs):
        t = tracker()
        try:
            t.check_outside_begin_end(fn.__name__)
            return fn(*args, **kwargs)
        except GLError as error:
            t.record_error(error)
            return None

    return command  # type: ignore[return-value]
