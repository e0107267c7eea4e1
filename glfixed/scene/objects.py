"""The scene API: lights, materials, meshes and a camera, named as users know them.

It is a second face of the same state tracker as ``glfixed.gl``: a
:class:`~glfixed.scene.renderer.Renderer` writes these objects into the tracker with
the same validation (a bad value raises :class:`glfixed.GLError` here instead of
setting glGetError).  Defaults come from the one table in
:mod:`glfixed.tracker.defaults`.
"""

from __future__ import annotations

import itertools
import os
import secrets
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from glfixed import shapes, transforms
from glfixed.constants import *  # noqa: F403
from glfixed.tracker import defaults
from glfixed.tracker.assembly import VERTICES_PER_PRIMITIVE, assemble

Color = tuple[float, float, float, float]
_key_source: tuple[int, int, itertools.count] = (0, 0, itertools.count(1))


def _new_mesh_key() -> tuple[int, int]:
    """A key no other mesh has, in this process or another (a worker gets meshes
    pickled from several processes): a random number drawn once per process, and a count."""
    global _key_source
    if _key_source[0] != os.getpid():
        _key_source = (os.getpid(), secrets.randbits(63), itertools.count(1))
    return _key_source[1], next(_key_source[2])


def _light_default(pname: int, index: int = 0):
    return lambda: tuple(defaults.light_defaults(index)[pname])


def _material_default(pname: int):
    return lambda: tuple(defaults.MATERIAL_DEFAULTS[pname])


@dataclass
class Light:
    """A GL light.  ``position`` is in world space (w = 0: a direction towards the light).

    The defaults are GL's LIGHT0: white, directional from +z.
    """

    position: tuple[float, float, float, float] = field(default_factory=_light_default(GL_POSITION))
    ambient: Color = field(default_factory=_light_default(GL_AMBIENT))
    diffuse: Color = field(default_factory=_light_default(GL_DIFFUSE))
    specular: Color = field(default_factory=_light_default(GL_SPECULAR))
    spot_direction: tuple[float, float, float] = field(default_factory=_light_default(GL_SPOT_DIRECTION))
    spot_exponent: float = defaults.light_defaults(0)[GL_SPOT_EXPONENT][0]
    spot_cutoff: float = defaults.light_defaults(0)[GL_SPOT_CUTOFF][0]
    attenuation: tuple[float, float, float] = (
        defaults.light_defaults(0)[GL_CONSTANT_ATTENUATION][0],
        defaults.light_defaults(0)[GL_LINEAR_ATTENUATION][0],
        defaults.light_defaults(0)[GL_QUADRATIC_ATTENUATION][0],
    )
    enabled: bool = True

    @classmethod
    def directional(cls, direction, color: Color = (1, 1, 1, 1), **kwargs) -> Light:
        """Light arriving from ``direction`` (the direction towards the light)."""
        return cls(position=(*map(float, direction), 0.0), diffuse=color, specular=color, **kwargs)

    @classmethod
    def point(cls, position, color: Color = (1, 1, 1, 1), attenuation=(1.0, 0.0, 0.0), **kwargs) -> Light:
        return cls(position=(*map(float, position), 1.0), diffuse=color, specular=color, attenuation=attenuation, **kwargs)

    @classmethod
    def spot(cls, position, direction, cutoff: float, exponent: float = 0.0, color: Color = (1, 1, 1, 1), **kwargs) -> Light:
        return cls(position=(*map(float, position), 1.0), spot_direction=tuple(direction), spot_cutoff=cutoff,
                   spot_exponent=exponent, diffuse=color, specular=color, **kwargs)


@dataclass
class Material:
    """A GL material (both faces unless a Mesh is given a separate back material)."""

    ambient: Color = field(default_factory=_material_default(GL_AMBIENT))
    diffuse: Color = field(default_factory=_material_default(GL_DIFFUSE))
    specular: Color = field(default_factory=_material_default(GL_SPECULAR))
    emission: Color = field(default_factory=_material_default(GL_EMISSION))
    shininess: float = defaults.MATERIAL_DEFAULTS[GL_SHININESS][0]


