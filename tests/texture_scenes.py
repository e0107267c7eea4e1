"""Texturing scenes for the cross-backend image tests (tests/test_texture_images.py).

A scene is a function ``scene(g)`` that draws one picture with GL 1.x calls on
``g``, a namespace holding the gl*/glu* functions and GL_* constants.  The same
scene therefore runs on glfixed (``GLFIXED``: glfixed.gl + glfixed.glu, any
backend) and directly on Mesa's compatibility context (``pyopengl_namespace()``:
OpenGL.GL + OpenGL.GLU), where Mesa itself computes eye planes, mipmaps and
matrices -- the state tracker's work is then checked too, not only the backends.

Scenes draw triangles only (Mesa splits quads along a different diagonal when a
quad is clipped), keep the geometry inside the view volume, set the viewport
themselves (a surfaceless Mesa context starts with a 0x0 viewport) and clear to
alpha 0 so the covered pixels are the ones with alpha > 0.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from types import ModuleType

import numpy as np


class Namespace:
    """Attribute lookup over modules, first match wins."""

    def __init__(self, *modules: ModuleType) -> None:
        self._modules = modules

    def __getattr__(self, name: str):
        for module in self._modules:
            if hasattr(module, name):
                value = getattr(module, name)
                setattr(self, name, value)
                return value
        raise AttributeError(name)


def glfixed_namespace() -> Namespace:
    import glfixed.gl
    import glfixed.glu

    return Namespace(glfixed.gl, glfixed.glu)


def pyopengl_namespace() -> Namespace:
    """OpenGL.GL + OpenGL.GLU; import glfixed.contexts.compat first (EGL platform)."""
    from OpenGL import GL, GLU

    return Namespace(GL, GLU)


Scene = Callable[[Namespace], None]

#: every scene is drawn at SIZE x SIZE: one context per backend serves them all
SIZE = 96


@dataclass(frozen=True)
class Case:
    """A scene and what it promises."""

    name: str
    scene: Scene
    #: unlit, constant colour, NEAREST texels, REPLACE/DECAL: GPU must equal Mesa exactly
    exact: bool = False
    #: minified without mipmaps: where many texels fall in a pixel, the texel it
    #: samples is set by float rounding, so a different rasterizer may pick another
    aliased: bool = False


# -- texture images ---------------------------------------------------------------------
def rgba_texels(w: int, h: int, seed: int) -> np.ndarray:
    """(h, w, 4) uint8 random texels (seeded): every channel varies from texel to texel."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (h, w, 4), dtype=np.uint8)


def checker(w: int, h: int, square: int, a: tuple, b: tuple) -> np.ndarray:
    """(h, w, 4) uint8 checkerboard of ``square``-texel squares coloured a and b."""
    j, i = np.meshgrid(np.arange(w), np.arange(h))
    on = ((i // square) + (j // square)) % 2 == 0
    return np.where(on[..., None], np.array(a, np.uint8), np.array(b, np.uint8)).astype(np.uint8)


# -- geometry ---------------------------------------------------------------------------
def setup(g: Namespace, size: int, clear=(0.15, 0.2, 0.25, 0.0)) -> None:
    g.glViewport(0, 0, size, size)
    g.glClearColor(*clear)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)


def quad(g: Namespace, corners, texcoords=None, colors=None, normal=(0.0, 0.0, 1.0)) -> None:
    """Corners a, b, c, d (counter-clockwise) as triangles (a, b, c) and (a, c, d)."""
    g.glNormal3f(*normal)
    g.glBegin(g.GL_TRIANGLES)
    for k in (0, 1, 2, 0, 2, 3):
        if colors is not None:
            g.glColor4f(*colors[k])
        if texcoords is not None:
            tc = texcoords[k]
            if len(tc) == 1:
                g.glTexCoord1f(*tc)
            elif len(tc) == 2:
                g.glTexCoord2f(*tc)
            else:
                g.glTexCoord4f(*tc)
        g.glVertex3f(*corners[k])
    g.glEnd()


SQUARE = [(-0.8, -0.8, 0.0), (0.8, -0.8, 0.0), (0.8, 0.8, 0.0), (-0.8, 0.8, 0.0)]
UNIT_ST = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]


