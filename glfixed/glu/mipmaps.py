"""GLU's mipmap builders (libGLU's ``mipmap.c``): gluBuild1DMipmaps, gluBuild2DMipmaps,
their ``MipmapLevels`` forms, and gluScaleImage."""

from __future__ import annotations

import sys

import numpy as np

from glfixed.constants import (
    GL_INVALID_VALUE, GL_TEXTURE_1D, GL_TEXTURE_3D, GL_UNPACK_SWAP_BYTES, GLU_INVALID_ENUM, GLU_INVALID_VALUE,
)
from glfixed.errors import GLError
from glfixed.gl._current import tracker
from glfixed.glu.box_scale import c_int32, scale_typed
from glfixed.tracker import defaults
from glfixed.tracker.textures import IMAGE_2D_TARGETS, PIXEL_DTYPES, to_base_format, unpack_pixels

__all__ = ["gluBuild1DMipmaps", "gluBuild2DMipmaps", "gluBuild1DMipmapLevels", "gluBuild2DMipmapLevels",
           "gluScaleImage", "gluBuild3DMipmaps", "gluBuild3DMipmapLevels"]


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


def _glu_scale(image: np.ndarray, width: int, height: int, swap_bytes: bool) -> np.ndarray:
    """libGLU's scale_internal_<type>, which hands exact halvings to halveImage_<type>."""
    if image.shape[:2] == (2 * height, 2 * width):
        return _glu_halve(image)
    return scale_typed(image, width, height, swap_bytes)


def _glu_halve(image: np.ndarray, swapped: bool = False) -> np.ndarray:
    """libGLU's halveImage_<type>: 2x2 boxes ((a+b+c+d+2)/4 for integers); 1-wide images by (a+b)/2.

    As libGLU computes them: GL_FLOAT sums in single precision; GL_INT sums in single
    precision and rounds by + 0.5, and its 1-wide images add the values read as unsigned
    (a negative one counts as 2^32 more), converted to int as x86-64 does.  ``swapped``
    (GL_UNPACK_SWAP_BYTES, halving the client's image): a 1-wide GL_FLOAT image adds its
    elements' bits read as unsigned integers."""
    h, w = image.shape[:2]
    dtype = image.dtype
    if w > 1 and h > 1:
        quad = (image[0:h:2, 0:w:2], image[0:h:2, 1:w:2], image[1:h:2, 0:w:2], image[1:h:2, 1:w:2])
        if dtype in (np.float32, np.int32):
            f = [q.astype(np.float32) for q in quad]
            quarter = (((f[0] + f[1]) + f[2]) + f[3]) / np.float32(4.0)
            return quarter if dtype == np.float32 else c_int32(quarter.astype(np.float64) + 0.5)
        s = sum(q.astype(np.float64) for q in quad)
        return _to_type((s + 2.0) / 4.0 if dtype.kind != "f" else s / 4.0, dtype)
    pair = (image[:, 0:w:2], image[:, 1:w:2]) if w > 1 else (image[0:h:2], image[1:h:2])
    if dtype == np.int32 or (swapped and dtype == np.float32):
        a, b = (p.view(np.uint32).astype(np.float32) for p in pair)
        if dtype == np.float32:
            return ((a + b).astype(np.float64) / 2.0).astype(np.float32)
        return c_int32((a + b).astype(np.float64) / 2.0)
    return _to_type((pair[0].astype(np.float64) + pair[1].astype(np.float64)) / 2.0, dtype)


def _log2(value: int) -> int | None:
    """log2 of a power of two, None otherwise (libGLU's computeLog)."""
    return value.bit_length() - 1 if value > 0 and value & (value - 1) == 0 else None


