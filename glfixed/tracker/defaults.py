"""The one table of GL defaults, limits and valid ranges (GL 2.1 state tables).

Everything else (the tracker, the scene API, ``glGet*``) reads from here.
"""

from __future__ import annotations

from glfixed.constants import *  # noqa: F403

MAX_LIGHTS = 8
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32  # Mesa's value (GL's minimum is 2)
MAX_TEXTURE_STACK_DEPTH = 10
MAX_TEXTURE_SIZE = 16384  # Mesa's (llvmpipe) value
MAX_TEXTURE_LEVELS = 15  # levels 0..14 for MAX_TEXTURE_SIZE = 16384
MAX_3D_TEXTURE_SIZE = 2048  # Mesa's (llvmpipe) values, measured
MAX_3D_TEXTURE_LEVELS = 12  # levels 0..11
MAX_CUBE_MAP_TEXTURE_SIZE = 16384
MAX_TEXTURE_LOD_BIAS = 16.0
MAX_VIEWPORT_DIMS = (16384, 16384)
MAX_CLIP_PLANES = 8  # Mesa's value for a compatibility context (GL's minimum is 6)
#: texture units (GL 1.3 multitexture): Mesa's GL_MAX_TEXTURE_UNITS on llvmpipe
MAX_TEXTURE_UNITS = 8
#: the most memory one command may make glfixed allocate: a command that would need more
#: records GL_OUT_OF_MEMORY (GL 2.1 section 2.5) before allocating anything
MAX_ALLOCATION_BYTES = 2**30
#: GL names are 32-bit unsigned integers
MAX_NAME = 2**32 - 1


def light_defaults(index: int) -> dict[int, tuple[float, ...]]:
    """GL's initial parameters of light ``index`` (Table 7-1 of the textbook)."""
    bright = (1.0, 1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0, 1.0)
    return {
        GL_AMBIENT: (0.0, 0.0, 0.0, 1.0),
        GL_DIFFUSE: bright,
        GL_SPECULAR: bright,
        GL_POSITION: (0.0, 0.0, 1.0, 0.0),
        GL_SPOT_DIRECTION: (0.0, 0.0, -1.0),
        GL_SPOT_EXPONENT: (0.0,),
        GL_SPOT_CUTOFF: (180.0,),
        GL_CONSTANT_ATTENUATION: (1.0,),
        GL_LINEAR_ATTENUATION: (0.0,),
        GL_QUADRATIC_ATTENUATION: (0.0,),
    }


#: number of values each glLight parameter takes
LIGHT_PARAM_SIZE = {
    GL_AMBIENT: 4,
    GL_DIFFUSE: 4,
    GL_SPECULAR: 4,
    GL_POSITION: 4,
    GL_SPOT_DIRECTION: 3,
    GL_SPOT_EXPONENT: 1,
    GL_SPOT_CUTOFF: 1,
    GL_CONSTANT_ATTENUATION: 1,
    GL_LINEAR_ATTENUATION: 1,
    GL_QUADRATIC_ATTENUATION: 1,
}

MATERIAL_DEFAULTS: dict[int, tuple[float, ...]] = {
    GL_AMBIENT: (0.2, 0.2, 0.2, 1.0),
    GL_DIFFUSE: (0.8, 0.8, 0.8, 1.0),
    GL_SPECULAR: (0.0, 0.0, 0.0, 1.0),
    GL_EMISSION: (0.0, 0.0, 0.0, 1.0),
    GL_SHININESS: (0.0,),
}

#: GL_COLOR_INDEXES (colour-index lighting): kept and queryable, no effect in RGBA mode
MATERIAL_COLOR_INDEXES = (0.0, 1.0, 1.0)

MATERIAL_PARAM_SIZE = {
    GL_AMBIENT: 4,
    GL_DIFFUSE: 4,
    GL_SPECULAR: 4,
    GL_EMISSION: 4,
    GL_SHININESS: 1,
    GL_AMBIENT_AND_DIFFUSE: 4,
    GL_COLOR_INDEXES: 3,
}

