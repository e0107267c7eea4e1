"""Where a GLUT window lives: :class:`HeadlessHost` (an offscreen context and a recorded run
on a virtual clock) or :class:`WindowHost` (a real window), chosen by ``GLFIXED_GLUT``;
:class:`~glfixed.glut.session.Session` drives them."""

from __future__ import annotations

import os
import time
from typing import TYPE_CHECKING

from glfixed.context import Context
from glfixed.errors import GlutError
from glfixed.frame import FRONT
from glfixed.glut.constants import GLUT_ACTIVE_ALT, GLUT_ACTIVE_CTRL, GLUT_ACTIVE_SHIFT
from glfixed.glut.menus import MenuPick
from glfixed.glut.mouse import MouseEvent

if TYPE_CHECKING:
    from glfixed.glut.session import Session


class Host:
    """What a GLUT window runs on.  :class:`Session` drives it."""

    headless = False
    context: Context

    def open(self, session: Session, title: str, width: int, height: int, position: tuple[int, int]) -> Context:
        raise NotImplementedError

    @property
    def size(self) -> tuple[int, int]:
        return self.context.width, self.context.height

    def elapsed_ms(self, session: Session) -> int:
        return int((time.monotonic() - session.start) * 1000)

    def swap(self, session: Session) -> None:
        raise NotImplementedError

    def run(self, session: Session) -> None:
        raise NotImplementedError

    def close(self) -> None:
        pass

    def set_title(self, title: str) -> None:
        pass

    def reshape_window(self, width: int, height: int) -> None:
        pass


