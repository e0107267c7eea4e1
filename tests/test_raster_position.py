"""The current raster position (GL 2.1 section 2.13): glRasterPos, glWindowPos, their
queries, validity, colour, texture coordinates and distance.

* By hand: window coordinates from the modelview, projection and viewport, the
  eye distance, the lit colour of the default material, validity at the view volume.
* Against Mesa (PyOpenGL on a compatibility context): every GL_CURRENT_RASTER_*
  value after the same calls, over lighting, colour material, texgen, the texture
  matrix and glWindowPos.
* GL's rules: errors, glPushAttrib, display lists.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
import glfixed.gl as G
from glfixed.tracker.pixels import GL_CURRENT_RASTER_SECONDARY_COLOR
from pixel_scenes import mesa

QUERIES = {
    "position": G.GL_CURRENT_RASTER_POSITION,
    "valid": G.GL_CURRENT_RASTER_POSITION_VALID,
    "color": G.GL_CURRENT_RASTER_COLOR,
    "texcoord": G.GL_CURRENT_RASTER_TEXTURE_COORDS,
    "distance": G.GL_CURRENT_RASTER_DISTANCE,
}


def _raster(g) -> dict[str, np.ndarray]:
    return {name: np.asarray(g.glGetFloatv(pname), np.float64).reshape(-1) for name, pname in QUERIES.items()}


@pytest.fixture
def ctx():
    context = glfixed.create_context(64, 48, backend="cpu")
    yield context
    context.release()


def test_initial_raster_position(ctx):
    r = _raster(G)
    assert r["position"].tolist() == [0, 0, 0, 1] and r["valid"][0] == 1
    assert r["color"].tolist() == [1, 1, 1, 1] and r["texcoord"].tolist() == [0, 0, 0, 1] and r["distance"][0] == 0


def test_raster_pos_is_transformed_like_a_vertex(ctx):
    G.glViewport(4, 2, 40, 30)
    G.glMatrixMode(G.GL_PROJECTION)
    G.glFrustum(-1, 1, -1, 1, 1, 10)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glTranslatef(0.5, -0.25, -2.0)
    G.glRasterPos3f(0.1, 0.2, -1.0)
    eye = np.array([0.6, -0.05, -3.0])
    # frustum: x_c = x_e, y_c = y_e, z_c = -(11/9) z_e - 20/9, w_c = -z_e
    w = 3.0
    ndc = np.array([eye[0] / w, eye[1] / w, (-(11 / 9) * eye[2] - 20 / 9) / w])
    expected = [4 + (ndc[0] + 1) * 20, 2 + (ndc[1] + 1) * 15, (ndc[2] + 1) / 2, w]
    r = _raster(G)
    assert np.allclose(r["position"], expected, atol=1e-4)
    assert r["valid"][0] == 1
    assert math.isclose(r["distance"][0], float(np.linalg.norm(eye)), rel_tol=1e-6)


def test_outside_the_view_volume_is_invalid_and_keeps_the_rest(ctx):
    G.glColor3f(0.2, 0.4, 0.6)
    G.glRasterPos2f(0.5, 0.5)
    before = _raster(G)
    G.glColor3f(1.0, 0.0, 0.0)
    G.glRasterPos2f(1.5, 0.0)  # x_c > w_c
    after = _raster(G)
    assert after["valid"][0] == 0
    for name in ("position", "color", "texcoord", "distance"):
        assert np.array_equal(after[name], before[name]), name
    # an invalid position makes glBitmap draw nothing and not move
    G.glBitmap(1, 1, 0, 0, 5, 5, bytes([0x80]))
    assert np.array_equal(_raster(G)["position"], before["position"])


def test_raster_color_is_lit_with_the_front_material(ctx):
    G.glEnable(G.GL_LIGHTING)
    G.glEnable(G.GL_LIGHT0)
    G.glNormal3f(0.0, 0.0, 1.0)
    G.glRasterPos2f(0.0, 0.0)
    # default material and LIGHT0, n.L = 1: 0.2 * 0.2 (scene ambient) + 0.8 * 1 = 0.84; alpha = diffuse alpha
    assert np.allclose(_raster(G)["color"], [0.84, 0.84, 0.84, 1.0], atol=1e-6)
    G.glLightModeli(G.GL_LIGHT_MODEL_TWO_SIDE, 1)
    G.glMaterialfv(G.GL_BACK, G.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
    G.glNormal3f(0.0, 0.0, -1.0)
    G.glRasterPos2f(0.0, 0.0)
    # never the back material: front, n.L < 0, ambient only
    assert np.allclose(_raster(G)["color"], [0.04, 0.04, 0.04, 1.0], atol=1e-6)


def test_window_pos_sets_window_coordinates(ctx):
    G.glColor4f(2.0, 0.5, -1.0, 0.25)
    G.glTexCoord2f(0.3, 0.7)
    G.glMatrixMode(G.GL_TEXTURE)
    G.glScalef(2.0, 2.0, 2.0)  # glWindowPos ignores the texture matrix
    G.glWindowPos3f(-5.0, 7.5, 1.5)
    r = _raster(G)
    assert r["position"].tolist() == [-5.0, 7.5, 1.0, 1.0]  # z clamped to [0, 1]
    assert r["valid"][0] == 1 and r["distance"][0] == 0.0
    assert np.allclose(r["color"], [1.0, 0.5, 0.0, 0.25])
    assert np.allclose(r["texcoord"], [0.3, 0.7, 0.0, 1.0])
    G.glWindowPos2iARB(3, 4)
    assert _raster(G)["position"].tolist() == [3.0, 4.0, 0.0, 1.0]
    G.glWindowPos4fMESA(1.0, 2.0, 0.5, 1.0)
    assert _raster(G)["position"].tolist() == [1.0, 2.0, 0.5, 1.0]


def test_every_form_of_glRasterPos(ctx):
    forms = {"2": (1, 2), "3": (1, 2, 0.5), "4": (1, 2, 0.5, 1.0)}
    G.glMatrixMode(G.GL_PROJECTION)
    G.glOrtho(0, 64, 0, 48, -1, 1)
    for size, args in forms.items():
        for kind in "sifd":
            getattr(G, f"glRasterPos{size}{kind}")(*args)
            assert np.allclose(_raster(G)["position"][:2], [1, 2]), (size, kind)
            getattr(G, f"glRasterPos{size}{kind}v")(args)
            assert np.allclose(_raster(G)["position"][:2], [1, 2]), (size, kind, "v")
    G.glRasterPos(3, 4)
    assert np.allclose(_raster(G)["position"][:2], [3, 4])
    for kind in "sifd":
        getattr(G, f"glWindowPos2{kind}")(5, 6)
        assert _raster(G)["position"].tolist()[:2] == [5, 6]
        getattr(G, f"glWindowPos3{kind}v")((7, 8, 0))
        assert _raster(G)["position"].tolist()[:2] == [7, 8]


def test_errors_leave_the_raster_position(ctx):
    G.glBegin(G.GL_POINTS)
    G.glRasterPos2f(0.5, 0.5)
    G.glWindowPos2f(3, 3)
    G.glBitmap(1, 1, 0, 0, 1, 1, bytes([0x80]))
    G.glEnd()
    assert G.glGetError() == G.GL_INVALID_OPERATION
    assert _raster(G)["position"].tolist() == [0, 0, 0, 1]
    G.glBitmap(-1, 1, 0, 0, 1, 1, None)
    assert G.glGetError() == G.GL_INVALID_VALUE
    assert _raster(G)["position"].tolist() == [0, 0, 0, 1]


def test_push_attrib_current_bit_saves_the_raster_position(ctx):
    G.glWindowPos2f(5, 6)
    G.glPushAttrib(G.GL_CURRENT_BIT)
    G.glWindowPos2f(9, 9)
    G.glRasterPos2f(2.0, 0.0)  # invalid
    G.glPopAttrib()
    r = _raster(G)
    assert r["position"].tolist()[:2] == [5, 6] and r["valid"][0] == 1


def test_raster_pos_in_a_display_list(ctx):
    lst = G.glGenLists(1)
    G.glNewList(lst, G.GL_COMPILE)
    G.glWindowPos2f(11, 12)
    G.glBitmap(0, 0, 0, 0, 3, 1, None)
    G.glEndList()
    assert _raster(G)["position"].tolist()[:2] == [0, 0]
    G.glCallList(lst)
    assert _raster(G)["position"].tolist()[:2] == [14, 13]


# -- against Mesa ---------------------------------------------------------------------------


def _lit(g):
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glEnable(g.GL_LIGHT1)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (-1.0, 0.5, 1.0, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_DIFFUSE, (0.3, 0.6, 0.9, 1.0))
    g.glLightfv(g.GL_LIGHT1, g.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    g.glLightf(g.GL_LIGHT1, g.GL_LINEAR_ATTENUATION, 0.3)
    g.glLightf(g.GL_LIGHT1, g.GL_SPOT_CUTOFF, 60.0)
    g.glLightf(g.GL_LIGHT1, g.GL_SPOT_EXPONENT, 4.0)
    g.glLightfv(g.GL_LIGHT1, g.GL_SPOT_DIRECTION, (0.5, -0.2, -1.0))
    g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 20.0)
    g.glMaterialfv(g.GL_FRONT, g.GL_EMISSION, (0.05, 0.0, 0.1, 1.0))


def _view(g):
    g.glViewport(0, 0, 64, 48)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 12.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.2, -0.1, -4.0)
    g.glRotatef(30.0, 0.3, 1.0, 0.2)


STATES = {
    "unlit": lambda g: g.glColor4f(0.3, 1.4, -0.2, 0.5),
    "lit": lambda g: (_lit(g), g.glNormal3f(0.2, 0.4, 0.9)),
    "lit-local-viewer-separate-specular": lambda g: (
        _lit(g), g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
        g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR), g.glNormal3f(0.0, 0.3, 1.0)),
    "color-material": lambda g: (
        _lit(g), g.glEnable(g.GL_COLOR_MATERIAL), g.glColorMaterial(g.GL_FRONT, g.GL_DIFFUSE),
        g.glColor4f(0.9, 0.2, 0.4, 0.7), g.glNormal3f(0.5, 0.5, 0.7)),
    "normalize-scaled": lambda g: (
        _lit(g), g.glEnable(g.GL_NORMALIZE), g.glScalef(1.0, 2.0, 0.5), g.glNormal3f(0.3, 0.3, 0.8)),
    "texture-matrix": lambda g: (
        g.glTexCoord4f(0.2, 0.4, 0.6, 1.0), g.glMatrixMode(g.GL_TEXTURE), g.glTranslatef(0.5, 0.25, 0.0),
        g.glScalef(2.0, 3.0, 1.0), g.glMatrixMode(g.GL_MODELVIEW)),
    "texgen": lambda g: (
        g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR),
        g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (0.5, 1.0, 0.0, 0.25)), g.glEnable(g.GL_TEXTURE_GEN_S),
        g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_EYE_LINEAR),
        g.glTexGenfv(g.GL_T, g.GL_EYE_PLANE, (0.0, 0.5, 0.5, 1.0)), g.glEnable(g.GL_TEXTURE_GEN_T)),
    "sphere-map": lambda g: (
        g.glNormal3f(0.3, 0.2, 0.9), g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP),
        g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP),
        g.glEnable(g.GL_TEXTURE_GEN_S), g.glEnable(g.GL_TEXTURE_GEN_T)),
}


POINTS = ((0.3, 0.2, 0.1), (-0.5, 0.4, 0.6), (0.1, -0.3, -0.8))
#: states whose raster colour Mesa 22.3.6 gets wrong: its glRasterPos lights the point at
#: its *object* coordinates (measured), so these compare with the colour Mesa gives the
#: same point drawn with glVertex; likewise the sphere map's texture coordinates
LIT = {"lit", "lit-local-viewer-separate-specular", "color-material", "normalize-scaled"}


def _raster_scene(name):
    def scene(g):
        _view(g)
        STATES[name](g)
        results = []
        for args in POINTS:
            g.glRasterPos3f(*args)
            results.append(_raster(g))
        g.glRasterPos3f(5.0, 0.0, 0.0)  # outside: invalid
        results.append(_raster(g))
        g.glWindowPos3f(10.5, -3.0, 0.25)
        results.append(_raster(g))
        return results

    return scene


def _ours(scene):
    context = glfixed.create_context(64, 48, backend="cpu")
    try:
        return scene(G)
    finally:
        context.release()


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", list(STATES))
def test_raster_state_matches_mesa(name):
    """Every GL_CURRENT_RASTER_* value equals Mesa's after the same calls (but the
    colour of lit points and the sphere map's coordinates, see below)."""
    scene = _raster_scene(name)
    _, expected = mesa(scene, (64, 48))
    actual = _ours(scene)
    for i, (e, a) in enumerate(zip(expected, actual)):
        # GL clamps the raster colour (GL 2.1 section 2.14.6, CLAMP_VERTEX_COLOR); Mesa
        # stores glRasterPos's unclamped and clamps when it draws (measured)
        e["color"] = np.clip(e["color"], 0.0, 1.0)
        for key in QUERIES:
            if i <= len(POINTS) and ((key == "color" and name in LIT) or (key == "texcoord" and name == "sphere-map")):
                continue
            assert np.allclose(a[key], e[key], rtol=1e-5, atol=2e-5), f"call {i}: {key} {a[key]} vs Mesa {e[key]}"


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", sorted(LIT))
def test_lit_raster_color_is_mesas_vertex_color(name):
    """The raster colour is the colour Mesa lights the same point with as a vertex (GL_POINTS);
    with a separate specular colour, the primary plus the raster secondary colour."""
    def points(g):
        _view(g)
        STATES[name](g)
        g.glClearColor(0.0, 0.0, 0.0, 0.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glBegin(g.GL_POINTS)
        for args in POINTS:
            g.glVertex3f(*args)
        g.glEnd()

    def with_secondary(g):
        results = []
        for args in POINTS:
            g.glRasterPos3f(*args)
            r = _raster(g)
            r["secondary"] = np.asarray(g.glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR), np.float64)
            results.append(r)
        return results

    image, _ = mesa(points, (64, 48))
    context = glfixed.create_context(64, 48, backend="cpu")
    try:
        _view(G)
        STATES[name](G)
        ours = with_secondary(G)
    finally:
        context.release()
    for r in ours:
        x, y = (int(np.floor(v)) for v in r["position"][:2])
        vertex_color = image[47 - y, x].astype(np.int64)
        color = np.clip(r["color"] + np.append(r["secondary"][:3], 0.0), 0.0, 1.0)
        assert np.abs(np.floor(color * 255 + 0.5) - vertex_color).max() <= 1, (color * 255, vertex_color)


def test_sphere_map_raster_texcoords_match_the_cpu_reference():
    from glfixed.backends.cpu.texturing import texgen

    context = glfixed.create_context(64, 48, backend="cpu")
    try:
        _view(G)
        STATES["sphere-map"](G)
        t = context.tracker
        mv = t.matrices.modelview
        normal = np.asarray(t.vertices.normal, np.float64) @ np.linalg.inv(mv[:3, :3])
        for args in POINTS:
            G.glRasterPos3f(*args)
            obj = np.array([*args, 1.0])
            expected = texgen(t.render_state().texgen, np.array([t.vertices.texcoord]), obj[None], (mv @ obj)[None],
                              normal[None])[0]
            assert np.allclose(_raster(G)["texcoord"], expected, atol=1e-6)
    finally:
        context.release()
