"""``make bench``: frames per second of glfixed beside Mesa's own fixed function, on finished frames.

Every frame clears, draws and ends in a ``glReadPixels`` (one pixel, or the whole
512x512 frame as RGBA bytes), so what is timed is work the rasterizer finished.
The scenes are :mod:`glfixed.bench_scenes`: the same set-up and drawing code
drives ``glfixed.gl`` and PyOpenGL on a compatibility context (Mesa's fixed
function, :mod:`glfixed.backends.legacy_bench`), so both draw the same picture; the
run checks that their images agree at 1 LSB.  The floor row draws the sphere's
triangles with the smallest hand-written moderngl program into glfixed's own buffers
(:mod:`glfixed.backends.floor_bench`): what llvmpipe alone costs; beside it, with no
target, the same program on a depth-only buffer (the floor before 2026-12-15).

The machine is shared and noisy, so the sides of a row are timed in alternating
short batches within one process (the order flips every round) and the table
gives the median frames per second of each side and the median of the per-round
ratios: a slow spell of the machine hits every side of a round.  Then the CPU
reference renderer's time for one 256x256 frame, and the memory check: frames of
the many-objects scene must grow the process by under 1 MB and leave no GL object
behind (live GL names counted before and after).

Run: ``python -m glfixed.cli.bench [--seconds S] [--rounds N] [--memory-frames N] [--only NAME]``.
It prints figures and whether each target is met; it never fails on them.
"""

from __future__ import annotations

import argparse
import functools
import os
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

import glfixed
import glfixed.gl as GL
from glfixed import glu
from glfixed.bench_scenes import Case, Scene
from glfixed.testing import compare_images

SIZE = 512
READBACKS = ("1x1", "full")


class GlfixedScene:
    """A benchmark case drawn through ``glfixed.gl``; :meth:`frame` draws one frame and reads it back."""

    def __init__(self, case: Case, width: int, height: int, backend: str = "auto") -> None:
        self.ctx = glfixed.create_context(width, height, backend=backend)
        self.scene = Scene(GL, glu, case, width, height, per_fragment_shade=GL.GL_PER_FRAGMENT_GLFIXED)

    def frame(self, full: bool = False) -> object:
        self.ctx.make_current()
        self.scene.draw()
        return self.scene.read(full)

    def renderer(self) -> str:
        return self.ctx.info()["GL_RENDERER"]

    def read_color(self) -> np.ndarray:
        return self.ctx.read_color()

    def close(self) -> None:
        self.ctx.make_current()
        self.scene.close()
        self.ctx.release()


@dataclass(frozen=True)
class Target:
    """``side`` / ``versus`` must be at least ``at_least`` (or, for a cost, at most ``at_most``)."""

    text: str
    at_least: float | None = None
    at_most: float | None = None

    def met(self, value: float) -> bool:
        if self.at_least is not None:
            return value >= self.at_least
        return value <= self.at_most  # type: ignore[operator]


@dataclass(frozen=True)
class Row:
    case: Case
    floor: bool = False  # also time the floor program (the sphere's triangles only)
    agree: bool = True  # glfixed's and Mesa's images must agree at 1 LSB
    target_1x1: float | None = 1.0
    target_full: float | None = 0.95


ROWS = (
    Row(Case("gluSphere 64x64 each frame, 1 light", "sphere", 1), floor=True),
    Row(Case("gluSphere 64x64 each frame, 8 lights", "sphere", 8)),
    Row(Case("display list sphere, 8 lights", "list", 8)),
    Row(Case("createSphere(40) immediate mode, 1 light", "immediate", 1), target_1x1=1.5, target_full=1.5),
    Row(Case("createSphere(40) in a display list, 1 light", "listed", 1)),
    Row(Case("64 spheres 16x16 + push/translate/material", "objects", 1)),
    Row(Case("per fragment, 1 light (Mesa per vertex)", "sphere", 1, per_fragment=True),
        agree=False, target_1x1=None, target_full=None),
    Row(Case("per fragment, 8 lights (Mesa per vertex)", "sphere", 8, per_fragment=True),
        agree=False, target_1x1=0.35, target_full=0.35),
)
COLOUR_CASE = Case("gluSphere 64x64, LIGHT0 colour changed every frame", "sphere", 1, change_color=True)
#: the floor row's target: glfixed's 1-light sphere at least this share of the floor's frame rate
FLOOR_TARGET = 0.95
#: a light colour changed every frame may cost at most this share of a frame
COLOUR_COST_TARGET = 0.05


def _rate(frame: Callable[[], object], seconds: float) -> tuple[float, float]:
    """(frames per second, frames per second of this process's CPU time, all threads)."""
    count, start, cpu = 0, time.perf_counter(), time.process_time()
    while True:
        frame()
        count += 1
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return count / elapsed, count / max(time.process_time() - cpu, 1e-9)


