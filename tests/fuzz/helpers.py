"""Helpers a fuzzed call may go through, on either side; a printed snippet imports them too.

Most calls are spelt the same for glfixed.gl and PyOpenGL.  These cover the rest:

* PyOpenGL refuses some invalid arguments in Python before GL sees them (an
  unknown ``pname`` to ``glGetFloatv`` is a ``KeyError``, a negative count a
  ``ValueError``); the helpers then call PyOpenGL's raw entry point, so Mesa
  judges the call and records its GL error;
* a few commands take their arguments in another form in PyOpenGL
  (``glCallLists(n, type, lists)``);
* ``glReadPixels`` results are decoded by GL's pack rules on both sides into
  ``(height, width, components)`` arrays of [0, 1] values.

Each helper takes the side's own function first: ``helper(glGetFloatv, pname)``.
"""

from __future__ import annotations

import ctypes
import os
import functools

import numpy as np

from glfixed import constants as C

_TYPE_DTYPES = {
    C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16, C.GL_SHORT: np.int16,
    C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32, C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64,
}


def data(dtype: str, shape: tuple[int, ...], seed: int, lo: float = 0.0, hi: float = 1.0) -> np.ndarray:
    """Reproducible client data: uniform in [lo, hi] (integers: the whole range of the type when lo = hi = 0)."""
    rng = np.random.default_rng(seed)
    kind = np.dtype(dtype)
    if kind.kind == "f":
        return rng.uniform(lo, hi, size=shape).astype(kind)
    if (lo, hi) in ((0.0, 1.0), (0, 1)):
        info = np.iinfo(kind)
        return rng.integers(info.min, info.max, size=shape, endpoint=True, dtype=kind)
    return rng.integers(int(lo), int(hi), size=shape, endpoint=True).astype(kind)


def is_mesa(fn) -> bool:
    """Whether ``fn`` is PyOpenGL's (a wrapper object or one of its Python functions) rather than glfixed's."""
    module = getattr(fn, "__module__", None) or type(fn).__module__
    return module.startswith("OpenGL") or type(fn).__module__.startswith("OpenGL")


@functools.cache
def _entry(name: str):
    """The C entry point ``name`` itself (no PyOpenGL wrapper), with GL's return type."""
    from OpenGL.platform import PLATFORM

    entry = getattr(PLATFORM.GL, name)
    entry.restype = (ctypes.c_ubyte if name.startswith("glIs") else ctypes.c_uint if name in ("glGetError", "glGenLists")
                     else None)
    return entry


def _raw(fn):
    """Call ``fn``'s C entry point with ints and pointers."""
    entry = _entry(_name(fn))

    def call(*args):
        return entry(*[_c(a) for a in args])

    return call


def _c(value):
    if isinstance(value, bool) or not isinstance(value, int):
        return value
    return ctypes.c_uint(value) if value >= 2**31 else ctypes.c_int(value)


class Unsized(np.ndarray):
    """A raw query's whole output buffer: how many of its values GL wrote is unknown."""


def _raw_query(fn, args: tuple, name: str):
    kind = (ctypes.c_double if name.endswith(("dv", "Doublev")) else ctypes.c_float if name.endswith(("fv", "Floatv"))
            else ctypes.c_ubyte if name.endswith("Booleanv") else ctypes.c_int)
    buffer = (kind * 16)()
    _raw(fn)(*args, buffer)
    return np.array(buffer).view(Unsized)


#: (query, arguments) -> how many values Mesa writes, learnt from PyOpenGL the first time
_sizes: dict[tuple, int] = {}


def get(fn, *args):
    """A glGet*/glIs* query.  On Mesa, an argument PyOpenGL cannot size goes to the raw entry
    point; a query asked before goes there too, into a buffer of the size PyOpenGL gave."""
    if not is_mesa(fn):
        return fn(*args)
    name = _name(fn)
    key = (name, *map(int, args))
    n = _sizes.get(key)
    if n is not None:
        return _raw_query(fn, args, name)[:n] if n else bool(_raw(fn)(*args))
    if os.environ.get("FUZZ_RAW_GET"):
        return _raw_query(fn, args, name)
    try:
        result = fn(*args)
    except (KeyError, TypeError, ValueError):
        return _raw_query(fn, args, name)
    _sizes[key] = 0 if name.startswith("glIs") else int(np.size(result))
    return result


def fast_query(fn, args: tuple):
    """A closure that repeats the query ``fn(*args)`` straight through the C entry point, once
    :func:`get` has learnt how many values it returns (None until then)."""
    name = _name(fn)
    key = (name, *map(int, args))
    n = _sizes.get(key)
    if n is None:
        return None
    entry, cargs = _entry(name), [_c(a) for a in args]
    if n == 0:
        return lambda: bool(entry(*cargs))
    kind = (ctypes.c_double if name.endswith(("dv", "Doublev")) else ctypes.c_float if name.endswith(("fv", "Floatv"))
            else ctypes.c_ubyte if name.endswith("Booleanv") else ctypes.c_int)
    buffer = (kind * 16)()
    view = np.frombuffer(buffer, dtype=np.dtype(kind))

    def query():
        entry(*cargs, buffer)
        return view[:n].copy()

    return query


