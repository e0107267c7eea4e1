"""Pixel rectangles and bitmaps: glRasterPos, glWindowPos, glBitmap, glDrawPixels,
glCopyPixels, glPixelZoom, glPixelTransfer and glPixelMap (GL 2.1 sections 2.13,
3.6, 3.7, 4.3).

The tracker unpacks and converts the client's pixels itself (the unpack state,
GL 2.1 table 2.9's conversions, the pixel transfer operations, the final clamp)
and hands each rectangle to the backends as a :class:`~glfixed.frame.PixelRect`
in window coordinates, with the raster position's data and the state snapshot,
so that its fragments go through the same per-fragment stage as primitives'.

Positions where GL leaves room, chosen as Mesa (and SGI's GL) do, measured on
Mesa 22.3.6:

* glDrawPixels and glCopyPixels put the rectangle's corner at the raster
  position rounded to the nearest integer, halves away from zero (GL's "pixel
  centres inside the rectangle" rule gives the same pixels at zoom 1 and leaves
  halves open);
* glBitmap's corner is ``floor(x_r - x_o + 1e-4)``: a raster position computed a
  rounding error below an integer (glRasterPos2i through gluOrtho2D) lands on it.
"""

from __future__ import annotations

import math

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import PIXELS_BITMAP, PIXELS_COLOR, PIXELS_DEPTH, PIXELS_STENCIL, CopyPixels, PixelRect
from glfixed.pixel_transfer import PixelTransfer, transfer_color, transfer_depth, transfer_stencil
from glfixed.tracker.raster_position import RasterPosition, raster_pos, window_pos
from glfixed.tracker.textures import PIXEL_DTYPES, unpack_pixels

#: GL 2.1's query of the raster secondary colour (not in glfixed.constants' GL 1.0-1.3 names)
GL_CURRENT_RASTER_SECONDARY_COLOR = 0x845F
#: GL_MAX_PIXEL_MAP_TABLE (Mesa's value; GL's minimum is 32)
MAX_PIXEL_MAP_TABLE = 256
#: glBitmap's corner: floor(x_r - x_o + BITMAP_EPSILON), as Mesa
BITMAP_EPSILON = 1e-4

#: glDrawPixels formats: components per group
DRAW_FORMATS = {
    GL_RED: 1, GL_GREEN: 1, GL_BLUE: 1, GL_ALPHA: 1, GL_LUMINANCE: 1, GL_LUMINANCE_ALPHA: 2,
    GL_RGB: 3, GL_BGR: 3, GL_RGBA: 4, GL_BGRA: 4, GL_DEPTH_COMPONENT: 1, GL_STENCIL_INDEX: 1,
}
#: which RGBA component each colour format's components become (GL 2.1 section 3.6.4)
COLOR_LAYOUT = {
    GL_RED: (0,), GL_GREEN: (1,), GL_BLUE: (2,), GL_ALPHA: (3,), GL_LUMINANCE: ([0, 1, 2],),
    GL_LUMINANCE_ALPHA: ([0, 1, 2], 3), GL_RGB: (0, 1, 2), GL_BGR: (2, 1, 0),
    GL_RGBA: (0, 1, 2, 3), GL_BGRA: (2, 1, 0, 3),
}
_PROXY_FORMATS = {1: GL_RED, 2: GL_LUMINANCE_ALPHA, 3: GL_RGB, 4: GL_RGBA}  # unpack_pixels counts by format

#: glPixelTransfer parameters: (initial value, kind)
TRANSFER_DEFAULTS: dict[int, object] = {
    GL_MAP_COLOR: False, GL_MAP_STENCIL: False, GL_INDEX_SHIFT: 0, GL_INDEX_OFFSET: 0,
    GL_RED_SCALE: 1.0, GL_GREEN_SCALE: 1.0, GL_BLUE_SCALE: 1.0, GL_ALPHA_SCALE: 1.0, GL_DEPTH_SCALE: 1.0,
    GL_RED_BIAS: 0.0, GL_GREEN_BIAS: 0.0, GL_BLUE_BIAS: 0.0, GL_ALPHA_BIAS: 0.0, GL_DEPTH_BIAS: 0.0,
}
PIXEL_MAPS = (
    GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B,
    GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A,
)
_INDEX_MAPS = (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G,
               GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A)
