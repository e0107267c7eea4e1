"""The FixedState block of a derived snapshot (glfixed/backends/gpu.py pack_state).

A snapshot that differs from its base in material and light colours only
(RenderState.with_values) packs its colours into its base's other rows, kept by
the backend.  Those bytes must be the block packed from nothing, byte for byte,
for every kind of light, both faces, texgen planes, fog and the alpha test.
"""

from __future__ import annotations

import pytest

import glfixed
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
