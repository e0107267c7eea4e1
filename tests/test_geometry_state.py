"""The state of polygon modes, polygon offset, stipples, edge flags and clip planes: defaults,
queries, GL's error rules, display lists and glPushAttrib groups (GL 2.1 tables 6.5-6.14,
sections 5.4 and 6.1.14).

Defaults and queries are also checked against Mesa's own answers (PyOpenGL on a
compatibility context) after the same calls.
"""

from __future__ import annotations

import numpy as np
import pytest

from glfixed.gl import *  # noqa: F403

CAPS = (GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_LINE_STIPPLE,
        GL_POLYGON_STIPPLE, *(GL_CLIP_PLANE0 + i for i in range(8)))


@pytest.fixture
def gl(contexts):
    ctx = contexts.get("cpu", 8, 8)
    ctx.make_current()
    ctx.reset_state()
    yield ctx
    ctx.reset_state()


def _state(g) -> dict:
    """Every query of this module's state through a GL module ``g`` (glfixed.gl or PyOpenGL)."""
    ints = lambda pname: tuple(int(v) for v in np.atleast_1d(g.glGetIntegerv(pname)))  # noqa: E731
    floats = lambda pname: tuple(round(float(v), 6) for v in np.atleast_1d(g.glGetFloatv(pname)))  # noqa: E731
    return {
        "polygon_mode": ints(g.GL_POLYGON_MODE),
        "offset": floats(g.GL_POLYGON_OFFSET_FACTOR) + floats(g.GL_POLYGON_OFFSET_UNITS),
        "line_stipple": ints(g.GL_LINE_STIPPLE_PATTERN) + ints(g.GL_LINE_STIPPLE_REPEAT),
        "edge_flag": bool(g.glGetBooleanv(g.GL_EDGE_FLAG)),
        "max_clip_planes": ints(g.GL_MAX_CLIP_PLANES),
        "caps": tuple(bool(g.glIsEnabled(c)) for c in CAPS),
        "edge_flag_array": bool(g.glIsEnabled(g.GL_EDGE_FLAG_ARRAY)),
        "planes": tuple(tuple(round(float(v), 6) for v in g.glGetClipPlane(g.GL_CLIP_PLANE0 + i)) for i in (0, 3, 7)),
        "stipple": bytes(np.asarray(g.glGetPolygonStipple(), np.uint8).tobytes()),
    }


def _calls(g) -> None:
    g.glPolygonMode(g.GL_FRONT, g.GL_LINE)
    g.glPolygonMode(g.GL_BACK, g.GL_POINT)
    g.glPolygonOffset(1.5, -2.0)
    g.glLineStipple(300, 0xABCD)  # factor clamped to 256
    g.glEdgeFlag(g.GL_FALSE)
    for cap in (g.GL_POLYGON_OFFSET_LINE, g.GL_LINE_STIPPLE, g.GL_POLYGON_STIPPLE, g.GL_CLIP_PLANE0 + 3):
        g.glEnable(cap)
    g.glEnableClientState(g.GL_EDGE_FLAG_ARRAY)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(1.0, 2.0, 3.0)
    g.glRotatef(90.0, 0.0, 0.0, 1.0)
    g.glClipPlane(g.GL_CLIP_PLANE0 + 3, (1.0, 2.0, 3.0, 4.0))
    g.glClipPlane(g.GL_CLIP_PLANE0 + 7, (0.0, 0.0, 1.0, 0.5))
    g.glLoadIdentity()
    g.glPolygonStipple(bytes(range(128)))


def test_defaults(gl):
    s = _state(glfixed_gl())
    assert s["polygon_mode"] == (GL_FILL, GL_FILL)
    assert s["offset"] == (0.0, 0.0) and s["line_stipple"] == (0xFFFF, 1) and s["edge_flag"] is True
    assert s["max_clip_planes"] == (8,) and not any(s["caps"]) and not s["edge_flag_array"]
    assert s["planes"] == ((0.0,) * 4,) * 3 and s["stipple"] == b"\xff" * 128
    state = gl.tracker.render_state()
    assert (state.polygon_stipple, state.line_stipple, state.clip_planes, state.unfilled) == (None, None, (), False)


def glfixed_gl():
    import glfixed.gl

    return glfixed.gl


@pytest.mark.needs("legacy")
def test_defaults_and_queries_match_mesa(gl):
    from glfixed.contexts.compat import create_compat_context

    mesa_ctx = create_compat_context(8, 8)
    try:
        with mesa_ctx.current():
            mesa_defaults = _state(mesa_ctx.GL)
            _calls(mesa_ctx.GL)
            mesa_after = _state(mesa_ctx.GL)
    finally:
        mesa_ctx.release()
    ours_defaults = _state(glfixed_gl())
    _calls(glfixed_gl())
    assert glGetError() == GL_NO_ERROR
    assert ours_defaults == mesa_defaults
    assert _state(glfixed_gl()) == mesa_after


