"""Display lists' glBegin/glEnd groups kept as shapes (glfixed/gl/list_geometry.py).

A list must draw what its calls draw: each scene compiles its geometry into a
list and calls it (after a first, unseen call: the first replays the recorded
calls, the shapes are kept from the second); the image must match Mesa's own
display lists at 1 LSB and the CPU reference at 2 LSB, and on each backend
equal, bit for bit, the image of the same calls made directly.  The scenes
cover the current-value rules (vertices before the list's first glNormal take
the normal current at the call; a group that mixes the two; texture
coordinates with r and q; colours per vertex, between groups and in bytes,
with GL_COLOR_MATERIAL), every primitive kind with flat shading and polygons
drawn as lines.  Then what a list leaves current (the material too), a list
called between glBegin and glEnd, a primitive split across two lists, and
that a list drawn again reuses its upload.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
from glfixed.gl import list_geometry
from mesa_direct import compare_three_ways, on_glfixed

SIZE = 64


def _camera(gl, lights: bool = True) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.3, 0.3, -0.3, 0.3, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -4.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    if lights:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)


def _sphere_strips(gl, r: float, n: int) -> None:
    """The textbook's createSphere: a quad strip per band, a normal before each vertex."""
    for i in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(n + 1):
            phi = 2.0 * math.pi * j / n
            for k in (i, i + 1):
                theta = math.pi * k / n
                x, y, z = math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(r * x, r * y, r * z)
        gl.glEnd()


#: False: _listed makes the calls itself where it would call the list
USE_LISTS = True


def _listed(gl, compile_fn, *calls) -> None:
    """Compile ``compile_fn(gl)`` into a list, call it after each of ``calls`` (a
    function of gl), then delete it."""
    if not USE_LISTS:
        for before in calls or (lambda gl: None,):
            before(gl)
            compile_fn(gl)
        return
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    compile_fn(gl)
    gl.glEndList()
    _call_unseen(gl, name)
    for before in calls or (lambda gl: None,):
        before(gl)
        gl.glCallList(name)
    gl.glDeleteLists(name, 1)


