"""The only exemptions: where glfixed deliberately differs from Mesa, and says so.

A rule is consulted only after a mismatch is found; if it explains the mismatch,
the fuzzer names the rule and stops comparing that sequence (what follows would
inherit the difference).  Each rule points at the place the difference is
documented.  Nothing else is ever exempt.

There are no temporary rules: the ones that stood for fixes on other branches
(three-value colours, colour-material fidelity, per-face polygon modes, the scissor
and stencil tests, polygon offset and stipples) were deleted when those branches
merged, and the fuzzer now checks the fixes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields, is_dataclass

import numpy as np

from glfixed import constants as C


@dataclass(frozen=True)
class Rule:
    name: str
    #: where the difference is documented
    where: str
    applies: Callable[..., bool]

    def __str__(self) -> str:
        return f"{self.name} ({self.where})"


# -- what the rules look at -------------------------------------------------------------------------
def _non_finite(value) -> bool:
    if isinstance(value, (float, int)) and not isinstance(value, bool):
        return not math.isfinite(value)
    if isinstance(value, np.ndarray):
        return value.dtype.kind == "f" and not np.isfinite(value).all()
    if isinstance(value, (tuple, list)):
        return any(_non_finite(v) for v in value)
    if is_dataclass(value):
        return any(_non_finite(getattr(value, f.name)) for f in fields(value))
    return False


def _succeeded(step) -> bool:
    return step.mesa is not None and not step.mesa.error


def _steps_named(evidence, *names: str):
    return [s for s in evidence.steps if s.call.name in names and _succeeded(s)]


def _draw_states(evidence):
    return [d.state for d in evidence.draws]


# -- GL leaves it unspecified ---------------------------------------------------------------------------
_FLOAT_TWIN = {"glGetIntegerv": "glGetFloatv", "glGetBooleanv": "glGetFloatv", "glGetDoublev": "glGetFloatv",
               "glGetLightiv": "glGetLightfv", "glGetTexGeniv": "glGetTexGenfv", "glGetTexGendv": "glGetTexGenfv",
               "glGetTexEnviv": "glGetTexEnvfv", "glGetTexParameteriv": "glGetTexParameterfv"}


def _unspecified_non_finite(mismatch, evidence) -> bool:
    """GL 2.1 section 2.1.1: a value that is not a floating-point number gives unspecified results.

    A query is exempt when what it reads is not finite (on either side, or in the
    float query of the same state); a picture when something drawn was not.
    """
    if mismatch.kind in ("state", "result"):
        if _non_finite(mismatch.glfixed) or _non_finite(mismatch.mesa):
            return True
        if _raster_state(mismatch.call) and any(
                s.call.name.startswith(("glRasterPos", "glWindowPos")) and _non_finite(s.call.args)
                for s in evidence.steps):
            return True  # what a non-finite raster position leaves (its validity too) is unspecified
        twin = _FLOAT_TWIN.get(mismatch.call.name)
        return twin is not None and any(
            _non_finite(s.glfixed.result) or _non_finite(s.mesa.result)
            for s in evidence.steps if s.call.name == twin and s.call.args == mismatch.call.args)
    if mismatch.kind == "image":
        return any(_non_finite(c) for c in evidence.commands)
    return False


_RASTER_STATE = {C.GL_CURRENT_RASTER_POSITION, C.GL_CURRENT_RASTER_POSITION_VALID, C.GL_CURRENT_RASTER_DISTANCE,
                 C.GL_CURRENT_RASTER_COLOR, C.GL_CURRENT_RASTER_SECONDARY_COLOR, C.GL_CURRENT_RASTER_TEXTURE_COORDS}


def _raster_state(call) -> bool:
    return (call is not None and call.name.startswith("glGet") and bool(call.args) and isinstance(call.args[0], int)
            and int(call.args[0]) in _RASTER_STATE)


def _rounding_edges(mismatch, evidence) -> bool:
    """A boolean or integer query of computed state (a matrix, an eye-space position) where the differing
    values sit within single-precision rounding of 0 (booleans) or of a half (integers): glfixed computes
    in double precision, Mesa in single; GL 2.1 2.1.1 allows either."""
    call = mismatch.call
    if mismatch.kind not in ("state", "result") or call is None or call.name not in _FLOAT_TWIN:
        return False
    twin = [s for s in evidence.steps if s.call.name == _FLOAT_TWIN[call.name] and s.call.args == call.args
            and s.glfixed.result is not None]
    if not twin:
        return False
    f = np.asarray(twin[-1].glfixed.result, dtype=np.float64).reshape(-1)
    g = np.asarray(mismatch.glfixed, dtype=np.float64).reshape(-1)
    m = np.asarray(mismatch.mesa, dtype=np.float64).reshape(-1)[: g.size]
    if f.shape != g.shape or not f.size:
        return False
    slack = 1e-6 * max(1.0, float(np.max(np.abs(f))))
    edge = np.abs(f) if call.name.endswith("Booleanv") else np.abs(np.abs(f) % 1.0 - 0.5)
    differing = g != m
    return bool(differing.any()) and bool(np.all(edge[differing] <= slack))


def _vertex_outside_begin(mismatch, evidence) -> bool:
    """The glVertex page: "Invoking glVertex outside of a glBegin/glEnd pair results in undefined behavior"
    (glfixed ignores it; after one, Mesa's current texture coordinates kept a stale component, measured)."""
    if mismatch.kind in ("state", "result"):
        call = mismatch.call
        tracked = call is not None and call.name.startswith("glGetMaterial") and any(
            s.call.args and s.call.args[0] == C.GL_COLOR_MATERIAL for s in _steps_named(evidence, "glEnable"))
        if not tracked and not (call is not None and call.name.startswith("glGet") and call.args
                                and isinstance(call.args[0], int) and int(call.args[0]) in _CURRENT):
            return False  # the current attributes, and the material GL_COLOR_MATERIAL copies them into
    elif mismatch.kind != "image":
        return False
    return any(s.call.name.startswith("glVertex") and "Pointer" not in s.call.name and s.ask  # ask: outside glBegin
               for s in evidence.steps)


VERTEX_OUTSIDE_BEGIN = Rule(
    "glVertex outside glBegin/glEnd: undefined behaviour", "the glVertex reference page", _vertex_outside_begin)
ROUNDING_EDGES = Rule(
    "a boolean or integer of computed state within single-precision rounding of 0 or of a half "
    "(glfixed computes in double precision)", "GL 2.1 section 2.1.1", _rounding_edges)
NON_FINITE = Rule(
    "non-finite input: GL leaves the results unspecified", "GL 2.1 section 2.1.1", _unspecified_non_finite)


def _line_endpoints(draws) -> np.ndarray:
    """Window coordinates (x, y) of every line segment's ends glfixed drew (unclipped ends only)."""
    from glfixed.frame import LINES

    ends = []
    for d in draws:
        if d.vertices_per_primitive != LINES or not len(d.indices):
            continue
        clip = (np.asarray(d.projection) @ np.asarray(d.modelview) @ np.asarray(d.position, np.float64).T).T
        w = clip[:, 3:4]
        with np.errstate(all="ignore"):
            ndc = clip[:, :2] / w
        x, y, width, height = d.state.viewport
        window = np.column_stack([x + (ndc[:, 0] + 1) * width / 2, y + (ndc[:, 1] + 1) * height / 2])
        ends.append(window[np.asarray(d.indices, dtype=np.int64)])
    return np.concatenate(ends) if ends else np.zeros((0, 2))


def _at_line_ends(mismatch, evidence) -> bool:
    """GL 2.1 3.5.1 lets a line rasterizer part from the diamond-exit rule by one fragment per segment
    (its ends): an image mismatch is explained when every differing pixel is at a segment's end."""
    if mismatch.kind != "image":
        return False
    ends = _line_endpoints(evidence.draws)
    if not len(ends):
        return False
    diff = np.abs(np.asarray(mismatch.glfixed, np.int16) - np.asarray(mismatch.mesa, np.int16)).max(axis=2) > 1
    rows, cols = np.nonzero(diff)
    centres = np.column_stack([cols + 0.5, rows + 0.5])
    near = np.abs(centres[:, None, :] - ends[None, :, :]).max(axis=2) <= 1.0
    return bool(near.any(axis=1).all()) and len(rows) <= len(ends) // 2  # one per segment


_POLYGONS = {C.GL_QUADS, C.GL_QUAD_STRIP, C.GL_POLYGON}


def _polygons(mismatch, evidence) -> bool:
    """A quad or polygon was drawn: GL 2.1 3.5.1 asks of a polygon with more than three vertices only that
    each fragment take some convex combination of the vertices' values (how it is split is the
    implementation's), and a non-convex one is undefined; Mesa splits quads along b-d in a draw that
    clips (SEMANTICS.md section 3)."""
    return mismatch.kind == "image" and any(
        s.call.args and int(s.call.args[0]) in _POLYGONS
        for s in _steps_named(evidence, "glBegin", "glDrawArrays", "glDrawElements"))


POLYGON_SPLIT = Rule(
    "polygons with more than three vertices: their split into triangles is the implementation's",
    "GL 2.1 section 3.5.1; SEMANTICS.md section 3", _polygons)
LINE_ENDS = Rule(
    "line segments may differ from the diamond-exit rule by one fragment at their ends",
    "GL 2.1 section 3.5.1", _at_line_ends)


# -- documented Mesa quirks (README "Known limits", SEMANTICS.md) ----------------------------------------
def _shininess_zero(mismatch, evidence) -> bool:
    if mismatch.kind != "image":
        return False
    for state in _draw_states(evidence):
        if not state.lighting:
            continue
        materials = [state.front_material] + ([state.back_material] if state.two_side else [])
        if not any(m.shininess == 0 and any(m.specular[:3]) for m in materials):
            continue
        for light in state.lights:
            spot = light.spot_cutoff != 180.0
            attenuated = light.position[3] != 0 and (
                light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation) != (1.0, 0.0, 0.0)
            if light.enabled and any(light.specular[:3]) and (spot or attenuated):
                return True
    return False


def _color_material_back(mismatch, evidence) -> bool:
    return mismatch.kind == "image" and any(
        s.lighting and s.color_material and s.color_material_face == C.GL_BACK for s in _draw_states(evidence))


def _fog_before_clamp(mismatch, evidence) -> bool:
    return mismatch.kind == "image" and any(
        s.fog and s.lighting and s.separate_specular for s in _draw_states(evidence))


_MIPMAP_FILTERS = {C.GL_NEAREST_MIPMAP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST, C.GL_NEAREST_MIPMAP_LINEAR,
                   C.GL_LINEAR_MIPMAP_LINEAR}


def _generated_mipmaps(mismatch, evidence) -> bool:
    if mismatch.kind != "image":
        return False
    generated = _steps_named(evidence, "glGenerateMipmap") or [
        s for s in _steps_named(evidence, "glTexParameteri", "glTexParameterf", "glTexParameteriv", "glTexParameterfv")
        if s.call.args[1] == C.GL_GENERATE_MIPMAP and np.any(np.asarray(s.call.args[2], dtype=float) != 0)]
    return bool(generated) and any(
        s.texture is not None and s.texture.min_filter in _MIPMAP_FILTERS for s in _draw_states(evidence))


SHININESS_ZERO = Rule(
    "Mesa: shininess 0 with a spotlight or an attenuated light uses (n.L)^(n.L)",
    "README Known limits; SEMANTICS.md section 3", _shininess_zero)
COLOR_MATERIAL_BACK = Rule(
    "Mesa 22.3.6: glColorMaterial(GL_BACK) alone does not track into the back material",
    "README Known limits; SEMANTICS.md section 6", _color_material_back)
FOG_BEFORE_CLAMP = Rule(
    "Mesa: fog applied to the colour sum before it is clamped (GL 2.1 3.9 clamps first)",
    "README Known limits; SEMANTICS.md section 6", _fog_before_clamp)
GENERATE_MIPMAP_FILTER = Rule(
    "glGenerateMipmap's filter is implementation-defined (Mesa bilinear, glfixed box)",
    "README Known limits; SEMANTICS.md section 6", _generated_mipmaps)


# -- where glfixed follows the reference pages and Mesa does not (README "Known limits") -----------------
_VECTOR_PNAMES = {C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_EMISSION, C.GL_AMBIENT_AND_DIFFUSE, C.GL_POSITION,
                  C.GL_SPOT_DIRECTION, C.GL_COLOR_INDEXES, C.GL_LIGHT_MODEL_AMBIENT, C.GL_FOG_COLOR,
                  C.GL_TEXTURE_ENV_COLOR, C.GL_OBJECT_PLANE, C.GL_EYE_PLANE}
_SCALAR_FORMS = {"glLightf", "glLighti", "glLightModelf", "glLightModeli", "glMaterialf", "glMateriali", "glFogf",
                 "glFogi", "glTexEnvf", "glTexEnvi", "glTexGenf", "glTexGeni", "glTexGend"}


#: scalar forms Mesa pads only while compiling a display list (its save_TexParameterf stores
#: (x, 0, 0, 0) as glTexParameterfv; outside lists it records GL_INVALID_ENUM as glfixed does)
_LISTED_SCALAR_FORMS = {"glTexParameterf", "glTexParameteri"}


def _scalar_with_vector_pname(call) -> bool:
    return (call.name in _SCALAR_FORMS | _LISTED_SCALAR_FORMS
            and any(int(a) in _VECTOR_PNAMES | {C.GL_TEXTURE_BORDER_COLOR} for a in call.args[:-1]
                    if isinstance(a, int)))


def _scalar_form(mismatch, evidence) -> bool:
    """glLightf(GL_DIFFUSE, x) and the like: the reference pages accept only single-valued pnames in the
    scalar forms (GL_INVALID_ENUM otherwise); Mesa takes (x, 0, 0, 0), or for glMaterial reads past x,
    and so does its display-list compiler for glTexParameterf/i(GL_TEXTURE_BORDER_COLOR).  Explains
    the error of such a call, and of a glCallList(s) of a list holding one."""
    call = mismatch.call
    if not (mismatch.kind == "error" and call is not None and mismatch.glfixed == C.GL_INVALID_ENUM
            and mismatch.mesa == C.GL_NO_ERROR):
        return False
    if call.name in _SCALAR_FORMS:
        return _scalar_with_vector_pname(call)
    compiling, listed = False, False  # a list is being compiled; one holds such a call
    for step in evidence.steps[: mismatch.index]:
        if step.call.name == "glNewList" and step.glfixed.error == 0:
            compiling = True
        elif step.call.name == "glEndList":
            compiling = False
        elif compiling and _scalar_with_vector_pname(step.call):
            listed = True
    if call.name in _LISTED_SCALAR_FORMS:
        return compiling and _scalar_with_vector_pname(call)
    return listed and call.name in ("glCallList", "glCallLists")


_MATRICES = {C.GL_MODELVIEW_MATRIX, C.GL_PROJECTION_MATRIX, C.GL_TEXTURE_MATRIX, C.GL_TRANSPOSE_MODELVIEW_MATRIX,
             C.GL_TRANSPOSE_PROJECTION_MATRIX, C.GL_TRANSPOSE_TEXTURE_MATRIX}
_ROUNDED = {("glGetLightiv", p) for p in (C.GL_POSITION, C.GL_SPOT_DIRECTION, C.GL_SPOT_EXPONENT, C.GL_SPOT_CUTOFF,
                                           C.GL_CONSTANT_ATTENUATION, C.GL_LINEAR_ATTENUATION,
                                           C.GL_QUADRATIC_ATTENUATION)}
_ROUNDED |= {("glGetTexGeniv", p) for p in (C.GL_OBJECT_PLANE, C.GL_EYE_PLANE)}


def _integer_rounding(mismatch, evidence) -> bool:
    """The integer query rounds (GL 2.1 6.1.2, the glGetLight page) where Mesa maps a matrix to the integer
    range or truncates: checked value by value against the float query of the same state."""
    call = mismatch.call
    if mismatch.kind not in ("state", "result") or call is None or not call.args:
        return False
    if call.name == "glGetIntegerv" and int(call.args[0]) in _MATRICES:
        float_query, mesa_int = "glGetFloatv", _mesa_float_to_int
    elif (call.name, int(call.args[-1])) in _ROUNDED:
        float_query, mesa_int = call.name.replace("iv", "fv"), np.trunc
    else:
        return False
    floats = [s for s in evidence.steps if s.call.name == float_query and s.call.args == call.args and not s.glfixed.error]
    if not floats or floats[-1].glfixed.result is None:
        return False
    f = np.asarray(floats[-1].glfixed.result, dtype=np.float64).reshape(-1)
    g = np.asarray(mismatch.glfixed, dtype=np.float64).reshape(-1)
    m = np.asarray(mismatch.mesa, dtype=np.float64).reshape(-1)[: g.size]
    spec = np.clip(np.sign(f) * np.floor(np.abs(f) + 0.5), -(2**31), 2**31 - 1)  # saturating (GL 2.1 6.1.2)
    # Mesa's own floats may differ from glfixed's in the last bits: a few units of the mapped range
    return g.shape == f.shape and np.array_equal(g, spec) and np.allclose(m, mesa_int(f), rtol=0, atol=4096)


def _mesa_float_to_int(f: np.ndarray) -> np.ndarray:
    scaled = np.trunc(f.astype(np.float32).astype(np.float64) * (2**31 - 1))
    return np.where((scaled > 2**31 - 1) | (scaled < -(2**31)), -(2**31), scaled)


def _empty_level_format(mismatch, evidence) -> bool:
    """GL 2.1 (table 6.20) gives an empty level GL_TEXTURE_INTERNAL_FORMAT 1; Mesa answers GL_RGBA, GL 3.0's value."""
    call = mismatch.call
    return (mismatch.kind in ("state", "result") and call is not None
            and call.name.startswith("glGetTexLevelParameter") and int(call.args[-1]) == C.GL_TEXTURE_INTERNAL_FORMAT
            and float(np.asarray(mismatch.glfixed).reshape(-1)[0]) == 1.0
            and float(np.asarray(mismatch.mesa).reshape(-1)[0]) == C.GL_RGBA)


EMPTY_LEVEL_INTERNAL_FORMAT = Rule(
    "an empty texture level's GL_TEXTURE_INTERNAL_FORMAT is 1 (GL 2.1 table 6.20); Mesa answers GL_RGBA (GL 3.0)",
    "README Known limits; GL 2.1 table 6.20", _empty_level_format)
def _booleans(mismatch, evidence) -> bool:
    """A GLboolean given as 2 (glDepthMask(2)): GL reads booleans back as 1 (GL 2.1 6.1.2); Mesa keeps the byte,
    and for glEdgeFlag keeps it as a float that reads back as false (measured: glEdgeFlag(2), glGet* -> 0),
    which also decides whether Mesa draws the edges in GL_LINE/GL_POINT polygon mode."""
    odd_edge_flag = any(a not in (0, 1) for s in evidence.steps if s.call.name == "glEdgeFlag" for a in s.call.args)
    if odd_edge_flag and mismatch.kind == "image":
        return any(int(s.call.args[1]) != C.GL_FILL for s in _steps_named(evidence, "glPolygonMode"))
    if (odd_edge_flag and mismatch.kind in ("state", "result") and mismatch.call is not None and mismatch.call.args
            and isinstance(mismatch.call.args[0], int) and int(mismatch.call.args[0]) == C.GL_EDGE_FLAG):
        return True
    if mismatch.kind not in ("state", "result"):
        return False
    g = np.asarray(mismatch.glfixed, dtype=np.float64).reshape(-1)
    m = np.asarray(mismatch.mesa, dtype=np.float64).reshape(-1)
    return (g.shape == m.shape and bool(np.all(np.isin(g, (0.0, 1.0)))) and bool(np.all((g != 0) == (m != 0)))
            and any(a not in (0, 1) for s in evidence.steps if s.call.name in _BOOLEAN_COMMANDS for a in s.call.args))


_BOOLEAN_COMMANDS = {"glDepthMask", "glColorMask", "glEdgeFlag"}
BOOLEANS_READ_AS_ONE = Rule(
    "a GLboolean other than 0 or 1 reads back as 1 (GL 2.1 section 6.1.2); Mesa keeps the byte it was given "
    "(an edge flag of 2 reads back, and draws, as false)",
    "README Known limits; GL 2.1 section 6.1.2", _booleans)
def _material_in_begin(mismatch, evidence) -> bool:
    if mismatch.kind != "image":
        return False
    inside = False
    for step in evidence.steps:
        if step.call.name == "glBegin":
            inside = True
        elif step.call.name == "glEnd":
            inside = False
        elif inside and step.call.name.startswith("glMaterial"):
            return True
    return False


def _emulated_wrap(mismatch, evidence) -> bool:
    if mismatch.kind != "image":
        return False
    emulated = {C.GL_MIRRORED_REPEAT, C.GL_CLAMP}
    if not any(s.texture is not None and {s.texture.wrap_s, s.texture.wrap_t} & emulated
               for s in _draw_states(evidence)):
        return False
    diff = np.abs(np.asarray(mismatch.glfixed, np.int16) - np.asarray(mismatch.mesa, np.int16))
    return int(diff.max()) <= 3


EMULATED_WRAP = Rule(
    "GL_MIRRORED_REPEAT and GL_CLAMP are folded in the shader; where a pixel quad straddles a fold the lookup "
    "takes explicit gradients, which llvmpipe filters up to 3 LSB apart from its own wrap", "README Known limits",
    _emulated_wrap)
MATERIAL_IN_BEGIN = Rule(
    "glMaterial between glBegin and glEnd applies to the whole primitive (a glfixed limit; "
    "tests/test_state_conformance.py xfails it)", "README Known limits", _material_in_begin)
SCALAR_FORM_VECTOR_PNAME = Rule(
    "scalar forms (glLightf, glFogi, glTexEnvf ...) reject vector pnames; Mesa pads the value with zeros "
    "(and its list compiler does so for glTexParameterf/i)",
    "README Known limits; the glLight, glLightModel, glMaterial, glFog, glTexEnv, glTexGen pages", _scalar_form)
def _listed_integer_border(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): glTexParameteriv(GL_TEXTURE_BORDER_COLOR) compiled into a display list
    does not map the integers to [0, 1] (GL 2.1 table 2.9, as Mesa does in immediate mode): 1, 2 or
    1000 become a border colour of 1.0.  Explains the border colour's queries, and pictures."""
    compiling = listed = False
    for step in evidence.steps:
        if step.call.name == "glNewList" and step.glfixed.error == 0:
            compiling = True
        elif step.call.name == "glEndList":
            compiling = False
        elif (compiling and step.call.name == "glTexParameteriv" and len(step.call.args) == 3
              and int(step.call.args[1]) == C.GL_TEXTURE_BORDER_COLOR):
            listed = True
    if not listed:
        return False
    if mismatch.kind == "image":
        return True
    call = mismatch.call
    return (mismatch.kind in ("state", "result") and call is not None
            and call.name in ("glGetTexParameteriv", "glGetTexParameterfv") and len(call.args) == 2
            and int(call.args[1]) == C.GL_TEXTURE_BORDER_COLOR)


LISTED_INTEGER_BORDER = Rule(
    "Mesa 22.3.6 bug: a glTexParameteriv border colour compiled into a display list is not mapped to "
    "[0, 1] (1 becomes 1.0)", "README Known limits (measured)", _listed_integer_border)


_POINTERS = ("glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer")
_ARRAY_FIELDS = {getattr(C, f"GL_{a}_ARRAY_{f}") for a in ("VERTEX", "NORMAL", "COLOR", "TEXTURE_COORD")
                 for f in ("SIZE", "TYPE", "STRIDE") if hasattr(C, f"GL_{a}_ARRAY_{f}")}


def _negative_stride_kept(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): gl*Pointer with a negative stride records GL_INVALID_VALUE and stores the
    size, type and stride all the same; GL 2.1 section 2.5 says a failed command changes nothing, as in
    glfixed.  Explains the array's queries and the pictures drawn after it."""
    bad = [s for s in evidence.steps if s.call.name in _POINTERS and s.glfixed.error == C.GL_INVALID_VALUE
           and any(isinstance(a, int) and not isinstance(a, bool) and int(a) < 0 for a in s.call.args[:-1])]
    if not bad:
        return False
    if mismatch.kind == "image":
        return True
    call = mismatch.call
    return (mismatch.kind in ("state", "result") and call is not None and call.name.startswith("glGet")
            and bool(call.args) and isinstance(call.args[0], int) and int(call.args[0]) in _ARRAY_FIELDS)


NEGATIVE_STRIDE_KEPT = Rule(
    "Mesa 22.3.6 bug: gl*Pointer with a negative stride records GL_INVALID_VALUE but keeps the new size, "
    "type and stride (GL 2.1 2.5: an erring command changes nothing)", "README Known limits (measured)",
    _negative_stride_kept)


def _list_begin_inside_begin(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): glCallList between glBegin and glEnd of a list that holds a glBegin records no
    error; GL 2.1 section 2.6.3 makes that glBegin GL_INVALID_OPERATION, as glfixed records."""
    call = mismatch.call
    if not (mismatch.kind == "error" and call is not None and call.name in ("glCallList", "glCallLists")
            and mismatch.glfixed == C.GL_INVALID_OPERATION and mismatch.mesa == C.GL_NO_ERROR):
        return False
    inside, compiling, listed = False, None, set()
    for step in evidence.steps[: mismatch.index]:
        name = step.call.name
        if name == "glNewList" and step.glfixed.error == 0:
            compiling = int(step.call.args[0])
        elif name == "glEndList":
            compiling = None
        elif compiling is not None:
            if name == "glBegin":
                listed.add(compiling)
            continue
        elif name == "glBegin":
            inside = True
        elif name == "glEnd":
            inside = False
    return inside and bool(listed)


LIST_BEGIN_INSIDE_BEGIN = Rule(
    "Mesa 22.3.6 bug: a list holding glBegin, called between glBegin and glEnd, records no GL_INVALID_OPERATION",
    "README Known limits (measured); GL 2.1 section 2.6.3", _list_begin_inside_begin)


_UNIT_NAMES = set(range(C.GL_TEXTURE0, C.GL_TEXTURE0 + 8))


def _active_unit_beyond_eight(mismatch, evidence) -> bool:
    call = mismatch.call
    return (mismatch.kind == "error" and call is not None and call.name in ("glActiveTexture", "glClientActiveTexture")
            and C.GL_TEXTURE0 + 8 <= int(call.args[0]) < C.GL_TEXTURE0 + 192
            and mismatch.glfixed == C.GL_INVALID_ENUM and mismatch.mesa == C.GL_NO_ERROR)


def _multitexcoord_not_a_unit(mismatch, evidence) -> bool:
    """glMultiTexCoord of a target that is no texture unit: GL 2.1 defines no error and no result for it;
    glfixed ignores it, Mesa 22.3.6 writes unit (target & 7) (measured)."""
    odd = any(s.call.name.startswith("glMultiTexCoord") and int(s.call.args[0]) not in _UNIT_NAMES
              for s in evidence.steps)
    if not odd:
        return False
    if mismatch.kind == "image":
        return True
    return (mismatch.kind in ("state", "result") and mismatch.call is not None and bool(mismatch.call.args)
            and isinstance(mismatch.call.args[0], int) and int(mismatch.call.args[0]) == C.GL_CURRENT_TEXTURE_COORDS)


ACTIVE_UNIT_BEYOND_EIGHT = Rule(
    "glActiveTexture/glClientActiveTexture take GL_TEXTURE0 .. GL_TEXTURE7 (GL_MAX_TEXTURE_UNITS); Mesa "
    "accepts up to GL_TEXTURE0 + 191", "README Known limits", _active_unit_beyond_eight)
MULTITEXCOORD_NOT_A_UNIT = Rule(
    "glMultiTexCoord of a target that is no texture unit is undefined (GL 2.1 lists no error); glfixed "
    "ignores it, Mesa writes unit target & 7", "README Known limits (measured)", _multitexcoord_not_a_unit)


def _stippled_unfilled(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): with GL_POLYGON_STIPPLE on, polygons drawn in GL_POINT mode are stippled
    too (their vertex points vanish under the pattern's zeros); the glPolygonMode page says
    polygon rasterization attributes other than the mode have no effect there, as in glfixed."""
    return mismatch.kind == "image" and any(
        s.polygon_stipple is not None and C.GL_POINT in (s.polygon_mode_front, s.polygon_mode_back)
        for s in _draw_states(evidence))


STIPPLED_UNFILLED_POLYGONS = Rule(
    "Mesa 22.3.6 bug: the polygon stipple also masks polygons drawn in GL_POINT mode (the "
    "glPolygonMode page: only the mode applies there)", "README Known limits (measured)", _stippled_unfilled)


def _material_kept_until_color(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): after a glMaterial of a property with no draw before glEnable(GL_COLOR_MATERIAL),
    it keeps the glMaterial value until the next glColor that changes the colour; GL 2.1 section 2.14.3 has
    the tracked properties follow the current colour at once, as glfixed copies it."""
    material_then_enable, material = False, False
    for step in evidence.steps[: mismatch.index]:
        if step.call.name.startswith("glMaterial"):
            material = True
        elif step.call.name == "glEnable" and step.call.args and step.call.args[0] == C.GL_COLOR_MATERIAL:
            material_then_enable |= material
    if not material_then_enable:
        return False
    if mismatch.kind == "image":
        return True
    call = mismatch.call
    return mismatch.kind in ("state", "result") and call is not None and call.name.startswith("glGetMaterial")


MATERIAL_KEPT_UNTIL_COLOR = Rule(
    "Mesa 22.3.6: a glMaterial value before glEnable(GL_COLOR_MATERIAL) stays until the next glColor that "
    "changes the colour; glfixed tracks the current colour at once (GL 2.1 section 2.14.3)",
    "README Known limits (measured)", _material_kept_until_color)


INTEGER_QUERIES_ROUND = Rule(
    "integer queries of matrices, light positions/directions/scalars and texgen planes round to the nearest "
    "integer; Mesa maps matrices like colours and truncates the rest",
    "README Known limits; GL 2.1 section 6.1.2, the glGetLight page", _integer_rounding)


_CURRENT = {C.GL_CURRENT_COLOR, C.GL_CURRENT_NORMAL, C.GL_CURRENT_TEXTURE_COORDS}


def _begin_end_in_compile_and_execute(mismatch, evidence) -> bool:
    if mismatch.kind == "image":  # drawn with the current attributes Mesa did not update
        return _compile_and_execute_begin(evidence.steps)
    if mismatch.kind in ("state", "result"):
        return (mismatch.call is not None and mismatch.call.name.startswith("glGet") and mismatch.call.args
                and isinstance(mismatch.call.args[0], int) and int(mismatch.call.args[0]) in _CURRENT
                and _compile_and_execute_begin(evidence.steps))
    return _error_in_compile_and_execute(mismatch, evidence)


def _compile_and_execute_begin(steps) -> bool:
    executing = False
    for step in steps:
        if step.call.name == "glNewList" and step.glfixed.error == 0:
            executing = int(step.call.args[1]) == C.GL_COMPILE_AND_EXECUTE
        elif step.call.name == "glEndList" and step.glfixed.error == 0:
            executing = False
        elif executing and step.call.name in ("glBegin", "glCallList", "glCallLists"):
            return True  # a list called there may hold a glBegin (measured: the current normal came back
            # as uninitialised memory after replaying a vertex-less primitive in GL_COMPILE_AND_EXECUTE)
    return False


def _error_in_compile_and_execute(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): while a list compiles in GL_COMPILE_AND_EXECUTE, its error reporting around
    glBegin/glEnd is unreliable: a command GL forbids there (glIsList, glFog ...) often records nothing, a
    primitive whose vertex format grows after its first vertex loses the error recorded inside it, and
    one with an attribute after its last vertex makes the next command record GL_INVALID_OPERATION.
    glfixed reports what GL 2.1 2.6.3 says.  Applies to an error mismatch inside such a list after a glBegin,
    and to the current colour, normal and texture coordinates after such a list (a glColor in a
    primitive without vertices leaves Mesa's current colour as it was), and the pictures drawn
    with them."""
    if mismatch.kind != "error" or mismatch.index is None:
        return False
    executing = begun = False
    for step in evidence.steps[: mismatch.index]:
        name, ok = step.call.name, step.glfixed.error == 0
        if name == "glNewList" and ok:
            executing, begun = int(step.call.args[1]) == C.GL_COMPILE_AND_EXECUTE, False
        elif name == "glEndList" and ok:
            executing = False
        elif executing and name == "glBegin":
            begun = True
    return executing and begun


COMPILE_AND_EXECUTE_BEGIN_END = Rule(
    "Mesa 22.3.6: errors and current attributes around glBegin/glEnd are unreliable while a list compiles in "
    "GL_COMPILE_AND_EXECUTE",
    "README Known limits (measured)", _begin_end_in_compile_and_execute)


def _loop_format_grows(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): a GL_LINE_LOOP whose vertex format grows after its first vertex (an attribute
    first given then, or a glVertex with more components) draws its closing segment wrongly: part of it,
    or none (glBegin(GL_LINE_LOOP); 3 vertices; glTexCoord2f; glColor3f; glEnd)."""
    if mismatch.kind != "image":
        return False
    loop = grew = False
    seen: set[str] = set()
    size = vertices = 0
    for step in evidence.steps:
        name = step.call.name
        if name == "glBegin":
            loop = bool(step.call.args) and int(step.call.args[0]) == C.GL_LINE_LOOP
            seen, size, vertices = set(), 0, 0
        elif not loop:
            continue
        elif name.startswith("glVertex"):
            n = int(name[len("glVertex")])
            grew |= vertices > 0 and n > size
            size, vertices = max(size, n), vertices + 1
        elif name.startswith(_ATTRIBUTE_CALLS):
            kind = next(a for a in _ATTRIBUTE_CALLS if name.startswith(a))
            grew |= vertices > 0 and kind not in seen
            seen.add(kind)
        elif name == "glEnd":
            loop = False
    return grew


_ATTRIBUTE_CALLS = ("glColor", "glNormal", "glTexCoord", "glMaterial")


def _texcoord_calls(evidence, upto: int | None = None) -> list[tuple[int, list[float]]]:
    """(components, values) of each glTexCoord the sequence ran (before step ``upto``), in order."""
    calls = []
    for step in evidence.steps[:upto]:
        name = step.call.name
        if name.startswith("glTexCoord") and name[10:11].isdigit() and step.glfixed.raised is None:
            values = np.asarray(step.call.args[0] if name.endswith("v") else step.call.args, np.float32)
            calls.append((int(name[10]), values.reshape(-1).tolist()))
    return calls


def _stale_texcoords(mismatch, evidence) -> bool:
    """Mesa 22.3.6 (measured): after a primitive with texture coordinates of more components, a glTexCoord
    with fewer can keep the earlier components instead of GL's (0, 0, 1): glBegin; glTexCoord4f(.1, .2, .3,
    .4); glVertex2f; glEnd; glTexCoord1f(.25), twice, reads (.25, .2, .3, .4) the second time."""
    calls = _texcoord_calls(evidence, mismatch.index if mismatch.kind in ("state", "result") else None)
    if not calls:
        return False
    held: list[set[float]] = [{0.0}, {0.0}, {0.0}, {1.0}]  # the values each component has had
    shrank = False
    for n, values in calls[:-1]:
        shrank |= any(len(h) > 1 for h in held[n:])
        for k in range(n):
            held[k].add(values[k])
    last_n = calls[-1][0]
    shrank |= any(len(h) > 1 for h in held[last_n:])
    if mismatch.kind in ("state", "result"):
        call = mismatch.call
        if not (call is not None and call.args and isinstance(call.args[0], int)
                and int(call.args[0]) == C.GL_CURRENT_TEXTURE_COORDS):
            return False
        g = np.asarray(mismatch.glfixed, np.float32).reshape(-1)
        m = np.asarray(mismatch.mesa, np.float32).reshape(-1)[: g.size]
        differing = np.nonzero(g != m)[0]
        return bool(differing.size) and all(k >= last_n and float(m[k]) in held[k] for k in differing)
    return mismatch.kind == "image" and shrank and any(s.texture is not None for s in _draw_states(evidence))


STALE_TEXCOORDS = Rule(
    "Mesa 22.3.6 bug: a glTexCoord with fewer components than earlier ones can keep their components "
    "instead of (0, 0, 1)", "README Known limits (measured)", _stale_texcoords)
LINE_LOOP_FORMAT_GROWTH = Rule(
    "Mesa 22.3.6 bug: a GL_LINE_LOOP whose vertex format grows after its first vertex draws its closing "
    "segment wrongly", "README Known limits (measured)", _loop_format_grows)


_INDEX_TYPES = {C.GL_UNSIGNED_BYTE, C.GL_UNSIGNED_SHORT, C.GL_UNSIGNED_INT}


def _listed_index_type(mismatch, evidence) -> bool:
    """Mesa 22.3.6 compiles a glDrawElements with a bad index type into an error that glCallList reports
    as GL_INVALID_VALUE; the glDrawElements page says GL_INVALID_ENUM (as Mesa says outside lists)."""
    return (mismatch.kind == "error" and mismatch.glfixed == C.GL_INVALID_ENUM
            and mismatch.mesa == C.GL_INVALID_VALUE
            and any(s.call.name == "glDrawElements" and int(s.call.args[2]) not in _INDEX_TYPES
                    for s in evidence.steps))


LISTED_INDEX_TYPE = Rule(
    "a compiled glDrawElements with a bad index type is GL_INVALID_ENUM when the list is called (the "
    "glDrawElements page); Mesa says GL_INVALID_VALUE there", "README Known limits; the glDrawElements page",
    _listed_index_type)


def _saturate_destination(mismatch, evidence) -> bool:
    call = mismatch.call
    return (mismatch.kind == "error" and call is not None and call.name == "glBlendFunc"
            and int(call.args[1]) == C.GL_SRC_ALPHA_SATURATE and mismatch.glfixed == C.GL_INVALID_ENUM
            and mismatch.mesa == C.GL_NO_ERROR)


SATURATE_DESTINATION = Rule(
    "GL_SRC_ALPHA_SATURATE is a source factor only in GL 2.1 (GL_INVALID_ENUM as dfactor); Mesa accepts it",
    "README Known limits; the GL 2.1 glBlendFunc page", _saturate_destination)


def _arrays_without_vertex_array(mismatch, evidence) -> bool:
    """GL 2.1 2.8: with GL_VERTEX_ARRAY disabled an array draw gives no vertices; Mesa draws at the current
    position instead (measured: glDrawArrays(GL_POINTS, 0, 1) alone lights the centre pixel)."""
    if mismatch.kind != "image":
        return False
    enabled = False
    for step in evidence.steps:
        name, ok = step.call.name, step.glfixed.error == 0
        if name in ("glEnableClientState", "glDisableClientState") and ok and step.call.args[0] == C.GL_VERTEX_ARRAY:
            enabled = name == "glEnableClientState"
        elif name in ("glDrawArrays", "glDrawElements") and ok and not enabled:
            return True  # executed or compiled: a list keeps what the arrays gave at compile time
    return False


ARRAYS_WITHOUT_VERTEX_ARRAY = Rule(
    "glDrawArrays/glDrawElements with GL_VERTEX_ARRAY disabled draw nothing (GL 2.1 2.8); Mesa draws at "
    "the current position", "README Known limits; GL 2.1 section 2.8", _arrays_without_vertex_array)
# -- documented glfixed choices (README) -----------------------------------------------------------
def _compressed_formats(mismatch, evidence) -> bool:
    call = mismatch.call
    return (mismatch.kind in ("state", "result") and call is not None and call.name.startswith("glGet")
            and bool(call.args) and isinstance(call.args[0], int)
            and int(call.args[0]) in (C.GL_NUM_COMPRESSED_TEXTURE_FORMATS, C.GL_COMPRESSED_TEXTURE_FORMATS)
            and not np.any(np.asarray(mismatch.glfixed, np.float64)))


COMPRESSED_FORMATS = Rule(
    "glfixed stores every texture uncompressed: GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0", "README Known limits",
    _compressed_formats)

#: every exemption there is
RULES: tuple[Rule, ...] = (
    NON_FINITE, ROUNDING_EDGES, VERTEX_OUTSIDE_BEGIN, LINE_ENDS, POLYGON_SPLIT, SHININESS_ZERO, COLOR_MATERIAL_BACK, FOG_BEFORE_CLAMP, GENERATE_MIPMAP_FILTER,
    SCALAR_FORM_VECTOR_PNAME, INTEGER_QUERIES_ROUND, EMPTY_LEVEL_INTERNAL_FORMAT, BOOLEANS_READ_AS_ONE,
    MATERIAL_IN_BEGIN, EMULATED_WRAP, COMPILE_AND_EXECUTE_BEGIN_END, ARRAYS_WITHOUT_VERTEX_ARRAY,
    SATURATE_DESTINATION, LISTED_INDEX_TYPE, LINE_LOOP_FORMAT_GROWTH, STALE_TEXCOORDS,
    COMPRESSED_FORMATS, LISTED_INTEGER_BORDER, NEGATIVE_STRIDE_KEPT, LIST_BEGIN_INSIDE_BEGIN,
    ACTIVE_UNIT_BEYOND_EIGHT, MULTITEXCOORD_NOT_A_UNIT, STIPPLED_UNFILLED_POLYGONS,
    MATERIAL_KEPT_UNTIL_COLOR,
)


def explain(mismatch, evidence) -> Rule | None:
    """The rule that explains ``mismatch``, if one does."""
    for rule in RULES:
        if rule.applies(mismatch, evidence):
            return rule
    return None
