"""The lighting lab in a real window (private Xvfb): ``glfixed view`` on example 7-1
with the panel open (F2), changed through the panel's override API and by pointer
events on the panel and on a light's marker; each recorded frame must be what the
CPU reference renders with the same state, and the pixel inspector must agree with
the window's picture to 1 LSB."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import oracles
from _glut_helpers import EXAMPLES, Xvfb, frames, load_png, run
from glfixed.constants import GL_PHONG_REFLECTION_GLFIXED
from glfixed.testing import assert_images_close

pytestmark = pytest.mark.needs("xvfb", "window", "imgui", "cpu")

HERE = Path(__file__).parent
EX7_1 = EXAMPLES / "ex7_1_lit_sphere.py"
NAME = EX7_1.stem


@pytest.fixture(scope="module")
def display():
    try:
        server = Xvfb()
    except RuntimeError as error:
        oracles.unavailable("xvfb", str(error))
    yield server.display
    server.stop()


def cpu_reference(overrides: dict) -> np.ndarray:
    """Example 7-1's frame on the CPU reference with ``overrides`` set as the viewer's."""
    import importlib.util

    import glfixed

    spec = importlib.util.spec_from_file_location("ex7_1_reference", EX7_1)
    program = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(program)
    with glfixed.create_context(500, 500, backend="cpu", stencil=False, depth=32) as ctx:
        program.init()
        program.reshape(500, 500)
        o = ctx.tracker.overrides
        for key, value in overrides.items():
            setattr(o, key, value)
        ctx.tracker.changed()
        program.display()
        return ctx.image()


@pytest.fixture(scope="module")
def lab_run(display, tmp_path_factory):
    out = tmp_path_factory.mktemp("lab")
    result = run([str(HERE / "lab_window_driver.py"), str(EX7_1), str(out)], out, DISPLAY=display,
                 GLFIXED_GLUT_KEYS="<F2>" + "<NONE>" * 5, GLFIXED_GLUT_OUT=str(out), timeout=240)
    assert result.returncode == 0, result.stderr
    line = next(line for line in result.stdout.splitlines() if line.startswith("LAB "))
    return json.loads(line[4:]), [load_png(p)[..., :3] for p in frames(out, NAME)], result.stdout


def test_panel_api_and_pointer_change_the_frame_as_the_reference_says(lab_run):
    report, images, _ = lab_run
    assert len(images) == 6
    shininess = {"materials": {"front": {"shininess": 5.0}}}
    light0 = {"lights": {0: {"position": (0.3, 0.8, 1.0, 0.0)}}}
    states = [
        {},
        shininess,
        {**shininess, **light0},
        {**shininess, **light0, "specular_model": GL_PHONG_REFLECTION_GLFIXED},
    ]
    assert report["specular_model"] == GL_PHONG_REFLECTION_GLFIXED  # the radio button took the click
    for i, state in enumerate(states):
        expected = cpu_reference(state)[..., :3]
        assert_images_close(expected, images[i], name=f"lab_frame_{i}", atol=2, max_fraction=0.005,
                            mask_edges=True)
        if i:
            changed = (np.abs(images[i].astype(int) - images[i - 1].astype(int)).max(axis=2) > 8).mean()
            assert changed > 0.005, f"frame {i} did not change ({changed:.2%} of pixels)"


def test_dragging_a_light_marker_moves_the_light_on_its_hemisphere(lab_run):
    """Light 1 is directional (-1, -0.5, -1): its marker is at the scene's centre plus
    R (x, -y) of its unit direction, R = 0.35 * 500; 30 pixels right keeps it on the far
    hemisphere: (u, v, -sqrt(1 - u^2 - v^2))."""
    report, images, _ = lab_run
    d = np.array([-1.0, -0.5, -1.0]) / 1.5
    cx, cy = report["centre"]
    radius = 0.35 * 500
    assert np.allclose(report["marker1"], (cx + radius * d[0], cy - radius * d[1]), atol=1e-6)
    u = (round(report["marker1"][0]) + 30 - cx) / radius
    v = (cy - round(report["marker1"][1])) / radius
    expected = (u, v, -math.sqrt(1 - u * u - v * v), 0.0)
    assert np.allclose(report["light1"], expected, atol=1e-9)
    state = {"materials": {"front": {"shininess": 5.0}},
             "lights": {0: {"position": (0.3, 0.8, 1.0, 0.0)}, 1: {"position": expected}},
             "specular_model": GL_PHONG_REFLECTION_GLFIXED}
    assert_images_close(cpu_reference(state)[..., :3], images[4], name="lab_marker_drag", atol=2,
                        max_fraction=0.005, mask_edges=True)


def test_clicking_the_picture_inspects_its_pixel(lab_run):
    report, _, stdout = lab_run
    x, y, source, difference = report["clicked"]
    assert (x, y) == (300, 200) and source == "primitive" and difference <= 1
    assert "pixel (300, 200) of ex7_1_lit_sphere" in stdout
    for x, y, source, difference, mismatch in report["inspected"]:
        assert not mismatch and difference <= 1, (x, y, source, difference)
    assert [row[2] for row in report["inspected"]][-1] == "clear"  # (10, 10) is background


CLOSED = """
import sys
import glfixed.cli.viewer as v
from glfixed.__main__ import main
from glfixed.lab.panel import LabPanel

