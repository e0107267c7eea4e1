"""Fog (GL 2.1 section 3.10) and the alpha test (section 4.1.4) on every backend.

* Probes: quads at a known eye depth, the expected colour computed here by hand
  from the equations (linear f = (end - c)/(end - start), exp f = e^(-d c),
  exp2 f = e^(-(d c)^2), C = f C_r + (1 - f) C_f on rgb; c = |z_eye|); the alpha
  test compares alpha and reference as 8-bit values.  Drawn on the GPU, the CPU
  reference and Mesa's own fixed function.
* GL errors and state: glFog*/glAlphaFunc validate like GL and change nothing on
  error; glGet, glPushAttrib and display lists see the state.
* Images: GPU vs Mesa (same llvmpipe rasterizer) within 1 LSB on fog scenes
  (three modes, lighting, a texture, separate specular) and alpha-test scenes
  (each comparison on a texture whose alpha varies); GPU vs the CPU reference
  within 2 LSB away from edges.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluDeleteQuadric, gluNewQuadric, gluPerspective, gluSphere
from glfixed.tracker import defaults

BACKENDS = ("egl", "cpu", "legacy")
SIZE = 32
IMAGE_SIZE = 64
#: same rasterizer (llvmpipe): 1 LSB everywhere
MESA_TOL = {"atol": 1, "max_fraction": 0.0}
#: different rasterizer: 2 LSB away from edges, at most 0.5% of the compared pixels over
CPU_TOL = {"atol": 2, "max_fraction": 0.005}
CLEAR = (0.15, 0.2, 0.25, 0.0)

COLOR = (1.0, 0.6, 0.2, 0.6)
FOG_COLOR = (0.2, 0.4, 1.0, 0.3)


def _fogged(f: float) -> np.ndarray:
    """The expected RGBA8 of COLOR fogged with factor ``f``: alpha stays the fragment's."""
    rgb = [f * c + (1.0 - f) * fc for c, fc in zip(COLOR[:3], FOG_COLOR[:3])]
    return np.floor(np.array([*rgb, COLOR[3]]) * 255.0 + 0.5)


def _ortho() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, 0.5, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(*CLEAR)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)


def _quad(z: float | tuple[float, float] = -3.0, half: float = 1.0) -> None:
    """A quad over the view at eye depth ``z`` (or from z[0] at the left to z[1] at the right)."""
    left, right = (z, z) if isinstance(z, float) else z
    glBegin(GL_QUADS)
    for x, y, zz in ((-half, -half, left), (half, -half, right), (half, half, right), (-half, half, left)):
        glVertex3f(x, y, zz)
    glEnd()


#: cleared by a test that draws the fog scenes without fog
FOG_ON = [True]


def _fog(mode: int, **params) -> None:
    if FOG_ON[0]:
        glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, mode)
    glFogfv(GL_FOG_COLOR, FOG_COLOR)
    names = {"start": GL_FOG_START, "end": GL_FOG_END, "density": GL_FOG_DENSITY}
    for name, value in params.items():
        glFogf(names[name], value)


