"""glfixed view: the arcball/view maths, and the viewer running a GLUT program
on a private Xvfb display (keys, toggles, orbit by mouse, letterbox)."""

from __future__ import annotations

import math
import textwrap

import numpy as np
import pytest

import oracles

from _glut_helpers import PROGRAM, Xvfb, frames, load_png, run
from glfixed.cli import viewer
from glfixed.testing import assert_images_close

NAME = PROGRAM.stem


def rotation_about(axis, angle: float) -> np.ndarray:
    """Rodrigues' formula, 4x4, column vectors."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k
    return m


def translate(v) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = v
    return m


# -- maths -------------------------------------------------------------------------------------


def test_arcball_turns_p0_onto_p1():
    p0 = viewer.sphere_point(50, 50, 100, 100)
    assert np.allclose(p0, (0, 0, 1))
    p1 = viewer.sphere_point(80, 30, 100, 100)  # right and up of the centre
    assert np.allclose(p1, (0.6, 0.4, math.sqrt(1 - 0.52)))
    view = viewer.view_matrix(np.zeros(3), viewer.arcball_quaternion(p0, p1), 1.0, np.zeros(3))
    assert np.allclose(view[:3, :3] @ p0, p1)
    assert np.allclose(view[:3, :3] @ view[:3, :3].T, np.eye(3))


def test_view_matrix_turns_about_the_pivot_then_zooms_and_pans():
    pivot = np.array([1.0, 2.0, -5.0])
    q = viewer.arcball_quaternion(np.array([0, 0, 1.0]), np.array([1.0, 0, 0]))  # 90 degrees about y
    view = viewer.view_matrix(pivot, q, 0.5, np.array([0.25, 0, 0]))
    expected = translate(0.5 * pivot + [0.25, 0, 0]) @ rotation_about((0, 1, 0), math.pi / 2) @ translate(-pivot)
    assert np.allclose(view, expected)
    assert np.allclose(viewer.view_matrix(pivot, viewer.pyrr.quaternion.create(), 1.0, np.zeros(3)), np.eye(4))


def test_letterbox_keeps_the_aspect():
    assert viewer.letterbox(800, 600, 1.0) == (100, 0, 600, 600)
    assert viewer.letterbox(400, 600, 4 / 3) == (0, 150, 400, 300)
    assert viewer.letterbox(200, 100, 160 / 120) == (33, 0, 133, 100)


def test_pivot_is_the_eye_space_centroid_of_the_draws():
    import glfixed
    from glfixed.gl import GL_QUADS, glBegin, glEnd, glTranslatef, glVertex3f

    with glfixed.create_context(8, 8) as ctx:
        glTranslatef(1.0, 0.0, -5.0)
        glBegin(GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            glVertex3f(x, y + 2.0, 0.0)
        glEnd()
        assert np.allclose(viewer.eye_centroid(ctx.tracker.take_commands()), (1.0, 2.0, -5.0))


# -- in a window ---------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def display():
    try:
        server = Xvfb()
    except RuntimeError as error:
        oracles.unavailable("xvfb", str(error))
    yield server.display
    server.stop()


def view_run(tmp_path, display, keys: str, args=(), **env):
    out = tmp_path / "v"
    result = run(["-m", "glfixed", "view", str(PROGRAM), "--out", str(out), *args], tmp_path,
                 DISPLAY=display, GLFIXED_GLUT_KEYS=keys, GLFIXED_GLUT_OUT=str(out), **env)
    assert result.returncode == 0, result.stderr
    return [load_png(p) for p in frames(out, NAME)], result, out


def test_viewer_keys_toggle_and_other_keys_reach_the_program(tmp_path, display):
    images, result, out = view_run(tmp_path, display, "<NONE>ww0lx")
    start, wire, unwire, light0_off, unlit, turned = (i.astype(int) for i in images)
    assert "Keys the viewer owns" in result.stdout  # help at start
    headless = run([str(PROGRAM)], tmp_path, GLFIXED_GLUT="headless", GLFIXED_GLUT_OUT=str(tmp_path / "h"))
    assert headless.returncode == 0
    # the viewer's first frame is the program's own picture
    assert_images_close(load_png(tmp_path / "h" / f"{NAME}_000.png")[..., :3], start[..., :3].astype(np.uint8),
                        name="viewer_start", atol=2)
    assert (np.abs(wire - start).max(axis=2) > 16).mean() > 0.05
    assert np.array_equal(unwire, start)  # w twice: back to the program's picture
    # light 0 forced off: only the scene ambient light is left on the cube
    centre = (slice(50, 70), slice(70, 90))
    assert light0_off[centre][..., :3].mean() < 0.5 * start[centre][..., :3].mean()
    # l: lighting forced off: the cube takes the current colour (white)
    assert (unlit[centre][..., :3] == 255).all()
    # x is not a viewer key: the program turned its cube
    assert "keys seen: b'x'" in result.stdout
    assert (np.abs(turned - unlit).max(axis=2) > 0).any()


def test_screenshot_key(tmp_path, display):
    images, result, out = view_run(tmp_path, display, "<NONE>c")
    shot = out / f"{NAME}_view_001.png"
    assert shot.exists() and str(shot) in result.stdout
    assert np.array_equal(load_png(shot), images[0])


def test_resize_letterboxes(tmp_path, display):
    # the program's r calls glutReshapeWindow(200, 100): the viewer keeps 4:3
    images, result, _ = view_run(tmp_path, display, "r<NONE>", args=["--pass-keys", "r"])
    assert "reshape 133 100 133 100" in result.stdout
    assert images[1].shape == (100, 133, 4)


DRAG = textwrap.dedent("""
    import sys
    import glfixed.cli.viewer as v
    from glfixed.__main__ import main

    plain_swap = v.ViewerHost.swap
    swaps = []

    def swap(self, session):
        plain_swap(self, session)
        swaps.append(1)
        if len(swaps) == 1:
            # a left drag from the centre (row 60 of 120) 40 px to the right, as pyglet
            # delivers it (pyglet's y points up: row 60 is y = 120 - 1 - 60; button 1 is the left button)
            pw = self.window._mglw._window
            pw.dispatch_event("on_mouse_press", 80, 59, 1, 0)
            pw.dispatch_event("on_mouse_drag", 120, 59, 40, 0, 1, 0)
            pw.dispatch_event("on_mouse_release", 120, 59, 1, 0)
            self.window.poll()
            print("PIVOT=", *self.pivot)

    v.ViewerHost.swap = swap
    sys.exit(main(["view", sys.argv[1], "--out", sys.argv[2]]))
