"""Antialiased lines and points for the CPU reference (float64), from the equations.

The model (Mesa 22.3.6's, measured; see glfixed/backends/antialias.py for the GPU side):

* line from p0 to p1, length L = |p1 - p0|, unit direction u: its fragments are the pixel
  centres c inside the rectangle reaching 0.5 beyond each end and h to each side
  (h = 1 for widths up to 1, else width / 2 + 0.5), split into two triangles along the
  diagonal from the rectangle's p0-side right corner to its p1-side left corner.  With
  a = (c - p0) . u (along) and b = (c - p0) x u (across), coverage is
  clamp(h - |b|) * clamp(L/2 + 0.5 - |a - L/2|) * min(1, L / (L/2 + 0.5)), and the
  vertices' values are interpolated by t = (a + 0.5) / (L + 1) from p0 to p1.  Under
  perspective b and a - L/2 are the values (-h .. h, -(L/2 + 0.5) .. L/2 + 0.5) at the
  corners interpolated perspective-correctly over each triangle, as the GPU interpolates
  the attribute (the corners at p0 having p0's w, those at p1 p1's), so the split shows;
* stippled smooth lines are first cut into the pieces the pattern keeps, counting by
  the Euclidean length (the counter advancing by ceil(L)); each piece is a line as above;
* point at p of size s: half side r = 1 (s <= 2) or s / 2; fragments in the square of
  side 2r around p with d = |c - p|^2 / r^2 <= 1; with k = (1 - 1/r)^2 alpha is
  multiplied by (1 - d) / (1 - k) where d <= k and by 1 elsewhere.
"""

from __future__ import annotations

import numpy as np

from . import raster


def half_width(width: float) -> float:
    return 1.0 if width <= 1.0 else width / 2.0 + 0.5


