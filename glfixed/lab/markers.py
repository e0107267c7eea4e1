"""Where the lab draws a light's marker over the picture, and where a drag moves the light.

Pixels are the program's picture's (origin at the top left).  A positional light's
marker is its eye-space position projected with the frame's projection and
viewport; dragging it moves the light in the plane parallel to the screen at its
depth.  A directional light has no place: its marker sits on a circle about the
scene's centre (``centre``, eye space), at ``radius`` pixels times the direction's
x, y (a filled marker faces the viewer, a hollow one points away); dragging it turns
the direction like an arcball, on the same hemisphere.
"""

from __future__ import annotations

import math

import numpy as np


def project(point, projection: np.ndarray, viewport, height: float) -> tuple[float, float, float] | None:
    """Eye-space ``point`` -> (x, y, window z): pixels of a picture ``height`` rows
    high, origin at the top left; None behind the eye (w <= 0)."""
    clip = np.asarray(projection, np.float64) @ np.append(np.asarray(point, np.float64)[:3], 1.0)
    if clip[3] <= 1e-12:
        return None
    ndc = clip[:3] / clip[3]
    vx, vy, vw, vh = viewport
    return vx + (ndc[0] + 1.0) * vw / 2.0, height - (vy + (ndc[1] + 1.0) * vh / 2.0), (ndc[2] + 1.0) / 2.0


def unproject(x: float, y: float, depth: float, projection: np.ndarray, viewport, height: float) -> np.ndarray:
    """Picture pixel (x, y) (origin top left) at window depth ``depth`` -> eye space."""
    vx, vy, vw, vh = viewport
    ndc = np.array([2.0 * (x - vx) / vw - 1.0, 2.0 * (height - y - vy) / vh - 1.0, 2.0 * depth - 1.0, 1.0])
    eye = np.linalg.solve(np.asarray(projection, np.float64), ndc)
    return eye[:3] / eye[3]


class Markers:
    """Marker placement for one shown frame: its projection, viewport, picture height
    and scene centre (eye space)."""

    def __init__(self, projection: np.ndarray, viewport, height: int, centre: np.ndarray | None,
                 radius: float) -> None:
        self.projection = np.asarray(projection, np.float64)
        self.viewport = tuple(viewport)
        self.height = float(height)
        self.centre = np.zeros(3) if centre is None else np.asarray(centre, np.float64)
        self.radius = float(radius)

    def _project(self, point) -> tuple[float, float, float] | None:
        return project(point, self.projection, self.viewport, self.height)

    def centre_pixel(self) -> tuple[float, float]:
        p = self._project(self.centre)
        if p is None:
            return self.height / 2.0, self.height / 2.0
        return p[0], p[1]

    def place(self, position) -> tuple[float, float, bool] | None:
        """(x, y, facing the viewer) of the marker of a light at ``position`` (eye space, w)."""
        x, y, z, w = (float(v) for v in position)
        if w == 0.0:
            d = np.array([x, y, z])
            n = float(np.linalg.norm(d))
            if n == 0.0:
                return None
            d /= n
            cx, cy = self.centre_pixel()
            return cx + self.radius * d[0], cy - self.radius * d[1], d[2] >= 0.0
        p = self._project(np.array([x, y, z]) / w)
        return None if p is None else (p[0], p[1], True)

    def drag(self, position, x: float, y: float) -> tuple[float, float, float, float]:
        """The light position (eye space) whose marker is at picture pixel (x, y), for a
        light now at ``position``: same depth (positional) or hemisphere (directional)."""
        px, py, pz, w = (float(v) for v in position)
        if w == 0.0:
            cx, cy = self.centre_pixel()
            u, v = (x - cx) / self.radius, (cy - y) / self.radius
            r2 = u * u + v * v
            if r2 >= 1.0:
                r = math.sqrt(r2)
                return u / r, v / r, 0.0, 0.0
            z = math.sqrt(1.0 - r2)
            return u, v, z if pz >= 0.0 else -z, 0.0
        eye = np.array([px, py, pz]) / w
        p = self._project(eye)
        if p is None:
            return px, py, pz, w
        moved = unproject(x, y, p[2], self.projection, self.viewport, self.height)
        return float(moved[0]), float(moved[1]), float(moved[2]), 1.0
