"""Textures by role on a scene API Mesh (base colour, light map, cube-map environment):
each takes its texture unit, renders alike on the GPU backend, Mesa's fixed function
(legacy) and the CPU reference, reflects in world space, and bad values raise."""

from __future__ import annotations

import numpy as np
import pytest

from glfixed import Camera, CubeTexture, Light, Material, Mesh, Renderer, Scene, Texture
from glfixed.constants import GL_COMBINE, GL_REFLECTION_MAP, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP

FACE_COLORS = [(255, 0, 0), (0, 255, 255), (0, 255, 0), (255, 0, 255), (0, 0, 255), (255, 255, 0)]


def solid_faces(n: int = 8) -> list[np.ndarray]:
    return [np.tile(np.uint8(c), (n, n, 1)) for c in FACE_COLORS]


def patterned_faces(n: int = 16) -> list[np.ndarray]:
    rng = np.random.default_rng(3)
    return [np.clip(np.float64(c) / 255 * 0.6 + rng.random((n, n, 3)) * 0.4, 0, 1) for c in FACE_COLORS]


def quad(normal_axis: int, **kwargs) -> Mesh:
    """A unit quad facing +axis (0: x, 2: z) at the origin, texture coordinates 0..1."""
    corners = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)], dtype=np.float32)
    if normal_axis == 2:
        position = np.c_[corners, np.zeros(4)]
    else:
        position = np.c_[np.zeros(4), corners[:, 1], -corners[:, 0]]
    normal = np.tile(np.eye(3, dtype=np.float32)[normal_axis], (4, 1))
    return Mesh(position, normal, texcoord=(corners + 1) / 2, indices=[0, 1, 2, 0, 2, 3], **kwargs)


def full_scene() -> Scene:
    """A lit sphere with all three roles, and a quad with a light map only."""
    rng = np.random.default_rng(11)
    base = Texture(rng.random((16, 16, 3)) * 0.5 + 0.5, filter="linear")
    light_map = Texture(np.linspace(0.2, 1.0, 64).reshape(8, 8), filter="linear", mipmaps=False)
    sphere = Mesh.sphere(0.8, 24, 16, material=Material(diffuse=(0.9, 0.9, 0.9, 1)), texture=base,
                         light_map=light_map, environment=CubeTexture(patterned_faces(), reflectivity=0.5),
                         transform=np.diag([1.0, 1.0, 1.0, 1.0]))
    floor = quad(2, texture=base, light_map=light_map, transform=np.array(
        [[1.5, 0, 0, 0], [0, 1.5, 0, 0], [0, 0, 1, -1.5], [0, 0, 0, 1]], dtype=np.float64))
    floor_coords = floor.texcoord[:, :2][:, ::-1]  # the light map's own coordinates: transposed
    floor = quad(2, texture=base, light_map=light_map, light_map_texcoord=floor_coords, transform=floor.transform)
    return Scene(meshes=[floor, sphere], lights=[Light.directional((0.3, 0.5, 1.0))],
                 camera=Camera(eye=(1.0, 1.5, 4.5), fovy=40.0, near=1.0, far=20.0))


@pytest.fixture(scope="module")
def pictures():
    scene = full_scene()
    out = {}
    for backend in ("egl", "legacy", "cpu"):
        with Renderer(96, 96, backend=backend) as renderer:
            out[backend] = renderer.render(scene)
    return out


def test_roles_render_alike_on_gpu_and_mesa(pictures, image_compare):
    assert pictures["egl"][..., :3].std() > 20
    image_compare(pictures["legacy"], pictures["egl"], atol=1, max_fraction=0.001)


def test_roles_render_alike_on_the_cpu_reference(pictures, image_compare):
    image_compare(pictures["egl"], pictures["cpu"], atol=2, max_fraction=0.01, mask_edges=True)