def sphere(g: Namespace, radius: float, slices: int, stacks: int, texcoords: bool = True) -> None:
    """A UV sphere as triangles, normals = unit position, (s, t) = (phi/2pi, theta/pi)."""
    def vertex(i: int, j: int) -> None:
        theta = math.pi * i / stacks
        phi = 2.0 * math.pi * j / slices
        x, y, z = math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)
        g.glNormal3f(x, y, z)
        if texcoords:
            g.glTexCoord2f(j / slices, 1.0 - i / stacks)
        g.glVertex3f(radius * x, radius * y, radius * z)

    g.glBegin(g.GL_TRIANGLES)
    for i in range(stacks):
        for j in range(slices):
            # outward-facing, counter-clockwise seen from outside
            for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j), (i + 1, j + 1), (i, j + 1)):
                vertex(a, b)
    g.glEnd()


def bind_texture_2d(g: Namespace, fmt: int, image: np.ndarray, client_fmt=None, *,
                    mag=None, min_=None, wrap=None) -> int:
    """A new 2D texture of ``image`` ((h, w, C) uint8), bound; parameters as given."""
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    h, w = image.shape[:2]
    if client_fmt is None:
        client_fmt = {1: g.GL_LUMINANCE, 2: g.GL_LUMINANCE_ALPHA, 3: g.GL_RGB, 4: g.GL_RGBA}[image.shape[2]]
    mag = g.GL_NEAREST if mag is None else mag
    min_ = mag if min_ is None else min_
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, mag)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, min_)
    if wrap is not None:
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_S, wrap)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_T, wrap)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, fmt, w, h, 0, client_fmt, g.GL_UNSIGNED_BYTE, np.ascontiguousarray(image))
    return name


def ortho(g: Namespace) -> None:
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()


def perspective(g: Namespace, eye_z: float = 3.0) -> None:
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.0, 0.0, -eye_z)


# -- 1. every base format x env mode --------------------------------------------------
FORMATS = ("RGB", "RGBA", "ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY")
MODES = ("MODULATE", "DECAL", "REPLACE", "BLEND", "ADD")
#: fragment colours at the corners: every channel and alpha vary across the square
ENV_COLORS = [(0.9, 0.2, 0.4, 0.3), (0.1, 0.8, 0.6, 1.0), (0.5, 0.5, 0.05, 0.7), (0.7, 0.3, 0.95, 0.55)]
ENV_COLOR = (0.9, 0.1, 0.5, 0.7)


def env_scene(g: Namespace, fmt: str, mode: str, flat: bool = False, textured: bool = True,
              size: int = SIZE) -> None:
    """An 8x8 random texture (NEAREST) of base format ``fmt`` under env ``mode``;
    ``textured=False`` draws the same square with texturing off (the bare Cf)."""
    setup(g, size)
    ortho(g)
    texels = rgba_texels(8, 8, seed=7)
    bind_texture_2d(g, getattr(g, f"GL_{fmt}"), texels, g.GL_RGBA)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, getattr(g, f"GL_{mode}"))
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, ENV_COLOR)
    if textured:
        g.glEnable(g.GL_TEXTURE_2D)
    colors = [ENV_COLORS[1]] * 4 if flat else ENV_COLORS
    quad(g, SQUARE, UNIT_ST, colors)


# -- 2. wrap modes x magnification filters ---------------------------------------------
WRAPS = ("REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP", "CLAMP_TO_BORDER")
BORDER = (0.95, 0.6, 0.1, 0.8)


def wrap_scene(g: Namespace, wrap: str, mag: str, size: int = SIZE) -> None:
    """A 4x4 texture magnified over s, t in [-1.25, 2.25]: three tiles each way."""
    setup(g, size)
    ortho(g)
    texels = rgba_texels(4, 4, seed=11)
    bind_texture_2d(g, g.GL_RGBA, texels, mag=getattr(g, f"GL_{mag}"), wrap=getattr(g, f"GL_{wrap}"))
    g.glTexParameterfv(g.GL_TEXTURE_2D, g.GL_TEXTURE_BORDER_COLOR, BORDER)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glEnable(g.GL_TEXTURE_2D)
    lo, hi = -1.25, 2.25
    quad(g, [(-0.9, -0.9, 0), (0.9, -0.9, 0), (0.9, 0.9, 0), (-0.9, 0.9, 0)],
         [(lo, lo), (hi, lo), (hi, hi), (lo, hi)], [(1, 1, 1, 1)] * 4)


