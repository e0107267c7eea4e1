"""Primitive assembly: a GL begin/end mode and a vertex count -> index lists.

Every mode becomes points, lines or triangles.  Triangles keep the winding of
the primitive they came from.  Assembled for GL_FLAT, the last vertex of every
primitive is GL's provoking vertex for it (GL 2.1 table 2.12), so flat shading
is "take the last vertex" for every backend.  Quads split along a-c when smooth
(what Mesa does for unclipped quads) and along b-d when flat, so that both
halves end on the quad's provoking vertex d; for flat quads the diagonal
changes nothing visible on planar quads.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from glfixed.constants import (
    GL_FLAT,
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_LINES,
    GL_POINTS,
    GL_POLYGON,
    GL_QUAD_STRIP,
    GL_QUADS,
    GL_TRIANGLE_FAN,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLES,
)
from glfixed.frame import LINES, POINTS, TRIANGLES

MODES = (
    GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON,
)

VERTICES_PER_PRIMITIVE = {
    GL_POINTS: POINTS,
    GL_LINES: LINES, GL_LINE_LOOP: LINES, GL_LINE_STRIP: LINES,
    GL_TRIANGLES: TRIANGLES, GL_TRIANGLE_STRIP: TRIANGLES, GL_TRIANGLE_FAN: TRIANGLES,
    GL_QUADS: TRIANGLES, GL_QUAD_STRIP: TRIANGLES, GL_POLYGON: TRIANGLES,
}


def assemble(mode: int, count: int, shade_model: int, quads_bd: bool = False) -> np.ndarray:
    """Indices (uint32) of the primitives ``count`` vertices of ``mode`` make.

    Incomplete trailing primitives are dropped, as GL does.  ``quads_bd`` splits
    quads along b-d whatever the shading (for polygons not all filled).  The array is
    shared between calls with the same arguments (immediate mode repeats them): read-only.
    """
    return _assembled(mode, count, shade_model == GL_FLAT or quads_bd)


@lru_cache(maxsize=512)
def _assembled(mode: int, count: int, quads_bd: bool) -> np.ndarray:
    out = _assemble(mode, count, quads_bd)
    out.flags.writeable = False
    return out


def _assemble(mode: int, count: int, quads_bd: bool) -> np.ndarray:
    i = np.arange(count, dtype=np.uint32)
    if mode == GL_POINTS:
        out = i
    elif mode == GL_LINES:
        out = i[: count // 2 * 2]
    elif mode == GL_LINE_STRIP:
        out = np.stack([i[:-1], i[1:]], axis=1) if count >= 2 else i[:0]
    elif mode == GL_LINE_LOOP:
        out = np.stack([i, np.roll(i, -1)], axis=1) if count >= 2 else i[:0]
    elif mode == GL_TRIANGLES:
        out = i[: count // 3 * 3]
    elif mode == GL_TRIANGLE_STRIP:
        k = np.arange(max(count - 2, 0), dtype=np.uint32)
        odd = (k & 1).astype(bool)
        out = np.stack([np.where(odd, k + 1, k), np.where(odd, k, k + 1), k + 2], axis=1)
    elif mode == GL_TRIANGLE_FAN:
        k = np.arange(1, max(count - 1, 1), dtype=np.uint32)
        out = np.stack([np.zeros_like(k), k, k + 1], axis=1)
    elif mode == GL_POLYGON:
        # provoking vertex of a polygon is its first: rotate it to the end
        k = np.arange(1, max(count - 1, 1), dtype=np.uint32)
        out = np.stack([k, k + 1, np.zeros_like(k)], axis=1)
    elif mode == GL_QUADS:
        q = np.arange(count // 4, dtype=np.uint32) * 4
        a, b, c, d = q, q + 1, q + 2, q + 3
        if quads_bd:  # both halves end on d: GL_FLAT's provoking vertex
            out = np.stack([a, b, d, b, c, d], axis=1)
        else:
            out = np.stack([a, b, c, a, c, d], axis=1)
    elif mode == GL_QUAD_STRIP:
        # quad k is the polygon (v0, v1, v3, v2) with provoking vertex v3;
        # split along v0-v3 as Mesa's draw module does, v3 last in both halves
        q = np.arange(max(count - 2, 0) // 2, dtype=np.uint32) * 2
        v0, v1, v2, v3 = q, q + 1, q + 2, q + 3
        out = np.stack([v2, v0, v3, v0, v1, v3], axis=1)
    else:
        raise ValueError(f"not a primitive mode: {mode:#x}")
    return np.ascontiguousarray(out, dtype=np.uint32).reshape(-1)
