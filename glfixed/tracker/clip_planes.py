"""User clip planes (GL 2.1 section 2.12): kept in eye space, like light positions.

glClipPlane multiplies the plane (p1, p2, p3, p4) by the inverse of the
modelview matrix current at the call: (p1', p2', p3', p4') = (p1, p2, p3, p4) M^-1.
A point with eye coordinates x_e is inside when (p1', p2', p3', p4') . x_e >= 0.
Later matrix changes do not move the plane.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_CLIP_PLANE0, GL_INVALID_ENUM
from glfixed.errors import GLError
from glfixed.tracker import defaults

Plane = tuple[float, float, float, float]


class ClipPlanes:
    """The eye-space planes of GL_CLIP_PLANE0 .. GL_CLIP_PLANE0 + MAX_CLIP_PLANES - 1."""

    def __init__(self) -> None:
        self.planes: list[Plane] = [defaults.CLIP_PLANE_DEFAULT] * defaults.MAX_CLIP_PLANES

    @staticmethod
    def index(plane: int) -> int:
        """The plane's number, or GL_INVALID_ENUM."""
        i = int(plane) - GL_CLIP_PLANE0
        if not 0 <= i < defaults.MAX_CLIP_PLANES:
            raise GLError(GL_INVALID_ENUM, f"not a clip plane: {int(plane):#x}")
        return i

    def set(self, plane: int, equation, modelview: np.ndarray) -> None:
        """glClipPlane: store ``equation`` times the inverse of ``modelview``."""
        i = self.index(plane)
        p = np.asarray(equation, np.float64).reshape(-1)
        if p.size < 4:
            raise ValueError(f"glClipPlane takes the 4 coefficients (a, b, c, d) of a x + b y + c z + d w >= 0, not {p.size}")
        m = np.asarray(modelview, np.float64)
        try:
            inverse = np.linalg.inv(m)
        except np.linalg.LinAlgError:
            inverse = np.linalg.pinv(m)
        # row vector p times M^-1 (M maps object to eye space as column vectors)
        self.planes[i] = tuple(float(v) for v in p[:4] @ inverse)

    def get(self, plane: int) -> Plane:
        return self.planes[self.index(plane)]

    def enabled(self, is_enabled) -> tuple[Plane, ...]:
        """The planes whose GL_CLIP_PLANEi is enabled, in index order."""
        return tuple(p for i, p in enumerate(self.planes) if is_enabled(GL_CLIP_PLANE0 + i))
