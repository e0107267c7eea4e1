"""The legacy backend: replay a frame through Mesa's own fixed-function pipeline.

Every :class:`~glfixed.frame.Draw` is replayed with the real GL 1.x calls
(glLight, glMaterial, glTexEnv, glTexGen, client arrays, glDrawElements) on a
compatibility-profile context from :mod:`glfixed.contexts.compat`, so Mesa's
fixed function draws the same scene with the same llvmpipe rasterizer.  It is
an oracle for tests: slow (PyOpenGL, state set per draw), never used to render
for users.

What it cannot replay, because Mesa has no equivalent:

* ``GL_PER_FRAGMENT_GLFIXED`` shading is replayed as ``GL_SMOOTH`` (Mesa
  lights per vertex only), so such images are *not* comparable pixel for
  pixel; :func:`approximations` names them.
* ``GL_PHONG_REFLECTION_GLFIXED`` (the textbook's r.v specular) and the bump
  map extension raise :class:`UnsupportedByMesa`; :func:`unsupported_reason`
  says so beforehand, for tests to skip.
* glAccum: the context's framebuffer object has no accumulation buffer, so the
  replay keeps one in numpy (:mod:`glfixed.backends.legacy_accum`).

Import this module (or :mod:`glfixed.contexts.compat`) before anything imports
``OpenGL.GL``: see that module for why.
"""

from __future__ import annotations

import numpy as np

from glfixed import constants as C
from glfixed.contexts.compat import CompatContext, create_compat_context
from glfixed.frame import (
    LINES, POINTS, TRIANGLES, Accum, Clear, CopyPixels, Draw, Frame, FramebufferConfig, PixelRect, RenderState,
    SwapBuffers, TexGenState, TextureState, TextureUnit,
)
from glfixed.backends.legacy_pixels import replay_copy, replay_rect
from glfixed.backends.legacy_accum import LegacyAccum

_PRIMITIVES = {POINTS: C.GL_POINTS, LINES: C.GL_LINES, TRIANGLES: C.GL_TRIANGLES}

#: base format -> (sized legacy internal format, client format of the upload)
_TEXTURE_FORMATS = {
    C.GL_ALPHA: (C.GL_ALPHA8, C.GL_ALPHA),
    C.GL_LUMINANCE: (C.GL_LUMINANCE8, C.GL_LUMINANCE),
    C.GL_LUMINANCE_ALPHA: (C.GL_LUMINANCE8_ALPHA8, C.GL_LUMINANCE_ALPHA),
    # INTENSITY is an internal format only; its single channel uploads as LUMINANCE
    C.GL_INTENSITY: (C.GL_INTENSITY8, C.GL_LUMINANCE),
    C.GL_RGB: (C.GL_RGB8, C.GL_RGB),
    C.GL_RGBA: (C.GL_RGBA8, C.GL_RGBA),
}

_TEXGEN_COORDS = (
    (C.GL_S, C.GL_TEXTURE_GEN_S),
    (C.GL_T, C.GL_TEXTURE_GEN_T),
    (C.GL_R, C.GL_TEXTURE_GEN_R),
    (C.GL_Q, C.GL_TEXTURE_GEN_Q),
)
_TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP)
#: the texture units replayed (GL_MAX_TEXTURE_UNITS)
UNITS = 8
#: GL_COMBINE's state as glTexEnv parameters: (pname, CombineState field, argument index or None)
_COMBINE_PARAMS = (
    (C.GL_COMBINE_RGB, "rgb", None), (C.GL_COMBINE_ALPHA, "alpha", None),
    *((getattr(C, f"GL_SOURCE{k}_RGB"), "rgb_sources", k) for k in range(3)),
    *((getattr(C, f"GL_SOURCE{k}_ALPHA"), "alpha_sources", k) for k in range(3)),
    *((getattr(C, f"GL_OPERAND{k}_RGB"), "rgb_operands", k) for k in range(3)),
    *((getattr(C, f"GL_OPERAND{k}_ALPHA"), "alpha_operands", k) for k in range(3)),
)


class UnsupportedByMesa(NotImplementedError):
    """The frame uses a glfixed extension that Mesa's fixed function cannot draw."""


