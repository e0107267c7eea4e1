"""The rest of freeglut's window API: visibility, cursors, game mode, window data, context
requests, display strings, device callbacks, and freeglut's overlay and video-resize calls.

What each does here, in a window and headless:

* ``glutShowWindow``/``glutHideWindow``/``glutIconifyWindow``/``glutPushWindow``/
  ``glutPopWindow``/``glutFullScreenToggle``/``glutSetCursor``/``glutWarpPointer``/
  ``glutSetIconTitle``: the window does it (pyglet); headless there is no screen, so only
  the state ``glutGet`` reports changes (``GLUT_WINDOW_CURSOR`` ...).
* ``glutEnterGameMode`` opens the one window at the size ``glutGameModeString`` asked for
  (``"640x480:32@60"``; full screen in a window), ``glutLeaveGameMode`` closes it.
* ``glutCloseFunc``/``glutWMCloseFunc`` run when the window is destroyed (closed by the user,
  by glutDestroyWindow, or at the end of the main loop), ``glutWindowStatusFunc`` gets
  ``GLUT_FULLY_RETAINED`` (and ``glutVisibilityFunc`` ``GLUT_VISIBLE``) once the window is
  shown, after the first reshape; ``glutMouseWheelFunc`` gets the wheel instead of the
  mouse callback's buttons 3 and 4.
* Spaceball, dials and button box, tablet and joystick callbacks are kept; glfixed has no
  such devices (``glutDeviceGet(GLUT_HAS_JOYSTICK)`` ... is 0), so they are never called,
  as freeglut never calls them without the device.
* ``glutEstablishOverlay`` and the other overlay calls, and the video-resize calls, do
  nothing, as in freeglut, which implements neither (``glutLayerGet(GLUT_OVERLAY_POSSIBLE)``
  and ``glutVideoResizeGet(GLUT_VIDEO_RESIZE_POSSIBLE)`` are 0).
* ``glutInitContextVersion``/``Flags``/``Profile`` are recorded for ``glutGet``; glfixed's
  context is always GL 1.x fixed function.  ``glutInitDisplayString`` sets the display
  mode bits its words name (``"rgba double depth>=16 stencil samples=4"``).
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable
from typing import Any

from glfixed.glut.constants import *  # noqa: F403

def _g():
    """glfixed.glut (imported late: it imports this module at its end)."""
    from glfixed import glut

    return glut


__all__ = [
    "glutShowWindow", "glutHideWindow", "glutIconifyWindow", "glutPushWindow", "glutPopWindow",
    "glutFullScreenToggle", "glutSetCursor", "glutWarpPointer", "glutSetIconTitle", "glutPostWindowRedisplay",
    "glutSetWindowData", "glutGetWindowData", "glutGameModeString", "glutEnterGameMode", "glutLeaveGameMode",
    "glutCloseFunc", "glutWMCloseFunc", "glutWindowStatusFunc", "glutMouseWheelFunc",
    "glutSpaceballMotionFunc", "glutSpaceballRotateFunc", "glutSpaceballButtonFunc", "glutButtonBoxFunc",
    "glutDialsFunc", "glutTabletMotionFunc", "glutTabletButtonFunc", "glutJoystickFunc", "glutForceJoystickFunc",
    "glutIgnoreKeyRepeat", "glutSetKeyRepeat", "glutInitContextVersion", "glutInitContextFlags",
    "glutInitContextProfile", "glutInitDisplayString", "glutReportErrors",
    "glutEstablishOverlay", "glutRemoveOverlay", "glutUseLayer", "glutPostOverlayRedisplay",
    "glutPostWindowOverlayRedisplay", "glutShowOverlay", "glutHideOverlay", "glutOverlayDisplayFunc",
    "glutSetupVideoResizing", "glutStopVideoResizing", "glutVideoResize", "glutVideoPan",
]


class WindowState:
    """What these calls record (one window per process, so one of these)."""

    def __init__(self) -> None:
        self.cursor = GLUT_CURSOR_INHERIT
        self.visible = True
        self.full_screen = False
        self.icon_title = ""
        self.data: Any = None
        self.game_mode = {"width": -1, "height": -1, "depth": -1, "rate": -1}
        self.game_mode_active = False
        self.ignore_key_repeat = 0
        self.key_repeat = GLUT_KEY_REPEAT_ON
        self.context = {"major": 1, "minor": 0, "flags": 0, "profile": 0}


def current_state() -> WindowState:
    """The state of this process's GLUT session (a new session starts from the defaults)."""
    session = _g()._session
    state = getattr(session, "window_state", None)
    if state is None:
        state = session.window_state = WindowState()
    return state


