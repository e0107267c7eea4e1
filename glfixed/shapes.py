"""Geometry of the GLU quadrics and the GLUT shapes, tessellated like the system libraries.

Every generator returns a list of :class:`Primitive`, one per glBegin/glEnd group
(or per glDrawArrays/glDrawElements call) the real library issues, in the same
order, with the same vertices, normals and texture coordinates:

- the quadrics (:func:`sphere`, :func:`cylinder`, :func:`disk`, :func:`partial_disk`)
  follow SGI/Mesa libGLU 9.0 ``libutil/quad.c``, including its float/double
  rounding, its sin/cos tables, its use of GL_QUAD_STRIP and GL_TRIANGLE_FAN and
  the vertices that inherit the normal current before the call;
- the GLUT shapes follow freeglut 3.4 ``fg_geometry.c`` and ``fg_teapot.c``:
  vertex arrays drawn as triangle strips, triangles, line strips and loops.

Pure numpy: no GL, no tracker.  Results are cached; their arrays are read-only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from glfixed.constants import (
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_LINES,
    GL_POINTS,
    GL_QUAD_STRIP,
    GL_TRIANGLE_FAN,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLES,
)
from glfixed.constants import (
    GLU_FILL,
    GLU_FLAT,
    GLU_INSIDE,
    GLU_LINE,
    GLU_NONE,
    GLU_OUTSIDE,
    GLU_POINT,
    GLU_SILHOUETTE,
    GLU_SMOOTH,
)

__all__ = [
    "Primitive", "sphere", "cylinder", "disk", "partial_disk",
    "solid_sphere", "wire_sphere", "solid_cone", "wire_cone",
    "solid_cylinder", "wire_cylinder", "solid_torus", "wire_torus",
    "solid_cube", "wire_cube", "solid_tetrahedron", "wire_tetrahedron",
    "solid_octahedron", "wire_octahedron", "solid_dodecahedron", "wire_dodecahedron",
    "solid_icosahedron", "wire_icosahedron", "solid_rhombic_dodecahedron",
    "wire_rhombic_dodecahedron", "solid_teapot", "wire_teapot",
    "solid_sierpinski_sponge", "wire_sierpinski_sponge",
]

Normal = tuple[float, float, float]
_PI = 3.14159265358979323846
CACHE_SIZE = 240  # libGLU clamps slices/stacks to CACHE_SIZE - 1
_NO_NORMAL = (0.0, 0.0, 1.0)  # cache key where the current normal cannot matter


@dataclass(frozen=True)
class Primitive:
    """One glBegin(mode) ... glEnd() group: float32 arrays, one row per vertex.

    ``normal`` / ``texcoord`` / ``color`` None: every vertex takes the current value.
    """

    mode: int
    position: np.ndarray  # (N, 3) float32
    normal: np.ndarray | None  # (N, 3) float32
    texcoord: np.ndarray | None  # (N, 2) float32
    color: np.ndarray | None = None  # (N, 4) float32 (a display list's glColor calls)

    def __len__(self) -> int:
        return len(self.position)


def _f(x: float) -> float:
    """Round to float32 (a C ``GLfloat`` assignment or float-only operation)."""
    return float(np.float32(x))


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


class _Emitter:
    """Records glBegin/glNormal3f/glTexCoord2f/glVertex3f calls with GL's current-value rules."""

    def __init__(self, current_normal: Normal) -> None:
        self.prims: list[Primitive] = []
        self._normal = tuple(float(c) for c in current_normal)
        self._normal_set = False
        self._tex = (0.0, 0.0)
        self._tex_set = False
        self._mode = -1
        self._pos: list[tuple[float, float, float]] = []
        self._nrm: list[tuple[float, float, float]] = []
        self._tc: list[tuple[float, float]] = []
        self._any_n = False
        self._any_t = False

    def n(self, x: float, y: float, z: float) -> None:
        self._normal = (x, y, z)
        self._normal_set = True

    def t(self, s: float, t: float) -> None:
        self._tex = (s, t)
        self._tex_set = True

    def begin(self, mode: int) -> None:
        self._mode = mode
        self._pos, self._nrm, self._tc = [], [], []
        self._any_n = self._normal_set
        self._any_t = self._tex_set

    def v(self, x: float, y: float, z: float) -> None:
        self._pos.append((x, y, z))
        self._nrm.append(self._normal)
        self._tc.append(self._tex)
        self._any_n = self._any_n or self._normal_set
        self._any_t = self._any_t or self._tex_set

    def end(self) -> None:
        if not self._pos:
            return
        pos = _frozen(np.array(self._pos, dtype=np.float32))
        nrm = _frozen(np.array(self._nrm, dtype=np.float32)) if self._any_n else None
        # texture coordinates are only ever emitted for every vertex or for none
        tc = _frozen(np.array(self._tc, dtype=np.float32)) if self._any_t else None
        self.prims.append(Primitive(self._mode, pos, nrm, tc))


def _check_quadric(normals: int, orientation: int, draw_style: int) -> None:
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        raise ValueError(f"bad normals {normals}")
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        raise ValueError(f"bad orientation {orientation}")
    if draw_style not in (GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT):
        raise ValueError(f"bad draw style {draw_style}")


def _sin_f(angles: list[float]) -> list[float]:
    return [_f(math.sin(a)) for a in angles]


def _cos_f(angles: list[float]) -> list[float]:
    return [_f(math.cos(a)) for a in angles]


# -- GLU quadrics ---------------------------------------------------------------------------
#
# Where libGLU reads a table it did not fill (GLU_FLAT with GLU_POINT, or GLU_FLAT with
# GLU_SILHOUETTE on the sphere and cylinder), it reads uninitialised stack memory; here
# those tables hold the GLU_SMOOTH values instead.