# -- 3. minification: min filters on a tilted floor; mipmap sources ----------------------
MIN_FILTERS = ("NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST",
               "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR")
#: one colour pair per level: which level was sampled shows in the picture
LEVEL_COLORS = [((255, 40, 40, 255), (120, 0, 0, 255)), ((40, 255, 40, 255), (0, 120, 0, 255)),
                ((40, 40, 255, 255), (0, 0, 120, 255)), ((255, 255, 40, 255), (120, 120, 0, 255)),
                ((255, 40, 255, 255), (120, 0, 120, 255)), ((40, 255, 255, 255), (0, 120, 120, 255)),
                ((230, 230, 230, 255), (90, 90, 90, 255))]


def explicit_levels() -> list[np.ndarray]:
    """64x64 down to 1x1, each level its own checkerboard colours."""
    levels = []
    for k in range(7):
        n = 64 >> k
        levels.append(checker(n, n, max(1, n // 8), *LEVEL_COLORS[k]))
    return levels


def floor(g: Namespace, repeats: float = 6.0) -> None:
    """A floor plane receding from the viewer: texture minified more with depth."""
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 30.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.0, -0.6, -1.5)
    g.glRotatef(-80.0, 1.0, 0.0, 0.0)  # the plane's +y runs away from the viewer
    r = repeats
    quad(g, [(-1.5, 0.0, 0), (1.5, 0.0, 0), (1.5, 16.0, 0), (-1.5, 16.0, 0)],
         [(0, 0), (r, 0), (r, r * 16 / 3), (0, r * 16 / 3)], [(1, 1, 1, 1)] * 4)


def min_filter_scene(g: Namespace, min_filter: str, size: int = SIZE) -> None:
    setup(g, size)
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    for level, image in enumerate(explicit_levels()):
        n = image.shape[0]
        g.glTexImage2D(g.GL_TEXTURE_2D, level, g.GL_RGBA, n, n, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, image)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, getattr(g, f"GL_{min_filter}"))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glEnable(g.GL_TEXTURE_2D)
    floor(g)


def mipmap_source_scene(g: Namespace, source: str, size: int = SIZE) -> None:
    """Level 0 = a 64x64 image with detail at every scale; levels 1.. built by ``source``."""
    setup(g, size)
    base = rgba_texels(64, 64, seed=3)
    base[..., 3] = 255
    # big squares on top of the noise, so coarse levels are not all grey
    big = checker(64, 64, 16, (255, 255, 255, 255), (0, 0, 0, 255)).astype(np.uint16)
    base = ((base.astype(np.uint16) + big) // 2).astype(np.uint8)
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    if source == "explicit":
        level, image = 0, base
        while True:
            n = image.shape[0]
            g.glTexImage2D(g.GL_TEXTURE_2D, level, g.GL_RGBA, n, n, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, image)
            if n == 1:
                break
            # our own 2x2 box filter, rounded to nearest
            s = image.astype(np.uint32)
            image = ((s[0::2, 0::2] + s[1::2, 0::2] + s[0::2, 1::2] + s[1::2, 1::2] + 2) // 4).astype(np.uint8)
            level += 1
    elif source == "generate":
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 64, 64, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, base)
        g.glGenerateMipmap(g.GL_TEXTURE_2D)
    elif source == "glu":
        g.gluBuild2DMipmaps(g.GL_TEXTURE_2D, g.GL_RGBA, 64, 64, g.GL_RGBA, g.GL_UNSIGNED_BYTE, base)
    else:
        raise ValueError(source)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glEnable(g.GL_TEXTURE_2D)
    floor(g, repeats=3.0)


# -- 4. texgen ---------------------------------------------------------------------------
def _stripes_texture(g: Namespace, mag=None) -> None:
    image = checker(16, 16, 2, (250, 200, 30, 255), (20, 60, 200, 255))
    image[::5, :, 0] = 0  # break the symmetry so a flipped s or t shows
    bind_texture_2d(g, g.GL_RGBA, image, mag=g.GL_LINEAR if mag is None else mag, wrap=g.GL_REPEAT)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    g.glEnable(g.GL_TEXTURE_2D)


def _lit(g: Namespace) -> None:
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    g.glMaterialfv(g.GL_FRONT, g.GL_AMBIENT, (0.3, 0.3, 0.3, 1.0))


def texgen_object_scene(g: Namespace, size: int = SIZE) -> None:
    setup(g, size)
    g.glEnable(g.GL_DEPTH_TEST)
    _stripes_texture(g)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
    g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
    g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (1.5, 0.0, 0.5, 0.25))
    g.glTexGenfv(g.GL_T, g.GL_OBJECT_PLANE, (0.0, 1.0, -0.75, 0.1))
    g.glEnable(g.GL_TEXTURE_GEN_S)
    g.glEnable(g.GL_TEXTURE_GEN_T)
    _lit(g)
    perspective(g, eye_z=3.0)
    g.glRotatef(25.0, 1.0, 0.0, 0.0)
    g.glRotatef(-35.0, 0.0, 1.0, 0.0)
    sphere(g, 1.0, 24, 16, texcoords=False)


def texgen_eye_scene(g: Namespace, size: int = SIZE) -> None:
    """EYE_LINEAR planes given under a rotated, translated, scaled modelview."""
    setup(g, size)
    g.glEnable(g.GL_DEPTH_TEST)
    _stripes_texture(g)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.3, -0.2, -2.0)
    g.glRotatef(40.0, 0.0, 0.0, 1.0)
    g.glRotatef(20.0, 1.0, 0.0, 0.0)
    g.glScalef(1.5, 1.5, 1.5)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_EYE_LINEAR)
    g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_EYE_LINEAR)
    g.glTexGenfv(g.GL_S, g.GL_EYE_PLANE, (1.0, 0.0, 0.3, 0.2))
    g.glTexGenfv(g.GL_T, g.GL_EYE_PLANE, (0.0, 1.0, 0.2, -0.1))
    g.glEnable(g.GL_TEXTURE_GEN_S)
    g.glEnable(g.GL_TEXTURE_GEN_T)
    _lit(g)  # the light too is placed under that modelview
    perspective(g, eye_z=3.0)
    g.glRotatef(-30.0, 0.0, 1.0, 0.0)
    sphere(g, 1.0, 24, 16, texcoords=False)


