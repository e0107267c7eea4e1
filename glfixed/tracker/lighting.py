"""Lights, materials, the light model and colour material: validation and storage.

Every setter validates first and raises :class:`GLError` before it changes
anything, so an erroneous command leaves the state as it was.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Sequence

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.frame import LightState, MaterialState
from glfixed.tracker import defaults

_MATERIAL_PROPERTIES = {
    GL_AMBIENT: (GL_AMBIENT,),
    GL_DIFFUSE: (GL_DIFFUSE,),
    GL_SPECULAR: (GL_SPECULAR,),
    GL_EMISSION: (GL_EMISSION,),
    GL_SHININESS: (GL_SHININESS,),
    GL_AMBIENT_AND_DIFFUSE: (GL_AMBIENT, GL_DIFFUSE),
    GL_COLOR_INDEXES: (GL_COLOR_INDEXES,),  # colour-index mode only: kept for glGetMaterial, no effect
}
_FACE_SIDES = {GL_FRONT: (GL_FRONT,), GL_BACK: (GL_BACK,), GL_FRONT_AND_BACK: (GL_FRONT, GL_BACK)}
#: the light parameters a LightState holds
_LIGHT_STATE_PARAMS = (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                       GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION)
#: a light's parameter dict -> its values of _LIGHT_STATE_PARAMS, in that order (one C call)
_light_state_values = operator.itemgetter(*_LIGHT_STATE_PARAMS)


def _values(values: Sequence[float] | float, size: int, scalar: bool, command: str) -> tuple[float, ...]:
    """The first ``size`` values of a v-form argument, or a scalar form's one value."""
    if scalar:
        if size != 1:
            raise GLError(GL_INVALID_ENUM, f"{command}: this parameter needs the vector form")
        return (float(values),)  # type: ignore[arg-type]
    if type(values) is tuple or type(values) is list:  # the common form, without numpy
        try:
            if len(values) >= size:
                return tuple(map(float, values[:size]))
        except TypeError:  # nested sequences: numpy flattens them below
            pass
    flat = np.asarray(values, dtype=np.float64).reshape(-1)
    if flat.size < size:
        raise GLError(GL_INVALID_VALUE, f"{command}: {size} values needed, {flat.size} given")
    return tuple(float(v) for v in flat[:size])


#: parameters that hold an RGBA colour (glLight, glMaterial, glLightModel)
COLOR_PARAMETERS = frozenset({GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE, GL_LIGHT_MODEL_AMBIENT})


def lenient_color(pname: int, values, scalar: bool):
    """A colour given as three values is (r, g, b, 1).

    PyOpenGL passes a 3-value sequence through as a 3-element array and GL reads a
    fourth float from whatever memory follows it; programs that do this mean an
    opaque colour, so glfixed takes alpha = 1 (README, "Known limits").
    """
    if scalar or pname not in COLOR_PARAMETERS:
        return values
    if (type(values) is tuple or type(values) is list) and len(values) >= 4:
        return values  # four values at least: nothing to add (_values reads them without numpy)
    flat = np.asarray(values, dtype=np.float64).reshape(-1)
    return np.append(flat, 1.0) if flat.size == 3 else flat


def light_index(light: int) -> int:
    index = int(light) - GL_LIGHT0
    if not 0 <= index < defaults.MAX_LIGHTS:
        raise GLError(GL_INVALID_ENUM, f"not a light: {int(light):#x}")
    return index


