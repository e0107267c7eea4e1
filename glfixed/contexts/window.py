"""A real window with a GL 3.3 core context: moderngl-window's pyglet window.

:class:`Window` opens the window, owns its moderngl context and turns
pyglet's events (delivered through moderngl-window's callbacks) into a few
toolkit-neutral ones that :mod:`glfixed.glut` and :mod:`glfixed.cli.viewer`
consume:

* ``on_char(ch, x, y)``: a character key (``ch`` a 1-character ``str``: printable
  characters as typed, with Shift applied; Esc ``"\\x1b"``, Enter ``"\\r"``,
  Backspace ``"\\b"``, Tab ``"\\t"``, Delete ``"\\x7f"``, Ctrl+letter its control code);
* ``on_char_up(ch, x, y)``, ``on_special(name, x, y)``, ``on_special_up(name, x, y)``:
  ``name`` one of :data:`SPECIAL_KEYS` (``"LEFT"``, ``"F1"``, ...);
* ``on_mouse(button, pressed, x, y)``: button 0 left, 1 middle, 2 right, 3/4 wheel
  up/down (GLUT's numbering);
* ``on_motion(x, y, dragging)``, ``on_resize(w, h)``, ``on_close()``.

Coordinates are window pixels with the origin at the top left, as GLUT's.
The caller drives the loop: :meth:`Window.poll` dispatches pending events,
:meth:`Window.swap` shows the back buffer.  :meth:`Window.type_key` delivers
a key press through pyglet's own event dispatch (as the X server's events
are), for scripted runs and tests.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from typing import Any

import moderngl

from glfixed.errors import ContextError

#: special-key names (GLUT's glutSpecialFunc keys)
SPECIAL_KEYS = (
    "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12",
    "LEFT", "UP", "RIGHT", "DOWN", "PAGE_UP", "PAGE_DOWN", "HOME", "END", "INSERT",
    "NUM_LOCK", "BEGIN", "SHIFT_L", "SHIFT_R", "CTRL_L", "CTRL_R", "ALT_L", "ALT_R",
)

HEADLESS_HINT = (
    "To run a GLUT program without a window set GLFIXED_GLUT=headless (it renders "
    "GLFIXED_GLUT_FRAMES frames, default 1, to PNG files in GLFIXED_GLUT_OUT, default out/), "
    "or run it on a virtual display: xvfb-run -a python program.py"
)


class NoDisplayError(ContextError):
    """No window can be opened here (no display, or the display refused)."""


def display_problem() -> str | None:
    """Why no window can be opened on this system, or None if one may be."""
    if sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
        # pyglet's Linux windows are X11 windows (Wayland sessions provide Xwayland's DISPLAY)
        return "no display: the DISPLAY environment variable is not set"
    return None


def _noop(*_: Any) -> None:
    pass


class Window:
    """A resizable window with a 24-bit depth, double-buffered RGBA8 framebuffer.

    Args:
        title: the window's caption.
        width, height: the size of its framebuffer in pixels.
        position: (x, y) of the window's top-left corner on the screen, or None.
        resizable: let the user resize it.

    Raises:
        NoDisplayError: no display; the message says how to run headless.
        ContextError: moderngl-window / pyglet are missing.
    """

    def __init__(self, title: str, width: int, height: int,
                 position: tuple[int, int] | None = None, resizable: bool = True) -> None:
        problem = display_problem()
        if problem:
            raise NoDisplayError(f"cannot open a window: {problem}. {HEADLESS_HINT}")
        try:
            from moderngl_window.context.pyglet.window import Window as PygletWindow
            from pyglet.window import key
        except ImportError as error:
            raise ContextError(
                f"windows need moderngl-window and pyglet ({error}): pip install 'glfixed[window]'"
            ) from error
        except Exception as error:  # pyglet opens the display on import on some setups
            raise NoDisplayError(f"cannot open a window ({error}). {HEADLESS_HINT}") from error
        self._key = key
        try:
            self._mglw = PygletWindow(title=title, size=(int(width), int(height)), resizable=resizable,
                                      vsync=False, gl_version=(3, 3), cursor=True)
        except Exception as error:  # pyglet: NoSuchDisplayException, NoSuchConfigException ...
            raise NoDisplayError(f"cannot open a window ({type(error).__name__}: {error}). {HEADLESS_HINT}") from error
        w = self._mglw
        w.exit_key = None  # Esc belongs to the program (GLUT passes it as b"\x1b")
        w.fullscreen_key = None
        if position is not None and position[0] >= 0 and position[1] >= 0:
            w.position = (int(position[0]), int(position[1]))
        self.ctx: moderngl.Context = w.ctx
        self.mouse = (0, 0)
        self.buttons_down: set[int] = set()
        self.on_char: Callable[[str, int, int], None] = _noop
        self.on_char_up: Callable[[str, int, int], None] = _noop
        self.on_special: Callable[[str, int, int], None] = _noop
        self.on_special_up: Callable[[str, int, int], None] = _noop
        self.on_mouse: Callable[[int, bool, int, int], None] = _noop
        self.on_motion: Callable[[int, int, bool], None] = _noop
        self.on_resize: Callable[[int, int], None] = _noop
        self.on_close: Callable[[], None] = _noop
        self._specials = self._special_map()
        self._controls = {key.ESCAPE: "\x1b", key.BACKSPACE: "\b", key.TAB: "\t",
                          key.DELETE: "\x7f", key.ENTER: "\r", key.RETURN: "\r", key.NUM_ENTER: "\r"}
        # the character each pressed key typed, so its release reports the same one
        self._typed: dict[int, str] = {}
        w.key_event_func = self._key_event
        w.unicode_char_entered_func = self._text
        # moderngl-window turns pyglet's y (0 the bottom row, height - 1 the top one) into
        # height - y: the X server's row + 1, so one is taken off (freeglut reports the row)
        w.mouse_press_event_func = lambda x, y, b: self._button(x, y - 1, b, True)
        w.mouse_release_event_func = lambda x, y, b: self._button(x, y - 1, b, False)
        w.mouse_drag_event_func = lambda x, y, dx, dy: self._move(x, y - 1, True)
        w.mouse_position_event_func = lambda x, y, dx, dy: self._move(x, y - 1, False)
        w.mouse_scroll_event_func = self._scroll
        w.resize_func = lambda width, height: self.on_resize(int(width), int(height))
        w.close_func = lambda: self.on_close()

    # -- properties ------------------------------------------------------------
    @property
    def framebuffer(self) -> moderngl.Framebuffer:
        """The window's default framebuffer (what the screen shows after :meth:`swap`)."""
        return self.ctx.screen

    @property
    def size(self) -> tuple[int, int]:
        """The framebuffer's size in pixels."""
        return tuple(self._mglw.buffer_size)  # type: ignore[return-value]

    @size.setter
    def size(self, value: tuple[int, int]) -> None:
        self._mglw.size = (int(value[0]), int(value[1]))

    @property
    def position(self) -> tuple[int, int]:
        return tuple(self._mglw.position)  # type: ignore[return-value]

    @property
    def title(self) -> str:
        return self._mglw.title

    @title.setter
    def title(self, value: str) -> None:
        self._mglw.title = value

    @property
    def closing(self) -> bool:
        """True once the user closed the window (or :meth:`close` ran)."""
        return self._mglw.is_closing

    @property
    def modifiers(self) -> tuple[bool, bool, bool]:
        """(shift, ctrl, alt) as of the last input event."""
        m = self._mglw.modifiers
        return bool(m.shift), bool(m.ctrl), bool(m.alt)

    # -- the loop's steps -------------------------------------------------------
    def poll(self) -> None:
        """Dispatch the pending window-system events to the callbacks."""
        self._mglw._window.dispatch_events()

    def swap(self) -> None:
        """Show the back buffer."""
        self._mglw._window.flip()

    def close(self) -> None:
        if not getattr(self, "_closed", False):
            self._closed = True
            if getattr(self, "_overlay", None) is not None:
                self._overlay.release()
                self._overlay = None
            self._mglw.close()

    def present(self, source: moderngl.Framebuffer, rect: tuple[int, int, int, int],
                background: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> None:
        """Fill the window with ``background`` and copy ``source``'s colour
        into ``rect`` = (x, y, width, height) of the window's framebuffer (1:1 pixels)."""
        from pyglet import gl

        screen = self.ctx.screen
        screen.use()
        screen.viewport = (0, 0, *self.size)
        screen.clear(*background, 1.0)
        x, y, w, h = (int(v) for v in rect)
        sw, sh = source.size
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, source.glo)
        gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, screen.glo)
        gl.glBlitFramebuffer(0, 0, sw, sh, x, y, x + w, y + h, gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, screen.glo)
        screen.use()

    # -- images over the picture (GLUT pop-up menus) -----------------------------------
    def swap_with_overlay(self, layers: list, new_frame: bool) -> None:
        """Show the back buffer with ``layers`` (:data:`glfixed.contexts.overlay.Layer`:
        RGBA images at window pixels, origin top left) drawn over it.

        ``new_frame``: the back buffer holds a newly drawn picture; it is kept so that a
        later call with ``new_frame=False`` shows it again under other layers without
        the program drawing it again.  After the swap the back buffer holds the picture
        without the layers again (for programs that draw on what they drew before)."""
        from glfixed.contexts.overlay import Overlay

        if getattr(self, "_overlay", None) is None:
            self._overlay = Overlay(self.ctx)
        size = self.size
        if new_frame:
            self._overlay.keep(size)
        elif not self._overlay.restore(size):
            return  # nothing kept of this size: wait for the program's next frame
        self._overlay.draw(size, layers)
        self.swap()
        if layers:
            self._overlay.restore(size)

    # -- scripted input -----------------------------------------------------------
    def type_key(self, key: str) -> None:
        """Press and release one key through pyglet's event dispatch, as the window
        system delivers it: ``key`` a character (``"x"``, ``"X"``, ``"\\x1b"``) or a
        :data:`SPECIAL_KEYS` name."""
        k = self._key
        pw = self._mglw._window
        if key in self._specials.values():
            symbol = next(s for s, n in self._specials.items() if n == key)
            text, mods = None, 0
        else:
            control = {v: s for s, v in self._controls.items()}
            if key in control:
                symbol, text, mods = control[key], ("\r" if key == "\r" else None), 0
            else:
                symbol = ord(key.lower()) if key.isalpha() else ord(key)
                mods = k.MOD_SHIFT if key.isupper() else 0
                text = key
        pw.dispatch_event("on_key_press", symbol, mods)
        if text:
            pw.dispatch_event("on_text", text)
        pw.dispatch_event("on_key_release", symbol, mods)
        self.poll()  # outside dispatch_events pyglet queues events: deliver them now

    def mouse_button(self, button: int, pressed: bool, x: int, y: int) -> None:
        """Press or release GLUT mouse button ``button`` (0 left, 1 middle, 2 right) at
        window pixel (x, y), origin top left, through pyglet's event dispatch."""
        from pyglet.window import mouse

        pw = self._mglw._window
        code = (mouse.LEFT, mouse.MIDDLE, mouse.RIGHT)[button]
        name = "on_mouse_press" if pressed else "on_mouse_release"
        pw.dispatch_event(name, int(x), pw.height - 1 - int(y), code, 0)
        self.poll()

    def mouse_move(self, x: int, y: int) -> None:
        """Move the pointer to window pixel (x, y) through pyglet's event dispatch (a
        drag while a button is held, as the window system reports it)."""
        from pyglet.window import mouse

        pw = self._mglw._window
        px, py = int(x), pw.height - 1 - int(y)
        dx, dy = px - self.mouse[0], py - (pw.height - 1 - self.mouse[1])
        held = 0
        for button, code in zip((0, 1, 2), (mouse.LEFT, mouse.MIDDLE, mouse.RIGHT)):
            if button in self.buttons_down:
                held |= code
        if held:
            pw.dispatch_event("on_mouse_drag", px, py, dx, dy, held, 0)
        else:
            pw.dispatch_event("on_mouse_motion", px, py, dx, dy)
        self.poll()

    def request_close(self) -> None:
        """Ask to close the window as a window manager does (X11: a WM_DELETE_WINDOW
        client message sent through the X server); the next :meth:`poll` sees it."""
        from ctypes import byref

        from pyglet.libs.x11 import xlib

        pw = self._mglw._window
        display = pw._x_display
        event = xlib.XEvent()
        event.xclient.type = xlib.ClientMessage
        event.xclient.window = pw._window
        event.xclient.message_type = xlib.XInternAtom(display, b"WM_PROTOCOLS", False)
        event.xclient.format = 32
        event.xclient.data.l[0] = xlib.XInternAtom(display, b"WM_DELETE_WINDOW", False)
        xlib.XSendEvent(display, pw._window, False, xlib.NoEventMask, byref(event))
        xlib.XFlush(display)

    # -- translation -----------------------------------------------------------------
    def _special_map(self) -> dict[int, str]:
        k = self._key
        names = {f"F{i}": getattr(k, f"F{i}") for i in range(1, 13)}
        names.update(LEFT=k.LEFT, UP=k.UP, RIGHT=k.RIGHT, DOWN=k.DOWN, PAGE_UP=k.PAGEUP,
                     PAGE_DOWN=k.PAGEDOWN, HOME=k.HOME, END=k.END, INSERT=k.INSERT,
                     NUM_LOCK=k.NUMLOCK, BEGIN=k.BEGIN, SHIFT_L=k.LSHIFT, SHIFT_R=k.RSHIFT,
                     CTRL_L=k.LCTRL, CTRL_R=k.RCTRL, ALT_L=k.LALT, ALT_R=k.RALT)
        return {symbol: name for name, symbol in names.items()}

    def _key_event(self, symbol: int, action: Any, modifiers: Any) -> None:
        keys = self._mglw.keys
        pressed = action == keys.ACTION_PRESS
        x, y = self.mouse
        if symbol in self._specials:
            (self.on_special if pressed else self.on_special_up)(self._specials[symbol], x, y)
            return
        if not pressed:
            ch = self._typed.pop(symbol, None)
            if ch:
                self.on_char_up(ch, x, y)
            return
        ch = self._controls.get(symbol)
        if ch is None and 0 < symbol < 128 and chr(symbol).isprintable() and (modifiers.ctrl or modifiers.alt):
            # pyglet sends no on_text while Ctrl or Alt is held: make the character here
            c = chr(symbol)
            if modifiers.ctrl and c.isalpha():
                ch = chr(ord(c.lower()) & 0x1F)
            else:
                ch = c.upper() if modifiers.shift and c.isalpha() else c
        if ch is not None:
            self._typed[symbol] = ch
            self.on_char(ch, x, y)
        else:
            self._typed[symbol] = ""  # filled in by the on_text that follows
            self._last_symbol = symbol

    def _text(self, text: str) -> None:
        # control characters already came through _key_event
        if len(text) != 1 or not text.isprintable():
            return
        symbol = getattr(self, "_last_symbol", None)
        if symbol is not None and self._typed.get(symbol) == "":
            self._typed[symbol] = text
        x, y = self.mouse
        self.on_char(text, x, y)

    def _button(self, x: int, y: int, button: int, pressed: bool) -> None:
        glut_button = {1: 0, 3: 1, 2: 2}.get(button)  # moderngl-window: 1 left, 2 right, 3 middle
        if glut_button is None:
            return
        self.mouse = (int(x), int(y))
        (self.buttons_down.add if pressed else self.buttons_down.discard)(glut_button)
        self.on_mouse(glut_button, pressed, int(x), int(y))

    def _move(self, x: int, y: int, dragging: bool) -> None:
        self.mouse = (int(x), int(y))
        self.on_motion(int(x), int(y), dragging)

    def _scroll(self, dx: float, dy: float) -> None:
        if dy == 0:
            return
        button = 3 if dy > 0 else 4
        x, y = self.mouse
        self.on_mouse(button, True, x, y)
        self.on_mouse(button, False, x, y)
