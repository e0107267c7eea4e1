"""Renderer: draw a :class:`~glfixed.scene.Scene` into images (the scene API's entry point).

What a render returns (``outputs``):

* ``"color"``: (H, W, 4) uint8, row 0 at the top;
* ``"depth"``: (H, W) float32, the distance from the eye plane (``-z_eye``) in scene
  units, ``+inf`` where nothing was drawn (:mod:`glfixed.scene.depth`);
* ``"mask"``: (H, W) int32, the index in ``scene.meshes`` of the mesh seen at each
  pixel, -1 where none (:mod:`glfixed.scene.masks`).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import overload

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.context import create_backend, Context, framebuffer_config
from glfixed.gl import _current
from glfixed.scene import masks
from glfixed.scene.depth import eye_depth
from glfixed.scene.objects import COLOR_MATERIAL_MODES, CubeTexture, Light, Material, Mesh, Scene, Texture
from glfixed.tracker import defaults

#: what :meth:`Renderer.render` can return
OUTPUTS = ("color", "depth", "mask")
_BLACK = (0.0, 0.0, 0.0, 1.0)
#: texture units a mesh's textures may take (base colour, light map, environment)
_ROLE_UNITS = 3


class Renderer:
    """``Renderer(width, height, backend="auto").render(scene) -> (H, W, 4) uint8``, row 0 at the top
    (``outputs=`` adds depth and masks, see the module).

    ``backend`` is any of :data:`glfixed.BACKENDS`; ``samples=4`` antialiases with 4x
    multisampling (the mask output assumes none).  The renderer owns its context and
    leaves the current GL context (``glfixed.gl``) alone.
    """

    def __init__(self, width: int, height: int, backend: str = "auto", samples: int = 0) -> None:
        if width <= 0 or height <= 0:
            raise ValueError(f"image size must be positive, got {width}x{height}")
        config = framebuffer_config(samples=samples)
        impl, name = create_backend(width, height, backend, config)
        self.context = Context(impl, name, width, height, config=config)
        self.width, self.height = width, height

    @property
    def backend(self) -> str:
        return self.context.backend_name

    @overload
    def render(self, scene: Scene, outputs: str = "color") -> np.ndarray: ...

    @overload
    def render(self, scene: Scene, outputs: Sequence[str]) -> tuple[np.ndarray, ...]: ...

    def render(self, scene, outputs="color"):
        """Draw ``scene``.  ``outputs`` names one of :data:`OUTPUTS` (that array is
        returned) or a sequence of them (a tuple in that order): see the module.

        The colour pass draws the scene; the mask pass draws its geometry again in
        index colours; depth is read after whichever of them ran last (both write
        the same depth).
        """
        names = (outputs,) if isinstance(outputs, str) else tuple(outputs)
        unknown = [n for n in names if n not in OUTPUTS]
        if unknown or not names:
            raise ValueError(f"outputs are some of {OUTPUTS}, not {outputs!r}")
        previous = _current.current_or_none()
        self.context.make_current()
        try:
            result = {}
            if "color" in names:
                self._record(scene)
                result["color"] = self.context.image()
            if "mask" in names or "color" not in names:
                self._record(scene, ids=True)
                if "mask" in names:
                    result["mask"] = masks.decode(self.context.image())
            if "depth" in names:
                result["depth"] = self._depth(scene)
        finally:
            _current.make_current(previous)
        return result[outputs] if isinstance(outputs, str) else tuple(result[n] for n in names)

    def _depth(self, scene: Scene) -> np.ndarray:
        projection = scene.camera.projection(self.width / self.height)
        window_z = self.context.read_depth()
        return np.ascontiguousarray(eye_depth(window_z, projection, (0, 0, self.width, self.height))[::-1])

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
    def _record(self, scene: Scene, ids: bool = False) -> None:
        """Write ``scene`` into a fresh tracker; ``ids``: the mask pass (no lights,
        no textures, each mesh glowing in its index colour on a cleared background)."""
        if not isinstance(scene, Scene):
            raise TypeError(f"render() takes a glfixed.Scene, not {type(scene).__name__}")
        if len(scene.lights) > defaults.MAX_LIGHTS:
            raise ValueError(f"at most {defaults.MAX_LIGHTS} lights, got {len(scene.lights)}")
        if ids and len(scene.meshes) > masks.MAX_OBJECTS:
            raise ValueError(f"a mask holds at most {masks.MAX_OBJECTS} meshes, got {len(scene.meshes)}")
        self.context.reset_state()
        t = self.context.tracker
        t.raster[GL_COLOR_CLEAR_VALUE] = (0.0, 0.0, 0.0, 0.0) if ids else tuple(scene.background)
        t.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        t.enable(GL_DEPTH_TEST, True)
        t.enable(GL_LIGHTING, True)
        t.enable(GL_NORMALIZE, scene.normalize)
        t.enable(GL_CULL_FACE, scene.cull_back_faces)
        t.set_shade_model(scene.shade_model)
        model = t.lighting
        model.set_light_model(GL_LIGHT_MODEL_AMBIENT, _BLACK if ids else scene.ambient)
        model.set_light_model(GL_LIGHT_MODEL_TWO_SIDE, float(scene.two_side), scalar=True)
        model.set_light_model(GL_LIGHT_MODEL_LOCAL_VIEWER, float(scene.local_viewer), scalar=True)
        model.set_light_model(GL_LIGHT_MODEL_COLOR_CONTROL, float(
            GL_SEPARATE_SPECULAR_COLOR if scene.separate_specular else GL_SINGLE_COLOR), scalar=True)
        model.set_light_model(GL_LIGHT_MODEL_SPECULAR_GLFIXED, float(scene.specular_model), scalar=True)
        view = scene.camera.view()
        for index, light in enumerate([] if ids else scene.lights):
            self._light(t, index, light, view)
        t.matrices.set_mode(GL_PROJECTION)
        t.matrices.load(scene.camera.projection(self.width / self.height))
        t.matrices.set_mode(GL_MODELVIEW)
        for index, mesh in enumerate(scene.meshes):
            self._mesh(t, mesh, view, scene.shade_model, index if ids else None)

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
    def _roles(mesh: Mesh) -> list[tuple[str, Texture | CubeTexture, np.ndarray | None]]:
        """The mesh's textures in unit order: (role, texture, its texture coordinates)."""
        roles = []
        if mesh.texture is not None:
            roles.append(("texture", mesh.texture, mesh.texcoord))
        if mesh.light_map is not None:
            coords = mesh.texcoord if mesh.light_map_texcoord is None else mesh.light_map_texcoord
            roles.append(("light_map", mesh.light_map, coords))
        if mesh.environment is not None:
            roles.append(("environment", mesh.environment, None))
        return roles

    def _units(self, t, roles, view: np.ndarray) -> None:
        """Set texture units 0.. to ``roles`` (see :meth:`_roles`); the rest of the units
        the scene API uses are turned off."""
        for unit in range(_ROLE_UNITS):
            t.active_texture(GL_TEXTURE0 + unit)
            for cap in (GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R):
                t.enable(cap, False)
            if unit >= len(roles):
                continue
            role, texture = roles[unit][:2]
            if role == "environment":
                self._environment(t, texture, view)
            else:
                self._texture(t, texture)
        t.active_texture(GL_TEXTURE0)

    @staticmethod
    def _upload(t, target: int, images, fmt: int, filter_: tuple[int, int, int], mipmaps: bool, wrap: int) -> None:
        """A new texture object of ``target`` on the active unit, holding ``images``
        (one, or a cube map's six faces), enabled."""
        textures = t.textures
        (name,) = textures.gen(1)
        textures.bind(target, name)
        faces = [target] if target != GL_TEXTURE_CUBE_MAP else [GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6)]
        unpack = {**t.pixel_store, GL_UNPACK_ALIGNMENT: 1}
        for face, pixels in zip(faces, images):
            h, w = pixels.shape[:2]
            textures.tex_image(face, 0, fmt, w, h, 0, fmt, GL_UNSIGNED_BYTE, pixels, unpack)
        mag, min_plain, min_mipmapped = filter_
        wraps = (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T) + ((GL_TEXTURE_WRAP_R,) if target == GL_TEXTURE_CUBE_MAP else ())
        for pname in wraps:
            textures.tex_parameter(target, pname, wrap, scalar=True)
        textures.tex_parameter(target, GL_TEXTURE_MAG_FILTER, mag, scalar=True)
        textures.tex_parameter(target, GL_TEXTURE_MIN_FILTER, min_mipmapped if mipmaps else min_plain, scalar=True)
        if mipmaps:
            textures.generate_mipmap(target)
        t.enable(target, True)

    def _texture(self, t, texture: Texture) -> None:
        """A 2D texture (base colour or light map) on the active unit, in its own environment mode."""
        self._upload(t, GL_TEXTURE_2D, [texture.pixels], texture.format, texture.filter, texture.mipmaps, texture.wrap)
        t.textures.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, texture.mode, scalar=True)
        t.textures.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, texture.env_color, scalar=False)

    def _environment(self, t, cube: CubeTexture, view: np.ndarray) -> None:
        """A cube map on the active unit, looked up by the eye-space reflection vector
        (GL_REFLECTION_MAP) turned back to world space by the texture matrix (the
        view's inverse rotation), mixed into the previous unit's colour by the
        combiner: INTERPOLATE(texture, previous, reflectivity)."""
        self._upload(t, GL_TEXTURE_CUBE_MAP, cube.faces, cube.format, cube.filter, cube.mipmaps, GL_CLAMP_TO_EDGE)
        modelview = t.matrices.modelview
        for coord, cap in ((GL_S, GL_TEXTURE_GEN_S), (GL_T, GL_TEXTURE_GEN_T), (GL_R, GL_TEXTURE_GEN_R)):
            t.textures.tex_gen(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP, modelview, scalar=True)
            t.enable(cap, True)
        env = t.textures.tex_env
        for pname, value in ((GL_TEXTURE_ENV_MODE, GL_COMBINE), (GL_COMBINE_RGB, GL_INTERPOLATE),
                             (GL_SOURCE0_RGB, GL_TEXTURE), (GL_OPERAND0_RGB, GL_SRC_COLOR),
                             (GL_SOURCE1_RGB, GL_PREVIOUS), (GL_OPERAND1_RGB, GL_SRC_COLOR),
                             (GL_SOURCE2_RGB, GL_CONSTANT), (GL_OPERAND2_RGB, GL_SRC_ALPHA),
                             (GL_COMBINE_ALPHA, GL_REPLACE), (GL_SOURCE0_ALPHA, GL_PREVIOUS),
                             (GL_OPERAND0_ALPHA, GL_SRC_ALPHA)):
            env(GL_TEXTURE_ENV, pname, value, scalar=True)
        env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.0, 0.0, 0.0, cube.reflectivity), scalar=False)
        rotation = np.eye(4)
        rotation[:3, :3] = np.asarray(view, dtype=np.float64)[:3, :3].T
        t.matrices.set_mode(GL_TEXTURE)  # the active unit's stack
        t.matrices.load(rotation)
        t.matrices.set_mode(GL_MODELVIEW)

    def _mesh(self, t, mesh: Mesh, view: np.ndarray, shade_model: int, index: int | None = None) -> None:
        """Draw ``mesh``; with an ``index``, in that object's mask colour instead of its own."""
        roles = [] if index is not None else self._roles(mesh)
        self._units(t, roles, view)
        if index is not None:
            self._material(t, GL_FRONT_AND_BACK, Material(ambient=_BLACK, diffuse=_BLACK, specular=_BLACK,
                                                          emission=masks.index_color(index), shininess=0.0))
        else:
            self._material(t, GL_FRONT_AND_BACK, mesh.material)
            if mesh.back_material is not None:
                self._material(t, GL_BACK, mesh.back_material)
        tracking = index is None and mesh.color_material is not None
        if tracking:
            t.lighting.set_color_material(GL_FRONT_AND_BACK, COLOR_MATERIAL_MODES[mesh.color_material])
        t.enable(GL_COLOR_MATERIAL, tracking)
        t.matrices.load(view @ mesh.transform)
        kind = {1: GL_POINTS, 2: GL_LINES, 3: GL_TRIANGLES}[mesh.vertices_per_primitive]
        texcoord = roles[0][2] if roles and roles[0][2] is not None else mesh.texcoord
        extras = {unit: coords for unit, (_, _, coords) in enumerate(roles) if unit and coords is not None}
        t.draw_mesh(kind, mesh.position, mesh.normal, mesh.color, texcoord, mesh.indices(shade_model),
                    cache_key=(mesh.key, shade_model == GL_FLAT, tuple(role for role, _, _ in roles)),
                    extras=extras)
