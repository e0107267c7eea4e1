"""Every GL 1.0-1.3, GLU and GLUT name a PyOpenGL program can import: provided, or listed
in ``glfixed/absent.py`` with a reason the README states.

The scope is read from the installed PyOpenGL:

* GL: every name of ``OpenGL.raw.GL.VERSION.GL_1_0`` .. ``GL_1_3`` (commands and
  constants), PyOpenGL's ctypes types (``OpenGL.raw.GL._types``: GLfloat, GLfloat_4 ...),
  ``as_8_bit``, and every other ``gl*`` name ``from OpenGL.GL import *`` gives that is a
  form of a GL 1.0-1.3 command (short names such as glColor and glRotate, typed forms such
  as glColorPointerub and glTexImage2Dub);
* GLU and GLUT: every ``glu*``/``GLU*`` and ``glut*``/``GLUT_*`` name of
  ``from OpenGL.GLU import *`` / ``from OpenGL.GLUT import *``.

Also here: glGet of every parameter Mesa answers in a fresh context, against Mesa; the
types and PyOpenGL's argument handling of the short names.
"""

from __future__ import annotations

import ctypes
import fnmatch
import importlib
import pkgutil
import re
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

import glfixed
from glfixed import absent

README = Path(__file__).resolve().parent.parent / "README.md"
VERSIONS = ("GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3")
#: names of extensions (glGetPointervKHR, glDepthRangeIndexeddNV ...): not GL 1.x forms
EXTENSION = re.compile(r"(ARB|EXT|NV|NVX|KHR|OES|AMD|APPLE|ATI|MESA|INTEL|IBM|SGI[A-Z]*|SUN[A-Z]*|3DFX|HP|OVR)$")


def _exports(module: str) -> dict[str, object]:
    namespace: dict[str, object] = {}
    exec(f"from {module} import *", namespace)  # noqa: S102
    return {k: v for k, v in namespace.items() if not k.startswith("__")}


def _raw_names(versions) -> set[str]:
    names: set[str] = set()
    for version in versions:
        module = importlib.import_module(f"OpenGL.raw.GL.VERSION.{version}")
        names |= {n for n in dir(module) if n.startswith(("gl", "GL_"))}
    return names


def gl_scope() -> set[str]:
    """The GL names PyOpenGL offers for GL 1.0-1.3 programs."""
    import OpenGL.raw.GL.VERSION as versions
    from OpenGL.raw.GL import _types

    core = _raw_names(VERSIONS)
    every_version = _raw_names(m.name for m in pkgutil.iter_modules(versions.__path__))
    commands = {n for n in core if n.startswith("gl")}
    exported = _exports("OpenGL.GL")
    forms = {
        n for n, v in exported.items()
        if n.startswith("gl") and n not in every_version and not isinstance(v, ModuleType)
        and not EXTENSION.search(n) and any(n.startswith(c) or c.startswith(n) for c in commands)
    }
    types = {
        n for n in dir(_types) if n.startswith("GL") and not n.startswith("GL_")
        and (getattr(_types, n) is None or (isinstance(getattr(_types, n), type) and issubclass(
            getattr(_types, n), (ctypes._SimpleCData, ctypes.Array))))
    }
    helpers = {"as_8_bit", "as_int", "GLError", "GLerror", "GL_INTERLEAVED_ARRAY_POINTER", "sizeof", "c_int",
               "c_char_p", "size_t", "int32_t", "int64_t"}
    return core | forms | types | helpers


def glu_scope() -> set[str]:
    return {n for n, v in _exports("OpenGL.GLU").items()
            if n.startswith(("glu", "GLU")) and not isinstance(v, ModuleType)}


def glut_scope() -> set[str]:
    return {n for n, v in _exports("OpenGL.GLUT").items()
            if n.startswith(("glut", "GLUT_")) and not isinstance(v, ModuleType)}


def _ours(library: str) -> ModuleType:
    import glfixed.gl
    import glfixed.glu
    import glfixed.glut

    return {"gl": glfixed.gl, "glu": glfixed.glu, "glut": glfixed.glut}[library]


SCOPES = {"gl": gl_scope, "glu": glu_scope, "glut": glut_scope}


def _provided(library: str) -> set[str]:
    return set(_exports(f"glfixed.{library}"))


@pytest.fixture(scope="module")
def scopes() -> dict[str, set[str]]:
    oracles_needed = ("legacy", "glut")
    import oracles

    oracles.need(*oracles_needed)
    return {library: fn() for library, fn in SCOPES.items()}


@pytest.mark.parametrize("library", list(SCOPES))
def test_every_name_is_provided_or_listed_absent(scopes, library):
    provided = _provided(library)
    missing = sorted(n for n in scopes[library] - provided if absent.reason_for(n) is None)
    assert not missing, f"{len(missing)} {library} names are neither provided nor in glfixed/absent.py: {missing}"


