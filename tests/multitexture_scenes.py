"""Issue 13's texture-state corpus: GL 1.3-1.4 texturing scenes for tests/test_multitexture_images.py.

Like :mod:`texture_scenes`, a scene is ``scene(g)`` issuing GL 1.x calls on ``g`` (glfixed's
names or PyOpenGL's on a Mesa compatibility context), so Mesa checks the tracker too.
The corpus covers: every GL_COMBINE function x source x operand (each operand at another
argument position), RGB_SCALE/ALPHA_SCALE, 2, 4 and 8 units in a chain, the crossbar
(and a source on a unit without texture), each cube map face, reflection- and
normal-map texgen, mipmapped cube maps, 3D textures (filters, GL_TEXTURE_WRAP_R,
mipmaps, sub-images, gluBuild3DMipmaps), GL_TEXTURE_LOD_BIAS per texture and per unit,
GL_TEXTURE_MIN/MAX_LOD, BASE/MAX_LEVEL, GL_GENERATE_MIPMAP, the secondary colour with
GL_COLOR_SUM, fog coordinates, client arrays of every unit, display lists, glPushAttrib,
pixel rectangles textured on two units, and the DOT3 bump-mapping combiner.

Scenes draw triangles inside the view volume, set their viewport, and clear to
(0.15, 0.2, 0.25, 0) so the covered pixels are those that differ from it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np

from texture_scenes import Namespace, checker, glfixed_namespace, perspective, pyopengl_namespace, rgba_texels  # noqa: F401

SIZE = 64
CLEAR = (0.15, 0.2, 0.25, 0.0)
Scene = Callable[[Namespace], None]


@dataclass(frozen=True)
class Case:
    """A scene of the corpus and what the comparisons may not assume."""

    name: str
    scene: Scene
    #: the direct Mesa run cannot decide it (the reason), e.g. Mesa generates mipmaps otherwise
    direct_mesa_skip: str | None = None
    #: a measured Mesa deviation from the spec: compared with the CPU reference only
    mesa_quirk: str | None = None


# -- building blocks --------------------------------------------------------------------
def setup(g: Namespace, size: int = SIZE) -> None:
    g.glViewport(0, 0, size, size)
    g.glClearColor(*CLEAR)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()


def texture_2d(g: Namespace, unit: int, image: np.ndarray, fmt=None, *, filt=None, wrap=None,
               mode=None) -> int:
    """A new 2D texture of ``image`` ((h, w, c) uint8) on ``unit``, enabled; unit stays active."""
    g.glActiveTexture(g.GL_TEXTURE0 + unit)
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    filt = g.GL_NEAREST if filt is None else filt
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, filt)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, filt)
    if wrap is not None:
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_S, wrap)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_T, wrap)
    h, w, c = image.shape
    client = {1: g.GL_LUMINANCE, 2: g.GL_LUMINANCE_ALPHA, 3: g.GL_RGB, 4: g.GL_RGBA}[c]
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, client if fmt is None else fmt, w, h, 0, client, g.GL_UNSIGNED_BYTE,
                   np.ascontiguousarray(image))
    g.glEnable(g.GL_TEXTURE_2D)
    if mode is not None:
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, mode)
    return name


#: primary colours at a quad's corners (a, b, c, d): every channel and alpha vary
CORNER_COLORS = [(0.9, 0.2, 0.4, 0.3), (0.1, 0.8, 0.6, 1.0), (0.5, 0.5, 0.05, 0.7), (0.7, 0.3, 0.95, 0.55)]
UNIT_ST = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]


def quad(g: Namespace, x0: float, y0: float, x1: float, y1: float, texcoords: dict | None = None,
         colors=CORNER_COLORS, normal=(0.0, 0.0, 1.0), extra: Callable[[Namespace, int], None] | None = None) -> None:
    """Corners a, b, c, d (counter-clockwise) as triangles (a, b, c) and (a, c, d).
    ``texcoords`` maps a unit to its four corners' coordinates (2 to 4 values each);
    ``extra(g, k)`` issues more per-vertex calls for corner k."""
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    texcoords = {0: UNIT_ST} if texcoords is None else texcoords
    g.glNormal3f(*normal)
    g.glBegin(g.GL_TRIANGLES)
    for k in (0, 1, 2, 0, 2, 3):
        g.glColor4f(*colors[k])
        for unit, tcs in texcoords.items():
            tc = tuple(float(v) for v in tcs[k])
            if len(tc) == 2:
                g.glMultiTexCoord2f(g.GL_TEXTURE0 + unit, *tc)
            elif len(tc) == 3:
                g.glMultiTexCoord3f(g.GL_TEXTURE0 + unit, *tc)
            else:
                g.glMultiTexCoord4f(g.GL_TEXTURE0 + unit, *tc)
        if extra is not None:
            extra(g, k)
        g.glVertex3f(*corners[k], 0.0)
    g.glEnd()


def grid_cell(k: int, n: int = 2) -> tuple[float, float, float, float]:
    """Cell k of an n x n grid over [-0.9, 0.9]^2 (row-major from the bottom left), with gaps."""
    step = 1.8 / n
    x0, y0 = -0.9 + (k % n) * step, -0.9 + (k // n) * step
    return x0 + 0.03, y0 + 0.03, x0 + step - 0.03, y0 + step - 0.03


def sphere(g: Namespace, radius: float, slices: int, stacks: int, texcoords: bool = False) -> None:
    """A UV sphere as triangles, normals = unit position."""
    def vertex(i: int, j: int) -> None:
        theta = math.pi * i / stacks
        phi = 2.0 * math.pi * j / slices
        x, y, z = math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)
        g.glNormal3f(x, y, z)
        if texcoords:
            g.glMultiTexCoord2f(g.GL_TEXTURE0, j / slices, 1.0 - i / stacks)
        g.glVertex3f(radius * x, radius * y, radius * z)

    g.glBegin(g.GL_TRIANGLES)
    for i in range(stacks):
        for j in range(slices):
            for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j), (i + 1, j + 1), (i, j + 1)):
                vertex(a, b)
    g.glEnd()


# -- 1. GL_COMBINE: every function x source x operand --------------------------------------
RGB_FUNCTIONS = ("REPLACE", "MODULATE", "ADD", "ADD_SIGNED", "INTERPOLATE", "SUBTRACT", "DOT3_RGB", "DOT3_RGBA")
ALPHA_FUNCTIONS = ("REPLACE", "MODULATE", "ADD", "ADD_SIGNED", "INTERPOLATE", "SUBTRACT")
#: the source classes; "TEXTUREn" is the crossbar (unit 1 reads unit 0's texture)
SOURCES = ("TEXTURE", "TEXTUREn", "CONSTANT", "PRIMARY_COLOR", "PREVIOUS")
RGB_OPERANDS = ("SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA")
ALPHA_OPERANDS = ("SRC_ALPHA", "ONE_MINUS_SRC_ALPHA")
ARGUMENTS = {"REPLACE": 1, "MODULATE": 2, "ADD": 2, "ADD_SIGNED": 2, "INTERPOLATE": 3, "SUBTRACT": 2,
             "DOT3_RGB": 2, "DOT3_RGBA": 2}
#: the arguments not under test: (source, rgb operand, alpha operand) by position
FIXED_ARGUMENTS = (("TEXTURE", "SRC_COLOR", "SRC_ALPHA"), ("PREVIOUS", "SRC_COLOR", "SRC_ALPHA"),
                   ("CONSTANT", "SRC_ALPHA", "SRC_ALPHA"))
CONSTANT_COLOR = (0.3, 0.65, 0.9, 0.45)


def _source(g: Namespace, name: str) -> int:
    return g.GL_TEXTURE0 if name == "TEXTUREn" else getattr(g, f"GL_{name}")


def _combine_units(g: Namespace) -> None:
    """Unit 0: a random RGBA texture, MODULATE (so PREVIOUS is primary x texture 0); unit 1:
    another, with GL_COMBINE; unit 1 stays active.  Both sample NEAREST: the scales and DOT3
    multiply differences by up to 4, and llvmpipe's bilinear filter of 8-bit texels (8-bit
    weights) is not the CPU reference's (combine-unit0 and dot3-bump filter LINEAR)."""
    texture_2d(g, 0, rgba_texels(8, 8, seed=21), mode=g.GL_MODULATE)
    texture_2d(g, 1, rgba_texels(8, 8, seed=22), mode=g.GL_COMBINE)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, CONSTANT_COLOR)


