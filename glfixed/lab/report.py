"""A :class:`~glfixed.lab.inspector.PixelExplanation` as a text table (``glfixed explain``)."""

from __future__ import annotations

import numpy as np

from glfixed.constants import GL_ADD, GL_BLEND, GL_DECAL, GL_MODULATE, GL_REPLACE
from glfixed.lab.inspector import PixelExplanation

ENV_NAMES = {GL_MODULATE: "MODULATE", GL_DECAL: "DECAL", GL_REPLACE: "REPLACE", GL_BLEND: "BLEND", GL_ADD: "ADD"}
BAR_WIDTH = 20  # characters for a term of 1.0


def _v(values, digits: int = 4) -> str:
    return " ".join(f"{float(v):{digits + 3}.{digits}f}" for v in values)


def _vec(values) -> str:
    return "(" + ", ".join(f"{float(v):.4f}" for v in values) + ")"


def _bar(rgb) -> str:
    return "#" * int(round(min(max(float(np.max(rgb)), 0.0), 1.0) * BAR_WIDTH))


def _row(label: str, rgb, bar: bool = False) -> str:
    line = f"  {label:<42}{_v(rgb[:3])}"
    if len(rgb) > 3:
        line += f" {float(rgb[3]):7.4f}"
    elif bar:
        line += " " * 8
    return line + (f"  {_bar(rgb[:3])}" if bar else "")


def format_explanation(e: PixelExplanation, title: str = "") -> str:
    """The breakdown as lines of text: terms in the order they add up, with bars."""
    lines = [f"pixel ({e.x}, {e.y}){' of ' + title if title else ''} (origin top left)"]
    if e.source == "nothing":
        lines.append("nothing was drawn or cleared there: the framebuffer's initial colour")
    elif e.source == "clear":
        lines.append(f"glClear's colour {_vec(e.clear_color)}: no fragment was drawn there")
    elif e.source == "pixel rectangle":
        lines.append(f"command {e.draw_index}: a glBitmap / glDrawPixels / glCopyPixels rectangle")
    else:
        lines.append(f"command {e.draw_index}: {e.face} face, {e.shading} shading, "
                     f"lighting {'on' if e.lighting else 'off'}")
        if e.eye is not None:
            lines.append(f"eye-space position {_vec(e.eye)}")
        lines.append(f"  {'':<42}{'r':>7} {'g':>7} {'b':>7} {'a':>7}")
        if e.lighting:
            lines += _lighting_lines(e)
        else:
            lines.append(_row("colour (lighting off)", e.primary))
        for stage in e.textures:
            env = ENV_NAMES.get(stage.env_mode, hex(stage.env_mode))
            lines.append(f"  texture unit {stage.unit}: (s, t) = ({stage.s:.4f}, {stage.t:.4f}), "
                         f"level of detail {stage.lod:.3f}")
            lines.append(_row("  texel (filtered)", stage.texel))
            lines.append(_row(f"  {env}: incoming colour", stage.incoming))
            lines.append(_row(f"  {env}: result", stage.result))
        if e.separate_specular and e.lighting:
            lines.append(_row("+ secondary (specular) colour", e.secondary))
        lines.append(_row("colour sum, clamped", e.color_sum))
        if e.fog_factor is not None:
            lines.append(f"  fog: coordinate {e.fog_coord:.4f}, factor f = {e.fog_factor:.4f}, "
                         f"colour {_vec(e.fog_color[:3])}")
            lines.append(_row("f * colour + (1 - f) * fog colour", e.fragment))
        lines.append(_row("fragment colour", e.fragment))
        lines.append(f"  {'recomputed, 8-bit':<42}{' '.join(f'{int(v):7d}' for v in e.recomputed)}")
    lines += e.notes
    lines.append(f"  {'reference pixel (CPU), 8-bit':<42}{' '.join(f'{int(v):7d}' for v in e.reference)}")
    if e.shown is not None:
        lines.append(f"  {'shown pixel, 8-bit':<42}{' '.join(f'{int(v):7d}' for v in e.shown)}"
                     f"   (difference {e.difference} LSB)")
    for warning in e.warnings():
        lines.append(f"WARNING: {warning}")
    return "\n".join(lines)


