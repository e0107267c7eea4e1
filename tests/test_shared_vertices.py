"""Repeated vertices of cached meshes uploaded once (glfixed/backends/shared_vertices.py).

Sharing must not change a pixel: every scene is drawn for two frames on two GPU
contexts, one sharing and one not (``MAX_SHARED`` 0), and the images compared
exactly; the vertex buffer must have shrunk (each ring of a sphere once, where
its two quad strips sent it twice).  A mesh drawn in one frame only is uploaded
as it came: the search would cost more than that frame saves.  The scenes cover smooth and flat shading, two-sided
lighting, texture coordinates that split a pole, a display list drawn twice, and polygons drawn as lines (the primitive stage reads the vertex stage
of the shared rows back for every vertex of the draw).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

import glfixed
from glfixed import glu
from glfixed.backends import shared_vertices
from glfixed.gl import *  # noqa: F403
from glfixed.glut.shapes import glutSolidTorus

from lit_frame import begin_lit_frame

SIZE = 96


# -- share() on its own ----------------------------------------------------------


def test_equal_rows_become_one_in_the_order_their_first_vertex_came():
    data = np.array([[1, 2], [3, 4], [1, 2], [5, 6], [3, 4]], dtype=np.float32)
    indices = np.array([0, 1, 2, 2, 3, 4], dtype=np.uint32)
    rows, shared_indices, row_of = shared_vertices.share(data, indices)
    np.testing.assert_array_equal(rows, [[1, 2], [3, 4], [5, 6]])
    np.testing.assert_array_equal(row_of, [0, 1, 0, 2, 1])
    np.testing.assert_array_equal(shared_indices, [0, 1, 0, 0, 2, 1])
    assert shared_indices.dtype == np.uint32
    np.testing.assert_array_equal(rows[shared_indices].view(np.uint32), data[indices].view(np.uint32))


def test_rows_equal_only_in_value_stay_apart():
    # 0.0 and -0.0 compare equal but are different inputs (1 / x differs): bytes decide
    data = np.array([[0.0, 1.0], [-0.0, 1.0], [0.0, 1.0]], dtype=np.float32)
    rows, _, row_of = shared_vertices.share(data, np.arange(3, dtype=np.uint32))
    assert len(rows) == 2
    np.testing.assert_array_equal(row_of, [0, 1, 0])
    assert np.signbit(rows[1, 0]) and not np.signbit(rows[0, 0])


def test_nothing_repeated_or_too_many_vertices_is_left_as_it_came():
    data = np.arange(12, dtype=np.float32).reshape(6, 2)
    indices = np.arange(6, dtype=np.uint32)
    assert shared_vertices.share(data, indices)[2] is None
    big = np.zeros((shared_vertices.MAX_SHARED + 1, 2), dtype=np.float32)
    rows, same_indices, row_of = shared_vertices.share(big, indices)
    assert row_of is None and rows is big and same_indices is indices


# -- on the GPU: the same picture from fewer vertices ---------------------------


def _setup(lights: int = 2) -> None:
    glNormal3f(0.0, 0.0, 1.0)  # the current values a shape leaves: each frame starts from the same
    glTexCoord4f(0.0, 0.0, 0.0, 1.0)
    begin_lit_frame(SIZE, lights, (0.1, 0.1, 0.1, 1.0))


def lit_sphere() -> None:
    _setup(8)
    glu.gluSphere(glu.gluNewQuadric(), 1.0, 24, 16)


def flat_two_sided_torus() -> None:
    _setup(2)
    glShadeModel(GL_FLAT)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.9, 0.1, 0.1, 1.0))
    glRotatef(60.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.3, 0.8, 12, 16)


def textured_sphere() -> None:
    _setup(1)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    checker = (np.indices((8, 8)).sum(axis=0) % 2 * 255).astype(np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, checker.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    quadric = glu.gluNewQuadric()
    glu.gluQuadricTexture(quadric, GL_TRUE)
    glRotatef(70.0, 1.0, 0.0, 0.0)  # a pole in view: its vertices differ in s alone
    glu.gluSphere(quadric, 1.0, 16, 12)


def listed_spheres() -> None:
    _setup(3)
    sphere = glGenLists(1)
    glNewList(sphere, GL_COMPILE)
    glu.gluSphere(glu.gluNewQuadric(), 0.5, 16, 12)
    glEndList()
    for x in (-0.6, 0.6):  # one mesh, drawn twice
        glPushMatrix()
        glTranslatef(x, 0.0, 0.0)
        glCallList(sphere)
        glPopMatrix()


def sphere_as_lines() -> None:
    _setup(2)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glu.gluSphere(glu.gluNewQuadric(), 1.0, 12, 8)


SCENES: dict[str, Callable[[], None]] = {
    "lit-sphere-8-lights": lit_sphere,
    "flat-two-sided-torus": flat_two_sided_torus,
    "textured-sphere": textured_sphere,
    "display-list-drawn-twice": listed_spheres,
    "polygons-as-lines": sphere_as_lines,
}


def _draw(scene: Callable[[], None], frames: int = 2) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """The image of the last of ``frames`` frames of ``scene``, and (vertices drawn, vertex
    buffer rows) of each cached mesh (shared from the second frame a mesh is drawn in)."""
    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    try:
        for _ in range(frames):
            scene()
            image = ctx.image()
        meshes = []
        for vbo, _, parts in ctx.backend._meshes.values():
            stride = 4 * sum(int(f[:-1]) for f in parts["layout"][0].split())  # "4f 3f ..." float32
            rows = parts.get("rows")
            meshes.append((vbo.size // stride if rows is None else len(rows), vbo.size // stride))
        return image, meshes
    finally:
        ctx.release()


@pytest.mark.needs("egl")
@pytest.mark.parametrize("name", list(SCENES))
def test_a_shared_mesh_draws_the_picture_of_the_unshared_one(monkeypatch, name):
    shared, shared_meshes = _draw(SCENES[name])
    with monkeypatch.context() as patch:
        patch.setattr(shared_vertices, "MAX_SHARED", 0)
        unshared, unshared_meshes = _draw(SCENES[name])
    assert (np.abs(unshared[..., :3].astype(int) - 25) > 10).any(axis=2).mean() > 0.05  # something is drawn
    np.testing.assert_array_equal(shared, unshared)
    assert len(shared_meshes) == len(unshared_meshes) == 1
    (vertices, rows), (unshared_vertices, unshared_rows) = shared_meshes[0], unshared_meshes[0]
    assert vertices == unshared_vertices == unshared_rows
    # every strip after the first sent again the ring its neighbour sent: each ring goes once
    assert rows < 0.6 * vertices


@pytest.mark.needs("egl")
def test_a_mesh_drawn_in_one_frame_only_is_uploaded_as_it_came():
    _, meshes = _draw(lit_sphere, frames=1)
    assert len(meshes) == 1 and meshes[0][0] == meshes[0][1]
