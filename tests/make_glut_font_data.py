"""Read freeglut's bitmap and stroke fonts out of the system's libglut and write
``glfixed/glut/font_data.py``.

    python tests/make_glut_font_data.py [OUTPUT]

freeglut 3 (Debian's ``libglut3.12``) exports its font tables as data symbols
(``fgFontFixed8x13`` ... ``fgStrokeMonoRoman``); this script reads them with ctypes,
using the layout of freeglut's ``SFG_Font`` / ``SFG_StrokeFont`` structures, and
stores them compactly (see :mod:`glfixed.glut.font_data` for the byte layout).
``tests/test_glut_fonts.py`` checks that the shipped file equals what this reads.
"""

from __future__ import annotations

import base64
import ctypes
import ctypes.util
import struct
import sys
import textwrap
import zlib
from pathlib import Path

#: glfixed's name of each font -> freeglut's symbol
BITMAP_SYMBOLS = {
    "8_BY_13": "fgFontFixed8x13", "9_BY_15": "fgFontFixed9x15",
    "TIMES_ROMAN_10": "fgFontTimesRoman10", "TIMES_ROMAN_24": "fgFontTimesRoman24",
    "HELVETICA_10": "fgFontHelvetica10", "HELVETICA_12": "fgFontHelvetica12", "HELVETICA_18": "fgFontHelvetica18",
}
STROKE_SYMBOLS = {"ROMAN": "fgStrokeRoman", "MONO_ROMAN": "fgStrokeMonoRoman"}


class _BitmapFont(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("quantity", ctypes.c_int), ("height", ctypes.c_int),
                ("characters", ctypes.POINTER(ctypes.POINTER(ctypes.c_ubyte))),
                ("xorig", ctypes.c_float), ("yorig", ctypes.c_float)]


class _StrokeVertex(ctypes.Structure):
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float)]


class _StrokeStrip(ctypes.Structure):
    _fields_ = [("number", ctypes.c_int), ("vertices", ctypes.POINTER(_StrokeVertex))]


class _StrokeChar(ctypes.Structure):
    _fields_ = [("right", ctypes.c_float), ("number", ctypes.c_int), ("strips", ctypes.POINTER(_StrokeStrip))]


class _StrokeFont(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("quantity", ctypes.c_int), ("height", ctypes.c_float),
                ("characters", ctypes.POINTER(ctypes.POINTER(_StrokeChar)))]


def load_freeglut() -> ctypes.CDLL:
    name = ctypes.util.find_library("glut") or "libglut.so.3"
    try:
        return ctypes.CDLL(name)
    except OSError as error:
        raise SystemExit(f"cannot load freeglut ({name}): install it (Debian: apt install libglut3.12)") from error


