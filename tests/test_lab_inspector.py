"""The pixel inspector (glfixed.lab.inspector) and ``glfixed explain``: the terms of a
probe pixel equal the lighting equation worked out by hand.

The probes are tests/test_lighting_probes.py's: the probe vertex V sits on the centre
of pixel (32, 32) (GL's rows; row 31 from the top), shared by four triangles, so the
pixel takes V's values alone, per vertex and per fragment.  Expected values are
written out from SEMANTICS.md section 1, not computed by glfixed; the picture the
backend drew must equal the re-evaluated colour within 1 LSB.
"""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import oracles

import glfixed
from glfixed.gl import *  # noqa: F403
from glfixed.lab.frames import CommandLog
from glfixed.lab.inspector import explain_pixel
from glfixed.lab.report import format_explanation
from test_lighting_probes import CASES, COS20, COS60, SHADINGS, SIN60, SIZE, half_vector_power, probe, unit

ROW = SIZE - 1 - 32  # pixel (32, 32) of GL's rows, counted from the top


@pytest.fixture(scope="module", params=["egl", "cpu"])
def context(request):
    try:
        ctx = glfixed.create_context(SIZE, SIZE, backend=request.param)
    except (glfixed.ContextError, ImportError) as error:
        oracles.unavailable(request.param, str(error))
    log = CommandLog(ctx)
    yield ctx, log
    ctx.release()


def explain_probe(context, shading, setup, **kwargs):
    ctx, log = context
    log.start()
    got = probe(ctx, shading, setup, **kwargs)
    e = explain_pixel(log.take(), SIZE, SIZE, 32, ROW, ctx.config, shown=np.round(got * 255))
    assert e.source == "primitive"
    assert e.difference <= 1 and not e.mismatch, format_explanation(e)
    assert np.array_equal(e.recomputed, e.reference)
    return e


def close(a, b, tol=1e-6):
    return np.allclose(np.asarray(a, float), np.asarray(b, float), atol=tol)


def only_point(light):
    """The light's values at the probe: the fragment, or (per vertex) V, whose weight is 1."""
    heaviest = max(light.points, key=lambda p: p["weight"])
    assert abs(heaviest["weight"] - 1.0) < 1e-6
    return heaviest


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_attenuation_terms(context, shading):
    # kc=2, kl=1, kq=0.5 at d=2: 1/6, scaling the light's ambient and diffuse terms
    e = explain_probe(context, SHADINGS[shading], CASES["attenuation_one_sixth"][0])
    assert e.lighting and e.face == "front" and len(e.lights) == 1
    lt = e.lights[0]
    p = only_point(lt)
    assert not lt.directional
    assert close(p["attenuation"], 1 / 6) and close(p["spot"], 1.0) and close(p["n_dot_l"], 1.0)
    assert close(p["l"], (0, 0, 1)) and close(p["n"], (0, 0, 1)) and close(p["v"], (0, 0, 1))
    assert close(e.emission, [0] * 3) and close(e.global_ambient, [0.04] * 3)
    assert close(lt.ambient, [0.2 * 0.6 / 6] * 3) and close(lt.diffuse, [0.8 / 6] * 3)
    assert close(lt.specular, [0] * 3)  # the default material's specular is black
    assert close(e.unclamped, [0.04 + (0.12 + 0.8) / 6] * 3)
    assert close(e.primary, [0.04 + (0.12 + 0.8) / 6] * 3 + [1.0])


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_spot_terms(context, shading):
    e = explain_probe(context, SHADINGS[shading], CASES["spot_inside"][0])
    p = only_point(e.lights[0])
    assert close(p["spot"], COS20**2) and close(p["attenuation"], 1.0)
    assert close(e.lights[0].diffuse, [0.8 * COS20**2] * 3)
    outside = explain_probe(context, SHADINGS[shading], CASES["spot_outside"][0])
    assert close(only_point(outside.lights[0])["spot"], 0.0) and close(outside.lights[0].diffuse, [0] * 3)


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_blinn_specular_with_the_half_vector(context, shading):
    e = explain_probe(context, SHADINGS[shading], CASES["separate_specular"][0])
    p = only_point(e.lights[0])
    power = half_vector_power((0, SIN60, COS60), (0, 0, 1), 4)
    assert not e.phong and e.shininess == 4.0
    assert close(p["l"], (0, SIN60, COS60)) and close(p["h"], unit(0, SIN60, 1 + COS60))
    assert close(p["n_dot_l"], COS60) and close(p["specular_base"], unit(0, SIN60, 1 + COS60)[2])
    assert close(p["specular_factor"], power)
    assert close(e.lights[0].diffuse, [0.1] * 3) and close(e.lights[0].specular, [0.5 * power, 0.25 * power, 0])
    # separate specular: the primary colour has no specular, the secondary holds it
    assert e.separate_specular and close(e.primary[:3], [0.14] * 3)
    assert close(e.secondary, [0.5 * power, 0.25 * power, 0])
    assert close(e.color_sum[:3], [0.14 + 0.5 * power, 0.14 + 0.25 * power, 0.14])


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_phong_reflection_vector(context, shading):
    e = explain_probe(context, SHADINGS[shading], CASES["phong_reflection"][0])
    p = only_point(e.lights[0])
    assert e.phong
    assert close(p["r"], (0, -SIN60, COS60)) and close(p["specular_base"], COS60)
    assert close(p["specular_factor"], COS60**3) and close(e.lights[0].specular, [COS60**3] * 3)


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_local_viewer_vector(context, shading):
    setup, kwargs, _ = CASES["local_viewer"]
    e = explain_probe(context, SHADINGS[shading], setup, **kwargs)
    p = only_point(e.lights[0])
    assert close(p["v"], unit(-0.6, 0.3, 1.0))
    assert close(e.eye, (0.6, -0.3, -1.0), 1e-5)
    assert close(p["specular_factor"], half_vector_power((0, SIN60, COS60), unit(-0.6, 0.3, 1.0), 20))


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_back_face_terms(context, shading):
    setup, kwargs, _ = CASES["two_side_back"]
    e = explain_probe(context, SHADINGS[shading], setup, **kwargs)
    assert e.face == "back"
    p = only_point(e.lights[0])
    assert close(p["n"], (0, 0, 1)) and close(p["n_dot_l"], 1.0)  # the normal (0, 0, -1), negated
    assert close(e.lights[0].diffuse, [0, 0, 1]) and close(e.primary, [0, 0, 1, 0.5])


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_sums_before_and_after_clamping(context, shading):
    e = explain_probe(context, SHADINGS[shading], CASES["clamped"][0])
    assert close(e.emission, [0.5, 0, 0])
    assert close(e.lights[0].diffuse, [0.8 * 3, 0.8 * 0.5, 0.8])
    assert close(e.unclamped, [0.5 + 0.04 + 2.4, 0.04 + 0.4, 0.84])
    assert close(e.primary, [1.0, 0.44, 0.84, 1.0])
    bars = dict(e.bars())
    assert close(bars["L0 diffuse"], [2.4, 0.4, 0.8]) and close(bars["emission"], [0.5, 0, 0])


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_color_material_terms(context, shading):
    setup, kwargs, _ = CASES["color_material"]
    e = explain_probe(context, SHADINGS[shading], setup, **kwargs)
    assert close(e.global_ambient, [0.2 * 0.5, 0.2 * 0.25, 0.2 * 0.75])
    assert close(e.lights[0].diffuse, [0.5, 0.25, 0.75]) and close(e.primary[3], 0.6)


