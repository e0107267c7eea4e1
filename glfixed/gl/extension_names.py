"""The extension names of glfixed's GL 1.2-1.4 texturing and colour features.

PyOpenGL programs written for GL 1.2 drivers use the ARB/EXT/SGIS forms of what GL 1.3
and 1.4 made core: ``glActiveTextureARB``, ``glMultiTexCoord2fARB``, ``GL_TEXTURE0_ARB``,
``GL_COMBINE_ARB``, ``glSecondaryColor3fEXT`` ... (from ``OpenGL.GL.ARB.multitexture``
and the like).  Each is the core command or enum under another name; ``from glfixed.gl
import *`` gives them all, and ``glfixed.gl.ARB.multitexture`` (and each other module
:data:`FAMILIES` names) gives one family with its ``glInit...()`` check, so an import
of ``OpenGL.GL.ARB.multitexture`` swaps to ``glfixed.gl.ARB.multitexture``.
"""

from __future__ import annotations

from glfixed import constants
from glfixed.gl import multitexture, texture

_MULTITEXCOORDS = [f"glMultiTexCoord{n}{s}{v}" for n in (1, 2, 3, 4) for s in "dfis" for v in ("", "v")]
_SECONDARY = [f"glSecondaryColor3{s}{v}" for s in ("b", "d", "f", "i", "s", "ub", "ui", "us") for v in ("", "v")]
_FOG_COORDS = ["glFogCoordf", "glFogCoordfv", "glFogCoordd", "glFogCoorddv"]
_COMBINE = ["GL_COMBINE", "GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_RGB_SCALE", "GL_ADD_SIGNED", "GL_INTERPOLATE",
            "GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS", *(f"GL_SOURCE{i}_{c}" for i in range(3) for c in ("RGB", "ALPHA")),
            *(f"GL_OPERAND{i}_{c}" for i in range(3) for c in ("RGB", "ALPHA"))]
_CUBE_MAP = ["GL_NORMAL_MAP", "GL_REFLECTION_MAP", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_BINDING_CUBE_MAP",
             *(f"GL_TEXTURE_CUBE_MAP_{s}_{a}" for s in ("POSITIVE", "NEGATIVE") for a in "XYZ"),
             "GL_PROXY_TEXTURE_CUBE_MAP", "GL_MAX_CUBE_MAP_TEXTURE_SIZE"]

#: module (under glfixed.gl) -> (suffix, its glInit function, core commands, core enums)
FAMILIES: dict[str, tuple[str, str, list[str], list[str]]] = {
    "ARB.multitexture": ("ARB", "glInitMultitextureARB", ["glActiveTexture", "glClientActiveTexture", *_MULTITEXCOORDS],
                         ["GL_ACTIVE_TEXTURE", "GL_CLIENT_ACTIVE_TEXTURE", "GL_MAX_TEXTURE_UNITS",
                          *(f"GL_TEXTURE{i}" for i in range(32))]),
    "ARB.texture_env_combine": ("ARB", "glInitTextureEnvCombineARB", [], [*_COMBINE, "GL_SUBTRACT"]),
    "ARB.texture_env_dot3": ("ARB", "glInitTextureEnvDot3ARB", [], ["GL_DOT3_RGB", "GL_DOT3_RGBA"]),
    "ARB.texture_env_crossbar": ("ARB", "glInitTextureEnvCrossbarARB", [], []),
    "ARB.texture_env_add": ("ARB", "glInitTextureEnvAddARB", [], []),
    "ARB.texture_cube_map": ("ARB", "glInitTextureCubeMapARB", [], _CUBE_MAP),
    "ARB.texture_border_clamp": ("ARB", "glInitTextureBorderClampARB", [], ["GL_CLAMP_TO_BORDER"]),
    "ARB.texture_mirrored_repeat": ("ARB", "glInitTextureMirroredRepeatARB", [], ["GL_MIRRORED_REPEAT"]),
    "EXT.texture_env_combine": ("EXT", "glInitTextureEnvCombineEXT", [], _COMBINE),
    "EXT.texture_cube_map": ("EXT", "glInitTextureCubeMapEXT", [], _CUBE_MAP),
    "EXT.texture_lod_bias": ("EXT", "glInitTextureLodBiasEXT", [],
                             ["GL_MAX_TEXTURE_LOD_BIAS", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS"]),
    "EXT.texture3D": ("EXT", "glInitTexture3DEXT", ["glTexImage3D", "glTexSubImage3D"],
                      ["GL_TEXTURE_3D", "GL_PROXY_TEXTURE_3D", "GL_TEXTURE_DEPTH", "GL_TEXTURE_WRAP_R",
                       "GL_MAX_3D_TEXTURE_SIZE", "GL_PACK_SKIP_IMAGES", "GL_PACK_IMAGE_HEIGHT",
                       "GL_UNPACK_SKIP_IMAGES", "GL_UNPACK_IMAGE_HEIGHT"]),
    "EXT.secondary_color": ("EXT", "glInitSecondaryColorEXT", [*_SECONDARY, "glSecondaryColorPointer"],
                            ["GL_COLOR_SUM", "GL_CURRENT_SECONDARY_COLOR", "GL_SECONDARY_COLOR_ARRAY",
                             *(f"GL_SECONDARY_COLOR_ARRAY_{f}" for f in ("SIZE", "TYPE", "STRIDE", "POINTER"))]),
    "EXT.fog_coord": ("EXT", "glInitFogCoordEXT", [*_FOG_COORDS, "glFogCoordPointer"],
                      ["GL_FOG_COORDINATE_SOURCE", "GL_FOG_COORDINATE", "GL_FRAGMENT_DEPTH",
                       "GL_CURRENT_FOG_COORDINATE", "GL_FOG_COORDINATE_ARRAY",
                       *(f"GL_FOG_COORDINATE_ARRAY_{f}" for f in ("TYPE", "STRIDE", "POINTER"))]),
    "SGIS.generate_mipmap": ("SGIS", "glInitGenerateMipmapSGIS", [], ["GL_GENERATE_MIPMAP", "GL_GENERATE_MIPMAP_HINT"]),
    "SGIS.texture_lod": ("SGIS", "glInitTextureLodSGIS", [],
                         ["GL_TEXTURE_MIN_LOD", "GL_TEXTURE_MAX_LOD", "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL"]),
}


def _core(name: str):
    for module in (multitexture, texture, constants):
        if hasattr(module, name):
            return getattr(module, name)
    raise AttributeError(name)


def _supported() -> bool:
    """The extension's glInit check: glfixed provides it (as Mesa does on llvmpipe)."""
    return True


def family(module: str) -> dict[str, object]:
    """The names of ``module`` (e.g. ``"ARB.multitexture"``): suffixed commands and enums, and glInit."""
    suffix, init, commands, enums = FAMILIES[module]
    names: dict[str, object] = {f"{name}{suffix}": _core(name) for name in commands}
    names.update({f"{name}_{suffix}": _core(name) for name in enums})
    names[init] = _supported
    return names


_exports: dict[str, object] = {}
for _module in FAMILIES:
    _exports.update(family(_module))
globals().update(_exports)

__all__ = list(_exports)