def _centre(rendered) -> np.ndarray:
    if isinstance(rendered, str):
        pytest.skip(rendered)
    h, w = rendered.image.shape[:2]
    return rendered.image[h // 2, w // 2].astype(np.int64)


# -- fog probes ------------------------------------------------------------------------------

#: (name, fog mode, parameters, quad depth, f by hand)
FOG_PROBES = [
    ("linear-half", GL_LINEAR, {"start": 1.0, "end": 5.0}, -3.0, 0.5),
    ("linear-before-start", GL_LINEAR, {"start": 4.0, "end": 8.0}, -3.0, 1.0),  # (8-3)/4 clamps to 1
    ("linear-past-end", GL_LINEAR, {"start": 0.0, "end": 2.0}, -3.0, 0.0),  # -1/2 clamps to 0
    ("linear-quarter", GL_LINEAR, {"start": 2.0, "end": 6.0}, -5.0, 0.25),
    ("exp", GL_EXP, {"density": 0.3}, -3.0, math.exp(-0.9)),
    ("exp-default-density", GL_EXP, {}, -2.0, math.exp(-2.0)),
    ("exp2", GL_EXP2, {"density": 0.3}, -3.0, math.exp(-0.81)),
    ("exp2-dense", GL_EXP2, {"density": 0.5}, -2.5, math.exp(-1.5625)),
]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name, mode, params, z, f", FOG_PROBES, ids=[p[0] for p in FOG_PROBES])
def test_fog_probe(render, backend, name, mode, params, z, f):
    def scene():
        _ortho()
        _fog(mode, **params)
        glColor4f(*COLOR)
        _quad(z)

    got = _centre(render(backend, scene, SIZE))
    assert np.abs(got - _fogged(f)).max() <= 1, f"{name}: {got} vs {_fogged(f)} (f = {f:.4f})"


@pytest.mark.parametrize("backend", BACKENDS)
def test_fog_coordinate_is_eye_distance_under_perspective(render, backend):
    """The coordinate is |z_eye|, not window depth: a perspective quad at z = -3 with
    linear fog from 1 to 5 is half fogged."""

    def scene():
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(60.0, 1.0, 0.5, 20.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glClearColor(*CLEAR)
        glClear(GL_COLOR_BUFFER_BIT)
        _fog(GL_LINEAR, start=1.0, end=5.0)
        glColor4f(*COLOR)
        _quad(-3.0, half=3.0)

    got = _centre(render(backend, scene, SIZE))
    assert np.abs(got - _fogged(0.5)).max() <= 1


@pytest.mark.parametrize("backend", BACKENDS)
def test_fog_factor_is_evaluated_per_fragment(render, backend):
    """A quad from z = -1 (left) to z = -5 (right) in ortho: at the centre c = 3, and
    exp fog gives e^(-1.5) = 0.223 there; interpolating the vertices' factors would
    give (e^(-0.5) + e^(-2.5)) / 2 = 0.344, some 30 LSB brighter in red."""

    def scene():
        _ortho()
        _fog(GL_EXP, density=0.5)
        glColor4f(*COLOR)
        _quad((-1.0, -5.0))

    rendered = render(backend, scene, SIZE)
    if isinstance(rendered, str):
        pytest.skip(rendered)
    row = rendered.image[SIZE // 2].astype(np.int64)
    # pixel centre x = k + 0.5 -> c = 1 + 4 (k + 0.5) / SIZE; take the pair about c = 3
    expected = np.mean([_fogged(math.exp(-0.5 * (1.0 + 4.0 * (k + 0.5) / SIZE))) for k in (15, 16)], axis=0)
    got = (row[15] + row[16]) / 2.0
    assert np.abs(got - expected).max() <= 1.0, f"{got} vs {expected}"


@pytest.mark.parametrize("backend", BACKENDS)
def test_fog_disabled_leaves_the_colour(render, backend):
    def scene():
        _ortho()
        _fog(GL_LINEAR, start=0.0, end=1.0)
        glDisable(GL_FOG)
        glColor4f(*COLOR)
        _quad(-3.0)

    assert np.abs(_centre(render(backend, scene, SIZE)) - _fogged(1.0)).max() == 0


@pytest.mark.parametrize("backend", BACKENDS)
def test_colour_sum_is_clamped_before_fog(render, backend):
    """Diffuse 0.8 + separate specular 0.6 = 1.4 is clamped to 1 (GL 2.1 section 3.9), then
    half fogged: 0.5 + 0.5 C_f.  Mesa 22.3.6 fogs the unclamped 1.4 (measured): 0.7 + 0.5 C_f."""

    def scene():
        _ortho()
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)  # directional (0, 0, 1), white diffuse and specular
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
        glMaterialfv(GL_FRONT, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.8, 0.8, 1.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))  # shininess 0: (n.h)^0 = 1
        _fog(GL_LINEAR, start=1.0, end=5.0)
        glNormal3f(0.0, 0.0, 1.0)
        _quad(-3.0)

    summed = 1.4 if backend == "legacy" else 1.0
    expected = np.floor(np.clip([0.5 * summed + 0.5 * c for c in FOG_COLOR[:3]], 0.0, 1.0) * 255.0 + 0.5)
    got = _centre(render(backend, scene, SIZE))[:3]
    assert np.abs(got - expected).max() <= 1, f"{got} vs {expected}"


# -- alpha test probes --------------------------------------------------------------------

#: with alpha 0.5 and ref 0.5 both are 128 in 8 bits: equal
ALPHA_EQUAL_PASSES = {
    GL_NEVER: False, GL_LESS: False, GL_EQUAL: True, GL_LEQUAL: True,
    GL_GREATER: False, GL_NOTEQUAL: False, GL_GEQUAL: True, GL_ALWAYS: True,
}
FUNC_NAMES = {GL_NEVER: "NEVER", GL_LESS: "LESS", GL_EQUAL: "EQUAL", GL_LEQUAL: "LEQUAL",
              GL_GREATER: "GREATER", GL_NOTEQUAL: "NOTEQUAL", GL_GEQUAL: "GEQUAL", GL_ALWAYS: "ALWAYS"}


def _alpha_probe(func: int, ref: float, alpha: float):
    def scene():
        _ortho()
        glEnable(GL_ALPHA_TEST)
        glAlphaFunc(func, ref)
        glColor4f(1.0, 0.5, 0.0, alpha)
        _quad(-3.0)

    return scene


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("func", list(ALPHA_EQUAL_PASSES), ids=lambda f: FUNC_NAMES.get(f, hex(f)))
def test_alpha_test_each_function(render, backend, func):
    got = _centre(render(backend, _alpha_probe(func, 0.5, 0.5), SIZE))
    drawn = np.array([255, 128, 0, 128])
    background = np.floor(np.array(CLEAR) * 255 + 0.5)
    expected = drawn if ALPHA_EQUAL_PASSES[func] else background
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("func, ref, alpha, passes", [
    (GL_LESS, 0.501, 0.5, False),  # 0.5 < 0.501 as reals, but both are 128 in 8 bits
    (GL_EQUAL, 0.501, 0.5, True),
    (GL_LESS, 0.5, 0.498, True),  # 127 < 128
    (GL_GREATER, 2.0, 1.0, False),  # ref clamps to 1
    (GL_LESS, -1.0, 0.0, False),  # ref clamps to 0
    (GL_GEQUAL, -1.0, 0.0, True),
    # 0.3 is 76.5 steps in float32: a tie, which llvmpipe rounds to even (76); GL leaves ties open
    (GL_GEQUAL, 0.3, 76 / 255, True),
    (GL_LESS, 0.3, 76 / 255, False),
    (GL_GREATER, 0.3, 77 / 255, True),
])
def test_alpha_test_compares_8_bit_values(render, backend, func, ref, alpha, passes):
    got = _centre(render(backend, _alpha_probe(func, ref, alpha), SIZE))
    background = np.floor(np.array(CLEAR) * 255 + 0.5)
    assert (got != background).any() == passes, got


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("blend", [False, True])
def test_failing_fragments_write_no_depth(render, backend, blend):
    """A near quad that fails the alpha test leaves depth alone: a farther quad drawn
    afterwards shows (green), with or without blending."""

    def scene():
        _ortho()
        glEnable(GL_DEPTH_TEST)
        if blend:
            glEnable(GL_BLEND)
            glBlendFunc(GL_ONE, GL_ZERO)
        glEnable(GL_ALPHA_TEST)
        glAlphaFunc(GL_GREATER, 0.5)
        glColor4f(1.0, 0.0, 0.0, 0.25)  # fails
        _quad(-2.0)
        glColor4f(0.0, 1.0, 0.0, 0.75)  # passes, behind
        _quad(-4.0)

    np.testing.assert_array_equal(_centre(render(backend, scene, SIZE)), [0, 255, 0, 191])


@pytest.mark.parametrize("backend", BACKENDS)
def test_alpha_test_comes_after_fog(render, backend):
    """Fog leaves alpha alone, so the test sees the fragment's alpha, and the
    passing fragment is fogged."""

    def scene():
        _ortho()
        _fog(GL_LINEAR, start=1.0, end=5.0)
        glEnable(GL_ALPHA_TEST)
        glAlphaFunc(GL_EQUAL, COLOR[3])
        glColor4f(*COLOR)
        _quad(-3.0)

    assert np.abs(_centre(render(backend, scene, SIZE)) - _fogged(0.5)).max() <= 1


# -- GL state and errors -----------------------------------------------------------------------


@pytest.fixture
def gl(contexts):
    ctx = contexts.get("cpu", 8, 8)
    ctx.make_current()
    ctx.reset_state()
    yield ctx
    ctx.reset_state()


def _fog_state() -> tuple:
    return (glGetIntegerv(GL_FOG_MODE), float(glGetFloatv(GL_FOG_DENSITY)), float(glGetFloatv(GL_FOG_START)),
            float(glGetFloatv(GL_FOG_END)), tuple(glGetFloatv(GL_FOG_COLOR)), float(glGetFloatv(GL_FOG_INDEX)),
            glIsEnabled(GL_FOG))


def _alpha_state() -> tuple:
    return glGetIntegerv(GL_ALPHA_TEST_FUNC), float(glGetFloatv(GL_ALPHA_TEST_REF)), glIsEnabled(GL_ALPHA_TEST)


def test_defaults(gl):
    assert _fog_state() == (GL_EXP, 1.0, 0.0, 1.0, (0.0, 0.0, 0.0, 0.0), 0.0, False)
    assert _alpha_state() == (GL_ALWAYS, 0.0, False)
    state = gl.tracker.render_state()
    assert (state.fog, state.fog_mode, state.fog_density, state.fog_start, state.fog_end) == (False, GL_EXP, 1.0, 0.0, 1.0)
    assert (state.alpha_test, state.alpha_func, state.alpha_ref) == (False, GL_ALWAYS, 0.0)
    assert GL_FOG not in defaults.INERT_CAPABILITIES and GL_ALPHA_TEST not in defaults.INERT_CAPABILITIES


def test_setters_and_queries(gl):
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_DENSITY, 0.25)
    glFogfv(GL_FOG_START, [2.0])
    glFogi(GL_FOG_END, 7)
    glFogfv(GL_FOG_COLOR, (0.5, 0.25, 1.0, 0.75))
    glFogf(GL_FOG_INDEX, 3.0)
    glEnable(GL_FOG)
    assert glGetError() == GL_NO_ERROR
    assert _fog_state() == (GL_LINEAR, 0.25, 2.0, 7.0, (0.5, 0.25, 1.0, 0.75), 3.0, True)
    glFogiv(GL_FOG_COLOR, (2**31 - 1, 0, 2**31 - 1, -(2**31)))
    # -2^31 maps to -1, then GL clamps the fog colour to [0, 1] (Mesa: glFogfv((2, -1, .5, 1)) reads (1, 0, .5, 1))
    assert np.allclose(glGetFloatv(GL_FOG_COLOR), (1.0, 2**-32, 1.0, 0.0), atol=1e-6)
    glFogiv(GL_FOG_MODE, [GL_EXP2])
    assert glGetIntegerv(GL_FOG_MODE) == GL_EXP2
    glAlphaFunc(GL_GEQUAL, 0.25)
    glEnable(GL_ALPHA_TEST)
    assert _alpha_state() == (GL_GEQUAL, 0.25, True)
    glAlphaFunc(GL_LESS, 1.5)
    assert _alpha_state()[:2] == (GL_LESS, 1.0)
    glAlphaFunc(GL_LESS, -0.5)
    assert _alpha_state()[:2] == (GL_LESS, 0.0)
    state = gl.tracker.render_state()
    assert state.fog and state.fog_mode == GL_EXP2 and state.alpha_test and state.alpha_func == GL_LESS
    assert glGetError() == GL_NO_ERROR


