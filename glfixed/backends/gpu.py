"""The GPU backend: runs frames with ModernGL on GLSL programs built from
``shaders/fixed.glsl``.

Structural facts of a :class:`~glfixed.frame.RenderState` (which lights are on and
of which kind, two-side, shade model, colour-material mapping, texture format and
environment, texgen modes, ...) become ``#define``s that select a cached program;
every number goes into one std140 uniform block (``FixedState``), packed only when
the draw's state snapshot changes and kept by content in a buffer of its own.
Matrices are per-draw uniforms; a run of draws that differ only in their
matrices, materials and light colours is issued as one batch
(:mod:`~glfixed.backends.runs`).  Vertex data of uncached draws streams through
orphaned buffers; reads take only the rectangle asked for.
"""

from __future__ import annotations

import functools
import math
from array import array
from collections import OrderedDict
from typing import Any

import moderngl
import numpy as np

from glfixed import constants as gl
from glfixed.backends import heap, runs, shared_vertices
from glfixed.backends.gpu_accum import AccumBuffer
from glfixed.backends.gpu_framebuffer import GpuFramebuffer, both_buffers
from glfixed.backends.gpu_primitives import PrimitiveStage, needs_primitive_stage
from glfixed.backends.shader_source import build_source
from glfixed.contexts.headless import enter, give_back
from glfixed.frame import (
    LINES, POINTS, TRIANGLES, Accum, Clear, CopyPixels, Draw, Frame, FramebufferConfig, LightState, MaterialState,
    PixelRect, RenderState, SwapBuffers, TextureState,
)
from glfixed.backends.gpu_pixels import PixelRects
from glfixed.backends import gpu_units

#: the program source (split into stages by VERTEX_SHADER / FRAGMENT_SHADER)
PROGRAM_SOURCE = "fixed.glsl"
BLOCK_NAME = "FixedState"
BLOCK_BINDING = 0
TEXTURE_UNIT = 0  # texture unit i samples from GL texture unit i
MAX_TEXTURE_UNITS = gpu_units.MAX_TEXTURE_UNITS
BUMP_UNIT = MAX_TEXTURE_UNITS
MAX_LIGHTS = 8

# std140 layout of FixedState, in vec4 rows (see shaders/common.glsl)
_MATERIAL_ROWS = 6
_LIGHT_ROWS = 12
_ROW_SCENE_AMBIENT = 2 * _MATERIAL_ROWS
_ROW_ENV_COLOR = _ROW_SCENE_AMBIENT + 1
_ROW_MISC = _ROW_ENV_COLOR + MAX_TEXTURE_UNITS
_ROW_UNIT_PARAMS = _ROW_MISC + 1
_ROW_TEXGEN_OBJECT = _ROW_UNIT_PARAMS + MAX_TEXTURE_UNITS
_ROW_TEXGEN_EYE = _ROW_TEXGEN_OBJECT + 4 * MAX_TEXTURE_UNITS
_ROW_LIGHTS = _ROW_TEXGEN_EYE + 4 * MAX_TEXTURE_UNITS
_ROW_FOG_PARAMS = _ROW_LIGHTS + MAX_LIGHTS * _LIGHT_ROWS
_ROW_FOG_COLOR = _ROW_FOG_PARAMS + 1
_ROW_AMBIENT_SUM = _ROW_FOG_COLOR + 1  # [front, back]
BLOCK_ROWS = _ROW_AMBIENT_SUM + 2
BLOCK_SIZE = BLOCK_ROWS * 16

_DEPTH_FUNCS = {
    gl.GL_NEVER: "0", gl.GL_LESS: "<", gl.GL_EQUAL: "==", gl.GL_LEQUAL: "<=",
    gl.GL_GREATER: ">", gl.GL_NOTEQUAL: "!=", gl.GL_GEQUAL: ">=", gl.GL_ALWAYS: "1",
}
_CULL_FACES = {gl.GL_FRONT: "front", gl.GL_BACK: "back", gl.GL_FRONT_AND_BACK: "front_and_back"}
_MODES = {POINTS: moderngl.POINTS, LINES: moderngl.LINES, TRIANGLES: moderngl.TRIANGLES}

_VERTEX_FORMAT = "4f 3f 4f 4f"
#: what a mesh's dict holds besides its vertex arrays (keyed by program and layout)
_MESH_FIELDS = ("layout", "rows", "first_execute")
_VERTEX_ATTRIBUTES = ("in_position", "in_normal", "in_color", "in_texcoord")
#: GL 3's GL_CLIP_DISTANCE0 is the enum of GL_CLIP_PLANE0; gl_ClipDistance[i] needs it enabled
GL_CLIP_DISTANCE0 = gl.GL_CLIP_PLANE0
MAX_CLIP_DISTANCES = 8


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


def point_width(size: float) -> float:
    """The whole width a non-antialiased point rasterizes at: the nearest integer,
    halves rounding down as Mesa's legacy pipeline does (2.5 -> 2), at least 1."""
    return float(max(1, math.ceil(size - 0.5)))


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
    bump = state.bump_map if per_fragment else None
    d.update(gpu_units.unit_defines(state, bump is not None))
    if bump is not None:
        d["BUMP"] = True
        d["BUMP_CHANNEL"] = 3 if bump.base_format == gl.GL_ALPHA else 0
    if lighting or gpu_units.uses_reflection(state):
        d["NORMALIZE"] = state.normalize
    if state.uses_secondary_color:
        d["SECONDARY_COLOR"] = True
    if state.fog:
        d["FOG"] = state.fog_mode
        if state.fog_coord_source:
            d["FOG_COORD_SOURCE"] = True
    if state.alpha_test and state.alpha_func != gl.GL_ALWAYS:
        d["ALPHA_FUNC"] = state.alpha_func
    if both_buffers(state):
        d["DRAW_BOTH_BUFFERS"] = True
    d.update(geometry_defines(state))
    return d


