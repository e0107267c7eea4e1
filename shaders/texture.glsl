// Texturing (GL 2.1 sections 2.11.4, 3.8): per texture unit, coordinate generation
// and the texture matrix (vertex stage); sampling with wrap-mode emulation, the
// texture environment or GL_COMBINE's combiner (fragment stage).  Units apply in
// order, each on the previous unit's result (GL 1.3 section 3.8.13).
//
// The blocks between "@for_each_unit" and "@end_for_each_unit" are repeated for
// units 0..7 with "@" replaced by the unit (glfixed/backends/shader_source.py).
// A unit's structural state comes as #defines (glfixed/backends/gpu_units.py):
//   U<i>_TARGET  0 (no texture) or TGT_1D/2D/3D/CUBE
//   U<i>_ENV     the env mode; U<i>_BASE the base format (not for GL_COMBINE)
//   U<i>_CRGB, U<i>_CA, U<i>_SRC<n>_RGB/_A, U<i>_OP<n>_RGB/_A   GL_COMBINE
//   U<i>_WRAP_S/T/R   wrap emulation codes (the LOD bias and range are the samplers')
//   U<i>_GEN_S/T/R/Q  texgen modes
// Unit 0 keeps the names in_texcoord, u_texture_matrix and v_texcoord.

#include "common.glsl"

// @for_each_unit
#ifndef U@_TARGET
#define U@_TARGET 0
#endif
#ifndef U@_GEN_S
#define U@_GEN_S GEN_NONE
#endif
#ifndef U@_GEN_T
#define U@_GEN_T GEN_NONE
#endif
#ifndef U@_GEN_R
#define U@_GEN_R GEN_NONE
#endif
#ifndef U@_GEN_Q
#define U@_GEN_Q GEN_NONE
#endif
#ifndef U@_WRAP_S
#define U@_WRAP_S WRAP_HW
#endif
#ifndef U@_WRAP_T
#define U@_WRAP_T WRAP_HW
#endif
#ifndef U@_WRAP_R
#define U@_WRAP_R WRAP_HW
#endif
#ifndef U@_ENV
#define U@_ENV ENV_MODULATE
#endif
#ifndef U@_BASE
#define U@_BASE FMT_RGBA
#endif
#ifndef U@_CRGB
#define U@_CRGB CMB_MODULATE
#endif
#ifndef U@_CA
#define U@_CA CMB_MODULATE
#endif
#ifndef U@_SRC0_RGB
#define U@_SRC0_RGB SRC_PREVIOUS
#endif
#ifndef U@_SRC1_RGB
#define U@_SRC1_RGB SRC_PREVIOUS
#endif
#ifndef U@_SRC2_RGB
#define U@_SRC2_RGB SRC_PREVIOUS
#endif
#ifndef U@_SRC0_A
#define U@_SRC0_A SRC_PREVIOUS
#endif
#ifndef U@_SRC1_A
#define U@_SRC1_A SRC_PREVIOUS
#endif
#ifndef U@_SRC2_A
#define U@_SRC2_A SRC_PREVIOUS
#endif
#ifndef U@_OP0_RGB
#define U@_OP0_RGB OP_SRC_COLOR
#endif
#ifndef U@_OP1_RGB
#define U@_OP1_RGB OP_SRC_COLOR
#endif
#ifndef U@_OP2_RGB
#define U@_OP2_RGB OP_SRC_COLOR
#endif
#ifndef U@_OP0_A
#define U@_OP0_A OP_SRC_ALPHA
#endif
#ifndef U@_OP1_A
#define U@_OP1_A OP_SRC_ALPHA
#endif
#ifndef U@_OP2_A
#define U@_OP2_A OP_SRC_ALPHA
#endif
// @end_for_each_unit

#if defined VERTEX_SHADER

// The reflection vector of the unit eye position u: r = u - 2 n (n.u) (GL 2.1 section 2.11.4).
vec3 reflection_vector(vec4 eye, vec3 n) {
    vec3 u = safe_normalize(eye.xyz);
    return u - 2.0 * n * dot(n, u);
}