def test_render_state_follows(gl):
    _calls(glfixed_gl())
    state = gl.tracker.render_state()
    assert (state.polygon_mode_front, state.polygon_mode_back) == (GL_LINE, GL_POINT) and state.unfilled
    assert (state.polygon_offset_factor, state.polygon_offset_units) == (1.5, -2.0)
    assert (state.polygon_offset_fill, state.polygon_offset_line, state.polygon_offset_point) == (False, True, False)
    assert state.line_stipple == (256, 0xABCD)
    assert len(state.clip_planes) == 1 and np.allclose(state.clip_planes[0], glGetClipPlane(GL_CLIP_PLANE3))
    row0 = state.polygon_stipple[0]  # bytes 0, 1, 2, 3, most significant bit leftmost: x = 15, 22, 30, 31
    assert [x for x in range(32) if row0 >> x & 1] == [15, 22, 30, 31]


@pytest.mark.parametrize("call, error", [
    (lambda: glPolygonMode(GL_LEFT, GL_LINE), GL_INVALID_ENUM),
    (lambda: glPolygonMode(GL_FRONT, GL_TRIANGLES), GL_INVALID_ENUM),
    (lambda: glClipPlane(GL_CLIP_PLANE0 + 8, (1.0, 0.0, 0.0, 0.0)), GL_INVALID_ENUM),
    (lambda: glClipPlane(GL_LIGHT0, (1.0, 0.0, 0.0, 0.0)), GL_INVALID_ENUM),
    (lambda: glGetClipPlane(GL_CLIP_PLANE0 - 1), GL_INVALID_ENUM),
    (lambda: glEnable(GL_CLIP_PLANE0 + 8), GL_INVALID_ENUM),
    (lambda: glPolygonStipple(bytes(100)), GL_INVALID_OPERATION),
], ids=["mode-face", "mode-mode", "plane-8", "plane-light", "get-plane", "enable-plane-8", "stipple-short"])
def test_errors_change_nothing(gl, call, error):
    before = _state(glfixed_gl())
    call()
    assert glGetError() == error
    assert glGetError() == GL_NO_ERROR
    assert _state(glfixed_gl()) == before


@pytest.mark.parametrize("call", [
    lambda: glPolygonMode(GL_FRONT, GL_LINE), lambda: glPolygonOffset(1.0, 1.0), lambda: glLineStipple(2, 0x00FF),
    lambda: glPolygonStipple(bytes(128)), lambda: glGetPolygonStipple(), lambda: glClipPlane(GL_CLIP_PLANE0, (1, 0, 0, 0)),
    lambda: glGetClipPlane(GL_CLIP_PLANE0), lambda: glEdgeFlagPointer(0, np.zeros(4, np.uint8)),
    lambda: glEnable(GL_CLIP_PLANE1),
], ids=["glPolygonMode", "glPolygonOffset", "glLineStipple", "glPolygonStipple", "glGetPolygonStipple",
        "glClipPlane", "glGetClipPlane", "glEdgeFlagPointer", "glEnable"])
def test_between_begin_end_is_invalid_operation(gl, call):
    before = _state(glfixed_gl())
    glBegin(GL_TRIANGLES)
    call()
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert _state(glfixed_gl()) == before


def test_edge_flag_is_allowed_between_begin_end(gl):
    glBegin(GL_POLYGON)
    glEdgeFlag(GL_FALSE)
    glEdgeFlagv([GL_TRUE])
    glEdgeFlagv([0])
    glEnd()
    assert glGetError() == GL_NO_ERROR and glGetBooleanv(GL_EDGE_FLAG) is False


def test_line_stipple_keeps_16_bits_and_clamps_the_factor(gl):
    glLineStipple(0, 0x1ABCD)
    assert (glGetIntegerv(GL_LINE_STIPPLE_PATTERN), glGetIntegerv(GL_LINE_STIPPLE_REPEAT)) == (0xABCD, 1)
    glLineStipple(-5, 0)
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 1 and glGetError() == GL_NO_ERROR


def test_polygon_stipple_round_trip_with_the_pack_state(gl):
    pattern = bytes((7 * i) % 256 for i in range(128))
    glPolygonStipple(pattern)
    assert bytes(glGetPolygonStipple().tobytes()) == pattern
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE)
    reversed_bits = bytes(int(f"{b:08b}"[::-1], 2) for b in pattern)
    assert bytes(glGetPolygonStipple().tobytes()) == reversed_bits
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE)
    glPixelStorei(GL_PACK_ALIGNMENT, 8)  # rows of 4 bytes padded to 8
    packed = glGetPolygonStipple()
    assert len(packed) == 31 * 8 + 4 and bytes(packed[8:12].tobytes()) == pattern[4:8]


