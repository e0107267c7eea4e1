"""The GPU backend: runs frames with ModernGL on GLSL programs built from
``shaders/fixed.glsl``.

Structural facts of a :class:`~glfixed.frame.RenderState` (which lights are on and
of which kind, two-side, shade model, colour-material mapping, texture format and
environment, texgen modes, ...) become ``#define``s that select a cached program;
every number goes into one std140 uniform block (``FixedState``) that is rewritten
only when the draw's state snapshot changes.  Matrices are per-draw uniforms.
"""

from __future__ import annotations

import functools
import math
from collections import OrderedDict
from typing import Any

import moderngl
import numpy as np

from glfixed import constants as gl
from glfixed.backends.shader_source import build_source
from glfixed.contexts.headless import enter, give_back
from glfixed.frame import (
    LINES, POINTS, TRIANGLES, Clear, Draw, Frame, MaterialState, RenderState, TextureState,
)

#: the program source (split into stages by VERTEX_SHADER / FRAGMENT_SHADER)
PROGRAM_SOURCE = "fixed.glsl"
BLOCK_NAME = "FixedState"
BLOCK_BINDING = 0
TEXTURE_UNIT = 0
BUMP_UNIT = 1
MAX_LIGHTS = 8

# std140 layout of FixedState, in vec4 rows (see shaders/common.glsl)
_MATERIAL_ROWS = 6
_LIGHT_ROWS = 12
_ROW_SCENE_AMBIENT = 2 * _MATERIAL_ROWS
_ROW_ENV_COLOR = _ROW_SCENE_AMBIENT + 1
_ROW_MISC = _ROW_ENV_COLOR + 1
_ROW_TEXGEN_OBJECT = _ROW_MISC + 1
_ROW_TEXGEN_EYE = _ROW_TEXGEN_OBJECT + 4
_ROW_LIGHTS = _ROW_TEXGEN_EYE + 4
_ROW_FOG_PARAMS = _ROW_LIGHTS + MAX_LIGHTS * _LIGHT_ROWS
_ROW_FOG_COLOR = _ROW_FOG_PARAMS + 1
BLOCK_ROWS = _ROW_FOG_COLOR + 1
BLOCK_SIZE = BLOCK_ROWS * 16

# wrap handling: (shader emulation code, sampler wrap) -- codes as in common.glsl
_WRAP_HW, _WRAP_MIRROR, _WRAP_CLAMP = 0, 1, 2
_NEAREST_MIN = (gl.GL_NEAREST, gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_NEAREST_MIPMAP_LINEAR)

_DEPTH_FUNCS = {
    gl.GL_NEVER: "0", gl.GL_LESS: "<", gl.GL_EQUAL: "==", gl.GL_LEQUAL: "<=",
    gl.GL_GREATER: ">", gl.GL_NOTEQUAL: "!=", gl.GL_GEQUAL: ">=", gl.GL_ALWAYS: "1",
}
_CULL_FACES = {gl.GL_FRONT: "front", gl.GL_BACK: "back", gl.GL_FRONT_AND_BACK: "front_and_back"}
_MODES = {POINTS: moderngl.POINTS, LINES: moderngl.LINES, TRIANGLES: moderngl.TRIANGLES}

_VERTEX_FORMAT = "4f 3f 4f 4f"
_VERTEX_ATTRIBUTES = ("in_position", "in_normal", "in_color", "in_texcoord")


# ---------------------------------------------------------------------------
# program variants


def _color_material_flags(state: RenderState) -> dict[str, bool]:
    props = {
        gl.GL_EMISSION: ("EMISSION",),
        gl.GL_AMBIENT: ("AMBIENT",),
        gl.GL_DIFFUSE: ("DIFFUSE",),
        gl.GL_SPECULAR: ("SPECULAR",),
        gl.GL_AMBIENT_AND_DIFFUSE: ("AMBIENT", "DIFFUSE"),
    }[state.color_material_mode]
    faces = {gl.GL_FRONT: ("FRONT",), gl.GL_BACK: ("BACK",),
             gl.GL_FRONT_AND_BACK: ("FRONT", "BACK")}[state.color_material_face]
    return {f"CM_{face}_{prop}": True for face in faces for prop in props}


