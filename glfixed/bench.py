"""``make bench``: frames per second of glfixed beside Mesa's own fixed function.

The scene is the textbook's lit sphere: gluSphere(0.5, 64, 64) at 512x512, lit
by 1 or 8 directional lights, glFinish every frame.  The same set-up code
(:func:`~glfixed.backends.legacy_bench.frustum` and ``lights_setup``) drives
PyOpenGL on a compatibility context (Mesa's fixed function) and ``glfixed.gl``,
so both draw the same scene.  This machine is shared and noisy, so the two are
timed in alternating short batches within one run, and the table gives the
median frames per second of each and the median of the per-round ratios
(glfixed / Mesa): a slow spell of the machine hits both sides of a round.
The CPU reference renderer's time for a 256x256 frame of the same sphere with
8 lights per fragment is printed at the end.

Run: ``python -m glfixed.bench [--seconds S]``.  It prints figures; it never
fails on them.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

import glfixed
import glfixed.gl as GL
from glfixed import glu
from glfixed.backends.legacy_bench import MesaSphere, frustum, light_colour, lights_setup

SIZE = 512


class GlfixedSphere:
    """The benchmark sphere drawn through ``glfixed.gl``; :meth:`frame` draws one frame."""

    def __init__(self, width: int, height: int, lights: int, shading: int, change_color_every_frame: bool,
                 backend: str = "auto") -> None:
        self.ctx = glfixed.create_context(width, height, backend=backend)
        self.change_color = change_color_every_frame
        self.frame_no = 0
        GL.glViewport(0, 0, width, height)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glClearColor(0.0, 0.0, 0.0, 1.0)
        frustum(GL, width, height)
        lights_setup(GL, lights)
        GL.glShadeModel(shading)
        self.quadric = glu.gluNewQuadric()

    def frame(self) -> None:
        self.ctx.make_current()
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        if self.change_color:
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, light_colour(self.frame_no))
        glu.gluSphere(self.quadric, 0.5, 64, 64)
        GL.glFinish()
        self.frame_no += 1

    def close(self) -> None:
        self.ctx.release()


def _rate(frame: Callable[[], None], seconds: float) -> float:
    count, start = 0, time.perf_counter()
    while True:
        frame()
        count += 1
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return count / elapsed


def compare(ours: Callable[[], None], baseline: Callable[[], None], seconds: float,
            rounds: int = 7) -> tuple[float, float, float]:
    """(median fps of ``ours``, median fps of ``baseline``, median of the per-round ratios)."""
    for _ in range(5):  # warm up: both compile their programs on first use
        ours()
        baseline()
    pairs = []
    for _ in range(rounds):
        a = _rate(ours, seconds / (2 * rounds))
        b = _rate(baseline, seconds / (2 * rounds))
        pairs.append((a, b))
    return (statistics.median(a for a, _ in pairs), statistics.median(b for _, b in pairs),
            statistics.median(a / b for a, b in pairs))


def cpu_frame_seconds(repeats: int = 3) -> float:
    """Median seconds of one 256x256 CPU-reference frame: the sphere, 8 lights, per fragment."""
    sphere = GlfixedSphere(256, 256, 8, GL.GL_PER_FRAGMENT_GLFIXED, False, backend="cpu")
    try:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            sphere.frame()
            times.append(time.perf_counter() - start)
        return statistics.median(times)
    finally:
        sphere.close()


ROWS = [
    ("1 light, per vertex", 1, GL.GL_SMOOTH, False),
    ("8 lights, per vertex", 8, GL.GL_SMOOTH, False),
    ("1 light, per fragment", 1, GL.GL_PER_FRAGMENT_GLFIXED, False),
    ("8 lights, per fragment", 8, GL.GL_PER_FRAGMENT_GLFIXED, False),
    ("1 light, colour change/frame, per vertex", 1, GL.GL_SMOOTH, True),
    ("8 lights, colour change/frame, per vertex", 8, GL.GL_SMOOTH, True),
]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=4.0, help="timed seconds per row, both sides (default 4)")
    args = parser.parse_args(argv)
    print(f"gluSphere(0.5, 64, 64) at {SIZE}x{SIZE}: frames per second, medians of 7 alternating rounds")
    print("Mesa's fixed function lights per vertex only: its figure is the same scene lit per vertex.\n")
    header = f"{'case':44s} {'glfixed':>9s} {'Mesa FF':>9s} {'ratio':>7s}"
    print(header)
    print("-" * len(header))
    for name, lights, shading, change in ROWS:
        ours = GlfixedSphere(SIZE, SIZE, lights, shading, change)
        try:
            try:
                mesa = MesaSphere(SIZE, SIZE, lights, change)
            except glfixed.ContextError as error:
                print(f"{name:44s} {_rate(ours.frame, args.seconds / 2):9.1f}   (no Mesa baseline: {error})")
                continue
            try:
                fps, mesa_fps, ratio = compare(ours.frame, mesa.frame, args.seconds)
            finally:
                mesa.close()
        finally:
            ours.close()
        print(f"{name:44s} {fps:9.1f} {mesa_fps:9.1f} {ratio:7.2f}", flush=True)
    print(f"\nCPU reference, 256x256, 64x64 sphere, 8 lights per fragment: "
          f"{cpu_frame_seconds():.2f} s a frame (target about 2 s)")


if __name__ == "__main__":
    main()
