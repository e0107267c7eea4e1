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
from glfixed.frame import TRIANGLES, Clear, Draw, LINES, RenderState
from glfixed.tracker import defaults
from glfixed.tracker.assembly import VERTICES_PER_PRIMITIVE, assemble
from glfixed.tracker.attributes import MAX_ATTRIB_STACK_DEPTH, AttribStack
from glfixed.tracker.display_lists import DisplayLists
from glfixed.tracker.lighting import Lighting
from glfixed.tracker.matrices import MatrixStacks
from glfixed.tracker.overrides import Overrides
from glfixed.tracker.values import clamp01, clamped_color
from glfixed.transforms import to_gl
from glfixed.tracker.textures import TextureTracker
from glfixed.tracker.vertices import Vertices

def _finite_or(value: float, fallback: float) -> float:
    """A size the backends can draw with: NaN and infinities (accepted, GL 2.1 2.1.1) draw at ``fallback``."""
    return value if math.isfinite(value) else fallback


_CLEAR_BITS = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT


class Tracker:
    """Every piece of state of one GL context, and the commands drawn since the last frame."""

    def __init__(self, width: int, height: int) -> None:
        self.error = GL_NO_ERROR
        self.last_error_message = ""
        self.caps = dict(defaults.CAPABILITIES)
        self.raster = dict(defaults.RASTER_DEFAULTS)
        self.raster[GL_VIEWPORT] = (0, 0, int(width), int(height))
        self.raster[GL_POLYGON_MODE] = (GL_FILL, GL_FILL)
        self.raster.update(defaults.FOG_DEFAULTS)
        self.raster.update(defaults.ALPHA_TEST_DEFAULTS)
        self.raster.update(defaults.HINT_DEFAULTS)
        self.pixel_store = {k: self.raster[k] for k in (
            GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH,
            GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS)}
        self.matrices = MatrixStacks()
        self.lighting = Lighting(self.changed)
        self.textures = TextureTracker(self.changed)
        self.vertices = Vertices()
        self.lists = DisplayLists()
        self.attributes = AttribStack()
        self.commands: list[Clear | Draw] = []
        self._open: list[Draw] = []  # the batch being merged, not yet in commands
        self._shape_cache: dict[tuple, tuple] = {}
        self._snapshot: RenderState | None = None
        #: a viewer's overrides, applied on top of the program's own state
        self.overrides = Overrides()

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

    # -- enables -------------------------------------------------------------------
    def enable(self, cap: int, on: bool) -> None:
        self.check_outside_begin_end("glEnable/glDisable")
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
        if cap in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY):
            return cap in self.vertices.enabled_arrays
        raise GLError(GL_INVALID_ENUM, f"not a capability: {int(cap):#x}")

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
        if face not in defaults.FACES or mode not in (GL_POINT, GL_LINE, GL_FILL):
            raise GLError(GL_INVALID_ENUM, "glPolygonMode: bad face or mode")
        front, back = self.raster[GL_POLYGON_MODE]
        front = mode if face in (GL_FRONT, GL_FRONT_AND_BACK) else front
        back = mode if face in (GL_BACK, GL_FRONT_AND_BACK) else back
        self.raster[GL_POLYGON_MODE] = (front, back)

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
        elif pname == GL_FOG_COLOR:
            value = clamped_color(values, False, "GL_FOG_COLOR")  # GL clamps it (glFog reference page)
        else:
            if pname == GL_FOG_DENSITY and values[0] < 0.0:
                raise GLError(GL_INVALID_VALUE, f"glFog(GL_FOG_DENSITY, {values[0]}): must be >= 0")
            value = values[0]
        self.raster[pname] = value
        self.changed()

    def set_hint(self, target: int, mode: int) -> None:
        self.check_outside_begin_end("glHint")
        if target not in defaults.HINT_DEFAULTS:
            raise GLError(GL_INVALID_ENUM, f"glHint: {int(target):#x} is not a hint target")
        if mode not in defaults.HINT_MODES:
            raise GLError(GL_INVALID_ENUM, f"glHint: {int(mode):#x} is not GL_FASTEST, GL_NICEST or GL_DONT_CARE")
        self.raster[target] = int(mode)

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
        mode, position, normal, color, texcoord = self.vertices.end()
        self._emit(mode, position, normal, color, texcoord)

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
        self._emit(mode, position, normal_a, color_a, texcoord_a)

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
        return self.vertices.gather(indices)

    def draw_gathered(self, mode: int, arrays: tuple | None) -> None:
        """Draw what :meth:`gather_client_arrays` returned (a display list keeps that, GL 2.1 5.4)."""
        if arrays is not None:
            self._emit(mode, *arrays)

    @property
    def current_texcoord(self) -> tuple[float, float, float, float]:
        return self.vertices.texcoord

    def draw_mesh(self, mode: int, position, normal, color, texcoord, indices, cache_key) -> None:
        """A mesh of the scene API: arrays already (N, 4)/(N, 3)/(N, 4)/(N, 4) float32
        and triangle/line/point ``indices`` of ``mode``'s kind; the backend may keep
        its upload under ``cache_key``."""
        kind = VERTICES_PER_PRIMITIVE[mode]
        self._append(Draw(
            state=self.render_state(), modelview=self._modelview(), projection=self.matrices.projection,
            texture_matrix=self.matrices.texture, position=position, normal=normal, color=color,
            texcoord=texcoord, vertices_per_primitive=kind, indices=indices, cache_key=cache_key))

    def _modelview(self) -> np.ndarray:
        view = self.overrides.view
        return self.matrices.modelview if view is None else view @ self.matrices.modelview

    def _emit(self, mode: int, position, normal, color, texcoord) -> None:
        indices = assemble(mode, len(position), self.render_state().shade_model)
        kind = VERTICES_PER_PRIMITIVE[mode]
        if kind == TRIANGLES and (self.raster[GL_POLYGON_MODE] != (GL_FILL, GL_FILL) or self.overrides.wireframe):
            indices, kind = self._polygon_mode(indices)
        if len(indices) == 0:
            return
        self._append(Draw(
            state=self.render_state(), modelview=self._modelview(), projection=self.matrices.projection,
            texture_matrix=self.matrices.texture, position=position, normal=normal, color=color,
            texcoord=texcoord, vertices_per_primitive=kind, indices=indices))

    def _polygon_mode(self, indices: np.ndarray) -> tuple[np.ndarray, int]:
        """glPolygonMode(GL_LINE or GL_POINT) for both faces: triangle edges or corners.

        glfixed applies the front face's mode to every polygon and draws the
        edges of the triangles it split polygons into (documented limitation).
        """
        tri = indices.reshape(-1, 3)
        if self.raster[GL_POLYGON_MODE][0] == GL_POINT and not self.overrides.wireframe:
            return np.unique(tri.reshape(-1)).astype(np.uint32), 1
        edges = np.stack([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]], axis=1)
        return np.ascontiguousarray(edges, dtype=np.uint32).reshape(-1), LINES

    def _append(self, draw: Draw) -> None:
        """Queue a draw; consecutive draws with one state and one set of matrices
        (the strips of a gluSphere, a glBegin/glEnd per quad...) become one batch."""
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
        )

    def _close_batch(self) -> None:
        """Concatenate the open batch once (not at every append: that would be quadratic)."""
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
            )
        self.commands.append(first)
        self._open = []

    def draw_primitives(self, primitives) -> None:
        """Draw the glBegin/glEnd groups of a :mod:`glfixed.shapes` generator as one batch.

        Equivalent to one :meth:`draw_arrays` per group; the assembled arrays
        are kept for the same (immutable, cached) primitives and current
        values, so a backend may keep their upload too.
        """
        self.check_outside_begin_end("draw")
        v = self.vertices
        shade = self.render_state().shade_model
        # the generators cache their Primitive objects: the same objects, the same arrays
        key = (tuple(map(id, primitives)), shade == GL_FLAT, v.normal, v.texcoord, v.color, self.raster[GL_POLYGON_MODE], self.overrides.wireframe)
        entry = self._shape_cache.get(key)
        if entry is None or any(a is not b for a, b in zip(entry[0], primitives)):
            entry = (tuple(primitives), self._assemble_primitives(primitives, shade), object())
            self._shape_cache[key] = entry
            while len(self._shape_cache) > 32:
                self._shape_cache.pop(next(iter(self._shape_cache)))
        _, (kind, position, normal, color, texcoord, indices), token = entry
        if len(indices):
            self._append(Draw(
                state=self.render_state(), modelview=self._modelview(), projection=self.matrices.projection,
                texture_matrix=self.matrices.texture, position=position, normal=normal, color=color,
                texcoord=texcoord, vertices_per_primitive=kind, indices=indices, cache_key=token))
        last = primitives[-1] if primitives else None
        if last is not None and last.normal is not None:
            v.normal = tuple(float(c) for c in last.normal[-1])
        if last is not None and last.texcoord is not None:
            v.texcoord = (float(last.texcoord[-1][0]), float(last.texcoord[-1][1]), 0.0, 1.0)

    def _assemble_primitives(self, primitives, shade: int):
        v = self.vertices
        positions, normals, texcoords, indices, offset = [], [], [], [], 0
        kinds = {VERTICES_PER_PRIMITIVE[p.mode] for p in primitives}
        if len(kinds) > 1:
            raise ValueError("one shape mixes points, lines and triangles")
        for p in primitives:
            n = len(p.position)
            positions.append(p.position)
            normals.append(p.normal if p.normal is not None else np.tile(np.float32(v.normal), (n, 1)))
            texcoords.append(p.texcoord if p.texcoord is not None else np.tile(np.float32(v.texcoord[:2]), (n, 1)))
            indices.append(assemble(p.mode, n, shade) + np.uint32(offset))
            offset += n
        if not primitives:
            empty = np.zeros((0, 4), np.float32)
            return TRIANGLES, empty, empty[:, :3], empty, empty, np.zeros(0, np.uint32)
        position = np.ones((offset, 4), np.float32)
        position[:, :3] = np.concatenate(positions)
        texcoord = np.tile(np.float32(v.texcoord), (offset, 1))
        texcoord[:, :2] = np.concatenate(texcoords)
        color = np.tile(np.float32(v.color), (offset, 1))
        for a in (position, texcoord, color):
            a.flags.writeable = False
        kind = kinds.pop()
        index = np.concatenate(indices).astype(np.uint32)
        if kind == TRIANGLES and (self.raster[GL_POLYGON_MODE] != (GL_FILL, GL_FILL) or self.overrides.wireframe):
            index, kind = self._polygon_mode(index)
        return kind, position, np.concatenate(normals), color, texcoord, index

    def clear(self, mask: int) -> None:
        self.check_outside_begin_end("glClear")
        if mask & ~_CLEAR_BITS:
            raise GLError(GL_INVALID_VALUE, f"glClear: unknown bits in {mask:#x}")
        color = self.raster[GL_COLOR_CLEAR_VALUE] if mask & GL_COLOR_BUFFER_BIT else None
        # glDepthMask(GL_FALSE) protects the depth buffer from glClear too; a frame's
        # Clear means "clear these buffers", unconditionally
        depth = self.raster[GL_DEPTH_CLEAR_VALUE] if mask & GL_DEPTH_BUFFER_BIT and self.raster[GL_DEPTH_WRITEMASK] else None
        if color is not None or depth is not None:
            self._close_batch()
            self.commands.append(Clear(color=color, depth=depth))

    def pending_commands(self) -> list[Clear | Draw]:
        """The commands recorded since the last flush, left in place (a viewer reads them)."""
        self._close_batch()
        return list(self.commands)

    def take_commands(self) -> list[Clear | Draw]:
        self._close_batch()
        commands, self.commands = self.commands, []
        return commands

    # -- snapshot --------------------------------------------------------------------------
    def render_state(self) -> RenderState:
        if self._snapshot is None:
            self._snapshot = self._build_snapshot()
        return self._snapshot

    def _build_snapshot(self) -> RenderState:
        caps, raster, model = self.caps, self.raster, self.lighting.model
        fields = self.textures.render_fields(self.is_enabled)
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
            depth_test=caps[GL_DEPTH_TEST],
            depth_func=raster[GL_DEPTH_FUNC],
            depth_mask=raster[GL_DEPTH_WRITEMASK],
            blend=caps[GL_BLEND],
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
            alpha_test=caps[GL_ALPHA_TEST],
            alpha_func=raster[GL_ALPHA_TEST_FUNC],
            alpha_ref=raster[GL_ALPHA_TEST_REF],
            **fields,
        )
        return self.overrides.apply(state)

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
            GL_CURRENT_TEXTURE_COORDS: self.vertices.texcoord,
            GL_MAX_VIEWPORT_DIMS: defaults.MAX_VIEWPORT_DIMS,
            GL_ATTRIB_STACK_DEPTH: len(self.attributes.entries),
            GL_MAX_ATTRIB_STACK_DEPTH: MAX_ATTRIB_STACK_DEPTH,
        }
        if pname in simple:
            value = simple[pname]
        elif pname in self.pixel_store:  # before raster, which holds the pixel store's defaults too
            value = self.pixel_store[pname]
        elif pname in self.raster:
            value = self.raster[pname]
        elif pname in self.lighting.model:
            value = self.lighting.model[pname]
        elif pname in self.caps:
            value = self.caps[pname]
        elif pname in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY):
            value = pname in self.vertices.enabled_arrays  # glGet reads the client array enables too
        else:
            value = self.textures.get(pname)  # raises GL_INVALID_ENUM for unknown names
        if isinstance(value, tuple):
            return value
        if isinstance(value, bool):
            return (int(value),)
        return (value,)
