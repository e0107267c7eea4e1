"""Colour material fidelity (issue 9 item 8) and three-value colours (item 7), against Mesa.

* While GL_COLOR_MATERIAL is on, the tracked properties follow the current colour, and
  keep it when tracking stops or moves to other properties (GL 2.1 section 2.14.3).
  Checked with glGetMaterialfv after the same call sequences on Mesa (through PyOpenGL,
  Mesa's own state machine) and on glfixed; and with the measured case, where the next
  object came out white instead of blue, drawn by Mesa and by glfixed.
* A colour parameter given three values is (r, g, b, 1); Mesa reads the same r, g, b.
"""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.contexts.compat import create_compat_context  # before OpenGL.GL

pytestmark = pytest.mark.needs("legacy")

SIZE = 64


def _on_mesa(sequence):
    ctx = create_compat_context(SIZE, SIZE)
    try:
        with ctx.current():
            from OpenGL import GL

            GL.glViewport(0, 0, SIZE, SIZE)
            return sequence(GL)
    finally:
        ctx.release()


def _on_glfixed(sequence, backend: str = "cpu"):
    import glfixed.gl as gl

    ctx = glfixed.create_context(SIZE, SIZE, backend=backend)
    try:
        result = sequence(gl)
        assert gl.glGetError() == gl.GL_NO_ERROR
        return result
    finally:
        ctx.release()


def _draw(gl) -> None:
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(0.0, 0.0, 0.0)
    gl.glVertex3f(0.1, 0.0, 0.0)
    gl.glVertex3f(0.0, 0.1, 0.0)
    gl.glEnd()


def _material(gl, face=None) -> np.ndarray:
    face = gl.GL_FRONT if face is None else face
    return np.array([np.asarray(gl.glGetMaterialfv(face, p), np.float64)
                     for p in (gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_EMISSION)])


# Each sequence sets the colour after enabling tracking (the case where Mesa 22.3.6 does not
# copy the colour at glEnable is test_enable_copies_the_current_colour).
def _emission_then_ambient_and_diffuse(gl):
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.0, 0.0, 1.0)
    _draw(gl)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glColor3f(1.0, 0.2, 0.1)
    _draw(gl)
    return _material(gl)


def _disable_after_colours(gl):
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(1.0, 0.0, 0.0)
    _draw(gl)
    gl.glColor4f(0.0, 0.5, 1.0, 0.5)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.3, 0.3, 0.3)  # not tracked any more
    return _material(gl)


def _colour_inside_begin_end(gl):
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(0.0, 0.0, 0.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(0.1, 0.0, 0.0)
    gl.glColor3f(0.2, 0.4, 0.6)
    gl.glVertex3f(0.0, 0.1, 0.0)
    gl.glColor3f(0.9, 0.8, 0.7)  # after the last vertex: still the current colour
    gl.glEnd()
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR)
    gl.glColor3f(0.5, 0.5, 0.0)
    return np.concatenate([_material(gl), _material(gl, gl.GL_BACK)])


def _material_call_on_a_tracked_property(gl):
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.1, 0.7, 0.2)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.9, 0.9, 0.9, 1.0))  # ignored while tracked
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3, 0.2, 0.1, 1.0))  # not tracked: taken
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    return _material(gl)


def _no_draw_between(gl):
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.6, 0.1, 0.9)
    before = _material(gl)  # glGetMaterialfv while tracked reads the colour
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)
    gl.glColor3f(0.2, 0.2, 0.8)
    return np.concatenate([before, _material(gl)])


def _push_pop_lighting(gl):
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.2, 0.9, 0.4)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glPopAttrib()  # the pushed materials (emission 0) and the ambient-and-diffuse tracking again
    gl.glColor3f(0.1, 0.2, 0.3)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    return _material(gl)


def _client_array_colours(gl):
    """The colour that tracking writes is the current one; glDrawArrays with no colour
    array leaves the current colour as it was."""
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.4, 0.5, 0.6)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros(9, np.float32))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)
    return _material(gl)


SEQUENCES = {f.__name__.strip("_"): f for f in (
    _emission_then_ambient_and_diffuse, _disable_after_colours, _colour_inside_begin_end,
    _material_call_on_a_tracked_property, _no_draw_between, _push_pop_lighting, _client_array_colours)}


@pytest.mark.parametrize("name", list(SEQUENCES))
def test_tracked_material_matches_mesa(name):
    expected = _on_mesa(SEQUENCES[name])
    actual = _on_glfixed(SEQUENCES[name])
    np.testing.assert_allclose(actual, expected, atol=1e-6)


def test_measured_case_by_hand():
    """Emission tracked while blue, then ambient-and-diffuse: the emission stays blue (it was
    white, the colour at glEnable, before the fix)."""
    got = _on_glfixed(_emission_then_ambient_and_diffuse)
    ambient, diffuse, specular, emission = got
    np.testing.assert_allclose(emission, (0.0, 0.0, 1.0, 1.0))
    np.testing.assert_allclose(diffuse, (1.0, 0.2, 0.1, 1.0), atol=1e-7)
    np.testing.assert_allclose(ambient, (1.0, 0.2, 0.1, 1.0), atol=1e-7)


def test_enable_copies_the_current_colour():
    """GL 2.1 section 2.14.3: enabled, the tracked properties always track the current colour,
    so glEnable takes it at once.  On Mesa 22.3.6 a glMaterial of the property, with no draw
    before glEnable, wins until the next glColor that changes the colour (measured here;
    README, Known limits)."""

    def sequence(gl):
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.8, 0.8, 1.0))
        gl.glColor3f(0.0, 1.0, 0.0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        _draw(gl)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        return np.asarray(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE))

    np.testing.assert_allclose(_on_glfixed(sequence), (0.0, 1.0, 0.0, 1.0))
    np.testing.assert_allclose(_on_mesa(sequence), (0.8, 0.8, 0.8, 1.0), atol=1e-6)