def _is_nearest(tex: TextureState) -> bool:
    return tex.mag_filter == gl.GL_NEAREST and tex.min_filter in _NEAREST_MIN


def point_width(size: float) -> float:
    """The whole width a non-antialiased point rasterizes at: the nearest integer,
    halves rounding down as Mesa's legacy pipeline does (2.5 -> 2), at least 1."""
    return float(max(1, math.ceil(size - 0.5)))


def _wrap_plan(wrap: int, tex: TextureState) -> tuple[int, str]:
    """(shader emulation, sampler wrap 'repeat' | 'edge' | 'border') for one axis.

    MIRRORED_REPEAT is folded in the shader and sampled clamped to edge, which
    filters exactly as mirrored repeat does.  GL 1.x CLAMP clamps the coordinate
    to [0, 1] and samples with the border, so LINEAR blends half the border in at
    the edges; with nearest filtering that equals CLAMP_TO_EDGE.
    """
    if wrap == gl.GL_REPEAT:
        return _WRAP_HW, "repeat"
    if wrap == gl.GL_CLAMP_TO_EDGE:
        return _WRAP_HW, "edge"
    if wrap == gl.GL_CLAMP_TO_BORDER:
        return _WRAP_HW, "border"
    if wrap == gl.GL_MIRRORED_REPEAT:
        return _WRAP_MIRROR, "edge"
    if wrap == gl.GL_CLAMP:
        return (_WRAP_HW, "edge") if _is_nearest(tex) else (_WRAP_CLAMP, "border")
    raise ValueError(f"unknown texture wrap mode 0x{wrap:04X}")


def _tex_wraps(tex: TextureState) -> tuple[tuple[int, str], tuple[int, str]]:
    s = _wrap_plan(tex.wrap_s, tex)
    t = _wrap_plan(tex.wrap_t, tex) if tex.target == gl.GL_TEXTURE_2D else (_WRAP_HW, "edge")
    return s, t


def program_defines(state: RenderState) -> dict[str, Any]:
    """The ``#define``s (structural facts only, no numbers) of the program for
    ``state``.  Equal dicts mean the same program."""
    d: dict[str, Any] = {}
    lighting = state.lighting
    d["LIGHTING"] = lighting
    per_fragment = lighting and state.shade_model == gl.GL_PER_FRAGMENT_GLFIXED
    d["PER_FRAGMENT"] = per_fragment
    d["FLAT"] = state.shade_model == gl.GL_FLAT
    if lighting:
        lights = [light for light in state.lights if light.enabled]
        d["NUM_LIGHTS"] = len(lights)
        for k, light in enumerate(lights):
            d[f"L{k}_POSITIONAL"] = not light.directional
            d[f"L{k}_SPOT"] = light.spot
            d[f"L{k}_ATTEN"] = light.attenuated
        d["TWO_SIDE"] = state.two_side
        d["LOCAL_VIEWER"] = state.local_viewer
        d["SEPARATE_SPECULAR"] = state.separate_specular
        d["PHONG_REFLECTION"] = state.specular_model == gl.GL_PHONG_REFLECTION_GLFIXED
        if state.color_material:
            d.update(_color_material_flags(state))
    tex = state.texture
    bump = state.bump_map if per_fragment else None
    if tex is not None:
        d["TEXTURE"] = True
        d["TEX_1D"] = tex.target == gl.GL_TEXTURE_1D
        d["TEX_BASE"] = tex.base_format
        d["TEX_ENV"] = tex.env_mode
        (ws, _), (wt, _) = _tex_wraps(tex)
        d["WRAP_S"] = ws
        d["WRAP_T"] = wt
    if bump is not None:
        d["BUMP"] = True
        d["BUMP_CHANNEL"] = 3 if bump.base_format == gl.GL_ALPHA else 0
    sphere = False
    if tex is not None or bump is not None:
        for name, gen in zip("STRQ", state.texgen):
            if gen.enabled:
                d[f"TEXGEN_{name}"] = gen.mode
                sphere |= gen.mode == gl.GL_SPHERE_MAP
    if lighting or sphere:
        d["NORMALIZE"] = state.normalize
    if state.fog:
        d["FOG"] = state.fog_mode
    if state.alpha_test and state.alpha_func != gl.GL_ALWAYS:
        d["ALPHA_FUNC"] = state.alpha_func
    return d


