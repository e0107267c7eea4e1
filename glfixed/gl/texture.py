"""Texture objects, images, parameters, the texture environment, texgen, and GLU's mipmap builders.

PyOpenGL-compatible signatures.  ``glGenTextures(1)`` returns an ``int``;
``glGenTextures(n > 1)`` a ``uint32`` array.  Pixel data may be a numpy array
(converted to ``type`` by value, as PyOpenGL does), ``bytes``-like, a nested
sequence, or ``None`` (allocate).  The unpack state set by ``glPixelStorei``
(ALIGNMENT, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS) is honoured.

Extension: ``glBumpMapTextureGLFIXED(name, scale=1.0)`` makes the 2D texture
object ``name`` (0: none) the height map of ``glEnable(GL_BUMP_MAP_GLFIXED)``;
the height is the texture's first channel (L of a LUMINANCE map) times
``scale``.  Bump mapping is per fragment.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import outside_begin_end, tracker
from glfixed.tracker import defaults
from glfixed.tracker.textures import PIXEL_DTYPES, box_downsample, to_base_format, unpack_pixels

# same values as glfixed.glu (kept here so glfixed.glu may re-export this module)
_GLU_INVALID_ENUM = 100900
_GLU_INVALID_VALUE = 100901

__all__ = [
    "glGenTextures", "glDeleteTextures", "glBindTexture", "glIsTexture",
    "glTexImage1D", "glTexImage2D", "glTexSubImage1D", "glTexSubImage2D", "glGenerateMipmap",
    "glTexParameteri", "glTexParameterf", "glTexParameteriv", "glTexParameterfv",
    "glGetTexParameteriv", "glGetTexParameterfv", "glGetTexLevelParameteriv", "glGetTexLevelParameterfv",
    "glTexEnvi", "glTexEnvf", "glTexEnviv", "glTexEnvfv", "glGetTexEnviv", "glGetTexEnvfv",
    "glTexGeni", "glTexGenf", "glTexGend", "glTexGeniv", "glTexGenfv", "glTexGendv",
    "glGetTexGeniv", "glGetTexGenfv", "glGetTexGendv",
    "glBumpMapTextureGLFIXED", "gluBuild1DMipmaps", "gluBuild2DMipmaps",
]

_INT_MAX = 2**31 - 1
_COLOR_PNAMES = (GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_ENV_COLOR)


def _int_color(params) -> np.ndarray:
    """GL's mapping of integer colour components to [-1, 1] (GL 2.1 table 2.9)."""
    v = np.asarray(params, dtype=np.float64).reshape(-1)
    return (2.0 * v + 1.0) / (2.0**32 - 1.0)


# -- names ------------------------------------------------------------------------------
@outside_begin_end
def glGenTextures(n: int) -> int | np.ndarray:
    """``n`` unused texture names: an int for n = 1, a uint32 array otherwise."""
    names = tracker().textures.gen(n)
    if int(n) == 1:
        return names[0]
    return np.array(names, dtype=np.uint32)


@outside_begin_end
def glDeleteTextures(*args) -> None:
    """``glDeleteTextures(names)`` or ``glDeleteTextures(n, names)``; 0 and unknown names are ignored."""
    if len(args) == 2:
        n, names = int(args[0]), args[1]
        if n < 0:
            raise GLError(GL_INVALID_VALUE, f"glDeleteTextures: n = {n} is negative")
        names = np.asarray(names, dtype=np.int64).reshape(-1)[:n]
    elif len(args) == 1:
        names = np.asarray(args[0], dtype=np.int64).reshape(-1)
    else:
        raise TypeError("glDeleteTextures(names) or glDeleteTextures(n, names)")
    tracker().textures.delete([int(x) for x in names])


@outside_begin_end
def glBindTexture(target: int, texture: int) -> None:
    tracker().textures.bind(target, texture)


@outside_begin_end
def glIsTexture(texture: int) -> bool:
    return tracker().textures.is_texture(texture)


# -- images -----------------------------------------------------------------------------
@outside_begin_end
def glTexImage1D(target, level, internalformat, width, border, format, type, pixels) -> None:  # noqa: A002
    t = tracker()
    t.textures.tex_image(target, level, internalformat, width, 1, border, format, type, pixels, t.pixel_store, dims=1)


@outside_begin_end
def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels) -> None:  # noqa: A002
    t = tracker()
    t.textures.tex_image(target, level, internalformat, width, height, border, format, type, pixels, t.pixel_store)


@outside_begin_end
def glTexSubImage1D(target, level, xoffset, width, format, type, pixels) -> None:  # noqa: A002
    t = tracker()
    t.textures.tex_sub_image(target, level, xoffset, 0, width, 1, format, type, pixels, t.pixel_store, dims=1)


