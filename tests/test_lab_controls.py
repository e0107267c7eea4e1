"""The lab's override API (glfixed.lab.controls) and marker maths (glfixed.lab.markers),
headless: an override draws exactly what the program setting the same value draws,
Reset gives the program's value back, bad values raise."""

from __future__ import annotations

import math

import numpy as np
import pytest

import oracles

import glfixed
from glfixed.gl import *  # noqa: F403
from glfixed.lab.controls import LabControls
from glfixed.lab.markers import Markers, project, unproject
from glfixed.transforms import perspective


@pytest.fixture(params=["egl", "cpu"])
def ctx(request):
    try:
        context = glfixed.create_context(48, 48, backend=request.param)
    except (glfixed.ContextError, ImportError) as error:
        oracles.unavailable(request.param, str(error))
    yield context
    context.release()


def scene(shininess: float = 50.0, light_position=(1.0, 1.0, 1.0, 0.0), fog: bool = False) -> None:
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)
    if fog:
        glEnable(GL_FOG)
        glFogi(GL_FOG_MODE, GL_EXP)
        glFogf(GL_FOG_DENSITY, 0.3)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -1.0)
    from glfixed.glut import glutSolidSphere

    glutSolidSphere(0.8, 24, 24)


def test_an_override_draws_what_the_program_setting_it_draws(ctx):
    controls = LabControls(lambda: ctx.tracker)
    scene(shininess=8.0, light_position=(-0.5, 0.3, 1.0, 0.0), fog=True)
    programmed = ctx.read_color()
    ctx.reset_state()
    controls.set_material("front", shininess=8.0)
    controls.set_light(0, position=(-0.5, 0.3, 1.0, 0.0))
    controls.set_fog(enabled=True, mode=GL_EXP, density=0.3)
    scene()  # the program's own values: shininess 50, light at (1, 1, 1, 0), no fog
    overridden = ctx.read_color()
    assert np.array_equal(programmed, overridden)
    # the program's state is its own; the drawn one has the overrides
    assert ctx.tracker.program_state().front_material.shininess == 50.0
    assert ctx.tracker.render_state().front_material.shininess == 8.0
    assert controls.overridden("material") and controls.overridden("fog") and controls.overridden("light 0")
    controls.reset("material")
    controls.reset("lights")
    controls.reset("fog")
    assert not any(controls.overridden(s) for s in ("material", "fog", "lights", "light 0"))
    scene()
    assert not np.array_equal(ctx.read_color(), programmed)  # reset: the program's own picture again


def test_sections_and_their_resets():
    with glfixed.create_context(8, 8, backend="cpu") as ctx:
        calls = []
        controls = LabControls(lambda: ctx.tracker, lambda: calls.append(1))
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT1)
        controls.set_light_model(ambient=(0.1, 0.2, 0.3), local_viewer=True, two_side=True, separate_specular=True)
        controls.set_color_material(enabled=True, face=GL_BACK, mode=GL_SPECULAR)
        controls.set_shading(GL_PER_FRAGMENT_GLFIXED)
        controls.set_specular_model(GL_PHONG_REFLECTION_GLFIXED)
        controls.set_light(1, enabled=False, spot_cutoff=30.0, spot_exponent=4.0, spot_direction=(0, 0, -1))
        controls.set_light(2, enabled=True, diffuse=(1, 0, 0))
        st = controls.effective()
        assert st.light_model_ambient == (0.1, 0.2, 0.3, 1.0) and st.local_viewer and st.two_side
        assert st.separate_specular and st.color_material and st.color_material_face == GL_BACK
        assert st.color_material_mode == GL_SPECULAR and st.shade_model == GL_PER_FRAGMENT_GLFIXED
        assert st.specular_model == GL_PHONG_REFLECTION_GLFIXED
        assert not st.lights[1].enabled and st.lights[1].spot_cutoff == 30.0 and st.lights[1].spot_exponent == 4.0
        assert st.lights[2].enabled and st.lights[2].diffuse == (1.0, 0.0, 0.0, 1.0)
        assert len(calls) == 6  # one redraw asked per call
        program = controls.program()
        assert program.lights[1].enabled and not program.lights[2].enabled and not program.two_side
        for section in ("light model", "color material", "shading", "lights"):
            assert controls.overridden(section)
            controls.reset(section)
            assert not controls.overridden(section)
        st = controls.effective()
        assert st.lights[1].enabled and not st.lights[2].enabled and not st.local_viewer
        assert st.shade_model == GL_SMOOTH and not st.color_material


