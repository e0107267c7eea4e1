"""Bump mapping (the GL_BUMP_MAP_GLFIXED extension, Figure 7-11), per fragment.

Blinn's perturbation (1978): the surface P(s, t) displaced along its normal
by h(s, t) = bump_scale * (first channel of the height map) has the normal
P_s x P_t + h_s (N x P_t) - h_t (N x P_s); divided by |P_s x P_t|, with N the
unit (interpolated) normal:

    N' = N + o (h_s (N x P_t) - h_t (N x P_s)) / |P_s x P_t|

(o = +1 when P_s x P_t points along N, else -1), where P_s, P_t are the
eye-space tangents dP/ds, dP/dt of the triangle
(solved from its corners' eye positions and texture coordinates s/q, t/q),
and h_s, h_t are central differences of the bilinearly filtered level 0 of
the height map one texel apart (in units of s and t), using the map's wrap
modes.  For a plane z = 0 with s = x, t = y this is (-dh/dx, -dh/dy, 1).
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_LINEAR
from glfixed.frame import TextureState

from .texturing import PreparedTexture, sample


def tangents(eye: np.ndarray, st: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(P_s, P_t), each (F, 3), from (F, 3, 3) corner eye positions and (F, 3, 2) texcoords."""
    de = eye[:, 1:] - eye[:, :1]  # (F, 2, 3)
    dst = st[:, 1:] - st[:, :1]  # (F, 2, 2): rows = edges, columns = (ds, dt)
    det = dst[:, 0, 0] * dst[:, 1, 1] - dst[:, 0, 1] * dst[:, 1, 0]
    ok = np.abs(det) > 1e-20
    inv_det = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    # de = dst @ [P_s; P_t]  =>  [P_s; P_t] = inv(dst) @ de
    p_s = (dst[:, 1, 1, None] * de[:, 0] - dst[:, 0, 1, None] * de[:, 1]) * inv_det[:, None]
    p_t = (-dst[:, 1, 0, None] * de[:, 0] + dst[:, 0, 0, None] * de[:, 1]) * inv_det[:, None]
    return p_s, p_t


def perturb(
    normal: np.ndarray, p_s: np.ndarray, p_t: np.ndarray, s: np.ndarray, t: np.ndarray,
    height_map: TextureState, scale: float, levels: list[np.ndarray] | None = None,
) -> np.ndarray:
    """Perturbed (not normalised) normals, (F, 3), of unit ``normal``."""
    pt = PreparedTexture(_linear(height_map), levels)
    h, w = pt.levels[0].shape[:2]
    mag = np.full(len(s), -1.0)  # level 0, LINEAR

    def height(ss: np.ndarray, tt: np.ndarray) -> np.ndarray:
        return scale * sample(pt, ss, tt, mag)[:, 0]

    h_s = (height(s + 1.0 / w, t) - height(s - 1.0 / w, t)) * (w / 2.0)
    h_t = (height(s, t + 1.0 / h) - height(s, t - 1.0 / h)) * (h / 2.0)
    geometric = np.cross(p_s, p_t)
    area = np.linalg.norm(geometric, axis=1, keepdims=True)
    orient = np.where(np.sum(geometric * normal, axis=1, keepdims=True) < 0.0, -1.0, 1.0)
    d = (h_s[:, None] * np.cross(normal, p_t) - h_t[:, None] * np.cross(normal, p_s)) * orient
    # no texture-coordinate change across the triangle: no tangent frame, no bump
    return normal + np.where(area > 0.0, d / np.where(area > 0.0, area, 1.0), 0.0)


def _linear(tex: TextureState) -> TextureState:
    from dataclasses import replace

    return replace(tex, mag_filter=GL_LINEAR, min_filter=GL_LINEAR)
