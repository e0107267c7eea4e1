"""Multitexture through the GPU backend's primitive stage (glfixed/backends/gpu_primitives.py):
polygons drawn as lines or points, and stippled lines, with textures on units 1 and up,
the secondary colour and fog coordinates.

The stage captures what the vertex stage writes (transform feedback), cuts it into lines
and points on the CPU and draws them through a pass-through vertex stage: every unit's
coordinates and those attributes must come through.  Each case runs the corpus's texture
scenes (tests/multitexture_scenes.py) and meshes of its own with glPolygonMode or line
stipple on:

* GPU against Mesa's fixed function replaying the frame, and against Mesa running the
  scene's own GL calls: 1 LSB, 0.1% of pixels over;
* GPU against the CPU reference: 2 LSB, 0.5% of pixels over (lines and points are
  all edge, so nothing is masked).
"""

from __future__ import annotations

from functools import partial

import glfixed.contexts.compat  # noqa: F401  (before anything imports OpenGL.GL)

import numpy as np
import pytest

import multitexture_scenes as ms
from multitexture_scenes import Namespace, rgba_texels, setup, texture_2d
from test_multitexture_images import Renderer, covered, mesa_direct

MESA_TOL = {"atol": 1, "max_fraction": 0.001}
CPU_TOL = {"atol": 2, "max_fraction": 0.005}


def unfilled(scene, mode: str, g: Namespace) -> None:
    """``scene`` with every polygon drawn as lines, or as points of size 4."""
    g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, f"GL_{mode}"))
    if mode == "POINT":
        g.glPointSize(4.0)
    scene(g)


