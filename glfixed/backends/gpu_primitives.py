"""The GPU backend's path for polygons not all filled and for stippled lines.

Core-profile GL cannot give each face its own polygon mode, draw only a
polygon's boundary edges, or stipple lines.  For such a draw the backend:

1. runs the fixed-function vertex stage (the same program variant) with
   transform feedback, capturing gl_Position and every output per vertex;
2. hands the captured vertices to :mod:`glfixed.backends.primitive_pipeline`,
   which clips, culls, offsets and splits them into triangles, lines and points
   as GL says (and as Mesa's draw module does);
3. draws the resulting runs, in order, through a pass-through vertex stage into
   the same fragment stage, so texturing, fog, the alpha test, the polygon stipple
   (filled runs only), blending and the depth test are the GPU's as for any draw.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import moderngl
import numpy as np

from glfixed.backends.primitive_pipeline import (AA_LINE, Layout, Viewport, exact_clip_xy, exact_viewport, line_runs,
                                                 point_runs, triangle_runs, vertex_rows)
from glfixed.backends.shader_source import TEXTURE_UNITS
from glfixed.frame import LINES, POINTS, TRIANGLES, Draw

_MODES = {POINTS: moderngl.POINTS, LINES: moderngl.LINES, TRIANGLES: moderngl.TRIANGLES}


def needs_primitive_stage(draw: Draw) -> bool:
    """Whether ``draw`` has polygons drawn as lines or points, stippled lines, or
    antialiased lines or points."""
    if draw.vertices_per_primitive == TRIANGLES:
        return draw.state.unfilled
    if draw.vertices_per_primitive == LINES:
        return draw.state.line_stipple is not None or draw.state.line_smooth
    return draw.state.point_smooth


def stage_defines(defines: dict[str, Any], passthrough: bool) -> dict[str, Any]:
    """The program variant's defines for capturing (clip planes are the pipeline's) or drawing."""
    d = {k: v for k, v in defines.items() if k != "CLIP_PLANES"}
    d["STAGE_SECONDARY"] = True  # one layout of captured outputs, secondary colour included
    if passthrough:
        d["PASSTHROUGH"] = True
    return d


def varyings(defines: dict[str, Any]) -> list[tuple[str, int]]:
    """The vertex stage's outputs (name, components) for ``defines``, as fixed.glsl declares them."""
    out = [("gl_Position", 4)]
    if defines.get("LIGHTING") and defines.get("PER_FRAGMENT"):
        out += [("v_eye", 4), ("v_normal", 3), ("v_normal_length", 1), ("v_color", 4)]
    else:
        out += [("v_front", 4), ("v_front_secondary", 4)]
        if defines.get("LIGHTING") and defines.get("TWO_SIDE"):
            out += [("v_back", 4), ("v_back_secondary", 4)]
    if defines.get("U0_TARGET") or defines.get("BUMP"):
        out.append(("v_texcoord", 4))
    # units 1..7 with a texture: their coordinates after texgen and the texture matrix
    out += [(f"v_texcoord{unit}", 4) for unit in range(1, TEXTURE_UNITS) if defines.get(f"U{unit}_TARGET")]
    if defines.get("FOG"):
        out.append(("v_fog_coord", 1))
    return out


def layout(outputs: list[tuple[str, int]], defines: dict[str, Any]) -> tuple[Layout, list[tuple[str, int]]]:
    """The pipeline's view of the captured attributes (all outputs but gl_Position), and the
    pass-through stage's inputs (name, components) in column order."""
    columns: dict[str, slice] = {}
    start = 0
    inputs = [("a_position", 4)]
    for name, n in outputs[1:]:
        columns[name] = slice(start, start + n)
        inputs.append(("a_" + name[2:], n))
        start += n
    lay = Layout(size=start)
    if "v_back" in columns:
        lay.two_side = [(columns["v_front"], columns["v_back"]), (columns["v_front_secondary"], columns["v_back_secondary"])]
    if defines.get("FLAT") and "v_front" in columns:
        lay.flat = [columns[n] for n in ("v_front", "v_front_secondary", "v_back", "v_back_secondary") if n in columns]
    if defines.get("LIGHTING") and defines.get("PER_FRAGMENT") and defines.get("TWO_SIDE"):
        lay.back_facing = start
        lay.size += 1
        inputs.append(("a_back_facing", 1))
    return lay, inputs


