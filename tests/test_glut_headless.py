"""glfixed.glut without a window: GLFIXED_GLUT=headless runs, frames, keys, naming,
timers and errors (subprocesses for whole programs, in-process for the loop's order)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from _glut_helpers import PROGRAM, frames, load_png, run
from glfixed import glut
from glfixed.testing import assert_images_close

NAME = PROGRAM.stem


def headless(tmp_path: Path, **env: str) -> tuple[object, Path]:
    out = tmp_path / "out"
    result = run([str(PROGRAM)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_OUT=str(out), **env)
    return result, out


def test_one_frame_per_key_named_after_the_script(tmp_path):
    result, out = headless(tmp_path, GLFIXED_GLUT_KEYS="xy<LEFT>")
    assert result.returncode == 0, result.stderr
    assert [p.name for p in frames(out, NAME)] == [f"{NAME}_000.png", f"{NAME}_001.png", f"{NAME}_002.png"]
    # keys reach the callbacks as PyOpenGL's GLUT passes them: bytes and ints
    assert "keys seen: b'xy' special: [100]" in result.stdout
    # reshape runs once, with the window size, before the first display
    assert result.stdout.count("reshape") == 1 and "reshape 160 120 160 120" in result.stdout
    assert load_png(out / f"{NAME}_000.png").shape == (120, 160, 4)


def test_default_is_one_frame_in_out(tmp_path):
    result = run([str(PROGRAM)], tmp_path, GLFIXED_GLUT="headless")
    assert result.returncode == 0, result.stderr
    assert [p.name for p in frames(tmp_path / "out", NAME)] == [f"{NAME}_000.png"]


def test_frames_and_name_override(tmp_path):
    result, out = headless(tmp_path, GLFIXED_GLUT_KEYS="xyz", GLFIXED_GLUT_FRAMES="2", GLFIXED_GLUT_NAME="cube")
    assert result.returncode == 0, result.stderr
    assert [p.name for p in frames(out, "cube")] == ["cube_000.png", "cube_001.png"]


def _direct_render(x_turns: int) -> np.ndarray:
    """The program's scene rendered with glfixed.gl on a plain context (no GLUT)."""
    import importlib.util

    import glfixed
    from glfixed.gl import (
        GL_DEPTH_TEST, GL_DIFFUSE, GL_FRONT, GL_LIGHT0, GL_LIGHTING, GL_POSITION, glClearColor, glEnable,
        glLightfv, glMaterialfv,
    )

    spec = importlib.util.spec_from_file_location("rotate_direct", PROGRAM)
    program = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(program)
    with glfixed.create_context(160, 120) as ctx:
        glClearColor(0.1, 0.2, 0.3, 1.0)
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
        program.reshape(160, 120)
        program.angles[0] += 20.0 * x_turns
        program.glutSwapBuffers = lambda: None  # display() without a GLUT window
        program.display()
        return ctx.image()


def test_frames_equal_the_scene_rendered_without_glut(tmp_path):
    result, out = headless(tmp_path, GLFIXED_GLUT_KEYS="<NONE>xx")
    assert result.returncode == 0, result.stderr
    images = [load_png(p) for p in frames(out, NAME)]
    for turns, image in enumerate(images):
        assert_images_close(_direct_render(turns), image, name=f"headless_frame_{turns}", atol=0)
    assert np.abs(images[0].astype(int) - images[1].astype(int)).max() > 50


def test_cpu_backend_by_environment(tmp_path):
    result, out = headless(tmp_path, GLFIXED_BACKEND="cpu")
    assert result.returncode == 0, result.stderr
    assert "backend: cpu" in result.stdout
    assert load_png(out / f"{NAME}_000.png").shape == (120, 160, 4)


def test_exception_in_callback_exits_nonzero_with_traceback(tmp_path):
    result, out = headless(tmp_path, GLFIXED_GLUT_KEYS="xe", GLFIXED_GLUT_FRAMES="5")
    assert result.returncode == 1
    assert "Traceback" in result.stderr and "RuntimeError: boom from the keyboard callback" in result.stderr
    assert "main loop returned" not in result.stdout
    assert [p.name for p in frames(out, NAME)] == [f"{NAME}_000.png"]


def test_sys_exit_in_callback_keeps_its_code(tmp_path):
    result, _ = headless(tmp_path, GLFIXED_GLUT_KEYS="<ESC>")
    assert result.returncode == 3, result.stderr


def test_leave_main_loop_returns(tmp_path):
    result, out = headless(tmp_path, GLFIXED_GLUT_KEYS="xq", GLFIXED_GLUT_FRAMES="5")
    assert result.returncode == 0, result.stderr
    assert "main loop returned; keys seen: b'xq'" in result.stdout
    assert len(frames(out, NAME)) == 1


