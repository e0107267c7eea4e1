"""The FixedState block of a derived snapshot (glfixed/backends/gpu.py pack_state).

A snapshot that differs from its base in material and light colours only
(RenderState.with_values) packs its colours into its base's other rows, kept by
the backend.  Those bytes must be the block packed from nothing, byte for byte,
for every kind of light, both faces, texgen planes, fog and the alpha test.
"""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.backends import gpu
from glfixed.backends.gpu import pack_fixed, pack_state
from glfixed.gl import *  # noqa: F403


def _base_state() -> None:
    glEnable(GL_LIGHTING)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.1, 0.2, 0.3, 1.0))
    glEnable(GL_LIGHT0)  # directional: in the ambient sums
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glEnable(GL_LIGHT2)  # a spot
    glLightfv(GL_LIGHT2, GL_POSITION, (0.0, 1.0, 1.0, 1.0))
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30.0)
    glEnable(GL_LIGHT5)  # attenuated
    glLightfv(GL_LIGHT5, GL_POSITION, (1.0, 0.0, 2.0, 1.0))
    glLightf(GL_LIGHT5, GL_LINEAR_ATTENUATION, 0.5)
    glMaterialfv(GL_BACK, GL_EMISSION, (0.05, 0.0, 0.1, 1.0))
    glEnable(GL_FOG)
    glFogf(GL_FOG_DENSITY, 0.3)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.25)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (1.0, 2.0, 0.0, 0.5))
    glEnable(GL_TEXTURE_GEN_S)


CHANGES = {
    "a light's colours": lambda: (glLightfv(GL_LIGHT2, GL_DIFFUSE, (0.3, 0.9, 0.1, 1.0)),
                                  glLightfv(GL_LIGHT0, GL_SPECULAR, (0.7, 0.2, 0.4, 1.0))),
    "both materials": lambda: (glMaterialfv(GL_FRONT, GL_AMBIENT, (0.4, 0.1, 0.2, 1.0)),
                               glMaterialfv(GL_BACK, GL_SPECULAR, (0.9, 0.8, 0.1, 1.0)),
                               glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 77.0)),
    "an ambient light colour": lambda: glLightfv(GL_LIGHT5, GL_AMBIENT, (0.6, 0.5, 0.4, 1.0)),
}


@pytest.mark.parametrize("change", list(CHANGES))
def test_a_derived_snapshot_packs_the_bytes_of_a_block_packed_from_nothing(change):
    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        _base_state()
        base = ctx.tracker.render_state()
        CHANGES[change]()
        derived = ctx.tracker.render_state()
        assert derived.base is base  # the change made a derived snapshot
        assert pack_state(derived, pack_fixed(base)) == pack_state(derived)
        assert pack_state(derived) != pack_state(base)  # the colours are in the block
    finally:
        ctx.release()


def _numpy_colour_rows(state) -> np.ndarray:
    """The colour rows of the block as a numpy formulation computes them (float64, then
    float32): materials, then per enabled light its six rows and its six products, and
    the ambient sums of the lights without spotlight or attenuation."""
    mats = (state.front_material, state.back_material)
    acs = np.asarray(state.light_model_ambient, np.float64)
    colours = np.array([(m.emission, m.ambient, m.diffuse, m.specular) for m in mats], np.float64)
    rows = np.zeros((gpu.BLOCK_ROWS, 4), np.float64)
    for f, m in enumerate(mats):
        rows[6 * f : 6 * f + 4] = colours[f]
        rows[6 * f + 4] = colours[f, 0] + colours[f, 1] * acs
        rows[6 * f + 5, 0] = m.shininess
    enabled = [light for light in state.lights if light.enabled][: gpu.MAX_LIGHTS]
    ambient_sum = []
    for i, light in enumerate(enabled):
        own = np.array(gpu._light_rows(light), np.float64)
        products = [own[3 + k] * colours[f, 1 + k] for k in range(3) for f in range(2)]
        rows[gpu._ROW_LIGHTS + 12 * i : gpu._ROW_LIGHTS + 12 * i + 6] = own
        rows[gpu._ROW_LIGHTS + 12 * i + 6 : gpu._ROW_LIGHTS + 12 * (i + 1)] = products
        if not light.spot and not light.attenuated:
            ambient_sum.append(np.array(products[:2]))
    if ambient_sum:
        rows[gpu._ROW_AMBIENT_SUM : gpu._ROW_AMBIENT_SUM + 2] = np.sum(ambient_sum, axis=0)
    return rows.astype(np.float32)


def _random_lighting(rng: np.random.Generator) -> None:
    colour = lambda: tuple(float(x) for x in rng.uniform(-0.5, 2.0, 4))  # noqa: E731
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, colour())
    for face in (GL_FRONT, GL_BACK):
        for name in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION):
            glMaterialfv(face, name, colour())
        glMaterialf(face, GL_SHININESS, float(rng.uniform(0.0, 128.0)))
    for i in range(8):
        light = GL_LIGHT0 + i
        if rng.random() < 0.6:
            glEnable(light)
        for name in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR):
            glLightfv(light, name, colour())
        kind = rng.integers(3)
        glLightfv(light, GL_POSITION, (*(float(x) for x in rng.uniform(-3, 3, 3)), 0.0 if kind == 0 else 1.0))
        if kind == 2:
            glLightf(light, GL_SPOT_CUTOFF, float(rng.uniform(5.0, 90.0)))
        if rng.random() < 0.3:
            glLightf(light, GL_QUADRATIC_ATTENUATION, float(rng.uniform(0.0, 1.0)))


def test_the_colour_rows_are_those_of_a_numpy_formulation_to_the_bit():
    rng = np.random.default_rng(7)
    for trial in range(40):
        ctx = glfixed.create_context(8, 8, backend="cpu")
        try:
            _random_lighting(rng)
            state = ctx.tracker.render_state()
            rows = np.frombuffer(pack_state(state), np.float32).reshape(-1, 4)
            expected = _numpy_colour_rows(state)
            colour_rows = np.r_[0:12, gpu._ROW_LIGHTS : gpu._ROW_LIGHTS + 96,
                                gpu._ROW_AMBIENT_SUM : gpu._ROW_AMBIENT_SUM + 2]
            assert rows[colour_rows].tobytes() == expected[colour_rows].tobytes(), f"trial {trial}"
        finally:
            ctx.release()