def texgen_sphere_map_scene(g: Namespace, size: int = SIZE) -> None:
    setup(g, size)
    g.glEnable(g.GL_DEPTH_TEST)
    # a sky-ground environment image with a grid, so reflections show
    j, i = np.meshgrid(np.arange(32), np.arange(32))
    env = np.zeros((32, 32, 4), np.uint8)
    env[..., 0] = (i * 8).clip(0, 255)
    env[..., 1] = (j * 8).clip(0, 255)
    env[..., 2] = np.where((i // 4 + j // 4) % 2 == 0, 230, 40)
    env[..., 3] = 255
    bind_texture_2d(g, g.GL_RGB, env[..., :3].copy(), mag=g.GL_LINEAR, wrap=g.GL_CLAMP_TO_EDGE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    g.glEnable(g.GL_TEXTURE_GEN_S)
    g.glEnable(g.GL_TEXTURE_GEN_T)
    perspective(g, eye_z=3.0)
    g.glTranslatef(0.2, 0.1, 0.0)  # off-centre: the eye vector is not (0, 0, -1) everywhere
    g.glRotatef(30.0, 1.0, 1.0, 0.0)
    sphere(g, 1.0, 32, 20, texcoords=False)


# -- 5. texture matrix, 1D textures --------------------------------------------------------
def texture_matrix_scene(g: Namespace, projective: bool = False, size: int = SIZE) -> None:
    setup(g, size)
    ortho(g)
    bind_texture_2d(g, g.GL_RGBA, rgba_texels(8, 8, seed=5), mag=g.GL_LINEAR, wrap=g.GL_REPEAT)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glMatrixMode(g.GL_TEXTURE)
    g.glLoadIdentity()
    g.glTranslatef(0.5, 0.25, 0.0)
    g.glRotatef(30.0, 0.0, 0.0, 1.0)
    g.glScalef(1.5, 0.75, 1.0)
    if projective:
        # q = 1 + 0.8 s: a projective texture lookup (division by q per fragment)
        g.glMultMatrixf(np.array([[1, 0, 0, 0.8], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], np.float32))
    g.glMatrixMode(g.GL_MODELVIEW)
    quad(g, SQUARE, UNIT_ST, [(1, 1, 1, 1)] * 4)


def texture_1d_scene(g: Namespace, filt: str, texgen: bool = False, size: int = SIZE) -> None:
    setup(g, size)
    ortho(g)
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_1D, name)
    texels = rgba_texels(16, 1, seed=13)[0, :, :3].copy()
    g.glTexParameteri(g.GL_TEXTURE_1D, g.GL_TEXTURE_MAG_FILTER, getattr(g, f"GL_{filt}"))
    g.glTexParameteri(g.GL_TEXTURE_1D, g.GL_TEXTURE_MIN_FILTER, getattr(g, f"GL_{filt}"))
    g.glTexParameteri(g.GL_TEXTURE_1D, g.GL_TEXTURE_WRAP_S, g.GL_REPEAT)
    g.glTexImage1D(g.GL_TEXTURE_1D, 0, g.GL_RGB, 16, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE, texels)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    g.glEnable(g.GL_TEXTURE_1D)
    colors = [(1, 1, 1, 1), (0.8, 0.9, 1, 1), (1, 1, 1, 1), (0.9, 0.7, 0.8, 1)]
    if texgen:
        # contour stripes: s = distance from a slanted plane
        g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
        g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (0.6, 0.35, 0.0, 0.1))
        g.glEnable(g.GL_TEXTURE_GEN_S)
        quad(g, SQUARE, None, colors)
    else:
        quad(g, SQUARE, [(-0.5,), (1.5,), (1.5,), (-0.5,)], colors)


# -- 6. separate specular ------------------------------------------------------------------
def separate_specular_scene(g: Namespace, separate: bool = True, size: int = SIZE) -> None:
    setup(g, size)
    g.glEnable(g.GL_DEPTH_TEST)
    image = checker(16, 16, 4, (200, 60, 40, 255), (40, 90, 200, 255))
    bind_texture_2d(g, g.GL_RGB, image[..., :3].copy(), mag=g.GL_NEAREST, wrap=g.GL_REPEAT)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_MODULATE)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.4, 0.6, 1.0, 0.0))
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 20.0)
    if separate:
        g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)
    perspective(g, eye_z=3.0)
    g.glRotatef(-60.0, 1.0, 0.0, 0.0)
    sphere(g, 1.0, 40, 24)


