"""Vertex input: current attributes, glBegin/glEnd recording and client arrays."""

from __future__ import annotations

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
}
#: the value GL fills in for components an array or command does not give
_PAD = {GL_VERTEX_ARRAY: (0.0, 0.0, 0.0, 1.0), GL_TEXTURE_COORD_ARRAY: (0.0, 0.0, 0.0, 1.0), GL_COLOR_ARRAY: (0.0, 0.0, 0.0, 1.0)}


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


def _as_bytes(pointer) -> np.ndarray:
    if isinstance(pointer, np.ndarray):
        return np.ascontiguousarray(pointer).reshape(-1).view(np.uint8)
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(pointer), dtype=np.uint8)
    raise TypeError("client arrays take numpy arrays or bytes (buffer objects are not supported)")


class Vertices:
    """Current attributes, the open glBegin primitive and the client arrays."""

    def __init__(self) -> None:
        self.color = defaults.CURRENT_DEFAULTS[GL_CURRENT_COLOR]
        self.normal = defaults.CURRENT_DEFAULTS[GL_CURRENT_NORMAL]
        self.texcoord = defaults.CURRENT_DEFAULTS[GL_CURRENT_TEXTURE_COORDS]
        self.mode: int | None = None  # inside glBegin/glEnd when not None
        self._position: list[tuple[float, float, float, float]] = []
        self._normal: list[tuple[float, float, float]] = []
        self._color: list[tuple[float, float, float, float]] = []
        self._texcoord: list[tuple[float, float, float, float]] = []
        self.arrays: dict[int, ClientArray] = {}
        self.enabled_arrays: set[int] = set()

    @property
    def inside_begin_end(self) -> bool:
        return self.mode is not None

    # -- immediate mode ------------------------------------------------------------
    def begin(self, mode: int) -> None:
        if self.mode is not None:
            raise GLError(GL_INVALID_OPERATION, "glBegin inside glBegin/glEnd")
        if mode not in MODES:
            raise GLError(GL_INVALID_ENUM, f"glBegin: not a primitive mode: {int(mode):#x}")
        self.mode = mode

    def vertex(self, x: float, y: float, z: float, w: float) -> None:
        if self.mode is None:
            return  # GL: a vertex outside glBegin/glEnd has no effect
        self._position.append((x, y, z, w))
        self._normal.append(self.normal)
        self._color.append(self.color)
        self._texcoord.append(self.texcoord)

    def end(self) -> tuple[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        if self.mode is None:
            raise GLError(GL_INVALID_OPERATION, "glEnd without glBegin")
        mode, self.mode = self.mode, None
        arrays = (
            np.array(self._position, dtype=np.float32).reshape(-1, 4),
            np.array(self._normal, dtype=np.float32).reshape(-1, 3),
            np.array(self._color, dtype=np.float32).reshape(-1, 4),
            np.array(self._texcoord, dtype=np.float32).reshape(-1, 4),
        )
        self._position, self._normal, self._color, self._texcoord = [], [], [], []
        return (mode, *arrays)

    # -- client arrays ---------------------------------------------------------------
    def set_pointer(self, array: int, size: int, type_: int, stride: int, pointer) -> None:
        sizes, types = _ARRAY_RULES[array]
        # Mesa's order (GL does not rank errors): the stride, the type, the size
        if stride < 0:
            raise GLError(GL_INVALID_VALUE, "negative stride")
        if type_ not in types:
            raise GLError(GL_INVALID_ENUM, f"array type {int(type_):#x} not allowed here")
        if size not in sizes:
            raise GLError(GL_INVALID_VALUE, f"array size {size} not allowed here")
        self.arrays[array] = ClientArray(size, type_, stride, _as_bytes(pointer))

    def enable_array(self, array: int, on: bool) -> None:
        if array not in _ARRAY_RULES:
            raise GLError(GL_INVALID_ENUM, f"not a client array: {int(array):#x}")
        (self.enabled_arrays.add if on else self.enabled_arrays.discard)(array)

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
