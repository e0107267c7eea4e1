"""glColor and glNormal with integer components (b, s, i, ub, us, ui), converted as GL says.

GL 2.1 table 2.9: an unsigned component c of b bits becomes c / (2^b - 1), a signed one
(2c + 1) / (2^b - 1), so colours map to [0, 1] or [-1, 1] and normals to [-1, 1] (Mesa
measures the same).  Values wrap to the argument's C type first, as PyOpenGL's ctypes
arguments do (glColor3b(200, ...) passes -56).  glColor3ub/glColor4ub live in
:mod:`glfixed.gl.vertices`.
"""

from __future__ import annotations

import numpy as np

from glfixed.gl._current import tracker
from glfixed.tracker.vertices import normalized_integers

_TYPES = {"b": np.int8, "s": np.int16, "i": np.int32, "ub": np.uint8, "us": np.uint16, "ui": np.uint32}


def _convert(values, dtype) -> tuple[float, ...]:
    wrapped = np.asarray([int(v) for v in values], dtype=np.int64).astype(dtype)
    return tuple(float(x) for x in normalized_integers(wrapped, dtype))


def _recorded(fn, name: str, doc: str):
    """A per-vertex command: recorded into a compiling display list, else run (no error wrapper:
    GL defines no error for it)."""

    def command(*args):
        if tracker().lists.intercept(command, args):
            return None
        return fn(*args)

    command.__name__ = command.__qualname__ = name
    command.__doc__ = doc
    return command


def _color_command(dtype, vector: bool, count: int):
    def set_color(*args) -> None:
        values = tuple(args[0]) if vector else args
        if len(values) != count:
            raise TypeError(f"{count} components expected, got {len(values)}")
        rgba = _convert(values, dtype)
        tracker().vertices.color = rgba if count == 4 else (*rgba, 1.0)

    return set_color


def _normal_command(dtype, vector: bool):
    def set_normal(*args) -> None:
        values = tuple(args[0]) if vector else args
        if len(values) != 3:
            raise TypeError(f"3 components expected, got {len(values)}")
        tracker().vertices.normal = _convert(values, dtype)

    return set_normal


_exports: dict[str, object] = {}
for _suffix, _dtype in _TYPES.items():
    for _vector in (False, True):
        _v = "v" if _vector else ""
        if _suffix != "ub":
            for _n in (3, 4):
                _name = f"glColor{_n}{_suffix}{_v}"
                _exports[_name] = _recorded(_color_command(_dtype, _vector, _n), _name,
                                            f"Set the current colour from {np.dtype(_dtype).name} components.")
        if _suffix in ("b", "s", "i"):
            _name = f"glNormal3{_suffix}{_v}"
            _exports[_name] = _recorded(_normal_command(_dtype, _vector), _name,
                                        f"Set the current normal from {np.dtype(_dtype).name} components.")
globals().update(_exports)

__all__ = list(_exports)
