"""Object-index masks: each mesh drawn in a colour that spells its index.

The renderer's mask pass draws the scene's geometry again, with the same matrices,
indices, culling and depth test as the colour pass, lit by nothing but each mesh's
emission, which is its index + 1 written in base 256 over red, green and blue (so
2**24 - 1 meshes).  An emission of k / 255 becomes exactly k in an 8-bit channel,
so reading the colour back recovers the index of the mesh seen at every pixel;
the background (cleared to 0) reads as -1.  Nothing in the backends knows about
masks: every backend that draws lit colours draws them.
"""

from __future__ import annotations

import numpy as np

#: the value a mask holds where no mesh was drawn
BACKGROUND = -1
MAX_OBJECTS = 2**24 - 1


def index_color(index: int) -> tuple[float, float, float, float]:
    """The emission colour that draws object ``index``."""
    if not 0 <= index < MAX_OBJECTS:
        raise ValueError(f"a mask holds object indices 0 to {MAX_OBJECTS - 1}, not {index}")
    code = index + 1
    return ((code & 0xFF) / 255.0, ((code >> 8) & 0xFF) / 255.0, ((code >> 16) & 0xFF) / 255.0, 1.0)


def decode(image: np.ndarray) -> np.ndarray:
    """(H, W) int32 object indices from an (H, W, 3 or 4) uint8 image of the mask pass."""
    rgb = np.asarray(image)[..., :3].astype(np.int32)
    return rgb[..., 0] + (rgb[..., 1] << 8) + (rgb[..., 2] << 16) - 1
