"""Render modes (GL 2.1 sections 5.2-5.3): GL_RENDER, GL_SELECT and GL_FEEDBACK, the
name stack, hit records and the feedback buffer.

In GL_SELECT and GL_FEEDBACK mode nothing is drawn: the tracker hands each draw here
instead of queueing it for the backend.  What the draws' primitives become after
clipping is worked out by a *stage* (the context gives it one:
:mod:`glfixed.backends.cpu.feedback`), called at each point GL defines a result: a
name-stack command or glRenderMode ends a run of draws whose depth range makes a hit
record; glRenderMode writes the feedback buffer.

Hit records are written as GL describes them: the number of names, the minimum and
maximum window z of the hits (each multiplied by 2^32 - 1 and rounded to the nearest
unsigned integer), then the names, bottom of the stack first.  A record that does
not fit is written as far as it fits and makes glRenderMode return -1, as does a
feedback stream that overflows its buffer.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError

MAX_NAME_STACK_DEPTH = 64  # Mesa's value (GL's minimum)
FEEDBACK_TYPES = (GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE)
_DEPTH_SCALE = 2**32 - 1


def _writable(buffer, dtype) -> np.ndarray:
    """A numpy view of the user's buffer (numpy array, ctypes array or bytearray)."""
    if isinstance(buffer, np.ndarray):
        if buffer.dtype != dtype:
            raise TypeError(f"the buffer must hold {np.dtype(dtype).name} values, not {buffer.dtype}")
        return buffer.reshape(-1)
    return np.frombuffer(buffer, dtype=dtype)


