"""glClear and friends, the draw and read buffers, and glReadPixels."""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import current_context, gl_command, outside_begin_end, tracker
from glfixed.pixel_transfer import transfer_color, transfer_depth
from glfixed.tracker.accumulation import clear_value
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


@outside_begin_end
def glClearStencil(s: int) -> None:
    """The value glClear(GL_STENCIL_BUFFER_BIT) writes (its low stencil-bits bits)."""
    tracker().set_clear_stencil(int(s))


@outside_begin_end
def glClearAccum(red: float, green: float, blue: float, alpha: float) -> None:
    """The value glClear(GL_ACCUM_BUFFER_BIT) fills the accumulation buffer with (clamped to [-1, 1])."""
    tracker().raster[GL_ACCUM_CLEAR_VALUE] = clear_value(red, green, blue, alpha)


@gl_command
def glAccum(op: int, value: float) -> None:
    """GL_ACCUM, GL_LOAD, GL_ADD, GL_MULT or GL_RETURN on the accumulation buffer (see glfixed.frame.Accum)."""
    tracker().accum(int(op), float(value))


@gl_command
def glClear(mask: int) -> None:
    """Clear buffers: honours the colour and stencil masks, glDepthMask, the scissor test
    and the draw buffers (GL 2.1 section 4.2.3)."""
    tracker().clear(int(mask))


@gl_command
def glDrawBuffer(mode: int) -> None:
    """The colour buffers draws and clears write: GL_FRONT, GL_BACK, GL_FRONT_AND_BACK,
    GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT, GL_NONE ... (GL_BACK only when double-buffered;
    no stereo buffers: the RIGHT ones are GL_INVALID_OPERATION)."""
    tracker().set_draw_buffer(mode)


@gl_command
def glReadBuffer(mode: int) -> None:
    """The colour buffer glReadPixels reads: GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT."""
    tracker().set_read_buffer(mode)


#: glReadPixels colour formats: which RGBA components each returns (LUMINANCE is R + G + B)
_READ_FORMATS = {GL_RGBA: (0, 1, 2, 3), GL_RGB: (0, 1, 2), GL_BGRA: (2, 1, 0, 3), GL_BGR: (2, 1, 0),
                 GL_RED: (0,), GL_GREEN: (1,), GL_BLUE: (2,), GL_ALPHA: (3,),
                 GL_LUMINANCE: ("L",), GL_LUMINANCE_ALPHA: ("L", 3)}
#: glReadPixels types and the numpy type each returns
_READ_TYPES = {GL_UNSIGNED_BYTE: np.uint8, GL_BYTE: np.int8, GL_UNSIGNED_SHORT: np.uint16, GL_SHORT: np.int16,
               GL_UNSIGNED_INT: np.uint32, GL_INT: np.int32, GL_FLOAT: np.float32}
#: the pack state PyOpenGL resets before every pixel read and image upload (its
#: ``setupDefaultTransferMode``), so a PyOpenGL program never gets byte-swapped reads
PYOPENGL_TRANSFER_MODE = {GL_PACK_SWAP_BYTES: 0, GL_PACK_LSB_FIRST: 0}
_READ_ITEM_SIZES = {type_: np.dtype(dtype).itemsize for type_, dtype in _READ_TYPES.items()}
#: the types PyOpenGL's glReadPixels makes an array for: it sets the pack state to its own
#: (alignment 1, no skipped images or image height; row length and skips stay) before the
#: call, whether GL then accepts it or not
_PYOPENGL_READ_TYPES = frozenset({
    *_READ_TYPES, GL_DOUBLE, GL_BITMAP, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_5_5_5_1,
    GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
    GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_1_5_5_5_REV,
    GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_2_10_10_10_REV,
})
_PYOPENGL_READ_PACK = {**PYOPENGL_TRANSFER_MODE, GL_PACK_ALIGNMENT: 1, GL_PACK_SKIP_IMAGES: 0, GL_PACK_IMAGE_HEIGHT: 0}


