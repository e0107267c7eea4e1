"""Issue 4's image acceptance tests for texturing: GPU shaders vs Mesa's fixed
function vs the numpy CPU reference, on the scenes of tests/texture_scenes.py
and the textbook's examples 7-4, 7-5 and 7-6.

Three comparisons per scene:

* **GPU vs legacy** (Mesa's own fixed function replaying the same frame, same
  llvmpipe rasterizer): 99.9% of pixels within 1 LSB; scenes that are unlit,
  one constant colour, all-NEAREST and REPLACE/DECAL must be exact.
* **GPU vs Mesa from GL calls**: the same scene's GL calls issued directly on a
  fresh Mesa compatibility context (OpenGL.GL/GLU), so Mesa -- not glfixed's
  tracker -- transforms eye planes, builds the matrices and (for
  gluBuild2DMipmaps) the system libGLU builds the mipmaps.  Same tolerance.
* **GPU vs CPU reference** (a different rasterizer): pixels inside the covered
  area, away from silhouettes, within 2 LSB; at most 0.5% of them over.

DECAL on ALPHA/LUMINANCE/LUMINANCE_ALPHA/INTENSITY is undefined in GL; Mesa
passes the fragment colour through, which is what is compared (and
:func:`test_decal_on_non_rgb_formats_passes_the_fragment_colour` checks it).
"""

from __future__ import annotations

import importlib.util
import sys
from functools import partial
from pathlib import Path

import glfixed.contexts.compat  # noqa: F401  (before anything imports OpenGL.GL)
import oracles

import numpy as np
import pytest

import glfixed
from scene_images import SceneImages, on_fresh_mesa

import texture_scenes as ts

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ("ex7_4_checker_quads", "ex7_5_earth_sphere", "ex7_6_textured_cube")
CASES = ts.CASES
SIZE = ts.SIZE

#: same rasterizer (llvmpipe): 1 LSB, 0.1% of pixels allowed over
MESA_TOL = {"atol": 1, "max_fraction": 0.001}
#: different rasterizer: 2 LSB, 0.5% of the covered interior allowed over
CPU_TOL = {"atol": 2, "max_fraction": 0.005}

#: cases the direct Mesa run cannot decide, and why
DIRECT_MESA_SKIPS = {
    "mipmaps-generate": (
        "glGenerateMipmap's filter is implementation-dependent (GL 3.0 3.8.8, 'a box filter is "
        "recommended'): glfixed box-filters each level and rounds; Mesa 22.3.6 llvmpipe blits with "
        "bilinear sampling, measured 1 LSB off the rounded box per level (3 LSB by level 6). The "
        "frame replay (test_gpu_matches_mesa_fixed_function) compares this scene on glfixed's levels."
    ),
}

needs_mesa = pytest.mark.needs("legacy")


# -- contexts and rendering ---------------------------------------------------------------
@pytest.fixture(scope="module")
def renderer():
    r = SceneImages(SIZE, CASES, ts.glfixed_namespace())
    yield r
    r.release()


def mesa_direct(scene) -> np.ndarray:
    """``scene`` issued as real GL calls on a fresh Mesa compatibility context; row 0 at the bottom."""
    return on_fresh_mesa(scene, SIZE, ts.pyopengl_namespace())


def covered(image: np.ndarray, clear: tuple[float, ...]) -> np.ndarray:
    """Pixels that differ from the clear colour: what the scene drew on."""
    background = np.rint(np.asarray(clear) * 255).astype(np.uint8)
    return (image != background).any(axis=2)


CLEAR = np.array((0.15, 0.2, 0.25, 0.0))


def level_map(image: np.ndarray) -> np.ndarray:
    """(H, W) int: which mipmap level of :func:`texture_scenes.explicit_levels` each pixel
    shows (its colours are unique per level), -1 for other colours."""
    out = np.full(image.shape[:2], -1)
    for k, pair in enumerate(ts.LEVEL_COLORS):
        for color in pair:
            out[(image == np.array(color, np.uint8)).all(axis=2)] = k
    return out


#: minification without mipmaps is compared with the CPU reference only where
#: the footprint is at most 16 texels a pixel (the mipmapped picture's level < 5);
#: beyond, the texel a pixel samples is an aliased point fixed by float rounding
ALIASED_MAX_LEVEL = 5


def compare_with_cpu(image_compare, cpu: np.ndarray, gpu: np.ndarray, clear=CLEAR,
                     extra_mask: np.ndarray | None = None):
    """The GPU-vs-reference rule: the covered interior only, silhouettes of either image masked."""
    cov_cpu, cov_gpu = covered(cpu, clear), covered(gpu, clear)
    leave_out = ~(cov_cpu & cov_gpu)
    if extra_mask is not None:
        leave_out |= extra_mask
    report = image_compare(cpu, gpu, mask_edges=True, coverage=(cov_cpu, cov_gpu), mask=leave_out, **CPU_TOL)
    # guard against an empty comparison: most of what was drawn must be compared
    assert report.compared > 0.5 * cov_cpu.sum(), f"only {report.compared} of {cov_cpu.sum()} covered pixels compared"
    return report


# -- the scenes ----------------------------------------------------------------------------
@needs_mesa
@pytest.mark.parametrize("name", list(CASES))
def test_gpu_matches_mesa_fixed_function(renderer, image_compare, name):
    expected = renderer.scene("legacy", name)
    actual = renderer.scene("egl", name)
    image_compare(expected, actual, name="1lsb", **MESA_TOL)
    if CASES[name].exact:
        image_compare(expected, actual, name="exact", atol=0)