@pytest.mark.parametrize("call, error", [
    (lambda: glFogf(GL_FOG_DENSITY, -0.5), GL_INVALID_VALUE),
    (lambda: glFogfv(GL_FOG_DENSITY, [-1.0]), GL_INVALID_VALUE),
    (lambda: glFogi(GL_FOG_MODE, GL_FOG), GL_INVALID_ENUM),
    (lambda: glFogf(GL_FOG_MODE, 0.5), GL_INVALID_ENUM),
    (lambda: glFogi(GL_FOG_MODE, GL_LINEAR + 1), GL_INVALID_ENUM),
    (lambda: glFogf(GL_FOG, 1.0), GL_INVALID_ENUM),
    (lambda: glFogf(GL_FOG_COLOR, 1.0), GL_INVALID_ENUM),
    (lambda: glFogi(GL_FOG_COLOR, 1), GL_INVALID_ENUM),
    (lambda: glFogfv(GL_ALPHA_TEST_REF, [0.5]), GL_INVALID_ENUM),
    (lambda: glAlphaFunc(GL_FOG, 0.5), GL_INVALID_ENUM),
    (lambda: glAlphaFunc(GL_ZERO, 0.5), GL_INVALID_ENUM),
], ids=["density<0", "densityv<0", "mode-enum", "mode-float", "mode-linear+1", "pname", "color-scalar",
        "colori-scalar", "pname-alpha", "alpha-func", "alpha-zero"])
