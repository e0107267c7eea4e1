"""Sequences written as text: what a mismatch prints turns back into calls.

``parse("[glEnable(GL_LIGHTING), glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0)]")``
gives the :class:`~fuzz.model.Call` list the fuzzer ran, with the helpers each side
needs taken from the table.  The regression corpus (tests/fuzz_regressions.py)
keeps the sequences that found mismatches in this form.
"""

from __future__ import annotations

from fuzz.model import Call, Data
from fuzz.values import Color3, Enum, INF, NAN, E
from glfixed import constants as C

_COLOR_COMMANDS = {"glLightfv", "glMaterialfv", "glLightModelfv"}


def _commands():
    from fuzz.families import FAMILIES

    table: dict[tuple[str, str | None], object] = {}
    for family in FAMILIES:
        for command in family.commands:
            table.setdefault((command.name, command.glfixed), command)
    return table


class _Namespace(dict):
    """Names in a sequence's text: GL constants as Enums, GL commands as Call makers."""

    def __init__(self) -> None:
        super().__init__(nan=NAN, inf=INF, data=lambda *a: Data(*a))
        self.table = _commands()
        helpers = {glfixed for _, glfixed in self.table if glfixed}
        for helper in helpers:
            self[helper] = self._helper(helper)

    def _helper(self, helper: str):
        def wrapped(command, *args):
            return self._call(command.name, args, helper)

        return wrapped

    def _call(self, name: str, args: tuple, glfixed: str | None = None) -> Call:
        command = self.table.get((name, glfixed))
        if name in _COLOR_COMMANDS:
            args = tuple(Color3(a) if isinstance(a, tuple) and len(a) == 3 else a for a in args)
        if command is not None:
            return command.call(tuple(args))
        mesa = "get" if name.startswith(("glGet", "glIs")) else None
        return Call(name, tuple(args), mesa=mesa, glfixed=glfixed)

    def __missing__(self, key: str):
        if key.startswith("GL_"):
            return E(key)
        if key.startswith("gl"):
            command = _Maker(self, key)
            return command
        raise KeyError(key)


class _Maker:
    def __init__(self, namespace: _Namespace, name: str) -> None:
        self.namespace, self.name = namespace, name

    def __call__(self, *args) -> Call:
        return self.namespace._call(self.name, args)


def parse(text: str) -> list[Call]:
    """The calls written in ``text`` (a Python list of calls, as a mismatch prints them)."""
    calls = eval(text, {"__builtins__": {}}, _Namespace())  # noqa: S307 - our own printed sequences
    return list(calls)


__all__ = ["parse", "Enum", "C"]
