"""GLUT's geometric objects (freeglut 3 names and signatures), drawn through the current tracker.

The geometry is :mod:`glfixed.shapes`' copy of freeglut 3.4's own tessellation.
freeglut draws with client vertex arrays; on Mesa that leaves the current
normal and texture coordinate as they were before the call, so these do too.
No glutInit is needed.
"""

from __future__ import annotations

from glfixed import shapes

__all__ = [
    "glutSolidSphere", "glutWireSphere", "glutSolidCube", "glutWireCube",
    "glutSolidCone", "glutWireCone", "glutSolidCylinder", "glutWireCylinder",
    "glutSolidTorus", "glutWireTorus", "glutSolidTeapot", "glutWireTeapot",
    "glutSolidTetrahedron", "glutWireTetrahedron", "glutSolidOctahedron", "glutWireOctahedron",
    "glutSolidDodecahedron", "glutWireDodecahedron", "glutSolidIcosahedron", "glutWireIcosahedron",
    "glutSolidRhombicDodecahedron", "glutWireRhombicDodecahedron",
    "glutSolidSierpinskiSponge", "glutWireSierpinskiSponge",
]


def _draw(prims: list[shapes.Primitive]) -> None:
    from glfixed.errors import GLError
    from glfixed.gl._current import tracker

    t = tracker()
    if t.lists.intercept(_draw, (prims,)):
        return
    normal = t.current_normal
    texcoord = t.current_texcoord
    try:
        t.draw_primitives(prims)
    except GLError as error:  # e.g. called between glBegin and glEnd
        t.record_error(error)
    finally:
        t.set_normal(*normal)
        t.set_texcoord(*texcoord)


def glutSolidSphere(radius: float, slices: int, stacks: int) -> None:
    """A sphere around the z axis: triangle strips, one per stack."""
    _draw(shapes.solid_sphere(radius, slices, stacks))


def glutWireSphere(radius: float, slices: int, stacks: int) -> None:
    """A sphere as line strips (slices) and line loops (stacks)."""
    _draw(shapes.wire_sphere(radius, slices, stacks))


def glutSolidCube(size: float) -> None:
    """A cube of edge ``size`` centred at the origin."""
    _draw(shapes.solid_cube(size))


def glutWireCube(size: float) -> None:
    """A cube's edges, a line loop per face."""
    _draw(shapes.wire_cube(size))


def glutSolidCone(base: float, height: float, slices: int, stacks: int) -> None:
    """A cone along +z with its base (closed) at z=0."""
    _draw(shapes.solid_cone(base, height, slices, stacks))


def glutWireCone(base: float, height: float, slices: int, stacks: int) -> None:
    """A cone's slice lines and stack loops."""
    _draw(shapes.wire_cone(base, height, slices, stacks))


def glutSolidCylinder(radius: float, height: float, slices: int, stacks: int) -> None:
    """A closed cylinder along +z (freeglut extension)."""
    _draw(shapes.solid_cylinder(radius, height, slices, stacks))


def glutWireCylinder(radius: float, height: float, slices: int, stacks: int) -> None:
    """A cylinder's slice lines and stack loops (freeglut extension)."""
    _draw(shapes.wire_cylinder(radius, height, slices, stacks))


def glutSolidTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None:
    """A torus around the z axis: tube radius ``innerRadius``, ring radius ``outerRadius``."""
    _draw(shapes.solid_torus(innerRadius, outerRadius, nsides, rings))


def glutWireTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None:
    """A torus as line loops around the rings and the sides."""
    _draw(shapes.wire_torus(innerRadius, outerRadius, nsides, rings))


def glutSolidTeapot(size: float) -> None:
    """The Newell teapot, with texture coordinates per patch."""
    _draw(shapes.solid_teapot(size))


def glutWireTeapot(size: float) -> None:
    """The Newell teapot's patch parameter lines."""
    _draw(shapes.wire_teapot(size))


def glutSolidTetrahedron() -> None:
    _draw(shapes.solid_tetrahedron())


def glutWireTetrahedron() -> None:
    _draw(shapes.wire_tetrahedron())


def glutSolidOctahedron() -> None:
    _draw(shapes.solid_octahedron())


def glutWireOctahedron() -> None:
    _draw(shapes.wire_octahedron())


def glutSolidDodecahedron() -> None:
    _draw(shapes.solid_dodecahedron())


def glutWireDodecahedron() -> None:
    _draw(shapes.wire_dodecahedron())


def glutSolidIcosahedron() -> None:
    _draw(shapes.solid_icosahedron())


def glutWireIcosahedron() -> None:
    _draw(shapes.wire_icosahedron())


def glutSolidRhombicDodecahedron() -> None:
    _draw(shapes.solid_rhombic_dodecahedron())


def glutWireRhombicDodecahedron() -> None:
    _draw(shapes.wire_rhombic_dodecahedron())


def glutSolidSierpinskiSponge(num_levels: int, offset, scale: float) -> None:
    """freeglut's Sierpinski sponge: 4^num_levels tetrahedra of size ``scale`` / 2^num_levels
    around ``offset`` (none for a negative ``num_levels``)."""
    _draw(shapes.solid_sierpinski_sponge(num_levels, offset, scale))


def glutWireSierpinskiSponge(num_levels: int, offset, scale: float) -> None:
    """The sponge's triangle edges, a line loop per face."""
    _draw(shapes.wire_sierpinski_sponge(num_levels, offset, scale))
