"""Per-fragment operations and the framebuffer's buffers, as the tracker keeps them.

The colour mask, the scissor test, the stencil test (front and back state), the
logic op, and the draw and read buffers (GL 2.1 sections 4.1.2-4.3.2), validated
as GL does.  Values live in the tracker's ``raster`` table (so glPushAttrib saves
them like the rest); :class:`FragmentOps` is mixed into the tracker.

What the framebuffer has comes from its :class:`~glfixed.frame.FramebufferConfig`:
without a depth (stencil) buffer the depth (stencil) test is off for every draw,
whatever glEnable says (GL 2.1 sections 4.1.5, 4.1.6), and glDrawBuffer /
glReadBuffer may only name buffers that exist (no stereo, no aux buffers).
"""

from __future__ import annotations

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import BACK, FRONT, Clear, FramebufferConfig, StencilFace
from glfixed.tracker import accumulation, defaults

#: the faces glStencil*Separate take, and the stencil tables each one sets
_FACE_TABLES = {
    GL_FRONT: (defaults.STENCIL_FRONT,),
    GL_BACK: (defaults.STENCIL_BACK,),
    GL_FRONT_AND_BACK: (defaults.STENCIL_FRONT, defaults.STENCIL_BACK),
}
_UINT32 = 0xFFFFFFFF
#: state read back as a GLuint bit mask
MASK_QUERIES = frozenset({GL_STENCIL_VALUE_MASK, GL_STENCIL_WRITEMASK,
                          GL_STENCIL_BACK_VALUE_MASK, GL_STENCIL_BACK_WRITEMASK})


def as_int32(value: int) -> int:
    """A GLuint as glGetIntegerv returns it (two's complement)."""
    value &= _UINT32
    return value - (1 << 32) if value >= 1 << 31 else value


