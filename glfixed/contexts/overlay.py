"""Opaque images drawn over a window's picture before it is shown, and a copy of
that picture so the images can change without the program drawing a new frame.

The window's GLUT pop-up menus are drawn this way (:mod:`glfixed.glut.menu_popup`
rasterises them).  The overlay uses its own program, buffer, texture and sampler
and leaves the program's pipeline state to the backend, which sets it again at
its next frame (:meth:`glfixed.backends.gpu.GpuBackend.execute`).
"""

from __future__ import annotations

from collections.abc import Sequence

import moderngl
import numpy as np

from glfixed.backends.shader_source import build_source

#: an image (height, width, 4) uint8, row 0 at the top, and its top-left corner in window pixels
Layer = tuple[np.ndarray, int, int]


class Overlay:
    """Draws :data:`Layer` images on a moderngl context's default framebuffer."""

    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        self.program = ctx.program(vertex_shader=build_source("overlay.glsl", "VERTEX_SHADER"),
                                   fragment_shader=build_source("overlay.glsl", "FRAGMENT_SHADER"))
        self.buffer = ctx.buffer(reserve=6 * 4 * 4)
        self.vao = ctx.vertex_array(self.program, [(self.buffer, "2f 2f", "in_position", "in_texcoord")])
        self.sampler = ctx.sampler(filter=(moderngl.NEAREST, moderngl.NEAREST), repeat_x=False, repeat_y=False)
        self.kept: moderngl.Framebuffer | None = None
        self._kept_parts: list[moderngl.Renderbuffer] = []
        self._textures: dict[tuple[int, int], moderngl.Texture] = {}

    # -- the picture underneath ----------------------------------------------------------
    def keep(self, size: tuple[int, int]) -> None:
        """Copy the default framebuffer's colour (``size`` pixels) aside."""
        if self.kept is None or self.kept.size != tuple(size):
            self._release_kept()
            color = self.ctx.renderbuffer(tuple(size), components=4)
            self._kept_parts = [color]
            self.kept = self.ctx.framebuffer(color_attachments=[color])
        self._blit(self.ctx.screen.glo, self.kept.glo, size)

    def restore(self, size: tuple[int, int]) -> bool:
        """Copy the kept picture back into the default framebuffer; False if there is
        none of that size."""
        if self.kept is None or self.kept.size != tuple(size):
            return False
        self._blit(self.kept.glo, self.ctx.screen.glo, size)
        return True

    def _blit(self, source: int, target: int, size: tuple[int, int]) -> None:
        from pyglet import gl

        w, h = (int(v) for v in size)
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, source)
        gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, target)
        gl.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, self.ctx.screen.glo)

    # -- the images --------------------------------------------------------------------
    def draw(self, size: tuple[int, int], layers: Sequence[Layer]) -> None:
        """Draw ``layers`` in order (later ones on top), pixel for pixel, on the
        default framebuffer of ``size`` pixels."""
        if not layers:
            return
        ctx, screen = self.ctx, self.ctx.screen
        saved = screen.viewport, screen.scissor, screen.color_mask
        screen.use()
        screen.viewport = (0, 0, *size)
        screen.scissor = None
        screen.color_mask = (True, True, True, True)
        ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)
        self.program["u_screen"].value = (float(size[0]), float(size[1]))
        self.program["u_image"].value = 0
        for image, x, y in layers:
            h, w = image.shape[:2]
            texture = self._texture(w, h)
            texture.write(np.ascontiguousarray(image, dtype=np.uint8).tobytes())
            texture.use(0)
            self.sampler.use(0)
            x0, y0, x1, y1 = float(x), float(y), float(x + w), float(y + h)
            self.buffer.write(np.array([x0, y0, 0, 0, x1, y0, 1, 0, x0, y1, 0, 1,
                                        x1, y0, 1, 0, x1, y1, 1, 1, x0, y1, 0, 1], dtype="f4").tobytes())
            self.vao.render(moderngl.TRIANGLES, vertices=6)
        self.sampler.clear(0)
        screen.viewport, screen.scissor, screen.color_mask = saved

    def _texture(self, width: int, height: int) -> moderngl.Texture:
        texture = self._textures.get((width, height))
        if texture is None:
            texture = self.ctx.texture((width, height), 4)
            self._textures[(width, height)] = texture
        return texture

    def _release_kept(self) -> None:
        if self.kept is not None:
            self.kept.release()
        for part in self._kept_parts:
            part.release()
        self.kept, self._kept_parts = None, []

    def release(self) -> None:
        self._release_kept()
        for texture in self._textures.values():
            texture.release()
        self._textures.clear()
        self.vao.release()
        self.buffer.release()
        self.sampler.release()
        self.program.release()
