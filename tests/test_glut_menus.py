"""GLUT menus without a window: the API against real freeglut, scripted selections
(``<MENU:...>`` in GLFIXED_GLUT_KEYS) in glfixed's headless loop and in the freeglut
driver, and the errors where freeglut would stop the program.

The expected callback sequences are freeglut 3.4's (fg_menu.c: fghActivateMenu,
fgCheckActiveMenu, fgDeactivateMenu), which tests/test_window_menus.py measures
on real freeglut with real pointer events."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import pytest

from _glut_helpers import Xvfb, run
from glfixed import glut
from glfixed.glut.menus import MenuPick

HERE = Path(__file__).parent
DRIVER = HERE / "freeglut_driver.py"


@pytest.fixture
def session(monkeypatch, tmp_path):
    monkeypatch.setenv("GLFIXED_GLUT", "headless")
    monkeypatch.setenv("GLFIXED_GLUT_OUT", str(tmp_path))
    monkeypatch.setenv("GLFIXED_GLUT_NAME", "m")
    for var in ("GLFIXED_GLUT_KEYS", "GLFIXED_GLUT_FRAMES", "GLFIXED_GLUT_FRAME_MS", "GLFIXED_BACKEND"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setattr(glut, "_session", glut.Session())
    return glut._session


@pytest.fixture(scope="module")
def display():
    server = Xvfb()
    yield server.display
    server.stop()


def window(size=(40, 30)) -> None:
    glut.glutInitWindowSize(*size)
    glut.glutCreateWindow("menus")
    glut.glutDisplayFunc(lambda: None)


def main_loop(monkeypatch, keys: str) -> None:
    monkeypatch.setenv("GLFIXED_GLUT_KEYS", keys)
    glut.glutMainLoop()


def two_menus(log: list) -> tuple[int, int]:
    """A submenu "Sub" (Sub one 11, Sub two 12) inside a root (First 1, More, Third 3)
    on the right button; callbacks log (name, value, current menu)."""
    sub = glut.glutCreateMenu(lambda v: log.append(("sub", v, glut.glutGetMenu())))
    glut.glutAddMenuEntry("Sub one", 11)
    glut.glutAddMenuEntry(b"Sub two", 12)
    root = glut.glutCreateMenu(lambda v: log.append(("root", v, glut.glutGetMenu())))
    glut.glutAddMenuEntry("First", 1)
    glut.glutAddSubMenu("More", sub)
    glut.glutAddMenuEntry("Third", 3)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    return sub, root


# -- the API against freeglut ---------------------------------------------------------------


@pytest.mark.needs("legacy", "glut", "xvfb")
def test_api_answers_as_freeglut_does(tmp_path, display):
    """Ids, the current menu and item counts after valid calls and calls freeglut
    ignores (tests/glut_menu_api.py), on freeglut and on glfixed, line for line."""
    program = str(HERE / "glut_menu_api.py")
    real = run([program], tmp_path, DISPLAY=display, PYOPENGL_PLATFORM=None)
    ours = run([program], tmp_path, MENU_TRACE_GLUT="glfixed", GLFIXED_GLUT="headless")
    assert real.returncode == 0, real.stderr
    assert ours.returncode == 0, ours.stderr
    assert len(real.stdout.splitlines()) > 20
    assert ours.stdout.splitlines() == real.stdout.splitlines()


def test_ids_items_and_current_menu(session):
    window()
    assert glut.glutGetMenu() == 0 and glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 0
    a = glut.glutCreateMenu(lambda v: None)
    b = glut.glutCreateMenu(None)
    assert (a, b, glut.glutGetMenu()) == (1, 2, 2)
    glut.glutAddMenuEntry("one", 1)
    glut.glutAddSubMenu("to a", a)
    assert glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 2
    glut.glutSetMenu(a)
    assert glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 0
    glut.glutDestroyMenu(a)
    assert glut.glutGetMenu() == 0
    menus = session.menus.menus
    assert [(e.label, e.value, e.submenu) for e in menus[b].entries] == [("one", 1, None), ("to a", -1, None)]
    assert glut.glutCreateMenu(lambda v: None) == 3  # ids are not reused


def test_change_and_remove_number_items_from_one(session):
    window()
    glut.glutCreateMenu(lambda v: None)
    sub = glut.glutCreateMenu(lambda v: None)
    for i in range(1, 4):
        glut.glutAddMenuEntry(f"e{i}", i)
    glut.glutChangeToMenuEntry(1, "first", 10)
    glut.glutChangeToSubMenu(3, b"third", 1)
    glut.glutRemoveMenuItem(2)
    glut.glutChangeToMenuEntry(3, "none", 0)  # there is no item 3 now: ignored
    entries = session.menus.menus[sub].entries
    assert [(e.label, e.value, e.submenu) for e in entries] == [("first", 10, None), ("third", -1, 1)]


def test_attach_needs_a_window_and_a_current_menu(session):
    glut.glutCreateMenu(lambda v: None)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)  # no window yet: ignored, as freeglut
    assert session.menus.attached == {}
    window()
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    glut.glutAttachMenu(3)  # freeglut has menus on buttons 0-2 only
    assert set(session.menus.attached) == {glut.GLUT_RIGHT_BUTTON}
    glut.glutDetachMenu(glut.GLUT_RIGHT_BUTTON)
    assert session.menus.attached == {}


def test_labels_are_str_or_bytes_and_values_ints(session):
    window()
    glut.glutCreateMenu(lambda v: None)
    glut.glutAddMenuEntry(b"caf\xc3\xa9", 2**32 + 5)  # UTF-8, as PyOpenGL encodes a str; a C int
    assert (session.menus.current.entries[0].label, session.menus.current.entries[0].value) == ("café", 5)
    with pytest.raises(TypeError, match="label"):
        glut.glutAddMenuEntry(7, 1)
    with pytest.raises(TypeError, match="not an int"):
        glut.glutAddMenuEntry("x", 1.5)
    with pytest.raises(TypeError, match="callable"):
        glut.glutCreateMenu(42)


def test_menu_data_and_its_absence(session):
    window()
    with pytest.raises(glut.GlutError, match="no current menu"):
        glut.glutGetMenuData()
    glut.glutCreateMenu(lambda v: None)
    assert glut.glutGetMenuData() is None
    payload = object()
    glut.glutSetMenuData(payload)
    assert glut.glutGetMenuData() is payload


def test_constants_are_freeglut_values():
    assert (glut.GLUT_MENU_NOT_IN_USE, glut.GLUT_MENU_IN_USE, glut.GLUT_MENU_NUM_ITEMS) == (0, 1, 0x012C)
    for name in ("glutCreateMenu", "glutAddMenuEntry", "glutAddSubMenu", "glutChangeToMenuEntry",
                 "glutChangeToSubMenu", "glutRemoveMenuItem", "glutAttachMenu", "glutDetachMenu", "glutSetMenu",
                 "glutGetMenu", "glutDestroyMenu", "glutMenuStatusFunc", "glutMenuStateFunc", "glutSetMenuData",
                 "glutGetMenuData", "glutMenuDestroyFunc"):
        assert name in glut.__all__, name


# -- scripted selections ------------------------------------------------------------------


def test_parse_menu_tokens():
    keys = glut.parse_keys("a<MENU:RIGHT:Shape/Teapot><menu:left:2/1><MENU:MIDDLE:Lighting: on>")
    assert keys == ["a", MenuPick(2, ("Shape", "Teapot"), "<MENU:RIGHT:Shape/Teapot>"),
                    MenuPick(0, (2, 1), "<MENU:left:2/1>"), MenuPick(1, ("Lighting: on",), "<MENU:MIDDLE:Lighting: on>")]
    for bad in ("<MENU:UP:1>", "<MENU:RIGHT:>", "<MENU:RIGHT:a//b>", "<MENU:RIGHT>"):
        with pytest.raises(ValueError, match="GLFIXED_GLUT_KEYS"):
            glut.parse_keys(bad)


def test_pick_runs_status_and_menu_callbacks_as_freeglut(session, monkeypatch):
    """Per pick: state and status IN_USE with the opened menu current, NOT_IN_USE,
    then the callback; with status callbacks the opened (top-level) menu is current
    in a submenu's callback too, and stays current afterwards.  Positions: the
    window's centre."""
    log: list = []
    window((40, 30))
    sub, root = two_menus(log)
    glut.glutSetMenu(sub)
    glut.glutMenuStateFunc(lambda s: log.append(("state", s)))
    glut.glutMenuStatusFunc(lambda s, x, y: log.append(("status", s, x, y, glut.glutGetMenu())))
    main_loop(monkeypatch, "<MENU:RIGHT:Third><MENU:RIGHT:More/Sub two>")
    in_use, free = glut.GLUT_MENU_IN_USE, glut.GLUT_MENU_NOT_IN_USE
    assert log == [
        ("state", in_use), ("status", in_use, 20, 15, root), ("state", free), ("status", free, 20, 15, root),
        ("root", 3, root),
        ("state", in_use), ("status", in_use, 20, 15, root), ("state", free), ("status", free, 20, 15, root),
        ("sub", 12, root),
    ]


