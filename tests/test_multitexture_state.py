"""GL 1.2-1.4 texture state through the GL layer, against Mesa's state machine: the units
(glActiveTexture, glClientActiveTexture, glMultiTexCoord, per-unit enables, bindings,
matrices, environments, texgen, client arrays), GL_COMBINE's parameters, cube maps, 3D
textures, the level-of-detail parameters, the secondary colour and the fog coordinate;
their queries (glGet, glGetTexEnv, glGetTexGen, glGetTexParameter, glGetTexLevelParameter,
glGetTexImage) and their errors.

Each probe issues the same calls on a fresh Mesa compatibility context (PyOpenGL) and on
glfixed, and returns what it reads: the two lists must be equal.  Where glfixed follows GL
1.4 and Mesa (a GL 4.5 compatibility context) allows more, the test says so.
"""

from __future__ import annotations

import glfixed.contexts.compat  # noqa: F401  (before anything imports OpenGL.GL)

import numpy as np
import pytest

import glfixed
from texture_scenes import glfixed_namespace, pyopengl_namespace, rgba_texels

pytestmark = pytest.mark.needs("legacy")


class Probe:
    """Calls on one namespace, recording each call's GL error and each query's value."""

    def __init__(self, g, mesa: bool) -> None:
        self.g, self.mesa, self.out = g, mesa, []

    def __call__(self, name: str, *args) -> None:
        """Run g.<name>(*args); record the error it left (0 for none)."""
        fn = getattr(self.g, name)
        if self.mesa:
            from OpenGL.error import GLError

            try:
                fn(*args)
                error = self.g.glGetError()
            except GLError as e:
                error = e.err
        else:
            fn(*args)
            error = self.g.glGetError()
        self.out.append((name, error))

    def get(self, name: str, *args) -> None:
        """Record g.<name>(*args) as a list of numbers (rounded to float32)."""
        value = getattr(self.g, name)(*args)
        values = np.asarray(value, dtype=np.float64).reshape(-1)
        self.out.append((name, [float(np.float32(v)) for v in values]))
        assert self.g.glGetError() == 0, f"{name}{args} raised an error"


def run_both(probe_fn) -> tuple[list, list]:
    from glfixed.contexts.compat import create_compat_context

    oracle = create_compat_context(8, 8)
    try:
        with oracle.current():
            mesa = Probe(pyopengl_namespace(), mesa=True)
            probe_fn(mesa, mesa.g)
    finally:
        oracle.release()
    ctx = glfixed.create_context(8, 8, backend="cpu")
    try:
        ours = Probe(glfixed_namespace(), mesa=False)
        probe_fn(ours, ours.g)
    finally:
        ctx.release()
    return mesa.out, ours.out


ENV_PNAMES = ("GL_TEXTURE_ENV_MODE", "GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_SOURCE0_RGB", "GL_SOURCE1_RGB",
              "GL_SOURCE2_RGB", "GL_SOURCE0_ALPHA", "GL_SOURCE1_ALPHA", "GL_SOURCE2_ALPHA", "GL_OPERAND0_RGB",
              "GL_OPERAND1_RGB", "GL_OPERAND2_RGB", "GL_OPERAND0_ALPHA", "GL_OPERAND1_ALPHA", "GL_OPERAND2_ALPHA",
              "GL_RGB_SCALE", "GL_ALPHA_SCALE")
UNIT_QUERIES = ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_GEN_S",
                "GL_TEXTURE_GEN_R", "GL_TEXTURE_BINDING_2D", "GL_TEXTURE_BINDING_3D", "GL_TEXTURE_BINDING_CUBE_MAP",
                "GL_CURRENT_TEXTURE_COORDS", "GL_TEXTURE_MATRIX", "GL_TEXTURE_STACK_DEPTH",
                "GL_CURRENT_RASTER_TEXTURE_COORDS", "GL_ACTIVE_TEXTURE")