plain_draw, plain_frame = LabPanel.draw, v.ViewerHost.frame
draws = []

def draw(self, size):
    draws.append(size)
    plain_draw(self, size)

def frame(self, session, number):
    plain_frame(self, session, number)
    print("FRAME", number, self.lab_open, type(self.context.backend).__name__, len(draws),
          *self.window.size, flush=True)

LabPanel.draw, v.ViewerHost.frame = draw, frame
sys.exit(main(["view", sys.argv[1], "--out", sys.argv[2]]))
"""


def test_a_closed_lab_takes_no_part_in_a_frame(display, tmp_path):
    """F2 opens the lab (the window widens by the panel's space), F2 again closes it: the
    backend is the plain one again, the panel draws no more, the window is its old size."""
    from glfixed.cli.viewer import LAB_PANEL_SPACE

    driver = tmp_path / "closed.py"
    driver.write_text(CLOSED)
    out = tmp_path / "v"
    result = run([str(driver), str(EX7_1), str(out)], tmp_path, DISPLAY=display,
                 GLFIXED_GLUT_KEYS="<F2><NONE><F2><NONE><NONE>", GLFIXED_GLUT_OUT=str(out))
    assert result.returncode == 0, result.stderr
    rows = [line.split()[1:] for line in result.stdout.splitlines() if line.startswith("FRAME ")]
    assert [r[1] for r in rows] == ["True", "True", "False", "False", "False"]
    assert rows[0][2] == "CommandLog" and rows[2][2] == rows[4][2] == "GpuBackend"
    assert int(rows[0][3]) >= 1 and rows[2][3] == rows[3][3] == rows[4][3]  # no panel draws once closed
    assert (int(rows[1][4]), int(rows[1][5])) == (500 + LAB_PANEL_SPACE, 500)
    assert (int(rows[4][4]), int(rows[4][5])) == (500, 500)
    images = [load_png(p) for p in frames(out, NAME)]
    assert all(np.array_equal(images[0], im) for im in images[1:])  # the program's picture, unchanged


def test_the_viewer_bench_prints_its_rows(display, tmp_path):
    result = run(["-m", "glfixed.cli.bench_viewer", "--frames", "5", "--rounds", "1"], tmp_path, DISPLAY=display,
                 timeout=240)
    assert result.returncode == 0, result.stderr
    rows = [line for line in result.stdout.splitlines() if "rounds:" in line]
    assert len(rows) == 4 and rows[0].startswith("plain GLUT window") and "lab panel open" in rows[3]
    assert all(float(row.split(" ms ")[0].split()[-1]) > 0 for row in rows)
