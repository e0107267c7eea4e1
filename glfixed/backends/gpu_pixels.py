"""Pixel rectangles and bitmaps on the GPU backend: textured window-space quads.

Mesa's state tracker draws glDrawPixels and glBitmap the same way (a quad from
the rectangle's corner ``(x, y)`` to ``(x + zoom_x w, y + zoom_y h)``, the image a
nearest-sampled texture across it), so on the same rasterizer the pixels covered
and the texel each shows, ties of fractional zooms included, are Mesa's.  The
quad's fragments run the fixed-function fragment program of the draw's state
with ``PIXEL_RECT`` defined (``shaders/fixed.glsl``): the image supplies the
colour, the coverage or the depth; texturing, fog and the alpha test follow, and
the GL state that :meth:`GpuBackend._apply_raster` sets (depth test, blending,
and whatever per-fragment state it sets) applies as for any draw.  Only what GL
says does not apply to pixel rectangles is switched off: lighting, texgen, culling.

The viewport is the whole framebuffer while a quad draws (pixel rectangles are not
clipped to the viewport); the next draw sets its own again, since quads draw with a
derived state (:func:`rect_state`) no draw shares.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import replace
from typing import TYPE_CHECKING

import moderngl
import numpy as np

from glfixed import constants as gl
from glfixed.backends.gpu_stencil_pixels import StencilPixels
from glfixed.frame import PIXELS_BITMAP, PIXELS_COLOR, PIXELS_DEPTH, PIXELS_STENCIL, CopyPixels, PixelRect, RenderState
from glfixed.pixel_transfer import transfer_color, transfer_depth

if TYPE_CHECKING:
    from glfixed.backends.gpu import GpuBackend

#: the GL texture unit of the image: after the texture units and the bump map
PIXELS_UNIT = 9
_KIND_CODES = {PIXELS_COLOR: 1, PIXELS_BITMAP: 2, PIXELS_DEPTH: 3}
_UNITS = 8
_VERTEX_FORMAT = "4f 3f 4f 4f 4f" + " 4f" * (_UNITS - 1)
_VERTEX_ATTRIBUTES = ("in_position", "in_normal", "in_color", "in_texcoord", "in_pixel",
                      *(f"in_texcoord{u}" for u in range(1, _UNITS)))


def rect_state(state: RenderState) -> RenderState:
    """``state`` without what does not apply to a pixel rectangle's fragments: their
    depth is already a window depth (glDepthRange applied at glRasterPos), polygon
    offset, stipples and clip planes are for primitives (the raster position was
    clipped), and no secondary colour is added (as on Mesa)."""
    return replace(state, lighting=False, shade_model=gl.GL_SMOOTH, cull_face=False, texgen=(), bump_map=None,
                   depth_range=(0.0, 1.0), polygon_offset_fill=False, polygon_offset_line=False,
                   polygon_offset_point=False, polygon_stipple=None, line_stipple=None, clip_planes=(),
                   color_sum=False, texture_units=tuple(replace(u, texgen=()) for u in state.texture_units))


def _covered_span(origin: float, zoom: float, count: int) -> tuple[int, int] | None:
    """The first and one-past-last pixel along one axis whose centres the zoomed image
    covers (image index floor((p + 1/2 - origin) / zoom) in [0, count)), or None."""
    ends = (origin, origin + zoom * count)
    pixels = np.arange(int(np.floor(min(ends))) - 1, int(np.ceil(max(ends))) + 2)
    index = np.floor((pixels + 0.5 - origin) / zoom)
    inside = pixels[(index >= 0) & (index < count)]
    return (int(inside[0]), int(inside[-1]) + 1) if len(inside) else None


def quad_vertices(rect: PixelRect, width: int, height: int, multisampled: bool = False) -> np.ndarray:
    """The 4 corners (a triangle strip) of ``rect``'s quad: clip position (window
    mapped onto the whole framebuffer), 3 unused, raster colour, unit 0's raster
    texture coordinates, image coordinates and fog coordinate, units 1..'s raster
    texture coordinates.

    ``multisampled``: the quad is moved out to the edges of the pixels whose centres it
    covers (its image coordinates extended alike, so each pixel centre samples the same
    texel), so that every sample of those pixels is covered and none of the others: a
    pixel rectangle's fragment covers all samples of its pixel, as Mesa draws them
    (README, Known limits).  Empty: no rows."""
    x0, y0 = float(rect.x), float(rect.y)
    x1, y1 = x0 + rect.zoom[0] * rect.width, y0 + rect.zoom[1] * rect.height
    s0, s1, t0, t1 = 0.0, 1.0, 0.0, 1.0
    if multisampled:
        spans = (_covered_span(x0, rect.zoom[0], rect.width), _covered_span(y0, rect.zoom[1], rect.height))
        if None in spans:
            return np.zeros((0, 19 + 4 * (_UNITS - 1)), np.float32)
        (px0, px1), (py0, py1) = spans
        s0, s1 = ((px - x0) / (x1 - x0) for px in (px0, px1))
        t0, t1 = ((py - y0) / (y1 - y0) for py in (py0, py1))
        x0, x1, y0, y1 = float(px0), float(px1), float(py0), float(py1)
    z = min(max(float(rect.raster.z), 0.0), 1.0) * 2.0 - 1.0
    others = [c for u in range(1, _UNITS) for c in rect.raster.unit_texcoord(u)]
    rows = []
    for (x, s), (y, t) in (((x0, s0), (y0, t0)), ((x1, s1), (y0, t0)), ((x0, s0), (y1, t1)), ((x1, s1), (y1, t1))):
        rows.append((2.0 * x / width - 1.0, 2.0 * y / height - 1.0, z, 1.0, 0.0, 0.0, 0.0,
                     *rect.raster.color, *rect.raster.texcoord, s, t, rect.raster.fog_coord, 0.0, *others))
    return np.asarray(rows, np.float32)


class PixelRects:
    """Draws :class:`PixelRect` and :class:`CopyPixels` commands for one GpuBackend."""

    #: how many uploaded images to keep (a font's glyphs are drawn again and again)
    cache_size = 256

    def __init__(self, backend: GpuBackend) -> None:
        self.backend = backend
        self._states: OrderedDict[RenderState, RenderState] = OrderedDict()
        self._images: OrderedDict[tuple, moderngl.Texture] = OrderedDict()
        self._vbo = backend.ctx.buffer(reserve=4 * 4 * len(_VERTEX_FORMAT.split()) * 4)
        self._vaos: dict[int, moderngl.VertexArray] = {}
        self._stencil = StencilPixels(backend)

    def _state(self, state: RenderState) -> RenderState:
        derived = self._states.get(state)
        if derived is None:
            derived = self._states[state] = rect_state(state)
            while len(self._states) > 64:
                self._states.popitem(last=False)
        return derived

    def _image(self, rect: PixelRect) -> moderngl.Texture:
        data = rect.data
        if rect.kind == PIXELS_BITMAP:
            pixels, components, dtype = np.where(data, 255, 0).astype(np.uint8), 1, "f1"
        elif rect.kind == PIXELS_DEPTH:
            pixels, components, dtype = np.ascontiguousarray(data, np.float32), 1, "f4"
        else:
            pixels, components, dtype = np.ascontiguousarray(data, np.float32), 4, "f4"
        raw = pixels.tobytes()
        key = (rect.kind, data.shape, raw)
        texture = self._images.get(key)
        if texture is not None:
            self._images.move_to_end(key)
            return texture
        texture = self.backend.ctx.texture((rect.width, rect.height), components, raw, dtype=dtype, alignment=1)
        texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        texture.repeat_x = texture.repeat_y = False
        self._images[key] = texture
        while len(self._images) > self.cache_size:
            _, old = self._images.popitem(last=False)
            old.release()
        return texture

    def draw(self, rect: PixelRect) -> None:
        """Draw ``rect``'s quad through the fragment program of its state."""
        if rect.kind == PIXELS_STENCIL:
            self._stencil.draw(rect)
            return
        if rect.width == 0 or rect.height == 0 or rect.zoom[0] == 0.0 or rect.zoom[1] == 0.0:
            return
        b = self.backend
        state = self._state(rect.state)
        prog = b.pixel_program(state, _KIND_CODES[rect.kind])
        if b._raster_state is not state:
            b._apply_raster(state)
            # the quad's viewport; a draw's own state (never a derived one) sets its viewport again
            b.fbo.viewport = (0, 0, b.width, b.height)
        if prog.block_size:
            b._bind_block(state)
        if prog.defines.get("TEXTURE"):
            b._bind_units(state)  # every unit, at the raster position's texture coordinates
        self._image(rect).use(PIXELS_UNIT)
        sampler = prog.program.get("u_pixels", None)
        if sampler is not None:
            sampler.value = PIXELS_UNIT
        vertices = quad_vertices(rect, b.width, b.height, multisampled=bool(b.config.samples))
        if len(vertices) == 0:
            return
        self._vbo.write(vertices.tobytes())
        vao = self._vaos.get(id(prog))
        if vao is None:
            vao = b.ctx.vertex_array(prog.program, [(self._vbo, _VERTEX_FORMAT, *_VERTEX_ATTRIBUTES)],
                                     skip_errors=True)
            self._vaos[id(prog)] = vao
        vao.render(moderngl.TRIANGLE_STRIP, vertices=4)
        b.stats["draws"] += 1

    def copy(self, copy: CopyPixels) -> None:
        """glCopyPixels: read the source block back now (pixels outside the framebuffer
        read as 0, as glReadPixels reads them), apply pixel transfer, draw it."""
        if copy.kind == PIXELS_STENCIL:
            self._stencil.copy(copy)
            return
        b = self.backend
        sx, sy, w, h = copy.source
        x0, y0 = max(sx, 0), max(sy, 0)
        x1, y1 = min(sx + w, b.width), min(sy + h, b.height)
        block = np.zeros((h, w, 4) if copy.kind == PIXELS_COLOR else (h, w), np.float64)
        if x1 > x0 and y1 > y0:
            inside = (slice(y0 - sy, y1 - sy), slice(x0 - sx, x1 - sx))
            window = (slice(y0, y1), slice(x0, x1))
            if copy.kind == PIXELS_COLOR:
                block[inside] = b.read_color(copy.buffer)[window] / 255.0
            else:
                block[inside] = b.read_depth()[window]
            b.fbo.use()
            b._raster_state = None  # reading rebinds the framebuffer's buffers: apply them again
        if copy.kind == PIXELS_COLOR:
            data = transfer_color(block, copy.transfer).astype(np.float32)
        else:
            data = transfer_depth(block, copy.transfer).astype(np.float32)
        self.draw(PixelRect(state=copy.state, kind=copy.kind, x=copy.x, y=copy.y, zoom=copy.zoom,
                            data=data, raster=copy.raster))

    def release(self) -> None:
        for vao in self._vaos.values():
            vao.release()
        self._vaos.clear()
        for texture in self._images.values():
            texture.release()
        self._images.clear()
        self._vbo.release()
        self._stencil.release()
