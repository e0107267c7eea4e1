"""The GPU backend's texture units (GL 1.3 multitexture, GL_COMBINE, cube maps, 3D
textures, GL 1.4's LOD bias): their ``#define``s, their rows of the FixedState block,
their uploads and samplers.

A unit's structural facts (target, environment mode and base format, the combiner's
functions, sources and operands, wrap emulation, texgen modes) become ``U<i>_*`` defines
(``shaders/texture.glsl``); its numbers (constant colour, scales, texgen planes) go in
the uniform block and its LOD parameters in its sampler object, so changing one compiles
nothing.  moderngl cannot write a level of a cube map or a 3D texture but level 0, nor
set a sampler's LOD bias, so those go through the context's own entry points.
"""

from __future__ import annotations

import ctypes
from typing import Any

import moderngl
import numpy as np

from glfixed import constants as gl
from glfixed.frame import RenderState, TextureState

MAX_TEXTURE_UNITS = 8
#: shaders/common.glsl's target codes
TARGET_CODES = {gl.GL_TEXTURE_1D: 1, gl.GL_TEXTURE_2D: 2, gl.GL_TEXTURE_3D: 3, gl.GL_TEXTURE_CUBE_MAP: 4}
#: how many arguments each combiner function reads
_ARGUMENTS = {gl.GL_REPLACE: 1, gl.GL_MODULATE: 2, gl.GL_ADD: 2, gl.GL_ADD_SIGNED: 2, gl.GL_INTERPOLATE: 3,
              gl.GL_SUBTRACT: 2, gl.GL_DOT3_RGB: 2, gl.GL_DOT3_RGBA: 2}

# wrap handling: (shader emulation code, sampler wrap) -- codes as in common.glsl
WRAP_HW, WRAP_MIRROR, WRAP_CLAMP = 0, 1, 2
_NEAREST_MIN = (gl.GL_NEAREST, gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_NEAREST_MIPMAP_LINEAR)


def is_nearest(tex: TextureState) -> bool:
    return tex.mag_filter == gl.GL_NEAREST and tex.min_filter in _NEAREST_MIN


def wrap_plan(wrap: int, tex: TextureState) -> tuple[int, str]:
    """(shader emulation, sampler wrap 'repeat' | 'edge' | 'border') for one axis.

    MIRRORED_REPEAT is folded in the shader and sampled clamped to edge, which
    filters exactly as mirrored repeat does.  GL 1.x CLAMP clamps the coordinate
    to [0, 1] and samples with the border, so LINEAR blends half the border in at
    the edges; with nearest filtering that equals CLAMP_TO_EDGE.  A cube map's face
    coordinates lie in [0, 1], where mirrored repeat is clamp to edge and GL_CLAMP is
    clamp to border: the sampler does those.
    """
    cube = tex.target == gl.GL_TEXTURE_CUBE_MAP
    if wrap == gl.GL_REPEAT:
        return WRAP_HW, "repeat"
    if wrap == gl.GL_CLAMP_TO_EDGE:
        return WRAP_HW, "edge"
    if wrap == gl.GL_CLAMP_TO_BORDER:
        return WRAP_HW, "border"
    if wrap == gl.GL_MIRRORED_REPEAT:
        return (WRAP_HW if cube else WRAP_MIRROR), "edge"
    if wrap == gl.GL_CLAMP:
        if is_nearest(tex):
            return WRAP_HW, "edge"
        return (WRAP_HW if cube else WRAP_CLAMP), "border"
    raise ValueError(f"unknown texture wrap mode 0x{wrap:04X}")


def tex_wraps(tex: TextureState) -> tuple[tuple[int, str], tuple[int, str], tuple[int, str]]:
    """The plans of the S, T and R axes (a 1D texture has a T axis of one texel, clamped)."""
    s = wrap_plan(tex.wrap_s, tex)
    t = wrap_plan(tex.wrap_t, tex) if tex.target != gl.GL_TEXTURE_1D else (WRAP_HW, "edge")
    r = wrap_plan(tex.wrap_r, tex) if tex.target == gl.GL_TEXTURE_3D else (WRAP_HW, "edge")
    return s, t, r


