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