def test_without_status_callbacks_the_chosen_menu_is_current(session, monkeypatch):
    log: list = []
    window()
    sub, root = two_menus(log)
    glut.glutSetMenu(sub)
    after = []
    glut.glutIdleFunc(lambda: after.append(glut.glutGetMenu()))
    main_loop(monkeypatch, "<MENU:RIGHT:2/1><MENU:RIGHT:1>")
    assert log == [("sub", 11, sub), ("root", 1, root)]
    assert after == [sub, sub]  # the menu current before the choice comes back


def test_picks_follow_the_menus_as_the_program_changes_them(session, monkeypatch):
    log: list = []
    window()
    sub, root = two_menus(log)

    def rename(value):
        glut.glutChangeToMenuEntry(1, "Renamed", 100)  # the callback's menu is current
        glut.glutRemoveMenuItem(3)
        log.append((value, [e.label for e in session.menus.menus[root].entries]))

    session.menus.menus[root].callback = rename
    main_loop(monkeypatch, "<MENU:RIGHT:First><MENU:RIGHT:Renamed><MENU:RIGHT:2/2>")
    assert log == [(1, ["Renamed", "More"]), (100, ["Renamed", "More"]), ("sub", 12, sub)]


def test_a_destroyed_submenus_entry_gives_minus_one(session, monkeypatch):
    log: list = []
    window()
    sub, root = two_menus(log)
    glut.glutDestroyMenu(sub)
    main_loop(monkeypatch, "<MENU:RIGHT:More>")
    assert log == [("root", -1, root)]  # the trigger stays, as an entry of value -1


