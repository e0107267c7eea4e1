"""Planar polygon geometry for the GLU tessellator and NURBS trimming: contours with
winding rules -> the boundary of the region they enclose -> triangles.

Pure numpy and Python, in the plane (the tessellator projects first).  The steps:

1. Vertices at the same point become one; contour edges are split where they cross
   (a new vertex, reported with the four vertices and weights libGLU's combine
   callback gets) or where a vertex lies on them.
2. Every piece of edge gets the winding number of the region on each side: a ray from
   its midpoint along its right normal counts the signed crossings of all the others
   (upward +1, the half-open rule at vertices), the left side differs by the edge's
   own net multiplicity.
3. A winding rule marks each side inside or out; the pieces with inside on one side
   only are the boundary, directed with the inside on their left, and traced into
   loops (turning as far left as possible where loops touch).
4. Loops of positive area are outlines, of negative area holes, each hole inside the
   smallest outline that contains it; each outline with its holes is cut into
   triangles by ear clipping, holes joined to the outline by bridges first.  Only
   the vertices of step 1 are used (no others are invented), so a region of n
   vertices and h holes gives n + 2h - 2 triangles, all counter-clockwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from glfixed.constants import (
    GLU_TESS_WINDING_ABS_GEQ_TWO,
    GLU_TESS_WINDING_NEGATIVE,
    GLU_TESS_WINDING_NONZERO,
    GLU_TESS_WINDING_ODD,
    GLU_TESS_WINDING_POSITIVE,
)

_CHUNK = 256


def inside(winding: np.ndarray, rule: int) -> np.ndarray:
    """Whether a region of winding number ``winding`` is inside under ``rule``."""
    w = np.asarray(winding)
    if rule == GLU_TESS_WINDING_ODD:
        return (w % 2) != 0
    if rule == GLU_TESS_WINDING_NONZERO:
        return w != 0
    if rule == GLU_TESS_WINDING_POSITIVE:
        return w > 0
    if rule == GLU_TESS_WINDING_NEGATIVE:
        return w < 0
    if rule == GLU_TESS_WINDING_ABS_GEQ_TWO:
        return np.abs(w) >= 2
    raise ValueError(f"unknown winding rule {rule}")


@dataclass
class Intersection:
    """A vertex made where two edges cross: the ids of the two edges' end vertices
    (org, dst of one, then of the other) and libGLU's weights for them (each pair sums
    to 1/2, by L1 distance, as libGLU's VertexWeights computes them)."""

    vertex: int
    sources: tuple[int, int, int, int]
    weights: tuple[float, float, float, float]


@dataclass
class Region:
    """What :func:`region` found: ``points`` (n, 2) (the input's, then intersections),
    ``merged`` (input id -> the id standing for its point), ``intersections``,
    ``loops`` (vertex ids, inside on the left) and ``boundary`` (directed edges)."""

    points: np.ndarray
    merged: list[int]
    intersections: list[Intersection] = field(default_factory=list)
    loops: list[list[int]] = field(default_factory=list)
    boundary: set[tuple[int, int]] = field(default_factory=set)


