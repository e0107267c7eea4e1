"""``glfixed render TARGET``: GLUT programs, scene scripts and mesh files, each option, the
progress bar only on a terminal, and one line with exit status 2 for every bad target."""

from __future__ import annotations

import fcntl
import os
import pty
import struct
import subprocess
import sys
import termios
import textwrap
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import mesh_fixtures as fx
from glfixed import Renderer
from glfixed.cli import main

ROOT = Path(__file__).resolve().parent.parent
CUBE = ROOT / "examples" / "ex7_6_textured_cube.py"
TWO_BARS = Path(__file__).resolve().parent / "glut_two_bars_program.py"

# A GLUT program whose picture is known: a triangle with its vertex centroid at the
# origin, seen through glOrtho(-1, 1, -1, 1, 1, 10) from 3 units away, on black.
TRIANGLE_PROGRAM = textwrap.dedent("""\
    from glfixed.gl import *
    from glfixed.glut import *

    def display():
        glClearColor(0, 0, 0, 0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(-1, 1, -1, 1, 1, 10)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(0, 0, -3)
        glColor3f(1, 1, 1)
        glBegin(GL_TRIANGLES)
        glVertex2f(-0.5, -0.5); glVertex2f(1.0, -0.5); glVertex2f(-0.5, 1.0)
        glEnd()
        glutSwapBuffers()

    glutInit()
    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_ALPHA)
    glutInitWindowSize(40, 40)
    glutCreateWindow("triangle")
    glutDisplayFunc(display)
    glutMainLoop()
""")

SCENE_SCRIPT = textwrap.dedent("""\
    from glfixed import Camera, Light, Mesh, Scene
    SIZE = (48, 40)
    scene = Scene(meshes=[Mesh.sphere(1.0, 16, 12)], lights=[Light.directional((1, 1, 1))],
                  camera=Camera(eye=(0, 0, 5), near=1.0, far=10.0))
    if __name__ == "__main__":
        raise SystemExit("the main block must not run")
""")

FRAMES_SCRIPT = textwrap.dedent("""\
    from glfixed import Camera, Mesh, Scene
    def frames():
        for radius in (0.5, 1.0, 1.5):
            yield Scene(meshes=[Mesh.sphere(radius, 12, 8)], camera=Camera(eye=(0, 0, 5), near=1.0, far=10.0))
""")


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text)
    return path


def frames_in(folder: Path, stem: str) -> list[Path]:
    return sorted(p for p in folder.glob(f"{stem}_*.png") if "_depth" not in p.name)


def read(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path))


def render(*argv) -> int:
    return main(["render", *map(str, argv), "--quiet"])


# -- GLUT programs -------------------------------------------------------------------------------


@pytest.mark.needs("egl")
def test_glut_program_frames_and_keys_as_the_environment_rules(tmp_path):
    """--frames/--keys/--size are GLFIXED_GLUT_FRAMES/KEYS and the window size: the same
    frames as running the example with those variables (in a process of its own)."""
    assert render(CUBE, "--keys", "xxY", "--out", tmp_path / "cli") == 0
    env = {**os.environ, "GLFIXED_GLUT": "headless", "GLFIXED_GLUT_KEYS": "xxY", "GLFIXED_GLUT_OUT": str(tmp_path / "env")}
    subprocess.run([sys.executable, str(CUBE)], env=env, check=True, cwd=tmp_path)
    ours, theirs = frames_in(tmp_path / "cli", CUBE.stem), frames_in(tmp_path / "env", CUBE.stem)
    assert [p.name for p in ours] == [p.name for p in theirs] and len(ours) == 3
    for a, b in zip(ours, theirs):
        np.testing.assert_array_equal(read(a), read(b))
    assert not np.array_equal(read(ours[0]), read(ours[2]))  # the keys turned the cube
    assert render(CUBE, "--frames", 2, "--size", "64x48", "--backend", "cpu", "--out", tmp_path / "small") == 0
    small = frames_in(tmp_path / "small", CUBE.stem)
    assert len(small) == 2 and read(small[0]).shape == (48, 64, 4)


