"""Renderer.render(scene, outputs=("color", "depth", "mask")): depth as eye-plane distance and
object-index masks, against values computed by hand, between the GPU and the CPU reference,
and against Mesa's fixed function (the mask pass is ordinary lit drawing)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from glfixed import Camera, Light, Material, Mesh, Renderer, Scene
from glfixed.constants import GL_QUADS
from glfixed.scene import masks
from glfixed.scene.depth import eye_depth

GPU_CPU = [pytest.param("egl", marks=pytest.mark.needs("egl")), pytest.param("cpu", marks=pytest.mark.needs("cpu"))]


def rectangle(x0, x1, y0, y1, z=0.0, **kwargs) -> Mesh:
    """A rectangle in the plane z (world), two counter-clockwise triangles facing +z."""
    position = [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]
    return Mesh(position, np.tile((0.0, 0.0, 1.0), (4, 1)), indices=[0, 1, 2, 0, 2, 3], **kwargs)


def tilted_plane(k: float, half: float = 4.0, **kwargs) -> Mesh:
    """The plane z = k * y (object space) over |x|, |y| <= half."""
    corners = [(-half, -half), (half, -half), (half, half), (-half, half)]
    position = [(x, y, k * y) for x, y in corners]
    return Mesh(position, np.tile((0.0, -k, 1.0), (4, 1)), indices=[0, 1, 2, 0, 2, 3], **kwargs)


def translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def pixel_centres_ndc(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """NDC x, y of every pixel centre, images top row first."""
    x = (np.arange(width) + 0.5) / width * 2.0 - 1.0
    y = 1.0 - (np.arange(height) + 0.5) / height * 2.0
    return np.broadcast_to(x[None, :], (height, width)), np.broadcast_to(y[:, None], (height, width))


def test_eye_depth_inverts_a_perspective_projection():
    """Window z that gluPerspective's matrix gives for eye depth d converts back to d."""
    camera = Camera(fovy=40.0, near=0.5, far=20.0)
    projection = camera.projection(1.0)
    depths = np.array([[0.5, 1.0], [7.25, 19.0]])
    n, f = 0.5, 20.0
    ndc_z = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * depths)  # the matrix's third row over w = d
    window_z = (ndc_z + 1.0) / 2.0
    window_z[0, 0] = 1.0  # the clear value: nothing drawn
    result = eye_depth(window_z, projection, (0, 0, 2, 2))
    assert np.isinf(result[0, 0])
    np.testing.assert_allclose(result.ravel()[1:], depths.ravel()[1:], rtol=1e-6)


@pytest.mark.parametrize("backend", GPU_CPU)
def test_depth_of_a_tilted_plane_matches_the_ray_intersection(backend):
    """Perspective camera at z = 5 looking down -z at the plane z = k y: the ray through
    the pixel centre (tan(fovy/2) aspect x_ndc, tan(fovy/2) y_ndc, -1) from the eye
    meets it where 5 - t = k t tan(fovy/2) y_ndc: t = 5 / (1 + k tan(fovy/2) y_ndc), the depth."""
    width, height, k, fovy = 48, 40, 0.4, 30.0
    scene = Scene(meshes=[tilted_plane(k)], camera=Camera(eye=(0, 0, 5), fovy=fovy, near=1.0, far=20.0))
    with Renderer(width, height, backend=backend) as renderer:
        depth = renderer.render(scene, outputs="depth")
    assert depth.shape == (height, width) and depth.dtype == np.float32
    _, ndc_y = pixel_centres_ndc(width, height)
    expected = 5.0 / (1.0 + k * math.tan(math.radians(fovy / 2)) * ndc_y)
    np.testing.assert_allclose(depth, expected, rtol=2e-5)


