"""The accumulation buffer (GL 2.1 section 4.2.4) on every backend: each operation by hand,
ten passes that average exactly, jittered antialiasing against the CPU reference and
the Mesa replay, GL's rules, and Mesa's own accumulation buffer through a GLX window.

Mesa's glAccum runs only on a window's framebuffer (a framebuffer object has no
accumulation buffer), so the last test asks freeglut on Xvfb for one.  Measured on
Mesa 22.3.6: Mesa gives window framebuffers sRGB formats whenever it exposes
GL_EXT_framebuffer_sRGB, and its glAccum then decodes and encodes sRGB although
GL_FRAMEBUFFER_SRGB is disabled (LOAD 1, MULT 0.5, RETURN 1 turns 100 into 71); GL 2.1
has no sRGB framebuffers at all.  The oracle runs with that extension overridden off
(``MESA_EXTENSION_OVERRIDE``), which keeps the window's format linear.  Mesa's buffer
is 16-bit signed and truncates, so exact halves come out one lower than glfixed's
float32 buffer rounds them.
"""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import numpy as np
import pytest

import accum_scenes
import glfixed
import oracles
from glfixed.constants import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_NO_ERROR

BACKENDS = ("cpu", "egl", "legacy")
CLEAR = (10, 100, 200, 40)
#: the operations after glClearColor(CLEAR), and what GL_RETURN gives, from the equations
OPS = [
    ([("LOAD", 1.0), ("RETURN", 1.0)], lambda c: c),
    ([("LOAD", 1.0), ("MULT", 0.3), ("RETURN", 1.0)], lambda c: c * np.float32(0.3)),
    ([("LOAD", 1.0), ("ADD", 0.1), ("RETURN", 1.0)], lambda c: c + np.float32(0.1)),
    ([("LOAD", 0.5), ("ACCUM", 0.5), ("RETURN", 1.0)], lambda c: c),
    ([("LOAD", 1.0), ("RETURN", 0.5)], lambda c: c * np.float32(0.5)),
    ([("LOAD", 1.0), ("ADD", -0.2), ("RETURN", 1.0)], lambda c: c - np.float32(0.2)),
    ([("LOAD", 0.25), ("ACCUM", 0.25), ("ACCUM", -0.125), ("RETURN", 2.4)], lambda c: c * np.float32(0.375 * 2.4)),
]


def _fixed(values) -> list[int]:
    return [int(v) for v in np.floor(np.clip(np.asarray(values, np.float64), 0.0, 1.0) * 255.0 + 0.5)]


def _run_ops(gl, ops) -> None:
    names = {"LOAD": gl.GL_LOAD, "MULT": gl.GL_MULT, "ADD": gl.GL_ADD, "ACCUM": gl.GL_ACCUM, "RETURN": gl.GL_RETURN}
    gl.glClearColor(*(v / 255.0 for v in CLEAR))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    for op, value in ops:
        gl.glAccum(names[op], value)


@pytest.fixture(scope="module", params=BACKENDS)
def accum_context(request):
    oracles.need(request.param)
    ctx = glfixed.create_context(6, 4, backend=request.param, accum=True)
    yield ctx
    ctx.release()


@pytest.mark.parametrize("ops, expected", OPS, ids=[" ".join(f"{o}{v}" for o, v in ops) for ops, _ in OPS])
def test_each_operation_by_hand(accum_context, ops, expected):
    import glfixed.gl as gl

    accum_context.make_current()
    accum_context.reset_state()
    _run_ops(gl, ops)
    colour = np.array(CLEAR, np.float32) / np.float32(255.0)
    assert accum_context.read_color()[2, 3].tolist() == _fixed(expected(colour))
    assert gl.glGetError() == GL_NO_ERROR


def test_clear_accum(accum_context):
    import glfixed.gl as gl

    accum_context.make_current()
    accum_context.reset_state()
    gl.glClearAccum(0.25, -0.5, 2.0, 0.5)  # clamped to [-1, 1]
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE), [0.25, -0.5, 1.0, 0.5])
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glAccum(gl.GL_RETURN, 1.0)
    assert accum_context.read_color()[0, 0].tolist() == [64, 0, 255, 128]
    gl.glAccum(gl.GL_RETURN, -1.0)
    assert accum_context.read_color()[0, 0].tolist() == [0, 128, 0, 0]


