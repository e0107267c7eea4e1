"""Mesh.load / Mesh.from_trimesh on small files the tests write (tests/mesh_fixtures.py):
MTL colours as glMaterial, map_Kd as a texture the right way up, vertex colours through
glColorMaterial, the file's normals (smooth where vertices are shared, flat in STL),
glTF nodes and texture coordinates, and the errors for files that cannot be read."""

from __future__ import annotations

import sys

import numpy as np
import pytest
import trimesh

import mesh_fixtures as fx
from glfixed import Camera, Light, Mesh, Renderer, Scene
from glfixed.constants import GL_POINTS
from glfixed.scene import mesh_files

FRONT = Camera(eye=(0, 0, 5), ortho_height=2.0, near=1.0, far=10.0)  # x, y in [-1, 1] fill the image


def by_name(meshes: list[Mesh], textured: bool) -> Mesh:
    (mesh,) = [m for m in meshes if (m.texture is not None) == textured]
    return mesh


def test_obj_materials_become_gl_materials(tmp_path):
    meshes = Mesh.load(fx.write_obj(tmp_path))
    assert len(meshes) == 2  # one per material: a scene file becomes several meshes
    plain = by_name(meshes, textured=False).material
    assert plain.ambient == pytest.approx((0.1, 0.2, 0.3, 1.0))
    assert plain.diffuse == pytest.approx((0.4, 0.5, 0.6, 0.5))  # d 0.5 is the diffuse alpha
    assert plain.specular == pytest.approx((0.7, 0.8, 0.9, 1.0))
    assert plain.shininess == 50.0
    textured = by_name(meshes, textured=True)
    assert textured.material.diffuse == (1.0, 1.0, 1.0, 1.0)
    assert textured.material.ambient == pytest.approx((0.2, 0.2, 0.2, 1.0))  # not in the MTL: GL's default
    assert textured.material.specular == pytest.approx((0.0, 0.0, 0.0, 1.0))
    for mesh in meshes:
        np.testing.assert_array_equal(mesh.normal, np.tile((0.0, 0.0, 1.0), (len(mesh.normal), 1)))  # vn


def test_shininess_beyond_gl_range_is_clamped(tmp_path):
    (tmp_path / "s.mtl").write_text("newmtl shiny\nKd 1 1 1\nNs 900\n")
    (tmp_path / "s.obj").write_text("mtllib s.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl shiny\nf 1 2 3\n")
    (mesh,) = Mesh.load(tmp_path / "s.obj")
    assert mesh.material.shininess == 128.0


@pytest.mark.parametrize("backend", [pytest.param("egl", marks=pytest.mark.needs("egl")),
                                     pytest.param("cpu", marks=pytest.mark.needs("cpu"))])
def test_obj_texture_is_the_right_way_up(tmp_path, backend):
    """OBJ v = 0 is the image's bottom row: the quad's top half is red, its bottom blue.
    White Kd lit head-on saturates (0.2 * 0.2 + 1 > 1), so MODULATE shows the texels exactly."""
    textured = by_name(Mesh.load(fx.write_obj(tmp_path)), textured=True)
    np.testing.assert_array_equal(textured.texture.pixels[::-1][..., :3], fx.red_over_blue())
    with Renderer(16, 16, backend=backend) as renderer:
        image = renderer.render(Scene(meshes=[textured], camera=FRONT))
    # the textured triangle is (-1,-1) (1,1) (-1,1): look inside it, away from the diagonal
    assert tuple(image[2, 4, :3]) == fx.RED
    assert tuple(image[12, 2, :3]) == fx.BLUE


def test_ply_vertex_colours_drive_the_material(tmp_path):
    (mesh,) = Mesh.load(fx.write_ply(tmp_path))
    np.testing.assert_array_equal(mesh.color, [(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1)])
    assert mesh.color_material == "ambient_and_diffuse"
    scene = Scene(meshes=[mesh], lights=[Light.directional((0, 0, 1))], camera=FRONT)
    with Renderer(32, 32, backend="cpu") as renderer:
        image = renderer.render(scene).astype(int)
    # lit per vertex, each corner is its own colour x 1.2, clamped: pure red, green, blue;
    # Gouraud shading then gives every pixel centre its barycentric weights x 255
    corners = np.array([(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)])
    for row, column in ((29, 3), (21, 16), (8, 16), (29, 28)):
        x, y = -1.0 + (column + 0.5) / 16, 1.0 - (row + 0.5) / 16
        weights = np.linalg.solve(np.vstack([corners.T, np.ones(3)]), (x, y, 1.0))
        assert np.all(np.abs(image[row, column, :3] - 255 * weights) <= 2), (row, column)


