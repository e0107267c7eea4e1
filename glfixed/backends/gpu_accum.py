"""The GPU backend's accumulation buffer: a float32 RGBA texture and three small passes
(``shaders/accum.glsl``) that run glAccum over the framebuffer, inside the scissor box.

GL_ACCUM and GL_LOAD copy the read buffer into a texture first (a blit, which also
resolves a multisampled framebuffer), then write value * colour into the buffer,
added by blending (GL_ACCUM) or not (GL_LOAD); GL_ADD adds value, GL_MULT multiplies
by it (blending ZERO, SRC_COLOR); GL_RETURN draws clamp(value * A) into each draw
buffer in turn through the colour mask, converted to 8 bits as any fragment is.
"""

from __future__ import annotations

from typing import Callable

import moderngl

from glfixed import constants as gl
from glfixed.backends.gpu_framebuffer import GpuFramebuffer
from glfixed.backends.shader_source import build_source
from glfixed.frame import Accum

SOURCE = "accum.glsl"


class AccumBuffer:
    """The accumulation buffer of one framebuffer size."""

    def __init__(self, ctx: moderngl.Context, width: int, height: int) -> None:
        self.ctx = ctx
        self.size = (int(width), int(height))
        self.texture = ctx.texture(self.size, 4, dtype="f4")
        self.texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.fbo = ctx.framebuffer(color_attachments=[self.texture])
        self.fbo.clear(0.0, 0.0, 0.0, 0.0)
        self._copy: moderngl.Texture | None = None
        self._copy_fbo: moderngl.Framebuffer | None = None
        self._programs: dict[int, moderngl.Program] = {}
        self._vaos: dict[int, moderngl.VertexArray] = {}

    def _pass(self, mode: int, value: float, source: moderngl.Texture | None, target: moderngl.Framebuffer,
              prepare: Callable[[], None]) -> None:
        """One full-screen pass into ``target``; ``prepare`` sets the raw GL state the pass
        needs after moderngl has bound the target (which resets draw buffers, masks, scissor)."""
        if mode not in self._programs:
            defines = {"MODE": mode}
            program = self.ctx.program(vertex_shader=build_source(SOURCE, "VERTEX_SHADER", defines),
                                       fragment_shader=build_source(SOURCE, "FRAGMENT_SHADER", defines))
            self._programs[mode] = program
            self._vaos[mode] = self.ctx.vertex_array(program, [])
        program = self._programs[mode]
        program["u_value"].value = float(value)
        if source is not None:
            source.use(0)
            program["u_source"].value = 0
        target.viewport = (0, 0, *self.size)
        target.use()
        prepare()
        self._vaos[mode].render(moderngl.TRIANGLES, vertices=3)

    def _colour_copy(self, framebuffer: GpuFramebuffer, buffer: int | None) -> moderngl.Texture:
        if self._copy is None:
            self._copy = self.ctx.texture(self.size, 4)
            self._copy.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._copy_fbo = self.ctx.framebuffer(color_attachments=[self._copy])
        framebuffer.copy_color(buffer, self._copy_fbo)
        return self._copy

    def clear(self, value, scissor: tuple[int, int, int, int] | None = None) -> None:
        """glClear(GL_ACCUM_BUFFER_BIT) inside the scissor box (None: all)."""
        self.fbo.color_mask = (True, True, True, True)
        self.fbo.clear(*(float(v) for v in value), viewport=scissor)

    def run(self, command: Accum, framebuffer: GpuFramebuffer) -> None:
        """glAccum; leaves blending, depth test and culling off and the framebuffer's
        draw buffers, colour mask and fragment operations changed (the caller re-applies its state)."""
        ctx, op, value = self.ctx, command.op, command.value
        ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        self.fbo.color_mask = (True, True, True, True)

        def into_accum() -> None:
            framebuffer.accum_pass_state(command.scissor, None, (True, True, True, True))

        if op in (gl.GL_ACCUM, gl.GL_LOAD):
            source = self._colour_copy(framebuffer, command.read_buffer)
            self._blend(op == gl.GL_ACCUM, (moderngl.ONE, moderngl.ONE))
            self._pass(0, value, source, self.fbo, into_accum)
        elif op == gl.GL_ADD:
            self._blend(True, (moderngl.ONE, moderngl.ONE))
            self._pass(1, value, None, self.fbo, into_accum)
        elif op == gl.GL_MULT:
            self._blend(True, (moderngl.ZERO, moderngl.SRC_COLOR))
            self._pass(1, value, None, self.fbo, into_accum)
        elif op == gl.GL_RETURN:
            self._blend(False, None)
            # one pass per draw buffer: the pass has one output
            for buffer in framebuffer.draw_buffer_list(command.draw_buffers):
                self._pass(2, value, self.texture, framebuffer.fbo,
                           lambda buffer=buffer: framebuffer.accum_pass_state(command.scissor, buffer,
                                                                               command.color_mask))
        else:
            raise ValueError(f"unknown accumulation operation {op:#x}")
        ctx.disable(moderngl.BLEND)
        framebuffer.fbo.use()

    def _blend(self, on: bool, func) -> None:
        if on:
            self.ctx.enable(moderngl.BLEND)
            self.ctx.blend_func = func
            self.ctx.blend_equation = moderngl.FUNC_ADD
        else:
            self.ctx.disable(moderngl.BLEND)

    def release(self) -> None:
        for vao in self._vaos.values():
            vao.release()
        for program in self._programs.values():
            program.release()
        for thing in (self._copy_fbo, self._copy, self.fbo, self.texture):
            if thing is not None:
                thing.release()
