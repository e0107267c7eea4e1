"""gluErrorString, gluGetString and gluCheckExtension, with libGLU 9.0's strings."""

from __future__ import annotations

from glfixed.constants import GLU_EXTENSIONS, GLU_VERSION

__all__ = ["gluErrorString", "gluGetString", "gluCheckExtension", "GLUError", "GLUerror"]

_ERRORS = {
    0: "no error", 0x0500: "invalid enumerant", 0x0501: "invalid value", 0x0502: "invalid operation",
    0x0503: "stack overflow", 0x0504: "stack underflow", 0x0505: "out of memory",
    0x8031: "table too large", 0x0506: "invalid framebuffer operation",
    100900: "invalid enumerant", 100901: "invalid value", 100902: "out of memory",
    100903: "incompatible gl version", 100904: "invalid operation",
}
#: GLU_NURBS_ERROR1 .. 37 and GLU_TESS_ERROR1 .. 6: libGLU describes them although glfixed has
#: neither NURBS nor the tessellator yet (issue 14)
_NURBS_ERROR1, _TESS_ERROR1 = 100251, 100151
_NURBS_ERRORS = (
    "spline order un-supported", "too few knots", "valid knot range is empty",
    "decreasing knot sequence knot", "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()", "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data", "can't draw piecewise linear trimming curves",
    "missing or extra domain data", "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()", "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve", "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()", "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve", "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice", "piecewise linear trimming curve and nurbs curve mixed",
    "improper usage of trim data type", "nurbs curve referenced twice",
    "nurbs curve and piecewise linear trimming curve mixed", "nurbs surface referenced twice",
    "invalid property", "gluEndSurface() must follow gluBeginSurface()",
    "intersecting or misoriented trim curves", "intersecting trim curves", "UNUSED",
    "unconnected trim curves", "unknown knot error", "negative vertex count encountered",
    "negative byte-stride encounteed", "unknown type descriptor", "null control point reference",
    "duplicate point on piecewise linear trimming curve",
)
_TESS_ERRORS = (
    "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    "gluTessBeginContour() must precede a gluTessEndContour()",
    "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    "gluTessEndContour() must follow a gluTessBeginContour()",
    "a coordinate is too large", "need combine callback",
)


class GLUError(RuntimeError):
    """A GLU failure, under PyOpenGL's name (glfixed's GLU returns libGLU's error codes)."""


GLUerror = GLUError


def gluErrorString(error: int) -> bytes | None:
    """libGLU's text for a GL or GLU error code (bytes, as PyOpenGL returns it); None if unknown."""
    code = int(error)
    if code in _ERRORS:
        text = _ERRORS[code]
    elif _NURBS_ERROR1 <= code < _NURBS_ERROR1 + len(_NURBS_ERRORS):
        text = _NURBS_ERRORS[code - _NURBS_ERROR1]
    elif _TESS_ERROR1 <= code < _TESS_ERROR1 + len(_TESS_ERRORS):
        text = _TESS_ERRORS[code - _TESS_ERROR1]
    else:
        return None
    return text.encode()


def gluGetString(name: int) -> bytes | None:
    """GLU_VERSION (b"1.3") or GLU_EXTENSIONS (none yet: libGLU's two are NURBS and
    tessellator extensions, issue 14); None for another name, as libGLU returns NULL."""
    return {GLU_VERSION: b"1.3", GLU_EXTENSIONS: b""}.get(int(name))


def gluCheckExtension(extName: bytes | str, extString: bytes | str) -> bool:  # noqa: N803
    """Whether ``extName`` is one of the space-separated words of ``extString``."""
    if not isinstance(extName, (str, bytes, bytearray, memoryview)) or not isinstance(
            extString, (str, bytes, bytearray, memoryview, type(None))):
        raise TypeError("gluCheckExtension takes two strings (bytes or str)")
    name = extName.encode() if isinstance(extName, str) else bytes(extName)
    words = (extString.encode() if isinstance(extString, str) else bytes(extString or b"")).split(b" ")
    return bool(name) and name in words