def test_the_keys_and_the_panel_share_one_override_layer():
    with glfixed.create_context(8, 8, backend="cpu") as ctx:
        controls = LabControls(lambda: ctx.tracker)
        glEnable(GL_LIGHT3)
        ctx.tracker.overrides.lights_off = frozenset({3})  # the viewer's key 3
        ctx.tracker.changed()
        assert not controls.effective().lights[3].enabled and controls.overridden("light 3")
        controls.set_light(3, enabled=True)  # the panel's checkbox turns it back on
        assert controls.effective().lights[3].enabled and ctx.tracker.overrides.lights_off == frozenset()
        controls.reset("light 3")
        assert not controls.overridden("light 3")


def test_directional_and_positional_switch_keeps_the_point():
    with glfixed.create_context(8, 8, backend="cpu") as ctx:
        controls = LabControls(lambda: ctx.tracker)
        glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 4.0, 6.0, 2.0))
        controls.set_light(0, directional=True)
        assert controls.effective().lights[0].position == (1.0, 2.0, 3.0, 0.0)
        controls.set_light(0, directional=False)
        assert controls.effective().lights[0].position == (1.0, 2.0, 3.0, 1.0)


def test_texturing_and_the_environment_mode():
    with glfixed.create_context(8, 8, backend="cpu") as ctx:
        controls = LabControls(lambda: ctx.tracker)
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes([255, 0, 0, 255]))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glEnable(GL_TEXTURE_2D)
        assert controls.effective().texture.env_mode == GL_MODULATE
        controls.set_env_mode(GL_DECAL)
        assert controls.effective().texture.env_mode == GL_DECAL
        assert controls.program().texture.env_mode == GL_MODULATE
        controls.set_texturing(False)
        assert controls.effective().texture is None
        controls.reset("texturing")
        assert controls.effective().texture.env_mode == GL_MODULATE


@pytest.mark.parametrize("call", [
    lambda c: c.set_material("front", shininess=129.0),
    lambda c: c.set_material("side", shininess=1.0),
    lambda c: c.set_material("front", glow=(1, 1, 1)),
    lambda c: c.set_light(8, enabled=True),
    lambda c: c.set_light(0, spot_cutoff=95.0),
    lambda c: c.set_light(0, spot_exponent=-1.0),
    lambda c: c.set_light(0, linear_attenuation=-0.5),
    lambda c: c.set_light(0, colour=(1, 1, 1)),
    lambda c: c.set_shading(GL_LINEAR),
    lambda c: c.set_env_mode(GL_LINEAR),
    lambda c: c.set_fog(mode=GL_MODULATE),
    lambda c: c.set_fog(density=-1.0),
    lambda c: c.set_color_material(mode=GL_SHININESS),
    lambda c: c.reset("everything"),
])
def test_bad_values_raise_and_change_nothing(call):
    with glfixed.create_context(8, 8, backend="cpu") as ctx:
        controls = LabControls(lambda: ctx.tracker)
        before = controls.effective()
        with pytest.raises(ValueError):
            call(controls)
        after = controls.effective()
        assert after.lights == before.lights and after.front_material == before.front_material
        assert after.fog_density == before.fog_density and after.shade_model == before.shade_model


# -- markers ------------------------------------------------------------------------------------


def test_project_and_unproject_are_inverse_and_a_drag_keeps_the_depth():
    projection = perspective(45.0, 1.5, 0.5, 20.0)
    viewport, height = (0, 0, 300, 200), 200
    point = np.array([0.4, -0.3, -4.0])
    x, y, z = project(point, projection, viewport, height)
    assert np.allclose(unproject(x, y, z, projection, viewport, height), point)
    markers = Markers(projection, viewport, height, np.array([0.0, 0.0, -4.0]), 70.0)
    moved = markers.drag((0.4, -0.3, -4.0, 1.0), x + 20, y)
    assert moved[3] == 1.0 and math.isclose(moved[2], -4.0, rel_tol=1e-9)
    # 20 pixels of 300 across a view 2 * 4 * tan(22.5 deg) * 1.5 wide at depth 4
    assert math.isclose(moved[0] - 0.4, 20 / 300 * 2 * 4 * math.tan(math.radians(22.5)) * 1.5, rel_tol=1e-9)
    assert math.isclose(moved[1], -0.3, abs_tol=1e-12)


def test_a_directional_marker_sits_on_its_circle_and_keeps_its_hemisphere():
    markers = Markers(np.eye(4), (0, 0, 200, 200), 200, np.zeros(3), 50.0)
    assert markers.centre_pixel() == (100.0, 100.0)
    x, y, facing = markers.place((0.6, 0.0, -0.8, 0.0))
    assert (x, y, facing) == (130.0, 100.0, False)
    assert np.allclose(markers.drag((0.6, 0.0, -0.8, 0.0), 100.0, 75.0), (0.0, 0.5, -math.sqrt(0.75), 0.0))
    assert np.allclose(markers.drag((0.0, 0.0, 1.0, 0.0), 200.0, 100.0), (1.0, 0.0, 0.0, 0.0))  # past the rim
