"""The textbook's mappings against points computed by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from glfixed.texmap import revolution_map, sphere_map, sphere_point


@pytest.mark.parametrize(
    "point, st",
    [
        ((1, 0, 0), (0.0, 0.5)),  # equator, phi = 0
        ((0, 1, 0), (0.25, 0.5)),  # phi = 90 degrees
        ((-1, 0, 0), (0.5, 0.5)),  # phi = 180 degrees
        ((0, -1, 0), (0.75, 0.5)),  # y < 0 branch: s = 1 - 1/4
        ((0, 0, 1), (0.0, 0.0)),  # north pole (theta = 0)
        ((0, 0, -1), (0.0, 1.0)),  # south pole
        ((0.5, 0.5, math.sqrt(0.5)), (0.125, 0.25)),  # theta = 45, phi = 45 degrees
    ],
)
def test_sphere_map_unit_sphere(point, st):
    s, t = sphere_map(*point, 1.0)
    assert (s, t) == pytest.approx(st, abs=1e-12)


def test_sphere_map_radius_and_vectorised():
    r = 3.0
    x = np.array([0.0, -r * math.sqrt(0.5)])
    y = np.array([r, -r * math.sqrt(0.5)])
    z = np.array([0.0, 0.0])
    s, t = sphere_map(x, y, z, r)
    # (0, r, 0): phi 90 -> 0.25; (-r/sqrt2, -r/sqrt2, 0): acos(-1/sqrt2) = 135 deg -> 0.375, y < 0 -> 0.625
    np.testing.assert_allclose(s, [0.25, 0.625], atol=1e-12)
    np.testing.assert_allclose(t, [0.5, 0.5], atol=1e-12)


def test_sphere_point_inverts_sphere_map():
    s = np.array([0.1, 0.3, 0.6, 0.9])
    t = np.array([0.2, 0.5, 0.7, 0.4])
    x, y, z = sphere_point(s, t, 2.0)
    s2, t2 = sphere_map(x, y, z, 2.0)
    np.testing.assert_allclose(s2, s, atol=1e-12)
    np.testing.assert_allclose(t2, t, atol=1e-12)


def test_revolution_map():
    assert revolution_map(0.25, math.pi) == pytest.approx((0.25, 0.5))
    s, t = revolution_map(np.array([0.0, 1.0]), np.array([0.0, 2 * math.pi]))
    np.testing.assert_allclose(s, [0.0, 1.0])
    np.testing.assert_allclose(t, [0.0, 1.0])