def alternate(sides: dict[str, Callable[[], object]], seconds: float, rounds: int = 7,
              warmup: int = 5, cpu: dict[str, list[float]] | None = None) -> dict[str, list[float]]:
    """Frames per second of each side in each of ``rounds`` rounds; within a round every
    side runs one batch, in an order that flips every round.  ``seconds`` is the
    whole timed time, shared among sides and rounds.  ``cpu``, when given, receives
    each side's frames per CPU-second of the process (llvmpipe's threads included):
    the work a frame took, which other processes on the machine do not inflate."""
    for _ in range(warmup):  # programs compile and caches fill on first use
        for frame in sides.values():
            frame()
    names = list(sides)
    batch = seconds / (len(names) * rounds)
    rates: dict[str, list[float]] = {name: [] for name in names}
    cpu_rates: dict[str, list[float]] = {name: [] for name in names}
    for r in range(rounds):
        for name in (names if r % 2 == 0 else names[::-1]):
            fps, cpu_fps = _rate(sides[name], batch)
            rates[name].append(fps)
            cpu_rates[name].append(cpu_fps)
    if cpu is not None:
        cpu.update(cpu_rates)
    return rates


def compare(ours: Callable[[], object], baseline: Callable[[], object], seconds: float,
            rounds: int = 7) -> tuple[float, float, float]:
    """(median fps of ``ours``, median fps of ``baseline``, median of the per-round ratios)."""
    rates = alternate({"ours": ours, "baseline": baseline}, seconds, rounds)
    return (statistics.median(rates["ours"]), statistics.median(rates["baseline"]),
            ratio(rates["ours"], rates["baseline"]))


def ratio(a: list[float], b: list[float]) -> float:
    """The median of the per-round ratios a / b."""
    return statistics.median(x / y for x, y in zip(a, b))


def quartiles(a: list[float], b: list[float]) -> str:
    """The middle half of the per-round ratios a / b ("q1-q3"): how far one run's median may be off."""
    if len(a) < 2:
        return "-"
    q1, _, q3 = statistics.quantiles([x / y for x, y in zip(a, b)], n=4)
    return f"{q1:.2f}-{q3:.2f}"


def images_agree(glfixed_side: GlfixedScene, mesa_side) -> str:
    """Draw one frame on each side (the same frame number) and compare: 'yes' when they
    agree at 1 LSB (the test suite's rule), else what differs."""
    glfixed_side.frame(full=True)
    mesa_side.frame(full=True)
    report = compare_images(mesa_side.read_color(), glfixed_side.read_color(), atol=1, max_fraction=0.001, max_abs=3)
    return "yes" if report.passed else f"NO ({report.over_count} px over 1 LSB, max {report.max_abs_diff})"


def cpu_frame_seconds(repeats: int = 3) -> float:
    """Median seconds of one 256x256 CPU-reference frame: the sphere, 8 lights, per fragment."""
    side = GlfixedScene(Case("cpu", "sphere", 8, per_fragment=True), 256, 256, backend="cpu")
    try:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            side.frame()
            times.append(time.perf_counter() - start)
        return statistics.median(times)
    finally:
        side.close()


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def memory_check(frames: int, warmup: int = 300, size: int = SIZE) -> tuple[float, dict[str, int], dict[str, int]]:
    """(growth of the process in MB over ``frames`` frames of the many-objects scene,
    live GL objects before, after).  Measured after ``warmup`` frames."""
    from glfixed.backends.gl_objects import live_objects

    side = GlfixedScene(Case("memory", "objects", 1), size, size)
    try:
        for _ in range(warmup):
            side.frame()
        before_objects = live_objects(side.ctx.backend.ctx)
        before = _rss_bytes()
        for _ in range(frames):
            side.frame()
        after = _rss_bytes()
        after_objects = live_objects(side.ctx.backend.ctx)
        return (after - before) / 1e6, before_objects, after_objects
    finally:
        side.close()


def profile(name: str, frames: int, full: bool = False, top: int = 25) -> None:
    """cProfile of ``frames`` frames of glfixed's side of the first row whose name contains ``name``."""
    import cProfile
    import pstats

    cases = [row.case for row in ROWS] + [COLOUR_CASE]
    case = next((c for c in cases if name in c.name), None)
    if case is None:
        raise SystemExit(f"no row's name contains {name!r}; rows: {', '.join(c.name for c in cases)}")
    side = GlfixedScene(case, SIZE, SIZE)
    try:
        for _ in range(10):
            side.frame(full)
        profiler = cProfile.Profile()
        start = time.perf_counter()
        profiler.runcall(lambda: [side.frame(full) for _ in range(frames)])
        elapsed = time.perf_counter() - start
    finally:
        side.close()
    print(f"{case.name}: {frames} frames in {elapsed:.2f} s under cProfile ({frames / elapsed:.1f} fps)")
    pstats.Stats(profiler).sort_stats("tottime").print_stats(top)


