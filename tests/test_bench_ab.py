"""glfixed.cli.bench_ab: the shader A/B of one bench scene runs, and refuses a replacement
that is in no source (it would time the same program twice)."""

from __future__ import annotations

import pytest

from glfixed.bench_scenes import Case
from glfixed.cli.bench_ab import compare

pytestmark = pytest.mark.needs("egl")

CASE = Case("a/b", "sphere", 2)


def test_a_control_run_times_both_sides():
    text = "void add_light(int i,"
    new_fps, old_fps, value = compare(CASE, [(text, text)], seconds=0.2, rounds=2, size=32)
    assert new_fps > 0 and old_fps > 0 and value > 0


def test_a_replacement_in_no_source_is_refused():
    with pytest.raises(SystemExit, match="not in any shader source"):
        compare(CASE, [("no such text in any shader", "x")], seconds=0.1, rounds=1, size=32)
