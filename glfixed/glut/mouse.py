"""Mouse events in a scripted GLUT run: the ``<CLICK:...>``, ``<PRESS:...>``,
``<RELEASE:...>`` and ``<MOVE:...>`` tokens of ``GLFIXED_GLUT_KEYS``.

Each token is one frame's event, as a key is (see :mod:`glfixed.glut`)::

    <CLICK:X,Y>           left button down, then up, at window pixel (X, Y)
    <CLICK:BUTTON:X,Y>    BUTTON: LEFT, MIDDLE, RIGHT, WHEEL_UP or WHEEL_DOWN (or 0-4)
    <PRESS:BUTTON:X,Y>    only down (a drag starts)
    <RELEASE:BUTTON:X,Y>  only up
    <MOVE:X,Y>            the pointer moves to (X, Y): the motion callback while a button
                          is down, the passive-motion callback otherwise

(X, Y) are what GLUT's callbacks receive: pixels from the window's top-left corner.
The mouse callback gets ``(button, GLUT_DOWN or GLUT_UP, x, y)``.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

MOUSE_BUTTONS = {"LEFT": 0, "MIDDLE": 1, "RIGHT": 2, "WHEEL_UP": 3, "WHEEL_DOWN": 4}
#: the token syntax, for GLFIXED_GLUT_KEYS' parser
MOUSE_TOKEN = r"<(?i:(CLICK|PRESS|RELEASE|MOVE)):([^>]*)>"


@dataclass(frozen=True)
class MouseEvent:
    """One scripted pointer event: ``action`` "click", "press", "release" or "move"."""

    action: str
    button: int
    x: int
    y: int
    token: str

    def deliver(self, mouse: Callable[[int, bool, int, int], None], motion: Callable[[int, int, bool], None],
                held: set[int]) -> None:
        """Run it: ``mouse(button, pressed, x, y)``, ``motion(x, y, dragging)``; ``held`` are
        the buttons down (updated)."""
        if self.action == "move":
            motion(self.x, self.y, bool(held))
            return
        if self.action in ("click", "press"):
            held.add(self.button)
            mouse(self.button, True, self.x, self.y)
        if self.action in ("click", "release"):
            held.discard(self.button)
            mouse(self.button, False, self.x, self.y)


def parse_mouse_event(action: str, arguments: str) -> MouseEvent:
    """The event of ``<ACTION:arguments>``; ValueError saying what is wrong."""
    token = f"<{action}:{arguments}>"
    action = action.lower()
    parts = [p.strip() for p in arguments.split(":")]
    button = MOUSE_BUTTONS["LEFT"]
    if len(parts) == 2 and action != "move":
        name = parts[0].upper()
        if name.isdigit() and int(name) in MOUSE_BUTTONS.values():
            button = int(name)
        elif name in MOUSE_BUTTONS:
            button = MOUSE_BUTTONS[name]
        else:
            raise ValueError(f"GLFIXED_GLUT_KEYS: {token}: unknown button {parts[0]!r} "
                             f"(use {', '.join(MOUSE_BUTTONS)} or 0-4)")
        parts = parts[1:]
    elif action == "press" or action == "release":
        if len(parts) != 2:
            raise ValueError(f"GLFIXED_GLUT_KEYS: {token}: give the button, as <{action.upper()}:LEFT:X,Y>")
    if len(parts) != 1 or not re.fullmatch(r"\s*-?\d+\s*,\s*-?\d+\s*", parts[0]):
        raise ValueError(f"GLFIXED_GLUT_KEYS: {token}: the position must be X,Y in window pixels")
    x, y = (int(v) for v in parts[0].split(","))
    return MouseEvent(action, -1 if action == "move" else button, x, y, token)
