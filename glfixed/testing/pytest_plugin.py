"""pytest plugin: the ``image_compare`` fixture and the ``--glfixed-diff-dir`` option.

Registered through the ``pytest11`` entry point (and ``tests/conftest.py``).
Use it in a test::

    def test_sphere(image_compare):
        image_compare(expected, actual)                  # same rasterizer: 1 LSB
        image_compare(reference, gpu, name="vs-cpu", atol=3,
                      max_fraction=0.002, mask_edges=True)  # different rasterizers

A failing comparison writes ``expected.png``, ``actual.png`` and ``diff.png``
to ``<diff dir>/<test name>[-<name>]/`` and names that folder in the error.
The diff dir is ``--glfixed-diff-dir`` or ``<pytest basetemp>/glfixed-diffs``.
The tolerance rules and their reasons are in :mod:`glfixed.testing.images`.

This module is imported by every pytest run in an environment where glfixed
is installed, so it imports nothing heavy until the fixture is used.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

DIFF_DIR_OPTION = "--glfixed-diff-dir"


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("glfixed")
    group.addoption(
        DIFF_DIR_OPTION,
        action="store",
        default=None,
        metavar="DIR",
        help="where failing glfixed image comparisons write expected/actual/diff PNGs "
        "(default: <basetemp>/glfixed-diffs)",
    )


@pytest.fixture(scope="session")
def glfixed_diff_dir(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The folder failing image comparisons write to."""
    option = request.config.getoption(DIFF_DIR_OPTION)
    return Path(option) if option else tmp_path_factory.getbasetemp() / "glfixed-diffs"


@pytest.fixture
def image_compare(request: pytest.FixtureRequest, glfixed_diff_dir: Path) -> Callable[..., Any]:
    """``image_compare(expected, actual, *, name=None, **kw)``: assert_images_close
    with the test's name and the diff dir; returns the ImageDiff when it passes.

    ``kw`` are :func:`glfixed.testing.assert_images_close`'s (atol,
    max_fraction, max_abs, mask_edges, edge_width, coverage, mask).  Calls
    without a ``name`` after the first in one test are numbered.
    """
    from glfixed.testing import assert_images_close

    calls = 0

    def compare(expected: Any, actual: Any, *, name: str | None = None, **kw: Any) -> Any:
        nonlocal calls
        calls += 1
        label = request.node.name
        if name:
            label = f"{label}-{name}"
        elif calls > 1:
            label = f"{label}-{calls}"
        return assert_images_close(expected, actual, name=label, diff_dir=glfixed_diff_dir, **kw)

    return compare
