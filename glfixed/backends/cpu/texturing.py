"""Texture coordinate generation, sampling (wrap, filters, mipmaps) and the texture environment.

Level of detail, as llvmpipe computes it (measured against Mesa 22.3.6): one
lambda per 2x2 pixel quad, from finite differences of (s/q, t/q) between the
quad's pixels (evaluated on the primitive's perspective-correct planes, so
pixels outside the primitive act as GPU helper pixels);
rho = max(|d(u,v)/dx|, |d(u,v)/dy|) with u = s * width, v = t * height;
lambda = 0.5 * fast_log2(rho^2) (see :data:`LOD_LOG2`).  Minification when
lambda > 0 (the spec's c = 0.5 case for NEAREST_MIPMAP_* with a LINEAR mag
filter is not used, like llvmpipe)."""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_ADD,
    GL_ALPHA,
    GL_BLEND,
    GL_CLAMP,
    GL_CLAMP_TO_EDGE,
    GL_DECAL,
    GL_EYE_LINEAR,
    GL_INTENSITY,
    GL_LINEAR,
    GL_LINEAR_MIPMAP_LINEAR,
    GL_LINEAR_MIPMAP_NEAREST,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_MIRRORED_REPEAT,
    GL_MODULATE,
    GL_NEAREST,
    GL_NEAREST_MIPMAP_NEAREST,
    GL_OBJECT_LINEAR,
    GL_REPEAT,
    GL_REPLACE,
    GL_RGB,
    GL_RGBA,
    GL_SPHERE_MAP,
    GL_TEXTURE_1D,
)
from glfixed.frame import TexGenState, TextureState

from .lighting import normalize


def texgen(
    gens: tuple[TexGenState, ...],
    texcoord: np.ndarray,
    obj: np.ndarray,
    eye: np.ndarray,
    eye_normal: np.ndarray,
) -> np.ndarray:
    """Replace the enabled coordinates (S, T, R, Q) by generated ones, per vertex.

    ``obj`` and ``eye`` are (N, 4) homogeneous positions, ``eye_normal`` the
    transformed (and, if enabled, normalised) normal.
    """
    out = np.array(texcoord, np.float64)
    sphere = None
    for i, gen in enumerate(gens[:4]):
        if not gen.enabled:
            continue
        if gen.mode == GL_OBJECT_LINEAR:
            out[:, i] = obj @ np.asarray(gen.object_plane, np.float64)
        elif gen.mode == GL_EYE_LINEAR:
            out[:, i] = eye @ np.asarray(gen.eye_plane, np.float64)
        elif gen.mode == GL_SPHERE_MAP and i < 2:
            if sphere is None:
                u = normalize(eye[:, :3] / eye[:, 3:4])
                nrm = eye_normal
                r = u - 2.0 * nrm * np.einsum("ij,ij->i", nrm, u)[:, None]
                m = 2.0 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2)
                m = np.where(m == 0.0, 1.0, m)
                sphere = (r[:, 0] / m + 0.5, r[:, 1] / m + 0.5)
            out[:, i] = sphere[i]
    return out


def _rgba_of(data: np.ndarray, base_format: int) -> np.ndarray:
    """Expand a level's channels to RGBA (luminance -> rgb, intensity -> rgba, alpha -> a)."""
    d = np.asarray(data, np.float64)
    if d.ndim == 2:
        d = d[:, :, None]
    h, w = d.shape[:2]
    out = np.zeros((h, w, 4))
    if base_format == GL_RGBA:
        out[:] = d[..., :4]
    elif base_format == GL_RGB:
        out[..., :3] = d[..., :3]
        out[..., 3] = 1.0
    elif base_format == GL_LUMINANCE:
        out[..., :3] = d[..., :1]
        out[..., 3] = 1.0
    elif base_format == GL_LUMINANCE_ALPHA:
        out[..., :3] = d[..., :1]
        out[..., 3] = d[..., 1]
    elif base_format == GL_ALPHA:
        out[..., 3] = d[..., 0]
    elif base_format == GL_INTENSITY:
        out[:] = d[..., :1]
    else:
        raise ValueError(f"unsupported base format {base_format:#x}")
    return out


