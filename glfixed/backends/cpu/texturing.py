"""Texture coordinate generation, sampling (wrap, filters, mipmaps; 1D, 2D, 3D and cube
map textures) and the texture environment.

Level of detail, as llvmpipe computes it (measured against Mesa 22.3.6): one
lambda per 2x2 pixel quad, from finite differences of (s/q, t/q, r/q) between the
quad's pixels (evaluated on the primitive's perspective-correct planes, so
pixels outside the primitive act as GPU helper pixels);
rho = max(|d(u,v,w)/dx|, |d(u,v,w)/dy|) with u = s * width, v = t * height, w = r * depth;
lambda = 0.5 * fast_log2(rho^2) (see :data:`LOD_LOG2`), then plus the LOD bias and
clamped to [GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD] (GL 2.1 section 3.8.8).
Minification when lambda > 0 (the spec's c = 0.5 case for NEAREST_MIPMAP_* with a
LINEAR mag filter is not used, like llvmpipe).

Cube maps (GL 2.1 section 3.8.6, not seamless, as Mesa's compatibility context): each
fragment picks the face of its direction's major axis (ties: z over y over x, as
llvmpipe) and samples it as a 2D image at (sc/|ma| + 1, tc/|ma| + 1) / 2 with the cube
map's wrap modes; the level of detail comes from the derivatives of those face
coordinates (d(s_face)/dx = (d sc - sc d ma / ma) / (2 ma), and so on) and is one lambda
per pixel, from fine differences of (s, t, r): along x within the pixel's row of its 2x2
quad, along y within its column (measured: llvmpipe's cube lookup, unlike its 2D one)."""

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
    GL_NORMAL_MAP,
    GL_REFLECTION_MAP,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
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
    reflection = None
    for i, gen in enumerate(gens[:4]):
        if not gen.enabled:
            continue
        if gen.mode == GL_OBJECT_LINEAR:
            out[:, i] = obj @ np.asarray(gen.object_plane, np.float64)
        elif gen.mode == GL_EYE_LINEAR:
            out[:, i] = eye @ np.asarray(gen.eye_plane, np.float64)
        elif gen.mode == GL_NORMAL_MAP and i < 3:
            out[:, i] = eye_normal[:, i]  # GL 2.1 section 2.11.4: the eye-space normal
        elif gen.mode in (GL_SPHERE_MAP, GL_REFLECTION_MAP):
            if reflection is None:  # r = u - 2 n (n.u), u the unit vector to the vertex
                u = normalize(eye[:, :3] / eye[:, 3:4])
                nrm = eye_normal
                reflection = u - 2.0 * nrm * np.einsum("ij,ij->i", nrm, u)[:, None]
            r = reflection
            if gen.mode == GL_REFLECTION_MAP and i < 3:
                out[:, i] = r[:, i]
            elif gen.mode == GL_SPHERE_MAP and i < 2:
                m = 2.0 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2)
                m = np.where(m == 0.0, 1.0, m)
                out[:, i] = r[:, i] / m + 0.5
    return out


def _rgba_of(data: np.ndarray, base_format: int) -> np.ndarray:
    """Expand a level's channels to RGBA (luminance -> rgb, intensity -> rgba, alpha -> a)."""
    d = np.asarray(data, np.float64)
    if d.ndim == 2:
        d = d[:, :, None]
    out = np.zeros(d.shape[:-1] + (4,))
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
        self.is_3d = tex.target == GL_TEXTURE_3D
        self.is_cube = tex.target == GL_TEXTURE_CUBE_MAP

    def face(self, f: int) -> PreparedTexture:
        """Face ``f`` of a cube map as a 2D texture (its levels (n, n, 4))."""
        out = object.__new__(PreparedTexture)
        out.tex, out.levels, out.border = self.tex, [level[f] for level in self.levels], self.border
        out.is_1d = out.is_3d = out.is_cube = False
        return out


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