class FragmentOps:
    """The tracker's per-fragment and framebuffer-buffer commands (a mixin of
    :class:`~glfixed.tracker.state.Tracker`, which provides ``raster``, ``caps``,
    ``changed`` and ``check_outside_begin_end``)."""

    config: FramebufferConfig
    raster: dict
    caps: dict

    def init_fragment_ops(self, width: int, height: int, config: FramebufferConfig) -> None:
        self.config = config
        self.raster.update(defaults.FRAGMENT_DEFAULTS)
        # the scissor box starts as the window's size (GL 2.1 table 6.19)
        self.raster[GL_SCISSOR_BOX] = (0, 0, int(width), int(height))
        initial = GL_BACK if config.double else GL_FRONT
        self.raster[GL_DRAW_BUFFER] = initial
        self.raster[GL_READ_BUFFER] = initial

    # -- commands ------------------------------------------------------------------
    def set_color_mask(self, red, green, blue, alpha) -> None:
        self.check_outside_begin_end("glColorMask")
        self.raster[GL_COLOR_WRITEMASK] = (bool(red), bool(green), bool(blue), bool(alpha))
        self.changed()

    def set_scissor(self, x: int, y: int, width: int, height: int) -> None:
        self.check_outside_begin_end("glScissor")
        if width < 0 or height < 0:
            raise GLError(GL_INVALID_VALUE, f"glScissor: negative size {width}x{height}")
        self.raster[GL_SCISSOR_BOX] = (int(x), int(y), int(width), int(height))
        self.changed()

    def _faces(self, face: int, command: str) -> tuple[tuple[int, ...], ...]:
        self.check_outside_begin_end(command)
        if face not in _FACE_TABLES:
            raise GLError(GL_INVALID_ENUM, f"{command}: not a face {int(face):#x}")
        return _FACE_TABLES[face]

    def set_stencil_func(self, face: int, func: int, ref: int, mask: int) -> None:
        """glStencilFunc(Separate): ref is kept as given (queries and draws clamp it)."""
        tables = self._faces(face, "glStencilFunc")
        if func not in defaults.STENCIL_FUNCS:
            raise GLError(GL_INVALID_ENUM, f"glStencilFunc: not a comparison {int(func):#x}")
        for names in tables:
            self.raster[names[0]] = int(func)
            self.raster[names[1]] = int(ref)
            self.raster[names[2]] = int(mask) & _UINT32
        self.changed()

    def set_stencil_op(self, face: int, fail: int, depth_fail: int, depth_pass: int) -> None:
        tables = self._faces(face, "glStencilOp")
        if any(op not in defaults.STENCIL_OPS for op in (fail, depth_fail, depth_pass)):
            raise GLError(GL_INVALID_ENUM, "glStencilOp: not a stencil operation")
        for names in tables:
            self.raster[names[3]] = int(fail)
            self.raster[names[4]] = int(depth_fail)
            self.raster[names[5]] = int(depth_pass)
        self.changed()

    def set_stencil_mask(self, face: int, mask: int) -> None:
        for names in self._faces(face, "glStencilMask"):
            self.raster[names[6]] = int(mask) & _UINT32
        self.changed()

    def set_clear_stencil(self, value: int) -> None:
        self.check_outside_begin_end("glClearStencil")
        self.raster[GL_STENCIL_CLEAR_VALUE] = int(value)

    def set_logic_op(self, op: int) -> None:
        self.check_outside_begin_end("glLogicOp")
        if op not in defaults.LOGIC_OPS:
            raise GLError(GL_INVALID_ENUM, f"glLogicOp: not a logic operation {int(op):#x}")
        self.raster[GL_LOGIC_OP_MODE] = int(op)
        self.changed()

    def set_draw_buffer(self, mode: int) -> None:
        self.check_outside_begin_end("glDrawBuffer")
        if mode not in defaults.BUFFER_NAMES:
            raise GLError(GL_INVALID_ENUM, f"glDrawBuffer: not a buffer {int(mode):#x}")
        if mode != GL_NONE and not self._existing(mode):
            raise GLError(GL_INVALID_OPERATION, f"glDrawBuffer({int(mode):#x}): none of its buffers exists")
        self.raster[GL_DRAW_BUFFER] = int(mode)
        self.changed()

    def set_read_buffer(self, mode: int) -> None:
        self.check_outside_begin_end("glReadBuffer")
        if mode not in defaults.READ_BUFFER_NAMES:
            raise GLError(GL_INVALID_ENUM, f"glReadBuffer: not a buffer {int(mode):#x}")
        if not self._existing(mode):
            raise GLError(GL_INVALID_OPERATION, f"glReadBuffer({int(mode):#x}): the buffer does not exist")
        self.raster[GL_READ_BUFFER] = int(mode)

    # -- what the framebuffer does with them --------------------------------------------
    def _existing(self, mode: int) -> tuple[int, ...]:
        """The colour buffers (FRONT, BACK) a buffer name indicates that the framebuffer has."""
        have = self.config.color_buffers
        return tuple(b for b in defaults.BUFFER_NAMES[mode] if b in have)

    def draw_buffers(self) -> tuple[int, ...]:
        """The colour buffers draws and clears write: FRONT and/or BACK, () for GL_NONE."""
        return self._existing(self.raster[GL_DRAW_BUFFER])

    def read_buffer(self) -> int:
        """The colour buffer glReadPixels reads: FRONT or BACK."""
        return self._existing(self.raster[GL_READ_BUFFER])[0]

    def stencil_ref(self, pname: int = GL_STENCIL_REF) -> int:
        """The reference clamped to [0, 2^s - 1] for s stencil bits, as GL uses it."""
        return min(max(self.raster[pname], 0), (1 << self.config.stencil_bits) - 1)

    def _stencil_face(self, names: tuple[int, ...]) -> StencilFace:
        r = self.raster
        return StencilFace(func=r[names[0]], ref=self.stencil_ref(names[1]), value_mask=r[names[2]],
                           fail=r[names[3]], depth_fail=r[names[4]], depth_pass=r[names[5]],
                           writemask=r[names[6]])

    def fragment_fields(self) -> dict:
        """The RenderState fields of this state."""
        caps, r = self.caps, self.raster
        logic = caps[GL_COLOR_LOGIC_OP]
        return {
            "color_mask": r[GL_COLOR_WRITEMASK],
            "scissor_test": caps[GL_SCISSOR_TEST],
            "scissor_box": r[GL_SCISSOR_BOX],
            "stencil_test": caps[GL_STENCIL_TEST] and self.config.stencil_bits > 0,
            "stencil_front": self._stencil_face(defaults.STENCIL_FRONT),
            "stencil_back": self._stencil_face(defaults.STENCIL_BACK),
            "logic_op": r[GL_LOGIC_OP_MODE] if logic else None,
            "draw_buffers": self.draw_buffers(),
            "multisample": caps[GL_MULTISAMPLE],
            # no depth buffer: the depth test always passes and nothing writes depth;
            # while the logic op is on, blending is off (GL 2.1 sections 4.1.6, 4.1.10)
            "depth_test": caps[GL_DEPTH_TEST] and self.config.depth_bits > 0,
            "blend": caps[GL_BLEND] and not logic,
        }

    def clear_command(self, mask: int) -> Clear | None:
        """The frame's Clear for glClear(``mask``), or None when it clears nothing."""
        r, config = self.raster, self.config
        buffers = self.draw_buffers()
        color = r[GL_COLOR_CLEAR_VALUE] if mask & GL_COLOR_BUFFER_BIT and buffers else None
        # glDepthMask(GL_FALSE) protects the depth buffer from glClear too
        depth = (r[GL_DEPTH_CLEAR_VALUE] if mask & GL_DEPTH_BUFFER_BIT and r[GL_DEPTH_WRITEMASK]
                 and config.depth_bits else None)
        top = (1 << config.stencil_bits) - 1
        stencil_mask = r[GL_STENCIL_WRITEMASK] & top
        stencil = r[GL_STENCIL_CLEAR_VALUE] & top if mask & GL_STENCIL_BUFFER_BIT and stencil_mask else None
        accum = r[GL_ACCUM_CLEAR_VALUE] if mask & GL_ACCUM_BUFFER_BIT and config.accum else None
        if color is None and depth is None and stencil is None and accum is None:
            return None
        return Clear(color=color, depth=depth, stencil=stencil, accum=accum, color_mask=r[GL_COLOR_WRITEMASK],
                     stencil_mask=stencil_mask,
                     scissor=r[GL_SCISSOR_BOX] if self.caps[GL_SCISSOR_TEST] else None,
                     draw_buffers=buffers)

    def framebuffer_queries(self) -> dict[int, object]:
        """glGet values that describe the framebuffer itself."""
        c = self.config
        return {
            GL_RED_BITS: 8, GL_GREEN_BITS: 8, GL_BLUE_BITS: 8, GL_ALPHA_BITS: 8 if c.alpha else 0,
            GL_DEPTH_BITS: c.depth_bits, GL_STENCIL_BITS: c.stencil_bits,
            GL_SAMPLES: c.samples, GL_SAMPLE_BUFFERS: int(c.samples > 0),
            GL_DOUBLEBUFFER: int(c.double), GL_STEREO: 0, GL_AUX_BUFFERS: defaults.AUX_BUFFERS,
            GL_INDEX_BITS: 0, GL_RGBA_MODE: 1, GL_INDEX_MODE: 0,
            **{pname: accumulation.ACCUM_BITS if c.accum else 0 for pname in accumulation.BITS_QUERIES},
            GL_STENCIL_REF: self.stencil_ref(GL_STENCIL_REF),
            GL_STENCIL_BACK_REF: self.stencil_ref(GL_STENCIL_BACK_REF),
            **{pname: as_int32(self.raster[pname]) for pname in MASK_QUERIES},
        }


#: the pnames :meth:`FragmentOps.framebuffer_queries` answers (so glGet builds that dict only for them)
FRAMEBUFFER_PNAMES = frozenset({
    GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS, GL_SAMPLES,
    GL_SAMPLE_BUFFERS, GL_DOUBLEBUFFER, GL_STEREO, GL_AUX_BUFFERS, GL_INDEX_BITS, GL_RGBA_MODE, GL_INDEX_MODE,
    *accumulation.BITS_QUERIES, GL_STENCIL_REF, GL_STENCIL_BACK_REF, *MASK_QUERIES,
})

__all__ = ["FragmentOps", "FRONT", "BACK", "FRAMEBUFFER_PNAMES"]