class PreparedTexture:
    """A texture's levels expanded to RGBA float64 (``levels`` may be a cached expansion),
    plus its border in the same form."""

    def __init__(self, tex: TextureState, levels: list[np.ndarray] | None = None) -> None:
        self.tex = tex
        self.levels = levels if levels is not None else [_rgba_of(lv.data, tex.base_format) for lv in tex.levels]
        border = np.asarray(tex.border_color, np.float64).reshape(1, 1, 4)
        # the border goes through the base format like a texel (L = R, I = R)
        channels = {
            GL_RGBA: border[..., :4], GL_RGB: border[..., :3], GL_LUMINANCE: border[..., :1],
            GL_LUMINANCE_ALPHA: border[..., [0, 3]], GL_ALPHA: border[..., 3:4],
            GL_INTENSITY: border[..., :1],
        }[tex.base_format]
        self.border = _rgba_of(channels, tex.base_format)[0, 0]
        self.is_1d = tex.target == GL_TEXTURE_1D


def _wrap_index(i: np.ndarray, size: int, wrap: int) -> tuple[np.ndarray, np.ndarray]:
    """Texel index after wrapping, and a mask of indices that read the border colour."""
    if wrap == GL_REPEAT:
        return np.mod(i, size), np.zeros(i.shape, bool)
    if wrap == GL_MIRRORED_REPEAT:
        a = np.mod(i, 2 * size) - size
        return (size - 1) - np.where(a >= 0, a, -(1 + a)), np.zeros(i.shape, bool)
    if wrap == GL_CLAMP_TO_EDGE:
        return np.clip(i, 0, size - 1), np.zeros(i.shape, bool)
    # CLAMP_TO_BORDER, and GL_CLAMP under LINEAR: outside indices are border texels
    outside = (i < 0) | (i >= size)
    return np.clip(i, 0, size - 1), outside


def _coord(s: np.ndarray, wrap: int) -> np.ndarray:
    return np.clip(s, 0.0, 1.0) if wrap == GL_CLAMP else s


def _fetch(pt: PreparedTexture, level: np.ndarray, i, j, border_mask) -> np.ndarray:
    texel = level[j, i]
    if border_mask is not None:
        texel = np.where(border_mask[:, None], pt.border, texel)
    return texel


def _sample_level(pt: PreparedTexture, lvl: int, s: np.ndarray, t: np.ndarray, linear: bool) -> np.ndarray:
    level = pt.levels[lvl]
    h, w = level.shape[:2]
    tex = pt.tex
    u = _coord(s, tex.wrap_s) * w
    v = _coord(t, tex.wrap_t) * h
    if not linear:
        wrap_s = GL_CLAMP_TO_EDGE if tex.wrap_s == GL_CLAMP else tex.wrap_s
        wrap_t = GL_CLAMP_TO_EDGE if tex.wrap_t == GL_CLAMP else tex.wrap_t
        i, bi = _wrap_index(np.floor(u).astype(np.int64), w, wrap_s)
        if pt.is_1d:
            j, bj = np.zeros_like(i), np.zeros(i.shape, bool)
        else:
            j, bj = _wrap_index(np.floor(v).astype(np.int64), h, wrap_t)
        return _fetch(pt, level, i, j, bi | bj)
    u0 = np.floor(u - 0.5)
    a = (u - 0.5 - u0)[:, None]
    i0, bi0 = _wrap_index(u0.astype(np.int64), w, tex.wrap_s)
    i1, bi1 = _wrap_index(u0.astype(np.int64) + 1, w, tex.wrap_s)
    if pt.is_1d:
        j = np.zeros_like(i0)
        no = np.zeros(i0.shape, bool)
        return (1 - a) * _fetch(pt, level, i0, j, bi0 | no) + a * _fetch(pt, level, i1, j, bi1 | no)
    v0 = np.floor(v - 0.5)
    b = (v - 0.5 - v0)[:, None]
    j0, bj0 = _wrap_index(v0.astype(np.int64), h, tex.wrap_t)
    j1, bj1 = _wrap_index(v0.astype(np.int64) + 1, h, tex.wrap_t)
    return (
        (1 - a) * (1 - b) * _fetch(pt, level, i0, j0, bi0 | bj0)
        + a * (1 - b) * _fetch(pt, level, i1, j0, bi1 | bj0)
        + (1 - a) * b * _fetch(pt, level, i0, j1, bi0 | bj1)
        + a * b * _fetch(pt, level, i1, j1, bi1 | bj1)
    )


def fast_log2(x: np.ndarray) -> np.ndarray:
    """Piecewise-linear log2: e + (m - 1) for x = m * 2^e, m in [1, 2) (exact at powers of 2)."""
    m, e = np.frexp(x)  # x = m 2^e with m in [0.5, 1)
    with np.errstate(divide="ignore"):
        return np.where(x > 0.0, (e - 1) + (2.0 * m - 1.0), -np.inf)


#: how lambda is computed from rho: "llvmpipe" (0.5 * fast_log2(rho^2), what Mesa's
#: llvmpipe does, measured: it agrees with log2 at every half level, so
#: mipmap level selection is unchanged, and is up to 0.045 lower in between)
#: or "exact" (log2(rho), the specification's formula)
LOD_LOG2 = "llvmpipe"


