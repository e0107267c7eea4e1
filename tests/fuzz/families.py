"""THE TABLE: every GL command glfixed implements, as families of commands.

A family is one entry of :data:`FAMILIES`: the commands (each with a strategy
that draws its argument tuples from valid, boundary and invalid values, see
:mod:`fuzz.values`), a line naming the state they touch, and the queries that
read that state back after every sequence.  Adding a command family is adding
an entry; for example glColorMask would be::

    Family("colour mask",
           (cmd("glColorMask", boolean(), boolean(), boolean(), boolean()),),
           touches="COLOR_WRITEMASK",
           queries=lambda: gets("GL_COLOR_WRITEMASK")),

Every glGet pname glfixed answers and every capability it knows are read back
anyway (:mod:`fuzz.queries` finds them), so a family lists only the queries
that take more than a pname: glGetLight, glGetTexParameter and so on.

What the table leaves out, on purpose: glfixed's own extensions (``*_GLFIXED``:
Mesa has no such thing), and arguments that GL accepts but glfixed documents as
not implemented (README "Known limits"): texture borders, texture targets and
internal formats beyond the ones glfixed lists, packed pixel types, glTexEnv
combiner modes.  Those would only say "not implemented" again.

Arguments never make Mesa read client memory that is not there: pixel buffers
are large enough for any unpack state the table can set, vertex arrays hold
:data:`ARRAY_VERTICES` vertices and draws index fewer, and every sequence starts
with all four client arrays pointing at real data (:data:`PROLOGUE`).
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from fuzz.model import Call, Command, Data, Family
from fuzz.values import (
    E, Color3, Enum, NON_FINITE, arg, color4, enum_arg, enums, pick, real, unit, vec, wrong_enums,
)
from glfixed import constants as C

#: vertices every client array holds; draws index fewer
ARRAY_VERTICES = 8
#: bytes a pixel argument holds: enough for 4x4 pixels of 4 floats under any
#: unpack state the table sets (row length <= 6, skips <= 2, alignment <= 8)
PIXEL_BYTES = 1024

_GETTERS = ("glGetFloatv", "glGetIntegerv", "glGetBooleanv", "glGetDoublev")


def cmd(name: str, *args: st.SearchStrategy, in_begin: bool = False, mesa: str | None = None,
        glfixed: str | None = None) -> Command:
    """A command whose arguments are drawn independently."""
    return Command(name, st.tuples(*args), in_begin=in_begin, mesa=mesa, glfixed=glfixed)


def alt(name: str, *forms: st.SearchStrategy[tuple], in_begin: bool = False, mesa: str | None = None,
        glfixed: str | None = None) -> Command:
    """A command whose argument tuples come from one of several forms (one per pname, say)."""
    return Command(name, pick(*forms), in_begin=in_begin, mesa=mesa, glfixed=glfixed)


def rare(common: st.SearchStrategy, unusual: st.SearchStrategy, odds: int = 8) -> st.SearchStrategy:
    """``common``, and one time in about ``odds`` ``unusual`` (shrinking goes back to ``common``)."""
    return st.tuples(st.integers(0, odds - 1), common, unusual).map(lambda t: t[2] if t[0] == odds - 1 else t[1])


def finite_or_not(values: st.SearchStrategy) -> st.SearchStrategy:
    """Floats that are now and then NaN or infinite (GL 2.1 2.1.1: accepted, results unspecified)."""
    return rare(values, st.sampled_from(NON_FINITE), odds=150)


def boolean() -> st.SearchStrategy[int]:
    return arg(st.sampled_from([E("GL_FALSE"), E("GL_TRUE")]), boundary=(2,))


def gets(*pnames: str) -> list[Call]:
    """glGetFloatv/Integerv/Booleanv/Doublev of each pname."""
    return [Call(g, (E(p),), mesa="get") for p in pnames for g in _GETTERS]


def query(name: str, *args) -> Call:
    return Call(name, tuple(args), mesa="get")


LIGHTS = [f"GL_LIGHT{i}" for i in range(8)]
light = enum_arg(*LIGHTS, extra_invalid=[Enum(C.GL_LIGHT0 + 8, "GL_LIGHT0 + 8")])
FACES = ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")

# -- current attributes and vertices ------------------------------------------------------
_SUFFIX_VALUES = {
    "f": finite_or_not(arg(real(-2.0, 2.0), boundary=(0.0, 1.0, -1.0))),
    "d": finite_or_not(arg(real(-2.0, 2.0), boundary=(0.0, 1.0, -1.0))),
    "ub": arg(st.integers(0, 255), boundary=(0, 255, 256)),
    "i": st.integers(-3, 3),
    "s": st.integers(-3, 3),
}
#: normals given as integers map to [-1, 1] (GL 2.1 table 2.9): draw the whole range
_NORMAL_INTS = {"i": arg(st.integers(-(2**31), 2**31 - 1), boundary=(0, 2**31 - 1, -(2**31))),
                "s": arg(st.integers(-(2**15), 2**15 - 1), boundary=(0, 2**15 - 1, -(2**15)))}


def _attribute_commands(stem: str, counts: tuple[int, ...], suffixes: tuple[str, ...],
                        values: dict[str, st.SearchStrategy] | None = None) -> list[Command]:
    out = []
    for n in counts:
        for s in suffixes:
            v = (values or {}).get(s, _SUFFIX_VALUES[s])
            out.append(cmd(f"{stem}{n}{s}", *[v] * n, in_begin=True))
            out.append(cmd(f"{stem}{n}{s}v", vec(n, v), in_begin=True))
    return out


_vertex_position = {"f": finite_or_not(real(-1.5, 1.5)), "d": finite_or_not(real(-1.5, 1.5))}
VERTEX_COMMANDS = _attribute_commands("glVertex", (2, 3, 4), ("f", "d", "i", "s"), _vertex_position)
_w = arg(real(0.5, 2.0), boundary=(1.0,))
# glVertex4 with a sensible w most of the time
VERTEX_COMMANDS = [c for c in VERTEX_COMMANDS if not c.name.startswith("glVertex4")] + [
    cmd("glVertex4f", real(-1.5, 1.5), real(-1.5, 1.5), real(-1.5, 1.5), _w, in_begin=True),
    cmd("glVertex4d", real(-1.5, 1.5), real(-1.5, 1.5), real(-1.5, 1.5), _w, in_begin=True),
    cmd("glVertex4fv", st.tuples(real(-1.5, 1.5), real(-1.5, 1.5), real(-1.5, 1.5), _w), in_begin=True),
    cmd("glVertex4i", st.integers(-2, 2), st.integers(-2, 2), st.integers(-2, 2), st.integers(1, 2), in_begin=True),
    cmd("glVertex4sv", st.tuples(st.integers(-2, 2), st.integers(-2, 2), st.integers(-2, 2), st.integers(1, 2)),
        in_begin=True),
]

CURRENT = Family(
    "current attributes",
    tuple(
        _attribute_commands("glColor", (3, 4), ("f", "d", "ub"), {"f": finite_or_not(unit()), "d": unit()})
        + _attribute_commands("glNormal", (3,), ("f", "d", "i", "s"), _NORMAL_INTS)
        + _attribute_commands("glTexCoord", (1, 2, 3, 4), ("f", "d", "i", "s"))
    ),
    touches="CURRENT_COLOR, CURRENT_NORMAL, CURRENT_TEXTURE_COORDS",
)

MODES = ("GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
         "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
primitive = enum_arg(*MODES)

VERTICES = Family(
    "glBegin/glEnd and vertices",
    (cmd("glBegin", primitive, in_begin=True), cmd("glEnd", in_begin=True), *VERTEX_COMMANDS),
    touches="the framebuffer; inside glBegin/glEnd, what GL forbids there",
)

# -- lighting ---------------------------------------------------------------------------------
_SPOT_EXPONENT = finite_or_not(arg(real(0.0, 128.0), boundary=(0.0, 128.0), invalid=(-0.5, 128.5)))
_SPOT_CUTOFF = finite_or_not(arg(real(0.0, 90.0), boundary=(0.0, 90.0, 180.0), invalid=(-1.0, 90.5, 179.0, 181.0)))
_ATTENUATION = finite_or_not(arg(real(0.0, 2.0), boundary=(0.0, 1.0), invalid=(-1.0, -0.001)))
_LIGHT_SCALARS = {
    "GL_SPOT_EXPONENT": _SPOT_EXPONENT, "GL_SPOT_CUTOFF": _SPOT_CUTOFF, "GL_CONSTANT_ATTENUATION": _ATTENUATION,
    "GL_LINEAR_ATTENUATION": _ATTENUATION, "GL_QUADRATIC_ATTENUATION": _ATTENUATION,
}
_LIGHT_INT_SCALARS = {
    "GL_SPOT_EXPONENT": arg(st.integers(0, 128), invalid=(-1, 129)),
    "GL_SPOT_CUTOFF": arg(st.integers(0, 90), boundary=(180,), invalid=(-1, 91, 179)),
    "GL_CONSTANT_ATTENUATION": arg(st.integers(0, 3), invalid=(-1,)),
    "GL_LINEAR_ATTENUATION": arg(st.integers(0, 3), invalid=(-1,)),
    "GL_QUADRATIC_ATTENUATION": arg(st.integers(0, 3), invalid=(-1,)),
}
LIGHT_VECTORS = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION")
LIGHT_PNAMES = LIGHT_VECTORS + tuple(_LIGHT_SCALARS)
_not_light_pnames = wrong_enums(E(p) for p in LIGHT_PNAMES)
_position = st.tuples(real(-4, 4), real(-4, 4), real(-4, 4), arg(st.sampled_from([0.0, 1.0]), boundary=(2.0, 0.5, -1.0)))
_direction = vec(3, finite_or_not(arg(real(-1.0, 1.0), boundary=(0.0,))))
#: three-value colours (PyOpenGL programs pass them; glfixed takes (r, g, b, 1): README Known limits)
_color3 = vec(3, unit()).map(Color3)
_light_color = rare(color4(), _color3, odds=10)
_int_color = vec(4, arg(st.integers(-(2**31), 2**31 - 1), boundary=(0, 2**31 - 1, 2**30, -(2**31))))


def _light_vectors(color, position, direction, scalar_tuple):
    return pick(
        st.tuples(light, enums("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"), color),
        st.tuples(light, enums("GL_POSITION"), position),
        st.tuples(light, enums("GL_SPOT_DIRECTION"), direction),
        *[st.tuples(light, enums(p), v.map(lambda x: (x,))) for p, v in scalar_tuple.items()],
        st.tuples(light, st.sampled_from(_not_light_pnames), color),
    )


LIGHT = Family(
    "lights",
    (
        alt("glLightf", *[st.tuples(light, enums(p), v) for p, v in _LIGHT_SCALARS.items()],
            st.tuples(light, enums(*LIGHT_VECTORS[:3]), real(0, 1)), st.tuples(light, st.sampled_from(_not_light_pnames), real(0, 1))),
        alt("glLighti", *[st.tuples(light, enums(p), v) for p, v in _LIGHT_INT_SCALARS.items()],
            st.tuples(light, st.sampled_from(_not_light_pnames), st.integers(0, 3))),
        Command("glLightfv", _light_vectors(_light_color, _position, _direction, _LIGHT_SCALARS)),
        Command("glLightiv", _light_vectors(
            _int_color, vec(4, st.integers(-3, 3)), vec(3, st.integers(-2, 2)), _LIGHT_INT_SCALARS)),
    ),
    touches="light i: AMBIENT .. QUADRATIC_ATTENUATION (POSITION and SPOT_DIRECTION in eye space)",
    queries=lambda: [query(g, E(li), E(p)) for li in LIGHTS for p in LIGHT_PNAMES for g in ("glGetLightfv", "glGetLightiv")],
)

_LIGHT_MODEL_SCALARS = {
    "GL_LIGHT_MODEL_LOCAL_VIEWER": arg(st.sampled_from([0.0, 1.0]), boundary=(0.5, -1.0)),
    "GL_LIGHT_MODEL_TWO_SIDE": arg(st.sampled_from([0.0, 1.0]), boundary=(0.5, -1.0)),
    "GL_LIGHT_MODEL_COLOR_CONTROL": arg(st.sampled_from([E("GL_SINGLE_COLOR"), E("GL_SEPARATE_SPECULAR_COLOR")]),
                                        invalid=(E("GL_FLAT"), 0)),
}
_not_light_model = wrong_enums(E(p) for p in ("GL_LIGHT_MODEL_AMBIENT", *_LIGHT_MODEL_SCALARS))
LIGHT_MODEL = Family(
    "light model",
    (
        alt("glLightModelf", *[st.tuples(enums(p), v) for p, v in _LIGHT_MODEL_SCALARS.items()],
            st.tuples(enums("GL_LIGHT_MODEL_AMBIENT"), unit()), st.tuples(st.sampled_from(_not_light_model), unit())),
        alt("glLightModeli", *[st.tuples(enums(p), v.map(int)) for p, v in _LIGHT_MODEL_SCALARS.items()],
            st.tuples(st.sampled_from(_not_light_model), st.integers(0, 1))),
        alt("glLightModelfv", st.tuples(enums("GL_LIGHT_MODEL_AMBIENT"), _light_color),
            *[st.tuples(enums(p), v.map(lambda x: (x,))) for p, v in _LIGHT_MODEL_SCALARS.items()],
            st.tuples(st.sampled_from(_not_light_model), color4())),
        alt("glLightModeliv", st.tuples(enums("GL_LIGHT_MODEL_AMBIENT"), _int_color),
            *[st.tuples(enums(p), v.map(lambda x: (int(x),))) for p, v in _LIGHT_MODEL_SCALARS.items()]),
    ),
    touches="LIGHT_MODEL_AMBIENT, LOCAL_VIEWER, TWO_SIDE, COLOR_CONTROL",
)

face = enum_arg(*FACES)
_SHININESS = finite_or_not(arg(real(0.0, 128.0), boundary=(0.0, 128.0), invalid=(-1.0, 128.01)))
MATERIAL_COLORS = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE")
_not_material = wrong_enums(E(p) for p in (*MATERIAL_COLORS, "GL_SHININESS", "GL_COLOR_INDEXES"))
MATERIAL = Family(
    "materials and colour material",
    (
        alt("glMaterialf", st.tuples(face, enums("GL_SHININESS"), _SHININESS),
            st.tuples(face, st.sampled_from(_not_material), real(0, 1)), in_begin=True),
        alt("glMateriali", st.tuples(face, enums("GL_SHININESS"), arg(st.integers(0, 128), invalid=(-1, 129))),
            in_begin=True),
        alt("glMaterialfv", st.tuples(face, enums(*MATERIAL_COLORS), _light_color),
            st.tuples(face, enums("GL_SHININESS"), _SHININESS.map(lambda x: (x,))),
            st.tuples(face, enums("GL_COLOR_INDEXES"), vec(3, real(0, 8))),
            st.tuples(face, st.sampled_from(_not_material), color4()), in_begin=True),
        alt("glMaterialiv", st.tuples(face, enums(*MATERIAL_COLORS), _int_color),
            st.tuples(face, enums("GL_SHININESS"), st.integers(0, 129).map(lambda x: (x,))), in_begin=True),
        cmd("glColorMaterial", face, enum_arg("GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR",
                                              "GL_AMBIENT_AND_DIFFUSE")),
        cmd("glShadeModel", enum_arg("GL_FLAT", "GL_SMOOTH")),
    ),
    touches="front and back material, COLOR_MATERIAL_FACE/PARAMETER, SHADE_MODEL",
    queries=lambda: [query("glGetMaterialfv", E(f), E(p)) for f in ("GL_FRONT", "GL_BACK")
                     for p in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS", "GL_COLOR_INDEXES")],
)

# -- enables ------------------------------------------------------------------------------------
CAPABILITIES = (
    "GL_LIGHTING", *LIGHTS, "GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_CULL_FACE",
    "GL_DEPTH_TEST", "GL_BLEND", "GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T",
    "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q", "GL_FOG", "GL_ALPHA_TEST", "GL_DITHER", "GL_POINT_SMOOTH",
    "GL_LINE_SMOOTH", "GL_POLYGON_SMOOTH", "GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE", "GL_POLYGON_OFFSET_FILL",
    "GL_SCISSOR_TEST", "GL_STENCIL_TEST", "GL_MULTISAMPLE", "GL_AUTO_NORMAL", "GL_COLOR_LOGIC_OP",
    "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT", "GL_CLIP_PLANE0", "GL_CLIP_PLANE1", "GL_CLIP_PLANE5",
    "GL_COLOR_SUM", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_SAMPLE_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
)
#: weighted towards the capabilities that change the picture
_cap = pick(
    enums("GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT1", "GL_COLOR_MATERIAL", "GL_TEXTURE_2D", "GL_DEPTH_TEST",
          "GL_CULL_FACE", "GL_BLEND", "GL_FOG", "GL_ALPHA_TEST", "GL_NORMALIZE"),
    enums("GL_SCISSOR_TEST", "GL_STENCIL_TEST", "GL_COLOR_LOGIC_OP", "GL_POLYGON_OFFSET_FILL", "GL_LINE_STIPPLE",
          "GL_POLYGON_STIPPLE", "GL_CLIP_PLANE0", "GL_CLIP_PLANE1", "GL_COLOR_SUM"),
    enum_arg(*CAPABILITIES),
)
ENABLES = Family(
    "enables",
    (cmd("glEnable", _cap), cmd("glDisable", _cap), cmd("glIsEnabled", enum_arg(*CAPABILITIES), mesa="get")),
    touches="every capability (glIsEnabled and glGet of each)",
)

# -- per-fragment and raster state ------------------------------------------------------------
_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS")
_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA",
            "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA_SATURATE")
_size = finite_or_not(arg(real(0.25, 8.0), boundary=(1.0, 0.5), invalid=(0.0, -1.0)))
_CLEAR_BITS = (C.GL_COLOR_BUFFER_BIT, C.GL_DEPTH_BUFFER_BIT, C.GL_STENCIL_BUFFER_BIT, C.GL_ACCUM_BUFFER_BIT)
_clear_mask = arg(
    st.sampled_from([E("GL_COLOR_BUFFER_BIT"), E("GL_DEPTH_BUFFER_BIT"),
                     Enum(C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT, "GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT")]),
    boundary=(0, E("GL_STENCIL_BUFFER_BIT"), E("GL_ACCUM_BUFFER_BIT"), sum(_CLEAR_BITS)),
    invalid=(1, 0x8000_0000, C.GL_COLOR_BUFFER_BIT | 2),
)
_HINT_TARGETS = ("GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
                 "GL_POLYGON_SMOOTH_HINT", "GL_FOG_HINT", "GL_GENERATE_MIPMAP_HINT", "GL_TEXTURE_COMPRESSION_HINT")
RASTER = Family(
    "rasterization and per-fragment state",
    (
        cmd("glCullFace", face),
        cmd("glFrontFace", enum_arg("GL_CW", "GL_CCW")),
        cmd("glDepthFunc", enum_arg(*_FUNCS)),
        cmd("glDepthMask", boolean()),
        cmd("glBlendFunc", enum_arg(*_FACTORS), enum_arg(*_FACTORS)),
        cmd("glAlphaFunc", enum_arg(*_FUNCS), finite_or_not(arg(real(0, 1), boundary=(0.0, 1.0, -0.5, 1.5)))),
        cmd("glPointSize", _size),
        cmd("glLineWidth", _size),
        cmd("glPolygonMode", face, enum_arg("GL_POINT", "GL_LINE", "GL_FILL")),
        cmd("glViewport", arg(st.integers(-8, 24), boundary=(0,)), arg(st.integers(-8, 24), boundary=(0,)),
            arg(st.integers(0, 48), boundary=(0, 20000), invalid=(-1,)),
            arg(st.integers(0, 48), boundary=(0, 20000), invalid=(-1,))),
        cmd("glHint", enum_arg(*_HINT_TARGETS), enum_arg("GL_FASTEST", "GL_NICEST", "GL_DONT_CARE")),
        cmd("glClearColor", *[finite_or_not(unit())] * 4),
        cmd("glClearDepth", finite_or_not(arg(real(0, 1), boundary=(0.0, 1.0, -1.0, 2.0)))),
        cmd("glClear", _clear_mask),
    ),
    touches="CULL_FACE_MODE, FRONT_FACE, DEPTH_FUNC/WRITEMASK, BLEND_SRC/DST, ALPHA_TEST_FUNC/REF, "
            "POINT_SIZE, LINE_WIDTH, POLYGON_MODE, VIEWPORT, COLOR/DEPTH_CLEAR_VALUE, the framebuffer",
)

_FOG_SCALARS = {
    "GL_FOG_MODE": arg(st.sampled_from([E("GL_LINEAR"), E("GL_EXP"), E("GL_EXP2")]), invalid=(E("GL_FLAT"), 0)),
    "GL_FOG_DENSITY": finite_or_not(arg(real(0, 2), boundary=(0.0,), invalid=(-1.0,))),
    "GL_FOG_START": finite_or_not(real(-8, 8)),
    "GL_FOG_END": finite_or_not(real(-8, 8)),
    "GL_FOG_INDEX": real(0, 8),
}
_not_fog = wrong_enums(E(p) for p in (*_FOG_SCALARS, "GL_FOG_COLOR"))
FOG = Family(
    "fog",
    (
        alt("glFogf", *[st.tuples(enums(p), v.map(float)) for p, v in _FOG_SCALARS.items()],
            st.tuples(enums("GL_FOG_COLOR"), unit()), st.tuples(st.sampled_from(_not_fog), unit())),
        alt("glFogi", *[st.tuples(enums(p), v.map(lambda x: int(x) if np.isfinite(x) else 0)) for p, v in _FOG_SCALARS.items()],
            st.tuples(st.sampled_from(_not_fog), st.integers(0, 2))),
        alt("glFogfv", st.tuples(enums("GL_FOG_COLOR"), color4()),
            *[st.tuples(enums(p), v.map(lambda x: (float(x),))) for p, v in _FOG_SCALARS.items()],
            st.tuples(st.sampled_from(_not_fog), color4())),
        alt("glFogiv", st.tuples(enums("GL_FOG_COLOR"), _int_color),
            st.tuples(enums("GL_FOG_MODE"), st.sampled_from([(C.GL_LINEAR,), (C.GL_EXP2,), (0,)])),
            st.tuples(enums("GL_FOG_START", "GL_FOG_END", "GL_FOG_DENSITY"), st.integers(-3, 3).map(lambda x: (x,)))),
    ),
    touches="FOG_MODE, FOG_DENSITY, FOG_START, FOG_END, FOG_INDEX, FOG_COLOR",
)

_STORE = {
    "GL_PACK_ALIGNMENT": arg(st.sampled_from([1, 2, 4, 8]), invalid=(0, 3, 16, -1)),
    "GL_UNPACK_ALIGNMENT": arg(st.sampled_from([1, 2, 4, 8]), invalid=(0, 3, 16, -1)),
    "GL_PACK_ROW_LENGTH": arg(st.integers(0, 6), invalid=(-1,)),
    "GL_UNPACK_ROW_LENGTH": arg(st.integers(0, 6), invalid=(-1,)),
    "GL_PACK_SKIP_ROWS": arg(st.integers(0, 2), invalid=(-1,)),
    "GL_UNPACK_SKIP_ROWS": arg(st.integers(0, 2), invalid=(-1,)),
    "GL_PACK_SKIP_PIXELS": arg(st.integers(0, 2), invalid=(-1,)),
    "GL_UNPACK_SKIP_PIXELS": arg(st.integers(0, 2), invalid=(-1,)),
}
_not_store = wrong_enums(E(p) for p in _STORE)
PIXEL_STORE = Family(
    "pixel storage",
    (
        alt("glPixelStorei", *[st.tuples(enums(p), v) for p, v in _STORE.items()],
            st.tuples(st.sampled_from(_not_store), st.integers(0, 4))),
        alt("glPixelStoref", *[st.tuples(enums(p), v.map(float)) for p, v in _STORE.items()],
            st.tuples(enums("GL_UNPACK_ROW_LENGTH", "GL_PACK_ALIGNMENT"), st.sampled_from([1.4, 1.6, 2.5, 3.5, 0.49]))),
    ),
    touches="PACK_* and UNPACK_* ALIGNMENT, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS",
)

# -- matrices ------------------------------------------------------------------------------------
_coord = finite_or_not(arg(real(-4.0, 4.0), boundary=(0.0, 1.0)))
_matrix = rare(vec(16, arg(real(-2.0, 2.0), boundary=(0.0, 1.0))),
               st.sampled_from([tuple(np.eye(4).reshape(-1)), (0.0,) * 16, (float("nan"),) + (0.0,) * 15]))
_angle = finite_or_not(arg(real(-360.0, 360.0), boundary=(0.0, 90.0, 180.0, 360.0)))
_plane = finite_or_not(arg(real(-3.0, 3.0), boundary=(0.0, 1.0, -1.0)))
_near = arg(real(0.05, 4.0), boundary=(1.0,), invalid=(0.0, -1.0))
MATRICES = Family(
    "matrix stacks",
    (
        cmd("glMatrixMode", enum_arg("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE")),
        cmd("glLoadIdentity"), cmd("glPushMatrix"), cmd("glPopMatrix"),
        cmd("glLoadMatrixf", _matrix), cmd("glLoadMatrixd", _matrix),
        cmd("glMultMatrixf", _matrix), cmd("glMultMatrixd", _matrix),
        cmd("glRotatef", _angle, _coord, _coord, _coord), cmd("glRotated", _angle, _coord, _coord, _coord),
        cmd("glTranslatef", _coord, _coord, _coord), cmd("glTranslated", _coord, _coord, _coord),
        cmd("glScalef", _coord, _coord, _coord), cmd("glScaled", _coord, _coord, _coord),
        cmd("glFrustum", _plane, _plane, _plane, _plane, _near, arg(real(1.0, 20.0), invalid=(0.0, -2.0))),
        cmd("glOrtho", _plane, _plane, _plane, _plane, _plane, _plane),
    ),
    touches="MATRIX_MODE, the three stacks (matrices and depths)",
)

# -- textures --------------------------------------------------------------------------------------
_TARGETS = ("GL_TEXTURE_1D", "GL_TEXTURE_2D")
target = enum_arg(*_TARGETS)
texture_name = arg(st.integers(0, 6))
_INTERNAL = ("GL_RGB", "GL_RGB8", "GL_RGBA", "GL_RGBA8", "GL_LUMINANCE", "GL_LUMINANCE8", "GL_LUMINANCE_ALPHA",
             "GL_LUMINANCE8_ALPHA8", "GL_ALPHA", "GL_ALPHA8", "GL_INTENSITY", "GL_INTENSITY8")
internal_format = arg(st.sampled_from([E(n) for n in _INTERNAL] + [Enum(i, str(i)) for i in (1, 2, 3, 4)]),
                      invalid=(0, 5, E("GL_FLOAT"), E("GL_TEXTURE_2D")))
_FORMATS = ("GL_RED", "GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_RGB", "GL_BGR", "GL_RGBA", "GL_BGRA")
_TYPES = {"GL_UNSIGNED_BYTE": "uint8", "GL_BYTE": "int8", "GL_UNSIGNED_SHORT": "uint16", "GL_SHORT": "int16",
          "GL_UNSIGNED_INT": "uint32", "GL_INT": "int32", "GL_FLOAT": "float32"}
pixel_format = enum_arg(*_FORMATS)
_level = arg(st.integers(0, 3), boundary=(14,), invalid=(-1, 15))
_extent = arg(st.integers(1, 4), boundary=(0,), invalid=(-1, 16385))


@st.composite
def _pixels(draw, allow_null: bool = True):
    """(format, type, pixels): a buffer of the type's dtype holding PIXEL_BYTES, or None."""
    fmt = draw(pixel_format)
    type_name = draw(arg(st.sampled_from(list(_TYPES)), invalid=("GL_DOUBLE", "GL_TEXTURE_2D")))
    type_ = E(type_name)
    dtype = _TYPES.get(type_name, "uint8")
    if allow_null and draw(st.integers(0, 9)) == 0:
        return fmt, type_, None
    lo, hi = (-0.25, 1.25) if dtype == "float32" else (0.0, 1.0)
    pixels = Data(dtype, (PIXEL_BYTES // np.dtype(dtype).itemsize,), draw(st.integers(0, 2**16)), lo, hi)
    return fmt, type_, pixels


@st.composite
def _tex_image_2d(draw):
    fmt, type_, pixels = draw(_pixels())
    return (draw(enum_arg("GL_TEXTURE_2D")), draw(_level), draw(internal_format), draw(_extent), draw(_extent),
            draw(arg(st.just(0), invalid=(2, -1))), fmt, type_, pixels)


@st.composite
def _tex_image_1d(draw):
    fmt, type_, pixels = draw(_pixels())
    return (draw(enum_arg("GL_TEXTURE_1D")), draw(_level), draw(internal_format), draw(_extent),
            draw(arg(st.just(0), invalid=(2, -1))), fmt, type_, pixels)


_offset = arg(st.integers(0, 3), invalid=(-1, 4))


@st.composite
def _tex_sub_image_2d(draw):
    fmt, type_, pixels = draw(_pixels(allow_null=False))
    return (draw(enum_arg("GL_TEXTURE_2D")), draw(_level), draw(_offset), draw(_offset), draw(_extent),
            draw(_extent), fmt, type_, pixels)


@st.composite
def _tex_sub_image_1d(draw):
    fmt, type_, pixels = draw(_pixels(allow_null=False))
    return (draw(enum_arg("GL_TEXTURE_1D")), draw(_level), draw(_offset), draw(_extent), fmt, type_, pixels)


_WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT", "GL_CLAMP_TO_BORDER")
_MIN = ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
        "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")
_TEX_PARAMS = {
    "GL_TEXTURE_WRAP_S": enum_arg(*_WRAPS), "GL_TEXTURE_WRAP_T": enum_arg(*_WRAPS),
    "GL_TEXTURE_MIN_FILTER": enum_arg(*_MIN), "GL_TEXTURE_MAG_FILTER": enum_arg("GL_NEAREST", "GL_LINEAR"),
    "GL_TEXTURE_BASE_LEVEL": arg(st.integers(0, 3), invalid=(-1,)),
    "GL_TEXTURE_MAX_LEVEL": arg(st.integers(0, 3), boundary=(1000,), invalid=(-1,)),
    "GL_GENERATE_MIPMAP": arg(st.sampled_from([0, 1])),
}
TEX_PNAMES = (*_TEX_PARAMS, "GL_TEXTURE_BORDER_COLOR")
_not_tex_param = wrong_enums(E(p) for p in TEX_PNAMES)
_ENV_MODES = ("GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD")
_env_target = enum_arg("GL_TEXTURE_ENV")
_not_env = wrong_enums(E(p) for p in ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR"))
_COORDS = ("GL_S", "GL_T", "GL_R", "GL_Q")
coord = enum_arg(*_COORDS)
_gen_mode = enum_arg("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP")
_not_gen = wrong_enums(E(p) for p in ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE"))
_gen_plane = vec(4, finite_or_not(arg(real(-2, 2), boundary=(0.0, 1.0))))
_LEVEL_PNAMES = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_BORDER")

TEXTURES = Family(
    "texture objects and images",
    (
        cmd("glGenTextures", arg(st.integers(0, 3), invalid=(-1,)), mesa="gen"),
        cmd("glDeleteTextures", st.lists(texture_name, min_size=0, max_size=3)),
        alt("glDeleteTextures", st.tuples(arg(st.integers(0, 2), invalid=(-1,)), vec(2, texture_name)),
            mesa="delete_textures", glfixed="delete_textures"),
        cmd("glBindTexture", target, texture_name),
        cmd("glIsTexture", arg(st.integers(0, 7))),
        Command("glTexImage2D", _tex_image_2d(), mesa="raw_image"),
        Command("glTexImage1D", _tex_image_1d(), mesa="raw_image"),
        Command("glTexSubImage2D", _tex_sub_image_2d(), mesa="raw_image"),
        Command("glTexSubImage1D", _tex_sub_image_1d(), mesa="raw_image"),
        cmd("glGenerateMipmap", target),
    ),
    touches="TEXTURE_BINDING_1D/2D, the objects' images (glGetTexLevelParameter), glIsTexture",
    queries=lambda: (
        [query("glIsTexture", n) for n in range(8)]
        + [query("glGetTexLevelParameteriv", E(t), level, E(p)) for t in _TARGETS for level in (0, 1, 2, 3, 14)
           for p in _LEVEL_PNAMES]
        + [query("glGetTexLevelParameterfv", E(t), 0, E(p)) for t in _TARGETS for p in _LEVEL_PNAMES]
    ),
)

TEXTURE_PARAMETERS = Family(
    "texture parameters",
    (
        alt("glTexParameteri", *[st.tuples(target, enums(p), v) for p, v in _TEX_PARAMS.items()],
            st.tuples(target, st.sampled_from(_not_tex_param), st.integers(0, 2))),
        alt("glTexParameterf", *[st.tuples(target, enums(p), v.map(float)) for p, v in _TEX_PARAMS.items()],
            st.tuples(target, enums("GL_TEXTURE_BORDER_COLOR"), unit())),
        alt("glTexParameterfv", *[st.tuples(target, enums(p), v.map(lambda x: (float(x),))) for p, v in _TEX_PARAMS.items()],
            st.tuples(target, enums("GL_TEXTURE_BORDER_COLOR"), color4())),
        alt("glTexParameteriv", *[st.tuples(target, enums(p), v.map(lambda x: (int(x),))) for p, v in _TEX_PARAMS.items()],
            st.tuples(target, enums("GL_TEXTURE_BORDER_COLOR"), _int_color)),
    ),
    touches="the bound objects' WRAP_S/T, MIN/MAG_FILTER, BORDER_COLOR, BASE/MAX_LEVEL, GENERATE_MIPMAP",
    queries=lambda: [query(g, E(t), E(p)) for t in _TARGETS for p in TEX_PNAMES
                     for g in ("glGetTexParameterfv", "glGetTexParameteriv")],
)

TEXTURE_ENVIRONMENT = Family(
    "texture environment and texgen",
    (
        alt("glTexEnvi", st.tuples(_env_target, enums("GL_TEXTURE_ENV_MODE"), enum_arg(*_ENV_MODES)),
            st.tuples(_env_target, st.sampled_from(_not_env), st.integers(0, 2))),
        alt("glTexEnvf", st.tuples(_env_target, enums("GL_TEXTURE_ENV_MODE"), enum_arg(*_ENV_MODES).map(float)),
            st.tuples(_env_target, enums("GL_TEXTURE_ENV_COLOR"), unit())),
        alt("glTexEnvfv", st.tuples(_env_target, enums("GL_TEXTURE_ENV_COLOR"), color4()),
            st.tuples(_env_target, enums("GL_TEXTURE_ENV_MODE"), enum_arg(*_ENV_MODES).map(lambda x: (float(x),)))),
        alt("glTexEnviv", st.tuples(_env_target, enums("GL_TEXTURE_ENV_COLOR"), _int_color),
            st.tuples(_env_target, enums("GL_TEXTURE_ENV_MODE"), enum_arg(*_ENV_MODES).map(lambda x: (int(x),)))),
        alt("glTexGeni", st.tuples(coord, enums("GL_TEXTURE_GEN_MODE"), _gen_mode),
            st.tuples(coord, st.sampled_from(_not_gen), st.integers(0, 2))),
        alt("glTexGenf", st.tuples(coord, enums("GL_TEXTURE_GEN_MODE"), _gen_mode.map(float))),
        alt("glTexGend", st.tuples(coord, enums("GL_TEXTURE_GEN_MODE", "GL_EYE_PLANE"), _gen_mode.map(float))),
        alt("glTexGenfv", st.tuples(coord, enums("GL_OBJECT_PLANE", "GL_EYE_PLANE"), _gen_plane),
            st.tuples(coord, enums("GL_TEXTURE_GEN_MODE"), _gen_mode.map(lambda x: (float(x),)))),
        alt("glTexGendv", st.tuples(coord, enums("GL_OBJECT_PLANE", "GL_EYE_PLANE"), _gen_plane)),
        alt("glTexGeniv", st.tuples(coord, enums("GL_OBJECT_PLANE", "GL_EYE_PLANE"), vec(4, st.integers(-2, 2))),
            st.tuples(coord, enums("GL_TEXTURE_GEN_MODE"), _gen_mode.map(lambda x: (int(x),)))),
    ),
    touches="TEXTURE_ENV_MODE/COLOR; per coordinate TEXTURE_GEN_MODE, OBJECT_PLANE, EYE_PLANE (eye space)",
    queries=lambda: (
        [query(g, E("GL_TEXTURE_ENV"), E(p)) for p in ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR")
         for g in ("glGetTexEnvfv", "glGetTexEnviv")]
        + [query(g, E(c), E(p)) for c in _COORDS for p in ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE")
           for g in ("glGetTexGenfv", "glGetTexGeniv", "glGetTexGendv")]
    ),
)

# -- client arrays ---------------------------------------------------------------------------------
_ARRAY_DTYPES = {"GL_BYTE": "int8", "GL_UNSIGNED_BYTE": "uint8", "GL_SHORT": "int16", "GL_UNSIGNED_SHORT": "uint16",
                 "GL_INT": "int32", "GL_UNSIGNED_INT": "uint32", "GL_FLOAT": "float32", "GL_DOUBLE": "float64"}
_ARRAY_BYTES = ARRAY_VERTICES * 64  # the largest stride below times the vertices
_stride = arg(st.sampled_from([0, 0, 0, 8, 12, 16, 24, 32]), boundary=(2, 6, 64), invalid=(-1,))
ARRAYS = ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_TEXTURE_COORD_ARRAY")


def _pointer(sizes: st.SearchStrategy | None, types: tuple[str, ...], lo: float, hi: float):
    @st.composite
    def form(draw):
        type_name = draw(arg(st.sampled_from(list(types)),
                             invalid=tuple(t for t in ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_INT", "GL_DOUBLE")
                                           if t not in types) + ("GL_TEXTURE_2D",)))
        dtype = _ARRAY_DTYPES.get(type_name, "uint8")
        kind = np.dtype(dtype)
        low, high = (lo, hi) if kind.kind == "f" else ((0.0, 1.0) if lo == 0.0 and hi == 1.0 else (lo, hi))
        pointer = Data(dtype, (_ARRAY_BYTES // kind.itemsize,), draw(st.integers(0, 2**16)), low, high)
        head = (draw(sizes),) if sizes is not None else ()
        return (*head, E(type_name), draw(_stride), pointer)

    return form()


@st.composite
def _draw_range(draw):
    # no negative first: GL 2.1 does not make it an error and Mesa reads before the array
    first = draw(st.integers(0, ARRAY_VERTICES - 1))
    count = draw(arg(st.integers(0, ARRAY_VERTICES - max(first, 0)), invalid=(-1,)))
    return draw(primitive), first, count


@st.composite
def _draw_elements(draw):
    type_name = draw(arg(st.sampled_from(["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"]),
                         invalid=("GL_INT", "GL_FLOAT")))
    dtype = _ARRAY_DTYPES[type_name]
    indices = Data(dtype, (ARRAY_VERTICES + 1,), draw(st.integers(0, 2**16)), 0, ARRAY_VERTICES - 1)
    count = draw(arg(st.integers(0, ARRAY_VERTICES + 1), invalid=(-1,)))
    return draw(primitive), count, E(type_name), indices


CLIENT_ARRAYS = Family(
    "client arrays",
    (
        Command("glVertexPointer", _pointer(arg(st.sampled_from([2, 3, 4]), invalid=(1, 5)),
                                            ("GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"), -1.5, 1.5), mesa="pointer"),
        Command("glNormalPointer", _pointer(None, ("GL_BYTE", "GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"), -1.0, 1.0),
                mesa="pointer"),
        Command("glColorPointer", _pointer(arg(st.sampled_from([3, 4]), invalid=(2, 5)), tuple(_ARRAY_DTYPES), 0.0, 1.0),
                mesa="pointer"),
        Command("glTexCoordPointer", _pointer(arg(st.sampled_from([1, 2, 3, 4]), invalid=(0, 5)),
                                              ("GL_SHORT", "GL_INT", "GL_FLOAT", "GL_DOUBLE"), -2.0, 2.0), mesa="pointer"),
        cmd("glEnableClientState", enum_arg(*ARRAYS)),
        cmd("glDisableClientState", enum_arg(*ARRAYS)),
        Command("glDrawArrays", _draw_range()),
        Command("glDrawElements", _draw_elements(), mesa="pointer"),
    ),
    touches="VERTEX/NORMAL/COLOR/TEXTURE_COORD_ARRAY enables, the framebuffer",
)

#: every sequence starts with these: all four client arrays point at real data, so
#: that enabling one and drawing never makes Mesa read address 0 (GL's initial pointer)
ARRAY_PROLOGUE = (
    Call("glVertexPointer", (4, E("GL_FLOAT"), 0, Data("float32", (ARRAY_VERTICES * 4,), 1, -1.5, 1.5)), mesa="pointer"),
    Call("glNormalPointer", (E("GL_FLOAT"), 0, Data("float32", (ARRAY_VERTICES * 3,), 2, -1.0, 1.0)), mesa="pointer"),
    Call("glColorPointer", (4, E("GL_FLOAT"), 0, Data("float32", (ARRAY_VERTICES * 4,), 3)), mesa="pointer"),
    Call("glTexCoordPointer", (4, E("GL_FLOAT"), 0, Data("float32", (ARRAY_VERTICES * 4,), 4, -2.0, 2.0)), mesa="pointer"),
)

# -- display lists and the attribute stack ---------------------------------------------------------
list_name = arg(st.integers(1, 6), boundary=(0,))
DISPLAY_LISTS = Family(
    "display lists",
    (
        cmd("glGenLists", arg(st.integers(0, 3), invalid=(-1,)), mesa="gen"),
        cmd("glDeleteLists", list_name, arg(st.integers(0, 3), invalid=(-1,))),
        cmd("glIsList", arg(st.integers(0, 7))),
        cmd("glCallList", arg(st.integers(0, 7)), in_begin=True),
        cmd("glCallLists", arg(st.integers(0, 4), invalid=(-1,)),
            arg(st.sampled_from([E("GL_UNSIGNED_BYTE"), E("GL_BYTE"), E("GL_UNSIGNED_SHORT"), E("GL_SHORT"),
                                 E("GL_UNSIGNED_INT"), E("GL_INT"), E("GL_FLOAT"), E("GL_2_BYTES"), E("GL_3_BYTES"),
                                 E("GL_4_BYTES")]), invalid=(E("GL_DOUBLE"), E("GL_TEXTURE_2D"))),
            vec(4, st.integers(0, 7)), mesa="call_lists", glfixed="call_lists", in_begin=True),
        cmd("glListBase", arg(st.integers(0, 3), boundary=(-1,))),
        # glNewList/glEndList come in blocks (see fuzz.sequences); alone they test the errors
        cmd("glEndList"),
    ),
    touches="the lists (glIsList), LIST_BASE",
    queries=lambda: [query("glIsList", n) for n in range(8)],
)

_ATTRIB_BITS = ("GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_LIGHTING_BIT",
                "GL_DEPTH_BUFFER_BIT", "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_ENABLE_BIT", "GL_COLOR_BUFFER_BIT",
                "GL_FOG_BIT", "GL_HINT_BIT", "GL_TEXTURE_BIT", "GL_LIST_BIT", "GL_PIXEL_MODE_BIT")
_attrib_mask = pick(
    enums(*_ATTRIB_BITS),
    st.lists(enums(*_ATTRIB_BITS), min_size=2, max_size=4).map(
        lambda bits: Enum(int(np.bitwise_or.reduce([int(b) for b in bits])), " | ".join(b.name for b in bits))),
    st.just(E("GL_ALL_ATTRIB_BITS")), st.just(0),
)
ATTRIBUTES = Family(
    "attribute stack",
    (cmd("glPushAttrib", _attrib_mask), cmd("glPopAttrib")),
    touches="ATTRIB_STACK_DEPTH, and every group it saves",
)

# -- queries and the rest, as commands --------------------------------------------------------------


def _pname_strategy():
    from fuzz.queries import glget_pnames

    names = glget_pnames()
    return arg(st.sampled_from([E(n) for n in names]), invalid=wrong_enums(E(n) for n in names))


_READ = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_ALPHA", "GL_LUMINANCE", "GL_DEPTH_COMPONENT")
QUERIES = Family(
    "queries and errors",
    (
        Command("glGetFloatv", st.deferred(_pname_strategy).map(lambda p: (p,)), mesa="get"),
        Command("glGetIntegerv", st.deferred(_pname_strategy).map(lambda p: (p,)), mesa="get"),
        Command("glGetBooleanv", st.deferred(_pname_strategy).map(lambda p: (p,)), mesa="get"),
        Command("glGetDoublev", st.deferred(_pname_strategy).map(lambda p: (p,)), mesa="get"),
        cmd("glGetLightfv", light, enum_arg(*LIGHT_PNAMES), mesa="get"),
        cmd("glGetLightiv", light, enum_arg(*LIGHT_PNAMES), mesa="get"),
        cmd("glGetMaterialfv", enum_arg("GL_FRONT", "GL_BACK"),
            enum_arg("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS", "GL_COLOR_INDEXES"), mesa="get"),
        cmd("glGetTexParameteriv", target, enum_arg(*TEX_PNAMES), mesa="get"),
        cmd("glGetTexLevelParameteriv", target, _level, enum_arg(*_LEVEL_PNAMES), mesa="get"),
        cmd("glGetTexEnviv", _env_target, enum_arg("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR"), mesa="get"),
        cmd("glGetTexGenfv", coord, enum_arg("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE"), mesa="get"),
        cmd("glGetError", in_begin=True),
        cmd("glGetString", enum_arg("GL_VENDOR", "GL_RENDERER", "GL_VERSION", "GL_EXTENSIONS")),
        cmd("glFlush"), cmd("glFinish"),
        cmd("glReadPixels", arg(st.integers(-2, 20)), arg(st.integers(-2, 20)),
            arg(st.integers(0, 4), invalid=(-1,)), arg(st.integers(0, 4), invalid=(-1,)), enum_arg(*_READ),
            enum_arg("GL_UNSIGNED_BYTE", "GL_FLOAT"), mesa="read_pixels", glfixed="read_pixels"),
    ),
    touches="nothing: they read state, the framebuffer and the error flag",
)

#: the table
from fuzz.families_fragment import FRAGMENT_OPS, GEOMETRY  # noqa: E402 - they use the helpers above
from fuzz.families_units import RASTER_POSITION, UNITS_FAMILY  # noqa: E402

FAMILIES: tuple[Family, ...] = (
    CURRENT, VERTICES, LIGHT, LIGHT_MODEL, MATERIAL, ENABLES, RASTER, FOG, PIXEL_STORE, MATRICES, TEXTURES,
    TEXTURE_PARAMETERS, TEXTURE_ENVIRONMENT, CLIENT_ARRAYS, DISPLAY_LISTS, ATTRIBUTES, QUERIES,
    FRAGMENT_OPS, GEOMETRY, UNITS_FAMILY, RASTER_POSITION,
)

#: results compared for errors only: glGetString's text is the implementation's own, and
#: PyOpenGL's gl*Pointer/glDrawElements hand back the array they were given (GL returns nothing)
RESULT_NOT_COMPARED = frozenset({"glGetString", "glVertexPointer", "glNormalPointer", "glColorPointer",
                                 "glTexCoordPointer", "glDrawElements"})
