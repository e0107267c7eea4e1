"""glBitmap, glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer/glPixelMap and
glReadPixels (GL 2.1 sections 3.6, 3.7, 4.3) on every backend.

* Against Mesa: each scene runs as the same code on PyOpenGL + Mesa's compatibility
  context (Mesa's own unpacking, conversion, placement and per-fragment operations:
  nothing of glfixed's) and on glfixed's GPU backend, within 1 LSB; the legacy
  backend (glfixed's frame replayed through Mesa) too.
* Against the CPU reference, within 2 LSB (pixel rectangles have no edges to mask:
  both rasterize them by GL's pixel-centre rule).
* By hand: where bits land, converted values, scale/bias and maps, fog of the raster
  distance (which Mesa does not do, see README).
* GL's error rules, display lists (images unpacked at compile time), glPushAttrib.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
import glfixed.gl as G
from glfixed.testing import assert_images_close
from pixel_scenes import glfixed_run, mesa

SIZE = (48, 40)
MESA_TOL = {"atol": 1, "max_fraction": 0.0}
CPU_TOL = {"atol": 2, "max_fraction": 0.005}
RNG = np.random.default_rng(7)


def _begin(g, clear=(0.1, 0.2, 0.3, 0.0)):
    g.glViewport(0, 0, *SIZE)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(0, SIZE[0], 0, SIZE[1], -1, 1)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glClearColor(*clear)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)


def compare_all(contexts, scene, name, cpu=True, size=SIZE):
    """The scene on Mesa (PyOpenGL), glfixed's GPU, legacy and CPU backends: GPU and
    legacy within 1 LSB of Mesa, CPU within 2 LSB of the GPU.  Returns Mesa's image."""
    expected, _ = mesa(scene, size)
    assert len(np.unique(expected.reshape(-1, 4), axis=0)) > 1, "the scene drew nothing"
    gpu, _ = glfixed_run(contexts, "egl", scene, size)
    assert_images_close(expected, gpu, name=f"{name}-egl", **MESA_TOL)
    legacy, _ = glfixed_run(contexts, "legacy", scene, size)
    assert_images_close(expected, legacy, name=f"{name}-legacy", **MESA_TOL)
    if cpu:
        reference, _ = glfixed_run(contexts, "cpu", scene, size)
        assert_images_close(gpu, reference, name=f"{name}-cpu", **CPU_TOL)
    return expected


pytestmark = pytest.mark.needs("legacy", "egl", "cpu")


# -- glBitmap ------------------------------------------------------------------------------

GLYPH = bytes([0b10000001, 0b01000110, 0b00111100, 0b11111111, 0b10100101])  # 8 x 5, row 0 at the bottom
WIDE = bytes(RNG.integers(0, 256, 40, dtype=np.uint8))  # 12 x 6 in 4-byte rows, or 16-bit rows
SMALL = bytes(RNG.integers(0, 256, 24, dtype=np.uint8))  # 5 x 3 in 8-byte rows


def test_bitmap_bits_land_where_gl_says(contexts):
    """Row r bit c (most significant first) of a bitmap at raster (10.7, 6.2) with origin
    (2, 1) lands on pixel (floor(10.7 - 2) + c, floor(6.2 - 1) + r)."""
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glColor3f(1.0, 1.0, 1.0)
        g.glWindowPos2f(10.7, 6.2)
        g.glBitmap(8, 5, 2.0, 1.0, 0.0, 0.0, GLYPH)

    expected = np.zeros(SIZE[::-1], bool)
    for r, byte in enumerate(GLYPH):
        for c in range(8):
            if byte & (0x80 >> c):
                expected[5 + r, 8 + c] = True
    for backend in ("egl", "cpu", "legacy"):
        image, _ = glfixed_run(contexts, backend, scene, SIZE)
        drawn = image[::-1, :, 0] == 255
        assert np.array_equal(drawn, expected), backend


def _bitmaps(g):
    _begin(g)
    g.glColor3f(1.0, 0.8, 0.2)
    g.glRasterPos2i(2, 2)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glBitmap(8, 5, 0.0, 0.0, 10.0, 0.0, GLYPH)
    g.glPixelStorei(g.GL_UNPACK_LSB_FIRST, 1)
    g.glBitmap(8, 5, 0.0, 0.0, 10.0, 1.0, GLYPH)
    g.glPixelStorei(g.GL_UNPACK_LSB_FIRST, 0)
    # a 12-bit wide bitmap in 4-byte aligned rows, a row length of 16 bits and skips
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 4)
    g.glBitmap(12, 6, 1.5, -0.5, 14.0, 0.0, WIDE)
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 16)
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 3)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 1)
    g.glColor3f(0.2, 1.0, 0.6)  # the raster colour was taken at glRasterPos: still yellow
    g.glBitmap(9, 5, 0.0, 0.0, -30.0, 9.0, WIDE)
    g.glPixelStorei(g.GL_UNPACK_ROW_LENGTH, 0)
    g.glPixelStorei(g.GL_UNPACK_SKIP_PIXELS, 0)
    g.glPixelStorei(g.GL_UNPACK_SKIP_ROWS, 0)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 8)
    g.glBitmap(0, 0, 0.0, 0.0, 3.0, 2.0, None)  # a null bitmap only moves
    g.glBitmap(5, 3, 0.0, 0.0, 0.0, 0.0, SMALL)
    g.glRasterPos2i(30, 20)  # now green
    g.glBitmap(8, 5, 0.0, 0.0, 0.0, 0.0, bytes(8 * 5))
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glBitmap(8, 5, 0.0, 0.0, 0.0, 0.0, GLYPH)
    g.glBitmap(8, 5, 0.0, 0.0, 0.0, 0.0, GLYPH)
    return np.asarray(g.glGetFloatv(g.GL_CURRENT_RASTER_POSITION))


