"""The texture units of one batch of fragments (GL 1.3 section 3.8.13): each unit samples
its texture, then the units apply in order, unit i's environment (GL 1.1's modes or
GL_COMBINE's combiner) on unit i-1's result, the primary colour for unit 0.

The combiner (GL 2.1 section 3.8.13, tables 3.20-3.21) is written from the specification:
arguments are a source (the unit's texture, another unit's, the constant colour, the
primary colour, the previous result) through an operand (the colour, its complement,
the alpha, its complement); the result is scaled by RGB_SCALE / ALPHA_SCALE and clamped.
DOT3_RGB(A) is 4 ((r0 - 1/2)(r1 - 1/2) + (g0 - 1/2)(g1 - 1/2) + (b0 - 1/2)(b1 - 1/2)).
A TEXTUREn source whose unit applies no texture reads 0 (GL leaves it undefined; Mesa
reads 0).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from glfixed.constants import (
    GL_ADD,
    GL_ADD_SIGNED,
    GL_CONSTANT,
    GL_DOT3_RGB,
    GL_DOT3_RGBA,
    GL_INTERPOLATE,
    GL_MODULATE,
    GL_ONE_MINUS_SRC_ALPHA,
    GL_ONE_MINUS_SRC_COLOR,
    GL_PREVIOUS,
    GL_PRIMARY_COLOR,
    GL_REPLACE,
    GL_SRC_ALPHA,
    GL_SRC_COLOR,
    GL_SUBTRACT,
    GL_TEXTURE,
    GL_TEXTURE0,
)
from glfixed.frame import CombineState, RenderState, TextureState

from .texturing import environment

#: a unit's texels for the fragments: (unit index, its TextureState) -> (F, 4) RGBA
Sampler = Callable[[int, TextureState], np.ndarray]


def _rgb_operand(operand: int, c: np.ndarray) -> np.ndarray:
    if operand == GL_SRC_COLOR:
        return c[:, :3]
    if operand == GL_ONE_MINUS_SRC_COLOR:
        return 1.0 - c[:, :3]
    if operand == GL_SRC_ALPHA:
        return np.repeat(c[:, 3:4], 3, axis=1)
    if operand == GL_ONE_MINUS_SRC_ALPHA:
        return np.repeat(1.0 - c[:, 3:4], 3, axis=1)
    raise ValueError(f"not an RGB operand: {operand:#x}")


def _alpha_operand(operand: int, c: np.ndarray) -> np.ndarray:
    if operand == GL_SRC_ALPHA:
        return c[:, 3:4]
    if operand == GL_ONE_MINUS_SRC_ALPHA:
        return 1.0 - c[:, 3:4]
    raise ValueError(f"not an alpha operand: {operand:#x}")


def _function(f: int, a: list[np.ndarray]) -> np.ndarray:
    """Table 3.20's functions of the arguments (each (F, k))."""
    if f == GL_REPLACE:
        return a[0]
    if f == GL_MODULATE:
        return a[0] * a[1]
    if f == GL_ADD:
        return a[0] + a[1]
    if f == GL_ADD_SIGNED:
        return a[0] + a[1] - 0.5
    if f == GL_INTERPOLATE:
        return a[0] * a[2] + a[1] * (1.0 - a[2])
    if f == GL_SUBTRACT:
        return a[0] - a[1]
    if f in (GL_DOT3_RGB, GL_DOT3_RGBA):
        dot = 4.0 * np.sum((a[0] - 0.5) * (a[1] - 0.5), axis=1, keepdims=True)
        return np.repeat(dot, 3, axis=1)
    raise ValueError(f"not a combiner function: {f:#x}")


_ARGUMENTS = {GL_REPLACE: 1, GL_MODULATE: 2, GL_ADD: 2, GL_ADD_SIGNED: 2, GL_INTERPOLATE: 3, GL_SUBTRACT: 2,
              GL_DOT3_RGB: 2, GL_DOT3_RGBA: 2}


def combine(c: CombineState, unit: int, constant, previous: np.ndarray, primary: np.ndarray,
            texels: dict[int, np.ndarray]) -> np.ndarray:
    """GL_COMBINE's result (F, 4) for unit ``unit``."""
    n = len(previous)

    def source(src: int) -> np.ndarray:
        if src == GL_TEXTURE:
            return texels[unit]
        if src == GL_CONSTANT:
            return np.broadcast_to(np.asarray(constant, np.float64), (n, 4))
        if src == GL_PRIMARY_COLOR:
            return primary
        if src == GL_PREVIOUS:
            return previous
        other = src - GL_TEXTURE0
        return texels.get(other, np.zeros((n, 4)))

    rgb_args = [_rgb_operand(c.rgb_operands[k], source(c.rgb_sources[k])) for k in range(_ARGUMENTS[c.rgb])]
    rgb = _function(c.rgb, rgb_args) * c.rgb_scale
    if c.rgb == GL_DOT3_RGBA:
        alpha = rgb[:, :1] / c.rgb_scale * c.alpha_scale  # the dot product, scaled by ALPHA_SCALE
    else:
        alpha_args = [_alpha_operand(c.alpha_operands[k], source(c.alpha_sources[k]))
                      for k in range(_ARGUMENTS[c.alpha])]
        alpha = _function(c.alpha, alpha_args) * c.alpha_scale
    return np.clip(np.concatenate([rgb, alpha], axis=1), 0.0, 1.0)


def apply_units(state: RenderState, primary: np.ndarray, sample: Sampler, trace: list | None = None) -> np.ndarray:
    """The colour after every texture unit; ``sample(u, tex)`` gives unit u's texels.
    ``trace`` (the pixel inspector's list of the units' samples) gets each unit's
    environment, incoming and resulting colours added."""
    units = [(u, unit.texture) for u, unit in enumerate(state.units) if unit.texture is not None]
    texels = {u: sample(u, tex) for u, tex in units}  # all first: a combiner may read any unit
    previous = primary
    for u, tex in units:
        incoming = previous
        if tex.combine is not None:
            previous = combine(tex.combine, u, tex.env_color, previous, primary, texels)
        else:
            previous = environment(tex, previous, texels[u])
        if trace is not None:
            for stage in trace:
                if stage["unit"] == u:
                    stage.update(env_mode=tex.env_mode, incoming=incoming, result=previous)
    return previous
