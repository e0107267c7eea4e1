"""Pixel transfers against Mesa through PyOpenGL: glGetTexImage in every format and type,
glReadPixels in every component type, glCopyTexImage/glCopyTexSubImage (read back with
glGetTexImage on both sides), PyOpenGL's typed forms, GL_PACK/UNPACK_SWAP_BYTES.

Mesa runs the calls itself (OpenGL.GL on a compatibility context), so the tracker's
conversions are checked, not only a backend's.
"""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.contexts.compat import create_compat_context  # before OpenGL.GL

pytestmark = pytest.mark.needs("legacy")

SIZE = 16
rng = np.random.default_rng(9)
TEXELS = rng.integers(0, 256, (4, 8, 4), dtype=np.uint8)  # 8 wide, 4 high


def _mesa(sequence):
    ctx = create_compat_context(SIZE, SIZE)
    try:
        with ctx.current():
            from OpenGL import GL

            GL.glViewport(0, 0, SIZE, SIZE)
            return sequence(GL)
    finally:
        ctx.release()


def _ours(sequence, backend: str = "cpu"):
    import glfixed.gl as gl

    ctx = glfixed.create_context(SIZE, SIZE, backend=backend)
    try:
        result = sequence(gl)
        assert gl.glGetError() == gl.GL_NO_ERROR
        return result
    finally:
        ctx.release()


def _as_array(data, dtype) -> np.ndarray:
    """Bytes or an array (either library's shape) as a flat array of ``dtype``."""
    if isinstance(data, (bytes, bytearray)):
        return np.frombuffer(bytes(data), dtype)
    return np.ascontiguousarray(data).reshape(-1).view(dtype) if np.asarray(data).dtype == dtype else \
        np.asarray(data).astype(dtype).reshape(-1)


def _texture(gl, internal, data=TEXELS, fmt=None, pixel_type=None) -> None:
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, data.shape[1], data.shape[0], 0, fmt or gl.GL_RGBA,
                    pixel_type or gl.GL_UNSIGNED_BYTE, data)


FORMATS = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA", "GL_LUMINANCE",
           "GL_LUMINANCE_ALPHA")
TYPES = {"GL_UNSIGNED_BYTE": np.uint8, "GL_BYTE": np.int8, "GL_UNSIGNED_SHORT": np.uint16, "GL_SHORT": np.int16,
         "GL_UNSIGNED_INT": np.uint32, "GL_INT": np.int32, "GL_FLOAT": np.float32}
INTERNALS = ("GL_RGBA", "GL_RGB", "GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY")


def _get_tex_image(internal: str, fmt: str, type_: str):
    def sequence(gl):
        _texture(gl, getattr(gl, internal))
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        return _as_array(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, getattr(gl, fmt), getattr(gl, type_)), TYPES[type_])

    return sequence


@pytest.mark.parametrize("internal", INTERNALS)
@pytest.mark.parametrize("fmt", FORMATS)
def test_get_tex_image_formats(internal, fmt):
    expected = _mesa(_get_tex_image(internal, fmt, "GL_UNSIGNED_BYTE"))
    np.testing.assert_array_equal(_ours(_get_tex_image(internal, fmt, "GL_UNSIGNED_BYTE")), expected)


@pytest.mark.parametrize("type_", list(TYPES))
@pytest.mark.parametrize("fmt", ("GL_RGBA", "GL_LUMINANCE_ALPHA"))
def test_get_tex_image_types(fmt, type_):
    expected = _mesa(_get_tex_image("GL_RGBA", fmt, type_))
    actual = _ours(_get_tex_image("GL_RGBA", fmt, type_))
    if TYPES[type_] == np.float32:
        np.testing.assert_allclose(actual, expected, atol=1e-7)
    elif np.dtype(TYPES[type_]).itemsize == 4 and fmt != "GL_RGBA":
        # Mesa's luminance path converts through a float32 value: 32-bit results agree to
        # float precision (glfixed gives the exact k x 16843009 its RGBA path gives too)
        np.testing.assert_allclose(actual.astype(np.float64), expected.astype(np.float64), rtol=2**-23)
    else:
        np.testing.assert_array_equal(actual, expected)


