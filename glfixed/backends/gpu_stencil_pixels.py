"""Stencil pixel rectangles on the GPU backend: glDrawPixels(GL_STENCIL_INDEX) and
glCopyPixels(GL_STENCIL) (GL 2.1 sections 3.6.4, 4.3.1, 4.3.3).

The rectangle's fragments are the same window-space quad as a colour rectangle's
(:func:`~glfixed.backends.gpu_pixels.quad_vertices`: Mesa's quad, its image nearest-sampled;
on a multisampled framebuffer moved out to the edges of the pixels it covers, and drawn
with GL_MULTISAMPLE on, since llvmpipe writes only sample 0's stencil without it), but only
the pixel ownership and scissor tests apply to them; each writes its index into the
stencil buffer through the front stencil writemask, all samples of its pixel, whatever the
stencil and depth tests, the colour mask, blending or GL_MULTISAMPLE say.  Core GL writes a
fragment's own stencil value only through an extension, so the quad is drawn once per bit
instead, with the stencil test passing everywhere and GL_REPLACE: first with reference 0
through the writemask, then for each bit b the writemask allows, with reference 2^b and
writemask 2^b, its fragments discarded where the index lacks bit b.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import moderngl
import numpy as np

from glfixed.frame import CopyPixels, PixelRect
from glfixed.tracker.defaults import MAX_TEXTURE_UNITS
from glfixed.pixel_transfer import transfer_stencil

if TYPE_CHECKING:
    from glfixed.backends.gpu import GpuBackend

# GL enums (GL 4.5 core values)
_FRONT_AND_BACK, _ALWAYS, _KEEP, _REPLACE = 0x0408, 0x0207, 0x1E00, 0x1E01
_STENCIL_TEST, _SCISSOR_TEST, _MULTISAMPLE, _COLOR_LOGIC_OP = 0x0B90, 0x0C11, 0x809D, 0x0BF2
_SAMPLE_ALPHA_TO_COVERAGE, _SAMPLE_ALPHA_TO_ONE, _SAMPLE_COVERAGE = 0x809E, 0x809F, 0x80A0
STENCIL_UNIT = 2
#: quad_vertices' rows: the clip position, 44 bytes the stencil program does not read, the image coordinates
#: quad_vertices' rows: position, 11 floats unused here, the image coordinates, then
#: the texture coordinates of units 1.. (unused here)
_ROW_FLOATS = 19 + 4 * (MAX_TEXTURE_UNITS - 1)
_VERTEX_FORMAT = f"4f 44x 4f {4 * (_ROW_FLOATS - 19)}x"

_VERTEX_SHADER = """
#version 330
in vec4 in_position;
in vec4 in_pixel;
out vec2 v_pixel;
void main() {
    gl_Position = in_position;
    v_pixel = in_pixel.xy;
}
"""
_FRAGMENT_SHADER = """
#version 330
uniform usampler2D u_stencil;
uniform int u_bit;  // the bit this pass writes; -1: every fragment (the pass that zeroes)
in vec2 v_pixel;
void main() {
    if (u_bit >= 0 && (texture(u_stencil, v_pixel).r & (1u << uint(u_bit))) == 0u)
        discard;
}
"""


class StencilPixels:
    """Draws ``PIXELS_STENCIL`` :class:`PixelRect` and :class:`CopyPixels` commands for one GpuBackend."""

    def __init__(self, backend: GpuBackend) -> None:
        self.backend = backend
        self._program: moderngl.Program | None = None
        self._vao: moderngl.VertexArray | None = None
        self._vbo: moderngl.Buffer | None = None

    def _prepare(self) -> tuple[moderngl.Program, moderngl.VertexArray, moderngl.Buffer]:
        if self._program is None:
            ctx = self.backend.ctx
            self._program = ctx.program(vertex_shader=_VERTEX_SHADER, fragment_shader=_FRAGMENT_SHADER)
            self._program["u_stencil"].value = STENCIL_UNIT
            self._vbo = ctx.buffer(reserve=4 * _ROW_FLOATS * 4)
            self._vao = ctx.vertex_array(self._program, [(self._vbo, _VERTEX_FORMAT, "in_position", "in_pixel")])
        return self._program, self._vao, self._vbo

    def draw(self, rect: PixelRect) -> None:
        """Write ``rect``'s indices (``(h, w)`` integers, already masked to the buffer's bits)."""
        from glfixed.backends.gpu_pixels import quad_vertices

        b = self.backend
        state = rect.state
        mask = state.stencil_front.writemask & 0xFF
        if (rect.width == 0 or rect.height == 0 or rect.zoom[0] == 0.0 or rect.zoom[1] == 0.0
                or not b.config.stencil_bits or mask == 0):
            return
        vertices = quad_vertices(rect, b.width, b.height, multisampled=bool(b.config.samples))
        if len(vertices) == 0:
            return
        program, vao, vbo = self._prepare()
        ctx, gl = b.ctx, b._framebuffer.gl
        b._raster_state = None  # everything set here is set again by the next draw
        ctx.enable_only(0)
        ctx.polygon_offset = (0.0, 0.0)
        b._set_clip_distances(0)
        b.fbo.viewport = (0, 0, b.width, b.height)
        gl.glColorMask(0, 0, 0, 0)
        gl.glEnable(_MULTISAMPLE)
        for cap in (_COLOR_LOGIC_OP, _SAMPLE_ALPHA_TO_COVERAGE, _SAMPLE_ALPHA_TO_ONE, _SAMPLE_COVERAGE):
            gl.glDisable(cap)
        (gl.glEnable if state.scissor_test else gl.glDisable)(_SCISSOR_TEST)
        if state.scissor_test:
            gl.glScissor(*(int(v) for v in state.scissor_box))
        gl.glEnable(_STENCIL_TEST)
        gl.glStencilOpSeparate(_FRONT_AND_BACK, _KEEP, _KEEP, _REPLACE)
        indices = np.ascontiguousarray(np.asarray(rect.data, np.int64) & 0xFF, np.uint8)
        image = ctx.texture((rect.width, rect.height), 1, indices.tobytes(), dtype="u1", alignment=1)
        try:
            image.filter = (moderngl.NEAREST, moderngl.NEAREST)
            image.repeat_x = image.repeat_y = False
            image.use(STENCIL_UNIT)
            vbo.write(vertices.tobytes())
            passes = [(-1, 0, mask)] + [(bit, 1 << bit, 1 << bit) for bit in range(8) if mask & (1 << bit)]
            for bit, ref, writemask in passes:
                program["u_bit"].value = bit
                gl.glStencilFuncSeparate(_FRONT_AND_BACK, _ALWAYS, ref, 0xFF)
                gl.glStencilMaskSeparate(_FRONT_AND_BACK, writemask)
                vao.render(moderngl.TRIANGLE_STRIP, vertices=4)
        finally:
            image.release()
        b.stats["draws"] += 1

    def copy(self, copy: CopyPixels) -> None:
        """glCopyPixels(GL_STENCIL): read the source block now (sample 0 of a multisampled
        buffer; pixels outside the framebuffer read as 0), shift, offset and map it, draw it."""
        b = self.backend
        sx, sy, w, h = copy.source
        block = np.zeros((h, w), np.int64)
        x0, y0 = max(sx, 0), max(sy, 0)
        x1, y1 = min(sx + w, b.width), min(sy + h, b.height)
        if x1 > x0 and y1 > y0:
            block[y0 - sy:y1 - sy, x0 - sx:x1 - sx] = b.read_stencil()[y0:y1, x0:x1]
            b.fbo.use()
            b._raster_state = None
        indices = transfer_stencil(block, copy.transfer) & 0xFF
        self.draw(PixelRect(state=copy.state, kind=copy.kind, x=copy.x, y=copy.y, zoom=copy.zoom,
                            data=indices.astype(np.uint8), raster=copy.raster))

    def release(self) -> None:
        for obj in (self._vao, self._vbo, self._program):
            if obj is not None:
                obj.release()
        self._vao = self._vbo = self._program = None
