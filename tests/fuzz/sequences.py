"""Sequences of calls drawn from the table: single calls, glBegin/glEnd blocks and display-list blocks.

* A single call comes from a family picked uniformly, then one of its commands,
  so the 48 glVertex spellings do not crowd out glFog.
* A glBegin/glEnd block holds mostly what GL allows there (vertices, colours,
  normals, materials, glCallList) and sometimes anything else, which GL must
  refuse with GL_INVALID_OPERATION.
* A display-list block compiles a few calls into list ``n``.  Its calls never
  include glCallList/glCallLists, except at most one ``glCallList(m)`` with
  ``m < n`` (outside any glBegin/glEnd): lists then only call lower lists, so no
  list reaches itself and replays stay short (GL would follow a cycle 64 levels deep).
* Scene set-ups: a few valid calls that turn on lighting, texturing, fog,
  blending, the alpha and depth tests, so that the picture shows them.
"""

from __future__ import annotations

from hypothesis import strategies as st

from fuzz.families import _FACTORS, _FUNCS, FAMILIES, MODES as _MODES, PIXEL_BYTES
from fuzz.families_fragment import STIPPLE_BYTES
from fuzz.model import Call, Command, Data
from fuzz.values import E, arg, enum_arg, enums, pick, real

_BLOCK_ONLY = {"glBegin", "glEnd", "glEndList"}
_LIST_CALLS = {"glCallList", "glCallLists"}


def _family_choice(exclude: set[str]) -> st.SearchStrategy[Call]:
    per_family = []
    for family in FAMILIES:
        commands = [c for c in family.commands if c.name not in exclude]
        if commands:
            per_family.append(pick(*[c.calls() for c in commands]))
    return pick(*per_family)


def _commands(predicate) -> list[Command]:
    return [c for f in FAMILIES for c in f.commands if predicate(c)]


def _begin_block(inner_any: st.SearchStrategy[Call], with_lists: bool) -> st.SearchStrategy[list[Call]]:
    allowed = [c for c in _commands(lambda c: c.in_begin and c.name not in ("glBegin", "glEnd"))
               if with_lists or c.name not in _LIST_CALLS]
    vertices = [c for c in allowed if c.name.startswith("glVertex")]
    attributes = [c for c in allowed if not c.name.startswith("glVertex")]
    inner = pick(pick(*[c.calls() for c in vertices]), pick(*[c.calls() for c in vertices]),
                      pick(*[c.calls() for c in attributes]), inner_any)
    mode = next(c for c in _commands(lambda c: c.name == "glBegin"))
    return st.tuples(mode.calls(), st.lists(inner, max_size=9)).map(
        lambda t: [t[0], *t[1], Call("glEnd")])


@st.composite
def _list_block(draw, body_call: st.SearchStrategy[Call], body_block: st.SearchStrategy[list[Call]]):
    name = draw(arg(st.integers(1, 6), boundary=(0,)))
    mode = draw(enum_arg("GL_COMPILE", "GL_COMPILE_AND_EXECUTE"))
    items = draw(st.lists(pick(body_call.map(lambda c: [c]), body_block), max_size=5))
    draws = any(c.name in ("glBegin", "glDrawArrays", "glDrawElements") for item in items for c in item)
    if name > 1 and not draws and draw(st.booleans()):
        # not in a list that draws: Mesa 22.3.6 crashes in glEndList on a list holding
        # glBegin; glVertex; glColor; glEnd; glCallList(n) when n is no list (measured)
        items.insert(draw(st.integers(0, len(items))), [Call("glCallList", (draw(st.integers(1, name - 1)),))])
    return [Call("glNewList", (name, mode)), *(c for item in items for c in item), Call("glEndList")]


# -- scene set-ups: valid calls that turn on what changes the picture, so that draws
# are lit, textured and fogged often enough for the image comparison to see them
def _valid(command: str, *args: st.SearchStrategy) -> st.SearchStrategy[Call]:
    return st.tuples(*args).map(lambda a: Call(command, a))


_unit = real(0.0, 1.0)
_color = st.tuples(_unit, _unit, _unit, _unit)


