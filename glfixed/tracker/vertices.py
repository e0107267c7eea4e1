"""Vertex input: current attributes, glBegin/glEnd recording and client arrays."""

from __future__ import annotations

import ctypes
import itertools
import struct
from dataclasses import dataclass

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.tracker import defaults
from glfixed.tracker.assembly import MODES

_ARRAY_TYPES = {
    GL_BYTE: np.int8, GL_UNSIGNED_BYTE: np.uint8, GL_SHORT: np.int16, GL_UNSIGNED_SHORT: np.uint16,
    GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32, GL_FLOAT: np.float32, GL_DOUBLE: np.float64,
}
_INDEX_TYPES = (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT)
#: which sizes and types each client array accepts (GL 2.1 table 2.4)
_ARRAY_RULES = {
    GL_VERTEX_ARRAY: ((2, 3, 4), (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE)),
    GL_NORMAL_ARRAY: ((3,), (GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE)),
    GL_COLOR_ARRAY: ((3, 4), tuple(_ARRAY_TYPES)),
    GL_TEXTURE_COORD_ARRAY: ((1, 2, 3, 4), (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE)),
    GL_EDGE_FLAG_ARRAY: ((1,), (GL_UNSIGNED_BYTE,)),  # GLboolean
    # GL 1.4
    GL_SECONDARY_COLOR_ARRAY: ((3,), tuple(_ARRAY_TYPES)),
    GL_FOG_COORD_ARRAY: ((1,), (GL_FLOAT, GL_DOUBLE)),
}
#: the value GL fills in for components an array or command does not give
_PAD = {GL_VERTEX_ARRAY: (0.0, 0.0, 0.0, 1.0), GL_TEXTURE_COORD_ARRAY: (0.0, 0.0, 0.0, 1.0), GL_COLOR_ARRAY: (0.0, 0.0, 0.0, 1.0),
        GL_SECONDARY_COLOR_ARRAY: (0.0, 0.0, 0.0, 1.0)}


def texcoord_array(unit: int) -> int | tuple[int, int]:
    """The key of ``unit``'s texture coordinate array in :attr:`Vertices.arrays` (unit 0: the enum)."""
    return GL_TEXTURE_COORD_ARRAY if unit == 0 else (GL_TEXTURE_COORD_ARRAY, unit)


@dataclass
class VertexExtras:
    """Per-vertex GL 1.3-1.4 attributes: texture coordinates of units 1.. (n, units - 1, 4),
    secondary colours (n, 4) and fog coordinates (n,), float32."""

    texcoords: np.ndarray
    secondary_color: np.ndarray
    fog_coord: np.ndarray

    @staticmethod
    def of_rows(rows: list[tuple]) -> VertexExtras:
        n = len(rows)
        units = defaults.MAX_TEXTURE_UNITS - 1
        return VertexExtras(
            np.array([r[0] for r in rows], dtype=np.float32).reshape(n, units, 4),
            np.array([r[1] for r in rows], dtype=np.float32).reshape(n, 4),
            np.array([r[2] for r in rows], dtype=np.float32).reshape(n),
        )


def normalized_integers(values: np.ndarray, dtype) -> np.ndarray:
    """GL's conversion of integer colour/normal components to [-1, 1] or [0, 1] (table 2.9)."""
    info = np.iinfo(dtype)
    v = values.astype(np.float64)
    if info.min == 0:
        return v / info.max
    return (2.0 * v + 1.0) / (info.max - info.min)


@dataclass
class ClientArray:
    """A client-side vertex array as glXPointer described it."""

    size: int
    type: int
    stride: int
    data: np.ndarray  # raw bytes (uint8) of the user's buffer
    #: what the program passed (glGetPointerv returns it)
    source: object = None

    def read(self, indices: np.ndarray, pad: tuple[float, ...] | None, normalize: bool) -> np.ndarray:
        dtype = np.dtype(_ARRAY_TYPES[self.type])
        stride = self.stride or dtype.itemsize * self.size
        needed = int(indices.max()) * stride + dtype.itemsize * self.size if len(indices) else 0
        if needed > self.data.size:
            raise GLError(GL_INVALID_OPERATION, "glDraw*: a client array is shorter than the vertices drawn")
        starts = indices.astype(np.int64) * stride
        byte_index = starts[:, None] + np.arange(dtype.itemsize * self.size)[None, :]
        values = self.data[byte_index].copy().view(dtype).reshape(len(indices), self.size)
        values = normalized_integers(values, dtype) if normalize and dtype.kind in "iu" else values.astype(np.float64)
        if pad is not None and self.size < len(pad):
            full = np.tile(np.array(pad), (len(indices), 1))
            full[:, : self.size] = values
            values = full
        return values.astype(np.float32)


