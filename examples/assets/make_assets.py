"""Generate the examples' texture images, deterministically, into this folder.

* ``earth.png``: an earth-like latitude-longitude map (512 x 256): continents
  from smooth noise on the sphere (so the map wraps seamlessly in longitude),
  thresholded; blue oceans darker where deep, green lowlands, brown highlands,
  white polar caps.  Row 0 of the PNG is the north (top of the picture).
* ``cube_1.png`` ... ``cube_6.png``: the six faces of example 7-6 (128 x 128),
  each a distinct colour with a big digit and a border, so rotation is visible.

The examples call :func:`earth_path` / :func:`cube_face_paths`, which generate
a file only when it is missing (the images are cached here, ignored by git).
Run ``python examples/assets/make_assets.py`` to regenerate them all.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent

# 5 x 7 bitmaps of the digits 1-6 ('#' = ink)
_DIGITS = {
    1: ["..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."],
    2: [".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"],
    3: ["####.", "....#", "....#", ".###.", "....#", "....#", "####."],
    4: ["...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."],
    5: ["#####", "#....", "####.", "....#", "....#", "#...#", ".###."],
    6: [".###.", "#....", "#....", "####.", "#...#", "#...#", ".###."],
}
_FACE_COLOURS = [(200, 40, 40), (40, 160, 40), (40, 70, 200), (220, 200, 40), (200, 60, 200), (40, 190, 200)]


def _save(array: np.ndarray, path: Path) -> Path:
    from PIL import Image

    Image.fromarray(array).save(path, optimize=True)
    return path


def earth_image(width: int = 512, height: int = 256, seed: int = 3) -> np.ndarray:
    """The earth-like map as (height, width, 3) uint8, top row = north."""
    rng = np.random.default_rng(seed)
    lat = (0.5 - (np.arange(height) + 0.5) / height) * np.pi  # +pi/2 at the top
    lon = (np.arange(width) + 0.5) / width * 2.0 * np.pi
    lat, lon = np.meshgrid(lat, lon, indexing="ij")
    p = np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], axis=-1)
    # smooth noise: a sum of random plane waves on the sphere, amplitude ~ 1/frequency
    elevation = np.zeros(lat.shape)
    for frequency in (2.5, 4.0, 8.0, 16.0, 32.0):
        for _ in range(12):
            direction = rng.normal(size=3)
            direction /= np.linalg.norm(direction)
            elevation += np.sin(frequency * (p @ direction) + rng.uniform(0, 2 * np.pi)) / frequency**0.9
    elevation = (elevation - elevation.mean()) / elevation.std()
    land = elevation > 0.6
    image = np.empty(lat.shape + (3,))
    depth = np.clip((0.6 - elevation) / 2.0, 0.0, 1.0)[..., None]
    image[:] = (1 - depth) * np.array([40, 90, 190]) + depth * np.array([10, 30, 100])
    height_above = np.clip((elevation - 0.6) / 1.5, 0.0, 1.0)[..., None]
    land_colour = (1 - height_above) * np.array([60, 150, 60]) + height_above * np.array([140, 100, 60])
    image = np.where(land[..., None], land_colour, image)
    caps = np.abs(lat) > np.radians(75) - 0.05 * elevation
    image[caps] = (240, 245, 250)
    return np.clip(image, 0, 255).astype(np.uint8)


def cube_face(index: int, size: int = 128) -> np.ndarray:
    """Face ``index`` (1-6) as (size, size, 3) uint8: its colour, a white border and a big digit."""
    colour = np.array(_FACE_COLOURS[index - 1], dtype=np.uint8)
    image = np.empty((size, size, 3), dtype=np.uint8)
    image[:] = colour
    border = size // 16
    image[:border], image[-border:], image[:, :border], image[:, -border:] = 255, 255, 255, 255
    cell = size // 10
    glyph = np.array([[c == "#" for c in row] for row in _DIGITS[index]])
    ink = np.kron(glyph, np.ones((cell, cell), dtype=bool))
    top, left = (size - ink.shape[0]) // 2, (size - ink.shape[1]) // 2
    region = image[top : top + ink.shape[0], left : left + ink.shape[1]]
    region[ink] = 255
    return image


def earth_path(regenerate: bool = False) -> Path:
    """``earth.png`` in this folder, generated if missing."""
    path = HERE / "earth.png"
    if regenerate or not path.exists():
        _save(earth_image(), path)
    return path


def cube_face_paths(regenerate: bool = False) -> list[Path]:
    """``cube_1.png`` ... ``cube_6.png`` in this folder, generated if missing."""
    paths = []
    for i in range(1, 7):
        path = HERE / f"cube_{i}.png"
        if regenerate or not path.exists():
            _save(cube_face(i), path)
        paths.append(path)
    return paths


if __name__ == "__main__":
    for p in [earth_path(regenerate=True), *cube_face_paths(regenerate=True)]:
        print(p, p.stat().st_size, "bytes")