class HeadlessHost(Host):
    """No window: an offscreen context and a recorded run on a virtual clock."""

    headless = True

    def __init__(self) -> None:
        self.clock_ms = 0
        self.frame_ms = int(os.environ.get("GLFIXED_GLUT_FRAME_MS", "16"))

    def open(self, session, title, width, height, position) -> Context:
        from glfixed.context import create_backend

        self.session = session
        config = session.framebuffer_config()
        backend, name = create_backend(width, height, os.environ.get("GLFIXED_BACKEND", "auto"), config)
        self.context = Context(backend, name, width, height, config=config)
        return self.context

    def elapsed_ms(self, session: Session) -> int:
        return self.clock_ms

    def swap(self, session: Session) -> None:
        if session.displaying is not None:
            session.capture(session.displaying, session.swapped_buffer())
        self.context.swap_buffers()

    def reshape_window(self, width: int, height: int) -> None:
        if (width, height) != self.size and width > 0 and height > 0:
            self.context.resize(width, height)
            self.session.reshape(width, height)

    def run(self, session: Session) -> None:
        script = session.script
        assert script is not None
        session.reshape(*self.size)
        session.shown()
        for frame in range(script.frames or 1):
            self.clock_ms = frame * self.frame_ms
            key = script.keys[frame] if frame < len(script.keys) else ""
            if isinstance(key, MenuPick):
                session.menus.pick(key, self.size[0] // 2, self.size[1] // 2)
            elif isinstance(key, MouseEvent):
                key.deliver(session.mouse, session.motion, session.buttons_down)
            elif key:
                session.key(key, 0, 0)
                session.key_up(key, 0, 0)
            if session.stopping:
                return
            session.run_timers()
            session.idle()
            if session.stopping:
                return
            session.display(frame)
            if session.error is not None:
                return
            session.capture(frame, FRONT)
            if session.leave:
                return

    def close(self) -> None:
        self.context.release()


class WindowHost(Host):
    """A real window (:class:`glfixed.contexts.window.Window`) rendering to its screen."""

    def __init__(self) -> None:
        self.window = None
        self._swapped = False

    def _open_window(self, session: Session, title: str, width: int, height: int, position) -> None:
        from glfixed.contexts.window import Window

        self.window = Window(title, width, height, position)
        w = self.window
        w.on_char = self.on_char
        w.on_char_up = self.on_char_up
        w.on_special = self.on_special
        w.on_special_up = lambda name, x, y: session.key_up(name, x, y)
        w.on_mouse = self.on_mouse
        w.on_motion = self.on_motion
        w.on_resize = self.on_resize
        w.on_close = session.glutLeaveMainLoop_from_close
        self.session = session
        self._open_menus(session)

    def open(self, session, title, width, height, position) -> Context:
        from glfixed.backends.gpu import GpuBackend

        self._open_window(session, title, width, height, position)
        ctx = self.window.ctx
        w, h = self.window.size
        config = session.framebuffer_config()
        self.context = Context(GpuBackend(ctx, w, h, config=config), "window", w, h, config=config)
        self.context.make_current()
        return self.context

    # -- events (the viewer overrides these to take some for itself) --------------------
    def on_char(self, ch: str, x: int, y: int) -> None:
        if ch == "\x1b" and self.popup.escape():
            self._menu_used_escape = True
            return
        self.session.key(ch, x, y)

    def on_char_up(self, ch: str, x: int, y: int) -> None:
        if ch == "\x1b" and self._menu_used_escape:
            self._menu_used_escape = False
            return
        self.session.key_up(ch, x, y)

    def on_special(self, name: str, x: int, y: int) -> None:
        self.session.key(name, x, y)

    def on_mouse(self, button: int, pressed: bool, x: int, y: int) -> None:
        if self.popup.button(button, pressed, x, y):
            return
        self.session.mouse(button, pressed, x, y)

    def on_motion(self, x: int, y: int, dragging: bool) -> None:
        if self.popup.motion(x, y):
            return
        self.session.motion(x, y, dragging)

    # -- pop-up menus (glfixed/glut/menu_popup.py) ----------------------------------------
    def _open_menus(self, session: Session) -> None:
        from glfixed.glut.menu_popup import MenuPopup

        def failed(error: BaseException) -> None:
            if session.error is None:
                session.error, session.leave = error, True

        self.popup = MenuPopup(session.menus, lambda: self.size, failed)
        self._menu_used_escape = False

    def menu_origin(self) -> tuple[int, int]:
        """Where the program's pixel (0, 0) is in the window (menus open in the program's pixels)."""
        return (0, 0)

    def show_with_menus(self) -> None:
        """Show the window's back buffer, with the open menus drawn over it."""
        if self.popup.wanted:
            self.popup.dirty = False
            self.window.swap_with_overlay(self.popup.layers(self.menu_origin()), new_frame=True)
        else:
            self.window.swap()

    def poll(self) -> None:
        """Dispatch the window's events; show the menus again if they changed."""
        self.window.poll()
        if self.popup.dirty and self.window is not None and not self.window.closing:
            self.popup.dirty = False
            self.window.swap_with_overlay(self.popup.layers(self.menu_origin()), new_frame=False)

    def on_resize(self, width: int, height: int) -> None:
        w, h = self.window.size
        if (w, h) != self.size and w > 0 and h > 0:
            self.context.resize(w, h)
            self.session.reshape(w, h)
            self.session.redisplay = True

    @property
    def modifiers(self) -> int:
        if self.window is None:
            return 0
        shift, ctrl, alt = self.window.modifiers
        return (GLUT_ACTIVE_SHIFT if shift else 0) | (GLUT_ACTIVE_CTRL if ctrl else 0) | (GLUT_ACTIVE_ALT if alt else 0)

    # -- frames -----------------------------------------------------------------------
    def swap(self, session: Session) -> None:
        """glutSwapBuffers: record the back buffer, swap, show the front buffer."""
        self.show(session, swap=True)
        self._swapped = True

    def show(self, session: Session, swap: bool) -> None:
        """Flush, record the frame (the back buffer before a swap, else the front), swap
        if asked, and show the front buffer in the window."""
        self.context.flush()
        if session.displaying is not None:
            session.capture(session.displaying, session.swapped_buffer() if swap else FRONT)
        if swap:
            self.context.swap_buffers()
        self.present()

    def present(self) -> None:
        """Copy the front buffer into the window and show it, with open menus over it."""
        self.window.present(self.context.backend.displayed_framebuffer(), (0, 0, *self.size))
        self.show_with_menus()

    def set_title(self, title: str) -> None:
        self.window.title = title

    def reshape_window(self, width: int, height: int) -> None:
        self.window.size = (width, height)

    def frame(self, session: Session, frame: int | None) -> None:
        """One display: the callback, then (if it did not swap) flush, capture and show the front buffer."""
        self._swapped = False
        session.display(frame)
        if session.error is None and not self._swapped:
            self.swap_after_display(session, frame)

    def swap_after_display(self, session: Session, frame: int | None) -> None:
        session.displaying = frame
        try:
            self.show(session, swap=False)
        finally:
            session.displaying = None

    def run(self, session: Session) -> None:
        script = session.script
        window = self.window
        session.reshape(*self.size)
        session.shown()
        session.redisplay = True
        frame = 0
        while True:
            self.poll()
            if session.stopping or window.closing:
                return
            if script is not None:
                if frame >= (script.frames or 0):
                    return
                key = script.keys[frame] if frame < len(script.keys) else ""
                if isinstance(key, MenuPick):
                    self.popup.pick(key, window)
                elif isinstance(key, MouseEvent):
                    key.deliver(self.on_mouse, self.on_motion, session.buttons_down)
                elif key:
                    window.type_key(key)
                if session.stopping:
                    return
            busy = session.run_timers()
            busy = session.idle() or busy
            if session.stopping:
                return
            if session.redisplay or script is not None:
                session.redisplay = False
                self.frame(session, frame if script is not None else None)
                if session.error is not None:
                    return
                frame += 1
                busy = True
            if not busy:
                time.sleep(min(0.005, max(0.0, session.next_timer_s())))

    def close(self) -> None:
        if self.window is None:
            return
        try:
            self.context.release()
        finally:
            self.window.close()
            self.window = None


def _default_host() -> Host:
    mode = os.environ.get("GLFIXED_GLUT", "window").strip().lower() or "window"
    if mode == "headless":
        return HeadlessHost()
    if mode != "window":
        raise GlutError(f"GLFIXED_GLUT={mode!r}: use 'window' (the default) or 'headless'")
    return WindowHost()
