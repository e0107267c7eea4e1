"""Clipping, the viewport transform and rasterization of triangles, points and lines.

Rules (measured on Mesa 22.3.6 llvmpipe, rendering to an FBO, where window
y grows upwards):

* Window x, y are snapped to 1/256 pixel (llvmpipe's 8 subpixel bits), and
  coverage is tested at pixel centres (x + 0.5, y + 0.5) with exact edge
  functions (exact in float64 on the snapped grid).
* Fill rule: a centre exactly on an edge belongs to the triangle when the edge
  is a *left* edge or a *bottom* edge (horizontal, interior above, in GL's
  y-up window coordinates), i.e. D3D's top-left rule read in a y-down frame.
  Two triangles sharing an edge cover each centre on it exactly once.
* Points follow GL 2.1 section 3.4 as Mesa's fixed function does (measured
  through the compatibility profile): the size rounds to an integer n (halves
  down), odd squares are centred on the pixel containing the point, even ones
  on the nearest pixel corner.  (Core-profile llvmpipe draws shader points
  differently: an unrounded square with the triangle fill rule.)
* Lines (width 1): GL's diamond-exit rule: for an x-major line, each column's
  candidate is the pixel whose diamond holds the line at the column centre;
  it is drawn when the segment leaves that diamond (the exit point lies after
  the start and at or before the end).  A line exactly on a row boundary
  takes the row above for rising x-major lines and the row below otherwise.
  Measured against Mesa's fixed function on 305 random lines: 300 identical,
  5 differ by one end pixel.  Wider lines: ``round(width)`` pixels across the
  minor axis, centred on that pixel (no end caps).

A fragment list is (prim, x, y, lam): ``lam`` (F, 3) are *screen-space*
weights of the primitive's three corners (points use corner 0; lines corners
0 and 1); the caller turns them into perspective-correct weights with 1/w.
"""

from __future__ import annotations

import numpy as np

SUBPIXEL = 256.0
_CHUNK = 1 << 16  # pixels tested per vectorised pass (small enough to stay in cache)

# the six clip planes as (coefficient on x, y, z) of  w + sign * coord >= 0
_PLANES = [(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0), (2, 1.0), (2, -1.0)]


def plane_distances(clip: np.ndarray) -> np.ndarray:
    """(..., 6) signed distances of clip-space points to the six view-volume planes."""
    w = clip[..., 3]
    return np.stack([w + s * clip[..., a] for a, s in _PLANES], axis=-1)


def _distances(verts: np.ndarray, user: slice | None) -> np.ndarray:
    """The view-volume distances, then the user clip planes' (components ``user`` of the vector)."""
    d = plane_distances(verts[..., :4])
    return d if user is None else np.concatenate([d, verts[..., user]], axis=-1)