def test_errors_change_nothing(gl, call, error):
    before = (_fog_state(), _alpha_state())
    call()
    assert glGetError() == error
    assert glGetError() == GL_NO_ERROR
    assert (_fog_state(), _alpha_state()) == before


@pytest.mark.parametrize("call", [
    lambda: glFogf(GL_FOG_DENSITY, 0.5), lambda: glFogi(GL_FOG_MODE, GL_LINEAR),
    lambda: glFogfv(GL_FOG_COLOR, (1.0, 1.0, 1.0, 1.0)), lambda: glFogiv(GL_FOG_END, [3]),
    lambda: glAlphaFunc(GL_LESS, 0.5),
], ids=["glFogf", "glFogi", "glFogfv", "glFogiv", "glAlphaFunc"])
def test_between_begin_end_is_invalid_operation(gl, call):
    before = (_fog_state(), _alpha_state())
    glBegin(GL_TRIANGLES)
    call()
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert (_fog_state(), _alpha_state()) == before


def test_push_pop_attrib(gl):
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogfv(GL_FOG_COLOR, (0.1, 0.2, 0.3, 0.4))
    glAlphaFunc(GL_GREATER, 0.25)
    fog0, alpha0 = _fog_state(), _alpha_state()
    glPushAttrib(GL_FOG_BIT)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP2)
    glFogf(GL_FOG_START, 9.0)
    glFogfv(GL_FOG_COLOR, (1.0, 1.0, 1.0, 1.0))
    glAlphaFunc(GL_LESS, 0.75)  # not in the fog group
    glPopAttrib()
    assert _fog_state() == fog0
    assert _alpha_state()[:2] == (GL_LESS, 0.75)
    glAlphaFunc(GL_GREATER, 0.25)
    glPushAttrib(GL_COLOR_BUFFER_BIT)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_NEVER, 1.0)
    glPopAttrib()
    assert _alpha_state() == alpha0
    glPushAttrib(GL_ENABLE_BIT)
    glEnable(GL_FOG)
    glEnable(GL_ALPHA_TEST)
    glPopAttrib()
    assert not glIsEnabled(GL_FOG) and not glIsEnabled(GL_ALPHA_TEST)
    assert glGetError() == GL_NO_ERROR


