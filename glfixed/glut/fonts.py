"""GLUT's bitmap and stroke fonts with freeglut's glyphs and metrics.

A bitmap character is one glBitmap of freeglut's glyph (width = advance, the
font's height, origin (xorig, yorig)) that moves the raster position by the
advance; a stroke character is GL_LINE_STRIPs in the font's units (about 152
high) followed by ``glTranslatef(advance, 0, 0)``.  ``glutBitmapString`` and
``glutStrokeString`` start a new line at ``\\n`` (back by the line's length, down
by the font's height), as freeglut does.  The glyph data is freeglut 3.4's,
read from its library once (:mod:`glfixed.glut.font_data`).

Fonts are the constants ``GLUT_BITMAP_8_BY_13``, ``GLUT_BITMAP_9_BY_15``,
``GLUT_BITMAP_TIMES_ROMAN_10``, ``GLUT_BITMAP_TIMES_ROMAN_24``,
``GLUT_BITMAP_HELVETICA_10``, ``_12``, ``_18``, ``GLUT_STROKE_ROMAN`` and
``GLUT_STROKE_MONO_ROMAN``.  Characters are ints (``ord(c)``) or one-character
strings; strings are ``str`` (Latin-1) or ``bytes``.  A font of the wrong kind
warns and draws nothing, as freeglut does.
"""

from __future__ import annotations

import base64
import struct
import warnings
import zlib
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from glfixed.glut import font_data
from glfixed.constants import GL_LINE_STRIP
from glfixed.gl.matrices import glTranslatef
from glfixed.gl.raster import bitmap_mask
from glfixed.gl.vertices import glBegin, glEnd, glVertex2f

__all__ = [
    "GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10", "GLUT_BITMAP_TIMES_ROMAN_24",
    "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18",
    "GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN",
    "glutBitmapCharacter", "glutBitmapString", "glutBitmapWidth", "glutBitmapLength", "glutBitmapHeight",
    "glutStrokeCharacter", "glutStrokeString", "glutStrokeWidth", "glutStrokeWidthf",
    "glutStrokeLength", "glutStrokeLengthf", "glutStrokeHeight",
]


def _unblob(parts: tuple[str, ...]) -> bytes:
    return zlib.decompress(base64.b64decode("".join(parts)))


@dataclass(frozen=True)
class BitmapGlyph:
    """One character of a bitmap font: its advance and its image ((height, width) bool,
    row 0 at the bottom)."""

    advance: int
    image: np.ndarray


class BitmapFont:
    """A GLUT bitmap font (the value of ``GLUT_BITMAP_*``)."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.x_font, self.height, self.xorig, self.yorig, self._blob = font_data.BITMAP_FONTS[name]

    def __repr__(self) -> str:
        return f"GLUT_BITMAP_{self.name}"

    @cached_property
    def glyphs(self) -> tuple[BitmapGlyph, ...]:
        raw, glyphs, at = _unblob(self._blob), [], 0
        for _ in range(256):
            width = raw[at]
            row_bytes = (width + 7) // 8
            rows = np.frombuffer(raw, np.uint8, self.height * row_bytes, at + 1).reshape(self.height, row_bytes)
            image = np.unpackbits(rows, axis=1, bitorder="big")[:, :width].astype(bool)
            image.flags.writeable = False
            glyphs.append(BitmapGlyph(width, image))
            at += 1 + self.height * row_bytes
        return tuple(glyphs)


@dataclass(frozen=True)
class StrokeGlyph:
    """One character of a stroke font: its advance and its line strips ((n, 2) float32 each)."""

    advance: float
    strips: tuple[np.ndarray, ...]


class StrokeFont:
    """A GLUT stroke font (the value of ``GLUT_STROKE_*``)."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.font_name, self.height, self._blob = font_data.STROKE_FONTS[name]

    def __repr__(self) -> str:
        return f"GLUT_STROKE_{self.name}"

    @cached_property
    def glyphs(self) -> tuple[StrokeGlyph | None, ...]:
        raw, glyphs, at = _unblob(self._blob), [], 0
        while at < len(raw):
            present = raw[at]
            at += 1
            if not present:
                glyphs.append(None)
                continue
            advance, count = struct.unpack_from("<fH", raw, at)
            at += 6
            strips = []
            for _ in range(count):
                (n,) = struct.unpack_from("<H", raw, at)
                strips.append(np.frombuffer(raw, "<f4", 2 * n, at + 2).reshape(n, 2).astype(np.float32))
                at += 2 + 8 * n
            glyphs.append(StrokeGlyph(float(advance), tuple(strips)))
        return tuple(glyphs)


GLUT_BITMAP_8_BY_13 = BitmapFont("8_BY_13")
GLUT_BITMAP_9_BY_15 = BitmapFont("9_BY_15")
GLUT_BITMAP_TIMES_ROMAN_10 = BitmapFont("TIMES_ROMAN_10")
GLUT_BITMAP_TIMES_ROMAN_24 = BitmapFont("TIMES_ROMAN_24")
GLUT_BITMAP_HELVETICA_10 = BitmapFont("HELVETICA_10")
GLUT_BITMAP_HELVETICA_12 = BitmapFont("HELVETICA_12")
GLUT_BITMAP_HELVETICA_18 = BitmapFont("HELVETICA_18")
GLUT_STROKE_ROMAN = StrokeFont("ROMAN")
GLUT_STROKE_MONO_ROMAN = StrokeFont("MONO_ROMAN")


def _code(character) -> int:
    if isinstance(character, (str, bytes, bytearray)):
        if len(character) != 1:
            raise TypeError(f"a GLUT character is an int or one character, not {character!r}")
        return ord(character)
    return int(character)