def test_bitmaps_match_mesa(contexts):
    compare_all(contexts, _bitmaps, "bitmaps")
    _, mesa_position = mesa(_bitmaps, SIZE)
    _, ours = glfixed_run(contexts, "cpu", _bitmaps, SIZE)
    assert np.allclose(ours, mesa_position)


def _bitmap_per_fragment(g):
    """Bitmaps through the per-fragment operations: depth test at the raster depth,
    blending, the alpha test, texturing at the raster texture coordinates.

    glFlush after each state's bitmaps: Mesa 22.3.6's bitmap cache otherwise draws a
    cached bitmap once more with later state (measured: a bitmap the depth test hid
    reappears after glDisable(GL_DEPTH_TEST) and one more glBitmap)."""
    _begin(g)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    block = bytes([0xFF, 0xF0] * 10)  # 12 x 10
    g.glEnable(g.GL_DEPTH_TEST)
    g.glColor3f(0.3, 0.3, 0.9)
    g.glBegin(g.GL_QUADS)
    for x, y in ((0, 0), (24, 0), (24, 40), (0, 40)):
        g.glVertex3f(x, y, 0.0)  # window z 0.5
    g.glEnd()
    g.glColor3f(1.0, 0.0, 0.0)
    g.glRasterPos3f(4, 4, 0.5)  # z_w 0.25: in front
    g.glBitmap(12, 10, 0, 0, 0, 0, block)
    g.glRasterPos3f(14, 20, -0.5)  # z_w 0.75: behind the quad, shows right of it
    g.glBitmap(12, 10, 0, 0, 0, 0, block)
    g.glFlush()
    g.glDisable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_BLEND)
    g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
    g.glColor4f(0.0, 1.0, 0.0, 0.4)
    g.glRasterPos2i(30, 4)
    g.glBitmap(12, 10, 0, 0, 0, 0, block)
    g.glFlush()
    g.glDisable(g.GL_BLEND)
    g.glEnable(g.GL_ALPHA_TEST)
    g.glAlphaFunc(g.GL_GREATER, 0.5)
    g.glColor4f(1.0, 1.0, 1.0, 0.4)
    g.glRasterPos2i(30, 16)
    g.glBitmap(12, 10, 0, 0, 0, 0, block)  # fails the alpha test: nothing
    g.glFlush()
    g.glDisable(g.GL_ALPHA_TEST)


def _textured_rects(g):
    """A bitmap and an image textured at the raster texture coordinates (MODULATE):
    every fragment samples the texture at the same point."""
    _begin(g)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    texture = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, texture)
    texels = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]], [[0, 0, 255, 255], [255, 255, 0, 255]]], np.uint8)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 2, 2, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, texels)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    g.glColor3f(1.0, 0.5, 1.0)
    g.glTexCoord2f(0.75, 0.75)  # the yellow texel
    g.glRasterPos2i(30, 28)
    g.glBitmap(12, 10, 0, 0, 0, 0, bytes([0xFF, 0xF0] * 10))
    g.glTexCoord2f(0.25, 0.75)  # blue
    g.glRasterPos2i(4, 4)
    g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
    g.glMatrixMode(g.GL_TEXTURE)
    g.glTranslatef(0.5, -0.5, 0.0)  # glRasterPos applies the texture matrix: (0.75, 0.25), green
    g.glRasterPos2i(12, 4)
    g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
    g.glDisable(g.GL_TEXTURE_2D)


def test_textured_pixel_rects_by_hand(contexts):
    """GL textures pixel-rectangle and bitmap fragments at the raster position's texture
    coordinates.  GPU and CPU agree with the hand-computed colours.  (Mesa 22.3.6 samples
    the texture at other coordinates once anything else was drawn before: measured, so
    not compared.)"""
    images = [glfixed_run(contexts, backend, _textured_rects, SIZE)[0][::-1] for backend in ("egl", "cpu")]
    for image in images:
        assert image[30, 31, :3].tolist() == [255, 128, 0]  # (1, 0.5, 1) x yellow
        # ICON x blue (0, 0, 1) and ICON x green (0, 1, 0)
        assert np.array_equal(image[4:10, 4:9, :3], ICON[..., :3] * np.array([0, 0, 1], np.uint8))
        assert np.array_equal(image[4:10, 12:17, :3], ICON[..., :3] * np.array([0, 1, 0], np.uint8))
    assert_images_close(images[0], images[1], name="textured-cpu", **CPU_TOL)


def test_bitmap_fragments_go_through_the_per_fragment_operations(contexts):
    image = compare_all(contexts, _bitmap_per_fragment, "bitmap-per-fragment")
    at = lambda x, y: image[SIZE[1] - 1 - y, x, :3].tolist()  # noqa: E731
    assert at(5, 5) == [255, 0, 0]  # in front of the quad
    assert at(15, 21) == [76, 76, 230]  # behind it: the quad
    assert at(25, 21) == [255, 0, 0]  # beside it
    assert at(31, 5) == [16, 133, 46]  # 0.4 green + 0.6 x the stored clear colour (26, 51, 76) / 255
    assert at(31, 17) == [26, 51, 76]  # the clear colour


