"""Texture objects, images, parameters, environment and texgen through the GL layer.

Expected values come from the GL 2.1 reference pages and hand computation.
"""

from __future__ import annotations

import gc
import tracemalloc

import numpy as np
import pytest

from glfixed.context import Context
from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluBuild2DMipmaps
from glfixed.gl import _current


@pytest.fixture
def ctx():
    """A context with no backend: these tests look at the tracker only."""
    context = Context(None, "none", 8, 8)  # type: ignore[arg-type]
    context.make_current()
    yield context
    _current.make_current(None)


def texture(ctx):
    return ctx.tracker.render_state().texture


def errors() -> list[int]:
    out = []
    while (e := glGetError()) != GL_NO_ERROR:
        out.append(e)
    return out


def rgb_image(w, h):
    return (np.arange(w * h * 3) % 251).astype(np.uint8).reshape(h, w, 3)


def bind_new(target=GL_TEXTURE_2D):
    name = glGenTextures(1)
    glBindTexture(target, name)
    return name


# -- names ------------------------------------------------------------------------------
def test_gen_returns_int_for_one_and_array_for_many(ctx):
    one = glGenTextures(1)
    assert isinstance(one, int) and one > 0
    many = glGenTextures(3)
    assert isinstance(many, np.ndarray) and many.dtype == np.uint32 and len(set(many.tolist()) | {one}) == 4
    assert errors() == []


def test_gen_negative_is_invalid_value(ctx):
    assert glGenTextures(-1) is None
    assert errors() == [GL_INVALID_VALUE]


def test_is_texture_only_after_bind_and_not_after_delete(ctx):
    name = glGenTextures(1)
    assert not glIsTexture(name)  # generated but not bound: not a texture yet
    glBindTexture(GL_TEXTURE_2D, name)
    assert glIsTexture(name)
    glDeleteTextures([name])
    assert not glIsTexture(name)
    assert not glIsTexture(0)
    assert errors() == []


def test_delete_bound_texture_reverts_binding_to_zero(ctx):
    name = bind_new()
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == name
    glDeleteTextures(1, [name])
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == 0
    assert ctx.tracker.textures.take_deleted() == (name,)
    glDeleteTextures([0, 12345])  # silently ignored
    assert errors() == []


def test_bind_to_other_target_is_invalid_operation(ctx):
    name = bind_new(GL_TEXTURE_1D)
    glBindTexture(GL_TEXTURE_2D, name)
    assert errors() == [GL_INVALID_OPERATION]
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == 0


def test_bind_bad_target_is_invalid_enum(ctx):
    glBindTexture(0x1234, 1)
    assert errors() == [GL_INVALID_ENUM]
    assert not glIsTexture(1)


def test_commands_between_begin_end_are_invalid_operation(ctx):
    name = bind_new()
    glBegin(GL_TRIANGLES)
    glBindTexture(GL_TEXTURE_2D, 0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, b"\0\0\0\0")
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glEnd()
    assert errors()[:1] == [GL_INVALID_OPERATION]
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == name
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_NEAREST_MIPMAP_LINEAR
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE
    assert glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR


def test_ten_thousand_textures_leave_memory_where_it_was(ctx):
    def cycle():
        names = glGenTextures(10_000)
        for name in names:
            glBindTexture(GL_TEXTURE_2D, int(name))
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16))
        glBindTexture(GL_TEXTURE_2D, 0)
        glDeleteTextures(names)
        ctx.tracker.textures.take_deleted()
        return names

    cycle()  # warm caches (interned ints, dict sizes)
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    names = cycle()
    gc.collect()
    after = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    assert len(ctx.tracker.textures.objects) == 0
    assert int(names[0]) == 10_001  # like Mesa, names continue after the largest ever used
    assert after - before < 64 * 1024, f"{after - before} bytes left behind"
    assert errors() == []


# -- images -----------------------------------------------------------------------------
def test_teximage_rgb_ubyte_stored_as_float_gl_order(ctx):
    bind_new()
    img = rgb_image(2, 2)  # 2*3 = 6 bytes a row: alignment 4 would pad, so use 1
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    tex = texture(ctx)
    assert tex.base_format == GL_RGB and tex.target == GL_TEXTURE_2D
    data = tex.levels[0].data
    assert data.dtype == np.float32 and data.shape == (2, 2, 3)
    np.testing.assert_allclose(data, img / 255.0, atol=1e-7)
    assert errors() == []