def _name(fn) -> str:
    name = getattr(fn, "__name__", None)
    if not name:
        base = getattr(fn, "baseFunction", None) or getattr(fn, "wrappedOperation", None)
        name = getattr(base, "__name__", None) or type(fn).__name__
    return name


def gen(fn, n: int):
    """glGenTextures / glGenLists with any n (PyOpenGL refuses a negative one itself)."""
    if is_mesa(fn) and _name(fn) == "glGenTextures" and n < 0:
        return _raw(fn)(n, None)
    return fn(n)


def delete_textures(fn, n: int, names: tuple[int, ...]):
    """glDeleteTextures(n, names), n possibly negative."""
    if is_mesa(fn):
        array = (ctypes.c_uint * max(len(names), 1))(*names)
        return _raw(fn)(n, array)
    return fn(n, list(names))


def call_lists(fn, n: int, type_: int, names: tuple[int, ...]):
    """glCallLists(n, type, lists) with the names stored as ``type``."""
    width = {C.GL_2_BYTES: 2, C.GL_3_BYTES: 3, C.GL_4_BYTES: 4}.get(int(type_))
    if width:  # big-endian bytes per name
        raw = b"".join(int(name).to_bytes(width, "big") for name in names) + bytes(8)
    else:
        dtype = _TYPE_DTYPES.get(int(type_), np.uint8)
        raw = np.asarray(names, dtype=np.int64).astype(dtype).tobytes() + bytes(8)
    if is_mesa(fn):
        buffer = (ctypes.c_ubyte * len(raw)).from_buffer_copy(raw)
        return _raw(fn)(n, type_, buffer)
    return fn(n, type_, raw)


_READ_COMPONENTS = {C.GL_RGBA: 4, C.GL_BGRA: 4, C.GL_RGB: 3, C.GL_BGR: 3, C.GL_RED: 1, C.GL_GREEN: 1, C.GL_BLUE: 1,
                    C.GL_ALPHA: 1, C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2, C.GL_DEPTH_COMPONENT: 1}


def _pack_state(getter) -> tuple[int, int, int, int]:
    """The pack state (the defaults where the query fails: inside glBegin/glEnd, where glReadPixels fails too)."""
    values = [getter(p) for p in (C.GL_PACK_ALIGNMENT, C.GL_PACK_ROW_LENGTH, C.GL_PACK_SKIP_ROWS, C.GL_PACK_SKIP_PIXELS)]
    return tuple(int(v) if v is not None else d for v, d in zip(values, (4, 0, 0, 0)))


#: the types PyOpenGL's glReadPixels allocates for (it raises KeyError, before touching GL, for others)
_PYOPENGL_READ_TYPES = frozenset({0x1400, 0x1401, 0x1402, 0x1403, 0x1404, 0x1405, 0x1406, 0x140A, 0x1A00,
                                  *range(0x8032, 0x8037), *range(0x8362, 0x8369)})


def _pyopengl_pack_setup() -> None:
    """What PyOpenGL's glReadPixels does before the call (setupDefaultTransferMode, rankPacking(3)):
    swap bytes and LSB first to 0, the 3D pack parameters to 0 and the alignment to 1.  The row
    length and skips stay as they are."""
    from OpenGL.raw.GL.VERSION import GL_1_1

    for pname, value in ((C.GL_PACK_SWAP_BYTES, 0), (C.GL_PACK_LSB_FIRST, 0), (C.GL_PACK_SKIP_IMAGES, 0),
                         (C.GL_PACK_IMAGE_HEIGHT, 0), (C.GL_PACK_ALIGNMENT, 1)):
        GL_1_1.glPixelStorei(pname, value)


