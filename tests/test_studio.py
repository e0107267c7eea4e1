"""glfixed.scene.studio: the fitted camera sees the whole model, the rig sits where the
camera says, turntables turn the meshes and not the camera, raised cameras rise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from glfixed import Camera, Mesh, Renderer, Scene
from glfixed.scene import studio


def box(low, high) -> Mesh:
    corners = np.array([(x, y, z) for x in (low[0], high[0]) for y in (low[1], high[1]) for z in (low[2], high[2])])
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
             (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    return Mesh(corners, corners - corners.mean(axis=0), indices=np.array(faces).ravel())


@pytest.mark.parametrize("size", [(64, 64), (96, 48), (40, 80)])
def test_the_fitted_camera_sees_all_of_the_model(size):
    model = box((10.0, -3.0, 2.0), (16.0, 1.0, 4.0))
    scene = studio.studio_scene([model], aspect=size[0] / size[1], elevation=30.0)
    np.testing.assert_allclose(scene.camera.target, (13.0, -1.0, 3.0))
    eye = np.asarray(scene.camera.eye) - (13.0, -1.0, 3.0)
    assert math.degrees(math.asin(eye[1] / np.linalg.norm(eye))) == pytest.approx(30.0)
    with Renderer(*size, backend="cpu") as renderer:
        mask = renderer.render(scene, outputs="mask")
    drawn = mask == 0
    assert not (drawn[0].any() or drawn[-1].any() or drawn[:, 0].any() or drawn[:, -1].any())
    assert drawn.sum() > 0.1 * mask.size


def test_the_rig_is_placed_in_camera_space():
    camera = Camera(eye=(5.0, 0.0, 0.0), target=(0.0, 0.0, 0.0))  # looking down -x: right is -z
    key, fill, rim = studio.rig_lights(camera)
    view = camera.view()
    for light, (direction, brightness) in zip((key, fill, rim), studio.RIG):
        in_camera = view[:3, :3] @ np.asarray(light.position[:3])
        np.testing.assert_allclose(in_camera, np.asarray(direction) / np.linalg.norm(direction), atol=1e-12)
        assert light.position[3] == 0.0 and light.diffuse == (brightness, brightness, brightness, 1.0)
    np.testing.assert_allclose(key.position[:3], np.array([-1.0, 1.0, 1.0]) @ [[0, 0, -1], [0, 1, 0], [1, 0, 0]] /
                               math.sqrt(3), atol=1e-12)


def test_turntable_turns_the_meshes_about_the_pivot():
    moon = Mesh(np.array([(1.0, 0.0, 0.0)]), mode=0)  # one point at x = 1
    scene = Scene(meshes=[moon], camera=Camera(eye=(0, 0, 5), target=(0, 0, 0)))
    frames = studio.turntable(scene, 4)
    positions = [f.meshes[0].transform @ (1.0, 0.0, 0.0, 1.0) for f in frames]
    # counter-clockwise seen from above (+y): x -> -z -> -x -> z
    np.testing.assert_allclose(np.array(positions)[:, :3], [(1, 0, 0), (0, 0, -1), (-1, 0, 0), (0, 0, 1)], atol=1e-12)
    assert all(f.camera == scene.camera and f.lights == scene.lights for f in frames)
    assert all(f.meshes[0].key == moon.key and f.meshes[0].position is moon.position for f in frames)
    np.testing.assert_array_equal(moon.transform, np.eye(4))  # the original does not move
    with pytest.raises(ValueError):
        studio.turntable(scene, 0)


def test_raised_camera_keeps_its_distance():
    camera = Camera(eye=(0.0, 0.0, 4.0), target=(0.0, 0.0, 0.0))
    up = studio.raised(camera, 30.0)
    np.testing.assert_allclose(up.eye, (0.0, 2.0, 4.0 * math.cos(math.radians(30))), atol=1e-12)
    np.testing.assert_allclose(up.target, camera.target, atol=1e-12)
    assert studio.raised(camera, 0.0) is camera