_WRAPS = {"repeat": GL_REPEAT, "clamp_to_edge": GL_CLAMP_TO_EDGE, "mirrored_repeat": GL_MIRRORED_REPEAT,
          "clamp": GL_CLAMP, "clamp_to_border": GL_CLAMP_TO_BORDER}
_ENV_MODES = {"modulate": GL_MODULATE, "decal": GL_DECAL, "replace": GL_REPLACE, "blend": GL_BLEND, "add": GL_ADD}
_FILTERS = {"nearest": (GL_NEAREST, GL_NEAREST, GL_NEAREST_MIPMAP_NEAREST),
            "linear": (GL_LINEAR, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR)}
_FORMATS = {1: GL_LUMINANCE, 2: GL_LUMINANCE_ALPHA, 3: GL_RGB, 4: GL_RGBA}
#: what a mesh's per-vertex colours can stand for (glColorMaterial's modes)
COLOR_MATERIAL_MODES = {"ambient_and_diffuse": GL_AMBIENT_AND_DIFFUSE, "diffuse": GL_DIFFUSE,
                        "ambient": GL_AMBIENT, "specular": GL_SPECULAR, "emission": GL_EMISSION}


class Texture:
    """A 2D texture for a :class:`Mesh`: an image as Pillow and numpy hold it.

    ``image`` is (height, width) or (height, width, 1-4 channels), uint8 or floats
    in [0, 1], **row 0 at the top** (as images are stored; it is flipped to GL's
    bottom-first order).  ``wrap``: repeat, clamp_to_edge, mirrored_repeat, clamp,
    clamp_to_border; ``filter``: nearest or linear (mipmapped when ``mipmaps``);
    ``mode``: the texture environment (modulate, decal, replace, blend, add).
    """

    def __init__(self, image, wrap: str = "repeat", filter: str = "linear", mipmaps: bool = True,  # noqa: A002
                 mode: str = "modulate", env_color: Color = (0.0, 0.0, 0.0, 0.0)) -> None:
        pixels = np.asarray(image)
        if pixels.ndim == 2:
            pixels = pixels[:, :, None]
        if pixels.ndim != 3 or pixels.shape[2] not in _FORMATS or 0 in pixels.shape[:2]:
            raise ValueError(f"a texture image is (H, W) or (H, W, 1-4), got {np.asarray(image).shape}")
        for value, table, what in ((wrap, _WRAPS, "wrap"), (filter, _FILTERS, "filter"), (mode, _ENV_MODES, "mode")):
            if value not in table:
                raise ValueError(f"{what} must be one of {sorted(table)}, not {value!r}")
        if pixels.dtype != np.uint8:
            pixels = np.round(np.clip(pixels.astype(np.float64), 0.0, 1.0) * 255.0).astype(np.uint8)
        self.pixels = np.ascontiguousarray(pixels[::-1])  # GL order: row 0 at the bottom
        self.pixels.flags.writeable = False
        self.format = _FORMATS[pixels.shape[2]]
        self.wrap, self.filter, self.mipmaps, self.mode = _WRAPS[wrap], _FILTERS[filter], mipmaps, _ENV_MODES[mode]
        self.env_color = tuple(env_color)

    @classmethod
    def from_file(cls, path, **kwargs) -> Texture:
        """Load PNG, JPEG, TIFF or BMP (see :mod:`glfixed.image`)."""
        from glfixed.image import load_image

        return cls(load_image(path)[::-1], **kwargs)  # load_image gives GL order


#: the order of a cube map's faces, as glfixed's CubeTexture takes them
CUBE_FACE_NAMES = ("+x", "-x", "+y", "-y", "+z", "-z")