def test_scope_is_what_the_issue_names(scopes):
    """Guard: the scope holds the names issue 9 lists, so the test cannot pass on an empty scope."""
    gl = scopes["gl"]
    for name in ("GL_FOG_HINT", "GL_NICEST", "GLfloat", "GLfloat_4", "GLubyte_3", "as_8_bit", "glRotate", "glColor",
                 "glVertex", "glMaterial", "glRectf", "glRectiv", "glDepthRange", "glInterleavedArrays",
                 "glColorPointerub", "glTexImage2Dub", "glLoadTransposeMatrixf", "glAccum"):
        assert name in gl, name
    assert {"gluErrorString", "gluProject", "GLU_TESS_WINDING_ODD"} <= scopes["glu"]
    assert {"glutGet", "glutBitmapCharacter", "GLUT_CURSOR_WAIT", "glutCreateMenu"} <= scopes["glut"]
    assert len(gl) > 1000 and len(scopes["glu"]) > 200 and len(scopes["glut"]) > 250


def test_absent_entries_match_names_that_are_absent(scopes):
    everything = set().union(*scopes.values())
    provided = set().union(*(_provided(lib) for lib in SCOPES))
    for reason in absent.REASONS:
        for pattern in reason.names:
            matched = {n for n in everything if fnmatch.fnmatchcase(n, pattern)}
            assert matched, f"{reason.key}: {pattern!r} matches no PyOpenGL name (stale entry)"
            assert not matched & provided, (
                f"{reason.key}: {sorted(matched & provided)} are provided now: delete them from glfixed/absent.py")


def _known_limits() -> str:
    """The README's Known limits, with line breaks and indentation as single spaces."""
    text = README.read_text()
    return " ".join(text[text.index("## Known limits"):].split())


def test_readme_known_limits_state_every_reason():
    limits = _known_limits()
    for reason in absent.REASONS:
        assert reason.readme in limits, f"README's Known limits lack {reason.readme!r} ({reason.key})"
    assert "glfixed/absent.py" in limits


# -- glGet against Mesa ----------------------------------------------------------------------------------

#: where glfixed answers differently from a fresh Mesa compatibility context, and why
GET_DIFFERENCES = {
    "GL_VIEWPORT": "a fresh surfaceless Mesa context's viewport is 0x0; glfixed's is the framebuffer",
    "GL_SCISSOR_BOX": "the same: a surfaceless context's scissor box is 0x0, a window's is its size",
    "GL_DRAW_BUFFER": "the oracle draws into a framebuffer object (GL_COLOR_ATTACHMENT0); glfixed's "
                      "framebuffer is a window's (GL_FRONT or GL_BACK)",
    "GL_READ_BUFFER": "as GL_DRAW_BUFFER",
    "GL_NUM_COMPRESSED_TEXTURE_FORMATS": "no compressed formats: glCompressedTexImage* are absent",
    "GL_COMPRESSED_TEXTURE_FORMATS": "no compressed formats",
}


@pytest.fixture(scope="module")
def mesa_gets():
    """Every GL 1.0-1.3 enum that glGetFloatv accepts on a fresh Mesa context, with its value."""
    import oracles

    oracles.need("legacy")
    from glfixed.contexts.compat import create_compat_context

    ctx = create_compat_context(8, 8)
    values = {}
    try:
        with ctx.current():
            from OpenGL.platform import PLATFORM

            raw = PLATFORM.GL  # the library's own entry points: no error checker in between
            names = {}
            for version in VERSIONS:
                module = importlib.import_module(f"OpenGL.raw.GL.VERSION.{version}")
                for n in dir(module):
                    value = getattr(module, n)
                    if n.startswith("GL_") and isinstance(value, int) and not isinstance(value, bool):
                        names.setdefault(int(value), n)
            buffer = (ctypes.c_float * 32)()
            for value, name in sorted(names.items()):
                while raw.glGetError():
                    pass
                for i in range(32):
                    buffer[i] = -12345.0
                raw.glGetFloatv(value, buffer)
                if raw.glGetError() == 0:
                    got = [buffer[i] for i in range(32)]
                    while got and got[-1] == -12345.0:
                        got.pop()
                    values[name] = np.array(got, np.float32)
    finally:
        ctx.release()
    return values