def read_bitmap_fonts(lib: ctypes.CDLL) -> dict[str, dict]:
    """name -> {"name", "height", "xorig", "yorig", "glyphs": [bytes per character]}; a
    glyph's bytes are freeglut's: its width, then height rows of ceil(width/8) bytes,
    bottom row first, most significant bit leftmost."""
    fonts = {}
    for name, symbol in BITMAP_SYMBOLS.items():
        font = _BitmapFont.in_dll(lib, symbol)
        glyphs = []
        for code in range(font.quantity):
            face = font.characters[code]
            width = face[0]
            glyphs.append(bytes(face[i] for i in range(1 + font.height * ((width + 7) // 8))))
        fonts[name] = {"name": font.name.decode(), "height": font.height, "xorig": font.xorig,
                       "yorig": font.yorig, "glyphs": glyphs}
    return fonts


def read_stroke_fonts(lib: ctypes.CDLL) -> dict[str, dict]:
    """name -> {"name", "height", "characters": [None or (right, [[(x, y), ...] per strip])]},
    every number a float32 as freeglut holds it."""
    fonts = {}
    for name, symbol in STROKE_SYMBOLS.items():
        font = _StrokeFont.in_dll(lib, symbol)
        characters = []
        for code in range(font.quantity):
            pointer = font.characters[code]
            if not pointer:
                characters.append(None)
                continue
            char = pointer.contents
            strips = [[(char.strips[s].vertices[v].x, char.strips[s].vertices[v].y)
                       for v in range(char.strips[s].number)] for s in range(char.number)]
            characters.append((char.right, strips))
        fonts[name] = {"name": font.name.decode(), "height": font.height, "characters": characters}
    return fonts


def encode_bitmap(font: dict) -> bytes:
    return b"".join(font["glyphs"])


def encode_stroke(font: dict) -> bytes:
    out = bytearray()
    for char in font["characters"]:
        if char is None:
            out += struct.pack("<B", 0)
            continue
        right, strips = char
        out += struct.pack("<BfH", 1, right, len(strips))
        for strip in strips:
            out += struct.pack("<H", len(strip))
            for x, y in strip:
                out += struct.pack("<ff", x, y)
    return bytes(out)


def _blob(data: bytes) -> str:
    text = base64.b64encode(zlib.compress(data, 9)).decode()
    return "(\n" + "\n".join(f'        "{line}"' for line in textwrap.wrap(text, 96)) + "\n    )"


HEADER = '''"""freeglut's bitmap and stroke fonts, as glfixed ships them (generated: do not edit).

Written by ``tests/make_glut_font_data.py`` from the font tables of freeglut {version}
(``libglut``'s ``fgFontFixed8x13`` ... ``fgStrokeMonoRoman``); ``tests/test_glut_fonts.py``
checks it against the system's freeglut.  Each blob is base64 of zlib-compressed bytes:

* a bitmap font: for each of its 256 characters, freeglut's glyph: the width (one byte,
  also the advance), then ``HEIGHT`` rows of ceil(width / 8) bytes, bottom row first,
  most significant bit leftmost (glBitmap with GL_UNPACK_ALIGNMENT 1);
* a stroke font: for each of its characters, a byte 0 (no glyph) or 1, then the
  advance (float32), the number of strips (uint16), and per strip its number of
  vertices (uint16) and their (x, y) (float32 pairs); little-endian.

The font data is freeglut's, under freeglut's licence:

Copyright (c) 1999-2000 Pawel W. Olszta. All Rights Reserved.
Written by Pawel W. Olszta, <olszta@sourceforge.net>

Permission is hereby granted, free of charge, to any person obtaining a
copy of this software and associated documentation files (the "Software"),
to deal in the Software without restriction, including without limitation
the rights to use, copy, modify, merge, publish, distribute, sublicense,
and/or sell copies of the Software, and to permit persons to whom the
Software is furnished to do so, subject to the following conditions:

The above copyright notice and this permission notice shall be included
in all copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS
OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT.  IN NO EVENT SHALL
PAWEL W. OLSZTA BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER
IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN
CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.

(The bitmap glyphs come from the X11 fonts named in each font's ``name``.)
"""
'''


def render_module(bitmaps: dict[str, dict], strokes: dict[str, dict], version: str) -> str:
    lines = [HEADER.format(version=version), "",
             "#: name -> (X font name, height, xorig, yorig, glyph table blob)", "BITMAP_FONTS = {"]
    for name, font in bitmaps.items():
        lines.append(f'    "{name}": ("{font["name"]}", {font["height"]}, {font["xorig"]!r}, {font["yorig"]!r}, '
                     f"{_blob(encode_bitmap(font))}),")
    lines += ["}", "", "#: name -> (font name, height (float32), character table blob)", "STROKE_FONTS = {"]
    for name, font in strokes.items():
        height = struct.unpack("<f", struct.pack("<f", font["height"]))[0]
        lines.append(f'    "{name}": ("{font["name"]}", {height!r}, {_blob(encode_stroke(font))}),')
    lines.append("}")
    return "\n".join(lines) + "\n"


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "glfixed" / "glut" / "font_data.py"
    lib = load_freeglut()
    out.write_text(render_module(read_bitmap_fonts(lib), read_stroke_fonts(lib), "3.4 (libglut.so.3.12)"))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