@needs_mesa
@pytest.mark.parametrize("name", list(CASES))
def test_gpu_matches_mesa_from_gl_calls(renderer, image_compare, name):
    if name in DIRECT_MESA_SKIPS:
        pytest.skip(DIRECT_MESA_SKIPS[name])
    expected = mesa_direct(CASES[name].scene)
    actual = renderer.scene("egl", name)
    image_compare(expected, actual, name="1lsb", **MESA_TOL)
    if CASES[name].exact:
        image_compare(expected, actual, name="exact", atol=0)


@pytest.mark.parametrize("name", list(CASES))
def test_gpu_matches_cpu_reference(renderer, image_compare, name):
    extra = None
    if CASES[name].aliased:
        levels = [level_map(renderer.scene(b, "min-NEAREST_MIPMAP_NEAREST")) for b in ("cpu", "egl")]
        extra = (levels[0] >= ALIASED_MAX_LEVEL) | (levels[1] >= ALIASED_MAX_LEVEL)
    compare_with_cpu(image_compare, renderer.scene("cpu", name), renderer.scene("egl", name), extra_mask=extra)


# -- the scenes test what they claim -------------------------------------------------------
@pytest.mark.parametrize("backend", ["legacy", "egl", "cpu"])
def test_decal_on_non_rgb_formats_passes_the_fragment_colour(renderer, backend):
    """GL leaves DECAL undefined for these formats; Mesa (and so glfixed) leaves Cf alone."""
    if backend == "legacy":
        oracles.need("legacy")
    bare = renderer.draw(backend, "env-untextured", partial(ts.env_scene, renderer.g, "RGB", "MODULATE", textured=False))
    for fmt in ("ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY"):
        np.testing.assert_array_equal(renderer.scene(backend, f"env-{fmt}-DECAL"), bare, err_msg=fmt)


#: (format, mode) pairs whose equations coincide (SEMANTICS.md 4), so their pictures must too
SAME_PICTURE = [
    {"env-RGB-REPLACE", "env-RGB-DECAL"},  # Ct, Af
    {"env-ALPHA-MODULATE", "env-ALPHA-BLEND", "env-ALPHA-ADD"},  # Cf, Af*At
    # DECAL on non-RGB(A): Mesa passes Cf (and Af) through
    {"env-ALPHA-DECAL", "env-LUMINANCE-DECAL", "env-LUMINANCE_ALPHA-DECAL", "env-INTENSITY-DECAL"},
]


def test_env_pairs_draw_their_own_pictures(renderer):
    """Guards against vacuous comparisons: pairs with different equations draw different images."""
    names = [n for n in CASES if n.startswith("env-") and "flat" not in n]
    group_of = {n: i for i, group in enumerate(SAME_PICTURE) for n in group}
    by_image: dict[bytes, set[str]] = {}
    for name in names:
        by_image.setdefault(renderer.scene("egl", name).tobytes(), set()).add(name)
    for same in by_image.values():
        if len(same) > 1:
            groups = {group_of.get(n, n) for n in same}
            assert len(groups) == 1 and all(n in group_of for n in same), f"these pairs draw one picture: {sorted(same)}"
    assert len(by_image) == len(names) - sum(len(g) - 1 for g in SAME_PICTURE)


def test_minified_floor_samples_several_levels(renderer):
    """NEAREST_MIPMAP_NEAREST with one colour pair per level: at least four levels show."""
    levels = set(np.unique(level_map(renderer.scene("egl", "min-NEAREST_MIPMAP_NEAREST")))) - {-1}
    assert len(levels) >= 4, f"levels seen: {sorted(levels)}"
    filters = {renderer.scene("egl", f"min-{f}").tobytes() for f in ts.MIN_FILTERS}
    assert len(filters) == len(ts.MIN_FILTERS), "two min filters drew the same picture"


def test_separate_specular_is_added_after_the_texture(renderer):
    """The highlight is white on the texture with SEPARATE_SPECULAR_COLOR, tinted without."""
    separate = renderer.scene("egl", "separate-specular").astype(int)
    single = renderer.scene("egl", "single-color-specular").astype(int)
    assert (separate[..., :3] >= single[..., :3]).all()
    assert (separate[..., :3] - single[..., :3]).max() > 64


# -- the textbook's examples ---------------------------------------------------------------
_examples: dict[str, object] = {}


def example(stem: str):
    """examples/<stem>.py imported (once) as a module; its init()/display() use glfixed.gl."""
    if stem not in _examples:
        path = ROOT / "examples" / f"{stem}.py"
        spec = importlib.util.spec_from_file_location(f"_texture_images_{stem}", path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module
        spec.loader.exec_module(module)
        _examples[stem] = module
    return _examples[stem]


def _run_example(stem: str) -> None:
    module = example(stem)
    module.init()
    if hasattr(module, "reshape"):
        module.reshape(SIZE, SIZE)
    module.display()


EXAMPLE_CLEAR = {
    "ex7_4_checker_quads": (0.8, 0.8, 1.0, 0.0),
    "ex7_5_earth_sphere": (0.0, 0.0, 0.0, 0.0),
    "ex7_6_textured_cube": (0.2, 0.2, 0.2, 0.0),
}


@needs_mesa
@pytest.mark.parametrize("stem", EXAMPLES)
def test_example_gpu_matches_mesa(renderer, image_compare, stem):
    expected = renderer.draw("legacy", stem, partial(_run_example, stem))
    actual = renderer.draw("egl", stem, partial(_run_example, stem))
    image_compare(expected, actual, **MESA_TOL)


@pytest.mark.parametrize("stem", EXAMPLES)
def test_example_gpu_matches_cpu_reference(renderer, image_compare, stem):
    cpu = renderer.draw("cpu", stem, partial(_run_example, stem))
    gpu = renderer.draw("egl", stem, partial(_run_example, stem))
    compare_with_cpu(image_compare, cpu, gpu, clear=EXAMPLE_CLEAR[stem])
