"""Renderer: draw a :class:`~glfixed.scene.Scene` into an image (the scene API's entry point)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.context import create_backend, Context
from glfixed.gl import _current
from glfixed.scene import Light, Material, Mesh, Scene, Texture
from glfixed.tracker import defaults


class Renderer:
    """``Renderer(width, height, backend="auto").render(scene) -> (H, W, 4) uint8``, row 0 at the top.

    ``backend`` is any of :data:`glfixed.BACKENDS`.  The renderer owns its
    context and leaves the current GL context (``glfixed.gl``) alone.
    """

    def __init__(self, width: int, height: int, backend: str = "auto") -> None:
        if width <= 0 or height <= 0:
            raise ValueError(f"image size must be positive, got {width}x{height}")
        impl, name = create_backend(width, height, backend)
        self.context = Context(impl, name, width, height)
        self.width, self.height = width, height

    @property
    def backend(self) -> str:
        return self.context.backend_name

    def render(self, scene: Scene) -> np.ndarray:
        """Draw ``scene`` and return its colour image, (height, width, 4) uint8, row 0 at the top."""
        previous = _current._current
        self.context.make_current()
        try:
            self._record(scene)
            return self.context.image()
        finally:
            _current.make_current(previous)

    def save(self, scene: Scene, path: str | Path) -> Path:
        """Render ``scene`` to a PNG at ``path`` (written to a temporary name, then renamed)."""
        from glfixed.image import save_image

        return save_image(self.render(scene), path, "RGBA")

    def release(self) -> None:
        self.context.release()

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc) -> None:
        self.release()

    # -- scene -> tracker -------------------------------------------------------
    def _record(self, scene: Scene) -> None:
        if not isinstance(scene, Scene):
            raise TypeError(f"render() takes a glfixed.Scene, not {type(scene).__name__}")
        if len(scene.lights) > defaults.MAX_LIGHTS:
            raise ValueError(f"at most {defaults.MAX_LIGHTS} lights, got {len(scene.lights)}")
        self.context.reset_state()
        t = self.context.tracker
        t.raster[GL_COLOR_CLEAR_VALUE] = tuple(scene.background)
        t.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        t.enable(GL_DEPTH_TEST, True)
        t.enable(GL_LIGHTING, True)
        t.enable(GL_NORMALIZE, scene.normalize)
        t.enable(GL_CULL_FACE, scene.cull_back_faces)
        t.set_shade_model(scene.shade_model)
        model = t.lighting
        model.set_light_model(GL_LIGHT_MODEL_AMBIENT, scene.ambient)
        model.set_light_model(GL_LIGHT_MODEL_TWO_SIDE, float(scene.two_side), scalar=True)
        model.set_light_model(GL_LIGHT_MODEL_LOCAL_VIEWER, float(scene.local_viewer), scalar=True)
        model.set_light_model(GL_LIGHT_MODEL_COLOR_CONTROL, float(
            GL_SEPARATE_SPECULAR_COLOR if scene.separate_specular else GL_SINGLE_COLOR), scalar=True)
        model.set_light_model(GL_LIGHT_MODEL_SPECULAR_GLFIXED, float(scene.specular_model), scalar=True)
        view = scene.camera.view()
        for index, light in enumerate(scene.lights):
            self._light(t, index, light, view)
        t.matrices.set_mode(GL_PROJECTION)
        t.matrices.load(scene.camera.projection(self.width / self.height))
        t.matrices.set_mode(GL_MODELVIEW)
        for mesh in scene.meshes:
            self._mesh(t, mesh, view, scene.shade_model)

    @staticmethod
    def _light(t, index: int, light: Light, view: np.ndarray) -> None:
        name = GL_LIGHT0 + index
        t.enable(name, light.enabled)
        set_light = t.lighting.set_light
        for pname, value in ((GL_AMBIENT, light.ambient), (GL_DIFFUSE, light.diffuse), (GL_SPECULAR, light.specular),
                             (GL_POSITION, light.position), (GL_SPOT_DIRECTION, light.spot_direction)):
            set_light(name, pname, value, view)
        for pname, value in ((GL_SPOT_EXPONENT, light.spot_exponent), (GL_SPOT_CUTOFF, light.spot_cutoff),
                             (GL_CONSTANT_ATTENUATION, light.attenuation[0]),
                             (GL_LINEAR_ATTENUATION, light.attenuation[1]),
                             (GL_QUADRATIC_ATTENUATION, light.attenuation[2])):
            set_light(name, pname, value, view, scalar=True)

    @staticmethod
    def _material(t, face: int, material: Material) -> None:
        for pname, value in ((GL_AMBIENT, material.ambient), (GL_DIFFUSE, material.diffuse),
                             (GL_SPECULAR, material.specular), (GL_EMISSION, material.emission)):
            t.lighting.set_material(face, pname, value, set())
        t.lighting.set_material(face, GL_SHININESS, material.shininess, set(), scalar=True)

    @staticmethod
    def _texture(t, texture: Texture | None) -> None:
        """Bind a texture object holding ``texture`` (or turn texturing off)."""
        t.enable(GL_TEXTURE_2D, texture is not None)
        if texture is None:
            return
        textures = t.textures
        (name,) = textures.gen(1)
        textures.bind(GL_TEXTURE_2D, name)
        h, w = texture.pixels.shape[:2]
        unpack = {**t.pixel_store, GL_UNPACK_ALIGNMENT: 1}
        textures.tex_image(GL_TEXTURE_2D, 0, texture.format, w, h, 0, texture.format, GL_UNSIGNED_BYTE,
                           texture.pixels, unpack)
        mag, min_plain, min_mipmapped = texture.filter
        for pname, value in ((GL_TEXTURE_WRAP_S, texture.wrap), (GL_TEXTURE_WRAP_T, texture.wrap),
                             (GL_TEXTURE_MAG_FILTER, mag),
                             (GL_TEXTURE_MIN_FILTER, min_mipmapped if texture.mipmaps else min_plain)):
            textures.tex_parameter(GL_TEXTURE_2D, pname, value, scalar=True)
        if texture.mipmaps:
            textures.generate_mipmap(GL_TEXTURE_2D)
        textures.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, texture.mode, scalar=True)
        textures.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, texture.env_color, scalar=False)

    def _mesh(self, t, mesh: Mesh, view: np.ndarray, shade_model: int) -> None:
        self._texture(t, mesh.texture)
        self._material(t, GL_FRONT_AND_BACK, mesh.material)
        if mesh.back_material is not None:
            self._material(t, GL_BACK, mesh.back_material)
        t.matrices.load(view @ mesh.transform)
        kind = {1: GL_POINTS, 2: GL_LINES, 3: GL_TRIANGLES}[mesh.vertices_per_primitive]
        t.draw_mesh(kind, mesh.position, mesh.normal, mesh.color, mesh.texcoord,
                    mesh.indices(shade_model), cache_key=(mesh.key, shade_model == GL_FLAT))
