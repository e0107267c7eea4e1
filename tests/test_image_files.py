"""Bad image files and failed saves: glfixed errors that name the file, and nothing half-written.

Every kind of bad file goes to ``glfixed.image.load_image`` and to
``Texture.from_file``; each must raise :class:`glfixed.image.ImageError` (or
FileNotFoundError for a missing one) whose message names the file.  Saves write
a temporary file and rename it, so a save that fails leaves the old file alone.
"""

from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import glfixed
from glfixed.image import ImageError, load_image, save_image
from glfixed.scene import Texture


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_header_only(width: int, height: int) -> bytes:
    """A PNG whose header claims ``width`` x ``height`` RGBA pixels, with one tiny data chunk."""
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", header) + _png_chunk(b"IDAT", zlib.compress(b"\0" * 8))
            + _png_chunk(b"IEND", b""))


def good_png(tmp_path: Path) -> bytes:
    path = tmp_path / "good.png"
    Image.fromarray(np.arange(4 * 4 * 3, dtype=np.uint8).reshape(4, 4, 3), "RGB").save(path)
    return path.read_bytes()


BAD_FILES = {
    "zero-byte.png": lambda tmp: b"",
    "truncated.png": lambda tmp: good_png(tmp)[:40],
    "corrupt.png": lambda tmp: good_png(tmp)[:20] + bytes(range(256)) * 2,
    "not-an-image.png": lambda tmp: b"hello, this is text\n" * 10,
    "huge.png": lambda tmp: png_header_only(100_000, 100_000),  # 10^10 pixels: Pillow's bomb check
    "wide.png": lambda tmp: png_header_only(20_000, 1),  # under the bomb limit, over GL_MAX_TEXTURE_SIZE
    "zero-width.png": lambda tmp: png_header_only(0, 4),
    "truncated.bmp": lambda tmp: b"BM" + struct.pack("<IHHI", 70, 0, 0, 54) + b"\x28\0\0\0" + b"\0" * 8,
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
@pytest.mark.parametrize("loader", ["load_image", "Texture.from_file"])
def test_bad_files_raise_glfixed_errors_naming_the_file(tmp_path, name, loader):
    path = tmp_path / name
    path.write_bytes(BAD_FILES[name](tmp_path))
    load = load_image if loader == "load_image" else Texture.from_file
    with pytest.raises(ImageError) as info:
        load(path)
    assert str(path) in str(info.value)


def test_a_missing_file_is_file_not_found_naming_it(tmp_path):
    path = tmp_path / "nowhere.png"
    for load in (load_image, Texture.from_file):
        with pytest.raises(FileNotFoundError, match="nowhere.png"):
            load(path)


def test_a_directory_is_an_image_error(tmp_path):
    with pytest.raises(ImageError, match="not a file"):
        load_image(tmp_path)


# -- saves ---------------------------------------------------------------------------------
def _no_temporaries(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.startswith("."))


def test_save_writes_the_whole_file_under_its_name(tmp_path):
    image = np.zeros((3, 5, 4), np.uint8)
    image[0, 0] = (255, 0, 0, 255)
    path = save_image(image, tmp_path / "sub" / "out.png", "RGBA")
    np.testing.assert_array_equal(np.asarray(Image.open(path)), image)
    assert _no_temporaries(path.parent) == []
    assert oct(path.stat().st_mode & 0o777) == oct(0o666 & ~_umask())


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_a_save_that_fails_halfway_leaves_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "figure.png"
    path.write_bytes(b"the old picture")

    def fail_halfway(self, fp, format=None, **params):  # noqa: A002
        fp.write(b"\x89PNG half a picture")
        raise OSError("No space left on device")

    monkeypatch.setattr(Image.Image, "save", fail_halfway)
    with pytest.raises(OSError, match="No space left"):
        save_image(np.zeros((2, 2, 4), np.uint8), path, "RGBA")
    assert path.read_bytes() == b"the old picture"
    assert _no_temporaries(tmp_path) == []


@pytest.mark.parametrize("backend", [pytest.param("cpu", marks=pytest.mark.needs("cpu"))])
def test_context_and_renderer_saves_are_atomic(tmp_path, monkeypatch, backend):
    ctx = glfixed.create_context(4, 4, backend=backend)
    try:
        target = tmp_path / "frame.png"
        ctx.save(target)
        assert Image.open(target).size == (4, 4)
        monkeypatch.setattr(Image.Image, "save", lambda self, fp, format=None, **k: (_ for _ in ()).throw(OSError("disk")))
        with pytest.raises(OSError):
            ctx.save(tmp_path / "second.png")
        assert not (tmp_path / "second.png").exists() and _no_temporaries(tmp_path) == []
    finally:
        ctx.release()


def test_an_unknown_suffix_is_an_image_error_before_writing(tmp_path):
    with pytest.raises(ImageError, match="figure.nope"):
        save_image(np.zeros((2, 2, 4), np.uint8), tmp_path / "figure.nope", "RGBA")
    assert list(tmp_path.iterdir()) == []
