"""Every corpus scene (tests/corpus.py) drawn on every backend, and compared.

* GPU per vertex vs Mesa's own fixed function (the legacy backend, the same
  llvmpipe rasterizer): at most 0.1% of the covered pixels more than 1 LSB
  off, none more than 3 (SEMANTICS.md section 5, same rasterizer).  Scenes
  Mesa cannot draw, or only approximates, are skipped with the legacy
  backend's own reason; scenes that hit a measured Mesa quirk are expected to
  differ (strict xfail) and are tested against the CPU reference instead.
* GPU (per vertex and per fragment) vs the CPU reference (another
  rasterizer): pixels away from silhouettes within 2 LSB, at most 0.5% of the
  covered pixels further off.

"Covered" means drawn on in either image: every scene clears to alpha 0 and
draws alpha 1, so the background, which always matches, does not dilute the
shares.  Silhouette edges come from the two coverage masks; interior edges
(flat facets, texel boundaries, spot cones) are compared, since a shifted
interior edge between two rasterizers with the same fill rule is a bug.
"""

from __future__ import annotations

import pytest

from corpus import SCENES, SIZE
from glfixed import constants as C
from glfixed.gl import GL_NO_ERROR, glGetError

SHADINGS = {"per_vertex": C.GL_SMOOTH, "per_fragment": C.GL_PER_FRAGMENT_GLFIXED}

#: confirmed glfixed bugs, by (scene, comparison); see the reasons
KNOWN_BUGS: dict[tuple[str, str], str] = {}


@pytest.fixture(scope="module")
def drawn(render):
    """``drawn(backend, scene, shading)``: the image, drawn once per module."""
    cache: dict = {}

    def get(backend: str, name: str, shading: int):
        key = (backend, name, shading)
        if key not in cache:
            fn = SCENES[name].fn
            cache[key] = render(backend, lambda: fn(shading), SIZE)
        return cache[key]

    return get


def _marked(name: str, comparison: str):
    reason = KNOWN_BUGS.get((name, comparison))
    marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
    return marks


def _legacy_params():
    for name, sc in SCENES.items():
        marks = _marked(name, "gpu-vs-legacy")
        if sc.mesa_quirk:
            marks = [pytest.mark.xfail(strict=True, reason=f"measured Mesa quirk: {sc.mesa_quirk}")]
        yield pytest.param(name, id=name, marks=marks)


def _cpu_params():
    for name, sc in SCENES.items():
        for label, shading in SHADINGS.items():
            if sc.fixed_shading and label != "per_vertex":
                continue
            marks = _marked(name, "gpu-vs-cpu") or _marked(name, f"gpu-vs-cpu-{label}")
            yield pytest.param(name, shading, id=f"{name}-{label}" if not sc.fixed_shading else name, marks=marks)


@pytest.mark.parametrize("name", list(_legacy_params()))
def test_gpu_matches_mesa(name, drawn, image_compare):
    mesa = drawn("legacy", name, C.GL_SMOOTH)
    if isinstance(mesa, str):
        pytest.skip(mesa)
    gpu = drawn("egl", name, C.GL_SMOOTH)
    uncovered = ~(gpu.covered | mesa.covered)
    assert (~uncovered).any(), f"scene {name} drew nothing"
    image_compare(mesa.image, gpu.image, name="mesa-vs-gpu", atol=1, max_fraction=0.001, max_abs=3, mask=uncovered)


@pytest.mark.parametrize("name, shading", list(_cpu_params()))
def test_gpu_matches_cpu_reference(name, shading, drawn, image_compare):
    cpu = drawn("cpu", name, shading)
    gpu = drawn("egl", name, shading)
    uncovered = ~(gpu.covered | cpu.covered)
    assert (~uncovered).any(), f"scene {name} drew nothing"
    image_compare(
        cpu.image, gpu.image, name="cpu-vs-gpu", atol=2, max_fraction=0.005,
        mask_edges=True, coverage=(cpu.covered, gpu.covered), mask=uncovered,
    )


# -- the corpus itself covers what issue 3 asks for --------------------------------------


