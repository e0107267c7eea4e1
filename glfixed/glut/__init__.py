"""GLUT for glfixed: windows, callbacks and the main loop, plus GLUT's shapes.

Replace ``from OpenGL.GLUT import *`` with ``from glfixed.glut import *``.  Names,
signatures and constants are freeglut's as PyOpenGL exposes them: the keyboard
callback gets ``(key: bytes of length 1, x, y)``, the special callback
``(key: int, x, y)`` with ``GLUT_KEY_*`` values, the mouse callback
``(button, state, x, y)`` with the wheel as buttons 3 (up) and 4 (down); mouse
coordinates have their origin at the window's top left.  One window per process.

Where it runs is chosen by environment variables, so an unchanged program runs
in a window, headless in CI, or scripted:

``GLFIXED_GLUT``
    ``window`` (default): a real window (moderngl-window over pyglet; needs a
    display, else :func:`glutCreateWindow` raises
    :class:`~glfixed.contexts.window.NoDisplayError` saying how to run headless).
    ``headless``: no window; :func:`glutCreateWindow` makes an offscreen context
    with ``glfixed.create_context(w, h, backend=$GLFIXED_BACKEND or "auto")``
    (``GLFIXED_BACKEND=cpu`` renders with the numpy reference).
``GLFIXED_GLUT_FRAMES``
    how many frames :func:`glutMainLoop` renders before it returns.  Headless:
    default ``max(1, number of keys)``.  In a window: unset means run until the
    window closes; set, the window run is *scripted* (it stops after that many
    frames and records them as the headless run does).
``GLFIXED_GLUT_KEYS``
    keys typed one per frame, before that frame's display: frame ``i`` first gets
    key ``i`` (keyboard callback then keyboard-up callback).  Characters stand for
    themselves; ``<NAME>`` is a special key (``<LEFT>``, ``<F1>``, ... see
    :data:`~glfixed.contexts.window.SPECIAL_KEYS`) or ``<ESC>``, ``<ENTER>``,
    ``<TAB>``, ``<BACKSPACE>``, ``<DELETE>``, ``<LT>`` (a literal ``<``); ``<NONE>``
    types nothing that frame (``<NONE>x``: frame 0 as started, frame 1 after ``x``).  In a
    window the keys go through pyglet's event dispatch, as typed keys do.

    ``<MENU:BUTTON:PATH>`` chooses a menu entry in that frame instead of a key:
    BUTTON is ``LEFT``, ``MIDDLE`` or ``RIGHT`` (the menu attached to that button);
    PATH names the entry, through submenus, with ``/``: each step an item number
    from 1 or an entry's label (the first with that label), e.g.
    ``<MENU:RIGHT:Shape/Teapot>``, ``<MENU:RIGHT:2/1>`` (item 1 of the submenu of item
    2), ``<MENU:RIGHT:Lighting: on>``.  A label with ``/`` or ``>`` in it, or one that
    is all digits, is named by its number.  The choice runs as freeglut runs a
    click on that entry: the status callbacks (``glutMenuStatusFunc``,
    ``glutMenuStateFunc``) see ``GLUT_MENU_IN_USE`` then ``GLUT_MENU_NOT_IN_USE``,
    both at the window's centre, then the menu's callback gets the entry's value
    with its menu current (:mod:`glfixed.glut.menus`).  Naming a button without a
    menu, an item that is not there, or a submenu's own entry stops the run with a
    :class:`GlutError` that says so.  In a window the pointer does it, through
    pyglet's event dispatch: the button goes down at the window's centre, the
    pointer moves over each entry of the path, the button comes up on the last.
    Mouse events take a frame each too (:mod:`glfixed.glut.mouse`): ``<CLICK:X,Y>``
    (left button down, then up, at window pixel (X, Y) from the top-left corner, as
    the mouse callback receives it), ``<CLICK:BUTTON:X,Y>`` (LEFT, MIDDLE, RIGHT,
    WHEEL_UP, WHEEL_DOWN), ``<PRESS:BUTTON:X,Y>`` and ``<RELEASE:BUTTON:X,Y>`` (one
    half: a drag), ``<MOVE:X,Y>`` (the motion callback while a button is down, the
    passive-motion callback otherwise).  ``<NONE><CLICK:120,80>`` draws frame 0, then
    clicks before frame 1.  In a window they go to the window's mouse handlers (so
    the viewer sees them as clicks on its window).
``GLFIXED_GLUT_OUT``
    folder for the recorded frames (default ``out``): frame ``i`` is written as
    ``<OUT>/<name>_<iii>.png`` (``i`` zero-padded to 3 digits), ``<name>`` the
    stem of the program's file (``sys.argv[0]``; ``glut`` when there is none, or
    ``$GLFIXED_GLUT_NAME`` when set), e.g. ``out/ex7_1_lit_sphere_000.png``.
    The image is what the window shows: at the frame's first :func:`glutSwapBuffers`
    the back buffer just before the swap (the front buffer of a single-buffered
    window), else, when the display callback returns, the front buffer
    (``tests/freeglut_driver.py`` records freeglut + Mesa frames the same way).
``GLFIXED_GLUT_FRAME_MS``
    headless only: the virtual time between frames (default 16).  Headless,
    ``glutGet(GLUT_ELAPSED_TIME)`` is ``frame * FRAME_MS`` and timers fire by that
    clock, so headless runs are deterministic.

Each frame of a recorded run does, in order: the frame's key, due timers, the
idle callback, the display callback, the capture.  The reshape callback runs
once with the window size before the first display (the default reshape calls
``glViewport(0, 0, w, h)``), and again on each resize; after that first reshape the
window status callback gets ``GLUT_FULLY_RETAINED`` and the visibility callback
``GLUT_VISIBLE``.  The rest of freeglut's API (cursors, game mode, device and layer
queries ...) is in :mod:`glfixed.glut.window` and :mod:`glfixed.glut.queries`.

The window's framebuffer has what :func:`glutInitDisplayMode` asked for, as
freeglut gets it from Mesa under Xvfb (measured, Mesa 22.3.6): a back buffer with
``GLUT_DOUBLE``; alpha only with ``GLUT_ALPHA``; a 32-bit depth buffer with
``GLUT_DEPTH``; an 8-bit stencil buffer and a 24-bit depth buffer with
``GLUT_STENCIL`` (with or without ``GLUT_DEPTH``); 4 samples with
``GLUT_MULTISAMPLE``.  Without a depth buffer the depth test always passes.
Headless and in a window alike glfixed renders into a framebuffer object with
exactly those buffers; a window shows its front buffer.

Menus (``glutCreateMenu``, ``glutAddMenuEntry``, ``glutAddSubMenu``, ``glutAttachMenu``
...) are freeglut's: :mod:`glfixed.glut.menus` keeps them, and in a window the
attached button opens a pop-up drawn over the program's picture
(:mod:`glfixed.glut.menu_popup`).  The recorded frames never show a pop-up (freeglut
draws its menus in windows of their own).

The main loop returns when the window is closed or :func:`glutLeaveMainLoop` is
called (freeglut's ``GLUT_ACTION_GLUTMAINLOOP_RETURNS``).  An exception raised
by a callback (``SystemExit`` from ``sys.exit()`` included) ends the loop, the
window is closed, and :func:`glutMainLoop` re-raises it: Python prints its
traceback and the process exits non-zero.

The package by concern: this module holds the API (init, window, callbacks, loop,
``glutGet``) and this process's :class:`~glfixed.glut.session.Session`;
:mod:`glfixed.glut.hosts` the headless and window hosts; :mod:`glfixed.glut.script` the
scripted run's keys; :mod:`glfixed.glut.menus`, :mod:`~glfixed.glut.menu_popup`,
:mod:`~glfixed.glut.mouse`, :mod:`~glfixed.glut.fonts`, :mod:`~glfixed.glut.shapes`,
:mod:`~glfixed.glut.window`, :mod:`~glfixed.glut.queries` and
:mod:`~glfixed.glut.constants` the rest, all re-exported here.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable
from typing import Any

from glfixed.errors import GLUTError, GlutError  # noqa: F401 (PyOpenGL's names)
from glfixed.glut.menus import *  # noqa: F403
from glfixed.glut.fonts import *  # noqa: F403
from glfixed.glut.shapes import *  # noqa: F403
from glfixed.glut.constants import *  # noqa: F403  (freeglut's values)
from glfixed.glut.hosts import Host, _default_host
from glfixed.glut.session import Session

# names this module had before the package was split by concern (the viewer, the capture
# host and the tests read them from here)
from glfixed.context import Context  # noqa: F401
from glfixed.frame import BACK, FRONT, FramebufferConfig  # noqa: F401
from glfixed.glut.hosts import HeadlessHost, WindowHost  # noqa: F401
from glfixed.glut.menus import MenuPick, MenuSystem, parse_menu_pick  # noqa: F401
from glfixed.glut.mouse import MOUSE_TOKEN, MouseEvent, parse_mouse_event  # noqa: F401
from glfixed.glut.script import _CHAR_TOKENS, _SPECIAL_CODES, Script, _program_name, parse_keys  # noqa: F401
from glfixed.glut.session import display_mode_config  # noqa: F401


#: the viewer replaces this to run programs in its own window
host_factory: Callable[[], Host] = _default_host


_session = Session()


def _window_host() -> Host:
    if _session.host is None:
        raise GlutError("no window: call glutCreateWindow first")
    return _session.host


def _set(name: str, fn: Callable | None) -> None:
    if fn is not None and not callable(fn):
        raise TypeError(f"glut{name}: {fn!r} is not callable")
    _session.callbacks[name] = fn


# -- initialisation ----------------------------------------------------------------------


def glutInit(*argv: Any) -> list[str]:
    """Start GLUT; returns the arguments (glfixed takes no GLUT options from them)."""
    if len(argv) == 1 and isinstance(argv[0], (list, tuple)):
        args = [str(a) for a in argv[0]]
    else:
        args = [str(a) for a in argv]
    _session.start = time.monotonic()
    return args


def glutInitDisplayMode(mode: int) -> None:
    _session.display_mode = int(mode)


def glutInitWindowSize(width: int, height: int) -> None:
    if width > 0 and height > 0:
        _session.init_size = (int(width), int(height))


def glutInitWindowPosition(x: int, y: int) -> None:
    _session.init_position = (int(x), int(y))


def glutCreateWindow(title: str | bytes) -> int:
    """Open the window (or the headless context), make its context current; returns 1."""
    if _session.host is not None:
        raise GlutError("glfixed.glut supports one window per process")
    if isinstance(title, bytes):
        title = title.decode("utf-8", "replace")
    host = host_factory()
    ctx = host.open(_session, str(title), *_session.init_size, _session.init_position)
    ctx.make_current()
    _session.host = host
    return 1


def glutDestroyWindow(window: int = 1) -> None:
    host = _session.host
    if host is not None:
        _session.menus.window_destroyed()
        close = _session.callbacks.get("close")  # glutCloseFunc (glfixed.glut.window)
        try:
            if close is not None:
                close()
        finally:
            host.close()
            _session.host = None


def glutGetWindow() -> int:
    return 1 if _session.host is not None else 0


def glutSetWindow(window: int) -> None:
    pass


def glutSetWindowTitle(title: str | bytes) -> None:
    if isinstance(title, bytes):
        title = title.decode("utf-8", "replace")
    _window_host().set_title(str(title))


def glutReshapeWindow(width: int, height: int) -> None:
    _window_host().reshape_window(int(width), int(height))


def glutPositionWindow(x: int, y: int) -> None:
    pass


def glutFullScreen() -> None:
    pass


def glutSetOption(what: int, value: int) -> None:
    """Accepted for freeglut compatibility; the main loop always returns on close."""


# -- callbacks -----------------------------------------------------------------------------


def glutDisplayFunc(func: Callable[[], None]) -> None:
    _set("display", func)


def glutReshapeFunc(func: Callable[[int, int], None] | None) -> None:
    _set("reshape", func)


def glutKeyboardFunc(func: Callable[[bytes, int, int], None] | None) -> None:
    _set("keyboard", func)


def glutKeyboardUpFunc(func: Callable[[bytes, int, int], None] | None) -> None:
    _set("keyboard_up", func)


def glutSpecialFunc(func: Callable[[int, int, int], None] | None) -> None:
    _set("special", func)


def glutSpecialUpFunc(func: Callable[[int, int, int], None] | None) -> None:
    _set("special_up", func)


def glutMouseFunc(func: Callable[[int, int, int, int], None] | None) -> None:
    _set("mouse", func)


def glutMotionFunc(func: Callable[[int, int], None] | None) -> None:
    _set("motion", func)


def glutPassiveMotionFunc(func: Callable[[int, int], None] | None) -> None:
    _set("passive_motion", func)


def glutIdleFunc(func: Callable[[], None] | None) -> None:
    _set("idle", func)


def glutVisibilityFunc(func: Callable[[int], None] | None) -> None:
    _set("visibility", func)


def glutEntryFunc(func: Callable[[int], None] | None) -> None:
    _set("entry", func)


def glutTimerFunc(msecs: int, func: Callable[[int], None], value: int) -> None:
    """Call ``func(value)`` once, ``msecs`` milliseconds from now."""
    if not callable(func):
        raise TypeError(f"glutTimerFunc: {func!r} is not callable")
    now = _session.host.elapsed_ms(_session) if _session.host else int((time.monotonic() - _session.start) * 1000)
    _session._timer_seq += 1
    heapq.heappush(_session.timers, (now + max(0, int(msecs)), _session._timer_seq, func, int(value)))


# -- the loop --------------------------------------------------------------------------------


def glutPostRedisplay() -> None:
    _session.redisplay = True


def glutSwapBuffers() -> None:
    """Flush the frame's commands and show it (headless: flush only)."""
    _window_host().swap(_session)