def _call_unseen(gl, name: int) -> None:
    """Call list ``name`` once, every write masked and the current values kept: glfixed
    replays a list's first call as recorded and keeps its shapes from the second."""
    gl.glPushAttrib(gl.GL_CURRENT_BIT | gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glColorMask(False, False, False, False)
    gl.glDepthMask(False)
    gl.glCallList(name)
    gl.glPopAttrib()


def textbook_sphere(gl, glu) -> None:
    _camera(gl)
    _listed(gl, lambda gl: _sphere_strips(gl, 1.0, 16))


def current_normal_first(gl, glu) -> None:
    """Groups before the list's first glNormal take the normal of the call; one group
    mixes (its first vertices take it, the rest their own)."""
    _camera(gl)

    def geometry(gl) -> None:
        gl.glBegin(gl.GL_TRIANGLES)  # no normal in the list yet: the current one
        for x, y in ((-1.0, -0.2), (-0.2, -0.2), (-0.6, 0.6)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)  # mixed: two vertices with the current normal, two with this one
        gl.glVertex3f(0.1, -0.2, 0.0)
        gl.glVertex3f(0.9, -0.2, 0.0)
        gl.glNormal3f(0.6, 0.0, 0.8)
        gl.glVertex3f(0.9, 0.6, 0.0)
        gl.glVertex3f(0.1, 0.6, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)  # the list's own last normal now
        for x, y in ((-0.4, -1.0), (0.4, -1.0), (0.0, -0.4)):
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()

    def left(gl) -> None:
        gl.glNormal3f(-0.7, 0.0, 0.7)
        gl.glPushMatrix()
        gl.glTranslatef(-0.6, 0.5, 0.0)
        gl.glScalef(0.5, 0.5, 0.5)

    def right(gl) -> None:
        gl.glPopMatrix()
        gl.glNormal3f(0.0, 0.7, 0.7)
        gl.glTranslatef(0.6, -0.5, 0.0)
        gl.glScalef(0.5, 0.5, 0.5)

    _listed(gl, geometry, left, right)


def _checker_texture(gl) -> None:
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    checker = (np.indices((8, 8)).sum(axis=0) % 2 * 200 + 40).astype(np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE, 8, 8, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE,
                    checker.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)


def textured_groups(gl, glu) -> None:
    """glTexCoord2f in the list is (s, t, 0, 1) whatever r and q the call finds current;
    a group without texture coordinates takes all four current ones (q = 2 here)."""
    _camera(gl, lights=False)
    _checker_texture(gl)

    def geometry(gl) -> None:
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, y in ((0.0, 0.0, -1.0, -1.0), (1.0, 0.0, 0.0, -1.0), (1.0, 1.0, 0.0, 0.0), (0.0, 1.0, -1.0, 0.0)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(x, y)
        gl.glEnd()

    def without(gl) -> None:
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((0.1, 0.1), (1.0, 0.1), (0.5, 1.0)):
            gl.glVertex2f(x, y)
        gl.glEnd()

    _listed(gl, geometry, lambda gl: gl.glTexCoord4f(0.3, 0.7, 0.5, 2.0))
    _listed(gl, without, lambda gl: gl.glTexCoord4f(0.9, 0.3, 0.5, 2.0))
    gl.glDisable(gl.GL_TEXTURE_2D)


def every_kind_flat(gl, glu) -> None:
    """Points, lines and polygons in one list (a run per kind), flat shaded."""
    _camera(gl)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPointSize(3.0)
    gl.glLineWidth(2.0)

    def geometry(gl) -> None:
        gl.glBegin(gl.GL_POINTS)
        for i in range(5):
            gl.glNormal3f(0.2 * i, 0.0, 1.0)
            gl.glVertex3f(-1.0 + 0.4 * i, 0.9, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(5):
            gl.glNormal3f(0.0, 0.2 * i, 1.0)
            gl.glVertex3f(-1.0 + 0.4 * i, 0.6 + 0.1 * (i % 2), 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        for i in range(7):
            gl.glNormal3f(math.cos(i), math.sin(i), 1.0)
            gl.glVertex3f(-0.5 + 0.4 * math.cos(i * 0.5), -0.3 + 0.4 * math.sin(i * 0.5), 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_POLYGON)
        for i in range(6):
            gl.glNormal3f(0.1 * i, -0.1 * i, 1.0)
            gl.glVertex3f(0.5 + 0.4 * math.cos(i * 1.047), -0.3 + 0.4 * math.sin(i * 1.047), 0.0)
        gl.glEnd()

    _listed(gl, geometry)


def polygons_as_lines(gl, glu) -> None:
    _camera(gl)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _listed(gl, lambda gl: _sphere_strips(gl, 1.0, 8))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)


def colour_per_vertex(gl, glu) -> None:
    """A colour per vertex in one group, none in the others: those take the current colour
    (the one the call finds, then the one the coloured group left)."""
    _camera(gl, lights=False)

    def geometry(gl) -> None:
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-1.0, -1.0), (-0.2, -1.0), (-0.6, -0.2)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)
        for (x, y), c in zip(((0.0, -1.0), (1.0, -1.0), (0.5, 0.0)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))):
            gl.glColor3f(*c)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)  # the colour the last group left
        for x, y in ((-0.8, 0.2), (0.8, 0.2), (0.8, 0.9), (-0.8, 0.9)):
            gl.glVertex2f(x, y)
        gl.glEnd()

    _listed(gl, geometry, lambda gl: gl.glColor3f(0.9, 0.8, 0.2))


