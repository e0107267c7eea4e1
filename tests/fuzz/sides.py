"""The two GL implementations a sequence runs on, behind one small interface.

:class:`GlfixedSide` is a glfixed context (the GPU backend on EGL by default);
:class:`MesaSide` is Mesa's compatibility profile through PyOpenGL
(:mod:`glfixed.contexts.compat`), a fresh context for every sequence, so both
start from GL's defaults.

PyOpenGL's own error checking must be off (``PYOPENGL_ERROR_CHECKING=0``, which
``python -m fuzz`` sets before importing PyOpenGL): it calls ``glGetError`` after
every command, which GL forbids inside glBegin/glEnd and which would read the
error flag before the fuzzer does.  The fuzzer reads it itself, after every
call made outside glBegin/glEnd.
"""

from __future__ import annotations

import contextlib
import os
import sys
import traceback
from dataclasses import dataclass

import numpy as np

from fuzz import helpers
from fuzz.model import Call, materialize


@dataclass(frozen=True)
class Outcome:
    """What one call did on one side."""

    result: object = None
    #: glGetError after the call (None: not asked, the call was inside glBegin/glEnd)
    error: int | None = None
    #: a Python exception the call raised (glfixed must never raise for valid Python input)
    raised: str | None = None


#: FUZZ_TRACE=1 prints every call made on Mesa's side before it is made (to find a crash)
_TRACE = bool(os.environ.get("FUZZ_TRACE"))


class Side:
    name = "side"

    def function(self, name: str):
        raise NotImplementedError

    def get_error(self) -> int:
        raise NotImplementedError

    def call(self, call: Call) -> tuple[object, str | None]:
        """Make ``call``: its result, or the Python exception it raised (as text)."""
        helper = call.mesa if self.name == "mesa" else call.glfixed
        try:
            fn = self.function(call.name)
            args = materialize(call.args)
            return (getattr(helpers, helper)(fn, *args) if helper else fn(*args)), None
        except Exception as error:  # noqa: BLE001 - any exception is a finding
            frame = traceback.extract_tb(error.__traceback__)[-1]
            return None, f"{type(error).__name__}: {error} ({frame.filename}:{frame.lineno})"


class GlfixedSide(Side):
    """A glfixed context; :meth:`start` resets it to GL's defaults."""

    name = "glfixed"

    def __init__(self, width: int, height: int, backend: str = "egl") -> None:
        import glfixed
        import glfixed.gl

        self.gl = glfixed.gl
        self.backend_name = backend
        self.ctx = glfixed.create_context(width, height, backend=backend)
        self.frames: list = []
        execute = self.ctx.backend.execute

        def recording(frame):
            self.frames.append(frame)
            return execute(frame)

        self.ctx.backend.execute = recording

    def start(self) -> None:
        self.ctx.make_current()
        self.ctx.reset_state()
        self.frames = []

    @contextlib.contextmanager
    def session(self):
        self.ctx.make_current()
        yield

    def function(self, name: str):
        return getattr(self.gl, name)

    def get_error(self) -> int:
        return int(self.gl.glGetError())

    def inside_begin_end(self) -> bool:
        return self.ctx.tracker.vertices.inside_begin_end

    def compiling(self) -> bool:
        return self.ctx.tracker.lists.compiling is not None

    def image(self) -> np.ndarray:
        """The colour buffer, (H, W, 4) uint8, row 0 at the bottom (GL's order)."""
        return self.ctx.read_color()

    def commands(self) -> list:
        """Every command glfixed handed its backend during this sequence (after :meth:`image`)."""
        return [c for f in self.frames for c in f.commands]

    def draws(self) -> list:
        from glfixed.frame import Draw

        return [c for c in self.commands() if isinstance(c, Draw)]

    def close(self) -> None:
        self.ctx.release()


class MesaSide(Side):
    """Mesa's fixed function: a fresh compatibility-profile context per sequence."""

    name = "mesa"

    def __init__(self, width: int, height: int) -> None:
        from glfixed.contexts.compat import create_compat_context

        self._create = create_compat_context
        self.width, self.height = width, height
        self.ctx = None
        self._fast: dict[Call, object] = {}
        from OpenGL import GL

        self.GL = GL

    def start(self) -> None:
        if self.ctx is not None:
            self.ctx.release()
        helpers.forget_arrays()
        self.ctx = self._create(self.width, self.height)

    def call(self, call: Call) -> tuple[object, str | None]:
        """Queries asked before go straight to the C entry point (the state dump asks hundreds)."""
        if _TRACE:
            print("mesa:", call.source("mesa"), file=sys.stderr, flush=True)
        if call.mesa == "get":
            fast = self._fast.get(call)
            if fast is not None:
                return fast(), None
            result = super().call(call)
            fast = helpers.fast_query(self.function(call.name), call.args)
            if fast is not None:
                self._fast[call] = fast
            return result
        return super().call(call)

    @contextlib.contextmanager
    def session(self):
        with self.ctx.current():
            yield

    def function(self, name: str):
        return getattr(self.GL, name)

    def get_error(self) -> int:
        return helpers.mesa_error()

    def image(self) -> np.ndarray:
        raw = helpers.read_image(self.width, self.height)
        return np.frombuffer(raw, dtype=np.uint8).reshape(self.height, self.width, 4).copy()

    def close(self) -> None:
        if self.ctx is not None:
            self.ctx.release()
            self.ctx = None
