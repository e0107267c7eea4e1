"""Pixel transfer operations on colour and depth groups (GL 2.1 section 3.6.5).

glPixelTransfer's scale and bias (``c' = c x scale + bias``, per R, G, B, A and
for depth), then, with ``GL_MAP_COLOR``, the lookup tables of glPixelMap
(``GL_PIXEL_MAP_R_TO_R`` ... ``A_TO_A``: a component is clamped to [0, 1] and
replaced by ``map[round(c x (size - 1))]``), then the final clamp to [0, 1].
glDrawPixels, glCopyPixels and glReadPixels apply them.  Stencil indices are
shifted, offset and mapped (``GL_INDEX_SHIFT``, ``GL_INDEX_OFFSET``,
``GL_MAP_STENCIL`` with ``GL_PIXEL_MAP_S_TO_S``).

Plain data and numpy: the tracker fills a :class:`PixelTransfer`, and a backend
that reads pixels back for glCopyPixels applies the same rules to them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class PixelTransfer:
    """The pixel transfer state that applies to colour, depth and stencil groups."""

    scale: RGBA = (1.0, 1.0, 1.0, 1.0)
    bias: RGBA = (0.0, 0.0, 0.0, 0.0)
    depth_scale: float = 1.0
    depth_bias: float = 0.0
    map_color: bool = False
    #: GL_PIXEL_MAP_R_TO_R, G_TO_G, B_TO_B, A_TO_A
    color_maps: tuple[tuple[float, ...], ...] = ((0.0,), (0.0,), (0.0,), (0.0,))
    index_shift: int = 0
    index_offset: int = 0
    map_stencil: bool = False
    #: GL_PIXEL_MAP_S_TO_S
    stencil_map: tuple[int, ...] = (0,)

    @property
    def color_identity(self) -> bool:
        return self.scale == (1.0, 1.0, 1.0, 1.0) and self.bias == (0.0, 0.0, 0.0, 0.0) and not self.map_color

    @property
    def depth_identity(self) -> bool:
        return self.depth_scale == 1.0 and self.depth_bias == 0.0


def transfer_color(rgba: np.ndarray, transfer: PixelTransfer) -> np.ndarray:
    """(..., 4) float RGBA through scale, bias and the colour maps, clamped to [0, 1]."""
    out = np.asarray(rgba, np.float64)
    if not transfer.color_identity:
        out = out * np.asarray(transfer.scale) + np.asarray(transfer.bias)
        if transfer.map_color:
            mapped = np.empty_like(out)
            for c, table in enumerate(transfer.color_maps):
                values = np.asarray(table, np.float64)
                index = np.floor(np.clip(out[..., c], 0.0, 1.0) * (len(values) - 1) + 0.5).astype(np.int64)
                mapped[..., c] = values[index]
            out = mapped
    return np.clip(out, 0.0, 1.0)


def transfer_depth(depth: np.ndarray, transfer: PixelTransfer) -> np.ndarray:
    """Depth values through GL_DEPTH_SCALE and GL_DEPTH_BIAS, clamped to [0, 1]."""
    out = np.asarray(depth, np.float64)
    if not transfer.depth_identity:
        out = out * transfer.depth_scale + transfer.depth_bias
    return np.clip(out, 0.0, 1.0)


def transfer_stencil(index: np.ndarray, transfer: PixelTransfer) -> np.ndarray:
    """Stencil indices shifted (left for positive GL_INDEX_SHIFT), offset, and mapped
    through GL_PIXEL_MAP_S_TO_S (index masked to the table's power-of-two size)."""
    out = np.asarray(index, np.int64)
    shift = transfer.index_shift
    out = out << shift if shift >= 0 else out >> -shift
    out = out + transfer.index_offset
    if transfer.map_stencil:
        table = np.asarray(transfer.stencil_map, np.int64)
        out = table[out & (len(table) - 1)]
    return out