# -- glDrawPixels -------------------------------------------------------------------------

FORMATS = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA",
           "GL_RED", "GL_GREEN", "GL_BLUE")
TYPES = {"GL_UNSIGNED_BYTE": np.uint8, "GL_BYTE": np.int8, "GL_UNSIGNED_SHORT": np.uint16, "GL_SHORT": np.int16,
         "GL_UNSIGNED_INT": np.uint32, "GL_INT": np.int32, "GL_FLOAT": np.float32}
COMPONENTS = {"GL_RGBA": 4, "GL_RGB": 3, "GL_BGRA": 4, "GL_BGR": 3, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2,
              "GL_ALPHA": 1, "GL_RED": 1, "GL_GREEN": 1, "GL_BLUE": 1}


def _client_image(type_name: str, width: int, height: int, components: int, seed: int) -> np.ndarray:
    """Random client pixels of a type, rows padded to 4 bytes (the default alignment)."""
    rng = np.random.default_rng(seed)
    dtype = np.dtype(TYPES[type_name])
    if dtype.kind == "f":
        values = rng.uniform(-0.2, 1.2, (height, width * components)).astype(dtype)
    else:
        info = np.iinfo(dtype)
        values = rng.integers(int(info.min), int(info.max), (height, width * components), endpoint=True, dtype=dtype)
    row = values.view(np.uint8)
    pad = -row.shape[1] % 4
    return np.ascontiguousarray(np.pad(row, ((0, 0), (0, pad))))


@pytest.mark.parametrize("type_name", list(TYPES))
def test_draw_pixels_formats_match_mesa(contexts, type_name):
    """Each colour format of one type, 3 x 4 images with padded rows, side by side;
    alpha shows in the framebuffer's alpha channel."""
    def scene(g):
        _begin(g)
        for i, fmt in enumerate(FORMATS):
            data = _client_image(type_name, 3, 4, COMPONENTS[fmt], seed=i)
            g.glRasterPos2i(1 + 4 * (i % 5) + 20 * (i // 5), 2 + 6 * (i % 3))
            g.glDrawPixels(3, 4, getattr(g, fmt), getattr(g, type_name), data.tobytes())

    compare_all(contexts, scene, f"drawpixels-{type_name}")


@pytest.mark.parametrize("type_name", ["GL_UNSIGNED_SHORT", "GL_INT", "GL_FLOAT"])
def test_draw_pixels_swap_bytes_match_mesa(contexts, type_name):
    """GL_UNPACK_SWAP_BYTES reverses each element's bytes once (GL 2.1 table 3.7)."""
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_SWAP_BYTES, g.GL_TRUE)
        for i, fmt in enumerate(("GL_RGBA", "GL_LUMINANCE")):
            data = _client_image(type_name, 3, 4, COMPONENTS[fmt], seed=20 + i)
            if type_name == "GL_FLOAT":  # floats that are still moderate once swapped
                data = np.full(data.shape, np.frombuffer(bytes([0x3F, 0x11, 0x22, 0x3F]), np.float32)[0])
                data[::2] = np.frombuffer(bytes([0x3E, 0x55, 0x66, 0x3F]), np.float32)[0]
            g.glRasterPos2i(2 + 6 * i, 3)
            g.glDrawPixels(3, 4, getattr(g, fmt), getattr(g, type_name), data.tobytes())
        g.glPixelStorei(g.GL_UNPACK_SWAP_BYTES, g.GL_FALSE)

    compare_all(contexts, scene, f"drawpixels-swapped-{type_name}")


def test_draw_pixels_converts_by_gl_rules():
    """By hand: unsigned c / (2^b - 1); luminance to R, G and B; a missing alpha is 1,
    missing colours 0; floats are clamped after pixel transfer, not before."""
    ctx = glfixed.create_context(8, 4, backend="cpu")
    try:
        G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 1)
        G.glWindowPos2i(0, 0)
        G.glDrawPixels(1, 1, G.GL_LUMINANCE, G.GL_UNSIGNED_SHORT, np.array([0x8080], np.uint16))
        G.glWindowPos2i(1, 0)
        G.glDrawPixels(1, 1, G.GL_GREEN, G.GL_UNSIGNED_BYTE, bytes([77]))
        G.glWindowPos2i(2, 0)
        G.glPixelTransferf(G.GL_RED_BIAS, 0.5)
        G.glDrawPixels(1, 1, G.GL_RGB, G.GL_FLOAT, np.array([-0.25, 1.5, 0.25], np.float32))
        G.glPixelTransferf(G.GL_RED_BIAS, 0.0)  # glReadPixels applies it too
        pixels = np.frombuffer(G.glReadPixels(0, 0, 3, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE), np.uint8).reshape(3, 4)
    finally:
        ctx.release()
    assert pixels[0].tolist() == [128, 128, 128, 255]  # 0x8080 / 0xFFFF = 0.502
    assert pixels[1].tolist() == [0, 77, 0, 255]
    assert pixels[2].tolist() == [64, 255, 64, 255]  # -0.25 + 0.5 = 0.25; 1.5 clamps


ICON = np.zeros((6, 5, 4), np.uint8)
ICON[..., 0] = np.arange(5)[None, :] * 60
ICON[..., 1] = np.arange(6)[:, None] * 50
ICON[..., 2] = 200
ICON[..., 3] = 255
ICON[0, 0] = ICON[5, 4] = (255, 255, 255, 255)

