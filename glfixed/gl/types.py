"""PyOpenGL's ctypes types, array types and byte helpers, under the names programs import.

``from OpenGL.GL import *`` gives a program ``GLfloat``, ``GLfloat_4``, ``GLuint`` ...
(plain ctypes types, as PyOpenGL defines them in ``OpenGL.raw.GL._types``) and
``as_8_bit``; the same names come from ``from glfixed.gl import *``.  glfixed's
commands take ctypes arrays wherever they take sequences
(``glLightfv(GL_LIGHT0, GL_DIFFUSE, GLfloat_4(1, 0, 0, 1))``).
"""

from __future__ import annotations

import ctypes

from glfixed.errors import GLError

GLerror = GLError  # PyOpenGL's second name for it

__all__ = [
    "GLvoid", "GLboolean", "GLenum", "GLbitfield", "GLbyte", "GLubyte", "GLshort", "GLushort",
    "GLint", "GLuint", "GLsizei", "GLfloat", "GLclampf", "GLdouble", "GLclampd", "GLchar", "GLcharARB",
    "GLulong", "GLfixed", "GLclampx", "GLintptr", "GLintptrARB", "GLsizeiptr", "GLsizeiptrARB",
    "GLint64", "GLint64EXT", "GLuint64", "GLuint64EXT", "GLhandle", "GLhandleARB", "GLhalfARB", "GLhalfNV",
    "GLvoidp", "GLfloat_2", "GLfloat_3", "GLfloat_4", "GLdouble_2", "GLdouble_3", "GLdouble_4", "GLubyte_3",
    "GL_CHAR", "GL_VOID_P", "as_8_bit", "as_int", "ctypes", "sizeof", "c_int", "c_char_p", "void",
    "size_t", "int32_t", "int64_t", "long", "unicode", "integer_types", "GLerror",
]

GLvoid = None
void = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLubyte = ctypes.c_ubyte
GLshort = ctypes.c_short
GLushort = ctypes.c_ushort
GLint = ctypes.c_int
GLuint = ctypes.c_uint
GLsizei = ctypes.c_uint  # PyOpenGL's choice ("explicitly called out as equivalent to a uint")
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLchar = GLcharARB = ctypes.c_char
GLulong = ctypes.c_ulong
GLfixed = GLclampx = ctypes.c_int32
GLintptr = GLintptrARB = ctypes.c_ssize_t
GLsizeiptr = GLsizeiptrARB = ctypes.c_size_t
GLint64 = GLint64EXT = ctypes.c_int64
GLuint64 = GLuint64EXT = ctypes.c_uint64
GLhandle = GLhandleARB = ctypes.c_uint
GLhalfARB = GLhalfNV = ctypes.c_ushort  # as PyOpenGL: ctypes has no 16-bit float
GLvoidp = ctypes.c_void_p

GLfloat_2 = GLfloat * 2
GLfloat_3 = GLfloat * 3
GLfloat_4 = GLfloat * 4
GLdouble_2 = GLdouble * 2
GLdouble_3 = GLdouble * 3
GLdouble_4 = GLdouble * 4
GLubyte_3 = GLubyte * 3

#: the markers PyOpenGL's raw modules use for ``GLchar *`` and ``void *`` arguments
GL_CHAR = bytes
GL_VOID_P = object()

sizeof = ctypes.sizeof
c_int = ctypes.c_int
c_char_p = ctypes.c_char_p
size_t = ctypes.c_size_t
int32_t = ctypes.c_int32
int64_t = ctypes.c_int64
#: PyOpenGL's names for what expects text, a wide integer, any integer
unicode, long, integer_types = str, int, (int,)


def as_int(value: object) -> int:
    """A query's single value as an int, whether it came as a number, a one-element
    sequence or a ctypes scalar (PyOpenGL's ``as_int``)."""
    try:
        len(value)  # type: ignore[arg-type]
    except TypeError:
        pass
    else:
        value = value[0]  # type: ignore[index]
    return int(getattr(value, "value", value))


def as_8_bit(x: object, encoding: str = "utf-8") -> bytes:
    """``x`` as bytes: text is encoded, bytes pass through, anything else goes through ``str``."""
    if isinstance(x, str):
        return x.encode(encoding)
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)

#: extension handles PyOpenGL declares beside the GL types (no GL 1.x command takes them)
GLeglImageOES = GLeglClientBufferEXT = ctypes.c_void_p
GLvdpauSurfaceNV = ctypes.c_ssize_t
__all__ += ["GLeglImageOES", "GLeglClientBufferEXT", "GLvdpauSurfaceNV"]
