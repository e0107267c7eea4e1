"""The scissor test, the stencil test and its operations, the logic op and the colour
mask (GL 2.1 sections 4.1.2, 4.1.5, 4.1.10, 4.2.2) on numpy fragments and buffers."""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_AND, GL_AND_INVERTED, GL_AND_REVERSE, GL_CLEAR, GL_COPY, GL_COPY_INVERTED, GL_DECR, GL_DECR_WRAP,
    GL_EQUIV, GL_INCR, GL_INCR_WRAP, GL_INVERT, GL_KEEP, GL_NAND, GL_NOOP, GL_NOR, GL_OR, GL_OR_INVERTED,
    GL_OR_REVERSE, GL_REPLACE, GL_SET, GL_XOR, GL_ZERO,
)
from glfixed.frame import StencilFace

from .framebuffer import depth_passes

STENCIL_MAX = 0xFF  # 8-bit stencil buffers


def inside_scissor(box: tuple[int, int, int, int], x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Which pixels (x, y) lie in the scissor box (x, y, width, height)."""
    bx, by, bw, bh = box
    return (x >= bx) & (x < bx + bw) & (y >= by) & (y < by + bh)


def stencil_passes(face: StencilFace, stored: np.ndarray) -> np.ndarray:
    """(ref & mask) func (stored & mask): the stencil test of GL 2.1 section 4.1.5."""
    mask = face.value_mask & STENCIL_MAX
    ref = np.full(stored.shape, face.ref & mask, np.int32)
    return depth_passes(face.func, ref, stored.astype(np.int32) & mask)


def stencil_operation(op: int, face: StencilFace, stored: np.ndarray) -> np.ndarray:
    """The new stencil values, the writemask applied: INCR/DECR saturate, the _WRAP
    forms wrap around 2^8, INVERT flips every bit."""
    s = stored.astype(np.int32)
    if op == GL_KEEP:
        return stored
    if op == GL_ZERO:
        value = np.zeros_like(s)
    elif op == GL_REPLACE:
        value = np.full_like(s, face.ref)
    elif op == GL_INCR:
        value = np.minimum(s + 1, STENCIL_MAX)
    elif op == GL_DECR:
        value = np.maximum(s - 1, 0)
    elif op == GL_INVERT:
        value = ~s
    elif op == GL_INCR_WRAP:
        value = s + 1
    elif op == GL_DECR_WRAP:
        value = s - 1
    else:
        raise ValueError(f"unknown stencil operation {op:#x}")
    mask = face.writemask & STENCIL_MAX
    return ((s & ~mask) | (value & mask)).astype(np.uint8) & STENCIL_MAX


def logic_op(op: int, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """glLogicOp's bitwise operation of uint8 source and destination colours."""
    s, d = src.astype(np.uint8), dst.astype(np.uint8)
    table = {
        GL_CLEAR: lambda: np.zeros_like(d),
        GL_AND: lambda: s & d,
        GL_AND_REVERSE: lambda: s & ~d,
        GL_COPY: lambda: s,
        GL_AND_INVERTED: lambda: ~s & d,
        GL_NOOP: lambda: d,
        GL_XOR: lambda: s ^ d,
        GL_OR: lambda: s | d,
        GL_NOR: lambda: ~(s | d),
        GL_EQUIV: lambda: ~(s ^ d),
        GL_INVERT: lambda: ~d,
        GL_OR_REVERSE: lambda: s | ~d,
        GL_COPY_INVERTED: lambda: ~s,
        GL_OR_INVERTED: lambda: ~s | d,
        GL_NAND: lambda: ~(s & d),
        GL_SET: lambda: np.full_like(d, 0xFF),
    }
    if op not in table:
        raise ValueError(f"unknown logic op {op:#x}")
    return table[op]().astype(np.uint8)


def depth_stencil(st, pix: np.ndarray, z: np.ndarray, front: np.ndarray, layers,
                  depth: np.ndarray, stencil: np.ndarray) -> np.ndarray:
    """Run the stencil and depth tests in order and update both buffers.

    ``layers`` yields index arrays whose fragments touch distinct pixels, in
    primitive order per pixel; ``front`` says per fragment whether the front face's
    stencil state applies.  Returns which fragments passed both tests.
    """
    passed = np.ones(len(pix), bool)
    if not (st.depth_test or st.stencil_test):
        return passed
    for ids in layers:
        p = pix[ids]
        z_ok = depth_passes(st.depth_func, z[ids], depth[p]) if st.depth_test else np.ones(len(ids), bool)
        ok = z_ok
        if st.stencil_test:
            ok = np.zeros(len(ids), bool)
            faces = front[ids]
            for face, sel in ((st.stencil_front, faces), (st.stencil_back, ~faces)):
                if not sel.any():
                    continue
                q = p[sel]
                stored = stencil[q]
                s_ok = stencil_passes(face, stored)
                zq = z_ok[sel]
                new = stored.copy()
                for op, which in ((face.fail, ~s_ok), (face.depth_fail, s_ok & ~zq), (face.depth_pass, s_ok & zq)):
                    if which.any():
                        new[which] = stencil_operation(op, face, stored[which])
                stencil[q] = new
                ok[sel] = s_ok & zq
        if st.depth_test and st.depth_mask:
            depth[p[ok]] = z[ids][ok]
        passed[ids] = ok
    return passed