LIGHT_MODEL_DEFAULTS: dict[int, tuple[float, ...]] = {
    GL_LIGHT_MODEL_AMBIENT: (0.2, 0.2, 0.2, 1.0),
    GL_LIGHT_MODEL_LOCAL_VIEWER: (0.0,),
    GL_LIGHT_MODEL_TWO_SIDE: (0.0,),
    GL_LIGHT_MODEL_COLOR_CONTROL: (float(GL_SINGLE_COLOR),),
    GL_LIGHT_MODEL_SPECULAR_GLFIXED: (float(GL_BLINN_GLFIXED),),
}

LIGHT_MODEL_PARAM_SIZE = {k: len(v) for k, v in LIGHT_MODEL_DEFAULTS.items()}

FACES = (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)
COLOR_MATERIAL_MODES = (GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE)
SHADE_MODELS = (GL_FLAT, GL_SMOOTH, GL_PER_FRAGMENT_GLFIXED)
SPECULAR_MODELS = (GL_BLINN_GLFIXED, GL_PHONG_REFLECTION_GLFIXED)
COLOR_CONTROLS = (GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR)
DEPTH_FUNCS = (GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS)
BLEND_FACTORS = (
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
    GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA_SATURATE,
)

#: ranges: (low, high) inclusive; SPOT_CUTOFF also accepts exactly 180
SPOT_EXPONENT_RANGE = (0.0, 128.0)
SPOT_CUTOFF_RANGE = (0.0, 90.0)
SHININESS_RANGE = (0.0, 128.0)

#: capabilities glEnable/glDisable/glIsEnabled accept, with their initial value
CAPABILITIES: dict[int, bool] = {
    GL_LIGHTING: False,
    **{GL_LIGHT0 + i: False for i in range(MAX_LIGHTS)},
    GL_COLOR_MATERIAL: False,
    GL_NORMALIZE: False,
    GL_RESCALE_NORMAL: False,
    GL_CULL_FACE: False,
    GL_DEPTH_TEST: False,
    GL_BLEND: False,
    GL_BUMP_MAP_GLFIXED: False,
    GL_COLOR_SUM: False,
    GL_FOG: False,
    GL_ALPHA_TEST: False,
    GL_POLYGON_OFFSET_LINE: False,
    GL_POLYGON_OFFSET_POINT: False,
    **{GL_CLIP_PLANE0 + i: False for i in range(MAX_CLIP_PLANES)},
    # accepted and recorded, no effect on rendering in glfixed (documented)
    GL_DITHER: True,
    GL_POINT_SMOOTH: False,
    GL_LINE_SMOOTH: False,
    GL_POLYGON_SMOOTH: False,
    GL_LINE_STIPPLE: False,
    GL_POLYGON_STIPPLE: False,
    GL_POLYGON_OFFSET_FILL: False,
    GL_SCISSOR_TEST: False,
    GL_STENCIL_TEST: False,
    GL_MULTISAMPLE: True,
    GL_COLOR_LOGIC_OP: False,
    # GL_INDEX_LOGIC_OP (= GL_LOGIC_OP) applies in colour-index mode only: recorded, no
    # effect on an RGBA framebuffer (GL 2.1 section 4.1.10)
    GL_INDEX_LOGIC_OP: False,
    GL_AUTO_NORMAL: False,
    GL_SAMPLE_ALPHA_TO_COVERAGE: False,
    GL_SAMPLE_ALPHA_TO_ONE: False,
    GL_SAMPLE_COVERAGE: False,
    # evaluator maps (glfixed.tracker.evaluators)
    **{GL_MAP1_COLOR_4 + i: False for i in range(9)},
    **{GL_MAP2_COLOR_4 + i: False for i in range(9)},
}

#: the capabilities each texture unit has (glEnable acts on the active unit's), initially off
TEXTURE_UNIT_CAPABILITIES: dict[int, bool] = {
    GL_TEXTURE_1D: False, GL_TEXTURE_2D: False, GL_TEXTURE_3D: False, GL_TEXTURE_CUBE_MAP: False,
    GL_TEXTURE_GEN_S: False, GL_TEXTURE_GEN_T: False, GL_TEXTURE_GEN_R: False, GL_TEXTURE_GEN_Q: False,
}