def test_glget_answers_what_mesa_answers(mesa_gets):
    from glfixed.gl import GL_INVALID_ENUM, glGetError, glGetFloatv
    from glfixed.constants import __dict__ as constants

    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        wrong, unanswered, stale, compared = [], [], [], []
        assert len(mesa_gets) > 250
        for name, expected in mesa_gets.items():
            # enums with equal values share a name in Mesa's table; ask by value
            got = glGetFloatv(constants[name])
            error = glGetError()
            reason = absent.query_reason(name)
            if reason is not None:
                if error != GL_INVALID_ENUM:
                    stale.append(name)
                continue
            if error != 0:
                unanswered.append(name)
                continue
            if name in GET_DIFFERENCES:
                continue
            compared.append(name)
            got = np.atleast_1d(np.asarray(got, np.float32)).reshape(-1)
            if got.shape != expected.shape or not np.allclose(got, expected, atol=1e-6):
                wrong.append(f"{name}: glfixed {got.tolist()} Mesa {expected.tolist()}")
        assert not unanswered, f"glGet answers nothing for (list them in glfixed/absent.py or answer): {unanswered}"
        assert not stale, f"glfixed answers these now; remove them from absent.py QUERIES: {stale}"
        assert not wrong, "\n".join(wrong)
        assert len(compared) >= 150, f"only {len(compared)} parameters compared"
    finally:
        ctx.release()


def test_glget_differences_are_real(mesa_gets):
    """Each listed difference is one (a value equal to Mesa's would not need an excuse)."""
    from glfixed.gl import glGetFloatv
    from glfixed.constants import __dict__ as constants

    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        for name in GET_DIFFERENCES:
            got = np.atleast_1d(np.asarray(glGetFloatv(constants[name]), np.float32)).reshape(-1)
            expected = mesa_gets[name]
            assert got.shape != expected.shape or not np.allclose(got, expected), name
    finally:
        ctx.release()


# -- types, helpers and the short names -------------------------------------------------------------------


def test_ctypes_types_are_pyopengls(scopes):
    from OpenGL.raw.GL import _types

    import glfixed.gl as gl

    for name in scopes["gl"]:
        ours, theirs = getattr(gl, name, None), getattr(_types, name, None)
        if isinstance(theirs, type) and issubclass(theirs, (ctypes._SimpleCData, ctypes.Array)):
            assert ctypes.sizeof(ours) == ctypes.sizeof(theirs), name
            assert getattr(ours, "_type_", None) == getattr(theirs, "_type_", None) or (
                issubclass(theirs, ctypes.Array) and ours._length_ == theirs._length_), name
    assert gl.GLvoid is None and gl.GLfloat_4._length_ == 4 and gl.GLubyte_3._type_ is ctypes.c_ubyte


def test_helpers_match_pyopengl():
    from OpenGL import GL

    import glfixed.gl as gl

    for value in ("texte", b"bytes", 12, "é"):
        assert gl.as_8_bit(value) == GL.as_8_bit(value)
    for value in (3, np.array([5]), [6, 1], ctypes.c_int(7), np.int64(8)):
        assert gl.as_int(value) == GL.as_int(value)
    for name in ("sizeof", "c_int", "c_char_p", "size_t", "int32_t", "int64_t"):
        assert getattr(gl, name) is getattr(GL, name), name


def test_ctypes_arrays_are_accepted_as_parameters():
    from glfixed.gl import (GL_DIFFUSE, GL_LIGHT0, GL_MODELVIEW_MATRIX, GLfloat, GLfloat_4, glGetError,
                            glGetFloatv, glGetLightfv, glLightfv, glLoadMatrixf)

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        glLightfv(GL_LIGHT0, GL_DIFFUSE, GLfloat_4(0.25, 0.5, 0.75, 1.0))
        assert np.allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), (0.25, 0.5, 0.75, 1.0))
        glLoadMatrixf((GLfloat * 16)(*[float(i) for i in range(16)]))
        assert np.allclose(np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX)).reshape(-1), range(16))
        assert glGetError() == 0
    finally:
        ctx.release()


def test_short_names_are_pyopengls_aliases():
    import glfixed.gl as gl

    assert gl.glRotate is gl.glRotated and gl.glTranslate is gl.glTranslated and gl.glScale is gl.glScaled
    assert gl.glLight is gl.glLightfv and gl.glNormal is gl.glNormal3d and gl.glTexCoord is gl.glTexCoord2d
    assert gl.glGetFloat is gl.glGetFloatv and gl.glGetInteger is gl.glGetIntegerv
    assert gl.glGetDouble is gl.glGetDoublev and gl.glGetBoolean is gl.glGetBooleanv