def _build_mipmaps(target, internal_format, width, height, fmt, type_, data, dims: int,
                   levels: tuple[int, int, int] | None = None) -> int:
    """gluBuild*Mipmaps, or with ``levels`` = (level, base, max) gluBuild*MipmapLevels: the image
    (sizes powers of two, not rescaled) is level ``level``; halvings follow, and only levels
    ``base`` .. ``max`` are loaded."""
    t = tracker()
    name = f"gluBuild{dims}DMipmap{'Levels' if levels else 's'}"
    t.check_outside_begin_end(name)
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    fmt, type_, ifmt = int(fmt), int(type_), int(internal_format)
    if fmt not in defaults.PIXEL_FORMATS or type_ not in PIXEL_DTYPES:
        return GLU_INVALID_ENUM
    if int(target) not in ((GL_TEXTURE_1D,) if dims == 1 else IMAGE_2D_TARGETS):
        return GLU_INVALID_ENUM
    if ifmt not in defaults.INTERNAL_FORMATS:
        return GLU_INVALID_VALUE
    first, low, high = 0, 0, None
    if levels is not None:
        first, low, high = (int(v) for v in levels)
        logs = (_log2(width), _log2(height))
        if None in logs:
            return GLU_INVALID_VALUE
        total = max(logs) + first
        # libGLU's isLegalLevels
        if low < 0 or low < first or high < low or total < high:
            return GLU_INVALID_VALUE
    raw = unpack_pixels(data, width, height, fmt, type_, t.pixel_store)
    base = defaults.INTERNAL_FORMATS[ifmt]
    if dims == 1:
        images = _levels_1d(raw, width, levels is None)
        return _load(t, int(target), [to_base_format(r, fmt, base) for r in images], ifmt, first, low, high, levels)
    new_w, new_h = width, height
    if levels is None:
        new_w, new_h = _nearest_power(width), _nearest_power(height)
        while max(new_w, new_h) > defaults.MAX_TEXTURE_SIZE:  # closestFit: halve both until a proxy fits
            new_w, new_h = max(1, new_w >> 1), max(1, new_h >> 1)
    raws = libglu_levels(raw, new_w, new_h, bool(t.pixel_store.get(GL_UNPACK_SWAP_BYTES)))
    return _load(t, int(target), [to_base_format(r, fmt, base) for r in raws], ifmt, first, low, high, levels)


def libglu_levels(image: np.ndarray, width: int, height: int, swap_bytes: bool = False) -> list[np.ndarray]:
    """The images libGLU's 2D builder loads from a ``(h, w, c)`` client image (its own type):
    level 0 scaled to ``width`` x ``height`` (when that differs), then halvings down to 1x1.

    ``swap_bytes``: GL_UNPACK_SWAP_BYTES was set (``image`` holds the swapped values, as GL
    reads them).  libGLU's own reads of a multi-byte type then assemble each element from its
    bytes least significant first, which on a little-endian machine is no swap at all: it
    scales (or, for a power-of-two image, halves into level 1) the unswapped values, while a
    power-of-two level 0 goes to GL as given, swapped by GL (measured against libGLU 9.0).
    """
    swapped = swap_bytes and image.dtype.itemsize > 1
    read = image.byteswap() if swapped and sys.byteorder == "little" else image
    if image.shape[:2] != (height, width):
        image = _glu_scale(read, width, height, swapped)
    elif swapped and (width > 1 or height > 1):
        return [image, *libglu_levels(_glu_halve(read, swapped), max(width // 2, 1), max(height // 2, 1))]
    images = [image]
    while image.shape[0] > 1 or image.shape[1] > 1:
        image = _glu_halve(image)
        images.append(image)
    return images


def _load(t, target: int, images: list, ifmt: int, first: int, low: int, high: int | None, levels) -> int:
    if levels is not None:
        # level first + i holds images[i]; load base .. max only
        images = images[low - first : high - first + 1]
        first = low
    t.textures.set_levels(target, images, ifmt, first=first)
    return 0


def _levels_1d(raw: np.ndarray, width: int, rescale: bool) -> list[np.ndarray]:
    """libGLU's 1D builders work on GLushort components: fill_image, scale_internal per level
    (to the nearest power of two first for gluBuild1DMipmaps), uploaded as GL_UNSIGNED_SHORT."""
    image = _to_ushort(raw)
    if rescale:
        new_w = _nearest_power(width)
        while new_w > defaults.MAX_TEXTURE_SIZE:
            new_w >>= 1
        if new_w != width:
            image = _scale_ushort(image, new_w, 1)
    images = [image]
    while image.shape[1] > 1:
        image = _scale_ushort(image, image.shape[1] // 2, 1)
        images.append(image)
    return images


def _glu_call(build, *args, **kwargs) -> int:
    try:
        return build(*args, **kwargs)
    except GLError as error:
        tracker().record_error(error)
        return GLU_INVALID_VALUE if error.code == GL_INVALID_VALUE else GLU_INVALID_ENUM


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data) -> int:  # noqa: A002
    """Scale to the nearest powers of two (box filter), then halve by 2x2 boxes to 1x1; 0 or a GLU error."""
    return _glu_call(_build_mipmaps, target, internalFormat, width, height, format, type, data, dims=2)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data) -> int:  # noqa: A002
    """The 1D form of :func:`gluBuild2DMipmaps`."""
    return _glu_call(_build_mipmaps, target, internalFormat, width, 1, format, type, data, dims=1)


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, level, base, max, data) -> int:  # noqa: A002
    """Mipmap levels ``base`` .. ``max`` of an image (power-of-two sizes) that is level ``level``:
    each further level halves the last by 2x2 boxes; 0 or a GLU error."""
    return _glu_call(_build_mipmaps, target, internalFormat, width, height, format, type, data, dims=2,
                     levels=(level, base, max))


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, level, base, max, data) -> int:  # noqa: A002
    """The 1D form of :func:`gluBuild2DMipmapLevels`."""
    return _glu_call(_build_mipmaps, target, internalFormat, width, 1, format, type, data, dims=1,
                     levels=(level, base, max))


