"""The scene API: lights, materials, meshes, a camera and the renderer that draws them.

``from glfixed.scene import Scene, Mesh, Light, Material, Camera, Texture, CubeTexture, Renderer``.
Modules: :mod:`~glfixed.scene.objects` (what a scene holds),
:mod:`~glfixed.scene.renderer` (drawing it: colour, :mod:`~glfixed.scene.depth`,
:mod:`~glfixed.scene.masks`), :mod:`~glfixed.scene.mesh_files` (meshes from files),
:mod:`~glfixed.scene.studio` (light rig, fitted camera, turntables),
:mod:`~glfixed.scene.batch` (many renders on any executor) and
:mod:`~glfixed.scene.output_files` (the files they write).
"""

from glfixed.scene.objects import Camera, CubeTexture, Light, Material, Mesh, Scene, Texture
from glfixed.scene.renderer import Renderer

__all__ = ["Camera", "CubeTexture", "Light", "Material", "Mesh", "Renderer", "Scene", "Texture"]
