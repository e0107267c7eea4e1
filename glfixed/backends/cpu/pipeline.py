"""One draw through the pipeline: vertex stage, primitive assembly, clipping,
rasterization, scissor test, alpha test, stencil and depth tests, shading (deferred
when blending is off), blending or the logic op, the colour mask, the draw buffers.

Fog (GL 2.1 section 3.10) is part of shading: the fog coordinate |z_eye| is
interpolated and the factor evaluated per fragment, after the colour sum.  The
alpha test (section 4.1.4) comes before the depth test, so with it enabled every
fragment is shaded first and those that fail are dropped before depth testing:
they write neither depth nor colour.

Deferred shading: fragments are ordered by (pixel, primitive); the depth test
runs in "layers" (the k-th fragment of every pixel at once, so each layer
touches distinct pixels and the result equals GL's in-order processing).
Without blending only the last fragment that passes at each pixel is shaded;
with blending (or a logic op) every passing fragment is shaded and combined with
the colour buffer layer by layer.  The stencil test runs in the same layers as the
depth test, so its operations see the stencil values in primitive order too.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_BACK,
    GL_CCW,
    GL_FLAT,
    GL_FRONT,
    GL_FILL,
    GL_FRONT_AND_BACK,
    GL_PER_FRAGMENT_GLFIXED,
)
from glfixed.frame import LINES, POINTS, TRIANGLES, Draw, TextureState

from . import bump, polygons, raster, smooth
from .fog_alpha import alpha_test_passes, apply_fog
from .fragment_ops import depth_stencil, inside_scissor, logic_op
from .framebuffer import Framebuffer, blend, masked, quantize
from .lighting import light, normalize
from .multisample import keeps_sample, sample_ops_apply
from .multitexture import apply_units
from .texturing import PreparedTexture, lod, sample_unit, texgen


#: texture derivatives: "quad" (finite differences per 2x2 quad, like GPUs and
#: llvmpipe) or "analytic" (exact per-pixel derivatives of the interpolation)
LOD = "quad"


class _Layout:
    """Named slices of the per-corner vector (clip position first)."""

    def __init__(self) -> None:
        self.size = 0
        self.slots: dict[str, slice] = {}
        self.parts: list[np.ndarray] = []

    def add(self, name: str, values: np.ndarray) -> None:
        k = values.shape[1]
        self.slots[name] = slice(self.size, self.size + k)
        self.size += k
        self.parts.append(np.asarray(values, np.float64))

    def stack(self) -> np.ndarray:
        return np.concatenate(self.parts, axis=1)


def _vertex_stage(draw: Draw, per_fragment: bool, two_side_lit: bool) -> tuple[_Layout, np.ndarray]:
    st = draw.state
    obj = np.asarray(draw.position, np.float64)
    mv = np.asarray(draw.modelview, np.float64)
    eye4 = obj @ mv.T
    w = eye4[:, 3:4]
    eye = eye4[:, :3] / np.where(w == 0.0, 1.0, w)
    if not np.isfinite(mv[:3, :3]).all():  # unspecified results (GL 2.1 2.1.1); LAPACK's SVD may never return
        inv3 = np.full((3, 3), np.nan)
    else:
        try:
            inv3 = np.linalg.inv(mv[:3, :3])
        except np.linalg.LinAlgError:  # singular: GL 2.1 2.11.3 has no inverse; Mesa uses the identity
            inv3 = np.eye(3)
    # n' = n M^-1 (row vector): the inverse transpose applied to a column normal
    nrm = np.asarray(draw.normal, np.float64) @ inv3
    if st.normalize:
        nrm = normalize(nrm)
    elif st.rescale_normal:
        row = np.linalg.norm(inv3[2, :])
        if row > 0.0:
            nrm = nrm / row
    color = np.asarray(draw.color, np.float64)
    clip = eye4 @ np.asarray(draw.projection, np.float64).T

    lay = _Layout()
    lay.add("clip", clip)
    if st.lighting and per_fragment:
        lay.add("eye", eye)
        lay.add("nrm", nrm)
        lay.add("nlen", np.linalg.norm(nrm, axis=1, keepdims=True))
        lay.add("col", color)
    else:
        if st.lighting:
            pf, sf = light(st, eye, nrm, color)
            pb, sb = light(st, eye, nrm, color, back=True) if two_side_lit else (pf, sf)
        else:
            pf, sf = np.clip(color, 0.0, 1.0), np.zeros((len(color), 3))
            if st.uses_secondary_color:  # GL_COLOR_SUM: the vertices' secondary colours, clamped
                sf = np.clip(np.asarray(draw.secondary_color, np.float64)[:, :3], 0.0, 1.0)
            pb, sb = pf, sf
        lay.add("pf", pf)
        lay.add("sf", sf)
        if two_side_lit:
            lay.add("pb", pb)
            lay.add("sb", sb)
    for u, unit in enumerate(st.units):
        bump = u == 0 and st.bump_map is not None and st.lighting and per_fragment
        if unit.texture is None and not bump:
            continue
        tc = np.asarray(draw.unit_texcoord(u), np.float64)
        if unit.texgen:
            tc = texgen(unit.texgen, tc, obj, eye4, nrm)
        tc = tc @ np.asarray(draw.unit_texture_matrix(u), np.float64).T
        lay.add(tex_slot(u), tc)
    if st.uses_fog_coord:
        # the vertices' fog coordinates as given (GL_FOG_COORD_SRC = GL_FOG_COORD)
        lay.add("fog", np.asarray(draw.fog_coord, np.float64).reshape(-1, 1))
    elif st.fog:
        # the eye-plane distance (Mesa's default fog coordinate), from z_eye as it stands
        lay.add("fog", np.abs(eye4[:, 2:3]))
    if st.clip_planes:
        # distances to the user clip planes (eye space): linear, so clipping interpolates them
        lay.add("clipd", eye4 @ np.asarray(st.clip_planes, np.float64).T)
    return lay, lay.stack()


def tex_slot(unit: int) -> str:
    """The layout slot of a texture unit's coordinates."""
    return "tex" if unit == 0 else f"tex{unit}"


