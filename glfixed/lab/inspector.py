"""The pixel inspector: how one pixel's colour was made, term by term.

:func:`explain_pixel` runs a frame's commands through the CPU reference
(:mod:`glfixed.backends.cpu`) with only the inspected pixel's fragments kept, finds
the fragment that wrote the pixel last, and evaluates that fragment again with the
same functions the reference renders with, keeping every stage:

* lighting: :func:`glfixed.backends.cpu.lighting.light_terms` (emission, global
  ambient, then per light attenuation, spot factor, ambient, diffuse n.l,
  specular (n.h)^s or (r.v)^s with the eye-space vectors), the sums before and
  after clamping.  Per fragment the terms are the fragment's; per vertex (smooth)
  they are evaluated at the primitive's vertices, clamped there, and the
  fragment's colour is their mix with the fragment's weights (flat: the
  provoking vertex's);
* texturing: per texture unit, the coordinates, level of detail, the filtered
  sample and the texture environment's result;
* the colour sum (plus the secondary colour), clamped, then fog.

The fragment's recomputed colour must equal the reference's pixel (the same code);
the colour a window or a GPU backend showed is compared with it, and
:attr:`PixelExplanation.mismatch` is true past 1 LSB.  The re-evaluation starts
from a cleared framebuffer: a frame that draws over what earlier frames left (no
glClear) is explained from its own commands only, and the warning says so when that
changes the pixel.  Multisampling is not re-evaluated (the pixel centre's fragment is).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from glfixed.constants import GL_FLAT, GL_PER_FRAGMENT_GLFIXED, GL_SMOOTH
from glfixed.frame import BACK, FRONT, Clear, CopyPixels, Draw, FramebufferConfig, PixelRect, SwapBuffers
from glfixed.backends.cpu.fog_alpha import fog_factor
from glfixed.backends.cpu.framebuffer import Framebuffer, quantize
from glfixed.backends.cpu.lighting import LightingTerms, light_terms
from glfixed.backends.cpu.pipeline import DrawRenderer, _vertex_stage
from glfixed.backends.cpu.pixels import draw_rect, read_copy

SHADING_NAMES = {GL_FLAT: "flat", GL_SMOOTH: "smooth (per vertex)", GL_PER_FRAGMENT_GLFIXED: "per fragment"}


@dataclass
class LightExplanation:
    """One light's share at the fragment.  The colours are the terms as summed (for
    per-vertex shading: the vertices' terms mixed with the fragment's weights); the
    scalars and vectors are those at each point evaluated (``points``: the fragment,
    or the primitive's vertices)."""

    index: int
    directional: bool
    ambient: np.ndarray  # (3,)
    diffuse: np.ndarray  # (3,)
    specular: np.ndarray  # (3,)
    points: list[dict]  # each: weight, attenuation, spot, n_dot_l, specular_base, specular_factor, n, l, v, h, r


@dataclass
class VertexColor:
    """A vertex of a per-vertex-lit primitive: its weight in the fragment and its colour
    sum before and after clamping (primary rgb + specular, or primary and secondary)."""

    weight: float
    eye: np.ndarray
    sum: np.ndarray  # (3,) unclamped ambient + diffuse + specular
    primary: np.ndarray  # (4,) clamped
    secondary: np.ndarray  # (3,) clamped


@dataclass
class TextureStage:
    """One texture unit's work on the fragment: the data a texture unit has, so several
    units read as a list of these."""

    unit: int
    target: int
    s: float
    t: float
    lod: float
    texel: np.ndarray  # (4,) the filtered sample
    env_mode: int
    incoming: np.ndarray  # (4,) the colour before this unit
    result: np.ndarray  # (4,) after its texture environment


@dataclass
class PixelExplanation:
    """How pixel (x, y) got its colour (x, y: image pixels, origin at the top left)."""

    x: int
    y: int
    #: "primitive", "pixel rectangle", "clear" or "nothing" (the initial colour)
    source: str
    #: the reference's pixel, (4,) uint8
    reference: np.ndarray
    #: what was shown there (a window's or a GPU backend's picture), or None
    shown: np.ndarray | None = None
    draw_index: int | None = None
    lighting: bool = False
    shading: str = ""
    face: str = "front"
    eye: np.ndarray | None = None  # the fragment's eye-space position
    emission: np.ndarray | None = None  # (3,)
    global_ambient: np.ndarray | None = None  # (3,)
    lights: list[LightExplanation] = field(default_factory=list)
    vertices: list[VertexColor] = field(default_factory=list)
    #: the lighting sums (for per-vertex shading, mixed from the vertices' unclamped sums)
    ambient_diffuse: np.ndarray | None = None
    specular: np.ndarray | None = None
    unclamped: np.ndarray | None = None  # (3,) ambient_diffuse + specular
    separate_specular: bool = False
    #: the specular term's base: n.h (GL's Blinn half vector) or r.v (the textbook's Phong)
    phong: bool = False
    shininess: float = 0.0
    #: the fragment's colours before texturing (clamped: lit, or the current colour)
    primary: np.ndarray | None = None  # (4,)
    secondary: np.ndarray | None = None  # (3,)
    textures: list[TextureStage] = field(default_factory=list)
    textured: np.ndarray | None = None  # (4,) after the last texture unit
    color_sum: np.ndarray | None = None  # (4,) textured + secondary, clamped
    fog_coord: float | None = None
    fog_factor: float | None = None
    fog_color: np.ndarray | None = None
    fragment: np.ndarray | None = None  # (4,) the fragment's final colour, float
    recomputed: np.ndarray | None = None  # (4,) uint8, the fragment's colour as stored
    blended: bool = False
    clear_color: np.ndarray | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def difference(self) -> int | None:
        """The largest channel difference between the shown and the reference colour."""
        if self.shown is None:
            return None
        channels = 4 if len(self.shown) == 4 else 3
        return int(np.abs(self.shown[:channels].astype(int) - self.reference[:channels].astype(int)).max())

    @property
    def mismatch(self) -> bool:
        """The shown colour and the recomputed one differ by more than 1 LSB."""
        return self.difference is not None and self.difference > 1

    def warnings(self) -> list[str]:
        out = []
        if self.mismatch:
            out.append(f"the shown colour {tuple(int(v) for v in self.shown)} differs from the recomputed "
                       f"{tuple(int(v) for v in self.reference)} by {self.difference} LSB (more than 1)")
        if self.recomputed is not None and not self.blended and \
                np.abs(self.recomputed.astype(int) - self.reference.astype(int)).max() > 0:
            out.append("the fragment's colour is not the stored one (colour mask or logic op)")
        return out

    def bars(self) -> list[tuple[str, np.ndarray]]:
        """The terms as (label, rgb) for a bar chart, in the order they add up."""
        if not self.lighting or self.emission is None:
            return []
        out = [("emission", self.emission), ("global ambient", self.global_ambient)]
        for lt in self.lights:
            out += [(f"L{lt.index} ambient", lt.ambient), (f"L{lt.index} diffuse", lt.diffuse),
                    (f"L{lt.index} specular", lt.specular)]
        return out


class _Recorder(DrawRenderer):
    """A DrawRenderer that keeps the fragments of one pixel and remembers its writers."""

    def __init__(self, fb: Framebuffer, pixel: int | None) -> None:
        super().__init__(fb)
        self.pixel = pixel
        self.target = pixel
        #: per colour buffer: [(draw index, ctx, prim, lam, blended)] of the writes since its last clear
        self.writes: dict[int, list] = {b: [] for b in fb.colors}
        self.draw_index = -1

    def fragment_stage(self, st, ctx, prims, prim, pix, lam, z) -> None:
        if self.pixel is not None:
            keep = pix == self.pixel
            if not keep.any():
                return
            prim, pix, lam, z = prim[keep], pix[keep], lam[keep], z[keep]
        super().fragment_stage(st, ctx, prims, prim, pix, lam, z)

    def written(self, ctx, prim, lam, pix, st) -> None:
        hit = pix == self.target
        if not hit.any():
            return
        k = int(np.nonzero(hit)[0][-1])
        blended = bool(st.blend or st.logic_op is not None)
        names = st.draw_buffers if st.draw_buffers is not None else (self.fb.config.default_buffer,)
        for name in names:
            entry = (self.draw_index, ctx, int(prim[k]), np.array(lam[k]), blended)
            if blended:
                self.writes[name].append(entry)
            else:
                self.writes[name] = [entry]


def _covers(clear: Clear, x: int, y: int) -> bool:
    if clear.scissor is None:
        return True
    sx, sy, sw, sh = clear.scissor
    return sx <= x < sx + sw and sy <= y < sy + sh


def explain_pixel(commands: list, width: int, height: int, x: int, y: int,
                  config: FramebufferConfig | None = None, shown=None, buffer: int = FRONT) -> PixelExplanation:
    """Explain pixel (x, y) (origin at the top left, as images and GLUT's mouse) of the
    picture ``commands`` draw on a ``width`` x ``height`` framebuffer with ``config``'s
    buffers, as ``buffer`` (the front buffer: what a window shows) holds it at the end.
    ``shown``: the colour shown there (RGB or RGBA uint8), compared with the reference's."""
    if not (0 <= x < width and 0 <= y < height):
        raise ValueError(f"pixel ({x}, {y}) is outside the {width}x{height} picture")
    config = config if config is not None else FramebufferConfig()
    fb = Framebuffer(width, height, FramebufferConfig(double=config.double, alpha=config.alpha,
                                                      depth_bits=config.depth_bits, stencil_bits=config.stencil_bits))
    gy = height - 1 - y  # GL's rows count from the bottom
    target = gy * width + x
    copies = any(isinstance(c, CopyPixels) for c in commands)
    rec = _Recorder(fb, None if copies else target)
    rec.target = target
    clears: dict[int, np.ndarray | None] = {b: None for b in fb.colors}
    for i, cmd in enumerate(commands):
        rec.draw_index = i
        if isinstance(cmd, Clear):
            fb.clear(cmd)
            if cmd.color is not None and _covers(cmd, x, gy):
                names = cmd.draw_buffers if cmd.draw_buffers is not None else (config.default_buffer,)
                for name in names:
                    rec.writes[name] = []
                    clears[name] = np.asarray(cmd.color, np.float64)
        elif isinstance(cmd, Draw):
            rec.render(cmd)
        elif isinstance(cmd, SwapBuffers):
            fb.swap()
            if config.double:  # the back buffer's colour becomes the front's
                rec.writes[FRONT] = list(rec.writes[BACK])
                clears[FRONT] = clears[BACK]
        elif isinstance(cmd, PixelRect):
            draw_rect(rec, cmd)
        elif isinstance(cmd, CopyPixels):
            draw_rect(rec, read_copy(fb, cmd))
    reference = fb.colors[buffer][gy, x].copy()
    out = PixelExplanation(x, y, "nothing", reference)
    if shown is not None:
        out.shown = np.asarray(shown, np.uint8).reshape(-1)[:4]
    writes = rec.writes[buffer]
    if not writes:
        if clears[buffer] is not None:
            out.source, out.clear_color = "clear", clears[buffer]
        return out
    index, ctx, prim, lam, blended = writes[-1]
    out.draw_index, out.blended = index, blended
    if blended and len(writes) > 1:
        out.notes.append(f"blended over {len(writes) - 1} earlier fragment(s) and the cleared colour; "
                         "the terms are the last fragment's")
    elif blended:
        out.notes.append("blended over the colour buffer; the terms are the fragment's")
    if not hasattr(ctx, "draw"):  # a glBitmap / glDrawPixels rectangle
        out.source = "pixel rectangle"
        rgba = ctx.shade(np.zeros(1, np.int64), lam[None], np.array([target]))
        out.fragment, out.recomputed = rgba[0], quantize(rgba)[0]
        return out
    out.source = "primitive"
    _explain_fragment(out, ctx, prim, lam, target)
    return out


def _explain_fragment(out: PixelExplanation, ctx, prim: int, lam: np.ndarray, pix: int) -> None:
    draw, st = ctx.draw, ctx.draw.state
    trace: dict = {}
    rgba = ctx.shade(np.array([prim]), lam[None], np.array([pix]), trace=trace)
    out.lighting = bool(st.lighting)
    out.shading = SHADING_NAMES.get(st.shade_model, hex(st.shade_model))
    back = bool(trace["back"][0]) if "back" in trace else (not bool(trace["front"][0]) and _two_side_lit(st, draw))
    out.face = "back" if back else "front"
    mu = trace["mu"][0]
    out.eye = _fragment_eye(ctx, prim, mu)
    out.primary, out.secondary = trace["primary"][0], trace["secondary"][0]
    if st.lighting:
        if "eye" in trace:  # per fragment
            terms = light_terms(st, trace["eye"], trace["normal"], trace["color"], back=back)
            _take_terms(out, terms, np.ones(1), st)
        else:
            weights, vertices = _vertex_weights(ctx, prim, mu)
            if st.shade_model == GL_FLAT:
                weights = np.zeros_like(weights)
                weights[-1] = 1.0  # the provoking vertex: the primitive's last
            lay, _ = _vertex_stage(draw, True, False)
            eye = lay.parts[list(lay.slots).index("eye")][vertices]
            nrm = lay.parts[list(lay.slots).index("nrm")][vertices]
            col = lay.parts[list(lay.slots).index("col")][vertices]
            terms = light_terms(st, eye, nrm, col, back=back)
            _take_terms(out, terms, weights, st)
            primary, secondary = terms.colors()
            sums = terms.ambient_diffuse + terms.specular
            out.vertices = [VertexColor(float(w), eye[j], sums[j], primary[j], secondary[j])
                            for j, w in enumerate(weights)]
    for unit in trace.get("textures", []):
        out.textures.append(TextureStage(unit["unit"], unit["texture"].target, float(unit["s"][0]),
                                         float(unit["t"][0]), float(unit["lod"][0]), unit["texel"][0],
                                         unit["env_mode"], unit["incoming"][0], unit["result"][0]))
    out.textured = trace["textured"][0]
    out.color_sum = trace["sum"][0]
    if "fog_coord" in trace:
        out.fog_coord = float(trace["fog_coord"][0])
        out.fog_factor = float(fog_factor(st, trace["fog_coord"][:1])[0])
        out.fog_color = np.clip(np.asarray(st.fog_color, np.float64), 0.0, 1.0)
    out.fragment = rgba[0]
    out.recomputed = quantize(rgba)[0]


def _two_side_lit(st, draw) -> bool:
    return bool(st.lighting and st.two_side and draw.vertices_per_primitive == 3)


def _take_terms(out: PixelExplanation, terms: LightingTerms, weights: np.ndarray, st) -> None:
    """The terms of the points of ``terms``, mixed with ``weights``."""
    w = weights[:, None]
    out.emission = (w * terms.emission).sum(axis=0)
    out.global_ambient = (w * terms.global_ambient).sum(axis=0)
    out.ambient_diffuse = (w * terms.ambient_diffuse).sum(axis=0)
    out.specular = (w * terms.specular).sum(axis=0)
    out.unclamped = out.ambient_diffuse + out.specular
    out.separate_specular = terms.separate_specular
    out.phong, out.shininess = terms.phong, terms.shininess
    for lt in terms.lights:
        points = []
        for j, weight in enumerate(weights):
            points.append(dict(
                weight=float(weight), attenuation=float(lt.attenuation[j]), spot=float(lt.spot[j]),
                n_dot_l=float(lt.n_dot_l[j]), specular_base=float(lt.specular_base[j]),
                specular_factor=float(lt.specular_factor[j]), n=terms.n[j], l=lt.l[j], v=terms.v[j],
                h=lt.half[j], r=lt.reflection[j]))
        out.lights.append(LightExplanation(
            lt.index, st.lights[lt.index].directional, (w * lt.ambient).sum(axis=0),
            (w * lt.diffuse).sum(axis=0), (w * lt.specular).sum(axis=0), points))


def _clip_positions(draw: Draw) -> np.ndarray:
    eye4 = np.asarray(draw.position, np.float64) @ np.asarray(draw.modelview, np.float64).T
    return eye4 @ np.asarray(draw.projection, np.float64).T


def _fragment_eye(ctx, prim: int, mu: np.ndarray) -> np.ndarray:
    """The fragment's eye-space position: its clip position taken back through the projection."""
    clip = mu @ ctx.prims[prim, :, :4]
    try:
        eye4 = np.linalg.solve(np.asarray(ctx.draw.projection, np.float64), clip)
    except np.linalg.LinAlgError:
        return np.full(3, np.nan)
    return eye4[:3] / eye4[3] if eye4[3] != 0.0 else eye4[:3]


def _vertex_weights(ctx, prim: int, mu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The fragment's weights over the vertices of the draw's primitive it came from
    (after clipping a rasterized triangle's corners are mixes of the original ones),
    and those vertices' indices."""
    draw = ctx.draw
    vpp = draw.vertices_per_primitive
    idx = np.asarray(draw.indices, np.int64)[: draw.primitive_count * vpp].reshape(-1, vpp)
    clip = _clip_positions(draw)[idx]  # (M, vpp, 4)
    corners = ctx.prims[prim, :, :4]  # (3, 4): the rasterized primitive's corners
    centre = corners.mean(axis=0)
    a = np.transpose(clip, (0, 2, 1))  # (M, 4, vpp)
    gram = a.transpose(0, 2, 1) @ a
    ok = np.abs(np.linalg.det(gram)) > 1e-300
    beta = np.zeros((len(idx), vpp))
    if ok.any():
        beta[ok] = np.linalg.solve(gram[ok], (a[ok].transpose(0, 2, 1) @ centre[:, None]))[..., 0]
    residual = np.linalg.norm(np.einsum("mkv,mv->mk", a, beta) - centre, axis=1)
    scale = max(float(np.abs(centre).max()), 1e-30)
    inside = ok & (residual <= 1e-7 * scale) & (beta >= -1e-7).all(axis=1) & (np.abs(beta.sum(axis=1) - 1.0) < 1e-6)
    candidates = np.nonzero(inside)[0]
    parent = int(candidates[0]) if len(candidates) else int(np.argmin(np.where(ok, residual, np.inf)))
    point = mu @ corners
    weights = np.linalg.lstsq(clip[parent].T, point, rcond=None)[0]
    return weights, idx[parent]
