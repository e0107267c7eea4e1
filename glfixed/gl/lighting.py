"""glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries."""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.gl._current import gl_command, outside_begin_end, tracker
from glfixed.gl.conversions import mapped_to_int, rounded_to_int
from glfixed.tracker.vertices import normalized_integers

#: parameters whose integer forms map to [-1, 1] (colours); the rest convert directly
_COLOR_PARAMS = frozenset({GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE, GL_LIGHT_MODEL_AMBIENT})


def _from_ints(pname: int, params) -> np.ndarray:
    values = np.asarray(params).reshape(-1)
    if pname in _COLOR_PARAMS:
        return normalized_integers(values.astype(np.int64).clip(-(2**31), 2**31 - 1).astype(np.int32), np.int32)
    return values.astype(np.float64)


@outside_begin_end
def glLightf(light: int, pname: int, param: float) -> None:
    t = tracker()
    t.lighting.set_light(light, pname, param, t.matrices.modelview, scalar=True)


@outside_begin_end
def glLightfv(light: int, pname: int, params) -> None:
    t = tracker()
    t.lighting.set_light(light, pname, params, t.matrices.modelview)


@outside_begin_end
def glLightiv(light: int, pname: int, params) -> None:
    t = tracker()
    t.lighting.set_light(light, pname, _from_ints(pname, params), t.matrices.modelview)


glLighti = glLightf
glLightfv.__doc__ = "Set a light parameter; POSITION and SPOT_DIRECTION go to eye space with the current modelview."


@outside_begin_end
def glGetLightfv(light: int, pname: int) -> np.ndarray | np.float32:
    """The parameter's values; a single value (GL_SPOT_CUTOFF ...) as a scalar, as PyOpenGL returns it."""
    return _single_as_scalar(np.array(tracker().lighting.get_light(light, pname), dtype=np.float32))


def _single_as_scalar(values: np.ndarray | None):
    return values[0] if values is not None and values.size == 1 else values


def _to_ints(pname: int, values: np.ndarray | None) -> np.ndarray | None:
    """glGet*iv of a light or material value: colours map to the integer range (GL 2.1 section
    6.1.2), from the single-precision value and truncated as Mesa does; the rest round
    (glfixed.gl.conversions)."""
    if values is None:
        return None
    ints = mapped_to_int(values) if pname in _COLOR_PARAMS else rounded_to_int(values)
    return ints.astype(np.int32)


def glGetLightiv(light: int, pname: int) -> np.ndarray | None:
    """Colours map to the integer range; the rest round to the nearest integer (glGetLight reference page)."""
    return _to_ints(int(pname), glGetLightfv(light, pname))


@outside_begin_end
def glLightModelf(pname: int, param: float) -> None:
    tracker().lighting.set_light_model(pname, param, scalar=True)


@outside_begin_end
def glLightModelfv(pname: int, params) -> None:
    tracker().lighting.set_light_model(pname, params)


@outside_begin_end
def glLightModeliv(pname: int, params) -> None:
    tracker().lighting.set_light_model(pname, _from_ints(pname, params))


glLightModeli = glLightModelf


@gl_command
def glMaterialf(face: int, pname: int, param: float) -> None:
    t = tracker()
    t.lighting.set_material(face, pname, param, t.tracked_material(), scalar=True)


@gl_command
def glMaterialfv(face: int, pname: int, params) -> None:
    t = tracker()
    t.lighting.set_material(face, pname, params, t.tracked_material())


@gl_command
def glMaterialiv(face: int, pname: int, params) -> None:
    t = tracker()
    t.lighting.set_material(face, pname, _from_ints(pname, params), t.tracked_material())


glMateriali = glMaterialf


@outside_begin_end
def glGetMaterialfv(face: int, pname: int) -> np.ndarray | np.float32:
    """The parameter's values; GL_SHININESS as a scalar, as PyOpenGL returns it."""
    t = tracker()
    return _single_as_scalar(np.array(t.lighting.get_material(face, pname, t.tracked_material(), t.current_color),
                                      dtype=np.float32))


def glGetMaterialiv(face: int, pname: int) -> np.ndarray | None:
    """glGetMaterialfv as integers: colours mapped to the integer range, shininess rounded."""
    return _to_ints(int(pname), glGetMaterialfv(face, pname))


@outside_begin_end
def glColorMaterial(face: int, mode: int) -> None:
    t = tracker()
    t.lighting.set_color_material(face, mode, t.tracked_material(), t.current_color)
    t.lighting.apply_color(t.tracked_material(), t.current_color)
