"""Mesa's own fixed function drawing the benchmark sphere: the baseline of ``make bench``.

The system GLU's ``gluSphere(0.5, 64, 64)`` (64 slices x 64 stacks, as in the
textbook's example 7-1) lit by 1 to 8 lights, on the compatibility context of
:mod:`glfixed.contexts.compat`, with ``glFinish`` every frame.

The sphere is compiled once into a display list and each frame calls it: Mesa
stores display-list geometry in a VBO, so this is how legacy code draws static
geometry at its fastest (calling ``gluSphere`` every frame measured the same
here, within noise: at 512x512 clearing, rasterizing and glFinish dominate).

Per frame: clear colour and depth, optionally give LIGHT0 a new diffuse colour
(the cost of a state change between frames), call the list, ``glFinish``.

:func:`frustum` and :func:`lights_setup` take the GL module as an argument, so
the same code sets up ``glfixed.gl`` for glfixed's side of the benchmark.
"""

from __future__ import annotations

import math

from glfixed.contexts.compat import create_compat_context


def frustum(GL, width: int, height: int) -> None:  # noqa: N803 (the GL module)
    """A 30-degree perspective looking at the origin from z = 2.5."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    aspect = width / height
    near = 1.0
    half = near * math.tan(math.radians(30.0) / 2)
    GL.glFrustum(-half * aspect, half * aspect, -half, half, near, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -2.5)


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
    """LIGHT0's diffuse colour in frame ``frame_no`` of a colour-changing run."""
    g = (frame_no % 64) / 63.0
    return (0.8, g, 1.0 - g, 1.0)


class MesaSphere:
    """The benchmark sphere on Mesa's fixed function; :meth:`frame` draws one frame.

    Raises:
        ContextError: no compatibility context (PyOpenGL or Mesa's EGL missing).
    """

    def __init__(self, width: int, height: int, lights: int = 1, change_color_every_frame: bool = False) -> None:
        if not 1 <= lights <= 8:
            raise ValueError(f"lights must be 1..8, got {lights}")
        from OpenGL import GLU

        self.ctx = create_compat_context(width, height)
        self.change_color = change_color_every_frame
        self.frame_no = 0
        GL = self.GL = self.ctx.GL
        with self.ctx.current():
            GL.glViewport(0, 0, width, height)
            GL.glEnable(GL.GL_DEPTH_TEST)
            GL.glClearColor(0.0, 0.0, 0.0, 1.0)
            frustum(GL, width, height)
            lights_setup(GL, lights)
            quadric = GLU.gluNewQuadric()
            GLU.gluQuadricNormals(quadric, GLU.GLU_SMOOTH)
            self.sphere_list = GL.glGenLists(1)
            GL.glNewList(self.sphere_list, GL.GL_COMPILE)
            GLU.gluSphere(quadric, 0.5, 64, 64)
            GL.glEndList()
            GLU.gluDeleteQuadric(quadric)

    def frame(self) -> None:
        GL = self.GL
        with self.ctx.current():
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            if self.change_color:
                GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, light_colour(self.frame_no))
            GL.glCallList(self.sphere_list)
            GL.glFinish()
        self.frame_no += 1

    def read_color(self):
        """The last frame, as the legacy backend reads it (row 0 at the bottom)."""
        import numpy as np

        with self.ctx.current():
            data = self.GL.glReadPixels(0, 0, self.ctx.width, self.ctx.height, self.GL.GL_RGBA, self.GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(bytes(data), dtype=np.uint8).reshape(self.ctx.height, self.ctx.width, 4)

    def close(self) -> None:
        with self.ctx.current():
            self.GL.glDeleteLists(self.sphere_list, 1)
        self.ctx.release()