def colour_material_strips(gl, glu) -> None:
    """Lit, GL_COLOR_MATERIAL tracking ambient and diffuse: a colour per vertex inside the
    groups and one between them (the material follows each vertex's colour), in bytes too."""
    _camera(gl)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)

    def geometry(gl) -> None:
        for band in range(4):
            gl.glColor3ub(60 * band, 200, 255 - 50 * band)  # between groups
            gl.glBegin(gl.GL_QUAD_STRIP)
            for k in range(9):
                x = -1.0 + 0.25 * k
                for dy in (0.0, 0.45):
                    gl.glNormal3f(0.3 * math.sin(k), 0.2 * band - 0.3, 1.0)
                    if k % 3 == 0:
                        gl.glColor4f(0.9, 0.1 * k, 0.5, 1.0)  # inside the group
                    gl.glVertex3f(x, -1.0 + 0.5 * band + dy, 0.1 * math.cos(k))
            gl.glEnd()

    _listed(gl, geometry, lambda gl: gl.glColor3f(0.2, 0.9, 0.2))


SCENES = {
    "textbook-sphere": textbook_sphere,
    "colour-material-strips": colour_material_strips,
    "current-normal-first": current_normal_first,
    "textured-groups": textured_groups,
    "every-kind-flat": every_kind_flat,
    "polygons-as-lines": polygons_as_lines,
    "colour-per-vertex": colour_per_vertex,
}


@pytest.mark.needs("egl", "cpu", "legacy")
@pytest.mark.parametrize("name", list(SCENES))
def test_a_list_matches_mesas_display_list_and_the_cpu_reference(image_compare, contexts, name):
    wire = name in ("every-kind-flat", "polygons-as-lines")
    compare_three_ways(image_compare, contexts, SCENES[name], SIZE, SIZE, min_covered=0.01 if wire else 0.05,
                       min_compared=0.0 if wire else 0.5)


@pytest.mark.needs("egl", "cpu")
@pytest.mark.parametrize("backend", ["egl", "cpu"])
@pytest.mark.parametrize("name", list(SCENES))
def test_a_list_draws_exactly_what_its_calls_draw_directly(contexts, monkeypatch, backend, name):
    ctx = contexts.get(backend, SIZE, SIZE)
    listed = on_glfixed(ctx, SCENES[name])[1]
    monkeypatch.setitem(globals(), "USE_LISTS", False)
    direct = on_glfixed(ctx, SCENES[name])[1]
    assert (listed[..., 3] != 0).mean() > 0.01
    np.testing.assert_array_equal(listed, direct)


# -- what the compiled list holds and leaves ---------------------------------


@pytest.fixture
def gl():
    ctx = glfixed.create_context(SIZE, SIZE, backend="cpu")
    import glfixed.gl as gl

    yield gl
    ctx.release()


def test_the_textbook_sphere_compiles_into_one_call_at_its_second_call(gl):
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    _sphere_strips(gl, 1.0, 12)
    gl.glEndList()
    lists = glfixed.gl._current.tracker().lists
    recorded = list(lists.lists[name])
    gl.glCallList(name)
    assert lists.lists[name] == recorded  # called once (a list compiled for each call): as recorded
    gl.glCallList(name)
    calls = lists.lists[name]
    assert [c[0] for c in calls] == [list_geometry._draw_geometry]
    geometry = calls[0][1][0]
    assert len(geometry.primitives) == 12 and all(len(p) == 26 for p in geometry.primitives)
    assert len(geometry.calls) == 12 * (2 + 2 * 26)  # kept for a call between glBegin and glEnd


