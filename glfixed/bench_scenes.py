"""The scenes of ``make bench``, written once against a GL module and a GLU module.

Every function here takes the GL module (``glfixed.gl`` or PyOpenGL's
``OpenGL.GL``) and the GLU module as arguments and makes only GL 1.x calls, so
the same code draws glfixed's side and Mesa's fixed-function side of a
benchmark row: both draw the same picture (``tests/test_bench.py`` checks it at
1 LSB).  No GL call happens in this module itself.

A :class:`Case` says what one row draws:

* ``sphere``: ``gluSphere(1.0, 64, 64)`` each frame (the textbook's lit sphere);
* ``list``: the same sphere compiled once into a display list, ``glCallList`` each frame;
* ``immediate``: the textbook's ``createSphere(1.0, 40)``, quad strips of
  ``glNormal3f``/``glVertex3f`` calls in Python, each frame;
* ``listed``: that ``createSphere(1.0, 40)`` compiled once into a display list (the
  textbook's own use of lists), ``glCallList`` each frame;
* ``objects``: 64 small spheres (``gluSphere(0.1, 16, 16)``) on an 8x8 grid, each
  in its own ``glPushMatrix``/``glTranslatef``/``glMaterialfv``/``glPopMatrix``.

Each frame clears colour and depth, optionally gives LIGHT0 a new diffuse colour,
draws, and ends in a ``glReadPixels`` (1x1 or the whole frame, RGBA bytes), so what
is timed is finished work: a readback waits for the rasterizer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: eye distance: a unit sphere fills about the middle 40% of the frame's height
EYE_DISTANCE = 5.0
GRID = 8  # the objects scene: GRID x GRID spheres
OBJECT_RADIUS = 0.1


@dataclass(frozen=True)
class Case:
    """One benchmark row's scene.

    ``per_fragment``: glfixed lights per fragment (``GL_PER_FRAGMENT_GLFIXED``);
    Mesa, which cannot, lights the same scene per vertex.
    """

    name: str
    geometry: str  # "sphere", "list", "immediate", "listed" or "objects"
    lights: int = 1
    per_fragment: bool = False
    change_color: bool = False


def frustum(GL, width: int, height: int) -> None:  # noqa: N803 (the GL module)
    """A 30-degree perspective looking at the origin from z = EYE_DISTANCE."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    aspect = width / height
    near = 1.0
    half = near * math.tan(math.radians(30.0) / 2)
    GL.glFrustum(-half * aspect, half * aspect, -half, half, near, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -EYE_DISTANCE)


def lights_setup(GL, count: int) -> None:  # noqa: N803
    """``count`` directional lights around the viewer, and a shiny material."""
    GL.glEnable(GL.GL_LIGHTING)
    for i in range(8):
        light = GL.GL_LIGHT0 + i
        if i >= count:
            GL.glDisable(light)
            continue
        a = 2 * math.pi * i / max(count, 1)
        GL.glLightfv(light, GL.GL_POSITION, (math.cos(a), math.sin(a), 1.0, 0.0))
        GL.glLightfv(light, GL.GL_DIFFUSE, (0.6 / count + 0.2, 0.5, 0.4, 1.0))
        GL.glLightfv(light, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        GL.glLightfv(light, GL.GL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
        GL.glEnable(light)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 40.0)


def light_colour(frame_no: int) -> tuple[float, float, float, float]:
    """LIGHT0's diffuse colour in frame ``frame_no`` of a colour-changing run: a new
    value every frame for 4096 frames (more than a run draws), so no cache can keep it."""
    g = (frame_no % 4096) / 4095.0
    return (0.8, g, 1.0 - g, 1.0)


def object_colour(i: int, j: int) -> tuple[float, float, float, float]:
    """The diffuse material of the objects scene's sphere at grid cell (i, j)."""
    return (0.3 + 0.7 * i / (GRID - 1), 0.3 + 0.7 * j / (GRID - 1), 0.6, 1.0)


def create_sphere(GL, r: float, n: int) -> None:  # noqa: N803
    """The textbook's createSphere: n latitude bands of quad strips, normal = unit position."""
    glBegin, glEnd, glNormal3f, glVertex3f = GL.glBegin, GL.glEnd, GL.glNormal3f, GL.glVertex3f
    quad_strip = GL.GL_QUAD_STRIP
    for i in range(n):
        glBegin(quad_strip)
        for j in range(n + 1):
            phi = 2.0 * math.pi * j / n
            for k in (i, i + 1):
                theta = math.pi * k / n
                x = math.sin(theta) * math.cos(phi)
                y = math.sin(theta) * math.sin(phi)
                z = math.cos(theta)
                glNormal3f(x, y, z)
                glVertex3f(r * x, r * y, r * z)
        glEnd()


class Scene:
    """A case set up on one GL; :meth:`draw` issues one frame's commands (no readback)."""

    def __init__(self, GL, GLU, case: Case, width: int, height: int,  # noqa: N803 (modules)
                 per_fragment_shade: int | None) -> None:
        """``per_fragment_shade``: the shade model that lights per fragment on this GL,
        None where there is none (Mesa), which then shades per vertex."""
        self.GL, self.GLU, self.case = GL, GLU, case
        self.width, self.height = width, height
        self.frame_no = 0
        GL.glViewport(0, 0, width, height)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glClearColor(0.0, 0.0, 0.0, 1.0)
        frustum(GL, width, height)
        lights_setup(GL, case.lights)
        shade = per_fragment_shade if case.per_fragment and per_fragment_shade is not None else GL.GL_SMOOTH
        GL.glShadeModel(shade)
        self.quadric = GLU.gluNewQuadric()
        GLU.gluQuadricNormals(self.quadric, GLU.GLU_SMOOTH)
        self.list = 0
        if case.geometry in ("list", "listed"):
            self.list = GL.glGenLists(1)
            GL.glNewList(self.list, GL.GL_COMPILE)
            if case.geometry == "list":
                GLU.gluSphere(self.quadric, 1.0, 64, 64)
            else:
                create_sphere(GL, 1.0, 40)
            GL.glEndList()

    def draw(self) -> None:
        GL, GLU, case = self.GL, self.GLU, self.case
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        if case.change_color:
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, light_colour(self.frame_no))
        if case.geometry == "sphere":
            GLU.gluSphere(self.quadric, 1.0, 64, 64)
        elif case.geometry in ("list", "listed"):
            GL.glCallList(self.list)
        elif case.geometry == "immediate":
            create_sphere(GL, 1.0, 40)
        elif case.geometry == "objects":
            self._objects()
        else:
            raise ValueError(f"unknown geometry {case.geometry!r}")
        self.frame_no += 1

    def _objects(self) -> None:
        GL, GLU, quadric = self.GL, self.GLU, self.quadric
        step = 2.0 / GRID
        for i in range(GRID):
            for j in range(GRID):
                GL.glPushMatrix()
                GL.glTranslatef(-1.0 + step * (i + 0.5), -1.0 + step * (j + 0.5), 0.0)
                GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, object_colour(i, j))
                GLU.gluSphere(quadric, OBJECT_RADIUS, 16, 16)
                GL.glPopMatrix()

    def read(self, full: bool):
        """The readback that ends a frame: one pixel, or the whole frame."""
        GL = self.GL
        if full:
            return GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return GL.glReadPixels(self.width // 2, self.height // 2, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)

    def close(self) -> None:
        if self.list:
            self.GL.glDeleteLists(self.list, 1)
            self.list = 0
        self.GLU.gluDeleteQuadric(self.quadric)