def program_key(state: RenderState) -> tuple:
    """The variant-cache key of ``state``: its defines, as a hashable tuple."""
    return tuple(program_defines(state).items())


# ---------------------------------------------------------------------------
# uniform data


def _rgba(c) -> np.ndarray:
    return np.asarray(c, dtype=np.float64)


def _normalized(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def pack_state(state: RenderState) -> bytes:
    """The FixedState uniform block of ``state`` (std140, float32).

    Per-light products are precomputed as Mesa does; the shader forms them itself
    for the property that COLOR_MATERIAL tracks.
    """
    rows = np.zeros((BLOCK_ROWS, 4), dtype=np.float64)
    acs = _rgba(state.light_model_ambient)
    mats: tuple[MaterialState, MaterialState] = (state.front_material, state.back_material)
    for f, m in enumerate(mats):
        r = f * _MATERIAL_ROWS
        rows[r + 0] = m.emission
        rows[r + 1] = m.ambient
        rows[r + 2] = m.diffuse
        rows[r + 3] = m.specular
        rows[r + 4] = _rgba(m.emission) + _rgba(m.ambient) * acs
        rows[r + 5, 0] = m.shininess
    rows[_ROW_SCENE_AMBIENT] = acs
    if state.texture is not None:
        rows[_ROW_ENV_COLOR] = state.texture.env_color
    rows[_ROW_MISC, 0] = state.bump_scale
    rows[_ROW_MISC, 1] = alpha_ref_fixed(state.alpha_ref)
    rows[_ROW_FOG_PARAMS] = fog_params(state)
    rows[_ROW_FOG_COLOR] = np.clip(_rgba(state.fog_color), 0.0, 1.0)
    for c, gen in enumerate(state.texgen[:4]):
        rows[_ROW_TEXGEN_OBJECT + c] = gen.object_plane
        rows[_ROW_TEXGEN_EYE + c] = gen.eye_plane
    enabled = [light for light in state.lights if light.enabled][:MAX_LIGHTS]
    for k, light in enumerate(enabled):
        r = _ROW_LIGHTS + k * _LIGHT_ROWS
        pos = np.asarray(light.position, dtype=np.float64)
        if light.directional:
            rows[r + 0, :3] = _normalized(pos[:3])
        else:
            rows[r + 0] = pos
        rows[r + 1, :3] = _normalized(light.spot_direction)
        rows[r + 1, 3] = math.cos(math.radians(light.spot_cutoff))
        rows[r + 2] = (light.spot_exponent, light.constant_attenuation,
                       light.linear_attenuation, light.quadratic_attenuation)
        rows[r + 3] = light.ambient
        rows[r + 4] = light.diffuse
        rows[r + 5] = light.specular
        for f, m in enumerate(mats):
            rows[r + 6 + f] = _rgba(m.ambient) * _rgba(light.ambient)
            rows[r + 8 + f] = _rgba(m.diffuse) * _rgba(light.diffuse)
            rows[r + 10 + f] = _rgba(m.specular) * _rgba(light.specular)
    return rows.astype(np.float32).tobytes()


def fog_params(state: RenderState) -> tuple[float, float, float, float]:
    """(-1/(end-start), end/(end-start), density/ln 2, density/sqrt(ln 2)), the forms
    Mesa precomputes: linear f = c x + y, exp f = 2^-(c z), exp2 f = 2^-((c w)^2).
    start = end (undefined in GL) gives Mesa's f = 0 (all fog)."""
    n = state.fog_end - state.fog_start
    scale = 0.0 if n == 0.0 else -1.0 / n
    return (scale, -state.fog_end * scale, state.fog_density / math.log(2.0),
            state.fog_density / math.sqrt(math.log(2.0)))


def alpha_ref_fixed(ref: float) -> float:
    """The alpha test's reference as the 8-bit value it is compared as (GL 2.1 section 4.1.4):
    ref * 255 in float32, halves to even, as llvmpipe converts it."""
    return float(np.rint(np.float32(min(max(ref, 0.0), 1.0)) * np.float32(255.0)))


def normal_matrix(modelview: np.ndarray, rescale: bool, normalize: bool) -> np.ndarray:
    """Inverse-transpose of the modelview 3x3 (float64), times GL's rescale factor
    f = 1 / |third row of the inverse 3x3| (GL 2.1 section 2.11.3) when
    GL_RESCALE_NORMAL is on and GL_NORMALIZE (which wins) is off."""
    m3 = np.asarray(modelview, dtype=np.float64)[:3, :3]
    if not np.isfinite(m3).all():  # unspecified results (GL 2.1 2.1.1); LAPACK's SVD may never return
        inv = np.full((3, 3), np.nan)
    else:
        try:
            inv = np.linalg.inv(m3)
        except np.linalg.LinAlgError:  # singular: GL 2.1 2.11.3 has no inverse; Mesa uses the identity
            inv = np.eye(3)
    nm = inv.T
    if rescale and not normalize:
        length = np.linalg.norm(inv[2, :])
        if length > 0:
            nm = nm / length
    return nm


def _texels_rgba(data: np.ndarray, base_format: int) -> np.ndarray:
    """(h, w, c) floats of a base format -> (h, w, 4) uint8 as the shader expects:
    ALPHA (0,0,0,A), LUMINANCE (L,L,L,1), LUMINANCE_ALPHA (L,L,L,A), INTENSITY (I,I,I,I)."""
    data = np.asarray(data, dtype=np.float32)
    if data.ndim == 2:
        data = data[:, :, None]
    h, w, c = data.shape
    out = np.ones((h, w, 4), dtype=np.float32)
    if base_format == gl.GL_RGBA:
        out[:] = data[:, :, :4]
    elif base_format == gl.GL_RGB:
        out[:, :, :3] = data[:, :, :3]
    elif base_format == gl.GL_ALPHA:
        out[:, :, :3] = 0.0
        out[:, :, 3] = data[:, :, 0]
    elif base_format == gl.GL_LUMINANCE:
        out[:, :, :3] = data[:, :, :1]
    elif base_format == gl.GL_LUMINANCE_ALPHA:
        out[:, :, :3] = data[:, :, :1]
        out[:, :, 3] = data[:, :, 1]
    elif base_format == gl.GL_INTENSITY:
        out[:] = data[:, :, :1]
    else:
        raise ValueError(f"unknown texture base format 0x{base_format:04X}")
    return np.clip(np.rint(out * 255.0), 0, 255).astype(np.uint8)


def _border_rgba(color, base_format: int) -> tuple[float, float, float, float]:
    """The border colour converted to the texture's base format (as texels are)."""
    r, g, b, a = (min(max(float(x), 0.0), 1.0) for x in color)
    return {
        gl.GL_RGBA: (r, g, b, a),
        gl.GL_RGB: (r, g, b, 1.0),
        gl.GL_ALPHA: (0.0, 0.0, 0.0, a),
        gl.GL_LUMINANCE: (r, r, r, 1.0),
        gl.GL_LUMINANCE_ALPHA: (r, r, r, a),
        gl.GL_INTENSITY: (r, r, r, r),
    }[base_format]


def _mat_bytes(m: np.ndarray) -> bytes:
    """A column-vector-convention float64 matrix as GL's column-major float32."""
    return np.ascontiguousarray(np.asarray(m, dtype=np.float64).T, dtype=np.float32).tobytes()


# ---------------------------------------------------------------------------


class _Program:
    """A compiled variant and the uniforms it kept."""

    def __init__(self, ctx: moderngl.Context, defines: dict[str, Any]) -> None:
        self.defines = defines
        self.program = ctx.program(
            vertex_shader=build_source(PROGRAM_SOURCE, "VERTEX_SHADER", defines),
            fragment_shader=build_source(PROGRAM_SOURCE, "FRAGMENT_SHADER", defines),
        )
        block = self.program.get(BLOCK_NAME, None)
        if block is not None:
            block.binding = BLOCK_BINDING
        self.block_size = block.size if block is not None else 0
        self.uniforms = {
            name: self.program[name]
            for name in ("u_mvp", "u_modelview", "u_normal_matrix", "u_texture_matrix", "u_point_size", "u_viewport")
            if self.program.get(name, None) is not None
        }
        for name, unit in (("u_texture", TEXTURE_UNIT), ("u_bump", BUMP_UNIT)):
            uniform = self.program.get(name, None)
            if uniform is not None:
                uniform.value = unit

    def release(self) -> None:
        self.program.release()


def _in_context(method):
    """Make the backend's GL context current before the method runs: a process may
    hold several glfixed contexts, and GL commands go to whichever is current.

    It stays current afterwards.  (glcontext's ``__exit__`` restores a single
    saved context, so nested ``with ctx:`` blocks would leave none current.)
    """

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        enter(self.ctx)
        return method(self, *args, **kwargs)

    return wrapper


class GpuBackend:
    """Renders frames with ModernGL into an offscreen framebuffer or a given one.

    Args:
        ctx: a ModernGL context (GL 3.3 core or newer).
        width, height: framebuffer size in pixels.
        framebuffer: render here (e.g. a window's ``ctx.screen``); None creates an
            offscreen RGBA8 colour + 24-bit depth framebuffer owned by the backend.
        owns_context: release ``ctx`` itself in :meth:`release` (a headless
            context made for this backend; a window's context belongs to the window).
    """

    name = "gpu"

    def __init__(self, ctx: moderngl.Context, width: int, height: int,
                 framebuffer: moderngl.Framebuffer | None = None, owns_context: bool = False) -> None:
        self.ctx = ctx
        self.owns_context = owns_context
        self._setup(width, height, framebuffer)

    @_in_context
    def _setup(self, width: int, height: int, framebuffer: moderngl.Framebuffer | None) -> None:
        self.width = int(width)
        self.height = int(height)
        self._own_fbo = framebuffer is None
        self._fbo_parts: list[Any] = []
        self.fbo = framebuffer if framebuffer is not None else self._make_fbo()
        self._programs: dict[tuple, _Program] = {}
        self._key_state: tuple[RenderState, _Program] | None = None  # last lookup
        self._ubo = self.ctx.buffer(reserve=BLOCK_SIZE)
        self._block_state: RenderState | None = None
        self._raster_state: RenderState | None = None
        self._textures: dict[int, tuple[int, moderngl.Texture]] = {}
        self._samplers: dict[tuple, moderngl.Sampler] = {}
        self._meshes: OrderedDict[object, tuple[moderngl.Buffer, moderngl.Buffer, dict]] = OrderedDict()
        self.mesh_cache_size = 64
        #: counters for tests and profiling
        self.stats = {"programs_built": 0, "block_writes": 0, "texture_uploads": 0, "draws": 0}

    # -- framebuffer ---------------------------------------------------------

    def _make_fbo(self) -> moderngl.Framebuffer:
        color = self.ctx.renderbuffer((self.width, self.height), components=4, dtype="f1")
        depth = self.ctx.depth_renderbuffer((self.width, self.height))
        self._fbo_parts = [color, depth]
        return self.ctx.framebuffer(color_attachments=[color], depth_attachment=depth)

    def _release_fbo(self) -> None:
        if self._own_fbo:
            self.fbo.release()
            for part in self._fbo_parts:
                part.release()
            self._fbo_parts = []

    @_in_context
    def resize(self, width: int, height: int) -> None:
        """Reallocate the framebuffer (contents become undefined)."""
        self.width, self.height = int(width), int(height)
        if self._own_fbo:
            self._release_fbo()
            self.fbo = self._make_fbo()
        self._raster_state = None

    # -- programs and state --------------------------------------------------

    def program_for(self, state: RenderState) -> _Program:
        """The cached program variant for ``state`` (compiled on first use)."""
        if self._key_state is not None and self._key_state[0] == state:
            return self._key_state[1]
        key = program_key(state)
        prog = self._programs.get(key)
        if prog is None:
            prog = _Program(self.ctx, dict(key))
            if prog.block_size not in (0, BLOCK_SIZE):
                raise RuntimeError(
                    f"{BLOCK_NAME} is {prog.block_size} bytes in GLSL but {BLOCK_SIZE} in gpu.py")
            self._programs[key] = prog
            self.stats["programs_built"] += 1
        self._key_state = (state, prog)
        return prog

    def _upload_block(self, state: RenderState) -> None:
        if self._block_state is not None and self._block_state == state:
            return
        self._ubo.write(pack_state(state))
        self._block_state = state
        self.stats["block_writes"] += 1

    def _apply_raster(self, state: RenderState) -> None:
        if self._raster_state is not None and self._raster_state == state:
            return
        ctx = self.ctx
        flags = 0
        if state.depth_test:
            flags |= moderngl.DEPTH_TEST
        if state.cull_face:
            flags |= moderngl.CULL_FACE
        if state.blend:
            flags |= moderngl.BLEND
        ctx.enable_only(flags)
        if state.depth_test:
            ctx.depth_func = _DEPTH_FUNCS[state.depth_func]
        ctx.cull_face = _CULL_FACES[state.cull_face_mode]
        ctx.front_face = "cw" if state.front_face == gl.GL_CW else "ccw"
        if state.blend:
            ctx.blend_func = (state.blend_src, state.blend_dst)
            ctx.blend_equation = moderngl.FUNC_ADD
        self.fbo.depth_mask = bool(state.depth_mask)
        self.fbo.viewport = tuple(int(v) for v in state.viewport)
        ctx.point_size = point_width(state.point_size)
        ctx.line_width = float(state.line_width)
        self._raster_state = state

    # -- textures ------------------------------------------------------------

    def _texture(self, tex: TextureState) -> moderngl.Texture:
        cached = self._textures.get(tex.name)
        if cached is not None and cached[0] == tex.version:
            return cached[1]
        if cached is not None:
            cached[1].release()
        levels = [_texels_rgba(level.data, tex.base_format) for level in tex.levels]
        h, w = levels[0].shape[:2]
        texture = self.ctx.texture((w, h), 4, levels[0].tobytes(), alignment=1)
        if len(levels) > 1:
            texture.build_mipmaps(0, len(levels) - 1)
            for i, level in enumerate(levels[1:], start=1):
                texture.write(level.tobytes(), level=i, alignment=1)
        self._textures[tex.name] = (tex.version, texture)
        self.stats["texture_uploads"] += 1
        return texture

    def _sampler(self, tex: TextureState) -> moderngl.Sampler:
        (_, ws), (_, wt) = _tex_wraps(tex)
        border = _border_rgba(tex.border_color, tex.base_format)
        key = (ws, wt, tex.min_filter, tex.mag_filter, border if "border" in (ws, wt) else None)
        sampler = self._samplers.get(key)
        if sampler is None:
            sampler = self.ctx.sampler()
            sampler.filter = (tex.min_filter, tex.mag_filter)
            if "border" in (ws, wt):
                sampler.border_color = border  # moderngl sets every axis to CLAMP_TO_BORDER
            if ws != "border":
                sampler.repeat_x = ws == "repeat"
            if wt != "border":
                sampler.repeat_y = wt == "repeat"
            self._samplers[key] = sampler
        return sampler

    def _bind_texture(self, tex: TextureState, unit: int) -> None:
        self._texture(tex).use(unit)
        self._sampler(tex).use(unit)

    # -- vertex data ---------------------------------------------------------

    def _buffers(self, draw: Draw) -> tuple[moderngl.Buffer, moderngl.Buffer, dict]:
        n = len(draw.position)
        data = np.empty((n, 15), dtype=np.float32)
        data[:, 0:4] = draw.position
        data[:, 4:7] = draw.normal
        data[:, 7:11] = draw.color
        data[:, 11:15] = draw.texcoord
        vbo = self.ctx.buffer(data.tobytes())
        ibo = self.ctx.buffer(np.ascontiguousarray(draw.indices, dtype=np.uint32).tobytes())
        return vbo, ibo, {}

    def _mesh(self, draw: Draw) -> tuple[moderngl.Buffer, moderngl.Buffer, dict]:
        if draw.cache_key is None:
            return self._buffers(draw)
        mesh = self._meshes.get(draw.cache_key)
        if mesh is not None:
            self._meshes.move_to_end(draw.cache_key)
            return mesh
        mesh = self._buffers(draw)
        self._meshes[draw.cache_key] = mesh
        while len(self._meshes) > self.mesh_cache_size:
            _, old = self._meshes.popitem(last=False)
            self._release_mesh(old)
        return mesh

    @staticmethod
    def _release_mesh(mesh: tuple[moderngl.Buffer, moderngl.Buffer, dict]) -> None:
        vbo, ibo, vaos = mesh
        for vao in vaos.values():
            vao.release()
        vbo.release()
        ibo.release()

    def _vao(self, mesh, prog: _Program) -> moderngl.VertexArray:
        vbo, ibo, vaos = mesh
        vao = vaos.get(id(prog))
        if vao is None:
            vao = self.ctx.vertex_array(
                prog.program, [(vbo, _VERTEX_FORMAT, *_VERTEX_ATTRIBUTES)],
                index_buffer=ibo, index_element_size=4, skip_errors=True)
            vaos[id(prog)] = vao
        return vao

    # -- commands ------------------------------------------------------------

    def _clear(self, c: Clear) -> None:
        if c.color is None and c.depth is None:
            return
        fbo = self.fbo
        saved_depth_mask = fbo.depth_mask
        saved_viewport = fbo.viewport
        fbo.viewport = (0, 0, self.width, self.height)
        fbo.depth_mask = c.depth is not None
        color = tuple(min(max(float(x), 0.0), 1.0) for x in (c.color or (0, 0, 0, 0)))
        depth = min(max(float(c.depth), 0.0), 1.0) if c.depth is not None else 1.0
        if c.color is None:
            saved_color_mask = fbo.color_mask
            fbo.color_mask = (False, False, False, False)
            fbo.clear(*color, depth=depth)
            fbo.color_mask = saved_color_mask
            fbo.use()  # moderngl 5 sends a restored colour mask to GL only on use()
        else:
            fbo.clear(*color, depth=depth)
        fbo.depth_mask = saved_depth_mask
        fbo.viewport = saved_viewport

    def _draw(self, draw: Draw) -> None:
        if len(draw.indices) == 0:
            return
        state = draw.state
        prog = self.program_for(state)
        self._apply_raster(state)
        if prog.block_size:
            self._upload_block(state)
            self._ubo.bind_to_uniform_block(BLOCK_BINDING)
        u = prog.uniforms
        mv = np.asarray(draw.modelview, dtype=np.float64)
        if "u_mvp" in u:
            u["u_mvp"].write(_mat_bytes(np.asarray(draw.projection, dtype=np.float64) @ mv))
        if "u_modelview" in u:
            u["u_modelview"].write(_mat_bytes(mv))
        if "u_normal_matrix" in u:
            u["u_normal_matrix"].write(_mat_bytes(normal_matrix(mv, state.rescale_normal, state.normalize)))
        if "u_texture_matrix" in u:
            u["u_texture_matrix"].write(_mat_bytes(draw.texture_matrix))
        if "u_point_size" in u:
            points = draw.vertices_per_primitive == POINTS
            u["u_point_size"].value = point_width(state.point_size) if points else 0.0
            u["u_viewport"].value = tuple(float(v) for v in state.viewport)
        if prog.defines.get("TEXTURE"):
            self._bind_texture(state.texture, TEXTURE_UNIT)
        if prog.defines.get("BUMP"):
            self._bind_texture(state.bump_map, BUMP_UNIT)
        mesh = self._mesh(draw)
        try:
            self._vao(mesh, prog).render(_MODES[draw.vertices_per_primitive], vertices=len(draw.indices))
        finally:
            if draw.cache_key is None:
                self._release_mesh(mesh)
        self.stats["draws"] += 1

    @_in_context
    def execute(self, frame: Frame) -> None:
        """Run the frame's Clear and Draw commands, in order."""
        if self._own_fbo and (frame.width, frame.height) != (self.width, self.height):
            self.resize(frame.width, frame.height)
        for name in frame.deleted_textures:
            cached = self._textures.pop(name, None)
            if cached is not None:
                cached[1].release()
        self.fbo.use()
        self._raster_state = None  # someone else may have used the context
        for command in frame.commands:
            if isinstance(command, Clear):
                self._clear(command)
            else:
                self._draw(command)

    @_in_context
    def finish(self) -> None:
        """glFinish: block until the GPU (llvmpipe's threads) has finished every command."""
        self.ctx.finish()

    # -- reading -------------------------------------------------------------

    @_in_context
    def read_color(self) -> np.ndarray:
        """The colour buffer as (height, width, 4) uint8, row 0 at the bottom."""
        data = self.fbo.read(viewport=(0, 0, self.width, self.height), components=4, alignment=1)
        return np.frombuffer(data, dtype=np.uint8).reshape(self.height, self.width, 4).copy()

    @_in_context
    def read_depth(self) -> np.ndarray:
        """The depth buffer as (height, width) float32 in [0, 1], row 0 at the bottom."""
        data = self.fbo.read(viewport=(0, 0, self.width, self.height), components=1,
                             attachment=-1, alignment=1, dtype="f4")
        return np.frombuffer(data, dtype=np.float32).reshape(self.height, self.width).copy()

    def info(self) -> dict[str, str]:
        """GL_VENDOR, GL_RENDERER and GL_VERSION of the context."""
        info = self.ctx.info
        return {k: str(info.get(k, "")) for k in ("GL_VENDOR", "GL_RENDERER", "GL_VERSION")}

    @_in_context
    def release(self) -> None:
        """Free every GL object the backend created."""
        for mesh in self._meshes.values():
            self._release_mesh(mesh)
        self._meshes.clear()
        for prog in self._programs.values():
            prog.release()
        self._programs.clear()
        self._key_state = None
        for _, texture in self._textures.values():
            texture.release()
        self._textures.clear()
        for sampler in self._samplers.values():
            sampler.release()
        self._samplers.clear()
        self._ubo.release()
        self._release_fbo()
        if self.owns_context:
            give_back(self.ctx)
