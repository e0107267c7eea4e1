"""The floor of ``make bench``: what llvmpipe alone costs to draw the benchmark sphere.

The smallest hand-written moderngl program that draws the same triangles as the
``sphere`` case (gluSphere(1.0, 64, 64), uploaded once): position in, one colour
varying, no lighting; the same 512x512 framebuffer as glfixed's (RGBA8 and a packed
DEPTH24_STENCIL8 renderbuffer, as Mesa's own context has too), the same clear (colour,
depth and the stencil's 0 at once, which is how glfixed clears depth while the stencil
holds 0), the same depth test and the same readback.  Nothing of glfixed runs per frame,
so the gap between this row and glfixed's is glfixed's own overhead.

``stencil=False`` draws into a depth-only DEPTH24 renderbuffer instead (moderngl's
``depth_renderbuffer``), the floor of ``make bench`` before 2026-12-15: a cheaper
framebuffer than glfixed's or Mesa's (about 5% more frames per second here), so it
measured the buffer's format as well as glfixed's overhead.
"""

from __future__ import annotations

import math

import moderngl
import numpy as np

from glfixed import shapes, transforms
from glfixed.backends.gpu_framebuffer import FramebufferStorage, RawGL
from glfixed.bench_scenes import EYE_DISTANCE
from glfixed.constants import GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_SMOOTH, GL_STENCIL_BUFFER_BIT
from glfixed.frame import FramebufferConfig
from glfixed.tracker.assembly import assemble

_VERTEX = """
#version 330 core
in vec3 in_position;
uniform mat4 u_mvp;
out vec4 v_color;
void main() {
    gl_Position = u_mvp * vec4(in_position, 1.0);
    v_color = vec4(in_position * 0.5 + 0.5, 1.0);
}
"""
_FRAGMENT = """
#version 330 core
in vec4 v_color;
out vec4 f_color;
void main() { f_color = v_color; }
"""


def sphere_triangles(radius: float = 1.0, slices: int = 64, stacks: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """(positions (N, 3) float32, triangle indices uint32) of gluSphere's quad strips."""
    positions, indices, offset = [], [], 0
    for primitive in shapes.sphere(radius, slices, stacks):
        positions.append(primitive.position)
        indices.append(assemble(primitive.mode, len(primitive.position), GL_SMOOTH) + np.uint32(offset))
        offset += len(primitive.position)
    return np.concatenate(positions).astype(np.float32), np.concatenate(indices).astype(np.uint32)


class FloorSphere:
    """The sphere's triangles on a minimal moderngl program; :meth:`frame` draws and reads one frame."""

    def __init__(self, width: int, height: int, stencil: bool = True) -> None:
        self.ctx = moderngl.create_context(standalone=True, backend="egl", require=330)
        self.width, self.height = width, height
        ctx = self.ctx
        self.gl: RawGL | None = None
        self.storage: FramebufferStorage | None = None
        self.buffers: tuple = ()  # moderngl's own, without stencil
        if stencil:  # glfixed's default buffers, made as its GPU backend makes them
            self.gl = RawGL(ctx)
            self.storage = FramebufferStorage(self.gl, FramebufferConfig(), width, height, 0)
            self.fbo = ctx.detect_framebuffer(self.storage.glo)
        else:
            color = ctx.renderbuffer((width, height), components=4, dtype="f1")
            depth = ctx.depth_renderbuffer((width, height))
            self.fbo = ctx.framebuffer(color_attachments=[color], depth_attachment=depth)
            self.buffers = (self.fbo, color, depth)
        self.program = ctx.program(vertex_shader=_VERTEX, fragment_shader=_FRAGMENT)
        half = math.tan(math.radians(30.0) / 2)
        aspect = width / height
        mvp = transforms.frustum(-half * aspect, half * aspect, -half, half, 1.0, 20.0) @ transforms.translate(
            0.0, 0.0, -EYE_DISTANCE)
        self.program["u_mvp"].write(np.ascontiguousarray(mvp.T, dtype=np.float32).tobytes())
        positions, indices = sphere_triangles()
        self.vbo = ctx.buffer(positions.tobytes())
        self.ibo = ctx.buffer(indices.tobytes())
        self.vao = ctx.vertex_array(self.program, [(self.vbo, "3f", "in_position")],
                                    index_buffer=self.ibo, index_element_size=4)
        self.count = len(indices)

    def frame(self, full: bool = False) -> bytes:
        """Clear, draw, read back 1x1 (the centre) or the whole frame, as glReadPixels would."""
        ctx, fbo = self.ctx, self.fbo
        ctx.__enter__()
        fbo.use()
        ctx.enable_only(moderngl.DEPTH_TEST)
        if self.gl is not None:
            gl = self.gl
            gl.glClearColor(0.0, 0.0, 0.0, 1.0)
            gl.glClearDepth(1.0)
            gl.glClearStencil(0)
            gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        else:
            fbo.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
        self.vao.render(moderngl.TRIANGLES, vertices=self.count)
        if full:
            return fbo.read(viewport=(0, 0, self.width, self.height), components=4, alignment=1)
        return fbo.read(viewport=(self.width // 2, self.height // 2, 1, 1), components=4, alignment=1)

    def renderer(self) -> str:
        return str(self.ctx.info.get("GL_RENDERER", ""))

    def close(self) -> None:
        self.ctx.__enter__()
        for obj in (self.vao, self.vbo, self.ibo, self.program, *self.buffers):
            obj.release()
        if self.storage is not None:
            self.storage.release()
        self.ctx.release()