def test_unpack_alignment_pads_odd_rows(ctx):
    bind_new()
    # width 3 RGB ubyte: 9 bytes a row, padded to 12 with the default alignment 4
    rows = [bytes(range(r * 10, r * 10 + 9)) + b"\xff\xff\xff" for r in range(2)]
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, b"".join(rows))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    expect = np.array([list(range(0, 9)), list(range(10, 19))], dtype=np.float64).reshape(2, 3, 3) / 255
    np.testing.assert_allclose(texture(ctx).levels[0].data, expect, atol=1e-7)
    # the last row needs no padding: 12 + 9 = 21 bytes are enough
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, b"".join(rows)[:21])
    assert errors() == []


def test_unpack_row_length_and_skips(ctx):
    bind_new()
    big = np.arange(5 * 4, dtype=np.uint8).reshape(4, 5)  # luminance, 4 rows of 5
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 3, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, big)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    np.testing.assert_allclose(texture(ctx).levels[0].data[..., 0], big[1:3, 2:5] / 255.0, atol=1e-7)
    assert errors() == []


def test_too_short_buffer_is_invalid_operation_and_changes_nothing(ctx):
    bind_new()
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(20))
    assert errors() == [GL_INVALID_OPERATION]
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0


@pytest.mark.parametrize(
    "args, code",
    [
        ((GL_TEXTURE_1D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_ENUM),
        ((GL_TEXTURE_2D, -1, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),
        ((GL_TEXTURE_2D, 15, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),  # levels 0..14 (16384)
        ((GL_TEXTURE_2D, 0, 0x1234, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),
        ((GL_TEXTURE_2D, 0, 5, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),
        ((GL_TEXTURE_2D, 0, GL_RGB, -1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),
        ((GL_TEXTURE_2D, 0, GL_RGB, 1, -2, 0, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),
        ((GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 2, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),
        ((GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, None), GL_INVALID_VALUE),
        ((GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, 0x1234, GL_UNSIGNED_BYTE, None), GL_INVALID_ENUM),
        ((GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, 0x1234, None), GL_INVALID_ENUM),
    ],
)
def test_teximage_errors_change_nothing(ctx, args, code):
    bind_new()
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16))
    version = ctx.tracker.textures.bound(GL_TEXTURE_2D).version
    glTexImage2D(*args)
    assert errors() == [code]
    assert ctx.tracker.textures.bound(GL_TEXTURE_2D).version == version
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGBA


@pytest.mark.parametrize(
    "ifmt, fmt, pixel, expect",
    [
        (GL_RGBA, GL_RGBA, [10, 20, 30, 40], [10, 20, 30, 40]),
        (GL_RGB, GL_RGBA, [10, 20, 30, 40], [10, 20, 30]),
        (GL_LUMINANCE, GL_RGB, [10, 20, 30, 0], [10]),  # L takes R (GL 2.1 table 3.15)
        (GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, [10, 20, 0, 0], [10, 20]),
        (GL_ALPHA, GL_RGBA, [10, 20, 30, 40], [40]),
        (GL_INTENSITY, GL_LUMINANCE, [77, 0, 0, 0], [77]),
        (GL_RGBA, GL_LUMINANCE, [77, 0, 0, 0], [77, 77, 77, 255]),
        (GL_RGB, GL_ALPHA, [77, 0, 0, 0], [0, 0, 0]),
        (GL_RGBA, GL_BGRA, [10, 20, 30, 40], [30, 20, 10, 40]),
        (4, GL_RGBA, [1, 2, 3, 4], [1, 2, 3, 4]),
        (1, GL_LUMINANCE, [9, 0, 0, 0], [9]),
    ],
)
def test_internal_format_conversion(ctx, ifmt, fmt, pixel, expect):
    bind_new()
    n = {GL_RGBA: 4, GL_BGRA: 4, GL_RGB: 3, GL_LUMINANCE: 1, GL_LUMINANCE_ALPHA: 2, GL_ALPHA: 1}[fmt]
    glTexImage2D(GL_TEXTURE_2D, 0, ifmt, 1, 1, 0, fmt, GL_UNSIGNED_BYTE, bytes(pixel[:n]) + bytes(4))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    np.testing.assert_allclose(texture(ctx).levels[0].data[0, 0], np.array(expect) / 255.0, atol=1e-7)
    assert errors() == []


def test_float_data_clamped_and_quantised_to_8_bits(ctx):
    bind_new()
    data = np.array([[[-0.5, 0.3, 2.0, 1.0]]], dtype=np.float32)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_FLOAT, data)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    np.testing.assert_allclose(texture(ctx).levels[0].data[0, 0], [0.0, 77 / 255, 1.0, 1.0], atol=1e-7)


def test_none_data_allocates_and_subimage_fills(ctx):
    bind_new()
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, None)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    first = texture(ctx)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes([51, 102, 255]))
    second = texture(ctx)
    assert second.version != first.version
    np.testing.assert_allclose(second.levels[0].data[..., 0], [[0, 0, 0, 0], [0, 0.2, 0.4, 1.0]], atol=1e-7)
    assert first.levels[0].data.max() == 0  # the earlier snapshot is untouched
    assert errors() == []


def test_subimage_errors(ctx):
    bind_new()
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, bytes(4))
    assert errors() == [GL_INVALID_OPERATION]  # no image at level 0
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, None)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, bytes(8))
    assert errors() == [GL_INVALID_VALUE]
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, bytes(8))
    assert errors() == [GL_INVALID_VALUE]
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, bytes(8))
    assert errors() == [GL_INVALID_ENUM]


