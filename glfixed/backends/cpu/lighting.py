"""The fixed-function lighting equation (GL 2.1 section 2.14.1), vectorised in numpy.

Written from the specification, independently of the GLSL shaders: this is the
reference the shaders are checked against.  Works on any number of points (the
vertices of a draw, or the fragments of a per-fragment-lit draw).
"""

from __future__ import annotations

import math

import numpy as np

from glfixed.constants import (
    GL_AMBIENT,
    GL_AMBIENT_AND_DIFFUSE,
    GL_BACK,
    GL_DIFFUSE,
    GL_EMISSION,
    GL_FRONT,
    GL_FRONT_AND_BACK,
    GL_PHONG_REFLECTION_GLFIXED,
    GL_SPECULAR,
)
from glfixed.frame import RenderState


def safe_pow(x: np.ndarray, e: float) -> np.ndarray:
    """x ** e for x >= 0 with GL's convention 0 ** 0 = 1 (GLSL's pow is undefined there)."""
    if e == 0.0:
        return np.ones_like(x)
    return np.power(np.maximum(x, 0.0), e)


def normalize(v: np.ndarray) -> np.ndarray:
    """Unit vectors along the last axis; zero vectors stay zero."""
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0.0)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i->...", a, b)


def _tracks(state: RenderState, back: bool) -> bool:
    if not state.color_material:
        return False
    face = state.color_material_face
    return face == GL_FRONT_AND_BACK or face == (GL_BACK if back else GL_FRONT)


def material_arrays(
    state: RenderState, color: np.ndarray, back: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per-point (ambient, diffuse, specular, emission), each (N, 4), with COLOR_MATERIAL applied."""
    mat = state.material(back)
    n = len(color)
    props = {
        GL_AMBIENT: np.broadcast_to(np.asarray(mat.ambient, np.float64), (n, 4)),
        GL_DIFFUSE: np.broadcast_to(np.asarray(mat.diffuse, np.float64), (n, 4)),
        GL_SPECULAR: np.broadcast_to(np.asarray(mat.specular, np.float64), (n, 4)),
        GL_EMISSION: np.broadcast_to(np.asarray(mat.emission, np.float64), (n, 4)),
    }
    if _tracks(state, back):
        mode = state.color_material_mode
        tracked = (GL_AMBIENT, GL_DIFFUSE) if mode == GL_AMBIENT_AND_DIFFUSE else (mode,)
        for prop in tracked:
            props[prop] = color
    return props[GL_AMBIENT], props[GL_DIFFUSE], props[GL_SPECULAR], props[GL_EMISSION]


def light(
    state: RenderState,
    eye: np.ndarray,
    normal: np.ndarray,
    color: np.ndarray,
    back: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Evaluate the lighting equation.

    Args:
        state: the draw's render state (lights, light model, materials).
        eye: (N, 3) eye-space positions (already divided by w).
        normal: (N, 3) eye-space normals, used as given (GL does not renormalise
            unless GL_NORMALIZE); for the back face pass the front normal: it is
            negated here.
        color: (N, 4) vertex colours (for COLOR_MATERIAL).
        back: light with the back material and the negated normal.

    Returns:
        (primary (N, 4), secondary (N, 3)), each clamped to [0, 1].  The
        secondary colour holds the specular sum when the light model's colour
        control is SEPARATE_SPECULAR_COLOR and is zero otherwise.
    """
    eye = np.asarray(eye, np.float64)
    n = -np.asarray(normal, np.float64) if back else np.asarray(normal, np.float64)
    color = np.asarray(color, np.float64)
    count = len(eye)
    amb, dif, spe, emi = material_arrays(state, color, back)
    shininess = float(state.material(back).shininess)
    phong = state.specular_model == GL_PHONG_REFLECTION_GLFIXED

    if state.local_viewer:
        to_viewer = normalize(-eye)
    else:
        to_viewer = np.broadcast_to(np.array([0.0, 0.0, 1.0]), (count, 3))

    ambient_diffuse = emi[:, :3] + amb[:, :3] * np.asarray(state.light_model_ambient[:3], np.float64)
    specular = np.zeros((count, 3))
    for lt in state.lights:
        if not lt.enabled:
            continue
        pos = np.asarray(lt.position, np.float64)
        if pos[3] == 0.0:
            vp = np.broadcast_to(normalize(pos[:3]), (count, 3))
            factor = np.ones(count)
        else:
            to_light = pos[:3] / pos[3] - eye
            dist = np.linalg.norm(to_light, axis=-1)
            vp = normalize(to_light)
            factor = 1.0 / (
                lt.constant_attenuation
                + lt.linear_attenuation * dist
                + lt.quadratic_attenuation * dist * dist
            )
        if lt.spot_cutoff != 180.0:
            sd = normalize(np.asarray(lt.spot_direction, np.float64))
            s = _dot(-vp, sd)
            inside = s >= math.cos(math.radians(lt.spot_cutoff))
            factor = factor * np.where(inside, safe_pow(s, float(lt.spot_exponent)), 0.0)

        n_dot_l = _dot(n, vp)
        if phong:
            refl = 2.0 * n_dot_l[:, None] * n - vp
            x = _dot(refl, to_viewer)
        else:
            x = _dot(n, normalize(vp + to_viewer))
        spec_term = np.where(n_dot_l > 0.0, safe_pow(np.maximum(x, 0.0), shininess), 0.0)

        f = factor[:, None]
        ambient_diffuse += f * (
            amb[:, :3] * np.asarray(lt.ambient[:3], np.float64)
            + np.maximum(n_dot_l, 0.0)[:, None] * dif[:, :3] * np.asarray(lt.diffuse[:3], np.float64)
        )
        specular += f * spec_term[:, None] * spe[:, :3] * np.asarray(lt.specular[:3], np.float64)

    primary = np.empty((count, 4))
    if state.separate_specular:
        primary[:, :3] = ambient_diffuse
        secondary = np.clip(specular, 0.0, 1.0)
    else:
        primary[:, :3] = ambient_diffuse + specular
        secondary = np.zeros((count, 3))
    primary[:, 3] = dif[:, 3]
    return np.clip(primary, 0.0, 1.0), secondary