def stipple_pieces(win: np.ndarray, counter: np.ndarray, factor: int, pattern: int) -> tuple[np.ndarray, ...]:
    """(S, 2, >=2) lines -> (line, t0, t1) of the runs of pixels i (0 <= i < ceil(L)) whose
    bit ((counter + i) / factor) mod 16 is set; t = i / L, the last run ending at 1."""
    lines, t0s, t1s = [], [], []
    for s in range(len(win)):
        length = float(np.hypot(*(win[s, 1, :2] - win[s, 0, :2])))
        n = int(np.ceil(np.float32(length)))
        on = [(pattern >> (((int(counter[s]) + i) // factor) & 15)) & 1 for i in range(n)]
        i = 0
        while i < n:
            if not on[i]:
                i += 1
                continue
            j = i
            while j < n and on[j]:
                j += 1
            lines.append(s)
            t0s.append(i / length)
            t1s.append(1.0 if j >= n else j / length)
            i = j
    return np.array(lines, np.int64), np.array(t0s), np.array(t1s)


def line_fragments(win: np.ndarray, width: float, fb_width: int, fb_height: int,
                   pieces: tuple[np.ndarray, ...] | None = None,
                   inv_w: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """Fragments (prim, x, y, lam, coverage) of (S, 2, >=2) window-space smooth lines, or of
    their stipple ``pieces`` (line, t0, t1); lam weighs the line's two vertices.  ``inv_w``
    (S, 2): the vertices' 1/w, by which the distance along is interpolated (perspective-
    correct between the ends of the line or dash, 1/w itself running linearly in window
    space as Mesa cuts dashes)."""
    if inv_w is None:
        inv_w = np.ones((len(win), 2))
    if pieces is None:
        line, t0, t1 = np.arange(len(win)), np.zeros(len(win)), np.ones(len(win))
    else:
        line, t0, t1 = pieces
    a0, a1 = win[line, 0, :2], win[line, 1, :2]
    p0 = a0 + t0[:, None] * (a1 - a0)
    p1 = a0 + t1[:, None] * (a1 - a0)
    d = p1 - p0
    length = np.hypot(d[:, 0], d[:, 1])
    ok = length > 0  # zero-length lines are left out
    line, t0, t1, p0, p1, d, length = line[ok], t0[ok], t1[ok], p0[ok], p1[ok], d[ok], length[ok]
    u = d / length[:, None]
    n = np.stack([-u[:, 1], u[:, 0]], axis=1)  # the left normal
    h = half_width(width)
    hl = length / 2 + 0.5
    iw0, iw1 = inv_w[line, 0], inv_w[line, 1]
    iwa, iwb = iw0 + t0 * (iw1 - iw0), iw0 + t1 * (iw1 - iw0)  # 1/w at the dash's ends
    # corners: (position, across value, along value, 1/w, at the far end)
    corners = {
        "0l": (p0 - 0.5 * u + h * n, -h, -hl, iwa, 0.0), "0r": (p0 - 0.5 * u - h * n, h, -hl, iwa, 0.0),
        "1l": (p1 + 0.5 * u + h * n, -h, hl, iwb, 1.0), "1r": (p1 + 0.5 * u - h * n, h, hl, iwb, 1.0),
    }
    split = (("1l", "0r", "0l"), ("1r", "0r", "1l"))  # the diagonal from 0r to 1l
    tris = np.stack([np.stack([corners[k][0] for k in tri], 1) for tri in split], 1).reshape(-1, 3, 2)
    tri, fx, fy, bary = raster.rasterize_triangles(tris, fb_width, fb_height)
    q, half = tri // 2, tri % 2

    def corner_values(field: int) -> np.ndarray:
        """(F, 3) the value ``field`` at each fragment's triangle's corners."""
        out = np.empty((len(q), 3))
        for which, names in enumerate(split):
            sel = half == which
            for j, name in enumerate(names):
                value = corners[name][field]
                out[sel, j] = value[q[sel]] if np.ndim(value) else value
        return out

    # the across and along values interpolated perspective-correctly over the triangle, as
    # the GPU interpolates the coverage attribute
    wb = bary * corner_values(3)
    mu = wb / wb.sum(axis=1, keepdims=True)
    across = np.einsum("fk,fk->f", mu, corner_values(1))
    middle = np.einsum("fk,fk->f", mu, corner_values(2))
    L, hlq = length[q], hl[q]
    cov = np.clip(h - np.abs(across), 0, 1) * np.clip(hlq - np.abs(middle), 0, 1) * np.minimum(1.0, L / hlq)
    # the vertices' values: each corner carries the near or the far end's; in window-space
    # weights of the line's two vertices (the shading stage applies their 1/w)
    far = np.einsum("fk,fk->f", bary, corner_values(4))
    t = t0[q] + far * (t1[q] - t0[q])
    lam = np.zeros((len(q), 3))
    lam[:, 0], lam[:, 1] = 1.0 - t, t
    return line[q], fx, fy, lam, cov


def point_fragments(win: np.ndarray, size: float, fb_width: int, fb_height: int) -> tuple[np.ndarray, ...]:
    """Fragments (prim, x, y, lam, coverage) of (P, >=2) window-space smooth points."""
    r = 1.0 if size <= 2.0 else size / 2.0
    p = win[:, :2]
    lo, hi = p - r, p + r
    sq = [lo, np.stack([hi[:, 0], lo[:, 1]], 1), hi, np.stack([lo[:, 0], hi[:, 1]], 1)]
    tris = np.stack([np.stack([sq[0], sq[1], sq[2]], 1), np.stack([sq[0], sq[2], sq[3]], 1)], 1).reshape(-1, 3, 2)
    tri, fx, fy, _ = raster.rasterize_triangles(tris, fb_width, fb_height)
    q = tri // 2
    dist = (((fx + 0.5) - p[q, 0]) ** 2 + ((fy + 0.5) - p[q, 1]) ** 2) / r ** 2
    keep = dist <= 1.0
    q, fx, fy, dist = q[keep], fx[keep], fy[keep], dist[keep]
    k = (1.0 - 1.0 / r) ** 2
    cov = np.where(dist <= k, (1.0 - dist) / (1.0 - k), 1.0)
    lam = np.zeros((len(q), 3))
    lam[:, 0] = 1.0
    return q, fx, fy, lam, cov


class CoverageLookup:
    """The coverage of each (primitive, pixel) fragment of smooth lines and points (one
    fragment per pair), for the shading stage, which sees fragments filtered and sorted."""

    def __init__(self, prim: np.ndarray, pix: np.ndarray, coverage: np.ndarray, pixels: int) -> None:
        keys = prim.astype(np.int64) * pixels + pix
        order = np.argsort(keys, kind="stable")
        self._keys, self._values, self._pixels = keys[order], coverage[order], pixels

    def __call__(self, prim: np.ndarray, pix: np.ndarray) -> np.ndarray:
        """Coverage of those fragments (1 for fragments not of a smooth primitive)."""
        if len(self._keys) == 0:
            return np.ones(len(prim))
        keys = prim.astype(np.int64) * self._pixels + pix
        at = np.minimum(np.searchsorted(self._keys, keys), len(self._keys) - 1)
        return np.where(self._keys[at] == keys, self._values[at], 1.0)
