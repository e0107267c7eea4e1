"""The raster position and pixel rectangles: glRasterPos*, glWindowPos*, glBitmap,
glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer*, glPixelMap* (GL 2.1
sections 2.13, 3.6, 3.7, 4.3), with PyOpenGL's names and signatures.

``glBitmap(w, h, xorig, yorig, xmove, ymove, bitmap)`` takes ``bytes``, a numpy
array or a sequence of byte values (``None`` draws nothing and still moves the
raster position); ``glDrawPixels(w, h, format, type, pixels)`` takes ``bytes``, a
numpy array (converted to ``type`` by value, as PyOpenGL does) or a nested
sequence.  The typed forms ``glDrawPixelsub(format, pixels)`` ... take the width
and height from the array's first two dimensions, as PyOpenGL does.  Inside a
display list both keep the image as it was unpacked at compile time (GL 2.1
section 5.4).  ``glWindowPos*ARB`` and ``glWindowPos*MESA`` are the same commands.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import outside_begin_end, tracker
from glfixed.tracker.pixels import unpack_bitmap
from glfixed.tracker.textures import PIXEL_DTYPES

__all__ = [
    "glRasterPos", "glWindowPos", "glBitmap", "glDrawPixels", "glCopyPixels", "glPixelZoom",
    "glPixelTransferf", "glPixelTransferi", "glPixelMapfv", "glPixelMapuiv", "glPixelMapusv",
    "glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv",
]


# -- the raster position ---------------------------------------------------------------
@outside_begin_end
def _raster_pos(x: float, y: float, z: float = 0.0, w: float = 1.0) -> None:
    tracker().pixels.raster_pos(x, y, z, w)


@outside_begin_end
def _window_pos(x: float, y: float, z: float = 0.0) -> None:
    tracker().pixels.window_pos(x, y, z)


def _scalar_forms(prefix: str, command, sizes: tuple[int, ...], suffixes: tuple[str, ...] = ("",)) -> None:
    """Define ``prefix{size}{s,i,f,d}[v]{suffix}`` in this module, all calling ``command``."""
    for size in sizes:
        for kind in "sifd":
            def scalar(*args, _size=size):
                if len(args) != _size:
                    raise TypeError(f"{prefix}{_size}: takes {_size} arguments, got {len(args)}")
                command(*(float(a) for a in args))

            def vector(v, _size=size):
                values = [float(a) for a in np.asarray(v, dtype=np.float64).reshape(-1)[:_size]]
                if len(values) != _size:
                    raise TypeError(f"{prefix}{_size}v: needs {_size} values")
                command(*values)

            for suffix in suffixes:
                for name, fn in ((f"{prefix}{size}{kind}{suffix}", scalar), (f"{prefix}{size}{kind}v{suffix}", vector)):
                    fn = _named(fn, name)
                    globals()[name] = fn
                    __all__.append(name)


def _named(fn, name: str):
    def named(*args):
        return fn(*args)

    named.__name__ = named.__qualname__ = name
    return named


_scalar_forms("glRasterPos", _raster_pos, (2, 3, 4))
_scalar_forms("glWindowPos", _window_pos, (2, 3), ("", "ARB", "MESA"))


def _window_pos4_mesa(x: float, y: float, z: float, w: float) -> None:
    # GL_MESA_window_pos: w is the raster position's clip w; only x, y, z place it
    _window_pos(x, y, z)


_scalar_forms("glWindowPos", _window_pos4_mesa, (4,), ("MESA",))


def glRasterPos(*args) -> None:
    """PyOpenGL's polymorphic form: ``glRasterPos(x, y[, z[, w]])`` or ``glRasterPos(seq)``."""
    values = args[0] if len(args) == 1 else args
    _raster_pos(*(float(v) for v in np.asarray(values, dtype=np.float64).reshape(-1)))


def glWindowPos(*args) -> None:
    """``glWindowPos(x, y[, z])`` or ``glWindowPos(seq)``."""
    values = args[0] if len(args) == 1 else args
    _window_pos(*(float(v) for v in np.asarray(values, dtype=np.float64).reshape(-1)))


# -- bitmaps -------------------------------------------------------------------------------
@outside_begin_end
def bitmap_mask(width: int, height: int, xorig: float, yorig: float, xmove: float, ymove: float,
                mask: np.ndarray) -> None:
    """glBitmap with the image already unpacked: ``mask`` (height, width) bool, row 0 at
    the bottom.  This is what a display list records (and what GLUT's fonts call)."""
    tracker().pixels.bitmap(int(width), int(height), xorig, yorig, xmove, ymove, mask)


def glBitmap(width: int, height: int, xorig: float, yorig: float, xmove: float, ymove: float, bitmap) -> None:
    """Draw a bitmap at the raster position in the raster colour and move the raster
    position by (xmove, ymove) (GL 2.1 section 3.7)."""
    t = tracker()
    if int(width) < 0 or int(height) < 0:  # nothing to unpack: GL_INVALID_VALUE when it runs (or at glCallList)
        bitmap_mask(width, height, xorig, yorig, xmove, ymove, np.zeros((0, 0), bool))
        return
    try:
        mask = unpack_bitmap(int(width), int(height), bitmap, t.pixel_store)
    except GLError as error:
        t.record_error(error)
        return
    bitmap_mask(width, height, xorig, yorig, xmove, ymove, mask)


