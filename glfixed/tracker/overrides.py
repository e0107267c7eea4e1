"""What an interactive viewer forces on top of a program's own state."""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

import numpy as np

from glfixed.constants import GL_LINE
from glfixed.frame import LightState, MaterialState, RenderState

#: the RenderState fields :attr:`Overrides.state` may force (the light model, colour
#: material and fog: the lighting lab's sections)
STATE_FIELDS = frozenset({
    "light_model_ambient", "local_viewer", "two_side", "separate_specular",
    "color_material", "color_material_face", "color_material_mode",
    "fog", "fog_mode", "fog_density", "fog_start", "fog_end", "fog_color",
})
LIGHT_FIELDS = frozenset(f.name for f in fields(LightState))
MATERIAL_FIELDS = frozenset(f.name for f in fields(MaterialState))
FACES = ("front", "back")


@dataclass
class Overrides:
    """What an interactive viewer forces on top of a program's state.

    None (or a missing key) leaves the program's value.  ``view`` is premultiplied
    onto every draw's modelview (lights stay where the program put them in eye
    space).  ``lights`` maps a light's index to the :class:`~glfixed.frame.LightState`
    fields forced on it (positions and spot directions in eye space), ``materials``
    ``"front"``/``"back"`` to :class:`~glfixed.frame.MaterialState` fields, ``state``
    :data:`STATE_FIELDS` to values, ``env_mode`` the texture environment's mode.
    ``lights_off`` (the viewer's keys 0-7) wins over ``lights``.  Call
    :meth:`Tracker.changed` after changing a field.
    """

    lighting: bool | None = None
    lights_off: frozenset[int] = frozenset()  # indices 0-7 forced off
    shade_model: int | None = None
    specular_model: int | None = None
    texturing: bool | None = None  # False: texturing forced off
    wireframe: bool = False  # both faces drawn as lines (glPolygonMode(GL_FRONT_AND_BACK, GL_LINE))
    view: np.ndarray | None = None
    lights: dict[int, dict[str, object]] = field(default_factory=dict)
    materials: dict[str, dict[str, object]] = field(default_factory=dict)
    state: dict[str, object] = field(default_factory=dict)
    env_mode: int | None = None

    def apply(self, state: RenderState) -> RenderState:
        changes: dict[str, object] = {}
        if self.lighting is not None:
            changes["lighting"] = self.lighting
        if self.lights or self.lights_off:
            lights = []
            for i, light in enumerate(state.lights):
                forced = self.lights.get(i)
                if forced:
                    light = replace(light, **forced)
                if i in self.lights_off:
                    light = replace(light, enabled=False)
                lights.append(light)
            changes["lights"] = tuple(lights)
        for face in FACES:
            forced = self.materials.get(face)
            if forced:
                name = f"{face}_material"
                changes[name] = replace(getattr(state, name), **forced)
        changes.update(self.state)
        if self.shade_model is not None:
            changes["shade_model"] = self.shade_model
        if self.specular_model is not None:
            changes["specular_model"] = self.specular_model
        if self.texturing is False:
            changes["texture"] = None
            changes["texture_units"] = ()
            changes["bump_map"] = None
        elif self.env_mode is not None and state.texture is not None:
            changes["texture"] = replace(state.texture, env_mode=self.env_mode)
        if self.wireframe:
            changes["polygon_mode_front"] = changes["polygon_mode_back"] = GL_LINE
        return replace(state, **changes) if changes else state