@outside_begin_end
def glReadPixels(x: int, y: int, width: int, height: int, format: int, type: int, array=None,  # noqa: A002
                 outputType=bytes):  # noqa: N803 - PyOpenGL's keyword
    """Read a block of the framebuffer, bottom row first (GL order), through the pixel
    transfer operations (GL 2.1 section 4.3.2); LUMINANCE reads R + G + B, clamped.

    As PyOpenGL returns it: GL_UNSIGNED_BYTE gives tightly packed ``bytes`` (an array
    with ``outputType=None``); the other types a numpy array of shape
    (width, height[, components]) over GL's row-major memory (PyOpenGL's shape;
    ``.reshape(height, width, -1)`` gives rows).  Like PyOpenGL's wrapper, it first sets
    GL_PACK_ALIGNMENT to 1 and the swap, LSB-first, skip-images and image-height to 0; a
    GL_PACK_ROW_LENGTH or skip left set lays the result out as GL writes client memory
    (then flat: PyOpenGL's own buffer would be too small for it).
    Colours come from GL_READ_BUFFER; GL_DEPTH_COMPONENT reads the depth buffer and
    GL_STENCIL_INDEX the stencil buffer (GL_INVALID_OPERATION when there is none).
    ``array`` is not filled in (glfixed always returns a new buffer).
    """
    context = current_context()
    t = context.tracker
    store = t.pixel_store
    if type in _PYOPENGL_READ_TYPES:  # PyOpenGL sets these before GL sees the call (an invalid one too)
        store.update(_PYOPENGL_READ_PACK)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE, "glReadPixels: negative size")
    components = _READ_FORMATS.get(format)
    if components is None and format not in (GL_DEPTH_COMPONENT, GL_STENCIL_INDEX):
        raise GLError(GL_INVALID_ENUM, f"glReadPixels: format {int(format):#x}")
    item_size = _READ_ITEM_SIZES.get(type)
    if item_size is None:
        raise GLError(GL_INVALID_ENUM, f"glReadPixels: type {int(type):#x} (packed pixel types are not supported)")
    if (format == GL_DEPTH_COMPONENT and not t.config.depth_bits) or (format == GL_STENCIL_INDEX and not t.config.stencil_bits):
        raise GLError(GL_INVALID_OPERATION, "glReadPixels: the framebuffer has no such buffer")
    pixels = t.pixels
    check_allocation(int(width) * int(height) * (1 if components is None else len(components)) * item_size,
                     f"glReadPixels of {width}x{height}")
    x, y, width, height = int(x), int(y), int(width), int(height)
    if format == GL_STENCIL_INDEX:
        # indices are integers, not normalized (GL 2.1 section 4.3.2)
        block = _window(context.read_stencil(), x, y, width, height)[..., None].astype(_READ_TYPES[type])
        return _client(block, type, outputType)
    if format == GL_DEPTH_COMPONENT:
        depth = _window(context.read_depth(), x, y, width, height)
        values = transfer_depth(depth, pixels.transfer())[..., None]
    else:
        transfer = pixels.transfer()
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + width, context.width), min(y + height, context.height)
        inside = (x0, y0, x1, y1) == (x, y, x + width, y + height) and width > 0 and height > 0
        if (inside and format == GL_RGBA and type == GL_UNSIGNED_BYTE and outputType is bytes
                and transfer.color_identity and not _spaced(store)):
            return context.read_color_bytes((x, y, width, height))  # GL's own bytes, no conversion
        block = np.zeros((height, width, 4), dtype=np.uint8)  # outside the framebuffer reads as 0
        if x1 > x0 and y1 > y0:
            block[y0 - y : y1 - y, x0 - x : x1 - x] = context.read_color(region=(x0, y0, x1 - x0, y1 - y0))
        rgba = transfer_color(block.astype(np.float64) / 255.0, transfer)
        values = np.stack([np.minimum(rgba[..., :3].sum(axis=-1), 1.0) if c == "L" else rgba[..., c]
                           for c in _READ_FORMATS[format]], axis=-1)
    return _client(_from_float(values, _READ_TYPES[type]), type, outputType)


def _spaced(store: dict) -> bool:
    """Whether GL_PACK_ROW_LENGTH or the skips (which PyOpenGL leaves as they are) of the
    pixel store ``store`` space the rows out."""
    return bool(store[GL_PACK_ROW_LENGTH] or store[GL_PACK_SKIP_ROWS] or store[GL_PACK_SKIP_PIXELS])


