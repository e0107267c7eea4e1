"""The polygon stipple (GL 2.1 section 3.5.6) as client memory holds it, and back.

glPolygonStipple reads a 32x32 bitmap through the unpack pixel-store state, as
glBitmap does (section 3.6): rows of ``row_length`` (or 32) bits padded to
``GL_UNPACK_ALIGNMENT`` bytes, after skipping rows and pixels, the most
significant bit of each byte first unless ``GL_UNPACK_LSB_FIRST``.  The first row
is the bottom one.  glGetPolygonStipple packs it with the pack state the same
way.  glfixed keeps 32 row masks, bit x of row y set where (x, y) passes.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_INVALID_OPERATION,
    GL_PACK_ALIGNMENT,
    GL_PACK_LSB_FIRST,
    GL_PACK_ROW_LENGTH,
    GL_PACK_SKIP_PIXELS,
    GL_PACK_SKIP_ROWS,
    GL_UNPACK_ALIGNMENT,
    GL_UNPACK_LSB_FIRST,
    GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_PIXELS,
    GL_UNPACK_SKIP_ROWS,
)
from glfixed.errors import GLError

SIZE = 32


def _layout(store: dict, alignment: int, row_length: int, skip_rows: int, skip_pixels: int, lsb: int):
    length = store[row_length] or SIZE
    row_bytes = -(-length // 8)
    align = store[alignment]
    stride = -(-row_bytes // align) * align
    return stride, store[skip_rows], store[skip_pixels], bool(store[lsb])


def _bit_positions(stride: int, skip_rows: int, skip_pixels: int, lsb: bool) -> tuple[np.ndarray, np.ndarray]:
    """Byte index and bit shift of pixel (x, y), as (32, 32) arrays indexed [y, x]."""
    y, x = np.mgrid[0:SIZE, 0:SIZE]
    bit = skip_pixels + x
    byte = (skip_rows + y) * stride + bit // 8
    shift = bit % 8 if lsb else 7 - bit % 8
    return byte, shift


def _as_bytes(data) -> np.ndarray:
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), np.uint8)
    values = np.ascontiguousarray(data).reshape(-1)
    if values.dtype.itemsize == 1:
        return values.view(np.uint8)
    return (values.astype(np.int64) & 0xFF).astype(np.uint8)  # a list of byte values, as GLubyte keeps


def unpack_polygon_stipple(data, store: dict) -> tuple[int, ...]:
    """The 32 row masks of the bitmap ``data`` (bytes or a uint8 array) under the
    unpack state ``store``; too little data is GL_INVALID_OPERATION."""
    raw = _as_bytes(data)
    stride, skip_rows, skip_pixels, lsb = _layout(
        store, GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_LSB_FIRST)
    byte, shift = _bit_positions(stride, skip_rows, skip_pixels, lsb)
    if int(byte.max()) >= raw.size:
        raise GLError(GL_INVALID_OPERATION, f"glPolygonStipple: the pattern needs {int(byte.max()) + 1} bytes, {raw.size} given")
    bits = (raw[byte] >> shift) & 1
    return tuple(int(np.sum(row.astype(np.int64) << np.arange(SIZE))) for row in bits)


def pack_polygon_stipple(rows: tuple[int, ...], store: dict) -> np.ndarray:
    """The bitmap glGetPolygonStipple returns for ``rows`` under the pack state ``store`` (uint8).

    Each row is written as whole bytes, bottom row first, the bits before GL_PACK_SKIP_PIXELS
    and after the row 0, so where a row length shorter than 32 makes rows overlap, a later
    row's bytes replace an earlier one's (as Mesa 22.3.6 writes them, measured by the state fuzzer).
    """
    stride, skip_rows, skip_pixels, lsb = _layout(
        store, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_LSB_FIRST)
    byte, shift = _bit_positions(stride, skip_rows, skip_pixels, lsb)
    out = np.zeros(int(byte.max()) + 1, np.uint8)
    bits = (np.array(rows, np.uint64)[:, None] >> np.arange(SIZE, dtype=np.uint64)[None, :]) & np.uint64(1)
    for y in range(SIZE):
        first, last = int(byte[y, 0]), int(byte[y, -1])
        row = np.zeros(last - first + 1, np.uint8)
        np.bitwise_or.at(row, byte[y] - first, bits[y].astype(np.uint8) << shift[y].astype(np.uint8))
        out[first : last + 1] = row
    return out