def test_display_lists_compile_the_commands(gl):
    """Everything compiles; glPolygonStipple keeps the bytes of compile time and glClipPlane
    takes the modelview of execution time; glEdgeFlagPointer is client state (not compiled)."""
    pattern = bytearray(128)
    glNewList(1, GL_COMPILE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glPolygonOffset(2.0, 3.0)
    glLineStipple(4, 0x0F0F)
    glPolygonStipple(bytes(pattern))
    glClipPlane(GL_CLIP_PLANE2, (1.0, 0.0, 0.0, 0.0))
    glEnable(GL_CLIP_PLANE2)
    glEdgeFlag(GL_FALSE)
    glEdgeFlagPointer(0, np.zeros(3, np.uint8))
    glEndList()
    assert glGetIntegerv(GL_POLYGON_MODE).tolist() == [GL_FILL, GL_FILL] and glGetBooleanv(GL_EDGE_FLAG)
    assert not glIsEnabled(GL_CLIP_PLANE2)
    pattern[:] = b"\x55" * 128  # the list keeps what it read
    glTranslatef(5.0, 0.0, 0.0)
    glCallList(1)
    assert glGetIntegerv(GL_POLYGON_MODE).tolist() == [GL_LINE, GL_LINE]
    assert (float(glGetFloatv(GL_POLYGON_OFFSET_FACTOR)), float(glGetFloatv(GL_POLYGON_OFFSET_UNITS))) == (2.0, 3.0)
    assert (glGetIntegerv(GL_LINE_STIPPLE_REPEAT), glGetIntegerv(GL_LINE_STIPPLE_PATTERN)) == (4, 0x0F0F)
    assert bytes(glGetPolygonStipple().tobytes()) == bytes(128)
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE2), (1.0, 0.0, 0.0, -5.0)) and glIsEnabled(GL_CLIP_PLANE2)
    assert glGetBooleanv(GL_EDGE_FLAG) is False
    assert glGetError() == GL_NO_ERROR


@pytest.mark.parametrize("bit, changes, kept", [
    (GL_POLYGON_BIT, "polygon", ("line_stipple", "edge_flag", "planes", "stipple")),
    (GL_POLYGON_STIPPLE_BIT, "stipple", ("polygon_mode", "offset", "line_stipple", "planes")),
    (GL_LINE_BIT, "line", ("polygon_mode", "offset", "planes", "stipple")),
    (GL_TRANSFORM_BIT, "planes", ("polygon_mode", "offset", "line_stipple", "stipple")),
    (GL_CURRENT_BIT, "edge", ("polygon_mode", "offset", "line_stipple", "planes")),
], ids=["polygon", "polygon-stipple", "line", "transform", "current"])
def test_push_pop_attrib_groups(gl, bit, changes, kept):
    _calls(glfixed_gl())
    saved = _state(glfixed_gl())
    glPushAttrib(bit)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPolygonOffset(0.0, 0.0)
    for cap in CAPS:
        glDisable(cap)
    glLineStipple(1, 0x1111)
    glEdgeFlag(GL_TRUE)
    glClipPlane(GL_CLIP_PLANE3, (9.0, 9.0, 9.0, 9.0))
    glPolygonStipple(bytes(128))
    changed = _state(glfixed_gl())
    glPopAttrib()
    after = _state(glfixed_gl())
    restored = {
        "polygon": ("polygon_mode", "offset"), "stipple": ("stipple",), "line": ("line_stipple",),
        "planes": ("planes",), "edge": ("edge_flag",),
    }[changes]
    for key in restored:
        assert after[key] == saved[key], key
    for key in kept:
        assert after[key] == changed[key], key
    caps = dict(zip(CAPS, after["caps"]))
    if bit == GL_POLYGON_BIT:
        assert caps[GL_POLYGON_OFFSET_LINE] and caps[GL_POLYGON_STIPPLE] and not caps[GL_LINE_STIPPLE]
    if bit == GL_LINE_BIT:
        assert caps[GL_LINE_STIPPLE] and not caps[GL_POLYGON_STIPPLE]
    if bit == GL_TRANSFORM_BIT:
        assert caps[GL_CLIP_PLANE3] and not caps[GL_LINE_STIPPLE]
    assert glGetError() == GL_NO_ERROR


def test_enable_bit_saves_the_clip_plane_enables(gl):
    glEnable(GL_CLIP_PLANE0 + 6)
    glPushAttrib(GL_ENABLE_BIT)
    glDisable(GL_CLIP_PLANE0 + 6)
    glEnable(GL_CLIP_PLANE1)
    glPopAttrib()
    assert glIsEnabled(GL_CLIP_PLANE0 + 6) and not glIsEnabled(GL_CLIP_PLANE1)
