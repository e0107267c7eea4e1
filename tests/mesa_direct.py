"""One scene function, two GLs: Mesa's own (PyOpenGL on a compatibility context) and glfixed.

A scene is ``scene(gl, glu)`` written against PyOpenGL's names, so the same code calls
Mesa's real glMap2f/glEvalMesh2, glRenderMode, glAccum ... or glfixed's.  This is how
the evaluator, selection, feedback and GLU NURBS/tessellator tests compare with the
oracle: the legacy *backend* replays glfixed's own triangles through Mesa, which would
not test glfixed's evaluators or GLU at all.

Each Mesa run starts from GL's defaults as far as the attribute stack restores them
(``glPushAttrib(GL_ALL_ATTRIB_BITS)`` around the scene, the current attributes and the
three matrices set to their defaults); each glfixed run from a fresh state.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable

import numpy as np

import oracles

_MESA: dict[tuple[int, int], object] = {}


def mesa_context(width: int, height: int):
    oracles.need("legacy")
    from glfixed.contexts.compat import create_compat_context

    key = (width, height)
    if key not in _MESA:
        _MESA[key] = create_compat_context(width, height)
    return _MESA[key]


def _reset(gl, width: int, height: int) -> None:
    gl.glViewport(0, 0, width, height)
    for mode in (gl.GL_PROJECTION, gl.GL_TEXTURE, gl.GL_MODELVIEW):
        gl.glMatrixMode(mode)
        gl.glLoadIdentity()
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glTexCoord4f(0.0, 0.0, 0.0, 1.0)
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def on_mesa(scene: Callable, width: int, height: int) -> tuple[object, np.ndarray]:
    """Run ``scene(GL, GLU)`` on Mesa: (what it returned, the image, row 0 at the top)."""
    ctx = mesa_context(width, height)
    with ctx.current():
        from OpenGL import GL, GLU

        GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS)
        try:
            _reset(GL, width, height)
            result = scene(GL, GLU)
            GL.glFinish()
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            raw = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        finally:
            GL.glPopAttrib()
    data = raw if isinstance(raw, (bytes, bytearray)) else np.ascontiguousarray(raw).tobytes()
    return result, np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()


def on_glfixed(context, scene: Callable) -> tuple[object, np.ndarray]:
    """Run ``scene(glfixed.gl, glfixed.glu)`` on a glfixed context from a fresh state:
    (what it returned, the image, row 0 at the top)."""
    import glfixed.gl as gl
    import glfixed.glu as glu

    context.make_current()
    context.reset_state()
    _reset(gl, context.width, context.height)
    result = scene(gl, glu)
    return result, context.image()


def float_pointer(array: np.ndarray):
    return array.ctypes.data_as(ctypes.POINTER(ctypes.c_float))


#: same rasterizer (glfixed's GPU path vs Mesa, both llvmpipe): 1 LSB, 0.1% of pixels
MESA_TOL = {"atol": 1, "max_fraction": 0.001}
#: different rasterizers (GPU vs CPU reference): 2 LSB away from edges, 0.5% of the rest
CPU_TOL = {"atol": 2, "max_fraction": 0.005}


def compare_three_ways(image_compare, contexts, scene: Callable, width: int, height: int, mesa: bool = True,
                       min_covered: float = 0.05, min_compared: float = 0.5) -> dict[str, np.ndarray]:
    """Draw ``scene`` on Mesa (directly), glfixed's GPU backend and the CPU reference;
    the GPU image must match Mesa at 1 LSB and the CPU reference at 2 LSB away from edges.
    Scenes clear to alpha 0 and draw with alpha > 0, so alpha tells what is covered; at
    least ``min_compared`` of the covered pixels must be away from edges (lines are all edge)."""
    images = {}
    for backend in ("egl", "cpu"):
        images[backend] = on_glfixed(contexts.get(backend, width, height), scene)[1]
    covered = images["egl"][..., 3] != 0
    assert covered.mean() > min_covered, f"the scene covers only {covered.mean():.1%} of the image"
    if mesa:
        images["mesa"] = on_mesa(scene, width, height)[1]
        image_compare(images["mesa"], images["egl"], name="mesa", **MESA_TOL)
    cpu_covered = images["cpu"][..., 3] != 0
    report = image_compare(images["cpu"], images["egl"], name="cpu", mask_edges=True, coverage=(cpu_covered, covered),
                           mask=~(covered & cpu_covered), **CPU_TOL)
    assert report.compared >= min_compared * covered.sum()
    return images
