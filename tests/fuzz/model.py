"""What the table is made of: calls, commands, families.

A :class:`Call` is one GL call with concrete arguments.  A :class:`Command`
draws calls of one GL command.  A :class:`Family` groups the commands that write
one part of GL's state with the queries that read it back.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from hypothesis import strategies as st

from fuzz.values import Color3, code


@dataclass(frozen=True)
class Data:
    """A client array argument (pixels, vertex data), made afresh for each side.

    It prints as the helper call that makes it (``data(...)`` in
    :mod:`fuzz.helpers`), so a snippet stays short.
    """

    dtype: str
    shape: tuple[int, ...]
    seed: int
    lo: float = 0.0
    hi: float = 1.0

    def array(self) -> np.ndarray:
        from fuzz.helpers import data

        return data(self.dtype, self.shape, self.seed, self.lo, self.hi)

    def __repr__(self) -> str:
        bounds = "" if (self.lo, self.hi) == (0.0, 1.0) else f", {self.lo!r}, {self.hi!r}"
        return f"data({self.dtype!r}, {self.shape!r}, {self.seed}{bounds})"


def materialize(value):
    """The value a side passes: a fresh array for :class:`Data`, the value itself otherwise."""
    if isinstance(value, Data):
        return value.array()
    if isinstance(value, tuple) and any(isinstance(v, Data) for v in value):
        return tuple(materialize(v) for v in value)
    return value


def source(value) -> str:
    return repr(value) if isinstance(value, Data) else code(value)


@dataclass(frozen=True)
class Call:
    """One GL call: the same name and arguments on both sides unless ``mesa``/``glfixed``
    name a helper (:mod:`fuzz.helpers`) that spells it for that side."""

    name: str
    args: tuple = ()
    #: helper names that make the call on each side, when PyOpenGL's or glfixed's
    #: plain spelling cannot (PyOpenGL refuses some invalid arguments itself)
    mesa: str | None = None
    glfixed: str | None = None

    def source(self, side: str) -> str:
        helper = self.mesa if side == "mesa" else self.glfixed
        args = ", ".join(source(a) for a in self.args)
        if helper:
            return f"{helper}({self.name}, {args})" if args else f"{helper}({self.name})"
        return f"{self.name}({args})"

    def __repr__(self) -> str:
        return self.source("glfixed")


@dataclass(frozen=True)
class Command:
    """A GL command: the strategy that draws its argument tuples."""

    name: str
    args: st.SearchStrategy[tuple] = field(default_factory=lambda: st.just(()))
    #: GL allows it between glBegin and glEnd (the generator favours these there)
    in_begin: bool = False
    mesa: str | None = None
    glfixed: str | None = None

    def calls(self) -> st.SearchStrategy[Call]:
        return self.args.map(self.call)

    def call(self, args: tuple) -> Call:
        mesa = self.mesa
        if mesa is None and any(isinstance(a, Color3) for a in args):
            mesa = "pad_color"
        return Call(self.name, tuple(args), mesa, self.glfixed)


@dataclass(frozen=True)
class Family:
    """One part of GL's state: the commands that write it and the queries that read it back.

    ``touches`` names the state in the words of the GL 2.1 state tables, for
    people; ``queries`` is what the fuzzer reads on both sides after every
    sequence (the union over all families is the state dump).
    """

    name: str
    commands: tuple[Command, ...]
    touches: str = ""
    queries: Callable[[], list[Call]] = field(default=lambda: [])
