"""Helpers of the rasterization-stage tests (polygon modes, offset, stipples, clip planes).

Scenes draw in a pixel-aligned orthographic view (:func:`pixel_view`: one unit per
pixel, window (0, 0) at the bottom left), so that expected pixels can be worked
out by hand: a line between pixel centres (x + 0.5, y + 0.5) covers the pixels
it crosses, a point at a pixel centre covers that pixel.
"""

from __future__ import annotations

import numpy as np
import pytest

from glfixed.gl import *  # noqa: F403

#: same rasterizer (GPU vs Mesa, both llvmpipe): 1 LSB, 0.1% of pixels over it
MESA_TOL = {"atol": 1, "max_fraction": 0.001}
#: the CPU reference's colours on the pixels both cover: 2 LSB, 0.5% over
CPU_TOL = {"atol": 2, "max_fraction": 0.005}


def pixel_view(width: int, height: int | None = None, depth: bool = False) -> None:
    """Ortho with one unit per pixel, cleared to (0, 0, 0, 0); z in [-1, 1] is visible."""
    height = width if height is None else height
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, width, 0.0, height, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if depth:
        glEnable(GL_DEPTH_TEST)


def image_of(rendered) -> np.ndarray:
    """The rendered image in GL order (row 0 at the bottom), or a skip with the reason."""
    if isinstance(rendered, str):
        pytest.skip(rendered)
    return np.flipud(rendered.image)


def lit(image: np.ndarray) -> set[tuple[int, int]]:
    """(x, y) of the pixels drawn on (alpha != 0) of a GL-order image."""
    ys, xs = np.nonzero(image[..., 3])
    return set(zip(xs.tolist(), ys.tolist()))


def line_pixels(x0: int, x1: int, y: int, bits=None) -> set[tuple[int, int]]:
    """The pixels of a horizontal line from pixel centre (x0, y) towards x1 (x1 not drawn),
    keeping pixel i (counted from x0) where ``bits(i)`` is true."""
    step = 1 if x1 >= x0 else -1
    return {(x, y) for i, x in enumerate(range(x0, x1, step)) if bits is None or bits(i)}


def stipple_bit(pattern: int, factor: int = 1, counter: int = 0):
    """bits(i): GL 2.1 section 3.4.2, bit ((counter + i) / factor) mod 16 of the pattern."""
    return lambda i: bool(pattern >> (((counter + i) // factor) & 15) & 1)


def assert_lines_close(image_compare, cpu: np.ndarray, gpu: np.ndarray, max_moved: int, name: str = "cpu-vs-gpu",
                       max_fraction: float = CPU_TOL["max_fraction"]) -> None:
    """The CPU reference against the GPU on a picture of lines and points: every line pixel
    is an edge pixel, so instead of masking edges, at most ``max_moved`` pixels may be
    covered by only one of the two, and the pixels both cover agree within 2 LSB (but for
    ``max_fraction`` of them: where several lines end on one pixel, the rasterizers' end
    rules may let a different line be drawn there last)."""
    cpu_cov, gpu_cov = cpu[..., 3] != 0, gpu[..., 3] != 0
    moved = int((cpu_cov != gpu_cov).sum())
    assert gpu_cov.any(), "nothing was drawn"
    assert moved <= max_moved, f"{moved} pixels covered by one rasterizer only (allowed {max_moved})"
    image_compare(cpu, gpu, name=name, mask=~(cpu_cov & gpu_cov), atol=CPU_TOL["atol"], max_fraction=max_fraction)