def test_display_lists_record_fog_and_alpha_func(gl):
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_END, 4.0)
    glAlphaFunc(GL_GEQUAL, 0.5)
    glEndList()
    assert _fog_state()[0] == GL_EXP and _alpha_state()[0] == GL_ALWAYS  # compiled, not run
    glCallList(name)
    assert _fog_state()[0] == GL_LINEAR and float(glGetFloatv(GL_FOG_END)) == 4.0
    assert _alpha_state()[:2] == (GL_GEQUAL, 0.5)
    assert glGetError() == GL_NO_ERROR


# -- image comparisons --------------------------------------------------------------------------


def _perspective(fog_mode: int | None, **params) -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(*CLEAR)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    if fog_mode is not None:
        _fog(fog_mode, **params)


def _lit() -> None:
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.4, 0.6, 1.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.9, 0.6, 0.3, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0)


def _texture(alpha_ramp: bool = False) -> None:
    """A 16x16 RGBA texture: rgb varies with s and t; alpha is 255 or, with ``alpha_ramp``,
    runs through 0..255 (texel (i, j) has alpha (16 j + i), 128 at (0, 8))."""
    i, j = np.meshgrid(np.arange(16), np.arange(16))
    texels = np.zeros((16, 16, 4), np.uint8)
    texels[..., 0] = 40 + 12 * i
    texels[..., 1] = 220 - 10 * j
    texels[..., 2] = np.where((i + j) % 2 == 0, 200, 60)
    texels[..., 3] = (16 * j + i) if alpha_ramp else 255
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.tobytes())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)


