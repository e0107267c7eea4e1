"""Frame states for tests that build frames by hand, derived from GL's own defaults.

Every builder starts from the snapshot of a fresh GL context
(:meth:`glfixed.tracker.state.Tracker.render_state`), so the one table of
defaults (``glfixed/tracker/defaults.py``) stays the only one; a test names only
what it changes.  Nothing here picks a non-GL default: a test that wants
lighting on says ``lighting=True``.
"""

from __future__ import annotations

import functools
from dataclasses import replace

from glfixed.frame import LightState, MaterialState, RenderState
from glfixed.tracker.state import Tracker

#: the window size of :func:`state` when a test names none
WIDTH = HEIGHT = 8


@functools.lru_cache(maxsize=None)
def fresh(width: int = WIDTH, height: int = HEIGHT) -> RenderState:
    """The state of a fresh ``width`` x ``height`` GL context (shared: derive with ``replace``)."""
    return Tracker(width, height).render_state()


def light(index: int, enabled: bool = True, **changes) -> LightState:
    """GL's initial light ``index`` (GL_LIGHT0 + index), enabled unless told, with ``changes``."""
    return replace(fresh().lights[index], enabled=enabled, **changes)


def material(**changes) -> MaterialState:
    """GL's initial material (the same for both faces) with ``changes``."""
    return replace(fresh().front_material, **changes)


def state(lights: tuple[LightState, ...] = (), width: int = WIDTH, height: int = HEIGHT,
          **changes) -> RenderState:
    """A fresh context's state (viewport (0, 0, width, height)) with ``changes``.

    ``lights`` fill the first slots (a light's index is its position); the
    remaining slots keep GL's initial lights of their index, disabled.  Each call
    returns a new snapshot (a new serial).
    """
    base = fresh(width, height)
    given = tuple(lights)
    if len(given) > len(base.lights):
        raise ValueError(f"{len(given)} lights, GL has {len(base.lights)}")
    return replace(base, lights=given + base.lights[len(given):], **changes)
