// Texturing: coordinate generation (vertex stage), sampling with wrap-mode
// emulation and the GL texture environment (fragment stage).

#include "common.glsl"

#ifndef TEXGEN_S
#define TEXGEN_S GEN_NONE
#endif
#ifndef TEXGEN_T
#define TEXGEN_T GEN_NONE
#endif
#ifndef TEXGEN_R
#define TEXGEN_R GEN_NONE
#endif
#ifndef TEXGEN_Q
#define TEXGEN_Q GEN_NONE
#endif
#ifndef TEX_1D
#define TEX_1D 0
#endif
#ifndef WRAP_S
#define WRAP_S WRAP_HW
#endif
#ifndef WRAP_T
#define WRAP_T WRAP_HW
#endif
#ifndef TEX_BASE
#define TEX_BASE FMT_RGBA
#endif
#ifndef TEX_ENV
#define TEX_ENV ENV_MODULATE
#endif

#if defined VERTEX_SHADER

#define USES_SPHERE_MAP (TEXGEN_S == GEN_SPHERE_MAP || TEXGEN_T == GEN_SPHERE_MAP)

// Sphere map (GL 2.1 section 2.12.4): u = unit eye position,
// r = u - 2n(n.u), m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), (s, t) = r.xy / m + 1/2.
vec2 sphere_map(vec4 eye, vec3 n) {
    vec3 u = safe_normalize(eye.xyz);
    vec3 r = u - 2.0 * n * dot(n, u);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    return m > 0.0 ? r.xy / m + 0.5 : vec2(0.5);
}

float gen_coord(int mode, int c, float given, vec4 obj, vec4 eye, vec2 sphere) {
    if (mode == GEN_OBJECT_LINEAR) return dot(texgen_object[c], obj);
    if (mode == GEN_EYE_LINEAR) return dot(texgen_eye[c], eye);
    if (mode == GEN_SPHERE_MAP) return sphere[c];
    return given;
}

// Generated coordinates replace the given ones; the texture matrix applies after.
vec4 texture_coords(vec4 tc, vec4 obj, vec4 eye, vec3 n, mat4 texture_matrix) {
#if USES_SPHERE_MAP
    vec2 sphere = sphere_map(eye, n);
#else
    vec2 sphere = vec2(0.0);
#endif
    tc = vec4(gen_coord(TEXGEN_S, 0, tc.x, obj, eye, sphere),
              gen_coord(TEXGEN_T, 1, tc.y, obj, eye, sphere),
              gen_coord(TEXGEN_R, 2, tc.z, obj, eye, sphere),
              gen_coord(TEXGEN_Q, 3, tc.w, obj, eye, sphere));
    return texture_matrix * tc;
}

#endif  // VERTEX_SHADER

#if defined FRAGMENT_SHADER

uniform sampler2D u_texture;  // 1D textures are stored as 2D images of height 1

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

// The texel for homogeneous coordinates tc (divided by q here, as textureProj).
// Emulated wrap modes: inside one wrap region the implicit derivatives of the
// wrapped coordinates equal (up to sign) those of the given ones, so a plain
// lookup filters exactly as the sampler's own wrap would.  Where a 2x2 quad
// straddles a fold or leaves [0, 1] under GL_CLAMP, the mipmap level comes from
// the derivatives of the unwrapped coordinates instead (textureGrad), so it does
// not jump there.  (llvmpipe's explicit-gradient LOD differs from its implicit
// one by a few LSB on some pixels, hence not textureGrad everywhere.)
vec4 sample_texture(vec4 tc) {
#if TEX_1D
    vec2 st = vec2(tc.x / tc.w, 0.5);
#else
    vec2 st = tc.xy / tc.w;
#endif
#if WRAP_S != WRAP_HW || WRAP_T != WRAP_HW
    vec2 dx = dFdx(st);
    vec2 dy = dFdy(st);
    vec2 region = vec2(wrap_region(st.x, WRAP_S), wrap_region(st.y, WRAP_T));
    bool affine = all(equal(dFdx(region), vec2(0.0))) && all(equal(dFdy(region), vec2(0.0)))
                  && (WRAP_S != WRAP_CLAMP || region.x == 0.0)
                  && (WRAP_T != WRAP_CLAMP || region.y == 0.0);
    vec2 wrapped = vec2(wrap_coord(st.x, WRAP_S), wrap_coord(st.y, WRAP_T));
    vec4 implicit_lod = texture(u_texture, wrapped);
    vec4 explicit_lod = textureGrad(u_texture, wrapped, dx, dy);
    return affine ? implicit_lod : explicit_lod;
#else
    return texture(u_texture, st);
#endif
}