def _tilted_quad(half: float = 1.6) -> None:
    """A textured quad receding from z = -3 (bottom) to z = -9 (top), inside the view."""
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.6, 0.8)
    for (s, t), (x, y, z) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                                 ((-half, -1.4, -3.0), (half, -1.4, -3.0), (half, 1.6, -9.0), (-half, 1.6, -9.0))):
        glTexCoord2f(s, t)
        glVertex3f(x, y, z)
    glEnd()


def _sphere(z: float = -6.0) -> None:
    glPushMatrix()
    glTranslatef(0.0, 0.0, z)
    quad = gluNewQuadric()
    gluSphere(quad, 1.6, 32, 20)
    gluDeleteQuadric(quad)
    glPopMatrix()


def fog_linear_lit_sphere():
    _perspective(GL_LINEAR, start=4.5, end=7.5)
    _lit()
    _sphere()


def fog_exp_textured_plane():
    _perspective(GL_EXP, density=0.18)
    glColor4f(1.0, 0.9, 0.8, 1.0)
    _texture()
    _tilted_quad()


def fog_exp2_lit_textured_separate_specular():
    _perspective(GL_EXP2, density=0.16)
    _lit()
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.5, 0.4, 0.3, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.35, 0.35, 0.35, 1.0))
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    _texture()
    _tilted_quad()
    _sphere(-7.0)


def fog_separate_specular_saturated():
    """The colour sum exceeds 1 in the highlight: GL clamps it before fog, Mesa does not."""
    _perspective(GL_EXP2, density=0.16)
    _lit()
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    _texture()
    _sphere(-7.0)


def fog_linear_flat_shaded():
    _perspective(GL_LINEAR, start=3.0, end=9.0)
    _lit()
    glShadeModel(GL_FLAT)
    _sphere()


FOG_SCENES = {f.__name__: f for f in (
    fog_linear_lit_sphere, fog_exp_textured_plane, fog_exp2_lit_textured_separate_specular,
    fog_separate_specular_saturated, fog_linear_flat_shaded)}

#: scenes where Mesa 22.3.6 measurably departs from GL 2.1 (compared with the CPU reference only)
MESA_QUIRKS = {
    "fog_separate_specular_saturated": (
        "Mesa fogs the unclamped colour sum (primary + separate specular); GL 2.1 section 3.9 clamps "
        "it to [0, 1] before fog (test_colour_sum_is_clamped_before_fog measures it)"),
}