def clip_triangles(verts: np.ndarray, user: slice | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Clip triangles against the view volume in clip space, before the divide.

    Args:
        verts: (P, 3, K) corner vectors whose first four components are the clip
            position; the remaining components are attributes, interpolated
            linearly in clip space like the position.
        user: the components holding each corner's distances to the user clip
            planes (kept where >= 0), if any.

    Returns:
        (Q, 3, K) triangles and (Q,) the index of the triangle each came from,
        in input order (a clipped polygon becomes a fan).
    """
    d = _distances(verts, user)  # (P, 3, 6 + U)
    inside = (d >= 0.0).all(axis=(1, 2))
    # w = 0 with x = y = z = 0 passes every plane but cannot be divided by
    rejected = (d < 0.0).all(axis=1).any(axis=1) | (verts[:, :, 3] <= 0.0).all(axis=1)
    inside &= (verts[:, :, 3] > 0.0).all(axis=1)
    partial = np.nonzero(~inside & ~rejected)[0]
    out = [verts[inside]]
    parent = [np.nonzero(inside)[0]]
    for p in partial:
        poly = list(verts[p])
        for plane in range(d.shape[2]):
            if not poly:
                break
            dist = [_distances(v, user)[plane] for v in poly]
            new = []
            for k in range(len(poly)):
                v0, v1, d0, d1 = poly[k], poly[(k + 1) % len(poly)], dist[k], dist[(k + 1) % len(poly)]
                if d0 >= 0.0:
                    new.append(v0)
                if (d0 >= 0.0) != (d1 >= 0.0):
                    t = d0 / (d0 - d1)
                    new.append(v0 + t * (v1 - v0))
            poly = new
        if len(poly) >= 3:
            fan = np.array([[poly[0], poly[k], poly[k + 1]] for k in range(1, len(poly) - 1)])
            fan = fan[(fan[:, :, 3] > 0.0).all(axis=1)]
            out.append(fan)
            parent.append(np.full(len(fan), p))
    tris = np.concatenate(out) if out else np.zeros((0, 3, verts.shape[2]))
    par = np.concatenate(parent)
    order = np.argsort(par, kind="stable")
    return tris[order], par[order]


def clip_lines(verts: np.ndarray, user: slice | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Clip (P, 2, K) lines (first four components: clip position; ``user``: the user clip
    planes' distances); returns lines and parents."""
    d = _distances(verts, user)  # (P, 2, 6 + U)
    t0 = np.zeros(len(verts))
    t1 = np.ones(len(verts))
    keep = ~((d < 0.0).all(axis=1).any(axis=1)) & (verts[:, :, 3] > 0.0).any(axis=1)
    for k in range(d.shape[2]):
        d0, d1 = d[:, 0, k], d[:, 1, k]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = d0 / (d0 - d1)
        t0 = np.where(d0 < 0.0, np.maximum(t0, t), t0)
        t1 = np.where(d1 < 0.0, np.minimum(t1, t), t1)
    keep &= t0 < t1
    v0, v1 = verts[:, 0], verts[:, 1]
    e = v1 - v0
    out = np.stack([v0 + t0[:, None] * e, v0 + t1[:, None] * e], axis=1)
    idx = np.nonzero(keep)[0]
    return out[idx], idx


def clip_points(verts: np.ndarray, user: slice | None = None) -> np.ndarray:
    """Indices of the points inside the view volume (and the user clip planes)."""
    return np.nonzero((_distances(verts, user) >= 0.0).all(axis=1) & (verts[:, 3] > 0.0))[0]


def to_window(clip: np.ndarray, viewport: tuple[int, int, int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Perspective divide and viewport transform (depth range [0, 1]).

    Returns (window (..., 3) with x, y snapped to the subpixel grid, 1/w (...)).
    """
    vx, vy, vw, vh = viewport
    w = clip[..., 3]
    inv_w = 1.0 / w
    ndc = clip[..., :3] * inv_w[..., None]
    win = np.empty(ndc.shape)
    win[..., 0] = np.round(((ndc[..., 0] + 1.0) * 0.5 * vw + vx) * SUBPIXEL) / SUBPIXEL
    win[..., 1] = np.round(((ndc[..., 1] + 1.0) * 0.5 * vh + vy) * SUBPIXEL) / SUBPIXEL
    win[..., 2] = np.clip((ndc[..., 2] + 1.0) * 0.5, 0.0, 1.0)
    return win, inv_w


def signed_area2(win: np.ndarray) -> np.ndarray:
    """Twice the signed window-space area of (P, 3, >=2) triangles; > 0 is counter-clockwise."""
    x, y = win[:, :, 0], win[:, :, 1]
    return (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])


def _ceil_pow2(n: np.ndarray) -> np.ndarray:
    return (1 << np.ceil(np.log2(np.maximum(n, 1))).astype(np.int64)).astype(np.int64)


def rasterize_triangles(
    win: np.ndarray, width: int, height: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Pixels covered by (P, 3, >=2) window-space triangles (either winding).

    Returns (prim, x, y, lam) with lam the screen-space barycentric weights of
    the three corners.  All triangles are processed together, grouped by the
    size of their pixel bounding box, so small triangles cost no Python loop.
    """
    x = win[:, :, 0]
    y = win[:, :, 1]
    area2 = signed_area2(win)
    # make every triangle counter-clockwise by swapping corners 1 and 2
    perm = np.tile(np.array([0, 1, 2]), (len(win), 1))
    cw = area2 < 0.0
    perm[cw] = [0, 2, 1]
    rows = np.arange(len(win))[:, None]
    x, y = x[rows, perm], y[rows, perm]
    area2 = np.abs(area2)
    x0 = np.maximum(np.ceil(x.min(axis=1) - 0.5), 0).astype(np.int64)
    x1 = np.minimum(np.floor(x.max(axis=1) - 0.5), width - 1).astype(np.int64)
    y0 = np.maximum(np.ceil(y.min(axis=1) - 0.5), 0).astype(np.int64)
    y1 = np.minimum(np.floor(y.max(axis=1) - 0.5), height - 1).astype(np.int64)
    valid = (area2 > 0.0) & (x1 >= x0) & (y1 >= y0)
    bw = _ceil_pow2(x1 - x0 + 1)
    bh = _ceil_pow2(y1 - y0 + 1)

    # edge k runs from corner k+1 to corner k+2 (opposite corner k)
    ax, ay = x[:, [1, 2, 0]], y[:, [1, 2, 0]]
    bx, by = x[:, [2, 0, 1]], y[:, [2, 0, 1]]
    ex, ey = bx - ax, by - ay
    # centres exactly on an edge belong to left edges (going down) and bottom edges
    tie = (ey < 0.0) | ((ey == 0.0) & (ex > 0.0))

    out_p, out_x, out_y, out_l = [], [], [], []
    keys = bw * 65536 + bh
    for key in np.unique(keys[valid]):
        group = np.nonzero(valid & (keys == key))[0]
        gw, gh = int(key // 65536), int(key % 65536)
        per = max(1, _CHUNK // (gw * gh))
        band = gh if per > 1 else max(1, _CHUNK // gw)  # rows per pass for huge triangles
        for start, r0 in ((st, r) for st in range(0, len(group), per) for r in range(0, gh, band)):
            g = group[start : start + per]
            px = x0[g][:, None] + np.arange(gw)[None, :]  # (G, gw)
            py = y0[g][:, None] + r0 + np.arange(min(band, gh - r0))[None, :]  # (G, rows)
            cx = px + 0.5
            cy = py + 0.5
            ok = ((px <= x1[g][:, None])[:, None, :]) & ((py <= y1[g][:, None])[:, :, None])
            e = []
            for k in range(3):
                ek = ex[g, k][:, None, None] * (cy - ay[g, k][:, None])[:, :, None] - ey[g, k][:, None, None] * (
                    cx - ax[g, k][:, None]
                )[:, None, :]
                ok &= (ek > 0.0) | ((ek == 0.0) & tie[g, k][:, None, None])
                e.append(ek)
            gi, yi, xi = np.nonzero(ok)
            if len(gi) == 0:
                continue
            lam = np.stack([ek[gi, yi, xi] for ek in e], axis=1) / area2[g][gi][:, None]
            tri = g[gi]
            # undo the corner swap so lam refers to the caller's corner order
            lam_out = np.empty_like(lam)
            lam_out[np.arange(len(tri))[:, None], perm[tri]] = lam
            out_p.append(tri)
            out_x.append(px[gi, xi])
            out_y.append(py[gi, yi])
            out_l.append(lam_out)
    if not out_p:
        z = np.zeros(0, np.int64)
        return z, z, z, np.zeros((0, 3))
    return np.concatenate(out_p), np.concatenate(out_x), np.concatenate(out_y), np.concatenate(out_l)


def point_pixels(x: np.ndarray, size: float) -> tuple[np.ndarray, int]:
    """First pixel index along one axis and the side of non-antialiased points (GL 2.1 3.4).

    The size is rounded to an integer n >= 1 (Mesa rounds halves down: 2.5 -> 2,
    measured); an odd square is centred on the pixel holding the point, an even
    one on the pixel corner nearest to it.
    """
    n = max(1, int(np.ceil(size - 0.5)))
    if n % 2:
        first = np.floor(x).astype(np.int64) - (n - 1) // 2
    else:
        first = np.floor(x + 0.5).astype(np.int64) - n // 2
    return first, n


def rasterize_points(
    win: np.ndarray, size: float, width: int, height: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Non-antialiased square points at (P, >=2) window positions."""
    x0, n = point_pixels(win[:, 0], size)
    y0, _ = point_pixels(win[:, 1], size)
    off = np.arange(n)
    px = x0[:, None] + off[None, :]
    py = y0[:, None] + off[None, :]
    ok = ((px >= 0) & (px < width))[:, None, :] & ((py >= 0) & (py < height))[:, :, None]
    pi, yi, xi = np.nonzero(ok)
    lam = np.zeros((len(pi), 3))
    lam[:, 0] = 1.0
    return pi, px[pi, xi], py[pi, yi], lam


def rasterize_lines(
    win: np.ndarray, line_width: float, width: int, height: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Non-antialiased lines (P, 2, >=2) in window space; see the module docstring."""
    return rasterize_lines_with_exits(win, line_width, width, height)[:4]


def rasterize_lines_with_exits(
    win: np.ndarray, line_width: float, width: int, height: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`rasterize_lines`, plus each fragment's distance along the major axis from
    the line's start to where the line leaves the fragment's diamond (what the line
    stipple counts by)."""
    out_p, out_x, out_y, out_l, out_d = [], [], [], [], []
    lw = max(1, int(np.ceil(line_width - 0.5)))
    d = win[:, 1, :2] - win[:, 0, :2]
    x_major = np.abs(d[:, 0]) >= np.abs(d[:, 1])
    for major in (0, 1):
        minor = 1 - major
        idx = np.nonzero((x_major if major == 0 else ~x_major) & (d[:, major] != 0.0))[0]
        if len(idx) == 0:
            continue
        a_maj, b_maj = win[idx, 0, major], win[idx, 1, major]
        a_min = win[idx, 0, minor]
        slope = d[idx, minor] / d[idx, major]
        sgn = np.sign(d[idx, major])
        c0 = np.floor(np.minimum(a_maj, b_maj)).astype(np.int64) - 1
        counts = np.floor(np.maximum(a_maj, b_maj)).astype(np.int64) + 1 - c0 + 1
        rep = np.repeat(np.arange(len(idx)), counts)
        start = np.repeat(np.cumsum(counts) - counts, counts)
        col = c0[rep] + (np.arange(len(rep)) - start)
        centre = col + 0.5
        m, s_ = slope[rep], sgn[rep]
        y = a_min[rep] + (centre - a_maj[rep]) * m
        # the row whose diamond holds the line at this column; a line exactly on a
        # row boundary goes up for rising x-major lines and down otherwise (llvmpipe)
        rising = (m > 0.0) if major == 0 else np.zeros(len(rep), bool)
        row = np.where(rising, np.floor(y), np.ceil(y) - 1.0)
        # diamond exit: keep the pixel if the segment leaves its diamond, i.e. the exit
        # point (travel coordinate) lies in (start, end]
        delta = y - (row + 0.5)
        mp = s_ * m
        with np.errstate(divide="ignore", invalid="ignore"):
            u1 = np.where(mp != -1.0, (0.5 - delta) / (1.0 + mp), np.inf)
            u2 = np.where(mp != 1.0, (0.5 + delta) / (1.0 - mp), np.inf)
        exit_t = s_ * centre + np.minimum(u1, u2)
        keep = (s_ * a_maj[rep] < exit_t) & (exit_t <= s_ * b_maj[rep])
        limit_maj = width if major == 0 else height
        limit_min = height if major == 0 else width
        keep &= (col >= 0) & (col < limit_maj)
        t = np.clip((centre - a_maj[rep]) / d[idx, major][rep], 0.0, 1.0)
        travelled = exit_t - s_ * a_maj[rep]
        for k in range(lw):
            r = row.astype(np.int64) + k - (lw - 1) // 2
            ok = keep & (r >= 0) & (r < limit_min)
            lam = np.zeros((int(ok.sum()), 3))
            lam[:, 0] = 1.0 - t[ok]
            lam[:, 1] = t[ok]
            out_p.append(idx[rep[ok]])
            out_x.append(col[ok] if major == 0 else r[ok])
            out_y.append(r[ok] if major == 0 else col[ok])
            out_l.append(lam)
            out_d.append(travelled[ok])
    if not out_p:
        z = np.zeros(0, np.int64)
        return z, z, z, np.zeros((0, 3)), np.zeros(0)
    return (np.concatenate(out_p), np.concatenate(out_x), np.concatenate(out_y), np.concatenate(out_l),
            np.concatenate(out_d))
