"""Display lists: names, and the recorded calls each holds (GL 2.1 section 5.4).

A list holds opaque calls ``(command, args, kwargs)`` that the GL layer
recorded between glNewList and glEndList; glCallList runs them again, so every
command takes the state current at the call, as GL's lists do.
"""

from __future__ import annotations

from collections.abc import Callable

from glfixed.constants import (
    GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_OUT_OF_MEMORY,
)
from glfixed.errors import GLError
from glfixed.tracker import defaults
#: GL_MAX_LIST_NESTING: glCallList deeper than this is ignored (GL's minimum, Mesa's value)
MAX_LIST_NESTING = 64

Call = tuple[Callable, tuple, dict]


class DisplayLists:
    """All display lists of a context, and the one being compiled."""

    def __init__(self) -> None:
        self.lists: dict[int, list[Call]] = {}
        self._highest = 0  # the largest name ever used: glGenLists hands out names above it, as Mesa does
        self.compiling: int | None = None  # the name glNewList opened
        self.execute = False  # GL_COMPILE_AND_EXECUTE
        self._buffer: list[Call] = []
        self.depth = 0  # glCallList nesting while replaying
        self.base = 0  # glListBase
        self._called: dict[int, bool] = {}  # called since compiled: once (False), or more and kept (True)

    def gen(self, count: int) -> int:
        """glGenLists: the first of ``count`` consecutive unused names (0 if none).

        GL only asks for unused names; like Mesa, glfixed gives the ones after the
        largest name ever used, so deleted names are not handed out again.
        """
        if count < 0:
            raise GLError(GL_INVALID_VALUE, "glGenLists: negative range")
        if count == 0:
            return 0
        first = self._highest + 1
        if first + count - 1 > defaults.MAX_NAME or count * 64 > defaults.MAX_ALLOCATION_BYTES:
            raise GLError(GL_OUT_OF_MEMORY, f"glGenLists: {count} names do not fit")
        # GL 2.1 section 5.4: the names become empty display lists (glIsList is true for them)
        self.lists.update({name: [] for name in range(first, first + count)})
        self._highest = first + count - 1
        return first

    def delete(self, first: int, count: int) -> None:
        if count < 0:
            raise GLError(GL_INVALID_VALUE, "glDeleteLists: negative range")
        for name in [n for n in self.lists if first <= n < first + count]:  # not the whole range: it may be 2^31
            del self.lists[name]
            self._called.pop(name, None)

    def is_list(self, name: int) -> bool:
        return name in self.lists

    def begin(self, name: int, mode: int) -> None:
        if name == 0:
            raise GLError(GL_INVALID_VALUE, "glNewList: list 0 does not exist")
        if mode not in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
            raise GLError(GL_INVALID_ENUM, f"glNewList: mode {int(mode):#x}")
        if self.compiling is not None:
            raise GLError(GL_INVALID_OPERATION, "glNewList inside glNewList/glEndList")
        self.compiling, self.execute, self._buffer = int(name), mode == GL_COMPILE_AND_EXECUTE, []

    def end(self) -> None:
        if self.compiling is None:
            raise GLError(GL_INVALID_OPERATION, "glEndList without glNewList")
        self.lists[self.compiling] = self._buffer
        self._called.pop(self.compiling, None)
        self._highest = max(self._highest, self.compiling)
        self.compiling, self._buffer = None, []

    def intercept(self, command: Callable, args: tuple, kwargs: dict | None = None) -> bool:
        """Record a call made while a list compiles; True when it must not run now.

        Calls made by a list being replayed are not recorded again.
        """
        if self.compiling is None or self.depth:
            return False
        self._buffer.append((command, args, kwargs or {}))
        return not self.execute

    def calls(self, name: int, compile_calls: Callable[[list[Call]], list[Call]] | None = None) -> list[Call]:
        """The calls of list ``name`` (none for an unknown name, as GL ignores it).  At the
        list's second call since it was compiled, ``compile_calls`` turns its calls into
        the ones it keeps: a list compiled anew for each call never pays for that."""
        name = int(name)
        calls = self.lists.get(name)
        if calls is None or compile_calls is None:
            return calls if calls is not None else []
        called = self._called.get(name)
        if called is None:
            self._called[name] = False
        elif not called:
            calls = self.lists[name] = compile_calls(calls)
            self._called[name] = True
        return calls