def test_each_role_takes_a_unit_in_order():
    scene = full_scene()
    with Renderer(32, 32, backend="cpu") as renderer:
        renderer._record(scene)
        draws = [c for c in renderer.context.tracker.pending_commands() if hasattr(c, "state")]
    floor, sphere = draws[-2].state, draws[-1].state
    assert [u.texture.target for u in floor.units] == [GL_TEXTURE_2D, GL_TEXTURE_2D]
    assert [u.texture.target for u in sphere.units] == [GL_TEXTURE_2D, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP]
    environment = sphere.units[2]
    assert [g.mode for g in environment.texgen if g.enabled] == [GL_REFLECTION_MAP] * 3
    assert environment.texture.env_mode == GL_COMBINE and environment.texture.env_color[3] == 0.5
    # the light map's own texture coordinates reach unit 1
    assert np.allclose(draws[-2].texcoords[0], scene.meshes[0].light_map_texcoord)


def test_light_map_darkens_where_it_is_dark():
    white = Texture(np.ones((4, 4, 3)), filter="nearest", mipmaps=False, mode="replace")
    dark_left = np.ones((4, 4))
    dark_left[:, :2] = 0.25
    light_map = Texture(dark_left, filter="nearest", mipmaps=False)
    scene = Scene(meshes=[quad(2, texture=white, light_map=light_map)],
                  camera=Camera(eye=(0, 0, 2), ortho_height=2.0))
    for backend in ("egl", "cpu", "legacy"):
        with Renderer(16, 16, backend=backend) as renderer:
            picture = renderer.render(scene)
        assert tuple(picture[8, 3, :3]) == (64, 64, 64) and tuple(picture[8, 12, :3]) == (255, 255, 255), backend


@pytest.mark.parametrize("backend", ["egl", "cpu", "legacy"])
def test_environment_reflects_in_world_space(backend):
    """A mirror facing the camera reflects the face behind the camera, wherever the camera is."""
    cube = CubeTexture(solid_faces(), reflectivity=1.0, filter="nearest", mipmaps=False)
    black = Material(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(0, 0, 0, 1))
    for axis, eye, face in ((2, (0, 0, 3), 4), (0, (3, 0, 0), 0)):
        scene = Scene(meshes=[quad(axis, environment=cube, material=black)],
                      camera=Camera(eye=eye, ortho_height=1.0, near=0.5, far=10.0))
        with Renderer(16, 16, backend=backend) as renderer:
            picture = renderer.render(scene)
        assert tuple(picture[8, 8, :3]) == FACE_COLORS[face], (axis, tuple(picture[8, 8]))


def test_mask_pass_ignores_textures():
    scene = full_scene()
    with Renderer(48, 48, backend="cpu") as renderer:
        mask = renderer.render(scene, outputs="mask")
    assert set(np.unique(mask)) == {-1, 0, 1}


def test_bad_cube_textures_raise():
    with pytest.raises(ValueError, match="6 faces"):
        CubeTexture(solid_faces()[:5])
    with pytest.raises(ValueError, match="square"):
        CubeTexture([np.zeros((4, 8, 3))] * 6)
    with pytest.raises(ValueError, match="square"):
        CubeTexture(solid_faces(8)[:5] + solid_faces(4)[:1])
    with pytest.raises(ValueError, match="reflectivity"):
        CubeTexture(solid_faces(), reflectivity=1.5)
    with pytest.raises(TypeError, match="environment"):
        Mesh([(0, 0, 0)], environment=Texture(np.zeros((2, 2))))
    with pytest.raises(ValueError, match="light map texcoords"):
        Mesh([(0, 0, 0), (1, 0, 0)], light_map_texcoord=[(0, 0)])


def test_cube_texture_from_files(tmp_path):
    from PIL import Image

    paths = []
    for i, face in enumerate(solid_faces(4)):
        face = face.copy()
        face[0, :] = 255  # a white top row stays the top row
        paths.append(tmp_path / f"{i}.png")
        Image.fromarray(face).save(paths[-1])
    cube = CubeTexture.from_files(paths)
    assert all(np.array_equal(f[0], np.full((4, 4), 255)) for f in cube.faces)
    assert tuple(cube.faces[2][1, 0]) == (*FACE_COLORS[2], 255)