def lod(pt: PreparedTexture, ds: tuple[np.ndarray, np.ndarray], dt: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """lambda from the screen-space derivatives ((ds/dx, ds/dy), (dt/dx, dt/dy))."""
    h, w = pt.levels[0].shape[:2]
    if pt.is_1d:
        h = 0
    rx2 = (ds[0] * w) ** 2 + (dt[0] * h) ** 2
    ry2 = (ds[1] * w) ** 2 + (dt[1] * h) ** 2
    rho2 = np.maximum(rx2, ry2)
    if LOD_LOG2 == "llvmpipe":
        return 0.5 * fast_log2(rho2)
    with np.errstate(divide="ignore"):
        return 0.5 * np.log2(rho2)


def sample(pt: PreparedTexture, s: np.ndarray, t: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """Filtered RGBA (F, 4) at (s, t) given each fragment's lambda."""
    tex = pt.tex
    out = np.empty((len(s), 4))
    lam = np.where(np.isnan(lam), -np.inf, lam)  # undefined derivatives (q = 0): magnify
    mag = lam <= 0.0
    if mag.any():
        out[mag] = _sample_level(pt, 0, s[mag], t[mag], tex.mag_filter == GL_LINEAR)
    mi = ~mag
    if not mi.any():
        return out
    sm, tm, lm = s[mi], t[mi], lam[mi]
    f = tex.min_filter
    top = len(pt.levels) - 1
    if f in (GL_NEAREST, GL_LINEAR):
        out[mi] = _sample_level(pt, 0, sm, tm, f == GL_LINEAR)
        return out
    linear = f in (GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR)
    if f in (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST):
        d = np.where(lm <= 0.5, 0, np.ceil(lm + 0.5) - 1).astype(np.int64)
        d = np.clip(d, 0, top)
        res = np.empty((len(sm), 4))
        for lvl in np.unique(d):
            sel = d == lvl
            res[sel] = _sample_level(pt, int(lvl), sm[sel], tm[sel], linear)
        out[mi] = res
        return out
    # *_MIPMAP_LINEAR: blend the two nearest levels
    d1 = np.clip(np.floor(lm), 0, top).astype(np.int64)
    frac = (lm - np.floor(lm))[:, None]
    res = np.empty((len(sm), 4))
    for lvl in np.unique(d1):
        sel = d1 == lvl
        lo = _sample_level(pt, int(lvl), sm[sel], tm[sel], linear)
        hi = _sample_level(pt, int(min(lvl + 1, top)), sm[sel], tm[sel], linear)
        res[sel] = (1 - frac[sel]) * lo + frac[sel] * hi
    out[mi] = res
    return out


def environment(tex: TextureState, cf: np.ndarray, texel: np.ndarray) -> np.ndarray:
    """The texture environment (SEMANTICS.md 4): combine fragment colour ``cf`` with ``texel``."""
    mode, fmt = tex.env_mode, tex.base_format
    cc = np.asarray(tex.env_color, np.float64)
    ct, at = texel[:, :3], texel[:, 3:4]
    cfr, af = cf[:, :3], cf[:, 3:4]
    out = np.array(cf, np.float64)
    has_rgb = fmt != GL_ALPHA
    has_a = fmt in (GL_RGBA, GL_ALPHA, GL_LUMINANCE_ALPHA, GL_INTENSITY)
    if mode == GL_REPLACE:
        if has_rgb:
            out[:, :3] = ct
        if has_a:
            out[:, 3:4] = at
    elif mode == GL_MODULATE:
        if has_rgb:
            out[:, :3] = cfr * ct
        if has_a:
            out[:, 3:4] = af * at
    elif mode == GL_DECAL:
        if fmt == GL_RGB:
            out[:, :3] = ct
        elif fmt == GL_RGBA:
            out[:, :3] = cfr * (1 - at) + ct * at
        # other formats: undefined in GL; Mesa passes Cf through
    elif mode == GL_BLEND:
        if has_rgb:
            out[:, :3] = cfr * (1 - ct) + cc[:3] * ct
        if fmt == GL_INTENSITY:
            out[:, 3:4] = af * (1 - at) + cc[3] * at
        elif has_a:
            out[:, 3:4] = af * at
    elif mode == GL_ADD:
        if has_rgb:
            out[:, :3] = cfr + ct
        if fmt == GL_INTENSITY:
            out[:, 3:4] = af + at
        elif has_a:
            out[:, 3:4] = af * at
    return np.clip(out, 0.0, 1.0)