// The texture environment (GL 2.1 table 3.22).  Texels are stored as RGBA:
// ALPHA (0,0,0,A), LUMINANCE (L,L,L,1), LUMINANCE_ALPHA (L,L,L,A), INTENSITY (I,I,I,I).
vec4 texture_env(vec4 cf, vec4 t) {
    vec3 c = cf.rgb;
    float a = cf.a;
    vec3 cc = env_color.rgb;
#if TEX_BASE == FMT_ALPHA
    // colour passes; every mode but DECAL multiplies (REPLACE: takes) the alpha
#if TEX_ENV == ENV_REPLACE
    a = t.a;
#elif TEX_ENV != ENV_DECAL
    a = cf.a * t.a;
#endif
#elif TEX_BASE == FMT_RGB || TEX_BASE == FMT_RGBA
#if TEX_BASE == FMT_RGBA
#define HAS_TEX_ALPHA 1
#else
#define HAS_TEX_ALPHA 0
#endif
#if TEX_ENV == ENV_REPLACE
    c = t.rgb;
    if (bool(HAS_TEX_ALPHA)) a = t.a;
#elif TEX_ENV == ENV_MODULATE
    c = cf.rgb * t.rgb;
    if (bool(HAS_TEX_ALPHA)) a = cf.a * t.a;
#elif TEX_ENV == ENV_DECAL
    c = bool(HAS_TEX_ALPHA) ? mix(cf.rgb, t.rgb, t.a) : t.rgb;
#elif TEX_ENV == ENV_BLEND
    c = cf.rgb * (1.0 - t.rgb) + cc * t.rgb;
    if (bool(HAS_TEX_ALPHA)) a = cf.a * t.a;
#elif TEX_ENV == ENV_ADD
    c = cf.rgb + t.rgb;
    if (bool(HAS_TEX_ALPHA)) a = cf.a * t.a;
#endif
#else  // LUMINANCE, LUMINANCE_ALPHA, INTENSITY: one value L or I in t.r
    float l = t.r;
#if TEX_ENV == ENV_REPLACE
    c = vec3(l);
#elif TEX_ENV == ENV_MODULATE
    c = cf.rgb * l;
#elif TEX_ENV == ENV_BLEND
    c = cf.rgb * (1.0 - l) + cc * l;
#elif TEX_ENV == ENV_ADD
    c = cf.rgb + l;
#endif  // DECAL is undefined for these formats: Cf passes, as in Mesa
#if TEX_BASE == FMT_LUMINANCE_ALPHA && TEX_ENV != ENV_DECAL
    a = TEX_ENV == ENV_REPLACE ? t.a : cf.a * t.a;
#elif TEX_BASE == FMT_INTENSITY
#if TEX_ENV == ENV_REPLACE
    a = l;
#elif TEX_ENV == ENV_MODULATE
    a = cf.a * l;
#elif TEX_ENV == ENV_BLEND
    a = cf.a * (1.0 - l) + env_color.a * l;
#elif TEX_ENV == ENV_ADD
    a = cf.a + l;
#endif
#endif
#endif
    return clamp(vec4(c, a), 0.0, 1.0);
}

#endif  // FRAGMENT_SHADER