@outside_begin_end
def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels) -> None:  # noqa: A002
    t = tracker()
    t.textures.tex_sub_image(target, level, xoffset, yoffset, width, height, format, type, pixels, t.pixel_store)


@outside_begin_end
def glGenerateMipmap(target: int) -> None:
    tracker().textures.generate_mipmap(target)


# -- parameters -------------------------------------------------------------------------
@outside_begin_end
def glTexParameterf(target: int, pname: int, param: float) -> None:
    tracker().textures.tex_parameter(target, pname, param, scalar=True)


glTexParameteri = glTexParameterf


@outside_begin_end
def glTexParameterfv(target: int, pname: int, params) -> None:
    tracker().textures.tex_parameter(target, pname, params, scalar=False)


@outside_begin_end
def glTexParameteriv(target: int, pname: int, params) -> None:
    values = _int_color(params) if int(pname) == GL_TEXTURE_BORDER_COLOR else params
    tracker().textures.tex_parameter(target, pname, values, scalar=False)


def _as_float(value) -> float | np.ndarray:
    if isinstance(value, tuple):
        return np.array(value, dtype=np.float32)
    return float(value)


def _as_int(pname: int, value) -> int | np.ndarray:
    if isinstance(value, tuple):
        v = np.asarray(value, dtype=np.float64)
        if pname in _COLOR_PNAMES:  # GL 2.1 6.1.2: colours map linearly to the integer range
            return np.round(v * _INT_MAX).astype(np.int32)
        return np.round(v).astype(np.int32)
    return int(round(float(value)))


@outside_begin_end
def glGetTexParameterfv(target: int, pname: int) -> float | np.ndarray:
    return _as_float(tracker().textures.get_tex_parameter(target, pname))


@outside_begin_end
def glGetTexParameteriv(target: int, pname: int) -> int | np.ndarray:
    return _as_int(int(pname), tracker().textures.get_tex_parameter(target, pname))


@outside_begin_end
def glGetTexLevelParameteriv(target: int, level: int, pname: int) -> int:
    return tracker().textures.level_parameter(target, level, pname)


@outside_begin_end
def glGetTexLevelParameterfv(target: int, level: int, pname: int) -> float:
    return float(tracker().textures.level_parameter(target, level, pname))


# -- environment ------------------------------------------------------------------------
@outside_begin_end
def glTexEnvf(target: int, pname: int, param: float) -> None:
    tracker().textures.tex_env(target, pname, param, scalar=True)


glTexEnvi = glTexEnvf


@outside_begin_end
def glTexEnvfv(target: int, pname: int, params) -> None:
    tracker().textures.tex_env(target, pname, params, scalar=False)


@outside_begin_end
def glTexEnviv(target: int, pname: int, params) -> None:
    values = _int_color(params) if int(pname) == GL_TEXTURE_ENV_COLOR else params
    tracker().textures.tex_env(target, pname, values, scalar=False)


@outside_begin_end
def glGetTexEnvfv(target: int, pname: int) -> float | np.ndarray:
    return _as_float(tracker().textures.get_tex_env(target, pname))


@outside_begin_end
def glGetTexEnviv(target: int, pname: int) -> int | np.ndarray:
    return _as_int(int(pname), tracker().textures.get_tex_env(target, pname))


# -- texgen -----------------------------------------------------------------------------
@outside_begin_end
def glTexGenf(coord: int, pname: int, param: float) -> None:
    t = tracker()
    t.textures.tex_gen(coord, pname, param, t.matrices.modelview, scalar=True)


glTexGeni = glTexGend = glTexGenf


@outside_begin_end
def glTexGenfv(coord: int, pname: int, params) -> None:
    """OBJECT_PLANE as given; EYE_PLANE times the inverse of the current modelview (GL 2.1 2.11.4)."""
    t = tracker()
    t.textures.tex_gen(coord, pname, params, t.matrices.modelview, scalar=False)


glTexGeniv = glTexGendv = glTexGenfv


@outside_begin_end
def glGetTexGenfv(coord: int, pname: int) -> float | np.ndarray:
    return _as_float(tracker().textures.get_tex_gen(coord, pname))


@outside_begin_end
def glGetTexGendv(coord: int, pname: int) -> float | np.ndarray:
    value = tracker().textures.get_tex_gen(coord, pname)
    return np.array(value, dtype=np.float64) if isinstance(value, tuple) else float(value)


@outside_begin_end
def glGetTexGeniv(coord: int, pname: int) -> int | np.ndarray:
    return _as_int(int(pname), tracker().textures.get_tex_gen(coord, pname))


