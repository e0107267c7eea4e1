"""Contexts under stress: create/release cycles, two contexts in one thread, one context per thread.

``make stress`` (GLFIXED_STRESS=full) runs the full 1,000 cycles per backend;
``make test`` runs :data:`CYCLES` with the same memory bound.
"""

from __future__ import annotations

import ctypes
import gc
import os
import threading

import numpy as np
import pytest

import glfixed
from glfixed.gl import *  # noqa: F403
from glfixed.gl import _current
from glfixed.glu import gluNewQuadric, gluSphere

FULL = os.environ.get("GLFIXED_STRESS") == "full"
CYCLES = 1000 if FULL else 200
#: memory a backend may keep over the cycles (the issue's bound)
MAX_GROWTH = 16 * 2**20
BACKENDS = [pytest.param(b, marks=pytest.mark.needs(b)) for b in ("egl", "osmesa", "cpu")]


def rss() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def lit_textured_scene(seed: int = 0) -> None:
    """A small scene that makes programs, buffers and a texture on a GPU backend."""
    glClearColor(0.1, 0.1, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3 * seed, 1.0, 2.0, 0.0))
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 np.array([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0], np.uint8))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.2, 1.2, -1.2, 1.2, -3, 3)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(17.0 * seed, 0.3, 1.0, 0.2)
    gluSphere(gluNewQuadric(), 0.9, 12, 8)
    glDeleteTextures([texture])


def render_alone(backend: str, size: tuple[int, int], seed: int) -> np.ndarray:
    ctx = glfixed.create_context(*size, backend=backend)
    try:
        lit_textured_scene(seed)
        return ctx.image()
    finally:
        ctx.release()


# -- create / release ------------------------------------------------------------------------
def _gl_function(ctx: glfixed.Context, name: str):
    """A GL entry point of the backend's own context (None for the CPU backend)."""
    mgl = getattr(ctx.backend, "ctx", None)
    if mgl is None:
        return None
    loader = getattr(mgl, "_glfixed_loader", None)
    if loader is not None:
        address = loader.load_opengl_function(name)
    else:
        egl = ctypes.CDLL("libEGL.so.1")
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        address = egl.eglGetProcAddress(name.encode())
    return ctypes.CFUNCTYPE(ctypes.c_ubyte, ctypes.c_uint)(address)


_OBJECT_KINDS = ("glIsBuffer", "glIsTexture", "glIsFramebuffer", "glIsRenderbuffer", "glIsVertexArray",
                 "glIsProgram", "glIsShader", "glIsSampler")


def live_gl_objects(ctx: glfixed.Context, highest: int) -> dict[str, int]:
    """How many names 1..highest are live objects of each kind in the context's GL."""
    ctx.backend.ctx.__enter__()
    counts = {}
    for kind in _OBJECT_KINDS:
        is_object = _gl_function(ctx, kind)
        counts[kind] = sum(bool(is_object(n)) for n in range(1, highest + 1))
    return counts


@pytest.mark.parametrize("backend", BACKENDS)
def test_create_release_cycles_keep_memory_flat(backend):
    warmup = 20
    for i in range(CYCLES + warmup):
        ctx = glfixed.create_context(16, 16, backend=backend)
        lit_textured_scene(i % 3)
        ctx.read_color()
        ctx.release()
        assert _current.current_or_none() is None
        if i == warmup - 1:
            gc.collect()
            before = rss()
    gc.collect()
    growth = rss() - before
    assert growth < MAX_GROWTH, f"{CYCLES} cycles on {backend} kept {growth / 2**20:.1f} MB"


def _newest_names(ctx: glfixed.Context) -> int:
    """A name above every object the context's GL has made: GL names only grow, so one fresh
    object of each kind, made and freed here, is newer than all the others of its kind."""
    gl = ctx.backend.ctx
    gl.__enter__()
    program = gl.program(vertex_shader="#version 330\nin vec2 p; void main() { gl_Position = vec4(p, 0, 1); }",
                         fragment_shader="#version 330\nout vec4 c; void main() { c = vec4(1); }")
    buffer = gl.buffer(reserve=8)
    vao = gl.vertex_array(program, [(buffer, "2f", "p")])
    texture, renderbuffer = gl.texture((1, 1), 4), gl.renderbuffer((1, 1))
    framebuffer, sampler = gl.framebuffer([renderbuffer]), gl.sampler()
    made = (program, buffer, vao, texture, renderbuffer, framebuffer, sampler)
    # (a program's shaders share its name space; moderngl keeps a sampler's name private)
    highest = max(getattr(o, "glo", getattr(o, "_glo", 0)) for o in made) + 8
    for o in reversed(made):
        o.release()
    return highest


