"""Texture objects, bindings, the texture environment and texgen: validation and storage.

Every command validates first and raises :class:`GLError` before it changes
anything, so an erroneous command leaves the state as it was.

Decisions where GL leaves room (README, "Texturing"):

* Images are stored as float32 ``(height, width, channels)`` arrays in [0, 1],
  row 0 at t = 0, channels per base format, quantised to 8 bits per channel
  (what Mesa stores for these internal formats).
* A client buffer shorter than the unpack rules require raises
  ``GL_INVALID_OPERATION`` (GL's rule for reads beyond a pixel buffer object).
* Texture borders are not supported: ``border = 1`` raises ``GL_INVALID_VALUE``.
* ``glGenTextures`` hands out the names after the largest name ever generated
  or bound, as Mesa does, so freed names are not reused; every change of an
  object draws a fresh ``version`` from one global counter, so ``(name, version)``
  never repeats, even for a name a program binds again after deleting it.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import TexGenState, TextureImage, TextureState
from glfixed.tracker import defaults
from glfixed.tracker.values import clamped_color

TARGETS = (GL_TEXTURE_1D, GL_TEXTURE_2D)
MAX_LEVEL = defaults.MAX_TEXTURE_LEVELS - 1
TEXGEN_COORDS = (GL_S, GL_T, GL_R, GL_Q)
TEXGEN_ENABLES = {GL_S: GL_TEXTURE_GEN_S, GL_T: GL_TEXTURE_GEN_T, GL_R: GL_TEXTURE_GEN_R, GL_Q: GL_TEXTURE_GEN_Q}
MIPMAP_FILTERS = frozenset(
    {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR}
)
BASE_CHANNELS = {GL_ALPHA: 1, GL_LUMINANCE: 1, GL_INTENSITY: 1, GL_LUMINANCE_ALPHA: 2, GL_RGB: 3, GL_RGBA: 4}

#: client pixel types: numpy dtype and (for integer types) whether signed
PIXEL_DTYPES: dict[int, np.dtype] = {
    GL_UNSIGNED_BYTE: np.dtype(np.uint8),
    GL_BYTE: np.dtype(np.int8),
    GL_UNSIGNED_SHORT: np.dtype(np.uint16),
    GL_SHORT: np.dtype(np.int16),
    GL_UNSIGNED_INT: np.dtype(np.uint32),
    GL_INT: np.dtype(np.int32),
    GL_FLOAT: np.dtype(np.float32),
}

_versions = itertools.count(1)


def _enum(value) -> int:
    """An enum passed as int, float (glTexParameterf) or numpy scalar."""
    f = float(value)
    if not math.isfinite(f) or f != int(f):
        return -1
    return int(f)


def check_allocation(nbytes: int, what: str) -> None:
    """GL_OUT_OF_MEMORY, before anything is allocated, for more than MAX_ALLOCATION_BYTES."""
    if nbytes > defaults.MAX_ALLOCATION_BYTES:
        raise GLError(GL_OUT_OF_MEMORY, f"{what} needs {nbytes} bytes; glfixed allocates at most "
                                        f"{defaults.MAX_ALLOCATION_BYTES} for one command")


# -- pixel unpacking ---------------------------------------------------------
def _client_bytes(data, dtype: np.dtype) -> memoryview | np.ndarray:
    """The client's bytes: numpy arrays are converted to ``dtype`` by value (as PyOpenGL does)."""
    if isinstance(data, np.ndarray):
        if data.dtype != dtype:
            if dtype.kind in "iu" and data.dtype.kind == "f":
                data = np.clip(np.rint(data), np.iinfo(dtype).min, np.iinfo(dtype).max)
            data = data.astype(dtype)
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8)
    if isinstance(data, (list, tuple)):
        return _client_bytes(np.asarray(data, dtype=dtype), dtype)
    raise GLError(GL_INVALID_VALUE, f"pixel data of type {type(data).__name__} is not a buffer, array or sequence")