#: capabilities that are recorded but do not change the image (README says so)
INERT_CAPABILITIES = frozenset(
    {
        GL_DITHER, GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH, GL_INDEX_LOGIC_OP,
    }
)

RASTER_DEFAULTS = {
    GL_SHADE_MODEL: GL_SMOOTH,
    GL_CULL_FACE_MODE: GL_BACK,
    GL_FRONT_FACE: GL_CCW,
    GL_DEPTH_FUNC: GL_LESS,
    GL_DEPTH_WRITEMASK: True,
    GL_BLEND_SRC: GL_ONE,
    GL_BLEND_DST: GL_ZERO,
    GL_POINT_SIZE: 1.0,
    GL_LINE_WIDTH: 1.0,
    GL_COLOR_MATERIAL_FACE: GL_FRONT_AND_BACK,
    GL_COLOR_MATERIAL_PARAMETER: GL_AMBIENT_AND_DIFFUSE,
    GL_COLOR_CLEAR_VALUE: (0.0, 0.0, 0.0, 0.0),
    GL_DEPTH_CLEAR_VALUE: 1.0,
    GL_MATRIX_MODE: GL_MODELVIEW,
    GL_PACK_ALIGNMENT: 4,
    GL_UNPACK_ALIGNMENT: 4,
    GL_PACK_ROW_LENGTH: 0,
    GL_UNPACK_ROW_LENGTH: 0,
    GL_UNPACK_SKIP_ROWS: 0,
    GL_UNPACK_SKIP_PIXELS: 0,
    GL_PACK_SKIP_ROWS: 0,
    GL_PACK_SKIP_PIXELS: 0,
    GL_UNPACK_LSB_FIRST: False,
    GL_UNPACK_SWAP_BYTES: False,
    GL_PACK_LSB_FIRST: False,
    GL_PACK_SWAP_BYTES: False,
}

#: fog (GL 2.1 section 3.10, table 6.16); GL_FOG_INDEX is kept but has no effect in RGBA mode
FOG_DEFAULTS: dict[int, object] = {
    GL_FOG_MODE: GL_EXP,
    GL_FOG_DENSITY: 1.0,
    GL_FOG_START: 0.0,
    GL_FOG_END: 1.0,
    GL_FOG_INDEX: 0.0,
    GL_FOG_COLOR: (0.0, 0.0, 0.0, 0.0),
    GL_FOG_COORD_SRC: GL_FRAGMENT_DEPTH,
}
FOG_COORD_SOURCES = (GL_FOG_COORD, GL_FRAGMENT_DEPTH)
FOG_MODES = (GL_LINEAR, GL_EXP, GL_EXP2)
#: number of values each glFog parameter takes
FOG_PARAM_SIZE = {k: len(v) if isinstance(v, tuple) else 1 for k, v in FOG_DEFAULTS.items()}

#: the alpha test (GL 2.1 section 4.1.4, table 6.17); the reference is clamped to [0, 1]
ALPHA_TEST_DEFAULTS: dict[int, object] = {
    GL_ALPHA_TEST_FUNC: GL_ALWAYS,
    GL_ALPHA_TEST_REF: 0.0,
}
ALPHA_FUNCS = DEPTH_FUNCS