def sphere(radius: float, slices: int, stacks: int, normals: int = GLU_SMOOTH,
           orientation: int = GLU_OUTSIDE, texture: bool = False, draw_style: int = GLU_FILL,
           current_normal: Normal = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """gluSphere: a sphere around the z axis; raises ValueError where libGLU reports GLU_INVALID_VALUE."""
    _check_quadric(normals, orientation, draw_style)
    # only GLU_FLAT spheres have vertices that inherit the current normal
    cur = tuple(float(c) for c in current_normal) if normals == GLU_FLAT else _NO_NORMAL
    return list(_sphere(float(radius), int(slices), int(stacks), normals, orientation,
                        bool(texture), draw_style, cur))


@lru_cache(maxsize=16)
def _sphere(radius, slices, stacks, normals, orientation, texture, style, cur):
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if stacks >= CACHE_SIZE:
        stacks = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        raise ValueError("gluSphere: invalid value")
    smooth, flat, outside = normals == GLU_SMOOTH, normals == GLU_FLAT, orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0

    a1 = [_f(2 * _PI * i / slices) for i in range(slices)]
    sin1a = _sin_f(a1)
    cos1a = _cos_f(a1)
    sin2a, cos2a = sin1a, cos1a
    b1 = [_f(_PI * j / stacks) for j in range(stacks + 1)]
    sin2b = [sign * s for s in _sin_f(b1)]
    cos2b = [sign * c for c in _cos_f(b1)]
    sin1b = [_f(radius * math.sin(a)) for a in b1]
    cos1b = [_f(radius * math.cos(a)) for a in b1]
    sin1b[0] = 0.0
    sin1b[stacks] = 0.0
    a3 = [_f(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    sin3a = _sin_f(a3)
    cos3a = _cos_f(a3)
    b3 = [_f(_PI * (j - 0.5) / stacks) for j in range(stacks + 1)]
    sin3b = [sign * s for s in _sin_f(b3)]
    cos3b = [sign * c for c in _cos_f(b3)]
    for tab in (sin1a, cos1a, sin3a, cos3a):
        tab.append(tab[0])

    def tex(i: int, j: int) -> None:
        if texture:
            e.t(1 - _f(i / slices), 1 - _f(j / stacks))

    e = _Emitter(cur)
    if style == GLU_FILL:
        if not texture:
            start, finish = 1, stacks - 1
            # low end (j == 0) as a fan
            st2, z_high = sin1b[1], cos1b[1]
            st3 = ct3 = 0.0
            if flat:
                st3, ct3 = sin3b[1], cos3b[1]
            elif smooth:
                st3, ct3 = sin2b[1], cos2b[1]
                e.n(sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0])
            e.begin(GL_TRIANGLE_FAN)
            e.v(0.0, 0.0, radius)
            order = range(slices, -1, -1) if outside else range(slices + 1)
            for i in order:
                if smooth:
                    e.n(sin2a[i] * st3, cos2a[i] * st3, ct3)
                elif flat:
                    if outside and i != slices:
                        e.n(sin3a[i + 1] * st3, cos3a[i + 1] * st3, ct3)
                    elif not outside:
                        e.n(sin3a[i] * st3, cos3a[i] * st3, ct3)
                e.v(st2 * sin1a[i], st2 * cos1a[i], z_high)
            e.end()
            # high end (j == stacks - 1) as a fan
            st2, z_high = sin1b[stacks - 1], cos1b[stacks - 1]
            if flat:
                st3, ct3 = sin3b[stacks], cos3b[stacks]
            elif smooth:
                st3, ct3 = sin2b[stacks - 1], cos2b[stacks - 1]
                # libGLU indexes the slice table with `stacks` here (past its end if stacks > slices)
                s2a = sin2a[stacks] if stacks <= slices else 0.0
                c2a = cos2a[stacks] if stacks <= slices else 0.0
                e.n(s2a * sin2b[stacks], c2a * sin2b[stacks], cos2b[stacks])
            e.begin(GL_TRIANGLE_FAN)
            e.v(0.0, 0.0, -radius)
            order = range(slices + 1) if outside else range(slices, -1, -1)
            for i in order:
                if smooth:
                    e.n(sin2a[i] * st3, cos2a[i] * st3, ct3)
                elif flat:
                    if outside:
                        e.n(sin3a[i] * st3, cos3a[i] * st3, ct3)
                    elif i != slices:
                        e.n(sin3a[i + 1] * st3, cos3a[i + 1] * st3, ct3)
                e.v(st2 * sin1a[i], st2 * cos1a[i], z_high)
            e.end()
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            z_low, z_high = cos1b[j], cos1b[j + 1]
            st1, st2 = sin1b[j], sin1b[j + 1]
            st3 = ct3 = st4 = ct4 = 0.0
            if flat:
                st4, ct4 = sin3b[j + 1], cos3b[j + 1]
            elif smooth:
                if outside:
                    st3, ct3, st4, ct4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
                else:
                    st3, ct3, st4, ct4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
            e.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                if smooth:
                    e.n(sin2a[i] * st3, cos2a[i] * st3, ct3)
                if outside:
                    tex(i, j + 1)
                    e.v(st2 * sin1a[i], st2 * cos1a[i], z_high)
                else:
                    tex(i, j)
                    e.v(st1 * sin1a[i], st1 * cos1a[i], z_low)
                if smooth:
                    e.n(sin2a[i] * st4, cos2a[i] * st4, ct4)
                elif flat:
                    e.n(sin3a[i] * st4, cos3a[i] * st4, ct4)
                if outside:
                    tex(i, j)
                    e.v(st1 * sin1a[i], st1 * cos1a[i], z_low)
                else:
                    tex(i, j + 1)
                    e.v(st2 * sin1a[i], st2 * cos1a[i], z_high)
            e.end()
    elif style == GLU_POINT:
        e.begin(GL_POINTS)
        for j in range(stacks + 1):
            st1, ct1 = sin1b[j], cos1b[j]
            st2, ct2 = sin2b[j], cos2b[j]
            for i in range(slices):
                if normals != GLU_NONE:
                    e.n(sin2a[i] * st2, cos2a[i] * st2, ct2)
                tex(i, j)
                e.v(st1 * sin1a[i], st1 * cos1a[i], ct1)
        e.end()
    else:  # GLU_LINE and GLU_SILHOUETTE draw the same wireframe
        for j in range(1, stacks):
            st1, ct1 = sin1b[j], cos1b[j]
            st2, ct2 = sin2b[j], cos2b[j]
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                if flat:
                    e.n(sin3a[i] * st2, cos3a[i] * st2, ct2)
                elif smooth:
                    e.n(sin2a[i] * st2, cos2a[i] * st2, ct2)
                tex(i, j)
                e.v(st1 * sin1a[i], st1 * cos1a[i], ct1)
            e.end()
        for i in range(slices):
            st1, ct1 = sin1a[i], cos1a[i]
            st2, ct2 = sin2a[i], cos2a[i]
            e.begin(GL_LINE_STRIP)
            for j in range(stacks + 1):
                if flat:
                    e.n(st2 * sin3b[j], ct2 * sin3b[j], cos3b[j])
                elif smooth:
                    e.n(st2 * sin2b[j], ct2 * sin2b[j], cos2b[j])
                tex(i, j)
                e.v(st1 * sin1b[j], ct1 * sin1b[j], cos1b[j])
            e.end()
    return tuple(e.prims)


def cylinder(base: float, top: float, height: float, slices: int, stacks: int,
             normals: int = GLU_SMOOTH, orientation: int = GLU_OUTSIDE, texture: bool = False,
             draw_style: int = GLU_FILL, current_normal: Normal = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """gluCylinder: along +z from radius ``base`` at z=0 to ``top`` at z=height."""
    _check_quadric(normals, orientation, draw_style)
    # every vertex gets its own normal (or none at all): the current one never leaks in
    return list(_cylinder(float(base), float(top), float(height), int(slices), int(stacks),
                          normals, orientation, bool(texture), draw_style, _NO_NORMAL))


@lru_cache(maxsize=16)
def _cylinder(base, top, height, slices, stacks, normals, orientation, texture, style, cur):
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        raise ValueError("gluCylinder: invalid value")
    delta_r = _f(base - top)
    length = _f(math.sqrt(_f(delta_r * delta_r) + height * height))
    if length == 0.0:
        raise ValueError("gluCylinder: zero length")
    smooth, flat, outside = normals == GLU_SMOOTH, normals == GLU_FLAT, orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0
    z_normal = _f(delta_r / length)
    xy_ratio = _f(height / length)

    a = [_f(2 * _PI * i / slices) for i in range(slices)]
    sin_c = _sin_f(a)
    cos_c = _cos_f(a)
    sin2 = [_f(sign * xy_ratio * math.sin(x)) for x in a]
    cos2 = [_f(sign * xy_ratio * math.cos(x)) for x in a]
    a3 = [_f(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    sin3 = [_f(sign * xy_ratio * math.sin(x)) for x in a3]
    cos3 = [_f(sign * xy_ratio * math.cos(x)) for x in a3]
    for tab in (sin_c, cos_c, sin2, cos2, sin3, cos3):
        tab.append(tab[0])

    def radius_at(j: int) -> float:
        return _f(base - _f(delta_r * _f(j / stacks)))

    def z_at(j: int) -> float:
        return _f(j * height / stacks)

    def tex(i: int, j: int) -> None:
        if texture:
            e.t(1 - _f(i / slices), _f(j / stacks))

    def ring_normal(i: int) -> None:
        if flat:
            e.n(sin3[i], cos3[i], z_normal)
        elif smooth:
            e.n(sin2[i], cos2[i], z_normal)

    def ring(j: int) -> None:
        z_low, r_low = z_at(j), radius_at(j)
        e.begin(GL_LINE_STRIP)
        for i in range(slices + 1):
            ring_normal(i)
            tex(i, j)
            e.v(r_low * sin_c[i], r_low * cos_c[i], z_low)
        e.end()

    e = _Emitter(cur)
    if style == GLU_FILL:
        for j in range(stacks):
            z_low, z_high = z_at(j), z_at(j + 1)
            r_low, r_high = radius_at(j), radius_at(j + 1)
            e.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                ring_normal(i)
                if outside:
                    tex(i, j)
                    e.v(r_low * sin_c[i], r_low * cos_c[i], z_low)
                    tex(i, j + 1)
                    e.v(r_high * sin_c[i], r_high * cos_c[i], z_high)
                else:
                    tex(i, j + 1)
                    e.v(r_high * sin_c[i], r_high * cos_c[i], z_high)
                    tex(i, j)
                    e.v(r_low * sin_c[i], r_low * cos_c[i], z_low)
            e.end()
    elif style == GLU_POINT:
        e.begin(GL_POINTS)
        for i in range(slices):
            if normals != GLU_NONE:
                e.n(sin2[i], cos2[i], z_normal)
            for j in range(stacks + 1):
                r_low = radius_at(j)
                tex(i, j)
                e.v(r_low * sin_c[i], r_low * cos_c[i], z_at(j))
        e.end()
    else:
        if style == GLU_LINE:
            for j in range(1, stacks):
                ring(j)
        ring(0)
        ring(stacks)
        for i in range(slices):
            if normals != GLU_NONE:
                e.n(sin2[i], cos2[i], 0.0)
            e.begin(GL_LINE_STRIP)
            for j in range(stacks + 1):
                r_low = radius_at(j)
                tex(i, j)
                e.v(r_low * sin_c[i], r_low * cos_c[i], z_at(j))
            e.end()
    return tuple(e.prims)


def disk(inner: float, outer: float, slices: int, loops: int, normals: int = GLU_SMOOTH,
         orientation: int = GLU_OUTSIDE, texture: bool = False, draw_style: int = GLU_FILL,
         current_normal: Normal = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """gluDisk: a full disk in z=0 (libGLU draws it as a 360-degree partial disk)."""
    return partial_disk(inner, outer, slices, loops, 0.0, 360.0, normals, orientation,
                        texture, draw_style, current_normal)


def partial_disk(inner: float, outer: float, slices: int, loops: int, start: float,
                 sweep: float, normals: int = GLU_SMOOTH, orientation: int = GLU_OUTSIDE,
                 texture: bool = False, draw_style: int = GLU_FILL,
                 current_normal: Normal = (0.0, 0.0, 1.0)) -> list[Primitive]:
    """gluPartialDisk: angles in degrees, measured clockwise from +y."""
    _check_quadric(normals, orientation, draw_style)
    # the disk sets its one normal before any vertex: the current one never leaks in
    return list(_partial_disk(float(inner), float(outer), int(slices), int(loops), float(start),
                              float(sweep), normals, orientation, bool(texture), draw_style,
                              _NO_NORMAL))


@lru_cache(maxsize=16)
def _partial_disk(inner, outer, slices, loops, start, sweep, normals, orientation, texture,
                  style, cur):
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        raise ValueError("gluPartialDisk: invalid value")
    if sweep < -360.0:
        sweep = 360.0  # sic: libGLU maps a sweep below -360 to +360
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta_r = _f(outer - inner)
    outside = orientation == GLU_OUTSIDE

    offset = _f(start / 180.0 * _PI)
    angles = [_f(offset + ((_PI * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    sin_c = _sin_f(angles)
    cos_c = _cos_f(angles)
    if full:
        sin_c[slices] = sin_c[0]
        cos_c[slices] = cos_c[0]

    def radius_at(j: int) -> float:
        return _f(outer - _f(delta_r * _f(j / loops)))

    def tex_scale(r: float) -> float:
        return _f(r / outer / 2)

    def vert(r: float, tl: float, i: int) -> None:
        if texture:
            e.t(_f(tl * sin_c[i]) + 0.5, _f(tl * cos_c[i]) + 0.5)
        e.v(r * sin_c[i], r * cos_c[i], 0.0)

    e = _Emitter(cur)
    if normals != GLU_NONE:
        e.n(0.0, 0.0, 1.0 if outside else -1.0)

    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            e.begin(GL_TRIANGLE_FAN)
            if texture:
                e.t(0.5, 0.5)
            e.v(0.0, 0.0, 0.0)
            r_low = _f(outer - _f(delta_r * _f((loops - 1) / loops)))
            t_low = tex_scale(r_low) if texture else 0.0
            for i in (range(slices, -1, -1) if outside else range(slices + 1)):
                vert(r_low, t_low, i)
            e.end()
        else:
            finish = loops
        for j in range(finish):
            r_low, r_high = radius_at(j), radius_at(j + 1)
            t_low, t_high = tex_scale(r_low), tex_scale(r_high)
            e.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                if outside:
                    vert(r_low, t_low, i)
                    vert(r_high, t_high, i)
                else:
                    vert(r_high, t_high, i)
                    vert(r_low, t_low, i)
            e.end()
    elif style == GLU_POINT:
        e.begin(GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                r_low = radius_at(j)
                vert(r_low, tex_scale(r_low), i)
        e.end()
    elif style == GLU_LINE:
        if inner == outer:
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                if texture:
                    e.t(_f(sin_c[i] / 2) + 0.5, _f(cos_c[i] / 2) + 0.5)
                e.v(inner * sin_c[i], inner * cos_c[i], 0.0)
            e.end()
        else:
            for j in range(loops + 1):
                r_low = radius_at(j)
                t_low = tex_scale(r_low)
                e.begin(GL_LINE_STRIP)
                for i in range(slices + 1):
                    vert(r_low, t_low, i)
                e.end()
            for i in range(slices2):
                e.begin(GL_LINE_STRIP)
                for j in range(loops + 1):
                    r_low = radius_at(j)
                    vert(r_low, tex_scale(r_low), i)
                e.end()
    else:  # GLU_SILHOUETTE
        if sweep < 360.0:
            for i in (0, slices):
                e.begin(GL_LINE_STRIP)
                for j in range(loops + 1):
                    r_low = radius_at(j)
                    vert(r_low, tex_scale(r_low), i)
                e.end()
        for j in (0, loops):
            r_low = radius_at(j)
            t_low = tex_scale(r_low)
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                vert(r_low, t_low, i)
            e.end()
            if inner == outer:
                break
    return tuple(e.prims)


# -- freeglut 3 -------------------------------------------------------------------------------


def _indexed(mode: int, verts: np.ndarray, norms: np.ndarray, idx, texcs: np.ndarray | None = None) -> Primitive:
    idx = np.asarray(idx, dtype=np.intp)
    tc = _frozen(texcs[idx].copy()) if texcs is not None else None
    return Primitive(mode, _frozen(verts[idx].copy()), _frozen(norms[idx].copy()), tc)


def _circle_table(n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """fghCircleTable: |n|+1 float32 samples; a negative n runs the circle backwards."""
    size = abs(n)
    angle = np.float32((1 if half else 2) * np.float32(math.pi)) / np.float32(n if n != 0 else 1)
    sint = np.zeros(size + 1, np.float32)
    cost = np.zeros(size + 1, np.float32)
    cost[0] = 1.0
    for i in range(1, size):
        a = float(np.float32(angle * np.float32(i)))
        sint[i] = math.sin(a)
        cost[i] = math.cos(a)
    if half:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _glut_sphere_arrays(radius: float, slices: int, stacks: int):
    r = np.float32(radius)
    sint1, cost1 = _circle_table(-slices, False)
    sint2, cost2 = _circle_table(stacks, True)
    x = np.outer(sint2[1:stacks], cost1[:slices]).astype(np.float32)
    y = np.outer(sint2[1:stacks], sint1[:slices]).astype(np.float32)
    z = np.repeat(cost2[1:stacks, None], slices, axis=1)
    ring_n = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    norms = np.concatenate([[[0, 0, 1]], ring_n, [[0, 0, -1]]]).astype(np.float32)
    verts = np.concatenate([[[0, 0, r]], ring_n * r, [[0, 0, -r]]]).astype(np.float32)
    return verts, norms


@lru_cache(maxsize=32)
def _glut_sphere(radius: float, slices: int, stacks: int, wire: bool):
    if slices == 0 or stacks < 2:
        return ()
    verts, norms = _glut_sphere_arrays(radius, slices, stacks)
    nvert = len(verts)
    prims = []
    if wire:
        for i in range(slices):
            idx = [0] + [1 + i + j * slices for j in range(stacks - 1)] + [nvert - 1]
            prims.append(_indexed(GL_LINE_STRIP, verts, norms, idx))
        for i in range(stacks - 1):
            prims.append(_indexed(GL_LINE_LOOP, verts, norms, [1 + i * slices + j for j in range(slices)]))
        return tuple(prims)
    strip = []
    for j in range(slices):
        strip += [j + 1, 0]
    strip += [1, 0]
    prims.append(strip)
    for i in range(stacks - 2):
        off = 1 + i * slices
        strip = []
        for j in range(slices):
            strip += [off + j + slices, off + j]
        strip += [off + slices, off]
        prims.append(strip)
    off = 1 + (stacks - 2) * slices
    strip = []
    for j in range(slices):
        strip += [nvert - 1, off + j]
    strip += [nvert - 1, off]
    prims.append(strip)
    return tuple(_indexed(GL_TRIANGLE_STRIP, verts, norms, s) for s in prims)


def solid_sphere(radius: float, slices: int, stacks: int) -> list[Primitive]:
    """glutSolidSphere: one triangle strip per stack."""
    return list(_glut_sphere(float(np.float32(radius)), int(slices), int(stacks), False))


def wire_sphere(radius: float, slices: int, stacks: int) -> list[Primitive]:
    """glutWireSphere: a line strip per slice, then a line loop per inner stack."""
    return list(_glut_sphere(float(np.float32(radius)), int(slices), int(stacks), True))


def _glut_cone_arrays(base: float, height: float, slices: int, stacks: int):
    f32 = np.float32
    b, h = f32(base), f32(height)
    z, r = f32(0.0), b
    z_step = f32(h / f32(stacks))
    r_step = f32(b / f32(stacks))
    hyp = math.sqrt(float(f32(f32(h * h) + f32(b * b))))
    cosn = f32(float(h) / hyp)
    sinn = f32(float(b) / hyp)
    sint, cost = _circle_table(-slices, False)
    verts = [[0.0, 0.0, 0.0]]
    norms = [[0.0, 0.0, -1.0]]
    for j in range(slices):
        verts.append([cost[j] * r, sint[j] * r, z])
        norms.append([0.0, 0.0, -1.0])
    for _ in range(stacks + 1):
        for j in range(slices):
            verts.append([cost[j] * r, sint[j] * r, z])
            norms.append([cost[j] * cosn, sint[j] * cosn, sinn])
        z = f32(z + z_step)
        r = f32(r - r_step)
    return np.array(verts, np.float32), np.array(norms, np.float32)


@lru_cache(maxsize=32)
def _glut_cone(base: float, height: float, slices: int, stacks: int, wire: bool):
    if slices == 0 or stacks < 1:
        return ()
    verts, norms = _glut_cone_arrays(base, height, slices, stacks)
    if wire:
        slice_idx = []
        for i in range(slices):
            slice_idx += [1 + i + slices, 1 + i + (stacks + 1) * slices]
        prims = [_indexed(GL_LINES, verts, norms, slice_idx)]
        for i in range(stacks):
            off = 1 + (i + 1) * slices
            prims.append(_indexed(GL_LINE_LOOP, verts, norms, [off + j for j in range(slices)]))
        return tuple(prims)
    strips = [[v for j in range(slices) for v in (0, j + 1)] + [0, 1]]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        strips.append([v for j in range(slices) for v in (off + j, off + j + slices)] + [off, off + slices])
    return tuple(_indexed(GL_TRIANGLE_STRIP, verts, norms, s) for s in strips)


def solid_cone(base: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutSolidCone: base disk strip, then one strip per stack."""
    return list(_glut_cone(float(base), float(height), int(slices), int(stacks), False))


def wire_cone(base: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutWireCone: GL_LINES along the slices, then a loop per stack."""
    return list(_glut_cone(float(base), float(height), int(slices), int(stacks), True))


def _glut_cylinder_arrays(radius: float, height: float, slices: int, stacks: int):
    f32 = np.float32
    radf = f32(radius)
    z_step = f32(f32(height) / f32(stacks))
    sint, cost = _circle_table(-slices, False)
    verts = [[0.0, 0.0, 0.0]]
    norms = [[0.0, 0.0, -1.0]]
    z = f32(0.0)
    for j in range(slices):
        verts.append([cost[j] * radf, sint[j] * radf, z])
        norms.append([0.0, 0.0, -1.0])
    for _ in range(stacks + 1):
        for j in range(slices):
            verts.append([cost[j] * radf, sint[j] * radf, z])
            norms.append([cost[j], sint[j], 0.0])
        z = f32(z + z_step)
    z = f32(z - z_step)
    for j in range(slices):
        verts.append([cost[j] * radf, sint[j] * radf, z])
        norms.append([0.0, 0.0, 1.0])
    verts.append([0.0, 0.0, f32(height)])
    norms.append([0.0, 0.0, 1.0])
    return np.array(verts, np.float32), np.array(norms, np.float32)


@lru_cache(maxsize=32)
def _glut_cylinder(radius: float, height: float, slices: int, stacks: int, wire: bool):
    if slices == 0 or stacks < 1:
        return ()
    verts, norms = _glut_cylinder_arrays(radius, height, slices, stacks)
    nvert = len(verts)
    if wire:
        slice_idx = []
        for i in range(slices):
            slice_idx += [1 + i + slices, 1 + i + (stacks + 1) * slices]
        prims = [_indexed(GL_LINES, verts, norms, slice_idx)]
        for i in range(stacks + 1):
            off = 1 + (i + 1) * slices
            prims.append(_indexed(GL_LINE_LOOP, verts, norms, [off + j for j in range(slices)]))
        return tuple(prims)
    strips = [[v for j in range(slices) for v in (0, j + 1)] + [0, 1]]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        strips.append([v for j in range(slices) for v in (off + j, off + j + slices)] + [off, off + slices])
    off = 1 + (stacks + 2) * slices
    strips.append([v for j in range(slices) for v in (off + j, nvert - 1)] + [off, nvert - 1])
    return tuple(_indexed(GL_TRIANGLE_STRIP, verts, norms, s) for s in strips)


def solid_cylinder(radius: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutSolidCylinder (freeglut extension)."""
    return list(_glut_cylinder(float(radius), float(height), int(slices), int(stacks), False))


def wire_cylinder(radius: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutWireCylinder (freeglut extension)."""
    return list(_glut_cylinder(float(radius), float(height), int(slices), int(stacks), True))


@lru_cache(maxsize=32)
def _glut_torus(inner: float, outer: float, sides: int, rings: int, wire: bool):
    if sides < 2 or rings < 2:
        return ()
    ir, orad = np.float32(inner), np.float32(outer)
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    ring_r = (orad + cphi[:sides] * ir).astype(np.float32)  # per side
    verts = np.empty((rings, sides, 3), np.float32)
    norms = np.empty((rings, sides, 3), np.float32)
    verts[..., 0] = np.outer(cpsi[:rings], ring_r)
    verts[..., 1] = np.outer(spsi[:rings], ring_r)
    verts[..., 2] = (sphi[:sides] * ir)[None, :]
    norms[..., 0] = np.outer(cpsi[:rings], cphi[:sides])
    norms[..., 1] = np.outer(spsi[:rings], cphi[:sides])
    norms[..., 2] = sphi[:sides][None, :]
    verts = verts.reshape(-1, 3)
    norms = norms.reshape(-1, 3)
    prims = []
    if wire:
        for j in range(rings):
            prims.append(_indexed(GL_LINE_LOOP, verts, norms, [j * sides + i for i in range(sides)]))
        for i in range(sides):
            prims.append(_indexed(GL_LINE_LOOP, verts, norms, [j * sides + i for j in range(rings)]))
        return tuple(prims)
    for i in range(sides):
        ioff = -i if i == sides - 1 else 1
        strip = []
        for j in range(rings):
            strip += [j * sides + i, j * sides + i + ioff]
        strip += [i, i + ioff]
        prims.append(_indexed(GL_TRIANGLE_STRIP, verts, norms, strip))
    return tuple(prims)


def solid_torus(inner: float, outer: float, sides: int, rings: int) -> list[Primitive]:
    """glutSolidTorus: one triangle strip per side, around the rings."""
    return list(_glut_torus(float(inner), float(outer), int(sides), int(rings), False))


def wire_torus(inner: float, outer: float, sides: int, rings: int) -> list[Primitive]:
    """glutWireTorus: a line loop per ring, then one per side."""
    return list(_glut_torus(float(inner), float(outer), int(sides), int(rings), True))


# Polyhedra: vertex table, per-face unit normals, per-face vertex indices (freeglut's data).
_CUBE_V = [[.5, .5, .5], [-.5, .5, .5], [-.5, -.5, .5], [.5, -.5, .5],
           [.5, -.5, -.5], [.5, .5, -.5], [-.5, .5, -.5], [-.5, -.5, -.5]]
_CUBE_N = [[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]]
_CUBE_VI = [[0, 1, 2, 3], [0, 3, 4, 5], [0, 5, 6, 1], [1, 6, 7, 2], [7, 4, 3, 2], [4, 7, 6, 5]]

_X, _Z = 0.61803398875, 1.61803398875
_DODECA_V = [[0, _Z, _X], [-1, 1, 1], [-_X, 0, _Z], [_X, 0, _Z], [1, 1, 1], [0, _Z, -_X],
             [1, 1, -1], [_X, 0, -_Z], [-_X, 0, -_Z], [-1, 1, -1], [0, -_Z, _X], [1, -1, 1],
             [-1, -1, 1], [0, -_Z, -_X], [-1, -1, -1], [1, -1, -1], [_Z, -_X, 0], [_Z, _X, 0],
             [-_Z, _X, 0], [-_Z, -_X, 0]]
_A, _B = 0.525731112119, 0.850650808354
_DODECA_N = [[0, _A, _B], [0, _A, -_B], [0, -_A, _B], [0, -_A, -_B],
             [_B, 0, _A], [-_B, 0, _A], [_B, 0, -_A], [-_B, 0, -_A],
             [_A, _B, 0], [_A, -_B, 0], [-_A, _B, 0], [-_A, -_B, 0]]
_DODECA_VI = [[0, 1, 2, 3, 4], [5, 6, 7, 8, 9], [10, 11, 3, 2, 12], [13, 14, 8, 7, 15],
              [3, 11, 16, 17, 4], [2, 1, 18, 19, 12], [7, 6, 17, 16, 15], [8, 14, 19, 18, 9],
              [17, 6, 5, 0, 4], [16, 11, 10, 13, 15], [18, 1, 0, 5, 9], [19, 14, 13, 10, 12]]

_ICOSA_V = [[1.0, 0.0, 0.0],
            [0.447213595500, 0.894427191000, 0.0],
            [0.447213595500, 0.276393202252, 0.850650808354],
            [0.447213595500, -0.723606797748, 0.525731112119],
            [0.447213595500, -0.723606797748, -0.525731112119],
            [0.447213595500, 0.276393202252, -0.850650808354],
            [-0.447213595500, -0.894427191000, 0.0],
            [-0.447213595500, -0.276393202252, 0.850650808354],
            [-0.447213595500, 0.723606797748, 0.525731112119],
            [-0.447213595500, 0.723606797748, -0.525731112119],
            [-0.447213595500, -0.276393202252, -0.850650808354],
            [-1.0, 0.0, 0.0]]
_ICOSA_N = [[0.760845213037948, 0.470228201835026, 0.341640786498800],
            [0.760845213036861, -0.179611190632978, 0.552786404500000],
            [0.760845213033849, -0.581234022404097, 0.0],
            [0.760845213036861, -0.179611190632978, -0.552786404500000],
            [0.760845213037948, 0.470228201835026, -0.341640786498800],
            [0.179611190628666, 0.760845213037948, 0.552786404498399],
            [0.179611190634277, -0.290617011204044, 0.894427191000000],
            [0.179611190633958, -0.940456403667806, 0.0],
            [0.179611190634278, -0.290617011204044, -0.894427191000000],
            [0.179611190628666, 0.760845213037948, -0.552786404498399],
            [-0.179611190633958, 0.940456403667806, 0.0],
            [-0.179611190634277, 0.290617011204044, 0.894427191000000],
            [-0.179611190628666, -0.760845213037948, 0.552786404498399],
            [-0.179611190628666, -0.760845213037948, -0.552786404498399],
            [-0.179611190634277, 0.290617011204044, -0.894427191000000],
            [-0.760845213036861, 0.179611190632978, -0.552786404500000],
            [-0.760845213033849, 0.581234022404097, 0.0],
            [-0.760845213036861, 0.179611190632978, 0.552786404500000],
            [-0.760845213037948, -0.470228201835026, 0.341640786498800],
            [-0.760845213037948, -0.470228201835026, -0.341640786498800]]
_ICOSA_VI = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1], [1, 8, 2], [2, 7, 3],
             [3, 6, 4], [4, 10, 5], [5, 9, 1], [1, 9, 8], [2, 8, 7], [3, 7, 6], [4, 6, 10],
             [5, 10, 9], [11, 9, 10], [11, 8, 9], [11, 7, 8], [11, 6, 7], [11, 10, 6]]

_OCTA_V = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]]
_S3 = 0.577350269189
_OCTA_N = [[_S3, _S3, _S3], [_S3, _S3, -_S3], [_S3, -_S3, _S3], [_S3, -_S3, -_S3],
           [-_S3, _S3, _S3], [-_S3, _S3, -_S3], [-_S3, -_S3, _S3], [-_S3, -_S3, -_S3]]
_OCTA_VI = [[0, 1, 2], [0, 5, 1], [0, 2, 4], [0, 4, 5], [3, 2, 1], [3, 1, 5], [3, 4, 2], [3, 5, 4]]

_R2 = 0.707106781187
_RHOMBIC_V = [[0, 0, 1], [_R2, 0, .5], [0, _R2, .5], [-_R2, 0, .5], [0, -_R2, .5], [_R2, _R2, 0],
              [-_R2, _R2, 0], [-_R2, -_R2, 0], [_R2, -_R2, 0], [_R2, 0, -.5], [0, _R2, -.5],
              [-_R2, 0, -.5], [0, -_R2, -.5], [0, 0, -1]]
_Q = 0.353553390594
_RHOMBIC_N = [[_Q, _Q, .5], [-_Q, _Q, .5], [-_Q, -_Q, .5], [_Q, -_Q, .5], [0, 1, 0], [-1, 0, 0],
              [0, -1, 0], [1, 0, 0], [_Q, _Q, -.5], [-_Q, _Q, -.5], [-_Q, -_Q, -.5], [_Q, -_Q, -.5]]
_RHOMBIC_VI = [[0, 1, 5, 2], [0, 2, 6, 3], [0, 3, 7, 4], [0, 4, 8, 1], [5, 10, 6, 2], [6, 11, 7, 3],
               [7, 12, 8, 4], [8, 9, 5, 1], [5, 9, 13, 10], [6, 10, 13, 11], [7, 11, 13, 12],
               [8, 12, 13, 9]]

_T1, _T2, _T3, _T4 = 0.333333333333, 0.942809041582, 0.471404520791, 0.816496580928
_TETRA_V = [[1, 0, 0], [-_T1, _T2, 0], [-_T1, -_T3, _T4], [-_T1, -_T3, -_T4]]
_TETRA_N = [[-1, 0, 0], [_T1, -_T2, 0], [_T1, _T3, -_T4], [_T1, _T3, _T4]]
_TETRA_VI = [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]]

_DECOMPOSE = {3: None, 4: [0, 1, 2, 0, 2, 3], 5: [0, 1, 2, 0, 2, 4, 4, 2, 3]}

_POLYHEDRA = {
    "cube": (_CUBE_V, _CUBE_N, _CUBE_VI),
    "dodecahedron": (_DODECA_V, _DODECA_N, _DODECA_VI),
    "icosahedron": (_ICOSA_V, _ICOSA_N, _ICOSA_VI),
    "octahedron": (_OCTA_V, _OCTA_N, _OCTA_VI),
    "rhombic_dodecahedron": (_RHOMBIC_V, _RHOMBIC_N, _RHOMBIC_VI),
    "tetrahedron": (_TETRA_V, _TETRA_N, _TETRA_VI),
}


@lru_cache(maxsize=32)
def _polyhedron(name: str, scale: float, wire: bool):
    v, n, vi = _POLYHEDRA[name]
    v = np.array(v, np.float32)
    n = np.array(n, np.float32)
    k = len(vi[0])
    verts = v[np.array(vi).reshape(-1)]
    if scale != 1.0:
        verts = (verts * np.float32(scale)).astype(np.float32)
    norms = np.repeat(n, k, axis=0)
    if wire:
        return tuple(_indexed(GL_LINE_LOOP, verts, norms, range(f * k, f * k + k)) for f in range(len(vi)))
    decomp = _DECOMPOSE[k]
    if decomp is None:
        return (_indexed(GL_TRIANGLES, verts, norms, range(len(verts))),)
    idx = [f * k + d for f in range(len(vi)) for d in decomp]
    return (_indexed(GL_TRIANGLES, verts, norms, idx),)


def solid_cube(size: float = 1.0) -> list[Primitive]:
    """glutSolidCube: 12 triangles, two per face."""
    return list(_polyhedron("cube", float(np.float32(size)), False))


def wire_cube(size: float = 1.0) -> list[Primitive]:
    """glutWireCube: a line loop per face."""
    return list(_polyhedron("cube", float(np.float32(size)), True))


def solid_tetrahedron() -> list[Primitive]:
    return list(_polyhedron("tetrahedron", 1.0, False))


def wire_tetrahedron() -> list[Primitive]:
    return list(_polyhedron("tetrahedron", 1.0, True))


def solid_octahedron() -> list[Primitive]:
    return list(_polyhedron("octahedron", 1.0, False))


def wire_octahedron() -> list[Primitive]:
    return list(_polyhedron("octahedron", 1.0, True))


def solid_dodecahedron() -> list[Primitive]:
    return list(_polyhedron("dodecahedron", 1.0, False))


def wire_dodecahedron() -> list[Primitive]:
    return list(_polyhedron("dodecahedron", 1.0, True))


def solid_icosahedron() -> list[Primitive]:
    return list(_polyhedron("icosahedron", 1.0, False))


def wire_icosahedron() -> list[Primitive]:
    return list(_polyhedron("icosahedron", 1.0, True))


def solid_rhombic_dodecahedron() -> list[Primitive]:
    return list(_polyhedron("rhombic_dodecahedron", 1.0, False))


def wire_rhombic_dodecahedron() -> list[Primitive]:
    return list(_polyhedron("rhombic_dodecahedron", 1.0, True))


# -- teapot ---------------------------------------------------------------------------------

_TEAPOT_SOLID_SUBDIV = 8
_TEAPOT_WIRE_SUBDIV = 10


def _bernstein(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein values and derivatives at s/(n-1), float32 like fg_teapot.c."""
    f32 = np.float32
    b0 = np.zeros((n, 4), np.float32)
    b1 = np.zeros((n, 4), np.float32)
    for s in range(n):
        x = f32(f32(s) / f32(n - 1))
        ix = f32(f32(1) - x)
        t = f32(ix * ix)
        b0[s, 0], b1[s, 0] = f32(ix * t), f32(-3 * t)
        b0[s, 1], b1[s, 1] = f32(f32(3 * x) * t), f32(f32(3 * t) - f32(f32(6 * x) * ix))
        t = f32(x * x)
        b0[s, 2], b1[s, 2] = f32(f32(3 * t) * ix), f32(f32(f32(6 * x) * ix) - f32(3 * t))
        b0[s, 3], b1[s, 3] = f32(x * t), f32(3 * t)
    return b0, b1


def _eval_patch(cp: np.ndarray, b0: np.ndarray, b1: np.ndarray):
    """Vertices and unit normals on an n x n grid (row u, column v), float32 sums in C order."""
    n = len(b0)
    verts = np.zeros((n, n, 3), np.float32)
    tan1 = np.zeros((n, n, 3), np.float32)
    tan2 = np.zeros((n, n, 3), np.float32)
    for i in range(4):
        v0 = np.zeros((n, 3), np.float32)  # indexed by v
        v1 = np.zeros((n, 3), np.float32)
        for j in range(4):
            v0 = v0 + b0[:, j, None] * cp[i, j][None, :]
            v1 = v1 + b1[:, j, None] * cp[i, j][None, :]
        verts = verts + b0[:, i, None, None] * v0[None, :, :]
        tan1 = tan1 + b0[:, i, None, None] * v1[None, :, :]
        tan2 = tan2 + b1[:, i, None, None] * v0[None, :, :]
    nx = tan1[..., 1] * tan2[..., 2] - tan1[..., 2] * tan2[..., 1]
    ny = tan1[..., 2] * tan2[..., 0] - tan1[..., 0] * tan2[..., 2]
    nz = tan1[..., 0] * tan2[..., 1] - tan1[..., 1] * tan2[..., 0]
    norms = np.stack([nx, ny, nz], axis=-1).astype(np.float32)
    length = np.sqrt((nx * nx + ny * ny + nz * nz).astype(np.float64)).astype(np.float32)
    with np.errstate(invalid="ignore", divide="ignore"):
        norms = (norms / length[..., None]).astype(np.float32)
    return verts.reshape(-1, 3), norms.reshape(-1, 3)


def _rot_or_reflect(flag: int, vals: np.ndarray, n: int) -> list[np.ndarray]:
    """The copies fg_teapot.c makes of one patch: 4 rotations about y, or 2 reflections in z."""
    x, y, z = vals[:, 0], vals[:, 1], vals[:, 2]
    if flag == 4:
        return [vals, np.stack([z, y, -x], 1), np.stack([-x, y, -z], 1), np.stack([-z, y, x], 1)]
    flipped = vals.reshape(n, n, 3)[::-1].reshape(-1, 3) * np.array([1, 1, -1], np.float32)
    return [vals, flipped.astype(np.float32)]


@lru_cache(maxsize=8)
def _teapot(size: float, wire: bool):
    from glfixed.teapot_data import TEAPOT_CONTROL_POINTS, TEAPOT_PATCHES

    f32 = np.float32
    n = _TEAPOT_WIRE_SUBDIV if wire else _TEAPOT_SOLID_SUBDIV
    b0, b1 = _bernstein(n)
    cpdata = np.array(TEAPOT_CONTROL_POINTS, np.float32)
    scale = f32(size)
    z_offset = f32(1.575)
    all_v, all_n = [], []
    for p, patch in enumerate(TEAPOT_PATCHES):
        pts = cpdata[np.array(patch)]
        cp = np.empty((4, 4, 3), np.float32)
        # the original glRotate(270, x), glScale(0.5 * size) and glTranslate(0, 0, -1.575), folded in
        cp[..., 0] = (pts[:, 0] * scale / f32(2)).reshape(4, 4)
        cp[..., 1] = ((pts[:, 2] - z_offset) * scale / f32(2)).reshape(4, 4)
        cp[..., 2] = (-pts[:, 1] * scale / f32(2)).reshape(4, 4)
        verts, norms = _eval_patch(cp, b0, b1)
        fix = 1 if p == 3 else 2 if p == 5 else 0  # lid top and bottom centre: degenerate rows
        if fix:
            norms[:n] = (0.0, 1.0 if fix == 1 else -1.0, 0.0)
        flag = 4 if p < 6 else 2
        all_v += _rot_or_reflect(flag, verts, n)
        all_n += _rot_or_reflect(flag, norms, n)
    verts = np.concatenate(all_v).astype(np.float32)
    norms = np.concatenate(all_n).astype(np.float32)
    npatch = len(all_v)
    if wire:
        prims = []
        for p in range(npatch):
            base = n * n * p
            for c in range(n):
                prims.append(_indexed(GL_LINE_STRIP, verts, norms, [base + r * n + c for r in range(n)]))
        for p in range(npatch):
            base = n * n * p
            for r in range(n):
                prims.append(_indexed(GL_LINE_STRIP, verts, norms, [base + r * n + c for c in range(n)]))
        return tuple(prims)
    uv = np.array([[r / f32(n - 1), c / f32(n - 1)] for r in range(n) for c in range(n)], np.float32)
    texcs = np.tile(uv, (npatch, 1))
    idx = []
    for p in range(npatch):
        base = n * n * p
        for r in range(n - 1):
            for c in range(n - 1):
                row1 = base + r * n + c
                row2 = row1 + n
                idx += [row1, row2, row2 + 1, row1, row2 + 1, row1 + 1]
    return (_indexed(GL_TRIANGLES, verts, norms, idx, texcs),)


def solid_teapot(size: float = 1.0) -> list[Primitive]:
    """glutSolidTeapot: freeglut 3's own Bezier tessellation, one GL_TRIANGLES draw with texcoords."""
    return list(_teapot(float(np.float32(size)), False))


def wire_teapot(size: float = 1.0) -> list[Primitive]:
    """glutWireTeapot: line strips along both parameter directions of every patch."""
    return list(_teapot(float(np.float32(size)), True))


def _sponge_tetrahedra(levels: int, offset: tuple[float, float, float], scale: np.float32):
    """freeglut's fghSierpinskiSpongeGenerate: (offset, scale) of each tetrahedron, in its order.
    Offsets are doubles, scales floats, as freeglut computes them."""
    if levels == 0:
        return [(offset, scale)]
    scale = np.float32(scale / np.float32(2.0))
    out = []
    for vertex in np.array(_TETRA_V, np.float32):
        local = tuple(float(o) + float(np.float32(scale * vertex[k])) for k, o in enumerate(offset))
        out.extend(_sponge_tetrahedra(levels - 1, local, scale))
    return out


@lru_cache(maxsize=8)
def _sponge(levels: int, offset: tuple[float, float, float], scale: float, wire: bool):
    if levels < 0:
        return ()
    v = np.array(_TETRA_V, np.float32)[np.array(_TETRA_VI).reshape(-1)]
    n = np.repeat(np.array(_TETRA_N, np.float32), 3, axis=0)
    verts, norms = [], []
    for origin, size in _sponge_tetrahedra(levels, offset, np.float32(scale)):
        verts.append((np.array(origin, np.float64).astype(np.float32) + size * v).astype(np.float32))
        norms.append(n)
    verts, norms = np.concatenate(verts), np.concatenate(norms)
    if wire:
        return tuple(_indexed(GL_LINE_LOOP, verts, norms, range(f * 3, f * 3 + 3)) for f in range(len(verts) // 3))
    return (_indexed(GL_TRIANGLES, verts, norms, range(len(verts))),)


def solid_sierpinski_sponge(num_levels: int, offset, scale: float) -> list[Primitive]:
    """glutSolidSierpinskiSponge: 4^num_levels tetrahedra (freeglut's recursion), as triangles."""
    return list(_sponge(int(num_levels), tuple(float(o) for o in offset), float(np.float32(scale)), False))


def wire_sierpinski_sponge(num_levels: int, offset, scale: float) -> list[Primitive]:
    """glutWireSierpinskiSponge: a line loop per face of each tetrahedron."""
    return list(_sponge(int(num_levels), tuple(float(o) for o in offset), float(np.float32(scale)), True))