class RenderModes:
    """The render mode, the selection and feedback buffers, and the name stack."""

    def __init__(self) -> None:
        self.mode = GL_RENDER
        self.select_buffer: np.ndarray | None = None
        self.select_user: Any = None  # what glSelectBuffer was given (returned to PyOpenGL code)
        self.feedback_buffer: np.ndarray | None = None
        self.feedback_user: Any = None
        self.feedback_type = GL_2D
        self.names: list[int] = []
        self.pending: list = []  # draws (and pass-through markers) since the last result
        #: set by the context: ``stage.depth_range(draws)``, ``stage.feedback_values(items, type)``,
        #: ``stage.pass_through(value)`` and ``stage.raster_token(token, position, color, texcoord)``
        self.stage: Any = None
        self._reset_counts()
        #: called with the records (count, zmin, zmax, names) each time GL_SELECT ends (the viewer listens)
        self.on_select_end: Callable[[list], None] | None = None
        self.last_records: list[tuple[int, int, tuple[int, ...]]] = []

    def _reset_counts(self) -> None:
        self.hit = False
        self.hit_min, self.hit_max = 1.0, 0.0
        self.words = 0  # values written (or that would have been) to the active buffer
        self.hits = 0
        self.records: list[tuple[int, int, tuple[int, ...]]] = []

    @property
    def drawing(self) -> bool:
        return self.mode == GL_RENDER

    # -- buffers ------------------------------------------------------------------------------
    def select_buffer_set(self, size: int, buffer) -> None:
        if self.mode == GL_SELECT:
            raise GLError(GL_INVALID_OPERATION, "glSelectBuffer in GL_SELECT mode")
        if size < 0:
            raise GLError(GL_INVALID_VALUE, f"glSelectBuffer: size {size}")
        view = _writable(buffer, np.uint32)
        self.select_buffer, self.select_user = view[: int(size)], buffer

    def feedback_buffer_set(self, size: int, type_: int, buffer) -> None:
        if self.mode == GL_FEEDBACK:
            raise GLError(GL_INVALID_OPERATION, "glFeedbackBuffer in GL_FEEDBACK mode")
        if type_ not in FEEDBACK_TYPES:
            raise GLError(GL_INVALID_ENUM, f"glFeedbackBuffer: type {int(type_):#x}")
        if size < 0:
            raise GLError(GL_INVALID_VALUE, f"glFeedbackBuffer: size {size}")
        view = _writable(buffer, np.float32)
        self.feedback_buffer, self.feedback_user, self.feedback_type = view[: int(size)], buffer, int(type_)

    # -- the mode -------------------------------------------------------------------------------
    def set_mode(self, mode: int) -> int:
        """glRenderMode: finish the current mode and return its count (hits, values or -1)."""
        if mode not in (GL_RENDER, GL_SELECT, GL_FEEDBACK):
            raise GLError(GL_INVALID_ENUM, f"glRenderMode: {int(mode):#x}")
        if mode != GL_RENDER and self.stage is None:
            raise GLError(GL_INVALID_OPERATION, "glRenderMode: this tracker has no context to select or feed back with")
        if mode == GL_SELECT and self.select_buffer is None:
            raise GLError(GL_INVALID_OPERATION, "glRenderMode(GL_SELECT) before glSelectBuffer")
        if mode == GL_FEEDBACK and self.feedback_buffer is None:
            raise GLError(GL_INVALID_OPERATION, "glRenderMode(GL_FEEDBACK) before glFeedbackBuffer")
        result = 0
        if self.mode == GL_SELECT:
            self.resolve()
            if self.hit:
                self._write_hit_record()
            result = -1 if self.words > len(self.select_buffer) else self.hits
            self.last_records = list(self.records)
            if self.on_select_end is not None:
                self.on_select_end(self.last_records)
        elif self.mode == GL_FEEDBACK:
            self._write_feedback(self.stage.feedback_values(self.pending, self.feedback_type))
            self.pending = []
            result = -1 if self.words > len(self.feedback_buffer) else self.words
        self.mode = int(mode)
        self._reset_counts()
        self.pending = []
        self.names = []
        return result

    def add(self, item) -> None:
        """A draw (or pass-through marker) made in GL_SELECT or GL_FEEDBACK mode."""
        self.pending.append(item)

    # -- selection ---------------------------------------------------------------------------------
    def resolve(self) -> None:
        """Fold the draws since the last name-stack command into the hit state."""
        if self.mode != GL_SELECT or not self.pending:
            self.pending = []
            return
        found = self.stage.depth_range(self.pending)
        self.pending = []
        if found is not None:
            self.hit = True
            self.hit_min, self.hit_max = min(self.hit_min, found[0]), max(self.hit_max, found[1])

    def _name_command(self) -> None:
        self.resolve()
        if self.hit:
            self._write_hit_record()

    def init_names(self) -> None:
        if self.mode == GL_SELECT:
            self._name_command()
            self.names = []

    def push_name(self, name: int) -> None:
        if self.mode != GL_SELECT:
            return
        if len(self.names) >= MAX_NAME_STACK_DEPTH:
            raise GLError(GL_STACK_OVERFLOW, "glPushName: the name stack is full")
        self._name_command()
        self.names.append(int(name) & 0xFFFFFFFF)

    def pop_name(self) -> None:
        if self.mode != GL_SELECT:
            return
        if not self.names:
            raise GLError(GL_STACK_UNDERFLOW, "glPopName: the name stack is empty")
        self._name_command()
        self.names.pop()

    def load_name(self, name: int) -> None:
        if self.mode != GL_SELECT:
            return
        if not self.names:
            raise GLError(GL_INVALID_OPERATION, "glLoadName: the name stack is empty")
        self._name_command()
        self.names[-1] = int(name) & 0xFFFFFFFF

    def raster_hit(self, z: float) -> None:
        """A valid raster position set in GL_SELECT mode (glRasterPos, glWindowPos): a hit
        at its window z (GL 2.1 section 5.2)."""
        if self.mode == GL_SELECT:
            self.hit = True
            self.hit_min, self.hit_max = min(self.hit_min, float(z)), max(self.hit_max, float(z))

    def _write_hit_record(self) -> None:
        zmin = int(np.floor(self.hit_min * _DEPTH_SCALE + 0.5))
        zmax = int(np.floor(self.hit_max * _DEPTH_SCALE + 0.5))
        record = (len(self.names), zmin, zmax, *self.names)
        buffer = self.select_buffer
        for value in record:
            if self.words < len(buffer):
                buffer[self.words] = value
            self.words += 1
        self.hits += 1
        self.records.append((zmin, zmax, tuple(self.names)))
        self.hit = False
        self.hit_min, self.hit_max = 1.0, 0.0

    # -- feedback --------------------------------------------------------------------------------
    def pass_through(self, value: float) -> None:
        if self.mode == GL_FEEDBACK:
            self.pending.append(self.stage.pass_through(float(value)))

    def raster_token(self, token: int, position, color, texcoord) -> None:
        """glBitmap, glDrawPixels or glCopyPixels in GL_FEEDBACK mode at a valid raster
        position: ``token`` and the raster position's vertex (window x, y, z, clip w, its
        colour and unit 0's texture coordinates) in the stream (GL 2.1 section 5.3)."""
        if self.mode == GL_FEEDBACK:
            self.pending.append(self.stage.raster_token(int(token), tuple(position), tuple(color), tuple(texcoord)))

    def _write_feedback(self, values: list[float]) -> None:
        buffer = self.feedback_buffer
        n = min(len(values), len(buffer))
        buffer[:n] = np.asarray(values[:n], np.float32)
        self.words = len(values)

    # -- queries -------------------------------------------------------------------------------------
    def get(self, pname: int):
        return {
            GL_RENDER_MODE: self.mode,
            GL_NAME_STACK_DEPTH: len(self.names),
            GL_MAX_NAME_STACK_DEPTH: MAX_NAME_STACK_DEPTH,
            GL_SELECTION_BUFFER_SIZE: 0 if self.select_buffer is None else len(self.select_buffer),
            GL_FEEDBACK_BUFFER_SIZE: 0 if self.feedback_buffer is None else len(self.feedback_buffer),
            GL_FEEDBACK_BUFFER_TYPE: self.feedback_type,
        }.get(pname)

    QUERIES = frozenset({GL_RENDER_MODE, GL_NAME_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH, GL_SELECTION_BUFFER_SIZE,
                         GL_FEEDBACK_BUFFER_SIZE, GL_FEEDBACK_BUFFER_TYPE})
