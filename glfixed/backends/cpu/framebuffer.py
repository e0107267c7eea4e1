"""The colour (RGBA8), depth (float32) and stencil (uint8) buffers, the depth test and blending."""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_ALWAYS,
    GL_DST_ALPHA,
    GL_DST_COLOR,
    GL_EQUAL,
    GL_GEQUAL,
    GL_GREATER,
    GL_LEQUAL,
    GL_LESS,
    GL_NEVER,
    GL_NOTEQUAL,
    GL_ONE,
    GL_ONE_MINUS_DST_ALPHA,
    GL_ONE_MINUS_DST_COLOR,
    GL_ONE_MINUS_SRC_ALPHA,
    GL_ONE_MINUS_SRC_COLOR,
    GL_SRC_ALPHA,
    GL_SRC_ALPHA_SATURATE,
    GL_SRC_COLOR,
    GL_ZERO,
)
from glfixed.frame import BACK, FRONT, Clear, FramebufferConfig


def quantize(c: np.ndarray) -> np.ndarray:
    """Float colour to uint8 like GL's fixed-point conversion: floor(clamp(c) * 255 + 0.5)."""
    return np.floor(np.clip(c, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def depth_passes(func: int, z: np.ndarray, stored: np.ndarray) -> np.ndarray:
    """The depth test: does an incoming ``z`` pass against ``stored``?"""
    if func == GL_LESS:
        return z < stored
    if func == GL_LEQUAL:
        return z <= stored
    if func == GL_GREATER:
        return z > stored
    if func == GL_GEQUAL:
        return z >= stored
    if func == GL_EQUAL:
        return z == stored
    if func == GL_NOTEQUAL:
        return z != stored
    if func == GL_ALWAYS:
        return np.ones(z.shape, bool)
    if func == GL_NEVER:
        return np.zeros(z.shape, bool)
    raise ValueError(f"unknown depth function {func:#x}")


def _factor(f: int, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    one = np.ones_like(src)
    sa, da = src[:, 3:4], dst[:, 3:4]
    if f == GL_ZERO:
        return np.zeros_like(src)
    if f == GL_ONE:
        return one
    if f == GL_SRC_COLOR:
        return src
    if f == GL_ONE_MINUS_SRC_COLOR:
        return 1.0 - src
    if f == GL_DST_COLOR:
        return dst
    if f == GL_ONE_MINUS_DST_COLOR:
        return 1.0 - dst
    if f == GL_SRC_ALPHA:
        return one * sa
    if f == GL_ONE_MINUS_SRC_ALPHA:
        return one * (1.0 - sa)
    if f == GL_DST_ALPHA:
        return one * da
    if f == GL_ONE_MINUS_DST_ALPHA:
        return one * (1.0 - da)
    if f == GL_SRC_ALPHA_SATURATE:
        out = one * np.minimum(sa, 1.0 - da)
        out[:, 3] = 1.0
        return out
    raise ValueError(f"unknown blend factor {f:#x}")


def blend(src_factor: int, dst_factor: int, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """GL_FUNC_ADD blending of (F, 4) float colours in [0, 1]; result clamped."""
    out = src * _factor(src_factor, src, dst) + dst * _factor(dst_factor, src, dst)
    return np.clip(out, 0.0, 1.0)


class Framebuffer:
    """RGBA8 colour buffers (FRONT, and BACK when double-buffered), float32 depth and
    uint8 stencil, row 0 at the bottom (GL order).  One sample of a multisampled one.

    Without an alpha channel the colour buffers keep alpha at 255, so it reads and
    blends as 1.
    """

    def __init__(self, width: int, height: int, config: FramebufferConfig | None = None) -> None:
        config = config if config is not None else FramebufferConfig()
        self.width = width
        self.height = height
        self.config = config
        self.alpha = config.alpha
        black = (0, 0, 0, 0 if config.alpha else 255)
        self.colors = {b: np.tile(np.array(black, np.uint8), (height, width, 1)) for b in config.color_buffers}
        self.depth = np.ones((height, width), np.float32)
        self.stencil = np.zeros((height, width), np.uint8)
        #: the accumulation buffer, float32 RGBA, made on first use (glfixed.backends.cpu.accum)
        self.accum: np.ndarray | None = None

    @property
    def color(self) -> np.ndarray:
        """The colour buffer draws go to by default (BACK when double-buffered)."""
        return self.colors[self.config.default_buffer]

    def buffers(self, names: tuple[int, ...] | None) -> list[np.ndarray]:
        """The colour buffers called ``names`` (None: the default one)."""
        return [self.colors[b] for b in (names if names is not None else (self.config.default_buffer,))]

    def clear(self, command: Clear) -> None:
        """glClear: inside the scissor box, through the colour and stencil masks."""
        region = scissor_region(command.scissor)
        if command.color is not None:
            value = quantize(np.asarray(command.color, np.float64))
            for color in self.buffers(command.draw_buffers):
                color[region] = masked(value, color[region], command.color_mask, self.alpha)
        if command.depth is not None:
            self.depth[region] = np.float32(min(max(command.depth, 0.0), 1.0))
        if command.stencil is not None:
            mask = command.stencil_mask & 0xFF
            old = self.stencil[region]
            self.stencil[region] = (old & ~np.uint8(mask)) | np.uint8(command.stencil & mask)

    def swap(self) -> None:
        """The back buffer's colour becomes the front's (the back keeps its own)."""
        if BACK in self.colors:
            self.colors[FRONT][:] = self.colors[BACK]


def scissor_region(scissor: tuple[int, int, int, int] | None) -> tuple[slice, slice]:
    """The rows and columns of a buffer inside the scissor box (x, y, width, height; None: all)."""
    if scissor is None:
        return np.s_[:, :]
    x, y, w, h = scissor
    return np.s_[max(y, 0):max(y + h, 0), max(x, 0):max(x + w, 0)]


def masked(new: np.ndarray, old: np.ndarray, color_mask: tuple[bool, bool, bool, bool], alpha: bool) -> np.ndarray:
    """The colour written: masked-off channels keep ``old``; without an alpha
    channel alpha stays 255 (it reads as 1)."""
    out = np.where(np.asarray(color_mask, bool), new, old)
    if not alpha:
        out[..., 3] = 255
    return out