def test_teximage_1d(ctx):
    bind_new(GL_TEXTURE_1D)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes([255, 0, 0, 0, 255, 0]))
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glEnable(GL_TEXTURE_1D)
    tex = texture(ctx)
    assert tex.target == GL_TEXTURE_1D and tex.levels[0].data.shape == (1, 2, 3)
    glTexImage1D(GL_TEXTURE_2D, 0, GL_RGB, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, None)
    assert errors() == [GL_INVALID_ENUM]


def test_2d_wins_over_1d_and_incomplete_2d_disables(ctx):
    bind_new(GL_TEXTURE_1D)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(6))
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    two = bind_new(GL_TEXTURE_2D)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(4))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_1D)
    assert texture(ctx).target == GL_TEXTURE_1D
    glEnable(GL_TEXTURE_2D)
    assert texture(ctx).target == GL_TEXTURE_2D and texture(ctx).name == two
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16))
    assert texture(ctx) is None  # 2D incomplete: texturing off, no fall-back to 1D
    glDisable(GL_TEXTURE_2D)
    assert texture(ctx).target == GL_TEXTURE_1D


def test_completeness_rules(ctx):
    bind_new()
    glEnable(GL_TEXTURE_2D)
    assert texture(ctx) is None  # no image; default min filter needs mipmaps
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(4 * 2 * 3))
    assert texture(ctx) is None  # levels 1 and 2 missing
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 2, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(8))
    assert texture(ctx) is None
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(4))
    assert texture(ctx) is None  # level 2 has another internal format
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGB, 2, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(8))
    assert texture(ctx) is None  # wrong size
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(4))
    tex = texture(ctx)
    assert [lvl.data.shape[:2] for lvl in tex.levels] == [(2, 4), (1, 2), (1, 1)]
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1)
    assert len(texture(ctx).levels) == 2
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    assert len(texture(ctx).levels) == 1
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 0, GL_RGB, GL_UNSIGNED_BYTE, None)
    assert texture(ctx) is None  # zero size
    assert errors() == []


def test_snapshot_cached_until_something_changes(ctx):
    bind_new()
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(4))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    first = texture(ctx)
    glColor3f(0.5, 0.5, 0.5)  # unrelated state
    glShadeModel(GL_FLAT)
    assert texture(ctx) is first
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    env_changed = texture(ctx)
    assert env_changed.env_mode == GL_REPLACE and env_changed.version == first.version
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    assert texture(ctx).version != first.version and texture(ctx).wrap_s == GL_CLAMP_TO_EDGE


# -- mipmaps ----------------------------------------------------------------------------
def test_generate_mipmap_box_filter_by_hand(ctx):
    bind_new()
    lum = np.array([[0, 4, 8, 12], [16, 20, 24, 28], [32, 36, 40, 44], [48, 52, 56, 60]], dtype=np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum)
    glGenerateMipmap(GL_TEXTURE_2D)
    glEnable(GL_TEXTURE_2D)
    levels = [lvl.data[..., 0] * 255 for lvl in texture(ctx).levels]
    # 2x2 means: (0+4+16+20)/4 = 10, (8+12+24+28)/4 = 18, 42, 50; then (10+18+42+50)/4 = 30
    np.testing.assert_allclose(levels[1], [[10, 18], [42, 50]], atol=1e-4)
    np.testing.assert_allclose(levels[2], [[30]], atol=1e-4)
    assert errors() == []