def _client(block: np.ndarray, type_: int, output_type) -> bytes | np.ndarray:
    """(height, width, n) client values as glReadPixels returns them: tightly packed in PyOpenGL's
    shape, or, when the row length or skips space the rows out, the whole client memory GL writes
    (flat; the bytes GL does not write are 0; PyOpenGL's own buffer would be too small for it)."""
    height, width, components = block.shape
    if _spaced(tracker().pixel_store):
        memory = _laid_out(np.ascontiguousarray(block))
        return memory.tobytes() if type_ == GL_UNSIGNED_BYTE and output_type is bytes else memory.view(block.dtype)
    if type_ == GL_UNSIGNED_BYTE and output_type is bytes:
        return np.ascontiguousarray(block).tobytes()
    shape = (width, height) if components == 1 else (width, height, components)
    return np.ascontiguousarray(block).reshape(shape)


def _laid_out(block: np.ndarray) -> np.ndarray:
    """Client memory (uint8) holding (height, width, n) values by the pack state (GL 2.1 section 4.3.2):
    rows GL_PACK_ROW_LENGTH pixels apart (the width if 0), rounded up to GL_PACK_ALIGNMENT for
    components smaller than it, after GL_PACK_SKIP_ROWS rows and GL_PACK_SKIP_PIXELS pixels."""
    store = tracker().pixel_store
    height, width, n = block.shape
    size = block.dtype.itemsize
    alignment = store[GL_PACK_ALIGNMENT]
    row = (store[GL_PACK_ROW_LENGTH] or width) * n * size
    stride = row if size >= alignment else -(-row // alignment) * alignment
    skip_rows, skip = store[GL_PACK_SKIP_ROWS], store[GL_PACK_SKIP_PIXELS] * n * size
    if not height or not width:
        return np.zeros(0, np.uint8)
    end = (skip_rows + height - 1) * stride + skip + width * n * size
    out = np.zeros(-(-max(end, (skip_rows + height) * stride) // size) * size, dtype=np.uint8)
    pixels = block.reshape(height, -1).view(np.uint8)
    for r in range(height):
        start = (skip_rows + r) * stride + skip
        out[start : start + width * n * size] = pixels[r]
    return out


def _typed_read_pixels(type_: int, name: str):
    def read(x: int, y: int, width: int, height: int, format: int, array=None, outputType=bytes):  # noqa: A002, N803
        return glReadPixels(x, y, width, height, format, type_, array, outputType)

    read.__name__ = read.__qualname__ = name
    read.__doc__ = f"glReadPixels(x, y, width, height, format, {name[12:]} type), as PyOpenGL's {name}"
    return read


# PyOpenGL's typed forms (glReadPixelsd asks for GL_DOUBLE, which GL rejects: GL_INVALID_ENUM)
for _suffix, _type in {"b": GL_BYTE, "d": GL_DOUBLE, "f": GL_FLOAT, "i": GL_INT, "s": GL_SHORT,
                       "ub": GL_UNSIGNED_BYTE, "ui": GL_UNSIGNED_INT, "us": GL_UNSIGNED_SHORT}.items():
    globals()[f"glReadPixels{_suffix}"] = _typed_read_pixels(_type, f"glReadPixels{_suffix}")


def _from_float(values: np.ndarray, dtype) -> np.ndarray:
    """[0, 1] floats to the client type (GL 2.1 table 4.7): unsigned c = round(f (2^b - 1)),
    signed c = round(f (2^(b-1) - 1)) as Mesa converts (measured), float as is."""
    dtype = np.dtype(dtype)
    if dtype.kind == "f":
        return values.astype(dtype)
    info = np.iinfo(dtype)
    return np.floor(values * float(info.max) + 0.5).astype(dtype)


def _window(image: np.ndarray, x: int, y: int, width: int, height: int) -> np.ndarray:
    """The (height, width) block at (x, y); pixels outside the framebuffer read as 0."""
    out = np.zeros((height, width) + image.shape[2:], dtype=image.dtype)
    h, w = image.shape[:2]
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + width, w), min(y + height, h)
    if x1 > x0 and y1 > y0:
        out[y0 - y : y1 - y, x0 - x : x1 - x] = image[y0:y1, x0:x1]
    return out