class CubeTexture:
    """A cube map for a :class:`Mesh`'s ``environment``: what the mesh reflects.

    ``faces`` are six square images of one size, in the order +X, -X, +Y, -Y, +Z, -Z
    (:data:`CUBE_FACE_NAMES`, world axes), each (n, n) or (n, n, 1-4) uint8 or floats in
    [0, 1] with **row 0 at the top** as images are stored: GL's cube-map face
    convention (GL 2.1 section 3.8.6) puts the top of each face first, so they are
    uploaded as they are.  ``reflectivity`` in [0, 1] is how much of the reflection
    replaces the surface's colour; ``filter`` and ``mipmaps`` as for :class:`Texture`.
    """

    def __init__(self, faces, reflectivity: float = 0.35, filter: str = "linear",  # noqa: A002
                 mipmaps: bool = True) -> None:
        faces = list(faces)
        if len(faces) != 6:
            raise ValueError(f"a cube map has 6 faces (+x, -x, +y, -y, +z, -z), got {len(faces)}")
        arrays = [np.asarray(face) for face in faces]
        arrays = [a[:, :, None] if a.ndim == 2 else a for a in arrays]
        shape = arrays[0].shape
        if (len(shape) != 3 or shape[0] != shape[1] or shape[2] not in _FORMATS or shape[0] == 0
                or any(a.shape != shape for a in arrays)):
            raise ValueError(f"cube map faces are six square images of one shape, got {[a.shape for a in arrays]}")
        if filter not in _FILTERS:
            raise ValueError(f"filter must be one of {sorted(_FILTERS)}, not {filter!r}")
        if not 0.0 <= float(reflectivity) <= 1.0:
            raise ValueError(f"reflectivity must be in [0, 1], got {reflectivity!r}")
        out = []
        for a in arrays:
            if a.dtype != np.uint8:
                a = np.round(np.clip(a.astype(np.float64), 0.0, 1.0) * 255.0).astype(np.uint8)
            a = np.ascontiguousarray(a)  # row 0 at the top is GL's order for a face
            a.flags.writeable = False
            out.append(a)
        self.faces = tuple(out)
        self.format = _FORMATS[shape[2]]
        self.filter, self.mipmaps = _FILTERS[filter], mipmaps
        self.reflectivity = float(reflectivity)

    @classmethod
    def from_files(cls, paths, **kwargs) -> CubeTexture:
        """Six image files in the order +X, -X, +Y, -Y, +Z, -Z (see :mod:`glfixed.image`)."""
        from glfixed.image import load_image

        return cls([load_image(p)[::-1] for p in paths], **kwargs)  # load_image gives GL order


