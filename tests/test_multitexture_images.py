"""Issue 13's acceptance: the GL 1.3-1.4 texture-state corpus (tests/multitexture_scenes.py)
on the GPU shaders vs Mesa's fixed function vs the CPU reference.

* **GPU vs legacy** (Mesa's fixed function replaying the frame): 1 LSB, 0.1% of pixels over.
* **GPU vs Mesa from GL calls**: the scene's own GL calls on a fresh Mesa compatibility
  context (so Mesa, not glfixed's tracker, keeps the units, the combiner state, the eye
  planes, the raster position, and libGLU builds gluBuild3DMipmaps' levels).  Same tolerance.
* **GPU vs CPU reference** (another rasterizer): 2 LSB on the covered interior away from
  silhouettes, 0.5% over.

Scenes with a measured Mesa deviation from the spec are compared with the CPU reference
only (``mesa_quirk``), and their Mesa comparisons are expected to fail (strict xfail).
Also here: the corpus compiles a bounded number of programs and changing a number
(colours, scales, biases, planes) compiles none.
"""

from __future__ import annotations

from functools import partial

import glfixed.contexts.compat  # noqa: F401  (before anything imports OpenGL.GL)
import oracles

import numpy as np
import pytest

import glfixed
from scene_images import SceneImages, on_fresh_mesa

import multitexture_scenes as ms

CASES = ms.CASES
SIZE = ms.SIZE
MESA_TOL = {"atol": 1, "max_fraction": 0.001}
CPU_TOL = {"atol": 2, "max_fraction": 0.005}


@pytest.fixture(scope="module")
def renderer():
    r = SceneImages(SIZE, CASES, ms.glfixed_namespace())
    yield r
    r.release()


def mesa_direct(scene) -> np.ndarray:
    """``scene`` issued as real GL calls on a fresh Mesa compatibility context; row 0 at the bottom."""
    return on_fresh_mesa(scene, SIZE, ms.pyopengl_namespace())


def covered(image: np.ndarray) -> np.ndarray:
    background = np.rint(np.asarray(ms.CLEAR) * 255).astype(np.uint8)
    return (image != background).any(axis=2)


def _mesa_params():
    for name, case in CASES.items():
        marks = [pytest.mark.xfail(strict=True, reason=f"measured Mesa deviation: {case.mesa_quirk}")] \
            if case.mesa_quirk else []
        yield pytest.param(name, id=name, marks=marks)


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", list(_mesa_params()))
def test_gpu_matches_mesa_fixed_function(renderer, image_compare, name):
    expected = renderer.scene("legacy", name)
    actual = renderer.scene("egl", name)
    assert covered(actual).mean() > 0.1, f"{name} drew (almost) nothing"
    image_compare(expected, actual, name="1lsb", **MESA_TOL)


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", list(_mesa_params()))
def test_gpu_matches_mesa_from_gl_calls(renderer, image_compare, name):
    if CASES[name].direct_mesa_skip:
        pytest.skip(CASES[name].direct_mesa_skip)
    expected = mesa_direct(CASES[name].scene)
    actual = renderer.scene("egl", name)
    image_compare(expected, actual, name="1lsb", **MESA_TOL)


@pytest.mark.parametrize("name", list(CASES))
def test_gpu_matches_cpu_reference(renderer, image_compare, name):
    cpu, gpu = renderer.scene("cpu", name), renderer.scene("egl", name)
    cov_cpu, cov_gpu = covered(cpu), covered(gpu)
    report = image_compare(cpu, gpu, mask_edges=True, coverage=(cov_cpu, cov_gpu), mask=~(cov_cpu & cov_gpu),
                           **CPU_TOL)
    assert report.compared > 0.5 * cov_cpu.sum(), f"only {report.compared} of {cov_cpu.sum()} covered pixels compared"


