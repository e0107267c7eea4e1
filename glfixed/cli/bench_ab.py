"""Same-run A/B of a shader change on one ``make bench`` scene.

Two glfixed sides draw the same scene in one process, timed in alternating batches as
``make bench`` times its rows (:func:`glfixed.cli.bench.alternate`): ``new`` compiles its
programs from the shaders as they are, ``old`` from the same sources with text
replacements (``--replace NEW OLD``, each NEW must occur in some source).  The ratio
new/old is the median of the per-round ratios; on a shared machine a ratio within a few
percent of 1 is noise (a control run replacing a text with itself measures it).

Run: ``python -m glfixed.cli.bench_ab sphere 8 --per-fragment --replace NEW OLD [--replace ...]``.
"""

from __future__ import annotations

import argparse
import statistics

from glfixed.backends import gpu
from glfixed.cli.bench import SIZE, GlfixedScene, alternate, ratio
from glfixed.bench_scenes import Case


def compare(case: Case, replacements: list[tuple[str, str]], seconds: float, rounds: int,
            full: bool = False, size: int = SIZE) -> tuple[float, float, float]:
    """(new fps, old fps, median new/old ratio) of ``case`` drawn with the shaders as
    they are and with ``replacements`` (new text, old text) applied to their sources."""
    new, old = GlfixedScene(case, size, size), GlfixedScene(case, size, size)
    try:
        for _ in range(3):  # compiles the new side's programs
            new.frame(full)
        original = gpu.build_source
        found: set[str] = set()

        def replaced(*args, **kwargs) -> str:
            text = original(*args, **kwargs)
            for new_text, old_text in replacements:
                if new_text in text:
                    found.add(new_text)
                    text = text.replace(new_text, old_text)
            return text

        gpu.build_source = replaced
        try:
            for _ in range(3):  # compiles the old side's programs from the replaced text
                old.frame(full)
        finally:
            gpu.build_source = original
        missing = [n for n, _ in replacements if n not in found]
        if missing:
            raise SystemExit(f"not in any shader source the scene compiles: {missing}")
        rates = alternate({"new": lambda: new.frame(full), "old": lambda: old.frame(full)}, seconds, rounds)
    finally:
        new.close()
        old.close()
    return statistics.median(rates["new"]), statistics.median(rates["old"]), ratio(rates["new"], rates["old"])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("geometry", choices=("sphere", "list", "immediate", "objects"))
    parser.add_argument("lights", type=int)
    parser.add_argument("--per-fragment", action="store_true", help="light per fragment (GL_PER_FRAGMENT_GLFIXED)")
    parser.add_argument("--full", action="store_true", help="read the whole frame back (default: one pixel)")
    parser.add_argument("--replace", nargs=2, action="append", metavar=("NEW", "OLD"), required=True,
                        help="text of the shaders as they are, and what the old side compiles instead")
    parser.add_argument("--seconds", type=float, default=8.0, help="timed seconds, both sides (default 8)")
    parser.add_argument("--rounds", type=int, default=11, help="alternating rounds (default 11)")
    args = parser.parse_args(argv)
    case = Case("a/b", args.geometry, args.lights, per_fragment=args.per_fragment)
    new_fps, old_fps, value = compare(case, [tuple(r) for r in args.replace], args.seconds, args.rounds, args.full)
    print(f"{args.geometry}, {args.lights} light(s), {'per fragment' if args.per_fragment else 'per vertex'}, "
          f"{'full' if args.full else '1x1'} readback: new {new_fps:.1f} fps, old {old_fps:.1f} fps, "
          f"new/old {value:.3f}")


if __name__ == "__main__":
    main()