class Mesh:
    """Vertex arrays and the GL primitives they form.

    Built from numpy arrays (``Mesh(positions, normals, indices=...)`` draws
    triangles), from the glu/glut shapes (:meth:`sphere`, :meth:`from_shape`) or
    from files (:meth:`load`, :meth:`from_trimesh`).  The arrays are frozen: a
    renderer may keep their upload.  ``color_material`` (one of
    :data:`COLOR_MATERIAL_MODES`, e.g. ``"ambient_and_diffuse"``) makes the
    per-vertex colours stand for that material property (glColorMaterial).

    Textures by role, each on its own texture unit in this order (GL 1.3
    multitexturing, each unit working on the previous one's result): ``texture``
    (the base colour, with ``texcoord``), ``light_map`` (a :class:`Texture`
    modulating it, with ``light_map_texcoord``, or ``texcoord`` when that is not
    given) and ``environment`` (a :class:`CubeTexture` reflected in world space:
    GL_REFLECTION_MAP texgen, and the combiner mixing in ``reflectivity`` of it).
    """

    def __init__(self, position, normal=None, color=None, texcoord=None, indices=None, mode: int = GL_TRIANGLES,
                 material: Material | None = None, back_material: Material | None = None,
                 transform=None, texture: Texture | None = None, color_material: str | None = None,
                 light_map: Texture | None = None, light_map_texcoord=None,
                 environment: CubeTexture | None = None) -> None:
        position = np.asarray(position, dtype=np.float32)
        if position.ndim != 2 or position.shape[1] not in (2, 3, 4):
            raise ValueError(f"positions must be (N, 2|3|4), got {position.shape}")
        n = len(position)
        self.position = self._widen(position, (0.0, 0.0, 0.0, 1.0))
        self.normal = self._rows(normal, n, 3, (0.0, 0.0, 1.0), "normals")
        self.color = self._widen(self._rows(color, n, None, (1.0, 1.0, 1.0, 1.0), "colors"), (0.0, 0.0, 0.0, 1.0))
        self.texcoord = self._widen(self._rows(texcoord, n, None, (0.0, 0.0, 0.0, 1.0), "texcoords"), (0.0, 0.0, 0.0, 1.0))
        if mode not in VERTICES_PER_PRIMITIVE:
            raise ValueError(f"not a primitive mode: {mode:#x}")
        if indices is None:
            self._groups = [(mode, np.arange(n, dtype=np.uint32))]
        else:
            indices = np.asarray(indices, dtype=np.int64).reshape(-1)
            if len(indices) and (indices.min() < 0 or indices.max() >= n):
                raise ValueError(f"indices must be in [0, {n})")
            self._groups = [(mode, indices.astype(np.uint32))]
        if color_material is not None and color_material not in COLOR_MATERIAL_MODES:
            raise ValueError(f"color_material must be one of {sorted(COLOR_MATERIAL_MODES)}, not {color_material!r}")
        self.color_material = color_material
        self.material = material or Material()
        self.back_material = back_material
        self.texture = texture
        for value, kind, what in ((texture, Texture, "texture"), (light_map, Texture, "light_map"),
                                  (environment, CubeTexture, "environment")):
            if value is not None and not isinstance(value, kind):
                raise TypeError(f"{what} must be a {kind.__name__}, not {type(value).__name__}")
        self.light_map, self.environment = light_map, environment
        self.light_map_texcoord = None if light_map_texcoord is None else self._widen(
            self._rows(light_map_texcoord, n, None, (0.0, 0.0, 0.0, 1.0), "light map texcoords"), (0.0, 0.0, 0.0, 1.0))
        self.transform = np.eye(4) if transform is None else np.asarray(transform, dtype=np.float64)
        for a in (self.position, self.normal, self.color, self.texcoord, self.light_map_texcoord):
            if a is not None:
                a.flags.writeable = False
        #: identifies these (frozen) arrays for a backend's upload cache, across processes
        #: too: a pickled copy keeps it, so a batch worker reuses its upload
        self.key = _new_mesh_key()

    @staticmethod
    def _rows(values, n: int, width: int | None, default, what: str) -> np.ndarray:
        if values is None:
            return np.tile(np.array(default, dtype=np.float32), (n, 1))
        a = np.asarray(values, dtype=np.float32)
        if a.ndim != 2 or len(a) != n or (width is not None and a.shape[1] != width):
            raise ValueError(f"{what} must have one row per vertex ({n}), got {a.shape}")
        return a

    @staticmethod
    def _widen(a: np.ndarray, pad) -> np.ndarray:
        if a.shape[1] == 4:
            return np.ascontiguousarray(a)
        full = np.tile(np.array(pad, dtype=np.float32), (len(a), 1))
        full[:, : a.shape[1]] = a
        return full

    @classmethod
    def from_shape(cls, primitives: list[shapes.Primitive], **kwargs) -> Mesh:
        """A mesh from the glBegin/glEnd groups of a :mod:`glfixed.shapes` generator."""
        positions, normals, texcoords, groups, offset = [], [], [], [], 0
        if isinstance(primitives, (str, bytes, np.ndarray)) or not all(
                isinstance(p, shapes.Primitive) for p in primitives):
            raise TypeError("Mesh.from_shape takes the Primitive list of a glfixed.shapes generator")
        for p in primitives:
            n = len(p)
            positions.append(p.position)
            normals.append(p.normal if p.normal is not None else np.tile(np.float32((0, 0, 1)), (n, 1)))
            texcoords.append(p.texcoord if p.texcoord is not None else np.zeros((n, 2), np.float32))
            groups.append((p.mode, offset, n))
            offset += n
        kinds = {VERTICES_PER_PRIMITIVE[mode] for mode, _, _ in groups}
        if len(kinds) != 1:
            raise ValueError("a mesh holds one kind of primitive (points, lines or triangles)")
        mesh = cls(np.concatenate(positions), np.concatenate(normals), texcoord=np.concatenate(texcoords), **kwargs)
        mesh._groups = [(mode, np.arange(start, start + n, dtype=np.uint32)) for mode, start, n in groups]
        return mesh

    @classmethod
    def load(cls, path) -> list[Mesh]:
        """The meshes in a file (OBJ + MTL, PLY, STL, OFF, glTF/GLB), one per geometry node;
        needs trimesh (``pip install 'glfixed[mesh]'``).  See :mod:`glfixed.scene.mesh_files`."""
        from glfixed.scene import mesh_files

        return mesh_files.load(path)

    @classmethod
    def from_trimesh(cls, obj) -> Mesh | list[Mesh]:
        """A mesh from a ``trimesh.Trimesh`` (or PointCloud); a list from a ``trimesh.Scene``."""
        from glfixed.scene import mesh_files

        return mesh_files.from_trimesh(obj)

    @classmethod
    def sphere(cls, radius: float = 1.0, slices: int = 32, stacks: int = 32, **kwargs) -> Mesh:
        """gluSphere's tessellation (quad strips and fans), texture coordinates included."""
        return cls.from_shape(shapes.sphere(radius, slices, stacks, texture=True), **kwargs)

    @property
    def vertices_per_primitive(self) -> int:
        return VERTICES_PER_PRIMITIVE[self._groups[0][0]]

    def indices(self, shade_model: int) -> np.ndarray:
        """Assembled indices for ``shade_model`` (flat quads split differently)."""
        return self._indices[GL_FLAT if shade_model == GL_FLAT else GL_SMOOTH]

    @cached_property
    def _indices(self) -> dict[int, np.ndarray]:
        out = {}
        for shade in (GL_SMOOTH, GL_FLAT):
            parts = [vertices[assemble(mode, len(vertices), shade)] for mode, vertices in self._groups]
            out[shade] = np.ascontiguousarray(np.concatenate(parts), dtype=np.uint32)
        return out


