"""The legacy backend's replay of pixel rectangles: Mesa's own glBitmap,
glDrawPixels and glCopyPixels at the same window position.

The tracker already placed the rectangle and converted its pixels, so the replay
puts Mesa's raster position there with glWindowPos (GL 1.4), with the raster
colour and texture coordinates as the current ones (glWindowPos copies them),
the raster distance as the fog coordinate (``GL_FOG_COORD_SRC = GL_FOG_COORD``,
what glWindowPos takes the distance from), and draws the image with the state's
per-fragment operations set as for a draw.  glCopyPixels is replayed as
glCopyPixels, with the frame's pixel transfer state set on Mesa for it.  Stencil rectangles
are replayed as glDrawPixels(GL_STENCIL_INDEX) of their (already transferred) indices with
Mesa's pixel transfer at its defaults.
"""

from __future__ import annotations

import numpy as np

from glfixed import constants as C
from glfixed.frame import PIXELS_BITMAP, PIXELS_COLOR, PIXELS_DEPTH, PIXELS_STENCIL, CopyPixels, PixelRect, RasterFragment
from glfixed.pixel_transfer import PixelTransfer

_COPY_TYPES = {PIXELS_COLOR: C.GL_COLOR, PIXELS_DEPTH: C.GL_DEPTH, PIXELS_STENCIL: C.GL_STENCIL}


def _place(backend, state, x: int, y: int, zoom: tuple[float, float], raster: RasterFragment) -> None:
    """Mesa's state and raster position for a rectangle at (x, y)."""
    GL = backend.GL
    GL.glDisable(GL.GL_LIGHTING)
    backend._raster(state)
    GL.glDisable(GL.GL_COLOR_SUM)  # Mesa adds no secondary colour to these fragments (measured)
    backend._units(state.units, texgen=False)  # every unit, at the raster position's coordinates
    GL.glColor4f(*raster.color)
    for unit in range(len(state.units)):
        GL.glMultiTexCoord4f(GL.GL_TEXTURE0 + unit, *raster.unit_texcoord(unit))
    GL.glFogi(GL.GL_FOG_COORD_SRC, GL.GL_FOG_COORD)
    GL.glFogCoordf(raster.fog_coord)
    GL.glWindowPos3f(float(x), float(y), float(raster.z))
    GL.glFogi(GL.GL_FOG_COORD_SRC, GL.GL_FRAGMENT_DEPTH)
    GL.glPixelZoom(*zoom)


def replay_rect(backend, rect: PixelRect) -> None:
    """glBitmap or glDrawPixels of ``rect`` on Mesa."""
    GL = backend.GL
    _place(backend, rect.state, rect.x, rect.y, rect.zoom, rect.raster)
    h, w = rect.data.shape[:2]
    if rect.kind == PIXELS_BITMAP:
        bits = np.packbits(np.asarray(rect.data, np.uint8), axis=1, bitorder="big")
        GL.glBitmap(w, h, 0.0, 0.0, 0.0, 0.0, np.ascontiguousarray(bits).tobytes())
        # Mesa 22.3.6's bitmap cache may otherwise draw this bitmap again with later state
        GL.glFlush()
    elif rect.kind == PIXELS_DEPTH:
        GL.glDrawPixels(w, h, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT, np.ascontiguousarray(rect.data, np.float32))
    elif rect.kind == PIXELS_STENCIL:
        indices = np.ascontiguousarray(np.asarray(rect.data, np.int64) & 0xFF, np.uint8)
        GL.glDrawPixels(w, h, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE, indices)
    else:
        GL.glDrawPixels(w, h, GL.GL_RGBA, GL.GL_FLOAT, np.ascontiguousarray(rect.data, np.float32))
    GL.glPixelZoom(1.0, 1.0)


def _set_transfer(GL, transfer: PixelTransfer) -> None:  # noqa: N803 (the GL module)
    names = ((GL.GL_RED_SCALE, GL.GL_GREEN_SCALE, GL.GL_BLUE_SCALE, GL.GL_ALPHA_SCALE),
             (GL.GL_RED_BIAS, GL.GL_GREEN_BIAS, GL.GL_BLUE_BIAS, GL.GL_ALPHA_BIAS))
    for pnames, values in zip(names, (transfer.scale, transfer.bias)):
        for pname, value in zip(pnames, values):
            GL.glPixelTransferf(pname, value)
    GL.glPixelTransferf(GL.GL_DEPTH_SCALE, transfer.depth_scale)
    GL.glPixelTransferf(GL.GL_DEPTH_BIAS, transfer.depth_bias)
    maps = (GL.GL_PIXEL_MAP_R_TO_R, GL.GL_PIXEL_MAP_G_TO_G, GL.GL_PIXEL_MAP_B_TO_B, GL.GL_PIXEL_MAP_A_TO_A)
    for which, table in zip(maps, transfer.color_maps):
        GL.glPixelMapfv(which, len(table), np.asarray(table, np.float32))
    GL.glPixelTransferi(GL.GL_MAP_COLOR, int(transfer.map_color))
    GL.glPixelTransferi(GL.GL_INDEX_SHIFT, transfer.index_shift)
    GL.glPixelTransferi(GL.GL_INDEX_OFFSET, transfer.index_offset)
    GL.glPixelMapuiv(GL.GL_PIXEL_MAP_S_TO_S, len(transfer.stencil_map),
                     np.asarray(transfer.stencil_map, np.int64).astype(np.uint32))
    GL.glPixelTransferi(GL.GL_MAP_STENCIL, int(transfer.map_stencil))


def replay_copy(backend, copy: CopyPixels) -> None:
    """glCopyPixels of ``copy`` on Mesa, with its pixel transfer state, then the defaults again."""
    GL = backend.GL
    _place(backend, copy.state, copy.x, copy.y, copy.zoom, copy.raster)
    _set_transfer(GL, copy.transfer)
    GL.glReadBuffer(backend._context().attachment(copy.buffer))
    GL.glCopyPixels(*copy.source, _COPY_TYPES[copy.kind])
    _set_transfer(GL, PixelTransfer())
    GL.glPixelZoom(1.0, 1.0)