#: per-fragment operations (GL 2.1 tables 6.19-6.21; the scissor box, draw and read
#: buffers depend on the framebuffer and are set by the tracker)
STENCIL_BITS_MAX = 8
FRAGMENT_DEFAULTS: dict[int, object] = {
    GL_COLOR_WRITEMASK: (True, True, True, True),
    GL_STENCIL_FUNC: GL_ALWAYS,
    GL_STENCIL_REF: 0,
    # "all 1's": Mesa reads 255 on an 8-bit stencil buffer (measured)
    GL_STENCIL_VALUE_MASK: (1 << STENCIL_BITS_MAX) - 1,
    GL_STENCIL_FAIL: GL_KEEP,
    GL_STENCIL_PASS_DEPTH_FAIL: GL_KEEP,
    GL_STENCIL_PASS_DEPTH_PASS: GL_KEEP,
    GL_STENCIL_WRITEMASK: (1 << STENCIL_BITS_MAX) - 1,
    GL_STENCIL_BACK_FUNC: GL_ALWAYS,
    GL_STENCIL_BACK_REF: 0,
    GL_STENCIL_BACK_VALUE_MASK: (1 << STENCIL_BITS_MAX) - 1,
    GL_STENCIL_BACK_FAIL: GL_KEEP,
    GL_STENCIL_BACK_PASS_DEPTH_FAIL: GL_KEEP,
    GL_STENCIL_BACK_PASS_DEPTH_PASS: GL_KEEP,
    GL_STENCIL_BACK_WRITEMASK: (1 << STENCIL_BITS_MAX) - 1,
    GL_STENCIL_CLEAR_VALUE: 0,
    GL_LOGIC_OP_MODE: GL_COPY,
}
#: (func, ref, value mask, fail, depth fail, depth pass, writemask) of each face, in that order
STENCIL_FRONT = (GL_STENCIL_FUNC, GL_STENCIL_REF, GL_STENCIL_VALUE_MASK, GL_STENCIL_FAIL,
                 GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS, GL_STENCIL_WRITEMASK)
STENCIL_BACK = (GL_STENCIL_BACK_FUNC, GL_STENCIL_BACK_REF, GL_STENCIL_BACK_VALUE_MASK, GL_STENCIL_BACK_FAIL,
                GL_STENCIL_BACK_PASS_DEPTH_FAIL, GL_STENCIL_BACK_PASS_DEPTH_PASS, GL_STENCIL_BACK_WRITEMASK)
STENCIL_FUNCS = DEPTH_FUNCS
#: glStencilOp's operations: GL 1.0's six and GL 1.4's wrapping INCR_WRAP / DECR_WRAP
STENCIL_OPS = (GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP)
#: glLogicOp's sixteen operations, GL_CLEAR (0x1500) .. GL_SET (0x150F)
LOGIC_OPS = tuple(range(GL_CLEAR, GL_SET + 1))
#: the colour buffers each glDrawBuffer / glReadBuffer name indicates (GL 2.1 table 4.4)
BUFFER_NAMES: dict[int, tuple[int, ...]] = {
    GL_NONE: (),
    GL_FRONT_LEFT: (GL_FRONT_LEFT,),
    GL_FRONT_RIGHT: (GL_FRONT_RIGHT,),
    GL_BACK_LEFT: (GL_BACK_LEFT,),
    GL_BACK_RIGHT: (GL_BACK_RIGHT,),
    GL_FRONT: (GL_FRONT_LEFT, GL_FRONT_RIGHT),
    GL_BACK: (GL_BACK_LEFT, GL_BACK_RIGHT),
    GL_LEFT: (GL_FRONT_LEFT, GL_BACK_LEFT),
    GL_RIGHT: (GL_FRONT_RIGHT, GL_BACK_RIGHT),
    GL_FRONT_AND_BACK: (GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT),
    **{GL_AUX0 + i: (GL_AUX0 + i,) for i in range(4)},
}
#: glReadBuffer takes one buffer: neither GL_NONE nor GL_FRONT_AND_BACK (GL 2.1 reference page)
READ_BUFFER_NAMES = tuple(name for name in BUFFER_NAMES if name not in (GL_NONE, GL_FRONT_AND_BACK))
AUX_BUFFERS = 0

CURRENT_DEFAULTS = {
    GL_CURRENT_COLOR: (1.0, 1.0, 1.0, 1.0),
    GL_CURRENT_NORMAL: (0.0, 0.0, 1.0),
    GL_CURRENT_TEXTURE_COORDS: (0.0, 0.0, 0.0, 1.0),
    GL_CURRENT_SECONDARY_COLOR: (0.0, 0.0, 0.0, 1.0),
    GL_CURRENT_FOG_COORD: 0.0,
}

