"""GLU 1.3 quadrics: gluSphere, gluCylinder, gluDisk, gluPartialDisk and the quadric object.

Quadrics are tessellated by :mod:`glfixed.shapes` exactly as SGI/Mesa libGLU 9.0
does and drawn through the current tracker.
"""

from __future__ import annotations

from typing import Callable

from glfixed import shapes
from glfixed.constants import (
    GLU_ERROR,
    GLU_FILL,
    GLU_FLAT,
    GLU_INSIDE,
    GLU_INVALID_ENUM,
    GLU_INVALID_VALUE,
    GLU_LINE,
    GLU_NONE,
    GLU_OUTSIDE,
    GLU_POINT,
    GLU_SILHOUETTE,
    GLU_SMOOTH,
)
from glfixed.errors import GLError
from glfixed.gl._current import tracker

__all__ = [
    "GLUquadric", "GLUquadricObj", "GLUQuadric", "gluNewQuadric", "gluDeleteQuadric", "gluQuadricCallback",
    "gluQuadricNormals", "gluQuadricOrientation", "gluQuadricTexture",
    "gluQuadricDrawStyle", "gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk",
]


class GLUquadric:
    """The state of one quadric object (libGLU's defaults)."""

    def __init__(self) -> None:
        self.normals: int = GLU_SMOOTH
        self.texture: bool = False
        self.orientation: int = GLU_OUTSIDE
        self.draw_style: int = GLU_FILL
        self.error_callback: Callable[[int], None] | None = None

    def _error(self, which: int) -> None:
        if self.error_callback is not None:
            self.error_callback(which)


GLUquadricObj = GLUQuadric = GLUquadric  # PyOpenGL's names for the same type


def gluNewQuadric() -> GLUquadric:
    """Create a quadric: smooth normals, outside, fill, no texture coordinates."""
    return GLUquadric()


def _quadric(quad, command: str) -> GLUquadric:
    """``quad`` itself, or TypeError: libGLU would dereference whatever it was given."""
    if not isinstance(quad, GLUquadric):
        raise TypeError(f"{command}: the first argument must be a quadric from gluNewQuadric(), not {type(quad).__name__}")
    return quad


def gluDeleteQuadric(quad: GLUquadric) -> None:
    """Delete a quadric (nothing to free in Python)."""


def gluQuadricCallback(quad: GLUquadric, which: int, fn: Callable[[int], None] | None) -> None:
    """Set the GLU_ERROR callback, called with the GLU error code."""
    _quadric(quad, "gluQuadricCallback")
    if which != GLU_ERROR:
        quad._error(GLU_INVALID_ENUM)
        return
    quad.error_callback = fn


def gluQuadricNormals(quad: GLUquadric, normals: int) -> None:
    """GLU_SMOOTH, GLU_FLAT or GLU_NONE."""
    _quadric(quad, "gluQuadricNormals")
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.normals = int(normals)


def gluQuadricTexture(quad: GLUquadric, texture: bool) -> None:
    """Generate texture coordinates or not."""
    _quadric(quad, "gluQuadricTexture")
    quad.texture = bool(texture)


def gluQuadricOrientation(quad: GLUquadric, orientation: int) -> None:
    """GLU_OUTSIDE or GLU_INSIDE."""
    _quadric(quad, "gluQuadricOrientation")
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricDrawStyle(quad: GLUquadric, draw_style: int) -> None:
    """GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT."""
    _quadric(quad, "gluQuadricDrawStyle")
    if draw_style not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        quad._error(GLU_INVALID_ENUM)
        return
    quad.draw_style = int(draw_style)


#: tessellations by (generator, its arguments, quadric state, current normal): the
#: generators cache theirs too, but a legacy program draws many quadrics a frame
_TESSELLATIONS: dict[tuple, list] = {}


def _draw(quad: GLUquadric, build: Callable[..., list], *args) -> None:
    """Tessellate ``build(*args)`` with the quadric's state and the current normal, then draw."""
    t = tracker()
    _quadric(quad, "a GLU quadric")
    normal = tuple(t.current_normal)
    key: tuple | None = (build, args, quad.normals, quad.orientation, quad.texture, quad.draw_style, normal)
    try:
        prims = _TESSELLATIONS.get(key)
    except TypeError:  # an argument numpy cannot hash (a 0-d array): no cache
        prims = key = None
    if prims is None:
        try:
            prims = build(*args, normals=quad.normals, orientation=quad.orientation, texture=quad.texture,
                          draw_style=quad.draw_style, current_normal=normal)
        except ValueError:
            quad._error(GLU_INVALID_VALUE)
            return
        prims = tuple(prims)  # immutable: the tracker knows the same tuple for the same shape
        if key is not None:
            if len(_TESSELLATIONS) > 64:
                _TESSELLATIONS.clear()
            _TESSELLATIONS[key] = prims
    if t.lists.intercept(t.draw_primitives, (prims,)):  # compiled with this tessellation
        return
    try:
        t.draw_primitives(prims)
    except GLError as error:  # e.g. called between glBegin and glEnd
        t.record_error(error)


def gluSphere(quad: GLUquadric, radius: float, slices: int, stacks: int) -> None:
    """A sphere around the z axis, centred at the origin."""
    _draw(quad, shapes.sphere, radius, slices, stacks)


def gluCylinder(quad: GLUquadric, base: float, top: float, height: float,
                slices: int, stacks: int) -> None:
    """A (truncated) cone along +z from z=0 (radius base) to z=height (radius top)."""
    _draw(quad, shapes.cylinder, base, top, height, slices, stacks)


def gluDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int) -> None:
    """A disk in the z=0 plane."""
    _draw(quad, shapes.disk, inner, outer, slices, loops)


def gluPartialDisk(quad: GLUquadric, inner: float, outer: float, slices: int, loops: int,
                   start: float, sweep: float) -> None:
    """A disk sector; angles in degrees, clockwise from +y (libGLU's convention)."""
    _draw(quad, shapes.partial_disk, inner, outer, slices, loops, start, sweep)