def _pyglet_window():
    """The pyglet window behind a GLUT window, or None headless."""
    host = _g()._session.host
    window = getattr(host, "window", None)
    mglw = getattr(window, "_mglw", None)
    return getattr(mglw, "_window", None)


def _on_window(action: Callable[[Any], None]) -> None:
    window = _pyglet_window()
    if window is not None:
        action(window)


# -- window management --------------------------------------------------------------------------------


def glutShowWindow() -> None:
    current_state().visible = True
    _on_window(lambda w: w.set_visible(True))


def glutHideWindow() -> None:
    current_state().visible = False
    _on_window(lambda w: w.set_visible(False))


def glutIconifyWindow() -> None:
    _on_window(lambda w: w.minimize())


def glutPushWindow() -> None:
    """Lower the window (the window manager decides; headless: nothing to stack)."""


def glutPopWindow() -> None:
    _on_window(lambda w: w.activate())


def glutFullScreenToggle() -> None:
    current_state().full_screen = not current_state().full_screen
    _on_window(lambda w: w.set_fullscreen(current_state().full_screen))


#: GLUT cursors -> pyglet's system cursor names (None: hide the cursor)
_PYGLET_CURSORS = {
    GLUT_CURSOR_RIGHT_ARROW: "default", GLUT_CURSOR_LEFT_ARROW: "default", GLUT_CURSOR_INFO: "hand",
    GLUT_CURSOR_DESTROY: "no", GLUT_CURSOR_HELP: "help", GLUT_CURSOR_CYCLE: "size",
    GLUT_CURSOR_SPRAY: "crosshair", GLUT_CURSOR_WAIT: "wait", GLUT_CURSOR_TEXT: "text",
    GLUT_CURSOR_CROSSHAIR: "crosshair", GLUT_CURSOR_FULL_CROSSHAIR: "crosshair",
    GLUT_CURSOR_UP_DOWN: "size_up_down", GLUT_CURSOR_LEFT_RIGHT: "size_left_right",
    GLUT_CURSOR_TOP_SIDE: "size_up", GLUT_CURSOR_BOTTOM_SIDE: "size_down", GLUT_CURSOR_LEFT_SIDE: "size_left",
    GLUT_CURSOR_RIGHT_SIDE: "size_right", GLUT_CURSOR_TOP_LEFT_CORNER: "size_up_left",
    GLUT_CURSOR_TOP_RIGHT_CORNER: "size_up_right", GLUT_CURSOR_BOTTOM_RIGHT_CORNER: "size_down_right",
    GLUT_CURSOR_BOTTOM_LEFT_CORNER: "size_down_left", GLUT_CURSOR_INHERIT: "default", GLUT_CURSOR_NONE: None,
}


def glutSetCursor(cursor: int) -> None:
    """Set the window's cursor (``GLUT_CURSOR_*``); glutGet(GLUT_WINDOW_CURSOR) reports it."""
    cursor = int(cursor)
    current_state().cursor = cursor

    def apply(window) -> None:
        name = _PYGLET_CURSORS.get(cursor, "default")
        window.set_mouse_visible(name is not None)
        if name is not None:
            window.set_mouse_cursor(window.get_system_mouse_cursor(None if name == "default" else name))

    _on_window(apply)


def glutWarpPointer(x: int, y: int) -> None:
    """Move the pointer to (x, y) in window coordinates (origin at the top left)."""

    def apply(window) -> None:
        window.set_mouse_position(int(x), int(window.height) - int(y))

    _on_window(apply)


