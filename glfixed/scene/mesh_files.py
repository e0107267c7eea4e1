"""Meshes from files (OBJ with its MTL and textures, PLY, STL, OFF, glTF/GLB) through trimesh.

trimesh (``pip install 'glfixed[mesh]'``) reads the file; this module turns what it
read into :class:`~glfixed.scene.objects.Mesh` objects, one per geometry node of the
file (a scene file becomes several meshes, each with its node's transform):

* vertices are kept as the file has them (``process=False``), so are its normals:
  a file that gives normals (OBJ ``vn``, PLY ``nx ny nz``, glTF ``NORMAL``) keeps
  them; otherwise each vertex gets the area-weighted mean of the normals of the
  faces that share it: smooth where the file shares vertices between faces, its
  face's own normal where it does not (STL), i.e. flat shading;
* an OBJ/MTL material becomes a glMaterial: ``Ka`` -> ambient, ``Kd`` -> diffuse,
  ``Ks`` -> specular, ``Ns`` -> shininess (clamped to GL's [0, 128]), ``d`` (or
  1 - ``Tr``) -> the diffuse alpha; what the MTL leaves out keeps GL's default;
  ``map_Kd`` -> a MODULATE texture;
* a glTF PBR material becomes ambient = diffuse = ``baseColorFactor``, its
  ``baseColorTexture`` a MODULATE texture, emission = ``emissiveFactor``, specular
  0.04 grey mixed towards the base colour by ``metallicFactor`` and shininess
  2 / roughness^4 - 2 (clamped), the Blinn-Phong exponent of the same highlight width;
* per-vertex colours (PLY ``red green blue [alpha]``, OBJ ``v x y z r g b``, glTF
  ``COLOR_0``) drive ambient and diffuse through glColorMaterial; per-face colours
  are spread to unshared vertices;
* a point cloud becomes a GL_POINTS mesh drawn in its colours (emission only).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from glfixed.constants import GL_AMBIENT, GL_DIFFUSE, GL_EMISSION, GL_POINTS, GL_SHININESS, GL_SPECULAR
from glfixed.scene.objects import Material, Mesh, Texture
from glfixed.tracker import defaults

if TYPE_CHECKING:  # pragma: no cover
    import trimesh

#: the suffixes ``glfixed render`` treats as mesh files (trimesh reads more)
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".gltf", ".glb")
INSTALL_HINT = "reading mesh files needs trimesh: pip install 'glfixed[mesh]'"
_MAX_SHININESS = 128.0


class MeshFileError(ValueError):
    """A mesh file that cannot be read: unknown format, damaged, or holding no geometry."""


def _trimesh():
    try:
        import trimesh
    except ImportError as error:
        raise ImportError(INSTALL_HINT) from error
    return trimesh


def load(path: str | Path) -> list[Mesh]:
    """Every geometry in the file at ``path``, as meshes in the file's scene graph."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no such mesh file: {path}")
    trimesh = _trimesh()
    try:
        loaded = trimesh.load(str(path), force="scene", process=False)
    except ImportError as error:  # a reader that needs a package trimesh does not require
        raise ImportError(f"{path}: trimesh needs another package to read it: {error}") from error
    except Exception as error:  # noqa: BLE001 -- trimesh's readers raise anything on a damaged file
        message = str(error) or type(error).__name__
        if "not supported" in message or "file type" in message.lower():
            raise MeshFileError(f"{path}: not a mesh format glfixed reads "
                                f"({', '.join(s[1:].upper() for s in MESH_SUFFIXES)})") from error
        raise MeshFileError(f"{path}: cannot read it as {path.suffix[1:].upper() or 'a mesh'} ({message})") from error
    meshes = from_trimesh(loaded)
    if not meshes:
        raise MeshFileError(f"{path}: holds no triangles or points")
    return meshes


def from_trimesh(obj: Any) -> Mesh | list[Mesh]:
    """A :class:`Mesh` from a ``trimesh.Trimesh`` or ``trimesh.PointCloud``; a list of
    them (one per geometry node, with its transform) from a ``trimesh.Scene``."""
    trimesh = _trimesh()
    if isinstance(obj, trimesh.Scene):
        meshes = []
        for node in obj.graph.nodes_geometry:
            transform, name = obj.graph[node]
            geometry = obj.geometry[name]
            if isinstance(geometry, (trimesh.Trimesh, trimesh.PointCloud)) and len(geometry.vertices):
                if isinstance(geometry, trimesh.Trimesh) and not len(geometry.faces):
                    continue
                meshes.append(_convert(geometry, np.asarray(transform, dtype=np.float64)))
        return meshes
    if isinstance(obj, (trimesh.Trimesh, trimesh.PointCloud)):
        return _convert(obj, None)
    raise TypeError(f"from_trimesh takes a trimesh.Trimesh, PointCloud or Scene, not {type(obj).__name__}")


