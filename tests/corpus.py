"""The scene corpus: small scenes that together touch every lighting state of
SEMANTICS.md sections 1-3, written as plain ``glfixed.gl`` / ``glu`` / ``glut``
calls, the way a user's program would issue them.

Each scene is a function ``scene(shading)``: it sets up the view, clears to
(0, 0, 0, 0) -- so coverage is ``alpha != 0``; every scene draws alpha 1 --
and draws.  ``shading`` is the shade model for scenes that do not test one
themselves (``fixed_shading``); the corpus test draws those both per vertex
(``GL_SMOOTH``) and per fragment (``GL_PER_FRAGMENT_GLFIXED``).

Geometry stays inside the view volume unless a scene says otherwise.  Lights
are given under an identity modelview (so their positions are eye-space
coordinates) and the objects then move to z = -4, in front of the eye.

``mesa_quirk`` names a measured Mesa deviation from the spec
(SEMANTICS.md section 3): such a scene is compared with the CPU reference
only, never with Mesa.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluCylinder, gluDeleteQuadric, gluLookAt, gluNewQuadric, gluPerspective, gluSphere
from glfixed.glut.shapes import glutSolidSphere, glutSolidTeapot, glutSolidTorus

#: image size of the corpus test (square)
SIZE = 96
#: the objects' eye-space depth
DEPTH = 4.0


@dataclass(frozen=True)
class Scene:
    name: str
    fn: Callable[[int], None]
    #: what the scene covers, for the test report
    covers: str
    #: the scene sets its own shade model (no per-fragment variant)
    fixed_shading: bool = False
    #: a measured Mesa quirk that makes Mesa's image differ from the spec here
    mesa_quirk: str | None = None


SCENES: dict[str, Scene] = {}


def scene(name: str, covers: str, fixed_shading: bool = False, mesa_quirk: str | None = None):
    def register(fn: Callable[[int], None]) -> Callable[[int], None]:
        if name in SCENES:
            raise ValueError(f"duplicate scene {name}")
        SCENES[name] = Scene(name, fn, covers, fixed_shading, mesa_quirk)
        return fn

    return register


# -- building blocks -----------------------------------------------------------


def view(shading: int, extent: float = 1.2, depth_test: bool = True) -> None:
    """Ortho view of [-extent, extent]^2 looking down -z, cleared, identity modelview."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-extent, extent, -extent, extent, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glShadeModel(shading)
    if depth_test:
        glEnable(GL_DEPTH_TEST)