def test_generate_mipmap_without_image_is_invalid_operation(ctx):
    bind_new()
    glGenerateMipmap(GL_TEXTURE_2D)
    assert errors() == [GL_INVALID_OPERATION]
    glGenerateMipmap(0x1234)
    assert errors() == [GL_INVALID_ENUM]


def test_glu_build2d_mipmaps_power_of_two(ctx):
    bind_new()
    lum = np.array([[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11], [12, 13, 14, 255]], dtype=np.uint8)
    assert gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE, 4, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum) == 0
    glEnable(GL_TEXTURE_2D)
    levels = [np.rint(lvl.data[..., 0] * 255) for lvl in texture(ctx).levels]
    # libGLU: (a+b+c+d+2)/4 in integers: (0+1+4+5+2)/4 = 3, (2+3+6+7+2)/4 = 5,
    # (8+9+12+13+2)/4 = 11, (10+11+14+255+2)/4 = 73; then (3+5+11+73+2)/4 = 23
    np.testing.assert_array_equal(levels[1], [[3, 5], [11, 73]])
    np.testing.assert_array_equal(levels[2], [[23]])


def test_glu_build2d_mipmaps_one_row_halves_by_pairs(ctx):
    bind_new()
    row = np.array([[1, 2, 5, 8]], dtype=np.uint8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    assert gluBuild2DMipmaps(GL_TEXTURE_2D, 1, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, row) == 0
    glEnable(GL_TEXTURE_2D)
    levels = [np.rint(lvl.data[..., 0] * 255) for lvl in texture(ctx).levels]
    # halve1Dimage: (a+b)/2 truncated: (1+2)/2 = 1, (5+8)/2 = 6; (1+6)/2 = 3
    np.testing.assert_array_equal(levels[1], [[1, 6]])
    np.testing.assert_array_equal(levels[2], [[3]])


def test_glu_build2d_mipmaps_scales_non_power_of_two(ctx):
    bind_new()
    # 3 -> nearestPower 4: each output texel covers 3/4 of an input texel
    lum = np.array([[0, 120, 240]] * 3, dtype=np.uint8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    assert gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum) == 0
    glEnable(GL_TEXTURE_2D)
    tex = texture(ctx)
    assert [lvl.data.shape[:2] for lvl in tex.levels] == [(4, 4), (2, 2), (1, 1)]
    # box [0, .75) -> 0; [.75, 1.5) -> (.25*0 + .5*120)/.75 = 80; [1.5, 2.25) -> (.5*120+.25*240)/.75 = 160; 240
    np.testing.assert_array_equal(np.rint(tex.levels[0].data[0, :, 0] * 255), [0, 80, 160, 240])
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 4


@pytest.mark.needs("legacy", "glu")
@pytest.mark.parametrize("size", [(4, 4), (8, 2), (5, 3), (7, 6), (33, 17)])
def test_glu_build2d_mipmaps_matches_system_libglu(ctx, size):
    """Every level equals what the system's libGLU uploads (read back with glGetTexImage)."""
    from glfixed.contexts.compat import create_compat_context

    w, h = size
    img = np.random.default_rng(w * 100 + h).integers(0, 256, (h, w, 3), dtype=np.uint8)
    oracle = create_compat_context(4, 4)
    from OpenGL import GL, GLU

    expected = []
    try:
        with oracle.current():
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            name = GL.glGenTextures(1)
            GL.glBindTexture(GL.GL_TEXTURE_2D, name)
            GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img.tobytes())
            level = 0
            while (lw := GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL.GL_TEXTURE_WIDTH)) > 0:
                lh = GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, level, GL.GL_TEXTURE_HEIGHT)
                data = GL.glGetTexImage(GL.GL_TEXTURE_2D, level, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
                expected.append(np.frombuffer(data, np.uint8).reshape(lh, lw, 3))
                level += 1
            GL.glDeleteTextures([name])
    finally:
        oracle.release()
    ctx.make_current()
    bind_new()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    assert gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, w, h, GL_RGB, GL_UNSIGNED_BYTE, img) == 0
    levels = ctx.tracker.textures.bound(GL_TEXTURE_2D).levels
    assert sorted(levels) == list(range(len(expected)))
    for i, want in enumerate(expected):
        np.testing.assert_array_equal(np.rint(levels[i].data * 255).astype(np.uint8), want, err_msg=f"level {i}")