def _set_arguments(g: Namespace, channel: str, function: str, tested: tuple[str, str] | None, position: int) -> None:
    for p in range(ARGUMENTS[function]):
        if tested is not None and p == position:
            source, operand = tested
        else:
            source, rgb_op, alpha_op = FIXED_ARGUMENTS[p]
            operand = rgb_op if channel == "RGB" else alpha_op
        g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_SOURCE{p}_{channel}"), _source(g, source))
        g.glTexEnvi(g.GL_TEXTURE_ENV, getattr(g, f"GL_OPERAND{p}_{channel}"), getattr(g, f"GL_{operand}"))


def _combine_quads(g: Namespace, count: int) -> Callable[[int], None]:
    def draw(k: int) -> None:
        uv = [(0.1 + 0.8 * s, 0.1 + 0.8 * t) for s, t in UNIT_ST]
        quad(g, *grid_cell(k), texcoords={0: UNIT_ST, 1: uv})

    return draw


def combine_rgb_scene(g: Namespace, function: str, source: str) -> None:
    """One quad per RGB operand: the tested (source, operand) at argument k % n, the others fixed."""
    setup(g)
    _combine_units(g)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, getattr(g, f"GL_{function}"))
    draw = _combine_quads(g, len(RGB_OPERANDS))
    for k, operand in enumerate(RGB_OPERANDS):
        _set_arguments(g, "RGB", function, (source, operand), k % ARGUMENTS[function])
        draw(k)


def combine_alpha_scene(g: Namespace, function: str, source: str) -> None:
    """The alpha combiner: one quad per alpha operand (RGB: PREVIOUS as it is)."""
    setup(g)
    _combine_units(g)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_REPLACE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_PREVIOUS)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_ALPHA, getattr(g, f"GL_{function}"))
    draw = _combine_quads(g, 4)
    for k, operand in enumerate(ALPHA_OPERANDS * 2):
        # the second pair puts the tested argument one position further
        _set_arguments(g, "ALPHA", function, (source, operand), (k + k // 2) % ARGUMENTS[function])
        draw(k)


def combine_scale_scene(g: Namespace, function: str) -> None:
    """RGB_SCALE and ALPHA_SCALE of 2 and 4 (apart too): the results scaled, then clamped."""
    setup(g)
    _combine_units(g)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, getattr(g, f"GL_{function}"))
    alpha = function if function in ALPHA_FUNCTIONS else "SUBTRACT"
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_ALPHA, getattr(g, f"GL_{alpha}"))
    _set_arguments(g, "RGB", function, None, 0)
    _set_arguments(g, "ALPHA", alpha, None, 0)
    draw = _combine_quads(g, 4)
    for k, (rgb, a) in enumerate(((2.0, 2.0), (4.0, 4.0), (2.0, 4.0), (4.0, 1.0))):
        g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_RGB_SCALE, rgb)
        g.glTexEnvf(g.GL_TEXTURE_ENV, g.GL_ALPHA_SCALE, a)
        draw(k)


