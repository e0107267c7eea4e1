"""The GPU backend's framebuffer, and the per-fragment state moderngl does not wrap.

moderngl 5 has no stencil test, logic op or draw-buffer choice, and its
renderbuffers are neither packed depth-stencil nor 32-bit depth, so this module
makes the framebuffer object itself with the GL entry points of the context's own
loader (ctypes) and hands moderngl a reference to it (``detect_framebuffer``):

* colour attachment 0 is the FRONT buffer, attachment 1 the BACK buffer of a
  double-buffered framebuffer (RGBA8, or RGB8 without alpha, so alpha reads and
  blends as 1); a DEPTH24_STENCIL8 or DEPTH_COMPONENT32 renderbuffer; all with 4
  samples when multisampled, resolved through a single-sample twin for reading;
* glDrawBuffer becomes glDrawBuffers over those attachments; GL_FRONT_AND_BACK
  writes both, with a program variant that outputs its colour twice
  (``DRAW_BOTH_BUFFERS`` in shaders/fixed.glsl);
* a swap blits the back attachment onto the front one.

The colour mask, scissor, stencil, logic op, GL_MULTISAMPLE and the multisample coverage
operations (alpha-to-coverage, alpha-to-one, glSampleCoverage) are set before every
draw whose state changed (:meth:`GpuFramebuffer.apply`), after moderngl's own
state (moderngl resets draw buffers and colour masks when it binds a framebuffer).
A shadow of what was last set skips the calls that would set a value again (a clear
sets some of the same state; :meth:`GpuFramebuffer.forget` drops the shadow when
someone else may have set any of it).

While nothing has written the stencil buffer since it was cleared to 0 (or the
framebuffer has no stencil bits to keep), a clear of the depth buffer clears the
stencil buffer too, to the 0 it holds: llvmpipe clears a whole packed depth-stencil
buffer at once, where clearing its depth alone reads and writes every pixel.
"""

from __future__ import annotations

import ctypes
from typing import Any

import moderngl
import numpy as np

from glfixed.errors import ContextError
from glfixed.frame import BACK, FRONT, Clear, FramebufferConfig, RenderState

# GL enums used here (GL 4.5 core values)
_FRAMEBUFFER, _READ_FRAMEBUFFER, _DRAW_FRAMEBUFFER, _RENDERBUFFER = 0x8D40, 0x8CA8, 0x8CA9, 0x8D41
_COLOR_ATTACHMENT0, _DEPTH_ATTACHMENT, _DEPTH_STENCIL_ATTACHMENT = 0x8CE0, 0x8D00, 0x821A
_FRAMEBUFFER_COMPLETE = 0x8CD5
_RGBA8, _RGB8, _DEPTH24_STENCIL8, _DEPTH_COMPONENT32 = 0x8058, 0x8051, 0x88F0, 0x81A7
_RGBA, _DEPTH_COMPONENT, _DEPTH_STENCIL = 0x1908, 0x1902, 0x84F9
_UNSIGNED_BYTE, _FLOAT, _UNSIGNED_INT_24_8 = 0x1401, 0x1406, 0x84FA
_COLOR_BIT, _DEPTH_BIT, _STENCIL_BIT = 0x4000, 0x0100, 0x0400
_NEAREST, _NONE = 0x2600, 0
_SCISSOR_TEST, _STENCIL_TEST, _COLOR_LOGIC_OP, _MULTISAMPLE = 0x0C11, 0x0B90, 0x0BF2, 0x809D
_SAMPLE_ALPHA_TO_COVERAGE, _SAMPLE_ALPHA_TO_ONE, _SAMPLE_COVERAGE = 0x809E, 0x809F, 0x80A0
_FRONT_FACE, _BACK_FACE = 0x0404, 0x0405
_PACK_ALIGNMENT = 0x0D05
#: the capabilities the shadow tracks
_CAPS = (_SCISSOR_TEST, _STENCIL_TEST, _COLOR_LOGIC_OP, _MULTISAMPLE, _SAMPLE_ALPHA_TO_COVERAGE,
         _SAMPLE_ALPHA_TO_ONE, _SAMPLE_COVERAGE)