@pytest.mark.parametrize("call, state", [
    (lambda gl: gl.glColor(0.25, 0.5, 0.75), ("GL_CURRENT_COLOR", (0.25, 0.5, 0.75, 1.0))),
    (lambda gl: gl.glColor(0.25, 0.5, 0.75, 0.5), ("GL_CURRENT_COLOR", (0.25, 0.5, 0.75, 0.5))),
    (lambda gl: gl.glColor((0.25, 0.5, 0.75)), ("GL_CURRENT_COLOR", (0.25, 0.5, 0.75, 1.0))),
    (lambda gl: gl.glColor([0.1, 0.2, 0.3, 0.4]), ("GL_CURRENT_COLOR", (0.1, 0.2, 0.3, 0.4))),
    (lambda gl: gl.glNormal(0.0, 1.0, 0.5), ("GL_CURRENT_NORMAL", (0.0, 1.0, 0.5))),
    (lambda gl: gl.glTexCoord(0.25, 0.75), ("GL_CURRENT_TEXTURE_COORDS", (0.25, 0.75, 0.0, 1.0))),
    (lambda gl: gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 12.0), ("shininess", (12.0,))),
    (lambda gl: gl.glMaterial(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0)), ("diffuse", (0.1, 0.2, 0.3, 1.0))),
], ids=["color3", "color4", "color-seq3", "color-seq4", "normal", "texcoord", "material-f", "material-fv"])
def test_short_names_set_what_mesa_sets(call, state):
    """The same call through OpenGL.GL on Mesa and through glfixed.gl: the same state."""
    import oracles

    oracles.need("legacy")
    from glfixed.contexts.compat import create_compat_context

    import glfixed.gl as ours

    def read(gl):
        name, _ = state
        if name == "shininess":
            return np.atleast_1d(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS))
        if name == "diffuse":
            return np.asarray(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE))
        return np.asarray(gl.glGetFloatv(getattr(gl, name)))

    mesa = create_compat_context(4, 4)
    try:
        with mesa.current():
            from OpenGL import GL

            call(GL)
            expected = read(GL)
    finally:
        mesa.release()
    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        call(ours)
        got = read(ours)
        assert ours.glGetError() == 0
    finally:
        ctx.release()
    np.testing.assert_allclose(got.reshape(-1), expected.reshape(-1), atol=1e-7)
    np.testing.assert_allclose(got.reshape(-1), state[1], atol=1e-7)


def test_short_names_reject_what_pyopengl_rejects():
    import glfixed.gl as gl

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        with pytest.raises(ValueError):
            gl.glColor(0.5, 0.5)  # PyOpenGL has no glColor2d
        with pytest.raises(KeyError):
            gl.glColor((0.5, 0.5))
        with pytest.raises(TypeError):
            gl.glVertex(1.0)  # PyOpenGL: len() of a float
        with pytest.raises(KeyError):
            gl.glVertex(1.0, 2.0, 3.0, 4.0, 5.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex((1.0, 2.0))
        gl.glVertex(1.0, 2.0, 3.0, 1.0)
        gl.glEnd()
        assert gl.glGetError() == 0
        draws = ctx.tracker.pending_commands()
        assert len(draws) == 1 and draws[0].primitive_count == 2
    finally:
        ctx.release()


def test_tex_parameter_dispatches_on_the_value_type():
    import glfixed.gl as gl

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameter(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameter(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY, 0.25)
        gl.glTexParameter(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.5, 0.25, 1.0, 0.0))
        assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER) == gl.GL_NEAREST
        assert gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY) == 0.25
        assert np.allclose(gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR), (0.5, 0.25, 1.0, 0.0))
        assert gl.glGetError() == 0
    finally:
        ctx.release()


def test_pyopengl_has_no_other_short_names():
    """glLightModel, glFog, glTexEnv, glLoadMatrix, glMultMatrix, glRect are not PyOpenGL names,
    so glfixed does not invent them: a program that runs here runs on PyOpenGL."""
    import oracles

    oracles.need("legacy")
    from OpenGL import GL

    import glfixed.gl as gl

    for name in ("glLightModel", "glFog", "glTexEnv", "glLoadMatrix", "glMultMatrix", "glRect", "glTexGen"):
        assert not hasattr(GL, name) and not hasattr(gl, name), name


def test_reason_lookup():
    namespace: dict = {}
    exec("from glfixed.gl import *", namespace)  # noqa: S102
    assert "glAccum" in namespace and absent.reason_for("glAccum") is None
    assert absent.reason_for("glIndexPointerub").key == "colour-index"
    assert absent.reason_for("glCompressedTexImage2D").key == "compressed textures"
    assert absent.reason_for("glMultiTexCoord2fv") is None and absent.reason_for("glTexImage3D") is None
    assert absent.reason_for("glutAddMenuEntry") is None and absent.reason_for("glColor3b") is None
    assert absent.query_reason("GL_MAP1_VERTEX_3") is None and absent.query_reason("GL_FOG_HINT") is None