def combine_unbound_source_scene(g: Namespace) -> None:
    """A TEXTUREn source on a unit that applies no texture (undefined in GL; Mesa reads 0)."""
    setup(g)
    _combine_units(g)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_ADD)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_TEXTURE3)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_PREVIOUS)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_ALPHA, g.GL_REPLACE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_ALPHA, g.GL_TEXTURE5)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: UNIT_ST, 1: UNIT_ST})


def combine_unit0_scene(g: Namespace) -> None:
    """GL_COMBINE on unit 0: PREVIOUS is the primary colour there."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=23), mode=g.GL_COMBINE, filt=g.GL_LINEAR)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, CONSTANT_COLOR)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_INTERPOLATE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_TEXTURE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_PREVIOUS)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE2_RGB, g.GL_PRIMARY_COLOR)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_OPERAND2_RGB, g.GL_SRC_ALPHA)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_ALPHA, g.GL_ADD_SIGNED)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_ALPHA, g.GL_PREVIOUS)
    quad(g, -0.9, -0.9, 0.9, 0.9)


# -- 2. chains of units ------------------------------------------------------------------------
def _luminance(w: int, h: int, seed: int) -> np.ndarray:
    return (96 + rgba_texels(w, h, seed)[..., :1] // 2).astype(np.uint8)


def two_units_scene(g: Namespace, modes: tuple[str, str], second_format: str = "LUMINANCE") -> None:
    """A base texture and a light map with their own texture coordinates (glMultiTexCoord)."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=31), mode=getattr(g, f"GL_{modes[0]}"))
    image = _luminance(4, 4, 32) if second_format == "LUMINANCE" else rgba_texels(4, 4, seed=32)
    texture_2d(g, 1, image, fmt=getattr(g, f"GL_{second_format}"), filt=g.GL_LINEAR, wrap=g.GL_CLAMP_TO_EDGE,
               mode=getattr(g, f"GL_{modes[1]}"))
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.9, 0.4, 0.1, 0.6))
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: [(2 * s, 2 * t) for s, t in UNIT_ST],
                                             1: [(0.2 + 0.6 * t, 0.1 + 0.8 * s) for s, t in UNIT_ST]})


def _cube_faces(g: Namespace, name: int, size: int, seed: int, levels: bool = False) -> None:
    """Six random faces (each its own colour cast), all levels down to 1x1 when ``levels``."""
    rng = np.random.default_rng(seed)
    casts = [(255, 90, 90), (90, 255, 90), (90, 90, 255), (255, 255, 90), (90, 255, 255), (255, 90, 255)]
    g.glBindTexture(g.GL_TEXTURE_CUBE_MAP, name)
    for face, cast in enumerate(casts):
        level, n = 0, size
        while True:
            noise = rng.integers(0, 256, (n, n, 3))
            image = ((noise + np.array(cast)) // 2).astype(np.uint8)
            g.glTexImage2D(g.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, g.GL_RGB, n, n, 0, g.GL_RGB,
                           g.GL_UNSIGNED_BYTE, image)
            if not levels or n == 1:
                break
            level, n = level + 1, n // 2


def cube_texture(g: Namespace, unit: int, size: int = 8, filt=None, wrap=None, levels: bool = False,
                 mode=None) -> int:
    g.glActiveTexture(g.GL_TEXTURE0 + unit)
    name = int(g.glGenTextures(1))
    _cube_faces(g, name, size, seed=40 + unit, levels=levels)
    mag = g.GL_LINEAR if filt is None else filt
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MAG_FILTER, mag if mag in (g.GL_NEAREST, g.GL_LINEAR)
                      else g.GL_LINEAR)
    g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MIN_FILTER, mag)
    wrap = g.GL_CLAMP_TO_EDGE if wrap is None else wrap
    for axis in (g.GL_TEXTURE_WRAP_S, g.GL_TEXTURE_WRAP_T, g.GL_TEXTURE_WRAP_R):
        g.glTexParameteri(g.GL_TEXTURE_CUBE_MAP, axis, wrap)
    g.glEnable(g.GL_TEXTURE_CUBE_MAP)
    if mode is not None:
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, mode)
    return name


def texture_3d(g: Namespace, unit: int, size=(4, 4, 4), filt=None, wrap_r=None, mode=None, seed: int = 50) -> int:
    g.glActiveTexture(g.GL_TEXTURE0 + unit)
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_3D, name)
    w, h, d = size
    image = np.random.default_rng(seed).integers(0, 256, (d, h, w, 4), dtype=np.uint8)
    filt = g.GL_LINEAR if filt is None else filt
    g.glTexParameteri(g.GL_TEXTURE_3D, g.GL_TEXTURE_MAG_FILTER, filt)
    g.glTexParameteri(g.GL_TEXTURE_3D, g.GL_TEXTURE_MIN_FILTER, filt)
    if wrap_r is not None:
        g.glTexParameteri(g.GL_TEXTURE_3D, g.GL_TEXTURE_WRAP_R, wrap_r)
    g.glTexImage3D(g.GL_TEXTURE_3D, 0, g.GL_RGBA, w, h, d, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, image)
    g.glEnable(g.GL_TEXTURE_3D)
    if mode is not None:
        g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, mode)
    return name