# the shadow's keys of the other state (capabilities are keyed by their enums)
_DRAW_BUFFERS, _COLOR_MASK, _DEPTH_MASK, _DEPTH_RANGE, _SCISSOR_BOX = "draw", "colour mask", "depth mask", "range", "box"
_STENCIL_FUNC, _STENCIL_OP, _STENCIL_MASK, _LOGIC_OP, _COVERAGE = "func", "op", "mask", "logic", "coverage"
_CLEAR_COLOR, _CLEAR_DEPTH, _CLEAR_STENCIL = "clear colour", "clear depth", "clear stencil"
#: what moderngl's Framebuffer.use() sets
_BINDING_STATE = (_DRAW_BUFFERS, _SCISSOR_TEST, _SCISSOR_BOX, _COLOR_MASK, _DEPTH_MASK)

_u, _i, _f, _d, _b = ctypes.c_uint, ctypes.c_int, ctypes.c_float, ctypes.c_double, ctypes.c_ubyte
_SIGNATURES: dict[str, tuple[Any, tuple]] = {
    "glGenRenderbuffers": (None, (_i, ctypes.POINTER(_u))),
    "glDeleteRenderbuffers": (None, (_i, ctypes.POINTER(_u))),
    "glBindRenderbuffer": (None, (_u, _u)),
    "glRenderbufferStorageMultisample": (None, (_u, _i, _u, _i, _i)),
    "glGenFramebuffers": (None, (_i, ctypes.POINTER(_u))),
    "glDeleteFramebuffers": (None, (_i, ctypes.POINTER(_u))),
    "glBindFramebuffer": (None, (_u, _u)),
    "glFramebufferRenderbuffer": (None, (_u, _u, _u, _u)),
    "glCheckFramebufferStatus": (_u, (_u,)),
    "glDrawBuffers": (None, (_i, ctypes.POINTER(_u))),
    "glReadBuffer": (None, (_u,)),
    "glBlitFramebuffer": (None, (_i, _i, _i, _i, _i, _i, _i, _i, _u, _u)),
    "glReadPixels": (None, (_i, _i, _i, _i, _u, _u, ctypes.c_void_p)),
    "glPixelStorei": (None, (_u, _i)),
    "glEnable": (None, (_u,)),
    "glDisable": (None, (_u,)),
    "glColorMask": (None, (_b, _b, _b, _b)),
    "glDepthMask": (None, (_b,)),
    "glScissor": (None, (_i, _i, _i, _i)),
    "glStencilFuncSeparate": (None, (_u, _u, _i, _u)),
    "glStencilOpSeparate": (None, (_u, _u, _u, _u)),
    "glStencilMaskSeparate": (None, (_u, _u)),
    "glLogicOp": (None, (_u,)),
    "glClearColor": (None, (_f, _f, _f, _f)),
    "glClearDepth": (None, (_d,)),
    "glClearStencil": (None, (_i,)),
    "glClear": (None, (_u,)),
    "glDepthRange": (None, (_d, _d)),
    "glSampleCoverage": (None, (_f, _b)),
    "glFlush": (None, ()),
}


class RawGL:
    """The GL functions above, from the loader of a moderngl context (EGL, OSMesa or a window's)."""

    def __init__(self, ctx: moderngl.Context) -> None:
        loader = getattr(ctx.mglo, "_context", None) or getattr(ctx, "_glfixed_loader", None)
        if loader is None or not hasattr(loader, "load_opengl_function"):
            raise ContextError("this moderngl context exposes no GL loader; glfixed needs one for stencil and logic ops")
        for name, (restype, argtypes) in _SIGNATURES.items():
            address = loader.load_opengl_function(name)
            if not address:
                raise ContextError(f"the GL context lacks {name}")
            setattr(self, name, ctypes.CFUNCTYPE(restype, *argtypes)(address))


def _new_bytes(size: int) -> tuple[bytes, int]:
    """A new, unfilled ``bytes`` of ``size`` and the address of its data, for GL to write
    into before anyone else sees it (the C API's ``PyBytes_FromStringAndSize(NULL, n)``
    contract): a read as bytes needs no copy out of an array (``tobytes`` of a 1 MB frame
    cost 0.6 ms here, the read itself 0.06 ms)."""
    data = _bytes_from_size(None, size)
    return data, _bytes_address(data)