def unsupported_reason(state: RenderState) -> str | None:
    """Why ``state`` cannot be replayed by Mesa, or None if it can."""
    if state.lighting and state.specular_model == C.GL_PHONG_REFLECTION_GLFIXED:
        return "GL_PHONG_REFLECTION_GLFIXED (textbook r.v specular) has no Mesa equivalent"
    if state.bump_map is not None:
        return "GL_BUMP_MAP_GLFIXED has no Mesa equivalent"
    return None


def approximations(state: RenderState) -> list[str]:
    """What the replay of ``state`` draws differently from glfixed (empty: exact)."""
    notes = []
    if state.shade_model == C.GL_PER_FRAGMENT_GLFIXED:
        notes.append("GL_PER_FRAGMENT_GLFIXED replayed as GL_SMOOTH (Mesa lights per vertex)")
    return notes


def _gl_matrix(m: np.ndarray) -> np.ndarray:
    """A column-vector-convention matrix in GL's column-major memory order."""
    return np.ascontiguousarray(np.asarray(m, dtype=np.float64).T)


def _texels(data: np.ndarray) -> np.ndarray:
    """[0, 1] float texels as uint8, rounded the way GL converts to unorm8."""
    return np.ascontiguousarray(np.rint(np.clip(data, 0.0, 1.0) * 255.0).astype(np.uint8))


