"""The state dump: everything glfixed can be asked, asked of both sides after every sequence.

It is the union of three lists:

* ``glGetFloatv``, ``glGetIntegerv`` and ``glGetBooleanv`` of every pname glfixed answers (found by asking a fresh glfixed context about every GL
  constant, so a pname another engineer adds is compared from the day it lands);
* ``glIsEnabled`` of every capability glfixed knows and of the client arrays;
* each family's own queries (glGetLight, glGetTexParameter, glIsList, ...).

glfixed's own extension enums (``*_GLFIXED``) are left out: Mesa has none of them.  So
are the names of the window's colour buffers (:data:`WINDOW_BUFFER_PNAMES`): Mesa's side
renders into a framebuffer object, whose draw and read buffers are colour attachments
(``GL_COLOR_ATTACHMENT0``), not ``GL_FRONT``/``GL_BACK``; tests/test_framebuffers.py
compares glDrawBuffer/glReadBuffer with freeglut + Mesa in a real window instead.
"""

from __future__ import annotations

import functools

from fuzz.model import Call
from fuzz.values import E
from glfixed import constants as C

#: pnames answered by the window system's framebuffer, which Mesa's side does not have
WINDOW_BUFFER_PNAMES = frozenset({"GL_DRAW_BUFFER", "GL_READ_BUFFER", *(f"GL_DRAW_BUFFER{i}" for i in range(16))})

#: glGetDoublev is glGetFloatv's twin in glfixed; the sequences ask it (fuzz.families.QUERIES)
_GETTERS = ("glGetFloatv", "glGetIntegerv", "glGetBooleanv")


def _gl_names() -> dict[int, str]:
    """GL constant value -> its first name in glfixed.constants (no glfixed extensions)."""
    names: dict[int, str] = {}
    # mask bits share values with enums (GL_COLOR_BUFFER_BIT is GL_LIGHT0): name those last
    for name in sorted(dir(C), key=lambda n: n.endswith("_BIT")):
        if name.startswith("GL_") and not name.endswith("_GLFIXED") and isinstance(getattr(C, name), int):
            names.setdefault(getattr(C, name), name)
    return names


@functools.cache
def glget_pnames() -> tuple[str, ...]:
    """Every pname a fresh glfixed context answers through glGetFloatv, by name."""
    from glfixed.context import Context
    from glfixed.gl import _current, glGetError, glGetFloatv

    previous = _current.current_or_none()
    probe = Context(None, "none", 8, 8)  # type: ignore[arg-type]  # the tracker alone
    probe.make_current()
    try:
        found = []
        for value, name in sorted(_gl_names().items()):
            if name.endswith("_BIT") or value in (0, 1) or name in WINDOW_BUFFER_PNAMES:
                continue
            glGetFloatv(value)
            if glGetError() == C.GL_NO_ERROR:
                found.append(name)
        return tuple(found)
    finally:
        _current.make_current(previous)


@functools.cache
def capabilities() -> tuple[str, ...]:
    """Every capability glfixed knows (its defaults table) and the four client arrays."""
    from glfixed.tracker import defaults

    names = _gl_names()
    caps = [names[c] for c in defaults.CAPABILITIES if c in names]
    return tuple(caps) + ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_TEXTURE_COORD_ARRAY")


@functools.cache
def dump() -> tuple[Call, ...]:
    """All queries, each once, in a fixed order."""
    from fuzz.families import FAMILIES

    calls = [Call(g, (E(p),), mesa="get") for p in glget_pnames() for g in _GETTERS]
    calls += [Call("glIsEnabled", (E(c),), mesa="get") for c in capabilities()]
    for family in FAMILIES:
        calls += family.queries()
    seen, out = set(), []
    for call in calls:
        key = (call.name, tuple(int(a) if isinstance(a, int) else a for a in call.args))
        if key not in seen:
            seen.add(key)
            out.append(call)
    return tuple(out)