ZOOMS = [(1.0, 1.0), (2.0, 3.0), (-1.0, 1.0), (1.0, -1.0), (-2.0, -2.0), (1.5, 1.0), (-2.5, 2.0), (0.5, -1.0),
         (1.5, 0.5), (2.5, -1.5), (0.5, 0.25), (-0.7, 1.3)]
#: raster positions of the zoom scene's three images (rounded to 10, 11 and 14 + 34 ...)
ZOOM_ORIGINS = ((4, 4), (22.5, 7.5), (34.3, 25.7))


def _ties(origin: int, zoom: float, count: int, size: int) -> np.ndarray:
    """Window columns (or rows) whose pixel centre lies exactly on an edge between two
    zoomed image pixels: GL ("centres inside the rectangle") leaves their side open."""
    centres = np.arange(size) + 0.5
    k = (centres - origin) / zoom
    return (np.abs(k - np.round(k)) < 1e-9) & (k >= -1e-9) & (k <= count + 1e-9)


@pytest.mark.parametrize("zoom", ZOOMS, ids=[f"{x}x{y}" for x, y in ZOOMS])
def test_pixel_zoom_matches_mesa(contexts, zoom):
    """Zoomed and mirrored images from integer and fractional raster positions, against
    the CPU reference and (for integer y zooms, see below) Mesa, but for the pixels whose
    centres fall exactly on an edge between zoomed pixels (only fractional zooms have
    them; GL leaves their side open).

    With a fractional y zoom Mesa 22.3.6 moves the image down so that its top edge lands
    on a whole pixel (measured: 6 rows at zoom 1.3 from y = 18 cover y = 17 .. 24, where
    GL's rule gives 18 .. 25); glfixed follows GL there."""
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelZoom(*zoom)
        for x, y in ZOOM_ORIGINS:
            g.glWindowPos2f(x, y)
            g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())

    ties = np.zeros(SIZE[::-1], bool)
    for x, y in ZOOM_ORIGINS:
        # the rectangle's corner: the raster position rounded, halves up
        ties[:, _ties(math.floor(x + 0.5), zoom[0], 5, SIZE[0])] = True
        ties[_ties(math.floor(y + 0.5), zoom[1], 6, SIZE[1]), :] = True
    mask = ties[::-1]  # images are top row first
    gpu, _ = glfixed_run(contexts, "egl", scene, SIZE)
    reference, _ = glfixed_run(contexts, "cpu", scene, SIZE)
    assert_images_close(gpu, reference, name=f"zoom-{zoom}-cpu", mask=mask, **CPU_TOL)
    if float(zoom[1]).is_integer():
        expected, _ = mesa(scene, SIZE)
        assert_images_close(expected, gpu, name=f"zoom-{zoom}-egl", mask=mask, **MESA_TOL)
        legacy, _ = glfixed_run(contexts, "legacy", scene, SIZE)
        assert_images_close(expected, legacy, name=f"zoom-{zoom}-legacy", mask=mask, **MESA_TOL)
    if all(float(z).is_integer() for z in zoom):
        assert not mask.any()


def test_zoomed_pixels_by_hand(contexts):
    """Zoom (2, -3) at (10, 30): column n covers x = 10 + 2n, 11 + 2n; row m covers
    y = 29 - 3m ... 27 - 3m."""
    def scene(g):
        _begin(g, clear=(0, 0, 0, 0))
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelZoom(2.0, -3.0)
        g.glWindowPos2i(10, 30)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())

    for backend in ("egl", "cpu"):
        image, _ = glfixed_run(contexts, backend, scene, SIZE)
        bottom_up = image[::-1]
        for m in range(6):
            for n in range(5):
                for x in (10 + 2 * n, 11 + 2 * n):
                    for y in (29 - 3 * m, 28 - 3 * m, 27 - 3 * m):
                        assert bottom_up[y, x].tolist() == ICON[m, n].tolist(), (backend, m, n, x, y)
        assert (bottom_up[:, :10] == 0).all() and (bottom_up[30:] == 0).all()


def test_draw_pixels_depth_and_per_fragment_operations(contexts):
    """GL_DEPTH_COMPONENT images write depth (with the depth test on) in the raster
    colour; colour images are depth tested at the raster depth, blended, textured."""
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glColor3f(0.9, 0.6, 0.1)
        g.glWindowPos2i(2, 2)
        ramp = np.linspace(0.1, 0.9, 20 * 12, dtype=np.float32).reshape(12, 20)
        g.glDrawPixels(20, 12, g.GL_DEPTH_COMPONENT, g.GL_FLOAT, ramp)
        g.glWindowPos3f(6, 4, 0.5)  # half in front of the ramp
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        g.glPixelZoom(3.0, 1.0)
        g.glWindowPos3f(2, 10, 0.2)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        g.glPixelZoom(1.0, 1.0)
        g.glDisable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_ONE, g.GL_ONE)
        g.glWindowPos2i(30, 2)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        g.glDisable(g.GL_BLEND)
        texture = g.glGenTextures(1)
        g.glBindTexture(g.GL_TEXTURE_2D, texture)
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGB, 1, 1, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, bytes([255, 128, 64]))
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
        g.glEnable(g.GL_TEXTURE_2D)
        g.glWindowPos2i(30, 20)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())  # modulated by the texel
        g.glDisable(g.GL_TEXTURE_2D)
        depth = g.glReadPixels(0, 0, SIZE[0], SIZE[1], g.GL_DEPTH_COMPONENT, g.GL_FLOAT)
        return np.asarray(depth, np.float32).reshape(SIZE[1], SIZE[0])

    compare_all(contexts, scene, "drawpixels-depth")
    _, expected = mesa(scene, SIZE)
    for backend in ("egl", "legacy", "cpu"):
        _, depth = glfixed_run(contexts, backend, scene, SIZE)
        assert np.abs(depth - expected).max() < 1e-6 if backend != "cpu" else np.abs(depth - expected).max() < 1e-5