GLOBAL_QUERIES = ("GL_MAX_TEXTURE_UNITS", "GL_MAX_TEXTURE_COORDS", "GL_MAX_3D_TEXTURE_SIZE",
                  "GL_MAX_CUBE_MAP_TEXTURE_SIZE", "GL_MAX_TEXTURE_LOD_BIAS", "GL_CLIENT_ACTIVE_TEXTURE",
                  "GL_CURRENT_SECONDARY_COLOR", "GL_CURRENT_FOG_COORD", "GL_FOG_COORD_SRC", "GL_COLOR_SUM",
                  "GL_SECONDARY_COLOR_ARRAY", "GL_SECONDARY_COLOR_ARRAY_SIZE", "GL_SECONDARY_COLOR_ARRAY_TYPE",
                  "GL_SECONDARY_COLOR_ARRAY_STRIDE", "GL_FOG_COORD_ARRAY", "GL_FOG_COORD_ARRAY_TYPE",
                  "GL_FOG_COORD_ARRAY_STRIDE", "GL_TEXTURE_COORD_ARRAY", "GL_TEXTURE_COORD_ARRAY_SIZE",
                  "GL_GENERATE_MIPMAP_HINT")


def _unit_state(p, g) -> None:
    for name in UNIT_QUERIES:
        p.get("glGetFloatv", getattr(g, name))
    for name in ENV_PNAMES:
        p.get("glGetTexEnviv", g.GL_TEXTURE_ENV, getattr(g, name))
    p.get("glGetTexEnvfv", g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR)
    p.get("glGetTexEnvfv", g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS)
    p.get("glGetTexEnviv", g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS)
    p.get("glGetTexEnviv", g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR)
    for coord in (g.GL_S, g.GL_R, g.GL_Q):
        p.get("glGetTexGeniv", coord, g.GL_TEXTURE_GEN_MODE)
        p.get("glGetTexGenfv", coord, g.GL_EYE_PLANE)


def probe_defaults(p, g) -> None:
    for name in GLOBAL_QUERIES:
        p.get("glGetFloatv", getattr(g, name))
    for unit in (0, 3, 7):
        p("glActiveTexture", g.GL_TEXTURE0 + unit)
        _unit_state(p, g)


def probe_units_keep_their_own_state(p, g) -> None:
    """Every per-unit piece of state is the active unit's; glMultiTexCoord writes any unit."""
    names = [int(n) for n in g.glGenTextures(3)]
    p("glMultiTexCoord4f", g.GL_TEXTURE3, 0.25, 0.5, 0.75, 2.0)
    p("glMultiTexCoord2f", g.GL_TEXTURE1, -1.0, 3.0)
    p("glMultiTexCoord1f", g.GL_TEXTURE0, 0.125)
    for unit, name, target in ((1, names[0], g.GL_TEXTURE_2D), (2, names[1], g.GL_TEXTURE_CUBE_MAP),
                               (5, names[2], g.GL_TEXTURE_3D)):
        p("glActiveTexture", g.GL_TEXTURE0 + unit)
        p("glBindTexture", target, name)
        p("glEnable", target)
        p("glEnable", g.GL_TEXTURE_GEN_S)
        p("glTexGeni", g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
        p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_COMBINE)
        p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_DOT3_RGBA)
        p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_SOURCE1_RGB, g.GL_TEXTURE0 + unit + 1)
        p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_OPERAND2_ALPHA, g.GL_ONE_MINUS_SRC_ALPHA)
        p("glTexEnvf", g.GL_TEXTURE_ENV, g.GL_RGB_SCALE, 4.0)
        p("glTexEnvfv", g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.1 * unit, 0.2, 0.3, 0.4))
        p("glTexEnvf", g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS, 0.5 * unit)
        p("glMatrixMode", g.GL_TEXTURE)
        p("glTranslatef", float(unit), 0.5, 0.0)
        p("glPushMatrix")
        p("glMatrixMode", g.GL_MODELVIEW)
        p("glRotatef", 30.0, 0.0, 0.0, 1.0)
        p("glTexGenfv", g.GL_R, g.GL_EYE_PLANE, (0.0, 1.0, float(unit), 1.0))
    for unit in range(8):
        p("glActiveTexture", g.GL_TEXTURE0 + unit)
        _unit_state(p, g)