class LegacyBackend:
    """Backend that replays frames with PyOpenGL's real fixed-function calls.

    Raises:
        ContextError: from the constructor, when no compatibility context can be made.
    """

    name = "legacy"
    asynchronous = False  # execute ends in a glFinish

    def __init__(self, width: int, height: int, config: FramebufferConfig | None = None) -> None:
        self.config = config if config is not None else FramebufferConfig()
        self._ctx: CompatContext | None = create_compat_context(width, height, self.config)
        self.GL = self._ctx.GL
        self.width, self.height = int(width), int(height)
        self._textures: dict[int, tuple[int, int]] = {}  # frame texture name -> (version, GL id)
        self._max_clip_planes = 0
        self._accum: LegacyAccum | None = None
        with self._ctx.current():
            GL = self.GL
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            # GL's default, stated: the provoking vertex is the last one, as in the frame
            GL.glProvokingVertex(GL.GL_LAST_VERTEX_CONVENTION)
            self._max_clip_planes = int(GL.glGetIntegerv(GL.GL_MAX_CLIP_PLANES))

    # -- Backend protocol ---------------------------------------------------

    def execute(self, frame: Frame) -> None:
        """Replay the frame's commands in order."""
        ctx = self._context()
        if (frame.width, frame.height) != (self.width, self.height):
            self.resize(frame.width, frame.height)
        for command in frame.commands:
            if isinstance(command, Draw):
                reason = unsupported_reason(command.state)
                if reason:
                    raise UnsupportedByMesa(reason)
        with ctx.current():
            for name in frame.deleted_textures:
                cached = self._textures.pop(name, None)
                if cached is not None:
                    self.GL.glDeleteTextures([cached[1]])
            for command in frame.commands:
                if isinstance(command, Clear):
                    self._clear(command)
                    if command.accum is not None:
                        self._accum_buffer().clear(command.accum, command.scissor)
                elif isinstance(command, Accum):
                    self._accum_buffer().run(command)
                elif isinstance(command, SwapBuffers):
                    self._swap()
                elif isinstance(command, PixelRect):
                    replay_rect(self, command)
                elif isinstance(command, CopyPixels):
                    replay_copy(self, command)
                else:
                    self._draw(command)
            self.GL.glFinish()

    def flush(self) -> None:
        """Nothing to start: :meth:`execute` ends in a glFinish."""

    def finish(self) -> None:
        """glFinish on the compatibility context (:meth:`execute` already ends with one)."""
        with self._context().current():
            self.GL.glFinish()

    def read_color(self, buffer: int | None = None, *, region: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """A colour buffer (FRONT or BACK; None: the default one), (height, width, 4)
        uint8, row 0 at the bottom, a multisampled one resolved (or the rectangle ``region``)."""
        buffer = self.config.default_buffer if buffer is None else buffer
        raw = self._read(buffer, self.GL.GL_COLOR_BUFFER_BIT, self.GL.GL_RGBA, self.GL.GL_UNSIGNED_BYTE)
        color = np.frombuffer(_bytes(raw), np.uint8).reshape(self.height, self.width, 4)
        x, y, w, h = region if region is not None else (0, 0, self.width, self.height)
        return color[y : y + h, x : x + w].copy()

    def read_color_bytes(self, region: tuple[int, int, int, int], buffer: int | None = None) -> bytes:
        """The rectangle ``region`` as RGBA bytes, bottom row first."""
        return self.read_color(buffer, region=region).tobytes()

    def read_depth(self) -> np.ndarray:
        """(height, width) float32 in [0, 1], row 0 at the bottom."""
        if not (self.config.depth_bits or self.config.stencil_bits):
            return np.ones((self.height, self.width), np.float32)  # no depth buffer: nothing ever wrote one
        raw = self._read(None, self.GL.GL_DEPTH_BUFFER_BIT, self.GL.GL_DEPTH_COMPONENT, self.GL.GL_FLOAT)
        return np.frombuffer(_bytes(raw), np.float32).reshape(self.height, self.width).copy()

    def read_stencil(self) -> np.ndarray:
        """(height, width) uint8, row 0 at the bottom."""
        GL = self.GL
        if not self.config.stencil_bits:
            return np.zeros((self.height, self.width), np.uint8)
        raw = self._read(None, GL.GL_STENCIL_BUFFER_BIT, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(_bytes(raw), np.uint8).reshape(self.height, self.width).copy()

    def _read(self, buffer: int | None, bits: int, fmt: int, kind: int):
        ctx = self._context()
        with ctx.current():
            ctx.bind_for_reading(buffer, bits)
            try:
                return self.GL.glReadPixels(0, 0, self.width, self.height, fmt, kind)
            finally:
                ctx.rebind()

    def resize(self, width: int, height: int) -> None:
        """Reallocate the framebuffer (contents become undefined)."""
        self._context().resize(width, height)
        self.width, self.height = int(width), int(height)
        self._accum = None

    def info(self) -> dict[str, str]:
        """GL_VENDOR, GL_RENDERER and GL_VERSION of the compatibility context."""
        return self._context().info()

    def release(self) -> None:
        """Free textures, the FBO and the context."""
        if self._ctx is None:
            return
        with self._ctx.current():
            ids = [gl_id for _, gl_id in self._textures.values()]
            if ids:
                self.GL.glDeleteTextures(ids)
        self._textures.clear()
        self._ctx.release()
        self._ctx = None

    # -- replay ---------------------------------------------------------------

    def _accum_buffer(self) -> LegacyAccum:
        if self._accum is None:
            self._accum = LegacyAccum(self)
        return self._accum

    def _context(self) -> CompatContext:
        if self._ctx is None:
            raise RuntimeError("LegacyBackend was released")
        return self._ctx

    def _clear(self, clear: Clear) -> None:
        GL = self.GL
        self._draw_buffers(clear.draw_buffers)
        _enable(GL, GL.GL_SCISSOR_TEST, clear.scissor is not None)
        if clear.scissor is not None:
            GL.glScissor(*clear.scissor)
        bits = 0
        if clear.color is not None:
            GL.glClearColor(*clear.color)
            GL.glColorMask(*clear.color_mask)
            bits |= GL.GL_COLOR_BUFFER_BIT
        if clear.depth is not None:
            GL.glClearDepth(clear.depth)
            # a frame's Clear clears: the depth mask of the last draw does not apply
            GL.glDepthMask(GL.GL_TRUE)
            bits |= GL.GL_DEPTH_BUFFER_BIT
        if clear.stencil is not None:
            GL.glClearStencil(clear.stencil)
            GL.glStencilMask(clear.stencil_mask)
            bits |= GL.GL_STENCIL_BUFFER_BIT
        if bits:
            GL.glClear(bits)

    def _draw_buffers(self, buffers: tuple[int, ...] | None) -> None:
        """glDrawBuffers over the FBO's attachments (Mesa's fixed function writes its
        colour to every one of them, as glDrawBuffer(GL_FRONT_AND_BACK) does)."""
        ctx = self._context()
        if buffers is None:
            buffers = (self.config.default_buffer,)
        attachments = [ctx.attachment(b) for b in buffers] or [self.GL.GL_NONE]
        self.GL.glDrawBuffers(len(attachments), attachments)

    def _swap(self) -> None:
        """The back attachment's colour onto the front one."""
        GL, ctx = self.GL, self._context()
        GL.glReadBuffer(ctx.attachment(self.config.color_buffers[-1]))
        GL.glDrawBuffer(ctx.attachment(self.config.color_buffers[0]))
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glColorMask(True, True, True, True)
        w, h = self.width, self.height
        GL.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)

    def _draw(self, draw: Draw) -> None:
        GL = self.GL
        state = draw.state
        if len(draw.indices) == 0:
            return
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(_gl_matrix(draw.projection))
        GL.glMatrixMode(GL.GL_TEXTURE)
        for u in range(len(state.units)):
            GL.glActiveTexture(GL.GL_TEXTURE0 + u)
            GL.glLoadMatrixd(_gl_matrix(draw.unit_texture_matrix(u)))
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        # Light positions, spot directions and eye planes are already in eye
        # space: give them to GL under an identity modelview so GL leaves them so.
        GL.glLoadIdentity()
        self._lighting(state)
        self._units(state.units)
        self._clip_planes(state)
        GL.glLoadMatrixd(_gl_matrix(draw.modelview))
        self._raster(state)
        self._polygon_state(state)
        self._arrays_and_draw(draw)

    def _units(self, units: tuple[TextureUnit, ...], texgen: bool = True) -> None:
        """Every texture unit's texgen (``texgen``: else off) and texture; units beyond
        ``units`` apply nothing.  Unit 0 is active afterwards."""
        GL = self.GL
        for u in range(UNITS):
            GL.glActiveTexture(GL.GL_TEXTURE0 + u)
            unit = units[u] if u < len(units) else TextureUnit()
            self._texgen(unit.texgen if texgen else ())
            self._texture(unit.texture)
        GL.glActiveTexture(GL.GL_TEXTURE0)

    def _lighting(self, state: RenderState) -> None:
        GL = self.GL
        _enable(GL, GL.GL_LIGHTING, state.lighting)
        for i, light in enumerate(state.lights):
            n = GL.GL_LIGHT0 + i
            GL.glLightfv(n, GL.GL_AMBIENT, light.ambient)
            GL.glLightfv(n, GL.GL_DIFFUSE, light.diffuse)
            GL.glLightfv(n, GL.GL_SPECULAR, light.specular)
            GL.glLightfv(n, GL.GL_POSITION, light.position)
            GL.glLightfv(n, GL.GL_SPOT_DIRECTION, light.spot_direction)
            GL.glLightf(n, GL.GL_SPOT_EXPONENT, light.spot_exponent)
            GL.glLightf(n, GL.GL_SPOT_CUTOFF, light.spot_cutoff)
            GL.glLightf(n, GL.GL_CONSTANT_ATTENUATION, light.constant_attenuation)
            GL.glLightf(n, GL.GL_LINEAR_ATTENUATION, light.linear_attenuation)
            GL.glLightf(n, GL.GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation)
            _enable(GL, n, light.enabled)
        for i in range(len(state.lights), 8):
            GL.glDisable(GL.GL_LIGHT0 + i)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, state.light_model_ambient)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(state.local_viewer))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(state.two_side))
        GL.glLightModeli(
            GL.GL_LIGHT_MODEL_COLOR_CONTROL,
            GL.GL_SEPARATE_SPECULAR_COLOR if state.separate_specular else GL.GL_SINGLE_COLOR,
        )
        # Materials first with colour tracking off (glMaterial on a tracked
        # property would be overridden); the colour array drives tracked ones.
        GL.glDisable(GL.GL_COLOR_MATERIAL)
        for face, mat in ((GL.GL_FRONT, state.front_material), (GL.GL_BACK, state.back_material)):
            GL.glMaterialfv(face, GL.GL_AMBIENT, mat.ambient)
            GL.glMaterialfv(face, GL.GL_DIFFUSE, mat.diffuse)
            GL.glMaterialfv(face, GL.GL_SPECULAR, mat.specular)
            GL.glMaterialfv(face, GL.GL_EMISSION, mat.emission)
            GL.glMaterialf(face, GL.GL_SHININESS, mat.shininess)
        GL.glColorMaterial(state.color_material_face, state.color_material_mode)
        _enable(GL, GL.GL_COLOR_MATERIAL, state.color_material)
        _enable(GL, GL.GL_NORMALIZE, state.normalize)
        _enable(GL, GL.GL_RESCALE_NORMAL, state.rescale_normal)
        # Mesa has no per-fragment lighting: GL_PER_FRAGMENT_GLFIXED replays as smooth
        GL.glShadeModel(GL.GL_FLAT if state.shade_model == C.GL_FLAT else GL.GL_SMOOTH)

    def _texgen(self, texgen: tuple[TexGenState, ...]) -> None:
        """The active unit's texgen (eye planes given under the identity modelview)."""
        GL = self.GL
        gens = dict(zip((c for c, _ in _TEXGEN_COORDS), texgen))
        for coord, cap in _TEXGEN_COORDS:
            gen = gens.get(coord)
            if gen is None or not gen.enabled:
                GL.glDisable(cap)
                continue
            if coord in {C.GL_SPHERE_MAP: (C.GL_S, C.GL_T), C.GL_REFLECTION_MAP: (C.GL_S, C.GL_T, C.GL_R),
                         C.GL_NORMAL_MAP: (C.GL_S, C.GL_T, C.GL_R)}.get(gen.mode, (coord,)):
                GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, gen.mode)
            GL.glTexGenfv(coord, GL.GL_OBJECT_PLANE, gen.object_plane)
            GL.glTexGenfv(coord, GL.GL_EYE_PLANE, gen.eye_plane)
            GL.glEnable(cap)

    def _raster(self, state: RenderState) -> None:
        GL = self.GL
        GL.glViewport(*state.viewport)
        _enable(GL, GL.GL_CULL_FACE, state.cull_face)
        GL.glCullFace(state.cull_face_mode)
        GL.glFrontFace(state.front_face)
        _enable(GL, GL.GL_DEPTH_TEST, state.depth_test)
        GL.glDepthFunc(state.depth_func)
        GL.glDepthRange(*state.depth_range)
        GL.glDepthMask(GL.GL_TRUE if state.depth_mask else GL.GL_FALSE)
        _enable(GL, GL.GL_BLEND, state.blend)
        GL.glBlendFunc(state.blend_src, state.blend_dst)
        GL.glPointSize(state.point_size)
        GL.glLineWidth(state.line_width)
        GL.glFogi(GL.GL_FOG_MODE, state.fog_mode)
        GL.glFogf(GL.GL_FOG_DENSITY, state.fog_density)
        GL.glFogf(GL.GL_FOG_START, state.fog_start)
        GL.glFogf(GL.GL_FOG_END, state.fog_end)
        GL.glFogfv(GL.GL_FOG_COLOR, state.fog_color)
        _enable(GL, GL.GL_FOG, state.fog)
        GL.glFogi(GL.GL_FOG_COORD_SRC, GL.GL_FOG_COORD if state.fog_coord_source else GL.GL_FRAGMENT_DEPTH)
        _enable(GL, GL.GL_COLOR_SUM, state.color_sum)
        GL.glAlphaFunc(state.alpha_func, state.alpha_ref)
        _enable(GL, GL.GL_ALPHA_TEST, state.alpha_test)
        self._fragment_ops(state)

    def _fragment_ops(self, state: RenderState) -> None:
        """The colour mask, scissor, stencil, logic op, draw buffers, GL_MULTISAMPLE and the
        multisample coverage operations."""
        GL = self.GL
        GL.glColorMask(*state.color_mask)
        _enable(GL, GL.GL_SCISSOR_TEST, state.scissor_test)
        GL.glScissor(*state.scissor_box)
        _enable(GL, GL.GL_STENCIL_TEST, state.stencil_test)
        for face, s in ((GL.GL_FRONT, state.stencil_front), (GL.GL_BACK, state.stencil_back)):
            GL.glStencilFuncSeparate(face, s.func, s.ref, s.value_mask)
            GL.glStencilOpSeparate(face, s.fail, s.depth_fail, s.depth_pass)
            GL.glStencilMaskSeparate(face, s.writemask)
        _enable(GL, GL.GL_COLOR_LOGIC_OP, state.logic_op is not None)
        if state.logic_op is not None:
            GL.glLogicOp(state.logic_op)
        self._draw_buffers(state.draw_buffers)
        _enable(GL, GL.GL_MULTISAMPLE, state.multisample)
        _enable(GL, GL.GL_SAMPLE_ALPHA_TO_COVERAGE, state.sample_alpha_to_coverage)
        _enable(GL, GL.GL_SAMPLE_ALPHA_TO_ONE, state.sample_alpha_to_one)
        _enable(GL, GL.GL_SAMPLE_COVERAGE, state.sample_coverage)
        GL.glSampleCoverage(state.sample_coverage_value, GL.GL_TRUE if state.sample_coverage_invert else GL.GL_FALSE)

    def _clip_planes(self, state: RenderState) -> None:
        """The enabled planes as GL_CLIP_PLANE0.., given under the identity modelview
        (they are in eye space already)."""
        GL = self.GL
        for i in range(self._max_clip_planes):
            if i < len(state.clip_planes):
                GL.glClipPlane(GL.GL_CLIP_PLANE0 + i, np.asarray(state.clip_planes[i], dtype=np.float64))
                GL.glEnable(GL.GL_CLIP_PLANE0 + i)
            else:
                GL.glDisable(GL.GL_CLIP_PLANE0 + i)

    def _polygon_state(self, state: RenderState) -> None:
        """glPolygonMode per face, glPolygonOffset, the line and polygon stipples, smooth
        lines and points."""
        GL = self.GL
        GL.glPolygonMode(GL.GL_FRONT, state.polygon_mode_front)
        GL.glPolygonMode(GL.GL_BACK, state.polygon_mode_back)
        GL.glPolygonOffset(state.polygon_offset_factor, state.polygon_offset_units)
        _enable(GL, GL.GL_POLYGON_OFFSET_FILL, state.polygon_offset_fill)
        _enable(GL, GL.GL_POLYGON_OFFSET_LINE, state.polygon_offset_line)
        _enable(GL, GL.GL_POLYGON_OFFSET_POINT, state.polygon_offset_point)
        if state.line_stipple is not None:
            GL.glLineStipple(*state.line_stipple)
        _enable(GL, GL.GL_LINE_STIPPLE, state.line_stipple is not None)
        _enable(GL, GL.GL_LINE_SMOOTH, state.line_smooth)  # Mesa antialiases them itself
        _enable(GL, GL.GL_POINT_SMOOTH, state.point_smooth)
        if state.polygon_stipple is not None:
            GL.glPolygonStipple(_stipple_bytes(state.polygon_stipple))
        _enable(GL, GL.GL_POLYGON_STIPPLE, state.polygon_stipple is not None)

    def _texture(self, tex: TextureState | None) -> None:
        """The active unit's texture, its parameters and the unit's environment."""
        GL = self.GL
        for target in _TARGETS:
            if tex is None or target != tex.target:
                GL.glDisable(target)
        if tex is None:
            return
        GL.glBindTexture(tex.target, self._upload(tex))
        GL.glTexParameteri(tex.target, GL.GL_TEXTURE_WRAP_S, tex.wrap_s)
        GL.glTexParameteri(tex.target, GL.GL_TEXTURE_WRAP_T, tex.wrap_t)
        GL.glTexParameteri(tex.target, GL.GL_TEXTURE_WRAP_R, tex.wrap_r)
        GL.glTexParameteri(tex.target, GL.GL_TEXTURE_MIN_FILTER, tex.min_filter)
        GL.glTexParameteri(tex.target, GL.GL_TEXTURE_MAG_FILTER, tex.mag_filter)
        GL.glTexParameterfv(tex.target, GL.GL_TEXTURE_BORDER_COLOR, tex.border_color)
        GL.glTexParameterf(tex.target, GL.GL_TEXTURE_MIN_LOD, tex.min_lod)
        GL.glTexParameterf(tex.target, GL.GL_TEXTURE_MAX_LOD, tex.max_lod)
        # the frame's bias is the object's and the unit's together: give it to the unit
        GL.glTexParameterf(tex.target, GL.GL_TEXTURE_LOD_BIAS, 0.0)
        GL.glTexEnvf(GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS, tex.lod_bias)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, tex.env_mode)
        GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, tex.env_color)
        if tex.combine is not None:
            c = tex.combine
            for pname, name, k in _COMBINE_PARAMS:
                value = getattr(c, name)
                GL.glTexEnvi(GL.GL_TEXTURE_ENV, pname, value if k is None else value[k])
            GL.glTexEnvf(GL.GL_TEXTURE_ENV, GL.GL_RGB_SCALE, c.rgb_scale)
            GL.glTexEnvf(GL.GL_TEXTURE_ENV, GL.GL_ALPHA_SCALE, c.alpha_scale)
        GL.glEnable(tex.target)

    def _upload(self, tex: TextureState) -> int:
        """The GL texture object for ``tex``, uploaded once per (name, version)."""
        GL = self.GL
        cached = self._textures.get(tex.name)
        if cached is not None and cached[0] == tex.version:
            return cached[1]
        if cached is not None:
            GL.glDeleteTextures([cached[1]])
        internal, client = _TEXTURE_FORMATS[tex.base_format]
        gl_id = int(GL.glGenTextures(1))
        GL.glBindTexture(tex.target, gl_id)
        for level, image in enumerate(tex.levels):
            texels = _texels(image.data)
            if tex.target == C.GL_TEXTURE_1D:
                w = texels.shape[1]
                GL.glTexImage1D(tex.target, level, internal, w, 0, client, GL.GL_UNSIGNED_BYTE, texels)
            elif tex.target == C.GL_TEXTURE_3D:
                d, h, w = texels.shape[:3]
                GL.glTexImage3D(tex.target, level, internal, w, h, d, 0, client, GL.GL_UNSIGNED_BYTE, texels)
            elif tex.target == C.GL_TEXTURE_CUBE_MAP:
                n = texels.shape[1]
                for face in range(6):
                    GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, internal, n, n, 0, client,
                                    GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(texels[face]))
            else:
                h, w = texels.shape[:2]
                GL.glTexImage2D(tex.target, level, internal, w, h, 0, client, GL.GL_UNSIGNED_BYTE, texels)
        # the frame holds exactly the levels the min filter needs: say so, so GL
        # sees the texture complete
        GL.glTexParameteri(tex.target, GL.GL_TEXTURE_BASE_LEVEL, 0)
        GL.glTexParameteri(tex.target, GL.GL_TEXTURE_MAX_LEVEL, len(tex.levels) - 1)
        self._textures[tex.name] = (tex.version, gl_id)
        return gl_id

    def _arrays_and_draw(self, draw: Draw) -> None:
        GL = self.GL
        indices = np.ascontiguousarray(draw.indices, dtype=np.uint32)
        keep = self._set_arrays(draw)  # the arrays must live until the draw
        if draw.vertices_per_primitive == TRIANGLES and draw.state.unfilled:
            self._draw_polygons(draw)
        elif draw.vertices_per_primitive == LINES and draw.state.line_stipple is not None:
            for chain in line_chains(draw):
                GL.glDrawElements(GL.GL_LINE_STRIP, len(chain), GL.GL_UNSIGNED_INT, chain)
        else:
            GL.glDrawElements(_PRIMITIVES[draw.vertices_per_primitive], len(indices), GL.GL_UNSIGNED_INT, indices)
        del keep

    def _set_arrays(self, draw: Draw, vertices: np.ndarray | None = None) -> list[np.ndarray]:
        """Point every client array at the draw's vertex data (only ``vertices``, in that
        order, when given); returns the arrays, which must live until the draw."""
        GL = self.GL

        def pick(values) -> np.ndarray:
            values = np.asarray(values, dtype=np.float32)
            return np.ascontiguousarray(values if vertices is None else values[vertices])

        keep = [pick(draw.position), pick(draw.normal), pick(draw.color)]
        for array in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_COLOR_ARRAY):
            GL.glEnableClientState(array)
        GL.glVertexPointer(4, GL.GL_FLOAT, 0, keep[0])
        GL.glNormalPointer(GL.GL_FLOAT, 0, keep[1])
        GL.glColorPointer(4, GL.GL_FLOAT, 0, keep[2])
        for u in range(UNITS):
            GL.glClientActiveTexture(GL.GL_TEXTURE0 + u)
            texcoord = draw.texcoord if u == 0 else (draw.texcoords[u - 1] if u <= len(draw.texcoords) else None)
            if texcoord is None:
                GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
                continue
            keep.append(pick(texcoord))
            GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
            GL.glTexCoordPointer(4, GL.GL_FLOAT, 0, keep[-1])
        GL.glClientActiveTexture(GL.GL_TEXTURE0)
        for array, values in ((GL.GL_SECONDARY_COLOR_ARRAY, draw.secondary_color), (GL.GL_FOG_COORD_ARRAY, draw.fog_coord)):
            if values is None:
                GL.glDisableClientState(array)
                continue
            keep.append(pick(values))
            GL.glEnableClientState(array)
            if array == GL.GL_SECONDARY_COLOR_ARRAY:
                GL.glSecondaryColorPointer(3, GL.GL_FLOAT, 16, keep[-1])  # rgb of the (N, 4) rows
            else:
                GL.glFogCoordPointer(GL.GL_FLOAT, 0, keep[-1])
        return keep

    def _draw_polygons(self, draw: Draw) -> None:
        """Triangles of polygons not all filled, given back to GL as the polygons they came
        from (GL_POLYGON, whose outline and stipple Mesa draws as the frame says), with
        their vertices' edge flags."""
        GL = self.GL
        vertices, flags, counts = polygon_loops(draw)
        keep = self._set_arrays(draw, vertices)
        edge = np.ascontiguousarray(flags, dtype=np.uint8)
        GL.glEnableClientState(GL.GL_EDGE_FLAG_ARRAY)
        GL.glEdgeFlagPointer(0, edge)
        first = 0
        for count in counts:
            GL.glDrawArrays(GL.GL_POLYGON, first, int(count))
            first += int(count)
        GL.glDisableClientState(GL.GL_EDGE_FLAG_ARRAY)
        del keep