def test_stl_gives_flat_normals_off_smooth_ones(tmp_path):
    (flat,) = Mesh.load(fx.write_stl(tmp_path))
    assert len(flat.position) == 12  # three unshared vertices per triangle, as STL stores them
    for corner in range(12):
        triangle = flat.position[corner // 3 * 3: corner // 3 * 3 + 3, :3]
        np.testing.assert_allclose(flat.normal[corner], fx.face_normal(*triangle), atol=1e-6)
    (smooth,) = Mesh.load(fx.write_off(tmp_path))
    assert len(smooth.position) == 4
    # the corner at the origin: the area-weighted mean of its three faces' normals
    faces = [f for f in fx.TETRAHEDRON_FACES if 0 in f]
    weighted = sum(np.cross(*(fx.TETRAHEDRON[f[1:]] - fx.TETRAHEDRON[f[0]])) for f in faces)
    np.testing.assert_allclose(smooth.normal[0], weighted / np.linalg.norm(weighted), atol=1e-6)


def test_glb_node_transform_and_texture_orientation(tmp_path):
    (mesh,) = Mesh.load(fx.write_glb(tmp_path, translation=(0.5, 0.0, 0.0)))
    np.testing.assert_allclose(mesh.transform[:3, 3], (0.5, 0.0, 0.0))
    assert mesh.texture is not None
    scene = Scene(meshes=[mesh], camera=Camera(eye=(0.5, 0, 5), target=(0.5, 0, 0), ortho_height=2.0, near=1, far=10))
    with Renderer(16, 16, backend="cpu") as renderer:
        image = renderer.render(scene)
    assert tuple(image[2, 8, :3]) == fx.RED and tuple(image[13, 8, :3]) == fx.BLUE


def test_from_trimesh_objects():
    box = trimesh.creation.box()
    mesh = Mesh.from_trimesh(box)
    assert isinstance(mesh, Mesh) and len(mesh.indices(0)) == 36
    scene = trimesh.Scene()
    scene.add_geometry(box, transform=np.diag([2.0, 2.0, 2.0, 1.0]))
    scene.add_geometry(trimesh.creation.icosphere(subdivisions=1))
    meshes = Mesh.from_trimesh(scene)
    assert len(meshes) == 2 and sorted(m.transform[0, 0] for m in meshes) == [1.0, 2.0]
    cloud = Mesh.from_trimesh(trimesh.PointCloud(np.zeros((5, 3)), colors=np.tile((10, 20, 30, 255), (5, 1))))
    assert cloud.vertices_per_primitive == 1 and cloud.color_material == "emission"
    assert Mesh(np.zeros((1, 3)), mode=GL_POINTS).vertices_per_primitive == 1
    with pytest.raises(TypeError, match="trimesh"):
        Mesh.from_trimesh("box.obj")


def test_unreadable_files_say_so(tmp_path):
    with pytest.raises(FileNotFoundError):
        Mesh.load(tmp_path / "missing.obj")
    (tmp_path / "notes.txt").write_text("hello")
    with pytest.raises(mesh_files.MeshFileError, match="not a mesh format"):
        Mesh.load(tmp_path / "notes.txt")
    (tmp_path / "broken.glb").write_bytes(b"glTF\x02\0\0\0garbage")
    with pytest.raises(mesh_files.MeshFileError, match="broken.glb"):
        Mesh.load(tmp_path / "broken.glb")
    (tmp_path / "empty.obj").write_text("# nothing\n")
    with pytest.raises(mesh_files.MeshFileError, match="no triangles"):
        Mesh.load(tmp_path / "empty.obj")


def test_without_trimesh_the_error_says_what_to_install(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "trimesh", None)  # makes `import trimesh` fail
    with pytest.raises(ImportError, match=r"glfixed\[mesh\]"):
        Mesh.load(fx.write_ply(tmp_path))
