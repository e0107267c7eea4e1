"""Benchmark of batch rendering: ``python -m glfixed.cli.bench_render`` (``make bench`` runs it).

Frames per second of :func:`glfixed.batch.render_all` writing 200 turntable frames
(PNG files) of a 64x64 UV sphere at 512x512 with one light, with 1 and 2 worker
processes (spawned and warmed up before the clock starts), beside
``Renderer.render`` in one process without files (colour, and colour + depth as
pyrender's ``render`` returns them).  With ``--pyrender-python PATH``
(a Python in another environment where pyrender imports: its pins clash with
glfixed's, so it is never a dependency), pyrender's ``OffscreenRenderer`` renders
the same sphere at the same size in that interpreter for comparison.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

from glfixed.scene import studio
from glfixed.scene.batch import Job, process_pool, render_all, run_job
from glfixed.scene.objects import Light, Mesh, Scene
from glfixed.scene.renderer import Renderer

PYRENDER_SCRIPT = textwrap.dedent("""\
    import os, sys, time
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    import numpy as np, pyrender, trimesh
    frames, size = int(sys.argv[1]), int(sys.argv[2])
    sphere = trimesh.creation.uv_sphere(radius=1.0, count=[64, 64])
    scene = pyrender.Scene(ambient_light=[0.2, 0.2, 0.2])
    node = scene.add(pyrender.Mesh.from_trimesh(sphere, smooth=True))
    camera = np.eye(4); camera[2, 3] = 4.0
    scene.add(pyrender.PerspectiveCamera(yfov=np.radians(40.0)), pose=camera)
    scene.add(pyrender.DirectionalLight(intensity=3.0), pose=camera)
    renderer = pyrender.OffscreenRenderer(size, size)
    renderer.render(scene)
    start = time.perf_counter()
    for i in range(frames):
        angle = 2 * np.pi * i / frames
        pose = np.eye(4); pose[0, 0] = pose[2, 2] = np.cos(angle); pose[0, 2] = np.sin(angle); pose[2, 0] = -np.sin(angle)
        scene.set_pose(node, pose)
        color, depth = renderer.render(scene)
    print(frames / (time.perf_counter() - start))
""")


def turntable_jobs(folder: Path, frames: int, size: int, backend: str) -> list[Job]:
    sphere = Mesh.sphere(1.0, 64, 64)
    scene = studio.studio_scene([sphere], elevation=20.0)
    scene = Scene(meshes=scene.meshes, lights=[Light.directional((1.0, 1.0, 1.0))], camera=scene.camera)
    return [Job(s, None, ("color",), folder / f"sphere_{i:03d}.png", size=(size, size), backend=backend)
            for i, s in enumerate(studio.turntable(scene, frames))]


def time_render_all(jobs: list[Job], workers: int) -> float:
    """Frames per second of render_all over ``jobs`` with ``workers`` processes (1: in this process)."""
    if workers == 1:
        run_job(jobs[0])  # the context and programs exist before the clock starts, as in a warm worker
        start = time.perf_counter()
        render_all(jobs, progress=False)
        return len(jobs) / (time.perf_counter() - start)
    with process_pool(workers) as pool:
        for future in [pool.submit(run_job, jobs[i % len(jobs)]) for i in range(workers * 2)]:
            future.result()
        start = time.perf_counter()
        render_all(jobs, executor=pool, progress=False)
        return len(jobs) / (time.perf_counter() - start)


def time_renderer(jobs: list[Job], outputs=("color",)) -> float:
    """Frames per second of Renderer.render alone over the jobs' scenes (no files)."""
    width, height = jobs[0].size
    with Renderer(width, height, backend=jobs[0].backend) as renderer:
        renderer.render(jobs[0].scene, outputs=outputs)
        start = time.perf_counter()
        for job in jobs:
            renderer.render(job.scene, outputs=outputs)
        return len(jobs) / (time.perf_counter() - start)


def time_pyrender(python: str, frames: int, size: int) -> float | str:
    try:
        done = subprocess.run([python, "-c", PYRENDER_SCRIPT, str(frames), str(size)], capture_output=True,
                              text=True, timeout=600)
    except (OSError, subprocess.TimeoutExpired) as error:
        return f"did not run: {error}"
    if done.returncode != 0:
        return "did not run: " + (done.stderr.strip().splitlines() or ["?"])[-1]
    return float(done.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m glfixed.cli.bench_render", description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--workers", default="1,2", help="comma-separated worker counts (default 1,2)")
    parser.add_argument("--backend", default="auto")
    parser.add_argument("--pyrender-python", metavar="PATH", help="a Python that can import pyrender")
    args = parser.parse_args(argv)
    print(f"render_all: {args.frames} turntable frames of a 64x64 UV sphere, {args.size}x{args.size}, "
          f"1 light, per vertex, PNG files")
    print(f"{'':32s}{'frames/s':>10s}")
    with tempfile.TemporaryDirectory(prefix="glfixed-bench-") as folder:
        jobs = turntable_jobs(Path(folder), args.frames, args.size, args.backend)
        print(f"{'Renderer.render, no files':32s}{time_renderer(jobs):10.1f}", flush=True)
        print(f"{'  the same, color + depth':32s}{time_renderer(jobs, ('color', 'depth')):10.1f}", flush=True)
        for workers in (int(w) for w in args.workers.split(",")):
            fps = time_render_all(jobs, workers)
            print(f"{f'render_all, {workers} worker' + ('s' if workers > 1 else ''):32s}{fps:10.1f}", flush=True)
    if args.pyrender_python:
        fps = time_pyrender(args.pyrender_python, args.frames, args.size)
        shown = f"{fps:10.1f}" if isinstance(fps, float) else f"  {fps}"
        print(f"{'pyrender, color + depth':32s}{shown}")
    else:
        print("pyrender: not measured (give --pyrender-python PATH); the issue's anchor: 26 fps at 512x512, 1 light")
    return 0


if __name__ == "__main__":
    sys.exit(main())
