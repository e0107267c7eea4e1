"""GLU beyond quadrics, against the system libGLU 9.0 (called through ctypes) and Mesa:
gluErrorString, gluGetString, gluCheckExtension, gluProject/gluUnProject/gluUnProject4,
gluScaleImage (every type, bit for bit), gluBuild1D/2DMipmapLevels (the levels Mesa holds
after libGLU built them, read back with glGetTexImage on both sides)."""

from __future__ import annotations

import ctypes
import ctypes.util

import numpy as np
import pytest

import glfixed
from glfixed.contexts.compat import create_compat_context  # before OpenGL.GL
from glfixed.constants import *  # noqa: F403
import glfixed.glu as glu

pytestmark = pytest.mark.needs("glu")


@pytest.fixture(scope="module")
def libglu():
    lib = ctypes.CDLL(ctypes.util.find_library("GLU"))
    lib.gluErrorString.restype = ctypes.c_char_p
    lib.gluGetString.restype = ctypes.c_char_p
    lib.gluCheckExtension.restype = ctypes.c_ubyte
    lib.gluCheckExtension.argtypes = (ctypes.c_char_p, ctypes.c_char_p)
    double = ctypes.c_double
    mat = ctypes.POINTER(ctypes.c_double)
    vp = ctypes.POINTER(ctypes.c_int)
    pd = ctypes.POINTER(ctypes.c_double)
    lib.gluProject.argtypes = (double, double, double, mat, mat, vp, pd, pd, pd)
    lib.gluUnProject.argtypes = (double, double, double, mat, mat, vp, pd, pd, pd)
    lib.gluUnProject4.argtypes = (double, double, double, double, mat, mat, vp, double, double, pd, pd, pd, pd)
    return lib


@pytest.fixture
def ctx():
    context = glfixed.create_context(8, 8, backend="cpu")
    yield context
    context.release()


CODES = ([0, 0x0500, 0x0501, 0x0502, 0x0503, 0x0504, 0x0505, 0x0506, 0x8031, 0x0507, 12345]
         + list(range(100900, 100906)) + list(range(100250, 100290)) + list(range(100150, 100160)))


def test_error_strings_are_libglus(libglu):
    for code in CODES:
        assert glu.gluErrorString(code) == libglu.gluErrorString(code), code
    assert glu.gluErrorString(GL_INVALID_ENUM) == b"invalid enumerant"


