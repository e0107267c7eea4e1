"""The colour mask, the scissor test, the stencil test and the logic op (GL 2.1
sections 4.1.2, 4.1.5, 4.1.10, 4.2.2), on every backend.

* Probes on the GPU backend, the CPU reference and Mesa's fixed function, the
  expected pixels and stencil values computed here by hand from GL's rules:
  masked channels keep the old value (glClear too); the scissor box keeps every
  pixel outside it (glClear too); the stencil test (ref & mask) func (s & mask) and
  each of the eight operations for each of fail / depth fail / depth pass, through
  the writemask, saturating or wrapping; separate front and back state; the sixteen
  logic operations on 8-bit values, which replace blending.
* Images: the GPU against Mesa at 1 LSB, against the CPU reference at 2 LSB with
  edges masked, on lit and textured scenes that use each operation.
* GL state: defaults, glGet, errors that change nothing, glBegin/glEnd,
  glPushAttrib groups, display lists.
"""

from __future__ import annotations

import numpy as np
import pytest

from _fb_helpers import BACKENDS, CPU_TOL, MESA_TOL, draw, pool, rgba8  # noqa: F401 (pool: a fixture)
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluDeleteQuadric, gluNewQuadric, gluPerspective, gluSphere
from glfixed.glut import glutSolidTeapot
from glfixed.tracker import defaults

SIZE = 16
CLEAR = (0.2, 0.4, 0.6, 0.8)


def _ortho() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def _quad(x0=-1.0, y0=-1.0, x1=1.0, y1=1.0, z=0.0, ccw=True) -> None:
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    glBegin(GL_QUADS)
    for x, y in corners if ccw else corners[::-1]:
        glVertex3f(x, y, z)
    glEnd()


def _pixels(pool, backend, scene, size=SIZE, **buffers) -> np.ndarray:
    """The image (row 0 at the top) of ``scene``, as int64."""
    return draw(pool.get(backend, size, **buffers), scene).image().astype(np.int64)


def _stencil(pool, backend, scene, size=SIZE) -> np.ndarray:
    """The stencil buffer after ``scene``, row 0 at the bottom, via glReadPixels(GL_STENCIL_INDEX)."""
    draw(pool.get(backend, size), scene)
    raw = glReadPixels(0, 0, size, size, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)
    assert glGetError() == GL_NO_ERROR
    return np.frombuffer(raw, np.uint8).reshape(size, -1)[:, :size].astype(np.int64)