# -- extension --------------------------------------------------------------------------
@outside_begin_end
def glBumpMapTextureGLFIXED(name: int, scale: float = 1.0) -> None:
    """Use 2D texture ``name`` (0: none) as the height map of GL_BUMP_MAP_GLFIXED, heights times ``scale``."""
    tracker().textures.bump_map_texture(name, scale)


# -- GLU mipmap builders (SGI libGLU's algorithm) ---------------------------------------
def _nearest_power(value: int) -> int:
    """libGLU's nearestPower: the power of two nearest ``value`` (3 -> 4, 5 -> 4, 6 -> 8)."""
    p = 1
    while value not in (1, 3):
        value >>= 1
        p *= 2
    return p * 4 if value == 3 else p


def _to_type(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """C's float -> integer conversion (truncation toward zero); floats stay floats."""
    if dtype.kind == "f":
        return values.astype(dtype)
    return np.trunc(values).astype(dtype)


def _glu_scale(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """libGLU's scale_internal_<type>: an area-weighted box filter, truncated for integer types.

    Computed in exact arithmetic; libGLU accumulates in single precision, which can
    move a truncated texel of a non-power-of-two image by 1.
    """
    out = box_downsample(image.astype(np.float64), width, height)
    if image.dtype.kind != "f":
        out += 1e-7  # exact averages (a uniform area) must not truncate to one below through rounding
    return _to_type(out, image.dtype)


def _glu_halve(image: np.ndarray) -> np.ndarray:
    """libGLU's halveImage_<type>: 2x2 boxes ((a+b+c+d+2)/4 for integers); 1-wide images by (a+b)/2."""
    h, w = image.shape[:2]
    v = image.astype(np.float64)
    integer = image.dtype.kind != "f"
    if w > 1 and h > 1:
        s = v[0:h:2, 0:w:2] + v[0:h:2, 1:w:2] + v[1:h:2, 0:w:2] + v[1:h:2, 1:w:2]
        return _to_type((s + 2.0) / 4.0 if integer else s / 4.0, image.dtype)
    if w > 1:
        s = v[:, 0:w:2] + v[:, 1:w:2]
    else:
        s = v[0:h:2] + v[1:h:2]
    return _to_type(s / 2.0, image.dtype)


def _build_mipmaps(target, internal_format, width, height, fmt, type_, data, dims: int) -> int:
    t = tracker()
    t.check_outside_begin_end("gluBuild%dDMipmaps" % dims)
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return _GLU_INVALID_VALUE
    fmt, type_, ifmt = int(fmt), int(type_), int(internal_format)
    if fmt not in defaults.PIXEL_FORMATS or type_ not in PIXEL_DTYPES:
        return _GLU_INVALID_ENUM
    if int(target) != (GL_TEXTURE_1D if dims == 1 else GL_TEXTURE_2D):
        return _GLU_INVALID_ENUM
    if ifmt not in defaults.INTERNAL_FORMATS:
        return _GLU_INVALID_VALUE
    raw = unpack_pixels(data, width, height, fmt, type_, t.pixel_store)
    new_w, new_h = _nearest_power(width), _nearest_power(height)
    while max(new_w, new_h) > defaults.MAX_TEXTURE_SIZE:  # closestFit: halve both until a proxy fits
        new_w, new_h = max(1, new_w >> 1), max(1, new_h >> 1)
    image = raw if (new_w, new_h) == (width, height) else _glu_scale(raw, new_w, new_h)
    raws = [image]
    while image.shape[0] > 1 or image.shape[1] > 1:
        image = _glu_halve(image)
        raws.append(image)
    base = defaults.INTERNAL_FORMATS[ifmt]
    t.textures.set_levels(int(target), [to_base_format(r, fmt, base) for r in raws], ifmt)
    return 0


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data) -> int:  # noqa: A002
    """Scale to the nearest powers of two (box filter), then halve by 2x2 boxes to 1x1; 0 or a GLU error."""
    try:
        return _build_mipmaps(target, internalFormat, width, height, format, type, data, dims=2)
    except GLError as error:
        tracker().record_error(error)
        return _GLU_INVALID_VALUE if error.code == GL_INVALID_VALUE else _GLU_INVALID_ENUM


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data) -> int:  # noqa: A002
    """The 1D form of :func:`gluBuild2DMipmaps`."""
    try:
        return _build_mipmaps(target, internalFormat, width, 1, format, type, data, dims=1)
    except GLError as error:
        tracker().record_error(error)
        return _GLU_INVALID_VALUE if error.code == GL_INVALID_VALUE else _GLU_INVALID_ENUM

