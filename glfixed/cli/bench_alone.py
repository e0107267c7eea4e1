"""``make bench``'s rows with each side in a process of its own, as a user's program runs.

``make bench`` times the sides of a row in one process, which shares one C heap among
them: what one side allocates and frees changes the page faults of the others.  Here
every round starts one process per side, in an order that turns every round: glfixed,
glfixed with glibc's default heap thresholds (``GLFIXED_KEEP_HEAP=0``, see
:mod:`glfixed.backends.heap`) and Mesa's fixed function, each started without the heap
settings this process's environment may hold.  Each process draws
``--seconds`` of frames after a warm-up and reports frames per second, its main thread's
CPU time per frame and its page faults per frame.  Ratios are medians of the per-round
ratios, as in ``make bench``.

Run: ``python -m glfixed.cli.bench_alone [--rounds N] [--seconds S] [--only NAME] [--full]``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time

from glfixed.backends import heap
from glfixed.cli.bench import ROWS, SIZE, GlfixedScene, ratio

#: the sides and the environment each process runs with
SIDES = {"glfixed": {}, "glibc defaults": {"GLFIXED_KEEP_HEAP": "0"}, "Mesa FF": {}}


def _child(side: str, row_index: int, full: bool, seconds: float) -> None:
    """Draw one side of a row in this process and print its figures as JSON."""
    case = ROWS[row_index].case
    if side == "Mesa FF":
        from glfixed.backends.legacy_bench import MesaScene
        scene = MesaScene(case, SIZE, SIZE)
    else:
        scene = GlfixedScene(case, SIZE, SIZE)
    try:
        warm_end = time.perf_counter() + min(0.5, seconds)
        while time.perf_counter() < warm_end:
            scene.frame(full)
        faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        count, start, main = 0, time.perf_counter(), time.thread_time()
        while time.perf_counter() - start < seconds:
            scene.frame(full)
            count += 1
        elapsed = time.perf_counter() - start
        result = {"fps": count / elapsed, "main_us": (time.thread_time() - main) / count * 1e6,
                  "faults": (resource.getrusage(resource.RUSAGE_SELF).ru_minflt - faults) / count,
                  "heap_kept": heap.kept()}
    finally:
        scene.close()
    print(json.dumps(result))


def run_alone(side: str, row_index: int, full: bool = False, seconds: float = 1.0) -> dict[str, float]:
    """One side of ``ROWS[row_index]`` in a process of its own: its fps, main thread's time
    per frame (us), page faults per frame and whether glfixed kept the heap."""
    env = {**heap.without_settings(os.environ), **SIDES[side]}  # every side from glibc's defaults
    command = [sys.executable, "-m", "glfixed.cli.bench_alone", "--child", side, str(row_index),
               "--seconds", str(seconds)] + (["--full"] if full else [])
    done = subprocess.run(command, env=env, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{side} on {ROWS[row_index].case.name!r} failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> dict[str, dict[str, list[dict[str, float]]]]:
    """Print the table; return each row's results by side (one dict per process)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=5, help="processes per side and row (default 5)")
    parser.add_argument("--seconds", type=float, default=1.0, help="timed seconds per process (default 1)")
    parser.add_argument("--only", default="", help="run only the rows whose name contains this text")
    parser.add_argument("--full", action="store_true", help="read the whole frame back, not one pixel")
    parser.add_argument("--child", nargs=2, metavar=("SIDE", "ROW"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        _child(args.child[0], int(args.child[1]), args.full, args.seconds)
        return {}
    table: dict[str, dict[str, list[dict[str, float]]]] = {}
    names = list(SIDES)
    print(f"{SIZE}x{SIZE}, {'full-frame' if args.full else '1x1'} readback; one process per side and round, "
          f"{args.rounds} rounds of {args.seconds:g} s; medians.  main = main thread's CPU time per frame, "
          "faults = page faults per frame; ratio = median per-round ratio to Mesa FF")
    print(f"{'case':46s} {'side':15s} {'fps':>7s} {'main us':>8s} {'faults':>7s} {'ratio':>6s}")
    for index, row in enumerate(ROWS):
        if args.only and args.only not in row.case.name:
            continue
        results: dict[str, list[dict[str, float]]] = {name: [] for name in names}
        for r in range(args.rounds):
            order = names[r % len(names):] + names[:r % len(names)]
            for name in order:
                results[name].append(run_alone(name, index, args.full, args.seconds))
        table[row.case.name] = results
        mesa = [x["fps"] for x in results["Mesa FF"]]
        for name in names:
            fps = [x["fps"] for x in results[name]]
            value = "" if name == "Mesa FF" else f"{ratio(fps, mesa):6.2f}"
            print(f"{row.case.name if name == names[0] else '':46s} {name:15s} {statistics.median(fps):7.1f} "
                  f"{statistics.median(x['main_us'] for x in results[name]):8.0f} "
                  f"{statistics.median(x['faults'] for x in results[name]):7.1f} {value:>6s}", flush=True)
    return table


if __name__ == "__main__":
    main()