@pytest.mark.parametrize("backend", GPU_CPU)
def test_orthographic_depth_mask_and_background_by_hand(backend):
    """An orthographic camera one unit per pixel: rectangles with edges on pixel borders
    cover exactly the pixels computed here; the nearer one wins where they overlap, a
    hidden one never shows, and the background is -1 and +inf."""
    size = 32
    scene = Scene(
        meshes=[rectangle(-12, 4, -12, 4, z=0.0),       # object 0
                rectangle(-4, 12, -4, 12, z=0.5),       # object 1, nearer
                rectangle(-10, 2, -10, 2, z=-1.0)],     # object 2, behind object 0: hidden
        camera=Camera(eye=(0, 0, 5), ortho_height=size, near=1.0, far=10.0), background=(0, 0, 0, 0))
    with Renderer(size, size, backend=backend) as renderer:
        color, depth, mask = renderer.render(scene, outputs=("color", "depth", "mask"))

    def pixels(x0, x1, y0, y1):  # world rectangle -> image rows/columns (row 0 at y = +16)
        return slice(16 - y1, 16 - y0), slice(x0 + 16, x1 + 16)

    expected_mask = np.full((size, size), -1, np.int32)
    expected_depth = np.full((size, size), np.inf, np.float32)
    expected_mask[pixels(-12, 4, -12, 4)], expected_depth[pixels(-12, 4, -12, 4)] = 0, 5.0
    expected_mask[pixels(-4, 12, -4, 12)], expected_depth[pixels(-4, 12, -4, 12)] = 1, 4.5
    assert mask.dtype == np.int32
    np.testing.assert_array_equal(mask, expected_mask)
    np.testing.assert_allclose(depth, expected_depth, rtol=1e-5)
    np.testing.assert_array_equal(color[..., 3] == 255, mask >= 0)


@pytest.mark.parametrize("backend", GPU_CPU)
@pytest.mark.parametrize("shading", ["flat", "smooth", "fragment"])
def test_mask_covers_what_the_colour_pass_drew(backend, shading):
    """Lit spheres (quad strips: flat shading splits them differently) on a transparent
    background: a pixel has a mask index exactly where the colour pass drew, and the
    index is the mesh whose colour is there."""
    left = Mesh.sphere(1.0, 20, 12, material=Material(diffuse=(1, 0, 0, 1), ambient=(0, 0, 0, 1)),
                       transform=translation(-0.7, 0.0, 0.0))
    right = Mesh.sphere(0.8, 20, 12, material=Material(diffuse=(0, 0, 1, 1), ambient=(0, 0, 0, 1)),
                        transform=translation(0.7, 0.2, 0.6))
    scene = Scene(meshes=[left, right], lights=[Light.directional((0, 0, 1))], ambient=(0, 0, 0, 1),
                  background=(0, 0, 0, 0), shading=shading, camera=Camera(eye=(0, 0, 6), near=1.0, far=12.0))
    with Renderer(64, 48, backend=backend) as renderer:
        color, mask = renderer.render(scene, outputs=("color", "mask"))
    drawn = color[..., 3] > 0
    assert drawn.sum() > 500
    np.testing.assert_array_equal(mask >= 0, drawn)
    assert np.all(color[mask == 0][:, 2] == 0) and np.all(color[mask == 1][:, 0] == 0)
    assert (mask == 0).sum() > 100 and (mask == 1).sum() > 100


def test_cpu_reference_agrees_with_the_gpu_on_depth_and_mask():
    """As for colour: different rasterizers, edge pixels masked, a small share may differ."""
    spheres = [Mesh.sphere(1.0, 32, 24), Mesh.sphere(0.6, 24, 16, transform=translation(0.8, -0.3, 0.9))]
    tilted = tilted_plane(0.3, half=3.0, transform=translation(0.0, 0.0, -1.5))
    scene = Scene(meshes=[*spheres, tilted], camera=Camera(eye=(0.5, 1.0, 6), near=2.0, far=12.0))
    with Renderer(80, 64, backend="egl") as gpu, Renderer(80, 64, backend="cpu") as cpu:
        gpu_depth, gpu_mask = gpu.render(scene, outputs=("depth", "mask"))
        cpu_depth, cpu_mask = cpu.render(scene, outputs=("depth", "mask"))
    padded = np.pad(gpu_mask, 1, mode="edge")
    interior = np.ones_like(gpu_mask, dtype=bool)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            interior &= padded[dy:dy + 64, dx:dx + 80] == gpu_mask
    assert interior.sum() > 0.8 * gpu_mask.size
    assert set(np.unique(gpu_mask)) == {-1, 0, 1, 2}
    differ = interior & (gpu_mask != cpu_mask)
    assert differ.sum() <= 0.005 * interior.sum()
    both = interior & np.isfinite(gpu_depth) & np.isfinite(cpu_depth)
    np.testing.assert_allclose(cpu_depth[both], gpu_depth[both], rtol=1e-4)
    np.testing.assert_array_equal(np.isinf(gpu_depth[interior]), np.isinf(cpu_depth[interior]))


