"""glGet* of the state that has no table of its own: implementation limits, display-list
and client-array state, transposed matrices (GL 2.1 tables 6.5-6.46).

Each entry maps a pname to a function of the tracker; the tracker's ``get`` looks
here before its raster and capability tables.  Framebuffer facts (bits per
channel, double buffering) belong to the context and are answered by
``glfixed.gl.state``.
"""

from __future__ import annotations

from collections.abc import Callable

from glfixed.constants import *  # noqa: F403
from glfixed.tracker import defaults
from glfixed.tracker.display_lists import MAX_LIST_NESTING
from glfixed.transforms import to_gl

#: the client arrays and their (size, type, stride) pnames
_ARRAYS = {
    GL_VERTEX_ARRAY: (GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE),
    GL_NORMAL_ARRAY: (None, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE),
    GL_COLOR_ARRAY: (GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE),
    GL_TEXTURE_COORD_ARRAY: (GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE),
    GL_SECONDARY_COLOR_ARRAY: (GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE,
                               GL_SECONDARY_COLOR_ARRAY_STRIDE),
    GL_FOG_COORD_ARRAY: (None, GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY_STRIDE),
}
#: GL's initial (size, type, stride) of each array (GL 2.1 table 6.6)
_ARRAY_DEFAULTS = {GL_VERTEX_ARRAY: 4, GL_NORMAL_ARRAY: 3, GL_COLOR_ARRAY: 4, GL_TEXTURE_COORD_ARRAY: 4,
                   GL_SECONDARY_COLOR_ARRAY: 3, GL_FOG_COORD_ARRAY: 1}


def _array_field(array: int, field: int) -> Callable:
    def get(t):
        client = t.vertices.client_array(array)  # the texture coordinates: the client active unit's
        if client is None:
            return (_ARRAY_DEFAULTS[array], GL_FLOAT, 0)[field]
        return (client.size, client.type, client.stride)[field]

    return get


def _list_mode(t) -> int:
    if t.lists.compiling is None:
        return 0
    return GL_COMPILE_AND_EXECUTE if t.lists.execute else GL_COMPILE


QUERIES: dict[int, Callable] = {
    GL_MAX_LIST_NESTING: lambda t: MAX_LIST_NESTING,
    GL_LIST_BASE: lambda t: t.lists.base,
    GL_LIST_INDEX: lambda t: t.lists.compiling or 0,
    GL_LIST_MODE: _list_mode,
    GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: lambda t: defaults.MAX_CLIENT_ATTRIB_STACK_DEPTH,
    GL_CLIENT_ATTRIB_STACK_DEPTH: lambda t: len(t.client_attributes.entries),
    GL_MAX_ELEMENTS_VERTICES: lambda t: defaults.MAX_ELEMENTS_VERTICES,
    GL_MAX_ELEMENTS_INDICES: lambda t: defaults.MAX_ELEMENTS_INDICES,
    GL_MAX_TEXTURE_UNITS: lambda t: defaults.MAX_TEXTURE_UNITS,
    GL_MAX_TEXTURE_COORDS: lambda t: defaults.MAX_TEXTURE_UNITS,
    GL_MAX_3D_TEXTURE_SIZE: lambda t: defaults.MAX_3D_TEXTURE_SIZE,
    GL_MAX_CUBE_MAP_TEXTURE_SIZE: lambda t: defaults.MAX_CUBE_MAP_TEXTURE_SIZE,
    GL_MAX_TEXTURE_LOD_BIAS: lambda t: defaults.MAX_TEXTURE_LOD_BIAS,
    GL_SUBPIXEL_BITS: lambda t: defaults.SUBPIXEL_BITS,
    GL_POINT_SIZE_RANGE: lambda t: defaults.POINT_SIZE_RANGE,
    GL_ALIASED_POINT_SIZE_RANGE: lambda t: defaults.POINT_SIZE_RANGE,
    GL_POINT_SIZE_GRANULARITY: lambda t: defaults.SIZE_GRANULARITY,
    GL_LINE_WIDTH_RANGE: lambda t: defaults.LINE_WIDTH_RANGE,
    GL_ALIASED_LINE_WIDTH_RANGE: lambda t: defaults.LINE_WIDTH_RANGE,
    GL_LINE_WIDTH_GRANULARITY: lambda t: defaults.SIZE_GRANULARITY,
    # no compressed formats: the glCompressedTexImage commands are absent
    GL_NUM_COMPRESSED_TEXTURE_FORMATS: lambda t: 0,
    GL_COMPRESSED_TEXTURE_FORMATS: lambda t: (),
    # GL_RENDER is the only render mode until selection and feedback (issue 14)
    GL_COLOR_MATERIAL_FACE: lambda t: t.lighting.color_material_face,
    GL_COLOR_MATERIAL_PARAMETER: lambda t: t.lighting.color_material_mode,
    GL_TRANSPOSE_MODELVIEW_MATRIX: lambda t: tuple(to_gl(t.matrices.top(GL_MODELVIEW).T)),
    GL_TRANSPOSE_PROJECTION_MATRIX: lambda t: tuple(to_gl(t.matrices.top(GL_PROJECTION).T)),
    GL_TRANSPOSE_TEXTURE_MATRIX: lambda t: tuple(to_gl(t.matrices.top(GL_TEXTURE).T)),
    **{array: (lambda a: lambda t: int(t.vertices.array_enabled(a)))(array) for array in _ARRAYS},
    **{pname: _array_field(array, i) for array, pnames in _ARRAYS.items() for i, pname in enumerate(pnames)
       if pname is not None},
}
