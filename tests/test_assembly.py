"""Primitive assembly: every mode's primitives, winding kept, provoking vertex last."""

from __future__ import annotations

import numpy as np
import pytest

from glfixed.constants import *  # noqa: F403
from glfixed.tracker.assembly import assemble


def tris(mode, n, shade=GL_SMOOTH):
    return assemble(mode, n, shade).reshape(-1, 3).tolist()


def test_points_and_lines():
    assert assemble(GL_POINTS, 3, GL_SMOOTH).tolist() == [0, 1, 2]
    assert assemble(GL_LINES, 5, GL_SMOOTH).reshape(-1, 2).tolist() == [[0, 1], [2, 3]]
    assert assemble(GL_LINE_STRIP, 3, GL_SMOOTH).reshape(-1, 2).tolist() == [[0, 1], [1, 2]]
    assert assemble(GL_LINE_LOOP, 3, GL_SMOOTH).reshape(-1, 2).tolist() == [[0, 1], [1, 2], [2, 0]]
    assert assemble(GL_LINE_STRIP, 1, GL_SMOOTH).size == 0


def test_triangles_drop_incomplete():
    assert tris(GL_TRIANGLES, 7) == [[0, 1, 2], [3, 4, 5]]


def test_strip_keeps_winding_and_ends_on_provoking_vertex():
    # GL 2.1 section 2.6.1: odd triangles swap their first two vertices; vertex i+2 provokes
    assert tris(GL_TRIANGLE_STRIP, 5) == [[0, 1, 2], [2, 1, 3], [2, 3, 4]]


def test_fan():
    assert tris(GL_TRIANGLE_FAN, 5) == [[0, 1, 2], [0, 2, 3], [0, 3, 4]]


def test_polygon_provoking_vertex_is_the_first():
    assert tris(GL_POLYGON, 5) == [[1, 2, 0], [2, 3, 0], [3, 4, 0]]


def test_quads_split_a_c_smooth_and_b_d_flat():
    assert tris(GL_QUADS, 9) == [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]
    assert tris(GL_QUADS, 4, GL_FLAT) == [[0, 1, 3], [1, 2, 3]]


def test_quad_strip_ends_on_vertex_2i_plus_2():
    # quad k is (2k, 2k+1, 2k+3, 2k+2); GL's provoking vertex is 2k+3 (0-based)
    assert tris(GL_QUAD_STRIP, 6) == [[2, 0, 3], [0, 1, 3], [4, 2, 5], [2, 3, 5]]


def _signed_area(points, tri):
    (ax, ay), (bx, by), (cx, cy) = (points[i] for i in tri)
    return float((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))


@pytest.mark.parametrize("mode", [GL_TRIANGLE_STRIP, GL_QUAD_STRIP, GL_QUADS, GL_POLYGON, GL_TRIANGLE_FAN])
@pytest.mark.parametrize("shade", [GL_SMOOTH, GL_FLAT])
def test_counter_clockwise_input_stays_counter_clockwise(mode, shade):
    if mode in (GL_TRIANGLE_STRIP, GL_QUAD_STRIP):  # zig-zag along x: top, bottom, top, bottom...
        points = [(i // 2, 1 - i % 2) for i in range(8)]
    else:  # a convex ring, counter-clockwise
        angles = np.linspace(0, 2 * np.pi, 9)[:-1] if mode != GL_QUADS else np.linspace(0, 2 * np.pi, 5)[:-1]
        points = [(np.cos(a), np.sin(a)) for a in angles]
    for tri in tris(mode, len(points), shade):
        assert _signed_area(points, tri) > 0
