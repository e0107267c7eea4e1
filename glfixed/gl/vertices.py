"""Vertex input: glBegin/glEnd, glVertex/glNormal/glColor/glTexCoord and client arrays.

The per-vertex commands are the hot path of immediate mode: they skip the
error wrapper (GL defines no error for them) and go straight to the tracker.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError, NoCurrentContextError
from glfixed.gl import _current
from glfixed.gl._current import _local  # the hot path reads the calling thread's current context itself
from glfixed.gl._current import current_context, gl_command, outside_begin_end, tracker
from glfixed.tracker.assembly import VERTICES_PER_PRIMITIVE
from glfixed.tracker.textures import check_allocation
from glfixed.tracker.vertices import Vertices, normalized_integers

#: what a drawn vertex costs glfixed in arrays (four attributes of four floats, indices)
_BYTES_PER_VERTEX = 80


def _vertices() -> Vertices:
    return tracker().vertices


@gl_command
def glBegin(mode: int) -> None:
    tracker().begin(mode)


@gl_command
def glEnd() -> None:
    context = current_context()
    t = context.tracker
    t.end()
    if context.submit_vertices is not None and t.vertices_recorded >= context.submit_vertices:
        context.submit()  # the GPU draws these while the program computes the next ones


def _vertex(x, y, z=0.0, w=1.0) -> None:
    _vertices().vertex(float(x), float(y), float(z), float(w))


def _vertexv(v) -> None:
    _vertex(*tuple(v))


def _normal(x, y, z) -> None:
    _vertices().normal = (float(x), float(y), float(z))


def _normalv(v) -> None:
    _normal(*tuple(v))


def _color(r, g, b, a=1.0) -> None:
    _vertices().color = (float(r), float(g), float(b), float(a))


def _colorv(v) -> None:
    _color(*tuple(v))


def ubyte_color(r, g, b, a=255) -> tuple[float, float, float, float]:
    """glColor*ub's colour: a GLubyte keeps the low 8 bits, as C and PyOpenGL's ctypes
    pass it (280 -> 24), mapped to [0, 1]."""
    return (int(r) & 255) / 255.0, (int(g) & 255) / 255.0, (int(b) & 255) / 255.0, (int(a) & 255) / 255.0


def _color_ub(r, g, b, a=255) -> None:
    _vertices().color = ubyte_color(r, g, b, a)


def _color_ubv(v) -> None:
    _color_ub(*tuple(v))


def _texcoord(s, t=0.0, r=0.0, q=1.0) -> None:
    _vertices().texcoord = (float(s), float(t), float(r), float(q))


def _texcoordv(v) -> None:
    _texcoord(*tuple(v))


def _named(fn, name: str, doc: str):
    def command(*args):
        if tracker().lists.intercept(command, args):
            return None
        return fn(*args)

    command.__name__ = command.__qualname__ = name
    command.__doc__ = doc
    return command


_exports: dict[str, object] = {}
for _suffix in ("f", "d", "i", "s"):
    for _n in (2, 3, 4):
        _exports[f"glVertex{_n}{_suffix}"] = _named(_vertex, f"glVertex{_n}{_suffix}", "Emit a vertex (inside glBegin/glEnd).")
        _exports[f"glVertex{_n}{_suffix}v"] = _named(_vertexv, f"glVertex{_n}{_suffix}v", "Emit a vertex from a sequence.")
    if _suffix in ("f", "d"):  # integer normals map to [-1, 1]: glfixed.gl.integer_attributes
        _exports[f"glNormal3{_suffix}"] = _named(_normal, f"glNormal3{_suffix}", "Set the current normal.")
        _exports[f"glNormal3{_suffix}v"] = _named(_normalv, f"glNormal3{_suffix}v", "Set the current normal from a sequence.")
    for _n in (1, 2, 3, 4):
        _exports[f"glTexCoord{_n}{_suffix}"] = _named(_texcoord, f"glTexCoord{_n}{_suffix}", "Set the current texture coordinates.")
        _exports[f"glTexCoord{_n}{_suffix}v"] = _named(_texcoordv, f"glTexCoord{_n}{_suffix}v", "Set the current texture coordinates from a sequence.")
for _suffix in ("f", "d"):
    for _n in (3, 4):
        _exports[f"glColor{_n}{_suffix}"] = _named(_color, f"glColor{_n}{_suffix}", "Set the current colour.")
        _exports[f"glColor{_n}{_suffix}v"] = _named(_colorv, f"glColor{_n}{_suffix}v", "Set the current colour from a sequence.")
for _n in (3, 4):
    _exports[f"glColor{_n}ub"] = _named(_color_ub, f"glColor{_n}ub", "Set the current colour from bytes (0-255).")
    _exports[f"glColor{_n}ubv"] = _named(_color_ubv, f"glColor{_n}ubv", "Set the current colour from a sequence of bytes.")
globals().update(_exports)


# The forms textbook code calls most, written out to skip a wrapper call and the
# tracker() call.  glVertex's coordinates and glNormal's components are kept as
# given: glEnd converts the whole primitive to float32 at once (numpy does what
# float() would), and a query converts the current normal.
def glVertex3f(x: float, y: float, z: float) -> None:
    context = _local.context
    if context is None:
        raise NoCurrentContextError()
    t = context.tracker
    if t.lists.compiling is None or not t.lists.intercept(glVertex3f, (x, y, z)):
        v = t.vertices
        if v.mode is not None:  # outside glBegin/glEnd a vertex has no effect
            # Vertices.vertex written out: the call is a fifth of this, the hottest
            # command of immediate mode (keep the two in step)
            v.pending_position.extend((x, y, z, 1.0))
            v.pending_normal.extend(v.normal)
            if v.pending_color is not None:  # None: every pending vertex has the current one
                v.pending_color.append(v._color)
            if v.pending_texcoord is not None:
                v.pending_texcoord.append(v._texcoord)
            if v.pending_extra is not None:
                v.pending_extra.append(v.extra)


def glVertex2f(x: float, y: float) -> None:
    context = _local.context
    if context is None:
        raise NoCurrentContextError()
    t = context.tracker
    if t.lists.compiling is None or not t.lists.intercept(glVertex2f, (x, y)):
        t.vertices.vertex(x, y, 0.0, 1.0)


def glNormal3f(x: float, y: float, z: float) -> None:
    context = _local.context
    if context is None:
        raise NoCurrentContextError()
    t = context.tracker
    if t.lists.compiling is None or not t.lists.intercept(glNormal3f, (x, y, z)):
        t.vertices.normal = (x, y, z)


def glColor3f(r: float, g: float, b: float) -> None:
    context = _local.context
    if context is None:
        raise NoCurrentContextError()
    t = context.tracker
    if t.lists.compiling is None or not t.lists.intercept(glColor3f, (r, g, b)):
        t.vertices.color = (float(r), float(g), float(b), 1.0)


def glTexCoord2f(s: float, t: float) -> None:
    context = _local.context
    if context is None:
        raise NoCurrentContextError()
    tr = context.tracker
    if tr.lists.compiling is None or not tr.lists.intercept(glTexCoord2f, (s, t)):
        tr.vertices.texcoord = (float(s), float(t), 0.0, 1.0)


@gl_command
def glEdgeFlag(flag: bool) -> None:
    """Whether the edges that start at the following vertices are boundary edges (drawn
    in GL_LINE polygon mode; their vertices in GL_POINT mode)."""
    tracker().vertices.set_edge_flag(bool(flag))


@gl_command
def glEdgeFlagv(flag) -> None:
    values = np.asarray(flag).reshape(-1)
    if not values.size:
        raise TypeError("glEdgeFlagv takes a sequence of one flag, not an empty one")
    tracker().vertices.set_edge_flag(bool(values[0]))


# -- client arrays -------------------------------------------------------------------
@outside_begin_end
def glVertexPointer(size: int, type: int, stride: int, pointer) -> None:
    _vertices().set_pointer(GL_VERTEX_ARRAY, size, type, stride, pointer)


@outside_begin_end
def glNormalPointer(type: int, stride: int, pointer) -> None:
    _vertices().set_pointer(GL_NORMAL_ARRAY, 3, type, stride, pointer)


@outside_begin_end
def glColorPointer(size: int, type: int, stride: int, pointer) -> None:
    _vertices().set_pointer(GL_COLOR_ARRAY, size, type, stride, pointer)


@outside_begin_end
def glTexCoordPointer(size: int, type: int, stride: int, pointer) -> None:
    _vertices().set_pointer(GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer)


@outside_begin_end
def glEdgeFlagPointer(stride: int, pointer) -> None:
    """The GL_EDGE_FLAG_ARRAY: one GLboolean (byte) per vertex; a list of flags is taken as
    bytes, as PyOpenGL converts it."""
    if not isinstance(pointer, (bytes, bytearray, memoryview, np.ndarray)):
        pointer = np.asarray(pointer, dtype=bool).astype(np.uint8)
    elif isinstance(pointer, np.ndarray) and pointer.dtype.itemsize != 1:
        pointer = (pointer != 0).astype(np.uint8)
    _vertices().set_pointer(GL_EDGE_FLAG_ARRAY, 1, GL_UNSIGNED_BYTE, stride, pointer)


glEdgeFlagPointerb = glEdgeFlagPointer


def _float_pointer(array: int, values, default_size: int | None = None) -> None:
    a = np.ascontiguousarray(values, dtype=np.float32)
    size = a.shape[-1] if a.ndim > 1 else (default_size or 1)
    _vertices().set_pointer(array, size, GL_FLOAT, 0, a)


@outside_begin_end
def glVertexPointerf(pointer) -> None:
    """PyOpenGL's convenience form: the size is the array's last dimension."""
    _float_pointer(GL_VERTEX_ARRAY, pointer)


@outside_begin_end
def glNormalPointerf(pointer) -> None:
    _float_pointer(GL_NORMAL_ARRAY, pointer, 3)


@outside_begin_end
def glColorPointerf(pointer) -> None:
    _float_pointer(GL_COLOR_ARRAY, pointer)


@outside_begin_end
def glTexCoordPointerf(pointer) -> None:
    _float_pointer(GL_TEXTURE_COORD_ARRAY, pointer)


glVertexPointerd, glNormalPointerd, glColorPointerd, glTexCoordPointerd = (
    glVertexPointerf, glNormalPointerf, glColorPointerf, glTexCoordPointerf)


@outside_begin_end
def glEnableClientState(array: int) -> None:
    _vertices().enable_array(array, True)


@outside_begin_end
def glDisableClientState(array: int) -> None:
    _vertices().enable_array(array, False)


@gl_command
def _listed_error(error: GLError) -> None:
    """An error a compiled glDrawArrays/glDrawElements found: the list reports it when called."""
    raise error


@outside_begin_end
def _listed_draw(mode: int, arrays: tuple | None) -> None:
    """A compiled glDrawArrays/glDrawElements: its arrays as they were at compile time."""
    tracker().draw_gathered(mode, arrays)


def _compiling() -> bool:
    lists = tracker().lists
    return lists.compiling is not None and not lists.depth


def _compile_draw(name: str, mode: int, count: int, type_: int | None, indices, first: int = 0) -> None:
    """glDrawArrays/glDrawElements while a list compiles (GL 2.1 section 5.4).

    The list keeps the arrays' contents of now; the draw, and any error it has,
    happens when the list is called (under GL_COMPILE_AND_EXECUTE now as well).
    Mesa's order: between glBegin and glEnd, the mode, the count, the index type.
    """
    t = tracker()
    lists = t.lists
    try:
        t.check_outside_begin_end(name)
        if mode not in VERTICES_PER_PRIMITIVE:
            raise GLError(GL_INVALID_ENUM, f"{name}: not a primitive mode: {int(mode):#x}")
        if count < 0 or first < 0:
            raise GLError(GL_INVALID_VALUE, f"{name}: negative first or count")
        if type_ is not None:
            Vertices.check_index_type(type_)
        check_allocation(int(count) * _BYTES_PER_VERTEX, f"{name} of {count} vertices")
        arrays = t.gather_client_arrays(indices())
    except GLError as error:
        lists.intercept(_listed_error, (error,))
        if lists.execute:
            raise
        return
    lists.intercept(_listed_draw, (mode, arrays))
    if lists.execute:
        t.draw_gathered(mode, arrays)


@gl_command
def glDrawArrays(mode: int, first: int, count: int) -> None:
    if _compiling():
        _compile_draw("glDrawArrays", mode, count, None, lambda: np.arange(first, first + count, dtype=np.int64),
                      first)
        return
    if count < 0 or first < 0:
        tracker().check_outside_begin_end("glDrawArrays")
        raise GLError(GL_INVALID_VALUE, "glDrawArrays: negative first or count")
    check_allocation(int(count) * _BYTES_PER_VERTEX, f"glDrawArrays of {count} vertices")
    tracker().draw_client_arrays(mode, np.arange(first, first + count, dtype=np.int64))


@gl_command
def glDrawElements(mode: int, count: int, type: int, indices) -> None:
    if _compiling():
        _compile_draw("glDrawElements", mode, count, type, lambda: Vertices.index_array(indices, type, count))
        return
    t = tracker()
    t.check_outside_begin_end("glDrawElements")
    if count < 0:
        raise GLError(GL_INVALID_VALUE, "glDrawElements: negative count")
    Vertices.check_index_type(type)
    check_allocation(int(count) * _BYTES_PER_VERTEX, f"glDrawElements of {count} vertices")
    t.draw_client_arrays(mode, Vertices.index_array(indices, type, count))


__all__ = [name for name in dir() if name.startswith("gl")]
del _current