@pytest.mark.needs("legacy")
def test_negative_fog_coordinates_are_mesas_quirk(renderer):
    """The quirk the corpus names is real: Mesa's picture equals fog with |c| (measured), and
    glfixed's with c differs from it."""
    def absolute(g):
        ms.negative_fog_coord_scene(g)  # the same scene with |c|: draw it again on top
        def extra(g, k):
            g.glFogCoordf(abs((-4.0, -1.0, 5.0, 2.0)[k]))
        ms.quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={}, extra=extra)

    mesa = mesa_direct(ms.negative_fog_coord_scene)
    np.testing.assert_allclose(mesa.astype(int), mesa_direct(absolute).astype(int), atol=1)
    assert np.abs(renderer.scene("egl", "fog-coord-negative").astype(int) - mesa.astype(int)).max() > 8


@pytest.mark.needs("legacy")
def test_draw_pixels_units_are_mesas_quirk(renderer):
    """The draw-pixels quirk is real: Mesa's picture does not move with unit 1's raster
    coordinates (it equals the one at (0, 0)); glfixed's follows GL 2.1 section 3.6.5, checked
    at one pixel by hand: image texel x unit 0's texel (at (0.4, 0.6)), plus unit 1's (0.85, 0.1)."""
    mesa = mesa_direct(ms.draw_pixels_scene)
    np.testing.assert_array_equal(mesa, mesa_direct(partial(ms.draw_pixels_scene, unit1=(0.0, 0.0))))
    image = (ms.rgba_texels(24, 24, seed=133) // 2 + 64).astype(np.uint8)[19, 22] / 255.0
    image[3] = 1.0
    t0, t1 = ms.rgba_texels(4, 4, seed=131)[2, 1] / 255.0, ms.rgba_texels(4, 4, seed=132)[0, 3] / 255.0
    rgb = np.clip(image[:3] * t0[:3] + t1[:3], 0.0, 1.0)  # MODULATE, then ADD (GL 2.1 table 3.22)
    alpha = image[3] * t0[3] * t1[3]
    expected = np.rint(np.append(rgb, alpha) * 255.0)
    for backend in ("egl", "cpu"):
        got = renderer.scene(backend, "draw-pixels-two-units")[35, 38].astype(int)  # the raster position is (16, 16)
        np.testing.assert_allclose(got, expected, atol=1, err_msg=backend)
    assert np.abs(mesa[35, 38].astype(int) - expected).max() > 8


# -- the scenes test what they claim ---------------------------------------------------------------
def test_combine_scenes_draw_distinct_pictures(renderer):
    """Guard against vacuous comparisons: every function x source scene of the corpus draws its own
    picture, and in each the four operand quads differ from one another."""
    names = [n for n in CASES if n.startswith("combine-rgb-")]
    images = {n: renderer.scene("egl", n) for n in names}
    assert len({img.tobytes() for img in images.values()}) == len(names)
    for name, img in images.items():
        quads = [img[16 + 32 * (k // 2) - 6: 16 + 32 * (k // 2) + 6, 16 + 32 * (k % 2) - 6: 16 + 32 * (k % 2) + 6]
                 for k in range(4)]
        assert len({q.tobytes() for q in quads}) == 4, f"{name}: two operands drew the same quad"


def test_cube_faces_show_their_own_face(renderer):
    """Each face scene shows that face: its mean colour is nearest that face's colour cast
    (the scene's directions point into it; the faces' images differ)."""
    casts = np.array([(255, 90, 90), (90, 255, 90), (90, 90, 255), (255, 255, 90), (90, 255, 255), (255, 90, 255)])
    for face in range(6):
        mean = renderer.scene("egl", f"cube-face{face}-NEAREST")[8:56, 8:56, :3].reshape(-1, 3).mean(axis=0)
        nearest = int(np.argmin(np.linalg.norm((casts + 128) / 2 - mean, axis=1)))
        assert nearest == face, f"face {face} scene looks like face {nearest} ({mean.round()})"


def test_lod_settings_move_the_levels(renderer):
    """Each level-of-detail setting changes which levels the floor shows."""
    pictures = {s: renderer.scene("egl", f"lod-{s}").tobytes() for s in ms.LOD_SETTINGS}
    plain = renderer.draw("egl", "lod-plain", partial(_plain_lod, renderer.g))
    assert len(set(pictures.values()) | {plain.tobytes()}) == len(pictures) + 1


def _plain_lod(g):
    ms.setup(g)
    ms.level_texture(g)
    ms._floor(g)


def test_color_sum_adds_the_secondary_colour(renderer):
    on, off = (renderer.scene("egl", f"secondary-color-{k}").astype(int) for k in ("sum", "off"))
    assert (on[..., :3] >= off[..., :3]).all() and (on[..., :3] - off[..., :3]).max() > 60


# -- programs: structural keys --------------------------------------------------------------------------
def test_corpus_program_count_and_numbers_compile_nothing():
    """The corpus compiles one program per distinct structural state (counted and reported);
    changing a number compiles none."""
    from glfixed.backends.gpu import program_key

    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    ctx.hold_commands()  # each scene's draws stay pending until its flush, to be counted
    try:
        g = ms.glfixed_namespace()
        keys, draws = set(), 0
        for case in CASES.values():
            ctx.reset_state()
            case.scene(g)
            states = [c.state for c in ctx.tracker.pending_commands() if type(c).__name__ == "Draw"]
            keys |= {program_key(state) for state in states}
            draws += len(states)
            ctx.flush()
        built = ctx.backend.stats["programs_built"]
        print(f"\nthe corpus's {len(CASES)} scenes ({draws} draws) compiled {built} programs: {len(keys)} for "
              f"draws, {built - len(keys)} for pixel rectangles")
        assert built == len(ctx.backend._programs)  # none compiled twice
        assert len(keys) <= built <= len(keys) + 2 and built < draws

        def changed_numbers(colour, scale, bias, plane):
            ctx.reset_state()
            ms.setup(g)
            ms._combine_units(g)
            g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, colour)
            g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_RGB_SCALE, scale)
            g.glTexEnvf(g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS, bias)
            g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, plane)
            g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
            g.glEnable(g.GL_TEXTURE_GEN_S)
            ms.quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: ms.UNIT_ST, 1: ms.UNIT_ST})
            ctx.flush()
            return ctx.backend.stats["programs_built"]

        first = changed_numbers((0.1, 0.2, 0.3, 0.4), 2.0, 0.5, (1.0, 0.0, 0.0, 0.0))
        again = changed_numbers((0.9, 0.5, 0.1, 0.7), 4.0, -1.5, (0.5, 0.5, 0.0, 0.2))
        assert again == first, "a texture environment colour, scale, bias or plane change compiled a program"
    finally:
        ctx.release()


