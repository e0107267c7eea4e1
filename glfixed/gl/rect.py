"""glRect{s,i,f,d}[v] (GL 2.1 section 2.10): a rectangle in the z = 0 plane.

``glRect(x1, y1, x2, y2)`` is exactly ``glBegin(GL_POLYGON)``, ``glVertex2(x1, y1)``,
``glVertex2(x2, y1)``, ``glVertex2(x2, y2)``, ``glVertex2(x1, y2)``, ``glEnd()``: the
current colour, normal and texture coordinates apply, and it is lit, textured, culled
(counter-clockwise when x1 < x2 and y1 < y2) and drawn like any polygon.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_POLYGON
from glfixed.gl._current import outside_begin_end, tracker


def _rect(x1, y1, x2, y2) -> None:
    t = tracker()
    x1, y1, x2, y2 = float(x1), float(y1), float(x2), float(y2)
    t.begin(GL_POLYGON)
    for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
        t.vertices.vertex(x, y, 0.0, 1.0)
    t.end()


def _command(name: str, vector: bool):
    def rect(*args) -> None:
        if vector:
            corners = [tuple(np.asarray(v).reshape(-1)) if isinstance(v, np.ndarray) else tuple(v) for v in args]
            if len(corners) != 2 or any(len(c) < 2 for c in corners):
                raise TypeError(f"{name} takes two corners, (x1, y1) and (x2, y2)")
            (x1, y1), (x2, y2) = corners[0][:2], corners[1][:2]
        else:
            x1, y1, x2, y2 = args
        _rect(x1, y1, x2, y2)

    rect.__name__ = rect.__qualname__ = name
    rect.__doc__ = ("Draw the rectangle with corners v1 = (x1, y1) and v2 = (x2, y2) at z = 0." if vector
                    else "Draw the rectangle with corners (x1, y1) and (x2, y2) at z = 0.")
    return outside_begin_end(rect)


_exports = {f"glRect{s}{v}": _command(f"glRect{s}{v}", bool(v)) for s in ("s", "i", "f", "d") for v in ("", "v")}
globals().update(_exports)

__all__ = list(_exports)
