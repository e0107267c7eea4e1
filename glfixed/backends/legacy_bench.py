"""Frames per second of Mesa's own fixed function drawing a lit sphere.

The baseline beside glfixed's numbers in ``make bench``: the system GLU's
``gluSphere(0.5, 64, 64)`` (64 slices x 64 stacks, as in the textbook's example
7-1) lit by 1 or 8 lights, on the compatibility context of
:mod:`glfixed.contexts.compat`, with ``glFinish`` every frame.

Path: the sphere is compiled once into a display list and each frame calls
it.  Mesa stores display-list geometry in a VBO, so this is how legacy code
draws static geometry at its fastest, and the fair counterpart of glfixed
drawing a cached mesh.  ``path="immediate"`` calls ``gluSphere`` every frame
instead (one Python call; GLU's C code then issues ~8k glVertex/glNormal calls
into Mesa's immediate-mode buffer).  Measured here (Mesa 22.3.6 llvmpipe, 2
cores, 512x512): both paths within noise of each other, 260-330 fps, for 1 and
8 lights alike: at this size clearing, rasterizing and glFinish dominate, not
the 8k-triangle vertex work.

Per frame: clear colour and depth, optionally set a new diffuse colour of
LIGHT0 (``change_color_every_frame``: the cost of a state change between
frames), call the list, ``glFinish``.
"""

from __future__ import annotations

import math
import statistics
import time

from glfixed.contexts.compat import create_compat_context


def frustum(GL, width: int, height: int) -> None:  # noqa: N803 (the GL module)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    aspect = width / height
    near = 1.0
    half = near * math.tan(math.radians(30.0) / 2)  # 30 degree vertical field of view
    GL.glFrustum(-half * aspect, half * aspect, -half, half, near, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -2.5)


def lights_setup(GL, count: int) -> None:  # noqa: N803
    GL.glEnable(GL.GL_LIGHTING)
    for i in range(8):
        light = GL.GL_LIGHT0 + i
        if i >= count:
            GL.glDisable(light)
            continue
        a = 2 * math.pi * i / max(count, 1)
        # directional lights around the viewer, all with diffuse and specular
        GL.glLightfv(light, GL.GL_POSITION, (math.cos(a), math.sin(a), 1.0, 0.0))
        GL.glLightfv(light, GL.GL_DIFFUSE, (0.6 / count + 0.2, 0.5, 0.4, 1.0))
        GL.glLightfv(light, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        GL.glLightfv(light, GL.GL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
        GL.glEnable(light)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 40.0)


def mesa_sphere_fps(
    width: int,
    height: int,
    lights: int = 1,
    change_color_every_frame: bool = False,
    seconds: float = 2.0,
    *,
    batches: int = 5,
    path: str = "display_list",
) -> float:
    """Median frames per second over ``batches`` timed batches of ``seconds / batches``.

    Args:
        lights: enabled lights, 1 to 8.
        change_color_every_frame: set a new diffuse colour of LIGHT0 before every frame.
        path: ``"display_list"`` (default, see the module docstring) or ``"immediate"``.

    Raises:
        ContextError: no compatibility context (PyOpenGL or Mesa's EGL missing).
    """
    if not 1 <= lights <= 8:
        raise ValueError(f"lights must be 1..8, got {lights}")
    if path not in ("display_list", "immediate"):
        raise ValueError(f"path must be 'display_list' or 'immediate', got {path!r}")
    ctx = create_compat_context(width, height)
    try:
        from OpenGL import GLU

        GL = ctx.GL
        with ctx.current():
            GL.glViewport(0, 0, width, height)
            GL.glEnable(GL.GL_DEPTH_TEST)
            GL.glClearColor(0.0, 0.0, 0.0, 1.0)
            frustum(GL, width, height)
            lights_setup(GL, lights)
            quadric = GLU.gluNewQuadric()
            GLU.gluQuadricNormals(quadric, GLU.GLU_SMOOTH)
            sphere_list = 0
            if path == "display_list":
                sphere_list = GL.glGenLists(1)
                GL.glNewList(sphere_list, GL.GL_COMPILE)
                GLU.gluSphere(quadric, 0.5, 64, 64)
                GL.glEndList()
            bits = GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT
            frame_no = 0

            def frame() -> None:
                nonlocal frame_no
                GL.glClear(bits)
                if change_color_every_frame:
                    g = (frame_no % 64) / 63.0
                    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.8, g, 1.0 - g, 1.0))
                if sphere_list:
                    GL.glCallList(sphere_list)
                else:
                    GLU.gluSphere(quadric, 0.5, 64, 64)
                GL.glFinish()
                frame_no += 1

            for _ in range(5):  # warm up: Mesa compiles its fixed-function programs lazily
                frame()
            batch_seconds = max(seconds / batches, 1e-3)
            rates = []
            for _ in range(batches):
                count = 0
                start = time.perf_counter()
                while True:
                    frame()
                    count += 1
                    elapsed = time.perf_counter() - start
                    if elapsed >= batch_seconds:
                        break
                rates.append(count / elapsed)
            if sphere_list:
                GL.glDeleteLists(sphere_list, 1)
            GLU.gluDeleteQuadric(quadric)
        return statistics.median(rates)
    finally:
        ctx.release()


if __name__ == "__main__":
    for n in (1, 8):
        for change in (False, True):
            for p in ("display_list", "immediate"):
                fps = mesa_sphere_fps(512, 512, n, change, 2.0, path=p)
                print(f"512x512 lights={n} change_color={change!s:5} {p:12}: {fps:8.1f} fps")