# -- the combiner's equations by hand ---------------------------------------------------------------------
PRIMARY = np.array([0.8, 0.35, 0.6, 0.9])
TEXEL0 = np.array([40, 200, 120, 160]) / 255.0
TEXEL1 = np.array([230, 90, 20, 60]) / 255.0
CONSTANT = np.array([0.25, 0.5, 0.75, 0.4])


def _by_hand(function: str, scale: float, alpha_scale: float) -> np.ndarray:
    """GL 2.1 table 3.20 with Arg0 = unit 1's texel, Arg1 = PREVIOUS (primary x texel 0, MODULATE),
    Arg2 = the constant's alpha; RGB and alpha by the same function (alpha: SUBTRACT for DOT3)."""
    a0, a1 = TEXEL1, PRIMARY * TEXEL0
    a2 = np.full(4, CONSTANT[3])
    results = {
        "REPLACE": a0, "MODULATE": a0 * a1, "ADD": a0 + a1, "ADD_SIGNED": a0 + a1 - 0.5,
        "INTERPOLATE": a0 * a2 + a1 * (1.0 - a2), "SUBTRACT": a0 - a1,
    }
    if function.startswith("DOT3"):
        dot = 4.0 * np.sum((a0[:3] - 0.5) * (a1[:3] - 0.5))
        rgb = np.full(3, dot)
        alpha = dot if function == "DOT3_RGBA" else (a0 - a1)[3]
    else:
        rgb, alpha = results[function][:3], results[function][3]
    return np.clip(np.append(rgb * scale, alpha * alpha_scale), 0.0, 1.0)


