"""``python -m fuzz`` (from tests/; ``make fuzz`` runs it): search for glfixed/Mesa mismatches.

    python -m fuzz --seconds 600              # open-ended: batches of sequences until the time is up
    python -m fuzz --seed 7 --examples 400    # one batch, replayable: the same seed gives the same sequences
    python -m fuzz --replay seq.txt           # one sequence, written as a mismatch prints it
    python -m fuzz --corpus                   # the regression corpus: every mismatch found so far

Every batch prints its seed.  A mismatch no rule explains is shrunk by
hypothesis and printed as a runnable program (also written to ``--out``); the
exit status is then 1.  Mismatches a rule explains are counted under the
rule's name.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections import Counter
from pathlib import Path

# PyOpenGL must not read glGetError behind the fuzzer's back (fuzz.sides)
os.environ["PYOPENGL_ERROR_CHECKING"] = "0"
os.environ.setdefault("LP_NUM_THREADS", "1")  # llvmpipe: tiny framebuffers, no gain from threads

import glfixed.contexts.compat  # noqa: E402,F401 - before OpenGL.GL (PyOpenGL 3.1's platform choice)


class Mismatched(AssertionError):
    """A mismatch no rule explains; subclassed per kind and command so that shrinking keeps to one."""


_kinds: dict[tuple[str, str], type] = {}


def _mismatch_type(kind: str, name: str) -> type:
    key = (kind, name)
    if key not in _kinds:
        _kinds[key] = type(f"Mismatched_{kind}_{name}", (Mismatched,), {})
    return _kinds[key]


class Stats:
    def __init__(self) -> None:
        self.sequences = 0
        self.calls = 0
        self.rules: Counter[str] = Counter()
        self.failure = None

    def line(self) -> str:
        rules = "; ".join(f"{n} x {r}" for r, n in self.rules.most_common()) or "none"
        return f"{self.sequences} sequences, {self.calls} calls; exempt by rule: {rules}"


def search(runner, seed: int, examples: int, stats: Stats, max_items: int = 14) -> bool:
    """One hypothesis run of ``examples`` sequences from ``seed``; False if a mismatch was found."""
    from hypothesis import HealthCheck, Phase, Verbosity, given, settings
    from hypothesis import seed as hypothesis_seed

    from fuzz.sequences import sequences

    @settings(max_examples=examples, database=None, deadline=None, suppress_health_check=list(HealthCheck),
              phases=[Phase.generate, Phase.shrink], verbosity=Verbosity.quiet, report_multiple_bugs=False,
              print_blob=False)
    @hypothesis_seed(seed)
    @given(sequences(max_items))
    def one(calls):
        verdict = runner.run(calls)
        stats.sequences += 1
        stats.calls += len(verdict.steps)
        for _, rule in verdict.explained:
            stats.rules[str(rule)] += 1
        if verdict.failed:
            stats.failure = verdict
            m = verdict.mismatch
            raise _mismatch_type(m.kind, m.call.name if m.call else "image")(m.what)

    try:
        one()
    except Mismatched:
        return False
    return True


def report(verdict, seed: int, examples: int, out: Path, backend: str) -> None:
    from fuzz.snippet import render

    program = render(verdict, backend)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"mismatch_seed{seed}.py"
    path.write_text(program)
    print("\n" + "=" * 100)
    print(program)
    print("=" * 100)
    print(f"MISMATCH (shrunk): {verdict.mismatch.what}")
    print(f"written to {path}; replay the search: python -m fuzz --seed {seed} --examples {examples}")


def replay(runner, path: Path, backend: str) -> int:
    from fuzz.replay import parse
    from fuzz.snippet import render

    verdict = runner.run(parse(path.read_text()))
    for mismatch, rule in verdict.explained:
        print(f"explained by {rule}: {mismatch.what}")
    if verdict.failed:
        program = path.with_suffix(".mismatch.py")
        program.write_text(render(verdict, backend))
        print(f"MISMATCH: {verdict.mismatch.what}\nthe program that shows it: {program}")
        return 1
    print("no mismatch")
    return 0


def corpus(runner, path: Path) -> int:
    """Each line: "ok" or a rule's name, a tab, a sequence.  "ok": no mismatch a rule does not explain;
    a rule: that rule explains at least one mismatch of the sequence (and nothing stays unexplained)."""
    from fuzz import rules
    from fuzz.replay import parse

    failures = 0
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        expect, text = line.split("\t", 1)
        verdict = runner.run(parse(text))
        applied = {rule for _, rule in verdict.explained}
        problem = None
        if verdict.failed:
            problem = f"unexplained mismatch: {verdict.mismatch.what}"
        elif expect != "ok" and getattr(rules, expect) not in applied:
            problem = f"{expect} did not apply (applied: {', '.join(r.name for r in applied) or 'none'})"
        failures += problem is not None
        print(f"line {number}: {'FAIL ' + problem if problem else 'ok'} [{expect}]", flush=True)
    print(f"{failures} of the corpus failed" if failures else "the corpus passes")
    return 1 if failures else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m fuzz", description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=0.0, help="search until this much time has passed")
    parser.add_argument("--seed", type=int, default=None, help="the first batch's seed (default: from the clock)")
    parser.add_argument("--examples", type=int, default=300, help="sequences per batch")
    parser.add_argument("--backend", default="egl", help="glfixed's backend: egl or osmesa (default egl)")
    parser.add_argument("--out", type=Path, default=Path("out/fuzz"), help="where mismatch programs go")
    parser.add_argument("--replay", type=Path, help="run the one sequence written in this file")
    parser.add_argument("--corpus", nargs="?", const=Path(__file__).with_name("regressions.txt"), type=Path,
                        help="check every sequence of the regression corpus (default fuzz/regressions.txt)")
    args = parser.parse_args(argv)

    from fuzz.runner import Runner

    runner = Runner(args.backend)
    if args.replay is not None:
        return replay(runner, args.replay, args.backend)
    if args.corpus is not None:
        return corpus(runner, args.corpus)
    seed = args.seed if args.seed is not None else int(time.time()) % 1_000_000
    start = time.perf_counter()
    try:
        while True:
            stats = Stats()
            t0 = time.perf_counter()
            ok = search(runner, seed, args.examples, stats)
            print(f"seed {seed}: {'ok' if ok else 'MISMATCH'} in {time.perf_counter() - t0:.1f}s: {stats.line()}",
                  flush=True)
            if not ok:
                report(stats.failure, seed, args.examples, args.out, args.backend)
                return 1
            seed += 1
            if time.perf_counter() - start >= args.seconds:
                return 0
    finally:
        runner.close()


if __name__ == "__main__":
    sys.exit(main())