def _lighting_lines(e: PixelExplanation) -> list[str]:
    per_vertex = bool(e.vertices)
    lines = []
    if per_vertex:
        lines.append("  (per vertex: the terms below are the vertices' mixed by the fragment's weights)")
    lines.append(_row("emission", e.emission, bar=True))
    lines.append(_row("global ambient (a_cm * a_cs)", e.global_ambient, bar=True))
    for lt in e.lights:
        kind = "directional" if lt.directional else "positional"
        lines.append(f"  light {lt.index} ({kind})")
        for k, p in enumerate(lt.points):
            where = f"vertex {k} (weight {p['weight']:.4f})" if per_vertex else "the fragment"
            base = "r.v" if e.phong else "n.h"
            lines.append(f"    at {where}: attenuation {p['attenuation']:.4f}, spot {p['spot']:.4f}, "
                         f"n.l {p['n_dot_l']:.4f}, {base} {p['specular_base']:.4f}, "
                         f"({base})^{e.shininess:g} {p['specular_factor']:.4f}")
            second = f"r {_vec(p['r'])}" if e.phong else f"h {_vec(p['h'])}"
            lines.append(f"      n {_vec(p['n'])}  l {_vec(p['l'])}  v {_vec(p['v'])}  {second}")
        lines.append(_row(f"  L{lt.index} ambient (att * spot * a_cm * a_cl)", lt.ambient, bar=True))
        lines.append(_row(f"  L{lt.index} diffuse (... * max(n.l, 0) * d d)", lt.diffuse, bar=True))
        lines.append(_row(f"  L{lt.index} specular (... * f * s s)", lt.specular, bar=True))
    lines.append(_row("sum before clamping", e.unclamped, bar=True))
    if per_vertex:
        for k, vertex in enumerate(e.vertices):
            lines.append(_row(f"  vertex {k}: sum, clamped", np.clip(vertex.sum, 0.0, 1.0)))
    lines.append(_row("primary colour (clamped)", e.primary))
    return lines


def summary_rows(e: PixelExplanation) -> list[tuple[str, np.ndarray | None]]:
    """The breakdown as (label, rgb or rgba) rows, for the panel's table (a None value:
    a line of text)."""
    rows: list[tuple[str, np.ndarray | None]] = []
    if e.source != "primitive":
        return rows
    if e.lighting:
        rows += [("emission", e.emission), ("global ambient", e.global_ambient)]
        for lt in e.lights:
            p = max(lt.points, key=lambda q: q["weight"])
            base = "r.v" if e.phong else "n.h"
            rows.append((f"L{lt.index}: att {p['attenuation']:.3f} spot {p['spot']:.3f}", None))
            rows.append((f"L{lt.index} ambient", lt.ambient))
            rows.append((f"L{lt.index} diffuse (n.l {p['n_dot_l']:.3f})", lt.diffuse))
            rows.append((f"L{lt.index} specular (({base})^{e.shininess:g} {p['specular_factor']:.3f})", lt.specular))
        rows.append(("sum before clamping", e.unclamped))
        if e.vertices:
            rows.append(("(per vertex: clamped at each vertex)", None))
    rows.append(("primary colour", e.primary))
    for stage in e.textures:
        env = ENV_NAMES.get(stage.env_mode, hex(stage.env_mode))
        rows.append((f"unit {stage.unit} texel at ({stage.s:.3f}, {stage.t:.3f})", stage.texel))
        rows.append((f"unit {stage.unit} {env}", stage.result))
    if e.separate_specular and e.lighting:
        rows.append(("+ secondary", e.secondary))
    rows.append(("colour sum, clamped", e.color_sum))
    if e.fog_factor is not None:
        rows.append((f"fog f = {e.fog_factor:.3f} (c {e.fog_coord:.3f})", e.fragment))
    rows.append(("fragment", e.fragment))
    return rows


def vector_lines(e: PixelExplanation) -> list[str]:
    """Each light's eye-space vectors at the fragment (per vertex: the heaviest vertex)."""
    lines = []
    for lt in e.lights:
        p = max(lt.points, key=lambda q: q["weight"])
        second = f"r {_vec(p['r'])}" if e.phong else f"h {_vec(p['h'])}"
        lines.append(f"L{lt.index}: n {_vec(p['n'])}  l {_vec(p['l'])}")
        lines.append(f"     v {_vec(p['v'])}  {second}")
    return lines
