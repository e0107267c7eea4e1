"""Run a PyOpenGL GLUT program on real freeglut + Mesa, frame by frame, as glfixed's
headless GLUT runs it, and save each frame as a PNG.

    python freeglut_driver.py PROGRAM OUT_DIR FRAMES [KEYS]

The program runs unchanged (``from OpenGL.GLUT import *`` and all) in a real freeglut
window; this driver replaces freeglut's event loop by glfixed's deterministic one
(``HeadlessHost.run`` in ``glfixed/glut/hosts.py``): the reshape callback once with the window size, the window status
and visibility callbacks (GLUT_FULLY_RETAINED, GLUT_VISIBLE), then per frame
the frame's key (keyboard then keyboard-up callback, or the special callbacks), the
timers due on a virtual clock of 16 ms a frame (``glutGet(GLUT_ELAPSED_TIME)`` reads
it), the idle callback, the display callback and the capture, once a frame, of what
the window shows, as glfixed's GLUT records it: at the first ``glutSwapBuffers`` the
back buffer before the swap (the front buffer of a single-buffered window), else,
after the display callback returns, the front buffer.  Frame ``i`` goes to ``OUT_DIR/frame_<iii>.png``, row 0 at
the top.  ``KEYS`` uses ``GLFIXED_GLUT_KEYS``'s syntax; a mouse token (``<CLICK:X,Y>`` ...)
calls the program's mouse (or motion) callbacks, as glfixed's headless GLUT does.

Menus: the program's menu calls go to freeglut (so ``glutGetMenu``, ``glutGet`` and the
rest answer as freeglut does) and are recorded here too, with freeglut's rules for
what it ignores.  A ``<MENU:BUTTON:path>`` token does what freeglut does when that
entry is chosen with the mouse: the status callbacks get ``GLUT_MENU_IN_USE`` with the
menu that opened current, then, with the chosen entry's menu made current, the menu
closes (status callbacks ``GLUT_MENU_NOT_IN_USE``, the opened menu current), the
callback gets the entry's value, and the menu current before the choice is restored.
Both status calls see the window's centre, as glfixed's headless runs report it.
"""

from __future__ import annotations

import heapq
import os
import sys
from pathlib import Path

import numpy as np
from OpenGL import GL, GLUT
from PIL import Image

from glfixed.glut.script import _SPECIAL_CODES, parse_keys
from glfixed.glut.menus import MenuPick
from glfixed.glut.mouse import MouseEvent

FRAME_MS = 16