class PrimitiveStage:
    """Captures, assembles on the CPU and draws the draws :func:`needs_primitive_stage` names.

    Args:
        ctx: the backend's ModernGL context.
        make_program: ``(defines, varyings or None)`` -> the backend's program object
            (``.program``, ``.uniforms``, ``.defines``), cached by the caller or not.
        bind: ``(program, draw, kind)`` sets the program's uniforms, uniform block and
            textures for ``draw`` drawn as primitives of ``kind``.
    """

    def __init__(self, ctx: moderngl.Context, make_program: Callable, bind: Callable) -> None:
        self.ctx = ctx
        self._make_program = make_program
        self._bind = bind
        self._programs: dict[tuple, Any] = {}

    def release(self) -> None:
        """Free the programs this stage built."""
        for prog in self._programs.values():
            prog.release()
        self._programs.clear()

    def _program(self, defines: dict[str, Any], capture: bool):
        key = (tuple(defines.items()), capture)
        prog = self._programs.get(key)
        if prog is None:
            names = [name for name, _ in varyings(defines)] if capture else None
            prog = self._make_program(stage_defines(defines, not capture), names)
            self._programs[key] = prog
        return prog

    def draw(self, draw: Draw, defines: dict[str, Any], vertices: tuple, rows: np.ndarray | None = None) -> None:
        """Draw ``draw``; ``vertices`` is its vertex buffer as a ModernGL content tuple
        (buffer, format, attribute names...), as the backend lays it out, and ``rows``
        the buffer row of each of the draw's vertices (None: vertex i is row i)."""
        outputs = varyings(defines)
        lay, inputs = layout(outputs, defines)
        count = len(draw.position) if rows is None else int(rows.max()) + 1
        captured = self._capture(draw, defines, vertices, outputs, count)
        if rows is not None:
            captured = captured[rows]
        state = draw.state
        attrs = captured[:, 4:]
        if lay.back_facing is not None:
            attrs = np.concatenate([attrs, np.zeros((len(attrs), 1), np.float32)], axis=1)
        eye = np.asarray(draw.position, np.float64) @ np.asarray(draw.modelview, np.float64).T
        rows, dist_cols = vertex_rows(captured[:, :4], attrs, eye, state, Viewport(state.viewport))
        if draw.vertices_per_primitive == TRIANGLES:
            runs = triangle_runs(rows, dist_cols, draw.indices, draw.edge_flags, draw.stipple_restart, state, lay)
        elif draw.vertices_per_primitive == POINTS:
            runs = point_runs(rows, dist_cols, draw.indices, state)
        else:
            runs = line_runs(rows, dist_cols, draw.indices, draw.stipple_restart, state, lay)
        if runs:
            self._render(draw, defines, runs, inputs, lay.size)

    def _capture(self, draw: Draw, defines: dict[str, Any], vertices: tuple,
                 outputs: list[tuple[str, int]], n: int) -> np.ndarray:
        """(n, 4 + attributes) float32: what the vertex stage writes for each of the
        buffer's first ``n`` rows."""
        prog = self._program(defines, capture=True)
        width = sum(c for _, c in outputs)
        out = self.ctx.buffer(reserve=max(n, 1) * width * 4)
        vao = self.ctx.vertex_array(prog.program, [vertices], skip_errors=True)
        try:
            self._bind(prog, draw, TRIANGLES)
            vao.transform(out, mode=moderngl.POINTS, vertices=n)
            return np.frombuffer(out.read(), np.float32)[: n * width].reshape(n, width).copy()
        finally:
            vao.release()
            out.release()

    def _render(self, draw: Draw, defines: dict[str, Any], runs, inputs: list[tuple[str, int]], size: int) -> None:
        if any(run.smooth for run in runs):  # each run on its own: smooth ones have their own program
            for run in runs:
                if run.smooth:
                    self._render_smooth(draw, defines, run, inputs, size)
                else:
                    self._render(draw, defines, [run], inputs, size)
            return
        prog = self._program(defines, capture=False)
        columns = np.concatenate([np.r_[0:4], 8 + np.arange(size)])
        data = np.concatenate([run.vertices[:, columns] for run in runs]).astype(np.float32)
        # lines go to the rasterizer at exactly the window positions the pipeline cut
        # them at, as Mesa's stipple stage hands its own on (a unit in the last place
        # decides a 45-degree line's pixels)
        exact = exact_viewport(draw.state.viewport, (self.ctx.fbo.width, self.ctx.fbo.height))
        first = 0
        for run in runs:
            count = len(run.vertices)
            if run.kind == LINES and exact is not None:
                data[first:first + count, 0:2] = exact_clip_xy(run.vertices[:, 4:8], exact)
            first += count
        vbo = self.ctx.buffer(np.ascontiguousarray(data).tobytes())
        fmt = " ".join(f"{n}f" for _, n in inputs)
        vao = self.ctx.vertex_array(prog.program, [(vbo, fmt, *(name for name, _ in inputs))], skip_errors=True)
        try:
            first = 0
            for run in runs:
                count = len(run.vertices)
                self._bind(prog, draw, run.kind)
                if run.kind == LINES and exact is not None:
                    self.ctx.viewport = (-exact, -exact, 2 * exact, 2 * exact)
                vao.render(_MODES[run.kind], vertices=count, first=first)
                self.ctx.viewport = tuple(int(v) for v in draw.state.viewport)
                first += count
        finally:
            vao.release()
            vbo.release()

    def _render_smooth(self, draw: Draw, defines: dict[str, Any], run, inputs: list[tuple[str, int]],
                       size: int) -> None:
        """The quads of antialiased lines or points (:mod:`glfixed.backends.antialias`): triangles
        with the coverage attribute, neither stippled nor culled, at exactly the window
        positions the quads were built at."""
        aa_defines = dict(defines, AA_LINE=run.smooth == AA_LINE, AA_POINT=run.smooth != AA_LINE)
        prog = self._program(aa_defines, capture=False)
        columns = np.concatenate([np.r_[0:4], 8 + np.arange(size)])
        data = np.concatenate([run.vertices[:, columns], run.coverage], axis=1).astype(np.float32)
        exact = exact_viewport(draw.state.viewport, (self.ctx.fbo.width, self.ctx.fbo.height))
        if exact is not None:
            data[:, 0:2] = exact_clip_xy(run.vertices[:, 4:8], exact)
        vbo = self.ctx.buffer(np.ascontiguousarray(data).tobytes())
        fmt = " ".join(f"{n}f" for _, n in inputs) + " 4f"
        names = [name for name, _ in inputs] + ["a_aa"]
        vao = self.ctx.vertex_array(prog.program, [(vbo, fmt, *names)], skip_errors=True)
        try:
            self._bind(prog, draw, LINES)  # no polygon stipple, no point size
            if exact is not None:
                self.ctx.viewport = (-exact, -exact, 2 * exact, 2 * exact)
            vao.render(moderngl.TRIANGLES, vertices=len(data))
            self.ctx.viewport = tuple(int(v) for v in draw.state.viewport)
        finally:
            vao.release()
            vbo.release()