def four_units_scene(g: Namespace) -> None:
    """Four units of four targets in a chain: 2D REPLACE, 1D ADD, 3D MODULATE, cube map BLEND."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=61), mode=g.GL_REPLACE)
    g.glActiveTexture(g.GL_TEXTURE1)
    g.glBindTexture(g.GL_TEXTURE_1D, int(g.glGenTextures(1)))
    g.glTexParameteri(g.GL_TEXTURE_1D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR)
    g.glTexImage1D(g.GL_TEXTURE_1D, 0, g.GL_RGB, 8, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
                   (rgba_texels(8, 1, seed=62)[0, :, :3] // 3).copy())
    g.glEnable(g.GL_TEXTURE_1D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_ADD)
    texture_3d(g, 2, mode=g.GL_MODULATE)
    cube_texture(g, 3, mode=g.GL_BLEND)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.2, 0.9, 0.5, 0.8))
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={
        0: UNIT_ST, 1: [(s * 1.5 - 0.25,) * 2 for s, _ in UNIT_ST],
        2: [(s, t, 0.3 + 0.4 * s * t) for s, t in UNIT_ST],
        3: [(0.5 - s, t - 0.5, 0.7) for s, t in UNIT_ST]})


def eight_units_scene(g: Namespace) -> None:
    """All eight units, each modulating by a pale texture of its own, with its own coordinates."""
    setup(g)
    for unit in range(8):
        image = (160 + rgba_texels(4, 4, seed=70 + unit) // 3).astype(np.uint8)
        texture_2d(g, unit, image, filt=g.GL_LINEAR, mode=g.GL_MODULATE)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={
        u: [((s + 0.1 * u) * (1 + u % 3), (t - 0.07 * u) * (1 + u % 2)) for s, t in UNIT_ST] for u in range(8)})


def unit_gap_scene(g: Namespace) -> None:
    """Units 0 and 2 texture, unit 1 (enabled, but its texture is incomplete) passes the colour on."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=81), mode=g.GL_MODULATE)
    g.glActiveTexture(g.GL_TEXTURE1)
    g.glBindTexture(g.GL_TEXTURE_2D, int(g.glGenTextures(1)))  # no image: incomplete
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    texture_2d(g, 2, rgba_texels(8, 8, seed=82), mode=g.GL_ADD)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: UNIT_ST, 1: UNIT_ST, 2: [(t, s) for s, t in UNIT_ST]})


def unit_matrices_scene(g: Namespace) -> None:
    """Each unit's texture matrix (GL_TEXTURE acts on the active unit's stack), and texgen per
    unit: unit 0 OBJECT_LINEAR, unit 1 EYE_LINEAR with its plane given under a modelview."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=91), filt=g.GL_LINEAR, mode=g.GL_MODULATE)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
    g.glTexGenfv(g.GL_S, g.GL_OBJECT_PLANE, (0.8, 0.3, 0.0, 0.5))
    g.glEnable(g.GL_TEXTURE_GEN_S)
    g.glMatrixMode(g.GL_TEXTURE)
    g.glTranslatef(0.2, 0.1, 0.0)
    texture_2d(g, 1, rgba_texels(8, 8, seed=92), filt=g.GL_LINEAR, mode=g.GL_ADD)
    g.glMatrixMode(g.GL_TEXTURE)
    g.glRotatef(30.0, 0.0, 0.0, 1.0)
    g.glScalef(1.5, 0.8, 1.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glPushMatrix()
    g.glRotatef(25.0, 0.0, 0.0, 1.0)
    g.glTexGeni(g.GL_T, g.GL_TEXTURE_GEN_MODE, g.GL_EYE_LINEAR)
    g.glTexGenfv(g.GL_T, g.GL_EYE_PLANE, (0.2, 0.9, 0.0, 0.3))
    g.glEnable(g.GL_TEXTURE_GEN_T)
    g.glPopMatrix()
    g.glActiveTexture(g.GL_TEXTURE0)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: UNIT_ST, 1: UNIT_ST})


def client_arrays_scene(g: Namespace) -> None:
    """glClientActiveTexture + glTexCoordPointer per unit, glSecondaryColorPointer with
    GL_COLOR_SUM, glFogCoordPointer, glDrawArrays."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=101), mode=g.GL_MODULATE)
    texture_2d(g, 1, _luminance(4, 4, 102), filt=g.GL_LINEAR, mode=g.GL_MODULATE)
    g.glActiveTexture(g.GL_TEXTURE0)
    corners = np.array([(-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)], np.float32)
    st = (corners + 0.9) / 1.8
    g.glEnableClientState(g.GL_VERTEX_ARRAY)
    g.glVertexPointer(2, g.GL_FLOAT, 0, corners)
    colors = np.array([CORNER_COLORS[k] for k in (0, 1, 2, 0, 2, 3)], np.float32)
    g.glEnableClientState(g.GL_COLOR_ARRAY)
    g.glColorPointer(4, g.GL_FLOAT, 0, colors)
    for unit, tc in ((0, st * 2.0), (1, st[:, ::-1] * 0.8 + 0.1)):
        g.glClientActiveTexture(g.GL_TEXTURE0 + unit)
        g.glEnableClientState(g.GL_TEXTURE_COORD_ARRAY)
        g.glTexCoordPointer(2, g.GL_FLOAT, 0, np.ascontiguousarray(tc, np.float32))
    g.glClientActiveTexture(g.GL_TEXTURE0)
    secondary = np.array([(0.3, 0.0, 0.1), (0.0, 0.25, 0.0), (0.1, 0.1, 0.35), (0.3, 0.0, 0.1), (0.1, 0.1, 0.35),
                          (0.2, 0.2, 0.0)], np.float32)
    g.glEnableClientState(g.GL_SECONDARY_COLOR_ARRAY)
    g.glSecondaryColorPointer(3, g.GL_FLOAT, 0, secondary)
    g.glEnable(g.GL_COLOR_SUM)
    g.glEnableClientState(g.GL_FOG_COORD_ARRAY)
    g.glFogCoordPointer(g.GL_FLOAT, 0, np.array([0.5, 4.0, 7.5, 0.5, 7.5, 2.0], np.float32))
    g.glFogi(g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
    g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
    g.glFogf(g.GL_FOG_START, 0.0)
    g.glFogf(g.GL_FOG_END, 10.0)
    g.glFogfv(g.GL_FOG_COLOR, (0.8, 0.8, 0.9, 1.0))
    g.glEnable(g.GL_FOG)
    g.glDrawArrays(g.GL_TRIANGLES, 0, 6)


def display_list_scene(g: Namespace) -> None:
    """glActiveTexture, glTexEnv and glMultiTexCoord compiled into a display list."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=111), mode=g.GL_MODULATE)
    texture_2d(g, 1, rgba_texels(8, 8, seed=112), filt=g.GL_LINEAR)
    g.glActiveTexture(g.GL_TEXTURE0)
    name = int(g.glGenLists(1))
    g.glNewList(name, g.GL_COMPILE)
    g.glActiveTexture(g.GL_TEXTURE1)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_BLEND)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.1, 0.9, 0.3, 1.0))
    g.glActiveTexture(g.GL_TEXTURE0)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: UNIT_ST, 1: [(1.0 - t, s) for s, t in UNIT_ST]})
    g.glEndList()
    g.glActiveTexture(g.GL_TEXTURE1)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)  # the list sets BLEND again
    g.glCallList(name)


def push_attrib_scene(g: Namespace) -> None:
    """glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT) saves every unit; the popped state draws."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=121), mode=g.GL_MODULATE)
    texture_2d(g, 1, rgba_texels(8, 8, seed=122), mode=g.GL_ADD)
    g.glPushAttrib(g.GL_TEXTURE_BIT | g.GL_ENABLE_BIT)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    g.glDisable(g.GL_TEXTURE_2D)
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_DECAL)
    g.glPopAttrib()  # unit 1 active again, ADD, enabled; unit 0 MODULATE
    g.glActiveTexture(g.GL_TEXTURE0)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: UNIT_ST, 1: [(t, s) for s, t in UNIT_ST]})