@dataclass
class Camera:
    """A look-at camera with a perspective (``fovy`` degrees) or orthographic projection."""

    eye: tuple[float, float, float] = (0.0, 0.0, 5.0)
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fovy: float = 30.0
    near: float = 0.1
    far: float = 100.0
    ortho_height: float | None = None  # set: orthographic, this many units tall

    def view(self) -> np.ndarray:
        return transforms.look_at(self.eye, self.target, self.up)

    def projection(self, aspect: float) -> np.ndarray:
        if self.ortho_height is not None:
            h = self.ortho_height / 2
            return transforms.ortho(-h * aspect, h * aspect, -h, h, self.near, self.far)
        return transforms.perspective(self.fovy, aspect, self.near, self.far)


_SHADING = {"flat": GL_FLAT, "smooth": GL_SMOOTH, "fragment": GL_PER_FRAGMENT_GLFIXED}
_SPECULAR = {"blinn": GL_BLINN_GLFIXED, "phong": GL_PHONG_REFLECTION_GLFIXED}


@dataclass
class Scene:
    """What a :class:`~glfixed.scene.renderer.Renderer` draws."""

    meshes: list[Mesh] = field(default_factory=list)
    lights: list[Light] = field(default_factory=lambda: [Light()])
    camera: Camera = field(default_factory=Camera)
    ambient: Color = field(default_factory=lambda: tuple(defaults.LIGHT_MODEL_DEFAULTS[GL_LIGHT_MODEL_AMBIENT]))
    background: Color = (0.0, 0.0, 0.0, 1.0)
    shading: str = "smooth"  # "flat", "smooth" (per vertex, Gouraud) or "fragment" (Phong shading)
    specular: str = "blinn"  # "blinn" (GL's half vector) or "phong" (the textbook's reflection vector)
    two_side: bool = False
    local_viewer: bool = False
    separate_specular: bool = False
    normalize: bool = True
    cull_back_faces: bool = False

    def add(self, mesh: Mesh) -> Mesh:
        self.meshes.append(mesh)
        return mesh

    @property
    def shade_model(self) -> int:
        if self.shading not in _SHADING:
            raise ValueError(f"shading must be one of {sorted(_SHADING)}, not {self.shading!r}")
        return _SHADING[self.shading]

    @property
    def specular_model(self) -> int:
        if self.specular not in _SPECULAR:
            raise ValueError(f"specular must be one of {sorted(_SPECULAR)}, not {self.specular!r}")
        return _SPECULAR[self.specular]
