"""Pixel transfers between the framebuffer, textures and the program:
glGetTexImage, glCopyTexImage1D/2D, glCopyTexSubImage1D/2D, and PyOpenGL's typed
forms of the texture commands (``glTexImage2Df``, ``glGetTexImageub`` ...;
glReadPixels and its typed forms are in :mod:`glfixed.gl.framebuffer`).

The copies flush the commands recorded so far, read the colour buffer the backend
drew and upload that block as glTexImage would (format GL_RGBA): the tracker makes
no GL call.  Components go to client types by GL 2.1 table 4.7 (unsigned: c (2^b - 1);
signed: ((2^b - 1) c - 1) / 2; floats as they are), rounded to nearest (halves up), and rows are
packed as glReadPixels packs them (GL_PACK_ALIGNMENT).  As under PyOpenGL, every read and
image upload first sets GL_PACK_SWAP_BYTES and GL_PACK_LSB_FIRST back to 0
(:func:`pyopengl_transfer_mode`); GL_UNPACK_SWAP_BYTES is honoured.  Arrays come back
(height, width[, components]), row 0 first (t = 0 of a texture).

PyOpenGL's typed image forms drop the size and type arguments and take them from the
array: ``glTexImage2Dub(target, level, internalformat, border, format, pixels)`` reads
width = ``pixels.shape[0]`` and height = ``pixels.shape[1]`` (PyOpenGL's convention) and
the type from the suffix.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl import framebuffer
from glfixed.gl._current import current_context, outside_begin_end, tracker
from glfixed.tracker import defaults
from glfixed.tracker.texture_objects import CUBE_FACES

#: client component types of pixel reads: numpy dtype, and bits for integer types
PACK_TYPES = {
    GL_UNSIGNED_BYTE: np.uint8, GL_BYTE: np.int8, GL_UNSIGNED_SHORT: np.uint16, GL_SHORT: np.int16,
    GL_UNSIGNED_INT: np.uint32, GL_INT: np.int32, GL_FLOAT: np.float32,
}
#: texture image -> RGBA (GL 2.1 table 6.1), by base format: the channel each of R, G, B, A takes
#: (None: 0 for R, G, B and 1 for A)
_TEXTURE_RGBA = {
    GL_RGBA: (0, 1, 2, 3), GL_RGB: (0, 1, 2, None), GL_ALPHA: (None, None, None, 0),
    GL_LUMINANCE: (0, None, None, None), GL_LUMINANCE_ALPHA: (0, None, None, 1), GL_INTENSITY: (0, None, None, None),
}
#: the RGBA components each client format keeps (GL_LUMINANCE takes R: GL 2.1 section 6.1.4)
_FORMAT_COMPONENTS = {
    GL_RGBA: (0, 1, 2, 3), GL_RGB: (0, 1, 2), GL_BGRA: (2, 1, 0, 3), GL_BGR: (2, 1, 0), GL_RED: (0,),
    GL_GREEN: (1,), GL_BLUE: (2,), GL_ALPHA: (3,), GL_LUMINANCE: (0,), GL_LUMINANCE_ALPHA: (0, 3),
}
_COPY_UNPACK = {GL_UNPACK_ALIGNMENT: 1}


def to_client_type(values: np.ndarray, type_: int) -> np.ndarray:
    """8-bit components (as floats k / 255 in [0, 1]) as the client type ``type_`` (GL 2.1
    table 4.7).  k is recovered exactly first, so that k / 255 (2^32 - 1) is the integer
    k x 16843009, as Mesa computes it."""
    dtype = np.dtype(PACK_TYPES[type_])
    c = np.clip(np.asarray(values, dtype=np.float64), 0.0, 1.0)
    if dtype.kind == "f":
        return c.astype(dtype)
    c = np.rint(c * 255.0) / 255.0
    info = np.iinfo(dtype)
    full = float(info.max) - float(info.min)  # 2^b - 1
    out = c * full if info.min == 0 else (full * c - 1.0) / 2.0
    return np.floor(out + 0.5).astype(dtype)  # halves up, as Mesa rounds


def pyopengl_transfer_mode() -> None:
    """What PyOpenGL does before every pixel read and image upload: GL_PACK_SWAP_BYTES
    and GL_PACK_LSB_FIRST back to 0.  glfixed does the same."""
    tracker().pixel_store.update(framebuffer.PYOPENGL_TRANSFER_MODE)


def pack_rows(values: np.ndarray) -> bytes:
    """Rows (height, width, n) of client components as bytes, each row padded to
    GL_PACK_ALIGNMENT, bytes swapped under GL_PACK_SWAP_BYTES."""
    t = tracker()
    if values.size == 0:
        return b""
    if t.pixel_store.get(GL_PACK_SWAP_BYTES) and values.dtype.itemsize > 1:
        values = values.byteswap()
    rows = np.ascontiguousarray(values).reshape(values.shape[0], -1).view(np.uint8)
    pad = -rows.shape[1] % t.pixel_store[GL_PACK_ALIGNMENT]
    if pad:
        rows = np.concatenate([rows, np.zeros((rows.shape[0], pad), np.uint8)], axis=1)
    return rows.tobytes()


def _pack(values: np.ndarray, type_: int, as_bytes: bool):
    """Rows (height, width, n) of components as GL packs them: bytes (:func:`pack_rows`) for
    GL_UNSIGNED_BYTE, else an array."""
    if as_bytes:
        return pack_rows(values)
    return values[..., 0] if values.shape[-1] == 1 else values


# -- glGetTexImage -----------------------------------------------------------------------
@outside_begin_end
def glGetTexImage(target: int, level: int, format: int, type: int, array=None, outputType=bytes):  # noqa: A002,N803
    """The image of ``level`` of the bound texture in ``format`` and ``type``: bytes for
    GL_UNSIGNED_BYTE (rows padded to GL_PACK_ALIGNMENT), else an array; empty when the
    level has no image."""
    t = tracker()
    pyopengl_transfer_mode()
    if target not in (GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, *CUBE_FACES):
        raise GLError(GL_INVALID_ENUM, f"glGetTexImage: target {int(target):#x}")
    if format not in _FORMAT_COMPONENTS:
        raise GLError(GL_INVALID_ENUM, f"glGetTexImage: format {int(format):#x}")
    if type not in PACK_TYPES:
        raise GLError(GL_INVALID_ENUM, f"glGetTexImage: type {int(type):#x}")
    obj = t.textures.bound(target)
    lvl = obj.image(target).get(t.textures._check_level(level, target))
    if lvl is None:
        empty = np.zeros((0, 0, len(_FORMAT_COMPONENTS[format])), PACK_TYPES[type])
        return _pack(empty, type, as_bytes=type == GL_UNSIGNED_BYTE and outputType is bytes)
    data = lvl.data
    as_bytes = type == GL_UNSIGNED_BYTE and outputType is bytes
    if target == GL_TEXTURE_3D and as_bytes:
        # the images one after the other, image 0 first: the rows of one (depth * height)-row image
        data = data.reshape(-1, *data.shape[2:])
    rgba = np.zeros(data.shape[:-1] + (4,), np.float64)
    rgba[..., 3] = 1.0
    for component, channel in enumerate(_TEXTURE_RGBA[lvl.base_format]):
        if channel is not None:
            rgba[..., component] = data[..., channel]
    values = to_client_type(rgba[..., list(_FORMAT_COMPONENTS[format])], type)
    if target == GL_TEXTURE_1D and not (type == GL_UNSIGNED_BYTE and outputType is bytes):
        return _pack(values, type, as_bytes=False)[0]
    return _pack(values, type, as_bytes=type == GL_UNSIGNED_BYTE and outputType is bytes)


# -- copies from the framebuffer -------------------------------------------------------------
def _framebuffer_block(x: int, y: int, width: int, height: int) -> np.ndarray:
    """(height, width, 4) uint8 of the colour buffer at (x, y), row 0 at the bottom; outside 0."""
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE, "negative copy size")
    if max(width, height) > defaults.MAX_TEXTURE_SIZE:  # no texture holds it: refused before reading
        raise GLError(GL_INVALID_VALUE, f"a {width}x{height} copy is larger than any texture")
    return framebuffer._window(current_context().read_color(), int(x), int(y), int(width), int(height))


@outside_begin_end
def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border) -> None:  # noqa: A002
    """Define a 2D texture image from the framebuffer block at (x, y) (as glTexImage2D of GL_RGBA)."""
    block = _framebuffer_block(x, y, width, height)
    tracker().textures.tex_image(target, level, internalformat, width, height, border, GL_RGBA,
                                 GL_UNSIGNED_BYTE, block, _COPY_UNPACK)


@outside_begin_end
def glCopyTexImage1D(target, level, internalformat, x, y, width, border) -> None:  # noqa: A002
    """Define a 1D texture image from the framebuffer row at (x, y)."""
    block = _framebuffer_block(x, y, width, 1)
    tracker().textures.tex_image(target, level, internalformat, width, 1, border, GL_RGBA, GL_UNSIGNED_BYTE,
                                 block, _COPY_UNPACK, dims=1)


@outside_begin_end
def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height) -> None:  # noqa: A002
    """Replace part of a 2D texture image by the framebuffer block at (x, y)."""
    block = _framebuffer_block(x, y, width, height)
    tracker().textures.tex_sub_image(target, level, xoffset, yoffset, width, height, GL_RGBA, GL_UNSIGNED_BYTE,
                                     block, _COPY_UNPACK)


@outside_begin_end
def glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height) -> None:  # noqa: A002
    """Replace part of image ``zoffset`` of a 3D texture level by the framebuffer block at (x, y)."""
    block = _framebuffer_block(x, y, width, height)
    tracker().textures.tex_sub_image(target, level, xoffset, yoffset, width, height, GL_RGBA, GL_UNSIGNED_BYTE,
                                     block, _COPY_UNPACK, dims=3, zoffset=zoffset, depth=1)


@outside_begin_end
def glCopyTexSubImage1D(target, level, xoffset, x, y, width) -> None:  # noqa: A002
    """Replace part of a 1D texture image by the framebuffer row at (x, y)."""
    block = _framebuffer_block(x, y, width, 1)
    tracker().textures.tex_sub_image(target, level, xoffset, 0, width, 1, GL_RGBA, GL_UNSIGNED_BYTE, block,
                                     _COPY_UNPACK, dims=1)


# -- PyOpenGL's typed forms --------------------------------------------------------------------
_SUFFIXES = {"b": GL_BYTE, "d": GL_DOUBLE, "f": GL_FLOAT, "i": GL_INT, "s": GL_SHORT,
             "ub": GL_UNSIGNED_BYTE, "ui": GL_UNSIGNED_INT, "us": GL_UNSIGNED_SHORT}
_IMAGE_DTYPES = {GL_BYTE: np.int8, GL_FLOAT: np.float32, GL_INT: np.int32, GL_SHORT: np.int16,
                 GL_UNSIGNED_BYTE: np.uint8, GL_UNSIGNED_INT: np.uint32, GL_UNSIGNED_SHORT: np.uint16}


def _typed_get_tex_image(name: str, default_type: int):
    def get(target, level, format, type=default_type, array=None, outputType=bytes):  # noqa: A002,N803
        if type == GL_DOUBLE:
            tracker().record_error(GLError(GL_INVALID_ENUM, f"{name}: GL_DOUBLE is not a pixel type"))
            return None
        return glGetTexImage(target, level, format, type, array, outputType)

    get.__name__ = get.__qualname__ = name
    get.__doc__ = f"PyOpenGL's {name}: glGetTexImage with the type of the suffix."
    return get


def _image_array(pixels, gl_type: int, dims: int) -> np.ndarray:
    """The pixels as an array whose first ``dims`` axes give the image's size (TypeError otherwise)."""
    try:
        a = np.ascontiguousarray(pixels, dtype=_IMAGE_DTYPES[gl_type])
    except (TypeError, ValueError) as error:
        raise TypeError(f"the pixels must be a numeric array, not {type(pixels).__name__} ({error})") from None
    if a.ndim < dims:
        raise TypeError(f"the pixels must be an array of at least {dims} dimensions (its shape gives the size), "
                        f"not one of shape {a.shape}")
    return a


