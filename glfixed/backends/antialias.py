"""Antialiased lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) as Mesa 22.3.6 draws them.

llvmpipe has no antialiased rasterization of its own: its draw module turns each smooth
line and point into a quad of two triangles with one extra attribute, and the fragment
shader turns that attribute into a coverage factor that multiplies the fragment's alpha
(``src/gallium/auxiliary/draw/draw_pipe_aaline.c``, ``draw_pipe_aapoint.c`` and their
NIR lowering).  This module builds the same quads, in float32 window coordinates, for the
GPU backend's primitive stage; the fragment stage (shaders/fixed.glsl, ``AA_LINE`` and
``AA_POINT``) evaluates the coverage.  Measured on Mesa (tests/test_smooth_primitives.py):

* a line of window length L (float32 sqrt of dx^2 + dy^2) becomes the rectangle reaching
  0.5 beyond each end and h = 1 (width <= 1) or width / 2 + 0.5 to each side; the
  attribute is (x, h, z, L / 2 + 0.5) with x the signed distance across (-h .. h) and z
  along (from the middle), and coverage = sat(h - |x|) * sat(L/2 + 0.5 - |z|), the second
  factor scaled by L / (L/2 + 0.5) for lines shorter than a pixel (as measured);
  the quad's first two corners carry the line's first vertex, the others its second;
* a point of size s becomes the square of half-side r = 1 (s <= 2) or s / 2 around it, the
  attribute (u, v, k, 1) with u, v from -1 to 1 across it and k = (1 - 1/r)^2; fragments with
  d = u^2 + v^2 > 1 are discarded and alpha is multiplied by (1 - d) / (1 - k) where d <= k,
  by 1 elsewhere (Mesa 22.3.6's lowering selects the two the other way round from its
  comment, so the disc's edge is hard and its inside brighter where alpha < 1).

Blending is the application's: with it off the quad's pixels take the colour with alpha
scaled.  Stippled smooth lines are stippled first, each kept piece then becomes a quad.
"""

from __future__ import annotations

import numpy as np

#: the columns of a primitive-pipeline row (see primitive_pipeline.py)
_WIN = slice(4, 8)


def line_half_width(width: float) -> np.float32:
    """The quad's half width (Mesa: 1 up to width 1, else width / 2 + 0.5)."""
    w = np.float32(width)
    return np.float32(1.0) if w <= 1.0 else np.float32(np.float32(0.5) * w + np.float32(0.5))


def point_radius(size: float) -> np.float32:
    """The quad's half side (Mesa: 1 up to size 2, else size / 2)."""
    s = np.float32(size)
    return np.float32(1.0) if s <= 2.0 else np.float32(np.float32(0.5) * s)


def aaline_triangles(lines: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    """(S, 2, C) window-space line rows -> (6 * S', C) triangle rows and (6 * S', 4) their
    coverage attribute, for the S' lines of non-zero length (Mesa draws zero-length ones
    from NaN positions; they are left out)."""
    lines = lines.astype(np.float32)
    f = np.float32
    p0, p1 = lines[:, 0, _WIN], lines[:, 1, _WIN]
    dx = (p1[:, 0] - p0[:, 0]).astype(f)
    dy = (p1[:, 1] - p0[:, 1]).astype(f)
    length = np.sqrt((dx * dx + dy * dy).astype(f)).astype(f)
    keep = length > 0
    lines, dx, dy, length = lines[keep], dx[keep], dy[keep], length[keep]
    c, s = (dx / length).astype(f), (dy / length).astype(f)
    half_length = (f(0.5) * length + f(0.5)).astype(f)
    tw, tl = line_half_width(width), f(0.5)
    # corner k: (end, along sign, across sign) -- 0, 1 at the first vertex, 2, 3 at the second
    corners = [(0, -1, 1), (0, -1, -1), (1, 1, 1), (1, 1, -1)]
    verts, coords = [], []
    for end, a, b in corners:
        v = lines[:, end].copy()
        ta, tb = f(a) * tl, f(b) * tw
        v[:, 4] = (v[:, 4] + ((ta * c).astype(f) - (tb * s).astype(f)).astype(f)).astype(f)
        v[:, 5] = (v[:, 5] + ((ta * s).astype(f) + (tb * c).astype(f)).astype(f)).astype(f)
        verts.append(v)
        coord = np.empty((len(v), 4), f)
        coord[:, 0] = -f(b) * tw
        coord[:, 1] = tw
        coord[:, 2] = f(a) * half_length
        coord[:, 3] = half_length
        coords.append(coord)
    order = [2, 1, 0, 3, 1, 2]  # Mesa's two triangles (v2, v1, v0), (v3, v1, v2)
    tri = np.stack([verts[k] for k in order], axis=1).reshape(-1, lines.shape[2])
    aa = np.stack([coords[k] for k in order], axis=1).reshape(-1, 4)
    return tri, aa


def aapoint_triangles(points: np.ndarray, size: float) -> tuple[np.ndarray, np.ndarray]:
    """(P, C) window-space point rows -> (6 * P, C) triangle rows and (6 * P, 4) their
    coverage attribute (u, v, k, 1)."""
    f = np.float32
    points = points.astype(f)
    r = point_radius(size)
    inv = f(f(1.0) / r)
    k = f(f(f(1.0) - f(f(2.0) * inv)) + f(inv * inv))
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    verts, coords = [], []
    for u, v in corners:
        p = points.copy()
        p[:, 4] = (p[:, 4] + f(u) * r).astype(f)
        p[:, 5] = (p[:, 5] + f(v) * r).astype(f)
        verts.append(p)
        coords.append(np.tile(np.array([u, v, k, 1.0], f), (len(p), 1)))
    order = [0, 1, 2, 0, 2, 3]
    tri = np.stack([verts[i] for i in order], axis=1).reshape(-1, points.shape[1])
    aa = np.stack([coords[i] for i in order], axis=1).reshape(-1, 4)
    return tri, aa