// Sphere map: m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), (s, t) = r.xy / m + 1/2.
vec2 sphere_map(vec3 r) {
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return m > 0.0 ? r.xy / m + 0.5 : vec2(0.5);
}

float gen_coord(int mode, int unit, int c, float given, vec4 obj, vec4 eye, vec3 n, vec3 r, vec2 sphere) {
    if (mode == GEN_OBJECT_LINEAR) return dot(texgen_object[unit * 4 + c], obj);
    if (mode == GEN_EYE_LINEAR) return dot(texgen_eye[unit * 4 + c], eye);
    if (mode == GEN_SPHERE_MAP) return sphere[c];
    if (mode == GEN_REFLECTION_MAP) return r[c];
    if (mode == GEN_NORMAL_MAP) return n[c];
    return given;
}

// Generated coordinates replace the given ones; the texture matrix applies after.
vec4 texture_coords(vec4 tc, vec4 obj, vec4 eye, vec3 n, mat4 texture_matrix,
                    int gs, int gt, int gr, int gq, int unit) {
    bool reflects = gs == GEN_SPHERE_MAP || gt == GEN_SPHERE_MAP || gs == GEN_REFLECTION_MAP
                    || gt == GEN_REFLECTION_MAP || gr == GEN_REFLECTION_MAP;
    vec3 r = reflects ? reflection_vector(eye, n) : vec3(0.0);
    vec2 sphere = (gs == GEN_SPHERE_MAP || gt == GEN_SPHERE_MAP) ? sphere_map(r) : vec2(0.0);
    tc = vec4(gen_coord(gs, unit, 0, tc.x, obj, eye, n, r, sphere),
              gen_coord(gt, unit, 1, tc.y, obj, eye, n, r, sphere),
              gen_coord(gr, unit, 2, tc.z, obj, eye, n, r, sphere),
              gen_coord(gq, unit, 3, tc.w, obj, eye, n, r, sphere));
    return texture_matrix * tc;
}

// units 1..7: their attributes, matrices and varyings (unit 0's live in fixed.glsl)
// @for_each_unit
#if U@_TARGET && @ > 0
in vec4 in_texcoord@;
uniform mat4 u_texture_matrix@;
out vec4 v_texcoord@;
#endif
// @end_for_each_unit

// The texture coordinates of units 1..7 (a pixel rectangle's: the raster position's, as given).
void unit_texcoords(vec4 obj, vec4 eye, vec3 n, bool given) {
// @for_each_unit
#if U@_TARGET && @ > 0
    v_texcoord@ = given ? in_texcoord@
                        : texture_coords(in_texcoord@, obj, eye, n, u_texture_matrix@,
                                         U@_GEN_S, U@_GEN_T, U@_GEN_R, U@_GEN_Q, @);
#endif
// @end_for_each_unit
}

#endif  // VERTEX_SHADER

#if defined FRAGMENT_SHADER

// @for_each_unit
#if U@_TARGET == TGT_CUBE
uniform samplerCube u_unit@;
#elif U@_TARGET == TGT_3D
uniform sampler3D u_unit@;
#elif U@_TARGET
uniform sampler2D u_unit@;  // 1D textures are stored as 2D images of height 1
#endif
#if U@_TARGET && @ > 0
in vec4 v_texcoord@;
#endif
// @end_for_each_unit

float wrap_coord(float x, int mode) {
    if (mode == WRAP_MIRROR) return 1.0 - abs(mod(x, 2.0) - 1.0);  // then clamp to edge
    if (mode == WRAP_CLAMP) return clamp(x, 0.0, 1.0);              // then clamp to border
    return x;
}