def test_get_string_and_check_extension(libglu):
    assert glu.gluGetString(glu.GLU_VERSION) == libglu.gluGetString(glu.GLU_VERSION) == b"1.3"
    # libGLU 9.0 lists its NURBS and tessellator extensions; glfixed has neither yet (issue 14)
    assert glu.gluGetString(glu.GLU_EXTENSIONS) == b""
    assert glu.gluGetString(12345) is None and libglu.gluGetString(12345) is None
    cases = [(b"GLU_EXT_object_space_tess", b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "),
             (b"GLU_EXT", b"GLU_EXT_nurbs_tessellator"), (b"a", b"a"), (b"a", b""), (b"b", b"a b c"),
             (b"", b"a b"), (b"ab", b"a b"), (b"a b", b"a b")]
    for name, string in cases:
        assert glu.gluCheckExtension(name, string) == bool(libglu.gluCheckExtension(name, string)), (name, string)
    assert glu.gluCheckExtension("b", "a b c")


def _matrices():
    rng = np.random.default_rng(3)
    model = np.eye(4)
    model[:3, :3] = rng.normal(size=(3, 3))
    model[:3, 3] = rng.normal(size=3)
    proj = glu.perspective_matrix(50.0, 1.3, 0.5, 30.0)
    return model, proj, np.array([3, -2, 640, 480], np.int32)


def _as_c(m: np.ndarray):
    flat = np.ascontiguousarray(np.asarray(m, np.float64).T.reshape(-1))  # GL's column-major memory
    return flat, flat.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def test_project_and_unproject_are_libglus(libglu, ctx):
    model, proj, view = _matrices()
    (m, mp), (p, pp) = _as_c(model), _as_c(proj)
    vp = view.ctypes.data_as(ctypes.POINTER(ctypes.c_int))
    out = [ctypes.c_double() for _ in range(4)]
    rng = np.random.default_rng(5)
    for point in rng.normal(size=(20, 3)) + (0.0, 0.0, -6.0):
        assert libglu.gluProject(*point, mp, pp, vp, *(ctypes.byref(o) for o in out[:3])) == GL_TRUE
        ours = glu.gluProject(*point, model=m.reshape(4, 4), proj=p.reshape(4, 4), view=view)
        np.testing.assert_allclose(ours, [o.value for o in out[:3]], rtol=1e-12, atol=1e-9)
        assert libglu.gluUnProject(*ours, mp, pp, vp, *(ctypes.byref(o) for o in out[:3])) == GL_TRUE
        back = glu.gluUnProject(*ours, model=m, proj=p, view=view)
        np.testing.assert_allclose(back, [o.value for o in out[:3]], rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(back, point, atol=1e-8)  # and it is the point we started from
        win = (ours[0], ours[1], 0.3, 0.7)
        assert libglu.gluUnProject4(*win, mp, pp, vp, 0.1, 0.9, *(ctypes.byref(o) for o in out)) == GL_TRUE
        np.testing.assert_allclose(glu.gluUnProject4(*win, model=m, proj=p, view=view, near=0.1, far=0.9),
                                   [o.value for o in out], rtol=1e-9, atol=1e-9)


def test_project_defaults_to_the_current_matrices(ctx):
    from glfixed.gl import GL_MODELVIEW, GL_PROJECTION, glLoadIdentity, glMatrixMode, glTranslatef, glViewport

    glViewport(10, 20, 200, 100)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glu.gluOrtho2D(0.0, 4.0, 0.0, 2.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(1.0, 0.0, 0.0)
    # x: (1 + 1) / 4 of 200 + 10; y: 1 / 2 of 100 + 20; z: 0 -> 0.5
    np.testing.assert_allclose(glu.gluProject(1.0, 1.0, 0.0), (110.0, 70.0, 0.5))
    np.testing.assert_allclose(glu.gluUnProject(110.0, 70.0, 0.5), (1.0, 1.0, 0.0), atol=1e-12)


def test_projection_failures_raise_like_pyopengl(ctx):
    singular = np.zeros((4, 4))
    with pytest.raises(ValueError):
        glu.gluUnProject(1.0, 1.0, 0.5, model=singular, proj=np.eye(4), view=(0, 0, 8, 8))
    w_zero = np.eye(4)
    w_zero[3, 3] = 0.0
    with pytest.raises(ValueError):
        glu.gluProject(0.0, 0.0, 0.0, model=np.eye(4), proj=w_zero, view=(0, 0, 8, 8))


# -- gluScaleImage ----------------------------------------------------------------------------------

TYPES = {GL_UNSIGNED_BYTE: np.uint8, GL_BYTE: np.int8, GL_UNSIGNED_SHORT: np.uint16, GL_SHORT: np.int16,
         GL_UNSIGNED_INT: np.uint32, GL_INT: np.int32, GL_FLOAT: np.float32}
SIZES = [(5, 3, 8, 4), (4, 4, 2, 2), (7, 5, 3, 9), (3, 3, 10, 7), (16, 16, 5, 5), (6, 2, 6, 2), (1, 1, 3, 3)]


@pytest.fixture(scope="module")
def mesa_current():
    """A compatibility context made current: libGLU reads the pixel-store state from it."""
    context = create_compat_context(4, 4)
    yield context
    context.release()


def _data(rng, shape, dtype) -> np.ndarray:
    if dtype == np.float32:
        return rng.random(shape).astype(np.float32)
    info = np.iinfo(dtype)
    return rng.integers(info.min, info.max, shape, endpoint=True).astype(dtype)


@pytest.mark.parametrize("sizes", SIZES, ids=["x".join(map(str, s)) for s in SIZES])
def test_scale_image_is_libglus_bit_for_bit(libglu, mesa_current, ctx, sizes):
    from glfixed.gl import glPixelStorei

    rng = np.random.default_rng(sum(sizes))
    w_in, h_in, w_out, h_out = sizes
    for type_in, dtype_in in TYPES.items():
        for type_out, dtype_out in TYPES.items():
            for fmt, n in ((GL_RGB, 3), (GL_LUMINANCE_ALPHA, 2)):
                data = _data(rng, (h_in, w_in, n), dtype_in)
                row = -(-w_out * n * np.dtype(dtype_out).itemsize // 4) * 4
                out = ctypes.create_string_buffer(row * h_out)
                with mesa_current.current():
                    GL = mesa_current.GL  # noqa: N806
                    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
                    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
                    code = libglu.gluScaleImage(fmt, w_in, h_in, type_in, data.tobytes(), w_out, h_out, type_out, out)
                ctx.make_current()
                glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
                glPixelStorei(GL_PACK_ALIGNMENT, 4)
                into = bytearray(len(out.raw))
                assert glu.gluScaleImage(fmt, w_in, h_in, type_in, data, w_out, h_out, type_out, into) == code == 0
                assert bytes(into) == out.raw, (type_in, type_out, fmt)
                assert glu.gluScaleImage(fmt, w_in, h_in, type_in, data, w_out, h_out, type_out, None) == out.raw


def test_scale_image_errors(ctx):
    assert glu.gluScaleImage(GL_RGB, -1, 2, GL_UNSIGNED_BYTE, b"", 2, 2, GL_UNSIGNED_BYTE, None) == glu.GLU_INVALID_VALUE
    assert glu.gluScaleImage(0x1234, 2, 2, GL_UNSIGNED_BYTE, bytes(12), 2, 2, GL_UNSIGNED_BYTE) == glu.GLU_INVALID_ENUM
    assert glu.gluScaleImage(GL_RGB, 2, 2, GL_DOUBLE, bytes(96), 2, 2, GL_UNSIGNED_BYTE) == glu.GLU_INVALID_ENUM


# -- gluBuild*MipmapLevels ---------------------------------------------------------------------------


def _levels(GL, GLU, dims: int, args) -> list[bytes]:  # noqa: N803
    """Build with ``args`` (level, base, max), then every level's image and size as GL holds it."""
    level, base, top = args
    rng = np.random.default_rng(11)
    width, height = (16, 8) if dims == 2 else (32, 1)
    texels = rng.integers(0, 256, (height, width, 3), dtype=np.uint8)
    target = GL.GL_TEXTURE_2D if dims == 2 else GL.GL_TEXTURE_1D
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glBindTexture(target, GL.glGenTextures(1))
    if dims == 2:
        code = GLU.gluBuild2DMipmapLevels(target, GL.GL_RGB, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                                          level, base, top, texels)
    else:
        code = GLU.gluBuild1DMipmapLevels(target, GL.GL_RGB, width, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                                          level, base, top, texels)
    out = [int(code)]
    for i in range(8):
        w = int(GL.glGetTexLevelParameteriv(target, i, GL.GL_TEXTURE_WIDTH))
        out.append(w)
        if w:
            out.append(bytes(GL.glGetTexImage(target, i, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)))
    return out


LEVEL_CASES = [(2, (0, 0, 4)), (2, (0, 1, 3)), (2, (2, 2, 6)), (2, (1, 3, 3)), (1, (0, 0, 5)), (1, (1, 2, 4))]


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("dims, args", LEVEL_CASES, ids=[f"{d}d-{a}" for d, a in LEVEL_CASES])
def test_mipmap_levels_are_libglus(dims, args):
    mesa = create_compat_context(4, 4)
    try:
        with mesa.current():
            from OpenGL import GL, GLU

            expected = _levels(GL, GLU, dims, args)
    finally:
        mesa.release()
    context = glfixed.create_context(4, 4, backend="cpu")
    try:
        import glfixed.gl as gl

        actual = _levels(gl, glu, dims, args)
        assert gl.glGetError() == 0
    finally:
        context.release()
    assert actual == expected


@pytest.mark.parametrize("args", [(0, -1, 2), (1, 0, 2), (0, 3, 2), (0, 0, 9)])
def test_mipmap_levels_reject_illegal_levels(ctx, args):
    from glfixed.gl import GL_TEXTURE_2D, GL_TEXTURE_WIDTH, glGetTexLevelParameteriv

    texels = bytes(16 * 8 * 3)
    assert glu.gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 16, 8, GL_RGB, GL_UNSIGNED_BYTE, *args,
                                      texels) == glu.GLU_INVALID_VALUE
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0


def test_mipmap_levels_need_powers_of_two(ctx):
    from glfixed.gl import GL_TEXTURE_2D

    assert glu.gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 12, 8, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 3,
                                      bytes(12 * 8 * 3)) == glu.GLU_INVALID_VALUE


def _plain(GL, GLU, dims: int, width: int, height: int) -> list:  # noqa: N803
    rng = np.random.default_rng(width * 31 + height)
    texels = rng.integers(0, 256, (height, width, 4), dtype=np.uint8)
    target = GL.GL_TEXTURE_2D if dims == 2 else GL.GL_TEXTURE_1D
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glBindTexture(target, GL.glGenTextures(1))
    if dims == 2:
        code = GLU.gluBuild2DMipmaps(target, GL.GL_RGBA, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, texels)
    else:
        code = GLU.gluBuild1DMipmaps(target, GL.GL_RGBA, width, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, texels)
    out = [int(code)]
    for i in range(8):
        w = int(GL.glGetTexLevelParameteriv(target, i, GL.GL_TEXTURE_WIDTH))
        out.append(w)
        if w:
            out.append(bytes(GL.glGetTexImage(target, i, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)))
    return out


#: sizes libGLU scales with one side kept (12x8 -> 16x8: its clamp of the box to the last row
#: makes that whole output row 0), enlarged (5x8, 3x2, 16x12) or reduced (40x8, 48x32), and
#: both sides scaled (20x10, 13x7, 100x75); 3x40000 exceeds GL_MAX_TEXTURE_SIZE, so libGLU halves
#: both targets (2x16384) and reduces rows 2.44 to 1, where its inner rows' edge pixels drift right
BUILD_SIZES = [(1, 32, 1), (1, 24, 1), (1, 7, 1), (2, 16, 16), (2, 20, 10), (2, 13, 7), (2, 12, 8), (2, 24, 16),
               (2, 6, 4), (2, 3, 2), (2, 12, 16), (2, 5, 8), (2, 16, 12), (2, 40, 8), (2, 48, 32), (2, 12, 1),
               (2, 1, 6), (2, 100, 75), (2, 3, 40000)]


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("dims, width, height", BUILD_SIZES)
def test_build_mipmaps_are_libglus(dims, width, height):
    """gluBuild1DMipmaps goes through libGLU's 16-bit components, gluBuild2DMipmaps through its
    per-type filters: both give Mesa's levels after libGLU built them."""
    mesa = create_compat_context(4, 4)
    try:
        with mesa.current():
            from OpenGL import GL, GLU

            expected = _plain(GL, GLU, dims, width, height)
    finally:
        mesa.release()
    context = glfixed.create_context(4, 4, backend="cpu")
    try:
        import glfixed.gl as gl

        actual = _plain(gl, glu, dims, width, height)
    finally:
        context.release()
    assert actual == expected


#: GL_RGBA32F (ARB_texture_float): Mesa keeps what libGLU loads, every type's values exactly
_RGBA32F = 0x8814
#: (w, h) built to the next powers of two: one side kept, enlarged, reduced, both, 1-wide;
#: and powers of two (halved from the client's image)
TYPED_SIZES = [(12, 8), (6, 16), (20, 10), (13, 7), (16, 12), (40, 8), (3, 1), (1, 6), (16, 8), (8, 1)]


def _typed_image(rng, shape, dtype, swap: bool) -> np.ndarray:
    if dtype != np.float32:
        return _data(rng, shape, dtype)
    if not swap:  # several magnitudes, so that single-precision sums round
        return (rng.random(shape) * rng.choice([1e-3, 1.0, 1e3], shape)).astype(np.float32)
    # bytes that are moderate positive floats in either order (libGLU reads them unswapped)
    raw = rng.integers(0, 256, (*shape, 4), dtype=np.uint8)
    raw[..., 0] = raw[..., 3] = rng.integers(0x3C, 0x44, shape)
    return raw.view(np.float32)[..., 0]


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("swap", [False, True], ids=["native", "swapped"])
@pytest.mark.parametrize("size", TYPED_SIZES, ids=["x".join(map(str, s)) for s in TYPED_SIZES])
def test_build_2d_mipmap_levels_per_type_are_libglus(size, swap):
    """Every level libGLU's 2D builder makes, for every client type and 2 or 4 components,
    read back from Mesa in the client type, against glfixed's (before the 8-bit texture
    store, where most differences vanish).  Mesa reads -128 (-32768) back as -127 (-32767),
    and returns GL_INT/GL_UNSIGNED_INT values through floats: those levels are compared
    after the same rounding."""
    from glfixed.glu.mipmaps import _nearest_power, libglu_levels

    w, h = size
    mesa = create_compat_context(4, 4)
    try:
        with mesa.current():
            from OpenGL import GL, GLU

            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            for type_, dtype in TYPES.items():
                for fmt, n in ((GL.GL_RGBA, 4), (GL.GL_LUMINANCE_ALPHA, 2)):
                    rng = np.random.default_rng([w, h, type_, n, swap])
                    image = _typed_image(rng, (h, w, n), dtype, swap)
                    GL.glPixelStorei(GL.GL_UNPACK_SWAP_BYTES, int(swap))
                    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
                    client = image.byteswap() if swap else image
                    # a row more: where libGLU reads one pixel past the image (with weight 0)
                    client = np.concatenate([client, np.ones_like(client[:1])])
                    assert GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, _RGBA32F, w, h, fmt, type_, client) == 0
                    GL.glPixelStorei(GL.GL_UNPACK_SWAP_BYTES, 0)
                    ours = libglu_levels(image, _nearest_power(w), _nearest_power(h), swap)
                    for level, expected in enumerate(ours):
                        raw = GL.glGetTexImage(GL.GL_TEXTURE_2D, level, fmt, type_)
                        mesa_level = np.frombuffer(bytes(raw), dtype).reshape(expected.shape)
                        if dtype in (np.int8, np.int16):
                            expected = np.maximum(expected, -np.iinfo(dtype).max)
                        elif dtype in (np.int32, np.uint32) and not np.array_equal(
                                expected.astype(np.float32).astype(dtype), expected):
                            # Mesa's float store keeps 24 bits of these values
                            assert np.allclose(mesa_level.astype(np.float64), expected.astype(np.float64),
                                               rtol=2**-23, atol=1.0), (dtype, fmt, level)
                            continue
                        assert np.array_equal(mesa_level, expected), (dtype, fmt, level)
    finally:
        mesa.release()
