"""Argument values that print as the Python that makes them, and the strategies that draw them.

Every argument of a fuzzed call is a plain Python value (int, float, tuple) or a
numpy array, except GL enums, which are :class:`Enum`: an ``int`` that prints as
its GL name.  :func:`code` turns any of them into source text, so a sequence
prints as a program.

The strategies split each argument's values in three, so a table entry says
which values GL accepts and where it draws the line:

* ``valid``: values GL accepts, drawn broadly;
* ``boundary``: the edges of the accepted range (0, 90, 128, 180, empty sizes);
* ``invalid``: values GL must reject with an error (and then change nothing).

:func:`arg` mixes them; hypothesis shrinks towards the first, the valid ones.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
from hypothesis import strategies as st

from glfixed import constants as C

NAN, INF = float("nan"), float("inf")
NON_FINITE = (NAN, INF, -INF)


class Enum(int):
    """A GL enum argument: compares and passes as its value, prints as its name."""

    name: str

    def __new__(cls, value: int, name: str) -> Enum:
        obj = super().__new__(cls, value)
        obj.name = name
        return obj

    def __repr__(self) -> str:
        return self.name

    __str__ = __repr__

    def __reduce__(self):  # copy.deepcopy (glPushAttrib copies state) and pickle
        return (Enum, (int(self), self.name))


def E(name: str) -> Enum:
    """The GL constant ``name`` as an :class:`Enum`."""
    return Enum(getattr(C, name), name)


class Color3(tuple):
    """A colour given three values, as PyOpenGL programs pass them to glLight/glMaterial/glLightModel.

    Mesa reads four values from the pointer PyOpenGL passes (the fourth from
    memory past the array); the fuzzer gives Mesa (r, g, b, 1), what glfixed
    takes (README, Known limits), so both sides must then agree.
    """


def code(value) -> str:
    """Python source that evaluates to ``value`` (under ``nan, inf = ...`` and ``import numpy as np``)."""
    if isinstance(value, Enum):
        return value.name
    if isinstance(value, bool):
        return repr(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, np.ndarray):
        items = ", ".join(code(v.item()) for v in value.reshape(-1))
        shape = "" if value.ndim == 1 else f".reshape{value.shape}"
        return f"np.array([{items}], dtype=np.{value.dtype.name}){shape}"
    if isinstance(value, tuple):
        inner = ", ".join(code(v) for v in value)
        return f"({inner},)" if len(value) == 1 else f"({inner})"
    if isinstance(value, list):
        return "[" + ", ".join(code(v) for v in value) + "]"
    return repr(value)


# -- strategies ---------------------------------------------------------------------------
def pick(*options: st.SearchStrategy) -> st.SearchStrategy:
    """One of ``options``, each as likely as the others (repeat one to weight it).

    ``st.one_of`` is not uniform: hypothesis's generator favours some branches
    over others by their shape (a branch that draws a list of calls came up once
    in 200 beside a single call), so the table chooses its branches itself.
    Shrinking goes to the first option.
    """
    if len(options) == 1:
        return options[0]
    return st.integers(0, len(options) - 1).flatmap(lambda i: options[i])


def arg(valid: st.SearchStrategy, boundary: Sequence = (), invalid: Sequence = ()) -> st.SearchStrategy:
    """One argument: mostly ``valid`` (six times in eight), else a ``boundary`` or an ``invalid`` value.

    Calls take several arguments, so most must be valid for a call to change state.
    """
    parts = [valid] * 6
    if boundary:
        parts.append(st.sampled_from(list(boundary)))
    if invalid:
        parts.append(st.sampled_from(list(invalid)))
    return pick(*parts)


#: enums that are valid somewhere in GL 1.x: the wrong-but-plausible values of other commands
_PLAUSIBLE = (
    "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK", "GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT7", "GL_TEXTURE_2D",
    "GL_TEXTURE_1D", "GL_DIFFUSE", "GL_POSITION", "GL_SHININESS", "GL_MODELVIEW", "GL_TEXTURE", "GL_RGBA",
    "GL_RGB", "GL_FLOAT", "GL_UNSIGNED_BYTE", "GL_TRIANGLES", "GL_POLYGON", "GL_LINEAR", "GL_NEAREST",
    "GL_REPEAT", "GL_MODULATE", "GL_FOG", "GL_FOG_COLOR", "GL_EXP", "GL_LESS", "GL_ONE", "GL_SRC_ALPHA",
    "GL_COMPILE", "GL_S", "GL_Q", "GL_EYE_PLANE", "GL_SPHERE_MAP", "GL_VERTEX_ARRAY", "GL_CCW", "GL_SMOOTH",
    "GL_FILL", "GL_LINE", "GL_TEXTURE_ENV", "GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_WIDTH", "GL_ALPHA_TEST",
    "GL_COLOR_MATERIAL", "GL_AMBIENT_AND_DIFFUSE", "GL_SPOT_CUTOFF", "GL_LIGHT_MODEL_AMBIENT",
    "GL_CURRENT_COLOR", "GL_VIEWPORT", "GL_PACK_ALIGNMENT", "GL_DEPTH_TEST",
)
#: numbers no GL 1.x command accepts as an enum
_NONSENSE = (0x0001_0000, 0x1234, 0x7FFF, 0xFFFF)


def enums(*names: str) -> st.SearchStrategy[Enum]:
    """One of the GL constants ``names``."""
    return st.sampled_from([E(n) for n in names])


def wrong_enums(valid: Iterable[int]) -> list[int]:
    """Plausible enums (valid elsewhere) and nonsense numbers that are not in ``valid``."""
    valid = {int(v) for v in valid}
    out: list[int] = [E(n) for n in _PLAUSIBLE if getattr(C, n) not in valid]
    out += [Enum(v, hex(v)) for v in _NONSENSE if v not in valid]
    if 0 not in valid:
        out.append(E("GL_NONE"))
    return out


def enum_arg(*names: str, extra_invalid: Sequence[int] = ()) -> st.SearchStrategy[int]:
    """An enum argument: one of ``names``, or (invalid) a wrong enum."""
    valid = [E(n) for n in names]
    return arg(st.sampled_from(valid), invalid=wrong_enums(valid) + list(extra_invalid))


def real(lo: float, hi: float) -> st.SearchStrategy[float]:
    """Finite floats in [lo, hi] that a 32-bit float holds exactly (what GL stores)."""
    low, high = np.float32(lo), np.float32(hi)
    if low < lo:
        low = np.nextafter(low, np.float32(np.inf))
    if high > hi:
        high = np.nextafter(high, np.float32(-np.inf))
    return st.floats(float(low), float(high), allow_nan=False, allow_infinity=False, width=32)


def unit() -> st.SearchStrategy[float]:
    """A colour component: mostly [0, 1], sometimes outside (GL clamps some, not others)."""
    return arg(real(0.0, 1.0), boundary=(0.0, 1.0, -0.5, 2.0))


def color4() -> st.SearchStrategy[tuple[float, ...]]:
    return st.tuples(unit(), unit(), unit(), unit())


def vec(n: int, element: st.SearchStrategy) -> st.SearchStrategy[tuple]:
    return st.tuples(*[element] * n)


def maybe_non_finite(values: st.SearchStrategy) -> st.SearchStrategy:
    """``values``, or rarely NaN or an infinity (GL 2.1 section 2.1.1: accepted, results unspecified)."""
    return pick(values, st.sampled_from(NON_FINITE))


def ubytes(shape: tuple[int, ...]) -> st.SearchStrategy[np.ndarray]:
    """A uint8 array of ``shape`` with arbitrary contents."""
    n = int(np.prod(shape))
    return st.lists(st.integers(0, 255), min_size=n, max_size=n).map(
        lambda v: np.array(v, dtype=np.uint8).reshape(shape))


def floats32(shape: tuple[int, ...], lo: float, hi: float) -> st.SearchStrategy[np.ndarray]:
    n = int(np.prod(shape))
    return st.lists(real(lo, hi), min_size=n, max_size=n).map(
        lambda v: np.array(v, dtype=np.float32).reshape(shape))
