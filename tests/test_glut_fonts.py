"""GLUT's bitmap and stroke fonts: freeglut's glyphs bit for bit and its metrics.

* The data glfixed ships (``glfixed/glut/font_data.py``) equals what
  ``tests/make_glut_font_data.py`` reads from the system's freeglut now.
* ``tests/glut_font_sheet.py`` draws every character of every font and prints every
  metric; run on real freeglut + Mesa under Xvfb and again with glfixed's imports
  (headless), the bitmap frames match within 1 LSB (0 pixels over), the stroke frames
  but for 0.01% of pixels (line rasterization ties), and the metrics exactly.
* By hand: a character is a glBitmap with freeglut's origin and advance; strings
  start new lines at ``\\n``; the wrong kind of font warns and draws nothing; the
  font commands work inside display lists.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest

import glfixed
import glfixed.gl as G
import glfixed.glut as GLUT
from _glut_helpers import Xvfb, load_png, run
from glfixed.glut.fonts import BitmapFont, StrokeFont
from glfixed.testing import assert_images_close

HERE = Path(__file__).parent
SHEET = HERE / "glut_font_sheet.py"


@pytest.mark.needs("glut")
def test_shipped_font_data_is_the_system_freeglut():
    import make_glut_font_data as gen

    lib = gen.load_freeglut()
    bitmaps, strokes = gen.read_bitmap_fonts(lib), gen.read_stroke_fonts(lib)
    for name, font in bitmaps.items():
        ours = BitmapFont(name)
        assert (ours.height, ours.xorig, ours.yorig, ours.x_font) == (font["height"], font["xorig"], font["yorig"],
                                                                      font["name"]), name
        assert len(ours.glyphs) == 256
        for code, (glyph, face) in enumerate(zip(ours.glyphs, font["glyphs"])):
            assert glyph.advance == face[0], (name, code)
            rows = np.frombuffer(face[1:], np.uint8).reshape(font["height"], -1)
            bits = np.unpackbits(rows, axis=1)[:, : face[0]].astype(bool)
            assert np.array_equal(glyph.image, bits), (name, code)
    for name, font in strokes.items():
        ours = StrokeFont(name)
        assert np.float32(ours.height) == np.float32(font["height"])
        assert len(ours.glyphs) == len(font["characters"])
        for code, (glyph, char) in enumerate(zip(ours.glyphs, font["characters"])):
            if char is None:
                assert glyph is None, (name, code)
                continue
            assert np.float32(glyph.advance) == np.float32(char[0]), (name, code)
            assert [s.tolist() for s in glyph.strips] == [[list(v) for v in strip] for strip in
                                                         [[(np.float32(x), np.float32(y)) for x, y in s] for s in char[1]]]
    assert (HERE.parent / "glfixed" / "glut" / "font_data.py").read_text() == gen.render_module(
        bitmaps, strokes, "3.4 (libglut.so.3.12)"), "regenerate with: python tests/make_glut_font_data.py"


@pytest.mark.needs("legacy", "glut", "xvfb")
def test_font_sheet_matches_freeglut(tmp_path):
    from test_glut_programs import DRIVER, swap_imports

    frames = 9
    server = Xvfb()
    try:
        real = run([str(DRIVER), str(SHEET), str(tmp_path / "freeglut"), str(frames)], tmp_path,
                   DISPLAY=server.display, PYOPENGL_PLATFORM=None)
    finally:
        server.stop()
    assert real.returncode == 0, f"freeglut run failed:\n{real.stdout}\n{real.stderr}"
    swapped = tmp_path / SHEET.name
    swapped.write_text(swap_imports(SHEET.read_text()))
    ours = run([str(swapped)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_FRAMES=str(frames),
               GLFIXED_GLUT_OUT=str(tmp_path / "glfixed"))
    assert ours.returncode == 0, f"glfixed run failed:\n{ours.stdout}\n{ours.stderr}"
    expected_metrics = [json.loads(line) for line in real.stdout.splitlines() if line.startswith("{")]
    actual_metrics = [json.loads(line) for line in ours.stdout.splitlines() if line.startswith("{")]
    assert len(expected_metrics) == frames
    for e, a in zip(expected_metrics, actual_metrics):
        assert a == e, e["font"]
    for frame in range(frames):
        expected = load_png(tmp_path / "freeglut" / f"frame_{frame:03d}.png")
        actual = load_png(tmp_path / "glfixed" / f"{SHEET.stem}_{frame:03d}.png")
        assert (expected[..., 0] > 0).sum() > 1000, "freeglut drew no text"
        # stroke frames are lines, drawn by glfixed's line path: where a diagonal stroke
        # passes exactly between pixel centres (a diamond-exit tie) 4 of 172800 pixels
        # fall on the other side (measured); bitmap frames match exactly
        fraction = 0.0 if frame < 7 else 1e-4
        assert_images_close(expected, actual, name=f"font_sheet_{frame}", atol=1, max_fraction=fraction)


@pytest.fixture
def ctx():
    context = glfixed.create_context(64, 32, backend="cpu")
    yield context
    context.release()


def _position() -> list[float]:
    return np.asarray(G.glGetFloatv(G.GL_CURRENT_RASTER_POSITION)).tolist()


def test_bitmap_character_is_a_bitmap_with_freeglut_origin(ctx):
    font = GLUT.GLUT_BITMAP_9_BY_15
    G.glClearColor(0, 0, 0, 0)
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glWindowPos2i(10, 8)
    GLUT.glutBitmapCharacter(font, ord("A"))
    assert _position()[:2] == [19.0, 8.0]  # advanced by the glyph's width, 9
    image = ctx.read_color()[..., 0] > 0
    glyph = font.glyphs[ord("A")].image
    expected = np.zeros_like(image)
    # the glyph's corner: raster position - (xorig, yorig) = (10 - 0, 8 - 4)
    expected[4:4 + glyph.shape[0], 10:10 + glyph.shape[1]] = glyph
    assert np.array_equal(image, expected) and glyph.any()


def test_bitmap_string_starts_new_lines(ctx):
    font = GLUT.GLUT_BITMAP_8_BY_13
    G.glWindowPos2i(5, 30)
    GLUT.glutBitmapString(font, "ab\ncd")
    # two lines: back to x = 5, down by the height 14, then two characters of 8
    assert _position()[:2] == [21.0, 16.0]
    GLUT.glutBitmapString(font, b"x\0yz")  # a C string ends at its NUL
    assert _position()[:2] == [29.0, 16.0]
    assert GLUT.glutBitmapLength(font, "ab\nxyz") == 24 and GLUT.glutBitmapLength(font, "") == 0
    assert GLUT.glutBitmapWidth(font, 0) == 0 and GLUT.glutBitmapWidth(font, 256) == 0
    assert GLUT.glutBitmapHeight(GLUT.GLUT_BITMAP_TIMES_ROMAN_24) == 29


def test_stroke_character_draws_strips_then_translates(ctx):
    font = GLUT.GLUT_STROKE_ROMAN
    G.glMatrixMode(G.GL_MODELVIEW)
    GLUT.glutStrokeCharacter(font, ord("A"))
    draws = ctx.tracker.take_commands()
    strips = font.glyphs[ord("A")].strips
    assert sum(len(d.indices) // 2 for d in draws) == sum(len(s) - 1 for s in strips)
    assert np.allclose(np.asarray(G.glGetFloatv(G.GL_MODELVIEW_MATRIX))[3, :3],
                       [font.glyphs[ord("A")].advance, 0, 0])
    assert GLUT.glutStrokeWidthf(font, ord("A")) == pytest.approx(80.4905, abs=1e-4)
    assert GLUT.glutStrokeWidth(font, ord("A")) == 80
    assert GLUT.glutStrokeHeight(font) == pytest.approx(152.381, abs=1e-3)
    assert GLUT.glutStrokeLength(GLUT.GLUT_STROKE_MONO_ROMAN, "AB\nC") == round(2 * 104.762)
    assert GLUT.glutStrokeWidth(font, 200) == 0


def test_wrong_kind_of_font_warns_and_draws_nothing(ctx):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        GLUT.glutBitmapCharacter(GLUT.GLUT_STROKE_ROMAN, ord("A"))
        GLUT.glutStrokeCharacter(GLUT.GLUT_BITMAP_8_BY_13, ord("A"))
        assert GLUT.glutBitmapWidth(GLUT.GLUT_STROKE_ROMAN, ord("A")) == 0
    assert len(caught) == 3
    assert ctx.tracker.take_commands() == [] and _position() == [0.0, 0.0, 0.0, 1.0]


def test_font_characters_in_display_lists(ctx):
    """A font's characters compiled into lists (a classic text idiom) draw as they do directly."""
    font = GLUT.GLUT_BITMAP_HELVETICA_12
    base = G.glGenLists(128)
    for c in range(32, 128):
        G.glNewList(base + c, G.GL_COMPILE)
        GLUT.glutBitmapCharacter(font, c)
        G.glEndList()
    G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 8)  # the list keeps freeglut's unpacking
    G.glPixelStorei(G.GL_UNPACK_LSB_FIRST, 1)
    G.glWindowPos2i(2, 10)
    G.glListBase(base)
    G.glCallLists(7, G.GL_UNSIGNED_BYTE, b"Text 42")
    listed = ctx.read_color()
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glWindowPos2i(2, 10)
    GLUT.glutBitmapString(font, "Text 42")
    assert np.array_equal(ctx.read_color(), listed) and listed[..., 0].any()