def machine_facts(renderers: dict[str, str]) -> list[str]:
    cores = os.cpu_count()
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else cores
    lines = [f"cores: {cores} (usable by this process: {usable}); load average {_load()}",
             f"LP_NUM_THREADS: {os.environ.get('LP_NUM_THREADS', 'unset (llvmpipe uses one thread per core)')}"]
    lines += [f"GL_RENDERER ({side}): {name}" for side, name in renderers.items()]
    return lines


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def _verdict(target: Target | None, value: float) -> str:
    if target is None:
        return ""
    return f"{target.text} {'met' if target.met(value) else 'NOT MET'}"


def _line(name: str, readback: str, fps: float, base: float | None, value: float | None, agree: str,
          verdict: str, cpu_value: float | None = None, spread: str = "-") -> str:
    base_s = f"{base:9.1f}" if base is not None else f"{'-':>9s}"
    value_s = f"{value:7.2f}" if value is not None else f"{'-':>7s}"
    cpu_s = f"{cpu_value:6.2f}" if cpu_value is not None else f"{'-':>6s}"
    return f"{name:46s} {readback:>5s} {fps:9.1f} {base_s} {value_s} {spread:>10s} {cpu_s}  {agree:6s} {verdict}"


def run_row(row: Row, seconds: float, rounds: int) -> list[str]:
    from glfixed.backends.floor_bench import FloorSphere
    from glfixed.backends.legacy_bench import MesaScene

    ours = GlfixedScene(row.case, SIZE, SIZE)
    mesa = MesaScene(row.case, SIZE, SIZE)
    # the floor on glfixed's buffers (the target), and on a depth-only buffer (no target)
    floors = (FloorSphere(SIZE, SIZE), FloorSphere(SIZE, SIZE, stencil=False)) if row.floor else ()
    lines = []
    try:
        agree = images_agree(ours, mesa) if row.agree else "n/a"
        for readback in READBACKS:
            full = readback == "full"
            sides = {"glfixed": lambda: ours.frame(full), "mesa": lambda: mesa.frame(full)}
            for name, program in zip(("floor", "depth only"), floors):
                sides[name] = functools.partial(program.frame, full)
            cpu: dict[str, list[float]] = {}
            rates = alternate(sides, seconds, rounds, cpu=cpu)
            target_value = row.target_1x1 if readback == "1x1" else row.target_full
            target = Target(f">= {target_value:.2f}x", at_least=target_value) if target_value is not None else None
            value = ratio(rates["glfixed"], rates["mesa"])
            lines.append(_line(row.case.name, readback, statistics.median(rates["glfixed"]),
                               statistics.median(rates["mesa"]), value, agree, _verdict(target, value),
                               ratio(cpu["glfixed"], cpu["mesa"]), quartiles(rates["glfixed"], rates["mesa"])))
            if floors:
                to_floor = ratio(rates["glfixed"], rates["floor"])
                floor_target = Target(f"glfixed/floor {to_floor:.2f} (cpu {ratio(cpu['glfixed'], cpu['floor']):.2f})"
                                      f" >= {FLOOR_TARGET:.2f}", at_least=FLOOR_TARGET)
                lines.append(_line("  floor: minimal moderngl, same triangles", readback,
                                   statistics.median(rates["floor"]), statistics.median(rates["mesa"]),
                                   ratio(rates["floor"], rates["mesa"]), "", _verdict(floor_target, to_floor),
                                   ratio(cpu["floor"], cpu["mesa"]), quartiles(rates["glfixed"], rates["floor"])))
                lines.append(_line("  the floor on a depth-only buffer (no target)", readback,
                                   statistics.median(rates["depth only"]), statistics.median(rates["mesa"]),
                                   ratio(rates["depth only"], rates["mesa"]), "",
                                   f"glfixed/this {ratio(rates['glfixed'], rates['depth only']):.2f}",
                                   ratio(cpu["depth only"], cpu["mesa"]),
                                   quartiles(rates["glfixed"], rates["depth only"])))
    finally:
        ours.close()
        mesa.close()
        for program in floors:
            program.close()
    return lines


