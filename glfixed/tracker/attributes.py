"""glPushAttrib / glPopAttrib: the server attribute stack (GL 2.1 section 6.1.14).

Each attribute group names the parts of the tracker it saves (GL 2.1 tables
6.5-6.30, the parts glfixed keeps).  A pop restores exactly what the matching
push saved.
"""

from __future__ import annotations

import copy

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.tracker import defaults

MAX_ATTRIB_STACK_DEPTH = 16

_LIGHT_CAPS = (GL_LIGHTING, GL_COLOR_MATERIAL, *(GL_LIGHT0 + i for i in range(defaults.MAX_LIGHTS)))
#: per group: the capabilities, raster entries and tracker parts it saves
_GROUPS: dict[int, dict[str, tuple]] = {
    GL_CURRENT_BIT: {"current": ("color", "normal", "texcoord")},
    GL_POINT_BIT: {"caps": (GL_POINT_SMOOTH,), "raster": (GL_POINT_SIZE,)},
    GL_LINE_BIT: {"caps": (GL_LINE_SMOOTH, GL_LINE_STIPPLE), "raster": (GL_LINE_WIDTH,)},
    GL_POLYGON_BIT: {"caps": (GL_CULL_FACE, GL_POLYGON_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_STIPPLE),
                     "raster": (GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_POLYGON_MODE)},
    GL_LIGHTING_BIT: {"caps": _LIGHT_CAPS, "raster": (GL_SHADE_MODEL,), "lighting": ()},
    GL_DEPTH_BUFFER_BIT: {"caps": (GL_DEPTH_TEST,), "raster": (GL_DEPTH_FUNC, GL_DEPTH_CLEAR_VALUE, GL_DEPTH_WRITEMASK)},
    GL_VIEWPORT_BIT: {"raster": (GL_VIEWPORT,)},
    GL_TRANSFORM_BIT: {"caps": (GL_NORMALIZE, GL_RESCALE_NORMAL), "matrix_mode": ()},
    GL_ENABLE_BIT: {"caps": tuple(defaults.CAPABILITIES)},
    GL_COLOR_BUFFER_BIT: {"caps": (GL_BLEND, GL_DITHER, GL_ALPHA_TEST),
                          "raster": (GL_BLEND_SRC, GL_BLEND_DST, GL_COLOR_CLEAR_VALUE,
                                     *defaults.ALPHA_TEST_DEFAULTS)},
    GL_FOG_BIT: {"caps": (GL_FOG,), "raster": tuple(defaults.FOG_DEFAULTS)},
    GL_HINT_BIT: {"raster": tuple(defaults.HINT_DEFAULTS)},
    GL_TEXTURE_BIT: {"caps": (GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
                              GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q), "textures": ()},
}


def save(tracker, mask: int) -> dict:
    """What ``mask``'s groups hold now."""
    saved: dict = {"caps": {}, "raster": {}}
    for bit, parts in _GROUPS.items():
        if not mask & bit:
            continue
        for cap in parts.get("caps", ()):
            saved["caps"][cap] = tracker.caps[cap]
        for pname in parts.get("raster", ()):
            saved["raster"][pname] = tracker.raster[pname]
        if "current" in parts:
            v = tracker.vertices
            saved["current"] = (v.color, v.normal, v.texcoord)
        if "lighting" in parts:
            lighting = tracker.lighting
            saved["lighting"] = copy.deepcopy((lighting.lights, lighting.materials, lighting.model,
                                               lighting.color_material_face, lighting.color_material_mode))
        if "matrix_mode" in parts:
            saved["matrix_mode"] = tracker.matrices.mode
        if "textures" in parts:
            textures = tracker.textures
            saved["textures"] = copy.deepcopy((textures.bindings, textures.env, textures.texgen))
    return saved


def restore(tracker, saved: dict) -> None:
    tracker.caps.update(saved["caps"])
    tracker.raster.update(saved["raster"])
    if "current" in saved:
        v = tracker.vertices
        v.color, v.normal, v.texcoord = saved["current"]
    if "lighting" in saved:
        lighting = tracker.lighting
        (lighting.lights, lighting.materials, lighting.model,
         lighting.color_material_face, lighting.color_material_mode) = saved["lighting"]
    if "matrix_mode" in saved:
        tracker.matrices.mode = saved["matrix_mode"]
    if "textures" in saved:
        tracker.textures.restore_attributes(*saved["textures"])
    tracker.changed()


class AttribStack:
    """The stack glPushAttrib pushes onto."""

    def __init__(self) -> None:
        self.entries: list[dict] = []

    def push(self, tracker, mask: int) -> None:
        if len(self.entries) >= MAX_ATTRIB_STACK_DEPTH:
            raise GLError(GL_STACK_OVERFLOW, "glPushAttrib: the attribute stack is full")
        self.entries.append(save(tracker, int(mask)))

    def pop(self, tracker) -> None:
        if not self.entries:
            raise GLError(GL_STACK_UNDERFLOW, "glPopAttrib: the attribute stack is empty")
        restore(tracker, self.entries.pop())