def _lambda_gradients(win: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """d(lam_k)/dx and d(lam_k)/dy per triangle, (Q, 3) each."""
    x, y = win[:, :, 0], win[:, :, 1]
    a2 = raster.signed_area2(win)
    a2 = np.where(a2 == 0.0, 1.0, a2)
    gx = np.stack([y[:, 1] - y[:, 2], y[:, 2] - y[:, 0], y[:, 0] - y[:, 1]], axis=1) / a2[:, None]
    gy = np.stack([x[:, 2] - x[:, 1], x[:, 0] - x[:, 2], x[:, 1] - x[:, 0]], axis=1) / a2[:, None]
    return gx, gy


class DrawRenderer:
    """Renders draws into a :class:`Framebuffer`; keeps expanded texture levels between draws."""

    def __init__(self, fb: Framebuffer, sample_index: int = 0, sample_count: int = 1) -> None:
        self.fb = fb
        #: which sample of a multisampled framebuffer ``fb`` holds (the multisample operations)
        self.sample_index, self.sample_count = sample_index, sample_count
        self._levels: dict[tuple[int, int], list[np.ndarray]] = {}

    def forget_textures(self, names) -> None:
        """Drop the expansions of deleted textures."""
        if names:
            gone = set(names)
            self._levels = {key: v for key, v in self._levels.items() if key[0] not in gone}

    def prepared(self, tex: TextureState) -> PreparedTexture:
        """``tex``'s levels expanded to RGBA, kept by (name, version) between draws."""
        key = (tex.name, tex.version)
        pt = PreparedTexture(tex, self._levels.get(key))
        if key not in self._levels and len(self._levels) >= 32:
            self._levels.clear()  # a bounded cache: textures whose contents keep changing
        self._levels[key] = pt.levels
        return pt

    def render(self, draw: Draw, offset: tuple[float, float] = (0.0, 0.0)) -> None:
        """Draw into the framebuffer; ``offset`` (window pixels) moves the primitives so that
        one sample position of a multisampled framebuffer falls on the pixel centres: coverage
        and depth are the sample's, the colour is interpolated at the pixel centre."""
        st = draw.state
        fb = self.fb
        vpp = draw.vertices_per_primitive
        if draw.primitive_count == 0 or len(draw.position) == 0:
            return
        per_fragment = st.shade_model == GL_PER_FRAGMENT_GLFIXED
        two_side_lit = st.lighting and st.two_side and vpp == TRIANGLES
        lay, verts = _vertex_stage(draw, per_fragment, two_side_lit)
        idx = np.asarray(draw.indices, np.int64)[: draw.primitive_count * vpp].reshape(-1, vpp)
        corners = verts[idx]  # (M, vpp, K)
        if st.shade_model == GL_FLAT:
            for name in ("pf", "sf", "pb", "sb"):
                if name in lay.slots:
                    s = lay.slots[name]
                    corners[:, :, s] = corners[:, -1:, s]

        p = _primitives(draw, corners, lay.slots.get("clipd"))
        prims, front = p.corners, p.front
        win, inv_w = raster.to_window(prims[:, :, :4], st.viewport)
        win[..., :2] += offset
        prim, fx, fy, lam, coverage = self._rasterize(p, win, st, inv_w)
        gx, gy = np.zeros((len(prims), 3)), np.zeros((len(prims), 3))
        tri = p.kind == TRIANGLES
        if tri.any():
            gx[tri], gy[tri] = _lambda_gradients(win[tri])
        if len(prim) == 0:
            return
        z = np.einsum("fk,fk->f", lam, win[prim, :, 2])
        near, far = st.depth_range
        if (near, far) != (0.0, 1.0):
            z = near + (far - near) * z  # glDepthRange (GL 2.1 section 2.11.1)
        if p.offset.any():
            z = np.clip(z + p.offset[prim], 0.0, 1.0)
        z = z.astype(np.float32)
        if offset != (0.0, 0.0):
            # depth at the sample, the colour at the pixel centre (as llvmpipe shades, without
            # centroid): move the weights by the offset along the primitive's plane
            lam = lam + gx[prim] * offset[0] + gy[prim] * offset[1]
        pix = fy * fb.width + fx
        ctx = _Frags(self, draw, lay, prims, inv_w, front, gx, gy)
        ctx.coverage = coverage
        self.fragment_stage(st, ctx, prims, prim, pix, lam, z)

    def fragment_stage(self, st, ctx, prims, prim, pix, lam, z) -> None:
        """The per-fragment operations on one draw's fragments, in primitive order:
        scissor, alpha, stencil and depth tests, blending or logic op, the masked colour
        write.  ``ctx.shade(prim, lam, pix)`` gives fragments' RGBA and ``ctx.front`` the
        primitives' facing; ``prim`` indexes ``prims`` (the draw's primitives).  Pixel
        rectangles and bitmaps come through here too (one front-facing "primitive")."""
        fb = self.fb
        if st.scissor_test:
            keep = inside_scissor(st.scissor_box, pix % fb.width, pix // fb.width)
            prim, pix, lam, z = prim[keep], pix[keep], lam[keep], z[keep]
            if len(prim) == 0:
                return
        shaded = None
        if sample_ops_apply(st):  # this sample's coverage, then alpha-to-one (before the alpha test)
            shaded = ctx.shade(prim, lam, pix)
            keep = keeps_sample(st, self.sample_index, self.sample_count, shaded[:, 3])
            if st.sample_alpha_to_one:
                shaded[:, 3] = 1.0
            prim, pix, lam, z, shaded = prim[keep], pix[keep], lam[keep], z[keep], shaded[keep]
            if len(prim) == 0:
                return
        if st.alpha_test:
            if shaded is None:
                shaded = ctx.shade(prim, lam, pix)
            keep = alpha_test_passes(st.alpha_func, st.alpha_ref, shaded[:, 3])
            prim, pix, lam, z, shaded = prim[keep], pix[keep], lam[keep], z[keep], shaded[keep]
            if len(prim) == 0:
                return
        order = np.argsort(pix * len(prims) + prim, kind="stable")
        prim, pix, lam, z = prim[order], pix[order], lam[order], z[order]
        if shaded is not None:
            shaded = shaded[order]
        first = np.ones(len(pix), bool)
        first[1:] = pix[1:] != pix[:-1]
        starts = np.nonzero(first)[0]
        rank = np.arange(len(pix)) - np.repeat(starts, np.diff(np.append(starts, len(pix))))
        by_rank = np.argsort(rank, kind="stable")
        bounds = np.searchsorted(rank[by_rank], np.arange(rank.max() + 2))

        layers = [by_rank[bounds[r] : bounds[r + 1]] for r in range(len(bounds) - 1)]
        passed = depth_stencil(st, pix, z, ctx.front[prim], layers, fb.depth.reshape(-1), fb.stencil.reshape(-1))

        def shade(ids: np.ndarray) -> np.ndarray:
            return shaded[ids] if shaded is not None else ctx.shade(prim[ids], lam[ids], pix[ids])

        buffers = [c.reshape(-1, 4) for c in fb.buffers(st.draw_buffers)]
        if not buffers:
            return
        if not st.blend and st.logic_op is None:
            # the last passing fragment at each pixel (fragments are in primitive order)
            cand = np.nonzero(passed)[0]
            if len(cand) == 0:
                return
            last = np.ones(len(cand), bool)
            last[:-1] = pix[cand][1:] != pix[cand][:-1]
            win_ids = cand[last]
            rgba = quantize(shade(win_ids))
            p = pix[win_ids]
            self.written(ctx, prim[win_ids], lam[win_ids], p, st)
            for color in buffers:
                color[p] = masked(rgba, color[p], st.color_mask, fb.alpha)
            return
        ids_all = np.nonzero(passed)[0]
        if len(ids_all) == 0:
            return
        rgba_all = np.empty((len(pix), 4))
        rgba_all[ids_all] = shade(ids_all)
        for ids in layers:
            ids = ids[passed[ids]]
            if len(ids) == 0:
                continue
            p = pix[ids]
            self.written(ctx, prim[ids], lam[ids], p, st)
            for color in buffers:
                if st.logic_op is not None:
                    new = logic_op(st.logic_op, quantize(rgba_all[ids]), color[p])
                else:
                    dst = color[p].astype(np.float64) / 255.0
                    new = quantize(blend(st.blend_src, st.blend_dst, rgba_all[ids], dst))
                color[p] = masked(new, color[p], st.color_mask, fb.alpha)


    def written(self, ctx, prim: np.ndarray, lam: np.ndarray, pix: np.ndarray, st) -> None:
        """Called with the fragments about to be written to the colour buffers (one per
        pixel; with blending, once per layer in primitive order).  The pixel inspector
        (:mod:`glfixed.lab.inspector`) overrides it to see which fragment made a pixel."""

    def _rasterize(self, p: polygons.Primitives, win: np.ndarray, st,
                   inv_w: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
        """Fragments (prim, x, y, lam) of every primitive, in primitive order, after the
        polygon stipple (filled triangles) and the line stipple (lines), and the coverage of
        the fragments of smooth lines and points (a :class:`smooth.CoverageLookup`, or None)."""
        fb = self.fb
        parts, covered = [], []
        for kind in (TRIANGLES, LINES, POINTS):
            which = np.nonzero(p.kind == kind)[0]
            if len(which) == 0:
                continue
            if kind == LINES and st.line_smooth:
                pieces = None
                if st.line_stipple is not None:
                    pieces = smooth.stipple_pieces(win[which], p.counter[which], *st.line_stipple)
                prim, fx, fy, lam, cov = smooth.line_fragments(
                    win[which], st.line_width, fb.width, fb.height, pieces,
                    None if inv_w is None else inv_w[which][:, :2])
                keep = None
                covered.append((which[prim], fy * fb.width + fx, cov))
            elif kind == POINTS and st.point_smooth:
                prim, fx, fy, lam, cov = smooth.point_fragments(win[which][:, 0], st.point_size, fb.width, fb.height)
                keep = None
                covered.append((which[prim], fy * fb.width + fx, cov))
            elif kind == TRIANGLES:
                prim, fx, fy, lam = raster.rasterize_triangles(win[which], fb.width, fb.height)
                keep = polygon_stipple_keeps(st.polygon_stipple, fx, fy)
            elif kind == LINES:
                prim, fx, fy, lam, exits = raster.rasterize_lines_with_exits(win[which][:, :2], st.line_width, fb.width, fb.height)
                keep = None
                if st.line_stipple is not None:
                    keep = polygons.stipple_keeps(p.counter[which][prim], exits, *st.line_stipple)
            else:
                prim, fx, fy, lam = raster.rasterize_points(win[which][:, 0], st.point_size, fb.width, fb.height)
                keep = None
            prim = which[prim]
            if keep is not None:
                prim, fx, fy, lam = prim[keep], fx[keep], fy[keep], lam[keep]
            parts.append((prim, fx, fy, lam))
        lookup = None
        if covered:
            c_prim, c_pix, c_cov = (np.concatenate(a) for a in zip(*covered))
            lookup = smooth.CoverageLookup(c_prim, c_pix, c_cov, fb.width * fb.height)
        if not parts:
            z = np.zeros(0, np.int64)
            return z, z, z, np.zeros((0, 3)), lookup
        return (*(np.concatenate(a) for a in zip(*parts)), lookup)


def polygon_stipple_keeps(rows: tuple[int, ...] | None, fx: np.ndarray, fy: np.ndarray) -> np.ndarray | None:
    """The fragments of filled polygons the stipple keeps: bit x mod 32 of row y mod 32."""
    if rows is None:
        return None
    pattern = np.array(rows, np.int64)
    return ((pattern[fy % 32] >> (fx % 32)) & 1).astype(bool)


def _primitives(draw: Draw, corners: np.ndarray, user: slice | None) -> polygons.Primitives:
    """Clipped, culled primitives of the draw in drawing order (triangles of polygons not
    all filled become their lines and points)."""
    st = draw.state
    vpp = draw.vertices_per_primitive
    if vpp == TRIANGLES and st.unfilled:
        return polygons.unfilled_primitives(corners, draw, user)
    if vpp == TRIANGLES:
        prims, _ = raster.clip_triangles(corners, user)
        win, _ = raster.to_window(prims[:, :, :4], st.viewport)
        front = (raster.signed_area2(win) > 0.0) == (st.front_face == GL_CCW)
        if st.cull_face:
            keep = {GL_FRONT: ~front, GL_BACK: front, GL_FRONT_AND_BACK: np.zeros(len(prims), bool)}[st.cull_face_mode]
            prims, front = prims[keep], front[keep]
        offset = np.zeros(len(prims))
        if st.polygon_offset_fill:
            offset = polygons.polygon_offsets(polygons.window(prims[:, :, :4], st.viewport),
                                              np.full(len(prims), GL_FILL), st)
        return polygons.Primitives(prims, np.full(len(prims), TRIANGLES), front, offset, np.zeros(len(prims), np.int64))
    if vpp == LINES:
        lines, parents = raster.clip_lines(corners, user)
        prims = np.concatenate([lines, lines[:, 1:2]], axis=1)
        counter = polygons.line_counters(lines, parents, draw) if st.line_stipple is not None else np.zeros(len(lines), np.int64)
        n = len(prims)
        return polygons.Primitives(prims, np.full(n, LINES), np.ones(n, bool), np.zeros(n), counter)
    if vpp == POINTS:
        keep = raster.clip_points(corners[:, 0], user)
        prims = np.repeat(corners[keep][:, :1], 3, axis=1)
        n = len(prims)
        return polygons.Primitives(prims, np.full(n, POINTS), np.ones(n, bool), np.zeros(n), np.zeros(n, np.int64))
    raise ValueError(f"vertices_per_primitive must be 1, 2 or 3, not {vpp}")


class _Frags:
    """Per-fragment shading of one draw's primitives."""

    def __init__(self, renderer, draw, lay, prims, inv_w, front, gx, gy) -> None:
        self.r, self.draw, self.lay = renderer, draw, lay
        self.prims, self.inv_w, self.front, self.gx, self.gy = prims, inv_w, front, gx, gy
        #: the coverage of smooth lines' and points' fragments (multiplies alpha), or None
        self.coverage = None

    def shade(self, prim: np.ndarray, lam: np.ndarray, pix: np.ndarray, trace: dict | None = None) -> np.ndarray:
        """The fragments' RGBA.  ``trace``, when given, receives the stages' values (the
        pixel inspector's): the perspective-correct weights ``mu``, the interpolated
        ``eye``/``normal``/``color`` (per fragment) with ``back``, ``primary`` and
        ``secondary`` before texturing, the texture stage's values, ``textured``,
        ``sum`` (clamped), ``fog_coord`` and the final ``rgba``."""
        st, lay = self.draw.state, self.lay
        w_lam = lam * self.inv_w[prim]
        denom = w_lam.sum(axis=1, keepdims=True)
        mu = w_lam / np.where(denom == 0.0, 1.0, denom)  # perspective-correct weights
        corner = self.prims[prim]  # (F, 3, K)

        def interp(name: str) -> np.ndarray:
            return np.einsum("fk,fkc->fc", mu, corner[:, :, lay.slots[name]])

        back = ~self.front[prim]
        if trace is not None:
            trace["mu"], trace["front"] = mu, self.front[prim]
        if "eye" in lay.slots:
            # the direction and the length of the normal interpolate separately: unit
            # normals stay unit across a triangle, and a constant normal, unit or not
            # (no GL_NORMALIZE), lights a fragment exactly as it lights a vertex
            eye, nrm, col = interp("eye"), normalize(interp("nrm")) * interp("nlen"), interp("col")
            if st.bump_map is not None and self.draw.vertices_per_primitive == TRIANGLES:
                length = np.linalg.norm(nrm, axis=1, keepdims=True)
                nrm = normalize(self._bump(lam, corner, normalize(nrm))) * length
            primary = np.empty((len(prim), 4))
            secondary = np.empty((len(prim), 3))
            use_back = back if (st.two_side and self.draw.vertices_per_primitive == TRIANGLES) else np.zeros_like(back)
            if trace is not None:
                trace.update(eye=eye, normal=nrm, color=col, back=use_back)
            for is_back in (False, True):
                sel = use_back == is_back
                if sel.any():
                    primary[sel], secondary[sel] = light(st, eye[sel], nrm[sel], col[sel], back=is_back)
        else:
            primary, secondary = interp("pf"), interp("sf")
            if "pb" in lay.slots and back.any():
                primary[back] = interp("pb")[back]
                secondary[back] = interp("sb")[back]

        if trace is not None:
            trace.update(primary=primary, secondary=secondary)
        if st.textured:
            stages = [] if trace is not None else None
            primary = apply_units(st, primary, lambda u, tex: self._texels(u, tex, prim, lam, pix, corner, stages),
                                  stages)
            if trace is not None:
                trace["textures"] = stages
        rgba = primary.copy()
        rgba[:, :3] += secondary
        rgba = np.clip(rgba, 0.0, 1.0)
        if trace is not None:
            trace.update(textured=primary, sum=rgba)
        if st.fog:
            if trace is not None:
                trace["fog_coord"] = interp("fog")[:, 0]
            rgba = apply_fog(st, interp("fog")[:, 0], rgba)
        if self.coverage is not None:  # antialiased lines and points, after fog (as Mesa)
            rgba[:, 3] = np.clip(rgba[:, 3] * self.coverage(prim, pix), 0.0, 1.0)
        if trace is not None:
            trace["rgba"] = rgba
        return rgba

    def _texcoords(self, lam, corner) -> tuple[np.ndarray, np.ndarray]:
        tc = corner[:, :, self.lay.slots["tex"]]
        w_lam = lam * (1.0 / corner[:, :, 3])
        q = np.einsum("fk,fk->f", w_lam, tc[:, :, 3])
        q = np.where(q == 0.0, np.finfo(np.float64).tiny, q)
        return np.einsum("fk,fk->f", w_lam, tc[:, :, 0]) / q, np.einsum("fk,fk->f", w_lam, tc[:, :, 1]) / q

    def _bump(self, lam, corner, nrm) -> np.ndarray:
        st = self.draw.state
        tc = corner[:, :, self.lay.slots["tex"]]
        q = np.where(tc[:, :, 3:4] == 0.0, 1.0, tc[:, :, 3:4])
        p_s, p_t = bump.tangents(corner[:, :, self.lay.slots["eye"]], tc[:, :, :2] / q)
        s, t = self._texcoords(lam, corner)
        key = (st.bump_map.name, st.bump_map.version)
        out = bump.perturb(nrm, p_s, p_t, s, t, st.bump_map, st.bump_scale, self.r._levels.get(key))
        return out

    def _texels(self, unit: int, tex: TextureState, prim, lam, pix, corner, stages: list | None = None) -> np.ndarray:
        """The texels of texture unit ``unit`` at the fragments (recorded in ``stages``,
        the pixel inspector's trace, when given)."""
        pt = self.r.prepared(tex)
        tc = corner[:, :, self.lay.slots[tex_slot(unit)]]  # (F, 3, 4)
        iw = self.inv_w[prim]
        gx, gy = self.gx[prim], self.gy[prim]
        # s/q, t/q and r/q are ratios of two screen-linear functions (s/w over q/w)
        den = tc[:, :, 3] * iw
        nums = [tc[:, :, k] * iw for k in range(3)]

        def at(l):
            d = np.einsum("fk,fk->f", l, den)
            d = np.where(d == 0.0, np.finfo(np.float64).tiny, d)
            return [np.einsum("fk,fk->f", l, num) / d for num in nums]

        s, t, r = at(lam)
        if LOD == "quad":
            # like a GPU: one lambda per 2x2 pixel quad, from finite differences
            # between the quad's pixels (evaluated on the primitive's planes)
            w = self.r.fb.width
            px, py = pix % w, pix // w
            l0 = lam - gx * (px % 2)[:, None] - gy * (py % 2)[:, None]
            if pt.is_cube:
                # llvmpipe's cube lookup takes fine derivatives: along x within the pixel's
                # row of the quad, along y within its column (and a level per pixel)
                ox, oy = (px % 2)[:, None], (py % 2)[:, None]
                row, column = l0 + gy * oy, l0 + gx * ox
                x0, x1, y0, y1 = at(row), at(row + gx), at(column), at(column + gy)
                derivs = [(x1[k] - x0[k], y1[k] - y0[k]) for k in range(3)]
            else:
                v0, v1, v2 = at(l0), at(l0 + gx), at(l0 + gy)
                derivs = [(v1[k] - v0[k], v2[k] - v0[k]) for k in range(3)]
        else:
            d = np.einsum("fk,fk->f", lam, den)
            d = np.where(d == 0.0, np.finfo(np.float64).tiny, d)
            dqx, dqy = np.einsum("fk,fk->f", gx, den), np.einsum("fk,fk->f", gy, den)
            derivs = []
            for num, val in zip(nums, (s, t, r)):
                nx, ny = np.einsum("fk,fk->f", gx, num), np.einsum("fk,fk->f", gy, num)
                derivs.append(((nx - val * dqx) / d, (ny - val * dqy) / d))
        texel = sample_unit(pt, s, t, r, derivs)
        if stages is not None:
            level = np.full_like(s, np.nan) if pt.is_cube else lod(pt, *derivs[: 3 if pt.is_3d else 2])
            stages.append(dict(unit=unit, texture=tex, s=s, t=t, lod=level, texel=texel))
        return texel