def perspective_view(shading: int) -> None:
    """A frustum (for scenes where the view direction should vary over the image)."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glShadeModel(shading)
    glEnable(GL_DEPTH_TEST)


def place() -> None:
    """Move what follows in front of the eye."""
    glTranslatef(0.0, 0.0, -DEPTH)


_LIGHT_PARAMS = {
    "ambient": GL_AMBIENT, "diffuse": GL_DIFFUSE, "specular": GL_SPECULAR, "position": GL_POSITION,
    "spot_direction": GL_SPOT_DIRECTION, "spot_exponent": GL_SPOT_EXPONENT, "spot_cutoff": GL_SPOT_CUTOFF,
    "kc": GL_CONSTANT_ATTENUATION, "kl": GL_LINEAR_ATTENUATION, "kq": GL_QUADRATIC_ATTENUATION,
}
_MATERIAL_PARAMS = {
    "ambient": GL_AMBIENT, "diffuse": GL_DIFFUSE, "specular": GL_SPECULAR, "emission": GL_EMISSION,
    "ambient_and_diffuse": GL_AMBIENT_AND_DIFFUSE,
}


def light(index: int = 0, **params) -> None:
    """Enable GL_LIGHT<index> and set the given parameters (names as in ``_LIGHT_PARAMS``)."""
    glEnable(GL_LIGHT0 + index)
    for key, value in params.items():
        if isinstance(value, (int, float)):
            glLightf(GL_LIGHT0 + index, _LIGHT_PARAMS[key], float(value))
        else:
            glLightfv(GL_LIGHT0 + index, _LIGHT_PARAMS[key], value)


def material(face: int = GL_FRONT_AND_BACK, **params) -> None:
    for key, value in params.items():
        if key == "shininess":
            glMaterialf(face, GL_SHININESS, float(value))
        else:
            glMaterialfv(face, _MATERIAL_PARAMS[key], value)


def lit() -> None:
    glEnable(GL_LIGHTING)


def sphere(radius: float = 0.9, slices: int = 24, stacks: int = 16) -> None:
    quad = gluNewQuadric()
    gluSphere(quad, radius, slices, stacks)
    gluDeleteQuadric(quad)


def grid(n: int = 12, half: float = 1.0, normal=(0.0, 0.0, 1.0), colors: bool = False) -> None:
    """An n x n grid of triangles in the z = 0 plane, counter-clockwise seen from +z."""
    glBegin(GL_TRIANGLES)
    step = 2 * half / n
    glNormal3f(*normal)
    for i in range(n):
        for j in range(n):
            x0, y0 = -half + i * step, -half + j * step
            corners = [(x0, y0), (x0 + step, y0), (x0 + step, y0 + step), (x0, y0 + step)]
            for a, b, c in ((0, 1, 2), (0, 2, 3)):
                for k in (a, b, c):
                    x, y = corners[k]
                    if colors:
                        glColor4f(*rainbow(x, y))
                    glVertex3f(x, y, 0.0)
    glEnd()


def rainbow(x: float, y: float) -> tuple[float, float, float, float]:
    """A smooth colour field over [-1, 1]^2 (alpha 1)."""
    return (0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 - 0.25 * (x + y), 1.0)


def colored_sphere(radius: float = 0.9, slices: int = 24, stacks: int = 16) -> None:
    """A sphere through glBegin(GL_TRIANGLES) with a colour per vertex (for colour material)."""
    glBegin(GL_TRIANGLES)
    for i in range(stacks):
        for j in range(slices):
            quad = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            for tri in ((0, 1, 2), (0, 2, 3)):
                for k in tri:
                    a, b = quad[k]
                    theta = math.pi * a / stacks
                    phi = 2 * math.pi * b / slices
                    n = (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))
                    glColor4f(*rainbow(n[0], n[1]))
                    glNormal3f(*n)
                    glVertex3f(radius * n[0], radius * n[1], radius * n[2])
    glEnd()


SHINY = dict(specular=(1.0, 1.0, 1.0, 1.0), shininess=40.0)


# -- each light parameter ----------------------------------------------------------


@scene("default_light0", "GL defaults: LIGHT0 directional (0,0,1,0), default material and model ambient")
def default_light0(shading):
    view(shading)
    lit()
    light(0)
    place()
    sphere()


@scene("light_ambient", "light ambient colour (a_cm * a_cli) with diffuse off")
def light_ambient(shading):
    view(shading)
    lit()
    light(0, ambient=(0.9, 0.4, 0.1, 1.0), diffuse=(0.0, 0.0, 0.0, 1.0), position=(1.0, 1.0, 1.0, 0.0))
    material(ambient=(0.8, 0.8, 0.8, 1.0))
    place()
    sphere()


@scene("light_diffuse", "coloured diffuse light, directional from the upper left")
def light_diffuse(shading):
    view(shading)
    lit()
    light(0, diffuse=(1.0, 0.5, 0.2, 1.0), position=(-1.0, 1.0, 0.5, 0.0))
    place()
    sphere()


@scene("light_specular", "coloured specular light and material, shininess 40 (Blinn half vector)")
def light_specular(shading):
    view(shading)
    lit()
    light(0, diffuse=(0.4, 0.4, 0.4, 1.0), specular=(0.2, 0.6, 1.0, 1.0), position=(1.0, 1.0, 1.0, 0.0))
    material(specular=(1.0, 0.9, 0.8, 1.0), shininess=40.0)
    place()
    sphere()


@scene("light_directional", "directional light (w = 0) from the lower right, with specular")
def light_directional(shading):
    view(shading)
    lit()
    light(0, position=(1.0, -0.7, 0.6, 0.0))
    material(**SHINY)
    place()
    sphere()


@scene("light_positional", "positional light (w = 1) close to the sphere: VP varies per vertex")
def light_positional(shading):
    view(shading)
    lit()
    light(0, position=(0.8, 0.8, -2.2, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(**SHINY)
    place()
    sphere()


@scene("light_positional_w2", "positional light with w = 2 (the light sits at xyz / w)")
def light_positional_w2(shading):
    view(shading)
    lit()
    light(0, position=(-1.6, 1.6, -4.4, 2.0), kl=0.3)
    material(**SHINY)
    place()
    sphere()


@scene("light_under_modelview", "glLight(POSITION) takes the modelview at the call; later changes do not move it")
def light_under_modelview(shading):
    view(shading)
    lit()
    glPushMatrix()
    glRotatef(70.0, 0.0, 1.0, 0.0)  # turns (0, 0, 1, 0) to the +x side
    light(0, position=(0.0, 0.0, 1.0, 0.0), spot_direction=(0.0, 0.0, -1.0))
    glPopMatrix()
    place()
    glRotatef(-40.0, 1.0, 0.0, 0.0)  # must not move the light
    sphere()


@scene("spot_cutoff", "spotlight: cutoff 15 degrees, exponent 0, on a plane (sharp cone edge)")
def spot_cutoff(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, -1.5, 1.0), spot_direction=(0.0, 0.0, -1.0), spot_cutoff=15.0)
    place()
    grid(24)


@scene("spot_exponent", "spotlight: cutoff 70, exponent 12, on a plane (smooth falloff)")
def spot_exponent(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, -2.0, 1.0), spot_direction=(0.0, 0.0, -1.0), spot_cutoff=70.0, spot_exponent=12.0)
    place()
    grid(16)


@scene("spot_direction", "spotlight aimed off axis, on a sphere with specular")
def spot_direction(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, 0.0, 1.0), spot_direction=(0.25, 0.2, -1.0), spot_cutoff=15.0,
          spot_exponent=2.0, specular=(1.0, 1.0, 1.0, 1.0))
    material(**SHINY)
    place()
    sphere()


@scene("spot_on_directional", "a spot cone on a directional light applies too (piglit infinite-spot-light)")
def spot_on_directional(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, 1.0, 0.0), spot_direction=(0.2, 0.0, -1.0), spot_cutoff=30.0, spot_exponent=4.0)
    place()
    sphere()


@scene("attenuation_constant", "constant attenuation kc = 2.5 on a positional light")
def attenuation_constant(shading):
    view(shading)
    lit()
    light(0, position=(0.5, 0.5, -1.0, 1.0), kc=2.5)
    place()
    sphere()


@scene("attenuation_linear", "linear attenuation kl = 0.6 (kc = 0.2)")
def attenuation_linear(shading):
    view(shading)
    lit()
    light(0, position=(-0.6, 0.4, -2.0, 1.0), kc=0.2, kl=0.6)
    place()
    sphere()


@scene("attenuation_quadratic", "quadratic attenuation kq = 0.8 (kc = 0.1), with specular")
def attenuation_quadratic(shading):
    view(shading)
    lit()
    light(0, position=(0.7, -0.3, -2.3, 1.0), kc=0.1, kq=0.8, specular=(1.0, 1.0, 1.0, 1.0))
    material(**SHINY)
    place()
    sphere()


@scene("attenuation_scales_ambient", "attenuation scales the light's ambient term (no diffuse)")
def attenuation_scales_ambient(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, -2.0, 1.0), ambient=(1.0, 1.0, 1.0, 1.0), diffuse=(0.0, 0.0, 0.0, 1.0),
          kc=0.5, kl=0.4, kq=0.3)
    material(ambient=(0.9, 0.7, 0.5, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    place()
    grid(16)


@scene("spot_scales_ambient", "the spot factor scales the light's ambient term")
def spot_scales_ambient(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, -1.5, 1.0), spot_direction=(0.0, 0.0, -1.0), spot_cutoff=40.0,
          spot_exponent=3.0, ambient=(0.8, 0.8, 0.8, 1.0), diffuse=(0.0, 0.0, 0.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    material(ambient=(1.0, 0.6, 0.3, 1.0))
    place()
    grid(16)


# -- light model ----------------------------------------------------------------


@scene("light_model_ambient", "scene ambient (a_cm * a_cs) and material emission, no lights on")
def light_model_ambient(shading):
    view(shading)
    lit()
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.6, 0.3, 0.9, 1.0))
    material(ambient=(0.9, 0.9, 0.5, 1.0), emission=(0.1, 0.2, 0.0, 1.0))
    place()
    sphere()


@scene("local_viewer", "GL_LIGHT_MODEL_LOCAL_VIEWER: the half vector uses the direction to the eye")
def local_viewer(shading):
    perspective_view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    light(0, position=(0.0, 0.5, 1.0, 0.0), diffuse=(0.3, 0.3, 0.3, 1.0))
    material(specular=(0.7, 0.7, 0.7, 1.0), shininess=40.0)
    place()
    grid(16, half=1.4)


@scene("infinite_viewer", "the same plane without local viewer: a uniform highlight")
def infinite_viewer(shading):
    perspective_view(shading)
    lit()
    light(0, position=(0.0, 0.5, 1.0, 0.0), diffuse=(0.3, 0.3, 0.3, 1.0))
    material(specular=(0.7, 0.7, 0.7, 1.0), shininess=40.0)
    place()
    grid(16, half=1.4)


def _open_cylinder() -> None:
    """An uncapped cylinder tilted so that its inside (back faces) shows."""
    glRotatef(-55.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 1.0, 0.0)
    glTranslatef(0.0, 0.0, -0.7)
    quad = gluNewQuadric()
    gluCylinder(quad, 0.6, 0.6, 1.4, 24, 6)
    gluDeleteQuadric(quad)


@scene("two_side", "GL_LIGHT_MODEL_TWO_SIDE: back faces lit with -n and the BACK material")
def two_side(shading):
    view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    light(0, position=(0.3, 0.6, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(GL_FRONT, diffuse=(0.9, 0.5, 0.2, 1.0), specular=(1.0, 1.0, 1.0, 1.0), shininess=30.0)
    material(GL_BACK, diffuse=(0.2, 0.5, 0.9, 1.0), ambient=(0.1, 0.3, 0.1, 1.0), emission=(0.05, 0.0, 0.1, 1.0),
             specular=(0.5, 1.0, 0.5, 1.0), shininess=10.0)
    place()
    _open_cylinder()


@scene("one_side_back_faces", "two side off: back faces use the FRONT material and the unflipped normal")
def one_side_back_faces(shading):
    view(shading)
    lit()
    light(0, position=(0.3, 0.6, 1.0, 0.0))
    material(GL_FRONT, diffuse=(0.9, 0.5, 0.2, 1.0))
    material(GL_BACK, diffuse=(0.2, 0.5, 0.9, 1.0))  # unused without two side
    place()
    _open_cylinder()


@scene("separate_specular", "GL_SEPARATE_SPECULAR_COLOR: specular added after a MODULATE texture")
def separate_specular(shading):
    view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    light(0, position=(0.6, 0.6, 1.0, 0.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=15.0)
    _checker_texture()
    place()
    _textured_grid()


@scene("single_color_textured", "GL_SINGLE_COLOR: the same scene, the specular is modulated by the texture")
def single_color_textured(shading):
    view(shading)
    lit()
    light(0, position=(0.6, 0.6, 1.0, 0.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=15.0)
    _checker_texture()
    place()
    _textured_grid()


def _checker_texture() -> None:
    texels = np.zeros((8, 8, 3), np.uint8)
    for i in range(8):
        for j in range(8):
            texels[i, j] = (200, 60, 40) if (i + j) % 2 else (40, 90, 200)
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.tobytes())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)


def _textured_grid(n: int = 12) -> None:
    glBegin(GL_TRIANGLES)
    step = 2.0 / n
    for i in range(n):
        for j in range(n):
            x0, y0 = -1.0 + i * step, -1.0 + j * step
            corners = [(x0, y0), (x0 + step, y0), (x0 + step, y0 + step), (x0, y0 + step)]
            for tri in ((0, 1, 2), (0, 2, 3)):
                for k in tri:
                    x, y = corners[k]
                    # a bowl of normals so the highlight is a spot, not the whole plane
                    n_ = np.array([x * 0.6, y * 0.6, 1.0])
                    glNormal3f(*(n_ / np.linalg.norm(n_)))
                    glTexCoord2f((x + 1) / 2, (y + 1) / 2)
                    glVertex3f(x, y, 0.0)
    glEnd()


# -- materials -----------------------------------------------------------------


@scene("material_emission", "material emission e_cm adds to everything")
def material_emission(shading):
    view(shading)
    lit()
    light(0, position=(1.0, 0.5, 1.0, 0.0), diffuse=(0.5, 0.5, 0.5, 1.0))
    material(emission=(0.3, 0.1, 0.0, 1.0))
    place()
    sphere()


@scene("material_shininess_128", "shininess 128, the largest: a pin-point highlight")
def material_shininess_128(shading):
    view(shading)
    lit()
    light(0, position=(0.5, 0.5, 1.0, 0.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=128.0)
    place()
    sphere(slices=32, stacks=24)


@scene("material_shininess_0_directional",
       "shininess 0 with a directional light: n.h^0 = 1 wherever n.L > 0 (no Mesa quirk here)")
def material_shininess_0_directional(shading):
    view(shading)
    lit()
    light(0, position=(1.0, 0.0, 1.0, 0.0), diffuse=(0.4, 0.4, 0.4, 1.0), specular=(0.3, 0.3, 0.3, 1.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=0.0)
    place()
    sphere()


@scene("material_front_back", "glMaterial GL_FRONT and GL_BACK separately, seen with two-side lighting")
def material_front_back(shading):
    view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    light(0, position=(0.0, 0.0, 1.0, 0.0))
    material(GL_FRONT, ambient=(0.3, 0.0, 0.0, 1.0), diffuse=(1.0, 0.2, 0.2, 1.0))
    material(GL_BACK, ambient=(0.0, 0.0, 0.3, 1.0), diffuse=(0.2, 0.2, 1.0, 1.0))
    place()
    glRotatef(50.0, 0.0, 1.0, 0.0)
    # left half faces +z; the right half is wound clockwise (its back faces the eye)
    # with its normal away from the eye, so two-side lighting turns it to the light
    glBegin(GL_TRIANGLES)
    for x0, cw in ((-1.0, False), (0.0, True)):
        glNormal3f(0.0, 0.0, -1.0 if cw else 1.0)
        tris = [((x0, -1.0), (x0 + 1.0, -1.0), (x0 + 1.0, 1.0)), ((x0, -1.0), (x0 + 1.0, 1.0), (x0, 1.0))]
        for tri in tris:
            for x, y in (reversed(tri) if cw else tri):
                glVertex3f(x, y, 0.0)
    glEnd()


# -- colour material -------------------------------------------------------------


def _color_material(mode: int, face: int = GL_FRONT_AND_BACK) -> None:
    glColorMaterial(face, mode)
    glEnable(GL_COLOR_MATERIAL)


for _mode, _name in (
    (GL_EMISSION, "emission"),
    (GL_AMBIENT, "ambient"),
    (GL_DIFFUSE, "diffuse"),
    (GL_SPECULAR, "specular"),
    (GL_AMBIENT_AND_DIFFUSE, "ambient_and_diffuse"),
):

    def _cm_scene(shading, mode=_mode):
        view(shading)
        lit()
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
        light(0, position=(0.5, 0.7, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
        material(specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0, emission=(0.05, 0.05, 0.05, 1.0))
        _color_material(mode)
        place()
        colored_sphere()

    scene(f"color_material_{_name}", f"glColorMaterial(GL_FRONT_AND_BACK, GL_{_name.upper()}) with per-vertex colours")(_cm_scene)


def _cm_face_scene(face: int):
    def fn(shading):
        view(shading)
        lit()
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        light(0, position=(0.3, 0.6, 1.0, 0.0))
        material(GL_FRONT, diffuse=(0.8, 0.8, 0.8, 1.0))
        material(GL_BACK, diffuse=(0.3, 0.3, 0.3, 1.0))
        _color_material(GL_AMBIENT_AND_DIFFUSE, face)
        glColor4f(1.0, 0.3, 0.1, 1.0)
        place()
        _open_cylinder()

    return fn


#: measured here (Mesa 22.3.6 llvmpipe, compatibility profile): with
#: glColorMaterial(GL_BACK, ...) alone, Mesa does not update the back material from
#: the per-vertex colour: a back-facing triangle with colour (1, 0.3, 0.1), n.L = 1,
#: no ambient comes out (255, 255, 255) -- the colour current when tracking began --
#: instead of (255, 77, 26), in immediate mode and with colour arrays alike;
#: GL_FRONT_AND_BACK gives the spec's colour
MESA_BACK_COLOR_MATERIAL = (
    "Mesa does not track per-vertex colours into the back material for glColorMaterial(GL_BACK) alone "
    "(measured: immediate mode and arrays alike); GL_FRONT_AND_BACK is right"
)

for _face, _name in ((GL_FRONT, "front"), (GL_BACK, "back"), (GL_FRONT_AND_BACK, "front_and_back")):
    scene(f"color_material_face_{_name}", f"glColorMaterial(GL_{_name.upper()}, GL_AMBIENT_AND_DIFFUSE) with two-side lighting",
          mesa_quirk=MESA_BACK_COLOR_MATERIAL if _face == GL_BACK else None)(
        _cm_face_scene(_face)
    )


@scene("color_material_disabled_keeps_value", "after glDisable(GL_COLOR_MATERIAL) the material keeps the last colour")
def color_material_disabled_keeps_value(shading):
    view(shading)
    lit()
    light(0, position=(0.3, 0.6, 1.0, 0.0))
    _color_material(GL_DIFFUSE)
    glColor4f(0.2, 0.9, 0.3, 1.0)
    glDisable(GL_COLOR_MATERIAL)
    glColor4f(1.0, 0.0, 1.0, 1.0)  # no effect on the material now
    place()
    sphere()


@scene("lighting_off_colors", "lighting disabled: the vertex colours, interpolated")
def lighting_off_colors(shading):
    view(shading)
    place()
    colored_sphere()


# -- normals ------------------------------------------------------------------------


@scene("normalize_nonuniform_scale", "GL_NORMALIZE under a non-uniform scale")
def normalize_nonuniform_scale(shading):
    view(shading)
    lit()
    glEnable(GL_NORMALIZE)
    light(0, position=(0.5, 0.7, 1.0, 0.0))
    material(**SHINY)
    place()
    glScalef(1.2, 0.5, 0.8)
    sphere()


@scene("rescale_normal_uniform_scale", "GL_RESCALE_NORMAL under a uniform scale")
def rescale_normal_uniform_scale(shading):
    view(shading)
    lit()
    glEnable(GL_RESCALE_NORMAL)
    light(0, position=(0.5, 0.7, 1.0, 0.0))
    material(**SHINY)
    place()
    glScalef(0.55, 0.55, 0.55)
    sphere(radius=1.6)


@scene("unnormalized_scaled_normals", "neither NORMALIZE nor RESCALE: scaled normals brighten the sphere (as GL does)")
def unnormalized_scaled_normals(shading):
    view(shading)
    lit()
    light(0, position=(0.5, 0.7, 1.0, 0.0), diffuse=(0.6, 0.6, 0.6, 1.0))
    place()
    glScalef(0.6, 0.6, 0.6)
    sphere(radius=1.5)


@scene("unnormalized_input_normals", "unit-length not required of glNormal: GL_NORMALIZE fixes short normals")
def unnormalized_input_normals(shading):
    view(shading)
    lit()
    glEnable(GL_NORMALIZE)
    light(0, position=(0.5, 0.7, 1.0, 0.0))
    place()
    glBegin(GL_TRIANGLES)
    for tri in (((-1, -1), (1, -1), (1, 1)), ((-1, -1), (1, 1), (-1, 1))):
        for x, y in tri:
            glNormal3f(0.3 * x, 0.3 * y, 0.5)
            glVertex3f(x, y, 0.0)
    glEnd()


# -- shading and specular models --------------------------------------------------------


@scene("flat_sphere", "GL_FLAT: each triangle takes its provoking (last) vertex's colour", fixed_shading=True)
def flat_sphere(shading):
    view(GL_FLAT)
    lit()
    light(0, position=(0.5, 0.7, 1.0, 0.0))
    material(**SHINY)
    place()
    sphere(slices=12, stacks=8)


@scene("per_fragment_sphere", "GL_PER_FRAGMENT_GLFIXED on a coarse sphere with a sharp highlight", fixed_shading=True)
def per_fragment_sphere(shading):
    view(GL_PER_FRAGMENT_GLFIXED)
    lit()
    light(0, position=(0.5, 0.7, 1.0, 0.0))
    light(1, position=(-0.5, -0.5, -2.5, 1.0), diffuse=(0.2, 0.3, 0.9, 1.0), specular=(0.5, 0.5, 1.0, 1.0), kl=0.3)
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=60.0)
    place()
    sphere(slices=10, stacks=6)


@scene("phong_reflection", "GL_LIGHT_MODEL_SPECULAR_GLFIXED = GL_PHONG_REFLECTION_GLFIXED: the book's (r.v)^f")
def phong_reflection(shading):
    view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_SPECULAR_GLFIXED, GL_PHONG_REFLECTION_GLFIXED)
    light(0, position=(0.5, 0.7, 1.0, 0.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=20.0)
    place()
    sphere()


@scene("phong_reflection_local_viewer", "Phong (r.v)^f with a local viewer and a positional light")
def phong_reflection_local_viewer(shading):
    perspective_view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_SPECULAR_GLFIXED, GL_PHONG_REFLECTION_GLFIXED)
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    light(0, position=(0.6, 0.6, -2.5, 1.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=20.0)
    place()
    sphere()


@scene("blinn_explicit", "GL_BLINN_GLFIXED selected explicitly (the GL default)")
def blinn_explicit(shading):
    view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_SPECULAR_GLFIXED, GL_BLINN_GLFIXED)
    light(0, position=(0.5, 0.7, 1.0, 0.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=20.0)
    place()
    sphere()


@scene("eight_lights", "all eight lights: directional, positional, spot, attenuated, coloured")
def eight_lights(shading):
    view(shading)
    lit()
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    colors = [(0.5, 0.1, 0.1), (0.1, 0.5, 0.1), (0.1, 0.1, 0.5), (0.4, 0.4, 0.1),
              (0.1, 0.4, 0.4), (0.4, 0.1, 0.4), (0.3, 0.3, 0.3), (0.2, 0.1, 0.3)]
    for i, (r, g, b) in enumerate(colors):
        angle = 2 * math.pi * i / 8
        x, y = math.cos(angle), math.sin(angle)
        params = dict(diffuse=(r, g, b, 1.0), specular=(r, g, b, 1.0), ambient=(r * 0.1, g * 0.1, b * 0.1, 1.0))
        if i % 4 == 0:
            params["position"] = (x, y, 0.8, 0.0)
        elif i % 4 == 1:
            params.update(position=(1.5 * x, 1.5 * y, -2.5, 1.0), kl=0.2)
        elif i % 4 == 2:
            params.update(position=(x, y, -1.5, 1.0), spot_direction=(-x, -y, -2.5), spot_cutoff=35.0, spot_exponent=5.0)
        else:
            params.update(position=(x, y, -2.0, 1.0), kc=0.5, kq=0.2)
        light(i, **params)
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=25.0)
    place()
    sphere()


# -- primitives ----------------------------------------------------------------------


def _ring(n: int, radius: float = 0.9) -> list[tuple[float, float]]:
    return [(radius * math.cos(2 * math.pi * k / n), radius * math.sin(2 * math.pi * k / n)) for k in range(n)]


def _bump_normal(x: float, y: float) -> tuple[float, float, float]:
    """Normals of a dome, so lit primitives vary in colour."""
    n = np.array([0.7 * x, 0.7 * y, 1.0])
    return tuple(n / np.linalg.norm(n))


def _vertex(x: float, y: float, z: float = 0.0) -> None:
    glNormal3f(*_bump_normal(x, y))
    glVertex3f(x, y, z)


def _primitive_vertices(mode: int) -> list[tuple[float, float]]:
    if mode == GL_POINTS:
        return [(-0.8 + 0.4 * i, -0.8 + 0.4 * j) for i in range(5) for j in range(5)]
    if mode == GL_LINES:
        return [p for k in range(6) for p in ((-0.9, -0.8 + 0.3 * k), (0.9, -0.6 + 0.3 * k))]
    if mode in (GL_LINE_STRIP, GL_LINE_LOOP, GL_POLYGON, GL_TRIANGLE_FAN):
        ring = _ring(9)
        return ([(0.0, 0.0)] + ring + [ring[0]]) if mode == GL_TRIANGLE_FAN else ring
    if mode == GL_TRIANGLES:
        return [(-0.9, -0.9), (0.0, -0.9), (-0.45, 0.0), (0.1, -0.2), (0.9, -0.6), (0.7, 0.9),
                (-0.9, 0.1), (0.2, 0.3), (-0.5, 0.9)]
    if mode in (GL_TRIANGLE_STRIP, GL_QUAD_STRIP):
        return [p for k in range(6) for p in ((-0.9 + 0.36 * k, -0.7 + 0.1 * k), (-0.9 + 0.36 * k, 0.6 + 0.05 * k))]
    if mode == GL_QUADS:
        return [(-0.9, -0.9), (-0.1, -0.8), (-0.2, -0.1), (-0.8, -0.2),
                (0.1, -0.9), (0.9, -0.9), (0.8, -0.1), (0.1, -0.2),
                (-0.8, 0.1), (0.8, 0.2), (0.7, 0.9), (-0.9, 0.8)]
    raise ValueError(mode)


PRIMITIVES = {
    GL_POINTS: "points", GL_LINES: "lines", GL_LINE_STRIP: "line_strip", GL_LINE_LOOP: "line_loop",
    GL_TRIANGLES: "triangles", GL_TRIANGLE_STRIP: "triangle_strip", GL_TRIANGLE_FAN: "triangle_fan",
    GL_QUADS: "quads", GL_QUAD_STRIP: "quad_strip", GL_POLYGON: "polygon",
}


def _primitive_scene(mode: int, shade: int | None):
    def fn(shading):
        view(shade if shade is not None else shading)
        lit()
        light(0, position=(0.4, 0.6, 1.0, 0.0), diffuse=(0.7, 0.6, 0.5, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
        light(1, position=(0.0, -1.0, -2.0, 1.0), diffuse=(0.2, 0.4, 0.9, 1.0))
        material(specular=(0.4, 0.4, 0.4, 1.0), shininess=10.0)
        glPointSize(5.0)
        glLineWidth(1.0)
        place()
        glBegin(mode)
        for x, y in _primitive_vertices(mode):
            _vertex(x, y)
        glEnd()

    return fn


for _mode, _name in PRIMITIVES.items():
    scene(f"primitive_{_name}", f"glBegin(GL_{_name.upper()}), lit, smooth or per fragment")(_primitive_scene(_mode, None))
    scene(f"primitive_{_name}_flat", f"glBegin(GL_{_name.upper()}) with GL_FLAT: the provoking vertex",
          fixed_shading=True)(_primitive_scene(_mode, GL_FLAT))


def _array_data():
    verts = []
    for x, y in _ring(12):
        verts.append((x, y))
    pos = np.array([(0.0, 0.0)] + verts, np.float32)
    position = np.concatenate([pos, np.zeros((len(pos), 1), np.float32)], axis=1)
    normal = np.array([_bump_normal(x, y) for x, y in pos], np.float32)
    color = np.array([rainbow(x, y) for x, y in pos], np.float32)
    return position, normal, color


@scene("draw_arrays", "glDrawArrays(GL_TRIANGLES) from vertex, normal and colour arrays (colour material)")
def draw_arrays(shading):
    view(shading)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0))
    _color_material(GL_AMBIENT_AND_DIFFUSE)
    position, normal, color = _array_data()
    tris = np.array([[0, k + 1, (k + 1) % 12 + 1] for k in range(12)]).ravel()
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, np.ascontiguousarray(position[tris]))
    glNormalPointer(GL_FLOAT, 0, np.ascontiguousarray(normal[tris]))
    glColorPointer(4, GL_FLOAT, 0, np.ascontiguousarray(color[tris]))
    place()
    glDrawArrays(GL_TRIANGLES, 0, len(tris))
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)


@scene("draw_elements", "glDrawElements(GL_TRIANGLE_FAN) with an index array")
def draw_elements(shading):
    view(shading)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(**SHINY)
    position, normal, _ = _array_data()
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, position)
    glNormalPointer(GL_FLOAT, 0, normal)
    indices = np.array([0] + list(range(1, 13)) + [1], np.uint32)
    place()
    glDrawElements(GL_TRIANGLE_FAN, len(indices), GL_UNSIGNED_INT, indices)
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)


# -- culling and depth -------------------------------------------------------------------


def _cull_scene(mode: int, front_face: int):
    def fn(shading):
        view(shading, depth_test=False)  # culling alone decides what shows
        lit()
        light(0, position=(0.4, 0.6, 1.0, 0.0))
        glEnable(GL_CULL_FACE)
        glCullFace(mode)
        glFrontFace(front_face)
        place()
        sphere()

    return fn


for _mode, _mname in ((GL_BACK, "back"), (GL_FRONT, "front")):
    for _ff, _fname in ((GL_CCW, "ccw"), (GL_CW, "cw")):
        scene(f"cull_{_mname}_{_fname}", f"glCullFace(GL_{_mname.upper()}) with glFrontFace(GL_{_fname.upper()}), no depth test")(
            _cull_scene(_mode, _ff)
        )


def _two_spheres() -> None:
    """A far red sphere drawn after a near blue one: the depth test must keep the blue."""
    glPushMatrix()
    glTranslatef(0.3, 0.2, 0.5)
    material(diffuse=(0.2, 0.3, 1.0, 1.0))
    sphere(0.6)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(-0.3, -0.2, -0.5)
    material(diffuse=(1.0, 0.3, 0.2, 1.0))
    sphere(0.6)
    glPopMatrix()


@scene("depth_test_less", "GL_DEPTH_TEST with GL_LESS: the nearer sphere wins whatever the order")
def depth_test_less(shading):
    view(shading)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0))
    place()
    _two_spheres()


@scene("depth_test_off", "no depth test: the last drawn wins (the far sphere covers the near one)")
def depth_test_off(shading):
    view(shading, depth_test=False)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0))
    glEnable(GL_CULL_FACE)
    place()
    _two_spheres()


@scene("depth_func_greater", "glDepthFunc(GL_GREATER) after clearing depth to 0: the farther sphere wins")
def depth_func_greater(shading):
    view(shading)
    glClearDepth(0.0)
    glClear(GL_DEPTH_BUFFER_BIT)
    glDepthFunc(GL_GREATER)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0))
    glEnable(GL_CULL_FACE)
    place()
    _two_spheres()


# -- the textbook ---------------------------------------------------------------------


def _ex7_1_init() -> None:
    """Example 7-1's init(), line for line (examples/ex7_1_lit_sphere.py)."""
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SHININESS, [50.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, -1.0, 0.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [-1.0, -0.5, -1.0, 0.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [0.3, 0.4, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_SPECULAR, [0.3, 0.4, 1.0, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_DEPTH_TEST)


def _ex7_1_reshape() -> None:
    glViewport(0, 0, SIZE, SIZE)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.5, 1.5, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


@scene("ex7_1_lit_sphere", "textbook Example 7-1: glutSolidSphere(0.5, 64, 64), two directional lights from behind",
       fixed_shading=True)
def ex7_1_lit_sphere(shading):
    _ex7_1_init()
    _ex7_1_reshape()
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glutSolidSphere(0.5, 64, 64)


@scene("ex7_1_lit_sphere_front", "Example 7-1 from the lights' side (examples/ex7_1_lit_sphere_front.py): "
       "gluPerspective + gluLookAt from -z, lights placed again under the camera")
def ex7_1_lit_sphere_front(shading):
    _ex7_1_init()
    glShadeModel(shading)
    glViewport(0, 0, SIZE, SIZE)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, -3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, -1.0, 0.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [-1.0, -0.5, -1.0, 0.0])
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glutSolidSphere(0.5, 64, 64)


@scene("teapot_two_lights", "glutSolidTeapot with a directional and a spot light")
def teapot_two_lights(shading):
    view(shading)
    lit()
    light(0, position=(0.5, 0.8, 1.0, 0.0), diffuse=(0.8, 0.7, 0.6, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    light(1, position=(-1.0, 0.0, -2.0, 1.0), spot_direction=(1.0, 0.0, -2.0), spot_cutoff=30.0,
          spot_exponent=2.0, diffuse=(0.2, 0.3, 0.9, 1.0))
    material(specular=(0.9, 0.9, 0.9, 1.0), shininess=50.0)
    place()
    glRotatef(20.0, 1.0, 0.0, 0.0)
    glutSolidTeapot(0.6)


@scene("torus_local_viewer_two_side_separate", "a torus with local viewer, two side and separate specular together")
def torus_combo(shading):
    perspective_view(shading)
    lit()
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    light(0, position=(0.5, 1.0, -2.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0), kq=0.1)
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=30.0, diffuse=(0.2, 0.8, 0.4, 1.0))
    place()
    glRotatef(60.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.25, 0.7, 16, 24)


# -- Mesa quirks: compared with the CPU reference only ------------------------------------


@scene("quirk_shininess_0_spot", "shininess 0 with a spotlight: the spec's x^0 = 1 (Mesa uses (n.L)^(n.L))",
       mesa_quirk="Mesa uses (n.L)^(n.L) as the specular factor for shininess 0 with a spotlight")
def quirk_shininess_0_spot(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, -1.0, 1.0), spot_direction=(0.0, 0.0, -1.0), spot_cutoff=45.0,
          diffuse=(0.4, 0.4, 0.4, 1.0), specular=(0.4, 0.4, 0.4, 1.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=0.0)
    place()
    sphere()


@scene("quirk_shininess_0_attenuated", "shininess 0 with an attenuated positional light: x^0 = 1",
       mesa_quirk="Mesa uses (n.L)^(n.L) as the specular factor for shininess 0 with an attenuated positional light")
def quirk_shininess_0_attenuated(shading):
    view(shading)
    lit()
    light(0, position=(0.6, 0.6, -2.0, 1.0), kl=0.4, diffuse=(0.4, 0.4, 0.4, 1.0), specular=(0.5, 0.5, 0.5, 1.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=0.0)
    place()
    sphere()


@scene("clipped_quads", "smooth-lit GL_QUADS crossing the view volume: glfixed splits a-c, clipped or not "
       "(real Mesa would split b-d here; the legacy replay gets glfixed's triangles, so it still compares)")
def clipped_quads(shading):
    view(shading)
    lit()
    light(0, position=(0.0, 0.0, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(specular=(1.0, 1.0, 1.0, 1.0), shininess=8.0)
    place()
    glBegin(GL_QUADS)
    for x0 in (-1.6, 0.1):
        for x, y in ((x0, -1.0), (x0 + 1.5, -0.8), (x0 + 1.3, 1.6), (x0 - 0.1, 0.9)):
            _vertex(x, y)
    glEnd()


@scene("points_sizes", "lit GL_POINTS of sizes 1 to 6 placed off pixel-centre ties")
def points_sizes(shading):
    view(shading)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(specular=(0.8, 0.8, 0.8, 1.0), shininess=10.0)
    place()
    # 1/96 of the 2.4-wide view is 0.025: +0.3 pixel keeps every square edge off a pixel centre
    nudge = 0.3 * 2.4 / SIZE
    for k, size in enumerate(range(1, 7)):
        glPointSize(float(size))
        glBegin(GL_POINTS)
        for j in range(4):
            _vertex(-0.9 + 0.35 * k + nudge, -0.75 + 0.5 * j + nudge)
        glEnd()


@scene("lines_wide", "lit GL_LINE_STRIP of width 3")
def lines_wide(shading):
    view(shading)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    glLineWidth(3.0)
    place()
    glBegin(GL_LINE_STRIP)
    for k in range(10):
        _vertex(-0.9 + 0.2 * k, 0.7 * math.sin(k * 0.9))
    glEnd()


# -- fog (GL 2.1 section 3.10) --------------------------------------------------------


def fog(mode: int, color=(0.55, 0.6, 0.7, 1.0), **params) -> None:
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, mode)
    glFogfv(GL_FOG_COLOR, color)
    names = {"start": GL_FOG_START, "end": GL_FOG_END, "density": GL_FOG_DENSITY}
    for name, value in params.items():
        glFogf(names[name], value)


@scene("fog_linear_sphere", "GL_LINEAR fog from |z_eye| = 3.2 to 5 on a lit sphere with specular")
def fog_linear_sphere(shading):
    view(shading)
    lit()
    light(0, position=(0.4, 0.6, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(diffuse=(0.9, 0.4, 0.2, 1.0), specular=(0.6, 0.6, 0.6, 1.0), shininess=30.0)
    fog(GL_LINEAR, start=3.2, end=5.0)
    place()
    sphere()


@scene("fog_exp_textured", "GL_EXP fog (density 0.3) on a lit, textured plane seen in perspective")
def fog_exp_textured(shading):
    perspective_view(shading)
    lit()
    light(0, position=(0.6, 0.6, 1.0, 0.0))
    fog(GL_EXP, density=0.3)
    _checker_texture()
    place()
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    _textured_grid()


@scene("fog_exp2_colors", "GL_EXP2 fog (density 0.35) on colour-material vertex colours, two spheres at two depths")
def fog_exp2_colors(shading):
    view(shading)
    lit()
    glEnable(GL_COLOR_MATERIAL)
    fog(GL_EXP2, color=(0.9, 0.9, 0.95, 1.0), density=0.35)
    place()
    glPushMatrix()
    glTranslatef(-0.5, 0.0, 0.6)
    colored_sphere(0.55)
    glPopMatrix()
    glTranslatef(0.5, 0.0, -1.5)
    colored_sphere(0.55)