def polygon_loops(draw: Draw) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The polygons a TRIANGLES draw's triangles came from, as GL_POLYGON vertex loops:
    (vertex indices, their edge flags, vertices per polygon).

    A polygon is a run of triangles from a stipple restart to the next, each
    (p_k, p_k+1, p0) (see :mod:`glfixed.tracker.edges`); the edge flag of p_k is that
    of its triangle's edge p_k -> p_k+1.  A triangle that does not continue the run
    that way starts its own polygon.
    """
    tris = np.asarray(draw.indices, np.int64).reshape(-1, 3)
    m = len(tris)
    edges = np.ones((m, 3), bool) if draw.edge_flags is None else np.asarray(draw.edge_flags, bool).reshape(m, 3)
    restart = np.ones(m, bool) if draw.stipple_restart is None else np.asarray(draw.stipple_restart, bool)
    vertices: list[int] = []
    flags: list[bool] = []
    counts: list[int] = []
    k = 0
    while k < m:
        # the run: triangles sharing corner 2, each starting where the previous one ended
        end = k + 1
        while end < m and not restart[end] and tris[end, 2] == tris[k, 2] and tris[end, 0] == tris[end - 1, 1]:
            end += 1
        run = tris[k:end]
        loop = [run[0, 2], run[0, 0], *run[:, 1]]
        loop_flags = [edges[k, 2], *edges[k:end, 0], edges[end - 1, 1]]
        vertices += [int(v) for v in loop]
        flags += [bool(f) for f in loop_flags]
        counts.append(len(loop))
        k = end
    return np.array(vertices, np.int64), np.array(flags, bool), np.array(counts, np.int64)


def line_chains(draw: Draw) -> list[np.ndarray]:
    """A LINES draw's segments as GL_LINE_STRIP index lists: a segment that does not
    restart the stipple counter continues the previous one."""
    segments = np.asarray(draw.indices, np.uint32).reshape(-1, 2)
    restart = np.ones(len(segments), bool) if draw.stipple_restart is None else np.asarray(draw.stipple_restart, bool)
    chains: list[list[int]] = []
    for k, (a, b) in enumerate(segments):
        if restart[k] or not chains or chains[-1][-1] != a:
            chains.append([int(a), int(b)])
        else:
            chains[-1].append(int(b))
    return [np.array(c, np.uint32) for c in chains]


def _stipple_bytes(rows: tuple[int, ...]) -> bytes:
    """32 row masks (bit x = pixel x) as glPolygonStipple's 128 bytes, most significant bit first."""
    out = bytearray()
    for row in rows:
        for byte in range(4):
            value = 0
            for bit in range(8):
                if row >> (8 * byte + bit) & 1:
                    value |= 0x80 >> bit
            out.append(value)
    return bytes(out)


def _enable(GL, cap: int, on: bool) -> None:  # noqa: N803 (the GL module)
    (GL.glEnable if on else GL.glDisable)(cap)


def _bytes(raw: object) -> bytes:
    """glReadPixels' result (bytes or a numpy array, by PyOpenGL version) as bytes."""
    if isinstance(raw, (bytes, bytearray)):
        return bytes(raw)
    return np.ascontiguousarray(raw).tobytes()
