"""GLUT pop-up menus in a real window, worked with real pointer events (XTEST on a
private Xvfb), against freeglut worked the same way.

tests/glut_menu_trace.py runs on freeglut (PyOpenGL) and on glfixed.glut; it moves
the pointer and presses buttons from a timer and prints what its callbacks got.
The two traces must be the same line for line: which clicks open, choose or close,
the values, the current menu inside callbacks, what reaches the mouse callback.
Screenshots of the X server show glfixed's pop-up drawn over the scene with
freeglut's geometry and colours.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import oracles
from _glut_helpers import Xvfb, frames, load_png, run
from glfixed.glut.menu_popup import BACK, BEVEL_DARK, BEVEL_LIGHT, BORDER, ENTRY_HEIGHT, HIGHLIGHT_BACK, MenuFont
from glfixed.testing import assert_images_close
from test_glut_programs import swap_imports

pytestmark = pytest.mark.needs("xvfb", "window", "xtest")

HERE = Path(__file__).parent
TRACE = HERE / "glut_menu_trace.py"
SCENE = (26, 51, 128)  # glClearColor(0.1, 0.2, 0.5) in 8 bits


@pytest.fixture(scope="module")
def display():
    try:
        server = Xvfb()
    except RuntimeError as error:
        oracles.unavailable("xvfb", str(error))
    yield server.display
    server.stop()


def trace(glut: str, display: str, tmp_path: Path, steps: str, **env: str) -> list[str]:
    result = run([str(TRACE)], tmp_path, DISPLAY=display, MENU_TRACE_GLUT=glut, MENU_STEPS=steps,
                 PYOPENGL_PLATFORM=None, MENU_SHOTS=str(tmp_path), **env)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[-1] == "done", result.stdout
    return lines


#: each a run of one program: its menus (MENU_SETUP), pointer steps, more environment
SCENARIOS = {
    "basic": ("basic", " ".join([
        # press, drag onto an entry, release: chosen
        "at:100,60 press:3 entry:100,60:3 release:3",
        # a click leaves the menu open; a click on an entry chooses it, its release reaches the program
        "at:100,60 press:3 release:3 entry:100,60:1 press:1 release:1",
        # hovering an entry opens its submenu; a click in the submenu chooses there
        "at:100,60 press:3 release:3 entry:100,60:2 entry:100,60:2/2 press:1 release:1",
        # a press elsewhere closes the menu ...
        "at:100,60 press:3 release:3 at:20,20 press:1 release:1",
        # ... and the menu's own button opens it again there
        "at:100,60 press:3 release:3 at:200,150 press:3 release:3 entry:200,150:1 press:1 release:1",
        # a click on an entry that opens a submenu chooses nothing
        "at:100,60 press:3 release:3 entry:100,60:2 press:1 release:1 at:20,20 press:1 release:1",
        # buttons without a menu belong to the program
        "at:50,50 press:1 release:1 at:60,40 press:2 release:2",
    ]), {}),
    # without status callbacks a submenu's callback runs with the submenu current
    "no_status": ("basic", "at:100,60 press:3 release:3 entry:100,60:2 entry:100,60:2/1 press:3 release:3",
                  {"MENU_STATUS": "0"}),
    # entries changed, removed, added, turned into submenus after they were built
    "edited": ("edited", "at:100,60 press:3 release:3 entry:100,60:3 entry:100,60:3/2 press:1 release:1 "
                         "at:100,60 press:3 entry:100,60:1 release:3", {}),
    # the entry of a destroyed submenu is an entry of value -1
    "destroyed": ("destroyed", "at:100,60 press:3 entry:100,60:2 release:3", {}),
}


@pytest.mark.needs("legacy", "glut")
@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_pointer_on_menus_does_what_freeglut_does(name, tmp_path, display):
    setup, steps, extra = SCENARIOS[name]
    env = {"MENU_SETUP": setup, **extra}
    real = trace("freeglut", display, tmp_path, steps, **env)
    ours = trace("glfixed", display, tmp_path, steps, **env)
    assert ours == real
    assert any(line.startswith("menu ") for line in real)
    assert not any("motion reached" in line for line in real)


def test_pop_up_over_the_scene(tmp_path, display):
    """Open at (100, 60), hover "More": the menu and its submenu in freeglut's
    colours and rows, "More" highlighted with an arrow; the scene everywhere else;
    after a click outside the scene is back without the program drawing again."""
    trace("glfixed", display, tmp_path, "at:100,60 press:3 release:3 entry:100,60:2 shot:open "
          "at:20,20 press:1 release:1 shot:closed")
    opened, closed = load_png(tmp_path / "open.png")[..., :3], load_png(tmp_path / "closed.png")[..., :3]
    font = MenuFont()
    width = max(font.width("First"), font.width("More") + font.width("_"), font.width("Third")) + 4 * BORDER
    height = 3 * ENTRY_HEIGHT + 2 * BORDER
    x, y = 100, 60
    box = opened[y:y + height, x:x + width]
    assert (box[0, :-BORDER] == BEVEL_LIGHT).all() and (box[:-BORDER, 0] == BEVEL_LIGHT).all()
    assert (box[-1, BORDER:] == BEVEL_DARK).all() and (box[BORDER:, -1] == BEVEL_DARK).all()
    rows = [box[BORDER + i * ENTRY_HEIGHT:BORDER + (i + 1) * ENTRY_HEIGHT, BORDER:-BORDER] for i in range(3)]
    for i, row in enumerate(rows):
        background = HIGHLIGHT_BACK if i == 1 else BACK
        share = (row == background).all(axis=2).mean()
        dark = (row.max(axis=2) < 60).mean()
        assert share > 0.6, f"entry {i}: {share:.0%} of its pixels are its background {background}"
        assert dark > 0.03, f"entry {i} shows no label"
    arrow = rows[1][:, -font.width("_"):]
    assert (arrow.max(axis=2) < 60).mean() > 0.2, "no arrow at the submenu's entry"
    sub_width = max(font.width("Sub one"), font.width("Sub two")) + 4 * BORDER
    sub = opened[y + ENTRY_HEIGHT:y + ENTRY_HEIGHT + 2 * ENTRY_HEIGHT + 2 * BORDER, x + width:x + width + sub_width]
    assert (sub[0, :-BORDER] == BEVEL_LIGHT).all() and (sub[-1, BORDER:] == BEVEL_DARK).all()
    assert (sub[BORDER:-BORDER, BORDER:-BORDER] == BACK).all(axis=2).mean() > 0.6
    covered = np.zeros(opened.shape[:2], bool)
    covered[y:y + height, x:x + width] = True
    covered[y + ENTRY_HEIGHT:y + ENTRY_HEIGHT + 2 * ENTRY_HEIGHT + 2 * BORDER, x + width:x + width + sub_width] = True
    assert (opened[~covered] == SCENE).all()
    assert (closed == SCENE).all(), "the scene under the menu did not come back"


def test_escape_closes_an_open_menu(tmp_path, display):
    """glfixed's addition: Escape closes the menu and does not reach the program
    (freeglut passes it on); with no menu open it is the program's key again."""
    lines = trace("glfixed", display, tmp_path, "at:100,60 press:3 release:3 esc at:20,20 esc")
    assert lines[1:] == ["state 1", "status 1 at:100,60 current 2", "state 0", "status 0 at:100,60 current 2",
                         "key b'\\x1b'", "done"]