# -- pixel rectangles ----------------------------------------------------------------------
@outside_begin_end
def _draw_image(kind: str, image: np.ndarray) -> None:
    tracker().pixels.draw_pixels(kind, image)


def glDrawPixels(width: int, height: int, format: int, type: int, pixels) -> None:  # noqa: A002
    """Draw an image at the raster position (GL 2.1 section 3.6): colour formats, depth
    (GL_DEPTH_COMPONENT) or stencil indices, unpacked by glPixelStore, converted and
    passed through glPixelTransfer, zoomed by glPixelZoom."""
    t = tracker()
    try:
        if t.vertices.inside_begin_end:
            raise GLError(GL_INVALID_OPERATION, "glDrawPixels between glBegin and glEnd")
        kind, image = t.pixels.unpack_draw_pixels(int(width), int(height), int(format), int(type), pixels)
    except GLError as error:
        t.record_error(error)
        return
    _draw_image(kind, image)


def _typed_draw_pixels(type_: int, name: str):
    def draw(format: int, pixels) -> None:  # noqa: A002
        array = np.asarray(pixels, dtype=PIXEL_DTYPES[type_])
        width, height = (array.shape + (1, 1))[:2]  # PyOpenGL: dimensions()[0] and [1]
        glDrawPixels(width, height, format, type_, array)

    draw.__name__ = draw.__qualname__ = name
    draw.__doc__ = f"glDrawPixels(width, height, format, {name[12:]} pixels) with the size taken from the array"
    return draw


_TYPE_SUFFIXES = {"b": GL_BYTE, "ub": GL_UNSIGNED_BYTE, "s": GL_SHORT, "us": GL_UNSIGNED_SHORT,
                  "i": GL_INT, "ui": GL_UNSIGNED_INT, "f": GL_FLOAT}
for _suffix, _type in _TYPE_SUFFIXES.items():
    globals()[f"glDrawPixels{_suffix}"] = _typed_draw_pixels(_type, f"glDrawPixels{_suffix}")
    __all__.append(f"glDrawPixels{_suffix}")


@outside_begin_end
def glCopyPixels(x: int, y: int, width: int, height: int, type: int) -> None:  # noqa: A002
    """Copy a block of the colour (GL_COLOR) or depth (GL_DEPTH) buffer to the raster
    position, through pixel transfer and zoom, as glDrawPixels draws."""
    tracker().pixels.copy_pixels(int(x), int(y), int(width), int(height), int(type))


@outside_begin_end
def glPixelZoom(xfactor: float, yfactor: float) -> None:
    tracker().pixels.set_zoom(xfactor, yfactor)


@outside_begin_end
def glPixelTransferf(pname: int, param: float) -> None:
    tracker().pixels.set_transfer(int(pname), param)


glPixelTransferi = glPixelTransferf


def _pixel_map(name: str, scale: float):
    @outside_begin_end
    def pixel_map(map: int, mapsize: int, values=None) -> None:  # noqa: A002
        # PyOpenGL accepts glPixelMapfv(map, values) too
        if values is None:
            values, mapsize = mapsize, None
        flat = np.asarray(values, dtype=np.float64).reshape(-1)
        if mapsize is not None:
            if int(mapsize) > flat.size:
                raise GLError(GL_INVALID_VALUE, f"{name}: mapsize {mapsize} but {flat.size} values")
            flat = flat[: int(mapsize)]
        t = tracker()
        if int(map) in (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S):
            t.pixels.set_map(int(map), flat)  # indices are not scaled
        else:
            t.pixels.set_map(int(map), flat / scale)

    pixel_map.__name__ = pixel_map.__qualname__ = name
    return pixel_map


glPixelMapfv = _pixel_map("glPixelMapfv", 1.0)
glPixelMapuiv = _pixel_map("glPixelMapuiv", 2.0**32 - 1.0)
glPixelMapusv = _pixel_map("glPixelMapusv", 2.0**16 - 1.0)


def _get_pixel_map(name: str, dtype, scale: float):
    @outside_begin_end
    def get_pixel_map(map: int, values=None) -> np.ndarray:  # noqa: A002
        t = tracker()
        table = np.asarray(t.pixels.get_map(int(map)), dtype=np.float64)
        if int(map) not in (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S):
            table = table * scale
        out = np.rint(table) if np.dtype(dtype).kind in "iu" else table
        return out.astype(dtype)

    get_pixel_map.__name__ = get_pixel_map.__qualname__ = name
    return get_pixel_map


glGetPixelMapfv = _get_pixel_map("glGetPixelMapfv", np.float32, 1.0)
glGetPixelMapuiv = _get_pixel_map("glGetPixelMapuiv", np.uint32, 2.0**32 - 1.0)
glGetPixelMapusv = _get_pixel_map("glGetPixelMapusv", np.uint16, 2.0**16 - 1.0)
