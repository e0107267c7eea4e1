"""GL 1.3 multitexture and GL 1.4's per-vertex colour sum and fog coordinates.

* ``glActiveTexture(GL_TEXTUREi)``: the texture unit that texture commands, glEnable of
  texture targets and texgen, the GL_TEXTURE matrix mode and texture queries act on
  (GL_TEXTURE0 .. GL_TEXTURE7; others record GL_INVALID_ENUM, as GL 1.3 says);
* ``glClientActiveTexture(GL_TEXTUREi)``: the unit whose texture coordinate array
  glTexCoordPointer and glEnableClientState(GL_TEXTURE_COORD_ARRAY) set;
* ``glMultiTexCoord*(GL_TEXTUREi, ...)``: unit i's current texture coordinates (glTexCoord is
  unit 0's).  GL leaves a unit beyond the last undefined: glfixed ignores it (Mesa 22.3.6
  writes unit i & 7);
* ``glSecondaryColor3*`` / ``glSecondaryColorPointer``: the colour GL_COLOR_SUM adds after
  texturing while lighting is off (integers map to [0, 1] or [-1, 1] as glColor's do);
* ``glFogCoord*`` / ``glFogCoordPointer``: the fog coordinate fog uses with
  ``glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)``.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.gl._current import outside_begin_end, tracker
from glfixed.tracker import defaults
from glfixed.tracker.vertices import normalized_integers

_COLOR_TYPES = {"b": np.int8, "s": np.int16, "i": np.int32, "ub": np.uint8, "us": np.uint16, "ui": np.uint32}


@outside_begin_end
def glActiveTexture(texture: int) -> None:
    """Select the server texture unit (GL_TEXTURE0 .. GL_TEXTURE7)."""
    tracker().active_texture(texture)


@outside_begin_end
def glClientActiveTexture(texture: int) -> None:
    """Select the texture unit whose client texture coordinate array the array commands set."""
    tracker().client_active_texture(texture)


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


def _multi_texcoord(target, s, t=0.0, r=0.0, q=1.0) -> None:
    unit = int(target) - GL_TEXTURE0
    if 0 <= unit < defaults.MAX_TEXTURE_UNITS:
        tracker().vertices.set_unit_texcoord(unit, (float(s), float(t), float(r), float(q)))


def _multi_texcoordv(target, v) -> None:
    _multi_texcoord(target, *tuple(v))


def _secondary_color(r, g, b) -> None:
    tracker().vertices.secondary_color = (float(r), float(g), float(b), 1.0)


def _secondary_colorv(v) -> None:
    _secondary_color(*tuple(v))


def _secondary_color_of(dtype, vector: bool):
    def set_color(*args) -> None:
        values = tuple(args[0]) if vector else args
        if len(values) != 3:
            raise TypeError(f"3 components expected, got {len(values)}")
        wrapped = np.asarray([int(v) for v in values], dtype=np.int64).astype(dtype)
        _secondary_color(*(float(x) for x in normalized_integers(wrapped, dtype)))

    return set_color


def _fog_coord(c) -> None:
    tracker().vertices.fog_coord = float(c)


def _fog_coordv(v) -> None:
    values = np.asarray(v, dtype=np.float64).reshape(-1)
    if not values.size:
        raise TypeError("glFogCoord*v takes a sequence of one value, not an empty one")
    _fog_coord(values[0])


_exports: dict[str, object] = {}
for _suffix in ("d", "f", "i", "s"):
    for _n in (1, 2, 3, 4):
        _exports[f"glMultiTexCoord{_n}{_suffix}"] = _recorded(
            _multi_texcoord, f"glMultiTexCoord{_n}{_suffix}", "Set a texture unit's current texture coordinates.")
        _exports[f"glMultiTexCoord{_n}{_suffix}v"] = _recorded(
            _multi_texcoordv, f"glMultiTexCoord{_n}{_suffix}v",
            "Set a texture unit's current texture coordinates from a sequence.")
for _suffix in ("d", "f"):
    _exports[f"glSecondaryColor3{_suffix}"] = _recorded(_secondary_color, f"glSecondaryColor3{_suffix}",
                                                        "Set the current secondary colour.")
    _exports[f"glSecondaryColor3{_suffix}v"] = _recorded(_secondary_colorv, f"glSecondaryColor3{_suffix}v",
                                                         "Set the current secondary colour from a sequence.")
    _exports[f"glFogCoord{_suffix}"] = _recorded(_fog_coord, f"glFogCoord{_suffix}", "Set the current fog coordinate.")
    _exports[f"glFogCoord{_suffix}v"] = _recorded(_fog_coordv, f"glFogCoord{_suffix}v",
                                                  "Set the current fog coordinate from a sequence.")
for _suffix, _dtype in _COLOR_TYPES.items():
    for _vector in (False, True):
        _name = f"glSecondaryColor3{_suffix}{'v' if _vector else ''}"
        _exports[_name] = _recorded(_secondary_color_of(_dtype, _vector), _name,
                                    f"Set the current secondary colour from {np.dtype(_dtype).name} components.")
globals().update(_exports)


@outside_begin_end
def glSecondaryColorPointer(size: int, type: int, stride: int, pointer) -> None:  # noqa: A002
    """The secondary colour array (size 3; integer types map like glColorPointer's)."""
    tracker().vertices.set_pointer(GL_SECONDARY_COLOR_ARRAY, int(size), int(type), int(stride), pointer)


@outside_begin_end
def glFogCoordPointer(type: int, stride: int, pointer) -> None:  # noqa: A002
    """The fog coordinate array (GL_FLOAT or GL_DOUBLE)."""
    tracker().vertices.set_pointer(GL_FOG_COORD_ARRAY, 1, int(type), int(stride), pointer)


__all__ = ["glActiveTexture", "glClientActiveTexture", "glSecondaryColorPointer", "glFogCoordPointer", *_exports]
