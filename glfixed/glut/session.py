"""GLUT's global state: the init settings, the callbacks, the timers and the main loop's
flags (:class:`Session`; :mod:`glfixed.glut` keeps this process's one), and the framebuffer
a display mode gets."""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from glfixed.frame import BACK, FRONT, FramebufferConfig
from glfixed.glut.constants import (
    GLUT_ACCUM, GLUT_ALPHA, GLUT_DEPTH, GLUT_DOUBLE, GLUT_DOWN, GLUT_MULTISAMPLE, GLUT_RGB, GLUT_SINGLE,
    GLUT_STENCIL, GLUT_UP, GLUT_VISIBLE,
)
from glfixed.glut.menus import MenuSystem
from glfixed.glut.script import _SPECIAL_CODES, Script

if TYPE_CHECKING:
    from glfixed.glut.hosts import Host


class Session:
    """Init settings, the callbacks, timers and the loop's flags of this process's GLUT."""

    def __init__(self) -> None:
        self.start = time.monotonic()
        self.display_mode = GLUT_RGB | GLUT_SINGLE
        self.init_size = (300, 300)
        self.init_position = (-1, -1)
        self.callbacks: dict[str, Callable | None] = {}
        self.timers: list[tuple[float, int, Callable, int]] = []
        self._timer_seq = 0
        self.redisplay = False
        self.leave = False
        self.error: BaseException | None = None
        self.host: Host | None = None
        self.script: Script | None = None
        self.displaying: int | None = None
        #: the last frame recorded (a frame is recorded once: at its first swap or after its display)
        self.captured: int | None = None
        self.in_main_loop = False
        self.menus = MenuSystem(self)
        self.buttons_down: set[int] = set()  # held by scripted mouse events

    @property
    def stopping(self) -> bool:
        return self.leave or self.error is not None

    def glutLeaveMainLoop_from_close(self) -> None:
        self.leave = True

    # -- calling the program ------------------------------------------------------------
    def call(self, name: str, *args: Any) -> bool:
        """Run callback ``name``; an exception stops the loop (re-raised by glutMainLoop)."""
        return self.call_function(self.callbacks.get(name), *args)

    def call_function(self, fn: Callable | None, *args: Any) -> bool:
        """Run ``fn(*args)`` as a callback: an exception stops the loop."""
        if fn is None or self.error is not None:
            return False
        try:
            fn(*args)
        except BaseException as error:  # noqa: BLE001 -- SystemExit and KeyboardInterrupt end the loop too
            self.error = error
            self.leave = True
        return True

    def key(self, key: str, x: int, y: int) -> None:
        if len(key) == 1:
            self.call("keyboard", key.encode("latin-1", "replace"), x, y)
        elif key in _SPECIAL_CODES:
            self.call("special", _SPECIAL_CODES[key], x, y)

    def key_up(self, key: str, x: int, y: int) -> None:
        if len(key) == 1:
            self.call("keyboard_up", key.encode("latin-1", "replace"), x, y)
        elif key in _SPECIAL_CODES:
            self.call("special_up", _SPECIAL_CODES[key], x, y)

    def mouse(self, button: int, pressed: bool, x: int, y: int) -> None:
        if button in (3, 4) and self.callbacks.get("mouse_wheel") is not None:
            # freeglut: with a wheel callback, a wheel step is (wheel 0, +1 up / -1 down)
            if pressed:
                self.call("mouse_wheel", 0, 1 if button == 3 else -1, x, y)
            return
        self.call("mouse", button, GLUT_DOWN if pressed else GLUT_UP, x, y)

    def shown(self) -> None:
        """The window is on screen (after the first reshape): the status and visibility callbacks."""
        from glfixed.glut.constants import GLUT_FULLY_RETAINED

        self.call("window_status", GLUT_FULLY_RETAINED)
        self.call("visibility", GLUT_VISIBLE)

    def motion(self, x: int, y: int, dragging: bool) -> None:
        self.call("motion" if dragging else "passive_motion", x, y)

    def reshape(self, width: int, height: int) -> None:
        if self.callbacks.get("reshape") is not None:
            self.call("reshape", width, height)
        else:
            from glfixed.gl import glViewport

            glViewport(0, 0, width, height)

    def idle(self) -> bool:
        return self.call("idle")

    def display(self, frame: int | None) -> None:
        self.displaying = frame
        try:
            self.call("display")
        finally:
            self.displaying = None

    def run_timers(self) -> bool:
        now = self.host.elapsed_ms(self) if self.host else 0
        fired = False
        while self.timers and self.timers[0][0] <= now and not self.stopping:
            _, _, fn, value = heapq.heappop(self.timers)
            self.callbacks["_timer"] = fn
            self.call("_timer", value)
            fired = True
        return fired

    def next_timer_s(self) -> float:
        if not self.timers or self.host is None:
            return 0.005
        return (self.timers[0][0] - self.host.elapsed_ms(self)) / 1000.0

    def framebuffer_config(self) -> FramebufferConfig:
        """The buffers the display mode asks for, as freeglut gets them from Mesa under Xvfb."""
        return display_mode_config(self.display_mode)

    def swapped_buffer(self) -> int:
        """The buffer glutSwapBuffers shows: BACK, or FRONT when single-buffered."""
        double = self.host.context.config.double if self.host is not None else self.display_mode & GLUT_DOUBLE
        return BACK if double else FRONT

    def capture(self, frame: int | None, buffer: int = FRONT) -> None:
        """Record ``frame`` from ``buffer`` unless it was recorded already."""
        if self.script is None or frame is None or self.host is None or self.captured == frame:
            return
        self.captured = frame
        path = self.script.path(frame)
        self.host.context.save(path, buffer)


def display_mode_config(mode: int) -> FramebufferConfig:
    """The framebuffer freeglut gives ``glutInitDisplayMode(mode)`` on Mesa 22.3.6 under Xvfb
    (measured: GLUT_DEPTH alone picks a 32-bit depth visual; a stencil buffer comes only
    packed with 24 depth bits, so GLUT_STENCIL brings a depth buffer too)."""
    stencil = bool(mode & GLUT_STENCIL)
    depth = 24 if stencil else (32 if mode & GLUT_DEPTH else 0)
    return FramebufferConfig(double=bool(mode & GLUT_DOUBLE), alpha=bool(mode & GLUT_ALPHA), depth_bits=depth,
                             stencil_bits=8 if stencil else 0, samples=4 if mode & GLUT_MULTISAMPLE else 0,
                             accum=bool(mode & GLUT_ACCUM))