def geometry_defines(state: RenderState) -> dict[str, Any]:
    """User clip planes (how many) and the polygon stipple."""
    d: dict[str, Any] = {}
    if state.clip_planes:
        d["CLIP_PLANES"] = len(state.clip_planes)
    if state.polygon_stipple is not None:
        d["POLYGON_STIPPLE"] = True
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


def pack_state(state: RenderState, fixed: bytes | None = None) -> bytes:
    """The FixedState uniform block of ``state`` (std140, float32).

    Per-light products are precomputed as Mesa does; the shader forms them itself
    for the property that COLOR_MATERIAL tracks.  ``fixed``: :func:`pack_fixed` of a
    snapshot that differs from ``state`` in material and light colours at most (a
    derived snapshot's base), kept by the caller: only the colours are packed again.
    """
    block = bytearray(pack_fixed(state) if fixed is None else fixed)
    _pack_colours(block, state)
    return bytes(block)


def pack_fixed(state: RenderState) -> bytes:
    """The block but the materials' and the lights' rows (zero there): what a snapshot
    shares with those derived from it (:meth:`RenderState.with_values`)."""
    rows = np.zeros((BLOCK_ROWS, 4), dtype=np.float64)
    rows[_ROW_SCENE_AMBIENT] = _rgba(state.light_model_ambient)
    gpu_units.pack_units(rows, state, _ROW_ENV_COLOR, _ROW_UNIT_PARAMS, _ROW_TEXGEN_OBJECT, _ROW_TEXGEN_EYE)
    rows[_ROW_MISC, 0] = state.bump_scale
    rows[_ROW_MISC, 1] = alpha_ref_fixed(state.alpha_ref)
    rows[_ROW_FOG_PARAMS] = fog_params(state)
    rows[_ROW_FOG_COLOR] = np.clip(_rgba(state.fog_color), 0.0, 1.0)
    return rows.astype(np.float32).tobytes()


def _pack_colours(block: bytearray, state: RenderState) -> None:
    """Write the materials' rows, the enabled lights' rows and products and the ambient
    sums into ``block``: computed in float64, stored as float32 as the rest.

    Plain Python floats (the state's colours are floats, as the tracker and the lab's
    overrides make them): a frame that changes a colour packs these rows again, and for
    a few dozen numbers numpy's per-call cost is most of the time.  The arithmetic is
    the same IEEE double arithmetic, rounded to float32 the same way."""
    acs = state.light_model_ambient
    front, back = state.front_material, state.back_material
    values: list[float] = []
    for m in (front, back):
        values += (*m.emission, *m.ambient, *m.diffuse, *m.specular)
        values += [e + a * s for e, a, s in zip(m.emission, m.ambient, acs)]  # e_cm + a_cm a_cs
        values += (m.shininess, 0.0, 0.0, 0.0)
    block[: 2 * _MATERIAL_ROWS * 16] = array("f", values).tobytes()
    enabled = [light for light in state.lights if light.enabled][:MAX_LIGHTS]
    if not enabled:
        return
    values = []
    ambient_sum: list[float] | None = None
    for light in enabled:
        rows, ambient = _light_values(light, front, back)
        values += rows
        if ambient is not None:  # per-fragment variants add these once (shaders/lighting.glsl)
            ambient_sum = ambient if ambient_sum is None else [x + y for x, y in zip(ambient_sum, ambient)]
    start = _ROW_LIGHTS * 16
    block[start : start + len(values) * 4] = array("f", values).tobytes()
    if ambient_sum is not None:
        start = _ROW_AMBIENT_SUM * 16
        block[start : start + 32] = array("f", ambient_sum).tobytes()


#: (id(light), id(front), id(back)) -> (light, front, back, what _light_values returns):
#: snapshots share the LightState and MaterialState objects that did not change, so this
#: finds the lights of a frame that changed another light's colour without hashing them
_light_values_cache: dict[tuple[int, int, int], tuple] = {}


def _light_values(light: LightState, front: MaterialState,
                  back: MaterialState) -> tuple[list[float], list[float] | None]:
    """One light's twelve block rows (its six, then the products a_cm a_cli, d_cm d_cli,
    s_cm s_cli for the front and the back material), and its ambient products (front,
    back) when it has no spotlight or attenuation (else None)."""
    key = (id(light), id(front), id(back))
    entry = _light_values_cache.get(key)
    if entry is not None and entry[0] is light and entry[1] is front and entry[2] is back:
        return entry[3]
    own = _light_rows(light)
    rows = [x for row in own for x in row]
    for colour, prop in ((own[3], "ambient"), (own[4], "diffuse"), (own[5], "specular")):
        for m in (front, back):
            rows += [lc * mc for lc, mc in zip(colour, getattr(m, prop))]
    ambient = None if light.spot or light.attenuated else rows[24:32]
    if len(_light_values_cache) > 256:
        _light_values_cache.clear()
    _light_values_cache[key] = (light, front, back, (rows, ambient))  # the objects keep their ids
    return rows, ambient


def _light_rows(light: LightState) -> tuple[tuple[float, ...], ...]:
    """The first six FixedState rows of one light: position (a directional light's
    normalised direction), spot direction and cutoff, attenuation, its three colours."""
    return (
        *_light_geometry(light.position, light.directional, light.spot_direction, light.spot_cutoff),
        (light.spot_exponent, light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation),
        tuple(light.ambient), tuple(light.diffuse), tuple(light.specular),
    )


