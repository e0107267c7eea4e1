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

import ctypes
import math

import moderngl
import numpy as np

from glfixed import shapes, transforms
from glfixed.backends.gpu_framebuffer import RawGL
from glfixed.bench_scenes import EYE_DISTANCE
from glfixed.constants import GL_SMOOTH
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
        self.color = ctx.renderbuffer((width, height), components=4, dtype="f1")
        self.gl: RawGL | None = None
        self.depth = None
        if stencil:  # moderngl 5 makes no packed depth-stencil renderbuffer: GL's own calls
            self.gl = RawGL(ctx)
            self.fbo, self._names = _depth_stencil_framebuffer(self.gl, ctx, self.color, width, height)
        else:
            self.depth = ctx.depth_renderbuffer((width, height))
            self.fbo = ctx.framebuffer(color_attachments=[self.color], depth_attachment=self.depth)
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
            gl.glClear(_COLOR_BUFFER_BIT | _DEPTH_BUFFER_BIT | _STENCIL_BUFFER_BIT)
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
        owned = (self.fbo, self.depth) if self.gl is None else ()  # a detected framebuffer: GL's names below
        for obj in (self.vao, self.vbo, self.ibo, self.program, self.color, *owned):
            obj.release()
        if self.gl is not None:
            framebuffer, renderbuffer = self._names
            self.gl.glDeleteFramebuffers(1, (ctypes.c_uint * 1)(framebuffer))
            self.gl.glDeleteRenderbuffers(1, (ctypes.c_uint * 1)(renderbuffer))
        self.ctx.release()


_COLOR_BUFFER_BIT, _DEPTH_BUFFER_BIT, _STENCIL_BUFFER_BIT = 0x4000, 0x0100, 0x0400
_FRAMEBUFFER, _RENDERBUFFER, _FRAMEBUFFER_COMPLETE = 0x8D40, 0x8D41, 0x8CD5
_COLOR_ATTACHMENT0, _DEPTH_STENCIL_ATTACHMENT, _DEPTH24_STENCIL8 = 0x8CE0, 0x821A, 0x88F0


def _depth_stencil_framebuffer(gl: RawGL, ctx: moderngl.Context, color: moderngl.Renderbuffer, width: int,
                               height: int) -> tuple[moderngl.Framebuffer, tuple[int, int]]:
    """A framebuffer of ``color`` and a new DEPTH24_STENCIL8 renderbuffer, wrapped for
    moderngl; and the GL names of the framebuffer and the renderbuffer (to delete)."""
    names = (ctypes.c_uint * 1)()
    gl.glGenRenderbuffers(1, names)
    renderbuffer = names[0]
    gl.glBindRenderbuffer(_RENDERBUFFER, renderbuffer)
    gl.glRenderbufferStorageMultisample(_RENDERBUFFER, 0, _DEPTH24_STENCIL8, width, height)
    gl.glGenFramebuffers(1, names)
    framebuffer = names[0]
    gl.glBindFramebuffer(_FRAMEBUFFER, framebuffer)
    gl.glFramebufferRenderbuffer(_FRAMEBUFFER, _COLOR_ATTACHMENT0, _RENDERBUFFER, color.glo)
    gl.glFramebufferRenderbuffer(_FRAMEBUFFER, _DEPTH_STENCIL_ATTACHMENT, _RENDERBUFFER, renderbuffer)
    if gl.glCheckFramebufferStatus(_FRAMEBUFFER) != _FRAMEBUFFER_COMPLETE:
        raise RuntimeError("the floor's depth-stencil framebuffer is incomplete")
    return ctx.detect_framebuffer(framebuffer), (framebuffer, renderbuffer)
