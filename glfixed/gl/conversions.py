"""How integer queries (glGetIntegerv, glGet*iv) convert GL's floating-point state (GL 2.1 section 6.1.2).

Two rules, each checked against Mesa by the state fuzzer (tests/fuzz):

* Colours, normals and the depth clear value map linearly, 1.0 to the largest
  integer and -1.0 to the smallest.  GL leaves the rounding open and the result
  undefined outside [-1, 1]; glfixed does what Mesa does: the single-precision
  value times 2^31 - 1, truncated towards zero, and the smallest integer when
  that does not fit.
* Everything else is rounded to the nearest integer (halves away from zero,
  as Mesa rounds them), and saturates at the integer range, as 6.1.2 says.
  Mesa truncates instead in glGetLightiv and glGetTexGeniv; glfixed rounds there
  too, as their reference pages say (README, "Known limits").
"""

from __future__ import annotations

import numpy as np

_INT_MAX = 2**31 - 1
_INT_MIN = -(2**31)


def mapped_to_int(values, single_precision: bool = True) -> np.ndarray:
    """Colour-like values in [-1, 1] as integers over the whole GLint range (Mesa's FLOAT_TO_INT)."""
    v = np.asarray(values, dtype=np.float64)
    if single_precision:
        v = v.astype(np.float32).astype(np.float64)
    with np.errstate(invalid="ignore"):
        scaled = np.trunc(v * float(_INT_MAX))
        fits = (scaled <= _INT_MAX) & (scaled >= _INT_MIN)  # False for NaN too
    return np.where(fits, scaled, _INT_MIN).astype(np.int64)


def rounded_to_int(values) -> np.ndarray:
    """Values as the nearest integers, halves away from zero, saturated at the GLint range (NaN: 0)."""
    v = np.asarray(values, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        nearest = np.copysign(np.floor(np.abs(v) + 0.5), v)
        nearest = np.where(np.isnan(nearest), 0.0, nearest)
    return np.clip(nearest, _INT_MIN, _INT_MAX).astype(np.int64)