def test_a_list_leaves_its_last_normal_texture_coordinates_and_colour_current(gl):
    gl.glEnable(gl.GL_COLOR_MATERIAL)  # the material follows the colour the list leaves
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in range(3):
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glTexCoord2f(0.25 * i, 0.5)
        gl.glColor3f(0.1 * i, 0.5, 0.9)
        gl.glVertex3f(float(i), 0.0, 0.0)
    gl.glNormal3f(0.6, 0.8, 0.0)  # after the last vertex: still current afterwards
    gl.glEnd()
    gl.glTexCoord2f(0.75, 0.125)  # between groups
    gl.glColor4ub(255, 128, 0, 64)
    gl.glEndList()
    _call_unseen(gl, name)
    gl.glTexCoord4f(0.1, 0.2, 0.3, 0.4)
    gl.glColor3f(0.0, 0.0, 0.0)
    gl.glCallList(name)
    assert glfixed.gl._current.tracker().lists.lists[name][0][0] is list_geometry._draw_geometry
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), np.float32([0.6, 0.8, 0.0]))
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS), np.float32([0.75, 0.125, 0.0, 1.0]))
    colour = np.float32([1.0, 128 / 255, 0.0, 64 / 255])
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_CURRENT_COLOR), colour)
    np.testing.assert_array_equal(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), colour)
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_a_list_called_between_begin_and_end_replays_its_calls(gl):
    """Its glBegin is GL_INVALID_OPERATION (ignored); its vertices join the open primitive."""
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(0.5, -0.5)
    gl.glVertex2f(0.5, 0.5)
    gl.glEnd()  # ends the caller's primitive
    gl.glEndList()
    _call_unseen(gl, name)
    gl.glCallList(name)  # kept as a shape now
    assert glfixed.gl._current.tracker().lists.lists[name][0][0] is list_geometry._draw_geometry
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.5, -0.5)
    gl.glCallList(name)
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    image = glfixed.gl._current.current_context().image()
    assert image[SIZE // 2 + 8, SIZE // 2 + 8, :3].max() > 200  # the triangle of the three vertices


def test_a_primitive_split_across_two_lists_replays_as_recorded(gl):
    first = gl.glGenLists(2)
    second = first + 1
    gl.glNewList(first, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.5, -0.5)
    gl.glVertex2f(0.5, -0.5)
    gl.glEndList()
    gl.glNewList(second, gl.GL_COMPILE)
    gl.glVertex2f(0.0, 0.5)
    gl.glEnd()
    gl.glEndList()
    for _ in range(3):
        gl.glCallList(first)
        gl.glCallList(second)
    assert all(c[0] is not list_geometry._draw_geometry for n in (first, second)
               for c in glfixed.gl._current.tracker().lists.lists[n])
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert glfixed.gl._current.current_context().image()[SIZE // 2, SIZE // 2, :3].max() > 200


@pytest.mark.needs("egl")
def test_a_list_drawn_again_reuses_its_upload():
    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    try:
        import glfixed.gl as gl

        _camera(gl)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        _sphere_strips(gl, 1.0, 12)
        gl.glEndList()
        gl.glCallList(name)  # as recorded
        gl.glCallList(name)  # kept as a shape from here on
        ctx.finish()
        meshes = dict(ctx.backend._meshes)
        for _ in range(3):
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            gl.glCallList(name)
            ctx.finish()
        assert len(meshes) == 1 and ctx.backend._meshes.keys() == meshes.keys()
    finally:
        ctx.release()


@pytest.mark.needs("egl")
def test_a_frame_of_many_lists_assembles_and_uploads_nothing_again(monkeypatch):
    """More lists than the tracker keeps shapes of (32) and than the backend kept meshes
    of before (64): each list keeps its own assembly, the backend every upload."""
    from glfixed.tracker.state import Tracker

    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    try:
        import glfixed.gl as gl

        _camera(gl)
        first = gl.glGenLists(100)
        for i in range(100):
            gl.glNewList(first + i, gl.GL_COMPILE)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glNormal3f(0.0, 0.0, 1.0)
            for x, y in ((0.0, 0.0), (0.02, 0.0), (0.0, 0.02 + 0.001 * i)):
                gl.glVertex3f(x - 1.0 + 0.02 * i, y, 0.0)
            gl.glEnd()
            gl.glEndList()
        assembled = []
        original = Tracker._assemble_primitives
        monkeypatch.setattr(Tracker, "_assemble_primitives",
                            lambda self, *a: assembled.append(1) or original(self, *a))

        def frame() -> tuple[int, int]:
            before = (len(assembled), ctx.backend.stats["mesh_uploads"])
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            for i in range(100):
                gl.glCallList(first + i)
            ctx.finish()
            return len(assembled) - before[0], ctx.backend.stats["mesh_uploads"] - before[1]

        assert frame() == (0, 0)  # each list's first call: as recorded
        assert frame() == (100, 100)
        assert frame() == (0, 0)
    finally:
        ctx.release()