def probe_combine_errors(p, g) -> None:
    p("glActiveTexture", g.GL_TEXTURE2)
    p("glTexEnvf", g.GL_TEXTURE_ENV, g.GL_RGB_SCALE, 3.0)
    p("glTexEnvf", g.GL_TEXTURE_ENV, g.GL_ALPHA_SCALE, 0.5)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_SOURCE0_RGB, g.GL_TEXTURE8)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_SOURCE2_ALPHA, g.GL_TEXTURE7)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_OPERAND0_ALPHA, g.GL_SRC_COLOR)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_COMBINE_ALPHA, g.GL_DOT3_RGB)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_BLEND)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_SUBTRACT)
    p("glTexEnvi", g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_ENV_MODE, g.GL_COMBINE)
    p("glTexEnvf", g.GL_TEXTURE_ENV, g.GL_TEXTURE_LOD_BIAS, 1.0)
    p("glTexEnvf", g.GL_TEXTURE_FILTER_CONTROL, g.GL_TEXTURE_LOD_BIAS, 100.0)
    p("glTexGeni", g.GL_Q, g.GL_TEXTURE_GEN_MODE, g.GL_REFLECTION_MAP)
    p("glTexGeni", g.GL_Q, g.GL_TEXTURE_GEN_MODE, g.GL_NORMAL_MAP)
    p("glTexGeni", g.GL_R, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    p("glTexGeni", g.GL_R, g.GL_TEXTURE_GEN_MODE, g.GL_REFLECTION_MAP)
    p("glClientActiveTexture", g.GL_TEXTURE8)
    p("glFogi", g.GL_FOG_COORD_SRC, g.GL_LINEAR)
    p("glFogi", g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
    _unit_state(p, g)
    p.get("glGetFloatv", g.GL_FOG_COORD_SRC)


def probe_texture_objects(p, g) -> None:
    """Cube maps and 3D textures: images, sub-images, parameters, level queries, errors."""
    cube, volume, plain = (int(n) for n in g.glGenTextures(3))
    p("glBindTexture", g.GL_TEXTURE_CUBE_MAP, cube)
    p("glPixelStorei", g.GL_UNPACK_ALIGNMENT, 1)
    for face in range(6):
        image = rgba_texels(4, 4, seed=face)[..., :3].copy()
        p("glTexImage2D", g.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB,
          g.GL_UNSIGNED_BYTE, image)
    p("glTexImage2D", g.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 1, g.GL_RGB, 2, 1, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
      np.zeros((1, 2, 3), np.uint8))
    p("glTexImage2D", g.GL_TEXTURE_CUBE_MAP, 0, g.GL_RGB, 4, 4, 0, g.GL_RGB, g.GL_UNSIGNED_BYTE,
      np.zeros((4, 4, 3), np.uint8))
    p("glTexSubImage2D", g.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, 1, 2, 2, 1, g.GL_RGB, g.GL_UNSIGNED_BYTE,
      np.full((1, 2, 3), 200, np.uint8))
    p("glTexParameteri", g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_WRAP_R, g.GL_CLAMP_TO_EDGE)
    p("glTexParameterf", g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MIN_LOD, 5.5)
    p("glTexParameterf", g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_MAX_LOD, 1.5)
    p("glTexParameterf", g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_LOD_BIAS, -2.25)
    p("glTexParameteri", g.GL_TEXTURE_CUBE_MAP, g.GL_GENERATE_MIPMAP, g.GL_TRUE)
    p("glTexParameteri", g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_BASE_LEVEL, 2000)
    p("glTexParameteri", g.GL_TEXTURE_CUBE_MAP, g.GL_TEXTURE_WRAP_R, g.GL_MODULATE)
    for pname in ("GL_TEXTURE_WRAP_R", "GL_TEXTURE_MIN_LOD", "GL_TEXTURE_MAX_LOD", "GL_TEXTURE_LOD_BIAS",
                  "GL_GENERATE_MIPMAP", "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL"):
        p.get("glGetTexParameterfv", g.GL_TEXTURE_CUBE_MAP, getattr(g, pname))
        p.get("glGetTexParameteriv", g.GL_TEXTURE_CUBE_MAP, getattr(g, pname))
    for target in (g.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, g.GL_TEXTURE_CUBE_MAP_POSITIVE_Y):
        for pname in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_RED_SIZE"):
            p.get("glGetTexLevelParameteriv", target, 0, getattr(g, pname))
    p.get("glGetTexImage", g.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, g.GL_RGB, g.GL_FLOAT)
    p("glBindTexture", g.GL_TEXTURE_2D, cube)

    p("glBindTexture", g.GL_TEXTURE_3D, volume)
    p("glPixelStorei", g.GL_UNPACK_IMAGE_HEIGHT, 3)
    p("glPixelStorei", g.GL_UNPACK_SKIP_IMAGES, 1)
    p("glTexImage3D", g.GL_TEXTURE_3D, 0, g.GL_RGBA, 4, 2, 2, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE,
      rgba_texels(4, 9, seed=9))
    p("glPixelStorei", g.GL_UNPACK_IMAGE_HEIGHT, 0)
    p("glPixelStorei", g.GL_UNPACK_SKIP_IMAGES, 0)
    p("glTexSubImage3D", g.GL_TEXTURE_3D, 0, 1, 0, 1, 2, 2, 1, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE,
      np.array([10, 20, 30, 40], np.uint8))
    p("glTexImage3D", g.GL_TEXTURE_3D, 1, g.GL_LUMINANCE, 2, 1, 1, 0, g.GL_LUMINANCE, g.GL_UNSIGNED_BYTE,
      np.array([7, 9], np.uint8))
    p("glTexImage3D", g.GL_TEXTURE_3D, 0, g.GL_RGBA, 4096, 1, 1, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, None)
    p("glTexImage3D", g.GL_TEXTURE_2D, 0, g.GL_RGBA, 1, 1, 1, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, None)
    for level in (0, 1):
        for pname in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_DEPTH", "GL_TEXTURE_INTERNAL_FORMAT"):
            p.get("glGetTexLevelParameteriv", g.GL_TEXTURE_3D, level, getattr(g, pname))
    p.get("glGetTexImage", g.GL_TEXTURE_3D, 0, g.GL_RGBA, g.GL_FLOAT)
    p.get("glGetTexParameteriv", g.GL_TEXTURE_3D, g.GL_TEXTURE_WRAP_R)

    p("glBindTexture", g.GL_TEXTURE_2D, plain)
    p("glTexParameterf", g.GL_TEXTURE_2D, g.GL_TEXTURE_LOD_BIAS, 3.7)
    p("glTexParameteri", g.GL_TEXTURE_2D, g.GL_TEXTURE_BASE_LEVEL, -1)
    p.get("glGetTexParameteriv", g.GL_TEXTURE_2D, g.GL_TEXTURE_LOD_BIAS)
    p.get("glGetFloatv", g.GL_TEXTURE_BINDING_3D)
    p.get("glGetFloatv", g.GL_TEXTURE_BINDING_CUBE_MAP)


def probe_colour_and_fog_coordinates(p, g) -> None:
    p("glSecondaryColor3f", 0.5, 0.25, 1.0)
    p.get("glGetFloatv", g.GL_CURRENT_SECONDARY_COLOR)
    p("glSecondaryColor3ub", 255, 0, 128)
    p.get("glGetFloatv", g.GL_CURRENT_SECONDARY_COLOR)
    p("glSecondaryColor3s", -32768, 16384, 32767)
    p.get("glGetFloatv", g.GL_CURRENT_SECONDARY_COLOR)
    p("glFogCoordf", 2.5)
    p.get("glGetFloatv", g.GL_CURRENT_FOG_COORD)
    p("glFogCoorddv", (-1.25,))
    p.get("glGetFloatv", g.GL_CURRENT_FOG_COORD)
    p("glEnable", g.GL_COLOR_SUM)
    p.get("glGetFloatv", g.GL_COLOR_SUM)
    p("glSecondaryColorPointer", 3, g.GL_UNSIGNED_SHORT, 12, np.zeros(12, np.uint16))
    p("glSecondaryColorPointer", 3, g.GL_FLOAT, 16, np.zeros(16, np.float32))
    p("glFogCoordPointer", g.GL_DOUBLE, 16, np.zeros(8, np.float64))
    p("glFogCoordPointer", g.GL_INT, 0, np.zeros(8, np.int32))
    p("glEnableClientState", g.GL_FOG_COORD_ARRAY)
    p("glClientActiveTexture", g.GL_TEXTURE5)
    p("glEnableClientState", g.GL_TEXTURE_COORD_ARRAY)
    p("glTexCoordPointer", 3, g.GL_SHORT, 8, np.zeros(12, np.int16))
    p("glPushAttrib", g.GL_CURRENT_BIT)
    p("glSecondaryColor3f", 0.0, 0.0, 0.0)
    p("glFogCoordf", 9.0)
    p("glPopAttrib")
    for name in GLOBAL_QUERIES:
        p.get("glGetFloatv", getattr(g, name))
    p("glClientActiveTexture", g.GL_TEXTURE0)
    p.get("glGetFloatv", g.GL_TEXTURE_COORD_ARRAY)


def probe_attribute_stacks(p, g) -> None:
    """glPushAttrib(GL_TEXTURE_BIT) saves every unit and the active unit; glPushClientAttrib the
    client active unit and every unit's array."""
    name = int(g.glGenTextures(1))
    p("glActiveTexture", g.GL_TEXTURE4)
    p("glBindTexture", g.GL_TEXTURE_3D, name)
    p("glEnable", g.GL_TEXTURE_3D)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_ADD)
    p("glPushAttrib", g.GL_TEXTURE_BIT)
    p("glDisable", g.GL_TEXTURE_3D)
    p("glBindTexture", g.GL_TEXTURE_3D, 0)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_MODE, g.GL_DECAL)
    p("glActiveTexture", g.GL_TEXTURE1)
    p("glTexEnvi", g.GL_TEXTURE_ENV, g.GL_COMBINE_RGB, g.GL_SUBTRACT)
    p.get("glGetFloatv", g.GL_ACTIVE_TEXTURE)
    p("glPopAttrib")
    p.get("glGetFloatv", g.GL_ACTIVE_TEXTURE)
    _unit_state(p, g)
    p("glActiveTexture", g.GL_TEXTURE1)
    _unit_state(p, g)
    p("glClientActiveTexture", g.GL_TEXTURE2)
    p("glPushClientAttrib", g.GL_CLIENT_VERTEX_ARRAY_BIT)
    p("glClientActiveTexture", g.GL_TEXTURE6)
    p("glEnableClientState", g.GL_TEXTURE_COORD_ARRAY)
    p("glPopClientAttrib")
    p.get("glGetFloatv", g.GL_CLIENT_ACTIVE_TEXTURE)
    p("glClientActiveTexture", g.GL_TEXTURE6)
    p.get("glGetFloatv", g.GL_TEXTURE_COORD_ARRAY)


