"""``python -m glfixed.cli.bench_viewer``: the viewer's frame time with the lab's panel
closed against the plain GLUT window, in the same run.

Each case runs example 7-1 (or ``--target``) in a window of its own process (one
window per process), through the same timed loop: poll the window's events, then
one frame (the display callback, the picture shown and swapped).  Cases:

* ``plain``: the program's own GLUT window;
* ``viewer``: ``glfixed view``, lab never opened;
* ``closed``: ``glfixed view`` with the lab opened and closed again (F2 twice);
* ``open``: ``glfixed view`` with the lab's panel open (for scale).

The cases alternate for ``--rounds`` rounds; each prints the median milliseconds per
frame of its round; the table gives the median of the rounds.  It needs a display: with
no ``DISPLAY`` it starts ``Xvfb`` itself, and without one it says so and exits 0.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

CASES = {
    "plain": "plain GLUT window",
    "viewer": "glfixed view, lab never opened",
    "closed": "glfixed view, lab opened and closed (F2 twice)",
    "open": "glfixed view, lab panel open",
}
WARMUP = 10


def _example() -> Path:
    return Path(__file__).resolve().parents[2] / "examples" / "ex7_1_lit_sphere.py"


def _child(case: str, target: str, frames: int) -> None:
    """Run ``target`` in this process's window and print ``MS <median>``."""
    from glfixed import glut
    from glfixed.cli.viewer import LAB_PANEL_SPACE

    times: list[float] = []
    sizes: list[tuple[int, int]] = []

    def run(self, session) -> None:
        session.reshape(*self.size)
        session.shown()
        for i in range(WARMUP + frames):
            if i == WARMUP // 2:
                # every case widens its window by the panel's space for a frame and back (the
                # lab does when it opens and closes): window-system resizes change later frame
                # times on Xvfb (measured), so each case has the same history
                if case in ("closed", "open"):
                    self.toggle_lab()
                else:
                    w, h = self.window.size
                    self.window.size = (w + LAB_PANEL_SPACE, h)
                    self.poll()
                self.frame(session, None)
                if case == "closed":
                    self.toggle_lab()
                elif case != "open":
                    self.window.size = (w, h)
                self.poll()
            start = time.perf_counter()
            self.poll()
            self.frame(session, None)
            if i >= WARMUP:
                times.append(time.perf_counter() - start)
                sizes.append(tuple(self.window.size))
            if session.stopping:
                break

    glut.WindowHost.run = run  # the viewer's host inherits it: one loop for every case
    if case == "plain":
        import runpy

        sys.argv = [target]
        runpy.run_path(target, run_name="__main__")
    else:
        from glfixed.cli.viewer import view

        view(target)
    if len(set(sizes)) != 1 or (case != "open" and sizes[0] != sizes[-1]):
        raise SystemExit(f"bench_viewer {case}: the window changed size while timed: {sorted(set(sizes))}")
    print(f"MS {1000 * statistics.median(times):.4f} SIZE {sizes[0][0]}x{sizes[0][1]}", flush=True)


def _start_xvfb() -> tuple[subprocess.Popen | None, str | None]:
    if shutil.which("Xvfb") is None:
        return None, None
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read, "rb") as pipe:
        number = pipe.readline().strip()
    return (server, f":{int(number)}") if number else (server, None)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--target", default=str(_example()), help="a GLUT program (default: example 7-1)")
    parser.add_argument("--frames", type=int, default=200, help="timed frames per case and round (default 200)")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of alternating cases (default 3)")
    parser.add_argument("--child", choices=list(CASES), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        _child(args.child, args.target, args.frames)
        return 0
    env = {k: v for k, v in os.environ.items() if not k.startswith("GLFIXED_")}
    server = None
    if not env.get("DISPLAY"):
        server, display = _start_xvfb()
        if display is None:
            print("viewer frame time: skipped (no DISPLAY and no Xvfb: apt-get install xvfb)")
            return 0
        env["DISPLAY"] = display
    try:
        results: dict[str, list[float]] = {case: [] for case in CASES}
        for _ in range(args.rounds):
            for case in CASES:
                done = subprocess.run([sys.executable, "-m", "glfixed.cli.bench_viewer", "--child", case,
                                       "--target", args.target, "--frames", str(args.frames)],
                                      env=env, capture_output=True, text=True, timeout=600)
                line = next((l for l in done.stdout.splitlines() if l.startswith("MS ")), None)
                if line is None:
                    print(f"{case}: failed\n{done.stderr}", file=sys.stderr)
                    return 1
                results[case].append(float(line.split()[1]))
    finally:
        if server is not None:
            server.terminate()
            server.wait()
    print(f"viewer frame time, {Path(args.target).name}: median ms per frame over {args.frames} frames, "
          f"{args.rounds} alternating rounds")
    plain = statistics.median(results["plain"])
    for case, label in CASES.items():
        ms = statistics.median(results[case])
        print(f"{label:48s} {ms:8.3f} ms   x{ms / plain:5.2f}   rounds: "
              + " ".join(f"{v:.3f}" for v in results[case]), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
