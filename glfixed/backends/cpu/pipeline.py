"""One draw through the pipeline: vertex stage, primitive assembly, clipping,
rasterization, alpha test, depth test, shading (deferred when blending is off), blending.

Fog (GL 2.1 section 3.10) is part of shading: the fog coordinate |z_eye| is
interpolated and the factor evaluated per fragment, after the colour sum.  The
alpha test (section 4.1.4) comes before the depth test, so with it enabled every
fragment is shaded first and those that fail are dropped before depth testing:
they write neither depth nor colour.

Deferred shading: fragments are ordered by (pixel, primitive); the depth test
runs in "layers" (the k-th fragment of every pixel at once, so each layer
touches distinct pixels and the result equals GL's in-order processing).
Without blending only the last fragment that passes at each pixel is shaded;
with blending every passing fragment is shaded and blended layer by layer.
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_BACK,
    GL_CCW,
    GL_FLAT,
    GL_FRONT,
    GL_FRONT_AND_BACK,
    GL_PER_FRAGMENT_GLFIXED,
    GL_TEXTURE_1D,
)
from glfixed.frame import LINES, POINTS, TRIANGLES, Draw

from . import bump, raster
from .fog_alpha import alpha_test_passes, apply_fog
from .framebuffer import Framebuffer, blend, depth_passes, quantize
from .lighting import light, normalize
from .texturing import PreparedTexture, environment, lod, sample, texgen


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
            pb, sb = pf, sf
        lay.add("pf", pf)
        lay.add("sf", sf)
        if two_side_lit:
            lay.add("pb", pb)
            lay.add("sb", sb)
    if st.texture is not None or (st.bump_map is not None and st.lighting and per_fragment):
        tc = np.asarray(draw.texcoord, np.float64)
        if st.texgen:
            tc = texgen(st.texgen, tc, obj, eye4, nrm)
        tc = tc @ np.asarray(draw.texture_matrix, np.float64).T
        lay.add("tex", tc)
    if st.fog:
        # the eye-plane distance (Mesa's default fog coordinate), from z_eye as it stands
        lay.add("fog", np.abs(eye4[:, 2:3]))
    return lay, lay.stack()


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

    def __init__(self, fb: Framebuffer) -> None:
        self.fb = fb
        self._levels: dict[tuple[int, int], list[np.ndarray]] = {}

    def forget_textures(self, names) -> None:
        """Drop the expansions of deleted textures."""
        if names:
            gone = set(names)
            self._levels = {key: v for key, v in self._levels.items() if key[0] not in gone}

    def _texture(self, draw: Draw) -> PreparedTexture:
        tex = draw.state.texture
        key = (tex.name, tex.version)
        pt = PreparedTexture(tex, self._levels.get(key))
        if key not in self._levels and len(self._levels) >= 32:
            self._levels.clear()  # a bounded cache: textures whose contents keep changing
        self._levels[key] = pt.levels
        return pt

    def render(self, draw: Draw) -> None:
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

        if vpp == TRIANGLES:
            prims, _ = raster.clip_triangles(corners)
            win, inv_w = raster.to_window(prims[:, :, :4], st.viewport)
            area2 = raster.signed_area2(win)
            front = (area2 > 0.0) == (st.front_face == GL_CCW)
            if st.cull_face:
                keep = {
                    GL_FRONT: ~front, GL_BACK: front, GL_FRONT_AND_BACK: np.zeros(len(prims), bool)
                }[st.cull_face_mode]
                prims, win, inv_w, front = prims[keep], win[keep], inv_w[keep], front[keep]
            frag = raster.rasterize_triangles(win, fb.width, fb.height)
            gx, gy = _lambda_gradients(win)
        elif vpp == LINES:
            lines, _ = raster.clip_lines(corners)
            prims = np.concatenate([lines, lines[:, 1:2]], axis=1)
            win, inv_w = raster.to_window(prims[:, :, :4], st.viewport)
            front = np.ones(len(prims), bool)
            frag = raster.rasterize_lines(win[:, :2], st.line_width, fb.width, fb.height)
            gx = gy = np.zeros((len(prims), 3))
        elif vpp == POINTS:
            keep = raster.clip_points(corners[:, 0])
            prims = np.repeat(corners[keep][:, :1], 3, axis=1)
            win, inv_w = raster.to_window(prims[:, :, :4], st.viewport)
            front = np.ones(len(prims), bool)
            frag = raster.rasterize_points(win[:, 0], st.point_size, fb.width, fb.height)
            gx = gy = np.zeros((len(prims), 3))
        else:
            raise ValueError(f"vertices_per_primitive must be 1, 2 or 3, not {vpp}")

        prim, fx, fy, lam = frag
        if len(prim) == 0:
            return
        z = np.einsum("fk,fk->f", lam, win[prim, :, 2]).astype(np.float32)
        pix = fy * fb.width + fx
        ctx = _Frags(self, draw, lay, prims, inv_w, front, gx, gy)
        shaded = None
        if st.alpha_test:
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

        depth = fb.depth.reshape(-1)
        passed = np.ones(len(pix), bool)
        if st.depth_test:
            for r in range(len(bounds) - 1):
                ids = by_rank[bounds[r] : bounds[r + 1]]
                p = pix[ids]
                ok = depth_passes(st.depth_func, z[ids], depth[p])
                passed[ids] = ok
                if st.depth_mask:
                    depth[p[ok]] = z[ids][ok]

        def shade(ids: np.ndarray) -> np.ndarray:
            return shaded[ids] if shaded is not None else ctx.shade(prim[ids], lam[ids], pix[ids])

        color = fb.color.reshape(-1, 4)
        if not st.blend:
            # the last passing fragment at each pixel (fragments are in primitive order)
            cand = np.nonzero(passed)[0]
            if len(cand) == 0:
                return
            last = np.ones(len(cand), bool)
            last[:-1] = pix[cand][1:] != pix[cand][:-1]
            win_ids = cand[last]
            rgba = shade(win_ids)
            color[pix[win_ids]] = quantize(rgba)
            return
        ids_all = np.nonzero(passed)[0]
        if len(ids_all) == 0:
            return
        rgba_all = np.empty((len(pix), 4))
        rgba_all[ids_all] = shade(ids_all)
        for r in range(len(bounds) - 1):
            ids = by_rank[bounds[r] : bounds[r + 1]]
            ids = ids[passed[ids]]
            if len(ids) == 0:
                continue
            p = pix[ids]
            dst = color[p].astype(np.float64) / 255.0
            color[p] = quantize(blend(st.blend_src, st.blend_dst, rgba_all[ids], dst))


class _Frags:
    """Per-fragment shading of one draw's primitives."""

    def __init__(self, renderer, draw, lay, prims, inv_w, front, gx, gy) -> None:
        self.r, self.draw, self.lay = renderer, draw, lay
        self.prims, self.inv_w, self.front, self.gx, self.gy = prims, inv_w, front, gx, gy

    def shade(self, prim: np.ndarray, lam: np.ndarray, pix: np.ndarray) -> np.ndarray:
        st, lay = self.draw.state, self.lay
        w_lam = lam * self.inv_w[prim]
        denom = w_lam.sum(axis=1, keepdims=True)
        mu = w_lam / np.where(denom == 0.0, 1.0, denom)  # perspective-correct weights
        corner = self.prims[prim]  # (F, 3, K)

        def interp(name: str) -> np.ndarray:
            return np.einsum("fk,fkc->fc", mu, corner[:, :, lay.slots[name]])

        back = ~self.front[prim]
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
            for is_back in (False, True):
                sel = use_back == is_back
                if sel.any():
                    primary[sel], secondary[sel] = light(st, eye[sel], nrm[sel], col[sel], back=is_back)
        else:
            primary, secondary = interp("pf"), interp("sf")
            if "pb" in lay.slots and back.any():
                primary[back] = interp("pb")[back]
                secondary[back] = interp("sb")[back]

        if st.texture is not None:
            primary = self._texture(prim, lam, pix, corner, primary)
        rgba = primary.copy()
        rgba[:, :3] += secondary
        rgba = np.clip(rgba, 0.0, 1.0)
        if st.fog:
            rgba = apply_fog(st, interp("fog")[:, 0], rgba)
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

    def _texture(self, prim, lam, pix, corner, primary) -> np.ndarray:
        st = self.draw.state
        pt = self.r._texture(self.draw)
        tc = corner[:, :, self.lay.slots["tex"]]  # (F, 3, 4)
        iw = self.inv_w[prim]
        gx, gy = self.gx[prim], self.gy[prim]
        # s/q and t/q are ratios of two screen-linear functions (s/w over q/w)
        den = tc[:, :, 3] * iw
        num_s, num_t = tc[:, :, 0] * iw, tc[:, :, 1] * iw

        def at(l):
            d = np.einsum("fk,fk->f", l, den)
            d = np.where(d == 0.0, np.finfo(np.float64).tiny, d)
            return np.einsum("fk,fk->f", l, num_s) / d, np.einsum("fk,fk->f", l, num_t) / d

        s, t = at(lam)
        if LOD == "quad":
            # like a GPU: one lambda per 2x2 pixel quad, from finite differences
            # between the quad's pixels (evaluated on the primitive's planes)
            w = self.r.fb.width
            px, py = pix % w, pix // w
            l0 = lam - gx * (px % 2)[:, None] - gy * (py % 2)[:, None]
            s0, t0 = at(l0)
            s1, t1 = at(l0 + gx)
            s2, t2 = at(l0 + gy)
            ds, dt = (s1 - s0, s2 - s0), (t1 - t0, t2 - t0)
        else:
            d = np.einsum("fk,fk->f", lam, den)
            d = np.where(d == 0.0, np.finfo(np.float64).tiny, d)
            dqx, dqy = np.einsum("fk,fk->f", gx, den), np.einsum("fk,fk->f", gy, den)
            derivs = []
            for num, val in ((num_s, s), (num_t, t)):
                nx, ny = np.einsum("fk,fk->f", gx, num), np.einsum("fk,fk->f", gy, num)
                derivs.append(((nx - val * dqx) / d, (ny - val * dqy) / d))
            ds, dt = derivs
        if st.texture.target == GL_TEXTURE_1D:
            t = np.full_like(s, 0.5)
        texel = sample(pt, s, t, lod(pt, ds, dt))
        return environment(st.texture, primary, texel)
