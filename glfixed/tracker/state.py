"""The state tracker: all GL 1.x state of one context, with GL's error rules.

It makes no GL calls.  Commands validate and change state; draws are turned
into :class:`~glfixed.frame.Draw` commands that carry an immutable
:class:`~glfixed.frame.RenderState` snapshot, rebuilt only after a change.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import TRIANGLES, Accum, Clear, Draw, FramebufferConfig, LINES, RenderState, SwapBuffers
from glfixed.tracker import accumulation, defaults
from glfixed.tracker.assembly import VERTICES_PER_PRIMITIVE, assemble
from glfixed.tracker.attributes import MAX_ATTRIB_STACK_DEPTH, AttribStack
from glfixed.tracker.buffers import FRAMEBUFFER_PNAMES, FragmentOps
from glfixed.tracker.client_attributes import ClientAttribStack
from glfixed.tracker import queries
from glfixed.tracker.clip_planes import ClipPlanes
from glfixed.tracker.edges import line_restarts, polygon_edges
from glfixed.tracker.display_lists import DisplayLists
from glfixed.tracker.evaluators import MAX_EVAL_ORDER, Evaluators
from glfixed.tracker.lighting import Lighting
from glfixed.tracker.matrices import MatrixStacks
from glfixed.tracker.multisample import alpha_test_fields, multisample_fields, smooth_fields
from glfixed.tracker.overrides import Overrides
from glfixed.tracker.pixels import PixelOperations
from glfixed.tracker.stipple import pack_polygon_stipple, unpack_polygon_stipple
from glfixed.tracker.selection import RenderModes
from glfixed.tracker.values import clamp01, clamped_color
from glfixed.transforms import to_gl
from glfixed.tracker.textures import TextureTracker
from glfixed.tracker.vertices import Vertices

def _finite_or(value: float, fallback: float) -> float:
    """A size the backends can draw with: NaN and infinities (accepted, GL 2.1 2.1.1) draw at ``fallback``."""
    return value if math.isfinite(value) else fallback


_CLEAR_BITS = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT


class _Shape:
    """What drawing a shape generator's primitives needs besides the arrays: whether the
    current normal reaches them, and the current values they leave behind (GL's rule:
    the last glNormal/glTexCoord a shape issued stays current)."""

    def __init__(self, primitives) -> None:
        self.primitives = tuple(primitives)  # keeps the objects (and so their ids) alive
        self.takes_normal = any(p.normal is None for p in self.primitives)
        last = self.primitives[-1] if self.primitives else None
        self.last_normal = (tuple(float(c) for c in last.normal[-1])
                            if last is not None and last.normal is not None else None)
        self.last_texcoord = ((float(last.texcoord[-1][0]), float(last.texcoord[-1][1]), 0.0, 1.0)
                              if last is not None and last.texcoord is not None else None)


class ShapeCache:
    """What :meth:`Tracker.draw_primitives` keeps for one caller's primitives (a display
    list's run of groups): their shape, and their assembly for each set of current values
    met (the last eight), kept with the caller instead of in the tracker's caches of the
    last shapes drawn, which a frame of many lists would cycle through."""

    def __init__(self) -> None:
        self.shape: _Shape | None = None
        self.entries: dict[tuple, tuple] = {}


class Tracker(FragmentOps):
    """Every piece of state of one GL context, and the commands drawn since the last frame."""

    def __init__(self, width: int, height: int, config: FramebufferConfig | None = None) -> None:
        self.error = GL_NO_ERROR
        self.last_error_message = ""
        self.caps = dict(defaults.CAPABILITIES)
        self.raster = dict(defaults.RASTER_DEFAULTS)
        self.raster[GL_VIEWPORT] = (0, 0, int(width), int(height))
        self.raster.update(defaults.FOG_DEFAULTS)
        self.raster.update(defaults.ALPHA_TEST_DEFAULTS)
        self.raster.update(defaults.HINT_DEFAULTS)
        self.raster.update(defaults.SAMPLE_COVERAGE_DEFAULTS)
        self.raster[GL_DEPTH_RANGE] = defaults.DEPTH_RANGE
        self.init_fragment_ops(width, height, config or FramebufferConfig())
        self.pixel_store = {k: self.raster[k] for k in (
            GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH,
            GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
            GL_UNPACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_SWAP_BYTES)}
        self.pixel_store.update(defaults.PIXEL_STORE_EXTRA)
        self.raster.update(defaults.POLYGON_DEFAULTS)
        self.polygon_stipple = defaults.POLYGON_STIPPLE_DEFAULT
        self.clip_planes = ClipPlanes()
        self.matrices = MatrixStacks()
        self.lighting = Lighting(self.changed, self.values_changed)
        self.textures = TextureTracker(self.changed)
        self.vertices = Vertices()
        self.lists = DisplayLists()
        self.evaluators = Evaluators()
        self.render_modes = RenderModes()
        self.raster[GL_ACCUM_CLEAR_VALUE] = accumulation.ACCUM_CLEAR_DEFAULT
        self.attributes = AttribStack()
        self.client_attributes = ClientAttribStack()
        self.commands: list[Clear | Draw | SwapBuffers] = []
        #: glBegin/glEnd vertices drawn since the commands were last taken (the Python
        #: work a GPU could have overlapped: see Context.submit_vertices)
        self.vertices_recorded = 0
        self._open: list[Draw] = []  # the batch being merged, not yet in commands
        # the open run of glBegin/glEnd primitives: ((state, kind, matrices), [(index array,
        # its first vertex)], [vertex count])
        self._immediate: tuple[tuple, list[tuple[np.ndarray, int]], list[int]] | None = None
        self._shape_cache: dict[tuple, tuple] = {}
        self._shapes: dict[tuple, _Shape] = {}  # by the ids of their primitives
        self._last_shape: tuple[tuple, _Shape] | None = None  # (primitives tuple, its shape)
        self._snapshot: RenderState | None = None
        # the snapshot holds old materials (or light colours), nothing else old
        self._materials_changed = self._lights_changed = False
        #: a viewer's overrides, applied on top of the program's own state
        self.overrides = Overrides()
        #: the raster position, pixel zoom/transfer/maps, glBitmap/glDrawPixels/glCopyPixels
        self.pixels = PixelOperations(self)

    # -- errors ------------------------------------------------------------------
    def record_error(self, error: GLError) -> None:
        """Keep the first error until glGetError reads it (GL's error flag)."""
        if self.error == GL_NO_ERROR:
            self.error = error.code
            self.last_error_message = error.message

    def get_error(self) -> int:
        code, self.error = self.error, GL_NO_ERROR
        return code

    def check_outside_begin_end(self, command: str = "this command") -> None:
        if self.vertices.inside_begin_end:
            raise GLError(GL_INVALID_OPERATION, f"{command} between glBegin and glEnd")

    def changed(self) -> None:
        """Drop the cached snapshot: the next draw takes a new one."""
        self._snapshot = None
        self._materials_changed = self._lights_changed = False

    def values_changed(self, lights: bool) -> None:
        """Only the materials or (``lights``) the lights' colours changed: the next snapshot
        is the cached one with the new values (RenderState.with_values)."""
        if self._snapshot is None:
            return
        if lights and self.overrides.lights_off:  # the viewer's overrides rewrite the lights
            self.changed()
        elif lights:
            self._lights_changed = True
        else:
            self._materials_changed = True

    # -- enables -------------------------------------------------------------------
    def enable(self, cap: int, on: bool) -> None:
        self.check_outside_begin_end("glEnable/glDisable")
        if cap in defaults.TEXTURE_UNIT_CAPABILITIES:
            self.textures.enable(cap, on)  # the active texture unit's
            return
        if cap not in self.caps:
            raise GLError(GL_INVALID_ENUM, f"not a capability: {int(cap):#x}")
        if cap == GL_COLOR_MATERIAL and on != self.caps[cap]:
            # the current colour is written into the material when tracking starts
            # and stays there when it stops (GL 2.1 section 2.14.3)
            self.lighting.apply_color(self.lighting.tracked(True), self.vertices.color)
        self.caps[cap] = bool(on)
        self.changed()

    def is_enabled(self, cap: int) -> bool:
        if cap in self.caps:
            return self.caps[cap]
        if cap in defaults.TEXTURE_UNIT_CAPABILITIES:
            return self.textures.is_enabled(cap)
        if cap in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                   GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY):
            return self.vertices.array_enabled(cap)
        raise GLError(GL_INVALID_ENUM, f"not a capability: {int(cap):#x}")

    def active_texture(self, texture: int) -> None:
        """glActiveTexture: texture commands, GL_TEXTURE matrices and texture queries now act
        on that unit."""
        unit = self.textures.set_active(texture)
        self.matrices.select_texture_unit(unit)

    def client_active_texture(self, texture: int) -> None:
        """glClientActiveTexture: the unit whose texture coordinate array the array commands set."""
        from glfixed.tracker.textures import unit_index

        self.vertices.client_unit = unit_index(texture, "glClientActiveTexture")

    def tracked_material(self) -> set[tuple[int, int]]:
        return self.lighting.tracked(self.caps[GL_COLOR_MATERIAL])

    # -- raster and per-fragment state ------------------------------------------------
    def set_raster(self, pname: int, value, allowed=None) -> None:
        """Set an enum- or number-valued piece of raster state after checking it."""
        self.check_outside_begin_end()
        if allowed is not None and value not in allowed:
            raise GLError(GL_INVALID_ENUM, f"{int(value):#x} is not allowed for {int(pname):#x}")
        self.raster[pname] = value
        self.changed()

    def set_viewport(self, x: int, y: int, width: int, height: int) -> None:
        self.check_outside_begin_end("glViewport")
        if width < 0 or height < 0:
            raise GLError(GL_INVALID_VALUE, "glViewport: negative size")
        mx, my = defaults.MAX_VIEWPORT_DIMS
        self.raster[GL_VIEWPORT] = (int(x), int(y), min(int(width), mx), min(int(height), my))
        self.changed()

    def set_pixel_store(self, pname: int, value: int) -> None:
        self.check_outside_begin_end("glPixelStore")
        if pname not in self.pixel_store:
            raise GLError(GL_INVALID_ENUM, f"glPixelStore: unknown parameter {int(pname):#x}")
        if pname in (GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT) and value not in (1, 2, 4, 8):
            raise GLError(GL_INVALID_VALUE, f"alignment must be 1, 2, 4 or 8, not {value}")
        if value < 0:
            raise GLError(GL_INVALID_VALUE, "glPixelStore: negative value")
        self.pixel_store[pname] = int(value)

    def set_shade_model(self, mode: int) -> None:
        self.set_raster(GL_SHADE_MODEL, mode, defaults.SHADE_MODELS)

    def set_point_size(self, size: float) -> None:
        if size <= 0:  # the glPointSize page's words: NaN passes (as in Mesa) and draws at size 1
            self.check_outside_begin_end("glPointSize")
            raise GLError(GL_INVALID_VALUE, f"glPointSize({size}): must be > 0")
        self.set_raster(GL_POINT_SIZE, float(size))

    def set_line_width(self, width: float) -> None:
        if width <= 0:
            self.check_outside_begin_end("glLineWidth")
            raise GLError(GL_INVALID_VALUE, f"glLineWidth({width}): must be > 0")
        self.set_raster(GL_LINE_WIDTH, float(width))

    def set_polygon_mode(self, face: int, mode: int) -> None:
        self.check_outside_begin_end("glPolygonMode")
        if face not in defaults.FACES or mode not in defaults.POLYGON_MODES:
            raise GLError(GL_INVALID_ENUM, "glPolygonMode: bad face or mode")
        front, back = self.raster[GL_POLYGON_MODE]
        front = mode if face in (GL_FRONT, GL_FRONT_AND_BACK) else front
        back = mode if face in (GL_BACK, GL_FRONT_AND_BACK) else back
        self.raster[GL_POLYGON_MODE] = (front, back)
        self.changed()

    def set_polygon_offset(self, factor: float, units: float) -> None:
        self.check_outside_begin_end("glPolygonOffset")
        factor, units = float(factor), float(units)  # both converted before either is stored
        self.raster[GL_POLYGON_OFFSET_FACTOR] = factor
        self.raster[GL_POLYGON_OFFSET_UNITS] = units
        self.changed()

    def set_line_stipple(self, factor: int, pattern: int) -> None:
        """glLineStipple: the factor is clamped to [1, 256], the pattern kept to 16 bits (a GLushort)."""
        self.check_outside_begin_end("glLineStipple")
        low, high = defaults.LINE_STIPPLE_REPEAT_RANGE
        factor, pattern = int(factor), int(pattern)  # both converted before either is stored
        self.raster[GL_LINE_STIPPLE_REPEAT] = min(max(factor, low), high)
        self.raster[GL_LINE_STIPPLE_PATTERN] = pattern & 0xFFFF
        self.changed()

    def polygon_stipple_rows(self, mask) -> tuple[int, ...]:
        """glPolygonStipple's pattern: the 32x32 bitmap ``mask`` read with the unpack
        pixel-store state, as 32 row masks (GL_INVALID_OPERATION if ``mask`` is short)."""
        return unpack_polygon_stipple(mask, self.pixel_store)

    def set_polygon_stipple(self, rows: tuple[int, ...]) -> None:
        self.check_outside_begin_end("glPolygonStipple")
        self.polygon_stipple = tuple(int(r) for r in rows)
        self.changed()

    def polygon_stipple_bitmap(self) -> np.ndarray:
        """glGetPolygonStipple: the pattern packed with the pack pixel-store state (uint8)."""
        return pack_polygon_stipple(self.polygon_stipple, self.pixel_store)

    def set_clip_plane(self, plane: int, equation) -> None:
        """glClipPlane: the plane is kept in eye space (times the inverse modelview now)."""
        self.check_outside_begin_end("glClipPlane")
        self.clip_planes.set(plane, equation, self.matrices.modelview)
        self.changed()

    def clip_plane(self, plane: int) -> tuple[float, float, float, float]:
        """glGetClipPlane: the eye-space plane."""
        return self.clip_planes.get(plane)

    def set_fog(self, pname: int, values) -> None:
        """glFog*: ``values`` are floats (colour integers already mapped to [-1, 1]);
        a scalar-only pname given several values takes the first, as glFogfv does."""
        self.check_outside_begin_end("glFog")
        if pname not in defaults.FOG_PARAM_SIZE:
            raise GLError(GL_INVALID_ENUM, f"glFog: unknown parameter {int(pname):#x}")
        values = tuple(float(v) for v in np.asarray(values, dtype=np.float64).reshape(-1))
        size = defaults.FOG_PARAM_SIZE[pname]
        if len(values) < size:
            raise GLError(GL_INVALID_VALUE, f"glFog: {int(pname):#x} takes {size} values")
        if pname == GL_FOG_MODE:
            mode = int(values[0])
            if mode != values[0] or mode not in defaults.FOG_MODES:
                raise GLError(GL_INVALID_ENUM, f"glFog(GL_FOG_MODE): {values[0]} is not a fog mode")
            value: object = mode
        elif pname == GL_FOG_COORD_SRC:
            source = int(values[0])
            if source != values[0] or source not in defaults.FOG_COORD_SOURCES:
                raise GLError(GL_INVALID_ENUM, f"glFog(GL_FOG_COORD_SRC): {values[0]} is neither GL_FOG_COORD "
                                               "nor GL_FRAGMENT_DEPTH")
            value = source
        elif pname == GL_FOG_COLOR:
            value = clamped_color(values, False, "GL_FOG_COLOR")  # GL clamps it (glFog reference page)
        else:
            if pname == GL_FOG_DENSITY and values[0] < 0.0:
                raise GLError(GL_INVALID_VALUE, f"glFog(GL_FOG_DENSITY, {values[0]}): must be >= 0")
            value = values[0]
        self.raster[pname] = value
        self.changed()

    def set_alpha_func(self, func: int, ref: float) -> None:
        self.check_outside_begin_end("glAlphaFunc")
        if func not in defaults.ALPHA_FUNCS:
            raise GLError(GL_INVALID_ENUM, f"glAlphaFunc: {int(func):#x} is not a comparison function")
        self.raster[GL_ALPHA_TEST_FUNC] = int(func)
        # ref is a GLclampf: a 32-bit float, clamped (it decides 8-bit ties such as 0.3 * 255)
        self.raster[GL_ALPHA_TEST_REF] = float(np.float32(clamp01(ref)))
        self.changed()

    # -- current attributes -------------------------------------------------------------
    def set_color(self, r: float, g: float, b: float, a: float = 1.0) -> None:
        self.vertices.color = (float(r), float(g), float(b), float(a))

    def set_normal(self, x: float, y: float, z: float) -> None:
        self.vertices.normal = (float(x), float(y), float(z))

    def set_texcoord(self, s: float, t: float = 0.0, r: float = 0.0, q: float = 1.0) -> None:
        self.vertices.texcoord = (float(s), float(t), float(r), float(q))

    @property
    def current_normal(self) -> tuple[float, float, float]:
        return self.vertices.normal

    @property
    def current_color(self) -> tuple[float, float, float, float]:
        return self.vertices.color

    # -- drawing --------------------------------------------------------------------------
    def begin(self, mode: int) -> None:
        self.vertices.begin(mode)

    def end(self) -> None:
        """glEnd: the primitive joins the open run of glBegin/glEnd primitives drawn with
        its state and matrices, whose vertices are converted once when the run closes.
        A primitive whose assembly needs more than indices (polygons not all filled,
        stippled lines: edge flags and stipple restarts), that has GL 1.3-1.4 attributes
        (texture units 1.., secondary colours, fog coordinates) or that is not drawn
        (selection, feedback) goes the general way, :meth:`_emit`, on its own."""
        mode, count = self.vertices.end()
        edge = self.vertices.last_edge_flags
        state = self.render_state()
        if self.render_modes.drawing:
            self.vertices_recorded += count
        kind = VERTICES_PER_PRIMITIVE[mode]
        if (not self.render_modes.drawing or (kind == TRIANGLES and state.unfilled)
                or (kind == LINES and state.line_stipple is not None) or state.texture_units
                or state.uses_secondary_color or state.uses_fog_coord or self.vertices.has_extras):
            self._close_batch()  # the open run's vertices are older than this primitive's
            position, normal, color, texcoord, extras = self.vertices.take(count)
            self._emit(mode, position, normal, color, texcoord, edge=edge, extras=extras)
            return
        indices = assemble(mode, count, state.shade_model)
        if len(indices) == 0:
            self.vertices.discard(count)
            return
        modelview, projection, texture = self._modelview(), self.matrices.projection, self.matrices.texture_matrix(0)
        run = self._immediate
        if run is None or not (run[0][0] is state and run[0][1] == kind and run[0][2] is modelview
                               and run[0][3] is projection and run[0][4] is texture):
            self._close_batch()  # what is open is older than this primitive's vertices
            run = self._immediate = ((state, kind, modelview, projection, texture), [], [0])
        first = run[2][0]
        run[1].append((indices, first))  # offset when the run closes, all at once
        run[2][0] = first + count

    def draw_arrays(self, mode: int, position, normal=None, color=None, texcoord=None) -> None:
        """Draw like glBegin(mode); {glNormal; glColor; glTexCoord; glVertex} per row; glEnd.

        Missing attributes take the current value; given ones leave the current
        value at their last row, as the equivalent immediate-mode calls would.
        """
        self.check_outside_begin_end("draw")
        if mode not in VERTICES_PER_PRIMITIVE:
            raise GLError(GL_INVALID_ENUM, f"not a primitive mode: {int(mode):#x}")
        position = np.asarray(position, dtype=np.float32)
        n = len(position)
        if position.shape[1] < 4:
            pad = np.zeros((n, 4), dtype=np.float32)
            pad[:, 3] = 1.0
            pad[:, : position.shape[1]] = position
            position = pad

        def attribute(values, current, width):
            if values is None:
                return np.tile(np.array(current, dtype=np.float32), (n, 1))
            values = np.asarray(values, dtype=np.float32).reshape(n, -1)
            if values.shape[1] < width:  # e.g. RGB colours or (s, t) texcoords
                full = np.tile(np.array((0.0, 0.0, 0.0, 1.0), dtype=np.float32), (n, 1))
                full[:, : values.shape[1]] = values
                values = full
            return values

        normal_a = attribute(normal, self.vertices.normal, 3)
        color_a = attribute(color, self.vertices.color, 4)
        texcoord_a = attribute(texcoord, self.vertices.texcoord, 4)
        if n:
            if normal is not None:
                self.vertices.normal = tuple(float(v) for v in normal_a[-1])
            if color is not None:
                self.vertices.color = tuple(float(v) for v in color_a[-1])
            if texcoord is not None:
                self.vertices.texcoord = tuple(float(v) for v in texcoord_a[-1])
        edge = None if self.vertices.edge_flag else np.zeros(n, bool)
        self._emit(mode, position, normal_a, color_a, texcoord_a, edge)

    def emit_vertices(self, mode: int, position, normal, color, texcoord) -> None:
        """Draw vertices whose every attribute is given (evaluated ones, float32 (N, 4),
        (N, 3), (N, 4), (N, 4)): the current values stay as they are."""
        self.check_outside_begin_end("draw")
        self._emit(mode, position, normal, color, texcoord)

    def draw_client_arrays(self, mode: int, indices: np.ndarray) -> None:
        """glDrawArrays / glDrawElements: the enabled client arrays at ``indices``."""
        self.check_outside_begin_end("glDrawArrays/glDrawElements")
        if mode not in VERTICES_PER_PRIMITIVE:
            raise GLError(GL_INVALID_ENUM, f"not a primitive mode: {int(mode):#x}")
        self.draw_gathered(mode, self.gather_client_arrays(indices))

    def gather_client_arrays(self, indices: np.ndarray) -> tuple | None:
        """The enabled client arrays' values at ``indices`` (None without GL_VERTEX_ARRAY)."""
        if GL_VERTEX_ARRAY not in self.vertices.enabled_arrays:
            return None  # no vertices: nothing is drawn, and it is no error (GL 2.1 section 2.8; Mesa)
        position, normal, color, texcoord = self.vertices.gather(indices)
        edge = self.vertices.gather_edge_flags(indices)
        extras = self.vertices.gather_extra(indices) if self.vertices.extra_arrays_enabled() else None
        return position, normal, color, texcoord, edge, extras

    def draw_gathered(self, mode: int, arrays: tuple | None) -> None:
        """Draw what :meth:`gather_client_arrays` returned (a display list keeps that, GL 2.1 5.4)."""
        if arrays is not None:
            self._emit(mode, *arrays)

    @property
    def current_texcoord(self) -> tuple[float, float, float, float]:
        return self.vertices.texcoord

    def draw_mesh(self, mode: int, position, normal, color, texcoord, indices, cache_key, extras=None) -> None:
        """A mesh of the scene API: arrays already (N, 4)/(N, 3)/(N, 4)/(N, 4) float32
        and triangle/line/point ``indices`` of ``mode``'s kind; the backend may keep
        its upload under ``cache_key``.  ``extras`` maps texture units 1.. to their
        (N, 4) texture coordinates."""
        kind = VERTICES_PER_PRIMITIVE[mode]
        state = self.render_state()
        self._append(Draw(
            state=state, modelview=self._modelview(), projection=self.matrices.projection,
            texture_matrix=self.matrices.texture_matrix(0), position=position, normal=normal, color=color,
            texcoord=texcoord, vertices_per_primitive=kind, indices=indices, cache_key=cache_key,
            **self._unit_fields(state, len(position), extras)))

    def _unit_fields(self, state: RenderState, n: int, extras=None) -> dict:
        """The Draw fields of GL 1.3-1.4 (texture matrices and coordinates of units 1..,
        secondary colours, fog coordinates) that ``state`` uses, for ``n`` vertices: from
        ``extras`` (a :class:`~glfixed.tracker.vertices.VertexExtras`, or a dict of the scene
        API's texture coordinates by unit) where given, else the current values."""
        fields: dict = {}
        if not (state.texture_units or state.color_sum or state.fog):
            return fields  # no unit beyond 0, no secondary colour, no fog coordinate
        v = self.vertices
        if state.texture_units:
            fields["texture_matrices"] = tuple(self.matrices.texture_matrix(i)
                                               for i in range(1, len(state.texture_units) + 1))
            texcoords = []
            for i, unit in enumerate(state.texture_units, start=1):
                if unit.texture is None:
                    texcoords.append(None)
                elif isinstance(extras, dict) and i in extras:
                    texcoords.append(extras[i])
                elif extras is not None and not isinstance(extras, dict):
                    texcoords.append(np.ascontiguousarray(extras.texcoords[:, i - 1]))
                else:
                    texcoords.append(np.tile(np.float32(v.unit_texcoord(i)), (n, 1)))
            fields["texcoords"] = tuple(texcoords)
        per_vertex = extras is not None and not isinstance(extras, dict)
        if state.uses_secondary_color:
            fields["secondary_color"] = (extras.secondary_color if per_vertex
                                         else np.tile(np.float32(v.secondary_color), (n, 1)))
        if state.uses_fog_coord:
            fields["fog_coord"] = extras.fog_coord if per_vertex else np.full(n, v.fog_coord, np.float32)
        return fields

    def _modelview(self) -> np.ndarray:
        view = self.overrides.view
        return self.matrices.modelview if view is None else view @ self.matrices.modelview

    def _emit(self, mode: int, position, normal, color, texcoord, edge: np.ndarray | None = None,
              extras=None) -> None:
        """Assemble ``mode``'s primitives; ``edge`` holds the vertices' edge flags (None: all
        true), ``extras`` their GL 1.3-1.4 attributes (None: the current ones)."""
        state = self.render_state()
        # selection and feedback split quads along b-d, as Mesa's draw module does
        indices, kind, edge_flags, restart = self._assembled(mode, len(position), state, edge,
                                                             quads_bd=not self.render_modes.drawing)
        if len(indices) == 0:
            return
        self._append(Draw(
            state=state, modelview=self._modelview(), projection=self.matrices.projection,
            texture_matrix=self.matrices.texture_matrix(0), position=position, normal=normal, color=color,
            texcoord=texcoord, vertices_per_primitive=kind, indices=indices,
            edge_flags=edge_flags, stipple_restart=restart, **self._unit_fields(state, len(position), extras)))

    @staticmethod
    def _assembled(mode: int, count: int, state: RenderState, edge: np.ndarray | None, quads_bd: bool = False):
        """(indices, kind, edge flags, stipple restarts) of ``count`` vertices of ``mode``:
        boundary edges only where some polygons are not filled, restarts only where
        lines are stippled (see :mod:`glfixed.frame`); ``quads_bd`` splits quads along b-d."""
        kind = VERTICES_PER_PRIMITIVE[mode]
        unfilled = kind == TRIANGLES and state.unfilled
        indices = assemble(mode, count, state.shade_model, quads_bd=unfilled or quads_bd)
        edge_flags = restart = None
        if unfilled:
            edge_flags, restart = polygon_edges(mode, count, edge)
        elif kind == LINES and state.line_stipple is not None:
            restart = line_restarts(mode, count)
        return indices, kind, edge_flags, restart

    def _append(self, draw: Draw) -> None:
        """Queue a draw; consecutive draws with one state and one set of matrices
        (the strips of a gluSphere, a glBegin/glEnd per quad...) become one batch.
        In GL_SELECT and GL_FEEDBACK mode the draw goes to the render modes instead."""
        if not self.render_modes.drawing:
            self.render_modes.add(draw)
            return
        if self._open and self._mergeable(self._open[0], draw):
            self._open.append(draw)
            return
        self._close_batch()
        if draw.cache_key is None:
            self._open = [draw]
        else:
            self.commands.append(draw)

    @staticmethod
    def _mergeable(a: Draw, b: Draw) -> bool:
        return (
            b.cache_key is None and a.state is b.state and a.vertices_per_primitive == b.vertices_per_primitive
            and a.modelview is b.modelview and a.projection is b.projection and a.texture_matrix is b.texture_matrix
            and all(x is y for x, y in zip(a.texture_matrices, b.texture_matrices))
        )

    def _close_batch(self) -> None:
        """Concatenate the open batch once (not at every append: that would be quadratic)."""
        if self._immediate is not None:
            self._close_immediate()
        if not self._open:
            return
        first = self._open[0]
        if len(self._open) > 1:
            offsets = np.cumsum([0] + [len(d.position) for d in self._open[:-1]]).astype(np.uint32)
            first = replace(
                first,
                position=np.concatenate([d.position for d in self._open]),
                normal=np.concatenate([d.normal for d in self._open]),
                color=np.concatenate([d.color for d in self._open]),
                texcoord=np.concatenate([d.texcoord for d in self._open]),
                indices=np.concatenate([d.indices + o for d, o in zip(self._open, offsets)]),
                edge_flags=None if first.edge_flags is None else np.concatenate([d.edge_flags for d in self._open]),
                stipple_restart=None if first.stipple_restart is None
                else np.concatenate([d.stipple_restart for d in self._open]),
                texcoords=tuple(None if tc is None else np.concatenate([d.texcoords[i] for d in self._open])
                                for i, tc in enumerate(first.texcoords)),
                secondary_color=(None if first.secondary_color is None
                                 else np.concatenate([d.secondary_color for d in self._open])),
                fog_coord=None if first.fog_coord is None else np.concatenate([d.fog_coord for d in self._open]),
            )
        self.commands.append(first)
        self._open = []

    def _close_immediate(self) -> None:
        """The open run of glBegin/glEnd primitives becomes one draw: its vertices are
        the oldest pending ones (a primitive still open keeps the newer ones)."""
        (state, kind, modelview, projection, texture), parts, (count,) = self._immediate
        self._immediate = None
        position, normal, color, texcoord, _ = self.vertices.take(count)  # runs have no extras
        base = parts[0][0]
        if all(indices is base for indices, _ in parts):
            # one primitive shape repeated (a strip per band): every offset in one pass
            firsts = np.array([first for _, first in parts], dtype=np.uint32)
            indices = (base[None, :] + firsts[:, None]).reshape(-1)
        else:
            indices = np.concatenate([indices + np.uint32(first) for indices, first in parts])
        self.commands.append(Draw(
            state=state, modelview=modelview, projection=projection, texture_matrix=texture,
            position=position, normal=normal, color=color, texcoord=texcoord,
            vertices_per_primitive=kind, indices=indices))

    def draw_primitives(self, primitives, cache: ShapeCache | None = None) -> None:
        """Draw the glBegin/glEnd groups of a :mod:`glfixed.shapes` generator as one batch.

        Equivalent to one :meth:`draw_arrays` per group; the assembled arrays
        are kept for the same (immutable, cached) primitives and current
        values, so a backend may keep their upload too: in the tracker's caches
        of the last shapes drawn, or in ``cache``, which the caller keeps with
        ``primitives``.
        """
        self.check_outside_begin_end("draw")
        v = self.vertices
        state = self.render_state()
        shade = state.shade_model
        # The generators cache their Primitive objects: the same objects, the same arrays.
        # A cache entry holds its primitives, so no other object can take one of their ids.
        # The same tuple again (a quadric's cached tessellation drawn object after object)
        # is the same shape: a tuple cannot change.
        last = self._last_shape
        if cache is not None:
            if cache.shape is None:
                cache.shape = _Shape(primitives)
            shape = cache.shape
        elif last is not None and last[0] is primitives:
            shape = last[1]
        else:
            ids = tuple(map(id, primitives))
            shape = self._shapes.get(ids)
            if shape is None:
                shape = _Shape(primitives)
                self._shapes[ids] = shape
                while len(self._shapes) > 32:
                    self._shapes.pop(next(iter(self._shapes)))
            self._last_shape = (primitives, shape) if type(primitives) is tuple else None
        # the current normal matters only to primitives that have none of their own
        # (the shape, not its ids: hashed by identity, it stands for them while it lives)
        key = (shape, shade == GL_FLAT, v.normal if shape.takes_normal else None, v.texcoord, v.color,
               self.raster[GL_POLYGON_MODE], self.overrides.wireframe, v.edge_flag, self.caps[GL_LINE_STIPPLE],
               v.extra, self.render_modes.drawing)
        entries = self._shape_cache if cache is None else cache.entries
        entry = entries.get(key)
        if entry is None:
            entry = (shape, self._assemble_primitives(primitives, state), object())
            entries[key] = entry
            while len(entries) > (32 if cache is None else 8):
                entries.pop(next(iter(entries)))
        _, (kind, position, normal, color, texcoord, indices, edge_flags, restart), token = entry
        if len(indices):
            # units 1.. and the GL 1.4 attributes take the current values: part of the key
            unit_fields = self._unit_fields(state, len(position))
            if unit_fields.get("texcoords") or "secondary_color" in unit_fields or "fog_coord" in unit_fields:
                token = (token, state.uses_secondary_color, state.uses_fog_coord,
                         tuple(tc is not None for tc in unit_fields.get("texcoords", ())))
            self._append(Draw(
                state=state, modelview=self._modelview(), projection=self.matrices.projection,
                texture_matrix=self.matrices.texture_matrix(0), position=position, normal=normal, color=color,
                texcoord=texcoord, vertices_per_primitive=kind, indices=indices, cache_key=token,
                edge_flags=edge_flags, stipple_restart=restart, **unit_fields))
        if shape.last_normal is not None:
            v.normal = shape.last_normal
        if shape.last_texcoord is not None:
            v.texcoord = shape.last_texcoord

    def _assemble_primitives(self, primitives, state: RenderState):
        v = self.vertices
        positions, normals, texcoords, indices, edges, restarts, offset = [], [], [], [], [], [], 0
        kinds = {VERTICES_PER_PRIMITIVE[p.mode] for p in primitives}
        if len(kinds) > 1:
            raise ValueError("one shape mixes points, lines and triangles")
        for p in primitives:
            n = len(p.position)
            positions.append(p.position)
            normals.append(p.normal if p.normal is not None else np.tile(np.float32(v.normal), (n, 1)))
            # glTexCoord2f's (s, t, 0, 1), or the current four coordinates
            if p.texcoord is not None:
                texcoords.append(np.concatenate([p.texcoord, np.tile(np.float32((0.0, 1.0)), (n, 1))], axis=1))
            else:
                texcoords.append(np.tile(np.float32(v.texcoord), (n, 1)))
            # selection and feedback split quads along b-d, as immediate mode (:meth:`_emit`)
            index, _, edge_flags, restart = self._assembled(p.mode, n, state, None if v.edge_flag else np.zeros(n, bool),
                                                            quads_bd=not self.render_modes.drawing)
            indices.append(index + np.uint32(offset))
            edges.append(edge_flags)
            restarts.append(restart)
            offset += n
        if not primitives:
            empty = np.zeros((0, 4), np.float32)
            return TRIANGLES, empty, empty[:, :3], empty, empty, np.zeros(0, np.uint32), None, None
        position = np.ones((offset, 4), np.float32)
        position[:, :3] = np.concatenate(positions)
        texcoord = np.concatenate(texcoords)
        color = (np.tile(np.float32(v.color), (offset, 1)) if all(p.color is None for p in primitives)
                 else np.concatenate([p.color if p.color is not None else np.tile(np.float32(v.color), (len(p), 1))
                                      for p in primitives]))
        for a in (position, texcoord, color):
            a.flags.writeable = False
        kind = kinds.pop()
        index = np.concatenate(indices).astype(np.uint32)
        edge_flags = None if edges[0] is None else np.concatenate(edges)
        restart = None if restarts[0] is None else np.concatenate(restarts)
        return kind, position, np.concatenate(normals), color, texcoord, index, edge_flags, restart

    def clear(self, mask: int) -> None:
        self.check_outside_begin_end("glClear")
        if mask & ~_CLEAR_BITS:
            raise GLError(GL_INVALID_VALUE, f"glClear: unknown bits in {mask:#x}")
        if not self.render_modes.drawing:
            return  # nothing is drawn in GL_SELECT and GL_FEEDBACK mode, clears included (as Mesa does)
        command = self.clear_command(mask)
        if command is not None:
            self._close_batch()
            self.commands.append(command)

    def accum(self, op: int, value: float) -> None:
        """glAccum: an accumulation-buffer operation, in order with the draws."""
        self.check_outside_begin_end("glAccum")
        r = self.raster
        command = accumulation.accum_command(
            op, value, self.config.accum, read_buffer=self.read_buffer(), draw_buffers=self.draw_buffers(),
            color_mask=r[GL_COLOR_WRITEMASK], scissor=r[GL_SCISSOR_BOX] if self.caps[GL_SCISSOR_TEST] else None)
        if not self.render_modes.drawing:
            return  # as glClear: nothing happens to the buffers in GL_SELECT and GL_FEEDBACK mode (Mesa)
        self._close_batch()
        self.commands.append(command)

    def set_render_mode(self, mode: int) -> int:
        """glRenderMode: the batch drawn so far stays a draw; returns the mode's count."""
        self.check_outside_begin_end("glRenderMode")
        self._close_batch()
        return self.render_modes.set_mode(mode)

    def swap_buffers(self) -> None:
        """Record a buffer swap (a single-buffered framebuffer has nothing to swap)."""
        if self.config.double:
            self._close_batch()
            self.commands.append(SwapBuffers())

    def last_command(self):
        """The last queued command if nothing came after it (no draw batch is open), else None."""
        return self.commands[-1] if self.commands and not self._open else None

    def append_command(self, command) -> None:
        """Queue a command that is not a mergeable draw (a PixelRect, a CopyPixels), in order."""
        self._close_batch()
        self.commands.append(command)

    def pending_commands(self) -> list:
        """The commands recorded since the last flush, left in place (a viewer reads them)."""
        self._close_batch()
        return list(self.commands)

    def take_commands(self) -> list:
        self._close_batch()
        commands, self.commands = self.commands, []
        self.vertices_recorded = 0
        return commands

    # -- snapshot --------------------------------------------------------------------------
    def render_state(self) -> RenderState:
        if self._snapshot is None:
            self._snapshot = self._build_snapshot()
        elif self._materials_changed or self._lights_changed:
            lighting, old = self.lighting, self._snapshot
            front, back = old.front_material, old.back_material
            if self._materials_changed:
                front, back = lighting.material_state(GL_FRONT), lighting.material_state(GL_BACK)
            lights = lighting.light_states(self.is_enabled) if self._lights_changed else old.lights
            self._snapshot = old.with_values(front, back, lights)
            self._materials_changed = self._lights_changed = False
        return self._snapshot

    def _build_snapshot(self) -> RenderState:
        return self.overrides.apply(self.program_state())

    def program_state(self) -> RenderState:
        """The state as the program set it, without the viewer's :attr:`overrides`."""
        caps, raster, model = self.caps, self.raster, self.lighting.model
        fields = self.textures.render_fields(self.is_enabled)
        multisample = multisample_fields(caps, raster, self.config)
        state = RenderState(
            lighting=caps[GL_LIGHTING],
            lights=self.lighting.light_states(self.is_enabled),
            light_model_ambient=model[GL_LIGHT_MODEL_AMBIENT],
            local_viewer=model[GL_LIGHT_MODEL_LOCAL_VIEWER][0] != 0.0,
            two_side=model[GL_LIGHT_MODEL_TWO_SIDE][0] != 0.0,
            separate_specular=int(model[GL_LIGHT_MODEL_COLOR_CONTROL][0]) == GL_SEPARATE_SPECULAR_COLOR,
            specular_model=int(model[GL_LIGHT_MODEL_SPECULAR_GLFIXED][0]),
            front_material=self.lighting.material_state(GL_FRONT),
            back_material=self.lighting.material_state(GL_BACK),
            color_material=caps[GL_COLOR_MATERIAL],
            color_material_face=self.lighting.color_material_face,
            color_material_mode=self.lighting.color_material_mode,
            normalize=caps[GL_NORMALIZE],
            rescale_normal=caps[GL_RESCALE_NORMAL],
            shade_model=raster[GL_SHADE_MODEL],
            viewport=raster[GL_VIEWPORT],
            cull_face=caps[GL_CULL_FACE],
            cull_face_mode=raster[GL_CULL_FACE_MODE],
            front_face=raster[GL_FRONT_FACE],
            depth_func=raster[GL_DEPTH_FUNC],
            depth_mask=raster[GL_DEPTH_WRITEMASK],
            blend_src=raster[GL_BLEND_SRC],
            blend_dst=raster[GL_BLEND_DST],
            point_size=_finite_or(raster[GL_POINT_SIZE], 1.0),
            line_width=_finite_or(raster[GL_LINE_WIDTH], 1.0),
            fog=caps[GL_FOG],
            fog_mode=raster[GL_FOG_MODE],
            fog_density=raster[GL_FOG_DENSITY],
            fog_start=raster[GL_FOG_START],
            fog_end=raster[GL_FOG_END],
            fog_color=raster[GL_FOG_COLOR],
            **alpha_test_fields(caps[GL_ALPHA_TEST], raster[GL_ALPHA_TEST_FUNC], raster[GL_ALPHA_TEST_REF],
                                multisample["sample_alpha_to_one"]),
            alpha_ref=raster[GL_ALPHA_TEST_REF],
            depth_range=raster[GL_DEPTH_RANGE],
            polygon_mode_front=raster[GL_POLYGON_MODE][0],
            polygon_mode_back=raster[GL_POLYGON_MODE][1],
            polygon_offset_factor=raster[GL_POLYGON_OFFSET_FACTOR],
            polygon_offset_units=raster[GL_POLYGON_OFFSET_UNITS],
            polygon_offset_fill=caps[GL_POLYGON_OFFSET_FILL],
            polygon_offset_line=caps[GL_POLYGON_OFFSET_LINE],
            polygon_offset_point=caps[GL_POLYGON_OFFSET_POINT],
            polygon_stipple=self.polygon_stipple if caps[GL_POLYGON_STIPPLE] else None,
            line_stipple=(raster[GL_LINE_STIPPLE_REPEAT], raster[GL_LINE_STIPPLE_PATTERN]) if caps[GL_LINE_STIPPLE] else None,
            clip_planes=self.clip_planes.enabled(self.is_enabled),
            color_sum=caps[GL_COLOR_SUM],
            fog_coord_source=raster[GL_FOG_COORD_SRC] == GL_FOG_COORD,
            **fields,
            **self.fragment_fields(),
            **multisample,
            **smooth_fields(caps, self.config),
        )
        return state

    # -- queries ---------------------------------------------------------------------------
    def get(self, pname: int) -> tuple:
        """glGet*: the value of ``pname`` as a tuple of numbers."""
        m = self.matrices
        matrices = {GL_MODELVIEW_MATRIX: GL_MODELVIEW, GL_PROJECTION_MATRIX: GL_PROJECTION, GL_TEXTURE_MATRIX: GL_TEXTURE}
        if pname in matrices:
            return tuple(to_gl(m.top(matrices[pname])))
        depths = {GL_MODELVIEW_STACK_DEPTH: GL_MODELVIEW, GL_PROJECTION_STACK_DEPTH: GL_PROJECTION, GL_TEXTURE_STACK_DEPTH: GL_TEXTURE}
        if pname in depths:
            return (m.depth(depths[pname]),)
        simple = {
            GL_MATRIX_MODE: m.mode,
            GL_COLOR_MATERIAL_FACE: self.lighting.color_material_face,
            GL_COLOR_MATERIAL_PARAMETER: self.lighting.color_material_mode,
            GL_MAX_LIGHTS: defaults.MAX_LIGHTS,
            GL_MAX_MODELVIEW_STACK_DEPTH: defaults.MAX_MODELVIEW_STACK_DEPTH,
            GL_MAX_PROJECTION_STACK_DEPTH: defaults.MAX_PROJECTION_STACK_DEPTH,
            GL_MAX_TEXTURE_STACK_DEPTH: defaults.MAX_TEXTURE_STACK_DEPTH,
            GL_MAX_TEXTURE_SIZE: defaults.MAX_TEXTURE_SIZE,
            GL_CURRENT_COLOR: self.vertices.color,
            GL_CURRENT_NORMAL: self.vertices.normal,
            GL_CURRENT_TEXTURE_COORDS: self.vertices.unit_texcoord(self.textures.active),
            GL_CURRENT_SECONDARY_COLOR: self.vertices.secondary_color,
            GL_CURRENT_FOG_COORD: self.vertices.fog_coord,
            GL_CLIENT_ACTIVE_TEXTURE: GL_TEXTURE0 + self.vertices.client_unit,
            GL_MAX_VIEWPORT_DIMS: defaults.MAX_VIEWPORT_DIMS,
            GL_ATTRIB_STACK_DEPTH: len(self.attributes.entries),
            GL_MAX_ATTRIB_STACK_DEPTH: MAX_ATTRIB_STACK_DEPTH,
            **(self.framebuffer_queries() if pname in FRAMEBUFFER_PNAMES else {}),
            GL_MAX_CLIP_PLANES: defaults.MAX_CLIP_PLANES,
            GL_EDGE_FLAG: self.vertices.edge_flag,
            GL_EDGE_FLAG_ARRAY: GL_EDGE_FLAG_ARRAY in self.vertices.enabled_arrays,
            GL_EDGE_FLAG_ARRAY_STRIDE: getattr(self.vertices.arrays.get(GL_EDGE_FLAG_ARRAY), "stride", 0),
        }
        if pname in simple:
            value = simple[pname]
        elif pname in self.pixel_store:  # before raster, which holds only their defaults
            value = self.pixel_store[pname]
        elif pname in queries.QUERIES:
            value = queries.QUERIES[pname](self)
        elif pname in self.raster:
            value = self.raster[pname]
        elif pname in self.lighting.model:
            value = self.lighting.model[pname]
        elif pname in self.caps:
            value = self.caps[pname]
        elif pname in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                       GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY):
            value = self.vertices.array_enabled(pname)  # glGet reads the client array enables too
        elif self.pixels.knows(pname):
            value = self.pixels.get(pname)
        elif pname in self.evaluators.grid:
            value = self.evaluators.grid[pname]
        elif pname == GL_MAX_EVAL_ORDER:
            value = MAX_EVAL_ORDER
        elif pname in RenderModes.QUERIES:
            value = self.render_modes.get(pname)
        elif self.textures.knows(pname):
            value = self.textures.get(pname)
        else:
            value = self.textures.get(pname)  # raises GL_INVALID_ENUM for unknown names
        if isinstance(value, tuple):
            return value
        if isinstance(value, bool):
            return (int(value),)
        return (value,)
