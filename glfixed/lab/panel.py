"""The lab's panel in the viewer's window: Dear ImGui (imgui-bundle), drawn by
moderngl-window's integration (``moderngl_window.integrations.imgui_bundle``).

Needs ``pip install 'glfixed[viewer]'``; :func:`panel_problem` says why it cannot
open.  The panel draws widgets over :class:`~glfixed.lab.controls.LabControls`
(each edit is an override), the light markers over the picture, and the pixel
inspector's last :class:`~glfixed.lab.inspector.PixelExplanation` with a bar chart.
The viewer feeds it the window's input (:meth:`LabPanel.mouse_button` and friends
say whether the panel took the event) and calls :meth:`LabPanel.draw` after the
picture is in the window's back buffer.  Closed, it is never called.

``LabPanel.items`` maps each widget's label to its rectangle in window pixels (origin
at the top left) as last drawn, for scripted input and tests.
"""

from __future__ import annotations

import time
import warnings

import numpy as np

from glfixed.errors import ContextError
from glfixed.lab import controls as c
from glfixed.lab.inspector import PixelExplanation
from glfixed.tracker.overrides import FACES

PANEL_WIDTH = 420  # the viewer keeps this much (plus margins) right of the picture
MARKER_RADIUS = 7


def panel_problem() -> str | None:
    """Why the panel cannot open here (imgui-bundle missing), or None."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import imgui_bundle  # noqa: F401
            from moderngl_window.integrations import imgui_bundle as _  # noqa: F401
    except ImportError as error:
        return f"the lab's panel needs imgui-bundle ({error}): pip install 'glfixed[viewer]'"
    return None


def _vec4(values) -> list[float]:
    return [float(v) for v in values]


class LabPanel:
    """The Dear ImGui panel of one window.

    Args:
        window: the viewer's :class:`glfixed.contexts.window.Window`.
        controls: the overrides it edits.
    """

    def __init__(self, window, controls: c.LabControls) -> None:
        problem = panel_problem()
        if problem:
            raise ContextError(problem)
        from imgui_bundle import imgui
        from moderngl_window.integrations.imgui_bundle import ModernglWindowRenderer

        self.imgui = imgui
        self.window = window
        self.controls = controls
        self.context = imgui.create_context()
        imgui.set_current_context(self.context)
        imgui.get_io().set_ini_filename("")  # no imgui.ini in the user's folder
        self.renderer = ModernglWindowRenderer(window._mglw)
        self.explanation: PixelExplanation | None = None
        self.markers: list[tuple[int, float, float, bool]] = []  # (light, x, y, facing) in window pixels
        #: the inspected pixel in window pixels (a crosshair marks it), or None
        self.probe: tuple[float, float] | None = None
        self.items: dict[str, tuple[float, float, float, float]] = {}
        self.rect = (0.0, 0.0, 0.0, 0.0)
        #: sections (and "light N" nodes) to open, and to close, at the next draw (scripts set these)
        self.expand: set[str] = {"material", "shading"}
        self.collapse: set[str] = set()
        self.dirty = True
        self._captured = False
        self._last = time.monotonic()

    # -- input ------------------------------------------------------------------------------
    def inside(self, x: float, y: float) -> bool:
        rx, ry, rw, rh = self.rect
        return rx <= x < rx + rw and ry <= y < ry + rh

    def mouse_button(self, button: int, pressed: bool, x: int, y: int) -> bool:
        """GLUT button ``button`` at window pixel (x, y): True if the panel takes it."""
        io = self.imgui.get_io()
        io.add_mouse_pos_event(float(x), float(y))
        if button in (3, 4):
            if self.inside(x, y) and pressed:
                io.add_mouse_wheel_event(0.0, 1.0 if button == 3 else -1.0)
                self.dirty = True
                return True
            return False
        if pressed == self._captured or (pressed and not self.inside(x, y)):
            return False  # a press outside, or the release of a press that was not the panel's
        self._captured = pressed
        io.add_mouse_button_event({0: 0, 1: 2, 2: 1}[button], pressed)
        self.dirty = True
        return True

    def mouse_motion(self, x: int, y: int) -> bool:
        """The pointer moved to (x, y): True if the panel takes it (a drag that started on it)."""
        self.imgui.get_io().add_mouse_pos_event(float(x), float(y))
        if self._captured or self.inside(x, y):
            self.dirty = True
            return True
        return False

    def wants_keys(self) -> bool:
        """A text field has the keyboard."""
        return bool(self.imgui.get_io().want_text_input)

    def character(self, ch: str) -> None:
        self.imgui.get_io().add_input_character(ord(ch))
        self.dirty = True

    # -- drawing ------------------------------------------------------------------------------
    def draw(self, size: tuple[int, int]) -> None:
        """Lay out and draw the panel (and markers) on the window's current framebuffer."""
        imgui = self.imgui
        imgui.set_current_context(self.context)
        io = imgui.get_io()
        now = time.monotonic()
        io.delta_time = max(now - self._last, 1e-3)
        self._last = now
        io.display_size = imgui.ImVec2(float(size[0]), float(size[1]))
        imgui.new_frame()
        self.items.clear()
        self._draw_markers()
        imgui.set_next_window_pos(imgui.ImVec2(float(size[0] - PANEL_WIDTH - 8), 8.0), imgui.Cond_.always)
        imgui.set_next_window_size(imgui.ImVec2(float(PANEL_WIDTH), float(max(size[1] - 16, 100))), imgui.Cond_.always)
        imgui.begin("glfixed lab")
        pos, extent = imgui.get_window_pos(), imgui.get_window_size()
        self.rect = (pos.x, pos.y, extent.x, extent.y)
        program, effective = self.controls.program(), self.controls.effective()
        self._lights(program, effective)
        self._material(effective)
        self._color_material(effective)
        self._light_model(effective)
        self._shading(effective)
        self._texturing(program, effective)
        self._fog(effective)
        self._inspector()
        imgui.end()
        imgui.render()
        self.window.ctx.screen.use()
        self.renderer.render(imgui.get_draw_data())
        self.dirty = False

    def _note(self, label: str) -> None:
        lo, hi = self.imgui.get_item_rect_min(), self.imgui.get_item_rect_max()
        self.items[label] = (lo.x, lo.y, hi.x - lo.x, hi.y - lo.y)

    def _open_next(self, key: str) -> None:
        if key in self.expand or key in self.collapse:
            self.imgui.set_next_item_open(key in self.expand, self.imgui.Cond_.always)
            self.expand.discard(key)
            self.collapse.discard(key)

    def _header(self, title: str, section: str) -> bool:
        self._open_next(section)
        star = " *" if self.controls.overridden(section) else ""
        opened = self.imgui.collapsing_header(f"{title}{star}###{section}")
        self._note(section)
        return opened

    def _reset(self, section: str) -> None:
        if self.imgui.button(f"Reset###reset {section}"):
            self.controls.reset(section)
        self._note(f"reset {section}")

    def _widget(self, label: str, changed_value, apply) -> None:
        changed, value = changed_value
        self._note(label)
        if changed:
            apply(value)

    def _color(self, label: str, value):
        return self.imgui.color_edit4(label, _vec4(value), self.imgui.ColorEditFlags_.float)

    def _radio(self, label: str, active: bool, apply) -> None:
        if self.imgui.radio_button(label, active):
            apply()
        self._note(label)

    # -- sections -----------------------------------------------------------------------------
    def _lights(self, program, effective) -> None:
        imgui = self.imgui
        if not self._header("Lights", "lights"):
            return
        for i, lt in enumerate(effective.lights):
            kind = "directional" if lt.directional else "positional"
            state = "on" if lt.enabled else "off"
            star = " *" if self.controls.overridden(f"light {i}") else ""
            self._open_next(f"light {i}")
            if not imgui.tree_node(f"Light {i}: {state}, {kind}{star}###light {i}"):
                self._note(f"light {i}")
                continue
            self._note(f"light {i}")
            p = f"light {i} "
            set_light = self.controls.set_light
            self._widget(p + "on", imgui.checkbox(f"on###{p}on", lt.enabled), lambda v, i=i: set_light(i, enabled=v))
            imgui.same_line()
            self._widget(p + "directional", imgui.checkbox(f"directional###{p}directional", lt.directional),
                         lambda v, i=i: set_light(i, directional=v))
            self._widget(p + "position", imgui.drag_float4(f"position (eye)###{p}position", _vec4(lt.position), 0.01),
                         lambda v, i=i: set_light(i, position=v))
            for name in ("ambient", "diffuse", "specular"):
                self._widget(p + name, self._color(f"{name}###{p}{name}", getattr(lt, name)),
                             lambda v, i=i, name=name: set_light(i, **{name: v}))
            att = [lt.constant_attenuation, lt.linear_attenuation, lt.quadratic_attenuation]
            self._widget(p + "attenuation", imgui.drag_float3(f"attenuation c l q###{p}attenuation", att, 0.01, 0.0, 100.0),
                         lambda v, i=i: set_light(i, constant_attenuation=max(v[0], 0.0),
                                                  linear_attenuation=max(v[1], 0.0),
                                                  quadratic_attenuation=max(v[2], 0.0)))
            self._widget(p + "spot", imgui.checkbox(f"spotlight###{p}spot", lt.spot),
                         lambda v, i=i: set_light(i, spot_cutoff=45.0 if v else 180.0))
            if lt.spot:
                self._widget(p + "spot direction",
                             imgui.drag_float3(f"spot direction###{p}spot direction", _vec4(lt.spot_direction), 0.01),
                             lambda v, i=i: set_light(i, spot_direction=v))
                self._widget(p + "spot cutoff", imgui.slider_float(f"cutoff###{p}spot cutoff", lt.spot_cutoff, 0.0, 90.0),
                             lambda v, i=i: set_light(i, spot_cutoff=v))
                self._widget(p + "spot exponent",
                             imgui.slider_float(f"exponent###{p}spot exponent", lt.spot_exponent, 0.0, 128.0),
                             lambda v, i=i: set_light(i, spot_exponent=v))
            self._reset(f"light {i}")
            imgui.tree_pop()
        self._reset("lights")

    def _material(self, effective) -> None:
        imgui = self.imgui
        if not self._header("Material", "material"):
            return
        if imgui.begin_tab_bar("faces"):
            for face in FACES:
                opened, _ = imgui.begin_tab_item(face)
                self._note(f"material {face}")
                if opened:
                    mat = effective.material(face == "back")
                    for name in ("ambient", "diffuse", "specular", "emission"):
                        self._widget(f"{face} {name}", self._color(f"{name}###{face} {name}", getattr(mat, name)),
                                     lambda v, face=face, name=name: self.controls.set_material(face, **{name: v}))
                    self._widget(f"{face} shininess",
                                 imgui.slider_float(f"shininess###{face} shininess", mat.shininess, 0.0, 128.0),
                                 lambda v, face=face: self.controls.set_material(face, shininess=v))
                    imgui.end_tab_item()
            imgui.end_tab_bar()
        self._reset("material")

    def _color_material(self, effective) -> None:
        imgui = self.imgui
        if not self._header("Colour material", "color material"):
            return
        self._widget("color material on", imgui.checkbox("glColorMaterial###color material on", effective.color_material),
                     lambda v: self.controls.set_color_material(enabled=v))
        self._combo("color material face", "face", c.COLOR_MATERIAL_FACES, effective.color_material_face,
                    lambda v: self.controls.set_color_material(face=v))
        self._combo("color material mode", "mode", c.COLOR_MATERIAL_MODES, effective.color_material_mode,
                    lambda v: self.controls.set_color_material(mode=v))
        self._reset("color material")

    def _combo(self, key: str, label: str, choices: dict[str, int], current: int, apply) -> None:
        names, values = list(choices), list(choices.values())
        index = values.index(current) if current in values else 0
        changed, chosen = self.imgui.combo(f"{label}###{key}", index, names)
        self._note(key)
        if changed:
            apply(values[chosen])

    def _light_model(self, effective) -> None:
        imgui = self.imgui
        if not self._header("Light model", "light model"):
            return
        lm = self.controls.set_light_model
        self._widget("light model ambient", self._color("ambient###light model ambient", effective.light_model_ambient),
                     lambda v: lm(ambient=v))
        self._widget("local viewer", imgui.checkbox("local viewer", effective.local_viewer), lambda v: lm(local_viewer=v))
        self._widget("two side", imgui.checkbox("two-sided", effective.two_side), lambda v: lm(two_side=v))
        self._widget("separate specular", imgui.checkbox("separate specular", effective.separate_specular),
                     lambda v: lm(separate_specular=v))
        self._reset("light model")

    def _shading(self, effective) -> None:
        imgui = self.imgui
        if not self._header("Shading", "shading"):
            return
        for name, value in c.SHADE_MODELS.items():
            self._radio(name, effective.shade_model == value, lambda value=value: self.controls.set_shading(value))
            imgui.same_line()
        imgui.new_line()
        for name, value in c.SPECULAR_MODELS.items():
            self._radio(name, effective.specular_model == value,
                        lambda value=value: self.controls.set_specular_model(value))
            imgui.same_line()
        imgui.new_line()
        self._reset("shading")

    def _texturing(self, program, effective) -> None:
        imgui = self.imgui
        if not self._header("Texturing", "texturing"):
            return
        if program.texture is None:
            imgui.text_disabled("the program draws without a texture")
        else:
            self._widget("texturing on", imgui.checkbox("texturing###texturing on", effective.texture is not None),
                         self.controls.set_texturing)
            if effective.texture is not None:
                self._combo("env mode", "texenv", c.ENV_MODES, effective.texture.env_mode, self.controls.set_env_mode)
        self._reset("texturing")

    def _fog(self, effective) -> None:
        imgui = self.imgui
        if not self._header("Fog", "fog"):
            return
        fog = self.controls.set_fog
        self._widget("fog on", imgui.checkbox("fog###fog on", effective.fog), lambda v: fog(enabled=v))
        self._combo("fog mode", "mode", c.FOG_MODES, effective.fog_mode, lambda v: fog(mode=v))
        self._widget("fog density", imgui.drag_float("density###fog density", effective.fog_density, 0.01, 0.0, 10.0),
                     lambda v: fog(density=max(v, 0.0)))
        self._widget("fog start", imgui.drag_float("start###fog start", effective.fog_start, 0.05),
                     lambda v: fog(start=v))
        self._widget("fog end", imgui.drag_float("end###fog end", effective.fog_end, 0.05), lambda v: fog(end=v))
        self._widget("fog color", self._color("colour###fog color", effective.fog_color),
                     lambda v: fog(color=v))
        self._reset("fog")

    # -- the inspector --------------------------------------------------------------------------
    def _inspector(self) -> None:
        imgui = self.imgui
        self._open_next("inspector")
        opened = imgui.collapsing_header("Pixel inspector###inspector", imgui.TreeNodeFlags_.default_open)
        self._note("inspector")
        if not opened:
            return
        e = self.explanation
        if e is None:
            imgui.text_wrapped("Click a pixel of the picture to see how its colour was made.")
            return
        from glfixed.lab.report import summary_rows, vector_lines

        where = f"pixel ({e.x}, {e.y}): {e.source}"
        if e.source == "primitive":
            where += f", {e.face} face, {e.shading}"
        imgui.text_wrapped(where)
        for warning in e.warnings():
            imgui.text_colored(imgui.ImVec4(1.0, 0.35, 0.3, 1.0), f"WARNING: {warning}")
        self._note("inspector text")
        self._bar_chart(e)
        rows = summary_rows(e)
        if rows and imgui.begin_table("terms", 5, imgui.TableFlags_.row_bg | imgui.TableFlags_.sizing_fixed_fit):
            for label, value in rows:
                imgui.table_next_row()
                imgui.table_set_column_index(0)
                imgui.text_unformatted(label)
                if value is not None:
                    for k, v in enumerate(value[:4]):
                        imgui.table_set_column_index(k + 1)
                        imgui.text_unformatted(f"{float(v):.3f}")
            imgui.end_table()
        for line in [f"recomputed {tuple(int(v) for v in e.recomputed)}" if e.recomputed is not None else "",
                     f"reference  {tuple(int(v) for v in e.reference)}",
                     f"shown      {tuple(int(v) for v in e.shown)}" if e.shown is not None else ""]:
            if line:
                imgui.text_unformatted(line)
        if e.lights and imgui.tree_node("vectors (eye space)"):
            for line in vector_lines(e):
                imgui.text_unformatted(line)
            imgui.tree_pop()
        for note in e.notes:
            imgui.text_wrapped(note)

    def _bar_chart(self, e: PixelExplanation) -> None:
        imgui = self.imgui
        bars = e.bars() + ([("sum", e.unclamped)] if e.unclamped is not None else [])
        if not bars:
            return
        draw = imgui.get_window_draw_list()
        origin = imgui.get_cursor_screen_pos()
        label_w, bar_w, row_h = 110.0, float(PANEL_WIDTH - 150), 14.0
        colours = ((1.0, 0.3, 0.3, 1.0), (0.3, 0.9, 0.3, 1.0), (0.4, 0.5, 1.0, 1.0))
        for k, (label, rgb) in enumerate(bars):
            y = origin.y + k * row_h
            draw.add_text(imgui.ImVec2(origin.x, y), imgui.color_convert_float4_to_u32(imgui.ImVec4(1, 1, 1, 1)), label)
            for ch in range(3):
                top = y + 1 + ch * 4
                width = bar_w * min(max(float(rgb[ch]), 0.0), 1.0)
                colour = imgui.color_convert_float4_to_u32(imgui.ImVec4(*colours[ch]))
                draw.add_rect_filled(imgui.ImVec2(origin.x + label_w, top),
                                     imgui.ImVec2(origin.x + label_w + width, top + 3), colour)
        imgui.dummy(imgui.ImVec2(label_w + bar_w, row_h * len(bars)))
        self._note("bar chart")

    def _draw_markers(self) -> None:
        imgui = self.imgui
        draw = imgui.get_foreground_draw_list()
        for index, x, y, facing in self.markers:
            colour = imgui.color_convert_float4_to_u32(imgui.ImVec4(1.0, 0.85, 0.2, 1.0))
            dark = imgui.color_convert_float4_to_u32(imgui.ImVec4(0.0, 0.0, 0.0, 1.0))
            centre = imgui.ImVec2(float(x), float(y))
            if facing:
                draw.add_circle_filled(centre, MARKER_RADIUS, colour)
                draw.add_circle(centre, MARKER_RADIUS, dark, 0, 1.5)
            else:
                draw.add_circle(centre, MARKER_RADIUS, colour, 0, 2.0)
            draw.add_text(imgui.ImVec2(float(x) + MARKER_RADIUS + 2, float(y) - MARKER_RADIUS), colour, f"L{index}")
        if self.probe is not None:
            x, y = self.probe[0] + 0.5, self.probe[1] + 0.5
            cross = imgui.color_convert_float4_to_u32(imgui.ImVec4(1.0, 0.2, 0.8, 1.0))
            for (ax, ay), (bx, by) in (((x - 9, y), (x - 3, y)), ((x + 3, y), (x + 9, y)),
                                       ((x, y - 9), (x, y - 3)), ((x, y + 3), (x, y + 9))):
                draw.add_line(imgui.ImVec2(ax, ay), imgui.ImVec2(bx, by), cross, 2.0)

    def release(self) -> None:
        self.renderer.shutdown()
        self.imgui.destroy_context(self.context)