def glutSetIconTitle(title: str | bytes) -> None:
    current_state().icon_title = title.decode("utf-8", "replace") if isinstance(title, bytes) else str(title)


def glutPostWindowRedisplay(window: int) -> None:
    """glutPostRedisplay for window ``window`` (glfixed has one: 1)."""
    if int(window) == _g().glutGetWindow():
        _g().glutPostRedisplay()


def glutSetWindowData(data: Any) -> None:
    """Keep ``data`` with the window (any Python object)."""
    current_state().data = data


def glutGetWindowData() -> Any:
    return current_state().data


# -- game mode ------------------------------------------------------------------------------------------


def glutGameModeString(string: str | bytes) -> None:
    """``"WxH"``, ``":bpp"``, ``"@hz"`` in freeglut's syntax (``"800x600:32@60"``); parts not
    given stay -1."""
    text = string.decode() if isinstance(string, bytes) else str(string)
    match = re.fullmatch(r"\s*(?:(\d+)x(\d+))?\s*(?::(\d+))?\s*(?:@(\d+))?\s*", text)
    if match is None:
        return
    w, h, depth, rate = (int(g) if g else -1 for g in match.groups())
    current_state().game_mode = {"width": w, "height": h, "depth": depth, "rate": rate}


def glutEnterGameMode() -> int:
    """Open the window at the game mode's size (full screen in a window); returns its id."""
    size = (current_state().game_mode["width"], current_state().game_mode["height"])
    if size[0] > 0 and size[1] > 0:
        _g().glutInitWindowSize(*size)
    window = _g().glutCreateWindow("glut game mode")
    current_state().game_mode_active = True
    current_state().full_screen = True
    _on_window(lambda w: w.set_fullscreen(True))
    return window


def glutLeaveGameMode() -> None:
    if current_state().game_mode_active:
        current_state().game_mode_active = False
        current_state().full_screen = False
        _g().glutDestroyWindow()


# -- callbacks ------------------------------------------------------------------------------------------


def glutCloseFunc(func: Callable[[], None] | None) -> None:
    """Called when the window is destroyed (the user closed it, glutDestroyWindow, the loop's end)."""
    _g()._set("close", func)


glutWMCloseFunc = glutCloseFunc


def glutWindowStatusFunc(func: Callable[[int], None] | None) -> None:
    """Called with GLUT_FULLY_RETAINED once the window is shown (after the first reshape)."""
    _g()._set("window_status", func)


def glutMouseWheelFunc(func: Callable[[int, int, int, int], None] | None) -> None:
    """``func(wheel, direction, x, y)`` per wheel step (wheel 0; direction +1 up, -1 down);
    while set, the mouse callback no longer sees the wheel as buttons 3 and 4."""
    _g()._set("mouse_wheel", func)


def _device_callback(name: str, doc: str):
    def register(func, *args) -> None:
        _g()._set(name, func)

    register.__name__ = register.__qualname__ = name
    register.__doc__ = doc + "  glfixed has no such device, so it is never called (as freeglut without one)."
    return register


glutSpaceballMotionFunc = _device_callback("glutSpaceballMotionFunc", "The spaceball's translation callback.")
glutSpaceballRotateFunc = _device_callback("glutSpaceballRotateFunc", "The spaceball's rotation callback.")
glutSpaceballButtonFunc = _device_callback("glutSpaceballButtonFunc", "The spaceball's button callback.")
glutButtonBoxFunc = _device_callback("glutButtonBoxFunc", "The button box's callback.")
glutDialsFunc = _device_callback("glutDialsFunc", "The dials' callback.")
glutTabletMotionFunc = _device_callback("glutTabletMotionFunc", "The tablet's motion callback.")
glutTabletButtonFunc = _device_callback("glutTabletButtonFunc", "The tablet's button callback.")
glutJoystickFunc = _device_callback("glutJoystickFunc", "The joystick callback (with its poll interval).")


def glutForceJoystickFunc() -> None:
    """Poll the joystick now: there is none, so no callback runs."""