@functools.lru_cache(maxsize=64)
def _light_geometry(position: tuple[float, ...], directional: bool, spot_direction: tuple[float, ...],
                    spot_cutoff: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """A light's position row and spot row (kept apart from its colours, which a program
    may change every frame)."""
    pos = np.asarray(position, dtype=np.float64)
    position = (*_normalized(pos[:3]), 0.0) if directional else tuple(pos)
    return (
        tuple(float(x) for x in position),
        (*(float(x) for x in _normalized(spot_direction)), math.cos(math.radians(spot_cutoff))),
    )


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
    GL_RESCALE_NORMAL is on and GL_NORMALIZE (which wins) is off.

    :func:`normal_matrices` does the same IEEE operations on many at once."""
    (a, b, c), (d, e, f), (g, h, i) = np.asarray(modelview, dtype=np.float64)[:3, :3].tolist()
    # the cofactors: inverse-transpose = cofactors / determinant (a 3x3 is too small for LAPACK to pay)
    cof = ((e * i - f * h, f * g - d * i, d * h - e * g),
           (c * h - b * i, a * i - c * g, b * g - a * h),
           (b * f - c * e, c * d - a * f, a * e - b * d))
    det = a * cof[0][0] + b * cof[0][1] + c * cof[0][2]
    if not all(math.isfinite(x) for x in (a, b, c, d, e, f, g, h, i)):
        nm = np.full((3, 3), np.nan)  # unspecified results (GL 2.1 2.1.1)
    elif det == 0.0:  # singular: GL 2.1 2.11.3 has no inverse; Mesa uses the identity
        nm = np.eye(3)
    else:
        nm = np.array(cof) / det
    if rescale and not normalize:
        # |third row of the inverse|
        length = math.sqrt(nm[0, 2] * nm[0, 2] + nm[1, 2] * nm[1, 2] + nm[2, 2] * nm[2, 2])
        if length > 0:
            nm = nm / length
    return nm


def normal_matrices(modelviews: np.ndarray, rescale: bool, normalize: bool) -> np.ndarray:
    """:func:`normal_matrix` of each of ``modelviews`` (n, 4, 4): (n, 3, 3), the same values."""
    m = np.asarray(modelviews, dtype=np.float64)[:, :3, :3]
    bits = m.view(np.uint64)  # compared bit for bit: -0.0 and 0.0 differ in what they give
    if len(m) > 1 and (bits == bits[0]).all():
        # one 3x3 for the whole run (objects placed by glTranslate under one camera): its
        # normal matrix once (normal_matrix: the same operations, so the same values)
        return np.broadcast_to(normal_matrix(modelviews[0], rescale, normalize), m.shape)
    a, b, c, d, e, f, g, h, i = (m[:, r, k] for r in range(3) for k in range(3))
    cof = np.stack([e * i - f * h, f * g - d * i, d * h - e * g,
                    c * h - b * i, a * i - c * g, b * g - a * h,
                    b * f - c * e, c * d - a * f, a * e - b * d], axis=1).reshape(-1, 3, 3)
    det = a * cof[:, 0, 0] + b * cof[:, 0, 1] + c * cof[:, 0, 2]
    finite = np.isfinite(m).all(axis=(1, 2))
    singular = (det == 0.0) & finite
    nm = cof / np.where(singular, 1.0, det)[:, None, None]
    nm[singular] = np.eye(3)  # as normal_matrix: Mesa's identity for a singular modelview
    nm[~finite] = np.nan  # unspecified results (GL 2.1 2.1.1)
    if rescale and not normalize:
        length = np.sqrt(nm[:, 0, 2] * nm[:, 0, 2] + nm[:, 1, 2] * nm[:, 1, 2] + nm[:, 2, 2] * nm[:, 2, 2])
        nm = np.where((length > 0)[:, None, None], nm / np.where(length > 0, length, 1.0)[:, None, None], nm)
    return nm


def _texels_rgba(data: np.ndarray, base_format: int) -> np.ndarray:
    """(..., c) floats of a base format -> (..., 4) uint8 as the shader expects:
    ALPHA (0,0,0,A), LUMINANCE (L,L,L,1), LUMINANCE_ALPHA (L,L,L,A), INTENSITY (I,I,I,I)."""
    data = np.asarray(data, dtype=np.float32)
    if data.ndim == 2:
        data = data[:, :, None]
    out = np.ones(data.shape[:-1] + (4,), dtype=np.float32)
    if base_format == gl.GL_RGBA:
        out[:] = data[..., :4]
    elif base_format == gl.GL_RGB:
        out[..., :3] = data[..., :3]
    elif base_format == gl.GL_ALPHA:
        out[..., :3] = 0.0
        out[..., 3] = data[..., 0]
    elif base_format == gl.GL_LUMINANCE:
        out[..., :3] = data[..., :1]
    elif base_format == gl.GL_LUMINANCE_ALPHA:
        out[..., :3] = data[..., :1]
        out[..., 3] = data[..., 1]
    elif base_format == gl.GL_INTENSITY:
        out[:] = data[..., :1]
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


def set_geometry_uniforms(uniforms: dict, state: RenderState, filled: bool) -> None:
    """The clip planes and the polygon stipple (on for ``filled`` polygons only)."""
    if "u_clip_planes" in uniforms:
        uniforms["u_clip_planes"].write(np.asarray(state.clip_planes, dtype=np.float32).tobytes())
    if "u_polygon_stipple" in uniforms:
        uniforms["u_polygon_stipple"].write(np.asarray(state.polygon_stipple, dtype=np.uint32).tobytes())
    if "u_stipple_on" in uniforms:
        uniforms["u_stipple_on"].value = bool(filled)


def _gl_matrices(ms: np.ndarray) -> np.ndarray:
    """Stacked float64 matrices as GL's column-major float32, one contiguous matrix each."""
    return np.ascontiguousarray(ms.transpose(0, 2, 1), dtype=np.float32)


def _read_only(m) -> bool:
    """An array that owns its data and cannot be written: its values stay what they are."""
    return isinstance(m, np.ndarray) and m.base is None and not m.flags.writeable


def _mat_bytes(m: np.ndarray) -> bytes:
    """A column-vector-convention float64 matrix as GL's column-major float32."""
    return np.ascontiguousarray(np.asarray(m, dtype=np.float64).T, dtype=np.float32).tobytes()


# ---------------------------------------------------------------------------


class _Program:
    """A compiled variant and the uniforms it kept."""

    def __init__(self, ctx: moderngl.Context, defines: dict[str, Any], varyings: list[str] | None = None) -> None:
        self.defines = defines
        if varyings is None:
            self.program = ctx.program(
                vertex_shader=build_source(PROGRAM_SOURCE, "VERTEX_SHADER", defines),
                fragment_shader=build_source(PROGRAM_SOURCE, "FRAGMENT_SHADER", defines),
            )
        else:  # the vertex stage alone, its outputs captured by transform feedback
            self.program = ctx.program(
                vertex_shader=build_source(PROGRAM_SOURCE, "VERTEX_SHADER", defines), varyings=varyings)
        block = self.program.get(BLOCK_NAME, None)
        if block is not None:
            block.binding = BLOCK_BINDING
        self.block_size = block.size if block is not None else 0
        #: (modelview, projection, (rescale, normalize)) whose matrices the uniforms hold, where
        #: both are read-only (the tracker's stack tops: replaced, never changed); else None
        self.matrices_of: tuple | None = None
        self.uniforms = {
            name: self.program[name]
            for name in ("u_mvp", "u_modelview", "u_normal_matrix", "u_texture_matrix", "u_point_size", "u_viewport",
                         "u_clip_planes", "u_polygon_stipple", "u_stipple_on", *gpu_units.matrix_uniforms())
            if self.program.get(name, None) is not None
        }
        for name, unit in (*gpu_units.sampler_names(), ("u_bump", BUMP_UNIT)):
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
        framebuffer: render here (e.g. a window's ``ctx.screen``, one colour buffer);
            None creates an offscreen framebuffer owned by the backend with the buffers
            ``config`` names (see :mod:`glfixed.backends.gpu_framebuffer`).
        owns_context: release ``ctx`` itself in :meth:`release` (a headless
            context made for this backend; a window's context belongs to the window).
        config: the buffers of the framebuffer (default: RGBA8, 24-bit depth, 8-bit stencil).
    """

    name = "gpu"
    asynchronous = True

    def __init__(self, ctx: moderngl.Context, width: int, height: int,
                 framebuffer: moderngl.Framebuffer | None = None, owns_context: bool = False,
                 config: FramebufferConfig | None = None) -> None:
        self.ctx = ctx
        self.owns_context = owns_context
        self.config = config if config is not None else FramebufferConfig()
        heap.keep()  # llvmpipe's per-draw vertex buffers would fault in again every frame
        self._setup(width, height, framebuffer)

    @_in_context
    def _setup(self, width: int, height: int, framebuffer: moderngl.Framebuffer | None) -> None:
        self.width = int(width)
        self.height = int(height)
        self._own_fbo = framebuffer is None
        self._external = framebuffer
        self.fbo = self._make_fbo()
        self._programs: dict[tuple, _Program] = {}
        self._key_state: tuple[RenderState, int, _Program] | None = None  # last lookup
        # FixedState blocks by content, each in a buffer of its own: llvmpipe waits for
        # every queued draw before it lets a bound uniform buffer be rewritten, so a
        # changed state binds another buffer instead (and a recurring one is never
        # uploaded again)
        self._blocks: OrderedDict[bytes, moderngl.Buffer] = OrderedDict()
        self.block_cache_size = 256
        self._block_state: tuple[RenderState, moderngl.Buffer] | None = None  # last lookup
        self._derived_blocks: dict[tuple, tuple] = {}  # (base, materials, lights) -> block bytes
        self._fixed_rows: dict[int, tuple] = {}  # id(base snapshot) -> (base, pack_fixed(base))
        self._bound_block: moderngl.Buffer | None = None
        # uncached vertex data streams through one buffer pair, orphaned before each write
        self._stream: tuple[moderngl.Buffer, moderngl.Buffer, dict] | None = None
        self._raster_applied: RenderState | None = None
        self._textures: dict[int, tuple[int, moderngl.Texture]] = {}
        self._samplers: dict[tuple, moderngl.Sampler] = {}
        self._raw_textures: gpu_units.TextureGL | None = None
        self._non_seamless = False  # GL_TEXTURE_CUBE_MAP_SEAMLESS turned off
        self._meshes: OrderedDict[object, tuple[moderngl.Buffer, moderngl.Buffer, dict]] = OrderedDict()
        self.mesh_cache_size = 4096  # meshes (GLU/GLUT shapes, display lists, scene meshes) kept uploaded
        self.mesh_cache_bytes = 256 << 20  # and their vertex and index bytes at most
        self._mesh_bytes = 0
        # frames executed (a frame glEnd hands over early is several): a mesh drawn in a
        # later one than it came in is shared
        self._executes = 0
        self._primitive_stage = PrimitiveStage(self.ctx, self._stage_program, self._bind_program)
        self._clip_distances: int | None = None  # GL_CLIP_DISTANCEi enabled (None: unknown)
        self._accum: AccumBuffer | None = None  # made on first use
        #: counters for tests and profiling
        self.stats = {"programs_built": 0, "block_writes": 0, "texture_uploads": 0, "mesh_uploads": 0, "draws": 0,
                      "draw_calls": 0, "runs": 0}
        self._pixels = PixelRects(self)
        self._pixel_programs: dict[tuple[RenderState, int], _Program] = {}

    @property
    def _raster_state(self) -> RenderState | None:
        """The (base) state :meth:`_apply_raster` last set; None: set all of it again."""
        return self._raster_applied

    @_raster_state.setter
    def _raster_state(self, state: RenderState | None) -> None:
        self._raster_applied = state
        if state is None:  # what set the GL state behind our back may have set the raw state too
            self._framebuffer.forget()

    # -- framebuffer ---------------------------------------------------------

    def _make_fbo(self) -> moderngl.Framebuffer:
        self._framebuffer = GpuFramebuffer(self.ctx, self.config, self.width, self.height, self._external)
        return self._framebuffer.fbo

    def _release_fbo(self) -> None:
        self._framebuffer.release()

    @_in_context
    def resize(self, width: int, height: int) -> None:
        """Reallocate the framebuffer (contents become undefined)."""
        self.width, self.height = int(width), int(height)
        self._release_fbo()
        self.fbo = self._make_fbo()
        self._release_accum()
        self._raster_state = None

    # -- programs and state --------------------------------------------------

    def program_for(self, state: RenderState, kind: int = TRIANGLES) -> _Program:
        """The cached program variant for ``state`` drawing primitives of ``kind``
        (compiled on first use; points have a variant of their own)."""
        state = state.base or state  # materials and light colours change no #define
        last = self._key_state
        if last is not None and last[0] is state and last[1] == kind:
            return last[2]
        key = program_key(state)
        if kind == POINTS:
            key = (*key, ("DRAW_POINTS", True))
        prog = self._programs.get(key)
        if prog is None:
            prog = _Program(self.ctx, dict(key))
            if prog.block_size not in (0, BLOCK_SIZE):
                raise RuntimeError(
                    f"{BLOCK_NAME} is {prog.block_size} bytes in GLSL but {BLOCK_SIZE} in gpu.py")
            self._programs[key] = prog
            self.stats["programs_built"] += 1
        self._key_state = (state, kind, prog)
        return prog

    def pixel_program(self, state: RenderState, kind_code: int) -> _Program:
        """The program that draws pixel rectangles of one kind (``PIXEL_RECT``) with ``state``."""
        cached = self._pixel_programs.get((state, kind_code))
        if cached is not None:
            return cached
        key = (*program_key(state), ("PIXEL_RECT", kind_code))
        prog = self._programs.get(key)
        if prog is None:
            prog = self._programs[key] = _Program(self.ctx, dict(key))
            self.stats["programs_built"] += 1
        if len(self._pixel_programs) > 64:
            self._pixel_programs.clear()
        self._pixel_programs[(state, kind_code)] = prog
        return prog

    def _block_data(self, state: RenderState) -> bytes:
        """pack_state(state); for a derived snapshot (RenderState.with_values), kept by its
        base, materials and lights (they determine it), so a recurring one is not packed
        again, and a new one packs only its colours into its base's other rows."""
        base = state.base
        if base is None:
            return pack_state(state)
        front, back, lights = state.front_material, state.back_material, state.lights
        key = (id(base), id(front), id(back), id(lights))
        entry = self._derived_blocks.get(key)
        if entry is not None and entry[0] is base and entry[1] is front and entry[2] is back and entry[3] is lights:
            return entry[4]
        fixed = self._fixed_rows.get(id(base))
        if fixed is None or fixed[0] is not base:
            if len(self._fixed_rows) > 64:
                self._fixed_rows.clear()
            fixed = self._fixed_rows[id(base)] = (base, pack_fixed(base))  # the base keeps its id
        data = pack_state(state, fixed[1])
        if len(self._derived_blocks) > 1024:
            self._derived_blocks.clear()
        self._derived_blocks[key] = (base, front, back, lights, data)  # the objects keep their ids
        return data

    def _bind_block(self, state: RenderState) -> None:
        """Bind the FixedState block of ``state``, uploading it if its content is new."""
        if self._block_state is not None and self._block_state[0] == state:
            buffer = self._block_state[1]
        else:
            data = self._block_data(state)
            buffer = self._blocks.get(data)
            if buffer is None:
                if len(self._blocks) < self.block_cache_size:
                    buffer = self.ctx.buffer(data)
                else:  # recycle the least recently used block: fresh storage, then the data
                    _, buffer = self._blocks.popitem(last=False)
                    buffer.orphan(len(data))
                    buffer.write(data)
                    if buffer is self._bound_block:
                        self._bound_block = None
                self._blocks[data] = buffer
                self.stats["block_writes"] += 1
            else:
                self._blocks.move_to_end(data)
            self._block_state = (state, buffer)
        if buffer is not self._bound_block:
            buffer.bind_to_uniform_block(BLOCK_BINDING)
            self._bound_block = buffer

    def _apply_raster(self, state: RenderState) -> None:
        state = state.base or state  # materials and light colours are no raster state
        if self._raster_applied is state:
            if self._framebuffer.touched:  # a clear or a read set some of it
                self._framebuffer.apply(state)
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
        self._framebuffer.apply(state)
        self._apply_clip_and_offset(state)
        self._raster_applied = state

    def _apply_clip_and_offset(self, state: RenderState) -> None:
        """GL_CLIP_DISTANCEi for the enabled user clip planes, and polygon offset for
        filled polygons (the primitive pipeline offsets the others itself)."""
        ctx = self.ctx
        self._set_clip_distances(len(state.clip_planes))
        offset = state.polygon_offset_fill and not state.unfilled
        ctx.polygon_offset = (state.polygon_offset_factor, state.polygon_offset_units) if offset else (0.0, 0.0)

    # -- textures ------------------------------------------------------------

    def _texture(self, tex: TextureState) -> moderngl.Texture:
        cached = self._textures.get(tex.name)
        if cached is not None and cached[0] == tex.version:
            return cached[1]
        if cached is not None:
            cached[1].release()
        levels = [_texels_rgba(level.data, tex.base_format) for level in tex.levels]
        texture = gpu_units.make_texture(self.ctx, tex, levels, self._texture_gl)
        self._textures[tex.name] = (tex.version, texture)
        self.stats["texture_uploads"] += 1
        return texture

    def _texture_gl(self) -> gpu_units.TextureGL:
        if self._raw_textures is None:
            self._raw_textures = gpu_units.TextureGL(self.ctx)
        return self._raw_textures

    def _sampler(self, tex: TextureState) -> moderngl.Sampler:
        wraps = tuple(plan for _, plan in gpu_units.tex_wraps(tex))
        border = _border_rgba(tex.border_color, tex.base_format)
        key = (wraps, tex.min_filter, tex.mag_filter, border if "border" in wraps else None, tex.min_lod, tex.max_lod,
               tex.lod_bias)
        sampler = self._samplers.get(key)
        if sampler is None:
            sampler = self.ctx.sampler()
            sampler.filter = (tex.min_filter, tex.mag_filter)
            if "border" in wraps:
                sampler.border_color = border  # moderngl sets every axis to CLAMP_TO_BORDER
            for axis, plan in zip(("repeat_x", "repeat_y", "repeat_z"), wraps):
                if plan != "border":
                    setattr(sampler, axis, plan == "repeat")
            sampler.min_lod, sampler.max_lod = tex.min_lod, tex.max_lod
            if tex.lod_bias != 0.0:
                self._texture_gl().lod_bias(sampler, tex.lod_bias)
            self._samplers[key] = sampler
        return sampler

    def _bind_texture(self, tex: TextureState, unit: int) -> None:
        self._texture(tex).use(unit)
        self._sampler(tex).use(unit)

    def _bind_units(self, state: RenderState) -> None:
        """Every texture unit's texture and sampler (all uploads first: an upload binds)."""
        units = [(u, unit.texture) for u, unit in enumerate(state.units) if unit.texture is not None]
        if any(tex.target == gl.GL_TEXTURE_CUBE_MAP for _, tex in units) and not self._non_seamless:
            self._texture_gl().non_seamless()
            self._non_seamless = True
        for _, tex in units:
            self._texture(tex)
        for u, tex in units:
            self._bind_texture(tex, u)

    # -- vertex data ---------------------------------------------------------

    @staticmethod
    def _interleaved(draw: Draw) -> tuple[np.ndarray, np.ndarray, tuple]:
        """The draw's vertices in ``_VERTEX_FORMAT`` order (then texture units 1.. and the
        GL 1.4 attributes), its indices as uint32, and that layout (format, attribute names)."""
        n = len(draw.position)
        names, extras = gpu_units.vertex_layout(draw)  # texture units 1.., GL 1.4 attributes
        width = 15 + sum(a.shape[1] for a in extras)
        data = np.empty((n, width), dtype=np.float32)
        data[:, 0:4] = draw.position
        data[:, 4:7] = draw.normal
        data[:, 7:11] = draw.color
        data[:, 11:15] = draw.texcoord
        column = 15
        for a in extras:
            data[:, column : column + a.shape[1]] = a
            column += a.shape[1]
        layout = (" ".join([_VERTEX_FORMAT, *(f"{a.shape[1]}f" for a in extras)]), (*_VERTEX_ATTRIBUTES, *names))
        return data, np.ascontiguousarray(draw.indices, dtype=np.uint32), layout

    def _buffers(self, draw: Draw) -> tuple[moderngl.Buffer, moderngl.Buffer, dict]:
        """A cached mesh's buffers, as the draw has them; ``"first_execute"``: the
        :meth:`execute` they were uploaded in (a mesh drawn again in a later one is shared,
        :meth:`_shared`)."""
        data, indices, layout = self._interleaved(draw)
        return self.ctx.buffer(data), self.ctx.buffer(indices), {"layout": layout, "first_execute": self._executes}

    def _shared(self, draw: Draw, mesh: tuple[moderngl.Buffer, moderngl.Buffer, dict]):
        """The mesh of ``draw``, drawn again after the execute it came in, with each vertex
        it repeats once (:mod:`shared_vertices`): a one-frame mesh (a render of a file, a
        display list compiled for each call) never pays for the search.  ``"rows"``: each
        of the draw's vertices' row in the vertex buffer."""
        data, indices, layout = self._interleaved(draw)
        data, indices, rows = shared_vertices.share(data, indices)
        del mesh[2]["first_execute"]
        if rows is None:  # nothing repeats: the buffers as they are
            return mesh
        shared = (self.ctx.buffer(data), self.ctx.buffer(indices), {"layout": layout, "rows": rows})
        self._meshes[draw.cache_key] = shared
        self._mesh_bytes += shared[0].size + shared[1].size - mesh[0].size - mesh[1].size
        self._release_mesh(mesh)
        return shared

    def _streamed(self, draw: Draw) -> tuple[moderngl.Buffer, moderngl.Buffer, dict]:
        """Uncached vertex data, written into the stream buffers: orphaning them first
        gives the write fresh storage, so it never waits for a draw still queued."""
        data, indices, layout = self._interleaved(draw)
        if self._stream is None:
            self._stream = (self.ctx.buffer(reserve=max(data.nbytes, 1 << 16)),
                            self.ctx.buffer(reserve=max(indices.nbytes, 1 << 14)), {})
        vbo, ibo, vaos = self._stream
        for buffer, array in ((vbo, data), (ibo, indices)):
            buffer.orphan(max(buffer.size, array.nbytes))
            buffer.write(array)
        vaos["layout"] = layout
        return self._stream

    def _mesh(self, draw: Draw) -> tuple[moderngl.Buffer, moderngl.Buffer, dict]:
        if draw.cache_key is None:
            return self._streamed(draw)
        mesh = self._meshes.get(draw.cache_key)
        if mesh is not None:
            self._meshes.move_to_end(draw.cache_key)
            first = mesh[2].get("first_execute")
            return mesh if first is None or first == self._executes else self._shared(draw, mesh)
        mesh = self._buffers(draw)
        self.stats["mesh_uploads"] += 1
        self._meshes[draw.cache_key] = mesh
        self._mesh_bytes += mesh[0].size + mesh[1].size
        # the least recently drawn go first; a frame that draws more meshes than the cache
        # holds would upload every one of them again each frame
        while len(self._meshes) > 1 and (len(self._meshes) > self.mesh_cache_size
                                         or self._mesh_bytes > self.mesh_cache_bytes):
            _, old = self._meshes.popitem(last=False)
            self._mesh_bytes -= old[0].size + old[1].size
            self._release_mesh(old)
        return mesh

    @staticmethod
    def _release_mesh(mesh: tuple[moderngl.Buffer, moderngl.Buffer, dict]) -> None:
        vbo, ibo, vaos = mesh
        for key, vao in vaos.items():
            if key not in _MESH_FIELDS:
                vao.release()
        vbo.release()
        ibo.release()

    def _vao(self, mesh, prog: _Program) -> moderngl.VertexArray:
        vbo, ibo, vaos = mesh
        layout = vaos.get("layout", (_VERTEX_FORMAT, _VERTEX_ATTRIBUTES))
        key = (id(prog), layout)
        vao = vaos.get(key)
        if vao is None:
            vertex_format, attributes = layout
            vao = self.ctx.vertex_array(
                prog.program, [(vbo, vertex_format, *attributes)],
                index_buffer=ibo, index_element_size=4, skip_errors=True)
            vaos[key] = vao
        return vao

    # -- commands ------------------------------------------------------------

    def _clear(self, c: Clear) -> None:
        self._framebuffer.clear(c)  # the masks and scissor it sets, the next draw sets again

    def _draw(self, draw: Draw) -> None:
        if len(draw.indices) == 0:
            return
        if needs_primitive_stage(draw):
            self._draw_through_stage(draw)
            return
        state = draw.state
        prog = self.program_for(state, draw.vertices_per_primitive)
        self._apply_raster(state)
        self._bind_program(prog, draw, draw.vertices_per_primitive)
        self._vao(self._mesh(draw), prog).render(_MODES[draw.vertices_per_primitive], vertices=len(draw.indices))
        self.stats["draws"] += 1
        self.stats["draw_calls"] += 1

    def _set_clip_distances(self, count: int) -> None:
        """Enable GL_CLIP_DISTANCE0 .. count - 1, disable the others (changes only)."""
        for i in range(MAX_CLIP_DISTANCES):
            on = i < count
            if self._clip_distances is None or on != (i < self._clip_distances):
                (self.ctx.enable_direct if on else self.ctx.disable_direct)(GL_CLIP_DISTANCE0 + i)
        self._clip_distances = count

    def _bind_program(self, prog: _Program, draw: Draw, kind: int) -> None:
        """The uniform block, matrices, point and geometry uniforms and textures of ``draw``
        for ``prog`` drawing primitives of ``kind``."""
        state = draw.state
        if prog.block_size:
            self._bind_block(state)
        u = prog.uniforms
        modelview, projection, flags = draw.modelview, draw.projection, (state.rescale_normal, state.normalize)
        held = prog.matrices_of
        if held is None or held[0] is not modelview or held[1] is not projection or held[2] != flags:
            mv = np.asarray(modelview, dtype=np.float64)
            if "u_mvp" in u:
                u["u_mvp"].write(_mat_bytes(np.asarray(projection, dtype=np.float64) @ mv))
            if "u_modelview" in u:
                u["u_modelview"].write(_mat_bytes(mv))
            if "u_normal_matrix" in u:
                u["u_normal_matrix"].write(_mat_bytes(normal_matrix(mv, *flags)))
            # the same read-only matrices again (a camera set once) need no new uniforms
            prog.matrices_of = (modelview, projection, flags) if _read_only(modelview) and _read_only(projection) else None
        self._set_shared(prog, draw, kind)

    def _set_shared(self, prog: _Program, draw: Draw, kind: int) -> None:
        """What the draws of a run share: the texture matrix, point size, viewport, the
        geometry uniforms and textures, for primitives of ``kind``."""
        u = prog.uniforms
        state = draw.state
        if "u_texture_matrix" in u:
            u["u_texture_matrix"].write(_mat_bytes(draw.texture_matrix))
        for k, matrix in enumerate(draw.texture_matrices, start=1):
            if f"u_texture_matrix{k}" in u:
                u[f"u_texture_matrix{k}"].write(_mat_bytes(matrix))
        if "u_point_size" in u:
            u["u_point_size"].value = point_width(state.point_size) if kind == POINTS else 0.0
            u["u_viewport"].value = tuple(float(v) for v in state.viewport)
        set_geometry_uniforms(u, state, kind == TRIANGLES)
        if prog.defines.get("TEXTURE"):
            self._bind_units(state)
        if prog.defines.get("BUMP"):
            self._bind_texture(state.bump_map, BUMP_UNIT)

    def _stage_program(self, defines: dict[str, Any], varyings: list[str] | None) -> _Program:
        """A program of the primitive stage (capture or pass-through); it keeps them."""
        prog = _Program(self.ctx, defines, varyings)
        self.stats["programs_built"] += 1
        return prog

    def _draw_through_stage(self, draw: Draw) -> None:
        """A draw with polygons drawn as lines or points, or stippled lines: the vertex stage
        is captured and its primitives assembled on the CPU (:mod:`gpu_primitives`).  The
        pipeline culled, clipped and offset them already: the context does none of it."""
        self._apply_raster(draw.state)
        self.ctx.disable(moderngl.CULL_FACE)
        self.ctx.polygon_offset = (0.0, 0.0)
        self._set_clip_distances(0)
        self._raster_state = None
        mesh = self._mesh(draw)  # a cached mesh, or the stream buffers: none to release
        vertex_format, attributes = mesh[2].get("layout", (_VERTEX_FORMAT, _VERTEX_ATTRIBUTES))
        self._primitive_stage.draw(draw, program_defines(draw.state), (mesh[0], vertex_format, *attributes),
                                   mesh[2].get("rows"))

    def _draw_run(self, batch: list[Draw]) -> None:
        """A run of draws (see :mod:`~glfixed.backends.runs`), one after the other: the
        program, raster state and textures set once, the matrices computed for the whole
        run; per draw only its block (found by base, materials and lights), matrices and mesh."""
        first = batch[0]
        if needs_primitive_stage(first):  # the stage draws one by one (its state is the run's)
            for draw in batch:
                self._draw(draw)
            return
        state = first.state
        prog = self.program_for(state, first.vertices_per_primitive)
        self._apply_raster(state)
        u = prog.uniforms
        modelviews = np.array([d.modelview for d in batch], dtype=np.float64)
        projection = np.asarray(first.projection, dtype=np.float64)
        matrices = []  # (uniform, one GL column-major float32 matrix per draw)
        if "u_mvp" in u:
            matrices.append((u["u_mvp"], _gl_matrices(projection @ modelviews)))
        if "u_modelview" in u:
            matrices.append((u["u_modelview"], _gl_matrices(modelviews)))
        if "u_normal_matrix" in u:
            matrices.append((u["u_normal_matrix"],
                             _gl_matrices(normal_matrices(modelviews, state.rescale_normal, state.normalize))))
        self._set_shared(prog, first, first.vertices_per_primitive)
        prog.matrices_of = None  # the run writes its draws' matrices
        mode = _MODES[first.vertices_per_primitive]
        state, mesh_key, vao, drawn = None, None, None, 0
        for i, draw in enumerate(batch):
            if len(draw.indices) == 0:
                continue
            if prog.block_size and draw.state is not state:
                state = draw.state
                self._bind_block(state)
            for uniform, values in matrices:
                uniform.write(values[i])
            if draw.cache_key is None or draw.cache_key != mesh_key:  # the same mesh again: its VAO
                mesh_key, vao = draw.cache_key, self._vao(self._mesh(draw), prog)
            vao.render(mode, vertices=len(draw.indices))
            drawn += 1
        self.stats["draws"] += drawn
        self.stats["draw_calls"] += drawn
        self.stats["runs"] += 1

    @_in_context
    def execute(self, frame: Frame) -> None:
        """Run the frame's Clear, Draw, PixelRect and CopyPixels commands, in order."""
        self._executes += 1
        if self._own_fbo and (frame.width, frame.height) != (self.width, self.height):
            self.resize(frame.width, frame.height)
        for name in frame.deleted_textures:
            cached = self._textures.pop(name, None)
            if cached is not None:
                cached[1].release()
        self.fbo.use()
        if self.owns_context:  # no one else draws here: only fbo.use() set state of its own
            self._framebuffer.rebound()
        else:  # someone else may have used the context
            self._raster_state = None
            self._clip_distances = None
            self._bound_block = None
        for command in runs.batches(frame.commands):
            if isinstance(command, Clear):
                self._clear(command)
                if command.accum is not None:
                    self._accum_buffer().clear(command.accum, command.scissor)
                    self._raster_state = None  # moderngl's clear of its framebuffer
            elif isinstance(command, list):
                self._draw_run(command)
            elif isinstance(command, Accum):
                self._accum_buffer().run(command, self._framebuffer)
                self._raster_state = self._bound_block = None
            elif isinstance(command, SwapBuffers):
                self._framebuffer.swap()
                self._raster_state = None
            elif isinstance(command, PixelRect):
                self._pixels.draw(command)
            elif isinstance(command, CopyPixels):
                self._pixels.copy(command)
            else:
                self._draw(command)

    def _accum_buffer(self) -> AccumBuffer:
        if self._accum is None:
            self._accum = AccumBuffer(self.ctx, self.width, self.height)
        return self._accum

    def _release_accum(self) -> None:
        if self._accum is not None:
            self._accum.release()
            self._accum = None

    @_in_context
    def flush(self) -> None:
        """glFlush: llvmpipe's threads start rasterizing what was executed (until a
        flush or a read they wait for more)."""
        self._framebuffer.gl.glFlush()

    @_in_context
    def finish(self) -> None:
        """glFinish: block until the GPU (llvmpipe's threads) has finished every command."""
        self.ctx.finish()

    # -- reading -------------------------------------------------------------

    @_in_context
    def read_color(self, buffer: int | None = None, *, region: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """A colour buffer (FRONT or BACK; None: the default one) as (height, width, 4)
        uint8, row 0 at the bottom, a multisampled one resolved; or only the rectangle
        ``region`` = (x, y, width, height), read straight into the result."""
        return self._framebuffer.read_color(buffer, region)

    @_in_context
    def read_color_bytes(self, region: tuple[int, int, int, int], buffer: int | None = None) -> bytes:
        """The rectangle ``region`` of a colour buffer as RGBA bytes, bottom row first."""
        return self._framebuffer.read_color_bytes(buffer, region)

    @_in_context
    def read_depth(self) -> np.ndarray:
        """The depth buffer as (height, width) float32 in [0, 1], row 0 at the bottom."""
        return self._framebuffer.read_depth()

    @_in_context
    def read_stencil(self) -> np.ndarray:
        """The stencil buffer as (height, width) uint8, row 0 at the bottom."""
        return self._framebuffer.read_stencil()

    @_in_context
    def displayed_framebuffer(self) -> moderngl.Framebuffer:
        """What a window shows (the front buffer, resolved) as a single-sample moderngl
        framebuffer to blit from (see :meth:`glfixed.contexts.window.Window.present`)."""
        return self._framebuffer.displayed()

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
        self._mesh_bytes = 0
        for prog in self._programs.values():
            prog.release()
        self._programs.clear()
        self._pixel_programs.clear()
        self._primitive_stage.release()
        self._key_state = None
        for _, texture in self._textures.values():
            texture.release()
        self._textures.clear()
        for sampler in self._samplers.values():
            sampler.release()
        self._samplers.clear()
        self._pixels.release()
        self._release_accum()
        for buffer in self._blocks.values():
            buffer.release()
        self._blocks.clear()
        self._block_state = self._bound_block = None
        if self._stream is not None:
            self._release_mesh(self._stream)
            self._stream = None
        self._release_fbo()
        if self.owns_context:
            give_back(self.ctx)
