"""Pixel rectangles and bitmaps on the numpy framebuffer (GL 2.1 sections 3.6.5, 3.7, 4.3.3).

A :class:`~glfixed.frame.PixelRect` becomes fragments by GL's rule: image column
``n`` covers the pixels whose centres ``x + 1/2`` satisfy
``n = floor((x + 1/2 - x_0) / zoom_x)`` (rows alike), so a negative zoom mirrors
the image.  Each fragment takes the raster position's data; colour draws replace
the colour by the pixel's, depth draws the depth by the pixel's.  Then texturing
(at the raster texture coordinates, level 0: their derivatives are 0), fog (the
raster distance is the fog coordinate), and the per-fragment operations of
:meth:`DrawRenderer.fragment_stage`, the same as primitives.  Stencil rectangles' fragments
(GL 2.1 section 4.3.1) meet the scissor test alone and write their indices into the stencil
buffer through the front stencil writemask.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_TEXTURE_1D
from glfixed.frame import PIXELS_BITMAP, PIXELS_COLOR, PIXELS_DEPTH, PIXELS_STENCIL, CopyPixels, PixelRect
from glfixed.pixel_transfer import transfer_color, transfer_depth, transfer_stencil

from .fragment_ops import STENCIL_MAX, inside_scissor

from .fog_alpha import apply_fog
from .framebuffer import Framebuffer
from .multitexture import apply_units
from .texturing import sample_unit


def _covered(origin: int, zoom: float, count: int, limit: int) -> tuple[np.ndarray, np.ndarray]:
    """(window pixels, image index) along one axis: the pixels of [0, limit) whose
    centres fall in the zoomed image, and the column (or row) each shows."""
    if zoom == 0.0 or count == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    ends = (origin, origin + zoom * count)
    lo, hi = int(np.floor(min(ends))) - 1, int(np.ceil(max(ends))) + 1
    pixels = np.arange(max(lo, 0), min(hi, limit), dtype=np.int64)
    index = np.floor((pixels + 0.5 - origin) / zoom).astype(np.int64)
    keep = (index >= 0) & (index < count)
    return pixels[keep], index[keep]


class _RectShader:
    """Colours of a rectangle's fragments: the pixels' or the raster colour, textured, fogged."""

    #: the rectangle is one primitive, and front-facing (GL 2.1 section 4.1.5)
    front = np.ones(1, bool)

    def __init__(self, renderer, rect: PixelRect, pixels: np.ndarray, colors: np.ndarray) -> None:
        #: the fragments' pixel indices, sorted and unique, and their colours in that order
        self.renderer, self.rect, self.pixels, self.colors = renderer, rect, pixels, colors

    def shade(self, prim: np.ndarray, lam: np.ndarray, pix: np.ndarray) -> np.ndarray:
        rect, st = self.rect, self.rect.state
        rgba = self.colors[self._order(pix)].astype(np.float64)
        if st.textured:
            rgba = apply_units(st, rgba, lambda u, tex: self._texels(u, tex, len(pix)))
        rgba = np.clip(rgba, 0.0, 1.0)
        if st.fog:
            rgba = apply_fog(st, np.full(len(pix), rect.raster.fog_coord), rgba)
        return rgba

    def _texels(self, unit: int, tex, n: int) -> np.ndarray:
        """Unit ``unit``'s texels at the raster position's texture coordinates (their
        derivatives are 0: the base level, magnified)."""
        pt = self.renderer.prepared(tex)
        s, t, r, q = self.rect.raster.unit_texcoord(unit)
        q = q if q != 0.0 else np.finfo(np.float64).tiny
        zero = np.zeros(n)
        coords = [np.full(n, c / q) for c in (s, t, r)]
        return sample_unit(pt, *coords, ((zero, zero), (zero, zero), (zero, zero)))

    def _order(self, pix: np.ndarray) -> np.ndarray:
        """Where the fragments at ``pix`` are in ``self.pixels``."""
        return np.searchsorted(self.pixels, pix)


def draw_rect(renderer, rect: PixelRect) -> None:
    """Generate ``rect``'s fragments and run them through ``renderer``'s fragment stage."""
    fb: Framebuffer = renderer.fb
    zoom_x, zoom_y = rect.zoom
    xs, cols = _covered(rect.x, zoom_x, rect.width, fb.width)
    ys, rows = _covered(rect.y, zoom_y, rect.height, fb.height)
    if len(xs) == 0 or len(ys) == 0:
        return
    px, py = np.meshgrid(xs, ys)
    col, row = np.meshgrid(cols, rows)
    px, py, col, row = px.reshape(-1), py.reshape(-1), col.reshape(-1), row.reshape(-1)
    keep = rect.data[row, col] if rect.kind == PIXELS_BITMAP else np.ones(len(px), bool)
    px, py, col, row = px[keep], py[keep], col[keep], row[keep]
    if len(px) == 0:
        return
    if rect.kind == PIXELS_STENCIL:
        _write_stencil(fb, rect, px, py, rect.data[row, col])
        return
    pix = py * fb.width + px
    order = np.argsort(pix, kind="stable")
    pix, col, row = pix[order], col[order], row[order]
    if rect.kind == PIXELS_COLOR:
        colors = rect.data[row, col]
    else:
        colors = np.broadcast_to(np.asarray(rect.raster.color, np.float64), (len(pix), 4))
    if rect.kind == PIXELS_DEPTH:
        z = rect.data[row, col].astype(np.float32)
    else:
        z = np.full(len(pix), np.float32(min(max(rect.raster.z, 0.0), 1.0)))
    shader = _RectShader(renderer, rect, pix, colors)
    prim = np.zeros(len(pix), np.int64)
    lam = np.zeros((len(pix), 3))
    renderer.fragment_stage(rect.state, shader, np.zeros(1), prim, pix, lam, z)


def _write_stencil(fb: Framebuffer, rect: PixelRect, px: np.ndarray, py: np.ndarray, index: np.ndarray) -> None:
    """GL 2.1 section 4.3.1: of the per-fragment operations only the scissor test; the
    index goes through the front stencil writemask, whatever the stencil test says."""
    st = rect.state
    if st.scissor_test:
        keep = inside_scissor(st.scissor_box, px, py)
        px, py, index = px[keep], py[keep], index[keep]
    mask = np.int64(st.stencil_front.writemask & STENCIL_MAX)
    old = fb.stencil[py, px].astype(np.int64)
    fb.stencil[py, px] = ((old & ~mask) | (np.asarray(index, np.int64) & mask)).astype(np.uint8)


def read_copy(fb: Framebuffer, copy: CopyPixels) -> PixelRect:
    """The :class:`PixelRect` a glCopyPixels draws: its source block read now (pixels
    outside the framebuffer read as 0, as glReadPixels reads them; GL leaves them
    undefined) and put through pixel transfer."""
    sx, sy, w, h = copy.source
    ys, xs = np.arange(sy, sy + h)[:, None], np.arange(sx, sx + w)[None, :]
    inside = (xs >= 0) & (xs < fb.width) & (ys >= 0) & (ys < fb.height)
    cy, cx = np.clip(ys, 0, fb.height - 1), np.clip(xs, 0, fb.width - 1)
    if copy.kind == PIXELS_COLOR:
        block = np.where(inside[..., None], fb.colors[copy.buffer][cy, cx], 0).astype(np.float64) / 255.0
        data = transfer_color(block, copy.transfer).astype(np.float32)
    elif copy.kind == PIXELS_DEPTH:
        data = transfer_depth(np.where(inside, fb.depth[cy, cx], 0.0), copy.transfer).astype(np.float32)
    else:  # stencil indices: shifted, offset, mapped, masked to the buffer's 8 bits
        block = np.where(inside, fb.stencil[cy, cx], 0).astype(np.int64)
        data = (transfer_stencil(block, copy.transfer) & STENCIL_MAX).astype(np.uint8)
    return PixelRect(state=copy.state, kind=copy.kind, x=copy.x, y=copy.y, zoom=copy.zoom, data=data,
                     raster=copy.raster)
