"""Vertices repeated bit for bit in a cached mesh, uploaded once.

GL 1.x shapes repeat their vertices: each of gluSphere's quad strips sends the
row of vertices its neighbour sent before, as the textbook's createSphere and
GLUT's solids do, and a display list keeps them so.  Assembled into indexed
triangles, every repeat is another index, so a vertex the vertex stage shades
again (a vertex cache finds only the same index).  A vertex is a function of
its attributes alone (no shader reads gl_VertexID), so two rows of equal bytes
give equal results: one row serves both, and the picture cannot change.

Only cached meshes are shared (the search costs more than one frame saves) and
only up to :data:`MAX_SHARED` vertices (the sort is O(n log n) and a mesh read
from a file is shared already).
"""

from __future__ import annotations

import numpy as np

#: meshes with more vertices are uploaded as they come
MAX_SHARED = 1 << 16


def share(data: np.ndarray, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """(rows, indices, row of each vertex) for the interleaved vertices ``data`` (n, width)
    and their ``indices``: each distinct row once, in the order of its first vertex,
    the indices into those rows, and each original vertex's row (None, with ``data``
    and ``indices`` unchanged, where no row repeats or the mesh is too large)."""
    n = len(data)
    if n < 2 or n > MAX_SHARED:
        return data, indices, None
    data = np.ascontiguousarray(data)
    as_bytes = data.view(np.dtype((np.void, data.shape[1] * data.itemsize))).reshape(n)
    _, first, inverse = np.unique(as_bytes, return_index=True, return_inverse=True)
    if len(first) == n:
        return data, indices, None
    order = np.argsort(first)  # distinct rows in the order their first vertex came
    rank = np.empty(len(order), dtype=np.uint32)
    rank[order] = np.arange(len(order), dtype=np.uint32)
    rows = rank[inverse.reshape(n)]
    return data[first[order]], rows[indices], rows