def lod(pt: PreparedTexture, ds: tuple[np.ndarray, np.ndarray], dt: tuple[np.ndarray, np.ndarray],
        dr: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """lambda from the screen-space derivatives ((ds/dx, ds/dy), (dt/dx, dt/dy)[, (dr/dx, dr/dy)]),
    with the texture's LOD bias and clamped to its [min_lod, max_lod]."""
    size = pt.levels[0].shape
    if pt.is_cube:
        h, w = size[1:3]
    else:
        h, w = size[-3:-1]
    if pt.is_1d:
        h = 0
    rx2 = (ds[0] * w) ** 2 + (dt[0] * h) ** 2
    ry2 = (ds[1] * w) ** 2 + (dt[1] * h) ** 2
    if pt.is_3d and dr is not None:
        d = size[0]
        rx2 = rx2 + (dr[0] * d) ** 2
        ry2 = ry2 + (dr[1] * d) ** 2
    rho2 = np.maximum(rx2, ry2)
    if LOD_LOG2 == "llvmpipe":
        lam = 0.5 * fast_log2(rho2)
    else:
        with np.errstate(divide="ignore"):
            lam = 0.5 * np.log2(rho2)
    tex = pt.tex
    lam = np.where(np.isnan(lam), -np.inf, lam)  # undefined derivatives (q = 0): magnify
    return np.clip(lam + tex.lod_bias, tex.min_lod, tex.max_lod)


def sample(pt: PreparedTexture, s: np.ndarray, t: np.ndarray, lam: np.ndarray, r: np.ndarray | None = None) -> np.ndarray:
    """Filtered RGBA (F, 4) at (s, t[, r]) given each fragment's lambda (see :func:`lod`)."""
    if pt.is_3d:
        return _sample_mipmapped(pt, (s, t, r), lam, _sample_level_3d)
    return _sample_mipmapped(pt, (s, t), lam, _sample_level)


def _sample_mipmapped(pt: PreparedTexture, coords: tuple, lam: np.ndarray, sample_level) -> np.ndarray:
    tex = pt.tex
    s = coords[0]
    out = np.empty((len(s), 4))
    lam = np.where(np.isnan(lam), -np.inf, lam)  # undefined derivatives (q = 0): magnify
    mag = lam <= 0.0
    if mag.any():
        out[mag] = sample_level(pt, 0, *(c[mag] for c in coords), tex.mag_filter == GL_LINEAR)
    mi = ~mag
    if not mi.any():
        return out
    cm, lm = tuple(c[mi] for c in coords), lam[mi]
    f = tex.min_filter
    top = len(pt.levels) - 1
    if f in (GL_NEAREST, GL_LINEAR):
        out[mi] = sample_level(pt, 0, *cm, f == GL_LINEAR)
        return out
    linear = f in (GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR)
    if f in (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST):
        d = np.where(lm <= 0.5, 0, np.ceil(lm + 0.5) - 1).astype(np.int64)
        d = np.clip(d, 0, top)
        res = np.empty((len(lm), 4))
        for lvl in np.unique(d):
            sel = d == lvl
            res[sel] = sample_level(pt, int(lvl), *(c[sel] for c in cm), linear)
        out[mi] = res
        return out
    # *_MIPMAP_LINEAR: blend the two nearest levels
    d1 = np.clip(np.floor(lm), 0, top).astype(np.int64)
    frac = np.clip(lm - np.floor(lm), 0.0, 1.0)[:, None]
    frac = np.where((d1 >= top)[:, None], 0.0, frac)
    res = np.empty((len(lm), 4))
    for lvl in np.unique(d1):
        sel = d1 == lvl
        lo = sample_level(pt, int(lvl), *(c[sel] for c in cm), linear)
        hi = sample_level(pt, int(min(lvl + 1, top)), *(c[sel] for c in cm), linear)
        res[sel] = (1 - frac[sel]) * lo + frac[sel] * hi
    out[mi] = res
    return out


def _sample_level_3d(pt: PreparedTexture, lvl: int, s: np.ndarray, t: np.ndarray, r: np.ndarray,
                     linear: bool) -> np.ndarray:
    """One level of a 3D texture: nearest texel or the trilinear blend of 8."""
    level = pt.levels[lvl]
    d, h, w = level.shape[:3]
    tex = pt.tex
    axes = ((s, w, tex.wrap_s), (t, h, tex.wrap_t), (r, d, tex.wrap_r))
    if not linear:
        idx, border = [], np.zeros(len(s), bool)
        for c, n, wrap in axes:
            i, b = _wrap_index(np.floor(_coord(c, wrap) * n).astype(np.int64), n,
                               GL_CLAMP_TO_EDGE if wrap == GL_CLAMP else wrap)
            idx.append(i)
            border |= b
        texel = level[idx[2], idx[1], idx[0]]
        return np.where(border[:, None], pt.border, texel)
    corners = []
    for c, n, wrap in axes:
        u = _coord(c, wrap) * n
        u0 = np.floor(u - 0.5)
        frac = u - 0.5 - u0
        i0, b0 = _wrap_index(u0.astype(np.int64), n, wrap)
        i1, b1 = _wrap_index(u0.astype(np.int64) + 1, n, wrap)
        corners.append(((i0, b0, 1.0 - frac), (i1, b1, frac)))
    out = np.zeros((len(s), 4))
    for (i, bi, wi) in corners[0]:
        for (j, bj, wj) in corners[1]:
            for (k, bk, wk) in corners[2]:
                texel = np.where((bi | bj | bk)[:, None], pt.border, level[k, j, i])
                out += (wi * wj * wk)[:, None] * texel
    return out


def cube_faces(s: np.ndarray, t: np.ndarray, r: np.ndarray):
    """Per direction: the face (0..5 = +X, -X, +Y, -Y, +Z, -Z; GL 2.1 table 3.21), sc, tc
    and the signed major coordinate ma.  The major axis is x if |s| > |t| else y, then z if
    |r| >= that one's magnitude (llvmpipe's ties)."""
    a_s, a_t, a_r = np.abs(s), np.abs(t), np.abs(r)
    x_major = a_s > a_t
    z_major = a_r >= np.maximum(a_s, a_t)
    ma = np.where(z_major, r, np.where(x_major, s, t))
    negative = np.signbit(ma)
    sign = np.where(negative, -1.0, 1.0)
    sc = np.where(z_major, sign * s, np.where(x_major, -sign * r, s))
    tc = np.where(z_major, -t, np.where(x_major, -t, sign * r))
    face = np.where(z_major, 4, np.where(x_major, 0, 2)) + negative
    return face.astype(np.int64), sc, tc, ma


def cube_coords(s, t, r, derivatives=None):
    """(face, s_face, t_face, face derivatives) of directions (s, t, r); ``derivatives``
    ((ds, dt, dr) for x and for y, each (dx, dy)) become the face coordinates' derivatives
    ((ds_face/dx, ds_face/dy), (dt_face/dx, dt_face/dy))."""
    face, sc, tc, ma = cube_faces(s, t, r)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.where(ma != 0.0, 1.0 / ma, 0.0)
    half = np.abs(0.5 * inv)
    fs, ft = sc * half + 0.5, tc * half + 0.5
    if derivatives is None:
        return face, fs, ft, None
    (dsx, dsy), (dtx, dty), (drx, dry) = derivatives
    a_s, a_t, a_r = np.abs(s), np.abs(t), np.abs(r)
    x_major = a_s > a_t
    z_major = a_r >= np.maximum(a_s, a_t)
    sign = np.where(np.signbit(ma), -1.0, 1.0)
    out = []
    for ds, dt, dr in ((dsx, dtx, drx), (dsy, dty, dry)):
        dma = np.where(z_major, dr, np.where(x_major, ds, dt))
        dsc = np.where(z_major, sign * ds, np.where(x_major, -sign * dr, ds))
        dtc = np.where(z_major, -dt, np.where(x_major, -dt, sign * dr))
        ratio = dma * inv
        out.append(((dsc - ratio * sc) * 0.5 * inv, (dtc - ratio * tc) * 0.5 * inv))
    (dfs_x, dft_x), (dfs_y, dft_y) = out
    return face, fs, ft, ((dfs_x, dfs_y), (dft_x, dft_y))


def sample_cube(pt: PreparedTexture, s, t, r, derivatives=None) -> np.ndarray:
    """Filtered RGBA of a cube map in directions (s, t, r): each face's fragments sampled as a
    2D texture; the level of detail, per fragment, from its face coordinates' derivatives
    (None: magnify)."""
    face, fs, ft, dface = cube_coords(s, t, r, derivatives)
    out = np.empty((len(s), 4))
    if dface is None:
        lam = np.clip(np.full(len(s), -np.inf) + pt.tex.lod_bias, pt.tex.min_lod, pt.tex.max_lod)
    else:
        lam = lod(pt, dface[0], dface[1])
    for f in np.unique(face):
        sel = face == f
        out[sel] = sample(pt.face(int(f)), fs[sel], ft[sel], lam[sel])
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



def sample_unit(pt: PreparedTexture, s: np.ndarray, t: np.ndarray, r: np.ndarray, derivatives) -> np.ndarray:
    """Texels of any target at the fragments' (s, t, r) (already divided by q), the level of
    detail from ``derivatives`` ((ds/dx, ds/dy), (dt/dx, dt/dy), (dr/dx, dr/dy))."""
    ds, dt, dr = derivatives
    if pt.is_cube:
        return sample_cube(pt, s, t, r, derivatives)
    if pt.is_3d:
        return sample(pt, s, t, lod(pt, ds, dt, dr), r)
    if pt.is_1d:
        t = np.full_like(s, 0.5)
    return sample(pt, s, t, lod(pt, ds, dt))