def _codes(string) -> list[int]:
    """The bytes of a GLUT string up to its first NUL (as freeglut reads a C string)."""
    data = string.encode("latin-1") if isinstance(string, str) else bytes(string)
    return list(data.split(b"\0", 1)[0])


def _bitmap_font(font, command: str) -> BitmapFont | None:
    if isinstance(font, BitmapFont):
        return font
    warnings.warn(f"{command}: bitmap font {font!r} not found (a stroke font?)", stacklevel=3)
    return None


def _stroke_font(font, command: str) -> StrokeFont | None:
    if isinstance(font, StrokeFont):
        return font
    warnings.warn(f"{command}: stroke font {font!r} not found (a bitmap font?)", stacklevel=3)
    return None


# -- bitmap fonts ----------------------------------------------------------------------
def _draw_glyph(font: BitmapFont, code: int) -> int:
    glyph = font.glyphs[code]
    bitmap_mask(glyph.advance, font.height, font.xorig, font.yorig, float(glyph.advance), 0.0, glyph.image)
    return glyph.advance


def glutBitmapCharacter(font, character) -> None:
    """Draw one character (1-255) at the raster position and advance it."""
    f = _bitmap_font(font, "glutBitmapCharacter")
    code = _code(character)
    if f is not None and 1 <= code < 256:
        _draw_glyph(f, code)


def glutBitmapString(font, string) -> None:
    """Draw a string; ``\\n`` moves back to where the line started and down one line."""
    f = _bitmap_font(font, "glutBitmapString")
    if f is None:
        return
    x = 0.0
    for code in _codes(string):
        if code == 0x0A:
            bitmap_mask(0, 0, 0.0, 0.0, -x, float(-f.height), np.zeros((0, 0), bool))
            x = 0.0
        else:
            x += _draw_glyph(f, code)


def glutBitmapWidth(font, character) -> int:
    """The advance of a character in pixels (0 outside 1-255)."""
    f = _bitmap_font(font, "glutBitmapWidth")
    code = _code(character)
    return f.glyphs[code].advance if f is not None and 0 < code < 256 else 0


def glutBitmapLength(font, string) -> int:
    """The width in pixels of the longest line of ``string``."""
    f = _bitmap_font(font, "glutBitmapLength")
    if f is None:
        return 0
    longest = line = 0
    for code in _codes(string):
        if code == 0x0A:
            longest, line = max(longest, line), 0
        else:
            line += f.glyphs[code].advance
    return max(longest, line)


def glutBitmapHeight(font) -> int:
    """The font's line height in pixels."""
    f = _bitmap_font(font, "glutBitmapHeight")
    return f.height if f is not None else 0


# -- stroke fonts ------------------------------------------------------------------------
def _stroke(glyph: StrokeGlyph) -> None:
    for strip in glyph.strips:
        glBegin(GL_LINE_STRIP)
        for x, y in strip:
            glVertex2f(x, y)
        glEnd()
    glTranslatef(glyph.advance, 0.0, 0.0)


def _stroke_glyph(f: StrokeFont, code: int) -> StrokeGlyph | None:
    return f.glyphs[code] if 0 <= code < len(f.glyphs) else None


def glutStrokeCharacter(font, character) -> None:
    """Draw one character (0-127) as line strips at the origin, then translate by its advance."""
    f = _stroke_font(font, "glutStrokeCharacter")
    glyph = _stroke_glyph(f, _code(character)) if f is not None else None
    if glyph is not None:
        _stroke(glyph)


def glutStrokeString(font, string) -> None:
    """Draw a string; ``\\n`` translates back by the line's length and down by the font's height."""
    f = _stroke_font(font, "glutStrokeString")
    if f is None:
        return
    length = np.float32(0.0)  # freeglut sums the advances in float
    for code in _codes(string):
        if code >= len(f.glyphs):
            continue
        if code == 0x0A:
            glTranslatef(-float(length), -f.height, 0.0)
            length = np.float32(0.0)
            continue
        glyph = f.glyphs[code]
        if glyph is not None:
            _stroke(glyph)
            length = np.float32(length + np.float32(glyph.advance))


def glutStrokeWidthf(font, character) -> float:
    """A character's advance in the font's units (0 for none)."""
    f = _stroke_font(font, "glutStrokeWidth")
    glyph = _stroke_glyph(f, _code(character)) if f is not None else None
    return glyph.advance if glyph is not None else 0.0


def glutStrokeWidth(font, character) -> int:
    """:func:`glutStrokeWidthf` rounded as freeglut does: int(width + 0.5)."""
    return int(np.float32(glutStrokeWidthf(font, character)) + np.float32(0.5))


def glutStrokeLengthf(font, string) -> float:
    """The length of the longest line of ``string`` in the font's units."""
    f = _stroke_font(font, "glutStrokeLength")
    if f is None:
        return 0.0
    longest = line = np.float32(0.0)
    for code in _codes(string):
        if code >= len(f.glyphs):
            continue
        if code == 0x0A:
            longest, line = max(longest, line), np.float32(0.0)
        elif f.glyphs[code] is not None:
            line = np.float32(line + np.float32(f.glyphs[code].advance))  # freeglut sums in float
    return float(max(longest, line))


def glutStrokeLength(font, string) -> int:
    """:func:`glutStrokeLengthf` rounded as freeglut does: int(length + 0.5)."""
    return int(np.float32(glutStrokeLengthf(font, string)) + np.float32(0.5))


def glutStrokeHeight(font) -> float:
    """The font's height in its units (freeglut's 152.381 for both stroke fonts)."""
    f = _stroke_font(font, "glutStrokeHeight")
    return f.height if f is not None else 0.0
