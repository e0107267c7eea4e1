"""Reading the values GL commands pass: colours that GL clamps."""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_INVALID_ENUM, GL_INVALID_VALUE
from glfixed.errors import GLError


def clamp01(value) -> float:
    """A GLclampf: clamped to [0, 1], NaN to 0 (what Mesa stores; GL leaves NaN unspecified)."""
    v = float(value)
    return 0.0 if v != v else min(max(v, 0.0), 1.0)


def clamped_color(values, scalar: bool, what: str) -> tuple[float, float, float, float]:
    """An RGBA parameter GL clamps to [0, 1] (texture border/env colours, the fog colour).

    ``scalar``: the value came through a single-value form (glTexEnvf ...),
    which a colour parameter does not accept.
    """
    if scalar:
        raise GLError(GL_INVALID_ENUM, f"{what} needs the vector form (fv/iv)")
    flat = np.asarray(values, dtype=np.float64).reshape(-1)
    if flat.size < 4:
        raise GLError(GL_INVALID_VALUE, f"{what} needs 4 values")
    return tuple(float(v) for v in np.clip(np.nan_to_num(flat[:4]), 0.0, 1.0))
