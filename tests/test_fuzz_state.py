"""The differential state fuzzer's CI budget (tests/fuzz): glfixed against Mesa's fixed function.

Both runs go to a subprocess (``python -m fuzz``): PyOpenGL's error checking must be
off there from the start, and a crash in either GL is then a failure with a
message instead of the end of the test session.

* the regression corpus: every mismatch the fuzzer has found, shrunk, with what
  must now happen (agreement, or the documented rule that explains it);
* a fixed-seed search of :data:`SEQUENCES` random sequences (``make fuzz`` runs
  an open-ended one); a mismatch prints the shrunk sequence as a program.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: the CI budget: at least 2,000 sequences (GLFIXED_FUZZ_SEQUENCES overrides it)
SEQUENCES = int(os.environ.get("GLFIXED_FUZZ_SEQUENCES", "2000"))
SEED = int(os.environ.get("GLFIXED_FUZZ_SEED", "20261215"))

pytestmark = pytest.mark.needs("egl", "legacy")


def _fuzz(*args: str, tmp_path: Path, timeout: int) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(ROOT / "tests"))
    return subprocess.run([sys.executable, "-m", "fuzz", *args, "--out", str(tmp_path)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=timeout)


def _report(result: subprocess.CompletedProcess) -> str:
    crashed = result.returncode < 0 or result.returncode > 1
    head = f"the fuzzer {'crashed (status %d)' % result.returncode if crashed else 'found a mismatch'}"
    return f"{head}:\n{result.stdout[-12000:]}\n{result.stderr[-4000:]}"


def test_regression_corpus(tmp_path):
    result = _fuzz("--corpus", tmp_path=tmp_path, timeout=300)
    assert result.returncode == 0, _report(result)
    assert "the corpus passes" in result.stdout


def test_fixed_seed_budget(tmp_path):
    result = _fuzz("--seed", str(SEED), "--examples", str(SEQUENCES), tmp_path=tmp_path, timeout=600)
    assert result.returncode == 0, _report(result)
    line = next(line for line in result.stdout.splitlines() if line.startswith(f"seed {SEED}: ok"))
    sequences = int(line.split(": ", 2)[2].split(" sequences")[0])
    assert sequences >= SEQUENCES, line
    print(line)  # the rules that applied, by name (pytest -s shows it)
