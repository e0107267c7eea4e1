"""Table entries for the per-fragment operations and the geometry state main gained after the
first table: colour mask, scissor, stencil, logic op, depth range, sample coverage, the
accumulation clear value, polygon offset, line and polygon stipples, clip planes, edge flags.

Their glGet pnames are read back by the state dump anyway (:mod:`fuzz.queries`); the
entries here add the commands, and the queries that take more than a pname
(glGetClipPlane, glGetPolygonStipple).  The probe drawn after the dump (fuzz.runner)
shows what they do to the picture.  glAccum itself is not drawn: Mesa's side renders
into a framebuffer object, which has no accumulation buffer (tests/test_accum.py
compares glAccum with Mesa in a GLX window).
"""

from __future__ import annotations

from hypothesis import strategies as st

from fuzz.families import boolean, cmd, face, finite_or_not
from fuzz.model import Call, Data, Family
from fuzz.values import E, arg, enum_arg, real, unit
from glfixed import constants as C

_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS")
_STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP", "GL_DECR_WRAP")
_LOGIC_OPS = ("GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP", "GL_XOR", "GL_OR",
              "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE", "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND",
              "GL_SET")
_stencil_value = arg(st.integers(0, 255), boundary=(0, 255, 256, 0xFFFFFFFF), invalid=())
_ref = arg(st.integers(0, 255), boundary=(-1, 256, 1000))
_op = enum_arg(*_STENCIL_OPS)
_box = (arg(st.integers(-4, 28), boundary=(0,)), arg(st.integers(-4, 20), boundary=(0,)),
        arg(st.integers(0, 32), boundary=(0, 20000), invalid=(-1,)),
        arg(st.integers(0, 24), boundary=(0, 20000), invalid=(-1,)))

FRAGMENT_OPS = Family(
    "per-fragment operations",
    (
        cmd("glColorMask", boolean(), boolean(), boolean(), boolean()),
        cmd("glScissor", *_box),
        cmd("glStencilFunc", enum_arg(*_FUNCS), _ref, _stencil_value),
        cmd("glStencilFuncSeparate", face, enum_arg(*_FUNCS), _ref, _stencil_value),
        cmd("glStencilOp", _op, _op, _op),
        cmd("glStencilOpSeparate", face, _op, _op, _op),
        cmd("glStencilMask", _stencil_value),
        cmd("glStencilMaskSeparate", face, _stencil_value),
        cmd("glClearStencil", arg(st.integers(0, 255), boundary=(256, -1))),
        cmd("glLogicOp", enum_arg(*_LOGIC_OPS)),
        cmd("glDepthRange", *[finite_or_not(arg(real(0.0, 1.0), boundary=(0.0, 1.0, -0.5, 2.0)))] * 2),
        cmd("glSampleCoverage", finite_or_not(arg(real(0.0, 1.0), boundary=(-1.0, 2.0))), boolean()),
        cmd("glClearAccum", *[finite_or_not(arg(real(-1.0, 1.0), boundary=(-2.0, 2.0)))] * 4),
    ),
    touches="COLOR_WRITEMASK, SCISSOR_BOX, STENCIL_* (front and back), STENCIL_CLEAR_VALUE, LOGIC_OP_MODE, "
            "DEPTH_RANGE, SAMPLE_COVERAGE_VALUE/INVERT, ACCUM_CLEAR_VALUE; the picture through the probe",
)

#: bytes a stipple argument holds: 32 rows of 32 bits under any unpack state the table sets (GL reads
#: past a shorter one where glfixed records GL_INVALID_OPERATION, README "Texturing")
STIPPLE_BYTES = 1024

#: clip planes GL 2.1 guarantees (Mesa has 8); GL_CLIP_PLANE0 + 8 is past GL_MAX_CLIP_PLANES
PLANES = [f"GL_CLIP_PLANE{i}" for i in range(6)]
_plane = enum_arg(*PLANES, extra_invalid=[C.GL_CLIP_PLANE0 + 8])
_equation = st.tuples(*[finite_or_not(arg(real(-2.0, 2.0), boundary=(0.0, 1.0, -1.0)))] * 4)

GEOMETRY = Family(
    "polygon offset, stipples, clip planes, edge flags",
    (
        cmd("glPolygonOffset", *[finite_or_not(arg(real(-4.0, 4.0), boundary=(0.0, 1.0)))] * 2),
        cmd("glLineStipple", arg(st.integers(1, 4), boundary=(0, 256, 257, -1)),
            arg(st.integers(0, 0xFFFF), boundary=(0, 0xFFFF, 0xAAAA, 0x10000))),
        cmd("glPolygonStipple", st.integers(0, 2**16).map(lambda seed: Data("uint8", (STIPPLE_BYTES,), seed, 0.0, 255.0))),
        cmd("glClipPlane", _plane, _equation),
        cmd("glEdgeFlag", boolean(), in_begin=True),
    ),
    touches="POLYGON_OFFSET_FACTOR/UNITS, LINE_STIPPLE_PATTERN/REPEAT, the polygon stipple, the clip planes "
            "(in eye space), EDGE_FLAG",
    queries=lambda: [Call("glGetClipPlane", (E(p),), mesa="clip_plane", glfixed="clip_plane") for p in PLANES]
    + [Call("glGetPolygonStipple", (), mesa="polygon_stipple", glfixed="polygon_stipple")],
)
