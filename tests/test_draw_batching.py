"""Runs of consecutive draws issued as one batch (backends/runs.py, GpuBackend._draw_run).

A run must give the image the same draws give one by one, bit for bit: every
scene here is drawn twice on the GPU backend, runs on and off, and the two images
compared exactly; the run counter says that runs formed.  The scenes cover what a
run computes once for all its draws (modelviews, normal matrices, rescale) and
what it binds per draw (the uniform block of each material, both faces, every
light; eye-space fog and texgen; per-fragment lighting), and the changes that
must keep draws apart (anything but the modelview and the materials).  Against
Mesa: tests/test_bench.py draws the 64-sphere scene at 1 LSB.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

import glfixed
from glfixed import glu
from glfixed.backends import runs
from glfixed.bench_scenes import frustum, lights_setup
from glfixed.frame import Clear, RenderState
from glfixed.gl import *  # noqa: F403
from glfixed.glut.shapes import glutSolidCube, glutSolidSphere

pytestmark = pytest.mark.needs("egl")
from lit_frame import begin_lit_frame

SIZE = 96


def _grid(per_object: Callable[[int, int], None], draw: Callable[[], None], n: int = 4) -> None:
    for i in range(n):
        for j in range(n):
            glPushMatrix()
            glTranslatef(-0.9 + 1.8 * (i + 0.5) / n, -0.9 + 1.8 * (j + 0.5) / n, 0.0)
            per_object(i, j)
            draw()
            glPopMatrix()


def _setup(lights: int = 1) -> None:
    begin_lit_frame(SIZE, lights, (0.0, 0.0, 0.0, 1.0))


def materials_scene(lights: int = 1) -> None:
    _setup(lights)
    quadric = glu.gluNewQuadric()
    _grid(lambda i, j: glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2 + 0.2 * i, 0.3 + 0.2 * j, 0.5, 1.0)),
          lambda: glu.gluSphere(quadric, 0.2, 12, 8))


def every_material_property_scene() -> None:
    _setup(3)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.2, 0.1, 1.0))

    def per_object(i: int, j: int) -> None:
        glMaterialfv(GL_FRONT, GL_AMBIENT, (0.1 * i, 0.2, 0.3, 1.0))
        glMaterialfv(GL_FRONT, GL_EMISSION, (0.0, 0.05 * j, 0.0, 1.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.1 * (i + j), 0.5, 1.0))
        glMaterialf(GL_FRONT, GL_SHININESS, 5.0 + 20.0 * i)
        glMaterialfv(GL_BACK, GL_DIFFUSE, (0.9, 0.2 * i, 0.1 * j, 1.0))
        glRotatef(30.0 * (i + j), 1.0, 1.0, 0.0)  # the back faces of the open cylinders show

    quadric = glu.gluNewQuadric()
    _grid(per_object, lambda: glu.gluCylinder(quadric, 0.15, 0.1, 0.3, 10, 2))


def scaled_fogged_scene() -> None:
    _setup(2)
    glEnable(GL_RESCALE_NORMAL)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 4.0)
    glFogf(GL_FOG_END, 6.0)
    glFogfv(GL_FOG_COLOR, (0.2, 0.3, 0.4, 1.0))

    def per_object(i: int, j: int) -> None:
        glTranslatef(0.0, 0.0, -0.5 * i)
        glScalef(0.5 + 0.25 * j, 0.5 + 0.25 * j, 0.5 + 0.25 * j)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.1 * j, 0.9, 1.0))

    _grid(per_object, lambda: glutSolidSphere(0.3, 10, 8))


def texgen_scene() -> None:
    _setup(1)
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    checker = np.kron((np.indices((4, 4)).sum(axis=0) % 2) * 255, np.ones((2, 2))).astype(np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, checker.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(GL_S, GL_EYE_PLANE, (2.0, 0.0, 0.0, 0.0))
    glEnable(GL_TEXTURE_GEN_S)
    _grid(lambda i, j: glMaterialfv(GL_FRONT, GL_DIFFUSE, (1.0, 0.3 * i, 0.3 * j, 1.0)), lambda: glutSolidCube(0.3))


def per_fragment_scene() -> None:
    _setup(2)
    glShadeModel(GL_PER_FRAGMENT_GLFIXED)
    quadric = glu.gluNewQuadric()
    _grid(lambda i, j: glMaterialfv(GL_FRONT, GL_SPECULAR, (0.2 * i, 0.9, 0.2 * j, 1.0)),
          lambda: glu.gluSphere(quadric, 0.2, 12, 8))


def immediate_scene() -> None:
    _setup(1)

    def triangle() -> None:
        glBegin(GL_TRIANGLES)
        glNormal3f(0.0, 0.0, 1.0)
        for x, y in ((-0.15, -0.15), (0.15, -0.15), (0.0, 0.15)):
            glVertex3f(x, y, 0.0)
        glEnd()

    _grid(lambda i, j: glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3 * i, 0.3 * j, 0.8, 1.0)), triangle)


def light_colours_scene() -> None:
    _setup(2)
    glEnable(GL_COLOR_MATERIAL)  # the shader forms the diffuse products from the light's colour itself
    glColorMaterial(GL_FRONT, GL_DIFFUSE)

    def per_object(i: int, j: int) -> None:
        glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.25 * i, 0.5, 0.25 * j, 1.0))
        glLightfv(GL_LIGHT1, GL_SPECULAR, (0.9, 0.2 * i, 0.2 * j, 1.0))
        glColor3f(0.9, 0.8, 0.7)

    quadric = glu.gluNewQuadric()
    _grid(per_object, lambda: glu.gluSphere(quadric, 0.2, 12, 8))


def unlit_scene() -> None:
    _setup(1)
    glDisable(GL_LIGHTING)
    _grid(lambda i, j: glRotatef(20.0 * i, 0.0, 0.0, 1.0), lambda: glutSolidCube(0.25))


SCENES = {
    "materials": (materials_scene, 1),
    "materials-8-lights": (lambda: materials_scene(8), 1),
    "every-material-property-two-side": (every_material_property_scene, 1),
    "rescale-fog": (scaled_fogged_scene, 1),
    "eye-linear-texgen": (texgen_scene, 1),
    "per-fragment": (per_fragment_scene, 1),
    "light-colours-colour-material": (light_colours_scene, 1),
    "immediate-mode": (immediate_scene, 1),
    "unlit": (unlit_scene, 1),
}


@pytest.fixture(scope="module")
def ctx():
    context = glfixed.create_context(SIZE, SIZE, backend="egl")
    yield context
    context.release()


def _draw(ctx, scene: Callable[[], None], merge: bool, monkeypatch) -> tuple[np.ndarray, int, int]:
    with monkeypatch.context() as patch:
        if not merge:
            patch.setattr(runs, "batches", lambda commands: iter(commands))
        ctx.make_current()
        ctx.reset_state()
        stats = ctx.backend.stats
        runs_before, draws_before = stats["runs"], stats["draws"]
        scene()
        image = ctx.image()
        return image, stats["runs"] - runs_before, stats["draws"] - draws_before


@pytest.mark.parametrize("name", list(SCENES))
def test_runs_give_the_image_of_the_draws_one_by_one(ctx, monkeypatch, name):
    scene, _ = SCENES[name]
    merged, merged_runs, merged_draws = _draw(ctx, scene, True, monkeypatch)
    single, single_runs, single_draws = _draw(ctx, scene, False, monkeypatch)
    assert single_runs == 0 and single_draws == merged_draws == 16
    assert merged_runs == 1  # the sixteen draws went as one run
    assert (single[..., :3] > 20).any(axis=2).mean() > 0.05  # the objects are there
    np.testing.assert_array_equal(merged, single)


def _recorded(scene: Callable[[], None]) -> list[object]:
    ctx = glfixed.create_context(SIZE, SIZE, backend="cpu")
    try:
        scene()
        return ctx.tracker.take_commands()
    finally:
        ctx.release()


def _batch_sizes(commands) -> list[int]:
    return [len(c) if isinstance(c, list) else 1 for c in runs.batches(commands) if not isinstance(c, Clear)]


def test_only_the_modelview_the_materials_and_light_colours_may_differ():
    quadric = glu.gluNewQuadric()

    def changes_between(change: Callable[[int], None]) -> Callable[[], None]:
        def scene() -> None:
            _setup(1)
            for k in range(4):
                change(k)
                glPushMatrix()
                glTranslatef(0.3 * k - 0.45, 0.0, 0.0)
                glu.gluSphere(quadric, 0.1, 8, 6)
                glPopMatrix()
        return scene

    assert _batch_sizes(_recorded(changes_between(lambda k: None))) == [4]
    assert _batch_sizes(_recorded(changes_between(
        lambda k: glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, (0.25 * k, 0.5, 0.5, 1.0))))) == [4]
    # any other state change keeps the draws apart: a new snapshot, no common base
    assert _batch_sizes(_recorded(changes_between(lambda k: glLineWidth(1.0 + k)))) == [1, 1, 1, 1]
    # a light's colours are numbers too: one run; its position is not
    assert _batch_sizes(_recorded(changes_between(
        lambda k: glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.2 * k, 0.5, 0.5, 1.0))))) == [4]
    assert _batch_sizes(_recorded(changes_between(
        lambda k: glLightfv(GL_LIGHT0, GL_POSITION, (0.2 * k, 0.5, 1.0, 0.0))))) == [1, 1, 1, 1]
    # another projection, another mesh (slices), points: apart
    def projection_changes(k: int) -> None:
        glMatrixMode(GL_PROJECTION)
        glScalef(1.0, 1.0 + 0.01 * k, 1.0)
        glMatrixMode(GL_MODELVIEW)

    assert _batch_sizes(_recorded(changes_between(projection_changes))) == [1, 1, 1, 1]

    def other_meshes_and_kinds() -> None:
        _setup(1)
        for k in range(3):  # other meshes: one run
            glu.gluSphere(quadric, 0.1, 8 + k, 6)
        glBegin(GL_LINES)  # another kind of primitive: apart
        glVertex3f(0.0, 0.0, 0.0)
        glVertex3f(0.1, 0.0, 0.0)
        glEnd()

    assert _batch_sizes(_recorded(other_meshes_and_kinds)) == [3, 1]


def test_a_material_or_light_colour_change_derives_the_snapshot_and_keeps_every_other_field():
    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        lights_setup(glfixed.gl, 2)
        first = ctx.tracker.render_state()
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0))
        second = ctx.tracker.render_state()
        glMaterialfv(GL_BACK, GL_EMISSION, (0.4, 0.0, 0.0, 1.0))
        third = ctx.tracker.render_state()
        assert first.base is None and second.base is first and third.base is first
        assert len({first.serial, second.serial, third.serial}) == 3
        assert second.front_material.diffuse == (0.1, 0.2, 0.3, 1.0)
        assert third.back_material.emission == (0.4, 0.0, 0.0, 1.0)
        assert first.front_material.diffuse != second.front_material.diffuse
        assert third.lights is first.lights  # unchanged lights: the very tuple
        glLightfv(GL_LIGHT1, GL_SPECULAR, (0.3, 0.2, 0.1, 1.0))
        fourth = ctx.tracker.render_state()
        assert fourth.base is first and fourth.lights[1].specular == (0.3, 0.2, 0.1, 1.0)
        assert fourth.lights[0] is first.lights[0] and fourth.front_material is third.front_material
        for name in RenderState.__dataclass_fields__:
            if name not in ("front_material", "back_material", "lights", "base", "serial"):
                assert getattr(fourth, name) is getattr(first, name), name
        glEnable(GL_CULL_FACE)  # any other change: a snapshot taken afresh
        assert ctx.tracker.render_state().base is None
    finally:
        ctx.release()


def test_normal_matrices_are_normal_matrix_bit_for_bit():
    from glfixed.backends.gpu import normal_matrices, normal_matrix

    rng = np.random.default_rng(5)
    modelviews = np.tile(np.eye(4), (60, 1, 1))
    modelviews[:, :3, :3] = rng.normal(size=(60, 3, 3)) * rng.choice([1e-3, 1.0, 50.0], size=(60, 1, 1))
    modelviews[0, :3, :3] = np.diag([1.0, 1.0, 0.0])  # singular: the pseudo-inverse
    for rescale, normalize in ((False, False), (True, False), (True, True)):
        batch = normal_matrices(modelviews, rescale, normalize)
        for mv, nm in zip(modelviews, batch):
            np.testing.assert_array_equal(nm, normal_matrix(mv, rescale, normalize))
    # a run whose draws share one 3x3 (only their translations differ) takes its normal
    # matrix once: the same values; one that differs only in a zero's sign does not
    shared = np.tile(modelviews[7], (5, 1, 1))
    shared[:, :3, 3] = rng.normal(size=(5, 3))
    signed = shared.copy()
    signed[:, :3, :3] = np.diag([1.0, 3.0, 2.0])
    signed[3, 0, 1] = -0.0
    for rescale, normalize in ((False, False), (True, False), (True, True)):
        for run in (shared, signed):
            for mv, nm in zip(run, normal_matrices(run, rescale, normalize)):
                np.testing.assert_array_equal(nm, normal_matrix(mv, rescale, normalize))
                assert np.array_equal(np.signbit(nm), np.signbit(normal_matrix(mv, rescale, normalize)))


def test_matrices_held_by_a_program_follow_the_modelview_across_frames():
    """A program keeps the matrices of a camera set once (GpuBackend._bind_program skips
    writing them again); every change of the modelview, and a run that wrote its own
    draws' matrices into the same program, must still reach the picture."""

    def fresh(setup: Callable[[], None]) -> np.ndarray:
        ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
        try:
            frustum(glfixed.gl, SIZE, SIZE)
            lights_setup(glfixed.gl, 1)
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            setup()
            return ctx.read_color().copy()
        finally:
            ctx.release()

    quadric = glu.gluNewQuadric()
    left = lambda: (glTranslatef(-0.6, 0.0, 0.0), glu.gluSphere(quadric, 0.5, 16, 16))  # noqa: E731
    right = lambda: (glTranslatef(0.6, 0.2, 0.0), glu.gluSphere(quadric, 0.5, 16, 16))  # noqa: E731

    def both() -> None:
        for draw in (left, right):
            glPushMatrix()
            draw()
            glPopMatrix()

    def run_from_left() -> None:
        glTranslatef(-0.6, 0.0, 0.0)
        both()

    expected_left, expected_right, expected_run = fresh(left), fresh(right), fresh(run_from_left)
    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    try:
        frustum(glfixed.gl, SIZE, SIZE)
        lights_setup(glfixed.gl, 1)

        def frame() -> np.ndarray:
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            glu.gluSphere(quadric, 0.5, 16, 16)
            return ctx.read_color().copy()

        assert not np.array_equal(expected_left, expected_right)
        glPushMatrix()
        glTranslatef(-0.6, 0.0, 0.0)
        np.testing.assert_array_equal(frame(), expected_left)
        np.testing.assert_array_equal(frame(), expected_left)  # the held matrices
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        both()  # one run of two draws through the same program; its pops give back the very same top
        runs_before = ctx.backend.stats["runs"]
        np.testing.assert_array_equal(ctx.read_color(), expected_run)
        assert ctx.backend.stats["runs"] == runs_before + 1
        np.testing.assert_array_equal(frame(), expected_left)  # the run's matrices are not held
        glPopMatrix()
        glPushMatrix()
        glTranslatef(0.6, 0.2, 0.0)
        np.testing.assert_array_equal(frame(), expected_right)
        glPopMatrix()
    finally:
        ctx.release()