def glutIgnoreKeyRepeat(ignore: int) -> None:
    current_state().ignore_key_repeat = int(bool(ignore))


def glutSetKeyRepeat(mode: int) -> None:
    """GLUT_KEY_REPEAT_OFF, _ON or _DEFAULT (recorded: scripted keys never repeat)."""
    if int(mode) in (GLUT_KEY_REPEAT_OFF, GLUT_KEY_REPEAT_ON, GLUT_KEY_REPEAT_DEFAULT):
        current_state().key_repeat = GLUT_KEY_REPEAT_ON if int(mode) == GLUT_KEY_REPEAT_DEFAULT else int(mode)


# -- initialisation requests ---------------------------------------------------------------------------


def glutInitContextVersion(major: int, minor: int) -> None:
    current_state().context["major"], current_state().context["minor"] = int(major), int(minor)


def glutInitContextFlags(flags: int) -> None:
    current_state().context["flags"] = int(flags)


def glutInitContextProfile(profile: int) -> None:
    current_state().context["profile"] = int(profile)


def _display_words() -> dict[str, int]:
    """glutInitDisplayString's capability words -> display mode bits (freeglut's table)."""
    g = _g()
    return {
        "alpha": g.GLUT_ALPHA, "acca": g.GLUT_ACCUM, "acc": g.GLUT_ACCUM, "depth": g.GLUT_DEPTH,
        "double": g.GLUT_DOUBLE, "single": g.GLUT_SINGLE, "index": g.GLUT_INDEX, "luminance": g.GLUT_LUMINANCE,
        "rgb": g.GLUT_RGB, "rgba": g.GLUT_RGBA, "stencil": g.GLUT_STENCIL, "stereo": g.GLUT_STEREO,
        "samples": g.GLUT_MULTISAMPLE, "aux": GLUT_AUX, "srgb": GLUT_SRGB, "borderless": GLUT_BORDERLESS,
    }


def glutInitDisplayString(string: str | bytes) -> None:
    """Set the display mode from capability words (comparators and numbers are read past)."""
    text = string.decode() if isinstance(string, bytes) else str(string)
    mode, words = 0, _display_words()
    for word in re.findall(r"[A-Za-z]+", re.sub(r"(=|!=|<=|>=|<|>|~)\s*\d+", " ", text)):
        mode |= words.get(word.lower(), 0)
    _g().glutInitDisplayMode(mode)


def glutReportErrors() -> None:
    """Print every pending GL error to stderr, as freeglut's glutReportErrors does."""
    from glfixed.gl import glGetError
    from glfixed.glu import gluErrorString

    while (error := glGetError()) != 0:
        text = gluErrorString(error) or b"unknown error"
        print(f"glfixed.glut: GL error: {text.decode()}", file=sys.stderr)


# -- freeglut's overlay and video-resize calls: not implemented by freeglut either ---------------------


def _freeglut_noop(name: str):
    def noop(*args) -> None:
        return None

    noop.__name__ = noop.__qualname__ = name
    noop.__doc__ = "Does nothing, as in freeglut (which has no overlays nor video resizing)."
    return noop


glutEstablishOverlay = _freeglut_noop("glutEstablishOverlay")
glutRemoveOverlay = _freeglut_noop("glutRemoveOverlay")
glutUseLayer = _freeglut_noop("glutUseLayer")
glutPostOverlayRedisplay = _freeglut_noop("glutPostOverlayRedisplay")
glutPostWindowOverlayRedisplay = _freeglut_noop("glutPostWindowOverlayRedisplay")
glutShowOverlay = _freeglut_noop("glutShowOverlay")
glutHideOverlay = _freeglut_noop("glutHideOverlay")
glutOverlayDisplayFunc = _freeglut_noop("glutOverlayDisplayFunc")
glutSetupVideoResizing = _freeglut_noop("glutSetupVideoResizing")
glutStopVideoResizing = _freeglut_noop("glutStopVideoResizing")
glutVideoResize = _freeglut_noop("glutVideoResize")
glutVideoPan = _freeglut_noop("glutVideoPan")
