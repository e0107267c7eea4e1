"""Table entries for texture units and combiners (GL 1.3 multitexture, GL_COMBINE) and for the
raster position and bitmaps, which main gained after the first table.

The environment queries read the active unit (the sequence's glActiveTexture decides
which); the raster position's pnames (GL_CURRENT_RASTER_*) are in the state dump.
"""

from __future__ import annotations

from hypothesis import strategies as st

from fuzz.families import alt, cmd, finite_or_not, query
from fuzz.model import Data, Family
from fuzz.values import E, arg, enum_arg, enums, real
from glfixed import constants as C

UNITS = [f"GL_TEXTURE{i}" for i in range(8)]
_unit = enum_arg(*UNITS, extra_invalid=[C.GL_TEXTURE0 + 8])
_coord = finite_or_not(arg(real(-2.0, 2.0), boundary=(0.0, 1.0)))

_COMBINE_RGB = ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE", "GL_SUBTRACT",
                "GL_DOT3_RGB", "GL_DOT3_RGBA")
_COMBINE_ALPHA = ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE", "GL_SUBTRACT")
_SOURCES = ("GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS", "GL_TEXTURE0", "GL_TEXTURE1")
_SOURCE_PNAMES = tuple(f"GL_SOURCE{i}_{c}" for i in range(3) for c in ("RGB", "ALPHA"))
_OPERAND_RGB = tuple(f"GL_OPERAND{i}_RGB" for i in range(3))
_OPERAND_ALPHA = tuple(f"GL_OPERAND{i}_ALPHA" for i in range(3))
COMBINER_PNAMES = ("GL_COMBINE_RGB", "GL_COMBINE_ALPHA", *_SOURCE_PNAMES, *_OPERAND_RGB, *_OPERAND_ALPHA,
                   "GL_RGB_SCALE", "GL_ALPHA_SCALE")
_env = enums("GL_TEXTURE_ENV")
_scale = arg(st.sampled_from([1.0, 2.0, 4.0]), invalid=(3.0, 0.0, -1.0))

UNITS_FAMILY = Family(
    "texture units and combiners",
    (
        cmd("glActiveTexture", _unit),
        cmd("glClientActiveTexture", _unit),
        cmd("glMultiTexCoord2f", _unit, _coord, _coord, in_begin=True),
        cmd("glMultiTexCoord4f", _unit, _coord, _coord, _coord, arg(real(0.5, 2.0), boundary=(1.0,)), in_begin=True),
        cmd("glMultiTexCoord2fv", _unit, st.tuples(_coord, _coord), in_begin=True),
        alt("glTexEnvi",
            st.tuples(_env, enums("GL_TEXTURE_ENV_MODE"), enums("GL_COMBINE")),
            st.tuples(_env, enums("GL_COMBINE_RGB"), enum_arg(*_COMBINE_RGB)),
            st.tuples(_env, enums("GL_COMBINE_ALPHA"), enum_arg(*_COMBINE_ALPHA)),
            st.tuples(_env, enums(*_SOURCE_PNAMES), enum_arg(*_SOURCES)),
            st.tuples(_env, enums(*_OPERAND_RGB),
                      enum_arg("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")),
            st.tuples(_env, enums(*_OPERAND_ALPHA), enum_arg("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"))),
        alt("glTexEnvf", st.tuples(_env, enums("GL_RGB_SCALE", "GL_ALPHA_SCALE"), _scale)),
    ),
    touches="ACTIVE_TEXTURE, CLIENT_ACTIVE_TEXTURE, each unit's CURRENT_TEXTURE_COORDS and environment "
            "(COMBINE_RGB/ALPHA, SOURCEn, OPERANDn, RGB/ALPHA_SCALE)",
    queries=lambda: [query(g, E("GL_TEXTURE_ENV"), E(p)) for p in COMBINER_PNAMES
                     for g in ("glGetTexEnviv", "glGetTexEnvfv")],
)

_position = finite_or_not(arg(real(-1.5, 1.5), boundary=(0.0, 1.0, -1.0)))
_window = arg(real(-4.0, 36.0), boundary=(0.0, 0.5))
#: bytes a bitmap argument holds: 8x8 bits under any unpack state the table sets
BITMAP_BYTES = 256

RASTER_POSITION = Family(
    "raster position and bitmaps",
    (
        cmd("glRasterPos2f", _position, _position),
        cmd("glRasterPos3f", _position, _position, _position),
        cmd("glRasterPos4f", _position, _position, _position, arg(real(0.5, 2.0), boundary=(1.0, 0.0, -1.0))),
        cmd("glWindowPos2f", _window, _window),
        cmd("glWindowPos3f", _window, _window, arg(real(0.0, 1.0), boundary=(0.0, 1.0, -1.0, 2.0))),
        cmd("glBitmap", arg(st.integers(0, 8), invalid=(-1,)), arg(st.integers(0, 8), invalid=(-1,)),
            arg(real(-2.0, 8.0), boundary=(0.0,)), arg(real(-2.0, 8.0), boundary=(0.0,)),
            arg(real(-4.0, 8.0), boundary=(0.0,)), arg(real(-4.0, 8.0), boundary=(0.0,)),
            st.integers(0, 2**16).map(lambda seed: Data("uint8", (BITMAP_BYTES,), seed, 0.0, 255.0))),
        cmd("glPixelZoom", arg(real(-2.0, 3.0), boundary=(1.0, 0.0)), arg(real(-2.0, 3.0), boundary=(1.0, 0.0))),
    ),
    touches="CURRENT_RASTER_POSITION/DISTANCE/COLOR/SECONDARY_COLOR/TEXTURE_COORDS, "
            "CURRENT_RASTER_POSITION_VALID, ZOOM_X/Y; bitmaps in the picture",
)