def _orient(ax, ay, bx, by, cx, cy):
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def _split_edges(points: list[tuple[float, float]], edges: list[tuple[int, int]],
                 intersections: list[Intersection]) -> list[tuple[int, int]]:
    """Split ``edges`` where they cross each other or pass through a vertex; new vertices
    go to the end of ``points``.  Returns the pieces, in their edges' directions."""
    if not edges:
        return []
    e = np.array(edges, np.int64)
    p = np.array(points, np.float64)
    a, b = p[e[:, 0]], p[e[:, 1]]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    cuts: list[list[tuple[float, int]]] = [[] for _ in edges]
    # vertices lying inside edges (T-junctions, overlaps)
    for start in range(0, len(p), _CHUNK):
        q = p[start:start + _CHUNK]
        o = _orient(a[:, None, 0], a[:, None, 1], b[:, None, 0], b[:, None, 1], q[None, :, 0], q[None, :, 1])
        d = b - a
        length2 = (d * d).sum(axis=1)[:, None]
        t = ((q[None, :, 0] - a[:, None, 0]) * d[:, None, 0] + (q[None, :, 1] - a[:, None, 1]) * d[:, None, 1]) / \
            np.where(length2 == 0.0, 1.0, length2)
        on = (o == 0.0) & (t > 0.0) & (t < 1.0) & (length2 > 0.0)
        for i, j in zip(*np.nonzero(on)):
            cuts[i].append((float(t[i, j]), start + int(j)))
    # proper crossings
    for start in range(0, len(e), _CHUNK):
        sl = slice(start, start + _CHUNK)
        ea, eb = a[sl, None], b[sl, None]
        overlap = ((lo[sl, None, 0] <= hi[None, :, 0]) & (lo[None, :, 0] <= hi[sl, None, 0]) &
                   (lo[sl, None, 1] <= hi[None, :, 1]) & (lo[None, :, 1] <= hi[sl, None, 1]))
        idx = np.arange(start, min(start + _CHUNK, len(e)))[:, None]
        overlap &= np.arange(len(e))[None, :] > idx  # each pair once
        shared = (e[sl, None, 0] == e[None, :, 0]) | (e[sl, None, 0] == e[None, :, 1]) | \
                 (e[sl, None, 1] == e[None, :, 0]) | (e[sl, None, 1] == e[None, :, 1])
        overlap &= ~shared
        ii, jj = np.nonzero(overlap)
        if len(ii) == 0:
            continue
        i = ii + start
        p1, p2, p3, p4 = a[i], b[i], a[jj], b[jj]
        d1 = _orient(p3[:, 0], p3[:, 1], p4[:, 0], p4[:, 1], p1[:, 0], p1[:, 1])
        d2 = _orient(p3[:, 0], p3[:, 1], p4[:, 0], p4[:, 1], p2[:, 0], p2[:, 1])
        d3 = _orient(p1[:, 0], p1[:, 1], p2[:, 0], p2[:, 1], p3[:, 0], p3[:, 1])
        d4 = _orient(p1[:, 0], p1[:, 1], p2[:, 0], p2[:, 1], p4[:, 0], p4[:, 1])
        proper = (d1 * d2 < 0.0) & (d3 * d4 < 0.0)
        for k in np.nonzero(proper)[0]:
            ei, ej = int(i[k]), int(jj[k])
            t = float(d1[k] / (d1[k] - d2[k]))
            u = float(d3[k] / (d3[k] - d4[k]))
            x, y = p1[k] + t * (p2[k] - p1[k])
            vid = len(points)
            points.append((float(x), float(y)))
            cuts[ei].append((t, vid))
            cuts[ej].append((u, vid))
            intersections.append(Intersection(vid, (edges[ei][0], edges[ei][1], edges[ej][0], edges[ej][1]),
                                              _weights(points, edges[ei], (x, y)) + _weights(points, edges[ej], (x, y))))
    pieces = []
    for (u, v), c in zip(edges, cuts):
        chain = [u] + [vid for _, vid in sorted(c)] + [v]
        pieces.extend((chain[k], chain[k + 1]) for k in range(len(chain) - 1) if chain[k] != chain[k + 1])
    return pieces


def _weights(points, edge, at) -> tuple[float, float]:
    (ox, oy), (dx, dy) = points[edge[0]], points[edge[1]]
    t1 = abs(ox - at[0]) + abs(oy - at[1])
    t2 = abs(dx - at[0]) + abs(dy - at[1])
    total = t1 + t2
    return (0.5 * t2 / total, 0.5 * t1 / total) if total > 0 else (0.25, 0.25)