@pytest.mark.parametrize("keys, message", [
    ("<MENU:LEFT:1>", "no menu is attached to the left button"),
    ("<MENU:RIGHT:Fourth>", "has no item 'Fourth'"),
    ("<MENU:RIGHT:4>", "has no item 4"),
    ("<MENU:RIGHT:More>", "opens a submenu"),
    ("<MENU:RIGHT:First/1>", "is not a submenu"),
])
def test_bad_picks_say_what_is_wrong(session, monkeypatch, keys, message):
    window()
    two_menus([])
    with pytest.raises(glut.GlutError, match=message):
        main_loop(monkeypatch, keys)


def test_changing_menus_while_one_is_open_stops_the_loop(session, monkeypatch):
    window()
    two_menus([])

    def status(state, x, y):
        if state == glut.GLUT_MENU_IN_USE:
            glut.glutAddMenuEntry("late", 9)

    glut.glutMenuStatusFunc(status)
    with pytest.raises(glut.GlutError, match="while a menu is in use"):
        main_loop(monkeypatch, "<MENU:RIGHT:1>")


def test_a_menu_without_callback_cannot_be_chosen(session, monkeypatch):
    window()
    glut.glutCreateMenu(None)
    glut.glutAddMenuEntry("x", 1)
    glut.glutAttachMenu(glut.GLUT_LEFT_BUTTON)
    with pytest.raises(glut.GlutError, match="without a callback"):
        main_loop(monkeypatch, "<MENU:LEFT:x>")


def test_a_menu_inside_itself_cannot_open(session, monkeypatch):
    window()
    a = glut.glutCreateMenu(lambda v: None)
    b = glut.glutCreateMenu(lambda v: None)
    glut.glutAddSubMenu("to a", a)
    glut.glutSetMenu(a)
    glut.glutAddSubMenu("to b", b)
    glut.glutAddMenuEntry("x", 1)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    with pytest.raises(glut.GlutError, match="contains itself"):
        main_loop(monkeypatch, "<MENU:RIGHT:x>")


def test_main_loop_end_destroys_the_menus(session, monkeypatch):
    """freeglut's deinitialisation destroys every menu (destroy callbacks run with
    the menu current) and numbers new menus from 1 again."""
    destroyed = []
    window()
    a = glut.glutCreateMenu(lambda v: None)
    glut.glutMenuDestroyFunc(lambda: destroyed.append(glut.glutGetMenu()))
    glut.glutCreateMenu(lambda v: None)
    main_loop(monkeypatch, "")
    assert destroyed == [a]
    assert glut.glutGetMenu() == 0 and session.menus.menus == {}
    assert glut.glutCreateMenu(lambda v: None) == 1


# -- the freeglut driver and glfixed's headless loop agree ---------------------------------------

