"""NURBS geometry for the GLU NURBS renderer: knot vectors cut into Bezier pieces, and
trimming loops in the parameter plane.

A B-spline of order k (degree p = k - 1) over knots t_0 .. t_{n+p} is cut into Bezier
pieces by inserting knots (Boehm's rule) until every distinct knot of the valid range
[t_p, t_n] has multiplicity p: the p + 1 control points of span [t_i, t_{i+1}] are then
its Bezier points, for rational (homogeneous) points too.
"""

from __future__ import annotations

import numpy as np


def validate(knots: np.ndarray, count: int, order: int) -> int:
    """0 if ``knots`` fit ``count`` control points of ``order``, else libGLU's NURBS error
    number (1 order unsupported, 2 too few knots, 3 empty range, 4 decreasing knots,
    5 a multiplicity above the order)."""
    if order < 1 or order > 24:
        return 1
    if len(knots) < 2 * order or len(knots) != count + order:
        return 2
    if np.any(np.diff(knots) < 0):
        return 4
    if knots[order - 1] >= knots[count]:
        return 3
    _, runs = np.unique(knots, return_counts=True)
    if runs.max() > order:
        return 5
    return 0


def insert_knot(knots: np.ndarray, points: np.ndarray, order: int, u: float) -> tuple[np.ndarray, np.ndarray]:
    """One insertion of ``u`` (Boehm): one more control point, along axis 0."""
    p = order - 1
    k = int(np.searchsorted(knots, u, side="right") - 1)
    k = min(max(k, p), len(points) - 1)
    new = np.empty((len(points) + 1,) + points.shape[1:], np.float64)
    new[: k - p + 1] = points[: k - p + 1]
    for i in range(k - p + 1, k + 1):
        denom = knots[i + p] - knots[i]
        a = 0.0 if denom == 0 else (u - knots[i]) / denom
        new[i] = (1.0 - a) * points[i - 1] + a * points[i]
    new[k + 1:] = points[k:]
    return np.insert(knots, k + 1, u), new


def refine(knots, points, order: int, breaks) -> tuple[np.ndarray, np.ndarray]:
    """Insert knots so that each value of ``breaks`` (inside or at the ends of the valid
    range) has multiplicity order - 1."""
    knots = np.asarray(knots, np.float64)
    points = np.asarray(points, np.float64)
    p = order - 1
    for u in breaks:
        while np.count_nonzero(knots == u) < p:
            knots, points = insert_knot(knots, points, order, float(u))
    return knots, points


def breakpoints(knots: np.ndarray, count: int, order: int) -> np.ndarray:
    """The distinct knot values of the valid range [t_p, t_n]."""
    lo, hi = knots[order - 1], knots[count]
    values = np.unique(knots)
    return values[(values >= lo) & (values <= hi)]


def bezier_pieces(knots, points, order: int, breaks=None) -> list[tuple[float, float, np.ndarray]]:
    """(u0, u1, Bezier control points (order, ...)) of each span, in order, cut at
    ``breaks`` too (defaults: the curve's own breakpoints)."""
    knots = np.asarray(knots, np.float64)
    points = np.asarray(points, np.float64)
    if breaks is None:
        breaks = breakpoints(knots, len(points), order)
    knots, points = refine(knots, points, order, breaks)
    p = order - 1
    pieces = []
    for i in range(p, len(points)):
        if knots[i] < knots[i + 1]:
            pieces.append((float(knots[i]), float(knots[i + 1]), points[i - p:i + 1]))
    return pieces


def surface_patches(sknots, tknots, points, sorder: int, torder: int, sbreaks=None, tbreaks=None):
    """{(i, j): (s0, s1, t0, t1, Bezier points (sorder, torder, k))} of a NURBS surface."""
    s_pieces = bezier_pieces(sknots, points, sorder, sbreaks)
    patches = {}
    for i, (s0, s1, strip) in enumerate(s_pieces):
        rows = np.swapaxes(strip, 0, 1)  # (nt, sorder, k)
        for j, (t0, t1, patch) in enumerate(bezier_pieces(tknots, rows, torder, tbreaks)):
            patches[i, j] = (s0, s1, t0, t1, np.swapaxes(patch, 0, 1))
    return patches


def clip_to_rectangle(loop: np.ndarray, u0: float, u1: float, v0: float, v1: float) -> np.ndarray:
    """Sutherland-Hodgman: ``loop`` (n, 2) clipped to the rectangle (a concave loop comes
    out with edges along the rectangle, which cancel in winding)."""
    poly = [tuple(q) for q in loop]
    for axis, bound, keep_above in ((0, u0, True), (0, u1, False), (1, v0, True), (1, v1, False)):
        if not poly:
            break
        out = []
        for k in range(len(poly)):
            a, b = poly[k], poly[(k + 1) % len(poly)]
            ina = a[axis] >= bound if keep_above else a[axis] <= bound
            inb = b[axis] >= bound if keep_above else b[axis] <= bound
            if ina:
                out.append(a)
            if ina != inb:
                t = (bound - a[axis]) / (b[axis] - a[axis])
                q = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
                q[axis] = bound
                out.append(tuple(q))
        poly = out
    return np.array(poly, np.float64).reshape(-1, 2)


def winding_at(loops: list[np.ndarray], q) -> int:
    """Winding number of point ``q`` about the closed ``loops``."""
    w = 0
    for loop in loops:
        a, b = loop, np.roll(loop, -1, axis=0)
        up = (a[:, 1] <= q[1]) & (b[:, 1] > q[1])
        down = (b[:, 1] <= q[1]) & (a[:, 1] > q[1])
        cross = (b[:, 0] - a[:, 0]) * (q[1] - a[:, 1]) - (q[0] - a[:, 0]) * (b[:, 1] - a[:, 1])
        w += int(np.count_nonzero(up & (cross > 0))) - int(np.count_nonzero(down & (cross < 0)))
    return w


def segments_cross_open_box(a: np.ndarray, b: np.ndarray, box) -> bool:
    """Whether any segment a[i]-b[i] passes through the open box (u0, u1) x (v0, v1)."""
    u0, u1, v0, v1 = box
    eps_u, eps_v = 1e-9 * max(1.0, abs(u1 - u0)), 1e-9 * max(1.0, abs(v1 - v0))
    lo = np.array([u0 + eps_u, v0 + eps_v])
    hi = np.array([u1 - eps_u, v1 - eps_v])
    d = b - a
    t0, t1 = np.zeros(len(a)), np.ones(len(a))
    ok = np.ones(len(a), bool)
    for axis in (0, 1):
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = (lo[axis] - a[:, axis]) / d[:, axis]
            tb = (hi[axis] - a[:, axis]) / d[:, axis]
        parallel = d[:, axis] == 0.0
        ok &= ~parallel | ((a[:, axis] > lo[axis]) & (a[:, axis] < hi[axis]))
        enter = np.where(parallel, -np.inf, np.minimum(ta, tb))
        leave = np.where(parallel, np.inf, np.maximum(ta, tb))
        t0, t1 = np.maximum(t0, enter), np.minimum(t1, leave)
    return bool(np.any(ok & (t0 < t1)))