_bytes_from_size = ctypes.pythonapi.PyBytes_FromStringAndSize
_bytes_from_size.restype = ctypes.py_object
_bytes_from_size.argtypes = (ctypes.c_void_p, ctypes.c_ssize_t)
_bytes_address = ctypes.pythonapi.PyBytes_AsString
_bytes_address.restype = ctypes.c_void_p
_bytes_address.argtypes = (ctypes.py_object,)


def _uints(values) -> ctypes.Array:
    values = list(values)
    return (_u * len(values))(*values)


def both_buffers(state: RenderState) -> bool:
    """Whether the draw writes the front and the back buffer (GL_FRONT_AND_BACK, GL_LEFT)."""
    return state.draw_buffers is not None and len(state.draw_buffers) == 2


class FramebufferStorage:
    """One set of renderbuffers in one framebuffer object (the drawn one or its resolve twin),
    the buffers ``config`` names; ``glo`` is the framebuffer's GL name."""

    def __init__(self, gl: RawGL, config: FramebufferConfig, width: int, height: int, samples: int) -> None:
        self.gl = gl
        count = len(config.color_buffers) + 1
        self.renderbuffers = (_u * count)()
        gl.glGenRenderbuffers(count, self.renderbuffers)
        fbo = _u()
        gl.glGenFramebuffers(1, ctypes.byref(fbo))
        self.glo = fbo.value
        gl.glBindFramebuffer(_FRAMEBUFFER, self.glo)
        color_format = _RGBA8 if config.alpha else _RGB8
        for k in range(count - 1):
            self._attach(self.renderbuffers[k], color_format, _COLOR_ATTACHMENT0 + k, width, height, samples)
        if config.depth_bits == 32:
            self._attach(self.renderbuffers[count - 1], _DEPTH_COMPONENT32, _DEPTH_ATTACHMENT, width, height, samples)
        elif config.depth_bits or config.stencil_bits:  # one packed buffer (a missing one goes unused)
            self._attach(self.renderbuffers[count - 1], _DEPTH24_STENCIL8, _DEPTH_STENCIL_ATTACHMENT,
                         width, height, samples)
        status = gl.glCheckFramebufferStatus(_FRAMEBUFFER)
        if status != _FRAMEBUFFER_COMPLETE:
            raise ContextError(f"the framebuffer object is incomplete (status {status:#06x}) for {config}")

    def _attach(self, rb: int, internal: int, attachment: int, width: int, height: int, samples: int) -> None:
        self.gl.glBindRenderbuffer(_RENDERBUFFER, rb)
        self.gl.glRenderbufferStorageMultisample(_RENDERBUFFER, samples, internal, width, height)
        self.gl.glFramebufferRenderbuffer(_FRAMEBUFFER, attachment, _RENDERBUFFER, rb)

    def release(self) -> None:
        self.gl.glDeleteFramebuffers(1, ctypes.byref(_u(self.glo)))
        self.gl.glDeleteRenderbuffers(len(self.renderbuffers), self.renderbuffers)