def _mesh_units(g: Namespace, units: int = 3) -> None:
    """Three units (a base texture, a light map, a detail texture ADDed) and GL_COLOR_SUM
    (``units`` < 3: the first ones only)."""
    texture_2d(g, 0, rgba_texels(8, 8, seed=201), filt=g.GL_LINEAR, mode=g.GL_MODULATE)
    if units > 1:
        texture_2d(g, 1, (96 + rgba_texels(4, 4, seed=202)[..., :1] // 2).astype(np.uint8), fmt=g.GL_LUMINANCE,
                   filt=g.GL_LINEAR, wrap=g.GL_CLAMP_TO_EDGE, mode=g.GL_MODULATE)
    if units > 2:
        texture_2d(g, 2, (rgba_texels(4, 4, seed=203) // 4).astype(np.uint8), mode=g.GL_ADD)
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glEnable(g.GL_COLOR_SUM)


def _mesh_vertex(g: Namespace, i: int, j: int, n: int, fog: bool) -> None:
    s, t = i / n, j / n
    g.glColor4f(0.5 + 0.5 * s, 0.9 - 0.4 * t, 0.4 + 0.3 * s * t, 1.0)
    g.glSecondaryColor3f(0.3 * t, 0.1, 0.25 * s)
    g.glMultiTexCoord2f(g.GL_TEXTURE0, 2.0 * s, 2.0 * t)
    g.glMultiTexCoord2f(g.GL_TEXTURE1, 0.1 + 0.8 * t, 0.2 + 0.7 * s)
    g.glMultiTexCoord3f(g.GL_TEXTURE2, 3.0 * s * t, 1.5 * t, 0.0)
    if fog:
        g.glFogCoordf(1.0 + 8.0 * s * (1.0 - t))
    g.glVertex3f(-0.9 + 1.8 * s, -0.9 + 1.8 * t, 0.0)


def mesh_scene(g: Namespace, front: str = "LINE", back: str = "LINE", fog: bool = True, n: int = 6,
               units: int = 3) -> None:
    """An n x n grid of quads, alternately facing front and back (a checkerboard of windings),
    textured on three units with a secondary colour and per-vertex fog coordinates."""
    setup(g)
    _mesh_units(g, units)
    if fog:
        g.glFogi(g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
        g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
        g.glFogf(g.GL_FOG_START, 0.0)
        g.glFogf(g.GL_FOG_END, 12.0)
        g.glFogfv(g.GL_FOG_COLOR, (0.7, 0.75, 0.8, 1.0))
        g.glEnable(g.GL_FOG)
    g.glPolygonMode(g.GL_FRONT, getattr(g, f"GL_{front}"))
    g.glPolygonMode(g.GL_BACK, getattr(g, f"GL_{back}"))
    g.glPointSize(3.0)
    g.glBegin(g.GL_QUADS)
    for i in range(n):
        for j in range(n):
            corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            if (i + j) % 2:
                corners.reverse()
            for a, b in corners:
                _mesh_vertex(g, a, b, n, fog)
    g.glEnd()


def lit_two_side_scene(g: Namespace) -> None:
    """A lit, two-sided, separate-specular fan drawn as lines, two units on it."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=211), filt=g.GL_LINEAR, mode=g.GL_MODULATE)
    texture_2d(g, 1, rgba_texels(4, 4, seed=212), filt=g.GL_LINEAR, mode=g.GL_ADD)
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
    g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)
    g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, 6.0)
    g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
    g.glPolygonMode(g.GL_FRONT_AND_BACK, g.GL_LINE)
    g.glBegin(g.GL_TRIANGLE_FAN)
    g.glNormal3f(0.0, 0.0, 1.0)
    g.glVertex3f(0.0, 0.0, 0.0)
    for k in range(13):
        a = 2.0 * np.pi * k / 12 * (1 if k < 7 else -1)  # the second half winds back: back faces
        g.glNormal3f(0.3 * np.cos(a), 0.3 * np.sin(a), 0.9)
        g.glMultiTexCoord2f(g.GL_TEXTURE0, 0.5 + 0.5 * np.cos(a), 0.5 + 0.5 * np.sin(a))
        g.glMultiTexCoord2f(g.GL_TEXTURE1, 0.2 * k, 0.7)
        g.glVertex3f(0.85 * np.cos(a), 0.85 * np.sin(a), 0.1 * np.sin(3 * a))
    g.glEnd()


def stippled_scene(g: Namespace) -> None:
    """Stippled line strips and loops on three units, with a secondary colour and fog
    coordinates.  No segment runs at exactly 45 degrees: there Mesa 22.3.6's stippled
    segments interpolate other colours than the GPU backend's, with or without textures
    (measured; the primitive stage's stipple, not its attributes)."""
    setup(g)
    _mesh_units(g)
    g.glFogi(g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
    g.glFogi(g.GL_FOG_MODE, g.GL_EXP)
    g.glFogf(g.GL_FOG_DENSITY, 0.15)
    g.glFogfv(g.GL_FOG_COLOR, (0.7, 0.75, 0.8, 1.0))
    g.glEnable(g.GL_FOG)
    g.glEnable(g.GL_LINE_STIPPLE)
    g.glLineStipple(2, 0x3F37)
    for row in range(5):
        g.glBegin(g.GL_LINE_STRIP if row % 2 else g.GL_LINE_LOOP)
        for k in range(7):
            _mesh_vertex(g, k, row + 0.8 * (k % 2), 6, True)
        g.glEnd()
    g.glLineStipple(1, 0xF0F0)
    g.glBegin(g.GL_LINES)
    for k in range(6):
        _mesh_vertex(g, k, 0, 6, True)
        _mesh_vertex(g, 5.5 - k, 6, 6, True)
    g.glEnd()


#: corpus scenes: units 1.., combiners, texgen and matrices per unit, arrays, lists, colour sum, fog
CORPUS = ("two-units-MODULATE-MODULATE", "four-units", "eight-units", "unit-matrices-texgen", "client-arrays",
          "combine-rgb-INTERPOLATE-TEXTUREn", "display-list", "tex3d-LINEAR-REPEAT", "secondary-color-sum",
          "fog-coord-LINEAR")
CASES = {
    **{f"{name}-{mode.lower()}s": partial(unfilled, ms.CASES[name].scene, mode)
       for name in CORPUS for mode in ("LINE", "POINT")},
    "mesh-lines": mesh_scene,
    "mesh-points": partial(mesh_scene, front="POINT", back="POINT"),
    "mesh-front-lines-back-points": partial(mesh_scene, front="LINE", back="POINT"),
    "mesh-front-filled-back-lines": partial(mesh_scene, front="FILL", back="LINE", fog=False),
    "lit-two-side-lines": lit_two_side_scene,
    "stippled-lines": stippled_scene,
}


@pytest.fixture(scope="module")
def renderer():
    r = Renderer()
    yield r
    r.release()


def _image(renderer: Renderer, backend: str, name: str) -> np.ndarray:
    return renderer.draw(backend, name, partial(CASES[name], renderer.g))


@pytest.mark.needs("egl", "legacy", "cpu")
@pytest.mark.parametrize("name", list(CASES))
def test_primitive_stage_multitexture(renderer, image_compare, name):
    gpu = _image(renderer, "egl", name)
    assert covered(gpu).sum() >= 60, "the scene draws (almost) nothing"
    image_compare(gpu, _image(renderer, "legacy", name), name=f"{name}-mesa-replay", **MESA_TOL)
    image_compare(gpu, mesa_direct(CASES[name]), name=f"{name}-mesa-calls", **MESA_TOL)
    image_compare(gpu, _image(renderer, "cpu", name), name=f"{name}-cpu", **CPU_TOL)


@pytest.mark.needs("egl")
def test_units_beyond_the_first_change_the_outlines(renderer):
    """The comparisons can fail: the mesh's outlines with unit 0 alone differ from those with
    three units at most of their pixels, so outlines that lost units 1 and 2 would differ
    from Mesa's."""
    three = _image(renderer, "egl", "mesh-lines")
    one = renderer.draw("egl", "mesh-lines-unit0-only", partial(mesh_scene, renderer.g, units=1))
    differing = (np.abs(three.astype(int) - one).max(axis=2) > 8).sum()
    assert differing > 0.5 * covered(three).sum()


@pytest.mark.needs("egl", "cpu")
def test_per_fragment_lit_outlines_keep_every_unit(renderer, image_compare):
    """GL_PER_FRAGMENT_GLFIXED (no Mesa equivalent) through the primitive stage, two-sided,
    on two units: the GPU against the CPU reference."""
    def per_fragment(g):
        g.glShadeModel(g.GL_PER_FRAGMENT_GLFIXED)
        lit_two_side_scene(g)

    gpu = renderer.draw("egl", "per-fragment-lines", partial(per_fragment, renderer.g))
    cpu = renderer.draw("cpu", "per-fragment-lines", partial(per_fragment, renderer.g))
    assert covered(gpu).sum() >= 60
    image_compare(gpu, cpu, name="per-fragment-lines-cpu", **CPU_TOL)