@st.composite
def _lighting(draw) -> list[Call]:
    light = draw(enums(*(f"GL_LIGHT{i}" for i in range(8))))
    calls = [Call("glEnable", (E("GL_LIGHTING"),)), Call("glEnable", (light,))]
    options = [
        _valid("glLightfv", st.just(light), enums("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"), _color),
        _valid("glLightfv", st.just(light), enums("GL_POSITION"),
               st.tuples(real(-3, 3), real(-3, 3), real(-1, 3), st.sampled_from([0.0, 1.0]))),
        _valid("glLightf", st.just(light), enums("GL_SPOT_CUTOFF"), real(5.0, 90.0)),
        _valid("glLightf", st.just(light), enums("GL_SPOT_EXPONENT"), real(0.0, 64.0)),
        _valid("glLightf", st.just(light), enums("GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"), real(0.0, 1.0)),
        _valid("glMaterialfv", enums("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"),
               enums("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION"), _color),
        _valid("glMaterialf", enums("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"), enums("GL_SHININESS"), real(0, 128)),
        _valid("glLightModeli", enums("GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_LOCAL_VIEWER"), st.sampled_from([0, 1])),
        _valid("glLightModeli", enums("GL_LIGHT_MODEL_COLOR_CONTROL"),
               enums("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")),
        _valid("glLightModelfv", enums("GL_LIGHT_MODEL_AMBIENT"), _color),
        _valid("glShadeModel", enums("GL_FLAT", "GL_SMOOTH")),
        _valid("glEnable", enums("GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_RESCALE_NORMAL")),
        _valid("glColorMaterial", enums("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"),
               enums("GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_AMBIENT_AND_DIFFUSE")),
        # normals go through the modelview's inverse, which a zero scale takes away
        _valid("glScalef", *[st.sampled_from([0.0, 0.5, 1.0, 2.0, -1.0])] * 3),
    ]
    return calls + draw(st.lists(pick(*options), max_size=5))