def test_glu_build2d_mipmaps_errors(ctx):
    bind_new()
    assert gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 0, 4, GL_RGB, GL_UNSIGNED_BYTE, b"") == 100901
    assert gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 1, 1, 0x1234, GL_UNSIGNED_BYTE, b"xxxx") == 100900
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0


def test_generate_mipmap_parameter_regenerates_on_upload(ctx):
    bind_new()
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes([0, 100, 0, 0, 200, 0, 0, 0]))
    glEnable(GL_TEXTURE_2D)
    tex = texture(ctx)
    assert len(tex.levels) == 2
    np.testing.assert_allclose(tex.levels[1].data[0, 0, 0] * 255, 75, atol=1e-4)


# -- parameters -------------------------------------------------------------------------
def test_tex_parameter_defaults_and_roundtrip(ctx):
    bind_new()
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) == GL_REPEAT
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER) == GL_LINEAR
    for wrap in (GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER, GL_REPEAT):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
        assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T) == wrap
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, float(GL_LINEAR_MIPMAP_NEAREST))
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_LINEAR_MIPMAP_NEAREST
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [0.25, 1.5, -1, 0.5])
    np.testing.assert_allclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR), [0.25, 1, 0, 0.5])
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [2**31 - 1, 0, 2**31 - 1, 0])
    np.testing.assert_allclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR), [1, 0, 1, 0], atol=1e-6)
    assert errors() == []


@pytest.mark.parametrize(
    "call, code",
    [
        (lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR), GL_INVALID_ENUM),
        (lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR), GL_INVALID_ENUM),
        (lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT), GL_INVALID_ENUM),
        (lambda: glTexParameteri(GL_TEXTURE_2D, 0x1234, 0), GL_INVALID_ENUM),
        (lambda: glTexParameteri(0x1234, GL_TEXTURE_WRAP_S, GL_REPEAT), GL_INVALID_ENUM),
        (lambda: glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1.0), GL_INVALID_ENUM),
        (lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1), GL_INVALID_VALUE),
        (lambda: glGetTexParameteriv(GL_TEXTURE_2D, 0x1234), GL_INVALID_ENUM),
    ],
)
def test_tex_parameter_errors(ctx, call, code):
    bind_new()
    version = ctx.tracker.textures.bound(GL_TEXTURE_2D).version
    call()
    assert errors() == [code]
    assert ctx.tracker.textures.bound(GL_TEXTURE_2D).version == version
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) == GL_REPEAT


def test_level_parameter_queries(ctx):
    bind_new()
    glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE_ALPHA, 3, 5, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, None)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH) == 3  # non-power-of-two accepted
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT) == 5
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_INTERNAL_FORMAT) == GL_LUMINANCE_ALPHA
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == 1  # GL's initial value
    assert glGetTexLevelParameterfv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH) == 3.0
    assert errors() == []
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH) is None
    assert errors() == [GL_INVALID_VALUE]
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, 0x1234) is None
    assert errors() == [GL_INVALID_ENUM]


# -- environment ------------------------------------------------------------------------
def test_tex_env_modes_and_color(ctx):
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE
    for mode in (GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD, GL_MODULATE):
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
        assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == mode
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, float(GL_DECAL))
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_DECAL
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.1, 0.2, 2.0, -1.0))
    np.testing.assert_allclose(glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR), [0.1, 0.2, 1.0, 0.0], rtol=1e-6)
    assert errors() == []


@pytest.mark.parametrize(
    "call",
    [
        lambda: glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR),
        lambda: glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_DECAL),
        lambda: glTexEnvi(GL_TEXTURE_ENV, 0x1234, GL_DECAL),
        lambda: glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1.0),
    ],
)
def test_tex_env_errors(ctx, call):
    call()
    assert errors() == [GL_INVALID_ENUM]
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE


# -- texgen -----------------------------------------------------------------------------
def test_texgen_defaults_and_fields(ctx):
    assert glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR
    np.testing.assert_array_equal(glGetTexGenfv(GL_S, GL_OBJECT_PLANE), [1, 0, 0, 0])
    np.testing.assert_array_equal(glGetTexGenfv(GL_T, GL_EYE_PLANE), [0, 1, 0, 0])
    np.testing.assert_array_equal(glGetTexGenfv(GL_R, GL_EYE_PLANE), [0, 0, 0, 0])
    assert ctx.tracker.render_state().texgen == ()
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    gen = ctx.tracker.render_state().texgen
    assert len(gen) == 4 and [g.enabled for g in gen] == [True, False, False, False]
    assert gen[0].mode == GL_SPHERE_MAP


