"""Whole legacy GLUT programs, unchanged but for their imports, against Mesa + freeglut.

Each program in ``tests/glut_programs/`` is PyOpenGL code as its users write it
(``from OpenGL.GL import *`` ..., ``glutMainLoop()``).  It runs twice in subprocesses:

* as written, on real freeglut and Mesa's fixed function in an Xvfb window, driven
  frame by frame by ``freeglut_driver.py`` with glfixed's deterministic loop;
* with its three imports changed to ``glfixed.gl``/``glfixed.glu``/``glfixed.glut``,
  headless (``GLFIXED_GLUT=headless``), as a user would run it in CI.

Every frame must match: at most 1% of pixels more than 2 LSB apart (the issue's bound
for whole programs; both sides rasterize with llvmpipe).

A program's first lines may set ``# frames: N`` and ``# keys: ...`` (the
``GLFIXED_GLUT_KEYS`` syntax; key ``i`` is typed before frame ``i``; a
``<MENU:BUTTON:PATH>`` token chooses a menu entry there, on freeglut through the
driver's record of the program's menus).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from _glut_helpers import Xvfb, load_png, run
from glfixed.testing import assert_images_close

pytestmark = pytest.mark.needs("legacy", "glut", "xvfb")

PROGRAMS = sorted((Path(__file__).parent / "glut_programs").glob("*.py"))
DRIVER = Path(__file__).parent / "freeglut_driver.py"
SWAPS = (("OpenGL.GLUT", "glfixed.glut"), ("OpenGL.GLU", "glfixed.glu"), ("OpenGL.GL", "glfixed.gl"))


def header(source: str, key: str, default: str) -> str:
    match = re.search(rf"^# {key}: (.*)$", source, re.MULTILINE)
    return match.group(1).strip() if match else default


def swap_imports(source: str) -> str:
    for old, new in SWAPS:
        source = re.sub(rf"\b{re.escape(old)}\b", new, source)
    return source


@pytest.fixture(scope="module")
def display():
    server = Xvfb()
    yield server.display
    server.stop()


@pytest.mark.parametrize("program", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_program_matches_freeglut_and_mesa(program: Path, tmp_path: Path, display: str):
    source = program.read_text()
    frames, keys = int(header(source, "frames", "1")), header(source, "keys", "")

    # Mesa 22.3 gives windows sRGB formats when it exposes EXT_framebuffer_sRGB, and its
    # glAccum then works in linear light although GL_FRAMEBUFFER_SRGB is off: without
    # the extension the window keeps the linear format GL 2.1 describes (test_accum.py)
    real = run([str(DRIVER), str(program), str(tmp_path / "freeglut"), str(frames), keys], tmp_path,
               DISPLAY=display, PYOPENGL_PLATFORM=None,
               MESA_EXTENSION_OVERRIDE="-GL_EXT_framebuffer_sRGB -GL_ARB_framebuffer_sRGB")
    assert real.returncode == 0, f"freeglut run failed:\n{real.stdout}\n{real.stderr}"

    swapped = tmp_path / program.name
    swapped.write_text(swap_imports(source))
    ours = run([str(swapped)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_FRAMES=str(frames),
               GLFIXED_GLUT_KEYS=keys, GLFIXED_GLUT_OUT=str(tmp_path / "glfixed"))
    assert ours.returncode == 0, f"glfixed run failed:\n{ours.stdout}\n{ours.stderr}"

    for frame in range(frames):
        expected = load_png(tmp_path / "freeglut" / f"frame_{frame:03d}.png")
        actual = load_png(tmp_path / "glfixed" / f"{program.stem}_{frame:03d}.png")
        assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 2, "freeglut drew no real picture"
        assert_images_close(expected, actual, name=f"{program.stem}_{frame:03d}", atol=2, max_fraction=0.01)


def test_swap_imports_changes_only_the_imports():
    source = "from OpenGL.GL import *\nfrom OpenGL.GLU import *\nfrom OpenGL.GLUT import *\nx = 'OpenGL.GLX'\n"
    assert swap_imports(source) == (
        "from glfixed.gl import *\nfrom glfixed.glu import *\nfrom glfixed.glut import *\nx = 'OpenGL.GLX'\n")