def _states_of_corpus(render):
    """Every scene's RenderStates, recorded by the tracker (nothing is drawn)."""
    seen = {}
    for name, sc in SCENES.items():
        for shading in ((C.GL_SMOOTH,) if sc.fixed_shading else tuple(SHADINGS.values())):
            collected = []

            def record(states, collected=collected):
                collected.extend(states)
                error = glGetError()
                assert error == GL_NO_ERROR, f"scene {name} raised GL error {error:#x}"
                return "recorded"

            render("cpu", lambda: sc.fn(shading), SIZE, check=record)
            seen[(name, shading)] = collected
    return seen


def test_corpus_covers_every_lighting_state(render):
    assert len(SCENES) >= 30
    seen = _states_of_corpus(render)
    states = [s for ss in seen.values() for s in ss]
    assert all(seen.values()), [k for k, v in seen.items() if not v]
    lit = [s for s in states if s.lighting]
    lights = [li for s in lit for li in s.lights if li.enabled]
    checks = {
        "light ambient": any(li.ambient[:3] != (0.0, 0.0, 0.0) for li in lights),
        "light diffuse coloured": any(len(set(li.diffuse[:3])) > 1 for li in lights),
        "light specular coloured": any(len(set(li.specular[:3])) > 1 for li in lights),
        "directional": any(li.directional for li in lights),
        "positional": any(not li.directional for li in lights),
        "positional w != 1": any(li.position[3] not in (0.0, 1.0) for li in lights),
        "spot cutoff": any(li.spot for li in lights),
        "spot exponent": any(li.spot and li.spot_exponent > 0 for li in lights),
        "spot on a directional light": any(li.spot and li.directional for li in lights),
        "constant attenuation": any(not li.directional and li.constant_attenuation != 1.0 for li in lights),
        "linear attenuation": any(not li.directional and li.linear_attenuation > 0 for li in lights),
        "quadratic attenuation": any(not li.directional and li.quadratic_attenuation > 0 for li in lights),
        "model ambient": any(s.light_model_ambient != (0.2, 0.2, 0.2, 1.0) for s in lit),
        "local viewer": any(s.local_viewer for s in lit),
        "two side": any(s.two_side for s in lit),
        "separate specular": any(s.separate_specular and s.texture is not None for s in lit),
        "front != back material": any(s.front_material != s.back_material for s in lit),
        "emission": any(s.front_material.emission[:3] != (0.0, 0.0, 0.0) for s in lit),
        "normalize": any(s.normalize for s in lit),
        "rescale normal": any(s.rescale_normal for s in lit),
        "flat": any(s.shade_model == C.GL_FLAT for s in lit),
        "smooth": any(s.shade_model == C.GL_SMOOTH for s in lit),
        "per fragment": any(s.shade_model == C.GL_PER_FRAGMENT_GLFIXED for s in lit),
        "phong reflection": any(s.specular_model == C.GL_PHONG_REFLECTION_GLFIXED for s in lit),
        "blinn": any(s.specular_model == C.GL_BLINN_GLFIXED for s in lit),
        "eight lights": any(sum(li.enabled for li in s.lights) == 8 for s in lit),
        "cull back": any(s.cull_face and s.cull_face_mode == C.GL_BACK for s in states),
        "cull front": any(s.cull_face and s.cull_face_mode == C.GL_FRONT for s in states),
        "front face cw": any(s.cull_face and s.front_face == C.GL_CW for s in states),
        "depth test": any(s.depth_test for s in states),
        "no depth test": any(not s.depth_test for s in states),
        "depth func greater": any(s.depth_test and s.depth_func == C.GL_GREATER for s in states),
        "shininess 0": any(s.front_material.shininess == 0.0 for s in lit),
        "shininess 128": any(s.front_material.shininess == 128.0 for s in lit),
    }
    for mode in (C.GL_EMISSION, C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_AMBIENT_AND_DIFFUSE):
        checks[f"colour material mode {mode:#x}"] = any(s.color_material and s.color_material_mode == mode for s in lit)
    for face in (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK):
        checks[f"colour material face {face:#x}"] = any(s.color_material and s.color_material_face == face for s in lit)
    missing = [k for k, ok in checks.items() if not ok]
    assert not missing, f"the corpus misses: {missing}"
    # all ten glBegin modes and both array calls have their scene
    from corpus import PRIMITIVES

    for prim in PRIMITIVES.values():
        assert f"primitive_{prim}" in SCENES and f"primitive_{prim}_flat" in SCENES
    assert "draw_arrays" in SCENES and "draw_elements" in SCENES and "ex7_1_lit_sphere" in SCENES
