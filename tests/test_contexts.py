"""Headless contexts: EGL (default), OSMesa, the errors when either is missing,
and a non-editable install that finds its shaders."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import textwrap
from pathlib import Path

import numpy as np
import pytest

import oracles

import glfixed
from glfixed.contexts import headless
from glfixed.errors import ContextError
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluNewQuadric, gluSphere

REPO = Path(__file__).resolve().parent.parent


def lit_sphere(ctx) -> np.ndarray:
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    gluSphere(gluNewQuadric(), 0.8, 32, 16)
    return ctx.read_color()


def test_egl_is_the_default():
    ctx = glfixed.create_context(32, 32)
    try:
        assert ctx.backend_name == "egl"
        assert b"llvmpipe" in glGetString(GL_RENDERER) or b"glfixed" in glGetString(GL_RENDERER)
    finally:
        ctx.release()


def test_osmesa_renders_the_same_image_as_egl():
    try:
        osmesa = glfixed.create_context(64, 64, backend="osmesa")
    except ContextError as error:
        oracles.unavailable("osmesa", str(error))
    try:
        from_osmesa = lit_sphere(osmesa)
    finally:
        osmesa.release()
    egl = glfixed.create_context(64, 64, backend="egl")
    try:
        from_egl = lit_sphere(egl)
    finally:
        egl.release()
    assert (from_egl[..., 0] > 0).sum() > 1000  # the sphere is there
    assert np.array_equal(from_osmesa, from_egl)


def test_missing_osmesa_names_the_package(monkeypatch):
    def no_library(name, *args, **kwargs):
        raise OSError(f"{name}: cannot open shared object file: No such file or directory")

    monkeypatch.setattr(headless.ctypes, "CDLL", no_library)
    monkeypatch.setattr(headless, "_reused", lambda platform: None)  # no context kept from earlier tests
    with pytest.raises(ContextError, match="libosmesa6"):
        glfixed.create_context(8, 8, backend="osmesa")


def test_no_platform_at_all_says_what_to_install(monkeypatch):
    def fail(*args, **kwargs):
        raise Exception("eglGetDisplay failed")

    monkeypatch.setattr(headless.moderngl, "create_context", fail)
    monkeypatch.setattr(headless.ctypes, "CDLL", lambda *a, **k: (_ for _ in ()).throw(OSError("not found")))
    monkeypatch.setattr(headless, "_reused", lambda platform: None)  # no context kept from earlier tests
    with pytest.raises(ContextError) as info:
        glfixed.create_context(8, 8)
    message = str(info.value)
    assert "libegl-mesa0" in message and "libosmesa6" in message and "backend='cpu'" in message


def test_unknown_backend_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown backend 'vulkan'"):
        glfixed.create_context(8, 8, backend="vulkan")


def test_non_editable_install_in_a_fresh_venv(tmp_path):
    """``pip install .`` into a new virtual environment: the package and its shaders
    come from that environment's site-packages, and it renders.  The dependencies
    (moderngl, numpy, ...) are borrowed from the test environment through a path
    entry; pip builds the wheel in its usual isolated build environment."""
    venv = tmp_path / "venv"
    subprocess.run([sys._base_executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    site = Path(subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               check=True, capture_output=True, text=True).stdout.strip())
    (site / "borrowed_dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    # a copy of the sources, so that pip's build/ folder does not land in the checkout
    source = tmp_path / "source"
    shutil.copytree(REPO, source, ignore=shutil.ignore_patterns(
        ".git", ".venv", "build", "out", "*.egg-info", "__pycache__", ".pytest_cache", "assets"))
    subprocess.run([python, "-m", "pip", "install", "-q", "--no-deps", str(source)],
                   check=True, cwd=tmp_path, env={**os.environ, "PIP_DISABLE_PIP_VERSION_CHECK": "1"})
    script = textwrap.dedent("""
        import glfixed
        from glfixed.gl import *
        assert "site-packages" in glfixed.__file__ and "venv" in glfixed.__file__, glfixed.__file__
        ctx = glfixed.create_context(16, 16, backend="egl")
        glColor3f(1, 0.5, 0)
        glBegin(GL_TRIANGLES); glVertex2f(-1, -1); glVertex2f(3, -1); glVertex2f(-1, 3); glEnd()
        import importlib.metadata
        import glfixed.cli.bench, glfixed.glut, glfixed.testing
        (plugin,) = [e for e in importlib.metadata.entry_points(group="pytest11") if e.name == "glfixed"]
        plugin.load()
        print(glfixed.__file__, tuple(int(c) for c in ctx.image()[8, 8]))
    """)
    out = subprocess.run([python, "-c", script], check=True, capture_output=True, text=True, cwd=tmp_path)
    assert out.stdout.strip().endswith("(255, 128, 0, 255)"), out.stdout + out.stderr
    assert (site / "glfixed" / "shaders" / "fixed.glsl").is_file()
    modules = [path.relative_to(REPO) for path in (REPO / "glfixed").rglob("*.py")]
    assert [str(module) for module in modules if not (site / module).is_file()] == []


def test_two_gpu_contexts_keep_their_own_framebuffers():
    a = glfixed.create_context(16, 16, backend="egl")
    glClearColor(1, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    b = glfixed.create_context(24, 24, backend="egl")  # now current
    glClearColor(0, 1, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    try:
        assert tuple(a.read_color()[0, 0]) == (255, 0, 0, 255)
        assert tuple(b.read_color()[0, 0]) == (0, 255, 0, 255)
        a.make_current()
        glClearColor(0, 0, 1, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        assert tuple(a.read_color()[0, 0]) == (0, 0, 255, 255)
        assert tuple(b.read_color()[0, 0]) == (0, 255, 0, 255)
    finally:
        a.release()
        b.release()


def test_released_contexts_give_their_memory_back():
    """Each headless context owns its GL context: releasing it frees it (measured:
    without that, 30 contexts of 256x256 kept about 78 MB)."""

    def rss_mb() -> float:
        return int(Path("/proc/self/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6

    glfixed.create_context(256, 256, backend="egl").release()  # first-use costs: driver, shader cache
    before = rss_mb()
    for _ in range(30):
        glfixed.create_context(256, 256, backend="egl").release()
    assert rss_mb() - before < 25


@pytest.mark.parametrize("backend", ["egl", "cpu"])
def test_a_framebuffer_without_alpha_reads_alpha_one(backend):
    """What GL does for a window opened without GLUT_ALPHA: alpha reads as 1."""
    for alpha, expected in ((True, 0), (False, 255)):
        ctx = glfixed.create_context(4, 4, backend=backend, alpha=alpha)
        try:
            glClearColor(0.2, 0.4, 0.6, 0.0)
            glClear(GL_COLOR_BUFFER_BIT)
            pixel = np.frombuffer(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
            assert tuple(pixel) == (51, 102, 153, expected)
        finally:
            ctx.release()


def test_glfinish_waits_for_the_gpu_and_glflush_only_submits(monkeypatch):
    """GL 2.1 section 5.5: glFinish blocks until every earlier command has completed;
    glFlush only submits.  On the GPU backend glFinish reaches moderngl's finish."""
    ctx = glfixed.create_context(8, 8, backend="egl")
    try:
        waits = []
        real_finish = ctx.backend.ctx.finish
        monkeypatch.setattr(ctx.backend.ctx, "finish", lambda: (waits.append(ctx.backend.stats["draws"]), real_finish()))
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_TRIANGLES); glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1); glEnd()
        glFlush()
        assert waits == [] and ctx.backend.stats["draws"] == 1
        glBegin(GL_POINTS); glVertex2f(0, 0); glEnd()
        glFinish()
        assert waits == [2], "glFinish must submit the pending draw, then wait"
        assert glGetError() == GL_NO_ERROR
    finally:
        ctx.release()
