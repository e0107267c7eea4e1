"""The rest of freeglut's API in glfixed.glut: state queries against real freeglut (in an Xvfb
window), and the callbacks, game mode, cursors and requests headless."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from _glut_helpers import Xvfb, run
from glfixed import glut

#: the same calls on freeglut and on glfixed before the queries
SETUP = """
glutInitContextVersion(2, 1)
glutInitContextFlags(GLUT_DEBUG)
glutInitContextProfile(GLUT_COMPATIBILITY_PROFILE)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(32, 24)
glutCreateWindow(b"states")
glutSetCursor(GLUT_CURSOR_WAIT)
glutIgnoreKeyRepeat(1)
"""
GET = ("GLUT_INIT_STATE", "GLUT_INIT_MAJOR_VERSION", "GLUT_INIT_MINOR_VERSION", "GLUT_INIT_FLAGS", "GLUT_INIT_PROFILE",
       "GLUT_WINDOW_CURSOR", "GLUT_WINDOW_COLORMAP_SIZE", "GLUT_WINDOW_ACCUM_RED_SIZE", "GLUT_WINDOW_ACCUM_GREEN_SIZE",
       "GLUT_WINDOW_ACCUM_BLUE_SIZE", "GLUT_WINDOW_ACCUM_ALPHA_SIZE", "GLUT_DISPLAY_MODE_POSSIBLE",
       "GLUT_WINDOW_BORDER_WIDTH", "GLUT_WINDOW_HEADER_HEIGHT", "GLUT_RENDERING_CONTEXT", "GLUT_WINDOW_DOUBLEBUFFER",
       "GLUT_WINDOW_RGBA", "GLUT_INIT_DISPLAY_MODE", "GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT")
DEVICE = ("GLUT_HAS_KEYBOARD", "GLUT_HAS_MOUSE", "GLUT_HAS_SPACEBALL", "GLUT_HAS_DIAL_AND_BUTTON_BOX", "GLUT_HAS_TABLET",
          "GLUT_NUM_MOUSE_BUTTONS", "GLUT_NUM_SPACEBALL_BUTTONS", "GLUT_NUM_BUTTON_BOX_BUTTONS", "GLUT_NUM_DIALS",
          "GLUT_NUM_TABLET_BUTTONS", "GLUT_DEVICE_IGNORE_KEY_REPEAT", "GLUT_DEVICE_KEY_REPEAT", "GLUT_HAS_JOYSTICK",
          "GLUT_OWNS_JOYSTICK", "GLUT_JOYSTICK_BUTTONS", "GLUT_JOYSTICK_AXES", "GLUT_JOYSTICK_POLL_RATE")
LAYER = ("GLUT_OVERLAY_POSSIBLE", "GLUT_LAYER_IN_USE", "GLUT_HAS_OVERLAY", "GLUT_TRANSPARENT_INDEX",
         "GLUT_NORMAL_DAMAGED", "GLUT_OVERLAY_DAMAGED")
VIDEO = ("GLUT_VIDEO_RESIZE_POSSIBLE", "GLUT_VIDEO_RESIZE_IN_USE", "GLUT_VIDEO_RESIZE_X_DELTA",
         "GLUT_VIDEO_RESIZE_Y_DELTA", "GLUT_VIDEO_RESIZE_WIDTH_DELTA", "GLUT_VIDEO_RESIZE_HEIGHT_DELTA",
         "GLUT_VIDEO_RESIZE_X", "GLUT_VIDEO_RESIZE_Y", "GLUT_VIDEO_RESIZE_WIDTH", "GLUT_VIDEO_RESIZE_HEIGHT")
QUERY = f"""
import json, sys
out = {{}}
for function, names in (("glutGet", {GET!r}), ("glutDeviceGet", {DEVICE!r}), ("glutLayerGet", {LAYER!r}),
                        ("glutVideoResizeGet", {VIDEO!r})):
    for name in names:
        out[function + " " + name] = int(globals()[function](globals()[name]))