def _combine_defines(prefix: str, tex: TextureState) -> dict[str, Any]:
    c = tex.combine
    d: dict[str, Any] = {f"{prefix}CRGB": c.rgb}
    for n in range(_ARGUMENTS[c.rgb]):
        d[f"{prefix}SRC{n}_RGB"] = c.rgb_sources[n]
        d[f"{prefix}OP{n}_RGB"] = c.rgb_operands[n]
    if c.rgb != gl.GL_DOT3_RGBA:  # DOT3_RGBA ignores the alpha function
        d[f"{prefix}CA"] = c.alpha
        for n in range(_ARGUMENTS[c.alpha]):
            d[f"{prefix}SRC{n}_A"] = c.alpha_sources[n]
            d[f"{prefix}OP{n}_A"] = c.alpha_operands[n]
    return d


def unit_defines(state: RenderState, bump: bool) -> dict[str, Any]:
    """The ``U<i>_*`` defines of every unit that textures (and unit 0's texgen for a bump map)."""
    d: dict[str, Any] = {}
    for u, unit in enumerate(state.units):
        tex = unit.texture
        p = f"U{u}_"
        if tex is not None:
            d[p + "TARGET"] = TARGET_CODES[tex.target]
            d[p + "ENV"] = tex.env_mode
            if tex.combine is not None:
                d.update(_combine_defines(p, tex))
            else:
                d[p + "BASE"] = tex.base_format
            (ws, _), (wt, _), (wr, _) = tex_wraps(tex)
            for axis, code in (("S", ws), ("T", wt), ("R", wr)):
                if code != WRAP_HW:
                    d[f"{p}WRAP_{axis}"] = code
        if tex is not None or (u == 0 and bump):
            for name, gen in zip("STRQ", unit.texgen):
                if gen.enabled:
                    d[f"{p}GEN_{name}"] = gen.mode
    if any(u.texture is not None for u in state.units):
        d["TEXTURE"] = True
    return d


def uses_reflection(state: RenderState) -> bool:
    """Some unit generates coordinates from the normal (sphere, reflection or normal map)."""
    return any(gen.enabled and gen.mode in (gl.GL_SPHERE_MAP, gl.GL_REFLECTION_MAP, gl.GL_NORMAL_MAP)
               for unit in state.units for gen in unit.texgen)


def pack_units(rows: np.ndarray, state: RenderState, env_row: int, params_row: int, object_row: int,
               eye_row: int) -> None:
    """Write each unit's constant colour, scales and texgen planes into the block."""
    for u, unit in enumerate(state.units):
        tex = unit.texture
        if tex is not None:
            rows[env_row + u] = tex.env_color
            scales = (tex.combine.rgb_scale, tex.combine.alpha_scale) if tex.combine is not None else (1.0, 1.0)
            rows[params_row + u, :2] = scales
        for c, gen in enumerate(unit.texgen[:4]):
            rows[object_row + 4 * u + c] = gen.object_plane
            rows[eye_row + 4 * u + c] = gen.eye_plane


def sampler_names() -> list[tuple[str, int]]:
    """(sampler uniform, GL texture unit) of the texture units."""
    return [(f"u_unit{u}", u) for u in range(MAX_TEXTURE_UNITS)]


def matrix_uniforms() -> list[str]:
    """The texture matrix uniforms of units 1.. (unit 0's is u_texture_matrix)."""
    return [f"u_texture_matrix{u}" for u in range(1, MAX_TEXTURE_UNITS)]


def vertex_layout(draw) -> tuple[list[str], list[np.ndarray]]:
    """The extra vertex attributes of ``draw`` (texture coordinates of units 1..,
    secondary colours, fog coordinates): their names and (N, k) float32 arrays."""
    names, arrays = [], []
    for u, tc in enumerate(draw.texcoords, start=1):
        if tc is not None:
            names.append(f"in_texcoord{u}")
            arrays.append(np.asarray(tc, np.float32).reshape(-1, 4))
    if draw.secondary_color is not None:
        names.append("in_secondary_color")
        arrays.append(np.asarray(draw.secondary_color, np.float32).reshape(-1, 4))
    if draw.fog_coord is not None:
        names.append("in_fog_coord")
        arrays.append(np.asarray(draw.fog_coord, np.float32).reshape(-1, 1))
    return names, arrays