class RecordedMenus:
    """The menus a program built, as freeglut holds them: id -> [callback, entries],
    an entry [label, value, submenu id or None]; button -> attached menu id."""

    def __init__(self) -> None:
        self.menus: dict[int, list] = {}
        self.attached: dict[int, int] = {}
        self.state_callback = None
        self.status_callback = None
        self.real = {name: getattr(GLUT, name) for name in (
            "glutCreateMenu", "glutDestroyMenu", "glutAddMenuEntry", "glutAddSubMenu", "glutChangeToMenuEntry",
            "glutChangeToSubMenu", "glutRemoveMenuItem", "glutAttachMenu", "glutDetachMenu", "glutGetMenu",
            "glutSetMenu")}

    def install(self) -> None:
        for name in self.real:
            if name not in ("glutGetMenu", "glutSetMenu"):
                setattr(GLUT, name, getattr(self, name))
        GLUT.glutMenuStateFunc = lambda fn: setattr(self, "state_callback", fn)
        GLUT.glutMenuStatusFunc = lambda fn: setattr(self, "status_callback", fn)

    def _current(self) -> list | None:
        return self.menus.get(self.real["glutGetMenu"]())

    @staticmethod
    def _text(label) -> str:
        return label.decode("utf-8", "replace") if isinstance(label, bytes) else str(label)

    # -- the program's calls: freeglut's, then the record -----------------------------------
    def glutCreateMenu(self, fn) -> int:
        menu = self.real["glutCreateMenu"](fn)
        self.menus[menu] = [fn, []]
        return menu

    def glutDestroyMenu(self, menu: int) -> None:
        self.real["glutDestroyMenu"](menu)
        if self.menus.pop(menu, None) is None:
            return
        self.attached = {b: m for b, m in self.attached.items() if m != menu}
        for _, entries in self.menus.values():
            for entry in entries:
                if entry[2] == menu:
                    entry[2] = None

    def glutAddMenuEntry(self, label, value: int) -> None:
        current = self._current()
        self.real["glutAddMenuEntry"](label, value)
        if current is not None:
            current[1].append([self._text(label), int(value), None])

    def glutAddSubMenu(self, label, submenu: int) -> None:
        current = self._current()
        self.real["glutAddSubMenu"](label, submenu)
        if current is not None and submenu in self.menus:
            current[1].append([self._text(label), -1, int(submenu)])

    def glutChangeToMenuEntry(self, item: int, label, value: int) -> None:
        current = self._current()
        self.real["glutChangeToMenuEntry"](item, label, value)
        if current is not None and 1 <= item <= len(current[1]):
            current[1][item - 1] = [self._text(label), int(value), None]

    def glutChangeToSubMenu(self, item: int, label, submenu: int) -> None:
        current = self._current()
        self.real["glutChangeToSubMenu"](item, label, submenu)
        if current is not None and submenu in self.menus and 1 <= item <= len(current[1]):
            current[1][item - 1] = [self._text(label), -1, int(submenu)]

    def glutRemoveMenuItem(self, item: int) -> None:
        current = self._current()
        self.real["glutRemoveMenuItem"](item)
        if current is not None and 1 <= item <= len(current[1]):
            del current[1][item - 1]

    def glutAttachMenu(self, button: int) -> None:
        menu = self.real["glutGetMenu"]()
        self.real["glutAttachMenu"](button)
        if menu in self.menus and 0 <= button < 3:
            self.attached[button] = menu

    def glutDetachMenu(self, button: int) -> None:
        menu = self.real["glutGetMenu"]()
        self.real["glutDetachMenu"](button)
        if menu in self.menus and 0 <= button < 3:
            self.attached.pop(button, None)

    # -- a chosen entry ------------------------------------------------------------------------
    def pick(self, pick: MenuPick, x: int, y: int) -> None:
        root = self.attached.get(pick.button)
        if root is None:
            raise RuntimeError(f"{pick.token}: no menu attached to button {pick.button}")
        menu = root
        for depth, step in enumerate(pick.path):
            entries = self.menus[menu][1]
            if isinstance(step, int):
                entry = entries[step - 1] if 1 <= step <= len(entries) else None
            else:
                entry = next((e for e in entries if e[0] == step), None)
            if entry is None or (entry[2] is not None) != (depth < len(pick.path) - 1):
                raise RuntimeError(f"{pick.token}: no entry {step!r} to choose in menu {menu}: {entries}")
            if entry[2] is not None:
                menu = entry[2]
        self._status(int(GLUT.GLUT_MENU_IN_USE), x, y, root)
        saved = self.real["glutGetMenu"]()
        self.real["glutSetMenu"](menu)
        self._status(int(GLUT.GLUT_MENU_NOT_IN_USE), x, y, root)
        self.menus[menu][0](entry[1])
        self.real["glutSetMenu"](saved)

    def _status(self, state: int, x: int, y: int, root: int) -> None:
        if self.state_callback is None and self.status_callback is None:
            return
        self.real["glutSetMenu"](root)
        if self.state_callback is not None:
            self.state_callback(state)
        if self.status_callback is not None:
            self.status_callback(state, x, y)