_MAP_SIZES = {m: m - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE for m in PIXEL_MAPS}


def round_half_away(v: float) -> int:
    """Nearest integer, halves away from zero (C's lroundf, what Mesa rounds with)."""
    return int(math.copysign(math.floor(abs(v) + 0.5), v))


def unpack_bitmap(width: int, height: int, data, unpack: dict) -> np.ndarray:
    """A glBitmap image as a (height, width) bool array, row 0 at the bottom.

    GL 2.1 section 3.6.4 with type GL_BITMAP: rows of ``row_length or width`` bits,
    padded to GL_UNPACK_ALIGNMENT bytes; SKIP_PIXELS counts bits, SKIP_ROWS rows;
    the first bit of a byte is its most significant unless GL_UNPACK_LSB_FIRST.
    ``None`` (a null bitmap) draws nothing.
    """
    if width == 0 or height == 0 or data is None:
        return np.zeros((max(height, 0), max(width, 0)), bool)
    alignment = int(unpack.get(GL_UNPACK_ALIGNMENT, 4))
    row_bits = int(unpack.get(GL_UNPACK_ROW_LENGTH, 0)) or width
    skip_rows = int(unpack.get(GL_UNPACK_SKIP_ROWS, 0))
    skip_bits = int(unpack.get(GL_UNPACK_SKIP_PIXELS, 0))
    stride = alignment * -(-row_bits // (8 * alignment))
    raw = _client_bytes(data)
    needed = (skip_rows + height - 1) * stride + -(-(skip_bits + width) // 8)
    if raw.size < needed:
        raise GLError(GL_INVALID_OPERATION,
                      f"bitmap data has {raw.size} bytes; {width}x{height} bits with these unpack settings need {needed}")
    rows = np.zeros((height, stride), np.uint8)
    available = raw[skip_rows * stride:][: height * stride]
    rows.reshape(-1)[: available.size] = available
    order = "little" if unpack.get(GL_UNPACK_LSB_FIRST, False) else "big"
    bits = np.unpackbits(rows, axis=1, bitorder=order)
    return np.ascontiguousarray(bits[:, skip_bits:skip_bits + width].astype(bool))


def _client_bytes(data) -> np.ndarray:
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(memoryview(data).cast("B"), np.uint8)
    if isinstance(data, (list, tuple)):
        return np.asarray(data, np.uint8).reshape(-1)
    raise GLError(GL_INVALID_VALUE, f"pixel data of type {type(data).__name__} is not a buffer, array or sequence")


def _to_float(values: np.ndarray) -> np.ndarray:
    """Components as floats by GL 2.1 table 2.9 (not clamped: pixel transfer comes first)."""
    kind = values.dtype
    if kind.kind == "f":
        return np.nan_to_num(values.astype(np.float64), nan=0.0)
    if kind.kind == "u":
        return values.astype(np.float64) / np.iinfo(kind).max
    return (2.0 * values.astype(np.float64) + 1.0) / (2.0 ** (8 * kind.itemsize) - 1.0)


def to_rgba(components: np.ndarray, fmt: int) -> np.ndarray:
    """(h, w, n) float components of a colour format -> (h, w, 4) RGBA: missing colour
    components are 0, a missing alpha 1, luminance goes to R, G and B."""
    h, w = components.shape[:2]
    rgba = np.zeros((h, w, 4), np.float64)
    rgba[..., 3] = 1.0
    for source, target in enumerate(COLOR_LAYOUT[fmt]):
        rgba[..., target] = components[..., source : source + 1] if isinstance(target, list) else components[..., source]
    return rgba


class PixelOperations:
    """The raster position, pixel zoom, transfer and map state of one context, and
    the commands that draw with them.  ``tracker`` is the owning Tracker."""

    def __init__(self, tracker) -> None:
        self.tracker = tracker
        self.raster = RasterPosition()
        self.zoom = (1.0, 1.0)
        self.transfer_values: dict[int, object] = dict(TRANSFER_DEFAULTS)
        self.maps: dict[int, tuple] = {m: (0,) if m in _INDEX_MAPS[:2] else (0.0,) for m in PIXEL_MAPS}
        self._transfer: PixelTransfer | None = None
        #: the last bitmap command and the boxes (x0, y0, x1, y1) of the bitmaps merged into it
        self._text: tuple[PixelRect, list[tuple[int, int, int, int]]] | None = None

    # -- the framebuffer's buffers and clip planes ---------------------------------------
    def has_depth_buffer(self) -> bool:
        """Whether the framebuffer has a depth buffer."""
        return self.tracker.config.depth_bits > 0

    def has_stencil_buffer(self) -> bool:
        """Whether the framebuffer has a stencil buffer."""
        return self.tracker.config.stencil_bits > 0

    def _stencil_indices(self, index: np.ndarray) -> np.ndarray:
        """Indices after shift, offset and GL_MAP_STENCIL, masked to the stencil buffer's
        bits (GL 2.1 section 3.6.4, final conversion)."""
        bits = self.tracker.config.stencil_bits
        return (transfer_stencil(index, self.transfer()) & ((1 << bits) - 1)).astype(np.uint8)

    def clip_planes_accept(self, eye: np.ndarray) -> bool:
        """Whether an eye-space point lies inside the enabled user clip planes
        (``Tracker.clip_planes_accept(eye)`` when the tracker has clip planes)."""
        accept = getattr(self.tracker, "clip_planes_accept", None)
        return True if accept is None else bool(accept(eye))

    def depth_range(self) -> tuple[float, float]:
        return tuple(self.tracker.raster.get(GL_DEPTH_RANGE, (0.0, 1.0)))

    # -- the raster position ------------------------------------------------------------
    def raster_pos(self, x: float, y: float, z: float = 0.0, w: float = 1.0) -> None:
        t = self.tracker
        t.check_outside_begin_end("glRasterPos")
        v = t.vertices
        # the modelview draws use: a viewer's orbit moves 3D labels with the scene
        units = [(v.unit_texcoord(i), unit.texgen_states(), t.matrices.texture_matrix(i))
                 for i, unit in enumerate(t.textures.units)]
        self.raster = raster_pos(
            self.raster, (float(x), float(y), float(z), float(w)), t.render_state(), t._modelview(),
            t.matrices.projection, units, self.depth_range(), v.color, v.normal, self._fog_coord(),
            self.clip_planes_accept)
        if self.raster.valid:
            t.render_modes.raster_hit(self.raster.position[2])

    def _fog_coord(self) -> float | None:
        """The current fog coordinate when GL_FOG_COORD_SRC is GL_FOG_COORD (the raster distance then)."""
        t = self.tracker
        return t.vertices.fog_coord if t.raster.get(GL_FOG_COORD_SRC) == GL_FOG_COORD else None

    def window_pos(self, x: float, y: float, z: float = 0.0) -> None:
        t = self.tracker
        t.check_outside_begin_end("glWindowPos")
        v = t.vertices
        self.raster = window_pos(x, y, z, self.depth_range(), v.color,
                                 [v.unit_texcoord(i) for i in range(len(t.textures.units))], self._fog_coord())
        t.render_modes.raster_hit(self.raster.position[2])  # always valid: always a hit in GL_SELECT mode

    # -- zoom, transfer, maps ---------------------------------------------------------------
    def set_zoom(self, x: float, y: float) -> None:
        self.tracker.check_outside_begin_end("glPixelZoom")
        self.zoom = (float(x), float(y))

    def set_transfer(self, pname: int, value: float) -> None:
        self.tracker.check_outside_begin_end("glPixelTransfer")
        if pname not in TRANSFER_DEFAULTS:
            raise GLError(GL_INVALID_ENUM, f"glPixelTransfer: unknown parameter {int(pname):#x}")
        default = TRANSFER_DEFAULTS[pname]
        if isinstance(default, bool):
            value = float(value) != 0.0
        elif isinstance(default, int):
            value = int(round(float(value)))
        else:
            value = float(value)
        self.transfer_values[pname] = value
        self._transfer = None

    def set_map(self, which: int, values) -> None:
        self.tracker.check_outside_begin_end("glPixelMap")
        if which not in PIXEL_MAPS:
            raise GLError(GL_INVALID_ENUM, f"glPixelMap: unknown map {int(which):#x}")
        flat = np.asarray(values, np.float64).reshape(-1)
        size = flat.size
        if size < 1 or size > MAX_PIXEL_MAP_TABLE:
            raise GLError(GL_INVALID_VALUE, f"glPixelMap: size {size} outside 1..{MAX_PIXEL_MAP_TABLE}")
        if which in _INDEX_MAPS and size & (size - 1):
            raise GLError(GL_INVALID_VALUE, f"glPixelMap: an index map's size must be a power of two, not {size}")
        if which in _INDEX_MAPS[:2]:  # I_TO_I, S_TO_S hold indices
            self.maps[which] = tuple(int(round(v)) for v in flat)
        else:  # colour values, clamped to [0, 1] as GL stores them
            self.maps[which] = tuple(float(v) for v in np.clip(flat, 0.0, 1.0))
        self._transfer = None

    def get_map(self, which: int) -> tuple:
        if which not in PIXEL_MAPS:
            raise GLError(GL_INVALID_ENUM, f"glGetPixelMap: unknown map {int(which):#x}")
        return self.maps[which]

    def transfer(self) -> PixelTransfer:
        """The pixel transfer state, as the frame carries it."""
        if self._transfer is None:
            v, m = self.transfer_values, self.maps
            self._transfer = PixelTransfer(
                scale=(v[GL_RED_SCALE], v[GL_GREEN_SCALE], v[GL_BLUE_SCALE], v[GL_ALPHA_SCALE]),
                bias=(v[GL_RED_BIAS], v[GL_GREEN_BIAS], v[GL_BLUE_BIAS], v[GL_ALPHA_BIAS]),
                depth_scale=v[GL_DEPTH_SCALE], depth_bias=v[GL_DEPTH_BIAS], map_color=v[GL_MAP_COLOR],
                color_maps=(m[GL_PIXEL_MAP_R_TO_R], m[GL_PIXEL_MAP_G_TO_G], m[GL_PIXEL_MAP_B_TO_B],
                            m[GL_PIXEL_MAP_A_TO_A]),
                index_shift=v[GL_INDEX_SHIFT], index_offset=v[GL_INDEX_OFFSET], map_stencil=v[GL_MAP_STENCIL],
                stencil_map=m[GL_PIXEL_MAP_S_TO_S])
        return self._transfer

    # -- queries -----------------------------------------------------------------------------
    def knows(self, pname: int) -> bool:
        """Whether :meth:`get` answers ``pname``."""
        try:
            self.get(pname)
        except KeyError:
            return False
        return True

    def get(self, pname: int):
        """glGet of the state kept here; KeyError for other names."""
        r = self.raster
        values = {
            GL_CURRENT_RASTER_POSITION: r.position,
            GL_CURRENT_RASTER_POSITION_VALID: r.valid,
            GL_CURRENT_RASTER_COLOR: r.color,
            GL_CURRENT_RASTER_SECONDARY_COLOR: r.secondary_color,
            GL_CURRENT_RASTER_TEXTURE_COORDS: r.unit_texcoord(self.tracker.textures.active),
            GL_CURRENT_RASTER_DISTANCE: r.distance,
            GL_CURRENT_RASTER_INDEX: 1.0,
            GL_ZOOM_X: self.zoom[0],
            GL_ZOOM_Y: self.zoom[1],
            GL_MAX_PIXEL_MAP_TABLE: MAX_PIXEL_MAP_TABLE,
        }
        if pname in values:
            return values[pname]
        if pname in self.transfer_values:
            return self.transfer_values[pname]
        for which, size_name in _MAP_SIZES.items():
            if pname == size_name:
                return len(self.maps[which])
        raise KeyError(pname)

    def save(self) -> tuple:
        """What GL_PIXEL_MODE_BIT saves (zoom, transfer, maps)."""
        return self.zoom, dict(self.transfer_values), dict(self.maps)

    def restore(self, saved: tuple) -> None:
        self.zoom, transfer, maps = saved
        self.transfer_values, self.maps, self._transfer = dict(transfer), dict(maps), None

    # -- drawing ------------------------------------------------------------------------------
    def _fed_back(self, token: int) -> bool:
        """In GL_SELECT and GL_FEEDBACK mode a pixel command draws nothing; in feedback mode
        it writes ``token`` and the (valid) raster position.  True: the command stops here."""
        modes = self.tracker.render_modes
        if modes.drawing:
            return False
        r = self.raster
        modes.raster_token(token, r.position, r.color, r.texcoord)
        return True

    def bitmap(self, width: int, height: int, xorig: float, yorig: float, xmove: float, ymove: float,
               mask: np.ndarray) -> None:
        """glBitmap with its image already unpacked (``mask``: (height, width) bool).

        Draws the set bits in the raster colour at floor(raster - origin) and moves the
        raster position by (xmove, ymove); an invalid raster position does neither.
        """
        t = self.tracker
        t.check_outside_begin_end("glBitmap")
        if width < 0 or height < 0:
            raise GLError(GL_INVALID_VALUE, "glBitmap: negative width or height")
        r = self.raster
        if not r.valid:
            return
        x, y, z, w = r.position
        if not self._fed_back(GL_BITMAP_TOKEN) and mask.size and mask.any():
            corner = (math.floor(x - float(xorig) + BITMAP_EPSILON), math.floor(y - float(yorig) + BITMAP_EPSILON))
            rect = PixelRect(state=t.render_state(), kind=PIXELS_BITMAP, x=corner[0], y=corner[1], zoom=(1.0, 1.0),
                             data=np.ascontiguousarray(mask, bool), raster=r.fragment())
            if not self._merge_bitmap(rect):
                t.append_command(rect)
                self._text = (rect, [(rect.x, rect.y, rect.x + rect.width, rect.y + rect.height)])
        self.raster.position = (x + float(xmove), y + float(ymove), z, w)

    def _merge_bitmap(self, rect: PixelRect) -> bool:
        """Fold ``rect`` into the previous bitmap command when nothing came in between, the
        state and the raster data are the same and the two cover no common pixel (the
        characters of a string): the same fragments, one rectangle for the backends."""
        if self._text is None or self.tracker.last_command() is not self._text[0]:
            return False
        last, boxes = self._text
        if last.state is not rect.state or last.raster != rect.raster:
            return False
        box = (rect.x, rect.y, rect.x + rect.width, rect.y + rect.height)
        if any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3] for b in boxes):
            return False
        x0, y0 = min(last.x, box[0]), min(last.y, box[1])
        x1, y1 = max(last.x + last.width, box[2]), max(last.y + last.height, box[3])
        merged = np.zeros((y1 - y0, x1 - x0), bool)
        merged[last.y - y0:last.y - y0 + last.height, last.x - x0:last.x - x0 + last.width] = last.data
        merged[box[1] - y0:box[3] - y0, box[0] - x0:box[2] - x0] |= rect.data
        combined = PixelRect(state=rect.state, kind=PIXELS_BITMAP, x=x0, y=y0, zoom=(1.0, 1.0), data=merged,
                             raster=rect.raster)
        self.tracker.commands[-1] = combined
        self._text = (combined, boxes + [box])
        return True

    def unpack_draw_pixels(self, width: int, height: int, fmt: int, type_: int, data) -> tuple[str, np.ndarray]:
        """glDrawPixels' image by the unpack state and pixel transfer: (kind, data) as a
        :class:`PixelRect` carries them.  Validates format, type and buffers first."""
        t = self.tracker
        if width < 0 or height < 0:
            raise GLError(GL_INVALID_VALUE, "glDrawPixels: negative width or height")
        if fmt not in DRAW_FORMATS and fmt != GL_COLOR_INDEX:
            raise GLError(GL_INVALID_ENUM, f"glDrawPixels: format {int(fmt):#x}")
        if type_ not in PIXEL_DTYPES and type_ != GL_BITMAP:
            raise GLError(GL_INVALID_ENUM, f"glDrawPixels: type {int(type_):#x} (packed pixel types are not supported)")
        if type_ == GL_BITMAP and fmt not in (GL_STENCIL_INDEX, GL_COLOR_INDEX):
            raise GLError(GL_INVALID_ENUM, "glDrawPixels: GL_BITMAP needs GL_STENCIL_INDEX or GL_COLOR_INDEX")
        if fmt == GL_COLOR_INDEX:
            raise GLError(GL_INVALID_ENUM, "glDrawPixels: GL_COLOR_INDEX images are not supported (RGBA only)")
        if fmt == GL_DEPTH_COMPONENT and not self.has_depth_buffer():
            raise GLError(GL_INVALID_OPERATION, "glDrawPixels: GL_DEPTH_COMPONENT without a depth buffer")
        if fmt == GL_STENCIL_INDEX and not self.has_stencil_buffer():
            raise GLError(GL_INVALID_OPERATION, "glDrawPixels: GL_STENCIL_INDEX without a stencil buffer")
        store = t.pixel_store
        if type_ == GL_BITMAP:
            return PIXELS_STENCIL, self._stencil_indices(unpack_bitmap(width, height, data, store).astype(np.int64))
        n = DRAW_FORMATS[fmt]
        values = unpack_pixels(data, width, height, _PROXY_FORMATS[n], type_, store)  # swaps bytes too
        if fmt == GL_STENCIL_INDEX:  # a float index loses its fraction first (truncated, as Mesa does)
            return PIXELS_STENCIL, self._stencil_indices(np.trunc(values[..., 0]).astype(np.int64))
        components = _to_float(values)
        if fmt == GL_DEPTH_COMPONENT:
            return PIXELS_DEPTH, transfer_depth(components[..., 0], self.transfer()).astype(np.float32)
        return PIXELS_COLOR, transfer_color(to_rgba(components, fmt), self.transfer()).astype(np.float32)

    def draw_pixels(self, kind: str, image: np.ndarray) -> None:
        """glDrawPixels of an image :meth:`unpack_draw_pixels` made, at the rounded raster
        position, zoomed; nothing when the raster position is invalid."""
        t = self.tracker
        t.check_outside_begin_end("glDrawPixels")
        r = self.raster
        if not r.valid or self._fed_back(GL_DRAW_PIXEL_TOKEN) or image.size == 0:
            return
        t.append_command(PixelRect(
            state=t.render_state(), kind=kind, x=round_half_away(r.position[0]), y=round_half_away(r.position[1]),
            zoom=self.zoom, data=image, raster=r.fragment()))

    def copy_pixels(self, x: int, y: int, width: int, height: int, type_: int) -> None:
        """glCopyPixels(x, y, width, height, GL_COLOR | GL_DEPTH | GL_STENCIL)."""
        t = self.tracker
        t.check_outside_begin_end("glCopyPixels")
        kinds = {GL_COLOR: PIXELS_COLOR, GL_DEPTH: PIXELS_DEPTH, GL_STENCIL: PIXELS_STENCIL}
        if type_ not in kinds:
            raise GLError(GL_INVALID_ENUM, f"glCopyPixels: type {int(type_):#x}")
        if width < 0 or height < 0:
            raise GLError(GL_INVALID_VALUE, "glCopyPixels: negative width or height")
        if type_ == GL_DEPTH and not self.has_depth_buffer():
            raise GLError(GL_INVALID_OPERATION, "glCopyPixels: GL_DEPTH without a depth buffer")
        if type_ == GL_STENCIL and not self.has_stencil_buffer():
            raise GLError(GL_INVALID_OPERATION, "glCopyPixels: GL_STENCIL without a stencil buffer")
        r = self.raster
        if not r.valid or self._fed_back(GL_COPY_PIXEL_TOKEN) or width == 0 or height == 0:
            return
        t.append_command(CopyPixels(
            state=t.render_state(), kind=kinds[type_], source=(int(x), int(y), int(width), int(height)),
            x=round_half_away(r.position[0]), y=round_half_away(r.position[1]), zoom=self.zoom,
            raster=r.fragment(), transfer=self.transfer(), buffer=t.read_buffer()))
