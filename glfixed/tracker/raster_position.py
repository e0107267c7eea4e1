"""The current raster position (GL 2.1 section 2.13): glRasterPos and glWindowPos.

glRasterPos treats its point like a vertex: modelview, projection, the view
volume test (a point outside makes the position invalid, and glBitmap,
glDrawPixels and glCopyPixels then draw nothing), the perspective divide and the
viewport.  Its colour is the current colour, or the lit front colour when
lighting is on; each texture unit's coordinates go through that unit's texgen and
texture matrix; its distance is the eye-space distance to the point, or the current
fog coordinate when GL_FOG_COORD_SRC is GL_FOG_COORD.  glWindowPos (GL 1.4) sets
window coordinates directly, always valid, with the current colour and texture
coordinates and distance 0 (the fog coordinate under GL_FOG_COORD).  An invalid
glRasterPos changes only the valid bit (the other values keep what they were, as on
Mesa).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glfixed.constants import GL_EYE_LINEAR, GL_NORMAL_MAP, GL_OBJECT_LINEAR, GL_REFLECTION_MAP, GL_SPHERE_MAP
from glfixed.frame import RasterFragment, RenderState, TexGenState
from glfixed.tracker.raster_lighting import light_point

Color = tuple[float, float, float, float]
Vec4 = tuple[float, float, float, float]


@dataclass
class RasterPosition:
    """GL_CURRENT_RASTER_POSITION (window x, y, z and clip w), _VALID, _COLOR,
    _SECONDARY_COLOR, _TEXTURE_COORDS and _DISTANCE, with GL's initial values."""

    position: Vec4 = (0.0, 0.0, 0.0, 1.0)
    valid: bool = True
    color: Color = (1.0, 1.0, 1.0, 1.0)
    secondary_color: Color = (0.0, 0.0, 0.0, 1.0)
    texcoord: Vec4 = (0.0, 0.0, 0.0, 1.0)
    distance: float = 0.0
    #: the texture coordinates of units 1, 2, ... (unit 0's are ``texcoord``)
    texcoords: tuple[Vec4, ...] = ()

    def unit_texcoord(self, unit: int) -> Vec4:
        if unit == 0:
            return self.texcoord
        return self.texcoords[unit - 1] if unit - 1 < len(self.texcoords) else (0.0, 0.0, 0.0, 1.0)

    def fragment(self, z: float | None = None) -> RasterFragment:
        """The data the fragments of a pixel rectangle or bitmap take from here."""
        return RasterFragment(z=self.position[2] if z is None else z, color=self.color,
                              texcoord=self.texcoord, fog_coord=self.distance, texcoords=self.texcoords)

    def copy(self) -> RasterPosition:
        return RasterPosition(self.position, self.valid, self.color, self.secondary_color, self.texcoord,
                              self.distance, self.texcoords)


def _clamp_color(c) -> Color:
    return tuple(float(v) for v in np.clip(np.asarray(c, np.float64), 0.0, 1.0))


def _normal_eye(modelview: np.ndarray, normal, state: RenderState) -> np.ndarray:
    """The current normal in eye space as GL uses it for lighting (section 2.11.3)."""
    m3 = modelview[:3, :3]
    try:
        inverse = np.linalg.inv(m3)
    except np.linalg.LinAlgError:
        inverse = np.linalg.pinv(m3)
    n = np.asarray(normal, np.float64) @ inverse
    if state.normalize:
        length = float(np.linalg.norm(n))
        return n / length if length > 0.0 else n
    if state.rescale_normal:
        row = float(np.linalg.norm(inverse[2, :]))
        if row > 0.0:
            n = n / row
    return n


def _texgen(texgen: tuple[TexGenState, ...], texcoord: np.ndarray, obj: np.ndarray, eye: np.ndarray,
            normal: np.ndarray) -> np.ndarray:
    """Texture coordinate generation (GL 2.1 section 2.12.4) of the coordinates enabled."""
    out = texcoord.copy()
    u = eye[:3] / eye[3] if eye[3] != 0.0 else eye[:3]
    length = float(np.linalg.norm(u))
    u = u / length if length > 0.0 else u
    r = u - 2.0 * normal * float(np.dot(normal, u))  # the reflection vector
    for c, gen in enumerate(texgen):
        if not gen.enabled:
            continue
        if gen.mode == GL_OBJECT_LINEAR:
            out[c] = float(np.dot(gen.object_plane, obj))
        elif gen.mode == GL_EYE_LINEAR:
            out[c] = float(np.dot(gen.eye_plane, eye))
        elif gen.mode == GL_SPHERE_MAP:
            m = 2.0 * float(np.sqrt(r[0] ** 2 + r[1] ** 2 + (r[2] + 1.0) ** 2))
            out[c] = r[c] / m + 0.5 if m > 0.0 else 0.5
        elif gen.mode == GL_REFLECTION_MAP:
            out[c] = r[c]
        elif gen.mode == GL_NORMAL_MAP:
            out[c] = normal[c]
    return out