out["glutGet unknown"] = int(glutGet(4321))
print("STATES " + json.dumps(out))
"""


@pytest.fixture(scope="module")
def freeglut_states(tmp_path_factory):
    import oracles

    oracles.need("glut", "xvfb", "legacy")
    server = Xvfb()
    try:
        folder = tmp_path_factory.mktemp("freeglut_states")
        program = folder / "states.py"
        program.write_text("import os\nfrom OpenGL.GLUT import *\nglutInit([b'states'])\n" + SETUP + QUERY
                           + "sys.stdout.flush()\nos._exit(0)\n")
        result = run([str(program)], folder, DISPLAY=server.display, PYOPENGL_PLATFORM=None)
    finally:
        server.stop()
    assert result.returncode == 0, result.stderr
    line = next(li for li in result.stdout.splitlines() if li.startswith("STATES "))
    return json.loads(line[len("STATES "):])


@pytest.fixture
def session(monkeypatch, tmp_path):
    monkeypatch.setenv("GLFIXED_GLUT", "headless")
    monkeypatch.setenv("GLFIXED_GLUT_OUT", str(tmp_path))
    monkeypatch.setenv("GLFIXED_GLUT_NAME", "t")
    for var in ("GLFIXED_GLUT_KEYS", "GLFIXED_GLUT_FRAMES", "GLFIXED_GLUT_FRAME_MS", "GLFIXED_BACKEND"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setattr(glut, "_session", glut.Session())
    yield glut._session
    glut.glutDestroyWindow()


def test_states_are_freegluts(freeglut_states, session):
    namespace = {name: getattr(glut, name) for name in dir(glut) if name.startswith(("glut", "GLUT_"))}
    namespace["sys"] = __import__("sys")
    exec("glutInit([b'states'])\n" + SETUP, namespace)  # noqa: S102
    printed = {}
    namespace["print"] = lambda text: printed.setdefault("line", text)
    exec(QUERY, namespace)  # noqa: S102
    ours = json.loads(printed["line"][len("STATES "):])
    assert ours == freeglut_states


def test_window_status_and_visibility_after_the_first_reshape(session):
    log = []
    glut.glutInitWindowSize(8, 6)
    glut.glutCreateWindow("t")
    glut.glutReshapeFunc(lambda w, h: log.append("reshape"))
    glut.glutWindowStatusFunc(lambda state: log.append(("status", state)))
    glut.glutVisibilityFunc(lambda state: log.append(("visibility", state)))
    glut.glutDisplayFunc(lambda: log.append("display"))
    glut.glutCloseFunc(lambda: log.append("close"))
    glut.glutMainLoop()
    assert log == ["reshape", ("status", glut.GLUT_FULLY_RETAINED), ("visibility", glut.GLUT_VISIBLE), "display",
                   "close"]


def test_mouse_wheel_callback_takes_the_wheel(session):
    glut.glutCreateWindow("t")
    seen = []
    glut.glutMouseFunc(lambda *args: seen.append(("mouse", *args)))
    session.mouse(3, True, 4, 5)
    session.mouse(3, False, 4, 5)
    glut.glutMouseWheelFunc(lambda *args: seen.append(("wheel", *args)))
    session.mouse(3, True, 4, 5)
    session.mouse(3, False, 4, 5)
    session.mouse(4, True, 1, 2)
    session.mouse(0, True, 1, 2)
    assert seen == [("mouse", 3, glut.GLUT_DOWN, 4, 5), ("mouse", 3, glut.GLUT_UP, 4, 5), ("wheel", 0, 1, 4, 5),
                    ("wheel", 0, -1, 1, 2), ("mouse", 0, glut.GLUT_DOWN, 1, 2)]


def test_game_mode_opens_the_window_at_its_size(session):
    assert glut.glutGameModeGet(glut.GLUT_GAME_MODE_POSSIBLE) == 0
    glut.glutGameModeString("40x30:32@60")
    assert [glut.glutGameModeGet(s) for s in (glut.GLUT_GAME_MODE_POSSIBLE, glut.GLUT_GAME_MODE_WIDTH,
                                              glut.GLUT_GAME_MODE_HEIGHT, glut.GLUT_GAME_MODE_PIXEL_DEPTH,
                                              glut.GLUT_GAME_MODE_REFRESH_RATE)] == [1, 40, 30, 32, 60]
    assert glut.glutEnterGameMode() == 1
    assert glut.glutGameModeGet(glut.GLUT_GAME_MODE_ACTIVE) == 1
    assert (glut.glutGet(glut.GLUT_WINDOW_WIDTH), glut.glutGet(glut.GLUT_WINDOW_HEIGHT)) == (40, 30)
    glut.glutLeaveGameMode()
    assert glut.glutGetWindow() == 0 and glut.glutGameModeGet(glut.GLUT_GAME_MODE_ACTIVE) == 0


def test_window_requests_headless(session, capsys):
    glut.glutCreateWindow("t")
    glut.glutSetWindowData({"level": 3})
    assert glut.glutGetWindowData() == {"level": 3}
    glut.glutSetCursor(glut.GLUT_CURSOR_CROSSHAIR)
    assert glut.glutGet(glut.GLUT_WINDOW_CURSOR) == glut.GLUT_CURSOR_CROSSHAIR
    for call in (glut.glutHideWindow, glut.glutShowWindow, glut.glutIconifyWindow, glut.glutPushWindow,
                 glut.glutPopWindow, glut.glutFullScreenToggle, glut.glutEstablishOverlay, glut.glutRemoveOverlay):
        call()
    glut.glutWarpPointer(3, 4)
    glut.glutSetIconTitle("icon")
    glut.glutPostWindowRedisplay(1)
    assert session.redisplay
    assert glut.glutExtensionSupported("GL_glfixed_per_fragment") == 1
    assert glut.glutExtensionSupported("GL_ARB_nonexistent") == 0
    assert glut.glutGetProcAddress("glutSolidTeapot") is glut.glutSolidTeapot
    from glfixed.gl import GL_FOG_HINT, glBegin, glHint

    assert glut.glutGetProcAddress(b"glHint") is glHint and glut.glutGetProcAddress("nothing") is None
    assert glut.glutGetModeValues(glut.GLUT_MULTISAMPLE) == [4]  # freeglut on llvmpipe (measured)
    assert glut.glutGetModeValues(glut.GLUT_DEPTH) == []
    glHint(GL_FOG_HINT, 12345)  # GL_INVALID_ENUM
    glBegin(12345)  # GL_INVALID_ENUM again: the first error is kept
    glut.glutReportErrors()
    assert capsys.readouterr().err == "glfixed.glut: GL error: invalid enumerant\n"


def test_display_string_sets_the_mode_bits(session):
    glut.glutInitDisplayString("rgba double depth>=16 stencil~8 samples=4 acc")
    mode = glut.glutGet(glut.GLUT_INIT_DISPLAY_MODE)
    assert mode == glut.GLUT_RGBA | glut.GLUT_DOUBLE | glut.GLUT_DEPTH | glut.GLUT_STENCIL | glut.GLUT_MULTISAMPLE | glut.GLUT_ACCUM
    glut.glutInitDisplayString(b"index single")
    assert glut.glutGet(glut.GLUT_INIT_DISPLAY_MODE) == glut.GLUT_INDEX


def test_device_callbacks_are_kept_and_never_called(session):
    calls = []
    for register in (glut.glutSpaceballMotionFunc, glut.glutSpaceballRotateFunc, glut.glutSpaceballButtonFunc,
                     glut.glutButtonBoxFunc, glut.glutDialsFunc, glut.glutTabletMotionFunc, glut.glutTabletButtonFunc):
        register(lambda *args: calls.append(args))
    glut.glutJoystickFunc(lambda *args: calls.append(args), 10)
    glut.glutForceJoystickFunc()
    glut.glutCreateWindow("t")
    glut.glutDisplayFunc(lambda: None)
    glut.glutMainLoop()
    assert calls == [] and glut.glutDeviceGet(glut.GLUT_HAS_JOYSTICK) == 0

