// Bump mapping (glfixed extension GL_BUMP_MAP_GLFIXED, textbook Figure 7-11),
// per fragment only.
//
// Blinn (1978): displacing the surface P(s,t) by F(s,t) = scale * h(s,t) along
// the unit normal N gives the normal
//     N' = Pu x Pv + Fu (N x Pv) + Fv (Pu x N)
// where Pu = dP/ds, Pv = dP/dt.  Pu and Pv come from screen-space derivatives
// of the eye position and the texture coordinates (dp = Pu ds + Pv dt for both
// screen axes, solved for Pu, Pv); Fu, Fv are central differences of the height
// map one texel apart, in height per unit of texture coordinate.  Divided by
// |Pu x Pv| and oriented along the interpolated normal n:
//     n' = normalize(N + sign((Pu x Pv).N) (Fu (N x Pv) + Fv (Pu x N)) / |Pu x Pv|) * |n|
// Where the frame is degenerate (no texture-coordinate change) n is unchanged.

#include "common.glsl"

#if defined FRAGMENT_SHADER

#ifndef BUMP_CHANNEL
#define BUMP_CHANNEL 0  // 0: red (luminance, intensity, RGB), 3: alpha
#endif

uniform sampler2D u_bump;

float bump_height(vec2 st) {
    return texture(u_bump, st)[BUMP_CHANNEL];
}

vec3 bump_normal(vec3 n, vec3 P, vec4 tc) {
    vec2 st = tc.xy / tc.w;
    vec3 dp1 = dFdx(P);
    vec3 dp2 = dFdy(P);
    vec2 duv1 = dFdx(st);
    vec2 duv2 = dFdy(st);
    float det = duv1.x * duv2.y - duv1.y * duv2.x;
    float len = length(n);
    if (det == 0.0 || len == 0.0) return n;
    vec3 pu = (dp1 * duv2.y - dp2 * duv1.y) / det;
    vec3 pv = (dp2 * duv1.x - dp1 * duv2.x) / det;
    vec3 geo = cross(pu, pv);
    float area = length(geo);
    if (area == 0.0) return n;

    vec2 texel = 1.0 / vec2(textureSize(u_bump, 0));
    float scale = misc.x;
    float fu = scale * (bump_height(st + vec2(texel.x, 0.0)) - bump_height(st - vec2(texel.x, 0.0)))
               / (2.0 * texel.x);
    float fv = scale * (bump_height(st + vec2(0.0, texel.y)) - bump_height(st - vec2(0.0, texel.y)))
               / (2.0 * texel.y);
    vec3 N = n / len;
    vec3 perturbation = fu * cross(N, pv) + fv * cross(pu, N);
    float orient = dot(geo, N) < 0.0 ? -1.0 : 1.0;
    return safe_normalize(N + orient * perturbation / area) * len;
}

#endif  // FRAGMENT_SHADER
