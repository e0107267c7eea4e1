"""The batch benchmark runs and prints a row per configuration (numbers are the machine's)."""

from __future__ import annotations

import re

import pytest

from glfixed.cli import bench_render


@pytest.mark.needs("egl")
def test_bench_render_prints_its_rows(capsys):
    assert bench_render.main(["--frames", "4", "--size", "32", "--workers", "1,2",
                              "--pyrender-python", "/nonexistent/python"]) == 0
    out = capsys.readouterr().out
    for row in ("Renderer.render, no files", "color + depth", "render_all, 1 worker", "render_all, 2 workers"):
        assert re.search(re.escape(row) + r"\s+\d+\.\d", out), row
    assert re.search(r"pyrender, color \+ depth\s+did not run", out)
