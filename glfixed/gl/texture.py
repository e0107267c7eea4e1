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
from glfixed.gl.conversions import mapped_to_int, rounded_to_int
from glfixed.gl.pixels import pyopengl_transfer_mode

__all__ = [
    "glGenTextures", "glDeleteTextures", "glBindTexture", "glIsTexture",
    "glTexImage1D", "glTexImage2D", "glTexImage3D", "glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D",
    "glGenerateMipmap",
    "glTexParameteri", "glTexParameterf", "glTexParameteriv", "glTexParameterfv",
    "glGetTexParameteriv", "glGetTexParameterfv", "glGetTexLevelParameteriv", "glGetTexLevelParameterfv",
    "glTexEnvi", "glTexEnvf", "glTexEnviv", "glTexEnvfv", "glGetTexEnviv", "glGetTexEnvfv",
    "glTexGeni", "glTexGenf", "glTexGend", "glTexGeniv", "glTexGenfv", "glTexGendv",
    "glGetTexGeniv", "glGetTexGenfv", "glGetTexGendv",
    "glBumpMapTextureGLFIXED", "glAreTexturesResident", "glPrioritizeTextures",
]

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


@outside_begin_end
def glAreTexturesResident(*args) -> np.ndarray:
    """PyOpenGL's forms: ``(textures)``, ``(n, textures)``, ``(textures, output)``, ``(n, textures,
    output)``.  Every texture glfixed holds is resident, so all entries are GL_TRUE; a name that
    is no texture records GL_INVALID_VALUE."""
    if len(args) == 3 or (len(args) == 2 and np.isscalar(args[0])):
        names = np.asarray(args[1], dtype=np.int64).reshape(-1)[: int(args[0])]
    elif len(args) in (1, 2):
        names = np.asarray(args[0], dtype=np.int64).reshape(-1)
    else:
        raise TypeError("glAreTexturesResident takes 1 to 3 arguments")
    t = tracker()
    if any(name == 0 or not t.textures.is_texture(int(name)) for name in names):
        raise GLError(GL_INVALID_VALUE, "glAreTexturesResident: not a texture")
    return np.ones(len(names), dtype=np.uint8)


@outside_begin_end
def glPrioritizeTextures(n: int, textures, priorities) -> None:
    """Set residence priorities (clamped to [0, 1]); they change nothing glfixed draws."""
    if int(n) < 0:
        raise GLError(GL_INVALID_VALUE, f"glPrioritizeTextures: n = {n} is negative")
    names = np.asarray(textures, dtype=np.int64).reshape(-1)[: int(n)]
    values = np.asarray(priorities, dtype=np.float64).reshape(-1)[: int(n)]
    tracker().textures.prioritize(names, values)


# -- images -----------------------------------------------------------------------------
@outside_begin_end
def glTexImage1D(target, level, internalformat, width, border, format, type, pixels) -> None:  # noqa: A002
    pyopengl_transfer_mode()
    t = tracker()
    t.textures.tex_image(target, level, internalformat, width, 1, border, format, type, pixels, t.pixel_store, dims=1)


@outside_begin_end
def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels) -> None:  # noqa: A002
    pyopengl_transfer_mode()
    t = tracker()
    t.textures.tex_image(target, level, internalformat, width, height, border, format, type, pixels, t.pixel_store)


@outside_begin_end
def glTexSubImage1D(target, level, xoffset, width, format, type, pixels) -> None:  # noqa: A002
    pyopengl_transfer_mode()
    t = tracker()
    t.textures.tex_sub_image(target, level, xoffset, 0, width, 1, format, type, pixels, t.pixel_store, dims=1)


@outside_begin_end
def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels) -> None:  # noqa: A002
    pyopengl_transfer_mode()
    t = tracker()
    t.textures.tex_sub_image(target, level, xoffset, yoffset, width, height, format, type, pixels, t.pixel_store)


@outside_begin_end
def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type, pixels) -> None:  # noqa: A002
    """A 3D texture image (GL 1.2): ``depth`` images of ``height`` rows, image 0 at r = 0."""
    pyopengl_transfer_mode()
    t = tracker()
    t.textures.tex_image(target, level, internalformat, width, height, border, format, type, pixels, t.pixel_store,
                         dims=3, depth=depth)


@outside_begin_end
def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels) -> None:  # noqa: A002
    pyopengl_transfer_mode()
    t = tracker()
    t.textures.tex_sub_image(target, level, xoffset, yoffset, width, height, format, type, pixels, t.pixel_store,
                             dims=3, zoffset=zoffset, depth=depth)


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
    """GL 2.1 6.1.2: colours map linearly to the integer range, the rest round (glfixed.gl.conversions)."""
    if isinstance(value, tuple):
        if pname in _COLOR_PNAMES:
            return mapped_to_int(value).astype(np.int32)
        return rounded_to_int(value).astype(np.int32)
    return int(rounded_to_int(float(value)))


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
    value = tracker().textures.get_tex_env(target, pname)
    if int(pname) == GL_TEXTURE_LOD_BIAS and not isinstance(value, tuple):
        return int(np.trunc(np.float32(value)))  # Mesa truncates the bias (measured: 0.5 reads 0)
    return _as_int(int(pname), value)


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