""")


FIRST_PIVOT = textwrap.dedent("""
    import sys
    import glfixed.cli.viewer as v
    from glfixed.__main__ import main

    plain_swap = v.ViewerHost.swap

    def swap(self, session):
        plain_swap(self, session)
        print("PIVOT=", *self.pivot, "HELD=", self.context.submit_vertices is None)

    v.ViewerHost.swap = swap
    sys.exit(main(["view", sys.argv[1], "--out", sys.argv[2]]))
""")


def test_pivot_is_the_centre_of_the_whole_first_frame(tmp_path, display):
    """The two bars' first glEnd would hand its commands over early: the viewer holds
    them until it knows the pivot (x = 0 between the bars, not the first bar's -0.6)."""
    driver = tmp_path / "pivot.py"
    driver.write_text(FIRST_PIVOT)
    out = tmp_path / "v"
    bars = PROGRAM.parent / "glut_two_bars_program.py"
    result = run([str(driver), str(bars), str(out)], tmp_path, DISPLAY=display, GLFIXED_GLUT_FRAMES="2",
                 GLFIXED_GLUT_OUT=str(out))
    assert result.returncode == 0, result.stderr
    first, second = [line.split() for line in result.stdout.splitlines() if line.startswith("PIVOT=")][:2]
    assert np.allclose([float(v) for v in first[1:4]], (0, 0, -3), atol=1e-6)
    assert first[-1] == second[-1] == "False"  # held for the first frame only


def test_orbit_by_mouse_drag_matches_the_expected_view(tmp_path, display):
    driver = tmp_path / "drag.py"
    driver.write_text(DRAG)
    out = tmp_path / "v"
    result = run([str(driver), str(PROGRAM), str(out)], tmp_path, DISPLAY=display, GLFIXED_GLUT_FRAMES="2",
                 GLFIXED_GLUT_OUT=str(out))
    assert result.returncode == 0, result.stderr
    pivot = [float(v) for v in result.stdout.split("PIVOT=", 1)[1].split()[:3]]
    assert np.allclose(pivot, (0, 0, -6), atol=1e-9)  # the cube's centre in eye space
    before, after = (load_png(p) for p in frames(out, NAME))
    # the arcball from (0, 0, 1) to (2/3, 0, sqrt(5)/3): asin(2/3) about +y, about the pivot
    expected_view = translate((0, 0, -6)) @ rotation_about((0, 1, 0), math.asin(2 / 3)) @ translate((0, 0, 6))
    expected = _render_program(expected_view)
    assert_images_close(expected[1:-1, 1:-1, :3], after[1:-1, 1:-1, :3], name="orbit", atol=2)
    assert (np.abs(after.astype(int) - before.astype(int)).max(axis=2) > 16).mean() > 0.01


def _render_program(view: np.ndarray) -> np.ndarray:
    """The test program's first frame, headless, with ``view`` as the viewer override."""
    import importlib.util

    import glfixed
    from glfixed.gl import (
        GL_DEPTH_TEST, GL_DIFFUSE, GL_FRONT, GL_LIGHT0, GL_LIGHTING, GL_POSITION, glClearColor, glEnable,
        glLightfv, glMaterialfv,
    )

    spec = importlib.util.spec_from_file_location("rotate_view", PROGRAM)
    program = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(program)
    program.glutSwapBuffers = lambda: None
    with glfixed.create_context(160, 120) as ctx:
        glClearColor(0.1, 0.2, 0.3, 1.0)
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
        program.reshape(160, 120)
        ctx.tracker.overrides.view = view
        ctx.tracker.changed()
        program.display()
        return ctx.image()


def test_a_click_reports_the_programs_picks(tmp_path, display):
    """A left click without a drag goes to the program (picksquare's mouse callback picks
    with GL_SELECT), and the viewer prints what was picked; a drag does not click."""
    from pathlib import Path

    program = Path(__file__).parent / "glut_programs" / "pick_squares.py"
    swapped = tmp_path / "pick_squares.py"
    swapped.write_text(program.read_text().replace("OpenGL.GLUT", "glfixed.glut").replace("OpenGL.GLU", "glfixed.glu")
                       .replace("OpenGL.GL", "glfixed.gl"))
    out = tmp_path / "v"
    result = run(["-m", "glfixed", "view", str(swapped), "--out", str(out)], tmp_path, DISPLAY=display,
                 GLFIXED_GLUT_KEYS="<NONE><CLICK:40,40><PRESS:LEFT:150,150><MOVE:200,150><RELEASE:LEFT:200,150>",
                 GLFIXED_GLUT_OUT=str(out))
    assert result.returncode == 0, result.stderr
    assert "pick at (40, 40): 1 hit, nearest first: names [0, 2] z 0.5000-0.5000" in result.stdout
    assert result.stdout.count("pick at") == 1  # the drag orbited instead
    images = [load_png(p) for p in frames(out, "pick_squares")]
    top_left = (slice(10, 90), slice(10, 90))
    assert not np.array_equal(images[0][top_left], images[1][top_left])  # the picked square changed colour


def test_pick_report_words():
    assert viewer.pick_report(3, 4, []) == "pick at (3, 4): the program made no selection (GL_SELECT) for this click"
    assert viewer.pick_report(3, 4, [[]]) == "pick at (3, 4): nothing"
    scale = 2**32 - 1
    report = viewer.pick_report(1, 2, [[(scale // 2, scale // 2 + 10, (7,)), (scale // 4, scale // 3, (1, 2))]])
    assert report == "pick at (1, 2): 2 hits, nearest first: names [1, 2] z 0.2500-0.3333; names [7] z 0.5000-0.5000"
