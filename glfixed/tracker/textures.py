"""Texture objects, the texture units (GL 1.3 multitexture) with their bindings, enables,
environments and texgen: validation and storage.

Every command validates first and raises :class:`GLError` before it changes
anything, so an erroneous command leaves the state as it was.  Commands act on the
*active* texture unit (glActiveTexture); the objects are shared by all units.

Decisions where GL leaves room (README, "Texturing"):

* Images are stored as float32 arrays in [0, 1] (:mod:`glfixed.tracker.texture_images`),
  quantised to 8 bits per channel (what Mesa stores for these internal formats).
* A client buffer shorter than the unpack rules require raises
  ``GL_INVALID_OPERATION`` (GL's rule for reads beyond a pixel buffer object).
* Texture borders are not supported: ``border = 1`` raises ``GL_INVALID_VALUE``.
* ``glGenTextures`` hands out the names after the largest name ever generated
  or bound, as Mesa does, so freed names are not reused; every change of an
  object draws a fresh ``version`` from one global counter, so ``(name, version)``
  never repeats, even for a name a program binds again after deleting it.
* A unit uses its highest-priority enabled target (cube map, 3D, 2D, 1D); when that
  texture is incomplete the unit applies no texture (GL 2.1 sections 3.8.10, 3.8.15).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import TexGenState, TextureImage, TextureState, TextureUnit
from glfixed.tracker import defaults
from glfixed.tracker.texture_env import TextureEnv
from glfixed.tracker.texture_images import (  # noqa: F401  (the names other modules import from here)
    BASE_CHANNELS, PIXEL_DTYPES, box_downsample, enum_value, to_base_format, unpack_pixels,
)
from glfixed.tracker.texture_objects import CUBE_FACES, MIPMAP_FILTERS, TARGETS, Level, TextureObject, max_level
from glfixed.tracker.values import clamped_color

MAX_LEVEL = defaults.MAX_TEXTURE_LEVELS - 1
UNITS = defaults.MAX_TEXTURE_UNITS
TEXGEN_COORDS = (GL_S, GL_T, GL_R, GL_Q)
TEXGEN_ENABLES = {GL_S: GL_TEXTURE_GEN_S, GL_T: GL_TEXTURE_GEN_T, GL_R: GL_TEXTURE_GEN_R, GL_Q: GL_TEXTURE_GEN_Q}
#: the targets a unit may enable, highest priority first (GL 2.1 section 3.8.15)
PRIORITY = (GL_TEXTURE_CUBE_MAP, GL_TEXTURE_3D, GL_TEXTURE_2D, GL_TEXTURE_1D)
#: the image targets of glTexImage2D / glTexSubImage2D / glCopyTex*Image2D
IMAGE_2D_TARGETS = (GL_TEXTURE_2D, *CUBE_FACES)
_BINDING_QUERIES = {GL_TEXTURE_BINDING_1D: GL_TEXTURE_1D, GL_TEXTURE_BINDING_2D: GL_TEXTURE_2D,
                    GL_TEXTURE_BINDING_3D: GL_TEXTURE_3D, GL_TEXTURE_BINDING_CUBE_MAP: GL_TEXTURE_CUBE_MAP}
_WRAP_PNAMES = (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R)
_FLOAT_PNAMES = (GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_LOD_BIAS)

#: glGetTexLevelParameter's component sizes, and which components each base format holds
_SIZE_CHANNELS = {GL_TEXTURE_RED_SIZE: 1, GL_TEXTURE_GREEN_SIZE: 2, GL_TEXTURE_BLUE_SIZE: 4,
                  GL_TEXTURE_ALPHA_SIZE: 8, GL_TEXTURE_LUMINANCE_SIZE: 16, GL_TEXTURE_INTENSITY_SIZE: 32}
_FORMAT_CHANNELS = {GL_RGB: 7, GL_RGBA: 15, GL_ALPHA: 8, GL_LUMINANCE: 16, GL_LUMINANCE_ALPHA: 24, GL_INTENSITY: 32}

_enum = enum_value


def unit_index(texture, what: str) -> int:
    """The unit GL_TEXTUREi names (GL_INVALID_ENUM outside GL_TEXTURE0 .. GL_TEXTURE7)."""
    i = _enum(texture) - GL_TEXTURE0
    if not 0 <= i < UNITS:
        raise GLError(GL_INVALID_ENUM, f"{what}: {int(texture):#x} is not GL_TEXTURE0 .. GL_TEXTURE{UNITS - 1}")
    return i


def check_allocation(nbytes: int, what: str) -> None:
    """GL_OUT_OF_MEMORY, before anything is allocated, for more than MAX_ALLOCATION_BYTES."""
    if nbytes > defaults.MAX_ALLOCATION_BYTES:
        raise GLError(GL_OUT_OF_MEMORY, f"{what} needs {nbytes} bytes; glfixed allocates at most "
                                        f"{defaults.MAX_ALLOCATION_BYTES} for one command")


class UnitState:
    """The server state of one texture unit (GL 2.1 tables 6.20-6.22, per unit)."""

    def __init__(self) -> None:
        self.bindings = {t: 0 for t in TARGETS}
        self.enables = dict(defaults.TEXTURE_UNIT_CAPABILITIES)
        self.env = TextureEnv()
        self.texgen = {c: dict(defaults.texgen_defaults(c)) for c in TEXGEN_COORDS}
        #: snapshots of the textures bound here, by (name, version); dropped when the env changes
        self.cached: dict[tuple[int, int], TextureState | None] = {}

    def copy(self) -> UnitState:
        out = UnitState()
        out.bindings, out.enables, out.env = dict(self.bindings), dict(self.enables), self.env.copy()
        out.texgen = {c: dict(g) for c, g in self.texgen.items()}
        return out

    def target(self) -> int | None:
        """The highest-priority enabled target."""
        return next((t for t in PRIORITY if self.enables[t]), None)

    def texgen_states(self) -> tuple[TexGenState, ...]:
        """S, T, R, Q; empty when none is enabled."""
        gen = [self.enables[TEXGEN_ENABLES[c]] for c in TEXGEN_COORDS]
        if not any(gen):
            return ()
        return tuple(
            TexGenState(enabled=on, mode=self.texgen[c][GL_TEXTURE_GEN_MODE],
                        object_plane=self.texgen[c][GL_OBJECT_PLANE], eye_plane=self.texgen[c][GL_EYE_PLANE])
            for c, on in zip(TEXGEN_COORDS, gen)
        )


class TextureTracker:
    """Every texture object and the state of the eight texture units."""

    def __init__(self, on_change: Callable[[], None]) -> None:
        self._on_change = on_change
        self.defaults = {t: TextureObject(0, t) for t in TARGETS}
        self.objects: dict[int, TextureObject] = {}
        self.reserved: set[int] = set()  # generated, not yet bound
        self._next = 1  # the name after the largest ever generated or bound
        self._peak = 0  # most objects alive since the dict was last compacted
        self.units = [UnitState() for _ in range(UNITS)]
        self.active = 0  # glActiveTexture's unit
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

    @property
    def unit(self) -> UnitState:
        """The active unit."""
        return self.units[self.active]

    def set_active(self, texture) -> int:
        """glActiveTexture: the unit later commands act on; returns its index."""
        self.active = unit_index(texture, "glActiveTexture")
        return self.active

    # -- enables ---------------------------------------------------------------
    def enable(self, cap: int, on: bool) -> None:
        unit = self.unit
        if unit.enables[cap] != bool(on):
            unit.enables[cap] = bool(on)
            self._changed()

    def is_enabled(self, cap: int) -> bool:
        return self.unit.enables[cap]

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
                for unit in self.units:  # a deleted texture is unbound from every unit
                    for t in TARGETS:
                        if unit.bindings[t] == name:
                            unit.bindings[t] = 0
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
            raise GLError(GL_INVALID_ENUM, f"glBindTexture: target {target:#x} is not a texture target")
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
            obj.set_target(target)
        self.unit.bindings[target] = name
        self._changed()

    def bound(self, target: int) -> TextureObject:
        """The object bound to ``target`` (a texture target or a cube face) on the active unit."""
        target = _enum(target)
        if target in CUBE_FACES:
            target = GL_TEXTURE_CUBE_MAP
        if target not in TARGETS:
            raise GLError(GL_INVALID_ENUM, f"texture target {target:#x} is not a texture target")
        name = self.unit.bindings[target]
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
    def _check_level(level, target: int = GL_TEXTURE_2D) -> int:
        level, top = int(level), max_level(target)
        if not 0 <= level <= top:
            raise GLError(GL_INVALID_VALUE, f"level {level} outside [0, {top}]")
        return level

    @staticmethod
    def _image_target(target, dims: int, command: str) -> int:
        target = _enum(target)
        allowed = {1: (GL_TEXTURE_1D,), 2: IMAGE_2D_TARGETS, 3: (GL_TEXTURE_3D,)}[dims]
        if target not in allowed:
            raise GLError(GL_INVALID_ENUM, f"{command}: target {target:#x} is not allowed")
        return target

    def tex_image(
        self, target, level, internal_format, width, height, border, fmt, type_, data, unpack: dict,
        dims: int = 2, depth: int = 1,
    ) -> None:
        """glTexImage1D (dims=1, height 1), glTexImage2D (2D or a cube face) and glTexImage3D."""
        target = self._image_target(target, dims, f"glTexImage{dims}D")
        # checked in Mesa's order (GL does not rank errors): level, border, sizes, format and type,
        # internal format, then the size limit of the level
        level = self._check_level(level, target)
        if int(border) not in (0, 1):
            raise GLError(GL_INVALID_VALUE, f"border {border} is not 0 or 1")
        if int(border) == 1:
            raise GLError(GL_INVALID_VALUE, "texture borders are not supported by glfixed (use border 0)")
        width, height, depth = int(width), int(height), int(depth)
        if width < 0 or height < 0 or depth < 0:
            raise GLError(GL_INVALID_VALUE, f"negative size {width}x{height}x{depth}")
        fmt, type_ = self._check_format_type(fmt, type_)
        ifmt = _enum(internal_format)
        if ifmt not in defaults.INTERNAL_FORMATS:
            raise GLError(GL_INVALID_VALUE, f"internal format {internal_format!r} is not supported")
        limit = {GL_TEXTURE_3D: defaults.MAX_3D_TEXTURE_SIZE}.get(
            target, defaults.MAX_CUBE_MAP_TEXTURE_SIZE if target in CUBE_FACES else defaults.MAX_TEXTURE_SIZE)
        largest = limit >> level
        if not all(n <= largest for n in (width, height, depth)):
            raise GLError(GL_INVALID_VALUE, f"size {width}x{height}x{depth} exceeds {largest}, "
                                            f"the largest at level {level}")
        if target in CUBE_FACES and width != height:
            raise GLError(GL_INVALID_VALUE, f"a cube map face must be square, not {width}x{height}")
        base = defaults.INTERNAL_FORMATS[ifmt]
        check_allocation(width * height * depth * BASE_CHANNELS[base] * 4, f"a {width}x{height}x{depth} texture image")
        shape = (height, width) if dims < 3 else (depth, height, width)
        if data is None:
            image = np.zeros((*shape, BASE_CHANNELS[base]), dtype=np.float32)
        else:
            pixels = unpack_pixels(data, width, height, fmt, type_, unpack, depth if dims == 3 else None)
            image = to_base_format(pixels, fmt, base)
        obj = self.bound(target)
        images = obj.image(target)
        images[level] = Level(image, ifmt, base)
        if obj.params[GL_GENERATE_MIPMAP] and level == obj.params[GL_TEXTURE_BASE_LEVEL]:
            obj.generate(images)
        obj.touch()
        self._changed()

    def tex_sub_image(self, target, level, xoffset, yoffset, width, height, fmt, type_, data, unpack: dict,
                      dims: int = 2, zoffset: int = 0, depth: int = 1) -> None:
        """glTexSubImage1D / 2D / 3D."""
        target = self._image_target(target, dims, f"glTexSubImage{dims}D")
        # Mesa's order: level, sizes, the level's image, format and type, then the offsets
        level = self._check_level(level, target)
        x, y, z = int(xoffset), int(yoffset), int(zoffset)
        width, height, depth = int(width), int(height), int(depth)
        if width < 0 or height < 0 or depth < 0:
            raise GLError(GL_INVALID_VALUE, f"negative size {width}x{height}x{depth}")
        obj = self.bound(target)
        images = obj.image(target)
        lvl = images.get(level)
        if lvl is None:
            raise GLError(GL_INVALID_OPERATION, f"level {level} has no image (call glTexImage first)")
        fmt, type_ = self._check_format_type(fmt, type_)
        if (x < 0 or y < 0 or z < 0 or x + width > lvl.width or y + height > lvl.height
                or z + depth > lvl.depth):
            raise GLError(GL_INVALID_VALUE, "sub-image outside the texture image")
        pixels = unpack_pixels(data, width, height, fmt, type_, unpack, depth if dims == 3 else None)
        part = to_base_format(pixels, fmt, lvl.base_format)
        new = lvl.data.copy()  # stored arrays may be shared with snapshots: copy on write
        if dims == 3:
            new[z : z + depth, y : y + height, x : x + width] = part
        else:
            new[y : y + height, x : x + width] = part
        images[level] = Level(new, lvl.internal_format, lvl.base_format)
        if obj.params[GL_GENERATE_MIPMAP] and level == obj.params[GL_TEXTURE_BASE_LEVEL]:
            obj.generate(images)
        obj.touch()
        self._changed()

    def set_levels(self, target: int, images: Sequence[np.ndarray], internal_format: int, first: int = 0) -> None:
        """Store ready-made float levels first..first+n-1 (gluBuild*Mipmaps: one glTexImage per level)."""
        obj = self.bound(target)
        base = defaults.INTERNAL_FORMATS[internal_format]
        obj.image(_enum(target)).update({first + i: Level(img, internal_format, base) for i, img in enumerate(images)})
        obj.touch()
        self._changed()

    def generate_mipmap(self, target) -> None:
        """glGenerateMipmap: levels base+1 .. from the base level by a box filter (every face of a cube map)."""
        if _enum(target) not in TARGETS:
            raise GLError(GL_INVALID_ENUM, f"glGenerateMipmap: target {int(target):#x}")
        obj = self.bound(target)
        base = int(obj.params[GL_TEXTURE_BASE_LEVEL])
        if any(face.get(base) is None or min(face[base].size) == 0 for face in obj.faces):
            raise GLError(GL_INVALID_OPERATION, "glGenerateMipmap: the base level has no image")
        if obj.target == GL_TEXTURE_CUBE_MAP and obj.complete_base() is None:
            raise GLError(GL_INVALID_OPERATION, "glGenerateMipmap: the cube map's faces differ")
        for face in obj.faces:
            obj.generate(face)
        obj.touch()
        self._changed()

    def level_parameter(self, target, level, pname) -> int:
        """glGetTexLevelParameter (a cube map's levels are asked by face)."""
        target = _enum(target)
        if target == GL_TEXTURE_CUBE_MAP or target not in (GL_TEXTURE_1D, GL_TEXTURE_3D, *IMAGE_2D_TARGETS):
            raise GLError(GL_INVALID_ENUM, f"glGetTexLevelParameter: target {target:#x}")
        obj = self.bound(target)
        level, pname = self._check_level(level, target), _enum(pname)
        lvl = obj.image(target).get(level)
        if pname == GL_TEXTURE_WIDTH:
            return lvl.width if lvl else 0
        if pname == GL_TEXTURE_HEIGHT:
            return lvl.height if lvl else 0
        if pname == GL_TEXTURE_DEPTH:
            return lvl.depth if lvl else 0
        if pname == GL_TEXTURE_INTERNAL_FORMAT:
            return lvl.internal_format if lvl else 1
        if pname == GL_TEXTURE_BORDER:
            return 0
        if pname in _SIZE_CHANNELS:
            # 8 bits for each component the base format has (what Mesa stores), else 0
            return 8 if lvl is not None and _SIZE_CHANNELS[pname] & _FORMAT_CHANNELS[lvl.base_format] else 0
        if pname == GL_TEXTURE_COMPRESSED:
            return 0
        raise GLError(GL_INVALID_ENUM, f"glGetTexLevelParameter: unknown parameter {pname:#x}")

    # -- parameters ----------------------------------------------------------
    def tex_parameter(self, target, pname, values, scalar: bool) -> None:
        """glTexParameter{i,f} (scalar) and {iv,fv}; integer colours are passed already normalised."""
        if _enum(target) not in TARGETS:
            raise GLError(GL_INVALID_ENUM, f"glTexParameter: target {int(target):#x}")
        obj = self.bound(target)
        pname = _enum(pname)
        if pname not in defaults.TEXTURE_PARAMETER_DEFAULTS:
            raise GLError(GL_INVALID_ENUM, f"glTexParameter: unknown parameter {pname:#x}")
        if pname == GL_TEXTURE_BORDER_COLOR:
            value: object = clamped_color(values, scalar, "GL_TEXTURE_BORDER_COLOR")
        else:
            v = values if scalar else np.asarray(values, dtype=np.float64).reshape(-1)[0]
            if pname in (*_WRAP_PNAMES, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER):
                value = _enum(v)
                allowed = {GL_TEXTURE_MIN_FILTER: defaults.MIN_FILTERS,
                           GL_TEXTURE_MAG_FILTER: defaults.MAG_FILTERS}.get(pname, defaults.WRAP_MODES)
                if value not in allowed:
                    raise GLError(GL_INVALID_ENUM, f"glTexParameter: {float(v)!r} is not valid for {pname:#x}")
            elif pname == GL_GENERATE_MIPMAP:
                value = bool(float(v))
            elif pname == GL_TEXTURE_PRIORITY:
                # a residency hint (clamped to [0, 1]); it does not change the texture's contents
                obj.params[pname] = min(max(float(v), 0.0), 1.0)
                return
            elif pname in _FLOAT_PNAMES:
                value = float(v)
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
        if _enum(target) not in TARGETS:
            raise GLError(GL_INVALID_ENUM, f"glGetTexParameter: target {int(target):#x}")
        obj = self.bound(target)
        pname = _enum(pname)
        if pname == GL_TEXTURE_RESIDENT:
            return True  # every texture is resident: glfixed keeps them all in memory
        if pname not in obj.params:
            raise GLError(GL_INVALID_ENUM, f"glGetTexParameter: unknown parameter {pname:#x}")
        return obj.params[pname]

    def prioritize(self, names: Sequence[int], priorities: Sequence[float]) -> None:
        """glPrioritizeTextures: the priorities (clamped to [0, 1]) of existing textures; 0 and
        unknown names are ignored."""
        for name, priority in zip(names, priorities):
            obj = self.objects.get(int(name))
            if obj is not None:
                obj.params[GL_TEXTURE_PRIORITY] = min(max(float(priority), 0.0), 1.0)

    # -- environment ---------------------------------------------------------
    def tex_env(self, target, pname, values, scalar: bool) -> None:
        """glTexEnv{i,f} (scalar) and {iv,fv} of the active unit."""
        unit = self.unit
        if unit.env.set(target, pname, values, scalar):
            unit.cached.clear()
            self._changed()

    def get_tex_env(self, target, pname):
        return self.unit.env.get(target, pname)

    def save_units(self) -> tuple:
        """What glPushAttrib(GL_TEXTURE_BIT) saves of the units: each one's state, the active unit."""
        return [u.copy() for u in self.units], self.active

    def restore_units(self, saved: tuple) -> None:
        """glPopAttrib(GL_TEXTURE_BIT): the units (bindings of names that still exist)."""
        units, self.active = saved
        self.units = [u.copy() for u in units]
        for unit in self.units:
            unit.bindings = {t: (n if n == 0 or n in self.objects else 0) for t, n in unit.bindings.items()}
        self._changed()

    def save_enables(self) -> list[dict[int, bool]]:
        """Every unit's enables (GL_ENABLE_BIT)."""
        return [dict(u.enables) for u in self.units]

    def restore_enables(self, saved: list[dict[int, bool]]) -> None:
        for unit, enables in zip(self.units, saved):
            unit.enables = dict(enables)
        self._changed()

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
            if coord not in defaults.TEXGEN_COORD_LIMITS.get(mode, TEXGEN_COORDS):
                raise GLError(GL_INVALID_ENUM, f"texgen mode {mode:#x} does not apply to coordinate {coord:#x}")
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
        self.unit.texgen[coord][pname] = value
        self._changed()

    def get_tex_gen(self, coord, pname):
        coord, pname = _enum(coord), _enum(pname)
        if coord not in TEXGEN_COORDS:
            raise GLError(GL_INVALID_ENUM, f"glGetTexGen: coord {coord:#x} is not GL_S/T/R/Q")
        if pname not in self.unit.texgen[coord]:
            raise GLError(GL_INVALID_ENUM, f"glGetTexGen: unknown parameter {pname:#x}")
        return self.unit.texgen[coord][pname]

    def knows(self, pname: int) -> bool:
        """Whether :meth:`get` answers ``pname``."""
        return pname in _BINDING_QUERIES or pname in defaults.TEXTURE_UNIT_CAPABILITIES or pname == GL_ACTIVE_TEXTURE

    def get(self, pname: int):
        """glGet* of the texture state it owns: the active unit's bindings and enables, GL_ACTIVE_TEXTURE."""
        pname = _enum(pname)
        if pname in _BINDING_QUERIES:
            return self.unit.bindings[_BINDING_QUERIES[pname]]
        if pname in defaults.TEXTURE_UNIT_CAPABILITIES:
            return self.unit.enables[pname]
        if pname == GL_ACTIVE_TEXTURE:
            return GL_TEXTURE0 + self.active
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
    def _state(self, obj: TextureObject, unit: UnitState | None = None) -> TextureState | None:
        """The snapshot of ``obj`` with ``unit``'s environment (None: the default one)."""
        cache = unit.cached if unit is not None else {}
        key = (obj.name, obj.version)
        if key in cache:
            return cache[key]
        levels = obj.complete_levels()
        state = None
        if levels is not None:
            p = obj.params
            env = unit.env if unit is not None else TextureEnv()
            bias = min(max(float(p[GL_TEXTURE_LOD_BIAS]) + env.lod_bias, -defaults.MAX_TEXTURE_LOD_BIAS),
                       defaults.MAX_TEXTURE_LOD_BIAS)
            state = TextureState(
                target=obj.target, name=obj.name, version=obj.version, base_format=obj.base_format(),
                levels=tuple(TextureImage(data) for data in levels),
                wrap_s=p[GL_TEXTURE_WRAP_S], wrap_t=p[GL_TEXTURE_WRAP_T],
                min_filter=p[GL_TEXTURE_MIN_FILTER], mag_filter=p[GL_TEXTURE_MAG_FILTER],
                border_color=p[GL_TEXTURE_BORDER_COLOR], env_mode=env.mode, env_color=env.color,
                wrap_r=p[GL_TEXTURE_WRAP_R], min_lod=float(p[GL_TEXTURE_MIN_LOD]),
                max_lod=float(p[GL_TEXTURE_MAX_LOD]), lod_bias=bias, combine=env.combine(),
            )
        if len(cache) > 16:
            cache.clear()
        cache[key] = state
        return state

    def _unit_snapshot(self, unit: UnitState) -> TextureUnit:
        target = unit.target()
        texture = None
        if target is not None:
            name = unit.bindings[target]
            texture = self._state(self.objects[name] if name else self.defaults[target], unit)
        return TextureUnit(texture, unit.texgen_states())

    def render_fields(self, is_enabled: Callable[[int], bool]) -> dict:
        """``texture``, ``texgen``, ``texture_units``, ``bump_map``, ``bump_scale`` for a RenderState."""
        bump = bool(is_enabled(GL_BUMP_MAP_GLFIXED))
        key = (bump, self._serial)
        if self._fields_cache is not None and self._fields_cache[0] == key:
            return dict(self._fields_cache[1])
        units = [self._unit_snapshot(u) for u in self.units]
        last = max((i for i, u in enumerate(units) if u.texture is not None), default=0)
        others = tuple(u if u.texture is not None else TextureUnit() for u in units[1 : last + 1])
        bump_map = None
        if bump and self.bump_name:
            bump_map = self._state(self.objects[self.bump_name])
        fields = {"texture": units[0].texture, "texgen": units[0].texgen, "texture_units": others,
                  "bump_map": bump_map, "bump_scale": self.bump_scale}
        self._fields_cache = (key, fields)
        return dict(fields)
