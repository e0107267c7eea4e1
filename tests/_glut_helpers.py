"""Helpers for the GLUT, window and viewer tests: a private Xvfb display and
running programs in subprocesses with timeouts."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
PROGRAM = Path(__file__).resolve().parent / "glut_rotate_program.py"
EXAMPLES = ROOT / "examples"
TIMEOUT = 60


class Xvfb:
    """``Xvfb :N -screen 0 1024x768x24`` on a display number the server picks
    free itself (``-displayfd``); stopped by :meth:`stop`."""

    def __init__(self) -> None:
        if shutil.which("Xvfb") is None:
            raise RuntimeError("Xvfb is not installed (apt-get install xvfb)")
        read, write = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write), "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
            pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        number = b""
        deadline = time.monotonic() + 10
        with os.fdopen(read, "rb") as pipe:
            while time.monotonic() < deadline and not number.endswith(b"\n"):
                chunk = pipe.read(1)
                if not chunk:
                    break
                number += chunk
        if not number.strip():
            self.stop()
            raise RuntimeError("Xvfb did not start")
        self.display = f":{int(number)}"

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()


def clean_env(**extra: str | None) -> dict[str, str]:
    """os.environ without GLFIXED_* and DISPLAY, plus ``extra`` (None removes)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("GLFIXED_") and k != "DISPLAY"}
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    for key, value in extra.items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = value
    return env


def run(args: list[str], cwd: Path, timeout: float = TIMEOUT, **env: str | None) -> subprocess.CompletedProcess:
    """Run ``python args...`` with a clean environment plus ``env``; never hangs."""
    return subprocess.run([sys.executable, *args], cwd=cwd, env=clean_env(**env), capture_output=True,
                          text=True, timeout=timeout)


def load_png(path: Path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGBA"))


def frames(folder: Path, name: str) -> list[Path]:
    return sorted(folder.glob(f"{name}_[0-9][0-9][0-9].png"))


# -- the X server's pointer and picture (libX11, libXtst) ------------------------------------


def _xlib():
    import ctypes
    import ctypes.util

    x11 = ctypes.CDLL(ctypes.util.find_library("X11"))
    xtst = ctypes.CDLL(ctypes.util.find_library("Xtst") or "libXtst.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
    x11.XDefaultRootWindow.restype = ctypes.c_ulong
    x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
    x11.XGetImage.restype = ctypes.POINTER(_XImage())
    x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int, ctypes.c_uint,
                              ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
    xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    x11.XKeysymToKeycode.restype = ctypes.c_ubyte
    x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
    return x11, xtst


def _XImage():
    import ctypes

    class XImage(ctypes.Structure):
        _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                    ("format", ctypes.c_int), ("data", ctypes.c_void_p), ("byte_order", ctypes.c_int),
                    ("bitmap_unit", ctypes.c_int), ("bitmap_bit_order", ctypes.c_int), ("bitmap_pad", ctypes.c_int),
                    ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int), ("bits_per_pixel", ctypes.c_int)]
    return XImage


class XServer:
    """A connection to ``$DISPLAY`` that moves the pointer and presses buttons as a
    device does (the XTEST extension: the events are the server's own, with the
    implicit grabs and all) and reads the screen."""

    def __init__(self) -> None:
        self.x11, self.xtst = _xlib()
        self.display = self.x11.XOpenDisplay(None)
        if not self.display:
            raise RuntimeError("cannot open $DISPLAY")

    def move(self, x: int, y: int) -> None:
        """The pointer to screen pixel (x, y)."""
        self.xtst.XTestFakeMotionEvent(self.display, -1, int(x), int(y), 0)
        self.x11.XSync(self.display, 0)

    def button(self, button: int, pressed: bool) -> None:
        """Press or release X button ``button`` (1 left, 2 middle, 3 right)."""
        self.xtst.XTestFakeButtonEvent(self.display, int(button), 1 if pressed else 0, 0)
        self.x11.XSync(self.display, 0)

    def key(self, keysym: int) -> None:
        """Press and release the key of X keysym ``keysym`` (0xFF1B Escape)."""
        code = self.x11.XKeysymToKeycode(self.display, keysym)
        for pressed in (1, 0):
            self.xtst.XTestFakeKeyEvent(self.display, code, pressed, 0)
        self.x11.XSync(self.display, 0)

    def screenshot(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """The screen's pixels in that rectangle: (height, width, 3) uint8, row 0 at the top."""
        import ctypes

        root = self.x11.XDefaultRootWindow(self.display)
        image = self.x11.XGetImage(self.display, root, x, y, width, height, 0xFFFFFFFF, 2).contents  # ZPixmap
        if image.bits_per_pixel != 32:
            raise RuntimeError(f"screenshot: {image.bits_per_pixel} bits per pixel (run Xvfb at depth 24)")
        data = ctypes.string_at(image.data, image.bytes_per_line * height)
        pixels = np.frombuffer(data, np.uint8).reshape(height, image.bytes_per_line // 4, 4)[:, :width]
        return pixels[..., [2, 1, 0]].copy()  # BGRX, least significant byte first

    def close(self) -> None:
        if self.display:
            self.x11.XCloseDisplay(self.display)
            self.display = None
