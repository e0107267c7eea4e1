"""Fog (GL 2.1 section 3.10) and the alpha test (section 4.1.4) on float fragments."""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_EXP, GL_EXP2, GL_LINEAR
from glfixed.frame import RenderState

from .framebuffer import depth_passes


def fog_factor(state: RenderState, c: np.ndarray) -> np.ndarray:
    """f of fog coordinates ``c``, clamped to [0, 1].  LINEAR with start = end is
    undefined in GL; Mesa gives f = 0 (all fog colour), and so does this."""
    if state.fog_mode == GL_LINEAR:
        span = state.fog_end - state.fog_start
        f = np.zeros_like(c) if span == 0.0 else (state.fog_end - c) / span
    elif state.fog_mode == GL_EXP:
        f = np.exp(-state.fog_density * c)
    elif state.fog_mode == GL_EXP2:
        f = np.exp(-((state.fog_density * c) ** 2))
    else:
        raise ValueError(f"unknown fog mode {state.fog_mode:#x}")
    return np.clip(f, 0.0, 1.0)


def apply_fog(state: RenderState, c: np.ndarray, rgba: np.ndarray) -> np.ndarray:
    """C = f C_r + (1 - f) C_f on rgb; alpha is left alone."""
    f = fog_factor(state, c)[:, None]
    fog_rgb = np.clip(np.asarray(state.fog_color[:3], np.float64), 0.0, 1.0)
    out = rgba.copy()
    out[:, :3] = f * rgba[:, :3] + (1.0 - f) * fog_rgb
    return out


def alpha_test_passes(func: int, ref: float, alpha: np.ndarray) -> np.ndarray:
    """Which fragments pass: alpha and ref are both compared as 8-bit fixed-point
    values, as GL 2.1 section 4.1.4 says (the same comparisons as the depth test).
    GL leaves the rounding of halves to the implementation: ``to_unorm8`` says which."""
    a = to_unorm8(alpha)
    return depth_passes(func, a, np.full_like(a, to_unorm8(np.array([ref]))[0]))


def to_unorm8(x: np.ndarray) -> np.ndarray:
    """[0, 1] floats to 0..255 as llvmpipe converts them for the alpha test: the
    float32 product x * 255, rounded to the nearest integer, halves to even
    (measured: a reference of 0.3, 76.5 in float32, compares as 76)."""
    scaled = np.clip(np.asarray(x, np.float64), 0.0, 1.0).astype(np.float32) * np.float32(255.0)
    return np.rint(scaled).astype(np.int32)