@pytest.mark.needs("legacy", "glut")
def test_pop_up_rows_are_freeglut_rows(tmp_path, display):
    """Down a column inside the menu, just right of its bevel (left of the labels),
    glfixed's pop-up and freeglut's have the same pixels: bevels, body, highlight; and
    the whole pop-up, labels included, but for a few pixels of its slanted edges."""
    steps = "at:100,60 press:3 release:3 entry:100,60:3 shot:menu"
    shots = {}
    for glut in ("freeglut", "glfixed"):
        folder = tmp_path / glut
        folder.mkdir()
        trace(glut, display, folder, steps)
        shots[glut] = load_png(folder / "menu.png")[..., :3]
    height = 3 * ENTRY_HEIGHT + 2 * BORDER
    column = (slice(60, 60 + height), 100 + BORDER)
    np.testing.assert_array_equal(shots["glfixed"][column], shots["freeglut"][column])
    assert (shots["glfixed"][column][BORDER + 2 * ENTRY_HEIGHT] == HIGHLIGHT_BACK).all()
    # the whole pop-up: labels in freeglut's Helvetica-18 glyph for glyph; only the slanted
    # edges (bevel corners, the submenu arrow) are Pillow's polygons, not GL's fill rule
    differ = (shots["glfixed"] != shots["freeglut"]).any(axis=2)
    assert differ.sum() <= 24, f"{differ.sum()} pixels differ from freeglut's menu"


def test_scripted_window_picks_match_headless(tmp_path, display):
    """GLFIXED_GLUT_KEYS menu tokens in a window go through the pop-up with pointer
    events (pyglet's dispatch); the frames equal the headless run's."""
    source = (HERE / "glut_programs" / "menus.py").read_text()
    program = tmp_path / "menus.py"
    program.write_text(swap_imports(source))
    keys = "<NONE><MENU:RIGHT:Shape/Torus><MENU:RIGHT:Colour/Red><MENU:RIGHT:Wireframe: off><MENU:RIGHT:Spin once>"
    windowed = run([str(program)], tmp_path, DISPLAY=display, GLFIXED_GLUT_KEYS=keys, GLFIXED_GLUT_OUT=str(tmp_path / "w"))
    headless = run([str(program)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_KEYS=keys,
                   GLFIXED_GLUT_OUT=str(tmp_path / "h"))
    assert windowed.returncode == 0, windowed.stderr
    assert headless.returncode == 0, headless.stderr
    ours, expected = frames(tmp_path / "w", "menus"), frames(tmp_path / "h", "menus")
    assert len(ours) == len(expected) == 5
    images = [load_png(p) for p in ours]
    for i, (image, path) in enumerate(zip(images, expected)):
        assert_images_close(load_png(path), image, name=f"menus_window_{i}", atol=2)
    for before, after in zip(images, images[1:]):
        assert np.abs(before.astype(int) - after.astype(int)).max() > 40, "a menu choice changed nothing"
