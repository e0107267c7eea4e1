"""One sequence on both sides, compared: the first mismatch, and the rule that explains it if any.

The protocol, the same on both sides:

1. the :data:`PROLOGUE` and the sequence, ``glGetError`` after every call
   made outside glBegin/glEnd (inside, GL forbids glGetError; the error of a call
   there shows at glEnd);
2. close what the sequence left open (glEnd, glEndList);
3. the state dump (:func:`fuzz.queries.dump`), each query followed by glGetError;
4. the probe: identity matrices and a few lit, coloured, textured triangles, so
   that the state left behind is seen in the picture too;
5. the framebuffer.

Compared in that order: a Python exception from glfixed, then per call the error
and the result, then the dump, then the image (1 LSB, at most 0.1% of pixels over
it, none over 3, as the image tests).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fuzz.families import ARRAY_PROLOGUE, RESULT_NOT_COMPARED
from fuzz.helpers import Unsized
from fuzz.model import Call
from fuzz.queries import dump
from fuzz.rules import Rule, explain
from fuzz.sides import GlfixedSide, MesaSide, Outcome
from fuzz.values import E, Enum
from glfixed import constants as C
from glfixed.testing import compare_images

WIDTH, HEIGHT = 31, 23  # odd: NDC 0 lands on a pixel centre, not on the edge between two

#: what every sequence starts with: the viewport and scissor box a window system sets (Mesa's
#: surfaceless context starts at 0 x 0), a cleared framebuffer, and client arrays with data behind them
PROLOGUE = (
    Call("glViewport", (0, 0, WIDTH, HEIGHT)),
    Call("glScissor", (0, 0, WIDTH, HEIGHT)),
    Call("glClear", (Enum(C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT, "GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT"),)),
    *ARRAY_PROLOGUE,
)

#: what step 4 draws (after the dump, so it changes no compared state)
PROBE = (
    Call("glMatrixMode", (E("GL_MODELVIEW"),)), Call("glLoadIdentity"),
    Call("glMatrixMode", (E("GL_PROJECTION"),)), Call("glLoadIdentity"),
    Call("glBegin", (E("GL_TRIANGLES"),)),
    Call("glNormal3f", (0.0, 0.0, 1.0)), Call("glColor4f", (0.9, 0.3, 0.2, 0.8)), Call("glTexCoord2f", (0.05, 0.1)),
    Call("glVertex3f", (-0.83, -0.71, 0.27)),
    Call("glNormal3f", (0.31, 0.2, 0.93)), Call("glColor4f", (0.2, 0.8, 0.4, 1.0)), Call("glTexCoord2f", (0.95, 0.15)),
    Call("glVertex3f", (0.07, -0.77, -0.13)),
    Call("glNormal3f", (-0.2, 0.4, 0.89)), Call("glColor4f", (0.3, 0.4, 0.9, 0.6)), Call("glTexCoord2f", (0.45, 0.9)),
    Call("glVertex3f", (-0.41, 0.79, 0.11)),
    # back-facing (clockwise): two-sided lighting and culling show here
    Call("glNormal3f", (0.1, -0.3, 0.95)), Call("glColor4f", (0.7, 0.7, 0.1, 1.0)), Call("glTexCoord2f", (0.1, 0.8)),
    Call("glVertex3f", (0.21, 0.83, 0.05)),
    Call("glTexCoord2f", (0.9, 0.9)), Call("glVertex3f", (0.91, 0.61, -0.35)),
    Call("glTexCoord2f", (0.6, 0.05)), Call("glVertex3f", (0.77, -0.73, 0.4)),
    Call("glEnd"),
)


class FuzzerError(RuntimeError):
    """The fuzzer itself went wrong (Mesa's side raised in Python): not a finding about glfixed."""


@dataclass
class Step:
    call: Call
    #: glGetError was read after the call (outside glBegin/glEnd, judged on glfixed)
    ask: bool
    glfixed: Outcome
    mesa: Outcome | None = None
    phase: str = "sequence"  # "prologue", "sequence", "close", "query", "probe"


@dataclass
class Mismatch:
    kind: str  # "raised", "error", "result", "state", "image"
    index: int | None = None  # the step
    call: Call | None = None
    glfixed: object = None
    mesa: object = None
    detail: str = ""

    @property
    def what(self) -> str:
        """The mismatch in words (built on demand: most mismatches a rule explains are never shown)."""
        if self.kind == "raised" and self.call is None:
            return self.detail
        if self.kind == "raised":
            return f"{self.call!r}: glfixed raised {self.glfixed}"
        if self.kind == "error":
            return f"glGetError after {self.call!r}: glfixed {_err(self.glfixed)}, Mesa {_err(self.mesa)}"
        if self.kind in ("state", "result"):
            return f"{self.call!r} returned {_show(self.glfixed)} on glfixed, {_show(self.mesa)} on Mesa"
        return self.detail


@dataclass
class Evidence:
    """What the rules may look at."""

    steps: list[Step]
    #: the draws glfixed handed its backend
    draws: list = field(default_factory=list)
    #: every command (draws and clears) glfixed handed its backend
    commands: list = field(default_factory=list)


@dataclass
class Verdict:
    """The first mismatch no rule explains (None: none), and the explained ones met before it.

    An explained mismatch of a query changes no state, so the comparison goes on
    after it; one of a call that changes state (an error where the other side had
    none) ends the comparison there: what follows would inherit the difference.
    """

    steps: list[Step]
    mismatch: Mismatch | None = None
    explained: list[tuple[Mismatch, Rule]] = field(default_factory=list)

    @property
    def failed(self) -> bool:
        return self.mismatch is not None

    @property
    def rule(self) -> Rule | None:
        """The rule of the last explained mismatch (None if there was none)."""
        return self.explained[-1][1] if self.explained else None


# -- comparing values ---------------------------------------------------------------------------
def _values(result) -> np.ndarray | None:
    if result is None:
        return None
    if isinstance(result, bytes):
        return np.frombuffer(result, dtype=np.uint8).astype(np.float64)
    array = np.asarray(result)
    if array.dtype.kind not in "biuf":
        return None
    values = array.astype(np.float64).reshape(-1)
    return values.view(Unsized) if isinstance(result, Unsized) else values


def _float_close(a: np.ndarray, b: np.ndarray, scale_floor: float = 1.0) -> bool:
    both_nan = np.isnan(a) & np.isnan(b)
    same = (a == b) | both_nan
    if same.all():
        return True
    finite = np.isfinite(a) & np.isfinite(b)
    if not (same | finite).all():
        return False
    scale = max(scale_floor, float(np.max(np.abs(np.where(finite, a, 0)))), float(np.max(np.abs(np.where(finite, b, 0)))))
    return bool(np.all(same | (np.abs(a - b) <= 1e-5 * scale)))


def _plain(result):
    """A cheap exact key for the common case: numbers as a tuple of Python floats (None: not plain)."""
    if isinstance(result, (bool, int, float)):
        return (float(result),)
    if isinstance(result, np.ndarray) and result.size <= 16 and not isinstance(result, Unsized):
        return tuple(result.astype(np.float64).reshape(-1).tolist())
    if isinstance(result, np.generic):
        return (float(result),)
    return None


def results_match(name: str, glfixed, mesa) -> bool:
    fast_a, fast_b = _plain(glfixed), _plain(mesa)
    if fast_a is not None and fast_a == fast_b:
        return True
    a, b = _values(glfixed), _values(mesa)
    if a is None or b is None:
        return a is None and b is None
    if isinstance(b, Unsized) and a.size <= b.size:
        b = b[: a.size]
    if a.shape != b.shape:
        return False
    if name == "glReadPixels":
        return bool(np.all(np.abs(a - b) <= 1.0 / 255.0 + 1e-6))
    if name.endswith(("fv", "dv", "Floatv", "Doublev")):
        return _float_close(a, b)
    # colours and normals mapped to the integer range carry single-precision rounding: beyond
    # 2^16 the two sides agree to 2^-22 of the value; smaller integers exactly
    big = np.maximum(np.abs(a), np.abs(b)) > 2**16
    return bool(np.all(np.where(big, np.abs(a - b) <= 2.0**-22 * np.abs(b) + 1, a == b)))


def _show(value) -> str:
    v = _values(value)
    if v is None:
        return repr(value)
    if v.size > 16:
        return f"array of {v.size}: {np.array2string(v[:16], precision=6)}..."
    return np.array2string(v, precision=7, separator=", ")


# -- running ----------------------------------------------------------------------------------------
class Runner:
    """Both sides, made once; :meth:`run` compares one sequence."""

    def __init__(self, backend: str = "egl", width: int = WIDTH, height: int = HEIGHT) -> None:
        self.width, self.height = width, height
        self.glfixed = GlfixedSide(width, height, backend)
        self.mesa = MesaSide(width, height)
        self._dump: list[tuple[Call, object]] | None = None

    def close(self) -> None:
        self.mesa.close()
        self.glfixed.close()

    def _glfixed_steps(self, calls: list[Call]) -> tuple[list[Step], np.ndarray]:
        side = self.glfixed
        side.start()
        steps: list[Step] = []

        def run(call: Call, phase: str) -> None:
            result, raised = side.call(call)
            ask = not side.inside_begin_end()
            steps.append(Step(call, ask, Outcome(result, side.get_error() if ask else None, raised), phase=phase))

        for call in PROLOGUE:
            run(call, "prologue")
        for call in calls:
            run(call, "sequence")
        if side.inside_begin_end():
            run(Call("glEnd"), "close")
        if side.compiling():
            run(Call("glEndList"), "close")
        # the dump: hundreds of plain queries, made without the general path's care
        # (the calls are fixed, none inside glBegin/glEnd, none with client data)
        get_error = side.get_error
        for query, fn in self._dump_functions():
            try:
                result, raised = fn(*query.args), None
            except Exception as error:  # noqa: BLE001 - a finding, as in Side.call
                result, raised = None, f"{type(error).__name__}: {error}"
            steps.append(Step(query, True, Outcome(result, get_error(), raised), phase="query"))
        for call in PROBE:
            run(call, "probe")
        try:
            return steps, side.image()
        except Exception as error:  # noqa: BLE001 - a finding: GL 2.1 2.1.1 lets no input stop the GL
            return steps, f"{type(error).__name__}: {error}"

    def _dump_functions(self) -> list[tuple[Call, object]]:
        if self._dump is None:
            self._dump = [(query, self.glfixed.function(query.name)) for query in dump()]
        return self._dump

    def _mesa_steps(self, steps: list[Step]) -> np.ndarray:
        side = self.mesa
        side.start()
        with side.session():
            for step in steps:
                result, raised = side.call(step.call)
                if raised is not None and step.glfixed.raised is None:
                    raise FuzzerError(f"Mesa's side raised on {step.call.source('mesa')}: {raised}")
                step.mesa = Outcome(result, side.get_error() if step.ask else None, raised)
            return side.image()

    def run(self, calls: list[Call]) -> Verdict:
        steps, glfixed_image = self._glfixed_steps(calls)
        draws, commands = self.glfixed.draws(), self.glfixed.commands()
        mesa_image = self._mesa_steps(steps)
        verdict = Verdict(steps)
        evidence = Evidence(steps, draws, commands)
        for mismatch in self._mismatches(steps, glfixed_image, mesa_image):
            rule = explain(mismatch, evidence)
            if rule is None:
                verdict.mismatch = mismatch
                break
            verdict.explained.append((mismatch, rule))
            if mismatch.kind in ("error", "raised", "image"):
                break  # the two sides have parted: nothing after this compares
        return verdict

    def _mismatches(self, steps: list[Step], glfixed_image, mesa_image):
        """Every mismatch, in protocol order (the caller stops where it must)."""
        for i, step in enumerate(steps):
            g, m = step.glfixed, step.mesa
            if g.raised is not None:
                yield Mismatch("raised", i, step.call, g.raised, m.raised)
                continue
            if g.error != m.error:
                yield Mismatch("error", i, step.call, g.error, m.error)
                continue
            if step.call.name in RESULT_NOT_COMPARED or g.error or not step.ask:
                continue
            if not results_match(step.call.name, g.result, m.result):
                yield Mismatch("state" if step.phase == "query" else "result", i, step.call, g.result, m.result)
        if isinstance(glfixed_image, str):
            yield Mismatch("raised", None, None, glfixed_image, None,
                           detail=f"glfixed raised drawing the frame: {glfixed_image}")
            return
        diff = compare_images(mesa_image, glfixed_image, atol=1, max_fraction=0.001, max_abs=3)
        if not diff.passed:
            yield Mismatch("image", None, None, glfixed_image, mesa_image, detail=f"images differ: {diff.summary()}")


def _err(code: int | None) -> str:
    from glfixed.errors import ERROR_NAMES

    if code is None:
        return "not read"
    return "GL_NO_ERROR" if code == 0 else ERROR_NAMES.get(code, hex(code))

