// The GL 2.1 lighting equation (section 2.14.1), evaluated in eye space:
//
//   c = e_cm + a_cm a_cs + sum_i att_i spot_i (a_cm a_cli + max(0, n.VP_i) d_cm d_cli
//                                              + f_i max(0, n.h_i)^s_rm s_cm s_cli)
//
// The light list is a compile-time list: NUM_LIGHTS slots, each with its
// structural facts Lk_POSITIONAL, Lk_SPOT, Lk_ATTEN; the numbers come from the
// FixedState block (Light.prod_* hold Mesa-style precomputed products, except
// for the property COLOR_MATERIAL tracks, whose products are formed here).

#include "common.glsl"

#ifndef TWO_SIDE
#define TWO_SIDE 0
#endif
#ifndef LOCAL_VIEWER
#define LOCAL_VIEWER 0
#endif
#ifndef SEPARATE_SPECULAR
#define SEPARATE_SPECULAR 0
#endif
#ifndef PHONG_REFLECTION
#define PHONG_REFLECTION 0
#endif
#ifndef CM_FRONT_EMISSION
#define CM_FRONT_EMISSION 0
#endif
#ifndef CM_FRONT_AMBIENT
#define CM_FRONT_AMBIENT 0
#endif
#ifndef CM_FRONT_DIFFUSE
#define CM_FRONT_DIFFUSE 0
#endif
#ifndef CM_FRONT_SPECULAR
#define CM_FRONT_SPECULAR 0
#endif
#ifndef CM_BACK_EMISSION
#define CM_BACK_EMISSION 0
#endif
#ifndef CM_BACK_AMBIENT
#define CM_BACK_AMBIENT 0
#endif
#ifndef CM_BACK_DIFFUSE
#define CM_BACK_DIFFUSE 0
#endif
#ifndef CM_BACK_SPECULAR
#define CM_BACK_SPECULAR 0
#endif

// Lit per fragment, the ambient terms a_cm a_cli of the lights with att_i spot_i = 1
// (no spotlight, no attenuation) come summed from the CPU (ambient_sum): on llvmpipe each
// distinct uniform value a fragment stage reads costs more than the arithmetic on it.
// Not where COLOR_MATERIAL tracks the ambient (the shader forms those products itself).
#if LIGHTING && PER_FRAGMENT
#define FOLD_AMBIENT 1
#else
#define FOLD_AMBIENT 0
#endif

// Lit per fragment with an infinite viewer, a directional light's n.VP and n.h are linear
// in the interpolated normal: the vertex stage forms them with the unnormalised normal and
// they are interpolated (LIGHT_DOTS), so that the fragment stage only scales them by
// |n| / |v_normal|: the same values as dot(normalize(v_normal) |n|, VP), without the
// light's direction and half vector in every fragment (each uniform a fragment stage reads,
// and the half vector's square root and divisions, cost llvmpipe more than an interpolant).
// Not with a bump map (the normal changes per fragment), the textbook's reflection model
// or the pass-through stage of the primitive pipeline (which captures no such outputs).
#if LIGHTING && PER_FRAGMENT && NUM_LIGHTS > 0 && !LOCAL_VIEWER && !BUMP && !PHONG_REFLECTION && !PASSTHROUGH
#define LIGHT_DOTS 1
#define LIGHT_DOT_VECS ((NUM_LIGHTS + 3) / 4)
#else
#define LIGHT_DOTS 0
#endif

#if LIGHT_DOTS && defined FRAGMENT_SHADER
in vec4 v_ndotl[LIGHT_DOT_VECS];  // light i's n.VP at [i / 4][i % 4] (directional lights)
in vec4 v_ndoth[LIGHT_DOT_VECS];  // and its n.h
float g_dot_scale;                // |n| / |v_normal| of the fragment, negated for a back face
#endif

// The half vector of a directional light and an infinite viewer.
vec3 directional_half_vector(int i) {
    return safe_normalize(lights[i].position.xyz + vec3(0.0, 0.0, 1.0));
}

// Which material properties the vertex colour replaces (face 0 front, 1 back).
bool tracks_emission(int f) { return f == 0 ? bool(CM_FRONT_EMISSION) : bool(CM_BACK_EMISSION); }
bool tracks_ambient(int f) { return f == 0 ? bool(CM_FRONT_AMBIENT) : bool(CM_BACK_AMBIENT); }
bool tracks_diffuse(int f) { return f == 0 ? bool(CM_FRONT_DIFFUSE) : bool(CM_BACK_DIFFUSE); }
bool tracks_specular(int f) { return f == 0 ? bool(CM_FRONT_SPECULAR) : bool(CM_BACK_SPECULAR); }