# -- the cases ----------------------------------------------------------------------------
def cases() -> list[Case]:
    out = []
    for fmt in FORMATS:
        for mode in MODES:
            out.append(Case(f"env-{fmt}-{mode}", partial(env_scene, fmt=fmt, mode=mode)))
    # unlit, one constant colour, NEAREST: the replace-like modes must be exact
    for fmt in ("RGB", "RGBA"):
        for mode in ("REPLACE", "DECAL"):
            out.append(Case(f"env-flat-{fmt}-{mode}", partial(env_scene, fmt=fmt, mode=mode, flat=True), exact=True))
    for wrap in WRAPS:
        for mag in ("NEAREST", "LINEAR"):
            out.append(Case(f"wrap-{wrap}-{mag}", partial(wrap_scene, wrap=wrap, mag=mag), exact=mag == "NEAREST"))
    for f in MIN_FILTERS:
        out.append(Case(f"min-{f}", partial(min_filter_scene, min_filter=f),
                        exact=f in ("NEAREST", "NEAREST_MIPMAP_NEAREST"), aliased="MIPMAP" not in f))
    for source in ("explicit", "generate", "glu"):
        out.append(Case(f"mipmaps-{source}", partial(mipmap_source_scene, source=source)))
    out.append(Case("texgen-object-linear", texgen_object_scene))
    out.append(Case("texgen-eye-linear", texgen_eye_scene))
    out.append(Case("texgen-sphere-map", texgen_sphere_map_scene))
    out.append(Case("texture-matrix", texture_matrix_scene))
    out.append(Case("texture-matrix-projective", partial(texture_matrix_scene, projective=True)))
    out.append(Case("tex1d-NEAREST", partial(texture_1d_scene, filt="NEAREST")))
    out.append(Case("tex1d-LINEAR", partial(texture_1d_scene, filt="LINEAR")))
    out.append(Case("tex1d-texgen", partial(texture_1d_scene, filt="LINEAR", texgen=True)))
    out.append(Case("separate-specular", separate_specular_scene))
    out.append(Case("single-color-specular", partial(separate_specular_scene, separate=False)))
    return out


CASES = {c.name: c for c in cases()}