def unpack_pixels(data, width: int, height: int, fmt: int, type_: int, unpack: dict) -> np.ndarray:
    """Read a client image by GL's unpack rules (GL 2.1 section 3.6.4).

    Returns the components as a ``(height, width, n)`` array of the client type.
    Raises ``GL_INVALID_OPERATION`` when the buffer is too short.
    """
    dtype = PIXEL_DTYPES[type_]
    n = defaults.PIXEL_FORMATS[fmt]
    size = dtype.itemsize
    alignment = int(unpack.get(GL_UNPACK_ALIGNMENT, 4))
    row_length = int(unpack.get(GL_UNPACK_ROW_LENGTH, 0)) or width
    skip_rows = int(unpack.get(GL_UNPACK_SKIP_ROWS, 0))
    skip_pixels = int(unpack.get(GL_UNPACK_SKIP_PIXELS, 0))
    row_bytes = size * n * row_length
    stride = row_bytes if size >= alignment else -(-row_bytes // alignment) * alignment
    start = skip_rows * stride + skip_pixels * n * size
    if width == 0 or height == 0:
        return np.zeros((height, width, n), dtype=dtype)
    raw = _client_bytes(data, dtype)
    needed = start + (height - 1) * stride + width * n * size
    if raw.size < needed:
        raise GLError(
            GL_INVALID_OPERATION,
            f"pixel data has {raw.size} bytes; {width}x{height} pixels with these unpack settings need {needed}",
        )
    view = np.ndarray((height, width * n * size), dtype=np.uint8, buffer=raw, offset=start, strides=(stride, 1))
    return np.ascontiguousarray(view).view(dtype).reshape(height, width, n)


def _normalise(components: np.ndarray) -> np.ndarray:
    """Client components to float in [0, 1] (GL 2.1 table 2.9, then clamped)."""
    kind = components.dtype
    if kind.kind == "f":
        out = components.astype(np.float64)
    elif kind.kind == "u":
        out = components.astype(np.float64) / np.iinfo(kind).max
    else:
        bits = kind.itemsize * 8
        out = (2.0 * components.astype(np.float64) + 1.0) / (2.0**bits - 1.0)
    return np.clip(np.nan_to_num(out, nan=0.0), 0.0, 1.0)


def to_base_format(components: np.ndarray, fmt: int, base_format: int) -> np.ndarray:
    """Client components -> RGBA (GL 2.1 3.6.4) -> the base format's channels, float32, 8-bit quantised."""
    c = _normalise(components)
    h, w = c.shape[:2]
    rgba = np.zeros((h, w, 4), dtype=np.float64)
    rgba[..., 3] = 1.0
    if fmt in (GL_RGB, GL_RGBA):
        rgba[..., : c.shape[2]] = c
    elif fmt in (GL_BGR, GL_BGRA):
        rgba[..., 0], rgba[..., 1], rgba[..., 2] = c[..., 2], c[..., 1], c[..., 0]
        if fmt == GL_BGRA:
            rgba[..., 3] = c[..., 3]
    elif fmt == GL_RED:
        rgba[..., 0] = c[..., 0]
    elif fmt == GL_ALPHA:
        rgba[..., 3] = c[..., 0]
    elif fmt in (GL_LUMINANCE, GL_LUMINANCE_ALPHA):
        rgba[..., :3] = c[..., :1]
        if fmt == GL_LUMINANCE_ALPHA:
            rgba[..., 3] = c[..., 1]
    pick = {
        GL_ALPHA: [3], GL_LUMINANCE: [0], GL_INTENSITY: [0], GL_LUMINANCE_ALPHA: [0, 3],
        GL_RGB: [0, 1, 2], GL_RGBA: [0, 1, 2, 3],
    }[base_format]
    out = np.floor(rgba[..., pick] * 255.0 + 0.5) / 255.0
    return np.ascontiguousarray(out, dtype=np.float32)


def box_downsample(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """Area-weighted box filter of a (h, w, c) float image to (height, width, c)."""

    def weights(n_in: int, n_out: int) -> np.ndarray:
        # weights[o, i] = overlap of output cell o (scaled to input units) with input cell i
        scale = n_in / n_out
        lo = np.arange(n_out)[:, None] * scale
        hi = lo + scale
        i = np.arange(n_in)[None, :]
        return np.clip(np.minimum(hi, i + 1) - np.maximum(lo, i), 0.0, None) / scale

    wy = weights(image.shape[0], height)
    wx = weights(image.shape[1], width)
    return np.einsum("oi,ijc,pj->opc", wy, image.astype(np.float64), wx)


# -- objects -----------------------------------------------------------------
@dataclass
class Level:
    """One defined mipmap level."""

    data: np.ndarray  # (h, w, channels) float32, never mutated once stored
    internal_format: int
    base_format: int

    @property
    def width(self) -> int:
        return self.data.shape[1]

    @property
    def height(self) -> int:
        return self.data.shape[0]


@dataclass
class TextureObject:
    """A texture object: its images and parameters."""

    name: int
    target: int | None
    params: dict[int, object] = field(default_factory=lambda: dict(defaults.TEXTURE_PARAMETER_DEFAULTS))
    levels: dict[int, Level] = field(default_factory=dict)
    version: int = field(default_factory=lambda: next(_versions))
    cached: tuple | None = None  # (key, TextureState | None)

    def touch(self) -> None:
        self.version = next(_versions)
        self.cached = None

    def complete_levels(self) -> tuple[Level, ...] | None:
        """The levels a draw needs, or None when the texture is incomplete (GL 2.1 3.8.10)."""
        base = int(self.params[GL_TEXTURE_BASE_LEVEL])
        top = int(self.params[GL_TEXTURE_MAX_LEVEL])
        first = self.levels.get(base)
        if first is None or first.width == 0 or first.height == 0 or base > top:
            return None
        if self.params[GL_TEXTURE_MIN_FILTER] not in MIPMAP_FILTERS:
            return (first,)
        w, h = first.width, first.height
        last = min(base + int(math.floor(math.log2(max(w, h)))), top)
        out = [first]
        for i in range(base + 1, last + 1):
            w, h = max(1, w // 2), max(1, h // 2)
            lvl = self.levels.get(i)
            if lvl is None or lvl.width != w or lvl.height != h or lvl.internal_format != first.internal_format:
                return None
            out.append(lvl)
        return tuple(out)


class TextureTracker:
    """All texture state of the (single) texture unit."""

    def __init__(self, on_change: Callable[[], None]) -> None:
        self._on_change = on_change
        self.defaults = {t: TextureObject(0, t) for t in TARGETS}
        self.objects: dict[int, TextureObject] = {}
        self.reserved: set[int] = set()  # generated, not yet bound
        self._next = 1  # the name after the largest ever generated or bound
        self._peak = 0  # most objects alive since the dict was last compacted
        self.bindings = {t: 0 for t in TARGETS}
        self.env = dict(defaults.TEXTURE_ENV_DEFAULTS)
        self._env_serial = 0
        self.texgen = {c: dict(defaults.texgen_defaults(c)) for c in TEXGEN_COORDS}
        self.bump_name = 0
        self.bump_scale = 1.0
        #: names deleted since the last take_deleted(), for backends' upload caches
        #: (a set: bounded by the peak number of names, even if nobody drains it)
        self.deleted: set[int] = set()
        self._serial = 0
        self._fields_cache: tuple | None = None

    def _changed(self) -> None:
        self._serial += 1
        self._on_change()

    # -- names and binding ---------------------------------------------------
    def gen(self, n: int) -> list[int]:
        n = int(n)
        if n < 0:
            raise GLError(GL_INVALID_VALUE, f"glGenTextures: n = {n} is negative")
        if self._next + n - 1 > defaults.MAX_NAME or n * 64 > defaults.MAX_ALLOCATION_BYTES:
            raise GLError(GL_OUT_OF_MEMORY, f"glGenTextures: {n} names do not fit")
        # GL only asks for unused names; like Mesa, glfixed hands out the ones after the largest
        # name ever used, so a deleted name is not given out again
        names = list(range(self._next, self._next + n))
        self.reserved.update(names)
        self._next += n
        return names

    def delete(self, names: Sequence[int]) -> None:
        names = [int(x) for x in names]
        for name in names:
            if name == 0:
                continue
            obj = self.objects.pop(name, None)
            if name in self.reserved:
                self.reserved.discard(name)
            elif obj is None:
                continue
            else:
                for t in TARGETS:
                    if self.bindings[t] == name:
                        self.bindings[t] = 0
                if self.bump_name == name:
                    self.bump_name = 0
                self.deleted.add(name)
        if len(self.objects) * 4 < self._peak:
            # dicts never shrink on deletion; a copy does, so mass deletes give memory back
            self.objects, self.reserved = dict(self.objects), set(self.reserved)
            self._peak = len(self.objects)
        self._changed()

    def take_deleted(self) -> tuple[int, ...]:
        """Names deleted since the last call (a frame can carry them to the backends)."""
        out = tuple(sorted(self.deleted))
        self.deleted.clear()
        return out

    def is_texture(self, name: int) -> bool:
        return int(name) in self.objects

    def bind(self, target: int, name: int) -> None:
        target, name = _enum(target), int(name)
        if target not in TARGETS:
            raise GLError(GL_INVALID_ENUM, f"glBindTexture: target {target:#x} is not GL_TEXTURE_1D/2D")
        if name < 0:
            raise GLError(GL_INVALID_VALUE, f"glBindTexture: name {name} is negative")
        obj = self.objects.get(name)
        if obj is not None and obj.target not in (None, target):
            raise GLError(GL_INVALID_OPERATION, f"texture {name} was created for another target")
        if name and obj is None:
            self.reserved.discard(name)
            self._next = max(self._next, name + 1)
            self.objects[name] = TextureObject(name, target)
            self._peak = max(self._peak, len(self.objects))
        elif obj is not None:
            obj.target = target
        self.bindings[target] = name
        self._changed()

    def bound(self, target: int) -> TextureObject:
        """The object bound to ``target`` (validated enum)."""
        target = _enum(target)
        if target not in TARGETS:
            raise GLError(GL_INVALID_ENUM, f"texture target {target:#x} is not GL_TEXTURE_1D/2D")
        name = self.bindings[target]
        return self.objects[name] if name else self.defaults[target]

    # -- images --------------------------------------------------------------
    @staticmethod
    def _check_format_type(fmt, type_) -> tuple[int, int]:
        fmt, type_ = _enum(fmt), _enum(type_)
        if fmt not in defaults.PIXEL_FORMATS:
            raise GLError(GL_INVALID_ENUM, f"pixel format {fmt:#x} is not supported")
        if type_ not in PIXEL_DTYPES:
            raise GLError(GL_INVALID_ENUM, f"pixel type {type_:#x} is not supported")
        return fmt, type_

    @staticmethod
    def _check_level(level) -> int:
        level = int(level)
        if not 0 <= level <= MAX_LEVEL:
            raise GLError(GL_INVALID_VALUE, f"level {level} outside [0, {MAX_LEVEL}]")
        return level

    def tex_image(
        self, target, level, internal_format, width, height, border, fmt, type_, data, unpack: dict,
        dims: int = 2,
    ) -> None:
        """glTexImage1D (dims=1, height 1) and glTexImage2D."""
        want = GL_TEXTURE_1D if dims == 1 else GL_TEXTURE_2D
        if _enum(target) != want:
            raise GLError(GL_INVALID_ENUM, f"glTexImage{dims}D: target must be {'GL_TEXTURE_1D' if dims == 1 else 'GL_TEXTURE_2D'}")
        # checked in Mesa's order (GL does not rank errors): level, border, sizes, format and type,
        # internal format, then the size limit of the level
        level = self._check_level(level)
        if int(border) not in (0, 1):
            raise GLError(GL_INVALID_VALUE, f"border {border} is not 0 or 1")
        if int(border) == 1:
            raise GLError(GL_INVALID_VALUE, "texture borders are not supported by glfixed (use border 0)")
        width, height = int(width), int(height)
        if width < 0 or height < 0:
            raise GLError(GL_INVALID_VALUE, f"negative size {width}x{height}")
        fmt, type_ = self._check_format_type(fmt, type_)
        ifmt = _enum(internal_format)
        if ifmt not in defaults.INTERNAL_FORMATS:
            raise GLError(GL_INVALID_VALUE, f"internal format {internal_format!r} is not supported")
        largest = defaults.MAX_TEXTURE_SIZE >> level
        if width > largest or height > largest:
            raise GLError(GL_INVALID_VALUE, f"size {width}x{height} exceeds {largest}, the largest at level {level}")
        base = defaults.INTERNAL_FORMATS[ifmt]
        check_allocation(width * height * BASE_CHANNELS[base] * 4, f"a {width}x{height} texture image")
        if data is None:
            image = np.zeros((height, width, BASE_CHANNELS[base]), dtype=np.float32)
        else:
            image = to_base_format(unpack_pixels(data, width, height, fmt, type_, unpack), fmt, base)
        obj = self.bound(want)
        obj.levels[level] = Level(image, ifmt, base)
        if obj.params[GL_GENERATE_MIPMAP] and level == obj.params[GL_TEXTURE_BASE_LEVEL]:
            self._generate(obj)
        obj.touch()
        self._changed()

    def tex_sub_image(self, target, level, xoffset, yoffset, width, height, fmt, type_, data, unpack: dict,
                      dims: int = 2) -> None:
        """glTexSubImage1D / glTexSubImage2D."""
        want = GL_TEXTURE_1D if dims == 1 else GL_TEXTURE_2D
        if _enum(target) != want:
            raise GLError(GL_INVALID_ENUM, f"glTexSubImage{dims}D: wrong target")
        # Mesa's order: level, sizes, the level's image, format and type, then the offsets
        level = self._check_level(level)
        x, y, width, height = int(xoffset), int(yoffset), int(width), int(height)
        if width < 0 or height < 0:
            raise GLError(GL_INVALID_VALUE, f"negative size {width}x{height}")
        obj = self.bound(want)
        lvl = obj.levels.get(level)
        if lvl is None:
            raise GLError(GL_INVALID_OPERATION, f"level {level} has no image (call glTexImage first)")
        fmt, type_ = self._check_format_type(fmt, type_)
        if x < 0 or y < 0 or x + width > lvl.width or y + height > lvl.height:
            raise GLError(GL_INVALID_VALUE, "sub-image outside the texture image")
        part = to_base_format(unpack_pixels(data, width, height, fmt, type_, unpack), fmt, lvl.base_format)
        new = lvl.data.copy()  # stored arrays may be shared with snapshots: copy on write
        new[y : y + height, x : x + width] = part
        obj.levels[level] = Level(new, lvl.internal_format, lvl.base_format)
        if obj.params[GL_GENERATE_MIPMAP] and level == obj.params[GL_TEXTURE_BASE_LEVEL]:
            self._generate(obj)
        obj.touch()
        self._changed()

    def set_levels(self, target: int, images: Sequence[np.ndarray], internal_format: int) -> None:
        """Store ready-made float levels 0..n-1 (gluBuild*Mipmaps: one glTexImage per level)."""
        obj = self.bound(target)
        base = defaults.INTERNAL_FORMATS[internal_format]
        obj.levels.update({i: Level(img, internal_format, base) for i, img in enumerate(images)})
        obj.touch()
        self._changed()

    def _generate(self, obj: TextureObject) -> None:
        base_index = int(obj.params[GL_TEXTURE_BASE_LEVEL])
        base = obj.levels[base_index]
        img = base.data
        w, h = base.width, base.height
        i = base_index
        while (w > 1 or h > 1) and i < MAX_LEVEL:
            w, h, i = max(1, w // 2), max(1, h // 2), i + 1
            img = box_downsample(img, w, h)
            img = (np.floor(img * 255.0 + 0.5) / 255.0).astype(np.float32)
            obj.levels[i] = Level(img, base.internal_format, base.base_format)

    def generate_mipmap(self, target) -> None:
        """glGenerateMipmap: levels base+1 .. from the base level by a 2x2 box filter."""
        obj = self.bound(target)
        base = obj.levels.get(int(obj.params[GL_TEXTURE_BASE_LEVEL]))
        if base is None or base.width == 0 or base.height == 0:
            raise GLError(GL_INVALID_OPERATION, "glGenerateMipmap: the base level has no image")
        self._generate(obj)
        obj.touch()
        self._changed()

    def level_parameter(self, target, level, pname) -> int:
        """glGetTexLevelParameter."""
        obj = self.bound(target)
        level, pname = self._check_level(level), _enum(pname)
        lvl = obj.levels.get(level)
        if pname == GL_TEXTURE_WIDTH:
            return lvl.width if lvl else 0
        if pname == GL_TEXTURE_HEIGHT:
            return lvl.height if lvl else 0
        if pname == GL_TEXTURE_INTERNAL_FORMAT:
            return lvl.internal_format if lvl else 1
        if pname == GL_TEXTURE_BORDER:
            return 0
        raise GLError(GL_INVALID_ENUM, f"glGetTexLevelParameter: unknown parameter {pname:#x}")

    # -- parameters ----------------------------------------------------------
    def tex_parameter(self, target, pname, values, scalar: bool) -> None:
        """glTexParameter{i,f} (scalar) and {iv,fv}; integer colours are passed already normalised."""
        obj = self.bound(target)
        pname = _enum(pname)
        if pname not in defaults.TEXTURE_PARAMETER_DEFAULTS:
            raise GLError(GL_INVALID_ENUM, f"glTexParameter: unknown parameter {pname:#x}")
        if pname == GL_TEXTURE_BORDER_COLOR:
            value: object = clamped_color(values, scalar, "GL_TEXTURE_BORDER_COLOR")
        else:
            v = values if scalar else np.asarray(values, dtype=np.float64).reshape(-1)[0]
            if pname in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER):
                value = _enum(v)
                allowed = {
                    GL_TEXTURE_WRAP_S: defaults.WRAP_MODES, GL_TEXTURE_WRAP_T: defaults.WRAP_MODES,
                    GL_TEXTURE_MIN_FILTER: defaults.MIN_FILTERS, GL_TEXTURE_MAG_FILTER: defaults.MAG_FILTERS,
                }[pname]
                if value not in allowed:
                    raise GLError(GL_INVALID_ENUM, f"glTexParameter: {float(v)!r} is not valid for {pname:#x}")
            elif pname == GL_GENERATE_MIPMAP:
                value = bool(float(v))
            else:  # BASE_LEVEL, MAX_LEVEL
                if not math.isfinite(float(v)) or float(v) < 0:
                    raise GLError(GL_INVALID_VALUE, f"glTexParameter: level {v} is negative")
                value = int(round(float(v)))
        if obj.params[pname] == value:
            return
        obj.params[pname] = value
        obj.touch()
        self._changed()

    def get_tex_parameter(self, target, pname):
        obj = self.bound(target)
        pname = _enum(pname)
        if pname not in obj.params:
            raise GLError(GL_INVALID_ENUM, f"glGetTexParameter: unknown parameter {pname:#x}")
        return obj.params[pname]

    # -- environment ---------------------------------------------------------
    def tex_env(self, target, pname, values, scalar: bool) -> None:
        """glTexEnv{i,f} (scalar) and {iv,fv}."""
        if _enum(target) != GL_TEXTURE_ENV:
            raise GLError(GL_INVALID_ENUM, "glTexEnv: target must be GL_TEXTURE_ENV")
        pname = _enum(pname)
        if pname == GL_TEXTURE_ENV_MODE:
            v = values if scalar else np.asarray(values, dtype=np.float64).reshape(-1)[0]
            mode = _enum(v)
            if mode not in defaults.TEXTURE_ENV_MODES:
                raise GLError(GL_INVALID_ENUM, f"glTexEnv: {float(v)!r} is not a texture environment mode")
            value: object = mode
        elif pname == GL_TEXTURE_ENV_COLOR:
            value = clamped_color(values, scalar, "GL_TEXTURE_ENV_COLOR")
        else:
            raise GLError(GL_INVALID_ENUM, f"glTexEnv: unknown parameter {pname:#x}")
        if self.env[pname] == value:
            return
        self.env[pname] = value
        self._env_serial += 1
        self._changed()

    def restore_attributes(self, bindings: dict, env: dict, texgen: dict) -> None:
        """glPopAttrib(GL_TEXTURE_BIT): bindings (of names that still exist), env and texgen."""
        self.bindings = {t: (name if name == 0 or name in self.objects else 0) for t, name in bindings.items()}
        self.env, self.texgen = env, texgen
        self._env_serial += 1
        self._changed()

    def get_tex_env(self, target, pname):
        if _enum(target) != GL_TEXTURE_ENV:
            raise GLError(GL_INVALID_ENUM, "glGetTexEnv: target must be GL_TEXTURE_ENV")
        pname = _enum(pname)
        if pname not in self.env:
            raise GLError(GL_INVALID_ENUM, f"glGetTexEnv: unknown parameter {pname:#x}")
        return self.env[pname]

    # -- texgen --------------------------------------------------------------
    def tex_gen(self, coord, pname, values, modelview: np.ndarray, scalar: bool) -> None:
        """glTexGen{i,f,d} (scalar) and their v forms; EYE_PLANE is stored as p * M^-1."""
        coord, pname = _enum(coord), _enum(pname)
        if coord not in TEXGEN_COORDS:
            raise GLError(GL_INVALID_ENUM, f"glTexGen: coord {coord:#x} is not GL_S/T/R/Q")
        if pname == GL_TEXTURE_GEN_MODE:
            v = values if scalar else np.asarray(values, dtype=np.float64).reshape(-1)[0]
            mode = _enum(v)
            if mode not in defaults.TEXGEN_MODES:
                raise GLError(GL_INVALID_ENUM, f"glTexGen: {float(v)!r} is not a texgen mode")
            if mode == GL_SPHERE_MAP and coord in (GL_R, GL_Q):
                raise GLError(GL_INVALID_ENUM, "GL_SPHERE_MAP applies to GL_S and GL_T only")
            value: object = mode
        elif pname in (GL_OBJECT_PLANE, GL_EYE_PLANE):
            if scalar:
                raise GLError(GL_INVALID_ENUM, "planes need the vector form glTexGen*v")
            flat = np.asarray(values, dtype=np.float64).reshape(-1)
            if flat.size < 4:
                raise GLError(GL_INVALID_VALUE, "a plane needs 4 values")
            plane = flat[:4]
            if pname == GL_EYE_PLANE:
                try:
                    inverse = np.linalg.inv(np.asarray(modelview, dtype=np.float64))
                except np.linalg.LinAlgError:
                    inverse = np.eye(4)  # Mesa uses the identity for a singular modelview
                plane = plane @ inverse
            value = tuple(float(x) for x in plane)
        else:
            raise GLError(GL_INVALID_ENUM, f"glTexGen: unknown parameter {pname:#x}")
        self.texgen[coord][pname] = value
        self._changed()

    def get_tex_gen(self, coord, pname):
        coord, pname = _enum(coord), _enum(pname)
        if coord not in TEXGEN_COORDS:
            raise GLError(GL_INVALID_ENUM, f"glGetTexGen: coord {coord:#x} is not GL_S/T/R/Q")
        if pname not in self.texgen[coord]:
            raise GLError(GL_INVALID_ENUM, f"glGetTexGen: unknown parameter {pname:#x}")
        return self.texgen[coord][pname]

    def get(self, pname: int):
        """glGet* of the texture state it owns (GL_TEXTURE_BINDING_1D/2D)."""
        pname = _enum(pname)
        if pname == GL_TEXTURE_BINDING_1D:
            return self.bindings[GL_TEXTURE_1D]
        if pname == GL_TEXTURE_BINDING_2D:
            return self.bindings[GL_TEXTURE_2D]
        raise GLError(GL_INVALID_ENUM, f"glGet: unknown parameter {pname:#x}")

    # -- bump map extension -------------------------------------------------
    def bump_map_texture(self, name: int, scale: float = 1.0) -> None:
        """glBumpMapTextureGLFIXED: texture ``name`` (0: none) is the height map, heights scaled by ``scale``."""
        name, scale = int(name), float(scale)
        if not math.isfinite(scale):
            raise GLError(GL_INVALID_VALUE, f"bump scale {scale} is not finite")
        if name and name not in self.objects:
            raise GLError(GL_INVALID_VALUE, f"{name} is not a texture object (bind it once first)")
        if name and self.objects[name].target != GL_TEXTURE_2D:
            raise GLError(GL_INVALID_OPERATION, f"texture {name} is not a 2D texture")
        self.bump_name, self.bump_scale = name, scale
        self._changed()

    # -- snapshot ------------------------------------------------------------
    def _state(self, obj: TextureObject) -> TextureState | None:
        key = (obj.version, self._env_serial)
        if obj.cached is not None and obj.cached[0] == key:
            return obj.cached[1]
        levels = obj.complete_levels()
        state = None
        if levels is not None:
            p = obj.params
            state = TextureState(
                target=obj.target, name=obj.name, version=obj.version, base_format=levels[0].base_format,
                levels=tuple(TextureImage(lvl.data) for lvl in levels),
                wrap_s=p[GL_TEXTURE_WRAP_S], wrap_t=p[GL_TEXTURE_WRAP_T],
                min_filter=p[GL_TEXTURE_MIN_FILTER], mag_filter=p[GL_TEXTURE_MAG_FILTER],
                border_color=p[GL_TEXTURE_BORDER_COLOR],
                env_mode=self.env[GL_TEXTURE_ENV_MODE], env_color=self.env[GL_TEXTURE_ENV_COLOR],
            )
        obj.cached = (key, state)
        return state

    def render_fields(self, is_enabled: Callable[[int], bool]) -> dict:
        """``texture``, ``texgen``, ``bump_map``, ``bump_scale`` for a RenderState."""
        caps = (GL_TEXTURE_1D, GL_TEXTURE_2D, *TEXGEN_ENABLES.values(), GL_BUMP_MAP_GLFIXED)
        enables = tuple(bool(is_enabled(c)) for c in caps)
        key = (enables, self._serial)
        if self._fields_cache is not None and self._fields_cache[0] == key:
            return dict(self._fields_cache[1])
        tex1d, tex2d, gen, bump = enables[0], enables[1], enables[2:6], enables[6]
        texture = None
        if tex2d:
            texture = self._state(self.bound(GL_TEXTURE_2D))
        elif tex1d:
            texture = self._state(self.bound(GL_TEXTURE_1D))
        texgen: tuple[TexGenState, ...] = ()
        if any(gen):
            texgen = tuple(
                TexGenState(
                    enabled=on, mode=self.texgen[c][GL_TEXTURE_GEN_MODE],
                    object_plane=self.texgen[c][GL_OBJECT_PLANE], eye_plane=self.texgen[c][GL_EYE_PLANE],
                )
                for c, on in zip(TEXGEN_COORDS, gen)
            )
        bump_map = None
        if bump and self.bump_name:
            bump_map = self._state(self.objects[self.bump_name])
        fields = {"texture": texture, "texgen": texgen, "bump_map": bump_map, "bump_scale": self.bump_scale}
        self._fields_cache = (key, fields)
        return dict(fields)