PICK_PROGRAM = '''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *

def log(*items):
    print(*items, flush=True)

glutInit(sys.argv)
glutInitWindowSize(64, 48)
glutCreateWindow(b"picks")
sub = glutCreateMenu(lambda v: log("sub", v, glutGetMenu()))
glutAddMenuEntry("Sub one", 11)
glutAddMenuEntry("Sub two", 12)
root = glutCreateMenu(lambda v: (log("root", v, glutGetMenu()), glutChangeToMenuEntry(1, "Again", 21)))
glutAddMenuEntry("First", 1)
glutAddSubMenu("More", sub)
glutAttachMenu(GLUT_MIDDLE_BUTTON)
left = glutCreateMenu(lambda v: log("left", v, glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS)))
glutAddMenuEntry("Only", 5)
glutAttachMenu(GLUT_LEFT_BUTTON)
glutSetMenu(sub)
glutMenuStatusFunc(lambda s, x, y: log("status", int(s), x, y, glutGetMenu()))
glutMouseFunc(lambda *a: log("mouse", *a))
glutDisplayFunc(lambda: (glClear(GL_COLOR_BUFFER_BIT), glutSwapBuffers()))
glutMainLoop()
'''


@pytest.mark.needs("legacy", "glut", "xvfb")
def test_driver_and_headless_picks_agree(tmp_path, display):
    from test_glut_programs import swap_imports

    keys = "<MENU:MIDDLE:First><MENU:MIDDLE:Again><MENU:MIDDLE:More/2><NONE><MENU:LEFT:Only>"
    (tmp_path / "real.py").write_text(PICK_PROGRAM)
    (tmp_path / "ours.py").write_text(swap_imports(PICK_PROGRAM))
    real = run([str(DRIVER), str(tmp_path / "real.py"), str(tmp_path / "freeglut"), "5", keys], tmp_path,
               DISPLAY=display, PYOPENGL_PLATFORM=None)
    ours = run([str(tmp_path / "ours.py")], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_KEYS=keys,
               GLFIXED_GLUT_OUT=str(tmp_path / "glfixed"))
    assert real.returncode == 0, real.stderr
    assert ours.returncode == 0, ours.stderr
    expected = [
        "status 1 32 24 2", "status 0 32 24 2", "root 1 2",
        "status 1 32 24 2", "status 0 32 24 2", "root 21 2",
        "status 1 32 24 2", "status 0 32 24 2", "sub 12 2",
        "status 1 32 24 3", "status 0 32 24 3", "left 5 3 1",
    ]
    assert real.stdout.splitlines() == expected
    assert ours.stdout.splitlines() == expected


# -- the pop-up's rules, without a window ----------------------------------------------------


class _Session:
    host = object()  # a window exists

    def __init__(self) -> None:
        self.log: list = []

    def call_function(self, fn, *args) -> bool:
        fn(*args)
        return True


def popup(bounds=(300, 240)):
    from glfixed.glut.menu_popup import MenuPopup
    from glfixed.glut.menus import MenuSystem

    session = _Session()
    menus = MenuSystem(session)
    sub = menus.create(lambda v: session.log.append(("sub", v)))
    menus.add_entry("Sub one", 11)
    menus.add_entry("Sub two", 12)
    root = menus.create(lambda v: session.log.append(("root", v)))
    menus.add_entry("First", 1)
    menus.add_submenu("More", sub)
    menus.add_entry("Third", 3)
    menus.attach(2)
    menus.status_callback = lambda s, x, y: session.log.append(("status", s, x, y))
    errors: list = []
    return MenuPopup(menus, lambda: bounds, errors.append), session.log, errors


def test_pop_up_opens_at_the_pointer_inside_the_window():
    from glfixed.glut.menu_popup import ENTRY_HEIGHT, menu_size

    menu, log, errors = popup()
    width, height = menu_size(menu.menus.menus[2], menu.font)
    assert height == 3 * ENTRY_HEIGHT + 4 == 79
    assert menu.button(2, True, 100, 60)
    assert (menu.root.x, menu.root.y, menu.root.highlight) == (100, 60, None)
    menu.escape()
    assert menu.button(2, True, 290, 230)  # moved left and up by its size, as freeglut at the screen's edge
    assert (menu.root.x, menu.root.y) == (290 - width, 230 - height)
    assert errors == []


def test_pop_up_does_not_open_on_the_windows_edge():
    menu, log, _ = popup()
    assert not menu.button(2, True, 0, 50)  # freeglut: strictly inside
    assert not menu.button(0, True, 50, 50)  # no menu on the left button
    assert menu.root is None and log == []