def inside_view_volume(clip: np.ndarray) -> bool:
    """GL's clip test for a point: -w <= x, y, z <= w."""
    w = clip[3]
    return bool(np.all(clip[:3] >= -w) and np.all(clip[:3] <= w))


def raster_pos(
    current: RasterPosition,
    obj,
    state: RenderState,
    modelview: np.ndarray,
    projection: np.ndarray,
    units: list[tuple[Vec4, tuple[TexGenState, ...], np.ndarray]],
    depth_range: tuple[float, float],
    color,
    normal,
    fog_coord: float | None = None,
    clip_planes_accept=lambda eye: True,
) -> RasterPosition:
    """The raster position glRasterPos4(obj) gives, from the state current now.

    ``units`` holds each texture unit's current texture coordinates, texgen and texture
    matrix; ``fog_coord`` is the current fog coordinate when GL_FOG_COORD_SRC is
    GL_FOG_COORD (it is then the raster distance).  ``clip_planes_accept(eye)`` tells
    whether the eye-space point lies inside the enabled user clip planes (the hook for
    GL_CLIP_PLANEi; all inside by default).
    """
    obj = np.asarray(obj, np.float64)
    eye = np.asarray(modelview, np.float64) @ obj
    clip = np.asarray(projection, np.float64) @ eye
    if not (clip[3] != 0.0 and inside_view_volume(clip) and clip_planes_accept(eye)):
        out = current.copy()
        out.valid = False
        return out
    ndc = clip[:3] / clip[3]
    vx, vy, vw, vh = state.viewport
    near, far = depth_range
    window = (vx + (ndc[0] + 1.0) * vw / 2.0, vy + (ndc[1] + 1.0) * vh / 2.0,
              near + (ndc[2] + 1.0) * (far - near) / 2.0, float(clip[3]))
    n_eye = _normal_eye(np.asarray(modelview, np.float64), normal, state)
    if state.lighting:
        p = eye[:3] / eye[3] if eye[3] != 0.0 else eye[:3]
        primary, secondary = light_point(state, p, n_eye, color)
    else:
        primary, secondary = _clamp_color(color), (0.0, 0.0, 0.0, 1.0)
    texcoords = []
    for texcoord, texgen, matrix in units:
        tc = np.asarray(texcoord, np.float64)
        if texgen:
            tc = _texgen(texgen, tc, obj, eye, n_eye)
        texcoords.append(tuple(float(v) for v in np.asarray(matrix, np.float64) @ tc))
    distance = float(np.linalg.norm(eye[:3])) if fog_coord is None else float(fog_coord)
    return RasterPosition(
        position=tuple(float(v) for v in window), valid=True, color=primary, secondary_color=secondary,
        texcoord=texcoords[0], distance=distance, texcoords=tuple(texcoords[1:]))


def window_pos(x: float, y: float, z: float, depth_range: tuple[float, float], color, texcoords,
               fog_coord: float | None = None) -> RasterPosition:
    """glWindowPos3(x, y, z): window coordinates as given, z clamped to [0, 1] and
    mapped into the depth range; the current colour and every unit's texture coordinates;
    distance 0, or ``fog_coord`` (the current one under GL_FOG_COORD)."""
    near, far = depth_range
    depth = near + min(max(float(z), 0.0), 1.0) * (far - near)
    texcoords = [tuple(float(v) for v in tc) for tc in texcoords]
    return RasterPosition(
        position=(float(x), float(y), depth, 1.0), valid=True, color=_clamp_color(color),
        secondary_color=(0.0, 0.0, 0.0, 1.0), texcoord=texcoords[0],
        distance=0.0 if fog_coord is None else float(fog_coord), texcoords=tuple(texcoords[1:]))