def _alpha_scene(func: int):
    def scene():
        _perspective(None)
        glEnable(GL_ALPHA_TEST)
        glAlphaFunc(func, 0.5)  # 128 in 8 bits: one texel (0, 8) has exactly that alpha
        glColor4f(1.0, 1.0, 1.0, 1.0)
        _texture(alpha_ramp=True)
        _tilted_quad()
        # behind, untextured: shows where the quad's fragments failed (and wrote no depth)
        glDisable(GL_TEXTURE_2D)
        glDisable(GL_ALPHA_TEST)
        glColor4f(0.3, 0.3, 0.9, 1.0)
        glBegin(GL_QUADS)
        for x, y in ((-3.0, -3.0), (3.0, -3.0), (3.0, 3.0), (-3.0, 3.0)):
            glVertex3f(x, y, -12.0)
        glEnd()

    scene.__name__ = f"alpha_{FUNC_NAMES[func]}"
    return scene


ALPHA_SCENES = {s.__name__: s for s in (_alpha_scene(f) for f in ALPHA_EQUAL_PASSES)}


def fog_and_alpha_test():
    _perspective(GL_LINEAR, start=3.0, end=10.0)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GEQUAL, 0.3)
    _texture(alpha_ramp=True)
    _tilted_quad()


IMAGE_SCENES = {**FOG_SCENES, **ALPHA_SCENES, "fog_and_alpha_test": fog_and_alpha_test}


@pytest.fixture(scope="module")
def drawn(render):
    cache: dict = {}

    def get(backend: str, name: str):
        if (backend, name) not in cache:
            rendered = render(backend, IMAGE_SCENES[name], IMAGE_SIZE)
            if isinstance(rendered, str):
                pytest.skip(rendered)
            assert glGetError() == GL_NO_ERROR
            cache[backend, name] = rendered.image
        return cache[backend, name]

    return get


def _covered(image: np.ndarray) -> np.ndarray:
    return (image != np.floor(np.array(CLEAR) * 255 + 0.5).astype(np.uint8)).any(axis=2)


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=[pytest.mark.xfail(strict=True, reason=MESA_QUIRKS[n])] if n in MESA_QUIRKS else [])
    for n in IMAGE_SCENES])
def test_gpu_matches_mesa(drawn, image_compare, name):
    expected, actual = drawn("legacy", name), drawn("egl", name)
    assert _covered(expected).mean() > 0.1, "the scene draws little"
    image_compare(expected, actual, name="mesa", **MESA_TOL)


@pytest.mark.parametrize("name", list(IMAGE_SCENES))
def test_gpu_matches_cpu_reference(drawn, image_compare, name):
    expected, actual = drawn("cpu", name), drawn("egl", name)
    cov_e, cov_a = _covered(expected), _covered(actual)
    report = image_compare(expected, actual, name="cpu", mask_edges=True, coverage=(cov_e, cov_a),
                           mask=~(cov_e & cov_a), **CPU_TOL)
    assert report.compared > 0.5 * cov_e.sum(), f"only {report.compared} of {cov_e.sum()} covered pixels compared"


def test_fog_scenes_are_fogged(drawn, render):
    """Guard: each fog scene differs clearly from the same scene drawn without fog."""
    for name, fn in FOG_SCENES.items():
        FOG_ON[0] = False
        try:
            bare = render("egl", fn, IMAGE_SIZE).image.astype(int)
        finally:
            FOG_ON[0] = True
        assert np.abs(drawn("egl", name).astype(int) - bare).max() > 40, name


def test_fog_color_is_clamped(gl):
    glFogfv(GL_FOG_COLOR, (2.0, -1.0, 0.5, 1.0))
    assert glGetError() == GL_NO_ERROR
    assert np.allclose(glGetFloatv(GL_FOG_COLOR), (1.0, 0.0, 0.5, 1.0))