# -- colour mask ------------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("mask", [(1, 0, 1, 0), (0, 1, 0, 1), (0, 0, 0, 0), (1, 1, 1, 0), (1, 0, 0, 0)])
def test_color_mask_limits_draws(pool, backend, mask):
    color = (1.0, 0.5, 0.0, 1.0)

    def scene():
        _ortho()
        glClearColor(*CLEAR)
        glClear(GL_COLOR_BUFFER_BIT)
        glColorMask(*mask)
        glColor4f(*color)
        _quad()

    got = _pixels(pool, backend, scene)[SIZE // 2, SIZE // 2]
    expected = np.where(np.array(mask, bool), rgba8(color), rgba8(CLEAR))
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_color_mask_limits_clear(pool, backend):
    def scene():
        glClearColor(1.0, 1.0, 1.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE)
        glClearColor(0.0, 0.0, 0.0, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)

    assert (_pixels(pool, backend, scene) == [255, 0, 255, 0]).all()


@pytest.mark.parametrize("backend", BACKENDS)
def test_anaglyph_masks_add_up(pool, backend):
    """The left eye red-only, the right eye cyan-only (green, blue): where both draw, white."""

    def scene():
        _ortho()
        glClearColor(0.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glColor3f(1.0, 1.0, 1.0)
        glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE)
        _quad(-1.0, -1.0, 0.5, 1.0)
        glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE)
        _quad(-0.5, -1.0, 1.0, 1.0)

    row = _pixels(pool, backend, scene)[SIZE // 2]
    assert (row[1] == [255, 0, 0, 255]).all() and (row[SIZE // 2] == 255).all()
    assert (row[SIZE - 2] == [0, 255, 255, 255]).all()


# -- scissor ---------------------------------------------------------------------------------

def _inside(box, size=SIZE) -> np.ndarray:
    """Which pixels (row 0 at the top) lie in the scissor box, by hand."""
    x, y, w, h = box
    cols, rows = np.meshgrid(np.arange(size), np.arange(size))
    gl_y = size - 1 - rows
    return (cols >= x) & (cols < x + w) & (gl_y >= y) & (gl_y < y + h)


BOXES = [(3, 5, 10, 7), (-4, -2, 9, 6), (10, 10, 40, 40), (0, 0, 0, 5)]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("box", BOXES, ids=[str(b) for b in BOXES])
def test_scissor_limits_draws_and_clears(pool, backend, box):
    """A red quad over the whole view shows only inside the box; then a green glClear
    with the box moved by (2, 3) covers exactly the moved box, whatever the viewport."""
    moved = (box[0] + 2, box[1] + 3, box[2], box[3])

    def scene():
        _ortho()
        glClearColor(*CLEAR)
        glClear(GL_COLOR_BUFFER_BIT)
        glScissor(*box)
        glEnable(GL_SCISSOR_TEST)
        glColor3f(1.0, 0.0, 0.0)
        _quad()
        glScissor(*moved)
        glViewport(SIZE // 2, 0, SIZE // 2, SIZE)  # glClear ignores the viewport
        glClearColor(0.0, 1.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)

    got = _pixels(pool, backend, scene)
    expected = np.broadcast_to(rgba8(CLEAR), got.shape).copy()
    expected[_inside(box)] = (255, 0, 0, 255)
    expected[_inside(moved)] = (0, 255, 0, 255)
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("backend", BACKENDS)
def test_scissor_disabled_ignores_the_box(pool, backend):
    def scene():
        _ortho()
        glScissor(0, 0, 2, 2)
        glEnable(GL_SCISSOR_TEST)
        glDisable(GL_SCISSOR_TEST)
        glColor3f(1.0, 1.0, 0.0)
        _quad()

    assert (_pixels(pool, backend, scene) == [255, 255, 0, 255]).all()


# -- stencil ---------------------------------------------------------------------------------

FUNCS = {
    GL_NEVER: lambda r, s: False, GL_LESS: lambda r, s: r < s, GL_LEQUAL: lambda r, s: r <= s,
    GL_GREATER: lambda r, s: r > s, GL_GEQUAL: lambda r, s: r >= s, GL_EQUAL: lambda r, s: r == s,
    GL_NOTEQUAL: lambda r, s: r != s, GL_ALWAYS: lambda r, s: True,
}
FUNC_NAMES = {GL_NEVER: "NEVER", GL_LESS: "LESS", GL_LEQUAL: "LEQUAL", GL_GREATER: "GREATER",
              GL_GEQUAL: "GEQUAL", GL_EQUAL: "EQUAL", GL_NOTEQUAL: "NOTEQUAL", GL_ALWAYS: "ALWAYS"}
#: stored stencil value of each of the probes' columns of regions
STORED = (0, 1, 0x5A, 0x7F, 0xA5, 0xFE, 0xFF)


def _stencil_regions() -> None:
    """Each column k of 2 pixels gets stencil STORED[k] (a scissored glClear each)."""
    glEnable(GL_SCISSOR_TEST)
    for k, value in enumerate(STORED):
        glScissor(2 * k, 0, 2, SIZE)
        glClearStencil(value)
        glClear(GL_STENCIL_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)


def _columns(values: np.ndarray) -> list[int]:
    """The value of each region column (checking the two pixels of a column agree)."""
    out = []
    for k in range(len(STORED)):
        block = values[:, 2 * k : 2 * k + 2]
        assert (block == block[0, 0]).all(), block
        out.append(int(block[0, 0]))
    return out


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("func", list(FUNCS), ids=FUNC_NAMES.get)
@pytest.mark.parametrize("ref, mask", [(0x5A, 0xFF), (0x7F, 0x0F), (300, 0xFF), (-3, 0xF0)])
def test_stencil_test_each_function(pool, backend, func, ref, mask):
    def scene():
        _ortho()
        glClearColor(0.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        _stencil_regions()
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(func, ref, mask)
        glColor3f(1.0, 1.0, 1.0)
        _quad()

    image = _pixels(pool, backend, scene)[:, :, 0]
    clamped = min(max(ref, 0), 255)  # GL clamps ref to [0, 2^8 - 1]
    expected = [255 if FUNCS[func](clamped & mask, s & mask) else 0 for s in STORED]
    assert _columns(image) == expected


def _op(op: int, s: int, ref: int) -> int:
    """GL 2.1 table 4.1, by hand, before the writemask."""
    return {
        GL_KEEP: s, GL_ZERO: 0, GL_REPLACE: ref, GL_INCR: min(s + 1, 255), GL_DECR: max(s - 1, 0),
        GL_INVERT: ~s & 0xFF, GL_INCR_WRAP: (s + 1) % 256, GL_DECR_WRAP: (s - 1) % 256,
    }[op]


OPS = {GL_KEEP: "KEEP", GL_ZERO: "ZERO", GL_REPLACE: "REPLACE", GL_INCR: "INCR", GL_DECR: "DECR",
       GL_INVERT: "INVERT", GL_INCR_WRAP: "INCR_WRAP", GL_DECR_WRAP: "DECR_WRAP"}


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("op", list(OPS), ids=OPS.get)
@pytest.mark.parametrize("when", ["fail", "zfail", "zpass"])
@pytest.mark.parametrize("writemask", [0xFF, 0x3C])
def test_stencil_operations(pool, backend, op, when, writemask):
    """The operation applies in its case only (the other two are KEEP), through the writemask."""
    ref = 0x5A

    def scene():
        _ortho()
        glClearDepth(0.5)
        glClear(GL_DEPTH_BUFFER_BIT)
        _stencil_regions()
        glEnable(GL_STENCIL_TEST)
        glEnable(GL_DEPTH_TEST)
        glStencilFunc(GL_NEVER if when == "fail" else GL_ALWAYS, ref, 0xFF)
        glDepthFunc(GL_LESS)
        ops = {"fail": (op, GL_KEEP, GL_KEEP), "zfail": (GL_KEEP, op, GL_KEEP), "zpass": (GL_KEEP, GL_KEEP, op)}[when]
        glStencilOp(*ops)
        glStencilMask(writemask)
        # depth 0.5 stored; the quad at window depth 0.75 fails the depth test, at 0.25 passes
        _quad(z=-0.5 if when == "zfail" else 0.5)

    got = _columns(_stencil(pool, backend, scene))
    expected = [(s & ~writemask) | (_op(op, s, ref) & writemask) for s in STORED]
    assert got == expected


@pytest.mark.parametrize("backend", BACKENDS)
def test_stencil_separate_front_and_back(pool, backend):
    """glStencilOpSeparate: the front-facing quad (left) increments, the back-facing one
    (right, clockwise) inverts while its own test (EQUAL 0x10) passes."""

    def scene():
        _ortho()
        glClearStencil(0x10)
        glClear(GL_STENCIL_BUFFER_BIT)
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(GL_ALWAYS, 0, 0xFF)
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR)
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_INVERT)
        glStencilFuncSeparate(GL_BACK, GL_EQUAL, 0x10, 0xFF)
        _quad(-1.0, -1.0, 0.0, 1.0, ccw=True)
        _quad(0.0, -1.0, 1.0, 1.0, ccw=False)
        _quad(-1.0, -1.0, 0.0, 1.0, ccw=True)  # front again: 0x12
        _quad(0.0, -1.0, 1.0, 1.0, ccw=False)  # back: stencil 0xEF != 0x10 fails, KEEP

    s = _stencil(pool, backend, scene)
    assert (s[:, : SIZE // 2] == 0x12).all()
    assert (s[:, SIZE // 2 :] == 0xEF).all()


@pytest.mark.parametrize("backend", BACKENDS)
def test_stencil_clear_honours_the_writemask_and_scissor(pool, backend):
    def scene():
        glClearStencil(0xFF)
        glClear(GL_STENCIL_BUFFER_BIT)
        glStencilMask(0x0F)
        glClearStencil(0x30)
        glEnable(GL_SCISSOR_TEST)
        glScissor(0, 0, 4, SIZE)
        glClear(GL_STENCIL_BUFFER_BIT)

    s = _stencil(pool, backend, scene)
    assert (s[:, :4] == 0xF0).all() and (s[:, 4:] == 0xFF).all()


@pytest.mark.parametrize("backend", BACKENDS)
def test_stencil_mask_decal(pool, backend):
    """The classic mask: a disc written to the stencil buffer with colour writes off, then
    a full-screen quad drawn where stencil == 1: it appears exactly inside the disc's pixels."""

    def disc():
        glBegin(GL_TRIANGLE_FAN)
        glVertex2f(0.0, 0.0)
        for k in range(33):
            a = 2 * np.pi * k / 32
            glVertex2f(0.6 * np.cos(a), 0.6 * np.sin(a))
        glEnd()

    def scene():
        _ortho()
        glClearColor(0.0, 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(GL_ALWAYS, 1, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        disc()
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        glStencilFunc(GL_EQUAL, 1, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glColor3f(0.0, 1.0, 0.0)
        _quad()

    ctx = draw(pool.get(backend, 32), scene)
    image, stencil = ctx.image(), np.flipud(ctx.read_stencil())
    assert 0.2 < (stencil == 1).mean() < 0.4
    np.testing.assert_array_equal(image[..., 1] == 255, stencil == 1)


# -- logic op --------------------------------------------------------------------------------

SRC = (0xFF, 0xF0, 0x0F, 0x01)
DST = (0x0F, 0x33, 0x55, 0x77)
LOGIC = {
    GL_CLEAR: lambda s, d: 0, GL_AND: lambda s, d: s & d, GL_AND_REVERSE: lambda s, d: s & ~d,
    GL_COPY: lambda s, d: s, GL_AND_INVERTED: lambda s, d: ~s & d, GL_NOOP: lambda s, d: d,
    GL_XOR: lambda s, d: s ^ d, GL_OR: lambda s, d: s | d, GL_NOR: lambda s, d: ~(s | d),
    GL_EQUIV: lambda s, d: ~(s ^ d), GL_INVERT: lambda s, d: ~d, GL_OR_REVERSE: lambda s, d: s | ~d,
    GL_COPY_INVERTED: lambda s, d: ~s, GL_OR_INVERTED: lambda s, d: ~s | d, GL_NAND: lambda s, d: ~(s & d),
    GL_SET: lambda s, d: 0xFF,
}


def _logic_scene(op: int, blend: bool = False, mask=(1, 1, 1, 1), cap: int = GL_COLOR_LOGIC_OP):
    def scene():
        _ortho()
        glClearColor(*(c / 255.0 for c in DST))
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(cap)
        glLogicOp(op)
        if blend:  # blending is off while the logic op is on
            glEnable(GL_BLEND)
            glBlendFunc(GL_ZERO, GL_ONE)
        glColorMask(*mask)
        glColor4ub(*SRC)
        _quad()

    return scene


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("op", list(LOGIC), ids=lambda op: f"{op:#x}")
def test_logic_op_each_operation(pool, backend, op):
    got = _pixels(pool, backend, _logic_scene(op, blend=op == GL_XOR))[SIZE // 2, SIZE // 2]
    assert list(got) == [LOGIC[op](s, d) & 0xFF for s, d in zip(SRC, DST)]


@pytest.mark.parametrize("backend", BACKENDS)
def test_logic_op_through_the_color_mask(pool, backend):
    got = _pixels(pool, backend, _logic_scene(GL_XOR, mask=(1, 0, 1, 0)))[SIZE // 2, SIZE // 2]
    assert list(got) == [SRC[0] ^ DST[0], DST[1], SRC[2] ^ DST[2], DST[3]]


@pytest.mark.parametrize("backend", BACKENDS)
def test_index_logic_op_does_nothing_in_rgba(pool, backend):
    """GL_INDEX_LOGIC_OP (= GL_LOGIC_OP) applies in colour-index mode only; blending goes on."""
    got = _pixels(pool, backend, _logic_scene(GL_XOR, blend=True, cap=GL_INDEX_LOGIC_OP))[SIZE // 2, SIZE // 2]
    assert list(got) == list(DST)  # blend (ZERO, ONE) keeps the destination


@pytest.mark.parametrize("backend", BACKENDS)
def test_xor_twice_restores(pool, backend):
    """An XOR rubber band drawn twice leaves the picture exactly as it was; once, it shows."""

    def scene(times: int):
        def draw_it():
            _ortho()
            glClearColor(*CLEAR)
            glClear(GL_COLOR_BUFFER_BIT)
            glColor3f(0.3, 0.9, 0.1)
            _quad(-0.5, -0.5, 0.7, 0.2)
            glEnable(GL_COLOR_LOGIC_OP)
            glLogicOp(GL_XOR)
            glColor3f(1.0, 1.0, 1.0)
            for _ in range(times):
                glBegin(GL_LINE_LOOP)
                for x, y in ((-0.8, -0.7), (0.6, -0.7), (0.6, 0.8), (-0.8, 0.8)):
                    glVertex2f(x, y)
                glEnd()

        return draw_it

    none, once, twice = (_pixels(pool, backend, scene(k)) for k in (0, 1, 2))
    np.testing.assert_array_equal(twice, none)
    assert (once != none).any(axis=2).sum() > 2 * SIZE


# -- images: GPU vs Mesa and the CPU reference -------------------------------------------------

IMAGE_SIZE = 64
#: capabilities the image scenes leave off (the guard test draws them without)
WITHOUT: set[int] = set()


def _on(cap: int) -> None:
    if cap not in WITHOUT:
        glEnable(cap)


def _perspective() -> None:
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.1, 0.15, 0.2, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)


def _lit(diffuse=(0.9, 0.6, 0.3, 1.0)) -> None:
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.4, 0.6, 1.0, 0.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0)


def _sphere(x=0.0, y=0.0, z=-6.0, r=1.6) -> None:
    glPushMatrix()
    glTranslatef(x, y, z)
    quad = gluNewQuadric()
    gluSphere(quad, r, 32, 20)
    gluDeleteQuadric(quad)
    glPopMatrix()


def stencil_window_lit_sphere():
    """A ring written to the stencil buffer; a lit sphere through it, a teapot outside it."""
    _perspective()
    _on(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    glBegin(GL_QUAD_STRIP)
    for k in range(41):
        a = 2 * np.pi * k / 40
        for r in (0.4, 1.0):
            glVertex3f(r * np.cos(a), r * np.sin(a) * 0.8, -3.0)
    glEnd()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDepthMask(GL_TRUE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    _lit()
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    _sphere()
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF)
    _lit((0.3, 0.6, 0.9, 1.0))
    glPushMatrix()
    glTranslatef(0.0, 0.0, -6.0)
    glRotatef(30.0, 1.0, 1.0, 0.0)
    glutSolidTeapot(1.2)
    glPopMatrix()


def stencil_overlap_count():
    """Three translucent lit spheres (front faces) counted in the stencil buffer (INCR),
    then the pixels covered twice and three times shaded."""
    _perspective()
    _lit()
    glEnable(GL_CULL_FACE)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.9, 0.6, 0.3, 0.5))
    for x, y in ((-0.8, -0.5), (0.8, -0.5), (0.0, 0.8)):
        _sphere(x, y, -7.0, 1.3)
    glDisable(GL_LIGHTING)
    glDisable(GL_BLEND)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    for count, color in ((2, (0.9, 0.9, 0.2)), (3, (1.0, 1.0, 1.0))):
        glStencilFunc(GL_EQUAL, count, 0xFF)
        glColor3f(*color)
        glBegin(GL_QUADS)
        for x, y in ((-5, -5), (5, -5), (5, 5), (-5, 5)):
            glVertex3f(x, y, -8.0)
        glEnd()


def stencil_two_sided_volume():
    """Counting in one pass with two-sided stencil (z-pass, as shadow volumes do): a lit
    sphere, then a second sphere as a volume, its front faces that pass the depth test
    INCR_WRAP, its back faces DECR_WRAP; where the first sphere's surface lies inside the
    volume the count is 1, and that is shaded red."""
    _perspective()
    _lit()
    _sphere()
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP)
    glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    _sphere(0.9, 0.6, -4.6, 1.1)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(0.9, 0.1, 0.1, 0.6)
    glBegin(GL_QUADS)
    for x, y in ((-5, -5), (5, -5), (5, 5), (-5, 5)):
        glVertex3f(x, y, -4.0)
    glEnd()


def scissored_teapot_and_clear():
    _perspective()
    _lit()
    _on(GL_SCISSOR_TEST)
    glScissor(8, 12, 40, 30)
    glClearColor(0.3, 0.3, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -6.0)
    glRotatef(20.0, 1.0, 0.0, 0.0)
    glutSolidTeapot(1.5)
    glPopMatrix()


def anaglyph_spheres():
    """Two eyes: red-only and cyan-only, the depth buffer cleared between them."""
    _perspective()
    _lit((1.0, 1.0, 1.0, 1.0))
    for shift, mask in ((-0.25, (1, 0, 0, 1)), (0.25, (0, 1, 1, 1))):
        glClear(GL_DEPTH_BUFFER_BIT)
        glColorMask(*mask)
        glLoadIdentity()
        glTranslatef(shift, 0.0, 0.0)
        _sphere(-0.6, 0.0, -6.5, 1.0)
        _sphere(0.7, 0.3, -8.0, 1.2)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)


def xor_over_lit_sphere():
    _perspective()
    _lit()
    _sphere()
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    _on(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    glColor3f(1.0, 1.0, 1.0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, IMAGE_SIZE, 0, IMAGE_SIZE, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glBegin(GL_QUADS)
    for x, y in ((10.0, 12.0), (50.0, 12.0), (50.0, 40.0), (10.0, 40.0)):
        glVertex2f(x, y)
    glEnd()
    glLogicOp(GL_INVERT)
    glBegin(GL_LINE_LOOP)
    for x, y in ((20.5, 5.5), (58.5, 20.5), (30.5, 60.5)):
        glVertex2f(x, y)
    glEnd()


IMAGE_SCENES = {f.__name__: f for f in (
    stencil_window_lit_sphere, stencil_overlap_count, stencil_two_sided_volume, scissored_teapot_and_clear,
    anaglyph_spheres, xor_over_lit_sphere)}


@pytest.fixture(scope="module")
def drawn(pool):
    cache: dict = {}

    def get(backend: str, name: str) -> np.ndarray:
        if (backend, name) not in cache:
            ctx = draw(pool.get(backend, IMAGE_SIZE), IMAGE_SCENES[name])
            assert glGetError() == GL_NO_ERROR
            cache[backend, name] = ctx.image()
        return cache[backend, name]

    return get


def _covered(image: np.ndarray) -> np.ndarray:
    return (image != rgba8((0.1, 0.15, 0.2, 0.0))).any(axis=2)


@pytest.mark.parametrize("name", list(IMAGE_SCENES))
def test_gpu_matches_mesa(drawn, image_compare, name):
    expected, actual = drawn("legacy", name), drawn("egl", name)
    assert _covered(expected).mean() > 0.1, "the scene draws little"
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 8, "the scene is flat"
    image_compare(expected, actual, name="mesa", **MESA_TOL)


@pytest.mark.parametrize("name", list(IMAGE_SCENES))
def test_gpu_matches_cpu_reference(drawn, image_compare, name):
    expected, actual = drawn("cpu", name), drawn("egl", name)
    cov_e, cov_a = _covered(expected), _covered(actual)
    report = image_compare(expected, actual, name="cpu", mask_edges=True, coverage=(cov_e, cov_a),
                           mask=~(cov_e & cov_a), **CPU_TOL)
    assert report.compared > 0.5 * cov_e.sum(), f"only {report.compared} of {cov_e.sum()} covered pixels compared"


def test_scenes_depend_on_the_operations(drawn, pool):
    """Guard: without the stencil test, the scissor test or the logic op each scene
    draws a clearly different picture."""
    for name, cap in (("stencil_window_lit_sphere", GL_STENCIL_TEST), ("scissored_teapot_and_clear", GL_SCISSOR_TEST),
                      ("xor_over_lit_sphere", GL_COLOR_LOGIC_OP)):
        WITHOUT.add(cap)
        try:
            bare = draw(pool.get("egl", IMAGE_SIZE), IMAGE_SCENES[name]).image().astype(int)
        finally:
            WITHOUT.discard(cap)
        assert np.abs(drawn("egl", name).astype(int) - bare).max() > 60, name


# -- GL state, errors, attribute groups, display lists ------------------------------------------

@pytest.fixture
def gl(pool):
    ctx = pool.get("cpu", 8)
    ctx.make_current()
    ctx.reset_state()
    yield ctx
    ctx.reset_state()


def _stencil_state(back: bool = False) -> tuple:
    names = defaults.STENCIL_BACK if back else defaults.STENCIL_FRONT
    return tuple(glGetIntegerv(n) for n in names)


def _state() -> tuple:
    return (tuple(glGetBooleanv(GL_COLOR_WRITEMASK)), tuple(glGetIntegerv(GL_SCISSOR_BOX)), _stencil_state(),
            _stencil_state(True), glGetIntegerv(GL_STENCIL_CLEAR_VALUE), glGetIntegerv(GL_LOGIC_OP_MODE),
            glIsEnabled(GL_SCISSOR_TEST), glIsEnabled(GL_STENCIL_TEST), glIsEnabled(GL_COLOR_LOGIC_OP),
            glIsEnabled(GL_INDEX_LOGIC_OP))


def test_defaults(gl):
    """GL 2.1 tables 6.19-6.21 (the masks "all 1's": Mesa reads 255 with 8 stencil bits)."""
    front = (GL_ALWAYS, 0, 255, GL_KEEP, GL_KEEP, GL_KEEP, 255)
    assert _state() == ((True,) * 4, (0, 0, 8, 8), front, front, 0, GL_COPY, False, False, False, False)
    assert glGetIntegerv(GL_STENCIL_BITS) == 8
    state = gl.tracker.render_state()
    assert state.color_mask == (True,) * 4 and not state.scissor_test and not state.stencil_test
    assert state.logic_op is None and state.scissor_box == (0, 0, 8, 8)
    for cap in (GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_COLOR_LOGIC_OP):
        assert cap not in defaults.INERT_CAPABILITIES
    assert GL_INDEX_LOGIC_OP in defaults.INERT_CAPABILITIES


def test_setters_and_queries(gl):
    glColorMask(1, 0, 2, 0)
    glScissor(-3, -4, 100, 200)
    glStencilFunc(GL_LESS, 300, 0x1FF)
    glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT)
    glStencilMask(0x1234)
    glClearStencil(-1)
    glLogicOp(GL_XOR)
    for cap in (GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_COLOR_LOGIC_OP):
        glEnable(cap)
    assert glGetError() == GL_NO_ERROR
    # Mesa 22.3.6 reads the same (measured): ref clamped to the 8 stencil bits, masks as given
    front = (GL_LESS, 255, 0x1FF, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT, 0x1234)
    assert _state() == ((True, False, True, False), (-3, -4, 100, 200), front, front, -1, GL_XOR,
                        True, True, True, False)
    glStencilFuncSeparate(GL_BACK, GL_GEQUAL, -5, 0xF)
    glStencilOpSeparate(GL_FRONT, GL_ZERO, GL_REPLACE, GL_KEEP)
    glStencilMaskSeparate(GL_BACK, 0xFFFFFFFF)
    assert _stencil_state() == (GL_LESS, 255, 0x1FF, GL_ZERO, GL_REPLACE, GL_KEEP, 0x1234)
    assert _stencil_state(True) == (GL_GEQUAL, 0, 0xF, GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT, -1)
    state = gl.tracker.render_state()
    assert state.stencil_front.ref == 255 and state.stencil_back.func == GL_GEQUAL and state.logic_op == GL_XOR
    assert not state.blend  # blending is off while the logic op is on


@pytest.mark.parametrize("call, error", [
    (lambda: glScissor(0, 0, -1, 4), GL_INVALID_VALUE),
    (lambda: glScissor(0, 0, 4, -1), GL_INVALID_VALUE),
    (lambda: glStencilFunc(GL_KEEP, 0, 0xFF), GL_INVALID_ENUM),
    (lambda: glStencilFuncSeparate(GL_LEFT, GL_LESS, 0, 0xFF), GL_INVALID_ENUM),
    (lambda: glStencilOp(GL_ALWAYS, GL_KEEP, GL_KEEP), GL_INVALID_ENUM),
    (lambda: glStencilOp(GL_KEEP, GL_KEEP, GL_XOR), GL_INVALID_ENUM),
    (lambda: glStencilOpSeparate(GL_FRONT_LEFT, GL_KEEP, GL_KEEP, GL_KEEP), GL_INVALID_ENUM),
    (lambda: glStencilMaskSeparate(GL_NONE, 0), GL_INVALID_ENUM),
    (lambda: glLogicOp(GL_ALWAYS), GL_INVALID_ENUM),
    (lambda: glLogicOp(GL_SET + 1), GL_INVALID_ENUM),
], ids=["scissor-w", "scissor-h", "func", "func-face", "op-fail", "op-zpass", "op-face", "mask-face",
        "logic", "logic-past-set"])
def test_errors_change_nothing(gl, call, error):
    before = _state()
    call()
    assert glGetError() == error
    assert glGetError() == GL_NO_ERROR
    assert _state() == before


@pytest.mark.parametrize("call", [
    lambda: glColorMask(0, 0, 0, 0), lambda: glScissor(1, 1, 1, 1), lambda: glStencilFunc(GL_LESS, 1, 1),
    lambda: glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO), lambda: glStencilMask(0), lambda: glClearStencil(3),
    lambda: glLogicOp(GL_XOR),
], ids=["glColorMask", "glScissor", "glStencilFunc", "glStencilOp", "glStencilMask", "glClearStencil", "glLogicOp"])
def test_between_begin_end_is_invalid_operation(gl, call):
    before = _state()
    glBegin(GL_TRIANGLES)
    call()
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert _state() == before


def test_push_pop_attrib_groups(gl):
    base = _state()
    glPushAttrib(GL_COLOR_BUFFER_BIT)
    glColorMask(0, 0, 0, 0)
    glLogicOp(GL_NAND)
    glEnable(GL_COLOR_LOGIC_OP)
    glEnable(GL_INDEX_LOGIC_OP)
    glScissor(1, 2, 3, 4)  # the scissor group's
    glPopAttrib()
    after = _state()
    assert after[0] == base[0] and after[5] == base[5] and after[8:] == base[8:]
    assert after[1] == (1, 2, 3, 4)
    glPushAttrib(GL_SCISSOR_BIT)
    glScissor(5, 6, 7, 8)
    glEnable(GL_SCISSOR_TEST)
    glPopAttrib()
    assert glGetIntegerv(GL_SCISSOR_BOX).tolist() == [1, 2, 3, 4] and not glIsEnabled(GL_SCISSOR_TEST)
    glScissor(0, 0, 8, 8)
    glPushAttrib(GL_STENCIL_BUFFER_BIT)
    glStencilFuncSeparate(GL_BACK, GL_NEVER, 9, 9)
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO)
    glStencilMask(1)
    glClearStencil(7)
    glEnable(GL_STENCIL_TEST)
    glColorMask(0, 1, 0, 1)  # not the stencil group's
    glPopAttrib()
    after = _state()
    assert after[2:5] == base[2:5] and not after[7] and after[0] == (False, True, False, True)
    glPushAttrib(GL_ENABLE_BIT)
    for cap in (GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP):
        glEnable(cap)
    glPopAttrib()
    assert _state()[6:] == (False, False, False, False)
    assert glGetError() == GL_NO_ERROR


def test_display_lists_record_the_commands(gl):
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glColorMask(0, 1, 0, 1)
    glScissor(1, 1, 2, 2)
    glStencilFunc(GL_EQUAL, 3, 0x7)
    glStencilOp(GL_REPLACE, GL_INCR, GL_DECR)
    glStencilMask(0x3)
    glClearStencil(5)
    glLogicOp(GL_OR)
    glEndList()
    before = _state()
    assert before[0] == (True,) * 4  # compiled, not run
    glCallList(name)
    after = _state()
    assert after[0] == (False, True, False, True) and after[1] == (1, 1, 2, 2)
    assert after[2] == (GL_EQUAL, 3, 0x7, GL_REPLACE, GL_INCR, GL_DECR, 0x3) and after[4:6] == (5, GL_OR)
    assert glGetError() == GL_NO_ERROR
