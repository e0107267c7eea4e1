"""Client arrays beyond glXPointer/glDrawArrays/glDrawElements (GL 2.1 sections 2.8, 6.1.14):
glArrayElement, glDrawRangeElements, glInterleavedArrays, glGetPointerv,
glPushClientAttrib/glPopClientAttrib, and PyOpenGL's typed forms
(``glColorPointerub(array)``: size from the array's last dimension, type from the
suffix; ``glDrawElementsus(mode, indices)``: count from the array).
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import gl_command, outside_begin_end, tracker
from glfixed.tracker import defaults
from glfixed.tracker.vertices import ClientArray, Vertices, _as_bytes, texcoord_array

#: PyOpenGL's pseudo-constant: glGetPointerv of it returns glInterleavedArrays' pointer
GL_INTERLEAVED_ARRAY_POINTER = -32910

_POINTER_PNAMES = {
    GL_VERTEX_ARRAY_POINTER: GL_VERTEX_ARRAY, GL_NORMAL_ARRAY_POINTER: GL_NORMAL_ARRAY,
    GL_COLOR_ARRAY_POINTER: GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY_POINTER: GL_TEXTURE_COORD_ARRAY,
    GL_SECONDARY_COLOR_ARRAY_POINTER: GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY_POINTER: GL_FOG_COORD_ARRAY,
}


@outside_begin_end
def glPushClientAttrib(mask: int) -> None:
    """Save the client groups in ``mask`` (GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT)."""
    t = tracker()
    t.client_attributes.push(t, int(mask))


@outside_begin_end
def glPopClientAttrib() -> None:
    t = tracker()
    t.client_attributes.pop(t)


@outside_begin_end
def glGetPointerv(pname: int):
    """The array the program gave for ``pname`` (GL_VERTEX_ARRAY_POINTER ...), or None."""
    t = tracker()
    if pname == GL_INTERLEAVED_ARRAY_POINTER:
        return getattr(t.vertices, "interleaved_source", None)
    if pname not in _POINTER_PNAMES:
        raise GLError(GL_INVALID_ENUM, f"glGetPointerv: {int(pname):#x}")
    client = t.vertices.client_array(_POINTER_PNAMES[pname])  # texture coordinates: the client active unit's
    return None if client is None else client.source


# -- glArrayElement --------------------------------------------------------------------
#: the padding GL gives components an array does not have, and whether integers normalise
_ELEMENT_READS = (
    (GL_NORMAL_ARRAY, None, True),
    (GL_COLOR_ARRAY, (0.0, 0.0, 0.0, 1.0), True),
    (GL_TEXTURE_COORD_ARRAY, (0.0, 0.0, 0.0, 1.0), False),
    (GL_VERTEX_ARRAY, (0.0, 0.0, 0.0, 1.0), False),
)


def _element(normal, color, texcoord, vertex, extras=()) -> None:
    """The commands glArrayElement stands for: glNormal, glColor, glTexCoord (glMultiTexCoord,
    glSecondaryColor, glFogCoord: ``extras``, (what, value) pairs), then glVertex."""
    v = tracker().vertices
    if normal is not None:
        v.normal = normal
    if color is not None:
        v.color = color
    if texcoord is not None:
        v.texcoord = texcoord
    for what, value in extras:
        if what == GL_SECONDARY_COLOR_ARRAY:
            v.secondary_color = (*value[:3], v.secondary_color[3])
        elif what == GL_FOG_COORD_ARRAY:
            v.fog_coord = value[0]
        else:
            v.set_unit_texcoord(what, value)
    if vertex is not None:
        v.vertex(*vertex)


@gl_command
def glArrayElement(i: int) -> None:
    """Element ``i`` of every enabled array, as the glNormal/glColor/glTexCoord/glVertex calls it
    stands for (a display list records those values, as GL compiles them)."""
    t = tracker()
    if int(i) < 0:
        raise GLError(GL_INVALID_VALUE, f"glArrayElement({i}): negative index")
    index = np.array([int(i)], dtype=np.int64)
    values = []
    v = t.vertices
    for array, pad, normalize in _ELEMENT_READS:
        client = v.arrays.get(array)
        if array in v.enabled_arrays and client is not None:
            values.append(tuple(float(x) for x in client.read(index, pad, normalize)[0]))
        else:
            values.append(None)
    extras = []
    reads = [(unit, texcoord_array(unit), (0.0, 0.0, 0.0, 1.0), False) for unit in range(1, defaults.MAX_TEXTURE_UNITS)]
    reads += [(GL_SECONDARY_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY, (0.0, 0.0, 0.0, 1.0), True),
              (GL_FOG_COORD_ARRAY, GL_FOG_COORD_ARRAY, None, False)]
    for what, key, pad, normalize in reads:
        client = v.arrays.get(key)
        if key in v.enabled_arrays and client is not None:
            extras.append((what, tuple(float(x) for x in client.read(index, pad, normalize)[0])))
    values.append(tuple(extras))
    if not t.lists.intercept(_element, tuple(values)):
        _element(*values)


@gl_command
def glDrawRangeElements(mode: int, start: int, end: int, count: int, type: int, indices) -> None:  # noqa: A002
    """glDrawElements with the promise that every index lies in [start, end]."""
    t = tracker()
    t.check_outside_begin_end("glDrawRangeElements")
    if int(end) < int(start):
        raise GLError(GL_INVALID_VALUE, "glDrawRangeElements: end < start")
    if count < 0:
        raise GLError(GL_INVALID_VALUE, "glDrawRangeElements: negative count")
    Vertices.check_index_type(type)
    t.draw_client_arrays(mode, Vertices.index_array(indices, type, count))


# -- glInterleavedArrays (GL 2.1 table 2.5) ---------------------------------------------------
_F, _C = 4, 4  # sizeof(float); four unsigned bytes, already a multiple of f
#: format -> (texcoord size, colour (size, type, offset), normal offset, vertex (size, offset), stride)
_INTERLEAVED = {
    GL_V2F: (0, None, None, (2, 0), 2 * _F),
    GL_V3F: (0, None, None, (3, 0), 3 * _F),
    GL_C4UB_V2F: (0, (4, GL_UNSIGNED_BYTE, 0), None, (2, _C), _C + 2 * _F),
    GL_C4UB_V3F: (0, (4, GL_UNSIGNED_BYTE, 0), None, (3, _C), _C + 3 * _F),
    GL_C3F_V3F: (0, (3, GL_FLOAT, 0), None, (3, 3 * _F), 6 * _F),
    GL_N3F_V3F: (0, None, 0, (3, 3 * _F), 6 * _F),
    GL_C4F_N3F_V3F: (0, (4, GL_FLOAT, 0), 4 * _F, (3, 7 * _F), 10 * _F),
    GL_T2F_V3F: (2, None, None, (3, 2 * _F), 5 * _F),
    GL_T4F_V4F: (4, None, None, (4, 4 * _F), 8 * _F),
    GL_T2F_C4UB_V3F: (2, (4, GL_UNSIGNED_BYTE, 2 * _F), None, (3, _C + 2 * _F), _C + 5 * _F),
    GL_T2F_C3F_V3F: (2, (3, GL_FLOAT, 2 * _F), None, (3, 5 * _F), 8 * _F),
    GL_T2F_N3F_V3F: (2, None, 2 * _F, (3, 5 * _F), 8 * _F),
    GL_T2F_C4F_N3F_V3F: (2, (4, GL_FLOAT, 2 * _F), 6 * _F, (3, 9 * _F), 12 * _F),
    GL_T4F_C4F_N3F_V4F: (4, (4, GL_FLOAT, 4 * _F), 8 * _F, (4, 11 * _F), 15 * _F),
}


@outside_begin_end
def glInterleavedArrays(format: int, stride: int, pointer) -> None:  # noqa: A002
    """Set up and enable the arrays one interleaved buffer holds (and disable the others)."""
    if format not in _INTERLEAVED:
        raise GLError(GL_INVALID_ENUM, f"glInterleavedArrays: format {int(format):#x}")
    if stride < 0:
        raise GLError(GL_INVALID_VALUE, "glInterleavedArrays: negative stride")
    tex_size, color, normal, (vertex_size, vertex_offset), packed = _INTERLEAVED[format]
    stride = int(stride) or packed
    data = _as_bytes(pointer, np.float32)
    v = tracker().vertices

    def at(offset: int) -> np.ndarray:
        return data[offset:]

    parts = {GL_VERTEX_ARRAY: ClientArray(vertex_size, GL_FLOAT, stride, at(vertex_offset), pointer)}
    if tex_size:
        parts[GL_TEXTURE_COORD_ARRAY] = ClientArray(tex_size, GL_FLOAT, stride, at(0), pointer)
    if color is not None:
        parts[GL_COLOR_ARRAY] = ClientArray(color[0], color[1], stride, at(color[2]), pointer)
    if normal is not None:
        parts[GL_NORMAL_ARRAY] = ClientArray(3, GL_FLOAT, stride, at(normal), pointer)
    for array in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY):
        if array in parts:
            v.arrays[v.array_key(array)] = parts[array]  # texture coordinates: the client active unit's
        v.enable_array(array, array in parts)
    v.interleaved_source = pointer


# -- PyOpenGL's typed forms --------------------------------------------------------------------
_DTYPES = {GL_BYTE: np.int8, GL_UNSIGNED_BYTE: np.uint8, GL_SHORT: np.int16, GL_UNSIGNED_SHORT: np.uint16,
           GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32, GL_FLOAT: np.float32, GL_DOUBLE: np.float64}


def _typed_pointer(name: str, array: int, gl_type: int, default_size: int | None):
    def pointer_command(pointer) -> None:
        a = np.ascontiguousarray(pointer, dtype=_DTYPES[gl_type])
        size = default_size if array == GL_NORMAL_ARRAY else (a.shape[-1] if a.ndim > 1 else default_size)
        tracker().vertices.set_pointer(array, size, gl_type, 0, a)

    pointer_command.__name__ = pointer_command.__qualname__ = name
    pointer_command.__doc__ = f"PyOpenGL's {name}(array): the array's last dimension is the size."
    return outside_begin_end(pointer_command)


#: PyOpenGL's typed pointer forms (the f and d forms live in glfixed.gl.vertices); the b forms
#: of the vertex and texture coordinate arrays widen to GL_INT, as PyOpenGL's do
_TYPED_POINTERS = {
    "glColorPointer": (GL_COLOR_ARRAY, 3, {"b": GL_BYTE, "i": GL_INT, "s": GL_SHORT, "ub": GL_UNSIGNED_BYTE,
                                           "ui": GL_UNSIGNED_INT, "us": GL_UNSIGNED_SHORT}),
    "glNormalPointer": (GL_NORMAL_ARRAY, 3, {"b": GL_BYTE, "i": GL_INT, "s": GL_SHORT}),
    "glTexCoordPointer": (GL_TEXTURE_COORD_ARRAY, 2, {"b": GL_INT, "i": GL_INT, "s": GL_SHORT}),
    "glVertexPointer": (GL_VERTEX_ARRAY, 3, {"b": GL_INT, "i": GL_INT, "s": GL_SHORT}),
}
_exports: dict[str, object] = {}
for _base, (_array, _size, _suffixes) in _TYPED_POINTERS.items():
    for _suffix, _type in _suffixes.items():
        _exports[_base + _suffix] = _typed_pointer(_base + _suffix, _array, _type, _size)


def _typed_draw_elements(name: str, gl_type: int):
    def draw_elements(mode: int, indices) -> None:
        values = np.ascontiguousarray(indices, dtype=_DTYPES[gl_type]).reshape(-1)
        t = tracker()
        t.check_outside_begin_end(name)
        t.draw_client_arrays(mode, values.astype(np.int64))

    draw_elements.__name__ = draw_elements.__qualname__ = name
    draw_elements.__doc__ = f"PyOpenGL's {name}(mode, indices): every index of ``indices`` is drawn."
    return gl_command(draw_elements)


for _suffix, _type in (("ub", GL_UNSIGNED_BYTE), ("us", GL_UNSIGNED_SHORT), ("ui", GL_UNSIGNED_INT)):
    _exports["glDrawElements" + _suffix] = _typed_draw_elements("glDrawElements" + _suffix, _type)
globals().update(_exports)

__all__ = [
    "GL_INTERLEAVED_ARRAY_POINTER", "glPushClientAttrib", "glPopClientAttrib", "glGetPointerv",
    "glArrayElement", "glDrawRangeElements", "glInterleavedArrays", *_exports,
]
