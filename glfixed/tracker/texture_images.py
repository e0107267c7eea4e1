"""Client images into texel arrays: GL's unpack rules, the conversion to a base format,
and the box filter that mipmap generation uses (GL 2.1 sections 3.6.4, 3.8.1).

Texel arrays are float32 in [0, 1], quantised to 8 bits per channel (what Mesa stores
for these internal formats), channels per base format (1 for ALPHA/LUMINANCE/INTENSITY,
2 for LUMINANCE_ALPHA, 3 RGB, 4 RGBA); row 0 is t = 0 and image 0 is r = 0.
"""

from __future__ import annotations

import math

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.tracker import defaults

BASE_CHANNELS = {GL_ALPHA: 1, GL_LUMINANCE: 1, GL_INTENSITY: 1, GL_LUMINANCE_ALPHA: 2, GL_RGB: 3, GL_RGBA: 4}

#: client pixel types: numpy dtype and (for integer types) whether signed
PIXEL_DTYPES: dict[int, np.dtype] = {
    GL_UNSIGNED_BYTE: np.dtype(np.uint8),
    GL_BYTE: np.dtype(np.int8),
    GL_UNSIGNED_SHORT: np.dtype(np.uint16),
    GL_SHORT: np.dtype(np.int16),
    GL_UNSIGNED_INT: np.dtype(np.uint32),
    GL_INT: np.dtype(np.int32),
    GL_FLOAT: np.dtype(np.float32),
}


def enum_value(value) -> int:
    """An enum passed as int, float (glTexParameterf) or numpy scalar; -1 if it is none."""
    f = float(value)
    if not math.isfinite(f) or f != int(f):
        return -1
    return int(f)


def _client_bytes(data, dtype: np.dtype) -> memoryview | np.ndarray:
    """The client's bytes: numpy arrays are converted to ``dtype`` by value (as PyOpenGL does)."""
    if isinstance(data, np.ndarray):
        if data.dtype != dtype:
            if dtype.kind in "iu" and data.dtype.kind == "f":
                data = np.clip(np.rint(data), np.iinfo(dtype).min, np.iinfo(dtype).max)
            data = data.astype(dtype)
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8)
    if isinstance(data, (list, tuple)):
        return _client_bytes(np.asarray(data, dtype=dtype), dtype)
    raise GLError(GL_INVALID_VALUE, f"pixel data of type {type(data).__name__} is not a buffer, array or sequence")