def test_get_tex_image_of_a_missing_level_and_errors():
    import glfixed.gl as gl

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        _texture(gl, gl.GL_RGBA)
        assert gl.glGetTexImage(gl.GL_TEXTURE_2D, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == b""
        assert gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == b""  # no image yet
        assert gl.glGetError() == gl.GL_NO_ERROR
        for args, error in (((gl.GL_TEXTURE_CUBE_MAP, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), gl.GL_INVALID_ENUM),
                            ((gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), gl.GL_INVALID_ENUM),
                            ((gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_BYTE), gl.GL_INVALID_ENUM),
                            ((gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_DOUBLE), gl.GL_INVALID_ENUM),
                            ((gl.GL_TEXTURE_2D, -1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), gl.GL_INVALID_VALUE)):
            assert gl.glGetTexImage(*args) is None
            assert gl.glGetError() == error
    finally:
        ctx.release()


# -- glReadPixels types ------------------------------------------------------------------------------


def _scene(gl) -> None:
    gl.glClearColor(0.1, 0.6, 0.3, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.0, 0.5, 1.0)
    gl.glVertex2f(-1.0, -1.0)
    gl.glColor4f(0.0, 1.0, 0.25, 0.5)
    gl.glVertex2f(1.0, -1.0)
    gl.glColor4f(0.3, 0.2, 1.0, 0.0)
    gl.glVertex2f(-1.0, 1.0)
    gl.glEnd()


def _read(fmt: str, type_: str, typed: str | None = None):
    def sequence(gl):
        _scene(gl)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        if typed:
            data = getattr(gl, f"glReadPixels{typed}")(0, 0, SIZE, SIZE, getattr(gl, fmt))
        else:
            data = gl.glReadPixels(0, 0, SIZE, SIZE, getattr(gl, fmt), getattr(gl, type_))
        return _as_array(data, TYPES[type_])

    return sequence


@pytest.mark.parametrize("type_", list(TYPES))
@pytest.mark.parametrize("fmt", ("GL_RGBA", "GL_BGR", "GL_ALPHA"))
def test_read_pixels_types(fmt, type_):
    expected = _mesa(_read(fmt, type_))
    actual = _ours(_read(fmt, type_), backend="egl")
    if TYPES[type_] == np.float32:
        np.testing.assert_allclose(actual, expected, atol=1e-7)
    else:
        np.testing.assert_array_equal(actual, expected)


@pytest.mark.parametrize("suffix, type_", [("ub", "GL_UNSIGNED_BYTE"), ("b", "GL_BYTE"), ("us", "GL_UNSIGNED_SHORT"),
                                           ("s", "GL_SHORT"), ("ui", "GL_UNSIGNED_INT"), ("i", "GL_INT"),
                                           ("f", "GL_FLOAT")])
def test_typed_read_pixels(suffix, type_):
    expected = _mesa(_read("GL_RGB", type_, typed=suffix))
    actual = _ours(_read("GL_RGB", type_, typed=suffix), backend="egl")
    np.testing.assert_allclose(actual.astype(np.float64), expected.astype(np.float64), atol=1e-7)


def test_unpack_swap_bytes_and_pyopengls_pack_reset():
    """GL_UNPACK_SWAP_BYTES reverses each component's bytes on upload; PyOpenGL sets
    GL_PACK_SWAP_BYTES back to 0 before every read and upload, so reads are never swapped."""

    def sequence(gl):
        data = (np.arange(8 * 4 * 4, dtype=np.uint16).reshape(4, 8, 4) * 397 + 11).astype(np.uint16)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, gl.GL_TRUE)
        _texture(gl, gl.GL_RGBA, data=data.byteswap(), pixel_type=gl.GL_UNSIGNED_SHORT)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, gl.GL_FALSE)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        texels = _as_array(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
        gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, gl.GL_TRUE)
        set_before = gl.glGetIntegerv(gl.GL_PACK_SWAP_BYTES)
        _texture(gl, gl.GL_RGBA)  # an upload resets it
        after_upload = gl.glGetIntegerv(gl.GL_PACK_SWAP_BYTES)
        gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, gl.GL_TRUE)
        read = _as_array(gl.glReadPixels(0, 0, 2, 2, gl.GL_RGBA, gl.GL_FLOAT), np.float32)
        return [texels, set_before, after_upload, gl.glGetIntegerv(gl.GL_PACK_SWAP_BYTES), read]

    expected, actual = _mesa(sequence), _ours(sequence)
    np.testing.assert_array_equal(actual[0], expected[0])
    assert actual[1:4] == expected[1:4] == [1, 0, 0]
    np.testing.assert_array_equal(actual[4], expected[4])
    # the upload was swapped: the texels are the data's, not its byte-swapped copy's
    data = (np.arange(8 * 4 * 4, dtype=np.uint16) * 397 + 11).astype(np.uint16)
    np.testing.assert_array_equal(actual[0], np.floor(data / 65535.0 * 255.0 + 0.5).astype(np.uint8))


