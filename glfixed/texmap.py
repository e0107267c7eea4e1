"""The textbook's parametric texture mappings (eqs. 7.26, 7.29, 7.30), vectorised.

* Surface of revolution (7.26): ``s = u``, ``t = v / 2 pi`` for a surface
  swept by the angle ``v`` in [0, 2 pi] along the profile parameter ``u`` in [0, 1].
* Sphere (7.29): ``s = phi / 2 pi``, ``t = theta / pi`` with ``theta`` the polar
  angle from +z and ``phi`` the azimuth from +x towards +y.  ``sphere_map``
  inverts the parametrisation from a point (x, y, z) on a sphere of radius r
  (7.30, the book's ``sphereMap``): ``theta = acos(z / r)``,
  ``s = acos(x / (r sin theta)) / 2 pi``, ``t = theta / pi``, and
  ``s = 1 - s`` when ``y < 0`` (acos only covers half the circle).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike


def _out(value: np.ndarray):
    return float(value) if value.ndim == 0 else value


def sphere_map(x: ArrayLike, y: ArrayLike, z: ArrayLike, r: ArrayLike = 1.0):
    """(s, t) in [0, 1] of points on a sphere of radius ``r`` centred at the origin (eq. 7.30).

    At the poles (sin theta = 0) ``s`` is 0; inputs are clipped to acos's domain
    so points a rounding error off the sphere still map.
    """
    x, y, z, r = (np.asarray(a, dtype=np.float64) for a in (x, y, z, r))
    theta = np.arccos(np.clip(z / r, -1.0, 1.0))
    ring = r * np.sin(theta)
    on_ring = ring > 1e-12 * np.abs(r)  # sin(pi) is 1e-16, not 0: treat both poles alike
    cos_phi = np.where(on_ring, x / np.where(on_ring, ring, 1.0), 1.0)
    s = np.arccos(np.clip(cos_phi, -1.0, 1.0)) / (2.0 * np.pi)
    s = np.where(y < 0.0, 1.0 - s, s)
    t = theta / np.pi
    return _out(s), _out(t)


def sphere_point(s: ArrayLike, t: ArrayLike, r: ArrayLike = 1.0):
    """The point (x, y, z) of a sphere of radius ``r`` at texture coordinates (s, t) (eq. 7.29 inverted)."""
    s, t, r = (np.asarray(a, dtype=np.float64) for a in (s, t, r))
    phi, theta = 2.0 * np.pi * s, np.pi * t
    return _out(r * np.sin(theta) * np.cos(phi)), _out(r * np.sin(theta) * np.sin(phi)), _out(r * np.cos(theta))


def revolution_map(u: ArrayLike, v: ArrayLike):
    """(s, t) of the surface-of-revolution point with parameters (u, v) (eq. 7.26): s = u, t = v / 2 pi."""
    u, v = np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64)
    return _out(u.copy()), _out(v / (2.0 * np.pi))