def _convert(geometry: trimesh.Trimesh | trimesh.PointCloud, transform: np.ndarray | None) -> Mesh:
    import trimesh

    if isinstance(geometry, trimesh.PointCloud):
        colors = _rgba(geometry.colors) if len(getattr(geometry, "colors", ())) else None
        black = (0.0, 0.0, 0.0, 1.0)
        return Mesh(np.asarray(geometry.vertices), color=colors, mode=GL_POINTS, transform=transform,
                    material=Material(ambient=black, diffuse=black), color_material="emission")
    position = np.asarray(geometry.vertices, dtype=np.float32)
    faces = np.asarray(geometry.faces, dtype=np.int64)
    normal = _file_normals(geometry)
    if normal is None:
        normal = smooth_normals(position, faces)
    visual = geometry.visual
    kind = getattr(visual, "kind", None)
    kwargs: dict[str, Any] = {"transform": transform}
    if kind == "texture":
        material, texture = _material(visual.material)
        kwargs.update(material=material, texture=texture if visual.uv is not None else None)
        if visual.uv is not None and len(visual.uv) == len(position):
            kwargs["texcoord"] = np.asarray(visual.uv, dtype=np.float32)[:, :2]
        else:
            kwargs["texture"] = None
    elif kind == "vertex":
        kwargs.update(color=_rgba(visual.vertex_colors), color_material="ambient_and_diffuse")
    elif kind == "face":
        corners = faces.reshape(-1)
        position, normal = position[corners], normal[corners]
        kwargs.update(color=np.repeat(_rgba(visual.face_colors), 3, axis=0), color_material="ambient_and_diffuse")
        faces = np.arange(len(corners)).reshape(-1, 3)
    return Mesh(position, normal, indices=faces.reshape(-1), **kwargs)


def _file_normals(geometry) -> np.ndarray | None:
    """The vertex normals the file gave (trimesh keeps them in its cache), or None."""
    cache = getattr(geometry, "_cache", None)
    if cache is None or "vertex_normals" not in cache:
        return None
    normals = np.asarray(geometry.vertex_normals, dtype=np.float32)
    return normals if normals.shape == (len(geometry.vertices), 3) else None


def smooth_normals(position: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Per-vertex normals: the sum of the cross products (twice the areas times the unit
    normals) of the faces using each vertex, normalised; (0, 0, 1) for unused vertices."""
    p = np.asarray(position, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    cross = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    total = np.zeros_like(p)
    for corner in range(3):
        np.add.at(total, f[:, corner], cross)
    length = np.linalg.norm(total, axis=1, keepdims=True)
    normals = np.where(length > 0, total / np.where(length > 0, length, 1.0), (0.0, 0.0, 1.0))
    return normals.astype(np.float32)


def _rgba(colors) -> np.ndarray:
    """uint8 (or float) RGB(A) rows as float RGBA in [0, 1]."""
    c = np.asarray(colors)
    c = c.astype(np.float32) / 255.0 if c.dtype == np.uint8 else c.astype(np.float32)
    if c.shape[1] == 3:
        c = np.concatenate([c, np.ones((len(c), 1), np.float32)], axis=1)
    return c


def _color(value, default) -> tuple[float, float, float, float]:
    """An MTL/glTF colour (1, 3 or 4 numbers, or uint8 RGBA) as RGBA floats; ``default`` if None."""
    if value is None:
        return tuple(default)
    a = np.atleast_1d(np.asarray(value))
    a = a.astype(np.float64) / 255.0 if a.dtype == np.uint8 else a.astype(np.float64)
    if a.size == 1:
        a = np.repeat(a, 3)
    rgb = [float(x) for x in a[:3]]
    return (*rgb, float(a[3]) if a.size > 3 else 1.0)


def _number(value) -> float | None:
    if value is None:
        return None
    if isinstance(value, (list, tuple)):
        value = value[0]
    return float(value)


def _texture(image) -> Texture | None:
    if image is None:
        return None
    mode = "RGBA" if image.mode in ("RGBA", "LA", "P") else "RGB"
    return Texture(np.asarray(image.convert(mode)), mode="modulate")


def _material(material) -> tuple[Material, Texture | None]:
    """glMaterial values (and the diffuse texture) for a trimesh material."""
    if material is None:
        return Material(), None
    gl = defaults.MATERIAL_DEFAULTS
    if hasattr(material, "baseColorFactor"):  # glTF's PBR material
        base = _color(material.baseColorFactor, (1.0, 1.0, 1.0, 1.0))
        metallic = _number(material.metallicFactor)
        metallic = 1.0 if metallic is None else metallic  # glTF's defaults
        roughness = _number(material.roughnessFactor)
        roughness = 1.0 if roughness is None else roughness
        specular = tuple(0.04 * (1.0 - metallic) + c * metallic for c in base[:3]) + (1.0,)
        r4 = max(roughness, 1e-3) ** 4
        emission = _color(material.emissiveFactor, gl[GL_EMISSION])
        return (Material(ambient=base, diffuse=base, specular=specular, emission=emission,
                         shininess=min(max(2.0 / r4 - 2.0, 0.0), _MAX_SHININESS)),
                _texture(material.baseColorTexture))
    raw = {key.lower(): value for key, value in getattr(material, "kwargs", {}).items()}  # what the MTL said
    ambient = _color(raw.get("ka"), gl[GL_AMBIENT])
    diffuse = _color(raw.get("kd"), gl[GL_DIFFUSE])
    specular = _color(raw.get("ks"), gl[GL_SPECULAR])
    shininess = _number(raw.get("ns"))
    dissolve = _number(raw.get("d"))
    if dissolve is None and raw.get("tr") is not None:
        dissolve = 1.0 - _number(raw.get("tr"))
    if dissolve is not None:
        diffuse = (*diffuse[:3], dissolve)
    return (Material(ambient=ambient, diffuse=diffuse, specular=specular, emission=tuple(gl[GL_EMISSION]),
                     shininess=gl[GL_SHININESS][0] if shininess is None else min(max(shininess, 0.0), _MAX_SHININESS)),
            _texture(getattr(material, "image", None)))
