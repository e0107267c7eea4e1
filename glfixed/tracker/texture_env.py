"""One texture unit's environment: glTexEnv's validation and storage (GL 2.1 section 3.8.13,
table 6.21), GL 1.4's unit level-of-detail bias, and the snapshot of GL_COMBINE's state.

glTexEnv takes two targets: GL_TEXTURE_ENV (the mode, the constant colour, the combiner's
functions, sources, operands and scales) and GL_TEXTURE_FILTER_CONTROL (GL_TEXTURE_LOD_BIAS,
any value; the sum with the object's bias is clamped when it is used).
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import CombineState
from glfixed.tracker import defaults
from glfixed.tracker.texture_images import enum_value
from glfixed.tracker.values import clamped_color

SOURCE_PNAMES = (GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB, GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA)
RGB_OPERAND_PNAMES = (GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB)
ALPHA_OPERAND_PNAMES = (GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA)
#: which values each enum-valued GL_TEXTURE_ENV parameter takes
_ENUM_VALUES: dict[int, tuple[int, ...]] = {
    GL_TEXTURE_ENV_MODE: defaults.TEXTURE_ENV_MODES,
    GL_COMBINE_RGB: defaults.COMBINE_RGB_FUNCTIONS,
    GL_COMBINE_ALPHA: defaults.COMBINE_ALPHA_FUNCTIONS,
    **{p: defaults.COMBINE_SOURCES for p in SOURCE_PNAMES},
    **{p: defaults.COMBINE_RGB_OPERANDS for p in RGB_OPERAND_PNAMES},
    **{p: defaults.COMBINE_ALPHA_OPERANDS for p in ALPHA_OPERAND_PNAMES},
}


def _first(values, scalar: bool) -> float:
    return float(values if scalar else np.asarray(values, dtype=np.float64).reshape(-1)[0])


class TextureEnv:
    """The environment of one texture unit."""

    def __init__(self) -> None:
        self.values: dict[int, object] = dict(defaults.TEXTURE_ENV_DEFAULTS)
        #: GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS
        self.lod_bias = 0.0

    def copy(self) -> TextureEnv:
        out = TextureEnv()
        out.values, out.lod_bias = dict(self.values), self.lod_bias
        return out

    def set(self, target: int, pname: int, values, scalar: bool) -> bool:
        """glTexEnv{i,f}[v]: validate, store; True when something changed."""
        target, pname = enum_value(target), enum_value(pname)
        if target == GL_TEXTURE_FILTER_CONTROL:
            if pname != GL_TEXTURE_LOD_BIAS:
                raise GLError(GL_INVALID_ENUM, f"glTexEnv(GL_TEXTURE_FILTER_CONTROL): unknown parameter {pname:#x}")
            bias = _first(values, scalar)
            changed, self.lod_bias = bias != self.lod_bias, bias
            return changed
        if target != GL_TEXTURE_ENV:
            raise GLError(GL_INVALID_ENUM, "glTexEnv: target must be GL_TEXTURE_ENV or GL_TEXTURE_FILTER_CONTROL")
        if pname == GL_TEXTURE_ENV_COLOR:
            value: object = clamped_color(values, scalar, "GL_TEXTURE_ENV_COLOR")
        elif pname in _ENUM_VALUES:
            v = _first(values, scalar)
            value = enum_value(v)
            if value not in _ENUM_VALUES[pname]:
                raise GLError(GL_INVALID_ENUM, f"glTexEnv: {v!r} is not valid for {pname:#x}")
        elif pname in (GL_RGB_SCALE, GL_ALPHA_SCALE):
            value = _first(values, scalar)
            if value not in defaults.COMBINE_SCALES:
                raise GLError(GL_INVALID_VALUE, f"glTexEnv: scale {value!r} is not 1, 2 or 4")
        else:
            raise GLError(GL_INVALID_ENUM, f"glTexEnv: unknown parameter {pname:#x}")
        if self.values[pname] == value:
            return False
        self.values[pname] = value
        return True

    def get(self, target: int, pname: int):
        target, pname = enum_value(target), enum_value(pname)
        if target == GL_TEXTURE_FILTER_CONTROL:
            if pname != GL_TEXTURE_LOD_BIAS:
                raise GLError(GL_INVALID_ENUM, f"glGetTexEnv(GL_TEXTURE_FILTER_CONTROL): {pname:#x}")
            return self.lod_bias
        if target != GL_TEXTURE_ENV:
            raise GLError(GL_INVALID_ENUM, "glGetTexEnv: target must be GL_TEXTURE_ENV or GL_TEXTURE_FILTER_CONTROL")
        if pname not in self.values:
            raise GLError(GL_INVALID_ENUM, f"glGetTexEnv: unknown parameter {pname:#x}")
        return self.values[pname]

    @property
    def mode(self) -> int:
        return self.values[GL_TEXTURE_ENV_MODE]

    @property
    def color(self) -> tuple[float, float, float, float]:
        return self.values[GL_TEXTURE_ENV_COLOR]

    def combine(self) -> CombineState | None:
        """The combiner's state when the mode is GL_COMBINE, else None."""
        if self.mode != GL_COMBINE:
            return None
        v = self.values
        return CombineState(
            rgb=v[GL_COMBINE_RGB], alpha=v[GL_COMBINE_ALPHA],
            rgb_sources=tuple(v[p] for p in SOURCE_PNAMES[:3]), alpha_sources=tuple(v[p] for p in SOURCE_PNAMES[3:]),
            rgb_operands=tuple(v[p] for p in RGB_OPERAND_PNAMES),
            alpha_operands=tuple(v[p] for p in ALPHA_OPERAND_PNAMES),
            rgb_scale=float(v[GL_RGB_SCALE]), alpha_scale=float(v[GL_ALPHA_SCALE]),
        )