def glutMainLoop() -> None:
    """Run the event loop until the window closes, glutLeaveMainLoop is called, a
    recorded run's frames are done, or a callback raises (re-raised here)."""
    s = _session
    host = _window_host()
    if s.callbacks.get("display") is None:
        raise GlutError("glutMainLoop: no display callback registered (call glutDisplayFunc)")
    if s.in_main_loop:
        raise GlutError("glutMainLoop is already running")
    s.script = Script.from_environment(host.headless)
    s.captured = None
    s.leave = False
    s.error = None
    s.in_main_loop = True
    try:
        host.run(s)
    finally:
        s.in_main_loop = False
        try:
            glutDestroyWindow()
            s.menus.deinitialize()
        finally:
            error, s.error = s.error, None
    if error is not None:
        raise error


def glutMainLoopEvent() -> None:
    """freeglut: process pending events once (window only) and return."""
    host = _window_host()
    if getattr(host, "window", None) is not None:
        host.poll()
    if _session.error is not None:
        error, _session.error = _session.error, None
        raise error


def glutLeaveMainLoop() -> None:
    _session.leave = True


def glutGet(state: int) -> int:
    s = _session
    host = s.host
    if state == GLUT_ELAPSED_TIME:
        return host.elapsed_ms(s) if host else int((time.monotonic() - s.start) * 1000)
    if state in (GLUT_WINDOW_WIDTH, GLUT_WINDOW_HEIGHT):
        if host is None:
            return 0
        return host.size[0] if state == GLUT_WINDOW_WIDTH else host.size[1]
    if state == GLUT_INIT_WINDOW_WIDTH:
        return s.init_size[0]
    if state == GLUT_INIT_WINDOW_HEIGHT:
        return s.init_size[1]
    if state == GLUT_INIT_WINDOW_X:
        return s.init_position[0]
    if state == GLUT_INIT_WINDOW_Y:
        return s.init_position[1]
    if state == GLUT_INIT_DISPLAY_MODE:
        return s.display_mode
    if state == GLUT_WINDOW_RGBA:
        return 1
    config = host.context.config if host is not None else None
    sizes = {
        GLUT_WINDOW_DOUBLEBUFFER: lambda c: int(c.double),
        GLUT_WINDOW_DEPTH_SIZE: lambda c: c.depth_bits,
        GLUT_WINDOW_STENCIL_SIZE: lambda c: c.stencil_bits,
        GLUT_WINDOW_RED_SIZE: lambda c: 8,
        GLUT_WINDOW_GREEN_SIZE: lambda c: 8,
        GLUT_WINDOW_BLUE_SIZE: lambda c: 8,
        GLUT_WINDOW_ALPHA_SIZE: lambda c: 8 if c.alpha else 0,
        GLUT_WINDOW_BUFFER_SIZE: lambda c: 32 if c.alpha else 24,
        GLUT_WINDOW_NUM_SAMPLES: lambda c: c.samples,
        GLUT_WINDOW_STEREO: lambda c: 0,
    }
    if state in sizes:
        return sizes[state](config) if config is not None else 0
    if state in (GLUT_WINDOW_X, GLUT_WINDOW_Y):
        window = getattr(host, "window", None)
        if window is None:
            return 0
        return window.position[0 if state == GLUT_WINDOW_X else 1]
    if state in (GLUT_SCREEN_WIDTH, GLUT_SCREEN_HEIGHT):
        return 0
    if state == GLUT_MENU_NUM_ITEMS:
        return s.menus.num_items()
    from glfixed.glut.queries import extra_state

    return extra_state(state)


def glutGetModifiers() -> int:
    host = _session.host
    return getattr(host, "modifiers", 0) if host is not None else 0


from glfixed.glut.constants import *  # noqa: E402,F403
from glfixed.glut.window import *  # noqa: E402,F403
from glfixed.glut.queries import *  # noqa: E402,F403

GLUTerror = GLUTError  # PyOpenGL's names for GLUT failures (GlutError is one)

__all__ = [name for name in dir() if name.startswith(("glut", "GLUT_"))] + ["GlutError", "GLUTError", "GLUTerror"]
