"""The lighting equation for one point: the colour of the current raster position.

glRasterPos lights its point as glVertex would (GL 2.1 section 2.13), with the
front material and the current normal; the raster colour is the front colour
(Mesa too never uses the back material here: measured).  The tracker needs the
result itself (``glGet(GL_CURRENT_RASTER_COLOR)``, the colour of every later
glBitmap), so it evaluates the equation of GL 2.1 section 2.14.1 for that one
point; the backends' own lighting code never sees raster positions.
"""

from __future__ import annotations

import math

import numpy as np

from glfixed.constants import (
    GL_AMBIENT,
    GL_AMBIENT_AND_DIFFUSE,
    GL_DIFFUSE,
    GL_EMISSION,
    GL_FRONT,
    GL_FRONT_AND_BACK,
    GL_PHONG_REFLECTION_GLFIXED,
    GL_SPECULAR,
)
from glfixed.frame import RenderState

Color = tuple[float, float, float, float]


def _unit(v: np.ndarray) -> np.ndarray:
    length = float(np.linalg.norm(v))
    return v / length if length > 0.0 else v


def _power(x: float, e: float) -> float:
    """x^e with 0^0 = 1 (GL's limit; a shininess or spot exponent of 0 means 1)."""
    return 1.0 if e == 0.0 else max(x, 0.0) ** e


def _front_material(state: RenderState, color: np.ndarray) -> dict[int, np.ndarray]:
    mat = state.front_material
    props = {GL_AMBIENT: mat.ambient, GL_DIFFUSE: mat.diffuse, GL_SPECULAR: mat.specular, GL_EMISSION: mat.emission}
    props = {k: np.asarray(v, np.float64) for k, v in props.items()}
    if state.color_material and state.color_material_face in (GL_FRONT, GL_FRONT_AND_BACK):
        mode = state.color_material_mode
        for prop in (GL_AMBIENT, GL_DIFFUSE) if mode == GL_AMBIENT_AND_DIFFUSE else (mode,):
            props[prop] = color
    return props


def light_point(state: RenderState, eye: np.ndarray, normal: np.ndarray, color) -> tuple[Color, Color]:
    """(primary, secondary) colour, each clamped to [0, 1], of the point ``eye``
    (eye space, divided by w) with eye-space ``normal`` (as GL would use it:
    already normalised if GL_NORMALIZE is on) and current colour ``color``."""
    color = np.asarray(color, np.float64)
    props = _front_material(state, color)
    amb, dif, spe = props[GL_AMBIENT][:3], props[GL_DIFFUSE][:3], props[GL_SPECULAR][:3]
    shininess = float(state.front_material.shininess)
    viewer = _unit(-eye) if state.local_viewer else np.array([0.0, 0.0, 1.0])
    lit = props[GL_EMISSION][:3] + amb * np.asarray(state.light_model_ambient[:3], np.float64)
    highlight = np.zeros(3)
    for light in state.lights:
        if not light.enabled:
            continue
        position = np.asarray(light.position, np.float64)
        factor = 1.0
        if position[3] == 0.0:
            to_light = _unit(position[:3])
        else:
            offset = position[:3] / position[3] - eye
            d = float(np.linalg.norm(offset))
            to_light = _unit(offset)
            factor = 1.0 / (light.constant_attenuation + light.linear_attenuation * d
                            + light.quadratic_attenuation * d * d)
        if light.spot_cutoff != 180.0:
            cos_spot = float(np.dot(-to_light, _unit(np.asarray(light.spot_direction, np.float64))))
            inside = cos_spot >= math.cos(math.radians(light.spot_cutoff))
            factor *= _power(cos_spot, light.spot_exponent) if inside else 0.0
        n_dot_l = float(np.dot(normal, to_light))
        lit += factor * (amb * np.asarray(light.ambient[:3]) + max(n_dot_l, 0.0) * dif * np.asarray(light.diffuse[:3]))
        if n_dot_l > 0.0:
            if state.specular_model == GL_PHONG_REFLECTION_GLFIXED:
                x = float(np.dot(2.0 * n_dot_l * normal - to_light, viewer))
            else:
                x = float(np.dot(normal, _unit(to_light + viewer)))
            highlight += factor * _power(x, shininess) * spe * np.asarray(light.specular[:3])
    alpha = float(props[GL_DIFFUSE][3])
    if state.separate_specular:
        primary, secondary = np.append(lit, alpha), np.append(highlight, 1.0)
    else:
        primary, secondary = np.append(lit + highlight, alpha), np.array([0.0, 0.0, 0.0, 1.0])
    clamp = lambda c: tuple(float(v) for v in np.clip(c, 0.0, 1.0))  # noqa: E731
    return clamp(primary), clamp(secondary)