// Where the wrapped coordinate is an affine image (+-x + k) of the given one:
// between two integers for a mirror, inside [0, 1] for GL_CLAMP.
float wrap_region(float x, int mode) {
    if (mode == WRAP_MIRROR) return floor(x);
    if (mode == WRAP_CLAMP) return x < 0.0 ? -1.0 : (x > 1.0 ? 1.0 : 0.0);
    return 0.0;
}

// Emulated wrap modes: inside one wrap region the implicit derivatives of the
// wrapped coordinates equal (up to sign) those of the given ones, so a plain
// lookup filters exactly as the sampler's own wrap would.  Where a 2x2 quad
// straddles a fold or leaves [0, 1] under GL_CLAMP, the mipmap level comes from
// the derivatives of the unwrapped coordinates instead (textureGrad), so it does
// not jump there.  (llvmpipe's
// explicit-gradient LOD differs from its implicit one by a few LSB on some pixels,
// hence not textureGrad everywhere.)
vec4 sample_2d(sampler2D s, vec2 st, int ws, int wt) {
    if (ws != WRAP_HW || wt != WRAP_HW) {
        vec2 dx = dFdx(st);
        vec2 dy = dFdy(st);
        vec2 region = vec2(wrap_region(st.x, ws), wrap_region(st.y, wt));
        bool affine = all(equal(dFdx(region), vec2(0.0))) && all(equal(dFdy(region), vec2(0.0)))
                      && (ws != WRAP_CLAMP || region.x == 0.0)
                      && (wt != WRAP_CLAMP || region.y == 0.0);
        vec2 wrapped = vec2(wrap_coord(st.x, ws), wrap_coord(st.y, wt));
        vec4 implicit_lod = texture(s, wrapped);
        vec4 explicit_lod = textureGrad(s, wrapped, dx, dy);
        return affine ? implicit_lod : explicit_lod;
    }
    return texture(s, st);
}

vec4 sample_3d(sampler3D s, vec3 str, int ws, int wt, int wr) {
    if (ws != WRAP_HW || wt != WRAP_HW || wr != WRAP_HW) {
        vec3 dx = dFdx(str);
        vec3 dy = dFdy(str);
        vec3 region = vec3(wrap_region(str.x, ws), wrap_region(str.y, wt), wrap_region(str.z, wr));
        bool affine = all(equal(dFdx(region), vec3(0.0))) && all(equal(dFdy(region), vec3(0.0)))
                      && (ws != WRAP_CLAMP || region.x == 0.0)
                      && (wt != WRAP_CLAMP || region.y == 0.0)
                      && (wr != WRAP_CLAMP || region.z == 0.0);
        vec3 wrapped = vec3(wrap_coord(str.x, ws), wrap_coord(str.y, wt), wrap_coord(str.z, wr));
        vec4 implicit_lod = texture(s, wrapped);
        vec4 explicit_lod = textureGrad(s, wrapped, dx, dy);
        return affine ? implicit_lod : explicit_lod;
    }
    return texture(s, str);
}

