"""The screen a headless GLUT window pretends to be on, for ``glutFullScreen`` and
``glutGet(GLUT_SCREEN_WIDTH/HEIGHT)``: ``GLFIXED_GLUT_SCREEN=WIDTHxHEIGHT``, by default
1024x768 (the screen of the Xvfb server the freeglut comparisons run on, where a
full-screen freeglut window takes the whole screen)."""

from __future__ import annotations

import os
import re

DEFAULT_SCREEN = (1024, 768)


def headless_screen_size() -> tuple[int, int]:
    """(width, height) of the virtual screen, from ``GLFIXED_GLUT_SCREEN``."""
    text = os.environ.get("GLFIXED_GLUT_SCREEN", "").strip()
    if not text:
        return DEFAULT_SCREEN
    match = re.fullmatch(r"(\d+)x(\d+)", text)
    if not match or int(match.group(1)) < 1 or int(match.group(2)) < 1:
        raise ValueError(f"GLFIXED_GLUT_SCREEN={text!r}: give the screen as WIDTHxHEIGHT, e.g. 1024x768")
    return int(match.group(1)), int(match.group(2))
