"""The GL 1.0-1.3, GLU and GLUT names glfixed deliberately does not provide yet, by reason.

This is the one list: ``tests/test_names.py`` fails on any name PyOpenGL exports in that
scope that glfixed neither provides nor lists here, on any entry here that glfixed does
provide (or that matches no name at all), and on any reason whose ``readme`` text the
README's "Known limits" does not contain.  ``QUERIES`` lists, by the same reasons, the
glGet parameters Mesa answers and glfixed does not (``GL_INVALID_ENUM``).

Names are ``fnmatch`` patterns.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass


@dataclass(frozen=True)
class Reason:
    """Why a family of names is absent."""

    key: str
    #: what the README's "Known limits" says about it (must appear there verbatim)
    readme: str
    names: tuple[str, ...]
    #: glGet parameters of the family (GL enum names)
    queries: tuple[str, ...] = ()


REASONS: tuple[Reason, ...] = (
    Reason(
        "colour-index",
        "Colour-index mode: glfixed is RGBA only",
        ("glClearIndex", "glIndex[dfis]", "glIndex[dfis]v", "glIndexub", "glIndexubv", "glIndexMask",
         "glIndexPointer", "glIndexPointer?", "glIndexPointerub", "glutSetColor", "glutGetColor", "glutCopyColormap"),
        ("GL_CURRENT_INDEX", "GL_INDEX_CLEAR_VALUE", "GL_INDEX_WRITEMASK", "GL_INDEX_ARRAY", "GL_INDEX_ARRAY_TYPE",
         "GL_INDEX_ARRAY_STRIDE"),
    ),
    Reason(
        "compressed textures",
        "Compressed texture images: glfixed stores every texture uncompressed",
        ("glCompressedTex*", "glGetCompressedTexImage"),
    ),
    Reason(
        "one window",
        "One window per process: no GLUT sub-windows",
        ("glutCreateSubWindow",),
    ),
    Reason(
        "Apple GLUT",
        "`glutCheckLoop` is Apple's GLUT, not freeglut",
        ("glutCheckLoop",),
    ),
)


def reason_for(name: str) -> Reason | None:
    """The reason ``name`` (a GL/GLU/GLUT name) is absent, or None if it is not listed."""
    for reason in REASONS:
        if any(fnmatch.fnmatchcase(name, pattern) for pattern in reason.names):
            return reason
    return None


def query_reason(pname: str) -> Reason | None:
    """The reason glGet does not answer ``pname`` (a GL enum name), or None."""
    for reason in REASONS:
        if any(fnmatch.fnmatchcase(pname, pattern) for pattern in reason.queries):
            return reason
    return None
