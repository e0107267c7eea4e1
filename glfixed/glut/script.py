"""A scripted GLUT run: ``GLFIXED_GLUT_KEYS`` parsed into the keys, menu picks and mouse
events typed one per frame, and where ``GLFIXED_GLUT_FRAMES``/``_OUT``/``_NAME`` say the
frames go (the variables are described in :mod:`glfixed.glut`)."""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path

from glfixed.glut.constants import (
    GLUT_KEY_ALT_L, GLUT_KEY_ALT_R, GLUT_KEY_BEGIN, GLUT_KEY_CTRL_L, GLUT_KEY_CTRL_R, GLUT_KEY_DOWN, GLUT_KEY_END,
    GLUT_KEY_HOME, GLUT_KEY_INSERT, GLUT_KEY_LEFT, GLUT_KEY_NUM_LOCK, GLUT_KEY_PAGE_DOWN, GLUT_KEY_PAGE_UP,
    GLUT_KEY_RIGHT, GLUT_KEY_SHIFT_L, GLUT_KEY_SHIFT_R, GLUT_KEY_UP,
)
from glfixed.glut.menus import MenuPick, parse_menu_pick
from glfixed.glut.mouse import MOUSE_TOKEN, MouseEvent, parse_mouse_event

_SPECIAL_CODES = {
    **{f"F{i}": i for i in range(1, 13)},
    "LEFT": GLUT_KEY_LEFT, "UP": GLUT_KEY_UP, "RIGHT": GLUT_KEY_RIGHT, "DOWN": GLUT_KEY_DOWN,
    "PAGE_UP": GLUT_KEY_PAGE_UP, "PAGE_DOWN": GLUT_KEY_PAGE_DOWN, "HOME": GLUT_KEY_HOME,
    "END": GLUT_KEY_END, "INSERT": GLUT_KEY_INSERT, "NUM_LOCK": GLUT_KEY_NUM_LOCK,
    "BEGIN": GLUT_KEY_BEGIN, "SHIFT_L": GLUT_KEY_SHIFT_L, "SHIFT_R": GLUT_KEY_SHIFT_R,
    "CTRL_L": GLUT_KEY_CTRL_L, "CTRL_R": GLUT_KEY_CTRL_R, "ALT_L": GLUT_KEY_ALT_L,
    "ALT_R": GLUT_KEY_ALT_R,
}
_CHAR_TOKENS = {"ESC": "\x1b", "ESCAPE": "\x1b", "ENTER": "\r", "RETURN": "\r", "TAB": "\t",
                "BACKSPACE": "\b", "DELETE": "\x7f", "SPACE": " ", "LT": "<", "NONE": ""}


def parse_keys(text: str) -> list[str | MenuPick | MouseEvent]:
    """``GLFIXED_GLUT_KEYS`` as a list of keys: 1-character strings, special-key names,
    menu selections (:class:`~glfixed.glut.menus.MenuPick`) and mouse events
    (:class:`~glfixed.glut.mouse.MouseEvent`)."""
    keys: list[str | MenuPick | MouseEvent] = []
    for token in re.finditer(r"<[Mm][Ee][Nn][Uu]:([^>]*)>|" + MOUSE_TOKEN + r"|<([A-Za-z0-9_]+)>|(.)", text, re.DOTALL):
        menu, action, arguments, name, char = token.groups()
        if menu is not None:
            keys.append(parse_menu_pick(menu))
        elif action is not None:
            keys.append(parse_mouse_event(action, arguments))
        elif char is not None:
            keys.append(char)
        elif name.upper() in _SPECIAL_CODES:
            keys.append(name.upper())
        elif name.upper() in _CHAR_TOKENS:
            keys.append(_CHAR_TOKENS[name.upper()])
        else:
            raise ValueError(f"GLFIXED_GLUT_KEYS: unknown key <{name}>")
    return keys


class Script:
    """A recorded run: frames, keys and where the PNGs go (from the environment)."""

    def __init__(self, frames: int | None, keys: list[str | MenuPick | MouseEvent], out: Path, name: str) -> None:
        self.frames, self.keys, self.out, self.name = frames, keys, out, name

    @classmethod
    def from_environment(cls, headless: bool) -> Script | None:
        env = os.environ
        keys = parse_keys(env.get("GLFIXED_GLUT_KEYS", ""))
        frames_text = env.get("GLFIXED_GLUT_FRAMES", "").strip()
        if not headless and not frames_text and not keys:
            return None
        frames = int(frames_text) if frames_text else max(1, len(keys))
        name = env.get("GLFIXED_GLUT_NAME") or _program_name()
        return cls(frames, keys, Path(env.get("GLFIXED_GLUT_OUT") or "out"), name)

    def path(self, frame: int) -> Path:
        return self.out / f"{self.name}_{frame:03d}.png"


def _program_name() -> str:
    argv0 = sys.argv[0] if sys.argv else ""
    if not argv0 or argv0 in ("-c", "-m", "-"):
        return "glut"
    return Path(argv0).stem or "glut"