# Texturing (GL 2.1 tables 6.20-6.23)
TEXTURE_PARAMETER_DEFAULTS: dict[int, object] = {
    GL_TEXTURE_WRAP_S: GL_REPEAT,
    GL_TEXTURE_WRAP_T: GL_REPEAT,
    GL_TEXTURE_WRAP_R: GL_REPEAT,
    GL_TEXTURE_MIN_FILTER: GL_NEAREST_MIPMAP_LINEAR,
    GL_TEXTURE_MAG_FILTER: GL_LINEAR,
    GL_TEXTURE_BORDER_COLOR: (0.0, 0.0, 0.0, 0.0),
    GL_TEXTURE_MIN_LOD: -1000.0,
    GL_TEXTURE_MAX_LOD: 1000.0,
    GL_TEXTURE_BASE_LEVEL: 0,
    GL_TEXTURE_MAX_LEVEL: 1000,
    GL_TEXTURE_LOD_BIAS: 0.0,
    GL_GENERATE_MIPMAP: False,
    GL_TEXTURE_PRIORITY: 1.0,
}
WRAP_MODES = (GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER)
MAG_FILTERS = (GL_NEAREST, GL_LINEAR)
MIN_FILTERS = (
    GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
    GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR,
)
#: one texture unit's environment (GL 2.1 table 6.21; the combiner's state since GL 1.3)
TEXTURE_ENV_DEFAULTS: dict[int, object] = {
    GL_TEXTURE_ENV_MODE: GL_MODULATE,
    GL_TEXTURE_ENV_COLOR: (0.0, 0.0, 0.0, 0.0),
    GL_COMBINE_RGB: GL_MODULATE,
    GL_COMBINE_ALPHA: GL_MODULATE,
    GL_SOURCE0_RGB: GL_TEXTURE, GL_SOURCE1_RGB: GL_PREVIOUS, GL_SOURCE2_RGB: GL_CONSTANT,
    GL_SOURCE0_ALPHA: GL_TEXTURE, GL_SOURCE1_ALPHA: GL_PREVIOUS, GL_SOURCE2_ALPHA: GL_CONSTANT,
    GL_OPERAND0_RGB: GL_SRC_COLOR, GL_OPERAND1_RGB: GL_SRC_COLOR, GL_OPERAND2_RGB: GL_SRC_ALPHA,
    GL_OPERAND0_ALPHA: GL_SRC_ALPHA, GL_OPERAND1_ALPHA: GL_SRC_ALPHA, GL_OPERAND2_ALPHA: GL_SRC_ALPHA,
    GL_RGB_SCALE: 1.0,
    GL_ALPHA_SCALE: 1.0,
}
TEXTURE_ENV_MODES = (GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD, GL_COMBINE)
COMBINE_ALPHA_FUNCTIONS = (GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT)
COMBINE_RGB_FUNCTIONS = (*COMBINE_ALPHA_FUNCTIONS, GL_DOT3_RGB, GL_DOT3_RGBA)
COMBINE_SOURCES = (GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS,
                   *(GL_TEXTURE0 + i for i in range(MAX_TEXTURE_UNITS)))