def _floats(values: list[float], width: int) -> np.ndarray:
    """(n, width) float32 of a flat list of Python numbers.  Packed as doubles first:
    about twice as fast as numpy's conversion of a list, and the same float32 values
    (each double rounds to nearest, as numpy's own conversion rounds it)."""
    doubles = np.frombuffer(struct.pack(f"{len(values)}d", *values), dtype=np.float64)
    return doubles.astype(np.float32).reshape(-1, width)


def _current_or_rows(rows: list[tuple[float, ...]] | None, current: tuple[float, ...], count: int,
                     everything: bool) -> np.ndarray:
    """(count, 4) float32 of the first ``count`` pending vertices' values: their rows, or
    (``rows`` None) the current value, which every pending vertex has."""
    if rows is None:
        return np.tile(np.array(current, dtype=np.float32), (count, 1))
    return _rows(rows if everything else rows[:count], 4)


def _rows(values: list[tuple[float, ...]], width: int) -> np.ndarray:
    """(n, width) float32 of per-vertex tuples: one tile when every vertex has the same one."""
    n = len(values)
    if n and values.count(values[0]) == n:
        return np.tile(np.array(values[0], dtype=np.float32), (n, 1))
    return np.fromiter(itertools.chain.from_iterable(values), dtype=np.float32, count=n * width).reshape(n, width)


def _as_bytes(pointer, dtype=None) -> np.ndarray:
    if isinstance(pointer, np.ndarray):
        return np.ascontiguousarray(pointer).reshape(-1).view(np.uint8)
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(pointer), dtype=np.uint8)
    if isinstance(pointer, ctypes.Array):
        return np.frombuffer(bytes(memoryview(pointer).cast("B")), dtype=np.uint8)
    if dtype is not None and isinstance(pointer, (list, tuple)):
        # a nested sequence, converted to the array's type as PyOpenGL does
        return np.ascontiguousarray(pointer, dtype=dtype).reshape(-1).view(np.uint8)
    raise TypeError("client arrays take numpy arrays, ctypes arrays, sequences or bytes (buffer objects are not supported)")


