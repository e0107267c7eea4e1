"""Boundary edges and stipple restarts of assembled primitives (the frame's
``edge_flags`` and ``stipple_restart``, see :mod:`glfixed.frame`).

They follow the triangles :func:`glfixed.tracker.assembly.assemble` makes, with
quads split along b-d (``quads_bd``), as a draw whose polygons are not all
filled assembles them:

* GL_TRIANGLES (a, b, c): every edge is the polygon's own; the edge starting at
  a vertex is a boundary edge when that vertex's edge flag is true.
* GL_QUADS (a, b, c, d) -> (a, b, d) + (b, c, d): the diagonal b-d is no edge.
* GL_POLYGON (p0 .. pn-1) -> (p_k, p_k+1, p0): only p_k -> p_k+1, and the first
  and last triangles' edges to and from p0, are the polygon's.
* Strips and fans: GL ignores edge flags there and draws every edge of every
  triangle; a quad strip's quads hide their diagonals as quads do.

Each polygon restarts the line stipple counter; so does every line segment of
GL_LINES and the first segment of a strip or loop.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_LINES,
    GL_POLYGON,
    GL_QUAD_STRIP,
    GL_QUADS,
    GL_TRIANGLE_FAN,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLES,
)


def polygon_edges(mode: int, count: int, vertex_flags: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """(edge flags per index (M * 3,), stipple restart per triangle (M,)) of ``count``
    vertices of polygon ``mode``; ``vertex_flags`` (count,) are the vertices' edge
    flags (None: all true)."""
    flags = np.ones(count, bool) if vertex_flags is None else np.asarray(vertex_flags, bool)
    if mode == GL_TRIANGLES:
        n = count // 3 * 3
        return flags[:n].copy(), np.ones(n // 3, bool)
    if mode in (GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN):
        m = max(count - 2, 0)
        return np.ones(3 * m, bool), np.ones(m, bool)
    if mode == GL_QUADS:
        q = count // 4
        f = flags[: 4 * q].reshape(q, 4)
        a, b, c, d = f[:, 0], f[:, 1], f[:, 2], f[:, 3]
        none = np.zeros(q, bool)
        # (a, b, d): a->b, b->d (diagonal), d->a;  (b, c, d): b->c, c->d, d->b (diagonal)
        edges = np.stack([a, none, d, b, c, none], axis=1).reshape(-1)
        restart = np.stack([np.ones(q, bool), none], axis=1).reshape(-1)
        return edges, restart
    if mode == GL_QUAD_STRIP:
        q = max(count - 2, 0) // 2
        one, none = np.ones(q, bool), np.zeros(q, bool)
        # (v2, v0, v3): v2->v0, v0->v3 (diagonal), v3->v2;  (v0, v1, v3): v0->v1, v1->v3, v3->v0 (diagonal)
        edges = np.stack([one, none, one, one, one, none], axis=1).reshape(-1)
        restart = np.stack([one, none], axis=1).reshape(-1)
        return edges, restart
    if mode == GL_POLYGON:
        m = max(count - 2, 0)
        if m == 0:
            return np.zeros(0, bool), np.zeros(0, bool)
        k = np.arange(m)
        edges = np.zeros((m, 3), bool)
        edges[:, 0] = flags[k + 1]  # p_k+1 -> p_k+2
        edges[-1, 1] = flags[count - 1]  # p_n-1 -> p0 closes the loop
        edges[0, 2] = flags[0]  # p0 -> p1 opens it
        restart = k == 0
        return edges.reshape(-1), restart
    raise ValueError(f"not a polygon mode: {mode:#x}")


def line_restarts(mode: int, count: int) -> np.ndarray:
    """Stipple restart per segment (M,) of ``count`` vertices of line ``mode``."""
    if mode == GL_LINES:
        return np.ones(count // 2, bool)
    if mode == GL_LINE_STRIP:
        segments = max(count - 1, 0)
    elif mode == GL_LINE_LOOP:
        segments = count if count >= 2 else 0
    else:
        raise ValueError(f"not a line mode: {mode:#x}")
    restart = np.zeros(segments, bool)
    restart[:1] = True
    return restart
