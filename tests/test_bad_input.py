"""Bad Python input never crashes glfixed or corrupts its state (tests/bad_input.py drives it).

The sweep runs in a subprocess per backend, so that a segfault would fail the test
with the call that caused it instead of ending the session; the unit tests below
pin the rules it found.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import glfixed
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluNewQuadric, gluQuadricNormals, gluSphere

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("backend", [pytest.param(b, marks=pytest.mark.needs(b)) for b in ("egl", "osmesa", "cpu")])
def test_every_public_function_takes_bad_input(backend, tmp_path):
    log = tmp_path / "calls.log"
    args = [sys.executable, str(ROOT / "tests" / "bad_input.py"), "--backend", backend, "--log", str(log)]
    if os.environ.get("GLFIXED_STRESS") == "full":
        args.append("--full")
    result = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        last = log.read_text().splitlines()[-1:] if log.exists() else ["(no call logged)"]
        pytest.fail(f"the bad-input driver died (status {result.returncode}) during: {last[0]}\n{result.stderr[-3000:]}")
    report = json.loads(result.stdout.strip().splitlines()[-1])
    assert report["calls"] > (30_000 if os.environ.get("GLFIXED_STRESS") == "full" else 10_000), report
    assert report["violations"] == [], "\n".join(report["violations"][:50])
    assert report["memory_errors"] == [], report["memory_errors"]  # absurd sizes are refused before allocating


@pytest.fixture
def ctx():
    context = glfixed.create_context(8, 8, backend="cpu")
    yield context
    context.release()


def test_absurd_sizes_are_gl_out_of_memory_before_allocating(ctx):
    # GL 2.1 2.5: GL_OUT_OF_MEMORY; glfixed refuses a command that needs more than 1 GiB
    assert glReadPixels(0, 0, 100_000, 100_000, GL_RGBA, GL_UNSIGNED_BYTE) is None
    assert glGetError() == GL_OUT_OF_MEMORY
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    assert glGetError() == GL_OUT_OF_MEMORY
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0
    assert glGenTextures(2**31) is None and glGetError() == GL_OUT_OF_MEMORY
    assert glGenLists(2**31) is None and glGetError() == GL_OUT_OF_MEMORY
    glDeleteLists(1, 2**31)  # walks the lists there are, not the range
    glDrawArrays(GL_POINTS, 0, 2**31)
    assert glGetError() == GL_OUT_OF_MEMORY
    with pytest.raises(ValueError, match="GL_MAX_VIEWPORT_DIMS"):
        glfixed.create_context(100_000, 100_000, backend="cpu")


def test_wrong_python_types_are_type_errors(ctx):
    with pytest.raises(TypeError, match="gluNewQuadric"):
        gluSphere(None, 1.0, 8, 8)
    with pytest.raises(TypeError, match="gluNewQuadric"):
        gluQuadricNormals("quadric", 0)
    gluSphere(gluNewQuadric(), 1.0, 4, 4)
    with pytest.raises(TypeError, match="Primitive"):
        glfixed.Mesh.from_shape("sphere")
    with glfixed.Renderer(4, 4, backend="cpu") as renderer, pytest.raises(TypeError, match="Scene"):
        renderer.render(None)


def test_no_current_context_names_the_fix():
    from glfixed.errors import NoCurrentContextError
    from glfixed.gl import _current

    previous = _current.current_or_none()
    _current.make_current(None)
    try:
        with pytest.raises(NoCurrentContextError, match="create_context"):
            glEnable(GL_LIGHTING)
        with pytest.raises(NoCurrentContextError, match="create_context"):
            glGetError()
    finally:
        _current.make_current(previous)


def test_a_released_context_leaves_none_current():
    from glfixed.gl import _current

    context = glfixed.create_context(4, 4, backend="cpu")
    assert _current.current_or_none() is context
    context.release()
    assert _current.current_or_none() is None


def test_non_contiguous_and_odd_dtypes_are_read_by_value(ctx):
    # a strided view and a float64 array are client data like any other (converted, not reinterpreted)
    positions = np.zeros((3, 8), np.float64)[:, ::2]
    glVertexPointer(4, GL_DOUBLE, 0, np.ascontiguousarray(positions))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, np.arange(8, dtype=np.float32)[::2] / 8)
    assert glGetError() == GL_NO_ERROR
    assert list(glGetLightfv(GL_LIGHT0, GL_DIFFUSE)) == [0.0, 0.25, 0.5, 0.75]


def test_what_the_full_sweep_found(ctx):
    # make stress's every-argument sweep: a bad second value left the first one stored, and
    # absurd buffer sizes were allocated before anything was checked
    glLineStipple(3, 0x00FF)
    with pytest.raises(ValueError):
        glLineStipple(5, "pattern")
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 3 and glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0x00FF
    assert glSelectBuffer(2**31) is None and glGetError() == GL_OUT_OF_MEMORY
    assert glFeedbackBuffer(2**31, GL_3D) is None and glGetError() == GL_OUT_OF_MEMORY
    from glfixed.glu import gluCheckExtension

    with pytest.raises(TypeError):
        gluCheckExtension(2**31, 2**31)