def test_resize_calls_reshape(tmp_path):
    result, out = headless(tmp_path, GLFIXED_GLUT_KEYS="r<NONE>")
    assert result.returncode == 0, result.stderr
    assert "reshape 200 100 200 100" in result.stdout
    assert load_png(out / f"{NAME}_001.png").shape == (100, 200, 4)


# -- in process: the order of one frame, the virtual clock --------------------------------------


@pytest.fixture
def session(monkeypatch, tmp_path):
    monkeypatch.setenv("GLFIXED_GLUT", "headless")
    monkeypatch.setenv("GLFIXED_GLUT_OUT", str(tmp_path))
    monkeypatch.setenv("GLFIXED_GLUT_NAME", "t")
    for var in ("GLFIXED_GLUT_KEYS", "GLFIXED_GLUT_FRAMES", "GLFIXED_GLUT_FRAME_MS", "GLFIXED_BACKEND"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setattr(glut, "_session", glut.Session())
    return glut._session


def test_frame_order_timers_and_elapsed_time(session, monkeypatch, tmp_path):
    monkeypatch.setenv("GLFIXED_GLUT_FRAMES", "4")
    monkeypatch.setenv("GLFIXED_GLUT_FRAME_MS", "10")
    monkeypatch.setenv("GLFIXED_GLUT_KEYS", "ab")
    log = []
    glut.glutInit([])
    glut.glutInitWindowSize(8, 6)
    assert glut.glutCreateWindow("t") == 1
    glut.glutReshapeFunc(lambda w, h: log.append(("reshape", w, h)))
    glut.glutKeyboardFunc(lambda k, x, y: log.append(("key", k, glut.glutGet(glut.GLUT_ELAPSED_TIME))))
    glut.glutIdleFunc(lambda: log.append(("idle", glut.glutGet(glut.GLUT_ELAPSED_TIME))))
    glut.glutTimerFunc(15, lambda v: log.append(("timer", v, glut.glutGet(glut.GLUT_ELAPSED_TIME))), 7)
    glut.glutDisplayFunc(lambda: log.append(("display", glut.glutGet(glut.GLUT_WINDOW_WIDTH))))
    glut.glutMainLoop()
    assert log == [
        ("reshape", 8, 6),
        ("key", b"a", 0), ("idle", 0), ("display", 8),
        ("key", b"b", 10), ("idle", 10), ("display", 8),
        ("timer", 7, 20), ("idle", 20), ("display", 8),
        ("idle", 30), ("display", 8),
    ]
    assert sorted(p.name for p in tmp_path.glob("*.png")) == ["t_000.png", "t_001.png", "t_002.png", "t_003.png"]
    assert glut.glutGetWindow() == 0  # the loop's end destroyed the window


def test_default_reshape_sets_the_viewport(session):
    from glfixed.gl import GL_VIEWPORT, glGetIntegerv, glViewport

    glut.glutInitWindowSize(20, 10)
    glut.glutCreateWindow("t")
    glViewport(1, 2, 3, 4)
    seen = []
    glut.glutDisplayFunc(lambda: seen.append(tuple(int(v) for v in glGetIntegerv(GL_VIEWPORT))))
    glut.glutMainLoop()
    assert seen == [(0, 0, 20, 10)]


def test_main_loop_without_display_func_raises(session):
    glut.glutCreateWindow("t")
    with pytest.raises(glut.GlutError, match="glutDisplayFunc"):
        glut.glutMainLoop()


def test_parse_keys():
    assert glut.parse_keys("xY<left><F12><esc><LT><NONE> ") == ["x", "Y", "LEFT", "F12", "\x1b", "<", "", " "]
    with pytest.raises(ValueError, match="<nope>"):
        glut.parse_keys("<nope>")


def test_constants_are_freeglut_values():
    """Every GLUT_* name glfixed.glut shares with PyOpenGL's generated constants
    table (read as text: importing it would load a GL platform) has its value."""
    import OpenGL

    table = Path(OpenGL.__file__).parent / "raw" / "GLUT" / "constants.py"
    theirs = {m.group(1): int(m.group(2), 0) for m in re.finditer(
        r"^(GLUT_\w+) = Constant\( '\w+', (-?(?:0x[0-9A-Fa-f]+|\d+))\)", table.read_text(), re.M)}
    ours = {name: getattr(glut, name) for name in dir(glut) if name.startswith("GLUT_") and isinstance(getattr(glut, name), int)}
    shared = sorted(set(ours) & set(theirs))
    assert len(shared) > 60
    assert {n: ours[n] for n in shared} == {n: theirs[n] for n in shared}
    for required in ("GLUT_RGB", "GLUT_RGBA", "GLUT_DOUBLE", "GLUT_SINGLE", "GLUT_DEPTH", "GLUT_KEY_LEFT",
                     "GLUT_LEFT_BUTTON", "GLUT_DOWN", "GLUT_UP", "GLUT_WINDOW_WIDTH", "GLUT_ELAPSED_TIME"):
        assert required in shared, required
