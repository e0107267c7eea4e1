"""The FixedState block's ambient_sum rows (glfixed/backends/gpu.py pack_state): per face,
the sum of a_cm a_cli over the enabled lights without spotlight or attenuation, which the
per-fragment variants add once instead of light by light.  Values by hand."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
import glfixed.gl as G
from glfixed.backends import gpu

pytestmark = pytest.mark.needs("cpu")


def test_ambient_sum_by_hand():
    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        G.glEnable(G.GL_LIGHTING)
        G.glMaterialfv(G.GL_FRONT, G.GL_AMBIENT, (0.5, 0.25, 1.0, 1.0))
        G.glMaterialfv(G.GL_BACK, G.GL_AMBIENT, (1.0, 0.5, 0.25, 1.0))
        lights = {  # light: (ambient, what else it has)
            0: ((0.1, 0.2, 0.3, 1.0), None),  # directional
            1: ((0.2, 0.2, 0.2, 1.0), "positional"),  # positional, unattenuated
            2: ((0.4, 0.4, 0.4, 1.0), "spot"),  # left out: a spotlight
            3: ((0.8, 0.8, 0.8, 1.0), "attenuated"),  # left out: attenuated
        }
        for i, (ambient, kind) in lights.items():
            light = G.GL_LIGHT0 + i
            G.glEnable(light)
            G.glLightfv(light, G.GL_AMBIENT, ambient)
            G.glLightfv(light, G.GL_POSITION, (0.0, 0.0, 1.0, 0.0 if kind is None else 1.0))
            if kind == "spot":
                G.glLightf(light, G.GL_SPOT_CUTOFF, 30.0)
            if kind == "attenuated":
                G.glLightf(light, G.GL_LINEAR_ATTENUATION, 0.5)
        rows = np.frombuffer(gpu.pack_state(ctx.tracker.render_state()), np.float32).reshape(-1, 4)
    finally:
        ctx.release()
    summed = np.array([0.1, 0.2, 0.3]) + np.array([0.2, 0.2, 0.2])
    front, back = rows[gpu._ROW_AMBIENT_SUM], rows[gpu._ROW_AMBIENT_SUM + 1]
    np.testing.assert_allclose(front[:3], summed * [0.5, 0.25, 1.0], rtol=1e-6)
    np.testing.assert_allclose(back[:3], summed * [1.0, 0.5, 0.25], rtol=1e-6)