@st.composite
def _texturing(draw) -> list[Call]:
    name = draw(st.integers(1, 4))
    size = draw(st.sampled_from([(1, 1), (2, 2), (4, 2), (4, 4), (3, 2)]))
    fmt = draw(enums("GL_RGB", "GL_RGBA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA"))
    internal = draw(enums("GL_RGB", "GL_RGBA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA", "GL_INTENSITY"))
    pixels = Data("uint8", (PIXEL_BYTES,), draw(st.integers(0, 2**16)))
    calls = [Call("glBindTexture", (E("GL_TEXTURE_2D"), name)),
             Call("glTexImage2D", (E("GL_TEXTURE_2D"), 0, internal, *size, 0, fmt, E("GL_UNSIGNED_BYTE"), pixels),
                  mesa="raw_image"),
             Call("glTexParameteri", (E("GL_TEXTURE_2D"), E("GL_TEXTURE_MIN_FILTER"),
                                      draw(enums("GL_NEAREST", "GL_LINEAR")))),
             Call("glEnable", (E("GL_TEXTURE_2D"),))]
    options = [
        _valid("glTexParameteri", enums("GL_TEXTURE_2D"), enums("GL_TEXTURE_MAG_FILTER"), enums("GL_NEAREST", "GL_LINEAR")),
        _valid("glTexParameteri", enums("GL_TEXTURE_2D"), enums("GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T"),
               enums("GL_REPEAT", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_BORDER")),
        _valid("glTexParameterfv", enums("GL_TEXTURE_2D"), enums("GL_TEXTURE_BORDER_COLOR"), _color),
        _valid("glTexEnvi", enums("GL_TEXTURE_ENV"), enums("GL_TEXTURE_ENV_MODE"),
               enums("GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD")),
        _valid("glTexEnvfv", enums("GL_TEXTURE_ENV"), enums("GL_TEXTURE_ENV_COLOR"), _color),
        _valid("glTexGeni", enums("GL_S", "GL_T"), enums("GL_TEXTURE_GEN_MODE"),
               enums("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP")),
        _valid("glEnable", enums("GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T")),
        _valid("glMatrixMode", enums("GL_TEXTURE")),
    ]
    return calls + draw(st.lists(pick(*options), max_size=4))


@st.composite
def _fragment_state(draw) -> list[Call]:
    options = [
        st.tuples(enums("GL_LINEAR", "GL_EXP", "GL_EXP2"), real(-2, 1), real(0.5, 3), real(0, 2)).map(lambda t: [
            Call("glEnable", (E("GL_FOG"),)), Call("glFogi", (E("GL_FOG_MODE"), t[0])),
            Call("glFogf", (E("GL_FOG_START"), t[1])), Call("glFogf", (E("GL_FOG_END"), t[2])),
            Call("glFogf", (E("GL_FOG_DENSITY"), t[3]))]),
        _color.map(lambda c: [Call("glFogfv", (E("GL_FOG_COLOR"), c))]),
        st.tuples(enums(*_FACTORS), enums(*_FACTORS)).map(lambda f: [
            Call("glEnable", (E("GL_BLEND"),)), Call("glBlendFunc", f)]),
        st.tuples(enums(*_FUNCS), _unit).map(lambda f: [Call("glEnable", (E("GL_ALPHA_TEST"),)),
                                                         Call("glAlphaFunc", f)]),
        enums(*_FUNCS).map(lambda f: [Call("glEnable", (E("GL_DEPTH_TEST"),)), Call("glDepthFunc", (f,))]),
        enums("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK").map(lambda f: [
            Call("glEnable", (E("GL_CULL_FACE"),)), Call("glCullFace", (f,))]),
        real(1.0, 4.0).map(lambda w: [Call("glPointSize", (w,)), Call("glLineWidth", (w,))]),
    ]
    return [c for group in draw(st.lists(pick(*options), min_size=1, max_size=3)) for c in group]


@st.composite
def _masks_and_clips(draw) -> list[Call]:
    """Valid set-ups of the per-fragment tests and the geometry state main gained (scissor,
    stencil, colour mask, logic op, clip planes, stipples, polygon offset and modes), so that
    the probe drawn after the dump shows them."""
    box = st.tuples(st.integers(0, 20), st.integers(0, 14), st.integers(1, 20), st.integers(1, 16))
    stencil_op = enums("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
                       "GL_DECR_WRAP")
    options = [
        box.map(lambda b: [Call("glEnable", (E("GL_SCISSOR_TEST"),)), Call("glScissor", b)]),
        st.tuples(st.integers(0, 255), enums(*_FUNCS), st.integers(0, 255), st.integers(0, 255), stencil_op,
                  stencil_op, stencil_op).map(lambda t: [
            Call("glClearStencil", (t[0],)),
            Call("glClear", (E("GL_STENCIL_BUFFER_BIT"),)), Call("glEnable", (E("GL_STENCIL_TEST"),)),
            Call("glStencilFunc", t[1:4]), Call("glStencilOp", t[4:7])]),
        st.tuples(*[st.sampled_from([E("GL_FALSE"), E("GL_TRUE")])] * 4).map(lambda m: [Call("glColorMask", m)]),
        enums("GL_XOR", "GL_INVERT", "GL_AND", "GL_OR_REVERSE", "GL_COPY_INVERTED").map(lambda op: [
            Call("glEnable", (E("GL_COLOR_LOGIC_OP"),)), Call("glLogicOp", (op,))]),
        st.tuples(enums("GL_CLIP_PLANE0", "GL_CLIP_PLANE3"), st.tuples(real(-1, 1), real(-1, 1), real(-1, 1),
                                                                      real(-0.5, 0.5))).map(lambda t: [
            Call("glClipPlane", t), Call("glEnable", (t[0],))]),
        st.integers(0, 2**16).map(lambda seed: [
            Call("glPolygonStipple", (Data("uint8", (STIPPLE_BYTES,), seed, 0.0, 255.0),)),
            Call("glEnable", (E("GL_POLYGON_STIPPLE"),))]),
        st.tuples(st.integers(1, 3), st.integers(1, 0xFFFF)).map(lambda t: [
            Call("glLineStipple", t), Call("glEnable", (E("GL_LINE_STIPPLE"),)),
            Call("glPolygonMode", (E("GL_FRONT_AND_BACK"), E("GL_LINE")))]),
        st.tuples(enums("GL_FRONT", "GL_BACK"), enums("GL_POINT", "GL_LINE")).map(lambda t: [
            Call("glPolygonMode", t)]),
        st.tuples(real(-2, 2), real(-4, 4)).map(lambda t: [
            Call("glEnable", (E("GL_DEPTH_TEST"),)), Call("glEnable", (E("GL_POLYGON_OFFSET_FILL"),)),
            Call("glPolygonOffset", t)]),
    ]
    return [c for group in draw(st.lists(pick(*options), min_size=1, max_size=3)) for c in group]


@st.composite
def _list_begin_block(draw) -> list[Call]:
    """A glBegin/glEnd for a display list body, its vertex format fixed before the first vertex.

    Mesa 22.3.6's display-list compiler corrupts its heap when a primitive's vertex
    format grows after its first vertex (measured: glVertex3f, glVertex3f, glVertex3iv,
    glVertex4sv, glVertex4f in GL_TRIANGLES, then a one-vertex GL_QUADS, compiled 50 times,
    aborts under MALLOC_CHECK_=3), so lists get primitives whose colour, normal and texture
    coordinate come before the first vertex and whose vertices all have three components.
    They also end with a vertex: attributes after a compiled primitive's last vertex (or in
    one without vertices) do not reach the current state when Mesa 22.3.6 replays the list,
    and it then answers with memory it never wrote (measured; immediate-mode blocks keep
    covering both).
    """
    mode = draw(enum_arg(*_MODES))
    position = st.tuples(real(-1.5, 1.5), real(-1.5, 1.5), real(-1.5, 1.5)).map(lambda v: Call("glVertex3f", v))
    attribute = pick(_color.map(lambda c: Call("glColor4f", c)),
                     st.tuples(real(-1, 1), real(-1, 1), real(-1, 1)).map(lambda n: Call("glNormal3f", n)),
                     st.tuples(real(-1, 2), real(-1, 2)).map(lambda t: Call("glTexCoord2f", t)))
    first = [Call("glColor4f", draw(_color)), Call("glNormal3f", (0.0, 0.0, 1.0)), Call("glTexCoord2f", (0.0, 0.0))]
    rest = draw(st.lists(pick(position, position, attribute), max_size=7))
    return [Call("glBegin", (mode,)), *first, *rest, draw(position), Call("glEnd")]


def sequences(max_items: int = 16) -> st.SearchStrategy[list[Call]]:
    """Lists of calls (the prologue not included: the runner adds it)."""
    single = _family_choice(_BLOCK_ONLY)
    # no glVertex outside glBegin/glEnd in a list body: undefined (the glVertex page), and Mesa 22.3.6
    # corrupts its heap compiling one before a primitive with more attributes (measured: glVertex3sv,
    # then glBegin(GL_POINTS), glColor4f, glNormal3f, glTexCoord2f, glVertex3f ..., glEndList aborts)
    vertices = {c.name for c in _commands(lambda c: c.name.startswith("glVertex") and "Pointer" not in c.name)}
    # nor glBitmap: Mesa 22.3.6 unpacks it while compiling and crashes on a negative height (measured:
    # glNewList(2, GL_COMPILE); ...; glBitmap(6, -1, ...) segfaults in Mesa)
    unlisted = _family_choice(_BLOCK_ONLY | _LIST_CALLS | vertices | {"glBitmap"})
    begin = _begin_block(single, with_lists=True)
    item = pick(
        single.map(lambda c: [c]), single.map(lambda c: [c]), single.map(lambda c: [c]),
        single.map(lambda c: [c]), begin, begin, _lighting(), _texturing(), _fragment_state(), _masks_and_clips(),
        _list_block(unlisted, _list_begin_block()),
        st.sampled_from([[Call("glEnd")], [Call("glEndList")], [Call("glBegin", (E("GL_POINTS"),))]]),
    )
    return st.lists(item, min_size=1, max_size=max_items).map(lambda items: [c for i in items for c in i])