def run_colour_row(seconds: float, rounds: int) -> list[str]:
    """LIGHT0's colour changed every frame, against the same scene without the change."""
    from glfixed.backends.legacy_bench import MesaScene

    changing = GlfixedScene(COLOUR_CASE, SIZE, SIZE)
    still = GlfixedScene(replace(COLOUR_CASE, change_color=False), SIZE, SIZE)
    mesa = MesaScene(COLOUR_CASE, SIZE, SIZE)
    try:
        agree = images_agree(changing, mesa)
        cpu: dict[str, list[float]] = {}
        rates = alternate({"changing": lambda: changing.frame(), "still": lambda: still.frame(),
                           "mesa": lambda: mesa.frame()}, seconds, rounds, cpu=cpu)
        cost = 1.0 - ratio(rates["changing"], rates["still"])
        cpu_cost = 1.0 - ratio(cpu["changing"], cpu["still"])
        vs_mesa = ratio(rates["changing"], rates["mesa"])
        target = Target(f"cost {cost:+.1%} of a frame (cpu {cpu_cost:+.1%}) < {COLOUR_COST_TARGET:.0%}",
                        at_most=COLOUR_COST_TARGET)
        return [_line(COLOUR_CASE.name[:46], "1x1", statistics.median(rates["changing"]),
                      statistics.median(rates["mesa"]), vs_mesa, agree, _verdict(Target(">= 1.00x", 1.0), vs_mesa),
                      ratio(cpu["changing"], cpu["mesa"]), quartiles(rates["changing"], rates["mesa"])),
                _line("  the same without the change (glfixed)", "1x1", statistics.median(rates["still"]),
                      None, None, "", _verdict(target, cost))]
    finally:
        changing.close()
        still.close()
        mesa.close()


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=4.0,
                        help="timed seconds per row and readback, all sides (default 4)")
    parser.add_argument("--rounds", type=int, default=11, help="alternating rounds per row (default 11)")
    parser.add_argument("--memory-frames", type=int, default=10_000, help="frames of the memory check (0: skip)")
    parser.add_argument("--only", default="", help="run only the rows whose name contains this text")
    parser.add_argument("--profile", metavar="NAME", default="",
                        help="profile glfixed's side of the first row whose name contains NAME (cProfile) instead")
    parser.add_argument("--frames", type=int, default=300, help="frames --profile draws (default 300)")
    args = parser.parse_args(argv)
    if args.profile:
        profile(args.profile, args.frames)
        return

    from glfixed.backends.floor_bench import FloorSphere
    from glfixed.backends.legacy_bench import MesaScene

    probe_case = Case("probe", "sphere", 1)
    probe = GlfixedScene(probe_case, 8, 8)
    mesa_probe = MesaScene(probe_case, 8, 8)
    floor_probe = FloorSphere(8, 8)
    renderers = {"glfixed": probe.renderer(), "Mesa FF": mesa_probe.renderer(), "floor": floor_probe.renderer()}
    for p in (probe, mesa_probe, floor_probe):
        p.close()
    for line in machine_facts(renderers):
        print(line)
    print(f"\n{SIZE}x{SIZE}, every frame ends in glReadPixels (1x1 at the centre, or the full frame as RGBA "
          f"bytes); frames per second, medians of {args.rounds} alternating rounds; ratio = median of the "
          "per-round glfixed/Mesa ratios (the targets); q1-q3 = the middle half of those per-round ratios "
          "(floor rows: of glfixed/floor), how far one run's median may fall; cpu = the same ratio of frames per second of the "
          "process's CPU time (llvmpipe's threads included), which other processes do not inflate.  "
          "Mesa's fixed function lights per vertex only: in per-fragment rows its figure is the same scene "
          "lit per vertex.\n")
    header = (f"{'case':46s} {'read':>5s} {'glfixed':>9s} {'Mesa FF':>9s} {'ratio':>7s} {'q1-q3':>10s} {'cpu':>6s}  "
              f"{'1 LSB':6s} target")
    print(header)
    print("-" * (len(header) + 30))
    for row in ROWS:
        if args.only and args.only not in row.case.name:
            continue
        for line in run_row(row, args.seconds, args.rounds):
            print(line, flush=True)
    if not args.only or args.only in COLOUR_CASE.name:
        for line in run_colour_row(args.seconds, args.rounds):
            print(line, flush=True)
    if not args.only:
        print(f"\nCPU reference, 256x256, 64x64 sphere, 8 lights per fragment: "
              f"{cpu_frame_seconds():.2f} s a frame (target: 2 s at most)", flush=True)
    if args.memory_frames and not args.only:
        growth, before, after = memory_check(args.memory_frames)
        leaked = {k: after[k] - before[k] for k in after if after[k] != before[k]}
        print(f"memory: {args.memory_frames} frames of the many-objects scene grew the process by "
              f"{growth:.2f} MB (target < 1 MB: {'met' if growth < 1.0 else 'NOT MET'}); live GL objects "
              f"{sum(before.values())} before, {sum(after.values())} after "
              f"({'none left behind' if not leaked else f'LEFT BEHIND: {leaked}'})")
    print(f"load average at the end: {_load()}")


if __name__ == "__main__":
    main()