def _typed_tex_image(name: str, dims: int, gl_type: int):
    from glfixed.gl import texture

    def tex_image(target, level, internalformat, border, format, pixels) -> None:  # noqa: A002
        a = _image_array(pixels, gl_type, dims)
        if dims == 1:
            return texture.glTexImage1D(target, level, internalformat, a.shape[0], border, format, gl_type, a)
        if dims == 3:
            return texture.glTexImage3D(target, level, internalformat, a.shape[0], a.shape[1], a.shape[2], border,
                                        format, gl_type, a)
        return texture.glTexImage2D(target, level, internalformat, a.shape[0], a.shape[1], border, format, gl_type, a)

    tex_image.__name__ = tex_image.__qualname__ = name
    tex_image.__doc__ = f"PyOpenGL's {name}: the size from the array's shape, the type from the suffix."
    return tex_image


def _typed_tex_sub_image(name: str, dims: int, gl_type: int):
    from glfixed.gl import texture

    def tex_sub_image(target, level, *args) -> None:
        if len(args) != dims + 2:
            raise TypeError(f"{name} takes target, level, {dims} offsets, format and pixels")
        *offsets, format, pixels = args  # noqa: A001
        a = _image_array(pixels, gl_type, dims)
        if dims == 1:
            return texture.glTexSubImage1D(target, level, offsets[0], a.shape[0], format, gl_type, a)
        if dims == 3:
            return texture.glTexSubImage3D(target, level, *offsets[:3], a.shape[0], a.shape[1], a.shape[2], format,
                                           gl_type, a)
        return texture.glTexSubImage2D(target, level, offsets[0], offsets[1], a.shape[0], a.shape[1], format,
                                       gl_type, a)

    tex_sub_image.__name__ = tex_sub_image.__qualname__ = name
    tex_sub_image.__doc__ = f"PyOpenGL's {name}: the size from the array's shape, the type from the suffix."
    return tex_sub_image


_exports: dict[str, object] = {}
for _suffix, _type in _SUFFIXES.items():
    _exports["glGetTexImage" + _suffix] = _typed_get_tex_image("glGetTexImage" + _suffix, _type)
    if _suffix != "d":
        for _dims in (1, 2, 3):
            _exports[f"glTexImage{_dims}D{_suffix}"] = _typed_tex_image(f"glTexImage{_dims}D{_suffix}", _dims, _type)
            _exports[f"glTexSubImage{_dims}D{_suffix}"] = _typed_tex_sub_image(
                f"glTexSubImage{_dims}D{_suffix}", _dims, _type)
globals().update(_exports)

__all__ = [
    "glGetTexImage", "glCopyTexImage1D", "glCopyTexImage2D", "glCopyTexSubImage1D", "glCopyTexSubImage2D",
    "glCopyTexSubImage3D",
    *_exports,
]