def probe_raster_units(p, g) -> None:
    """glRasterPos computes every unit's raster texture coordinates (texgen, texture matrix);
    glWindowPos copies the current ones; GL_FOG_COORD makes the fog coordinate the distance."""
    p("glMultiTexCoord2f", g.GL_TEXTURE2, 0.5, 0.25)
    p("glActiveTexture", g.GL_TEXTURE2)
    p("glMatrixMode", g.GL_TEXTURE)
    p("glScalef", 2.0, 3.0, 1.0)
    p("glMatrixMode", g.GL_MODELVIEW)
    p("glActiveTexture", g.GL_TEXTURE3)
    p("glTexGeni", g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_OBJECT_LINEAR)
    p("glTexGenfv", g.GL_S, g.GL_OBJECT_PLANE, (1.0, 2.0, 0.0, 0.5))
    p("glEnable", g.GL_TEXTURE_GEN_S)
    p("glRasterPos2f", 0.25, -0.5)
    for unit in (0, 2, 3):
        p("glActiveTexture", g.GL_TEXTURE0 + unit)
        p.get("glGetFloatv", g.GL_CURRENT_RASTER_TEXTURE_COORDS)
    p.get("glGetFloatv", g.GL_CURRENT_RASTER_DISTANCE)
    p("glFogi", g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
    p("glFogCoordf", 4.5)
    p("glRasterPos2f", 0.25, -0.5)
    p.get("glGetFloatv", g.GL_CURRENT_RASTER_DISTANCE)
    p("glWindowPos2f", 3.0, 4.0)
    p.get("glGetFloatv", g.GL_CURRENT_RASTER_DISTANCE)
    p("glActiveTexture", g.GL_TEXTURE2)
    p.get("glGetFloatv", g.GL_CURRENT_RASTER_TEXTURE_COORDS)


PROBES = [probe_defaults, probe_units_keep_their_own_state, probe_combine_errors, probe_texture_objects,
          probe_colour_and_fog_coordinates, probe_attribute_stacks, probe_raster_units]


@pytest.mark.parametrize("probe", PROBES, ids=[p.__name__[6:] for p in PROBES])
def test_state_and_errors_match_mesa(probe):
    mesa, ours = run_both(probe)
    assert len(mesa) == len(ours) > 10
    for k, (expected, got) in enumerate(zip(mesa, ours)):
        same = got[0] == expected[0] and (got[1] == expected[1] if isinstance(got[1], int) else (
            len(got[1]) == len(expected[1]) and np.allclose(got[1], expected[1], rtol=0, atol=1e-6)))
        assert same, f"step {k}: Mesa {expected}, glfixed {got}"


def test_active_texture_takes_the_gl14_units_only():
    """GL 1.3: glActiveTexture names GL_TEXTURE0 .. GL_TEXTURE<MAX_TEXTURE_UNITS - 1>; Mesa's GL 4.5
    compatibility context accepts any of its 192 combined image units (measured), glfixed records
    GL_INVALID_ENUM beyond its 8 units and changes nothing; glMultiTexCoord of such a unit, which GL
    leaves undefined, is ignored."""
    from glfixed.gl import (GL_ACTIVE_TEXTURE, GL_CURRENT_TEXTURE_COORDS, GL_INVALID_ENUM, GL_TEXTURE0, GL_TEXTURE7,
                            GL_TEXTURE8, glActiveTexture, glGetError, glGetFloatv, glGetIntegerv, glMultiTexCoord2f)

    ctx = glfixed.create_context(4, 4, backend="cpu")
    try:
        glActiveTexture(GL_TEXTURE7)
        glActiveTexture(GL_TEXTURE8)
        assert glGetError() == GL_INVALID_ENUM and glGetIntegerv(GL_ACTIVE_TEXTURE) == GL_TEXTURE7
        glMultiTexCoord2f(GL_TEXTURE8, 5.0, 6.0)
        assert glGetError() == 0 and list(glGetFloatv(GL_CURRENT_TEXTURE_COORDS)) == [0.0, 0.0, 0.0, 1.0]
        glActiveTexture(GL_TEXTURE0)
        assert list(glGetFloatv(GL_CURRENT_TEXTURE_COORDS)) == [0.0, 0.0, 0.0, 1.0]
    finally:
        ctx.release()


def test_extension_names_are_the_core_ones():
    """The ARB/EXT/SGIS names PyOpenGL programs import: the same commands and enums as PyOpenGL's."""
    import importlib

    from glfixed.gl.extension_names import FAMILIES

    for module in FAMILIES:
        ours = importlib.import_module(f"glfixed.gl.{module}")
        theirs = importlib.import_module(f"OpenGL.GL.{module}")
        names = [n for n in dir(theirs) if n.startswith(("gl", "GL_")) and n.endswith(FAMILIES[module][0])]
        assert names, module
        for name in names:
            assert hasattr(ours, name), f"glfixed.gl.{module} lacks {name}"
            if name.startswith("GL_"):
                assert int(getattr(ours, name)) == int(getattr(theirs, name)), name
        assert getattr(ours, FAMILIES[module][1])() is True


def test_secondary_color_pointer_takes_three_components():
    """GL 2.1's glSecondaryColorPointer: size "must be 3" (GL_INVALID_VALUE otherwise), as glfixed
    does; Mesa's GL 4.5 compatibility context also accepts 4 (measured), as GL 3.0 allows."""
    mesa, ours = run_both(lambda p, g: p("glSecondaryColorPointer", 4, g.GL_FLOAT, 0, np.zeros(16, np.float32)))
    assert mesa == [("glSecondaryColorPointer", 0)]
    assert ours == [("glSecondaryColorPointer", 0x0501)]


@pytest.mark.parametrize("bit", ["GL_FOG_BIT", "GL_ENABLE_BIT"])
def test_pop_attrib_restores_the_gl14_fog_state(bit):
    """GL 2.1 table 6.16 puts GL_FOG_COORD_SRC in the fog group and GL_COLOR_SUM in the fog and
    enable groups: glPopAttrib restores them (glfixed).  Mesa 22.3.6 restores neither (measured):
    these are the only differences."""
    def probe(p, g):
        p("glEnable", g.GL_COLOR_SUM)
        p("glPushAttrib", getattr(g, bit))
        p("glFogi", g.GL_FOG_COORD_SRC, g.GL_FOG_COORD)
        p("glFogf", g.GL_FOG_DENSITY, 3.0)
        p("glEnable", g.GL_FOG)
        p("glDisable", g.GL_COLOR_SUM)
        p("glPopAttrib")
        p.get("glGetFloatv", g.GL_FOG_DENSITY)
        p.get("glGetFloatv", g.GL_FOG)
        p.get("glGetFloatv", g.GL_COLOR_SUM)
        p.get("glGetFloatv", g.GL_FOG_COORD_SRC)

    mesa, ours = run_both(probe)
    assert mesa[:-2] == ours[:-2]
    assert ours[-2:] == [("glGetFloatv", [1.0]), ("glGetFloatv", [float(0x8452 if bit == "GL_FOG_BIT" else 0x8451)])]
    assert mesa[-2:] == [("glGetFloatv", [0.0]), ("glGetFloatv", [float(0x8451)])]
