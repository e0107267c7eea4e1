"""glClear and friends, and glReadPixels."""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import current_context, gl_command, outside_begin_end, tracker
from glfixed.tracker.textures import check_allocation
from glfixed.tracker.values import clamp01


@outside_begin_end
def glClearColor(red: float, green: float, blue: float, alpha: float) -> None:
    # GL clamps clear values (NaN to 0, as Mesa does)
    tracker().raster[GL_COLOR_CLEAR_VALUE] = (clamp01(red), clamp01(green), clamp01(blue), clamp01(alpha))


@outside_begin_end
def glClearDepth(depth: float) -> None:
    tracker().raster[GL_DEPTH_CLEAR_VALUE] = clamp01(depth)


glClearDepthf = glClearDepth


@gl_command
def glClear(mask: int) -> None:
    tracker().clear(int(mask))


_READ_FORMATS = {GL_RGBA: (0, 1, 2, 3), GL_RGB: (0, 1, 2), GL_BGRA: (2, 1, 0, 3), GL_BGR: (2, 1, 0),
                 GL_RED: (0,), GL_ALPHA: (3,), GL_LUMINANCE: (0,)}


@outside_begin_end
def glReadPixels(x: int, y: int, width: int, height: int, format: int, type: int):
    """Read a block of the framebuffer, bottom row first (GL order).

    GL_UNSIGNED_BYTE returns ``bytes`` laid out by the pack state as GL writes
    client memory (rows padded to GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH and the
    skips honoured); GL_FLOAT returns a float32 array (height, width[, n]).
    GL_DEPTH_COMPONENT reads the depth buffer.
    """
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE, "glReadPixels: negative size")
    if format not in _READ_FORMATS and format != GL_DEPTH_COMPONENT:
        raise GLError(GL_INVALID_ENUM, f"glReadPixels: format {int(format):#x}")
    if type not in (GL_UNSIGNED_BYTE, GL_FLOAT):
        raise GLError(GL_INVALID_ENUM, f"glReadPixels: type {int(type):#x}")
    components = 1 if format == GL_DEPTH_COMPONENT else len(_READ_FORMATS[format])
    check_allocation(int(width) * int(height) * components * (4 if type == GL_FLOAT else 1),
                     f"glReadPixels of {width}x{height}")
    context = current_context()
    if format == GL_DEPTH_COMPONENT:
        block = _window(context.read_depth(), x, y, width, height)
        if type == GL_FLOAT:
            return block.astype(np.float32)
        return _pack(np.round(block * 255.0).astype(np.uint8)[..., None])
    block = _window(context.read_color(), x, y, width, height)[..., list(_READ_FORMATS[format])]
    if type == GL_FLOAT:
        values = block.astype(np.float32) / 255.0
        return values[..., 0] if values.shape[-1] == 1 else values
    return _pack(block)


def _window(image: np.ndarray, x: int, y: int, width: int, height: int) -> np.ndarray:
    """The (height, width) block at (x, y); pixels outside the framebuffer read as 0."""
    out = np.zeros((height, width) + image.shape[2:], dtype=image.dtype)
    h, w = image.shape[:2]
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + width, w), min(y + height, h)
    if x1 > x0 and y1 > y0:
        out[y0 - y : y1 - y, x0 - x : x1 - x] = image[y0:y1, x0:x1]
    return out


def _pack(block: np.ndarray) -> bytes:
    """Lay out (height, width, n) bytes in client memory by the pack state (GL 2.1 section 4.3.2).

    Rows are GL_PACK_ROW_LENGTH pixels apart (the width if 0) rounded up to
    GL_PACK_ALIGNMENT, after GL_PACK_SKIP_ROWS rows and GL_PACK_SKIP_PIXELS pixels;
    the bytes GL does not write are 0.
    """
    store = tracker().pixel_store
    height, width = block.shape[:2]
    pixel = int(np.prod(block.shape[2:], dtype=np.int64))
    alignment = store[GL_PACK_ALIGNMENT]
    stride = -(-(store[GL_PACK_ROW_LENGTH] or width) * pixel // alignment) * alignment
    skip_rows, skip = store[GL_PACK_SKIP_ROWS], store[GL_PACK_SKIP_PIXELS] * pixel
    out = np.zeros((skip_rows + height) * stride + max(0, skip + width * pixel - stride), dtype=np.uint8)
    for row in range(height):
        start = (skip_rows + row) * stride + skip
        out[start : start + width * pixel] = block[row].reshape(-1)
    return out.tobytes()