def _census(backend: str, cycles: int) -> dict[str, int]:
    for i in range(cycles):
        ctx = glfixed.create_context(16, 16, backend=backend)
        lit_textured_scene(i % 3)
        ctx.read_color()
        ctx.release()
    probe = glfixed.create_context(16, 16, backend=backend)  # the same GL context, reused
    try:
        return live_gl_objects(probe, highest=_newest_names(probe))
    finally:
        probe.release()


@pytest.mark.parametrize("backend", [pytest.param(b, marks=pytest.mark.needs(b)) for b in ("egl", "osmesa")])
def test_released_contexts_leave_no_gl_objects(backend):
    # a released glfixed context frees every GL object its backend made; the GL context
    # itself is kept for the next glfixed context of the thread (moderngl leaks released
    # ones), so what was left behind would show there: after 30 more cycles a fresh
    # context's GL holds what it held after one
    after_one = _census(backend, 1)
    after_many = _census(backend, 30)
    # a deleted program still in use lives on until another is used (GL 2.1 2.15.2): the last
    # context's last program, with its shaders
    for kind in ("glIsProgram", "glIsShader"):
        assert after_many.pop(kind) <= after_one.pop(kind) + (1 if kind == "glIsProgram" else 2), (after_one, after_many)
    assert after_many == after_one
    assert after_one["glIsFramebuffer"] >= 1 and after_one["glIsRenderbuffer"] >= 1  # the probe's own, counted


# -- several contexts ----------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_two_contexts_alternating_in_one_thread(backend):
    sizes, seeds = ((24, 20), (20, 24)), (1, 2)
    expected = [render_alone(backend, size, seed) for size, seed in zip(sizes, seeds)]
    contexts = [glfixed.create_context(*size, backend=backend) for size in sizes]
    try:
        for _ in range(4):
            for ctx, seed, want in zip(contexts, seeds, expected):
                ctx.make_current()
                ctx.reset_state()
                lit_textured_scene(seed)
                np.testing.assert_array_equal(ctx.image(), want)
    finally:
        for ctx in contexts:
            ctx.release()
    assert _current.current_or_none() is None


@pytest.mark.parametrize("backend", BACKENDS)
def test_one_context_per_thread_four_threads_at_once(backend):
    seeds = (0, 1, 2, 3)
    expected = {seed: render_alone(backend, (20, 20), seed) for seed in seeds}
    start = threading.Barrier(len(seeds))
    results: dict[int, list[np.ndarray]] = {}
    errors: list[BaseException] = []

    def worker(seed: int) -> None:
        try:
            ctx = glfixed.create_context(20, 20, backend=backend)  # current in this thread only
            start.wait()
            images = []
            for _ in range(5):
                ctx.reset_state()
                lit_textured_scene(seed)
                images.append(ctx.image())
            ctx.release()
            results[seed] = images
        except BaseException as error:  # noqa: BLE001 - reported below
            errors.append(error)

    threads = [threading.Thread(target=worker, args=(s,)) for s in seeds]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert not errors, errors
    for seed in seeds:
        for image in results[seed]:
            np.testing.assert_array_equal(image, expected[seed])


def test_the_current_context_is_per_thread():
    ctx = glfixed.create_context(4, 4, backend="cpu")
    seen = []
    thread = threading.Thread(target=lambda: seen.append(_current.current_or_none()))
    thread.start()
    thread.join()
    assert seen == [None] and _current.current_or_none() is ctx
    ctx.release()


def test_a_released_context_leaves_none_current():
    a = glfixed.create_context(4, 4, backend="cpu")
    b = glfixed.create_context(4, 4, backend="cpu")
    assert _current.current_or_none() is b
    a.release()  # not current: b stays
    assert _current.current_or_none() is b
    b.release()
    assert _current.current_or_none() is None
    from glfixed.errors import NoCurrentContextError

    with pytest.raises(NoCurrentContextError, match="create_context"):
        glClear(GL_COLOR_BUFFER_BIT)
