"""The lighting lab's sections as plain data: what the program set, what is forced.

:class:`LabControls` is the panel's override API.  Each setter writes the viewer's
:class:`~glfixed.tracker.overrides.Overrides` (one layer, shared with the viewer's
keys), checks the value against GL's ranges (:mod:`glfixed.tracker.defaults`; a bad
value raises ``ValueError``) and asks for a redraw; :meth:`LabControls.reset` gives a
section back to the program.  Positions and spot directions are in eye space, as the
program's ``glLight`` calls left them.  The Dear ImGui panel (:mod:`glfixed.lab.panel`)
only draws widgets over these calls.
"""

from __future__ import annotations

from collections.abc import Callable

from glfixed import constants as gl
from glfixed.frame import RenderState
from glfixed.tracker import defaults
from glfixed.tracker.overrides import FACES, LIGHT_FIELDS, MATERIAL_FIELDS

#: the sections a Reset gives back to the program
SECTIONS = ("lights", "material", "color material", "light model", "shading", "texturing", "fog")
LIGHT_MODEL_FIELDS = {"ambient": "light_model_ambient", "local_viewer": "local_viewer", "two_side": "two_side",
                      "separate_specular": "separate_specular"}
COLOR_MATERIAL_FIELDS = {"enabled": "color_material", "face": "color_material_face", "mode": "color_material_mode"}
FOG_FIELDS = {"enabled": "fog", "mode": "fog_mode", "density": "fog_density", "start": "fog_start", "end": "fog_end",
              "color": "fog_color"}
SHADE_MODELS = {"flat": gl.GL_FLAT, "smooth": gl.GL_SMOOTH, "per fragment": gl.GL_PER_FRAGMENT_GLFIXED}
SPECULAR_MODELS = {"Blinn (n.h)": gl.GL_BLINN_GLFIXED, "Phong (r.v)": gl.GL_PHONG_REFLECTION_GLFIXED}
ENV_MODES = {"MODULATE": gl.GL_MODULATE, "DECAL": gl.GL_DECAL, "REPLACE": gl.GL_REPLACE, "BLEND": gl.GL_BLEND,
             "ADD": gl.GL_ADD}
FOG_MODES = {"LINEAR": gl.GL_LINEAR, "EXP": gl.GL_EXP, "EXP2": gl.GL_EXP2}
COLOR_MATERIAL_FACES = {"FRONT": gl.GL_FRONT, "BACK": gl.GL_BACK, "FRONT_AND_BACK": gl.GL_FRONT_AND_BACK}
COLOR_MATERIAL_MODES = {"AMBIENT_AND_DIFFUSE": gl.GL_AMBIENT_AND_DIFFUSE, "AMBIENT": gl.GL_AMBIENT,
                        "DIFFUSE": gl.GL_DIFFUSE, "SPECULAR": gl.GL_SPECULAR, "EMISSION": gl.GL_EMISSION}


def _color(value) -> tuple[float, float, float, float]:
    v = tuple(float(c) for c in value)
    if len(v) == 3:
        v += (1.0,)
    if len(v) != 4:
        raise ValueError(f"a colour has 3 or 4 components, not {len(v)}")
    return v  # type: ignore[return-value]


def _in(name: str, value: float, lo: float, hi: float | None = None) -> float:
    value = float(value)
    if value < lo or (hi is not None and value > hi):
        raise ValueError(f"{name} must be in [{lo:g}, {'inf' if hi is None else f'{hi:g}'}], not {value:g}")
    return value


def _light_value(name: str, value):
    if name in ("ambient", "diffuse", "specular"):
        return _color(value)
    if name == "position":
        v = tuple(float(c) for c in value)
        if len(v) == 3:
            v += (1.0,)
        if len(v) != 4:
            raise ValueError("a light position has 3 or 4 components")
        return v
    if name == "spot_direction":
        v = tuple(float(c) for c in value)
        if len(v) != 3:
            raise ValueError("a spot direction has 3 components")
        return v
    if name == "spot_exponent":
        return _in(name, value, *defaults.SPOT_EXPONENT_RANGE)
    if name == "spot_cutoff":
        value = float(value)
        if value != 180.0:
            _in(name, value, *defaults.SPOT_CUTOFF_RANGE)
        return value
    if name in ("constant_attenuation", "linear_attenuation", "quadratic_attenuation"):
        return _in(name, value, 0.0)
    if name == "enabled":
        return bool(value)
    raise ValueError(f"not a light parameter: {name}")