def textured_fogged():
    """A 2x2 RGB texture (NEAREST, MODULATE) over the probe, linear fog from 1 to 5."""
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    texels = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]], [[0, 0, 255, 255], [255, 255, 255, 255]]], np.uint8)
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels)
    for pname, value in ((GL_TEXTURE_MIN_FILTER, GL_NEAREST), (GL_TEXTURE_MAG_FILTER, GL_NEAREST)):
        glTexParameteri(GL_TEXTURE_2D, pname, value)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)
    glTexCoord2f(0.75, 0.25)  # texel (1, 0): green, for every vertex
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glFogfv(GL_FOG_COLOR, (0.0, 0.0, 1.0, 1.0))


@pytest.mark.parametrize("shading", list(SHADINGS))
def test_texture_and_fog_stages(context, shading):
    e = explain_probe(context, SHADINGS[shading], textured_fogged)
    lit = 0.04 + 0.8
    assert close(e.primary, [lit] * 3 + [1.0])
    (stage,) = e.textures
    assert stage.unit == 0 and close((stage.s, stage.t), (0.75, 0.25))
    assert close(stage.texel, [0, 1, 0, 1]) and stage.env_mode == GL_MODULATE
    assert close(stage.incoming, [lit] * 3 + [1.0]) and close(stage.result, [0, lit, 0, 1.0])
    # fog coordinate |z_eye| = 2: f = (5 - 2) / (5 - 1)
    assert close(e.fog_coord, 2.0) and close(e.fog_factor, 0.75)
    assert close(e.fragment, [0, 0.75 * lit, 0.25, 1.0])