def unpack_pixels(data, width: int, height: int, fmt: int, type_: int, unpack: dict,
                  depth: int | None = None) -> np.ndarray:
    """Read a client image by GL's unpack rules (GL 2.1 section 3.6.4; 3.8.1 for 3D images).

    Returns the components as a ``(height, width, n)`` array of the client type, or with
    ``depth`` a ``(depth, height, width, n)`` one (GL_UNPACK_IMAGE_HEIGHT rows per image,
    GL_UNPACK_SKIP_IMAGES images skipped).  Raises ``GL_INVALID_OPERATION`` when the buffer
    is too short.
    """
    dtype = PIXEL_DTYPES[type_]
    n = defaults.PIXEL_FORMATS[fmt]
    size = dtype.itemsize
    alignment = int(unpack.get(GL_UNPACK_ALIGNMENT, 4))
    row_length = int(unpack.get(GL_UNPACK_ROW_LENGTH, 0)) or width
    skip_rows = int(unpack.get(GL_UNPACK_SKIP_ROWS, 0))
    skip_pixels = int(unpack.get(GL_UNPACK_SKIP_PIXELS, 0))
    row_bytes = size * n * row_length
    stride = row_bytes if size >= alignment else -(-row_bytes // alignment) * alignment
    images = 1 if depth is None else depth
    image_stride = 0
    start = skip_rows * stride + skip_pixels * n * size
    if depth is not None:
        image_height = int(unpack.get(GL_UNPACK_IMAGE_HEIGHT, 0)) or height
        image_stride = image_height * stride
        start += int(unpack.get(GL_UNPACK_SKIP_IMAGES, 0)) * image_stride
    shape = (height, width, n) if depth is None else (depth, height, width, n)
    if width == 0 or height == 0 or images == 0:
        return np.zeros(shape, dtype=dtype)
    raw = _client_bytes(data, dtype)
    needed = start + (images - 1) * image_stride + (height - 1) * stride + width * n * size
    if raw.size < needed:
        raise GLError(
            GL_INVALID_OPERATION,
            f"pixel data has {raw.size} bytes; {width}x{height}x{images} pixels with these unpack settings "
            f"need {needed}",
        )
    view = np.ndarray((images, height, width * n * size), dtype=np.uint8, buffer=raw, offset=start,
                      strides=(image_stride, stride, 1))
    components = np.ascontiguousarray(view).view(dtype).reshape(images, height, width, n)
    if unpack.get(GL_UNPACK_SWAP_BYTES) and size > 1:
        components = components.byteswap()  # GL 2.1 table 3.7: each element's bytes reversed
    return components[0] if depth is None else components


def _normalise(components: np.ndarray) -> np.ndarray:
    """Client components to float in [0, 1] (GL 2.1 table 2.9, then clamped)."""
    kind = components.dtype
    if kind.kind == "f":
        out = components.astype(np.float64)
    elif kind.kind == "u":
        out = components.astype(np.float64) / np.iinfo(kind).max
    else:
        bits = kind.itemsize * 8
        out = (2.0 * components.astype(np.float64) + 1.0) / (2.0**bits - 1.0)
    return np.clip(np.nan_to_num(out, nan=0.0), 0.0, 1.0)


def to_base_format(components: np.ndarray, fmt: int, base_format: int) -> np.ndarray:
    """Client components (..., n) -> RGBA (GL 2.1 3.6.4) -> the base format's channels,
    float32, 8-bit quantised."""
    c = _normalise(components)
    rgba = np.zeros(c.shape[:-1] + (4,), dtype=np.float64)
    rgba[..., 3] = 1.0
    if fmt in (GL_RGB, GL_RGBA):
        rgba[..., : c.shape[-1]] = c
    elif fmt in (GL_BGR, GL_BGRA):
        rgba[..., 0], rgba[..., 1], rgba[..., 2] = c[..., 2], c[..., 1], c[..., 0]
        if fmt == GL_BGRA:
            rgba[..., 3] = c[..., 3]
    elif fmt == GL_RED:
        rgba[..., 0] = c[..., 0]
    elif fmt == GL_ALPHA:
        rgba[..., 3] = c[..., 0]
    elif fmt in (GL_LUMINANCE, GL_LUMINANCE_ALPHA):
        rgba[..., :3] = c[..., :1]
        if fmt == GL_LUMINANCE_ALPHA:
            rgba[..., 3] = c[..., 1]
    pick = {
        GL_ALPHA: [3], GL_LUMINANCE: [0], GL_INTENSITY: [0], GL_LUMINANCE_ALPHA: [0, 3],
        GL_RGB: [0, 1, 2], GL_RGBA: [0, 1, 2, 3],
    }[base_format]
    out = np.floor(rgba[..., pick] * 255.0 + 0.5) / 255.0
    return np.ascontiguousarray(out, dtype=np.float32)


def _box_weights(n_in: int, n_out: int) -> np.ndarray:
    """weights[o, i] = overlap of output cell o (scaled to input units) with input cell i."""
    scale = n_in / n_out
    lo = np.arange(n_out)[:, None] * scale
    hi = lo + scale
    i = np.arange(n_in)[None, :]
    return np.clip(np.minimum(hi, i + 1) - np.maximum(lo, i), 0.0, None) / scale


def box_downsample(image: np.ndarray, width: int, height: int, depth: int | None = None) -> np.ndarray:
    """Area-weighted box filter of a (h, w, c) float image to (height, width, c), or of a
    (d, h, w, c) volume to (depth, height, width, c)."""
    wx = _box_weights(image.shape[-2], width)
    wy = _box_weights(image.shape[-3], height)
    if depth is None:
        return np.einsum("oi,ijc,pj->opc", wy, image.astype(np.float64), wx)
    wz = _box_weights(image.shape[0], depth)
    return np.einsum("zk,oi,kijc,pj->zopc", wz, wy, image.astype(np.float64), wx)


def quantise(image: np.ndarray) -> np.ndarray:
    """Round texels to 8 bits per channel, as they are stored."""
    return (np.floor(image * 255.0 + 0.5) / 255.0).astype(np.float32)
