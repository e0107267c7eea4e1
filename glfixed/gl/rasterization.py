"""Polygon offset, line and polygon stipples, and user clip planes.

glPolygonMode lives with the other raster state in :mod:`glfixed.gl.state`,
glEdgeFlag with the vertex commands in :mod:`glfixed.gl.vertices`.
"""

from __future__ import annotations

import numpy as np

from glfixed.gl._current import outside_begin_end, tracker

__all__ = [
    "glPolygonOffset", "glLineStipple", "glPolygonStipple", "glGetPolygonStipple", "glGetPolygonStippleub",
    "glClipPlane", "glGetClipPlane",
]


@outside_begin_end
def glPolygonOffset(factor: float, units: float) -> None:
    """o = factor * m + units * r, added to the depth of polygons whose mode's
    GL_POLYGON_OFFSET_FILL/LINE/POINT is enabled (r: glfixed.frame.POLYGON_OFFSET_R)."""
    tracker().set_polygon_offset(factor, units)


@outside_begin_end
def glLineStipple(factor: int, pattern: int) -> None:
    """Fragments of lines are drawn where bit (counter / factor) mod 16 of ``pattern`` is set
    (with GL_LINE_STIPPLE enabled); ``factor`` is clamped to [1, 256]."""
    tracker().set_line_stipple(factor, pattern)


def _set_stipple_rows(rows: tuple[int, ...]) -> None:
    """What a display list replays for glPolygonStipple: the pattern as it was compiled."""
    tracker().set_polygon_stipple(rows)


@outside_begin_end
def glPolygonStipple(mask) -> None:
    """The 32x32 window-aligned pattern of filled polygons (with GL_POLYGON_STIPPLE enabled):
    128 bytes (or what the GL_UNPACK_* state describes), bottom row first, each byte's most
    significant bit leftmost unless GL_UNPACK_LSB_FIRST."""
    t = tracker()
    # a display list keeps the pattern as the client memory held it at compile time
    rows = t.polygon_stipple_rows(mask)
    if not t.lists.intercept(_set_stipple_rows, (rows,)):
        _set_stipple_rows(rows)


@outside_begin_end
def glGetPolygonStipple() -> np.ndarray:
    """The pattern as 128 bytes (uint8, packed with the GL_PACK_* state), like PyOpenGL."""
    return tracker().polygon_stipple_bitmap()


glGetPolygonStippleub = glGetPolygonStipple


@outside_begin_end
def glClipPlane(plane: int, equation) -> None:
    """Points with eye coordinates x_e where (a, b, c, d) M^-1 . x_e >= 0 are kept, M being the
    modelview matrix of this call (with GL_CLIP_PLANEi enabled)."""
    tracker().set_clip_plane(plane, equation)


@outside_begin_end
def glGetClipPlane(plane: int) -> np.ndarray:
    """The plane in eye coordinates, as 4 doubles."""
    return np.array(tracker().clip_plane(plane), dtype=np.float64)