def test_a_cleared_pixel_and_a_mismatch_warning():
    with glfixed.create_context(8, 8, backend="cpu") as ctx:
        log = CommandLog(ctx)
        glClearColor(0.2, 0.4, 0.6, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        ctx.flush()
        e = explain_pixel(log.take(), 8, 8, 3, 3, ctx.config, shown=(51, 102, 153, 255))
        assert e.source == "clear" and close(e.clear_color, (0.2, 0.4, 0.6, 1.0))
        assert e.reference.tolist() == [51, 102, 153, 255] and not e.mismatch
        off = explain_pixel(log.commands, 8, 8, 3, 3, ctx.config, shown=(51, 104, 153, 255))
        assert off.source == "nothing" and off.mismatch and "differs" in off.warnings()[0]


# -- glfixed explain --------------------------------------------------------------------------

PROGRAM = textwrap.dedent("""
    # a GLUT program drawing the attenuation probe: V = (0, 0, -2) on pixel (32, 32) of GL's rows
    from glfixed.gl import *
    from glfixed.glut import *

    HALF = 2.0 / 64 / 2

    def display():
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glBegin(GL_TRIANGLES)
        ring = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
        for k in range(4):
            (ax, ay), (bx, by) = ring[k], ring[(k + 1) % 4]
            glVertex3f(ax, ay, -2.0)
            glVertex3f(bx, by, -2.0)
            glVertex3f(0.0, 0.0, -2.0)
        glEnd()
        glutSwapBuffers()

    def reshape(w, h):
        glViewport(0, 0, w, h)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(-1 - HALF, 1 - HALF, -1 - HALF, 1 - HALF, -8, 12)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()

    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(64, 64)
    glutCreateWindow(b"probe")
    glShadeModel(GL_PER_FRAGMENT_GLFIXED)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 0, 1))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.6, 0.6, 0.6, 1))
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2.0)
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0)
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.5)
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()
""")


def explain(tmp_path, *args):
    return subprocess.run([sys.executable, "-m", "glfixed", "explain", *map(str, args)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)


def row_values(output: str, label: str) -> list[float]:
    line = next(line for line in output.splitlines() if line.strip().startswith(label))
    return [float(v) for v in line[len(line) - len(line.lstrip()) + len(label):].split()[:3]]


@pytest.mark.needs("egl")
def test_explain_prints_the_hand_computed_terms(tmp_path):
    program = tmp_path / "probe.py"
    program.write_text(PROGRAM)
    result = explain(tmp_path, program, "--pixel", 32, ROW, "--frame", 1, "--keys", "<NONE>x")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "per fragment shading" in out and "light 0 (positional)" in out
    assert "attenuation 0.1667, spot 1.0000, n.l 1.0000" in out
    assert close(row_values(out, "global ambient (a_cm * a_cs)"), [0.04] * 3, 1e-4)
    assert close(row_values(out, "L0 ambient (att * spot * a_cm * a_cl)"), [0.02] * 3, 1e-4)
    assert close(row_values(out, "L0 diffuse (... * max(n.l, 0) * d d)"), [0.8 / 6] * 3, 1e-4)
    assert close(row_values(out, "sum before clamping"), [0.04 + 0.92 / 6] * 3, 1e-4)
    shown = next(line for line in out.splitlines() if "shown pixel" in line)
    assert "difference 0 LSB" in shown or "difference 1 LSB" in shown
    assert "WARNING" not in out


def test_explain_rejects_a_pixel_outside_and_a_missing_frame(tmp_path):
    program = tmp_path / "probe.py"
    program.write_text(PROGRAM)
    outside = explain(tmp_path, program, "--pixel", 64, 0, "--backend", "cpu")
    assert outside.returncode == 2 and "outside the 64x64 frame" in outside.stderr
    script = tmp_path / "sphere.py"
    script.write_text(SCENE)
    missing = explain(tmp_path, script, "--pixel", 1, 1, "--frame", 3, "--backend", "cpu")
    assert missing.returncode == 2 and "there is only frame 0" in missing.stderr


SCENE = textwrap.dedent("""
    from glfixed import Camera, Light, Material, Mesh, Scene
    SIZE = (96, 96)
    scene = Scene(meshes=[Mesh.sphere(1.0, 48, 48, material=Material(specular=(1, 1, 1, 1), shininess=10))],
                  lights=[Light.directional((0, 0, 1))], camera=Camera(eye=(0, 0, 5)), shading="fragment")
""")


@pytest.mark.needs("egl")
def test_explain_a_scene_script(tmp_path):
    """The sphere's centre faces the eye and the light: n = l = v = h = (0, 0, 1) there,
    so n.l = 1 and (n.h)^10 = 1, to the pixel's offset from the exact centre."""
    script = tmp_path / "sphere.py"
    script.write_text(SCENE)
    result = explain(tmp_path, script, "--pixel", 48, 48)
    assert result.returncode == 0, result.stderr
    line = next(line for line in result.stdout.splitlines() if "at the fragment" in line)
    n_dot_l = float(line.split("n.l ")[1].split(",")[0])
    spec = float(line.split("(n.h)^10 ")[1])
    assert n_dot_l > math.cos(math.radians(3)) and spec > 0.97
    assert "WARNING" not in result.stdout