def _side_windings(p: np.ndarray, a: np.ndarray, b: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """The winding number on the right of each edge a->b (weights: net multiplicity)."""
    right = np.empty(len(a))
    pa, pb = p[a], p[b]
    for start in range(0, len(a), _CHUNK):
        sl = slice(start, start + _CHUNK)
        mid = 0.5 * (pa[sl] + pb[sl])
        direction = pb[sl] - pa[sl]
        direction = direction / np.linalg.norm(direction, axis=1, keepdims=True)
        normal = np.stack([direction[:, 1], -direction[:, 0]], axis=1)  # to the right
        rel_a, rel_b = pa[None] - mid[:, None], pb[None] - mid[:, None]
        ya = np.einsum("qnk,qk->qn", rel_a, direction)
        yb = np.einsum("qnk,qk->qn", rel_b, direction)
        xa = np.einsum("qnk,qk->qn", rel_a, normal)
        xb = np.einsum("qnk,qk->qn", rel_b, normal)
        crosses = ((ya <= 0.0) & (yb > 0.0)) | ((yb <= 0.0) & (ya > 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            x = xa + (0.0 - ya) * (xb - xa) / (yb - ya)
        crosses &= x > 0.0
        rows = np.arange(len(mid))
        crosses[rows, np.arange(start, start + len(mid))] = False  # not the edge itself
        sign = np.where(yb > ya, 1.0, -1.0) * weight[None, :]
        right[sl] = (crosses * sign).sum(axis=1)
    return np.rint(right).astype(np.int64)


def _trace_loops(p: np.ndarray, boundary: list[tuple[int, int]]) -> list[list[int]]:
    outgoing: dict[int, list[int]] = {}
    for k, (u, _) in enumerate(boundary):
        outgoing.setdefault(u, []).append(k)
    used = [False] * len(boundary)
    loops = []
    for first in range(len(boundary)):
        if used[first]:
            continue
        loop, k = [], first
        start = boundary[first][0]
        while True:
            used[k] = True
            u, v = boundary[k]
            loop.append(u)
            if v == start:
                break
            d_in = p[v] - p[u]
            best, best_turn = None, -math.inf
            for cand in outgoing.get(v, ()):
                if used[cand]:
                    continue
                d_out = p[boundary[cand][1]] - p[v]
                turn = math.atan2(d_in[0] * d_out[1] - d_in[1] * d_out[0], d_in[0] * d_out[0] + d_in[1] * d_out[1])
                if turn > best_turn:
                    best, best_turn = cand, turn
            if best is None:  # an open chain (cannot happen for closed contours); drop it
                loop = []
                break
            k = best
        if len(loop) >= 3:
            loops.append(loop)
    return loops


def loop_area(p: np.ndarray, loop: list[int]) -> float:
    q = p[loop]
    return 0.5 * float(np.sum(q[:, 0] * np.roll(q[:, 1], -1) - np.roll(q[:, 0], -1) * q[:, 1]))


def region(points, contours: list[list[int]], rule: int) -> Region:
    """The boundary of what ``contours`` (lists of indices into ``points``, (n, 2))
    enclose under winding ``rule``."""
    pts = [tuple(map(float, q)) for q in np.asarray(points, np.float64).reshape(-1, 2)]
    first_at: dict[tuple[float, float], int] = {}
    merged = [first_at.setdefault(q, i) for i, q in enumerate(pts)]
    edges = []
    for contour in contours:
        ids = [merged[i] for i in contour]
        n = len(ids)
        for k in range(n):
            u, v = ids[k], ids[(k + 1) % n]
            if u != v:
                edges.append((u, v))
    result = Region(np.zeros((0, 2)), merged)
    pieces = _split_edges(pts, edges, result.intersections)
    # a crossing that lands exactly on a vertex (or on another crossing) is that vertex
    same = {}
    alias = [same.setdefault(q, i) for i, q in enumerate(pts)]
    pieces = [(alias[u], alias[v]) for u, v in pieces if alias[u] != alias[v]]
    result.points = np.array(pts, np.float64).reshape(-1, 2)
    net: dict[tuple[int, int], int] = {}
    for u, v in pieces:
        key, w = ((u, v), 1) if u < v else ((v, u), -1)
        net[key] = net.get(key, 0) + w
    keys = [k for k, w in net.items() if w != 0]
    if not keys:
        return result
    a = np.array([k[0] for k in keys])
    b = np.array([k[1] for k in keys])
    w = np.array([net[k] for k in keys], np.float64)
    right = _side_windings(result.points, a, b, w)
    left = right + w.astype(np.int64)
    in_left, in_right = inside(left, rule), inside(right, rule)
    boundary = [(int(u), int(v)) if l else (int(v), int(u))
                for u, v, l, r in zip(a, b, in_left, in_right) if l != r]
    result.boundary = set(boundary)
    result.loops = _trace_loops(result.points, boundary)
    return result


# -- triangles ------------------------------------------------------------------------------


def _point_in_loop(p: np.ndarray, loop: list[int], q: np.ndarray) -> bool:
    poly = p[loop]
    x, y = poly[:, 0], poly[:, 1]
    x2, y2 = np.roll(x, -1), np.roll(y, -1)
    crosses = ((y <= q[1]) & (y2 > q[1])) | ((y2 <= q[1]) & (y > q[1]))
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = x + (q[1] - y) * (x2 - x) / (y2 - y)
    return bool(np.count_nonzero(crosses & (xi > q[0])) % 2)


def polygons(p: np.ndarray, loops: list[list[int]]) -> list[tuple[list[int], list[list[int]]]]:
    """Outlines (positive area) with the holes (negative area) each directly contains."""
    areas = [loop_area(p, loop) for loop in loops]
    outers = [k for k, area in enumerate(areas) if area > 0]
    result = {k: [] for k in outers}
    for k, area in enumerate(areas):
        if area >= 0:
            continue
        hole = loops[k]
        a, b = p[hole[0]], p[hole[1]]
        d = (b - a) / max(np.linalg.norm(b - a), 1e-300)
        probe = 0.5 * (a + b) + np.array([-d[1], d[0]]) * 1e-9 * max(1.0, float(np.abs(p).max()))
        containing = [o for o in outers if _point_in_loop(p, loops[o], probe)]
        if containing:
            result[min(containing, key=lambda o: areas[o])].append(hole)
    return [(loops[o], result[o]) for o in outers]


def _bridge(p: np.ndarray, outer: list[int], hole: list[int]) -> list[int]:
    """Join ``hole`` into ``outer`` by a pair of edges from the hole's rightmost vertex
    to an outer vertex it sees (Eberly's construction)."""
    hm = max(range(len(hole)), key=lambda k: (p[hole[k], 0], -p[hole[k], 1]))
    m = p[hole[hm]]
    best, best_x = None, math.inf
    n = len(outer)
    for k in range(n):
        a, b = p[outer[k]], p[outer[(k + 1) % n]]
        if (a[1] - m[1]) * (b[1] - m[1]) > 0 or a[1] == b[1] == m[1] and max(a[0], b[0]) < m[0]:
            continue
        if a[1] == b[1]:
            x = min(a[0], b[0]) if min(a[0], b[0]) >= m[0] else m[0]
        else:
            x = a[0] + (m[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
        if m[0] <= x < best_x:
            best_x, best = x, (k if a[0] >= b[0] else (k + 1) % n)
    if best is None:
        best = min(range(n), key=lambda k: float(np.sum((p[outer[k]] - m) ** 2)))
    else:
        # a reflex outer vertex inside the triangle (m, hit point, candidate) may block the view
        cand = p[outer[best]]
        hit = np.array([best_x, m[1]])
        blockers = []
        for k in range(n):
            q = p[outer[k]]
            if k == best or q[0] < m[0]:
                continue
            if _in_triangle(m, hit, cand, q):
                angle = abs(math.atan2(q[1] - m[1], q[0] - m[0]))
                blockers.append((angle, float(np.sum((q - m) ** 2)), k))
        if blockers:
            best = min(blockers)[2]
    return outer[:best + 1] + hole[hm:] + hole[:hm + 1] + outer[best:]


def _in_triangle(a, b, c, q) -> bool:
    d1 = _orient(a[0], a[1], b[0], b[1], q[0], q[1])
    d2 = _orient(b[0], b[1], c[0], c[1], q[0], q[1])
    d3 = _orient(c[0], c[1], a[0], a[1], q[0], q[1])
    neg = d1 < 0 or d2 < 0 or d3 < 0
    pos = d1 > 0 or d2 > 0 or d3 > 0
    return not (neg and pos)


def ear_clip(p: np.ndarray, outer: list[int], holes: list[list[int]]) -> list[tuple[int, int, int]]:
    """Counter-clockwise triangles of an outline (CCW) with holes (CW)."""
    poly = list(outer)
    for hole in sorted(holes, key=lambda h: -float(p[h, 0].max())):
        poly = _bridge(p, poly, hole)
    triangles: list[tuple[int, int, int]] = []
    guard = 0
    k = 0
    while len(poly) > 3 and guard < 4 * len(poly) + 8:
        n = len(poly)
        i0, i1, i2 = poly[(k - 1) % n], poly[k % n], poly[(k + 1) % n]
        a, b, c = p[i0], p[i1], p[i2]
        area = _orient(a[0], a[1], b[0], b[1], c[0], c[1])
        if area > 0.0 and not _blocked(p, poly, i0, i1, i2, a, b, c):
            triangles.append((i0, i1, i2))
            del poly[k % n]
            guard = 0
            k = (k - 1) % (n - 1)
            continue
        if guard >= 2 * n and area >= 0.0:  # only degenerate ears are left: take them too
            triangles.append((i0, i1, i2))
            del poly[k % n]
            guard = 0
            continue
        k = (k + 1) % n
        guard += 1
    if len(poly) == 3:
        triangles.append((poly[0], poly[1], poly[2]))
    return triangles


def _blocked(p: np.ndarray, poly: list[int], i0: int, i1: int, i2: int, a, b, c) -> bool:
    """Whether a vertex of ``poly`` other than the ear's (by position) lies in the ear."""
    q = p[poly]
    corner = (np.all(q == a, axis=1) | np.all(q == b, axis=1) | np.all(q == c, axis=1))
    q = q[~corner]
    if len(q) == 0:
        return False
    d1 = _orient(a[0], a[1], b[0], b[1], q[:, 0], q[:, 1])
    d2 = _orient(b[0], b[1], c[0], c[1], q[:, 0], q[:, 1])
    d3 = _orient(c[0], c[1], a[0], a[1], q[:, 0], q[:, 1])
    return bool(np.any((d1 >= 0) & (d2 >= 0) & (d3 >= 0)))


def triangulate(p: np.ndarray, loops: list[list[int]]) -> list[tuple[int, int, int]]:
    """Counter-clockwise triangles covering the region bounded by ``loops``."""
    out: list[tuple[int, int, int]] = []
    for outer, holes in polygons(p, loops):
        out.extend(ear_clip(p, outer, holes))
    return out