// The texture environment of GL 1.1's modes (GL 2.1 table 3.22) on the previous
// unit's colour cf.  Texels are stored as RGBA: ALPHA (0,0,0,A), LUMINANCE (L,L,L,1),
// LUMINANCE_ALPHA (L,L,L,A), INTENSITY (I,I,I,I).  ``base`` and ``mode`` are
// compile-time constants, so every branch but one folds away.
vec4 texture_env(int base, int mode, vec4 cf, vec4 t, vec4 cc) {
    vec3 c = cf.rgb;
    float a = cf.a;
    if (base == FMT_ALPHA) {
        // colour passes; every mode but DECAL multiplies (REPLACE: takes) the alpha
        if (mode == ENV_REPLACE) a = t.a;
        else if (mode != ENV_DECAL) a = cf.a * t.a;
    } else if (base == FMT_RGB || base == FMT_RGBA) {
        bool has_alpha = base == FMT_RGBA;
        if (mode == ENV_REPLACE) {
            c = t.rgb;
            if (has_alpha) a = t.a;
        } else if (mode == ENV_MODULATE) {
            c = cf.rgb * t.rgb;
            if (has_alpha) a = cf.a * t.a;
        } else if (mode == ENV_DECAL) {
            c = has_alpha ? mix(cf.rgb, t.rgb, t.a) : t.rgb;
        } else if (mode == ENV_BLEND) {
            c = cf.rgb * (1.0 - t.rgb) + cc.rgb * t.rgb;
            if (has_alpha) a = cf.a * t.a;
        } else if (mode == ENV_ADD) {
            c = cf.rgb + t.rgb;
            if (has_alpha) a = cf.a * t.a;
        }
    } else {  // LUMINANCE, LUMINANCE_ALPHA, INTENSITY: one value L or I in t.r
        float l = t.r;
        if (mode == ENV_REPLACE) c = vec3(l);
        else if (mode == ENV_MODULATE) c = cf.rgb * l;
        else if (mode == ENV_BLEND) c = cf.rgb * (1.0 - l) + cc.rgb * l;
        else if (mode == ENV_ADD) c = cf.rgb + l;
        // DECAL is undefined for these formats: Cf passes, as in Mesa
        if (base == FMT_LUMINANCE_ALPHA && mode != ENV_DECAL) {
            a = mode == ENV_REPLACE ? t.a : cf.a * t.a;
        } else if (base == FMT_INTENSITY) {
            if (mode == ENV_REPLACE) a = l;
            else if (mode == ENV_MODULATE) a = cf.a * l;
            else if (mode == ENV_BLEND) a = cf.a * (1.0 - l) + cc.a * l;
            else if (mode == ENV_ADD) a = cf.a + l;
        }
    }
    return clamp(vec4(c, a), 0.0, 1.0);
}

// GL_COMBINE (GL 2.1 section 3.8.13, tables 3.20 and 3.21).  A TEXTUREn source whose
// unit applies no texture reads 0 (undefined in GL; what Mesa does).
vec4 combine_source(int source, int unit, vec4 prev, vec4 primary, vec4 texels[8]) {
    if (source == SRC_TEXTURE) return texels[unit];
    if (source == SRC_CONSTANT) return env_color[unit];
    if (source == SRC_PRIMARY_COLOR) return primary;
    if (source == SRC_PREVIOUS) return prev;
    return texels[source - SRC_TEXTURE0];
}

vec3 rgb_operand(int operand, vec4 c) {
    if (operand == OP_SRC_COLOR) return c.rgb;
    if (operand == OP_ONE_MINUS_SRC_COLOR) return 1.0 - c.rgb;
    if (operand == OP_SRC_ALPHA) return vec3(c.a);
    return vec3(1.0 - c.a);
}

float alpha_operand(int operand, vec4 c) {
    return operand == OP_SRC_ALPHA ? c.a : 1.0 - c.a;
}

// The function of three arguments, in the forms Mesa's fixed-function programs use.
vec3 combine_rgb(int f, vec3 a0, vec3 a1, vec3 a2) {
    if (f == CMB_REPLACE) return a0;
    if (f == CMB_MODULATE) return a0 * a1;
    if (f == CMB_ADD) return a0 + a1;
    if (f == CMB_ADD_SIGNED) return a0 + a1 - 0.5;
    if (f == CMB_INTERPOLATE) return a0 * a2 + a1 * (1.0 - a2);
    if (f == CMB_SUBTRACT) return a0 - a1;
    return vec3(dot(a0 * 2.0 - 1.0, a1 * 2.0 - 1.0));  // DOT3_RGB, DOT3_RGBA: 4 (a0 - 1/2).(a1 - 1/2)
}

float combine_alpha(int f, float a0, float a1, float a2) {
    if (f == CMB_REPLACE) return a0;
    if (f == CMB_MODULATE) return a0 * a1;
    if (f == CMB_ADD) return a0 + a1;
    if (f == CMB_ADD_SIGNED) return a0 + a1 - 0.5;
    if (f == CMB_INTERPOLATE) return a0 * a2 + a1 * (1.0 - a2);
    return a0 - a1;  // SUBTRACT
}