COMBINE_RGB_OPERANDS = (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
COMBINE_ALPHA_OPERANDS = (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
COMBINE_SCALES = (1.0, 2.0, 4.0)
TEXGEN_MODES = (GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP)
#: the modes that generate a coordinate only for S and T (sphere map) or S, T and R
TEXGEN_COORD_LIMITS = {GL_SPHERE_MAP: (GL_S, GL_T), GL_REFLECTION_MAP: (GL_S, GL_T, GL_R),
                       GL_NORMAL_MAP: (GL_S, GL_T, GL_R)}


def texgen_defaults(coord: int) -> dict[int, object]:
    """GL's initial texgen state of coordinate ``coord`` (GL_S .. GL_Q)."""
    plane = {GL_S: (1.0, 0.0, 0.0, 0.0), GL_T: (0.0, 1.0, 0.0, 0.0)}.get(coord, (0.0, 0.0, 0.0, 0.0))
    return {GL_TEXTURE_GEN_MODE: GL_EYE_LINEAR, GL_OBJECT_PLANE: plane, GL_EYE_PLANE: plane}


#: internal formats glTexImage accepts, mapped to their base format
INTERNAL_FORMATS = {
    GL_RGB: GL_RGB, 3: GL_RGB, GL_RGB8: GL_RGB,
    GL_RGBA: GL_RGBA, 4: GL_RGBA, GL_RGBA8: GL_RGBA,
    GL_LUMINANCE: GL_LUMINANCE, 1: GL_LUMINANCE, GL_LUMINANCE8: GL_LUMINANCE,
    GL_LUMINANCE_ALPHA: GL_LUMINANCE_ALPHA, 2: GL_LUMINANCE_ALPHA, GL_LUMINANCE8_ALPHA8: GL_LUMINANCE_ALPHA,
    GL_ALPHA: GL_ALPHA, GL_ALPHA8: GL_ALPHA,
    GL_INTENSITY: GL_INTENSITY, GL_INTENSITY8: GL_INTENSITY,
}
#: client pixel formats and their component counts
PIXEL_FORMATS = {
    GL_RED: 1, GL_ALPHA: 1, GL_LUMINANCE: 1, GL_LUMINANCE_ALPHA: 2,
    GL_RGB: 3, GL_BGR: 3, GL_RGBA: 4, GL_BGRA: 4,
}
PIXEL_TYPES = (GL_UNSIGNED_BYTE, GL_FLOAT)


# -- hints, the depth range, pixel storage (GL 2.1 tables 6.11, 6.17, 6.33) --------------------
FRAGMENT_SHADER_DERIVATIVE_HINT = 0x8B8B  # GL 2.0's, which Mesa's compatibility context takes
HINT_TARGETS = (
    GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT,
    GL_FOG_HINT, GL_TEXTURE_COMPRESSION_HINT, GL_GENERATE_MIPMAP_HINT, FRAGMENT_SHADER_DERIVATIVE_HINT,
)
HINT_MODES = (GL_FASTEST, GL_NICEST, GL_DONT_CARE)
#: hints are recorded and queried; none changes glfixed's picture (nor Mesa's: tests/test_names.py)
HINT_DEFAULTS = {target: GL_DONT_CARE for target in HINT_TARGETS}
DEPTH_RANGE = (0.0, 1.0)
#: the pixel-store parameters beyond RASTER_DEFAULTS' ones: GL 1.2's 3D image parameters
PIXEL_STORE_EXTRA = {
    GL_PACK_IMAGE_HEIGHT: 0, GL_UNPACK_IMAGE_HEIGHT: 0, GL_PACK_SKIP_IMAGES: 0, GL_UNPACK_SKIP_IMAGES: 0,
}

# -- multisample coverage (GL 2.1 section 4.1.3): acts only on multisample framebuffers ---------
SAMPLE_COVERAGE_DEFAULTS = {GL_SAMPLE_COVERAGE_VALUE: 1.0, GL_SAMPLE_COVERAGE_INVERT: False}

# -- implementation limits as Mesa 22.3.6 (llvmpipe, compatibility profile) reports them ---------
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16
MAX_ELEMENTS_VERTICES = 3000
MAX_ELEMENTS_INDICES = 3000
SUBPIXEL_BITS = 8
POINT_SIZE_RANGE = (1.0, 255.0)
LINE_WIDTH_RANGE = (1.0, 255.0)
SIZE_GRANULARITY = 0.1
#: polygon modes, polygon offset and line stipple (GL 2.1 tables 6.12-6.14)
POLYGON_DEFAULTS: dict[int, object] = {
    GL_POLYGON_MODE: (GL_FILL, GL_FILL),
    GL_POLYGON_OFFSET_FACTOR: 0.0,
    GL_POLYGON_OFFSET_UNITS: 0.0,
    GL_LINE_STIPPLE_PATTERN: 0xFFFF,
    GL_LINE_STIPPLE_REPEAT: 1,
}
POLYGON_MODES = (GL_POINT, GL_LINE, GL_FILL)
#: glLineStipple clamps its factor to this range
LINE_STIPPLE_REPEAT_RANGE = (1, 256)
#: the initial polygon stipple: every bit set (32 rows of 32 bits)
POLYGON_STIPPLE_DEFAULT = (0xFFFFFFFF,) * 32
#: the initial edge flag (GL_EDGE_FLAG)
EDGE_FLAG_DEFAULT = True
#: the initial plane of every GL_CLIP_PLANEi
CLIP_PLANE_DEFAULT = (0.0, 0.0, 0.0, 0.0)