def draw_pixels_scene(g: Namespace, unit1=(0.85, 0.1)) -> None:
    """glDrawPixels textured on two units at the raster position's coordinates of each."""
    setup(g)
    texture_2d(g, 0, rgba_texels(4, 4, seed=131), mode=g.GL_MODULATE)
    texture_2d(g, 1, rgba_texels(4, 4, seed=132), mode=g.GL_ADD)
    g.glMultiTexCoord2f(g.GL_TEXTURE0, 0.4, 0.6)
    g.glMultiTexCoord2f(g.GL_TEXTURE1, *unit1)
    g.glActiveTexture(g.GL_TEXTURE0)
    g.glRasterPos2f(-0.5, -0.5)
    image = (rgba_texels(24, 24, seed=133) // 2 + 64).astype(np.uint8)
    image[..., 3] = 255
    g.glDrawPixels(24, 24, g.GL_RGBA, g.GL_UNSIGNED_BYTE, np.ascontiguousarray(image))


# -- 3. cube maps --------------------------------------------------------------------------------
#: directions (s, t, r) into face f as functions of the quad's (u, v) in [0, 1]; they reach
#: toward every edge of the face (|minor| up to 0.95 |major|)
def _face_direction(face: int, u: float, v: float) -> tuple[float, float, float]:
    a, b = 1.9 * u - 0.95, 1.9 * v - 0.95
    axis, sign = divmod(face, 2)
    major = -1.0 if sign else 1.0
    return {0: (major, a, b), 1: (a, major, b), 2: (a, b, major)}[axis]


def cube_face_scene(g: Namespace, face: int, filt: str) -> None:
    """A quad whose texture coordinates point into one face of a cube map (GL 2.1 table 3.21)."""
    setup(g)
    cube_texture(g, 0, filt=getattr(g, f"GL_{filt}"), mode=g.GL_REPLACE)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: [_face_direction(face, s, t) for s, t in UNIT_ST]})


def cube_texgen_scene(g: Namespace, mode: str, filt: str = "LINEAR", levels: bool = False,
                      matrix: bool = False) -> None:
    """A sphere textured by a cube map through GL_REFLECTION_MAP or GL_NORMAL_MAP texgen (eye
    space), off-centre so the eye vector varies; ``matrix`` rotates the directions."""
    setup(g)
    g.glEnable(g.GL_DEPTH_TEST)
    cube_texture(g, 0, size=16 if levels else 8, filt=getattr(g, f"GL_{filt}"), levels=levels, mode=g.GL_MODULATE)
    for coord in (g.GL_S, g.GL_T, g.GL_R):
        g.glTexGeni(coord, g.GL_TEXTURE_GEN_MODE, getattr(g, f"GL_{mode}"))
    for cap in (g.GL_TEXTURE_GEN_S, g.GL_TEXTURE_GEN_T, g.GL_TEXTURE_GEN_R):
        g.glEnable(cap)
    if matrix:
        g.glMatrixMode(g.GL_TEXTURE)
        g.glRotatef(35.0, 0.3, 1.0, 0.2)
    perspective(g, eye_z=3.0)
    g.glTranslatef(0.25, -0.15, 0.0)
    g.glRotatef(20.0, 1.0, 0.0, 0.0)
    g.glColor4f(1.0, 0.9, 0.8, 1.0)
    sphere(g, 1.0, 28, 18)