def test_eye_plane_times_inverse_modelview_at_call(ctx):
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glScalef(2.0, 2.0, 2.0)
    glTexGenfv(GL_S, GL_EYE_PLANE, [1.0, 0.0, 1.0, 0.0])
    glLoadIdentity()  # later changes do not move the plane
    # M = T(0,0,-5) S(2); M^-1 = S(1/2) T(0,0,5): row p M^-1 = (1/2, 0, 1/2, 5/2)
    np.testing.assert_allclose(glGetTexGenfv(GL_S, GL_EYE_PLANE), [0.5, 0.0, 0.5, 2.5], rtol=1e-6)
    glTexGendv(GL_T, GL_OBJECT_PLANE, [1.0, 2.0, 3.0, 4.0])  # object plane: as given
    np.testing.assert_allclose(glGetTexGendv(GL_T, GL_OBJECT_PLANE), [1, 2, 3, 4])
    assert errors() == []


@pytest.mark.parametrize(
    "call",
    [
        lambda: glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP),
        lambda: glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP),
        lambda: glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR),
        lambda: glTexGeni(0x1234, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR),
        lambda: glTexGeni(GL_S, 0x1234, GL_OBJECT_LINEAR),
        lambda: glTexGenf(GL_S, GL_OBJECT_PLANE, 1.0),
    ],
)
def test_texgen_errors(ctx, call):
    call()
    assert errors() == [GL_INVALID_ENUM]
    assert glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR
    assert glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR
    np.testing.assert_array_equal(glGetTexGenfv(GL_S, GL_OBJECT_PLANE), [1, 0, 0, 0])


# -- bump map extension -----------------------------------------------------------------
def test_bump_map_texture(ctx):
    height = bind_new()
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes(8))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glBindTexture(GL_TEXTURE_2D, 0)
    glBumpMapTextureGLFIXED(height, 0.5)
    state = ctx.tracker.render_state()
    assert state.bump_map is None  # not enabled
    glEnable(GL_BUMP_MAP_GLFIXED)
    state = ctx.tracker.render_state()
    assert state.bump_map.name == height and state.bump_map.base_format == GL_LUMINANCE
    assert state.bump_scale == 0.5 and state.texture is None
    glBumpMapTextureGLFIXED(999)
    assert errors() == [GL_INVALID_VALUE]
    glDeleteTextures([height])
    assert ctx.tracker.render_state().bump_map is None


# -- images through the backends (GPU shaders vs Mesa's own fixed function) --------------
def _render_textured_square(backend: str, fmt: int, mode: int) -> np.ndarray:
    from glfixed.context import create_context

    context = create_context(48, 48, backend=backend)
    try:
        glClearColor(0.2, 0.3, 0.4, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        board = (np.indices((16, 16)).sum(0) % 2 * 200 + 30).astype(np.uint8)
        rgba = np.stack([board, 255 - board, board // 2, board], -1)
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glTexImage2D(GL_TEXTURE_2D, 0, fmt, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.9, 0.1, 0.5, 0.7))
        glEnable(GL_TEXTURE_2D)
        glColor4f(0.8, 0.6, 0.4, 0.5)
        glBegin(GL_TRIANGLES)
        for s, t in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)]:
            glTexCoord2f(s, t)
            glVertex2f(s * 1.6 - 0.8, t * 1.6 - 0.8)
        glEnd()
        assert errors() == []
        return context.read_color()
    finally:
        context.release()


@pytest.mark.needs("legacy")
@pytest.mark.parametrize(
    "fmt, mode",
    [(f, GL_MODULATE) for f in (GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY)]
    + [(GL_RGBA, m) for m in (GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD)]
    + [(GL_LUMINANCE, GL_BLEND), (GL_INTENSITY, GL_ADD)],
)
def test_texture_state_renders_like_mesa(fmt, mode):
    from glfixed.testing import assert_images_close

    expected = _render_textured_square("legacy", fmt, mode)
    actual = _render_textured_square("egl", fmt, mode)
    assert_images_close(expected, actual, name=f"texenv_{fmt:#x}_{mode:#x}", atol=1)
    _current.make_current(None)
