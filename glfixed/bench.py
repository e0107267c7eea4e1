"""``make bench``: frames per second of glfixed beside Mesa's own fixed function.

The scene is the textbook's lit sphere: gluSphere(0.5, 64, 64) at 512x512, lit
by 1 or 8 directional lights, glFinish every frame.  The same set-up code
(:func:`glfixed.backends.legacy_bench.frustum` and ``lights_setup``) runs once
with PyOpenGL on a compatibility context (Mesa's fixed function) and once with
``glfixed.gl``, so both draw the same scene in the same run.  Rows alternate
between the two, and each figure is the median of several timed batches:
this machine is shared and noisy, so read the ratios, not the absolute
numbers.  The CPU reference renderer's time for a 256x256 frame of the same
sphere with 8 lights per fragment is printed at the end.

Run: ``python -m glfixed.bench [--seconds S]``.  It prints figures, it never
fails on them.
"""

from __future__ import annotations

import argparse
import statistics
import time

import glfixed
import glfixed.gl as GL
from glfixed import glu
from glfixed.backends.legacy_bench import frustum, lights_setup, mesa_sphere_fps

SIZE = 512


def glfixed_sphere_fps(width: int, height: int, lights: int, shading: int, change_color_every_frame: bool,
                       seconds: float, batches: int = 5, backend: str = "auto") -> float:
    """Median frames per second of glfixed drawing the benchmark sphere through ``glfixed.gl``."""
    ctx = glfixed.create_context(width, height, backend=backend)
    try:
        GL.glViewport(0, 0, width, height)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glClearColor(0.0, 0.0, 0.0, 1.0)
        frustum(GL, width, height)
        lights_setup(GL, lights)
        GL.glShadeModel(shading)
        quadric = glu.gluNewQuadric()
        frame_no = 0

        def frame() -> None:
            nonlocal frame_no
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            if change_color_every_frame:
                g = (frame_no % 64) / 63.0
                GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.8, g, 1.0 - g, 1.0))
            glu.gluSphere(quadric, 0.5, 64, 64)
            GL.glFinish()
            frame_no += 1

        return _median_rate(frame, seconds, batches)
    finally:
        ctx.release()


def _median_rate(frame, seconds: float, batches: int) -> float:
    for _ in range(5):  # warm up: programs compile on first use
        frame()
    rates = []
    for _ in range(batches):
        count, start = 0, time.perf_counter()
        while True:
            frame()
            count += 1
            elapsed = time.perf_counter() - start
            if elapsed >= seconds / batches:
                break
        rates.append(count / elapsed)
    return statistics.median(rates)


def cpu_frame_seconds(repeats: int = 3) -> float:
    """Median seconds of one 256x256 CPU-reference frame: the sphere, 8 lights, per fragment."""
    ctx = glfixed.create_context(256, 256, backend="cpu")
    try:
        GL.glEnable(GL.GL_DEPTH_TEST)
        frustum(GL, 256, 256)
        lights_setup(GL, 8)
        GL.glShadeModel(GL.GL_PER_FRAGMENT_GLFIXED)
        quadric = glu.gluNewQuadric()
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            glu.gluSphere(quadric, 0.5, 64, 64)
            GL.glFinish()
            times.append(time.perf_counter() - start)
        return statistics.median(times)
    finally:
        ctx.release()


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="timed seconds per figure (default 2)")
    args = parser.parse_args(argv)
    rows = [
        ("1 light, per vertex", 1, GL.GL_SMOOTH, False),
        ("8 lights, per vertex", 8, GL.GL_SMOOTH, False),
        ("1 light, per fragment", 1, GL.GL_PER_FRAGMENT_GLFIXED, False),
        ("8 lights, per fragment", 8, GL.GL_PER_FRAGMENT_GLFIXED, False),
        ("1 light, colour change/frame, per vertex", 1, GL.GL_SMOOTH, True),
        ("8 lights, colour change/frame, per vertex", 8, GL.GL_SMOOTH, True),
    ]
    print(f"gluSphere(0.5, 64, 64) at {SIZE}x{SIZE}, fps (median of 5 batches, {args.seconds:g} s per figure)")
    print("Mesa's fixed function renders per vertex only: its figure is the same for both shadings.\n")
    header = f"{'case':44s} {'glfixed':>9s} {'Mesa FF':>9s} {'ratio':>7s}"
    print(header)
    print("-" * len(header))
    for name, lights, shading, change in rows:
        ours = glfixed_sphere_fps(SIZE, SIZE, lights, shading, change, args.seconds)
        try:
            mesa = mesa_sphere_fps(SIZE, SIZE, lights, change, args.seconds)
            mesa_text, ratio_text = f"{mesa:9.1f}", f"{ours / mesa:7.2f}"
        except glfixed.ContextError as error:
            mesa_text, ratio_text = f"{'n/a':>9s}", f"{'':>7s}"
            print(f"(no Mesa baseline: {error})")
        print(f"{name:44s} {ours:9.1f} {mesa_text} {ratio_text}", flush=True)
    print(f"\nCPU reference, 256x256, 64x64 sphere, 8 lights per fragment: {cpu_frame_seconds():.2f} s a frame (target about 2 s)")


if __name__ == "__main__":
    main()