class Vertices:
    """Current attributes, the open glBegin primitive and the client arrays."""

    def __init__(self) -> None:
        self._color = defaults.CURRENT_DEFAULTS[GL_CURRENT_COLOR]
        self.normal = defaults.CURRENT_DEFAULTS[GL_CURRENT_NORMAL]
        self._texcoord = defaults.CURRENT_DEFAULTS[GL_CURRENT_TEXTURE_COORDS]
        self.mode: int | None = None  # inside glBegin/glEnd when not None
        # Pending vertices of glBegin/glEnd primitives, kept across glEnd until the
        # tracker takes them (one conversion for a run of primitives): positions and
        # normals flat (x, y, z, w, x, ...), which numpy converts several times faster
        # than tuples.  Colours and texture coordinates are most often one for every
        # pending vertex: their lists are None until one changes while vertices are
        # pending (then they hold one tuple per vertex, the earlier ones the old value),
        # and None again once the pending vertices are taken.  glVertex3f
        # (glfixed/gl/vertices.py) appends to these lists itself, as :meth:`vertex` does.
        self._begin_count = 0  # pending vertices when the open primitive began
        self.pending_position: list[float] = []
        self.pending_normal: list[float] = []
        self.pending_color: list[tuple[float, float, float, float]] | None = None
        self.pending_texcoord: list[tuple[float, float, float, float]] | None = None
        self.arrays: dict[int | tuple[int, int], ClientArray] = {}
        self.enabled_arrays: set[int | tuple[int, int]] = set()
        #: glClientActiveTexture's unit: the texture coordinate array commands act on
        self.client_unit = 0
        # GL 1.3-1.4 current attributes: (texture coordinates of units 1.., secondary colour, fog coordinate)
        self.extra: tuple = (((0.0, 0.0, 0.0, 1.0),) * (defaults.MAX_TEXTURE_UNITS - 1),
                             defaults.CURRENT_DEFAULTS[GL_CURRENT_SECONDARY_COLOR],
                             defaults.CURRENT_DEFAULTS[GL_CURRENT_FOG_COORD])
        # per pending vertex, its copy of ``extra``: recorded from the first change of one
        # on (None: every pending vertex has the current ones)
        self.pending_extra: list[tuple] | None = None
        self.edge_flag = defaults.EDGE_FLAG_DEFAULT
        # glEdgeFlag inside glBegin/glEnd: (vertex index in the primitive from which it
        # holds, flag), so that glVertex stays free of it; end() turns them into last_edge_flags
        self._edge_changes: list[tuple[int, bool]] = []
        self._begin_edge_flag = self.edge_flag
        #: the edge flags of the primitive the last end() closed (None: all true)
        self.last_edge_flags: np.ndarray | None = None

    @property
    def inside_begin_end(self) -> bool:
        return self.mode is not None

    # -- current colour and texture coordinates ----------------------------------------
    @property
    def color(self) -> tuple[float, float, float, float]:
        return self._color

    @color.setter
    def color(self, value: tuple[float, float, float, float]) -> None:
        if self.pending_color is None and self.pending_position and value != self._color:
            self.pending_color = [self._color] * (len(self.pending_position) >> 2)
        self._color = value

    @property
    def texcoord(self) -> tuple[float, float, float, float]:
        return self._texcoord

    @texcoord.setter
    def texcoord(self, value: tuple[float, float, float, float]) -> None:
        if self.pending_texcoord is None and self.pending_position and value != self._texcoord:
            self.pending_texcoord = [self._texcoord] * (len(self.pending_position) >> 2)
        self._texcoord = value

    # -- GL 1.3-1.4 current attributes ------------------------------------------------
    def _set_extra(self, extra: tuple) -> None:
        if self.pending_extra is None:
            if extra == self.extra:
                return
            # from now on every vertex records them; the pending ones had the old values
            self.pending_extra = [self.extra] * self.pending
        self.extra = extra

    @property
    def has_extras(self) -> bool:
        """Pending vertices carry GL 1.3-1.4 attributes of their own."""
        return self.pending_extra is not None

    def unit_texcoord(self, unit: int) -> tuple[float, float, float, float]:
        """The current texture coordinates of ``unit``."""
        return self.texcoord if unit == 0 else self.extra[0][unit - 1]

    def set_unit_texcoord(self, unit: int, value: tuple[float, float, float, float]) -> None:
        """glMultiTexCoord (unit 0 is glTexCoord's)."""
        if unit == 0:
            self.texcoord = value
            return
        texcoords = list(self.extra[0])
        texcoords[unit - 1] = value
        self._set_extra((tuple(texcoords), self.extra[1], self.extra[2]))

    @property
    def secondary_color(self) -> tuple[float, float, float, float]:
        return self.extra[1]

    @secondary_color.setter
    def secondary_color(self, value: tuple[float, float, float, float]) -> None:
        self._set_extra((self.extra[0], value, self.extra[2]))

    @property
    def fog_coord(self) -> float:
        return self.extra[2]

    @fog_coord.setter
    def fog_coord(self, value: float) -> None:
        self._set_extra((self.extra[0], self.extra[1], value))

    # -- immediate mode ------------------------------------------------------------
    def begin(self, mode: int) -> None:
        if self.mode is not None:
            raise GLError(GL_INVALID_OPERATION, "glBegin inside glBegin/glEnd")
        if mode not in MODES:
            raise GLError(GL_INVALID_ENUM, f"glBegin: not a primitive mode: {int(mode):#x}")
        self.mode = mode
        self._begin_count = self.pending
        self._edge_changes = []
        self._begin_edge_flag = self.edge_flag

    def set_edge_flag(self, flag: bool) -> None:
        """glEdgeFlag: the flag of the vertices that follow."""
        self.edge_flag = bool(flag)
        if self.mode is not None:
            self._edge_changes.append((self.pending - self._begin_count, self.edge_flag))

    def vertex(self, x: float, y: float, z: float, w: float) -> None:
        # glVertex3f repeats this body inline: keep the two in step
        if self.mode is None:
            return  # GL: a vertex outside glBegin/glEnd has no effect
        self.pending_position.extend((x, y, z, w))
        self.pending_normal.extend(self.normal)
        if self.pending_color is not None:
            self.pending_color.append(self._color)
        if self.pending_texcoord is not None:
            self.pending_texcoord.append(self._texcoord)
        if self.pending_extra is not None:
            self.pending_extra.append(self.extra)

    def add_vertex(self, position, normal, color, texcoord) -> None:
        """A vertex with attributes of its own (an evaluated one): the current values stay."""
        if self.mode is None:
            return
        n = self.pending
        if self.pending_color is None:
            self.pending_color = [self._color] * n
        if self.pending_texcoord is None:
            self.pending_texcoord = [self._texcoord] * n
        self.pending_position.extend(position)
        self.pending_normal.extend(normal)
        self.pending_color.append(tuple(color))
        self.pending_texcoord.append(tuple(texcoord))
        if self.pending_extra is not None:
            self.pending_extra.append(self.extra)

    def end(self) -> tuple[int, int]:
        """Close the open primitive: (its mode, its vertex count), its edge flags in
        :attr:`last_edge_flags`.  Its vertices stay pending, after those of earlier
        primitives, until :meth:`take` or :meth:`discard`."""
        if self.mode is None:
            raise GLError(GL_INVALID_OPERATION, "glEnd without glBegin")
        mode, self.mode = self.mode, None
        count = self.pending - self._begin_count
        self.last_edge_flags = self._vertex_edge_flags(count)
        return mode, count

    def _vertex_edge_flags(self, count: int) -> np.ndarray | None:
        if not self._edge_changes and self._begin_edge_flag:
            return None
        flags = np.full(count, self._begin_edge_flag, bool)
        for start, flag in self._edge_changes:
            flags[start:] = flag
        self._edge_changes = []
        return flags

    @property
    def pending(self) -> int:
        """Vertices of closed (and the open) primitives not taken yet."""
        return len(self.pending_position) >> 2

    def take(self, count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, VertexExtras | None]:
        """The first ``count`` pending vertices as float32 arrays (position (n, 4), normal
        (n, 3), colour (n, 4), texcoord (n, 4)) and their GL 1.3-1.4 attributes (None:
        the current ones); they are no longer pending."""
        p, n, c, t = self.pending_position, self.pending_normal, self.pending_color, self.pending_texcoord
        everything = count == self.pending  # the usual case: no slices to copy
        arrays = (
            _floats(p if everything else p[: 4 * count], 4),
            _floats(n if everything else n[: 3 * count], 3),
            _current_or_rows(c, self._color, count, everything),
            _current_or_rows(t, self._texcoord, count, everything),
        )
        extras = None
        if self.pending_extra is not None:
            extras = VertexExtras.of_rows(self.pending_extra[:count])
            del self.pending_extra[:count]
        if everything:
            self.pending_position, self.pending_normal = [], []
            # what follows has the current values until they change
            self.pending_color = self.pending_texcoord = self.pending_extra = None
        else:
            del p[: 4 * count], n[: 3 * count]
            for rows in (c, t):
                if rows is not None:
                    del rows[:count]
        self._begin_count = max(self._begin_count - count, 0)
        return (*arrays, extras)

    def discard(self, count: int) -> None:
        """Forget the last ``count`` pending vertices (a primitive that draws nothing)."""
        if count:
            del self.pending_position[-4 * count:], self.pending_normal[-3 * count:]
            for rows in (self.pending_color, self.pending_texcoord, self.pending_extra):
                if rows is not None:
                    del rows[-count:]

    # -- client arrays ---------------------------------------------------------------
    def array_key(self, array: int) -> int | tuple[int, int]:
        """Where ``array``'s state lives: the texture coordinate array is the client active unit's."""
        return texcoord_array(self.client_unit) if array == GL_TEXTURE_COORD_ARRAY else array

    def set_pointer(self, array: int, size: int, type_: int, stride: int, pointer) -> None:
        sizes, types = _ARRAY_RULES[array]
        # Mesa's order (GL does not rank errors): the stride, the type, the size
        if stride < 0:
            raise GLError(GL_INVALID_VALUE, "negative stride")
        if type_ not in types:
            raise GLError(GL_INVALID_ENUM, f"array type {int(type_):#x} not allowed here")
        if size not in sizes:
            raise GLError(GL_INVALID_VALUE, f"array size {size} not allowed here")
        client = ClientArray(size, type_, stride, _as_bytes(pointer, _ARRAY_TYPES[type_]), pointer)
        self.arrays[self.array_key(array)] = client

    def enable_array(self, array: int, on: bool) -> None:
        if array not in _ARRAY_RULES:
            raise GLError(GL_INVALID_ENUM, f"not a client array: {int(array):#x}")
        (self.enabled_arrays.add if on else self.enabled_arrays.discard)(self.array_key(array))

    def array_enabled(self, array: int) -> bool:
        return self.array_key(array) in self.enabled_arrays

    def client_array(self, array: int) -> ClientArray | None:
        return self.arrays.get(self.array_key(array))

    def gather(self, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per-vertex attributes for ``indices`` from the enabled arrays (current values elsewhere)."""
        n = len(indices)

        def attribute(array: int, current, pad, normalize):
            if array in self.enabled_arrays and array in self.arrays:
                return self.arrays[array].read(indices, pad, normalize)
            return np.tile(np.array(current, dtype=np.float32), (n, 1))

        if GL_VERTEX_ARRAY not in self.enabled_arrays or GL_VERTEX_ARRAY not in self.arrays:
            raise GLError(GL_INVALID_OPERATION, "glDraw*: GL_VERTEX_ARRAY is not enabled (nothing to draw)")
        return (
            attribute(GL_VERTEX_ARRAY, None, _PAD[GL_VERTEX_ARRAY], False),
            attribute(GL_NORMAL_ARRAY, self.normal, None, True),
            attribute(GL_COLOR_ARRAY, self.color, _PAD[GL_COLOR_ARRAY], True),
            attribute(GL_TEXTURE_COORD_ARRAY, self.texcoord, _PAD[GL_TEXTURE_COORD_ARRAY], False),
        )

    def gather_edge_flags(self, indices: np.ndarray) -> np.ndarray | None:
        """The edge flags of ``indices``: from the edge flag array when it is enabled,
        else the current flag (None: all true)."""
        if GL_EDGE_FLAG_ARRAY in self.enabled_arrays and GL_EDGE_FLAG_ARRAY in self.arrays:
            return self.arrays[GL_EDGE_FLAG_ARRAY].read(indices, None, False)[:, 0] != 0.0
        return None if self.edge_flag else np.zeros(len(indices), bool)
    def gather_extra(self, indices: np.ndarray) -> VertexExtras:
        """The GL 1.3-1.4 attributes of ``indices``: the enabled arrays (texture coordinates of
        units 1.., secondary colour, fog coordinate), the current values elsewhere."""
        n = len(indices)
        units = defaults.MAX_TEXTURE_UNITS - 1
        extras = VertexExtras(np.tile(np.array(self.extra[0], np.float32), (n, 1, 1)).reshape(n, units, 4),
                              np.tile(np.array(self.extra[1], np.float32), (n, 1)),
                              np.full(n, self.extra[2], np.float32))
        for unit in range(1, defaults.MAX_TEXTURE_UNITS):
            key = texcoord_array(unit)
            if key in self.enabled_arrays and key in self.arrays:
                extras.texcoords[:, unit - 1] = self.arrays[key].read(indices, _PAD[GL_TEXTURE_COORD_ARRAY], False)
        for array, target, normalize in ((GL_SECONDARY_COLOR_ARRAY, extras.secondary_color, True),
                                         (GL_FOG_COORD_ARRAY, None, False)):
            if array in self.enabled_arrays and array in self.arrays:
                values = self.arrays[array].read(indices, _PAD.get(array), normalize)
                if target is None:
                    extras.fog_coord[:] = values[:, 0]
                else:
                    target[:, :3] = values[:, :3]  # the secondary colour's alpha is not part of the array
        return extras

    def extra_arrays_enabled(self) -> bool:
        """Whether an array of a GL 1.3-1.4 attribute is enabled."""
        return any(isinstance(k, tuple) or k in (GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY)
                   for k in self.enabled_arrays)

    @staticmethod
    def check_index_type(type_: int) -> None:
        if type_ not in _INDEX_TYPES:
            raise GLError(GL_INVALID_ENUM, f"glDrawElements: index type {int(type_):#x}")

    @staticmethod
    def index_array(indices, type_: int, count: int) -> np.ndarray:
        dtype = _ARRAY_TYPES[type_]
        if isinstance(indices, np.ndarray):
            flat = np.ascontiguousarray(indices).reshape(-1)
            values = flat.view(np.uint8).view(dtype) if flat.dtype != dtype and flat.dtype.kind == "u" and flat.dtype.itemsize == 1 else flat.astype(dtype)
        elif isinstance(indices, (bytes, bytearray, memoryview)):
            values = np.frombuffer(bytes(indices), dtype=dtype)
        else:
            values = np.asarray(indices, dtype=dtype).reshape(-1)
        if values.size < count:
            raise GLError(GL_INVALID_OPERATION, f"glDrawElements: {count} indices asked for, {values.size} given")
        return values[:count].astype(np.int64)