class Driver:
    def __init__(self, out: Path, frames: int, keys: list[str]) -> None:
        self.out, self.frames, self.keys = out, frames, keys
        self.callbacks: dict[str, object] = {}
        self.timers: list[tuple[int, int, object, int]] = []
        self.clock_ms = 0
        self.serial = 0
        self.frame: int | None = None
        self.captured = False
        self.leave = False
        self.window_size = (300, 300)
        self.buttons_down: set[int] = set()
        self.real = {name: getattr(GLUT, name) for name in (
            "glutDisplayFunc", "glutSwapBuffers", "glutGet", "glutInitWindowSize", "glutMainLoopEvent")}
        self.menus = RecordedMenus()

    # -- what the program calls -------------------------------------------------------
    def install(self) -> None:
        def recorder(name: str):
            def record(fn) -> None:
                self.callbacks[name] = fn
            return record

        for glut_name, name in (
            ("glutReshapeFunc", "reshape"), ("glutKeyboardFunc", "keyboard"),
            ("glutKeyboardUpFunc", "keyboard_up"), ("glutSpecialFunc", "special"),
            ("glutSpecialUpFunc", "special_up"), ("glutIdleFunc", "idle"),
            ("glutMouseFunc", "mouse"), ("glutMotionFunc", "motion"),
            ("glutPassiveMotionFunc", "passive_motion"), ("glutVisibilityFunc", "visibility"),
            ("glutEntryFunc", "entry"), ("glutWindowStatusFunc", "window_status"),
        ):
            setattr(GLUT, glut_name, recorder(name))
        GLUT.glutDisplayFunc = self.display_func
        GLUT.glutSwapBuffers = self.swap_buffers
        GLUT.glutGet = self.glut_get
        GLUT.glutTimerFunc = self.timer_func
        GLUT.glutInitWindowSize = self.init_window_size
        GLUT.glutMainLoop = self.main_loop
        GLUT.glutLeaveMainLoop = self.leave_main_loop
        GLUT.glutPostRedisplay = lambda *args: None
        self.menus.install()

    def display_func(self, fn) -> None:
        self.callbacks["display"] = fn
        self.real["glutDisplayFunc"](lambda: None)  # freeglut needs one; ours draws

    def init_window_size(self, width: int, height: int) -> None:
        self.window_size = (int(width), int(height))
        self.real["glutInitWindowSize"](width, height)

    def glut_get(self, state: int) -> int:
        if state == GLUT.GLUT_ELAPSED_TIME:
            return self.clock_ms
        return self.real["glutGet"](state)

    def timer_func(self, msecs: int, fn, value: int) -> None:
        self.serial += 1
        heapq.heappush(self.timers, (self.clock_ms + int(msecs), self.serial, fn, value))

    def leave_main_loop(self) -> None:
        self.leave = True

    def swap_buffers(self) -> None:
        if self.frame is not None and not self.captured:
            self.capture(GL.GL_BACK if GL.glGetBooleanv(GL.GL_DOUBLEBUFFER) else GL.GL_FRONT)
        self.real["glutSwapBuffers"]()

    # -- the loop -------------------------------------------------------------------------
    def call(self, name: str, *args) -> None:
        fn = self.callbacks.get(name)
        if fn is not None:
            fn(*args)

    def capture(self, buffer: int) -> None:
        width, height = self.real["glutGet"](GLUT.GLUT_WINDOW_WIDTH), self.real["glutGet"](GLUT.GLUT_WINDOW_HEIGHT)
        GL.glFinish()
        GL.glReadBuffer(buffer)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        if GL.glGetIntegerv(GL.GL_SAMPLE_BUFFERS):
            data = self.resolved(width, height)
        else:
            data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = np.frombuffer(bytes(data), np.uint8).reshape(height, width, 4)[::-1]
        Image.fromarray(np.ascontiguousarray(image), "RGBA").save(self.out / f"frame_{self.frame:03d}.png")
        self.captured = True

    @staticmethod
    def resolved(width: int, height: int) -> bytes:
        """The read buffer of a multisampled window, resolved as the screen shows it: Mesa
        22.3.6's glReadPixels on it returns single samples (measured), a blit resolves."""
        fbo, rb = GL.glGenFramebuffers(1), GL.glGenRenderbuffers(1)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, width, height)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, rb)
        GL.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, fbo)
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteFramebuffers(1, [fbo])
        GL.glDeleteRenderbuffers(1, [rb])
        return data

    def key(self, key: str | MenuPick | MouseEvent) -> None:
        if isinstance(key, MouseEvent):
            # the program's own mouse and motion callbacks, as glfixed's headless GLUT calls them
            key.deliver(lambda b, pressed, x, y: self.call("mouse", b, GLUT.GLUT_DOWN if pressed else GLUT.GLUT_UP, x, y),
                        lambda x, y, dragging: self.call("motion" if dragging else "passive_motion", x, y),
                        self.buttons_down)
        elif isinstance(key, MenuPick):
            width, height = self.real["glutGet"](GLUT.GLUT_WINDOW_WIDTH), self.real["glutGet"](GLUT.GLUT_WINDOW_HEIGHT)
            self.menus.pick(key, width // 2, height // 2)
        elif key in _SPECIAL_CODES:
            self.call("special", _SPECIAL_CODES[key], 0, 0)
            self.call("special_up", _SPECIAL_CODES[key], 0, 0)
        else:
            self.call("keyboard", key.encode("latin-1"), 0, 0)
            self.call("keyboard_up", key.encode("latin-1"), 0, 0)

    def main_loop(self) -> None:
        for _ in range(20):  # let the window map; freeglut's own display callback draws nothing
            self.real["glutMainLoopEvent"]()
        width, height = self.real["glutGet"](GLUT.GLUT_WINDOW_WIDTH), self.real["glutGet"](GLUT.GLUT_WINDOW_HEIGHT)
        if "reshape" in self.callbacks:
            self.call("reshape", width, height)
        else:
            GL.glViewport(0, 0, width, height)
        # shown: the window status, then the visibility callback (glfixed's order)
        self.call("window_status", GLUT.GLUT_FULLY_RETAINED)
        self.call("visibility", GLUT.GLUT_VISIBLE)
        for frame in range(self.frames):
            self.clock_ms = frame * FRAME_MS
            if frame < len(self.keys) and self.keys[frame]:
                self.key(self.keys[frame])
            while self.timers and self.timers[0][0] <= self.clock_ms and not self.leave:
                _, _, fn, value = heapq.heappop(self.timers)
                fn(value)
            self.call("idle")
            if self.leave:
                break
            self.frame, self.captured = frame, False
            self.call("display")
            if not self.captured:
                self.capture(GL.GL_FRONT)
            self.frame = None
            if self.leave:
                break
        sys.stdout.flush()
        os._exit(0)  # freeglut would otherwise keep the process for its window


def main() -> None:
    program, out, frames = Path(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3])
    keys = parse_keys(sys.argv[4]) if len(sys.argv) > 4 else []
    out.mkdir(parents=True, exist_ok=True)
    Driver(out, frames, keys).install()
    sys.argv = [str(program)]
    source = program.read_text()
    exec(compile(source, str(program), "exec"), {"__name__": "__main__", "__file__": str(program)})  # noqa: S102


if __name__ == "__main__":
    main()
