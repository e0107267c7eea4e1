"""Contexts with chosen framebuffers (depth, stencil, alpha, samples, double buffering)
for the per-fragment and framebuffer tests, and drawing a scene function on them."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

import glfixed
import oracles

#: GPU vs Mesa's fixed function (both llvmpipe): 1 LSB, at most 0.1% of pixels over
MESA_TOL = {"atol": 1, "max_fraction": 0.001}
#: GPU vs the CPU reference: 2 LSB away from edges, at most 0.5% of compared pixels over
CPU_TOL = {"atol": 2, "max_fraction": 0.005}
BACKENDS = ("egl", "cpu", "legacy")


class ConfigPool:
    """Contexts made on first use and kept for the module, by backend, size and buffers."""

    def __init__(self) -> None:
        self._contexts: dict[tuple, glfixed.Context] = {}

    def get(self, backend: str, size: int | tuple[int, int], **buffers) -> glfixed.Context:
        w, h = (size, size) if isinstance(size, int) else size
        key = (backend, w, h, tuple(sorted(buffers.items())))
        if key not in self._contexts:
            oracles.need(backend)
            self._contexts[key] = glfixed.create_context(w, h, backend=backend, **buffers)
        return self._contexts[key]

    def release(self) -> None:
        for ctx in self._contexts.values():
            ctx.release()
        self._contexts.clear()


@pytest.fixture(scope="module")
def pool():
    contexts = ConfigPool()
    yield contexts
    contexts.release()


def draw(ctx: glfixed.Context, scene: Callable[[], None]) -> glfixed.Context:
    """Run ``scene`` on ``ctx`` from GL's initial state; the commands are flushed."""
    ctx.make_current()
    ctx.reset_state()
    scene()
    ctx.flush()
    return ctx


def rgba8(color) -> np.ndarray:
    """A [0, 1] colour as GL stores it in 8 bits."""
    return np.floor(np.clip(np.asarray(color, np.float64), 0.0, 1.0) * 255.0 + 0.5).astype(np.int64)