class GpuFramebuffer:
    """The framebuffer a :class:`~glfixed.backends.gpu.GpuBackend` draws into.

    ``external``: a moderngl framebuffer to draw into instead (a window's screen); it
    has the one colour buffer it has, and draw buffers are not chosen.
    """

    def __init__(self, ctx: moderngl.Context, config: FramebufferConfig, width: int, height: int,
                 external: moderngl.Framebuffer | None = None) -> None:
        self.ctx = ctx
        self.gl = RawGL(ctx)
        self.config = config
        self.width, self.height = int(width), int(height)
        self.external = external
        self._storage: FramebufferStorage | None = None
        self._resolve: FramebufferStorage | None = None
        #: what was last set through :meth:`_set` / :meth:`_cap` (key -> arguments)
        self._shadow: dict[object, object] = {}
        self._state_calls: dict[RenderState, tuple] = {}  # a state's calls, for :meth:`apply`
        #: set when state :meth:`apply` sets may have changed since it last ran
        self.touched = True
        #: the stencil buffer holds 0 everywhere (or has no bits to keep): see the module's doc
        self._zero_stencil = False
        gl = self.gl
        self._togglers = {cap: _toggler(gl, cap) for cap in _CAPS}
        if external is not None:
            self.fbo = external
            return
        self._storage = FramebufferStorage(self.gl, config, self.width, self.height, config.samples)
        if config.samples:
            self._resolve = FramebufferStorage(self.gl, config, self.width, self.height, 0)
        self.fbo = ctx.detect_framebuffer(self._storage.glo)
        self._resolve_fbo = ctx.detect_framebuffer(self._resolve.glo) if self._resolve else None
        if config.depth_bits != 32 and (config.depth_bits or config.stencil_bits):
            # a packed depth-stencil buffer: its stencil starts at 0
            gl = self.gl
            gl.glBindFramebuffer(_FRAMEBUFFER, self._storage.glo)
            gl.glDisable(_SCISSOR_TEST)
            gl.glStencilMaskSeparate(_FRONT_FACE, 0xFF)
            gl.glClearStencil(0)
            gl.glClear(_STENCIL_BIT)
            self._zero_stencil = True

    # -- the shadow of the state set here ---------------------------------------------
    def forget(self) -> None:
        """Someone else may have set any of the state this framebuffer sets: set it all again."""
        self._shadow.clear()
        self.touched = True

    def rebound(self) -> None:
        """moderngl bound the framebuffer (``fbo.use()``), which sets the draw buffers, the
        scissor test and box, the colour and depth masks of its own."""
        for key in _BINDING_STATE:
            self._shadow.pop(key, None)
        self.touched = True

    def stencil_written(self) -> None:
        """Something other than a draw through :meth:`apply` wrote the stencil buffer
        (a stencil pixel rectangle): it may hold other values than 0 now."""
        self._zero_stencil = False

    def _set(self, key: object, fn, *args) -> None:
        """``fn(*args)`` unless the last call for ``key`` had the same arguments."""
        if self._shadow.get(key) != args:
            fn(*args)
            self._shadow[key] = args

    def _cap(self, cap: int, on: bool) -> None:
        """glEnable / glDisable ``cap`` (the shadow keeps ``(on,)`` under the enum)."""
        self._set(cap, self._togglers[cap], bool(on))

    # -- state -----------------------------------------------------------------------
    def _draw_buffers(self, buffers: tuple[int, ...] | None) -> None:
        if self.external is not None:
            return
        if buffers is None:
            buffers = (self.config.default_buffer,)
        if self._shadow.get(_DRAW_BUFFERS) != buffers:
            attachments = [self._attachment(b) for b in buffers] or [_NONE]
            self.gl.glDrawBuffers(len(attachments), _uints(attachments))
            self._shadow[_DRAW_BUFFERS] = buffers

    def _attachment(self, buffer: int) -> int:
        return _COLOR_ATTACHMENT0 + self.config.color_buffers.index(buffer)

    def apply(self, state: RenderState) -> None:
        """Set the state of ``state`` that moderngl does not set: per-fragment operations,
        draw buffers and the depth range (the viewport transform's z)."""
        calls = self._state_calls.get(state)
        if calls is None:
            calls = self._calls(state)
            if len(self._state_calls) > 64:
                self._state_calls.clear()
            self._state_calls[state] = calls
        self._draw_buffers(state.draw_buffers)
        shadow = self._shadow
        for key, fn, args in calls:
            if shadow.get(key) != args:
                fn(*args)
                shadow[key] = args
        if state.stencil_test:
            self._zero_stencil = False  # the draw may write the stencil buffer
        self.touched = False

    def _calls(self, state: RenderState) -> tuple:
        """(shadow key, GL function, arguments) of everything :meth:`apply` sets for ``state``."""
        gl = self.gl
        calls = [
            (_COLOR_MASK, gl.glColorMask, tuple(int(bool(c)) for c in state.color_mask)),
            (_DEPTH_MASK, gl.glDepthMask, (int(bool(state.depth_mask)),)),
            (_DEPTH_RANGE, gl.glDepthRange, tuple(float(v) for v in state.depth_range)),
        ]

        def cap(c: int, on: bool) -> None:
            calls.append((c, self._togglers[c], (bool(on),)))

        cap(_SCISSOR_TEST, state.scissor_test)
        if state.scissor_test:
            calls.append((_SCISSOR_BOX, gl.glScissor, tuple(int(v) for v in state.scissor_box)))
        cap(_STENCIL_TEST, state.stencil_test)
        if state.stencil_test:
            for face, s in ((_FRONT_FACE, state.stencil_front), (_BACK_FACE, state.stencil_back)):
                calls.append(((_STENCIL_FUNC, face), gl.glStencilFuncSeparate,
                              (face, s.func, s.ref, s.value_mask & 0xFFFFFFFF)))
                calls.append(((_STENCIL_OP, face), gl.glStencilOpSeparate, (face, s.fail, s.depth_fail, s.depth_pass)))
                calls.append(((_STENCIL_MASK, face), gl.glStencilMaskSeparate, (face, s.writemask & 0xFFFFFFFF)))
        cap(_COLOR_LOGIC_OP, state.logic_op is not None)
        if state.logic_op is not None:
            calls.append((_LOGIC_OP, gl.glLogicOp, (state.logic_op,)))
        cap(_MULTISAMPLE, state.multisample)
        # the multisample fragment operations (the state says False where none is in effect)
        cap(_SAMPLE_ALPHA_TO_COVERAGE, state.sample_alpha_to_coverage)
        cap(_SAMPLE_ALPHA_TO_ONE, state.sample_alpha_to_one)
        cap(_SAMPLE_COVERAGE, state.sample_coverage)
        if state.sample_coverage:
            calls.append((_COVERAGE, gl.glSampleCoverage,
                          (float(state.sample_coverage_value), int(bool(state.sample_coverage_invert)))))
        return tuple(calls)

    # -- commands --------------------------------------------------------------------
    def clear(self, c: Clear) -> None:
        """glClear through the masks, the scissor box and the draw buffers (nothing else
        applies: no sample coverage either)."""
        gl = self.gl
        gl.glBindFramebuffer(_FRAMEBUFFER, self.fbo.glo)
        self._draw_buffers(c.draw_buffers)
        for cap in (_COLOR_LOGIC_OP, _SAMPLE_ALPHA_TO_COVERAGE, _SAMPLE_ALPHA_TO_ONE, _SAMPLE_COVERAGE):
            self._cap(cap, False)
        self._cap(_SCISSOR_TEST, c.scissor is not None)
        if c.scissor is not None:
            self._set(_SCISSOR_BOX, gl.glScissor, *(int(v) for v in c.scissor))
        bits = 0
        if c.color is not None:
            self._set(_COLOR_MASK, gl.glColorMask, *(int(bool(m)) for m in c.color_mask))
            self._set(_CLEAR_COLOR, gl.glClearColor, *(min(max(float(x), 0.0), 1.0) for x in c.color))
            bits |= _COLOR_BIT
        if c.depth is not None:
            self._set(_DEPTH_MASK, gl.glDepthMask, 1)
            self._set(_CLEAR_DEPTH, gl.glClearDepth, min(max(float(c.depth), 0.0), 1.0))
            bits |= _DEPTH_BIT
        stencil, mask = c.stencil, c.stencil_mask
        if stencil is None and c.depth is not None and self._zero_stencil:
            stencil, mask = 0, 0xFF  # the 0 it holds: one clear of the packed buffer
        if stencil is not None:
            self._set((_STENCIL_MASK, _FRONT_FACE), gl.glStencilMaskSeparate, _FRONT_FACE, mask)
            self._set(_CLEAR_STENCIL, gl.glClearStencil, int(stencil))
            bits |= _STENCIL_BIT
            if int(stencil) & mask:
                self._zero_stencil = False
        if bits:
            gl.glClear(bits)
        self.touched = True

    def copy_color(self, buffer: int | None, target: moderngl.Framebuffer) -> None:
        """Colour buffer ``buffer`` (None: the default one), resolved, into ``target``'s
        attachment 0 (same size), whatever the scissor box and colour mask say."""
        if self.external is not None:
            self.ctx.copy_framebuffer(target, self.fbo)
            return
        gl = self.gl
        buffer = self.config.default_buffer if buffer is None else buffer
        gl.glDisable(_SCISSOR_TEST)
        gl.glColorMask(1, 1, 1, 1)
        source = self._source(buffer, _COLOR_BIT)
        gl.glBindFramebuffer(_READ_FRAMEBUFFER, source)
        gl.glBindFramebuffer(_DRAW_FRAMEBUFFER, target.glo)
        gl.glDrawBuffers(1, _uints([_COLOR_ATTACHMENT0]))
        w, h = self.width, self.height
        gl.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, _COLOR_BIT, _NEAREST)
        gl.glBindFramebuffer(_FRAMEBUFFER, self.fbo.glo)

    def draw_buffer_list(self, buffers: tuple[int, ...] | None) -> tuple[int, ...]:
        """The colour buffers ``buffers`` names one by one (None: the default one; a
        window's screen has its one)."""
        if self.external is not None or buffers is None:
            return (self.config.default_buffer,)
        return tuple(buffers)

    def accum_pass_state(self, scissor: tuple[int, int, int, int] | None, buffer: int | None,
                         color_mask: tuple[bool, bool, bool, bool]) -> None:
        """The raw state of a glAccum pass into the bound framebuffer: only the scissor
        test (``scissor``; None: off) and ``color_mask`` apply, written to the colour
        buffer ``buffer`` of this framebuffer (None: the bound framebuffer is another one)."""
        gl = self.gl
        for cap in (_STENCIL_TEST, _COLOR_LOGIC_OP, _SAMPLE_ALPHA_TO_COVERAGE, _SAMPLE_ALPHA_TO_ONE, _SAMPLE_COVERAGE):
            gl.glDisable(cap)
        self._togglers[_SCISSOR_TEST](scissor is not None)  # the caller forgets the shadow afterwards
        if scissor is not None:
            gl.glScissor(*(int(v) for v in scissor))
        if buffer is not None and self.external is None:
            gl.glDrawBuffers(1, _uints([self._attachment(buffer)]))
        gl.glColorMask(*(int(bool(m)) for m in color_mask))

    def swap(self) -> None:
        """The back attachment's colour onto the front attachment."""
        if self._storage is None or BACK not in self.config.color_buffers:
            return
        gl = self.gl
        glo = self._storage.glo
        gl.glBindFramebuffer(_READ_FRAMEBUFFER, glo)
        gl.glBindFramebuffer(_DRAW_FRAMEBUFFER, glo)
        gl.glReadBuffer(self._attachment(BACK))
        self._draw_buffers((FRONT,))
        self._cap(_SCISSOR_TEST, False)
        self._set(_COLOR_MASK, gl.glColorMask, 1, 1, 1, 1)
        w, h = self.width, self.height
        gl.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, _COLOR_BIT, _NEAREST)
        gl.glBindFramebuffer(_FRAMEBUFFER, glo)
        self.touched = True

    # -- reading ---------------------------------------------------------------------
    def _source(self, buffer: int | None, bits: int) -> int:
        """The framebuffer object to read ``buffer`` (or the depth/stencil) from: the drawn
        one, or for a multisampled one its resolve twin after a resolving blit."""
        gl = self.gl
        glo = self._storage.glo
        gl.glBindFramebuffer(_READ_FRAMEBUFFER, glo)
        if buffer is not None:  # the buffer read, or the blit's source
            gl.glReadBuffer(self._attachment(buffer))
        if self._resolve is None:
            return glo
        gl.glBindFramebuffer(_DRAW_FRAMEBUFFER, self._resolve.glo)
        if buffer is not None:
            gl.glDrawBuffers(1, _uints([self._attachment(buffer)]))  # the resolve twin's own
        self._cap(_SCISSOR_TEST, False)
        self._set(_COLOR_MASK, gl.glColorMask, 1, 1, 1, 1)
        self._set(_DEPTH_MASK, gl.glDepthMask, 1)
        self._set((_STENCIL_MASK, _FRONT_FACE), gl.glStencilMaskSeparate, _FRONT_FACE, 0xFF)
        self.touched = True
        w, h = self.width, self.height
        gl.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, bits, _NEAREST)
        gl.glBindFramebuffer(_READ_FRAMEBUFFER, self._resolve.glo)
        if buffer is not None:
            gl.glReadBuffer(self._attachment(buffer))
        return self._resolve.glo

    def _read(self, buffer: int | None, bits: int, fmt: int, kind: int, dtype, channels: int,
              region: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """``region`` (x, y, width, height; None: all) of a buffer, read straight into the result."""
        gl = self.gl
        self._source(buffer, bits)
        x, y, w, h = region if region is not None else (0, 0, self.width, self.height)
        out = np.empty((h, w, channels), dtype)
        gl.glPixelStorei(_PACK_ALIGNMENT, 1)
        gl.glReadPixels(x, y, w, h, fmt, kind, out.ctypes.data)
        gl.glBindFramebuffer(_FRAMEBUFFER, self.fbo.glo)
        return out

    def read_color_bytes(self, buffer: int | None, region: tuple[int, int, int, int]) -> bytes:
        """``region`` (x, y, width, height) of a colour buffer as RGBA bytes, bottom row
        first, rows unpadded, read by GL straight into the result."""
        buffer = self.config.default_buffer if buffer is None else buffer
        if self.external is not None:
            return self.read_color(buffer, region).tobytes()
        gl = self.gl
        self._source(buffer, _COLOR_BIT)
        x, y, w, h = region
        data, address = _new_bytes(w * h * 4)
        gl.glPixelStorei(_PACK_ALIGNMENT, 1)
        gl.glReadPixels(x, y, w, h, _RGBA, _UNSIGNED_BYTE, address)
        gl.glBindFramebuffer(_FRAMEBUFFER, self.fbo.glo)
        return data

    def read_color(self, buffer: int | None, region: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """(height, width, 4) uint8, row 0 at the bottom, of ``region`` (x, y, width,
        height; None: all); a multisampled buffer resolved."""
        buffer = self.config.default_buffer if buffer is None else buffer
        if self.external is not None:
            region = region if region is not None else (0, 0, self.width, self.height)
            out = np.empty((region[3], region[2], 4), dtype=np.uint8)
            self.fbo.read_into(out, viewport=tuple(region), components=4, alignment=1)
            return out
        return self._read(buffer, _COLOR_BIT, _RGBA, _UNSIGNED_BYTE, np.uint8, 4, region)

    def read_depth(self) -> np.ndarray:
        if not (self.config.depth_bits or self.config.stencil_bits):
            return np.ones((self.height, self.width), np.float32)  # no depth buffer: nothing ever wrote one
        if self.external is not None:
            data = self.fbo.read(viewport=(0, 0, self.width, self.height), components=1,
                                 attachment=-1, alignment=1, dtype="f4")
            return np.frombuffer(data, np.float32).reshape(self.height, self.width).copy()
        return self._read(None, _DEPTH_BIT, _DEPTH_COMPONENT, _FLOAT, np.float32, 1)[..., 0]

    def read_stencil(self) -> np.ndarray:
        if self.external is not None or not self.config.stencil_bits:
            return np.zeros((self.height, self.width), np.uint8)
        packed = self._read(None, _STENCIL_BIT | _DEPTH_BIT, _DEPTH_STENCIL, _UNSIGNED_INT_24_8, np.uint32, 1)
        return (packed[..., 0] & 0xFF).astype(np.uint8)

    def displayed(self) -> moderngl.Framebuffer:
        """A single-sample moderngl framebuffer whose read buffer holds what a window
        shows (the front buffer, resolved), for blitting to the screen."""
        if self.external is not None:
            return self.fbo
        glo = self._source(FRONT, _COLOR_BIT)
        self.gl.glBindFramebuffer(_FRAMEBUFFER, self.fbo.glo)
        return self._resolve_fbo if glo != self._storage.glo else self.fbo

    def release(self) -> None:
        for storage in (self._storage, self._resolve):
            if storage is not None:
                storage.release()
        self._storage = self._resolve = None


def _toggler(gl: RawGL, cap: int):
    """A function of ``on`` that enables or disables ``cap``."""
    def toggle(on: bool) -> None:
        (gl.glEnable if on else gl.glDisable)(cap)
    return toggle