def cube_reflection_lit_scene(g: Namespace) -> None:
    """Environment mapping of a lit sphere: the cube map ADDed on unit 1 over a lit, textured unit 0."""
    setup(g)
    g.glEnable(g.GL_DEPTH_TEST)
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.3, 0.6, 1.0, 0.0))
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.6, 0.55, 0.5, 1.0))
    texture_2d(g, 0, checker(16, 16, 2, (250, 220, 180, 255), (120, 100, 90, 255)), mode=g.GL_MODULATE)
    cube_texture(g, 1, mode=g.GL_COMBINE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_INTERPOLATE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_TEXTURE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_PREVIOUS)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE2_RGB, g.GL_CONSTANT)
    g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.35, 0.35, 0.35, 0.35))
    for coord in (g.GL_S, g.GL_T, g.GL_R):
        g.glTexGeni(coord, g.GL_TEXTURE_GEN_MODE, g.GL_REFLECTION_MAP)
    for cap in (g.GL_TEXTURE_GEN_S, g.GL_TEXTURE_GEN_T, g.GL_TEXTURE_GEN_R):
        g.glEnable(cap)
    perspective(g, eye_z=3.0)
    g.glTranslatef(-0.2, 0.1, 0.0)
    sphere(g, 1.0, 28, 18, texcoords=True)


# -- 4. 3D textures ------------------------------------------------------------------------------
def texture_3d_scene(g: Namespace, filt: str, wrap_r: str) -> None:
    """A 3D texture across a quad, r from -0.5 to 1.5 (GL_TEXTURE_WRAP_R)."""
    setup(g)
    texture_3d(g, 0, size=(4, 4, 4), filt=getattr(g, f"GL_{filt}"), wrap_r=getattr(g, f"GL_{wrap_r}"),
               mode=g.GL_MODULATE)
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: [(s, t, 2.0 * s * t - 0.5 + 0.5 * t) for s, t in UNIT_ST]})


def texture_3d_mipmap_scene(g: Namespace, source: str) -> None:
    """A mipmapped 3D texture (explicit levels, gluBuild3DMipmaps or a sub-image) on a floor
    receding from the viewer, r from texgen."""
    setup(g)
    g.glActiveTexture(g.GL_TEXTURE0)
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_3D, name)
    base = np.random.default_rng(140).integers(0, 256, (8, 16, 16, 4), dtype=np.uint8)
    base[..., 3] = 255
    if source == "glu":
        g.gluBuild3DMipmaps(g.GL_TEXTURE_3D, g.GL_RGBA, 16, 16, 8, g.GL_RGBA, g.GL_UNSIGNED_BYTE, base)
    else:
        level, image = 0, base
        while True:
            d, h, w = image.shape[:3]
            g.glTexImage3D(g.GL_TEXTURE_3D, level, g.GL_RGBA, w, h, d, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, image)
            if max(d, h, w) == 1:
                break
            # our own box filter, rounded (a 1-texel axis is not averaged)
            v = image.astype(np.uint32)
            step = [2 if n > 1 else 1 for n in (d, h, w)]
            total = sum(v[i::step[0], j::step[1], k::step[2]] for i in range(step[0]) for j in range(step[1])
                        for k in range(step[2]))
            count = step[0] * step[1] * step[2]
            image = ((total + count // 2) // count).astype(np.uint8)
            level += 1
        if source == "subimage":
            patch = np.full((2, 4, 4, 4), (250, 30, 30, 255), np.uint8)
            g.glTexSubImage3D(g.GL_TEXTURE_3D, 0, 4, 6, 3, 4, 4, 2, g.GL_RGBA, g.GL_UNSIGNED_BYTE, patch)
    g.glTexParameteri(g.GL_TEXTURE_3D, g.GL_TEXTURE_MIN_FILTER, g.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexParameteri(g.GL_TEXTURE_3D, g.GL_TEXTURE_MAG_FILTER, g.GL_LINEAR)
    g.glTexGeni(g.GL_R, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
    g.glTexGenfv(g.GL_R, g.GL_OBJECT_PLANE, (0.15, 0.0, 0.0, 0.4))
    g.glEnable(g.GL_TEXTURE_GEN_R)
    g.glEnable(g.GL_TEXTURE_3D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    _floor(g, repeats=2.0)


# -- 5. level of detail ---------------------------------------------------------------------------
LEVEL_COLORS = [((255, 40, 40, 255), (120, 0, 0, 255)), ((40, 255, 40, 255), (0, 120, 0, 255)),
                ((40, 40, 255, 255), (0, 0, 120, 255)), ((255, 255, 40, 255), (120, 120, 0, 255)),
                ((255, 40, 255, 255), (120, 0, 120, 255)), ((40, 255, 255, 255), (0, 120, 120, 255)),
                ((230, 230, 230, 255), (90, 90, 90, 255))]


def _floor(g: Namespace, repeats: float = 6.0) -> None:
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 30.0)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.0, -0.6, -1.5)
    g.glRotatef(-80.0, 1.0, 0.0, 0.0)
    r = repeats
    corners = [(-1.5, 0.0), (1.5, 0.0), (1.5, 16.0), (-1.5, 16.0)]
    tcs = [(0, 0), (r, 0), (r, r * 16 / 3), (0, r * 16 / 3)]
    g.glBegin(g.GL_TRIANGLES)
    for k in (0, 1, 2, 0, 2, 3):
        g.glColor4f(1.0, 1.0, 1.0, 1.0)
        g.glMultiTexCoord2f(g.GL_TEXTURE0, *tcs[k])
        g.glVertex3f(*corners[k], 0.0)
    g.glEnd()


def level_texture(g: Namespace, min_filter: str = "NEAREST_MIPMAP_NEAREST", generate: bool = False) -> int:
    """64x64 .. 1x1, each level its own checkerboard colours (or GL_GENERATE_MIPMAP's levels)."""
    g.glActiveTexture(g.GL_TEXTURE0)
    name = int(g.glGenTextures(1))
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    if generate:
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_GENERATE_MIPMAP, g.GL_TRUE)
        base = checker(64, 64, 4, (250, 200, 40, 255), (30, 60, 200, 255))
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 64, 64, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, base)
    else:
        for level in range(7):
            n = 64 >> level
            g.glTexImage2D(g.GL_TEXTURE_2D, level, g.GL_RGBA, n, n, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE,
                           checker(n, n, max(1, n // 8), *LEVEL_COLORS[level]))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, getattr(g, f"GL_{min_filter}"))
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    g.glEnable(g.GL_TEXTURE_2D)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_REPLACE)
    return name


#: level-of-detail settings: (object bias, unit bias, min lod, max lod, base level, max level)
LOD_SETTINGS = {
    "object-bias": (1.0, None, None, None, None, None),
    "unit-bias": (None, -0.75, None, None, None, None),
    "both-biases": (2.0, -0.5, None, None, None, None),
    "bias-clamped": (30.0, -1.0, None, None, None, None),
    "min-lod": (None, None, 3.0, None, None, None),
    "max-lod": (None, None, None, 1.25, None, None),
    "base-max-level": (None, None, None, None, 1, 3),
}


def lod_scene(g: Namespace, setting: str, min_filter: str = "NEAREST_MIPMAP_NEAREST") -> None:
    setup(g)
    level_texture(g, min_filter)
    obj, unit, min_lod, max_lod, base, top = LOD_SETTINGS[setting]
    if obj is not None:
        g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_LOD_BIAS, obj)
    if unit is not None:
        g.glTexEnvf(g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS, unit)
    if min_lod is not None:
        g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_LOD, min_lod)
    if max_lod is not None:
        g.glTexParameterf(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAX_LOD, max_lod)
    if base is not None:
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_BASE_LEVEL, base)
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAX_LEVEL, top)
    _floor(g)


