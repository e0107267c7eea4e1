"""Texture objects: their images (levels, cube faces, 3D volumes), parameters, completeness
(GL 2.1 section 3.8.10) and mipmap generation (section 3.8.8).

Every change of an object draws a fresh ``version`` from one global counter, so
``(name, version)`` never repeats, even for a reused name.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.tracker import defaults
from glfixed.tracker.texture_images import box_downsample, quantise

TARGETS = (GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP)
#: the six faces of a cube map, in the order of GL's enums (and of a cube TextureState's data)
CUBE_FACES = (GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
              GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
MIPMAP_FILTERS = frozenset(
    {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR}
)

_versions = itertools.count(1)


def max_level(target: int) -> int:
    """The highest level index of ``target``'s images (levels of a 2048 3D texture or a 16384 one)."""
    return (defaults.MAX_3D_TEXTURE_LEVELS if target == GL_TEXTURE_3D else defaults.MAX_TEXTURE_LEVELS) - 1


@dataclass
class Level:
    """One defined mipmap level of one image (a 1D/2D image, a cube face, a 3D volume)."""

    data: np.ndarray  # (h, w, channels), or (d, h, w, channels) for 3D; float32, never mutated once stored
    internal_format: int
    base_format: int

    @property
    def width(self) -> int:
        return self.data.shape[-2]

    @property
    def height(self) -> int:
        return self.data.shape[-3]

    @property
    def depth(self) -> int:
        return self.data.shape[0] if self.data.ndim == 4 else 1

    @property
    def size(self) -> tuple[int, int, int]:
        return self.width, self.height, self.depth


@dataclass
class TextureObject:
    """A texture object: its images and parameters.  A cube map has six faces of levels,
    every other target one."""

    name: int
    target: int | None
    params: dict[int, object] = field(default_factory=lambda: dict(defaults.TEXTURE_PARAMETER_DEFAULTS))
    faces: list[dict[int, Level]] = field(default_factory=lambda: [{}])
    version: int = field(default_factory=lambda: next(_versions))

    def __post_init__(self) -> None:
        self.set_target(self.target)

    def set_target(self, target: int | None) -> None:
        """Fix the target (at the first bind): a cube map gets its six faces."""
        self.target = target
        if target == GL_TEXTURE_CUBE_MAP and len(self.faces) != 6:
            self.faces = [{} for _ in CUBE_FACES]

    @property
    def levels(self) -> dict[int, Level]:
        """The levels of the (first) image."""
        return self.faces[0]

    def image(self, target: int) -> dict[int, Level]:
        """The levels of the image ``target`` names: a cube face, or the object's own."""
        return self.faces[CUBE_FACES.index(target)] if target in CUBE_FACES else self.faces[0]

    def touch(self) -> None:
        self.version = next(_versions)

    def complete_base(self) -> list[Level] | None:
        """The base level of every image when they agree (a cube map's faces: one size, one
        format), else None."""
        base = int(self.params[GL_TEXTURE_BASE_LEVEL])
        firsts = [face.get(base) for face in self.faces]
        first = firsts[0]
        if any(f is None or f.size != first.size or f.internal_format != first.internal_format for f in firsts):
            return None
        return firsts

    def complete_levels(self) -> tuple[np.ndarray, ...] | None:
        """The data of the levels a draw needs, base level first, or None when the texture is
        incomplete (GL 2.1 section 3.8.10).  A cube map's levels stack the six faces (6, n, n, c)."""
        base = int(self.params[GL_TEXTURE_BASE_LEVEL])
        top = int(self.params[GL_TEXTURE_MAX_LEVEL])
        firsts = self.complete_base()  # a cube map is cube complete: six faces of one size and format
        if firsts is None or min(firsts[0].size) == 0 or base > top:
            return None
        first = firsts[0]
        if self.params[GL_TEXTURE_MIN_FILTER] not in MIPMAP_FILTERS:
            return (self._stack([f.data for f in firsts]),)
        w, h, d = first.size
        last = min(base + int(math.floor(math.log2(max(w, h, d)))), top)
        out = [self._stack([f.data for f in firsts])]
        for i in range(base + 1, last + 1):
            w, h, d = max(1, w // 2), max(1, h // 2), max(1, d // 2)
            datas = []
            for face in self.faces:
                lvl = face.get(i)
                if lvl is None or lvl.size != (w, h, d) or lvl.internal_format != first.internal_format:
                    return None
                datas.append(lvl.data)
            out.append(self._stack(datas))
        return tuple(out)

    def _stack(self, datas: list[np.ndarray]) -> np.ndarray:
        return np.stack(datas) if self.target == GL_TEXTURE_CUBE_MAP else datas[0]

    def base_format(self) -> int:
        return self.faces[0][int(self.params[GL_TEXTURE_BASE_LEVEL])].base_format

    def generate(self, image: dict[int, Level]) -> None:
        """Levels base+1 .. q = min(p, GL_TEXTURE_MAX_LEVEL) of one image from its base level
        by a box filter (GL 2.1 section 3.8.8; each level from the one above, rounded)."""
        base_index = int(self.params[GL_TEXTURE_BASE_LEVEL])
        base = image[base_index]
        img = base.data
        w, h, d = base.size
        top = min(int(self.params[GL_TEXTURE_MAX_LEVEL]), max_level(self.target or GL_TEXTURE_2D))
        i = base_index
        while (w > 1 or h > 1 or d > 1) and i < top:
            w, h, d, i = max(1, w // 2), max(1, h // 2), max(1, d // 2), i + 1
            img = quantise(box_downsample(img, w, h, d if img.ndim == 4 else None))
            image[i] = Level(img, base.internal_format, base.base_format)
