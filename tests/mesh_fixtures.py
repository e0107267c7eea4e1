"""Small mesh files the tests write themselves: an OBJ with its MTL and a texture, a PLY
with vertex colours, binary STL, OFF, and a GLB assembled byte by byte from the glTF 2.0
layout (so no exporter under test wrote it)."""

from __future__ import annotations

import io
import json
import struct
from pathlib import Path

import numpy as np
from PIL import Image

RED, BLUE = (255, 0, 0), (0, 0, 255)


def red_over_blue(size: int = 4) -> np.ndarray:
    """An image whose top half is red and bottom half blue (row 0 at the top)."""
    image = np.zeros((size, size, 3), np.uint8)
    image[: size // 2], image[size // 2:] = RED, BLUE
    return image


def write_obj(folder: Path) -> Path:
    """Two materials in one OBJ: a plain quad (every MTL colour set) at z = -1 and a
    textured quad (map_Kd) at z = 0; both with ``vn`` normals."""
    Image.fromarray(red_over_blue()).save(folder / "red_over_blue.png")
    (folder / "two.mtl").write_text(
        "newmtl plain\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7 0.8 0.9\nNs 50\nd 0.5\n"
        "newmtl textured\nKd 1 1 1\nmap_Kd red_over_blue.png\n")
    (folder / "two.obj").write_text(
        "mtllib two.mtl\n"
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
        "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 1\n"
        "o textured_quad\nusemtl textured\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
        "o plain_quad\nusemtl plain\nf 5/1/1 6/2/1 7/3/1\nf 5/1/1 7/3/1 8/4/1\n")
    return folder / "two.obj"


def write_ply(folder: Path) -> Path:
    """One triangle with red, green and blue corners (ASCII PLY)."""
    path = folder / "rgb.ply"
    path.write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "-1 -1 0 255 0 0\n1 -1 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n")
    return path


TETRAHEDRON = np.array([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], np.float32)
TETRAHEDRON_FACES = np.array([(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)])


def face_normal(a, b, c) -> np.ndarray:
    n = np.cross(b - a, c - a)
    return n / np.linalg.norm(n)


def write_stl(folder: Path) -> Path:
    """The tetrahedron as binary STL: every triangle with its own three vertices."""
    path = folder / "tetra.stl"
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(TETRAHEDRON_FACES)))
        for face in TETRAHEDRON_FACES:
            a, b, c = TETRAHEDRON[face]
            f.write(struct.pack("<12fH", *face_normal(a, b, c), *a, *b, *c, 0))
    return path


def write_off(folder: Path) -> Path:
    """The tetrahedron as OFF: four shared vertices, no normals."""
    path = folder / "tetra.off"
    lines = ["OFF", f"{len(TETRAHEDRON)} {len(TETRAHEDRON_FACES)} 0"]
    lines += [" ".join(str(float(v)) for v in p) for p in TETRAHEDRON]
    lines += ["3 " + " ".join(str(int(i)) for i in f) for f in TETRAHEDRON_FACES]
    path.write_text("\n".join(lines) + "\n")
    return path


def write_glb(folder: Path, translation=(0.5, 0.0, 0.0)) -> Path:
    """A textured quad in a GLB: one node (translated), glTF texture coordinates with v = 0
    at the image's top row (the top vertices), a PBR material with the texture."""
    positions = np.array([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], np.float32)
    normals = np.tile(np.float32((0, 0, 1)), (4, 1))
    uvs = np.array([(0, 1), (1, 1), (1, 0), (0, 0)], np.float32)  # glTF: v grows downwards
    indices = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    png = io.BytesIO()
    Image.fromarray(red_over_blue()).save(png, format="PNG")
    parts, views, offset = [], [], 0
    for data in (positions.tobytes(), normals.tobytes(), uvs.tobytes(), indices.tobytes(), png.getvalue()):
        padded = data + b"\0" * (-len(data) % 4)
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data)})
        parts.append(padded)
        offset += len(padded)
    binary = b"".join(parts)
    gltf = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "translation": list(translation)}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "baseColorTexture": {"index": 0},
                                                "metallicFactor": 0.0, "roughnessFactor": 1.0}}],
        "textures": [{"source": 0}], "images": [{"bufferView": 4, "mimeType": "image/png"}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [-1, -1, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}],
        "bufferViews": views, "buffers": [{"byteLength": len(binary)}],
    }
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    path = folder / "quad.glb"
    path.write_bytes(struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks)
    return path
