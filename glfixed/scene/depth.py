"""Depth images: the depth buffer's window z turned back into distances in the scene's units.

glfixed's convention (the same as pyrender's and as GL's eye-plane fog distance):
the depth of a pixel is ``-z_eye`` of the surface seen through the pixel's centre,
the distance from the eye *plane* along the viewing direction (not along the ray),
in the units of the scene; ``+inf`` where nothing was drawn.

The conversion inverts the viewport and projection GL applied: for the pixel centre
(x + 0.5, y + 0.5) and window z, NDC = (2 (x + 0.5 - vx) / vw - 1, 2 (y + 0.5 - vy) / vh - 1,
2 z - 1) (the depth range is GL's default [0, 1]), eye = P^-1 (NDC, 1), and the
depth is -eye.z / eye.w.  This holds for any projection matrix, perspective or orthographic.
"""

from __future__ import annotations

import numpy as np


def eye_depth(window_z: np.ndarray, projection: np.ndarray, viewport: tuple[int, int, int, int],
              cleared: float = 1.0) -> np.ndarray:
    """(H, W) float32 depth (see the module) from a depth buffer in GL order (row 0 at
    the bottom), as it was drawn with ``projection`` (column-vector 4x4) and ``viewport``.

    Window z at or beyond ``cleared`` (the value the buffer was cleared to, which a
    GL_LESS test never writes) means nothing was drawn there: +inf.
    """
    z = np.asarray(window_z, dtype=np.float64)
    height, width = z.shape
    vx, vy, vw, vh = (float(v) for v in viewport)
    inverse = np.linalg.inv(np.asarray(projection, dtype=np.float64))
    ndc_z = 2.0 * z - 1.0
    eye_z = inverse[2, 2] * ndc_z + inverse[2, 3]
    eye_w = inverse[3, 2] * ndc_z + inverse[3, 3]
    if inverse[2, 0] or inverse[2, 1] or inverse[3, 0] or inverse[3, 1]:  # not for glFrustum/glOrtho/gluPerspective
        ndc_x = (2.0 * (np.arange(width) + 0.5 - vx) / vw - 1.0)[None, :]
        ndc_y = (2.0 * (np.arange(height) + 0.5 - vy) / vh - 1.0)[:, None]
        eye_z += inverse[2, 0] * ndc_x + inverse[2, 1] * ndc_y
        eye_w += inverse[3, 0] * ndc_x + inverse[3, 1] * ndc_y
    with np.errstate(divide="ignore", invalid="ignore"):
        depth = (-eye_z / eye_w).astype(np.float32)
    depth[z >= cleared] = np.inf
    return depth