// One unit's combiner; the results are scaled (RGB_SCALE, ALPHA_SCALE) and clamped.
// DOT3_RGBA writes the dot product into alpha too (COMBINE_ALPHA is ignored).
vec4 combine(int unit, int frgb, int fa, ivec3 src_rgb, ivec3 op_rgb, ivec3 src_a, ivec3 op_a,
             vec4 prev, vec4 primary, vec4 texels[8]) {
    vec3 rgb = combine_rgb(frgb,
        rgb_operand(op_rgb.x, combine_source(src_rgb.x, unit, prev, primary, texels)),
        rgb_operand(op_rgb.y, combine_source(src_rgb.y, unit, prev, primary, texels)),
        rgb_operand(op_rgb.z, combine_source(src_rgb.z, unit, prev, primary, texels)));
    float a;
    if (frgb == CMB_DOT3_RGBA) {
        a = rgb.x;
    } else {
        a = combine_alpha(fa,
            alpha_operand(op_a.x, combine_source(src_a.x, unit, prev, primary, texels)),
            alpha_operand(op_a.y, combine_source(src_a.y, unit, prev, primary, texels)),
            alpha_operand(op_a.z, combine_source(src_a.z, unit, prev, primary, texels)));
    }
    vec4 scale = vec4(unit_params[unit].xxx, unit_params[unit].y);
    return clamp(vec4(rgb, a) * scale, 0.0, 1.0);
}

// @for_each_unit
#if U@_TARGET
vec4 sample_unit@(vec4 tc) {
#if U@_TARGET == TGT_CUBE
    // the direction (s, t, r) / q; the face and its coordinates are the sampler's
    return texture(u_unit@, tc.xyz / tc.w);
#elif U@_TARGET == TGT_3D
    return sample_3d(u_unit@, tc.xyz / tc.w, U@_WRAP_S, U@_WRAP_T, U@_WRAP_R);
#elif U@_TARGET == TGT_1D
    return sample_2d(u_unit@, vec2(tc.x / tc.w, 0.5), U@_WRAP_S, WRAP_HW);
#else
    return sample_2d(u_unit@, tc.xy / tc.w, U@_WRAP_S, U@_WRAP_T);
#endif
}

vec4 unit_env@(vec4 prev, vec4 primary, vec4 texels[8]) {
#if U@_ENV == ENV_COMBINE
    return combine(@, U@_CRGB, U@_CA, ivec3(U@_SRC0_RGB, U@_SRC1_RGB, U@_SRC2_RGB),
                   ivec3(U@_OP0_RGB, U@_OP1_RGB, U@_OP2_RGB), ivec3(U@_SRC0_A, U@_SRC1_A, U@_SRC2_A),
                   ivec3(U@_OP0_A, U@_OP1_A, U@_OP2_A), prev, primary, texels);
#else
    return texture_env(U@_BASE, U@_ENV, prev, texels[@], env_color[@]);
#endif
}
#endif
// @end_for_each_unit

// Every unit in order: unit i combines its texel with unit i-1's result (the
// primary colour for the first); units without a texture pass it on.  ``tc0`` is
// unit 0's interpolated texture coordinates (v_texcoord, declared by fixed.glsl).
vec4 texture_units(vec4 primary, vec4 tc0) {
    vec4 texels[8];
// @for_each_unit
#if U@_TARGET && @ == 0
    texels[@] = sample_unit@(tc0);
#elif U@_TARGET
    texels[@] = sample_unit@(v_texcoord@);
#else
    texels[@] = vec4(0.0);
#endif
// @end_for_each_unit
    vec4 prev = primary;
// @for_each_unit
#if U@_TARGET
    prev = unit_env@(prev, primary, texels);
#endif
// @end_for_each_unit
    return prev;
}

#endif  // FRAGMENT_SHADER