class Lighting:
    """The lighting part of the tracker."""

    def __init__(self, on_change: Callable[[], None],
                 on_values_change: Callable[[bool], None] | None = None) -> None:
        self._on_change = on_change
        #: called when only numbers no program depends on changed: materials (glMaterial,
        #: colour material tracking; False) or the lights' colours (True)
        self._on_values_change = on_values_change or (lambda lights: on_change())
        self.lights = [defaults.light_defaults(i) for i in range(defaults.MAX_LIGHTS)]
        self.materials = {side: {**defaults.MATERIAL_DEFAULTS, GL_COLOR_INDEXES: defaults.MATERIAL_COLOR_INDEXES}
                          for side in (GL_FRONT, GL_BACK)}
        self.model = dict(defaults.LIGHT_MODEL_DEFAULTS)
        self.color_material_face = defaults.RASTER_DEFAULTS[GL_COLOR_MATERIAL_FACE]
        self.color_material_mode = defaults.RASTER_DEFAULTS[GL_COLOR_MATERIAL_PARAMETER]
        self._light_states: dict[tuple, LightState] = {}  # by enabled flag and parameter values
        self._last_light_states: tuple[LightState, ...] | None = None
        self._material_states: dict[tuple, MaterialState] = {}  # by values

    # -- lights --------------------------------------------------------------
    def set_light(self, light: int, pname: int, values, modelview: np.ndarray, scalar: bool = False) -> None:
        index = light_index(light)
        if pname not in defaults.LIGHT_PARAM_SIZE:
            raise GLError(GL_INVALID_ENUM, f"glLight: unknown parameter {int(pname):#x}")
        v = _values(lenient_color(pname, values, scalar), defaults.LIGHT_PARAM_SIZE[pname], scalar, "glLight")
        # the ranges are tested as the reference pages word them, so NaN (no comparison holds) passes,
        # as in Mesa: GL 2.1 2.1.1 leaves non-numbers unspecified but forbids them to stop the GL
        low, high = defaults.SPOT_EXPONENT_RANGE
        if pname == GL_SPOT_EXPONENT and (v[0] < low or v[0] > high):
            raise GLError(GL_INVALID_VALUE, f"GL_SPOT_EXPONENT {v[0]} outside [0, 128]")
        low, high = defaults.SPOT_CUTOFF_RANGE
        if pname == GL_SPOT_CUTOFF and (v[0] < low or v[0] > high) and v[0] != 180.0:
            raise GLError(GL_INVALID_VALUE, f"GL_SPOT_CUTOFF {v[0]} is neither in [0, 90] nor 180")
        if pname in (GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION) and v[0] < 0:
            raise GLError(GL_INVALID_VALUE, f"attenuation {v[0]} is negative")
        if pname == GL_POSITION:
            v = tuple(float(x) for x in modelview @ np.array(v))
        elif pname == GL_SPOT_DIRECTION:
            v = tuple(float(x) for x in modelview[:3, :3] @ np.array(v))
        self.lights[index][pname] = v
        if pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR):
            self._on_values_change(True)
        else:
            self._on_change()

    def get_light(self, light: int, pname: int) -> tuple[float, ...]:
        index = light_index(light)
        if pname not in defaults.LIGHT_PARAM_SIZE:
            raise GLError(GL_INVALID_ENUM, f"glGetLight: unknown parameter {int(pname):#x}")
        return self.lights[index][pname]

    # -- materials -------------------------------------------------------------
    def tracked(self, color_material_enabled: bool) -> set[tuple[int, int]]:
        """(side, property) pairs that follow the current colour now."""
        if not color_material_enabled:
            return set()
        return {
            (side, prop)
            for side in _FACE_SIDES[self.color_material_face]
            for prop in _MATERIAL_PROPERTIES[self.color_material_mode]
        }

    def set_material(self, face: int, pname: int, values, tracked: set[tuple[int, int]], scalar: bool = False) -> None:
        if face not in _FACE_SIDES:
            raise GLError(GL_INVALID_ENUM, f"glMaterial: not a face: {int(face):#x}")
        if pname not in _MATERIAL_PROPERTIES:
            raise GLError(GL_INVALID_ENUM, f"glMaterial: unknown parameter {int(pname):#x}")
        v = _values(lenient_color(pname, values, scalar), defaults.MATERIAL_PARAM_SIZE[pname], scalar, "glMaterial")
        low, high = defaults.SHININESS_RANGE
        if pname == GL_SHININESS and (v[0] < low or v[0] > high):  # NaN passes, as for glLight
            raise GLError(GL_INVALID_VALUE, f"GL_SHININESS {v[0]} outside [0, 128]")
        for side in _FACE_SIDES[face]:
            for prop in _MATERIAL_PROPERTIES[pname]:
                if (side, prop) not in tracked:  # tracked properties ignore glMaterial (Mesa)
                    self.materials[side][prop] = v
        self._on_values_change(False)

    def get_material(self, face: int, pname: int, tracked: set[tuple[int, int]], color) -> tuple[float, ...]:
        if face not in (GL_FRONT, GL_BACK):
            raise GLError(GL_INVALID_ENUM, f"glGetMaterial: face must be GL_FRONT or GL_BACK, not {int(face):#x}")
        if pname not in self.materials[GL_FRONT]:
            raise GLError(GL_INVALID_ENUM, f"glGetMaterial: unknown parameter {int(pname):#x}")
        if (face, pname) in tracked:
            return tuple(color)
        return self.materials[face][pname]

    def apply_color(self, tracked: set[tuple[int, int]], color) -> None:
        """Copy the current colour into the tracked properties (GL does it at each glColor)."""
        for side, prop in tracked:
            self.materials[side][prop] = tuple(float(c) for c in color)
        if tracked:
            self._on_values_change(False)

    def set_color_material(self, face: int, mode: int, tracked: set[tuple[int, int]] = frozenset(), color=None) -> None:
        """glColorMaterial.  ``tracked``: the properties that follow ``color`` (the current
        colour) until now: they keep it when tracking moves to others (GL 2.1 section 2.14.3)."""
        if face not in _FACE_SIDES:
            raise GLError(GL_INVALID_ENUM, f"glColorMaterial: not a face: {int(face):#x}")
        if mode not in defaults.COLOR_MATERIAL_MODES:
            raise GLError(GL_INVALID_ENUM, f"glColorMaterial: not a mode: {int(mode):#x}")
        if color is not None:
            self.apply_color(tracked, color)
        self.color_material_face, self.color_material_mode = face, mode
        self._on_change()

    # -- light model -------------------------------------------------------------
    def set_light_model(self, pname: int, values, scalar: bool = False) -> None:
        if pname not in defaults.LIGHT_MODEL_PARAM_SIZE:
            raise GLError(GL_INVALID_ENUM, f"glLightModel: unknown parameter {int(pname):#x}")
        v = _values(lenient_color(pname, values, scalar), defaults.LIGHT_MODEL_PARAM_SIZE[pname], scalar, "glLightModel")
        if pname == GL_LIGHT_MODEL_COLOR_CONTROL and int(v[0]) not in defaults.COLOR_CONTROLS:
            raise GLError(GL_INVALID_ENUM, f"GL_LIGHT_MODEL_COLOR_CONTROL: {v[0]}")
        if pname == GL_LIGHT_MODEL_SPECULAR_GLFIXED and int(v[0]) not in defaults.SPECULAR_MODELS:
            raise GLError(GL_INVALID_ENUM, f"GL_LIGHT_MODEL_SPECULAR_GLFIXED: {v[0]}")
        if pname in (GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE):
            v = (1.0 if v[0] != 0.0 else 0.0,)  # booleans: any non-zero value is GL_TRUE
        self.model[pname] = v
        self._on_change()

    def get_light_model(self, pname: int) -> tuple[float, ...]:
        if pname not in self.model:
            raise GLError(GL_INVALID_ENUM, f"unknown light model parameter {int(pname):#x}")
        return self.model[pname]

    # -- snapshot ------------------------------------------------------------------
    def light_states(self, enabled: Callable[[int], bool]) -> tuple[LightState, ...]:
        """One LightState per light; an unchanged light gives the object it gave before."""
        states = []
        for i, p in enumerate(self.lights):
            key = (enabled(GL_LIGHT0 + i), _light_state_values(p))
            state = self._light_states.get(key)
            if state is None:
                if len(self._light_states) > 64:
                    self._light_states.clear()
                state = self._light_states[key] = LightState(
                    enabled=key[0],
                    ambient=p[GL_AMBIENT],
                    diffuse=p[GL_DIFFUSE],
                    specular=p[GL_SPECULAR],
                    position=p[GL_POSITION],
                    spot_direction=p[GL_SPOT_DIRECTION],
                    spot_exponent=p[GL_SPOT_EXPONENT][0],
                    spot_cutoff=p[GL_SPOT_CUTOFF][0],
                    constant_attenuation=p[GL_CONSTANT_ATTENUATION][0],
                    linear_attenuation=p[GL_LINEAR_ATTENUATION][0],
                    quadratic_attenuation=p[GL_QUADRATIC_ATTENUATION][0],
                )
            states.append(state)
        last = self._last_light_states
        if last is not None and all(a is b for a, b in zip(states, last)):
            return last  # the same tuple too: a derived snapshot's lights are then its base's
        self._last_light_states = tuple(states)
        return self._last_light_states

    def material_state(self, side: int) -> MaterialState:
        """The MaterialState of ``side``; equal materials give the same object."""
        m = self.materials[side]
        key = (m[GL_AMBIENT], m[GL_DIFFUSE], m[GL_SPECULAR], m[GL_EMISSION], m[GL_SHININESS])
        state = self._material_states.get(key)
        if state is None:
            if len(self._material_states) > 1024:
                self._material_states.clear()
            state = self._material_states[key] = MaterialState(
                ambient=key[0], diffuse=key[1], specular=key[2], emission=key[3], shininess=key[4][0])
        return state
