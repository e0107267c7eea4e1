"""Shared fixtures for the cross-backend image tests: one context per backend and
size for the whole session, and :func:`render`, which draws a scene function
(plain ``glfixed.gl`` calls) on one of them.

The glfixed pytest plugin (``image_compare``, ``--glfixed-diff-dir``) is
registered by its ``pytest11`` entry point when glfixed is installed (``make
test`` installs it); only a checkout run without installing registers it here,
since registering it twice is an error.
"""

from __future__ import annotations

import importlib.metadata
from collections.abc import Callable
from dataclasses import dataclass, field

# before anything imports OpenGL.GL: the legacy backend needs PyOpenGL on EGL
import glfixed.contexts.compat  # noqa: F401
import numpy as np
import pytest

import glfixed
import oracles
from glfixed.frame import Draw, Frame, RenderState

pytest_plugins = [] if any(
    entry.value == "glfixed.testing.pytest_plugin" for entry in importlib.metadata.entry_points(group="pytest11")
) else ["glfixed.testing.pytest_plugin"]

#: the backends the image tests compare
BACKENDS = ("egl", "cpu", "legacy")


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "needs(*oracles): the test needs these oracles (see tests/oracles.py)")


def pytest_sessionstart(session: pytest.Session) -> None:
    """Under GLFIXED_REQUIRE, stop before any test if a required oracle is missing."""
    missing = oracles.missing_required()
    if missing:
        pytest.exit("\n".join(missing), returncode=1)


def pytest_runtest_setup(item: pytest.Item) -> None:
    for marker in item.iter_markers("needs"):
        oracles.need(*marker.args)


@dataclass
class Rendered:
    """One scene drawn on one backend."""

    image: np.ndarray  # (H, W, 4) uint8, row 0 at the top
    states: list[RenderState] = field(default_factory=list)

    @property
    def covered(self) -> np.ndarray:
        """Pixels something was drawn on: scenes clear to alpha 0 and draw alpha > 0."""
        return self.image[..., 3] != 0


class ContextPool:
    """Contexts made on first use and kept for the session, by (backend, size)."""

    def __init__(self) -> None:
        self._contexts: dict[tuple[str, int, int], glfixed.Context] = {}
        self._failures: dict[str, str] = {}

    def get(self, backend: str, width: int, height: int) -> glfixed.Context:
        """The context, or :func:`oracles.unavailable` saying why the backend is missing."""
        if backend in self._failures:
            oracles.unavailable(backend, self._failures[backend])
        key = (backend, width, height)
        if key not in self._contexts:
            try:
                self._contexts[key] = glfixed.create_context(width, height, backend=backend)
            except (glfixed.ContextError, ImportError) as error:
                self._failures[backend] = str(error)
                oracles.unavailable(backend, str(error))
        return self._contexts[key]

    def release(self) -> None:
        for ctx in self._contexts.values():
            ctx.release()
        self._contexts.clear()


@pytest.fixture(scope="session")
def contexts() -> ContextPool:
    pool = ContextPool()
    yield pool
    pool.release()


def draw_scene(ctx: glfixed.Context, scene_fn: Callable[[], None],
               check: Callable[[list[RenderState]], str | None] | None = None) -> Rendered | str:
    """Draw ``scene_fn`` on ``ctx`` from a fresh GL state and read the image back.

    ``check`` sees the draws' states before the backend does; if it returns a
    string, nothing is drawn and that string (a reason to skip) is returned.
    """
    ctx.make_current()
    ctx.reset_state()
    scene_fn()
    # what Context.flush does, with a look at the states in between
    commands = ctx.tracker.take_commands()
    deleted = ctx.tracker.textures.take_deleted()
    states = [c.state for c in commands if isinstance(c, Draw)]
    if check is not None:
        reason = check(states)
        if reason:
            return reason
    ctx.backend.execute(Frame(ctx.width, ctx.height, commands, deleted_textures=deleted))
    return Rendered(ctx.image(), states)


def mesa_reason(states: list[RenderState]) -> str | None:
    """Why Mesa's fixed function cannot draw these states exactly (None: it can),
    in the words of the legacy backend's unsupported_reason/approximations."""
    from glfixed.backends.legacy import approximations, unsupported_reason

    for state in states:
        reason = unsupported_reason(state)
        if reason:
            return f"Mesa cannot draw it: {reason}"
        notes = approximations(state)
        if notes:
            return f"Mesa only approximates it: {'; '.join(notes)}"
    return None


@pytest.fixture(scope="session")
def render(contexts: ContextPool) -> Callable[..., Rendered | str]:
    """``render(backend, scene_fn, size, check=None)``: the scene drawn on that backend.

    For ``"legacy"`` a scene Mesa cannot draw exactly is not drawn: the call
    returns the reason (a str) instead, for the test to skip with.  ``check``
    (see :func:`draw_scene`) replaces that default test.
    """

    def _render(backend: str, scene_fn: Callable[[], None], size: int | tuple[int, int],
                check: Callable[[list[RenderState]], str | None] | None = None) -> Rendered | str:
        w, h = (size, size) if isinstance(size, int) else size
        ctx = contexts.get(backend, w, h)
        if check is None and backend == "legacy":
            check = mesa_reason
        return draw_scene(ctx, scene_fn, check)

    return _render
