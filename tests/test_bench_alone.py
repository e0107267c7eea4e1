"""glfixed.cli.bench_alone: each side of a bench row in a process of its own."""

from __future__ import annotations

import pytest

from glfixed.backends import heap
from glfixed.cli.bench_alone import SIDES, main

pytestmark = pytest.mark.needs("egl", "legacy")


def test_each_side_runs_in_its_own_process_with_its_heap(capsys):
    table = main(["--only", "each frame, 1 light", "--rounds", "1", "--seconds", "0.2"])
    (results,) = table.values()
    assert set(results) == set(SIDES)
    for side, runs in results.items():
        (run,) = runs
        assert run["fps"] > 0 and run["main_us"] > 0 and run["faults"] >= 0
        # only glfixed's own process fixes the thresholds (on glibc): Mesa's makes no glfixed context
        assert run["heap_kept"] == (side == "glfixed" and heap.available()), side
    out = capsys.readouterr().out
    assert "gluSphere 64x64 each frame, 1 light" in out and "glibc defaults" in out
