"""The start of a lit test frame: the benchmark's camera and lights
(:mod:`glfixed.bench_scenes`) on a square framebuffer, cleared."""

from __future__ import annotations

import glfixed
from glfixed.bench_scenes import frustum, lights_setup
from glfixed.gl import (
    GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST, glClear, glClearColor, glEnable, glViewport,
)


def begin_lit_frame(size: int, lights: int, clear_color: tuple[float, float, float, float]) -> None:
    """Viewport, depth test, a clear to ``clear_color``, the benchmark's frustum and
    ``lights`` directional lights with its shiny material."""
    glViewport(0, 0, size, size)
    glEnable(GL_DEPTH_TEST)
    glClearColor(*clear_color)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    frustum(glfixed.gl, size, size)
    lights_setup(glfixed.gl, lights)