def generate_mipmap_scene(g: Namespace) -> None:
    """GL 1.4's GL_GENERATE_MIPMAP: glTexImage2D of the base level builds the others."""
    setup(g)
    level_texture(g, "LINEAR_MIPMAP_LINEAR", generate=True)
    _floor(g, repeats=4.0)


# -- 6. secondary colour and fog coordinates -------------------------------------------------------
SECONDARY = [(0.3, 0.0, 0.1), (0.0, 0.4, 0.0), (0.1, 0.1, 0.5), (0.5, 0.3, 0.0)]


def secondary_color_scene(g: Namespace, color_sum: bool, lit: bool = False) -> None:
    """glSecondaryColor per vertex, added after texturing by GL_COLOR_SUM (lighting off);
    with lighting on the sum uses the lit specular colour and ignores the vertices'."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=151), mode=g.GL_MODULATE)
    g.glActiveTexture(g.GL_TEXTURE0)
    if color_sum:
        g.glEnable(g.GL_COLOR_SUM)
    if lit:
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)
        g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
        g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 8.0)

    def extra(g, k):
        g.glSecondaryColor3f(*SECONDARY[k])

    quad(g, -0.9, -0.9, 0.9, 0.9, extra=extra, normal=(0.2, 0.3, 0.9))


FOG_COORDS = [0.5, 3.0, 9.0, 6.0]


def fog_coord_scene(g: Namespace, mode: str, source: str = "FOG_COORD") -> None:
    """glFogCoord per vertex under GL_FOG_COORD_SRC = GL_FOG_COORD (or the fragment depth)."""
    setup(g)
    texture_2d(g, 0, rgba_texels(8, 8, seed=161), mode=g.GL_MODULATE)
    g.glFogi(g.GL_FOG_COORD_SRC, getattr(g, f"GL_{source}"))
    g.glFogi(g.GL_FOG_MODE, getattr(g, f"GL_{mode}"))
    g.glFogf(g.GL_FOG_START, 1.0)
    g.glFogf(g.GL_FOG_END, 10.0)
    g.glFogf(g.GL_FOG_DENSITY, 0.2)
    g.glFogfv(g.GL_FOG_COLOR, (0.7, 0.75, 0.8, 1.0))
    g.glEnable(g.GL_FOG)
    g.glTranslatef(0.0, 0.0, -0.5)

    def extra(g, k):
        g.glFogCoordf(FOG_COORDS[k])

    quad(g, -0.9, -0.9, 0.9, 0.9, extra=extra)


def negative_fog_coord_scene(g: Namespace) -> None:
    """Fog coordinates below 0: GL uses them as given (Mesa 22.3.6 takes |c|, measured)."""
    setup(g)
    g.glFogi(g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
    g.glFogi(g.GL_FOG_MODE, g.GL_LINEAR)
    g.glFogf(g.GL_FOG_START, -4.0)
    g.glFogf(g.GL_FOG_END, 6.0)
    g.glFogfv(g.GL_FOG_COLOR, (0.7, 0.75, 0.8, 1.0))
    g.glEnable(g.GL_FOG)

    def extra(g, k):
        g.glFogCoordf((-4.0, -1.0, 5.0, 2.0)[k])

    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={}, extra=extra)


# -- 7. DOT3 bump mapping through the combiner -------------------------------------------------------
def normal_map(size: int = 16) -> np.ndarray:
    """An RGB normal map of bumps: n encoded as (n + 1) / 2 (GL_DOT3_RGB's convention)."""
    j, i = np.meshgrid(np.arange(size), np.arange(size))
    u, v = (j + 0.5) / size * 4.0 * np.pi, (i + 0.5) / size * 4.0 * np.pi
    n = np.stack([-0.6 * np.cos(u) * np.sin(v), -0.6 * np.sin(u) * np.cos(v), np.ones_like(u)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return np.rint((n + 1.0) / 2.0 * 255.0).astype(np.uint8)


def dot3_scene(g: Namespace) -> None:
    """Unit 0: the normal map dotted with the light vector (the primary colour, encoded);
    unit 1: a base texture modulated by that diffuse term."""
    setup(g)
    texture_2d(g, 0, normal_map(), filt=g.GL_LINEAR, mode=g.GL_COMBINE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_DOT3_RGB)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_TEXTURE)
    g.glTexEnvi(g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_PRIMARY_COLOR)
    texture_2d(g, 1, checker(8, 8, 2, (230, 180, 120, 255), (180, 120, 90, 255)), mode=g.GL_MODULATE)
    lights = []
    for s, t in UNIT_ST:  # the light direction toward (0.3, 0.6) at height 0.5, per corner
        d = np.array([0.3 - s, 0.6 - t, 0.5])
        d /= np.linalg.norm(d)
        lights.append((*((d + 1.0) / 2.0), 1.0))
    quad(g, -0.9, -0.9, 0.9, 0.9, texcoords={0: UNIT_ST, 1: UNIT_ST}, colors=lights)


# -- the cases --------------------------------------------------------------------------------------
DRAW_PIXELS_QUIRK = ("Mesa 22.3.6 textures glDrawPixels' fragments on units 1.. at (0, 0), not at the raster "
                     "position's texture coordinates of those units (GL 2.1 section 3.6.5)")
GENERATE_SKIP = ("GL_GENERATE_MIPMAP's filter is implementation-dependent: Mesa 22.3.6 blits bilinearly, "
                 "glfixed box-filters (1-3 LSB per level); the frame replay compares glfixed's levels")
GLU_3D_NOTE = None


def cases() -> list[Case]:
    out = []
    for function in RGB_FUNCTIONS:
        for source in SOURCES:
            out.append(Case(f"combine-rgb-{function}-{source}", partial(combine_rgb_scene, function=function,
                                                                        source=source)))
    for function in ALPHA_FUNCTIONS:
        for source in SOURCES:
            out.append(Case(f"combine-alpha-{function}-{source}", partial(combine_alpha_scene, function=function,
                                                                          source=source)))
    for function in RGB_FUNCTIONS:
        out.append(Case(f"combine-scale-{function}", partial(combine_scale_scene, function=function)))
    out.append(Case("combine-unbound-source", combine_unbound_source_scene))
    out.append(Case("combine-unit0", combine_unit0_scene))
    for modes in (("MODULATE", "MODULATE"), ("REPLACE", "ADD"), ("DECAL", "BLEND")):
        out.append(Case(f"two-units-{modes[0]}-{modes[1]}", partial(two_units_scene, modes=modes)))
    out.append(Case("two-units-rgba-decal", partial(two_units_scene, modes=("MODULATE", "DECAL"),
                                                    second_format="RGBA")))
    out.append(Case("four-units", four_units_scene))
    out.append(Case("eight-units", eight_units_scene))
    out.append(Case("unit-gap", unit_gap_scene))
    out.append(Case("unit-matrices-texgen", unit_matrices_scene))
    out.append(Case("client-arrays", client_arrays_scene))
    out.append(Case("display-list", display_list_scene))
    out.append(Case("push-attrib", push_attrib_scene))
    out.append(Case("draw-pixels-two-units", draw_pixels_scene, mesa_quirk=DRAW_PIXELS_QUIRK))
    for face in range(6):
        for filt in ("NEAREST", "LINEAR"):
            out.append(Case(f"cube-face{face}-{filt}", partial(cube_face_scene, face=face, filt=filt)))
    for mode in ("REFLECTION_MAP", "NORMAL_MAP"):
        out.append(Case(f"cube-texgen-{mode}", partial(cube_texgen_scene, mode=mode)))
    out.append(Case("cube-texgen-REFLECTION_MAP-matrix", partial(cube_texgen_scene, mode="REFLECTION_MAP",
                                                                 matrix=True)))
    out.append(Case("cube-mipmapped", partial(cube_texgen_scene, mode="REFLECTION_MAP", filt="LINEAR_MIPMAP_LINEAR",
                                              levels=True)))
    out.append(Case("cube-reflection-lit", cube_reflection_lit_scene))
    for filt in ("NEAREST", "LINEAR"):
        for wrap in ("REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP"):
            out.append(Case(f"tex3d-{filt}-{wrap}", partial(texture_3d_scene, filt=filt, wrap_r=wrap)))
    for source in ("explicit", "glu", "subimage"):
        out.append(Case(f"tex3d-mipmaps-{source}", partial(texture_3d_mipmap_scene, source=source)))
    for setting in LOD_SETTINGS:
        out.append(Case(f"lod-{setting}", partial(lod_scene, setting=setting)))
    out.append(Case("lod-both-biases-trilinear", partial(lod_scene, setting="both-biases",
                                                         min_filter="LINEAR_MIPMAP_LINEAR")))
    out.append(Case("generate-mipmap", generate_mipmap_scene, direct_mesa_skip=GENERATE_SKIP))
    out.append(Case("secondary-color-sum", partial(secondary_color_scene, color_sum=True)))
    out.append(Case("secondary-color-off", partial(secondary_color_scene, color_sum=False)))
    out.append(Case("secondary-color-lit", partial(secondary_color_scene, color_sum=True, lit=True)))
    for mode in ("LINEAR", "EXP", "EXP2"):
        out.append(Case(f"fog-coord-{mode}", partial(fog_coord_scene, mode=mode)))
    out.append(Case("fog-coord-fragment-depth", partial(fog_coord_scene, mode="LINEAR", source="FRAGMENT_DEPTH")))
    out.append(Case("fog-coord-negative", negative_fog_coord_scene,
                    mesa_quirk="Mesa 22.3.6 fogs with |fog coordinate| (its fixed-function vertex program takes "
                               "the absolute value); GL 2.1 section 3.10 uses the coordinate as given"))
    out.append(Case("dot3-bump", dot3_scene))
    return out


CASES = {c.name: c for c in cases()}