def _transfer(g, scale_bias: bool, maps: bool):
    if scale_bias:
        g.glPixelTransferf(g.GL_RED_SCALE, 0.5)
        g.glPixelTransferf(g.GL_GREEN_BIAS, 0.25)
        g.glPixelTransferf(g.GL_BLUE_SCALE, -1.0)
        g.glPixelTransferf(g.GL_BLUE_BIAS, 1.0)
    if maps:
        g.glPixelMapfv(g.GL_PIXEL_MAP_R_TO_R, 4, np.array([1.0, 0.6, 0.3, 0.0], np.float32))
        g.glPixelMapfv(g.GL_PIXEL_MAP_G_TO_G, 2, np.array([0.2, 0.8], np.float32))
        g.glPixelMapfv(g.GL_PIXEL_MAP_B_TO_B, 3, np.array([0.0, 1.0, 0.5], np.float32))
        g.glPixelMapfv(g.GL_PIXEL_MAP_A_TO_A, 1, np.array([0.75], np.float32))
        g.glPixelTransferi(g.GL_MAP_COLOR, 1)


def _transfer_scene(maps: bool):
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glPixelZoom(2.0, 2.0)
        _transfer(g, True, False)
        g.glWindowPos2i(2, 2)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        g.glPixelTransferf(g.GL_ALPHA_SCALE, 0.5)
        g.glWindowPos2i(14, 2)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_FLOAT, (ICON / 255.0).astype(np.float32).tobytes())
        if maps:
            _transfer(g, False, True)
            g.glWindowPos2i(26, 2)
            g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        for pname, value in ((g.GL_MAP_COLOR, 0), (g.GL_RED_SCALE, 1), (g.GL_GREEN_BIAS, 0), (g.GL_BLUE_SCALE, 1),
                             (g.GL_BLUE_BIAS, 0), (g.GL_ALPHA_SCALE, 1)):
            g.glPixelTransferf(pname, value)  # the image is read back without them

    return scene


def test_pixel_transfer_scale_and_bias_match_mesa(contexts):
    image = compare_all(contexts, _transfer_scene(maps=False), "transfer")
    # by hand: ICON[0, 0] is white: (0.5, 1 + 0.25, 1 - 1, 1) -> (128, 255, 0, 255)
    assert image[SIZE[1] - 3, 2].tolist() == [128, 255, 0, 255]
    assert image[SIZE[1] - 3, 14].tolist() == [128, 255, 0, 128]  # and alpha x 0.5


def test_pixel_maps_by_hand(contexts):
    """GL_MAP_COLOR after scale and bias: c -> map[round(clamp(c) x (size - 1))].  By hand,
    white after the scale and bias above is (0.5, 1, 0, 1): R map[round(1.5)] = 0.3,
    G map[1] = 0.8, B map[0] = 0, A 0.75.  GPU and CPU agree.  (Mesa 22.3.6 maps R through
    the table in another order: measured R_TO_R = (1, 0.6, 0.3, 0) taking 0 to 0; not compared.)"""
    scene = _transfer_scene(maps=True)
    images = [glfixed_run(contexts, backend, scene, SIZE)[0] for backend in ("egl", "cpu")]
    for image in images:
        assert np.abs(image[SIZE[1] - 3, 26].astype(np.int64) - [76.5, 204, 0, 191.25]).max() <= 1
    assert_images_close(images[0], images[1], name="maps-cpu", **CPU_TOL)


# -- glCopyPixels -------------------------------------------------------------------------


def test_copy_pixels_matches_mesa(contexts):
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glWindowPos2i(2, 2)
        g.glPixelZoom(2.0, 2.0)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        g.glPixelZoom(1.0, 1.0)
        g.glWindowPos2i(14, 2)
        g.glCopyPixels(2, 2, 10, 12, g.GL_COLOR)
        g.glWindowPos2i(8, 8)  # overlapping its source: read first, then drawn
        g.glCopyPixels(2, 2, 12, 12, g.GL_COLOR)
        g.glPixelZoom(-1.0, 2.0)
        g.glPixelTransferf(g.GL_RED_SCALE, 0.5)
        g.glWindowPos2i(46, 14)
        g.glCopyPixels(14, 2, 10, 12, g.GL_COLOR)
        g.glPixelTransferf(g.GL_RED_SCALE, 1.0)
        g.glPixelZoom(1.0, 1.0)
        # depth: a ramp copied across, then shown by drawing with the depth test
        g.glEnable(g.GL_DEPTH_TEST)
        g.glDepthFunc(g.GL_ALWAYS)
        g.glWindowPos2i(0, 30)
        ramp = np.linspace(0.0, 1.0, 24 * 8, dtype=np.float32).reshape(8, 24)
        g.glDrawPixels(24, 8, g.GL_DEPTH_COMPONENT, g.GL_FLOAT, ramp)
        g.glWindowPos2i(24, 30)
        g.glPixelTransferf(g.GL_DEPTH_SCALE, 0.5)
        g.glCopyPixels(0, 30, 24, 8, g.GL_DEPTH)
        g.glPixelTransferf(g.GL_DEPTH_SCALE, 1.0)
        g.glDepthFunc(g.GL_LESS)
        g.glColor3f(1.0, 1.0, 1.0)
        g.glBegin(g.GL_QUADS)
        for x, y in ((0, 30), (48, 30), (48, 38), (0, 38)):
            g.glVertex3f(x, y, 0.0)  # depth 0.5: shows where the stored depth is larger
        g.glEnd()

    compare_all(contexts, scene, "copypixels")