@pytest.mark.needs("egl", "legacy")
def test_mesa_fixed_function_draws_the_same_mask():
    """The mask pass is plain GL lighting (emission only), so Mesa's fixed function draws it too."""
    scene = Scene(meshes=[rectangle(-12, 4, -12, 4), rectangle(-4, 12, -4, 12, z=0.5), Mesh.sphere(3.0, 16, 12)],
                  camera=Camera(eye=(0, 0, 5), fovy=60.0, near=1.0, far=10.0))
    with Renderer(40, 40, backend="egl") as gpu, Renderer(40, 40, backend="legacy") as mesa:
        np.testing.assert_array_equal(mesa.render(scene, outputs="mask"), gpu.render(scene, outputs="mask"))


def test_depth_alone_equals_depth_beside_colour():
    scene = Scene(meshes=[Mesh.sphere(1.0, 16, 12)], camera=Camera(near=1.0, far=10.0))
    with Renderer(32, 32, backend="cpu") as renderer:
        alone = renderer.render(scene, outputs=("depth",))[0]
        color, beside = renderer.render(scene, outputs=["color", "depth"])
    np.testing.assert_array_equal(alone, beside)
    assert color.shape == (32, 32, 4)


def test_outputs_are_checked():
    with Renderer(8, 8, backend="cpu") as renderer:
        with pytest.raises(ValueError, match="outputs"):
            renderer.render(Scene(), outputs=("colour",))
        with pytest.raises(ValueError, match="outputs"):
            renderer.render(Scene(), outputs=())


def test_index_colours_round_trip():
    indices = np.array([[0, 1, 254, 255], [256, 65535, 65536, masks.MAX_OBJECTS - 1]])
    image = np.zeros((*indices.shape, 4), np.uint8)
    for (r, c), index in np.ndenumerate(indices):
        image[r, c] = np.round(np.array(masks.index_color(int(index))) * 255)
    np.testing.assert_array_equal(masks.decode(image), indices)
    with pytest.raises(ValueError):
        masks.index_color(masks.MAX_OBJECTS)


@pytest.mark.parametrize("backend", GPU_CPU)
def test_per_vertex_colours_through_color_material(backend):
    """ambient_and_diffuse tracks the vertex colour: c (0.2 + n.l) with a white light along n."""
    colour = (0.5, 0.2, 0.1, 1.0)
    mesh = rectangle(-2, 2, -2, 2, color=np.tile(colour, (4, 1)), color_material="ambient_and_diffuse")
    scene = Scene(meshes=[mesh], lights=[Light.directional((0, 0, 1))],
                  camera=Camera(eye=(0, 0, 5), ortho_height=2.0, near=1.0, far=10.0))
    with Renderer(8, 8, backend=backend) as renderer:
        image = renderer.render(scene)
    expected = np.round(np.array(colour[:3]) * 1.2 * 255)  # 153, 61.2 -> 61, 30.6 -> 31
    assert np.all(image[..., :3] == expected.astype(np.uint8))
    with pytest.raises(ValueError, match="color_material"):
        rectangle(0, 1, 0, 1, color_material="diffuse_and_ambient")


def test_flat_quads_keep_their_mask():
    """GL_QUADS meshes split per shading; the mask pass uses the same split."""
    quad = Mesh([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], np.tile((0, 0, 1.0), (4, 1)), mode=GL_QUADS)
    scene = Scene(meshes=[quad], shading="flat", camera=Camera(eye=(0, 0, 5), ortho_height=4.0, near=1, far=10))
    with Renderer(16, 16, backend="cpu") as renderer:
        mask = renderer.render(scene, outputs="mask")
    assert (mask == 0).sum() == 64 and (mask == -1).sum() == 256 - 64