def _hand_scene(g, function: str, scale: float, alpha_scale: float) -> None:
    ms.setup(g)
    ms.texture_2d(g, 0, np.array([[np.rint(TEXEL0 * 255)]], np.uint8), mode=g.GL_MODULATE)
    ms.texture_2d(g, 1, np.array([[np.rint(TEXEL1 * 255)]], np.uint8), mode=g.GL_COMBINE)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, CONSTANT)
    alpha = function if function in ms.ALPHA_FUNCTIONS else "SUBTRACT"
    for channel, f in (("RGB", function), ("ALPHA", alpha)):
        g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_COMBINE_{channel}"), getattr(g, f"GL_{f}"))
        for p, (source, rgb_op, alpha_op) in enumerate(ms.FIXED_ARGUMENTS):
            g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_SOURCE{p}_{channel}"), getattr(g, f"GL_{source}"))
            g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_OPERAND{p}_{channel}"),
                        getattr(g, f"GL_{rgb_op if channel == 'RGB' else alpha_op}"))
    g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_RGB_SCALE, scale)
    g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_ALPHA_SCALE, alpha_scale)
    ms.quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: ms.UNIT_ST, 1: ms.UNIT_ST}, colors=[tuple(PRIMARY)] * 4)


@pytest.mark.parametrize("scale, alpha_scale", [(1.0, 1.0), (2.0, 4.0)])
@pytest.mark.parametrize("function", ms.RGB_FUNCTIONS)
@pytest.mark.parametrize("backend", ["egl", "cpu"])
def test_combiner_equals_the_equations(renderer, backend, function, scale, alpha_scale):
    key = f"hand-{function}-{scale}-{alpha_scale}"
    image = renderer.draw(backend, key, partial(_hand_scene, renderer.g, function, scale, alpha_scale))
    expected = np.rint(_by_hand(function, scale, alpha_scale) * 255.0)
    np.testing.assert_allclose(image[32, 32].astype(float), expected, atol=1)


# -- the examples -------------------------------------------------------------------------------------------
def _example(stem: str):
    import importlib.util
    import sys
    from pathlib import Path

    examples = Path(__file__).resolve().parent.parent / "examples"
    if str(examples) not in sys.path:
        sys.path.insert(0, str(examples))  # cube_environment_map imports environment_map
    spec = importlib.util.spec_from_file_location(f"_multitexture_{stem}", examples / f"{stem}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _example_half(module, half: str) -> None:
    module.init()
    glfixed.gl.glClear(glfixed.gl.GL_COLOR_BUFFER_BIT | glfixed.gl.GL_DEPTH_BUFFER_BIT)
    glfixed.gl.glViewport(0, 0, SIZE, SIZE)
    if half == "cube":
        module.cube_mapped(module.view())
    else:
        module.glLoadIdentity()
        module.gluLookAt(0.0, -1.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        getattr(module, half)()


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("stem, half", [("bump_map", "dot3"), ("cube_environment_map", "cube")])
def test_example_fixed_function_halves_match_mesa(renderer, image_compare, stem, half):
    """The GL 1.3 half of each example (the DOT3 combiner; the cube map) on Mesa's fixed function."""
    module = _example(stem)
    draw = partial(_example_half, module, half)
    expected, actual = renderer.draw("legacy", f"{stem}-{half}", draw), renderer.draw("egl", f"{stem}-{half}", draw)
    assert covered(actual).mean() > 0.2
    image_compare(expected, actual, name="1lsb", **MESA_TOL)


def test_dot3_and_per_fragment_bumps_agree(renderer):
    """The example's two halves show the same diffuse term n.l x colour from the same bumps:
    their pictures correlate closely (the normals come from central differences of one height map
    on the left, Blinn's perturbation on the right)."""
    module = _example("bump_map")
    left = renderer.draw("egl", "bump-dot3", partial(_example_half, module, "dot3"))[..., :3].astype(float)
    right = renderer.draw("egl", "bump-fragment", partial(_example_half, module, "per_fragment"))[..., :3].astype(float)
    background = np.rint(np.array([0.1, 0.1, 0.15]) * 255.0)  # the example's clear colour
    inside = (left != background).any(axis=2) & (right != background).any(axis=2)
    assert inside.mean() > 0.3
    correlation = np.corrcoef(left[inside].sum(axis=1), right[inside].sum(axis=1))[0, 1]
    print(f"\nDOT3 vs per-fragment bump mapping: correlation {correlation:.3f}")
    assert correlation > 0.9, correlation
