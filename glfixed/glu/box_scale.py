"""libGLU 9.0's per-type scaler (``scale_internal_<type>`` in ``mipmap.c``), which
gluBuild2DMipmaps uses to bring an image to powers of two, computed as libGLU computes it.

libGLU walks a box of ``in / out`` source pixels per output pixel in single precision:
its edges advance by the ratio's integer part and fraction (a fraction reaching exactly 1
stays 1 rather than carrying), each covered source pixel adds ``value * weight`` to a float
total in a fixed order, and the total over the box's area is converted to the type (C's
truncation).  Two of its conventions change texels, and glfixed keeps both:

* Before each output row the box's bottom edge is clamped to the last source row.  When the
  height does not change (12x8 -> 16x8) the last box then starts and ends on that row with
  no height, so the whole last output row is 0.
* Rows strictly inside a box of three or more rows (reductions by more than 2) read their
  first and last columns one pixel further right per row (its ``left``/``right`` pointers
  also step over the components).
"""

from __future__ import annotations

import numpy as np

__all__ = ["c_int32", "scale_typed"]

_F32 = np.float32


def _edges(n_in: int, n_out: int, clamp: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per output index along one axis: the box's (low cell, low fraction, high cell, high
    fraction), advanced in float32 as libGLU does; ``clamp``: its clamp of the high cell (rows)."""
    conv = _F32(_F32(n_in) / _F32(n_out))
    step_int = int(np.floor(conv))
    step_frac = _F32(conv - _F32(step_int))
    low_i, low_f, high_i, high_f = 0, _F32(0.0), step_int, step_frac
    out = np.zeros((4, n_out), dtype=np.float64)
    for o in range(n_out):
        if clamp and high_i >= n_in:
            high_i = n_in - 1
        out[:, o] = (low_i, low_f, high_i, high_f)
        low_i, low_f = high_i, high_f
        high_i += step_int
        high_f = _F32(high_f + step_frac)
        if high_f > 1:
            high_f = _F32(high_f - _F32(1.0))
            high_i += 1
    return out[0].astype(np.int64), out[1].astype(_F32), out[2].astype(np.int64), out[3].astype(_F32)


def _terms(rows: tuple, cols: tuple, split_pairs: bool):
    """The (source rows, source columns, weights) that libGLU adds, in its order, for output
    pixels whose boxes share a shape; each entry is a list of one or two (row, col, weight)."""
    ly, lyf, hy, hyf = rows
    lx, lxf, hx, hxf = cols
    one = _F32(1.0)
    span_y, span_x = int(hy[0, 0] - ly[0, 0]), int(hx[0, 0] - lx[0, 0])
    terms: list[list[tuple]] = []
    if span_y > 0 and span_x > 0:
        for row, y_weight in ((ly, one - lyf), (hy, hyf)):
            terms.append([(row, lx, y_weight * (one - lxf))])
            terms.extend([(row, lx + c, y_weight)] for c in range(1, span_x))
            terms.append([(row, hx, y_weight * hxf)])
        for t in range(span_y - 1):  # first and last columns of the inner rows, drifting right
            pair = [(ly + 1 + t, lx + t, one - lxf), (ly + 1 + t, hx + t, hxf)]
            terms.extend([[p] for p in pair] if split_pairs else [pair])
    elif span_y > 0:
        x_weight = hxf - lxf
        terms.append([(ly, lx, (one - lyf) * x_weight)])
        terms.extend([(ly + 1 + t, lx, x_weight)] for t in range(span_y - 1))
        terms.append([(hy, lx, x_weight * hyf)])
    elif span_x > 0:
        y_weight = hyf - lyf
        terms.append([(ly, lx, (one - lxf) * y_weight)])
        terms.extend([(ly, lx + c, y_weight)] for c in range(1, span_x))
        terms.append([(ly, hx, y_weight * hxf)])
    else:
        terms.append([(ly, lx, (hyf - lyf) * (hxf - lxf))])
    for t in range(span_y - 1):  # the box's inside, weight 1
        terms.extend([(ly + 1 + t, lx + c, one)] for c in range(1, span_x))
    return terms


def c_int32(values: np.ndarray) -> np.ndarray:
    """C's float -> GLint on x86-64: truncation, and 0x80000000 (cvttss2si's answer) where
    the truncated value does not fit."""
    whole = np.trunc(np.asarray(values, np.float64))
    wild = (whole >= 2.0**31) | (whole < -(2.0**31))
    return np.where(wild, -(2**31), np.where(wild, 0, whole).astype(np.int64)).astype(np.int32)


def _convert(values: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """libGLU's float -> component conversion (C's, on x86-64)."""
    if dtype.kind == "f":
        return values.astype(dtype)
    if dtype == np.uint32:  # scale_internal_uint clamps at UINT_MAX
        big = values >= _F32(4294967296.0)
        return np.where(big, 0xFFFFFFFF, np.trunc(np.where(big, 0, values)).astype(np.int64)).astype(np.uint32)
    if dtype == np.int32:
        return c_int32(values)
    return np.trunc(values).astype(np.int64).astype(dtype)


def scale_typed(image: np.ndarray, width: int, height: int, swap_bytes: bool = False) -> np.ndarray:
    """Scale a ``(h, w, c)`` image of client components (its own dtype) to ``(height, width, c)``
    as libGLU's ``scale_internal_<type>`` does (but for an exact halving, which it hands to
    ``halveImage_<type>``).  ``swap_bytes``: GL_UNPACK_SWAP_BYTES was set, where libGLU's
    GL_SHORT, GL_INT and GL_FLOAT scalers add an inner row's two edge pixels as two sums,
    not one."""
    h_in, w_in, channels = image.shape
    split = swap_bytes and image.dtype in (np.int16, np.int32, np.float32)
    values = image.reshape(h_in * w_in, channels).astype(_F32)
    last = h_in * w_in - 1
    ly, lyf, hy, hyf = _edges(h_in, height, clamp=True)
    lx, lxf, hx, hxf = _edges(w_in, width, clamp=False)
    area = _F32(_F32(_F32(w_in) / _F32(width)) * _F32(_F32(h_in) / _F32(height)))
    out = np.zeros((height, width, channels), dtype=_F32)
    span_y, span_x = hy - ly, hx - lx
    for sy in np.unique(span_y):
        oi = np.flatnonzero(span_y == sy)
        rows = tuple(a[oi][:, None] for a in (ly, lyf, hy, hyf))
        for sx in np.unique(span_x):
            oj = np.flatnonzero(span_x == sx)
            cols = tuple(a[oj][None, :] for a in (lx, lxf, hx, hxf))
            total = np.zeros((oi.size, oj.size, channels), dtype=_F32)
            for term in _terms(rows, cols, split):
                # memory order, as libGLU's pointers: a column past the row's end reads on into the
                # next row (its weight is 0 there)
                part = None
                for row, col, weight in term:
                    index = np.clip(row * w_in + col, 0, last)
                    product = values[index] * np.broadcast_to(weight, index.shape)[..., None].astype(_F32)
                    part = product if part is None else part + product
                total = total + part
            out[np.ix_(oi, oj)] = total / area
    return _convert(out, image.dtype)