# -- gluScaleImage: libGLU converts to 16-bit components, box-filters in single precision, converts back --
def _to_ushort(values: np.ndarray) -> np.ndarray:
    """libGLU's fill_image: client components -> GLushort (C conversions, wrapping as C does)."""
    kind = values.dtype
    if kind == np.uint8:
        out = values.astype(np.int64) * 257
    elif kind == np.int8:
        out = values.astype(np.int64) * 516
    elif kind == np.uint16:
        out = values.astype(np.int64)
    elif kind == np.int16:
        out = values.astype(np.int64) * 2
    elif kind == np.uint32:
        out = values.astype(np.int64) >> 16
    elif kind == np.int32:
        out = values.astype(np.int64) >> 15
    else:  # float: (GLushort)(f * 65535), truncated
        out = np.trunc(values.astype(np.float32) * np.float32(65535.0)).astype(np.int64)
    return (out & 0xFFFF).astype(np.uint16)


def _from_ushort(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """libGLU's empty_image: GLushort -> the output type."""
    v = values.astype(np.int64)
    if dtype == np.uint8:
        return (v >> 8).astype(np.uint8)
    if dtype == np.int8:
        return (v >> 9).astype(np.int8)
    if dtype == np.uint16:
        return v.astype(np.uint16)
    if dtype == np.int16:
        return (v >> 1).astype(np.int16)
    if dtype == np.uint32:
        return (v * 65537).astype(np.uint32)
    if dtype == np.int32:
        return ((v * 65537) // 2).astype(np.int32)
    return (v.astype(np.float32) / np.float32(65535.0)).astype(np.float32)


def _scale_ushort(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """libGLU's scale_internal on (h, w, c) GLushort components, its float32 arithmetic kept."""
    h_in, w_in, _ = image.shape
    if (w_in, h_in) == (2 * width, 2 * height):  # libGLU halves exactly: (a + b + c + d + 2) / 4
        v = image.astype(np.int64)
        s = v[0::2, 0::2] + v[0::2, 1::2] + v[1::2, 0::2] + v[1::2, 1::2]
        return ((s + 2) // 4).astype(np.uint16)
    f32 = np.float32

    def axis(n_in: int, n_out: int):
        """Per output index: the (index, percent) steps of the box, in libGLU's order."""
        conv = f32(f32(n_in) / f32(n_out))
        half = f32(conv / f32(2.0))
        steps = []
        for i in range(n_out):
            centre = f32(float(conv) * (i + 0.5))
            low, high = (f32(centre - half), f32(centre + half)) if n_in > n_out else (
                f32(float(centre) - 0.5), f32(float(centre) + 0.5))
            cur, cell, row = low, int(np.floor(low)), []
            while cur < high:
                percent = f32(high - cur) if high < cell + 1 else f32(f32(cell + 1) - cur)
                row.append(((cell + n_in) % n_in, percent))
                cell += 1
                cur = f32(cell)
            steps.append(row)
        return steps

    def padded(steps):
        """(n_out, K) index, percent and mask arrays of the steps, padded to the longest box."""
        k = max(len(row) for row in steps)
        index = np.zeros((len(steps), k), np.int64)
        percent = np.zeros((len(steps), k), np.float32)
        mask = np.zeros((len(steps), k), bool)
        for n, row in enumerate(steps):
            for m, (cell, part) in enumerate(row):
                index[n, m], percent[n, m], mask[n, m] = cell, part, True
        return index, percent, mask

    yi, yp, ym = padded(axis(h_in, height))
    xi, xp, xm = padded(axis(w_in, width))
    data = image.astype(np.float32)
    totals = np.zeros((height, width, image.shape[2]), np.float32)
    area = np.zeros((height, width), np.float32)
    # the same sums in the same order as libGLU's loops (y outer, x inner), all in float32
    for ky in range(yi.shape[1]):
        for kx in range(xi.shape[1]):
            mask = ym[:, None, ky] & xm[None, :, kx]
            percent = (yp[:, None, ky] * xp[None, :, kx]).astype(np.float32)
            area = np.where(mask, (area + percent).astype(np.float32), area)
            sample = data[yi[:, ky]][:, xi[:, kx]]
            totals = np.where(mask[..., None], (totals + sample * percent[..., None]).astype(np.float32), totals)
    # (totals + 0.5) / area is evaluated in double, then truncated to GLushort
    return np.trunc((totals.astype(np.float64) + 0.5) / area.astype(np.float64)[..., None]).astype(np.uint16)


def gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut=None):  # noqa: A002,N803
    """Scale an image as libGLU does; 0 or a GLU error code.  The result is written into
    ``dataOut`` (a writable buffer: bytearray, numpy array, ctypes array) packed by the
    glPixelStore pack settings; with ``dataOut=None`` the packed bytes are returned instead."""
    t = tracker()
    fmt, type_in, type_out = int(format), int(typeIn), int(typeOut)
    w_in, h_in, w_out, h_out = int(wIn), int(hIn), int(wOut), int(hOut)
    if min(w_in, h_in, w_out, h_out) < 0:
        return GLU_INVALID_VALUE
    if fmt not in defaults.PIXEL_FORMATS or type_in not in PIXEL_DTYPES or type_out not in PIXEL_DTYPES:
        return GLU_INVALID_ENUM
    if 0 in (w_in, h_in, w_out, h_out):
        return 0 if dataOut is not None else b""
    try:
        raw = unpack_pixels(dataIn, w_in, h_in, fmt, type_in, t.pixel_store)
    except GLError as error:
        t.record_error(error)
        return GLU_INVALID_VALUE
    scaled = _from_ushort(_scale_ushort(_to_ushort(raw), w_out, h_out), PIXEL_DTYPES[type_out])
    from glfixed.gl.pixels import pack_rows

    packed = pack_rows(scaled)
    if dataOut is None:
        return packed
    target = memoryview(dataOut).cast("B")
    target[: len(packed)] = packed
    return 0


# -- 3D: libGLU's gluBuild3DMipmaps / gluBuild3DMipmapLevels -------------------------------------
def _glu_halve_3d(image: np.ndarray) -> np.ndarray:
    """libGLU's halveImage3D on (d, h, w, c) components of the client type: boxes of 8 (of 4 or 2
    for a slice one texel wide or high, of 1 texel), averaged in double and truncated to the
    type; a single image (d = 1) halves as a 2D one (:func:`_glu_halve`)."""
    d, h, w = image.shape[:3]
    if d == 1:
        return _glu_halve(image[0])[None]
    v = image.astype(np.float64)
    pairs_z = (v[0::2], v[1::2])
    if w == 1 and h == 1:
        total, count = pairs_z[0] + pairs_z[1], 2.0
    elif h == 1:
        total, count = sum(p[:, :, 0::2] + p[:, :, 1::2] for p in pairs_z), 4.0
    elif w == 1:
        total, count = sum(p[:, 0::2] + p[:, 1::2] for p in pairs_z), 4.0
    else:
        total = sum(p[:, 0::2, 0::2] + p[:, 0::2, 1::2] + p[:, 1::2, 0::2] + p[:, 1::2, 1::2] for p in pairs_z)
        count = 8.0
    return _to_type(total / count, image.dtype)


def _scale_ushort_3d(image: np.ndarray, width: int, height: int, depth: int) -> np.ndarray:
    """libGLU's scaleInternal3D on (d, h, w, c) GLushort components (float32 boxes, wrapping
    indices, (total + 0.5) / volume truncated)."""
    f32 = np.float32

    def axis(n_in: int, n_out: int) -> np.ndarray:
        """(n_out, n_in) float32 weights of each input cell in each output box, libGLU's steps."""
        conv = f32(f32(n_in) / f32(n_out))
        half = f32(conv / f32(2.0))
        weights = np.zeros((n_out, n_in), np.float32)
        for i in range(n_out):
            centre = f32(conv * f32(i + 0.5))
            low, high = (f32(centre - half), f32(centre + half)) if n_in > n_out else (
                f32(centre - f32(0.5)), f32(centre + f32(0.5)))
            cur, cell = low, int(np.floor(low))
            while cur < high:
                part = f32(high - cur) if high < cell + 1 else f32(f32(cell + 1) - cur)
                weights[i, (cell + n_in) % n_in] += part
                cell += 1
                cur = f32(cell)
        return weights

    wz, wy, wx = axis(image.shape[0], depth), axis(image.shape[1], height), axis(image.shape[2], width)
    totals = np.einsum("zk,yi,xj,kijc->zyxc", wz, wy, wx, image.astype(np.float64))
    volume = np.einsum("zk,yi,xj->zyx", wz, wy, wx)
    return np.trunc((totals + 0.5) / volume[..., None]).astype(np.uint16)


def _build_3d(target, internal_format, width, height, depth, fmt, type_, data,
              levels: tuple[int, int, int] | None = None) -> int:
    t = tracker()
    name = f"gluBuild3DMipmap{'Levels' if levels else 's'}"
    t.check_outside_begin_end(name)
    width, height, depth = int(width), int(height), int(depth)
    fmt, type_, ifmt = int(fmt), int(type_), int(internal_format)
    if fmt not in defaults.PIXEL_FORMATS or type_ not in PIXEL_DTYPES:
        return GLU_INVALID_ENUM
    if ifmt not in defaults.INTERNAL_FORMATS:
        return GLU_INVALID_VALUE
    if min(width, height, depth) < 1:
        return GLU_INVALID_VALUE
    if int(target) != GL_TEXTURE_3D:
        return GLU_INVALID_ENUM
    first, low, high = 0, 0, None
    if levels is not None:
        first, low, high = (int(v) for v in levels)
        logs = (_log2(width), _log2(height), _log2(depth))
        if None in logs:
            return GLU_INVALID_VALUE
        if low < 0 or low < first or high < low or max(logs) + first < high:  # libGLU's isLegalLevels
            return GLU_INVALID_VALUE
    image = unpack_pixels(data, width, height, fmt, type_, t.pixel_store, depth)
    if levels is None:
        sizes = [_nearest_power(n) for n in (width, height, depth)]
        while max(s >> 1 if s > 1 else s for s in sizes) > defaults.MAX_3D_TEXTURE_SIZE:  # closestFit3D
            sizes = [max(1, s >> 1) for s in sizes]
        if sizes != [width, height, depth]:
            dtype = image.dtype
            image = _from_ushort(_scale_ushort_3d(_to_ushort(image), *sizes), dtype)
    images = [image]
    while max(images[-1].shape[:3]) > 1:
        images.append(_glu_halve_3d(images[-1]))
    base = defaults.INTERNAL_FORMATS[ifmt]
    return _load(t, GL_TEXTURE_3D, [to_base_format(i, fmt, base) for i in images], ifmt, first, low, high, levels)


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type, data) -> int:  # noqa: A002
    """A 3D texture's levels: scaled to the nearest powers of two, then halved by boxes of 8 texels
    to 1x1x1, as libGLU does; 0 or a GLU error."""
    return _glu_call(_build_3d, target, internalFormat, width, height, depth, format, type, data)


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format, type, level, base, max,  # noqa: A002
                           data) -> int:
    """Levels ``base`` .. ``max`` of a 3D image (power-of-two sizes) that is level ``level``."""
    return _glu_call(_build_3d, target, internalFormat, width, height, depth, format, type, data,
                     levels=(level, base, max))
