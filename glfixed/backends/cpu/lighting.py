"""The fixed-function lighting equation (GL 2.1 section 2.14.1), vectorised in numpy.

Written from the specification, independently of the GLSL shaders: this is the
reference the shaders are checked against.  Works on any number of points (the
vertices of a draw, or the fragments of a per-fragment-lit draw).  :func:`light_terms`
evaluates it term by term (the renderer sums them through :func:`light`; the pixel
inspector, :mod:`glfixed.lab.inspector`, shows them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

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


@dataclass
class LightTerms:
    """One light's share of the lighting equation at N points (GL 2.1 eq. 2.1's sum term).

    ``ambient``, ``diffuse`` and ``specular`` already include ``attenuation * spot``;
    the vectors are eye-space unit vectors (``l`` towards the light, ``v`` towards the
    viewer, ``half`` = normalize(l + v), ``reflection`` = 2(l.n)n - l)."""

    index: int
    attenuation: np.ndarray  # (N,)
    spot: np.ndarray  # (N,)
    l: np.ndarray  # (N, 3)
    half: np.ndarray  # (N, 3)
    reflection: np.ndarray  # (N, 3)
    n_dot_l: np.ndarray  # (N,) unclamped
    specular_base: np.ndarray  # (N,) n.h (Blinn) or r.v (Phong), unclamped
    specular_factor: np.ndarray  # (N,) max(base, 0)^s where n.l > 0, else 0
    ambient: np.ndarray  # (N, 3)
    diffuse: np.ndarray  # (N, 3)
    specular: np.ndarray  # (N, 3)


@dataclass
class LightingTerms:
    """Every term of the lighting equation at N points, and the colours they sum to."""

    back: bool
    phong: bool
    shininess: float
    separate_specular: bool
    n: np.ndarray  # (N, 3) the normal used (negated for the back face)
    v: np.ndarray  # (N, 3) towards the viewer
    material: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]  # ambient, diffuse, specular, emission (N, 4)
    emission: np.ndarray  # (N, 3)
    global_ambient: np.ndarray  # (N, 3) a_cm * a_cs
    lights: list[LightTerms]
    ambient_diffuse: np.ndarray  # (N, 3) emission + global ambient + the lights' ambient and diffuse
    specular: np.ndarray  # (N, 3) the lights' specular sum
    alpha: np.ndarray  # (N,) the diffuse material's alpha

    def colors(self) -> tuple[np.ndarray, np.ndarray]:
        """(primary (N, 4), secondary (N, 3)) clamped to [0, 1], as :func:`light` returns them."""
        primary = np.empty((len(self.alpha), 4))
        if self.separate_specular:
            primary[:, :3] = self.ambient_diffuse
            secondary = np.clip(self.specular, 0.0, 1.0)
        else:
            primary[:, :3] = self.ambient_diffuse + self.specular
            secondary = np.zeros_like(self.specular)
        primary[:, 3] = self.alpha
        return np.clip(primary, 0.0, 1.0), secondary


def light_terms(
    state: RenderState,
    eye: np.ndarray,
    normal: np.ndarray,
    color: np.ndarray,
    back: bool = False,
) -> LightingTerms:
    """The lighting equation term by term (arguments as :func:`light`'s)."""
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

    emission = np.array(emi[:, :3])
    global_ambient = amb[:, :3] * np.asarray(state.light_model_ambient[:3], np.float64)
    ambient_diffuse = emission + global_ambient
    specular = np.zeros((count, 3))
    terms = []
    for index, lt in enumerate(state.lights):
        if not lt.enabled:
            continue
        pos = np.asarray(lt.position, np.float64)
        if pos[3] == 0.0:
            vp = np.broadcast_to(normalize(pos[:3]), (count, 3))
            attenuation = np.ones(count)
        else:
            to_light = pos[:3] / pos[3] - eye
            dist = np.linalg.norm(to_light, axis=-1)
            vp = normalize(to_light)
            attenuation = 1.0 / (
                lt.constant_attenuation
                + lt.linear_attenuation * dist
                + lt.quadratic_attenuation * dist * dist
            )
        spot = np.ones(count)
        if lt.spot_cutoff != 180.0:
            sd = normalize(np.asarray(lt.spot_direction, np.float64))
            s = _dot(-vp, sd)
            inside = s >= math.cos(math.radians(lt.spot_cutoff))
            spot = np.where(inside, safe_pow(s, float(lt.spot_exponent)), 0.0)
        factor = attenuation * spot

        n_dot_l = _dot(n, vp)
        refl = 2.0 * n_dot_l[:, None] * n - vp
        half = normalize(vp + to_viewer)
        x = _dot(refl, to_viewer) if phong else _dot(n, half)
        spec_term = np.where(n_dot_l > 0.0, safe_pow(np.maximum(x, 0.0), shininess), 0.0)

        f = factor[:, None]
        ambient = f * amb[:, :3] * np.asarray(lt.ambient[:3], np.float64)
        diffuse = f * np.maximum(n_dot_l, 0.0)[:, None] * dif[:, :3] * np.asarray(lt.diffuse[:3], np.float64)
        spec = f * spec_term[:, None] * spe[:, :3] * np.asarray(lt.specular[:3], np.float64)
        ambient_diffuse += ambient + diffuse
        specular += spec
        terms.append(LightTerms(index, attenuation, spot, np.array(vp), half, refl, n_dot_l, x, spec_term,
                                ambient, diffuse, spec))
    return LightingTerms(back, phong, shininess, state.separate_specular, n, np.array(to_viewer),
                         (amb, dif, spe, emi), emission, global_ambient, terms, ambient_diffuse, specular,
                         np.array(dif[:, 3]))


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
        control is SEPARATE_SPECULAR_COLOR and is zero otherwise.  The terms they
        are summed from are :func:`light_terms`'s (the pixel inspector shows them).
    """
    return light_terms(state, eye, normal, color, back).colors()