@pytest.mark.needs("egl")
def test_glut_depth_turntable_and_elevation(tmp_path):
    program = write(tmp_path, "triangle.py", TRIANGLE_PROGRAM)
    assert render(program, "--depth", "npy", "--turntable", 4, "--out", tmp_path) == 0
    frames = frames_in(tmp_path, "triangle")
    assert len(frames) == 4
    first = read(frames[0])[..., 3] > 0
    depth = np.load(tmp_path / "triangle_000_depth.npy")
    np.testing.assert_allclose(depth[first], 3.0, rtol=1e-6)  # glTranslatef(0, 0, -3): 3 from the eye plane
    assert np.isinf(depth[~first]).all() and first.sum() > 300
    assert not (read(frames[1])[..., 3] > 0).any()  # a quarter turn: edge on, nothing drawn
    back = read(frames[2])[..., 3] > 0  # half a turn about the centroid (x = 0): mirrored
    assert (back != first[:, ::-1]).sum() <= 40 and first.sum() - 40 <= back.sum() <= first.sum() + 40
    assert render(program, "--turntable", 1, "--elevation", 90, "--out", tmp_path / "up") == 0
    assert not (read(tmp_path / "up" / "triangle_000.png")[..., 3] > 0).any()  # seen from above: edge on


@pytest.mark.needs("egl")
def test_glut_turntable_pivot_is_the_centre_of_the_whole_first_frame(tmp_path):
    """The pivot is the centroid of all of frame 0's draws (x = 0 between the bars), not
    of the first bar alone, whose glEnd hands the commands to the GPU early elsewhere."""
    assert render(TWO_BARS, "--turntable", 2, "--out", tmp_path) == 0
    first, back = (read(p)[..., 3] > 0 for p in frames_in(tmp_path, TWO_BARS.stem))
    assert first[:, :20].sum() > 2 * first[:, 20:].sum() > 0  # the tall bar left
    # half a turn about x = 0: the bars trade sides (about the first bar, x = -0.6,
    # the short bar would leave the picture)
    assert (back != first[:, ::-1]).sum() <= 40


@pytest.mark.needs("cpu")
def test_glut_shading_is_forced(tmp_path):
    assert render(CUBE, "--backend", "cpu", "--size", "48x48", "--out", tmp_path / "smooth") == 0
    assert render(CUBE, "--backend", "cpu", "--size", "48x48", "--shading", "flat", "--out", tmp_path / "flat") == 0
    smooth, flat = read(frames_in(tmp_path / "smooth", CUBE.stem)[0]), read(frames_in(tmp_path / "flat", CUBE.stem)[0])
    assert smooth.shape == flat.shape  # the cube is lit per vertex: flat shading changes it
    assert not np.array_equal(smooth, flat)


# -- scene scripts ---------------------------------------------------------------------------------


@pytest.mark.needs("egl")
def test_scene_script_turntable_with_depth(tmp_path):
    from glfixed.scene import studio

    script = write(tmp_path, "ball.py", SCENE_SCRIPT)
    assert render(script, "--turntable", 3, "--depth", "--depth-unit", 0.002, "--out", tmp_path) == 0
    frames = frames_in(tmp_path, "ball")
    assert [p.name for p in frames] == ["ball_000.png", "ball_001.png", "ball_002.png"]
    scene = __import__("runpy").run_path(str(script), run_name="x")["scene"]
    with Renderer(48, 40, backend="egl") as renderer:
        color, depth = renderer.render(studio.turntable(scene, 3)[1], outputs=("color", "depth"))
    np.testing.assert_array_equal(read(frames[1]), color)
    stored = read(tmp_path / "ball_001_depth.png")
    assert (tmp_path / "ball_001_depth.png").read_bytes()[24] == 16  # the IHDR chunk's bit depth
    expected = np.where(np.isfinite(depth), np.round(depth / 0.002), 0)
    np.testing.assert_array_equal(stored, expected)
    assert 1950 < stored[20, 24] < 2050  # the sphere's front, about 4 units away


@pytest.mark.needs("cpu")
def test_frames_script_and_shading(tmp_path):
    script = write(tmp_path, "grow.py", FRAMES_SCRIPT)
    assert render(script, "--frames", 2, "--size", "32x32", "--backend", "cpu", "--shading", "flat", "--out", tmp_path) == 0
    frames = frames_in(tmp_path, "grow")
    assert len(frames) == 2
    areas = [(read(p)[..., 0] > 0).sum() for p in frames]
    assert areas[0] < areas[1]
    assert render(script, "--size", "32x32", "--backend", "cpu", "--out", tmp_path / "all", "--name", "g") == 0
    assert len(frames_in(tmp_path / "all", "g")) == 3


# -- mesh files ----------------------------------------------------------------------------------


@pytest.mark.needs("egl")
def test_mesh_file_with_two_workers_matches_one(tmp_path):
    obj = fx.write_obj(tmp_path)
    assert render(obj, "--turntable", 3, "--size", "40x32", "--out", tmp_path / "one") == 0
    assert render(obj, "--turntable", 3, "--size", "40x32", "--workers", 2, "--out", tmp_path / "two") == 0
    one, two = frames_in(tmp_path / "one", "two"), frames_in(tmp_path / "two", "two")
    assert len(one) == len(two) == 3
    for a, b in zip(one, two):
        np.testing.assert_array_equal(read(a), read(b))
    assert (read(one[0])[..., 3] > 0).sum() > 100