# -- three-value colours --------------------------------------------------------------------------


def _three_values(command: str, pname: str):
    def sequence(gl):
        values = {"f": (0.5, 0.25, 0.125), "i": (2**30, 2**29, 2**28)}[command[-2]]
        target = {"glLight": (gl.GL_LIGHT1,), "glMaterial": (gl.GL_FRONT,), "glLightModel": ()}[command[:-2]]
        getattr(gl, command)(*target, getattr(gl, pname), values)
        error = gl.glGetError()
        if command.startswith("glLightModel"):
            value = gl.glGetFloatv(getattr(gl, pname))
        elif command.startswith("glLight"):
            value = gl.glGetLightfv(gl.GL_LIGHT1, getattr(gl, pname))
        else:
            pname_read = gl.GL_DIFFUSE if pname == "GL_AMBIENT_AND_DIFFUSE" else getattr(gl, pname)
            value = gl.glGetMaterialfv(gl.GL_FRONT, pname_read)
        return error, np.asarray(value, np.float64)

    return sequence


THREE_VALUE_CASES = [(c, p) for c in ("glLightfv", "glLightiv") for p in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR")] + [
    (c, p) for c in ("glMaterialfv", "glMaterialiv")
    for p in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE")] + [
    ("glLightModelfv", "GL_LIGHT_MODEL_AMBIENT"), ("glLightModeliv", "GL_LIGHT_MODEL_AMBIENT")]


@pytest.mark.parametrize("command, pname", THREE_VALUE_CASES, ids=[f"{c}-{p[3:]}" for c, p in THREE_VALUE_CASES])
def test_three_value_colours_read_as_on_mesa(command, pname):
    mesa_error, mesa = _on_mesa(_three_values(command, pname))
    error, ours = _on_glfixed(lambda gl: _three_values(command, pname)(gl))
    assert error == mesa_error == 0
    np.testing.assert_allclose(ours[:3], mesa[:3], atol=1e-7)  # Mesa's fourth float is whatever followed
    assert ours[3] == 1.0


def test_other_short_parameters_still_fail(gl_cpu):
    from glfixed.gl import (GL_DIFFUSE, GL_FRONT, GL_INVALID_VALUE, GL_LIGHT0, GL_POSITION, glGetError,
                            glGetLightfv, glLightfv, glMaterialfv)

    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.5, 0.5))
    assert glGetError() == GL_INVALID_VALUE
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0))  # a position is no colour: no alpha to assume
    assert glGetError() == GL_INVALID_VALUE
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (0.0, 0.0, 1.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, 0.5)
    assert glGetError() == GL_INVALID_VALUE


@pytest.fixture
def gl_cpu(contexts):
    ctx = contexts.get("cpu", 8, 8)
    ctx.make_current()
    ctx.reset_state()
    yield ctx
    ctx.reset_state()


# -- the measured case as pictures -----------------------------------------------------------------


def _two_spheres(gl):
    """Tracking emission while blue for the left sphere, then ambient-and-diffuse for the right."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.0, 0.0, 1.0)
    quad = gl.gluNewQuadric()
    gl.glPushMatrix()
    gl.glTranslatef(-1.0, 0.0, 0.0)
    gl.gluSphere(quad, 0.8, 24, 16)
    gl.glPopMatrix()
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glColor3f(0.8, 0.1, 0.1)
    gl.glPushMatrix()
    gl.glTranslatef(1.0, 0.0, 0.0)
    gl.gluSphere(quad, 0.8, 24, 16)
    gl.glPopMatrix()
    gl.glFinish()


def _image_on_mesa(scene) -> np.ndarray:
    def run(GL):  # noqa: N803
        from OpenGL import GLU

        class Both:
            def __getattr__(self, name):
                return getattr(GL, name) if hasattr(GL, name) else getattr(GLU, name)

        scene(Both())
        data = GL.glReadPixels(0, 0, SIZE, SIZE, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(bytes(data), np.uint8).reshape(SIZE, SIZE, 4)

    return _on_mesa(run)


def _image_on_glfixed(scene, backend: str) -> np.ndarray:
    import glfixed.gl
    import glfixed.glu

    class Both:
        def __getattr__(self, name):
            return getattr(glfixed.gl, name) if hasattr(glfixed.gl, name) else getattr(glfixed.glu, name)

    ctx = glfixed.create_context(SIZE, SIZE, backend=backend)
    try:
        scene(Both())
        return ctx.read_color()
    finally:
        ctx.release()


def test_next_object_is_drawn_as_mesa_draws_it(image_compare):
    expected = _image_on_mesa(_two_spheres)
    actual = _image_on_glfixed(_two_spheres, "egl")
    right = expected[SIZE // 2, 3 * SIZE // 4].astype(int)  # the right sphere's centre (row 0 at the bottom)
    assert right[2] == 255 and right[1] < 100, f"Mesa's right sphere has the blue emission: {right}"
    image_compare(expected, actual, name="mesa", atol=1, max_fraction=0.001)


def test_next_object_on_the_cpu_reference(image_compare):
    expected = _image_on_glfixed(_two_spheres, "cpu")
    actual = _image_on_glfixed(_two_spheres, "egl")
    cov = (expected[..., :3].max(axis=2) > 0, actual[..., :3].max(axis=2) > 0)
    image_compare(expected, actual, name="cpu", atol=2, max_fraction=0.005, mask_edges=True, coverage=cov,
                  mask=~(cov[0] & cov[1]))
