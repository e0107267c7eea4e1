"""freeglut's state queries beyond glfixed.glut's glutGet core: the other glutGet states,
glutDeviceGet, glutLayerGet, glutGameModeGet, glutVideoResizeGet, and
glutExtensionSupported, glutGetProcAddress, glutGetModeValues.

Values are freeglut 3.4's where freeglut states them (measured under Xvfb); an unknown
state returns -1, as freeglut does (it also prints a warning).
"""

from __future__ import annotations

from glfixed.glut.constants import *  # noqa: F403
from glfixed.glut.window import current_state

def _g():
    """glfixed.glut (imported late: it imports this module at its end)."""
    from glfixed import glut

    return glut


__all__ = [
    "glutDeviceGet", "glutLayerGet", "glutGameModeGet", "glutVideoResizeGet",
    "glutExtensionSupported", "glutGetProcAddress", "glutGetModeValues",
]

#: glutDeviceGet: a keyboard and a 10-button mouse (freeglut's X11 count); no spaceball, dials,
#: tablet or joystick (the counts freeglut reports without those devices)
_DEVICES = {
    GLUT_HAS_KEYBOARD: 1, GLUT_HAS_MOUSE: 1, GLUT_HAS_SPACEBALL: 0, GLUT_HAS_DIAL_AND_BUTTON_BOX: 0,
    GLUT_HAS_TABLET: 0, GLUT_NUM_MOUSE_BUTTONS: 10, GLUT_NUM_SPACEBALL_BUTTONS: 2, GLUT_NUM_BUTTON_BOX_BUTTONS: 0,
    GLUT_NUM_DIALS: 0, GLUT_NUM_TABLET_BUTTONS: 0, GLUT_HAS_JOYSTICK: 0, GLUT_OWNS_JOYSTICK: 1,
    GLUT_JOYSTICK_BUTTONS: 32, GLUT_JOYSTICK_AXES: 2, GLUT_JOYSTICK_POLL_RATE: 0,
}
#: glutLayerGet: freeglut has no overlays
_LAYERS = {GLUT_OVERLAY_POSSIBLE: 0, GLUT_LAYER_IN_USE: GLUT_NORMAL, GLUT_HAS_OVERLAY: 0,
           GLUT_TRANSPARENT_INDEX: 0, GLUT_NORMAL_DAMAGED: 0, GLUT_OVERLAY_DAMAGED: -1}


def extra_state(state: int) -> int:
    """The glutGet states glfixed.glut's core does not answer (-1 for unknown ones)."""
    _window = current_state()
    context = _window.context
    simple = {
        GLUT_INIT_STATE: 1,
        GLUT_INIT_MAJOR_VERSION: context["major"], GLUT_INIT_MINOR_VERSION: context["minor"],
        GLUT_INIT_FLAGS: context["flags"], GLUT_INIT_PROFILE: context["profile"],
        GLUT_WINDOW_CURSOR: _window.cursor,
        # no window decorations glfixed knows of, no colormap (RGBA), no accumulation buffer (issue 14)
        GLUT_WINDOW_BORDER_WIDTH: 0, GLUT_WINDOW_HEADER_HEIGHT: 0, GLUT_WINDOW_COLORMAP_SIZE: 0,
        GLUT_WINDOW_ACCUM_RED_SIZE: 0, GLUT_WINDOW_ACCUM_GREEN_SIZE: 0, GLUT_WINDOW_ACCUM_BLUE_SIZE: 0,
        GLUT_WINDOW_ACCUM_ALPHA_SIZE: 0,
        GLUT_DISPLAY_MODE_POSSIBLE: 1,
        GLUT_RENDERING_CONTEXT: GLUT_CREATE_NEW_CONTEXT,
        GLUT_SCREEN_WIDTH_MM: 0, GLUT_SCREEN_HEIGHT_MM: 0,
    }
    return simple.get(int(state), -1)


def glutDeviceGet(state: int) -> int:
    """Input devices: a keyboard and a mouse; key repeat as glutIgnoreKeyRepeat/glutSetKeyRepeat set it."""
    state, _window = int(state), current_state()
    if state == GLUT_DEVICE_IGNORE_KEY_REPEAT:
        return _window.ignore_key_repeat
    if state == GLUT_DEVICE_KEY_REPEAT:
        return _window.key_repeat
    return _DEVICES.get(state, -1)


def glutLayerGet(state: int) -> int:
    """Overlay state: there are no overlays (as in freeglut)."""
    return _LAYERS.get(int(state), -1)


def glutGameModeGet(state: int) -> int:
    """Game mode: possible once glutGameModeString gave a size; the size, depth and rate it asked for."""
    _window = current_state()
    mode = _window.game_mode
    state = int(state)
    if state == GLUT_GAME_MODE_ACTIVE:
        return int(_window.game_mode_active)
    if state == GLUT_GAME_MODE_POSSIBLE:
        return int(mode["width"] > 0 and mode["height"] > 0)
    if state == GLUT_GAME_MODE_DISPLAY_CHANGED:
        return 0
    return {GLUT_GAME_MODE_WIDTH: mode["width"], GLUT_GAME_MODE_HEIGHT: mode["height"],
            GLUT_GAME_MODE_PIXEL_DEPTH: mode["depth"], GLUT_GAME_MODE_REFRESH_RATE: mode["rate"]}.get(state, -1)


def glutVideoResizeGet(state: int) -> int:
    """Video resizing is not possible (freeglut answers 0 for every state)."""
    return 0


def glutExtensionSupported(name: str | bytes) -> int:
    """1 if the current context's GL_EXTENSIONS lists ``name``, else 0."""
    from glfixed.gl import GL_EXTENSIONS, glGetString

    wanted = name.encode() if isinstance(name, str) else bytes(name)
    if not wanted or b" " in wanted or _g()._session.host is None:
        return 0
    return int(wanted in (glGetString(GL_EXTENSIONS) or b"").split())


def glutGetProcAddress(name: str | bytes):
    """The glfixed GL, GLU or GLUT function called ``name``, or None."""
    import glfixed.gl
    import glfixed.glu

    text = name.decode() if isinstance(name, bytes) else str(name)
    for module in (glfixed.gl, glfixed.glu, _g()):
        fn = getattr(module, text, None)
        if callable(fn) and text.startswith(("gl", "glu", "glut")):
            return fn
    return None


def glutGetModeValues(mode: int, size=None) -> list[int]:
    """The sample counts glfixed offers for GLUT_MULTISAMPLE: [4], as freeglut on Mesa's
    llvmpipe reports (measured under Xvfb); an empty list for any other mode, as freeglut
    returns.  ``size`` (the C API's count out-parameter) is accepted and ignored: the
    list's length is the count."""
    return [4] if mode == GLUT_MULTISAMPLE else []