def read_pixels(fn, x: int, y: int, width: int, height: int, format_: int, type_: int):
    """glReadPixels as a PyOpenGL program makes it, decoded by GL's pack rules (GL 2.1 section 4.3.2)
    into (height, width, n) values in [0, 1].

    Mesa gets PyOpenGL's wrapper's pack set-up, then the C entry point with a buffer of
    the size the pack rules give (PyOpenGL's own is too small once a row length or skip
    is set); glfixed's result (bytes for GL_UNSIGNED_BYTE, an array for GL_FLOAT) is
    read by the same rules, from the pack state after the call.
    """
    mesa = is_mesa(fn)
    if mesa and int(type_) in _PYOPENGL_READ_TYPES:
        _pyopengl_pack_setup()
    result = None if mesa else fn(x, y, width, height, format_, type_)
    if mesa:
        from OpenGL import GL

        alignment, row_length, skip_rows, skip_pixels = _pack_state(lambda p: GL.glGetIntegerv(p))
    else:
        from glfixed.gl import glGetIntegerv

        alignment, row_length, skip_rows, skip_pixels = _pack_state(glGetIntegerv)
    n = _READ_COMPONENTS.get(int(format_), 4)
    size = 4 if int(type_) == C.GL_FLOAT else 1
    per_row = (row_length or max(width, 0)) * n * size
    stride = per_row if size >= alignment else -(-per_row // alignment) * alignment
    # rows may overlap (a row length below the width): the last row ends at its start plus the
    # skipped and read pixels; Mesa writes exactly that far
    last_row_end = (skip_rows + max(height, 1) - 1) * stride + (skip_pixels + max(width, 0)) * n * size
    extent = max((skip_rows + max(height, 0)) * stride, last_row_end) + 64
    if mesa:
        buffer = (ctypes.c_ubyte * extent)()
        _raw(fn)(x, y, width, height, format_, type_, buffer)
        raw = bytes(buffer)
    else:
        if result is None:
            return None
        raw = np.ascontiguousarray(result).tobytes() if isinstance(result, np.ndarray) else bytes(result)
        raw += bytes(max(0, extent - len(raw)))
    if width <= 0 or height <= 0:
        return np.zeros((max(height, 0), max(width, 0), n))
    dtype = np.float32 if size == 4 else np.uint8
    rows = []
    for r in range(height):
        start = (skip_rows + r) * stride + skip_pixels * n * size
        rows.append(np.frombuffer(raw, dtype=dtype, count=width * n, offset=start).reshape(width, n))
    out = np.array(rows, dtype=np.float64)
    return out if size == 4 else out / 255.0


#: client arrays handed to Mesa's raw entry points, kept alive until the next sequence
_alive: list[np.ndarray] = []


def forget_arrays() -> None:
    _alive.clear()


def pointer(fn, *args):
    """A gl*Pointer or glDrawElements call; on Mesa, what PyOpenGL refuses (an invalid type
    it cannot map to an array type) goes to the raw entry point with the array's address."""
    if not is_mesa(fn):
        return fn(*args)
    try:
        return fn(*args)
    except (KeyError, TypeError, ValueError, AttributeError):
        array = np.ascontiguousarray(args[-1])
        _alive.append(array)
        return _raw(fn)(*args[:-1], ctypes.c_void_p(array.ctypes.data))


def pad_color(fn, *args):
    """A three-value colour as Mesa should read it through PyOpenGL: (r, g, b, 1)."""
    if not is_mesa(fn):
        return fn(*args)
    return fn(*[(*a, 1.0) if isinstance(a, tuple) and len(a) == 3 else a for a in args])


def checker(get_error):
    """``check(n, thunk, ask=True)``: run one step of a snippet and print what it did."""

    def check(n, thunk, ask: bool = True):
        result = thunk()
        shown = "" if result is None else f" -> {np.asarray(result).reshape(-1).tolist() if not isinstance(result, bytes) else result!r}"
        print(f"{n:>3}{shown}" + (f"  error {int(get_error()):#06x}" if ask else ""))
        return result

    return check


def read_image(width: int, height: int) -> bytes:
    """Mesa's colour buffer, RGBA bytes bottom row first, with the pack state reset first."""
    from OpenGL import GL

    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
    for pname in (GL.GL_PACK_ROW_LENGTH, GL.GL_PACK_SKIP_ROWS, GL.GL_PACK_SKIP_PIXELS):
        GL.glPixelStorei(pname, 0)
    return bytes(GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE))


def mesa_error() -> int:
    return int(_entry("glGetError")())


def raw_image(fn, *args):
    """glTexImage*/glTexSubImage* through the C entry point on Mesa: PyOpenGL's image wrappers
    set GL_PACK_ALIGNMENT (and more) themselves before each call, which is PyOpenGL's doing, not GL's."""
    if not is_mesa(fn):
        return fn(*args)
    pixels = None if args[-1] is None else np.ascontiguousarray(args[-1])  # alive until the call returns
    return _raw(fn)(*args[:-1], None if pixels is None else ctypes.c_void_p(pixels.ctypes.data))


def polygon_stipple(fn):
    """glGetPolygonStipple as the client memory GL writes under the pack state (PyOpenGL answers
    128 signed bytes): on Mesa a buffer large enough for any pack state the table sets, compared
    over the bytes glfixed returns."""
    if is_mesa(fn):
        buffer = (ctypes.c_ubyte * 4096)()
        _raw(fn)(buffer)
        return np.frombuffer(bytes(buffer), dtype=np.uint8).astype(np.float64).view(Unsized)
    result = fn()
    return None if result is None else np.asarray(result).astype(np.uint8).reshape(-1).astype(np.float64)


def clip_plane(fn, plane: int):
    """glGetClipPlane: four doubles (PyOpenGL sizes it; the state dump asks it often)."""
    if is_mesa(fn):
        buffer = (ctypes.c_double * 4)()
        _raw(fn)(int(plane), buffer)
        return np.frombuffer(bytes(buffer), dtype=np.float64).copy()
    result = fn(plane)
    return None if result is None else np.asarray(result, dtype=np.float64).reshape(-1)
