"""Image files for textures: the textbook's ``loadImageRGBA`` and a general loader.

Rows come back in GL order (row 0 = the bottom row of the picture, t = 0), so the
arrays go straight into ``glTexImage2D``.  Any format Pillow reads works (PNG,
TIFF, JPEG, BMP, ...).  Loading touches no GL state.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

#: Pillow modes ``load_image`` accepts, and the GL formats their channels make
MODES = {"RGBA": "GL_RGBA", "RGB": "GL_RGB", "L": "GL_LUMINANCE", "LA": "GL_LUMINANCE_ALPHA"}


class ImageError(ValueError):
    """An image file that exists but cannot be used (corrupt, unsupported, wrong mode)."""


def load_image(path: str | os.PathLike, mode: str = "RGBA") -> np.ndarray:
    """The image at ``path`` as a ``(height, width, channels)`` uint8 array, bottom row first.

    ``mode``: "RGBA" (4 channels), "RGB" (3), "L" (1, luminance) or "LA" (2).
    Raises FileNotFoundError for a missing file and :class:`ImageError` for one
    Pillow cannot decode.
    """
    if mode not in MODES:
        raise ImageError(f"mode {mode!r} is not one of {', '.join(MODES)}")
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"image file not found: {path}")
    if not path.is_file():
        raise ImageError(f"{path} is not a file")
    try:
        from PIL import Image, UnidentifiedImageError
    except ImportError as error:  # pragma: no cover - Pillow is a dependency
        raise ImageError("loading images needs Pillow: pip install Pillow") from error
    try:
        with Image.open(path) as picture:
            picture.load()
            converted = picture.convert(mode)
    except UnidentifiedImageError as error:
        raise ImageError(f"{path}: not an image format Pillow can read (PNG, TIFF, JPEG, BMP, ...)") from error
    except (OSError, SyntaxError, ValueError) as error:  # truncated or corrupt data
        raise ImageError(f"{path}: the image data is corrupt or truncated ({error})") from error
    data = np.asarray(converted, dtype=np.uint8)
    if data.ndim == 2:
        data = data[:, :, None]
    return np.ascontiguousarray(data[::-1])


def load_image_rgba(path: str | os.PathLike) -> tuple[int, int, np.ndarray]:
    """The textbook's ``loadImageRGBA``: ``(width, height, data)``, data (height, width, 4) uint8, GL order."""
    data = load_image(path, "RGBA")
    return data.shape[1], data.shape[0], data