# -- glReadPixels ----------------------------------------------------------------------------

READ_FORMATS = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA",
                "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_DEPTH_COMPONENT")


def _read_scene(formats, types, transfer=False):
    def scene(g):
        _begin(g, clear=(0.2, 0.4, 0.1, 0.6))
        g.glEnable(g.GL_DEPTH_TEST)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glWindowPos3f(1, 1, 0.3)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        if transfer:
            g.glPixelTransferf(g.GL_GREEN_SCALE, 0.5)
            g.glPixelTransferf(g.GL_ALPHA_BIAS, 0.25)
            g.glPixelTransferf(g.GL_DEPTH_BIAS, -0.1)
        out = {"rgba": np.asarray(g.glReadPixels(0, 0, 7, 8, g.GL_RGBA, g.GL_FLOAT))}
        for fmt in formats:
            for type_name in types:
                data = g.glReadPixels(0, 0, 7, 8, getattr(g, fmt), getattr(g, type_name))
                out[fmt, type_name] = data if isinstance(data, bytes) else np.asarray(data)
        return out

    return scene


@pytest.mark.parametrize("type_name", list(TYPES))
def test_read_pixels_every_format_matches_mesa(contexts, type_name):
    """Same values, shapes and types as PyOpenGL on Mesa; LUMINANCE is R + G + B clamped.
    Integer types within one unit of Mesa's rounding (GL allows either)."""
    scene = _read_scene(READ_FORMATS, (type_name,))
    _, expected = mesa(scene, SIZE)
    _, actual = glfixed_run(contexts, "egl", scene, SIZE)
    rgba = expected.pop("rgba").reshape(8, 7, 4)
    for key, e in expected.items():
        a = actual[key]
        assert type(a) is type(e), key
        if isinstance(e, bytes):
            assert len(a) == len(e), key
            e, a = np.frombuffer(e, np.uint8), np.frombuffer(a, np.uint8)
        assert a.shape == e.shape and a.dtype == e.dtype, (key, a.shape, e.shape, a.dtype, e.dtype)
        if key[0] == "GL_DEPTH_COMPONENT" and e.dtype.kind in "iu" and e.dtype.itemsize == 4:
            # 24-bit depth into 32-bit integers: Mesa replicates the low bits
            assert np.abs(a.astype(np.float64) - e).max() <= 2.0**8 + 1, key
        elif e.dtype.kind == "f":
            assert np.abs(a - e).max() <= 1e-6, key
        elif key[0] == "GL_LUMINANCE" or key[0] == "GL_LUMINANCE_ALPHA":
            # GL clamps R + G + B to [0, 1]; Mesa does not before converting to a signed or
            # 32-bit type (it wraps: measured), so the expected value comes from Mesa's RGBA
            luminance = np.minimum(rgba[..., :3].sum(axis=-1), 1.0)
            expected_l = np.floor(luminance * np.iinfo(e.dtype).max + 0.5)
            got = a.reshape(8, 7, -1)[..., 0].astype(np.int64)
            unit = max(1.0, np.iinfo(e.dtype).max * 1e-6)  # float32 sums, scaled to 32 bits
            assert np.abs(got - expected_l).max() <= unit, key
        else:
            assert np.abs(a.astype(np.int64) - e).max() <= 1, key


def test_read_pixels_applies_pixel_transfer(contexts):
    formats, types = ("GL_RGBA", "GL_DEPTH_COMPONENT"), ("GL_UNSIGNED_BYTE", "GL_FLOAT")
    scene = _read_scene(formats, types, transfer=True)
    _, expected = mesa(scene, SIZE)
    _, actual = glfixed_run(contexts, "egl", scene, SIZE)
    for key in expected:
        e, a = expected[key], actual[key]
        if isinstance(e, bytes):
            e, a = np.frombuffer(e, np.uint8), np.frombuffer(a, np.uint8)
            assert np.abs(a.astype(np.int64) - e).max() <= 1, key
        else:
            # GL clamps the final values to [0, 1] for GL_FLOAT too (glReadPixels reference
            # page); Mesa 22.3.6 returns alpha + bias unclamped (measured)
            assert np.abs(a - np.clip(e, 0.0, 1.0)).max() <= 1e-6, key


