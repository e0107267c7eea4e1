"""The scene API is a second face of the same tracker: a Scene renders exactly as
the equivalent glfixed.gl program, bad values raise, images come top row first."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed import Camera, GLError, Light, Material, Mesh, Renderer, Scene
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluLookAt, gluNewQuadric, gluPerspective, gluQuadricTexture, gluSphere

SIZE = 96


def sphere_scene(**kwargs) -> Scene:
    fields = dict(
        meshes=[Mesh.sphere(1.0, 24, 16, material=Material(specular=(1, 1, 1, 1), shininess=30.0,
                                                            diffuse=(0.8, 0.3, 0.2, 1)))],
        lights=[Light.directional((0.0, 1.0, 1.0)),
                Light.point((-2.0, -1.0, 2.0), color=(0.2, 0.3, 1.0, 1), attenuation=(1.0, 0.1, 0.0))],
        camera=Camera(eye=(0, 0, 5), fovy=35.0, near=1.0, far=10.0),
    )
    return Scene(**{**fields, **kwargs})


def same_program_through_gl(shade_model: int) -> np.ndarray:
    """The program sphere_scene() stands for, written with glfixed.gl by hand."""
    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    try:
        glClearColor(0, 0, 0, 1)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
        glEnable(GL_NORMALIZE)
        glShadeModel(shade_model)
        glMatrixMode(GL_PROJECTION)
        gluPerspective(35.0, 1.0, 1.0, 10.0)
        glMatrixMode(GL_MODELVIEW)
        gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 1.0, 1.0, 0.0))
        glEnable(GL_LIGHT1)
        glLightfv(GL_LIGHT1, GL_POSITION, (-2.0, -1.0, 2.0, 1.0))
        glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.2, 0.3, 1.0, 1))
        glLightfv(GL_LIGHT1, GL_SPECULAR, (0.2, 0.3, 1.0, 1))
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1)
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (1, 1, 1, 1))
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.3, 0.2, 1))
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0)
        quadric = gluNewQuadric()
        gluQuadricTexture(quadric, GL_TRUE)
        gluSphere(quadric, 1.0, 24, 16)
        return ctx.image()
    finally:
        ctx.release()


@pytest.mark.parametrize("shading, shade_model", [("smooth", GL_SMOOTH), ("flat", GL_FLAT),
                                                   ("fragment", GL_PER_FRAGMENT_GLFIXED)])
def test_scene_renders_like_the_gl_program(shading, shade_model):
    with Renderer(SIZE, SIZE, backend="egl") as renderer:
        image = renderer.render(sphere_scene(shading=shading))
    expected = same_program_through_gl(shade_model)
    assert (image[..., 0] > 20).sum() > 2000  # the sphere is there
    assert np.array_equal(image, expected)


def test_cpu_reference_agrees(image_compare):
    scene = sphere_scene(shading="fragment")
    with Renderer(SIZE, SIZE, backend="egl") as gpu, Renderer(SIZE, SIZE, backend="cpu") as cpu:
        image_compare(cpu.render(scene), gpu.render(scene), atol=2, max_fraction=0.005, mask_edges=True)


def test_row_zero_is_the_top():
    scene = sphere_scene(lights=[Light.directional((0.0, 1.0, 0.2))])  # lit from above
    with Renderer(SIZE, SIZE, backend="cpu") as renderer:
        image = renderer.render(scene).astype(int)
    top, bottom = image[SIZE // 4, SIZE // 2, 0], image[3 * SIZE // 4, SIZE // 2, 0]
    assert top > bottom + 50


def test_renderer_leaves_the_current_context_alone():
    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        with Renderer(SIZE, SIZE, backend="cpu") as renderer:
            renderer.render(sphere_scene())
        glEnable(0x1234)  # still goes to ctx
        assert glGetError() == GL_INVALID_ENUM
    finally:
        ctx.release()


def test_bad_values_raise_and_say_why():
    with Renderer(8, 8, backend="cpu") as renderer:
        with pytest.raises(GLError, match="SHININESS"):
            renderer.render(Scene(meshes=[Mesh.sphere(material=Material(shininess=200.0))]))
        with pytest.raises(GLError, match="SPOT_CUTOFF"):
            renderer.render(Scene(lights=[Light(spot_cutoff=120.0)]))
        with pytest.raises(ValueError, match="at most 8 lights"):
            renderer.render(Scene(lights=[Light()] * 9))
        with pytest.raises(ValueError, match="shading"):
            renderer.render(Scene(shading="gouraud"))
    with pytest.raises(ValueError, match="one row per vertex"):
        Mesh(np.zeros((3, 3)), normal=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="indices"):
        Mesh(np.zeros((3, 3)), indices=[0, 1, 3])


def test_defaults_are_gl_defaults():
    light, material = Light(), Material()
    assert light.diffuse == (1.0, 1.0, 1.0, 1.0) and light.position == (0.0, 0.0, 1.0, 0.0)
    assert light.spot_cutoff == 180.0 and light.attenuation == (1.0, 0.0, 0.0)
    assert material.ambient == (0.2, 0.2, 0.2, 1.0) and material.diffuse == (0.8, 0.8, 0.8, 1.0)
    assert Scene().ambient == (0.2, 0.2, 0.2, 1.0)


def test_mesh_from_arrays_draws_triangles():
    quad = Mesh([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], indices=[0, 1, 2, 0, 2, 3],
                material=Material(emission=(0.5, 0.25, 1.0, 1), diffuse=(0, 0, 0, 1), ambient=(0, 0, 0, 1)))
    scene = Scene(meshes=[quad], lights=[], camera=Camera(eye=(0, 0, 2), ortho_height=4.0))
    with Renderer(16, 16, backend="cpu") as renderer:
        image = renderer.render(scene)
    assert tuple(image[8, 8]) == (128, 64, 255, 255)
    assert tuple(image[0, 0]) == (0, 0, 0, 255)


def textured_quad_scene(texture) -> Scene:
    quad = Mesh([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], indices=[0, 1, 2, 0, 2, 3],
                texcoord=[(0, 0), (1, 0), (1, 1), (0, 1)], texture=texture)
    return Scene(meshes=[quad], camera=Camera(eye=(0, 0, 2), ortho_height=2.0))


def test_texture_top_row_shows_at_the_top():
    red, green, blue, white = (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)
    image = np.array([[red, green], [blue, white]], dtype=np.uint8)  # row 0 is the top, as Pillow has it
    texture = glfixed.Texture(image, filter="nearest", mipmaps=False, mode="replace")
    for backend in ("egl", "cpu"):
        with Renderer(16, 16, backend=backend) as renderer:
            picture = renderer.render(textured_quad_scene(texture))
        assert tuple(picture[3, 3, :3]) == red and tuple(picture[3, 12, :3]) == green
        assert tuple(picture[12, 3, :3]) == blue and tuple(picture[12, 12, :3]) == white


def test_texture_modulates_the_lit_colour_on_every_backend(image_compare):
    rng = np.random.default_rng(7)
    texture = glfixed.Texture(rng.random((8, 8, 3)), filter="linear", mode="modulate")
    scene = textured_quad_scene(texture)
    with Renderer(64, 64, backend="egl") as gpu, Renderer(64, 64, backend="cpu") as cpu:
        expected, actual = cpu.render(scene), gpu.render(scene)
    assert expected[..., :3].std() > 10  # the texture shows
    image_compare(expected, actual, atol=2, max_fraction=0.005, mask_edges=True)


def test_texture_from_file_and_bad_textures(tmp_path):
    from PIL import Image

    Image.fromarray(np.array([[[10, 20, 30]], [[40, 50, 60]]], dtype=np.uint8)).save(tmp_path / "t.png")
    texture = glfixed.Texture.from_file(tmp_path / "t.png", filter="nearest", mipmaps=False, mode="replace")
    with Renderer(4, 4, backend="cpu") as renderer:
        picture = renderer.render(textured_quad_scene(texture))
    assert tuple(picture[0, 0, :3]) == (10, 20, 30) and tuple(picture[3, 0, :3]) == (40, 50, 60)
    with pytest.raises(ValueError, match="texture image"):
        glfixed.Texture(np.zeros((4, 4, 5)))
    with pytest.raises(ValueError, match="wrap"):
        glfixed.Texture(np.zeros((4, 4, 3)), wrap="tile")