def test_ten_passes_average_exactly(accum_context):
    """Ten passes of glAccum(GL_ACCUM, 0.1) then GL_RETURN give the rounded mean of the ten
    8-bit pictures, pixel by pixel (an 8-bit buffer would lose up to 5 LSB)."""
    import glfixed.gl as gl

    accum_context.make_current()
    accum_context.reset_state()
    rng = np.random.default_rng(14)
    passes = rng.integers(0, 256, size=(10, 4, 6, 4))
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for image in passes:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_POINTS)
        for y in range(4):
            for x in range(6):
                gl.glColor4ub(*(int(v) for v in image[y, x]))
                gl.glVertex2f((x + 0.5) / 3.0 - 1.0, (y + 0.5) / 2.0 - 1.0)
        gl.glEnd()
        gl.glAccum(gl.GL_ACCUM, 0.1)
    gl.glAccum(gl.GL_RETURN, 1.0)
    mean = passes.sum(axis=0) / 10.0
    tie = np.isclose(mean % 1.0, 0.5)
    result = accum_context.read_color().astype(np.int64)
    np.testing.assert_array_equal(result[~tie], np.floor(mean + 0.5).astype(np.int64)[~tie])
    assert (np.abs(result[tie] - mean[tie]) == 0.5).all()


@pytest.mark.parametrize("call, error", [
    (lambda gl: gl.glAccum(0x1234, 1.0), GL_INVALID_ENUM),
    (lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glAccum(gl.GL_ADD, 0.5), gl.glEnd()), GL_INVALID_OPERATION),
])
def test_errors(accum_context, call, error):
    import glfixed.gl as gl

    accum_context.make_current()
    accum_context.reset_state()
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    call(gl)
    assert gl.glGetError() == error
    gl.glAccum(gl.GL_RETURN, 1.0)
    assert not accum_context.read_color().any()


def test_no_accumulation_buffer_without_asking():
    import glfixed.gl as gl

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        assert gl.glGetIntegerv(gl.GL_ACCUM_RED_BITS) == 0
        gl.glAccum(gl.GL_ACCUM, 1.0)
        assert gl.glGetError() == GL_INVALID_OPERATION
        gl.glClear(gl.GL_ACCUM_BUFFER_BIT)  # clears nothing, no error
        assert gl.glGetError() == GL_NO_ERROR and ctx.tracker.take_commands() == []
    finally:
        ctx.release()
    with glfixed.create_context(4, 4, backend="cpu", accum=True):
        assert gl.glGetIntegerv(gl.GL_ACCUM_ALPHA_BITS) == 32


def test_state_attributes_lists_and_select_mode():
    import glfixed.gl as gl

    ctx = glfixed.create_context(4, 4, backend="cpu", accum=True)
    try:
        gl.glClearAccum(0.5, 0.5, 0.5, 0.5)
        gl.glPushAttrib(gl.GL_ACCUM_BUFFER_BIT)
        gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
        gl.glPopAttrib()
        np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE), [0.5] * 4)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
        gl.glAccum(gl.GL_RETURN, 1.0)
        gl.glEndList()
        assert ctx.read_color().max() == 0
        gl.glCallList(lst)
        assert ctx.read_color()[0, 0].tolist() == [128] * 4
        gl.glSelectBuffer(8)
        gl.glRenderMode(gl.GL_SELECT)
        gl.glAccum(gl.GL_ADD, 0.25)  # nothing happens to the buffers in selection mode
        gl.glRenderMode(gl.GL_RENDER)
        gl.glAccum(gl.GL_RETURN, 1.0)
        assert ctx.read_color()[0, 0].tolist() == [128] * 4
        assert gl.glGetError() == GL_NO_ERROR
    finally:
        ctx.release()


# -- jittered antialiasing: the Red Book's accanti, against the CPU reference and Mesa's draws --

JITTER_8 = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540), (-0.414498, -0.192829),
            (-0.183790, 0.082102), (-0.079263, -0.317383), (0.102254, 0.299133), (0.164216, -0.054399))


def antialiased(gl, glu=None, size=64):
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for dx, dy in JITTER_8:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        # the whole view moves by (dx, dy) pixels: a translate after the projection
        gl.glTranslatef(2.0 * dx / size, 2.0 * dy / size, 0.0)
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -3.0)
        gl.glRotatef(30.0, 0.3, 1.0, 0.2)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, v in enumerate(((-0.9, -0.7, 0.0), (0.8, -0.8, 0.3), (0.1, 0.9, -0.2))):
            gl.glColor4f(k == 0, k == 1, 0.3 + 0.3 * k, 1.0)
            gl.glVertex3f(*v)
        gl.glEnd()
        gl.glAccum(gl.GL_ACCUM, 1.0 / len(JITTER_8))
    gl.glAccum(gl.GL_RETURN, 1.0)