# -- copies from the framebuffer ----------------------------------------------------------------------


def _copy(internal: str, which: str):
    def sequence(gl):
        _scene(gl)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        if which == "2d":
            gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
            gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 2, 3, 10, 7, 0)
            target = gl.GL_TEXTURE_2D
        elif which == "sub2d":
            _texture(gl, getattr(gl, internal))
            gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 4, 5, 6, 3)
            target = gl.GL_TEXTURE_2D
        elif which == "1d":
            gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
            gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, getattr(gl, internal), 3, 9, 8, 0)
            target = gl.GL_TEXTURE_1D
        else:
            gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
            gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, getattr(gl, internal), 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            TEXELS[0])
            gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 2, 5, 12, 4)
            target = gl.GL_TEXTURE_1D
        size = (gl.glGetTexLevelParameteriv(target, 0, gl.GL_TEXTURE_WIDTH),
                gl.glGetTexLevelParameteriv(target, 0, gl.GL_TEXTURE_HEIGHT))
        return np.asarray(size), _as_array(gl.glGetTexImage(target, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)

    return sequence


@pytest.mark.parametrize("which", ("2d", "sub2d", "1d", "sub1d"))
@pytest.mark.parametrize("internal", ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA"))
def test_copy_tex_image(internal, which):
    (size_e, expected), (size_a, actual) = _mesa(_copy(internal, which)), _ours(_copy(internal, which), backend="egl")
    np.testing.assert_array_equal(size_a, size_e)
    np.testing.assert_array_equal(actual, expected)


def test_copy_tex_image_flushes_what_was_drawn(contexts):
    """The copy sees the draws issued before it (the context flushes first)."""
    import glfixed.gl as gl

    ctx = contexts.get("cpu", SIZE, SIZE)
    ctx.make_current()
    ctx.reset_state()
    _scene(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, SIZE, SIZE, 0)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    texture = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    np.testing.assert_array_equal(texture.reshape(SIZE, SIZE, 4), ctx.read_color())
    assert len(np.unique(texture.reshape(-1, 4), axis=0)) > 10
    gl.glBegin(gl.GL_POINTS)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 4, 4, 0)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 4, 4, 1)  # borders: not supported
    assert gl.glGetError() == gl.GL_INVALID_VALUE


# -- PyOpenGL's typed image uploads -------------------------------------------------------------------


@pytest.mark.parametrize("suffix, dtype", [("ub", np.uint8), ("b", np.int8), ("us", np.uint16), ("s", np.int16),
                                           ("ui", np.uint32), ("i", np.int32), ("f", np.float32)])
def test_typed_tex_image(suffix, dtype):
    if dtype == np.float32:
        pixels = TEXELS.astype(np.float32) / 255.0
    elif np.issubdtype(dtype, np.signedinteger):
        # values where GL 2.1's signed rule (2c + 1) / (2^b - 1) and Mesa's c / (2^(b-1) - 1)
        # (the GL 4.2 rule it applies to texture uploads) give the same 8-bit texel
        info = np.iinfo(dtype)
        pixels = np.choose(TEXELS % 3, (info.min, -1, info.max)).astype(dtype)
    else:
        pixels = (TEXELS.astype(np.int64) * (np.iinfo(dtype).max // 255)).astype(dtype)

    def sequence(gl):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        square = np.ascontiguousarray(pixels[:, :4])  # 4 x 4: PyOpenGL's width = shape[0] is the same
        getattr(gl, f"glTexImage2D{suffix}")(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, gl.GL_RGBA, square)
        getattr(gl, f"glTexSubImage2D{suffix}")(gl.GL_TEXTURE_2D, 0, 1, 2, gl.GL_RGBA, np.ascontiguousarray(square[:2, :2]))
        gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
        getattr(gl, f"glTexImage1D{suffix}")(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 0, gl.GL_RGBA, pixels[0])
        getattr(gl, f"glTexSubImage1D{suffix}")(gl.GL_TEXTURE_1D, 0, 3, gl.GL_RGBA, pixels[1, :2])
        two = _as_array(gl.glGetTexImageub(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA), np.uint8)
        one = _as_array(gl.glGetTexImageub(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA), np.uint8)
        return np.concatenate([two, one])

    np.testing.assert_array_equal(_ours(sequence), _mesa(sequence))

