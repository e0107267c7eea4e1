"""The files a render writes: colour images, depth and mask arrays beside them, written atomically.

For a colour path ``frames/f_007.png`` the other outputs go beside it:

* depth: ``frames/f_007_depth.npy`` (float32, +inf where nothing was drawn) or, with
  ``array_format="png"``, ``frames/f_007_depth.png``: 16-bit greyscale holding
  round(depth / ``depth_unit``) (default unit 0.001: thousandths of a scene unit),
  clipped to 65535, and 0 where nothing was drawn; the unit is stored in the PNG's
  ``depth_unit`` text chunk;
* mask: ``frames/f_007_mask.npy`` (int32, -1 where nothing) or ``frames/f_007_mask.png``,
  16-bit greyscale holding index + 1 (0 where nothing; at most 65534 objects).

Every file is written under a temporary name in the same folder and renamed into
place, so a reader (or a crashed run) never sees half a file.  PNGs are compressed at
zlib level 1 (OpenCV's default too): half the time of Pillow's default level 6 for
files about 1.7 times as large, since batches are bound by PNG encoding.
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np

ARRAY_FORMATS = ("npy", "png")
PNG_COMPRESSION = 1


def output_paths(path: str | Path, outputs, array_format: str = "npy") -> dict[str, Path]:
    """Where each of ``outputs`` goes for the colour path ``path`` (see the module)."""
    if array_format not in ARRAY_FORMATS:
        raise ValueError(f"array_format must be one of {ARRAY_FORMATS}, not {array_format!r}")
    path = Path(path)
    paths = {}
    for name in outputs:
        paths[name] = path if name == "color" else path.with_name(f"{path.stem}_{name}.{array_format}")
    return paths


def atomic_write(path: Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(temporary)`` and rename the temporary file to ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.{uuid.uuid4().hex[:12]}.tmp")
    try:
        write(temporary)
        os.replace(temporary, path)
    finally:
        if temporary.exists():
            temporary.unlink()
    return path


def _pil_format(path: Path) -> str:
    from PIL import Image

    Image.init()
    fmt = Image.registered_extensions().get(path.suffix.lower())
    if fmt is None:
        raise ValueError(f"{path}: unknown image suffix {path.suffix!r} (use .png, .jpg, .tif, .bmp)")
    return fmt


def save_image(path: Path, image: np.ndarray) -> Path:
    """An (H, W, 4) uint8 image, in the format its suffix names (alpha dropped where the format has none)."""
    from PIL import Image

    fmt = _pil_format(Path(path))
    picture = Image.fromarray(np.ascontiguousarray(image), "RGBA")
    if fmt in ("JPEG", "BMP"):
        picture = picture.convert("RGB")
    options = {"compress_level": PNG_COMPRESSION} if fmt == "PNG" else {}
    return atomic_write(path, lambda p: picture.save(p, format=fmt, **options))


def _save_png16(path: Path, values: np.ndarray, text: Mapping[str, str] = {}) -> Path:
    from PIL import Image, PngImagePlugin

    info = PngImagePlugin.PngInfo()
    for key, value in text.items():
        info.add_text(key, value)
    picture = Image.fromarray(np.ascontiguousarray(values, dtype=np.uint16))
    return atomic_write(path, lambda p: picture.save(p, format="PNG", pnginfo=info, compress_level=PNG_COMPRESSION))


def _save_npy(path: Path, array: np.ndarray) -> Path:
    def write(p: Path) -> None:
        with open(p, "wb") as f:
            np.save(f, array)

    return atomic_write(path, write)


def depth_png_values(depth: np.ndarray, depth_unit: float) -> np.ndarray:
    """The 16-bit values a depth PNG holds (see the module)."""
    with np.errstate(invalid="ignore"):
        scaled = np.where(np.isfinite(depth), np.round(depth / depth_unit), 0.0)
    return np.clip(scaled, 0, 65535).astype(np.uint16)


def write_outputs(arrays: Mapping[str, np.ndarray], paths: Mapping[str, Path],
                  depth_unit: float = 0.001) -> dict[str, Path]:
    """Write each render output to its path (formats by suffix, see the module)."""
    written = {}
    for name, array in arrays.items():
        path = Path(paths[name])
        if name == "color":
            written[name] = save_image(path, array)
        elif path.suffix == ".npy":
            written[name] = _save_npy(path, array)
        elif name == "depth":
            written[name] = _save_png16(path, depth_png_values(array, depth_unit), {"depth_unit": repr(depth_unit)})
        elif name == "mask":
            if array.max(initial=-1) >= 65535:
                raise ValueError(f"{path}: a 16-bit mask PNG holds at most 65534 objects; use array_format='npy'")
            written[name] = _save_png16(path, array.astype(np.int64) + 1)
        else:
            raise ValueError(f"unknown output {name!r}")
    return written
