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
    GL_CURRENT_BIT: {"current": ("color", "normal", "texcoord"), "raster_position": (), "edge_flag": ()},
    GL_PIXEL_MODE_BIT: {"pixel_mode": (), "raster": (GL_READ_BUFFER,)},
    GL_POINT_BIT: {"caps": (GL_POINT_SMOOTH,), "raster": (GL_POINT_SIZE,)},
    GL_LINE_BIT: {"caps": (GL_LINE_SMOOTH, GL_LINE_STIPPLE),
                  "raster": (GL_LINE_WIDTH, GL_LINE_STIPPLE_PATTERN, GL_LINE_STIPPLE_REPEAT)},
    GL_POLYGON_BIT: {"caps": (GL_CULL_FACE, GL_POLYGON_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
                              GL_POLYGON_OFFSET_POINT, GL_POLYGON_STIPPLE),
                     "raster": (GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_POLYGON_MODE, GL_POLYGON_OFFSET_FACTOR,
                                GL_POLYGON_OFFSET_UNITS)},
    GL_POLYGON_STIPPLE_BIT: {"polygon_stipple": ()},
    GL_LIGHTING_BIT: {"caps": _LIGHT_CAPS, "raster": (GL_SHADE_MODEL,), "lighting": ()},
    GL_DEPTH_BUFFER_BIT: {"caps": (GL_DEPTH_TEST,), "raster": (GL_DEPTH_FUNC, GL_DEPTH_CLEAR_VALUE, GL_DEPTH_WRITEMASK)},
    GL_VIEWPORT_BIT: {"raster": (GL_VIEWPORT, GL_DEPTH_RANGE)},
    GL_TRANSFORM_BIT: {"caps": (GL_NORMALIZE, GL_RESCALE_NORMAL, *(GL_CLIP_PLANE0 + i for i in range(defaults.MAX_CLIP_PLANES))),
                       "matrix_mode": (), "clip_planes": ()},
    GL_ENABLE_BIT: {"caps": tuple(defaults.CAPABILITIES), "unit_enables": ()},
    GL_COLOR_BUFFER_BIT: {"caps": (GL_BLEND, GL_DITHER, GL_ALPHA_TEST, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP),
                          "raster": (GL_BLEND_SRC, GL_BLEND_DST, GL_COLOR_CLEAR_VALUE,
                                     *defaults.ALPHA_TEST_DEFAULTS, GL_COLOR_WRITEMASK, GL_DRAW_BUFFER,
                                     GL_LOGIC_OP_MODE)},
    GL_SCISSOR_BIT: {"caps": (GL_SCISSOR_TEST,), "raster": (GL_SCISSOR_BOX,)},
    GL_STENCIL_BUFFER_BIT: {"caps": (GL_STENCIL_TEST,),
                            "raster": (*defaults.STENCIL_FRONT, *defaults.STENCIL_BACK, GL_STENCIL_CLEAR_VALUE)},
    GL_MULTISAMPLE_BIT: {"caps": (GL_MULTISAMPLE,)},
    GL_FOG_BIT: {"caps": (GL_FOG, GL_COLOR_SUM), "raster": tuple(defaults.FOG_DEFAULTS)},
    GL_HINT_BIT: {"raster": tuple(defaults.HINT_DEFAULTS)},
    GL_MULTISAMPLE_BIT: {"caps": (GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
                                  GL_SAMPLE_COVERAGE), "raster": tuple(defaults.SAMPLE_COVERAGE_DEFAULTS)},
    GL_ACCUM_BUFFER_BIT: {"raster": (GL_ACCUM_CLEAR_VALUE,)},
    GL_EVAL_BIT: {"caps": (GL_AUTO_NORMAL, *(GL_MAP1_COLOR_4 + i for i in range(9)),
                           *(GL_MAP2_COLOR_4 + i for i in range(9))), "evaluators": ()},
    # every unit's enables, bindings, environment and texgen, and the active unit
    GL_TEXTURE_BIT: {"textures": ()},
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
            saved["current"] = (v.color, v.normal, v.texcoord, v.extra)
        if "lighting" in parts:
            lighting = tracker.lighting
            saved["lighting"] = copy.deepcopy((lighting.lights, lighting.materials, lighting.model,
                                               lighting.color_material_face, lighting.color_material_mode))
        if "matrix_mode" in parts:
            saved["matrix_mode"] = tracker.matrices.mode
        if "raster_position" in parts:
            saved["raster_position"] = tracker.pixels.raster.copy()
        if "pixel_mode" in parts:
            saved["pixel_mode"] = tracker.pixels.save()
        if "edge_flag" in parts:
            saved["edge_flag"] = tracker.vertices.edge_flag
        if "polygon_stipple" in parts:
            saved["polygon_stipple"] = tracker.polygon_stipple
        if "clip_planes" in parts:
            saved["clip_planes"] = list(tracker.clip_planes.planes)
        if "evaluators" in parts:
            saved["evaluators"] = tracker.evaluators.snapshot()
        if "textures" in parts:
            saved["textures"] = tracker.textures.save_units()
        if "unit_enables" in parts:
            saved["unit_enables"] = tracker.textures.save_enables()
    return saved


def restore(tracker, saved: dict) -> None:
    tracker.caps.update(saved["caps"])
    tracker.raster.update(saved["raster"])
    if "current" in saved:
        v = tracker.vertices
        v.color, v.normal, v.texcoord, extra = saved["current"]
        v._set_extra(extra)
    if "lighting" in saved:
        lighting = tracker.lighting
        (lighting.lights, lighting.materials, lighting.model,
         lighting.color_material_face, lighting.color_material_mode) = saved["lighting"]
    if "matrix_mode" in saved:
        tracker.matrices.mode = saved["matrix_mode"]
    if "raster_position" in saved:
        tracker.pixels.raster = saved["raster_position"].copy()
    if "pixel_mode" in saved:
        tracker.pixels.restore(saved["pixel_mode"])
    if "edge_flag" in saved:
        tracker.vertices.edge_flag = saved["edge_flag"]
    if "polygon_stipple" in saved:
        tracker.polygon_stipple = saved["polygon_stipple"]
    if "clip_planes" in saved:
        tracker.clip_planes.planes = list(saved["clip_planes"])
    if "evaluators" in saved:
        tracker.evaluators.restore(saved["evaluators"])
    if "unit_enables" in saved:
        tracker.textures.restore_enables(saved["unit_enables"])
    if "textures" in saved:
        tracker.textures.restore_units(saved["textures"])
        tracker.matrices.select_texture_unit(tracker.textures.active)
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