@pytest.mark.needs("cpu")
@pytest.mark.parametrize("writer", [fx.write_ply, fx.write_stl, fx.write_off, fx.write_glb])
def test_every_mesh_format_renders(tmp_path, writer):
    path = writer(tmp_path)
    assert render(path, "--size", "32x32", "--backend", "cpu", "--out", tmp_path) == 0
    (frame,) = frames_in(tmp_path, path.stem)
    assert (read(frame)[..., 3] > 0).sum() > 30


@pytest.mark.needs("cpu")
def test_gif_and_mp4(tmp_path):
    import imageio_ffmpeg

    ply = fx.write_ply(tmp_path)
    gif, mp4 = tmp_path / "spin.gif", tmp_path / "spin.mp4"
    assert render(ply, "--turntable", 4, "--size", "33x25", "--backend", "cpu", "--gif", gif, "--mp4", mp4,
                  "--fps", 10) == 0
    assert not (tmp_path / "out").exists() and not Path("out", "rgb_000.png").exists()  # frames were temporary
    with Image.open(gif) as image:
        assert image.n_frames == 4 and image.size == (33, 25) and image.info["duration"] == 100  # 10 fps
    reader = imageio_ffmpeg.read_frames(str(mp4))
    meta = next(reader)
    assert tuple(meta["size"]) == (34, 26) and meta["fps"] == 10  # yuv420p: padded to even
    assert sum(1 for _ in reader) == 4


def test_mp4_without_imageio_ffmpeg_says_what_to_install(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)
    assert render(fx.write_ply(tmp_path), "--mp4", tmp_path / "x.mp4") == 2
    assert "pip install 'glfixed[mp4]'" in capsys.readouterr().err


# -- what goes wrong -------------------------------------------------------------------------------


@pytest.mark.parametrize("case, message", [
    ("missing", "no such file or example"),
    ("notes.txt", "unknown kind of target"),
    ("broken.glb", "broken.glb: cannot read it"),
    ("empty.py", "defines neither `scene`"),
    ("workers", "--workers needs a scene or mesh target"),
    ("keys", "--keys is for GLUT programs"),
    ("badkey", "unknown key <NOPE>"),
    ("folder", "is not a file"),
])
def test_bad_targets_print_one_line_and_exit_2(tmp_path, capsys, case, message):
    (tmp_path / "notes.txt").write_text("hello")
    (tmp_path / "broken.glb").write_bytes(b"glTF\x02\0\0\0garbage")
    (tmp_path / "empty.py").write_text("x = 1\n")
    argv = {"missing": [tmp_path / "nope.obj"], "notes.txt": [tmp_path / "notes.txt"],
            "broken.glb": [tmp_path / "broken.glb"], "empty.py": [tmp_path / "empty.py"],
            "workers": [CUBE, "--workers", 2], "keys": [fx.write_ply(tmp_path), "--keys", "x"],
            "badkey": [CUBE, "--keys", "<NOPE>"], "folder": [tmp_path]}[case]
    assert render(*argv, "--out", tmp_path / "out") == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("glfixed render: ") and message in err


def run_with_stderr_on_a_terminal(tmp_path: Path, *argv) -> str:
    """Run ``python -m glfixed render ...`` with stderr on a pseudo-terminal; what it printed there."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # a 100-column terminal
    process = subprocess.Popen([sys.executable, "-m", "glfixed", "render", *map(str, argv)], cwd=tmp_path,
                               stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 4096)
        except OSError:  # the terminal's other end closed
            break
        if not data:
            break
        chunks.append(data)
    os.close(master)
    assert process.wait(timeout=120) == 0
    return b"".join(chunks).decode(errors="replace")


@pytest.mark.needs("cpu")
def test_progress_bar_only_on_a_terminal_and_for_several_frames(tmp_path):
    script = write(tmp_path, "ball.py", SCENE_SCRIPT)
    common = ["--size", "16x16", "--backend", "cpu"]
    assert "3/3" in run_with_stderr_on_a_terminal(tmp_path, script, "--turntable", 3, *common)
    assert "1/1" not in run_with_stderr_on_a_terminal(tmp_path, script, *common)
    assert run_with_stderr_on_a_terminal(tmp_path, script, "--turntable", 3, "--quiet", *common) == ""
    piped = subprocess.run([sys.executable, "-m", "glfixed", "render", str(script), "--turntable", "3", *common],
                           cwd=tmp_path, capture_output=True, text=True, check=True)
    assert piped.stderr == "" and "3 frames -> out/ball_000.png ... out/ball_002.png" in piped.stdout