@pytest.mark.needs("egl", "cpu", "legacy")
def test_antialiased_scene_on_every_backend(image_compare):
    import glfixed.gl as gl

    images = {}
    for backend in BACKENDS:
        ctx = glfixed.create_context(64, 64, backend=backend, accum=True)
        try:
            antialiased(gl)
            images[backend] = ctx.image()
        finally:
            ctx.release()
    grey = images["egl"][..., :3]
    edges = ((grey > 0) & (grey < 250)).any(axis=2) & (images["egl"][..., 3] < 255)
    assert edges.sum() > 100, "no partly covered pixels: the passes did not blend the edges"
    image_compare(images["legacy"], images["egl"], name="mesa-draws", atol=1, max_fraction=0.001)
    image_compare(images["cpu"], images["egl"], name="cpu", atol=2, max_fraction=0.005)


# -- Mesa's own accumulation buffer, in a GLX window ---------------------------------------------

MESA_ACCUM = textwrap.dedent('''
    import json, sys
    import numpy as np
    from OpenGL.GL import *
    from OpenGL.GLUT import *
    glutInit([b"accum"])
    glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA | GLUT_SINGLE | GLUT_ACCUM)
    glutInitWindowSize(6, 4)
    glutCreateWindow(b"accum")
    glViewport(0, 0, 6, 4)
    ops = json.loads(sys.argv[1])
    names = {"LOAD": GL_LOAD, "MULT": GL_MULT, "ADD": GL_ADD, "ACCUM": GL_ACCUM, "RETURN": GL_RETURN}
    out = {"bits": int(glGetIntegerv(GL_ACCUM_RED_BITS)), "results": []}
    for case in ops:
        glClearColor(*(v / 255.0 for v in %r))
        glClear(GL_COLOR_BUFFER_BIT)
        for op, value in case:
            glAccum(names[op], value)
        glFinish()
        pixel = np.frombuffer(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
        out["results"].append([int(v) for v in pixel])
    print(json.dumps(out))
''' % (CLEAR,))


@pytest.mark.needs("glut", "xvfb", "legacy")
def test_mesa_accumulation_buffer_in_a_window(tmp_path):
    from _glut_helpers import Xvfb, run

    script = tmp_path / "mesa_accum.py"
    script.write_text(MESA_ACCUM)
    server = Xvfb()
    try:
        result = run([str(script), json.dumps([ops for ops, _ in OPS])], tmp_path, DISPLAY=server.display,
                     MESA_EXTENSION_OVERRIDE="-GL_EXT_framebuffer_sRGB -GL_ARB_framebuffer_sRGB")
    finally:
        server.stop()
    assert result.returncode == 0, result.stderr
    mesa = json.loads(result.stdout.strip().splitlines()[-1])
    assert mesa["bits"] == 16
    colour = np.array(CLEAR, np.float32) / np.float32(255.0)
    for (ops, expected), got in zip(OPS, mesa["results"]):
        ours = _fixed(expected(colour))
        assert np.abs(np.array(got) - ours).max() <= 1, f"{ops}: Mesa {got}, glfixed {ours}"


# -- the framebuffer's other state: read buffer, draw buffers, colour mask, scissor box -----------

#: a colour buffer rounds an exact value to a neighbouring integer: at most half a step away
ROUNDED = 0.5 + 1e-6


@pytest.fixture(scope="module", params=BACKENDS)
def double_accum_context(request):
    oracles.need(request.param)
    ctx = glfixed.create_context(accum_scenes.WIDTH, accum_scenes.HEIGHT, backend=request.param, accum=True,
                                 double_buffer=True)
    yield ctx
    ctx.release()


ALL_CASES = [*accum_scenes.CASES, accum_scenes.BOTH_BUFFERS]


@pytest.mark.parametrize("case", range(len(ALL_CASES)), ids=[name for name, _ in ALL_CASES])
def test_framebuffer_state_by_hand(double_accum_context, case):
    """GL_ACCUM and GL_LOAD read glReadBuffer's buffer, GL_RETURN writes glDrawBuffer's
    through glColorMask, and every operation (glClear of the buffer too) stays inside the
    scissor box: both buffers against GL's values computed in accum_scenes."""
    import glfixed.gl as gl

    double_accum_context.make_current()
    double_accum_context.reset_state()
    _, steps = ALL_CASES[case]
    front, back = accum_scenes.pictures(case)
    got = accum_scenes.run_case(gl, steps, front, back)
    exact = accum_scenes.expected(steps, front, back)
    for name, ours, truth in zip(("front", "back"), got, exact):
        assert accum_scenes.rounding_error(ours, truth) <= ROUNDED, name
    assert gl.glGetError() == GL_NO_ERROR