def test_read_pixels_luminance_by_hand():
    ctx = glfixed.create_context(2, 1, backend="cpu")
    try:
        G.glClearColor(0.2, 0.4, 0.6, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        lum = G.glReadPixels(0, 0, 1, 1, G.GL_LUMINANCE, G.GL_FLOAT)
        G.glClearColor(0.1, 0.2, 0.3, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        low = G.glReadPixels(0, 0, 1, 1, G.GL_LUMINANCE, G.GL_FLOAT)
        rgb = np.frombuffer(G.glReadPixels(0, 0, 1, 1, G.GL_RGB, G.GL_UNSIGNED_BYTE), np.uint8)
    finally:
        ctx.release()
    assert float(lum[0, 0]) == 1.0  # (51 + 102 + 153) / 255, clamped
    assert abs(float(low[0, 0]) - int(rgb.sum()) / 255.0) < 1e-6


# -- fog: the raster distance is the fog coordinate ------------------------------------------


@pytest.mark.parametrize("backend", ("egl", "cpu"))
def test_pixel_rect_fog_uses_the_raster_distance(contexts, backend):
    """GL fogs pixel-rectangle and bitmap fragments with the raster distance (the eye
    distance of the glRasterPos point; 0 after glWindowPos).  By hand: linear fog 0..5,
    distance sqrt(0.3^2 + 0.4^2 + 3^2) = 3.0414, f = 0.3917.  (Mesa fogs them with 0:
    README, Known limits.)"""
    def scene(g):
        g.glViewport(0, 0, *SIZE)
        g.glClearColor(0, 0, 0, 0)
        g.glClear(g.GL_COLOR_BUFFER_BIT)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glFrustum(-1, 1, -1, 1, 1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glEnable(g.GL_FOG)
        g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
        g.glFogf(g.GL_FOG_START, 0.0)
        g.glFogf(g.GL_FOG_END, 5.0)
        g.glFogfv(g.GL_FOG_COLOR, (0.0, 0.0, 1.0, 1.0))
        g.glColor3f(1.0, 1.0, 0.0)
        g.glRasterPos3f(0.3, 0.4, -3.0)
        position = np.asarray(g.glGetFloatv(g.GL_CURRENT_RASTER_POSITION))
        g.glBitmap(1, 1, 0, 0, 2, 0, bytes([0x80]))
        g.glDrawPixels(1, 1, g.GL_RGBA, g.GL_UNSIGNED_BYTE, bytes([255, 255, 255, 255]))
        g.glWindowPos2i(1, 1)
        g.glBitmap(1, 1, 0, 0, 0, 0, bytes([0x80]))
        return position

    image, position = glfixed_run(contexts, backend, scene, SIZE)
    f = 1.0 - math.sqrt(0.09 + 0.16 + 9.0) / 5.0
    x, y = int(position[0]), int(position[1])  # the bitmap's corner: floor
    bottom_up = image[::-1].astype(np.int64)
    expected_bitmap = np.floor(np.array([f, f, 1.0 - f]) * 255 + 0.5)
    assert np.abs(bottom_up[y, x, :3] - expected_bitmap).max() <= 1
    # the image's corner: the raster position after the bitmap's move, rounded
    x, y = round(position[0] + 2.0), round(position[1])
    assert np.abs(bottom_up[y, x, :3] - np.floor(np.array([f, f, 1.0]) * 255 + 0.5)).max() <= 1
    assert bottom_up[1, 1, :3].tolist() == [255, 255, 0]  # glWindowPos: distance 0, no fog


# -- GL's rules ------------------------------------------------------------------------------


@pytest.fixture
def cpu():
    context = glfixed.create_context(16, 16, backend="cpu")
    yield context
    context.release()


def _error() -> int:
    return G.glGetError()


def test_pixel_errors(cpu):
    G.glDrawPixels(1, 1, G.GL_COLOR_INDEX + 99, G.GL_UNSIGNED_BYTE, bytes(4))
    assert _error() == G.GL_INVALID_ENUM
    G.glDrawPixels(1, 1, G.GL_RGBA, G.GL_DOUBLE, bytes(32))
    assert _error() == G.GL_INVALID_ENUM
    G.glDrawPixels(1, 1, G.GL_RGBA, G.GL_BITMAP, bytes(4))
    assert _error() == G.GL_INVALID_ENUM
    G.glDrawPixels(-1, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE, bytes(4))
    assert _error() == G.GL_INVALID_VALUE
    G.glDrawPixels(2, 2, G.GL_RGBA, G.GL_UNSIGNED_BYTE, bytes(4))
    assert _error() == G.GL_INVALID_OPERATION  # the buffer is too short
    G.glCopyPixels(0, 0, 1, 1, G.GL_RGBA)
    assert _error() == G.GL_INVALID_ENUM
    G.glCopyPixels(0, 0, -1, 1, G.GL_COLOR)
    assert _error() == G.GL_INVALID_VALUE
    G.glPixelTransferf(G.GL_ZOOM_X, 2.0)
    assert _error() == G.GL_INVALID_ENUM
    G.glPixelMapfv(G.GL_PIXEL_MAP_I_TO_R, 3, [0.0, 0.5, 1.0])
    assert _error() == G.GL_INVALID_VALUE  # an index map's size is a power of two
    G.glPixelMapfv(G.GL_PIXEL_MAP_R_TO_R, 0, [])
    assert _error() == G.GL_INVALID_VALUE
    G.glPixelMapfv(G.GL_TEXTURE_2D, 1, [0.0])
    assert _error() == G.GL_INVALID_ENUM
    G.glReadPixels(0, 0, 1, 1, G.GL_RGBA, G.GL_DOUBLE)
    assert _error() == G.GL_INVALID_ENUM
    G.glBegin(G.GL_POINTS)
    G.glDrawPixels(1, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE, bytes(4))
    G.glEnd()
    assert _error() == G.GL_INVALID_OPERATION
    assert G.glGetFloatv(G.GL_ZOOM_X) == 1.0 and G.glGetFloatv(G.GL_RED_SCALE) == 1.0
    assert cpu.tracker.take_commands() == []


def test_pixel_state_queries_and_push_attrib(cpu):
    G.glPixelZoom(2.0, -1.5)
    G.glPixelTransferf(G.GL_RED_SCALE, 0.5)
    G.glPixelMapfv(G.GL_PIXEL_MAP_G_TO_G, 3, [0.0, 0.25, 1.0])
    G.glPushAttrib(G.GL_PIXEL_MODE_BIT)
    G.glPixelZoom(1.0, 1.0)
    G.glPixelTransferf(G.GL_RED_SCALE, 2.0)
    G.glPixelMapfv(G.GL_PIXEL_MAP_G_TO_G, 1, [0.5])
    G.glPopAttrib()
    assert G.glGetFloatv(G.GL_ZOOM_X) == 2.0 and G.glGetFloatv(G.GL_ZOOM_Y) == -1.5
    assert G.glGetFloatv(G.GL_RED_SCALE) == 0.5
    assert G.glGetIntegerv(G.GL_PIXEL_MAP_G_TO_G_SIZE) == 3
    assert G.glGetPixelMapfv(G.GL_PIXEL_MAP_G_TO_G).tolist() == [0.0, 0.25, 1.0]
    assert G.glGetPixelMapusv(G.GL_PIXEL_MAP_G_TO_G).tolist() == [0, 16384, 65535]
    G.glPixelStorei(G.GL_UNPACK_LSB_FIRST, 1)
    assert G.glGetIntegerv(G.GL_UNPACK_LSB_FIRST) == 1


def test_display_lists_keep_the_image_unpacked_at_compile_time(contexts):
    """glBitmap and glDrawPixels in a list use the unpack state of glNewList time (GL 2.1
    section 5.4), and the raster position of glCallList time."""
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        lst = g.glGenLists(1)
        g.glNewList(lst, g.GL_COMPILE)
        g.glBitmap(8, 5, 0, 0, 9, 0, GLYPH)
        g.glDrawPixels(5, 6, g.GL_RGBA, g.GL_UNSIGNED_BYTE, ICON.tobytes())
        g.glEndList()
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 4)
        g.glPixelStorei(g.GL_UNPACK_LSB_FIRST, 1)
        g.glColor3f(1.0, 0.2, 0.2)
        g.glWindowPos2i(2, 2)
        g.glCallList(lst)
        g.glWindowPos2i(20, 20)
        g.glCallList(lst)
        g.glPixelStorei(g.GL_UNPACK_LSB_FIRST, 0)

    compare_all(contexts, scene, "display-lists")


def test_a_strings_bitmaps_become_one_rectangle(cpu):
    """Consecutive bitmaps with one state and raster data that share no pixel (a string's
    characters) reach the backends as one rectangle; overlapping ones stay apart."""
    G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 1)
    G.glWindowPos2i(1, 1)
    for _ in range(3):
        G.glBitmap(8, 5, 0, 0, 8, 0, GLYPH)
    G.glBitmap(8, 5, 0, 0, 0, 0, GLYPH)
    G.glBitmap(8, 5, 4, 0, 0, 0, GLYPH)  # overlaps the one before
    rects = cpu.tracker.take_commands()
    assert [(r.x, r.width) for r in rects] == [(1, 32), (21, 8)]
    assert np.array_equal(rects[0].data[:, 8:16], rects[0].data[:, 24:32])


def test_overlapping_blended_bitmaps_match_mesa(contexts):
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glEnable(g.GL_BLEND)
        g.glBlendFunc(g.GL_SRC_ALPHA, g.GL_ONE)
        g.glColor4f(0.8, 0.4, 0.2, 0.5)
        g.glRasterPos2i(10, 10)
        for move in (4, 4, 8, -3, 8):
            g.glBitmap(8, 5, 0, 0, move, 1, GLYPH)
            g.glFlush()  # Mesa's bitmap cache (see _bitmap_per_fragment)
        g.glDisable(g.GL_BLEND)

    compare_all(contexts, scene, "overlapping-bitmaps")


def test_typed_read_and_draw_forms_match_pyopengl(contexts):
    """PyOpenGL's glReadPixels{f,ub,us,...} and glDrawPixels{ub,f,...}: the same results
    and shapes (the typed draw takes width and height from the array's first two axes)."""
    def scene(g):
        _begin(g)
        g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
        g.glWindowPos2i(3, 3)
        g.glDrawPixelsub(g.GL_RGBA, np.ascontiguousarray(ICON[:5, :5]))
        g.glWindowPos2i(12, 3)
        g.glDrawPixelsf(g.GL_RGB, (ICON[:4, :4, :3] / 255.0).astype(np.float32))
        return {name: np.asarray(getattr(g, name)(0, 0, 20, 10, g.GL_RGB)) if name != "glReadPixelsub"
                else np.frombuffer(g.glReadPixelsub(0, 0, 20, 10, g.GL_RGB), np.uint8)
                for name in ("glReadPixelsf", "glReadPixelsub", "glReadPixelsus", "glReadPixelsi")}

    image, expected = mesa(scene, SIZE)
    gpu, actual = glfixed_run(contexts, "egl", scene, SIZE)
    assert_images_close(image, gpu, name="typed", **MESA_TOL)
    for name, e in expected.items():
        a = actual[name]
        assert a.shape == e.shape and a.dtype == e.dtype, name
        assert np.abs(a.astype(np.float64) - e).max() <= (1e-6 if e.dtype.kind == "f" else 1), name
