"""The state of the new GL 1.0-1.3 commands against Mesa's own state machine (the same call
sequence through OpenGL.GL on a compatibility context and through glfixed.gl): hints,
glDepthRange, integer queries of colours, normals and depths, glGetLightiv/glGetMaterialiv,
transposed matrices, client-array state and the client attribute stack, texture residency
and priorities, level sizes, display-list state, integer glColor/glNormal, glSampleCoverage,
and the GL errors of each."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.contexts.compat import create_compat_context  # before OpenGL.GL

pytestmark = pytest.mark.needs("legacy")


class Errors:
    """Run a call and report the GL error it recorded, on either library."""

    def __init__(self, gl, pyopengl: bool) -> None:
        self.gl, self.pyopengl = gl, pyopengl

    def __call__(self, call) -> int:
        if self.pyopengl:
            from OpenGL import error

            try:
                call()
            except error.GLError as failure:  # PyOpenGL raises and has read the flag already
                return int(failure.err)
            return int(self.gl.glGetError())
        call()
        return int(self.gl.glGetError())


def inside(gl, errors, call) -> int:
    """The error of ``call`` made between glBegin and glEnd (read after glEnd: glGetError is
    itself an error inside, and PyOpenGL checks again at glEnd)."""
    gl.glBegin(gl.GL_POINTS)
    call()
    return errors(lambda: gl.glEnd())


def _both(sequence):
    mesa = create_compat_context(8, 8)
    try:
        with mesa.current():
            from OpenGL import GL

            expected = sequence(GL, Errors(GL, True))
    finally:
        mesa.release()
    import glfixed.gl as gl

    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        actual = sequence(gl, Errors(gl, False))
        assert gl.glGetError() == gl.GL_NO_ERROR
    finally:
        ctx.release()
    return expected, actual


def _same(sequence, atol: float = 0.0):
    expected, actual = _both(sequence)
    assert len(expected) == len(actual)
    for e, a in zip(expected, actual):
        np.testing.assert_allclose(np.asarray(a, np.float64).reshape(-1), np.asarray(e, np.float64).reshape(-1),
                                   atol=atol, rtol=0)


HINTS = ("GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT", "GL_POLYGON_SMOOTH_HINT",
         "GL_FOG_HINT", "GL_TEXTURE_COMPRESSION_HINT")


def test_hints():
    def sequence(gl, errors):
        out = []
        for k, name in enumerate(HINTS):
            mode = (gl.GL_FASTEST, gl.GL_NICEST, gl.GL_DONT_CARE)[k % 3]
            out.append(errors(lambda: gl.glHint(getattr(gl, name), mode)))
            out.append(gl.glGetIntegerv(getattr(gl, name)))
        out.append(errors(lambda: gl.glHint(gl.GL_FOG, gl.GL_NICEST)))
        out.append(errors(lambda: gl.glHint(gl.GL_FOG_HINT, gl.GL_FOG)))
        out.append(gl.glGetIntegerv(gl.GL_FOG_HINT))
        gl.glPushAttrib(gl.GL_HINT_BIT)
        gl.glHint(gl.GL_FOG_HINT, gl.GL_DONT_CARE)
        gl.glPopAttrib()
        out.append(gl.glGetIntegerv(gl.GL_FOG_HINT))
        out.append(inside(gl, errors, lambda: gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)))
        return out

    _same(sequence)


def test_depth_range_and_integer_queries():
    def sequence(gl, errors):
        out = []
        for near, far in ((0.25, 0.75), (-1.0, 2.0), (0.9, 0.1)):
            gl.glDepthRange(near, far)
            out += [gl.glGetDoublev(gl.GL_DEPTH_RANGE), gl.glGetIntegerv(gl.GL_DEPTH_RANGE)]
        gl.glColor4f(0.2, 0.5, 0.0, 1.0)
        gl.glNormal3f(0.5, -0.5, 1.0)
        gl.glClearDepth(0.3)
        gl.glClearColor(0.1, 0.7, 0.33, 0.5)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.4, 0.6, 0.8))
        gl.glFogfv(gl.GL_FOG_COLOR, (0.05, 0.95, 0.5, 0.25))
        for name in ("GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_DEPTH_CLEAR_VALUE", "GL_COLOR_CLEAR_VALUE",
                     "GL_LIGHT_MODEL_AMBIENT", "GL_FOG_COLOR"):
            out.append(gl.glGetIntegerv(getattr(gl, name)))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.3, 0.6, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.5, -0.5, 0.25, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.6)
        out += [gl.glGetLightiv(gl.GL_LIGHT0, gl.GL_SPECULAR), gl.glGetLightiv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF),
                gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_EMISSION), gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_SHININESS),
                gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_AMBIENT)]
        out.append(inside(gl, errors, lambda: gl.glDepthRange(0.0, 0.5)))
        return out

    _same(sequence)


def test_transposed_matrices():
    def sequence(gl, errors):
        m = np.arange(16, dtype=np.float64).reshape(4, 4) + np.eye(4) * 20
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glRotatef(30.0, 1.0, 2.0, 3.0)
        gl.glTranslatef(1.0, -2.0, 0.5)
        out = [gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), gl.glGetFloatv(gl.GL_TRANSPOSE_MODELVIEW_MATRIX)]
        gl.glLoadTransposeMatrixf(m)
        out.append(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX))
        gl.glMultTransposeMatrixd(m)
        out.append(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX))
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadTransposeMatrixd(m.T)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glMultTransposeMatrixf(m)
        out += [gl.glGetFloatv(gl.GL_TRANSPOSE_PROJECTION_MATRIX), gl.glGetFloatv(gl.GL_TRANSPOSE_TEXTURE_MATRIX)]
        out.append(inside(gl, errors, lambda: gl.glLoadTransposeMatrixf(m)))
        return out

    _same(sequence, atol=1e-3)


def test_client_array_state_and_stack():
    def sequence(gl, errors):
        out = []

        def arrays():
            return [int(gl.glIsEnabled(a)) for a in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY,
                                                     gl.GL_TEXTURE_COORD_ARRAY)] + [
                gl.glGetIntegerv(getattr(gl, n)) for n in (
                    "GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE", "GL_NORMAL_ARRAY_TYPE",
                    "GL_NORMAL_ARRAY_STRIDE", "GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE",
                    "GL_TEXTURE_COORD_ARRAY_SIZE", "GL_TEXTURE_COORD_ARRAY_TYPE", "GL_TEXTURE_COORD_ARRAY_STRIDE",
                    "GL_VERTEX_ARRAY", "GL_COLOR_ARRAY")]

        out += arrays()
        data = np.zeros(64, np.float32)
        gl.glVertexPointer(2, gl.GL_SHORT, 8, np.zeros(16, np.int16))
        gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 4, np.zeros(16, np.uint8))
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        out += arrays()
        gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
        gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
        out.append(gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 1)
        for fmt in ("GL_T2F_C4F_N3F_V3F", "GL_C4UB_V2F", "GL_N3F_V3F", "GL_T4F_V4F", "GL_V3F"):
            gl.glInterleavedArrays(getattr(gl, fmt), 0, data)
            out += arrays()
        gl.glInterleavedArrays(gl.GL_T2F_C3F_V3F, 40, data)
        out += arrays()
        gl.glPopClientAttrib()
        out += [gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT), gl.glGetIntegerv(gl.GL_PACK_SWAP_BYTES)]
        out += arrays()  # the interleaved setup stays: only the pixel store was in this entry
        gl.glPopClientAttrib()
        out += arrays()
        out.append(errors(lambda: gl.glPopClientAttrib()))
        for _ in range(16):
            gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)
        out.append(errors(lambda: gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS)))
        out.append(gl.glGetIntegerv(gl.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH))
        out.append(errors(lambda: gl.glInterleavedArrays(gl.GL_RGBA, 0, data)))
        out.append(errors(lambda: gl.glInterleavedArrays(gl.GL_V3F, -4, data)))
        out.append(inside(gl, errors, lambda: gl.glInterleavedArrays(gl.GL_V3F, 0, data)))
        return out

    _same(sequence)


def test_texture_residency_priorities_and_level_sizes():
    def sequence(gl, errors):
        names = [int(n) for n in gl.glGenTextures(3)]
        out = []
        for k, (name, internal) in enumerate(zip(names, ("GL_RGB", "GL_LUMINANCE_ALPHA", "GL_INTENSITY"))):
            gl.glBindTexture(gl.GL_TEXTURE_2D, name)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            bytes(16))
            out += [gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, getattr(gl, p)) for p in (
                "GL_TEXTURE_RED_SIZE", "GL_TEXTURE_GREEN_SIZE", "GL_TEXTURE_BLUE_SIZE", "GL_TEXTURE_ALPHA_SIZE",
                "GL_TEXTURE_LUMINANCE_SIZE", "GL_TEXTURE_INTENSITY_SIZE", "GL_TEXTURE_COMPRESSED")]
        out.append(np.asarray(gl.glAreTexturesResident(names), np.int64))
        out.append(errors(lambda: gl.glAreTexturesResident([names[0], 999])))
        gl.glPrioritizeTextures(3, names, (0.25, 2.0, -1.0))
        for name in names:
            gl.glBindTexture(gl.GL_TEXTURE_2D, name)
            out += [gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY),
                    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_RESIDENT)]
        gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY, 0.5)
        out.append(gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY))
        out.append(errors(lambda: gl.glPrioritizeTextures(-1, names, (0.0,))))
        return out

    _same(sequence, atol=1e-7)


def test_display_list_state():
    def sequence(gl, errors):
        name = gl.glGenLists(2)
        out = [gl.glGetIntegerv(p) for p in (gl.GL_LIST_INDEX, gl.GL_LIST_MODE, gl.GL_LIST_BASE)]
        gl.glListBase(7)
        gl.glNewList(name + 1, gl.GL_COMPILE_AND_EXECUTE)
        out += [gl.glGetIntegerv(p) for p in (gl.GL_LIST_INDEX, gl.GL_LIST_MODE, gl.GL_LIST_BASE)]
        gl.glEndList()
        gl.glNewList(name, gl.GL_COMPILE)
        out += [gl.glGetIntegerv(p) for p in (gl.GL_LIST_INDEX, gl.GL_LIST_MODE)]
        gl.glEndList()
        out.append(gl.glGetIntegerv(gl.GL_MAX_LIST_NESTING))
        return out

    _same(sequence)


def test_integer_colours_and_normals_read_as_on_mesa():
    values = {"b": (127, -128, 0, 1), "s": (32767, -32768, 0, -1), "i": (2**31 - 1, -(2**31), 0, 12345),
              "ub": (255, 0, 128, 300), "us": (65535, 0, 1, 70000), "ui": (2**32 - 1, 0, 2**31, 7)}

    def sequence(gl, errors):
        out = []
        for suffix, v in values.items():
            getattr(gl, f"glColor4{suffix}")(*v)
            out.append(gl.glGetFloatv(gl.GL_CURRENT_COLOR))
            getattr(gl, f"glColor3{suffix}v")(v[1:])
            out.append(gl.glGetFloatv(gl.GL_CURRENT_COLOR))
            if suffix in ("b", "s", "i"):
                getattr(gl, f"glNormal3{suffix}")(*v[:3])
                out.append(gl.glGetFloatv(gl.GL_CURRENT_NORMAL))
                getattr(gl, f"glNormal3{suffix}v")(v[1:])
                out.append(gl.glGetFloatv(gl.GL_CURRENT_NORMAL))
        return out

    _same(sequence, atol=1e-7)


def test_sample_coverage():
    def sequence(gl, errors):
        out = []
        for value, invert in ((0.25, True), (1.5, False), (-0.5, True)):
            gl.glSampleCoverage(value, invert)
            out += [gl.glGetFloatv(gl.GL_SAMPLE_COVERAGE_VALUE), gl.glGetBooleanv(gl.GL_SAMPLE_COVERAGE_INVERT)]
        gl.glPushAttrib(gl.GL_MULTISAMPLE_BIT)
        gl.glSampleCoverage(0.75, False)
        gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE)
        gl.glPopAttrib()
        out += [gl.glGetFloatv(gl.GL_SAMPLE_COVERAGE_VALUE), gl.glIsEnabled(gl.GL_SAMPLE_ALPHA_TO_COVERAGE),
                gl.glGetIntegerv(gl.GL_SAMPLE_BUFFERS)]
        return out

    _same(sequence, atol=1e-7)


def test_get_pointer_returns_the_array_given():
    import glfixed.gl as gl

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        vertices = np.zeros((3, 3), np.float32)
        colours = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) is None
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colours)  # a list: converted to the array's type
        assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) is vertices
        assert gl.glGetPointerv(gl.GL_COLOR_ARRAY_POINTER) is colours
        data = np.zeros(18, np.float32)
        gl.glInterleavedArrays(gl.GL_N3F_V3F, 0, data)
        assert gl.glGetPointerv(gl.GL_INTERLEAVED_ARRAY_POINTER) is data
        assert gl.glGetPointerv(gl.GL_NORMAL_ARRAY_POINTER) is data
        assert gl.glGetPointerv(gl.GL_FOG) is None and gl.glGetError() == gl.GL_INVALID_ENUM
    finally:
        ctx.release()


def test_query_arrays_have_pyopengls_types():
    """glGetDoublev/glGetIntegerv/glGetBooleanv arrays come back as float64, int32 and
    uint8 (GLboolean) with PyOpenGL's shapes, and the same values as Mesa's."""
    pnames = ("GL_MODELVIEW_MATRIX", "GL_CURRENT_COLOR", "GL_VIEWPORT", "GL_COLOR_WRITEMASK")

    def sequence(gl, errors):
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glColorMask(1, 0, 1, 0)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glViewport(1, 2, 5, 6)
        gets = (gl.glGetDoublev, gl.glGetDoublev, gl.glGetIntegerv, gl.glGetBooleanv)
        return [get(getattr(gl, name)) for get, name in zip(gets, pnames)]

    expected, actual = _both(sequence)
    for name, e, a in zip(pnames, expected, actual):
        assert (a.dtype, a.shape) == (e.dtype, e.shape), name
        np.testing.assert_array_equal(a, e, err_msg=name)