// One light's contribution: the ambient + diffuse part goes to `prim`, the
// specular part to `spec`.  `n` is the (possibly unnormalised) eye normal,
// P the eye-space vertex position (already divided by w), vc the vertex colour.
void add_light(int i, bool positional, bool spot, bool attenuated, int f,
               vec3 n, vec3 P, vec4 vc, inout vec3 prim, inout vec3 spec) {
    vec3 VP;
    float k = 1.0;  // attenuation * spotlight factor
    if (positional) {
        vec3 d = lights[i].position.xyz / lights[i].position.w - P;
        float dist = length(d);
        VP = dist > 0.0 ? d / dist : d;
        if (attenuated) {
            vec4 p = lights[i].params;
            k = 1.0 / (p.y + p.z * dist + p.w * dist * dist);
        }
    } else {
        VP = lights[i].position.xyz;  // normalised on the CPU
    }
    if (spot) {
        float s = dot(-VP, lights[i].spot.xyz);
        k *= s >= lights[i].spot.w ? safe_pow(s, lights[i].params.x) : 0.0;
    }

    bool folded = bool(FOLD_AMBIENT) && !spot && !attenuated && !tracks_ambient(f);
    vec3 ambient = folded ? vec3(0.0)
                 : tracks_ambient(f) ? vc.rgb * lights[i].ambient.rgb
                                     : lights[i].prod_ambient[f].rgb;
    vec3 diffuse = tracks_diffuse(f) ? vc.rgb * lights[i].diffuse.rgb
                                     : lights[i].prod_diffuse[f].rgb;
#if LIGHT_DOTS && defined FRAGMENT_SHADER
    float ndotl = positional ? dot(n, VP) : v_ndotl[i / 4][i % 4] * g_dot_scale;
#else
    float ndotl = dot(n, VP);
#endif
    prim += k * (ambient + max(ndotl, 0.0) * diffuse);

    if (ndotl > 0.0) {  // f_i: no highlight from a light behind the surface
#if LOCAL_VIEWER
        vec3 v = safe_normalize(-P);
#else
        vec3 v = vec3(0.0, 0.0, 1.0);
#endif
#if PHONG_REFLECTION
        // the textbook's reflection model (eq. 7.8): r = 2(l.n)n - l, (r.v)^s
        float x = dot(2.0 * ndotl * n - VP, v);
#elif LIGHT_DOTS && defined FRAGMENT_SHADER
        float x = positional ? dot(n, safe_normalize(VP + v)) : v_ndoth[i / 4][i % 4] * g_dot_scale;
#else
        // GL's Blinn half vector
        float x = dot(n, safe_normalize(VP + v));
#endif
        vec3 specular = tracks_specular(f) ? vc.rgb * lights[i].specular.rgb
                                           : lights[i].prod_specular[f].rgb;
        spec += k * safe_pow(max(x, 0.0), materials[f].shininess.x) * specular;
    }
}

// The lit colour of face f: primary (alpha = diffuse alpha) and secondary
// (the specular sum with SEPARATE_SPECULAR_COLOR, else 0), both clamped.
void light_model(int f, vec3 n, vec3 P, vec4 vc, out vec4 primary, out vec4 secondary) {
    vec3 prim;
    if (tracks_emission(f) || tracks_ambient(f)) {
        vec3 e = tracks_emission(f) ? vc.rgb : materials[f].emission.rgb;
        vec3 a = tracks_ambient(f) ? vc.rgb : materials[f].ambient.rgb;
        prim = e + a * scene_ambient.rgb;
    } else {
        prim = materials[f].base.rgb;
    }
#if FOLD_AMBIENT
    if (!tracks_ambient(f)) {
        prim += ambient_sum[f].rgb;
    }
#endif
    vec3 spec = vec3(0.0);
#if NUM_LIGHTS > 0
    add_light(0, bool(L0_POSITIONAL), bool(L0_SPOT), bool(L0_ATTEN), f, n, P, vc, prim, spec);
#endif
#if NUM_LIGHTS > 1
    add_light(1, bool(L1_POSITIONAL), bool(L1_SPOT), bool(L1_ATTEN), f, n, P, vc, prim, spec);
#endif
#if NUM_LIGHTS > 2
    add_light(2, bool(L2_POSITIONAL), bool(L2_SPOT), bool(L2_ATTEN), f, n, P, vc, prim, spec);
#endif
#if NUM_LIGHTS > 3
    add_light(3, bool(L3_POSITIONAL), bool(L3_SPOT), bool(L3_ATTEN), f, n, P, vc, prim, spec);
#endif
#if NUM_LIGHTS > 4
    add_light(4, bool(L4_POSITIONAL), bool(L4_SPOT), bool(L4_ATTEN), f, n, P, vc, prim, spec);
#endif
#if NUM_LIGHTS > 5
    add_light(5, bool(L5_POSITIONAL), bool(L5_SPOT), bool(L5_ATTEN), f, n, P, vc, prim, spec);
#endif
#if NUM_LIGHTS > 6
    add_light(6, bool(L6_POSITIONAL), bool(L6_SPOT), bool(L6_ATTEN), f, n, P, vc, prim, spec);
#endif
#if NUM_LIGHTS > 7
    add_light(7, bool(L7_POSITIONAL), bool(L7_SPOT), bool(L7_ATTEN), f, n, P, vc, prim, spec);
#endif
    float alpha = tracks_diffuse(f) ? vc.a : materials[f].diffuse.a;
#if SEPARATE_SPECULAR
    primary = vec4(clamp(prim, 0.0, 1.0), clamp(alpha, 0.0, 1.0));
    secondary = vec4(clamp(spec, 0.0, 1.0), 0.0);
#else
    primary = vec4(clamp(prim + spec, 0.0, 1.0), clamp(alpha, 0.0, 1.0));
    secondary = vec4(0.0);
#endif
}
