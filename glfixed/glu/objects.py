"""GLU's object arguments checked: a quadric, tessellator or NURBS renderer, or a TypeError.

libGLU dereferences whatever pointer it is given; glfixed says what it expected
instead of failing somewhere inside with an AttributeError.
"""

from __future__ import annotations

import functools
from collections.abc import Callable


def expecting(cls: type, made_by: str) -> Callable[[Callable], Callable]:
    """A decorator for a GLU function whose first argument must be a ``cls`` (from ``made_by``)."""

    def decorate(fn: Callable) -> Callable:
        @functools.wraps(fn)
        def checked(obj, *args, **kwargs):
            if not isinstance(obj, cls):
                raise TypeError(f"{fn.__name__}: the first argument must be a {cls.__name__} from {made_by}(), "
                                f"not {type(obj).__name__}")
            return fn(obj, *args, **kwargs)

        return checked

    return decorate


def check_first_arguments(namespace: dict, cls: type, made_by: str) -> None:
    """Wrap every public ``glu*`` function of ``namespace`` whose first parameter is annotated ``cls``."""
    import inspect

    for name, fn in list(namespace.items()):
        if not (name.startswith("glu") and inspect.isfunction(fn)):
            continue
        params = list(inspect.signature(fn).parameters.values())
        if params and params[0].annotation in (cls, cls.__name__):
            namespace[name] = expecting(cls, made_by)(fn)
