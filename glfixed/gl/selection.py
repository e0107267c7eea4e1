"""Selection and feedback: glRenderMode, glSelectBuffer, glFeedbackBuffer, the name stack
(glInitNames, glPushName, glPopName, glLoadName) and glPassThrough.

PyOpenGL's forms: ``glSelectBuffer(size)`` and ``glFeedbackBuffer(size, type)`` return
the (numpy) buffer GL fills, or fill the one given as a third argument.  Leaving
GL_SELECT, ``glRenderMode`` returns the hit records as :class:`GLSelectRecord`\\ s
(``near``, ``far`` as floats in [0, 1], ``names``); leaving GL_FEEDBACK, the parsed
stream: ``(GL_POINT_TOKEN, vertex)``, ``(GL_LINE_TOKEN, v0, v1)`` (or
``GL_LINE_RESET_TOKEN``), ``(GL_POLYGON_TOKEN, v0, v1, v2)``, ``(GL_PASS_THROUGH_TOKEN,
value)`` with :class:`FeedbackVertex`\\ es; from GL_RENDER, the count (0).  A buffer too
small raises :class:`~glfixed.errors.GLError` (``GL_STACK_OVERFLOW``), as PyOpenGL does.
The raw buffer holds what GL writes: ``len(records)`` is the hit count GL's
glRenderMode returns.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import gl_command, outside_begin_end, tracker
from glfixed.tracker.textures import check_allocation

__all__ = [
    "glRenderMode", "glSelectBuffer", "glFeedbackBuffer", "glInitNames", "glPushName", "glPopName",
    "glLoadName", "glPassThrough", "GLSelectRecord", "FeedbackVertex",
]

_DEPTH_SCALE = float(2**32 - 1)


class GLSelectRecord:
    """One hit record: ``near`` and ``far`` (window z in [0, 1]) and the ``names`` on the
    stack, bottom first; indexable as the tuple (near, far, names), as PyOpenGL's."""

    __slots__ = ("near", "far", "names")

    def __init__(self, near: int, far: int, names: list[int]) -> None:
        self.near = int(near) / _DEPTH_SCALE
        self.far = int(far) / _DEPTH_SCALE
        self.names = [int(n) for n in names]

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        return getattr(self, key)

    def __len__(self) -> int:
        return 3

    def __iter__(self):
        return iter((self.near, self.far, self.names))

    def __repr__(self) -> str:
        return f"GLSelectRecord(near={self.near:.6f}, far={self.far:.6f}, names={self.names})"

    @classmethod
    def from_array(cls, buffer, hits: int) -> list[GLSelectRecord]:
        records, i = [], 0
        for _ in range(hits):
            if i + 2 >= len(buffer):
                break
            count = int(buffer[i])
            records.append(cls(buffer[i + 1], buffer[i + 2], list(buffer[i + 3:i + 3 + count])))
            i += 3 + count
        return records


class FeedbackVertex:
    """One vertex of a feedback item: ``vertex`` (window x, y[, z[, w]]), ``color``
    (RGBA or None) and ``texture`` (s, t, r, q or None), as PyOpenGL's ``Vertex``."""

    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None) -> None:
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self) -> str:
        return f"FeedbackVertex({list(self.vertex)}, {None if self.color is None else list(self.color)}, " \
               f"{None if self.texture is None else list(self.texture)})"


_SIZES = {GL_2D: (2, 0, 0), GL_3D: (3, 0, 0), GL_3D_COLOR: (3, 4, 0), GL_3D_COLOR_TEXTURE: (3, 4, 4),
          GL_4D_COLOR_TEXTURE: (4, 4, 4)}


def parse_feedback(buffer, count: int, feedback_type: int) -> list[tuple]:
    """The items of a feedback buffer's first ``count`` values."""
    n_pos, n_col, n_tex = _SIZES[feedback_type]
    size = n_pos + n_col + n_tex
    items, i = [], 0

    def vertex(at: int) -> FeedbackVertex:
        v = buffer[at:at + size]
        return FeedbackVertex(v[:n_pos], v[n_pos:n_pos + n_col] if n_col else None,
                              v[n_pos + n_col:size] if n_tex else None)

    while i < count:
        token = int(buffer[i])
        i += 1
        if token == GL_PASS_THROUGH_TOKEN:
            items.append((token, buffer[i]))
            i += 1
        elif token in (GL_POINT_TOKEN, GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN):
            items.append((token, vertex(i)))
            i += size
        elif token in (GL_LINE_TOKEN, GL_LINE_RESET_TOKEN):
            items.append((token, vertex(i), vertex(i + size)))
            i += 2 * size
        elif token == GL_POLYGON_TOKEN:
            n = int(buffer[i])
            i += 1
            items.append((token, *(vertex(i + k * size) for k in range(n))))
            i += n * size
        else:
            raise ValueError(f"unknown feedback token {token:#x}")
    return items


@outside_begin_end
def glSelectBuffer(size: int, buffer=None):
    """The buffer hit records are written to (a new uint32 array of ``size`` when none is given)."""
    if buffer is None:
        check_allocation(int(size) * 4, f"a selection buffer of {size} names")
        buffer = np.zeros(max(int(size), 0), np.uint32)
    tracker().render_modes.select_buffer_set(int(size), buffer)
    return buffer


@outside_begin_end
def glFeedbackBuffer(size: int, type: int, buffer=None):  # noqa: A002 (GL's name)
    """The buffer feedback is written to, and what each vertex reports (GL_2D ... GL_4D_COLOR_TEXTURE)."""
    if buffer is None:
        check_allocation(int(size) * 4, f"a feedback buffer of {size} values")
        buffer = np.zeros(max(int(size), 0), np.float32)
    tracker().render_modes.feedback_buffer_set(int(size), int(type), buffer)
    return buffer


def _render_mode(mode: int):
    t = tracker()
    previous = t.render_modes.mode
    return previous, t.set_render_mode(int(mode))


_render_mode.__name__ = "glRenderMode"  # not compiled into display lists, as GL says
_render_mode = outside_begin_end(_render_mode)


def glRenderMode(mode: int):
    """Switch to GL_RENDER, GL_SELECT or GL_FEEDBACK; returns what the mode left produced
    (see the module's docstring)."""
    result = _render_mode(mode)
    if result is None:  # a GL error was recorded
        return 0
    previous, count = result
    modes = tracker().render_modes
    if previous == GL_RENDER:
        return count
    if count < 0:
        which = "glSelectBuffer" if previous == GL_SELECT else "glFeedbackBuffer"
        raise GLError(GL_STACK_OVERFLOW, f"{which} too small to hold the results")
    if previous == GL_SELECT:
        return GLSelectRecord.from_array(modes.select_buffer, count)
    return parse_feedback(modes.feedback_buffer, count, modes.feedback_type)


@outside_begin_end
def glInitNames() -> None:
    """Empty the name stack (GL_SELECT mode only)."""
    tracker().render_modes.init_names()


@outside_begin_end
def glPushName(name: int) -> None:
    """Push ``name`` onto the name stack (GL_SELECT mode only)."""
    tracker().render_modes.push_name(int(name))


@outside_begin_end
def glPopName() -> None:
    tracker().render_modes.pop_name()


@outside_begin_end
def glLoadName(name: int) -> None:
    """Replace the top of the name stack (GL_SELECT mode only)."""
    tracker().render_modes.load_name(int(name))


@outside_begin_end
def glPassThrough(token: float) -> None:
    """Put (GL_PASS_THROUGH_TOKEN, token) in the feedback stream (GL_FEEDBACK mode only)."""
    tracker().render_modes.pass_through(float(token))
