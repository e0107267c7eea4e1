"""What the suite needs from the machine, and what a missing piece does.

Each *oracle* is a backend or system library some tests compare against or run on:

    egl, osmesa   glfixed's GPU backend on that platform
    cpu           the numpy reference renderer
    legacy        Mesa's own fixed function (PyOpenGL on a compatibility context)
    glu, glut     the system libGLU and freeglut (the tessellation oracles)
    xvfb          an X server for the window, viewer and freeglut tests
    xtest         libXtst, for tests that move the X pointer and press buttons
    window        moderngl-window with pyglet (real windows)
    imgui         imgui-bundle and moderngl-window's integration of it (the lab's panel)

On a developer's machine a missing oracle skips the tests that need it, with the
reason.  With ``GLFIXED_REQUIRE`` set (``all`` or a comma-separated list; ``make
test`` and ``.ci/run`` set ``all``) it is a failure instead: the session stops at
once with one line per missing oracle, and a test that finds one missing fails.

Tests declare what they need with ``@pytest.mark.needs("legacy", ...)`` (or a
module-level ``pytestmark``), or call :func:`need` / :func:`unavailable` where
the need is found at run time.
"""

from __future__ import annotations

import ctypes.util
import functools
import os
import warnings
from typing import NoReturn

import pytest

ORACLES = ("egl", "osmesa", "cpu", "legacy", "glu", "glut", "xvfb", "window", "xtest", "imgui")


def required() -> frozenset[str]:
    """The oracles this run must have (from ``GLFIXED_REQUIRE``)."""
    names = {n.strip() for n in os.environ.get("GLFIXED_REQUIRE", "").split(",") if n.strip()}
    if "all" in names:
        return frozenset(ORACLES)
    unknown = names - set(ORACLES)
    if unknown:
        raise ValueError(f"GLFIXED_REQUIRE names unknown oracles {sorted(unknown)}; known: all, {', '.join(ORACLES)}")
    return frozenset(names)


def _gpu(platform: str) -> tuple[bool, str]:
    import glfixed

    try:
        ctx = glfixed.create_context(4, 4, backend=platform)
    except (glfixed.ContextError, ImportError) as error:
        return False, str(error)
    info = ctx.info()["GL_RENDERER"]
    ctx.release()
    return True, info


def _legacy() -> tuple[bool, str]:
    try:
        from glfixed.contexts.compat import compat_available
    except ImportError as error:  # pragma: no cover - compat imports nothing optional at import
        return False, str(error)
    return compat_available()


def _library(name: str, package: str) -> tuple[bool, str]:
    path = ctypes.util.find_library(name)
    if path is None:
        return False, f"the system lib{name} is not installed (apt install {package})"
    return True, path


def _xvfb() -> tuple[bool, str]:
    from _glut_helpers import Xvfb

    try:
        server = Xvfb()
    except RuntimeError as error:
        return False, str(error)
    server.stop()
    return True, "Xvfb starts"


def _window() -> tuple[bool, str]:
    try:
        with warnings.catch_warnings():  # moderngl-window 3 imports glm the deprecated way
            warnings.simplefilter("ignore", PendingDeprecationWarning)
            import moderngl_window  # noqa: F401
        import pyglet  # noqa: F401
    except ImportError as error:
        return False, f"{error}; pip install glfixed[window]"
    return True, "moderngl-window and pyglet import"


def _imgui() -> tuple[bool, str]:
    from glfixed.lab.panel import panel_problem

    problem = panel_problem()
    return (False, problem) if problem else (True, "imgui-bundle and moderngl-window's integration import")


_PROBES = {
    "egl": lambda: _gpu("egl"),
    "osmesa": lambda: _gpu("osmesa"),
    "cpu": lambda: _gpu("cpu"),
    "legacy": _legacy,
    "glu": lambda: _library("GLU", "libglu1-mesa"),
    "glut": lambda: _library("glut", "libglut3.12"),
    "xvfb": _xvfb,
    "window": _window,
    "xtest": lambda: _library("Xtst", "libxtst6"),
    "imgui": _imgui,
}


@functools.cache
def probe(name: str) -> tuple[bool, str]:
    """(True, what was found) or (False, why not), once per process."""
    return _PROBES[name]()


def unavailable(name: str, reason: str) -> NoReturn:
    """Skip the running test because ``name`` is missing, or fail if it is required."""
    if name in required():
        pytest.fail(f"required oracle {name!r} is unavailable: {reason}", pytrace=False)
    pytest.skip(f"{name} unavailable: {reason}")


def need(*names: str) -> None:
    """Make sure each oracle is here, else :func:`unavailable`."""
    for name in names:
        ok, reason = probe(name)
        if not ok:
            unavailable(name, reason)


def missing_required() -> list[str]:
    """One line per required oracle that is missing."""
    lines = []
    for name in sorted(required()):
        ok, reason = probe(name)
        if not ok:
            lines.append(f"required oracle {name!r} is unavailable: {reason}")
    return lines