class LabControls:
    """The overrides of the lab's sections on a tracker (``tracker()`` returns the
    current one: a program may replace its context's); ``changed()`` is called after
    every change (the viewer redraws)."""

    def __init__(self, tracker: Callable, changed: Callable[[], None] = lambda: None) -> None:
        self._tracker = tracker
        self._changed = changed

    @property
    def overrides(self):
        return self._tracker().overrides

    def program(self) -> RenderState:
        """The state as the program set it (after its last frame)."""
        return self._tracker().program_state()

    def effective(self) -> RenderState:
        """The state drawn with: the program's with the overrides on top."""
        return self._tracker().render_state()

    def _done(self) -> None:
        self._tracker().changed()
        self._changed()

    # -- lights ------------------------------------------------------------------------------
    def set_light(self, index: int, **values) -> None:
        """Force light ``index``'s parameters: ``enabled``, ``directional`` (w 0 or 1),
        ``position`` (eye space), ``ambient``/``diffuse``/``specular``, ``spot_direction``
        (eye space), ``spot_exponent``, ``spot_cutoff``, the three attenuations."""
        if not 0 <= int(index) < defaults.MAX_LIGHTS:
            raise ValueError(f"light {index}: glfixed has lights 0-{defaults.MAX_LIGHTS - 1}")
        forced = dict(self.overrides.lights.get(int(index), {}))
        directional = values.pop("directional", None)
        for name, value in values.items():
            if name not in LIGHT_FIELDS:
                raise ValueError(f"not a light parameter: {name}")
            forced[name] = _light_value(name, value)
        if directional is not None:
            x, y, z, w = forced.get("position", self.effective().lights[int(index)].position)
            if bool(directional) != (w == 0.0):
                if directional:
                    x, y, z = x / w, y / w, z / w
                forced["position"] = (x, y, z, 0.0 if directional else 1.0)
        if int(index) in self.overrides.lights_off and forced.get("enabled"):
            self.overrides.lights_off = self.overrides.lights_off - {int(index)}
        self.overrides.lights[int(index)] = forced
        self._done()

    # -- material ------------------------------------------------------------------------------
    def set_material(self, face: str, **values) -> None:
        """Force ``face``'s (``"front"``, ``"back"`` or ``"both"``) ambient, diffuse,
        specular, emission or shininess."""
        faces = FACES if face == "both" else (face,)
        for f in faces:
            if f not in FACES:
                raise ValueError(f"face must be 'front', 'back' or 'both', not {face!r}")
        checked = {}
        for name, value in values.items():
            if name not in MATERIAL_FIELDS:
                raise ValueError(f"not a material parameter: {name}")
            checked[name] = _in(name, value, *defaults.SHININESS_RANGE) if name == "shininess" else _color(value)
        for f in faces:
            self.overrides.materials[f] = {**self.overrides.materials.get(f, {}), **checked}
        self._done()

    def set_color_material(self, *, enabled: bool | None = None, face: int | None = None,
                           mode: int | None = None) -> None:
        """Force glColorMaterial's tracking: on/off, face (GL_FRONT ...), mode (GL_AMBIENT_AND_DIFFUSE ...)."""
        if face is not None and face not in COLOR_MATERIAL_FACES.values():
            raise ValueError(f"not a colour material face: {face:#x}")
        if mode is not None and mode not in COLOR_MATERIAL_MODES.values():
            raise ValueError(f"not a colour material mode: {mode:#x}")
        self._set_state(COLOR_MATERIAL_FIELDS, enabled=None if enabled is None else bool(enabled), face=face,
                        mode=mode)

    # -- light model, shading, texturing, fog ------------------------------------------------
    def set_light_model(self, *, ambient=None, local_viewer: bool | None = None, two_side: bool | None = None,
                        separate_specular: bool | None = None) -> None:
        """Force the light model: the global ambient colour, local viewer, two-side, separate specular."""
        self._set_state(LIGHT_MODEL_FIELDS, ambient=None if ambient is None else _color(ambient),
                        local_viewer=None if local_viewer is None else bool(local_viewer),
                        two_side=None if two_side is None else bool(two_side),
                        separate_specular=None if separate_specular is None else bool(separate_specular))

    def set_shading(self, shade_model: int) -> None:
        """GL_FLAT, GL_SMOOTH (per vertex) or GL_PER_FRAGMENT_GLFIXED."""
        if shade_model not in SHADE_MODELS.values():
            raise ValueError(f"not a shade model: {shade_model:#x}")
        self.overrides.shade_model = shade_model
        self._done()

    def set_specular_model(self, model: int) -> None:
        """GL_BLINN_GLFIXED (n.h) or GL_PHONG_REFLECTION_GLFIXED (the textbook's r.v)."""
        if model not in SPECULAR_MODELS.values():
            raise ValueError(f"not a specular model: {model:#x}")
        self.overrides.specular_model = model
        self._done()

    def set_texturing(self, on: bool) -> None:
        """Off forces texturing off; on gives it back to the program (a program without a
        texture has nothing to turn on)."""
        self.overrides.texturing = None if on else False
        self._done()

    def set_env_mode(self, mode: int) -> None:
        """The texture environment's mode (GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD)."""
        if mode not in ENV_MODES.values():
            raise ValueError(f"not a texture environment mode: {mode:#x}")
        self.overrides.env_mode = mode
        self._done()

    def set_fog(self, *, enabled: bool | None = None, mode: int | None = None, density: float | None = None,
                start: float | None = None, end: float | None = None, color=None) -> None:
        """Force fog: on/off, mode (GL_LINEAR, GL_EXP, GL_EXP2), density (>= 0), start, end, colour."""
        if mode is not None and mode not in FOG_MODES.values():
            raise ValueError(f"not a fog mode: {mode:#x}")
        self._set_state(FOG_FIELDS, enabled=None if enabled is None else bool(enabled), mode=mode,
                        density=None if density is None else _in("fog density", density, 0.0),
                        start=None if start is None else float(start), end=None if end is None else float(end),
                        color=None if color is None else _color(color))

    def _set_state(self, names: dict[str, str], **values) -> None:
        for key, value in values.items():
            if value is not None:
                self.overrides.state[names[key]] = value
        self._done()

    # -- reset -----------------------------------------------------------------------------------
    def overridden(self, section: str) -> bool:
        """Whether anything of ``section`` (one of :data:`SECTIONS`, or ``"light N"``) is forced."""
        o = self.overrides
        if section.startswith("light ") and section[6:].isdigit():
            i = int(section[6:])
            return bool(o.lights.get(i)) or i in o.lights_off
        return {
            "lights": bool(o.lights) or bool(o.lights_off),
            "material": any(o.materials.values()),
            "color material": any(k in o.state for k in COLOR_MATERIAL_FIELDS.values()),
            "light model": any(k in o.state for k in LIGHT_MODEL_FIELDS.values()),
            "shading": o.shade_model is not None or o.specular_model is not None or o.lighting is not None,
            "texturing": o.texturing is not None or o.env_mode is not None,
            "fog": any(k in o.state for k in FOG_FIELDS.values()),
        }[section]

    def reset(self, section: str = "all") -> None:
        """Give ``section`` (one of :data:`SECTIONS`, ``"light N"`` or ``"all"``) back to the program."""
        o = self.overrides
        sections = SECTIONS if section == "all" else (section,)
        for name in sections:
            if name.startswith("light ") and name[6:].isdigit():
                o.lights.pop(int(name[6:]), None)
                o.lights_off = o.lights_off - {int(name[6:])}
            elif name == "lights":
                o.lights.clear()
                o.lights_off = frozenset()
            elif name == "material":
                o.materials.clear()
            elif name in ("color material", "light model", "fog"):
                fields_of = {"color material": COLOR_MATERIAL_FIELDS, "light model": LIGHT_MODEL_FIELDS,
                             "fog": FOG_FIELDS}[name]
                for key in fields_of.values():
                    o.state.pop(key, None)
            elif name == "shading":
                o.shade_model = o.specular_model = o.lighting = None
            elif name == "texturing":
                o.texturing = o.env_mode = None
            else:
                raise ValueError(f"no section {name!r}: one of {', '.join(SECTIONS)}, 'light N' or 'all'")
        self._done()
