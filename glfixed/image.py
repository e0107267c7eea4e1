"""Image files for textures: the textbook's ``loadImageRGBA`` and a general loader.

Rows come back in GL order (row 0 = the bottom row of the picture, t = 0), so the
arrays go straight into ``glTexImage2D``.  Any format Pillow reads works (PNG,
TIFF, JPEG, BMP, ...).  Loading touches no GL state.  A file that is missing
raises FileNotFoundError; one that is empty, corrupt, truncated or too large for a
texture raises :class:`ImageError` naming it (the size is read from the header,
before anything is decoded).  :func:`save_image` writes atomically.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from struct import error as struct_error

import numpy as np

_UMASK = os.umask(0)
os.umask(_UMASK)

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
    if path.stat().st_size == 0:
        raise ImageError(f"{path}: the file is empty (0 bytes)")
    try:
        with Image.open(path) as picture:
            _check_size(path, picture.size, len(mode))  # from the header, before decoding
            picture.load()
            converted = picture.convert(mode)
    except ImageError:
        raise
    except UnidentifiedImageError as error:
        raise ImageError(f"{path}: not an image format Pillow can read (PNG, TIFF, JPEG, BMP, ...)") from error
    except Image.DecompressionBombError as error:
        raise ImageError(f"{path}: {error}") from error
    except (OSError, SyntaxError, ValueError, EOFError, struct_error) as error:  # truncated or corrupt data
        raise ImageError(f"{path}: the image data is corrupt or truncated ({error})") from error
    data = np.asarray(converted, dtype=np.uint8)
    if data.ndim == 2:
        data = data[:, :, None]
    return np.ascontiguousarray(data[::-1])


def _check_size(path: Path, size: tuple[int, int], channels: int) -> None:
    """An ImageError, before any pixel is decoded, for an image no texture can hold."""
    from glfixed.tracker.defaults import MAX_ALLOCATION_BYTES, MAX_TEXTURE_SIZE

    width, height = size
    if width <= 0 or height <= 0:
        raise ImageError(f"{path}: the image is {width}x{height} pixels")
    if width > MAX_TEXTURE_SIZE or height > MAX_TEXTURE_SIZE or width * height * channels * 4 > MAX_ALLOCATION_BYTES:
        raise ImageError(f"{path}: {width}x{height} pixels is larger than a texture may be "
                         f"(GL_MAX_TEXTURE_SIZE {MAX_TEXTURE_SIZE}, at most {MAX_ALLOCATION_BYTES} bytes)")


def save_image(image: np.ndarray, path: str | os.PathLike, mode: str | None = None) -> Path:
    """Write ``image`` (rows top first) to ``path`` in the format its suffix names, atomically.

    The picture goes to a temporary name in the same directory and is renamed into
    place only when it is complete, so a save that fails halfway (a full disk, an
    interrupt) leaves whatever was at ``path`` before, and no partial file.
    Raises ImageError for a suffix no format has.
    """
    from PIL import Image

    path = Path(path)
    suffix = path.suffix.lower()
    formats = Image.registered_extensions()
    if suffix not in formats:
        raise ImageError(f"{path}: no image format has the suffix {path.suffix!r} (use .png, .jpg, .tif, .bmp ...)")
    path.parent.mkdir(parents=True, exist_ok=True)
    picture = Image.fromarray(np.ascontiguousarray(image), mode)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    try:
        with os.fdopen(handle, "wb") as file:
            picture.save(file, format=formats[suffix])
        os.chmod(temporary, 0o666 & ~_UMASK)  # mkstemp makes it private; a saved picture is not
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
        raise
    return path


def load_image_rgba(path: str | os.PathLike) -> tuple[int, int, np.ndarray]:
    """The textbook's ``loadImageRGBA``: ``(width, height, data)``, data (height, width, 4) uint8, GL order."""
    data = load_image(path, "RGBA")
    return data.shape[1], data.shape[0], data
