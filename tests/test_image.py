"""Image loading: formats, GL row order, and clear errors."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from glfixed.image import ImageError, load_image, load_image_rgba


def picture() -> np.ndarray:
    """A 3-wide, 2-high RGB picture, top row first (as PIL stores it)."""
    return np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255]], [[10, 20, 30], [40, 50, 60], [70, 80, 90]]], np.uint8)


@pytest.mark.parametrize("suffix", [".png", ".bmp", ".tiff"])
def test_lossless_formats_load_bottom_row_first(tmp_path, suffix):
    path = tmp_path / f"p{suffix}"
    Image.fromarray(picture(), "RGB").save(path)
    width, height, data = load_image_rgba(path)
    assert (width, height) == (3, 2)
    assert data.shape == (2, 3, 4) and data.dtype == np.uint8
    np.testing.assert_array_equal(data[0, :, :3], picture()[1])  # GL row 0 = the picture's bottom row
    np.testing.assert_array_equal(data[1, :, :3], picture()[0])
    assert (data[..., 3] == 255).all()


def test_jpeg_loads_approximately(tmp_path):
    path = tmp_path / "p.jpg"
    flat = np.full((8, 8, 3), (200, 100, 50), np.uint8)
    Image.fromarray(flat, "RGB").save(path, quality=95)
    data = load_image(path, "RGB")
    assert data.shape == (8, 8, 3)
    assert np.abs(data.astype(int) - flat).max() <= 4  # JPEG is lossy


def test_modes_and_alpha(tmp_path):
    path = tmp_path / "a.png"
    rgba = np.zeros((2, 2, 4), np.uint8)
    rgba[0, 0] = (10, 20, 30, 40)
    Image.fromarray(rgba, "RGBA").save(path)
    assert tuple(load_image(path)[1, 0]) == (10, 20, 30, 40)
    assert load_image(path, "L").shape == (2, 2, 1)
    assert load_image(path, "LA").shape == (2, 2, 2)
    with pytest.raises(ImageError, match="mode"):
        load_image(path, "CMYK")


def test_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="not found"):
        load_image_rgba(tmp_path / "nothing.png")


def test_corrupt_and_truncated_files(tmp_path):
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"this is not an image at all")
    with pytest.raises(ImageError, match="junk.png"):
        load_image_rgba(junk)
    good = tmp_path / "good.png"
    Image.fromarray(np.random.default_rng(0).integers(0, 255, (64, 64, 3), dtype=np.uint8), "RGB").save(good)
    cut = tmp_path / "cut.png"
    cut.write_bytes(good.read_bytes()[:200])
    with pytest.raises(ImageError, match="corrupt or truncated"):
        load_image_rgba(cut)
    with pytest.raises(ImageError, match="not a file"):
        load_image_rgba(tmp_path)


def test_loaded_image_feeds_glteximage(tmp_path):
    from glfixed.context import Context
    from glfixed.gl import (
        GL_NEAREST, GL_NO_ERROR, GL_RGBA, GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_UNSIGNED_BYTE, _current,
        glBindTexture, glEnable, glGenTextures, glGetError, glTexImage2D, glTexParameteri,
    )

    path = tmp_path / "p.png"
    Image.fromarray(picture(), "RGB").save(path)
    context = Context(None, "none", 4, 4)  # type: ignore[arg-type]
    context.make_current()
    try:
        w, h, data = load_image_rgba(path)
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, data)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glEnable(GL_TEXTURE_2D)
        assert glGetError() == GL_NO_ERROR
        level = context.tracker.render_state().texture.levels[0].data
        np.testing.assert_allclose(level[0, 0, :3], np.array([10, 20, 30]) / 255, atol=1e-7)  # t = 0: bottom-left
    finally:
        _current.make_current(None)
