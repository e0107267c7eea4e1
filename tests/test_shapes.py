"""GLU quadrics and GLUT shapes against the system libGLU / freeglut.

The oracle: the real ``gluSphere``, ``glutSolidTeapot``, ... on Mesa's fixed
function (PyOpenGL, compatibility context) in GL_FEEDBACK mode, which reports
every point, line and polygon after transformation, lighting and texgen.  Our
:mod:`glfixed.shapes` primitives are replayed on the same context with
glBegin/glNormal/glTexCoord/glVertex/glEnd and captured the same way; the two
feedback streams must agree token for token (same primitives, same vertex
order, line-strip restarts) and vertex for vertex.

Two captures per case: lit colours with the library's own texture coordinates,
then GL_NORMAL_MAP texgen, which reports each vertex's eye-space normal.

GL runs in subprocesses (this file run as a script): libGLU on the EGL
compatibility context, freeglut on a GLX window of a private Xvfb (freeglut
needs glutInit and a display, and exits the process when it has none).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import oracles
from _glut_helpers import Xvfb

from glfixed import glu, shapes
from glfixed.constants import (
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_LINES,
    GL_POINTS,
    GL_QUAD_STRIP,
    GL_TRIANGLE_FAN,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLES,
)
from glfixed.glu import (
    GLU_FILL,
    GLU_FLAT,
    GLU_INSIDE,
    GLU_LINE,
    GLU_NONE,
    GLU_OUTSIDE,
    GLU_POINT,
    GLU_SILHOUETTE,
    GLU_SMOOTH,
)

ROOT = Path(__file__).resolve().parents[1]

#: the normal and texture coordinate current before each shape is drawn
#: (libGLU lets some vertices inherit them)
CURRENT_NORMAL = (0.25, -0.5, 0.75)
CURRENT_TEXCOORD = (0.125, 0.375, 0.0, 1.0)

# Window coordinates: viewport 2 x 2 and glOrtho(-4, 4, ...) map 1 object unit
# to 0.25, so 2.5e-6 here is 1e-5 in object units.
POSITION_ATOL = 2.5e-6
ATTRIBUTE_ATOL = 1e-5  # colours, texture coordinates, texgen'd normals

S, F, N = GLU_SMOOTH, GLU_FLAT, GLU_NONE

# (id, quadric, args, normals, orientation, texture, draw style)
GLU_CASES = [
    ("sphere", "sphere", (1.0, 8, 6), S, GLU_OUTSIDE, False, GLU_FILL),
    ("sphere-odd", "sphere", (1.3, 7, 5), S, GLU_OUTSIDE, False, GLU_FILL),
    ("sphere-flat", "sphere", (1.0, 9, 4), F, GLU_OUTSIDE, False, GLU_FILL),
    ("sphere-inside", "sphere", (1.0, 8, 6), S, GLU_INSIDE, False, GLU_FILL),
    ("sphere-inside-flat", "sphere", (1.1, 7, 5), F, GLU_INSIDE, False, GLU_FILL),
    ("sphere-texture", "sphere", (1.0, 8, 6), S, GLU_OUTSIDE, True, GLU_FILL),
    ("sphere-texture-inside-flat", "sphere", (0.9, 7, 5), F, GLU_INSIDE, True, GLU_FILL),
    ("sphere-none", "sphere", (1.0, 6, 4), N, GLU_OUTSIDE, False, GLU_FILL),
    ("sphere-one-stack", "sphere", (1.0, 6, 1), S, GLU_OUTSIDE, False, GLU_FILL),
    ("sphere-more-stacks", "sphere", (1.0, 5, 9), S, GLU_OUTSIDE, True, GLU_FILL),
    ("sphere-line", "sphere", (1.0, 7, 5), S, GLU_OUTSIDE, True, GLU_LINE),
    ("sphere-line-flat-inside", "sphere", (1.0, 6, 4), F, GLU_INSIDE, False, GLU_LINE),
    ("sphere-silhouette", "sphere", (1.0, 6, 4), S, GLU_OUTSIDE, False, GLU_SILHOUETTE),
    ("sphere-point", "sphere", (1.0, 7, 5), S, GLU_INSIDE, True, GLU_POINT),
    ("sphere-clamped-slices", "sphere", (1.0, 250, 3), S, GLU_OUTSIDE, False, GLU_FILL),
    ("cylinder", "cylinder", (1.0, 0.5, 2.0, 7, 3), S, GLU_OUTSIDE, False, GLU_FILL),
    ("cylinder-inside-texture", "cylinder", (0.8, 1.2, 1.5, 8, 2), S, GLU_INSIDE, True, GLU_FILL),
    ("cylinder-flat", "cylinder", (1.0, 1.0, 2.0, 9, 2), F, GLU_OUTSIDE, True, GLU_FILL),
    ("cone", "cylinder", (1.0, 0.0, 2.0, 7, 2), S, GLU_OUTSIDE, False, GLU_FILL),
    ("cylinder-none", "cylinder", (1.0, 0.5, 1.0, 5, 1), N, GLU_OUTSIDE, False, GLU_FILL),
    ("cylinder-line-flat", "cylinder", (1.0, 0.5, 2.0, 6, 3), F, GLU_OUTSIDE, True, GLU_LINE),
    ("cylinder-silhouette", "cylinder", (1.0, 0.5, 2.0, 6, 3), S, GLU_INSIDE, False, GLU_SILHOUETTE),
    ("cylinder-point", "cylinder", (1.0, 0.5, 2.0, 5, 2), S, GLU_OUTSIDE, True, GLU_POINT),
    ("disk", "disk", (0.3, 1.2, 9, 3), S, GLU_OUTSIDE, False, GLU_FILL),
    ("disk-center", "disk", (0.0, 1.0, 8, 3), S, GLU_OUTSIDE, True, GLU_FILL),
    ("disk-center-inside", "disk", (0.0, 1.0, 7, 2), F, GLU_INSIDE, True, GLU_FILL),
    ("disk-inside", "disk", (0.5, 1.0, 7, 2), S, GLU_INSIDE, False, GLU_FILL),
    ("disk-line", "disk", (0.3, 1.0, 7, 2), S, GLU_OUTSIDE, True, GLU_LINE),
    ("disk-line-circle", "disk", (1.0, 1.0, 7, 2), S, GLU_OUTSIDE, True, GLU_LINE),
    ("disk-silhouette", "disk", (0.3, 1.0, 7, 2), S, GLU_OUTSIDE, True, GLU_SILHOUETTE),
    ("disk-point", "disk", (0.3, 1.0, 6, 2), N, GLU_OUTSIDE, True, GLU_POINT),
    ("disk-one-loop", "disk", (0.0, 1.0, 5, 1), S, GLU_OUTSIDE, True, GLU_FILL),
    ("partial-disk-full", "partial_disk", (0.4, 1.0, 6, 2, 15.0, 360.0), S, GLU_OUTSIDE, True, GLU_LINE),
    ("partial-disk", "partial_disk", (0.2, 1.0, 7, 2, 30.0, 120.0), S, GLU_OUTSIDE, True, GLU_FILL),
    ("partial-disk-negative", "partial_disk", (0.0, 1.0, 6, 2, 45.0, -90.0), S, GLU_INSIDE, True, GLU_FILL),
    ("partial-disk-line", "partial_disk", (0.2, 1.0, 5, 2, 10.0, 200.0), S, GLU_OUTSIDE, True, GLU_LINE),
    ("partial-disk-silhouette", "partial_disk", (0.2, 1.0, 5, 3, -20.0, 90.0), S, GLU_OUTSIDE, True, GLU_SILHOUETTE),
    ("partial-disk-point", "partial_disk", (0.2, 1.0, 5, 2, 0.0, 90.0), S, GLU_OUTSIDE, True, GLU_POINT),
]

# (id, shapes function == lower-case GLUT name without "glut", args)
GLUT_CASES = [
    ("solid_sphere", "solid_sphere", (1.0, 8, 6)),
    ("solid_sphere-odd", "solid_sphere", (1.3, 7, 5)),
    ("solid_sphere-two-stacks", "solid_sphere", (1.0, 5, 2)),
    ("wire_sphere", "wire_sphere", (1.0, 7, 5)),
    ("solid_cone", "solid_cone", (1.0, 2.0, 7, 3)),
    ("wire_cone", "wire_cone", (1.0, 2.0, 6, 2)),
    ("solid_cylinder", "solid_cylinder", (0.8, 2.0, 7, 2)),
    ("wire_cylinder", "wire_cylinder", (0.8, 2.0, 5, 2)),
    ("solid_torus", "solid_torus", (0.3, 1.0, 5, 7)),
    ("wire_torus", "wire_torus", (0.25, 1.0, 6, 8)),
    ("solid_torus-coarse", "solid_torus", (0.5, 1.5, 3, 3)),
    ("solid_cube", "solid_cube", (1.0,)),
    ("solid_cube-scaled", "solid_cube", (1.5,)),
    ("wire_cube", "wire_cube", (1.2,)),
    ("solid_tetrahedron", "solid_tetrahedron", ()),
    ("solid_octahedron", "solid_octahedron", ()),
    ("solid_dodecahedron", "solid_dodecahedron", ()),
    ("wire_dodecahedron", "wire_dodecahedron", ()),
    ("solid_icosahedron", "solid_icosahedron", ()),
    ("wire_icosahedron", "wire_icosahedron", ()),
    ("solid_rhombic_dodecahedron", "solid_rhombic_dodecahedron", ()),
    ("solid_teapot", "solid_teapot", (1.0,)),
    ("solid_teapot-small", "solid_teapot", (0.6,)),
    ("wire_teapot", "wire_teapot", (0.8,)),
    ("solid_sierpinski_sponge", "solid_sierpinski_sponge", (2, (0.25, -0.5, 0.125), 1.5)),
    ("solid_sierpinski_sponge-level0", "solid_sierpinski_sponge", (0, (0.0, 0.0, 0.0), 1.0)),
    ("wire_sierpinski_sponge", "wire_sierpinski_sponge", (1, (-0.3, 0.2, 0.0), 2.0)),
]

PASSES = ("lit", "normals")

# -- worker: runs in a subprocess with a GL context ------------------------------------------

_TOKENS = {0x0700: ("pass", 0), 0x0701: ("point", 1), 0x0702: ("line", 2), 0x0703: ("polygon", -1),
           0x0704: ("bitmap", 1), 0x0705: ("pixel", 1), 0x0706: ("copy", 1), 0x0707: ("line-reset", 2)}
_VERTEX_FLOATS = 12  # GL_4D_COLOR_TEXTURE: x y z w, r g b a, s t r q


def _parse_feedback(buf: np.ndarray) -> tuple[list[int], list[int], np.ndarray]:
    """(token per item, vertex count per item, all vertices (n, 12))."""
    tokens, counts, verts = [], [], []
    i = 0
    while i < len(buf):
        token = int(buf[i])
        name, count = _TOKENS[token]
        i += 1
        if name == "pass":
            i += 1
            continue
        if count < 0:
            count = int(buf[i])
            i += 1
        tokens.append(token)
        counts.append(count)
        verts.append(buf[i:i + count * _VERTEX_FLOATS].reshape(count, _VERTEX_FLOATS))
        i += count * _VERTEX_FLOATS
    return tokens, counts, (np.concatenate(verts) if verts else np.zeros((0, _VERTEX_FLOATS), np.float32))


def _worker(backend: str, out: str) -> None:
    keep = []
    if backend == "glu":
        from glfixed.contexts.compat import create_compat_context

        ctx = create_compat_context(4, 4)
        keep.append(ctx)
        cm = ctx.current()
        cm.__enter__()
        from OpenGL import GL, GLU
    else:
        os.environ["PYOPENGL_PLATFORM"] = "glx"
        from OpenGL import GL, GLUT

        GLUT.glutInit([b"test_shapes"])
        GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH)
        GLUT.glutInitWindowSize(4, 4)
        GLUT.glutCreateWindow(b"test_shapes")
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw

    size = 1 << 21
    buf = np.zeros(size, np.float32)

    def capture(draw) -> tuple[list[int], list[int], np.ndarray]:
        raw.glFeedbackBuffer(size, GL.GL_4D_COLOR_TEXTURE, buf.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        raw.glRenderMode(GL.GL_FEEDBACK)
        GL.glNormal3f(*CURRENT_NORMAL)
        GL.glTexCoord4f(*CURRENT_TEXCOORD)
        draw()
        n = raw.glRenderMode(GL.GL_RENDER)
        if n < 0:
            raise RuntimeError("feedback buffer overflow")
        return _parse_feedback(buf[:n].copy())

    def replay(prims) -> None:
        for p in prims:
            GL.glBegin(p.mode)
            for k in range(len(p.position)):
                if p.normal is not None:
                    GL.glNormal3f(*p.normal[k])
                if p.texcoord is not None:
                    GL.glTexCoord2f(*p.texcoord[k])
                GL.glVertex3f(*p.position[k])
            GL.glEnd()

    GL.glViewport(0, 0, 2, 2)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-4, 4, -4, 4, -10, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.4, 0.5, 1.0, 0.0))
    GL.glRotatef(30.0, 1.0, 2.0, 0.5)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0.7, 0.6, 0.5, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.3, 0.3, 0.3, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20.0)
    GL.glDisable(GL.GL_CULL_FACE)

    # Mesa computes texture coordinates for units with a complete, enabled texture only
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)

    def set_pass(name: str) -> None:
        for coord, enum in ((GL.GL_S, GL.GL_TEXTURE_GEN_S), (GL.GL_T, GL.GL_TEXTURE_GEN_T), (GL.GL_R, GL.GL_TEXTURE_GEN_R)):
            if name == "normals":
                GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, GL.GL_NORMAL_MAP)
                GL.glEnable(enum)
            else:
                GL.glDisable(enum)

    cur = tuple(float(np.float32(c)) for c in CURRENT_NORMAL)
    jobs = {}
    if backend == "glu":
        for cid, kind, args, normals, orientation, texture, style in GLU_CASES:
            def ref(kind=kind, args=args, normals=normals, orientation=orientation, texture=texture, style=style):
                q = GLU.gluNewQuadric()
                GLU.gluQuadricNormals(q, normals)
                GLU.gluQuadricOrientation(q, orientation)
                GLU.gluQuadricTexture(q, texture)
                GLU.gluQuadricDrawStyle(q, style)
                {"sphere": GLU.gluSphere, "cylinder": GLU.gluCylinder, "disk": GLU.gluDisk,
                 "partial_disk": GLU.gluPartialDisk}[kind](q, *args)
                GLU.gluDeleteQuadric(q)

            ours = getattr(shapes, kind)(*args, normals=normals, orientation=orientation, texture=texture,
                                         draw_style=style, current_normal=cur)
            jobs[cid] = (ref, ours)
    else:
        for cid, name, args in GLUT_CASES:
            glut_name = "glut" + "".join(w.capitalize() for w in name.split("_"))
            jobs[cid] = (lambda f=getattr(GLUT, glut_name), args=args: f(*args), getattr(shapes, name)(*args))

    results: dict[str, np.ndarray] = {}
    for cid, (ref, ours) in jobs.items():
        for pname in PASSES:
            set_pass(pname)
            for side, draw in (("ref", ref), ("ours", lambda ours=ours: replay(ours))):
                tokens, counts, verts = capture(draw)
                results[f"{cid}|{pname}|{side}|tokens"] = np.array(tokens, np.int32)
                results[f"{cid}|{pname}|{side}|counts"] = np.array(counts, np.int32)
                results[f"{cid}|{pname}|{side}|verts"] = verts
    set_pass("lit")
    info = {"renderer": GL.glGetString(GL.GL_RENDERER).decode()}
    if backend == "glu":
        # the matrices libGLU multiplies by, read back from the modelview stack
        for key, call in (("lookat", lambda: GLU.gluLookAt(1.0, 2.0, 3.0, -0.5, 0.25, 0.0, 0.1, 1.0, 0.2)),
                          ("perspective", lambda: GLU.gluPerspective(50.0, 1.5, 0.5, 20.0)),
                          ("ortho2d", lambda: GLU.gluOrtho2D(-1.0, 3.0, -2.0, 0.5))):
            GL.glLoadIdentity()
            call()
            results[f"matrix|{key}"] = np.array(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4).T
    else:
        # what the current normal is after a freeglut vertex-array draw, on this driver
        GL.glNormal3f(*CURRENT_NORMAL)
        GLUT.glutSolidSphere(1.0, 6, 4)
        info["normal_after_glut"] = [float(v) for v in GL.glGetFloatv(GL.GL_CURRENT_NORMAL)]
    np.savez(out, **results)
    Path(out + ".json").write_text(json.dumps(info))


# -- the test process --------------------------------------------------------------------------


def _run_worker(backend: str, out: Path, env: dict[str, str]) -> tuple[dict[str, np.ndarray], dict]:
    env = dict(env)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")])
    proc = subprocess.run([sys.executable, __file__, "--worker", backend, str(out)], env=env,
                          capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        raise RuntimeError(f"{backend} worker failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    with np.load(out) as data:
        results = {k: data[k] for k in data.files}
    return results, json.loads(Path(str(out) + ".json").read_text())


@pytest.fixture(scope="module")
def glu_oracle(tmp_path_factory):
    oracles.need("legacy", "glu")
    return _run_worker("glu", tmp_path_factory.mktemp("glu") / "glu.npz", dict(os.environ))


@pytest.fixture(scope="module")
def glut_oracle(tmp_path_factory):
    oracles.need("glut")
    try:
        server = Xvfb()
    except RuntimeError as error:
        oracles.unavailable("xvfb", str(error))
    try:
        env = dict(os.environ, DISPLAY=server.display)
        yield _run_worker("glut", tmp_path_factory.mktemp("glut") / "glut.npz", env)
    finally:
        server.stop()


_TOKEN_NAMES = {k: v[0] for k, v in _TOKENS.items()}


def _compare(results: dict[str, np.ndarray], cid: str) -> None:
    for pname in PASSES:
        get = lambda side, what: results[f"{cid}|{pname}|{side}|{what}"]  # noqa: E731
        ref_tokens, our_tokens = get("ref", "tokens"), get("ours", "tokens")
        assert len(ref_tokens) > 0, f"{cid}: the library drew nothing"
        assert len(ref_tokens) == len(our_tokens), (
            f"{cid} [{pname}]: {len(our_tokens)} feedback items, libGL reports {len(ref_tokens)}")
        bad = np.flatnonzero(ref_tokens != our_tokens)
        assert not len(bad), (
            f"{cid} [{pname}]: item {bad[0]} is {_TOKEN_NAMES[int(our_tokens[bad[0]])]}, "
            f"expected {_TOKEN_NAMES[int(ref_tokens[bad[0]])]}")
        np.testing.assert_array_equal(get("ours", "counts"), get("ref", "counts"), err_msg=f"{cid} [{pname}]")
        ref, ours = get("ref", "verts"), get("ours", "verts")
        for name, cols, atol in (("position", slice(0, 4), POSITION_ATOL),
                                 ("colour", slice(4, 8), ATTRIBUTE_ATOL),
                                 ("texcoord" if pname == "lit" else "normal (texgen)", slice(8, 12), ATTRIBUTE_ATOL)):
            diff = np.abs(ref[:, cols] - ours[:, cols])
            diff[np.isnan(ref[:, cols]) & np.isnan(ours[:, cols])] = 0.0
            worst = np.nanargmax(diff.max(axis=1)) if len(diff) else 0
            assert not np.isnan(diff).any() and diff.max(initial=0.0) <= atol, (
                f"{cid} [{pname}] {name}: max |diff| {np.nanmax(diff):.3g} > {atol} at vertex {worst}: "
                f"ours {ours[worst, cols]}, libGL {ref[worst, cols]}")


@pytest.mark.parametrize("cid", [c[0] for c in GLU_CASES])
def test_quadric_matches_libglu(glu_oracle, cid):
    _compare(glu_oracle[0], cid)


@pytest.mark.parametrize("cid", [c[0] for c in GLUT_CASES])
def test_glut_shape_matches_freeglut(glut_oracle, cid):
    _compare(glut_oracle[0], cid)


def test_normal_texgen_pass_sees_normals(glu_oracle):
    """The 'normals' capture really carries the normals (texgen works in feedback)."""
    verts = glu_oracle[0]["sphere|normals|ref|verts"]
    lengths = np.linalg.norm(verts[:, 8:11], axis=1)
    np.testing.assert_allclose(lengths, 1.0, atol=1e-5)
    assert np.ptp(verts[:, 8]) > 1.0


@pytest.mark.parametrize("key", ["lookat", "perspective", "ortho2d"])
def test_matrices_match_libglu(glu_oracle, key):
    from glfixed.gl import _current
    from glfixed.tracker.state import Tracker

    class _Holder:
        tracker = Tracker(4, 4)

    previous = _current.current_or_none()
    _current.make_current(_Holder())
    try:
        t = _Holder.tracker
        {"lookat": lambda: glu.gluLookAt(1.0, 2.0, 3.0, -0.5, 0.25, 0.0, 0.1, 1.0, 0.2),
         "perspective": lambda: glu.gluPerspective(50.0, 1.5, 0.5, 20.0),
         "ortho2d": lambda: glu.gluOrtho2D(-1.0, 3.0, -2.0, 0.5)}[key]()
        ours = t.matrices.current
    finally:
        _current.make_current(previous)
    # libGL stores matrices as float32
    np.testing.assert_allclose(ours, glu_oracle[0][f"matrix|{key}"], rtol=0, atol=1e-6)


# -- no GL needed ------------------------------------------------------------------------------


def test_perspective_by_hand():
    f = 1.0 / math.tan(math.radians(60.0) / 2)
    expected = np.array([[f / 2, 0, 0, 0], [0, f, 0, 0], [0, 0, -11 / 9, -20 / 9], [0, 0, -1, 0]])
    np.testing.assert_allclose(glu.perspective_matrix(60.0, 2.0, 1.0, 10.0), expected, atol=1e-12)
    assert glu.perspective_matrix(60.0, 0.0, 1.0, 10.0) is None


def test_look_at_by_hand():
    # from (0, 0, 5) at the origin, y up: the identity rotation and a translation by -5 in z
    rot, trans = glu.look_at_matrices((0, 0, 5), (0, 0, 0), (0, 1, 0))
    np.testing.assert_allclose(rot, np.eye(4), atol=1e-7)
    np.testing.assert_allclose(trans[:3, 3], (0, 0, -5))
    # looking down -x from (3, 0, 0): eye-space -z is world -x, eye x is world -z
    rot, _ = glu.look_at_matrices((3, 0, 0), (0, 0, 0), (0, 1, 0))
    np.testing.assert_allclose(rot[:3, :3] @ (-1, 0, 0), (0, 0, -1), atol=1e-7)
    np.testing.assert_allclose(rot[:3, :3] @ (0, 0, -1), (1, 0, 0), atol=1e-7)


def test_vertex_counts():
    # sphere without texture: two fans of slices+2 and stacks-2 quad strips of 2(slices+1)
    prims = shapes.sphere(1.0, 10, 6)
    assert [p.mode for p in prims] == [GL_TRIANGLE_FAN] * 2 + [GL_QUAD_STRIP] * 4
    assert [len(p) for p in prims] == [12, 12] + [22] * 4
    # with texture: stacks quad strips
    assert [p.mode for p in shapes.sphere(1.0, 10, 6, texture=True)] == [GL_QUAD_STRIP] * 6
    assert [p.mode for p in shapes.disk(0.0, 1.0, 8, 3)] == [GL_TRIANGLE_FAN] + [GL_QUAD_STRIP] * 2
    assert [p.mode for p in shapes.cylinder(1, 1, 1, 8, 3, draw_style=GLU_POINT)] == [GL_POINTS]
    assert len(shapes.cylinder(1, 1, 1, 8, 3, draw_style=GLU_POINT)[0]) == 8 * 4
    assert [p.mode for p in shapes.solid_sphere(1.0, 8, 5)] == [GL_TRIANGLE_STRIP] * 5
    assert [p.mode for p in shapes.wire_sphere(1.0, 8, 5)] == [GL_LINE_STRIP] * 8 + [GL_LINE_LOOP] * 4
    assert [p.mode for p in shapes.wire_cone(1.0, 1.0, 8, 2)] == [GL_LINES] + [GL_LINE_LOOP] * 2
    (teapot,) = shapes.solid_teapot(1.0)
    assert teapot.mode == GL_TRIANGLES and len(teapot) == 32 * 7 * 7 * 2 * 3
    assert teapot.texcoord is not None and teapot.texcoord.shape == (len(teapot), 2)


def test_geometry_on_the_surface():
    for p in shapes.sphere(2.0, 9, 7, texture=True):
        np.testing.assert_allclose(np.linalg.norm(p.position, axis=1), 2.0, atol=1e-6)
        np.testing.assert_allclose(np.linalg.norm(p.normal, axis=1), 1.0, atol=1e-6)
        # smooth normals point outwards along the position
        np.testing.assert_allclose(p.normal, p.position / 2.0, atol=1e-6)
    for p in shapes.sphere(2.0, 9, 7, orientation=GLU_INSIDE, texture=True):
        np.testing.assert_allclose(p.normal, -p.position / 2.0, atol=1e-6)
    for p in shapes.solid_torus(0.5, 2.0, 6, 9):
        ring = np.linalg.norm(p.position[:, :2], axis=1)
        np.testing.assert_allclose((ring - 2.0) ** 2 + p.position[:, 2] ** 2, 0.25, atol=1e-6)


def test_inherited_normal_and_none():
    # GLU_FLAT outside: the sphere's apex and first rim vertex keep the current normal
    cur = (0.0, 1.0, 0.0)
    fan = shapes.sphere(1.0, 6, 4, normals=GLU_FLAT, current_normal=cur)[0]
    np.testing.assert_array_equal(fan.normal[:2], [cur, cur])
    assert not np.allclose(fan.normal[2], cur)
    assert all(p.normal is None for p in shapes.sphere(1.0, 6, 4, normals=GLU_NONE))
    assert all(p.texcoord is None for p in shapes.cylinder(1, 1, 1, 5, 2))


def test_invalid_values_raise_and_results_are_read_only():
    with pytest.raises(ValueError):
        shapes.sphere(1.0, 1, 4)
    with pytest.raises(ValueError):
        shapes.cylinder(1.0, 1.0, 1.0, 5, 0)
    with pytest.raises(ValueError):
        shapes.disk(1.0, 0.5, 5, 1)
    p = shapes.sphere(1.0, 5, 4)[0]
    with pytest.raises(ValueError):
        p.position[0, 0] = 3.0


def test_glu_draws_through_the_tracker():
    from glfixed.gl import _current
    from glfixed.tracker.state import Tracker

    class _Holder:
        tracker = Tracker(4, 4)

    previous = _current.current_or_none()
    _current.make_current(_Holder())
    try:
        t = _Holder.tracker
        t.set_normal(0.0, 1.0, 0.0)
        q = glu.gluNewQuadric()
        glu.gluQuadricNormals(q, GLU_FLAT)
        glu.gluQuadricTexture(q, True)
        errors = []
        glu.gluQuadricCallback(q, glu.GLU_ERROR, errors.append)
        glu.gluQuadricDrawStyle(q, 12345)
        assert errors == [glu.GLU_INVALID_ENUM] and q.draw_style == GLU_FILL
        glu.gluSphere(q, 1.0, 1, 3)
        assert errors[-1] == glu.GLU_INVALID_VALUE
        t.take_commands()
        glu.gluDisk(q, 0.0, 1.0, 6, 2)
        expected = shapes.disk(0.0, 1.0, 6, 2, normals=GLU_FLAT, texture=True)
        # the disk's normal (0, 0, 1) is current afterwards
        assert t.current_normal == (0.0, 0.0, 1.0)
        draws = t.take_commands()
        for attr, width in (("position", 3), ("normal", 3), ("texcoord", 2)):
            ours = np.concatenate([getattr(d, attr)[:, :width] for d in draws])
            np.testing.assert_array_equal(ours, np.concatenate([getattr(p, attr) for p in expected]))
    finally:
        _current.make_current(previous)


def test_glut_leaves_current_normal_like_mesa(glut_oracle):
    """freeglut draws from client arrays; Mesa then keeps the normal current before the call."""
    from glfixed.glut import shapes as glut_shapes
    from glfixed.gl import _current
    from glfixed.tracker.state import Tracker

    class _Holder:
        tracker = Tracker(4, 4)

    previous = _current.current_or_none()
    _current.make_current(_Holder())
    try:
        _Holder.tracker.set_normal(*CURRENT_NORMAL)
        glut_shapes.glutSolidSphere(1.0, 6, 4)
        after = _Holder.tracker.current_normal
        assert len(_Holder.tracker.commands) > 0
    finally:
        _current.make_current(previous)
    np.testing.assert_allclose(after, glut_oracle[1]["normal_after_glut"], atol=1e-7)


def test_comparison_catches_small_differences(glu_oracle):
    """The comparison is not vacuous: a 1e-4 change in one normal or position fails it."""
    results = dict(glu_oracle[0])
    _compare(results, "sphere-flat")
    for pname, col in (("normals", 9), ("lit", 1)):
        key = f"sphere-flat|{pname}|ours|verts"
        bad = results[key].copy()
        bad[3, col] += 1e-4
        with pytest.raises(AssertionError):
            _compare({**results, key: bad}, "sphere-flat")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--worker":
        _worker(sys.argv[2], sys.argv[3])
    else:
        sys.exit("usage: test_shapes.py --worker glu|glut OUT.npz")