def test_pop_up_drag_hover_submenu_and_choose():
    from glfixed.glut.menu_popup import ENTRY_HEIGHT

    menu, log, _ = popup()
    menu.button(2, True, 100, 60)
    assert menu.motion(110, 60 + 2 + ENTRY_HEIGHT + 5)  # over "More": its submenu opens to the right
    root = menu.root
    assert root.highlight == 1 and root.child is not None
    assert (root.child.x, root.child.y) == (100 + root.width, 60 + ENTRY_HEIGHT)
    x, y = root.child.x + 5, root.child.y + 2 + ENTRY_HEIGHT + 3  # over "Sub two"
    assert menu.motion(x, y)
    assert root.child.highlight == 1 and root.highlight == 1
    assert menu.button(2, False, x, y)
    assert menu.root is None
    assert log == [("status", 1, 100, 60), ("status", 0, x, y), ("sub", 12)]


def test_pop_up_submenu_goes_left_or_up_where_the_window_ends():
    from glfixed.glut.menu_popup import BORDER, ENTRY_HEIGHT, menu_size

    menu, _, _ = popup(bounds=(200, 110))
    menu.button(2, True, 150, 20)
    root = menu.root
    menu.motion(root.x + 5, root.y + 2 + ENTRY_HEIGHT + 5)
    sub_w, sub_h = menu_size(menu.menus.menus[1], menu.font)
    assert root.child.x == root.x - sub_w  # no room on the right
    y = root.y + ENTRY_HEIGHT
    expected_y = y - (sub_h - ENTRY_HEIGHT - 2 * BORDER) if y + sub_h > 110 else y
    assert root.child.y == max(expected_y, 0)


def test_pop_up_click_outside_closes_and_the_menu_button_reopens():
    menu, log, _ = popup()
    menu.button(2, True, 100, 60)
    assert menu.button(2, False, 100, 60)  # the release where it opened: used, stays open
    assert menu.root is not None
    assert menu.button(0, True, 20, 20)  # press elsewhere: closes
    assert menu.root is None
    assert not menu.button(0, False, 20, 20)  # its release is the program's
    menu.button(2, True, 100, 60)
    assert menu.button(2, True, 250, 200)  # the menu's own button elsewhere: closes, opens there
    assert (menu.root.x, menu.root.y) != (100, 60)
    assert [entry[:2] for entry in log] == [("status", 1), ("status", 0), ("status", 1), ("status", 0), ("status", 1)]


def test_pop_up_picture_follows_freeglut():
    from glfixed.glut.menu_popup import (
        BACK, BEVEL_DARK, BEVEL_LIGHT, BORDER, ENTRY_HEIGHT, HIGHLIGHT_BACK, OpenMenu, menu_size, render_menu,
    )

    menu, _, _ = popup()
    root_menu = menu.menus.menus[2]
    width, height = menu_size(root_menu, menu.font)
    image = render_menu(OpenMenu(root_menu, 0, 0, width, height, highlight=2), menu.font)
    assert image.shape == (height, width, 4) and (image[..., 3] == 255).all()
    rgb = image[..., :3]
    assert (rgb[:BORDER, :-BORDER] == BEVEL_LIGHT).all() and (rgb[:-BORDER, :BORDER] == BEVEL_LIGHT).all()
    assert (rgb[-BORDER:, BORDER:] == BEVEL_DARK).all() and (rgb[BORDER:, -BORDER:] == BEVEL_DARK).all()
    column = rgb[BORDER:-BORDER, BORDER]  # left of the labels
    rows = np.where((column == HIGHLIGHT_BACK).all(axis=1))[0]
    assert list(rows) == list(range(2 * ENTRY_HEIGHT, 3 * ENTRY_HEIGHT))
    assert (np.delete(column, rows, axis=0) == BACK).all()


def test_a_bad_token_stops_a_headless_run_with_its_reason(tmp_path):
    from test_glut_programs import swap_imports

    (tmp_path / "ours.py").write_text(swap_imports(PICK_PROGRAM))
    result = run([str(tmp_path / "ours.py")], tmp_path, GLFIXED_GLUT="headless",
                 GLFIXED_GLUT_KEYS="<MENU:MIDDLE:More/Sub three>", GLFIXED_GLUT_OUT=str(tmp_path / "o"))
    assert result.returncode == 1
    assert "GlutError: GLFIXED_GLUT_KEYS: <MENU:MIDDLE:More/Sub three>: menu 1 has no item 'Sub three'" in result.stderr
    assert "'Sub one', 'Sub two'" in result.stderr