def test_accum_command_carries_the_framebuffer_state():
    import glfixed.gl as gl
    from glfixed.frame import BACK, FRONT, Accum

    ctx = glfixed.create_context(8, 8, backend="cpu", accum=True, double_buffer=True)
    try:
        ctx.tracker.take_commands()
        gl.glAccum(gl.GL_LOAD, 1.0)
        gl.glReadBuffer(gl.GL_FRONT)
        gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
        gl.glColorMask(True, False, True, False)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(1, 2, 3, 4)
        gl.glAccum(gl.GL_RETURN, 0.5)
        first, second = [c for c in ctx.tracker.take_commands() if isinstance(c, Accum)]
        assert (first.read_buffer, first.draw_buffers, first.color_mask, first.scissor) == (
            BACK, (BACK,), (True, True, True, True), None)
        assert (second.read_buffer, second.draw_buffers, second.color_mask, second.scissor) == (
            FRONT, (FRONT, BACK), (True, False, True, False), (1, 2, 3, 4))
    finally:
        ctx.release()


MESA_ACCUM_STATE = textwrap.dedent('''
    import json, sys
    sys.path.insert(0, sys.argv[1])
    from OpenGL.GL import *
    from OpenGL.GLUT import *
    import OpenGL.GL as GL
    import accum_scenes as S
    glutInit([b"accum"])
    glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA | GLUT_DOUBLE | GLUT_ACCUM)
    glutInitWindowSize(S.WIDTH, S.HEIGHT)
    glutCreateWindow(b"accum")
    glViewport(0, 0, S.WIDTH, S.HEIGHT)
    out = []
    for k, (name, steps) in enumerate(S.CASES + [S.BOTH_BUFFERS]):
        front, back = S.pictures(k)
        out.append([picture.tolist() for picture in S.run_case(GL, steps, front, back)])
    print(json.dumps(out))
''')


@pytest.mark.needs("glut", "xvfb", "legacy", "egl", "cpu")
def test_mesa_accumulation_buffer_state_in_a_window(tmp_path):
    """Mesa's glAccum in a double-buffered GLX window under the same calls: within 1 LSB
    (its 16-bit buffer truncates) of GL's values and of glfixed's GPU backend and CPU
    reference.  Measured on Mesa 22.3.6: GL_RETURN into GL_FRONT_AND_BACK writes the front
    buffer right and the back buffer's unmasked channels with values that are not the
    accumulation buffer's (glfixed writes both, as GL says)."""
    from _glut_helpers import Xvfb, run

    import glfixed.gl as gl

    script = tmp_path / "mesa_accum_state.py"
    script.write_text(MESA_ACCUM_STATE)
    server = Xvfb()
    try:
        result = run([str(script), str(Path(__file__).parent)], tmp_path, DISPLAY=server.display,
                     MESA_EXTENSION_OVERRIDE="-GL_EXT_framebuffer_sRGB -GL_ARB_framebuffer_sRGB")
    finally:
        server.stop()
    assert result.returncode == 0, result.stderr
    mesa = [[np.array(p, np.uint8) for p in case] for case in json.loads(result.stdout.strip().splitlines()[-1])]
    ours = {}
    for backend in ("egl", "cpu"):
        ctx = glfixed.create_context(accum_scenes.WIDTH, accum_scenes.HEIGHT, backend=backend, accum=True,
                                     double_buffer=True)
        try:
            ours[backend] = [accum_scenes.run_case(gl, steps, *accum_scenes.pictures(k))
                             for k, (_, steps) in enumerate(ALL_CASES)]
        finally:
            ctx.release()
    for k, (name, steps) in enumerate(ALL_CASES):
        exact = accum_scenes.expected(steps, *accum_scenes.pictures(k))
        for which in range(2):
            label = f"{name} {('front', 'back')[which]}"
            if (name, which) == (accum_scenes.BOTH_BUFFERS[0], 1):
                scissor = dict(steps)["scissor"]
                x, y, w, h = scissor
                rg = (slice(y, y + h), slice(x, x + w), slice(0, 2))  # the unmasked channels it writes
                assert np.abs(mesa[k][which][rg].astype(float) - exact[which][rg]).max() > 16, (
                    f"{label}: Mesa now writes the second buffer of GL_FRONT_AND_BACK right; drop this exception")
                continue
            assert accum_scenes.rounding_error(mesa[k][which], exact[which]) <= 1.0, f"{label}: Mesa against GL"
            for backend in ours:
                diff = np.abs(mesa[k][which].astype(int) - ours[backend][k][which]).max()
                assert diff <= 1, f"{label}: Mesa against glfixed {backend}"