# -- uploads ------------------------------------------------------------------------------
_TEXTURE_3D, _CUBE_POSITIVE_X = 0x806F, 0x8515
_RGBA, _UNSIGNED_BYTE, _UNPACK_ALIGNMENT = 0x1908, 0x1401, 0x0CF5
_u, _i = ctypes.c_uint, ctypes.c_int
_TEXTURE_CUBE_MAP_SEAMLESS = 0x884F
_SIGNATURES: dict[str, tuple[Any, tuple]] = {
    "glTexSubImage2D": (None, (_u, _i, _i, _i, _i, _i, _u, _u, ctypes.c_void_p)),
    "glTexSubImage3D": (None, (_u, _i, _i, _i, _i, _i, _i, _i, _u, _u, ctypes.c_void_p)),
    "glPixelStorei": (None, (_u, _i)),
    "glDisable": (None, (_u,)),
    "glSamplerParameterf": (None, (_u, _u, ctypes.c_float)),
}
_TEXTURE_LOD_BIAS = 0x8501


class TextureGL:
    """The texture entry points moderngl does not wrap, from the context's own loader:
    glTexSubImage2D/3D for the levels it cannot write, the LOD bias of a sampler, and the
    switch it turns on that a GL 1.x context has off."""

    def __init__(self, ctx: moderngl.Context) -> None:
        from glfixed.backends.gpu_framebuffer import RawGL

        raw = RawGL.__new__(RawGL)
        loader = getattr(ctx.mglo, "_context", None) or getattr(ctx, "_glfixed_loader", None)
        for name, (restype, argtypes) in _SIGNATURES.items():
            address = loader.load_opengl_function(name) if loader is not None else 0
            if not address:
                raise RuntimeError(f"the GL context lacks {name}")
            setattr(raw, name, ctypes.CFUNCTYPE(restype, *argtypes)(address))
        self.gl = raw

    def lod_bias(self, sampler: moderngl.Sampler, bias: float) -> None:
        """GL_TEXTURE_LOD_BIAS of a sampler object: the bias is the sampler's, as Mesa gives its
        fixed function the unit's and the texture's."""
        self.gl.glSamplerParameterf(sampler._glo, _TEXTURE_LOD_BIAS, float(bias))

    def non_seamless(self) -> None:
        """Sample cube maps face by face, as Mesa's compatibility context does (moderngl
        enables GL 3.2's GL_TEXTURE_CUBE_MAP_SEAMLESS when it makes a context)."""
        self.gl.glDisable(_TEXTURE_CUBE_MAP_SEAMLESS)

    def write(self, texture, target: int, levels: list[np.ndarray]) -> None:
        """Levels 1.. of a bound cube map ((6, n, n, 4) uint8 each) or 3D texture ((d, h, w, 4))."""
        self.gl.glPixelStorei(_UNPACK_ALIGNMENT, 1)
        for i, level in enumerate(levels[1:], start=1):
            data = np.ascontiguousarray(level)
            if target == gl.GL_TEXTURE_CUBE_MAP:
                n = data.shape[1]
                for face in range(6):
                    part = np.ascontiguousarray(data[face])
                    self.gl.glTexSubImage2D(_CUBE_POSITIVE_X + face, i, 0, 0, n, n, _RGBA, _UNSIGNED_BYTE,
                                            part.ctypes.data)
            else:
                d, h, w = data.shape[:3]
                self.gl.glTexSubImage3D(_TEXTURE_3D, i, 0, 0, 0, w, h, d, _RGBA, _UNSIGNED_BYTE, data.ctypes.data)


def make_texture(ctx: moderngl.Context, tex: TextureState, levels: list[np.ndarray], raw_gl) -> Any:
    """A moderngl texture of ``tex`` from its RGBA8 ``levels`` (base level first)."""
    if tex.target == gl.GL_TEXTURE_CUBE_MAP:
        n = levels[0].shape[1]
        texture = ctx.texture_cube((n, n), 4, np.ascontiguousarray(levels[0]).tobytes(), alignment=1)
    elif tex.target == gl.GL_TEXTURE_3D:
        d, h, w = levels[0].shape[:3]
        texture = ctx.texture3d((w, h, d), 4, np.ascontiguousarray(levels[0]).tobytes(), alignment=1)
    else:
        h, w = levels[0].shape[:2]
        texture = ctx.texture((w, h), 4, levels[0].tobytes(), alignment=1)
        if len(levels) > 1:
            texture.build_mipmaps(0, len(levels) - 1)
            for i, level in enumerate(levels[1:], start=1):
                texture.write(level.tobytes(), level=i, alignment=1)
        return texture
    if len(levels) > 1:
        texture.build_mipmaps(0, len(levels) - 1)  # allocates the levels (and sets the max level)
        texture.use(0)
        raw_gl().write(texture, tex.target, levels)
    return texture
