// The fixed-function program: one source for every variant, specialised by
// #defines (see glfixed/backends/gpu.py, program_defines).  Stages are split by
// VERTEX_SHADER / FRAGMENT_SHADER.
//
// Shading:
//   LIGHTING && !PER_FRAGMENT  the equation per vertex, colours clamped there and
//                              interpolated (FLAT: `flat` varyings, core GL's
//                              last-vertex provoking convention = GL 1.x's)
//   LIGHTING && PER_FRAGMENT   eye position, normal and vertex colour interpolated,
//                              the equation per fragment (Phong shading)
//   !LIGHTING                  the vertex colour (clamped), smooth or flat
//
// Texturing (TEXTURE: some unit textures; texture.glsl): the units apply in order
// to the primary colour.  The colour sum then adds the secondary colour: the lit
// specular one (SEPARATE_SPECULAR), or with lighting off and GL_COLOR_SUM on the
// vertices' own (SECONDARY_COLOR).
//
// Fog (FOG = the fog mode): the vertex stage writes the fog coordinate |z_eye| (Mesa's
// default eye-plane-absolute distance), or the vertex's fog coordinate as given under
// GL_FOG_COORD_SRC = GL_FOG_COORD (FOG_COORD_SOURCE); it is interpolated, and the
// fragment stage evaluates the factor per fragment (as Mesa does) after the colour sum,
// on rgb only.  The alpha test (ALPHA_FUNC = the comparison) then discards in 8-bit steps.
//
// Pixel rectangles and bitmaps (PIXEL_RECT = PIXELS_COLOR, PIXELS_BITMAP or PIXELS_DEPTH,
// with LIGHTING off): a window-space quad whose vertex stage passes the raster position's
// colour, texture coordinates and fog coordinate (the raster distance) through, and whose
// fragment stage takes the fragment's colour (PIXELS_COLOR), coverage (PIXELS_BITMAP) or
// depth (PIXELS_DEPTH) from the image in u_pixels; texturing, fog and the alpha test then
// run as for any fragment (glfixed/backends/gpu_pixels.py).
//
// Per-fragment normals: the vertex stage applies GL's rule (inverse-transpose,
// RESCALE folded into the matrix, NORMALIZE if enabled, else as is); the
// fragment stage interpolates the direction and the length separately and uses
// normalize(direction) * length.  So unit normals stay unit across a triangle
// (what Phong shading needs) and a constant normal of any length gives exactly
// the per-vertex result (GL does not normalise unless asked).

#include "common.glsl"
#include "lighting.glsl"
#include "texture.glsl"
#if BUMP
#include "bump.glsl"
#endif

#ifndef NORMALIZE
#define NORMALIZE 0
#endif

#define LIT_PER_FRAGMENT (LIGHTING && PER_FRAGMENT)
#define LIT_TWO_SIDE (LIGHTING && TWO_SIDE)
// unit 0's texture coordinates (v_texcoord): for its texture, or the bump map's
#define HAS_TEXCOORD (U0_TARGET || BUMP)
// only a lit, separate-specular colour has a secondary colour to interpolate; without
// one it is 0 and takes no varying (each varying costs llvmpipe setup per triangle)
#ifndef STAGE_SECONDARY
#define STAGE_SECONDARY 0         // the primitive stage captures and passes it always
#endif
#define HAS_SECONDARY ((LIGHTING && SEPARATE_SPECULAR) || SECONDARY_COLOR || STAGE_SECONDARY)

#define PIXELS_COLOR 1
#define PIXELS_BITMAP 2
#define PIXELS_DEPTH 3
#ifndef PIXEL_RECT
#define PIXEL_RECT 0
#endif
#ifndef DRAW_POINTS
#define DRAW_POINTS 0             // 1: the variant that draws GL_POINTS (snapped to GL's centres)
#endif

#if FLAT && !LIT_PER_FRAGMENT
#define SHADE flat
#else
#define SHADE smooth
#endif

#if defined VERTEX_SHADER

in vec4 in_position;
in vec3 in_normal;
in vec4 in_color;
in vec4 in_texcoord;
#if SECONDARY_COLOR
in vec4 in_secondary_color;
#endif
#if FOG_COORD_SOURCE
in float in_fog_coord;
#endif

uniform mat4 u_mvp;
uniform mat4 u_modelview;
uniform mat3 u_normal_matrix;   // inverse-transpose of the modelview 3x3 (x rescale)
uniform mat4 u_texture_matrix;
uniform float u_point_size;  // > 0 only in GL_POINTS draws (DRAW_POINTS): the rasterized (whole) size
uniform vec4 u_viewport;     // GL's (x, y, width, height)

// GL 2.1 section 3.4: a non-antialiased point of odd width is centred on
// (floor(xw) + 1/2, floor(yw) + 1/2), of even width on (floor(xw + 1/2), floor(yw + 1/2)).
// Core-profile points centre on the vertex itself, so move the vertex there.
vec4 snap_point(vec4 clip) {
    // the viewport transform in the order Mesa's draw module does it, so that
    // points exactly on a tie round the same way
    vec2 scale = u_viewport.zw * 0.5;
    vec2 translate = u_viewport.xy + scale;
    vec2 win = clip.xy * (1.0 / clip.w) * scale + translate;
    // xw, yw carry GL_SUBPIXEL_BITS (8, as llvmpipe and the CPU reference) of fraction:
    // a point within 1/512 pixel of a pixel edge is on the snapped side of it
    win = roundEven(win * 256.0) / 256.0;
    vec2 centre = mod(u_point_size, 2.0) == 1.0 ? floor(win) + 0.5 : floor(win + 0.5);
    return vec4((centre - translate) / scale * clip.w, clip.zw);
}

#if LIT_PER_FRAGMENT
out vec4 v_eye;
out vec3 v_normal;
out float v_normal_length;
out vec4 v_color;
#if LIGHT_DOTS
out vec4 v_ndotl[LIGHT_DOT_VECS];
out vec4 v_ndoth[LIGHT_DOT_VECS];

// the directional lights' n.VP and n.h with the vertex's (unnormalised) normal
void light_dots(vec3 n) {
    for (int i = 0; i < LIGHT_DOT_VECS; ++i) {
        v_ndotl[i] = vec4(0.0);
        v_ndoth[i] = vec4(0.0);
    }
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        if (lights[i].position.w == 0.0) {
            v_ndotl[i / 4][i % 4] = dot(n, lights[i].position.xyz);
            v_ndoth[i / 4][i % 4] = dot(n, directional_half_vector(i));
        }
    }
}
#endif
#else
SHADE out vec4 v_front;
#if HAS_SECONDARY
SHADE out vec4 v_front_secondary;
#else
vec4 v_front_secondary;
#endif
#if LIT_TWO_SIDE
SHADE out vec4 v_back;
#if HAS_SECONDARY
SHADE out vec4 v_back_secondary;
#else
vec4 v_back_secondary;
#endif
#endif
#endif
#if HAS_TEXCOORD
out vec4 v_texcoord;
#endif
#if FOG
out float v_fog_coord;
#endif
#if CLIP_PLANES
// user clip planes in eye space (GL 2.1 section 2.12): kept where dot(plane, eye) >= 0
uniform vec4 u_clip_planes[CLIP_PLANES];
out float gl_ClipDistance[CLIP_PLANES];
#endif

#if PIXEL_RECT
in vec4 in_pixel;  // (s, t) in the image, the fog coordinate
out vec2 v_pixel;

void main() {
    gl_Position = in_position;  // already in clip coordinates (w = 1)
    v_front = in_color;
    v_front_secondary = vec4(0.0);
#if HAS_TEXCOORD
    v_texcoord = in_texcoord;
#endif
#if TEXTURE
    unit_texcoords(in_position, vec4(0.0), vec3(0.0), true);
#endif
#if FOG
    v_fog_coord = in_pixel.z;
#endif
    v_pixel = in_pixel.xy;
}
#elif PASSTHROUGH
#include "passthrough.glsl"
#else
void main() {
    vec4 eye = u_modelview * in_position;
    vec3 n = u_normal_matrix * in_normal;
#if NORMALIZE
    n = safe_normalize(n);
#endif
    gl_Position = u_mvp * in_position;
#if DRAW_POINTS
    gl_Position = snap_point(gl_Position);
#endif

#if LIT_PER_FRAGMENT
    v_eye = eye;
    v_normal = n;
    v_normal_length = length(n);
    v_color = in_color;
#if LIGHT_DOTS
    light_dots(n);
#endif
#elif LIGHTING
    vec3 P = eye.xyz / eye.w;
    light_model(0, n, P, in_color, v_front, v_front_secondary);
#if LIT_TWO_SIDE
    light_model(1, -n, P, in_color, v_back, v_back_secondary);
#endif
#else
    v_front = clamp(in_color, 0.0, 1.0);
#if SECONDARY_COLOR
    v_front_secondary = vec4(clamp(in_secondary_color.rgb, 0.0, 1.0), 0.0);
#else
    v_front_secondary = vec4(0.0);
#endif
#endif

#if HAS_TEXCOORD
    v_texcoord = texture_coords(in_texcoord, in_position, eye, n, u_texture_matrix,
                                U0_GEN_S, U0_GEN_T, U0_GEN_R, U0_GEN_Q, 0);
#endif
#if TEXTURE
    unit_texcoords(in_position, eye, n, false);
#endif
#if FOG && FOG_COORD_SOURCE
    // the fog coordinate as given (GL 2.1 section 3.10)
    v_fog_coord = in_fog_coord;
#elif FOG
    // the fog coordinate: eye-plane distance |z_e|, Mesa's default (no w divide)
    v_fog_coord = abs(eye.z);
#endif
#if CLIP_PLANES
    for (int i = 0; i < CLIP_PLANES; ++i) {
        gl_ClipDistance[i] = dot(u_clip_planes[i], eye);
    }
#endif
}
#endif  // PIXEL_RECT, PASSTHROUGH

#endif  // VERTEX_SHADER

#if defined FRAGMENT_SHADER

#if LIT_PER_FRAGMENT
in vec4 v_eye;
in vec3 v_normal;
in float v_normal_length;
in vec4 v_color;
#else
SHADE in vec4 v_front;
#if HAS_SECONDARY
SHADE in vec4 v_front_secondary;
#else
const vec4 v_front_secondary = vec4(0.0);
#endif
#if LIT_TWO_SIDE
SHADE in vec4 v_back;
#if HAS_SECONDARY
SHADE in vec4 v_back_secondary;
#else
const vec4 v_back_secondary = vec4(0.0);
#endif
#endif
#endif
#if HAS_TEXCOORD
in vec4 v_texcoord;
#endif
#if FOG
in float v_fog_coord;
#endif
#if PIXEL_RECT
in vec2 v_pixel;
uniform sampler2D u_pixels;
#endif
#if AA_LINE || AA_POINT
// Mesa's coverage attribute of antialiased lines and points (glfixed/backends/antialias.py)
in vec4 v_aa;

float aa_coverage() {
#if AA_LINE
    // (x, h, z, half length): across and along the line, each ramping to 0 at the quad's edge
    vec2 ramp = clamp(v_aa.yw - abs(v_aa.xz), 0.0, 1.0);
    float len = v_aa.w * 2.0 - 1.0;
    return ramp.x * ramp.y * min(1.0, len / v_aa.w);
#else
    // (u, v, k, 1): outside the unit disc discarded; (1 - d) / (1 - k) where d <= k, else 1
    float d = v_aa.x * v_aa.x + v_aa.y * v_aa.y;
    if (d > 1.0) {
        discard;
    }
    return v_aa.z >= d ? (1.0 - d) * (1.0 / (1.0 - v_aa.z)) : 1.0;
#endif
}
#endif

#if DRAW_BOTH_BUFFERS
// glDrawBuffer(GL_FRONT_AND_BACK): the framebuffer object's front and back colour
// attachments both get the fragment's colour (see glfixed/backends/gpu_framebuffer.py)
layout(location = 0) out vec4 f_color;
layout(location = 1) out vec4 f_color_second;
#else
out vec4 f_color;
#endif

#if POLYGON_STIPPLE
// GL 2.1 section 3.5.6: filled polygons keep the fragments whose window (x mod 32,
// y mod 32) bit is set; row 0 is the bottom one, bit x of a row is pixel x
uniform uint u_polygon_stipple[32];
uniform bool u_stipple_on;  // false for points and lines
#endif

#if PASSTHROUGH && LIT_PER_FRAGMENT && TWO_SIDE
// the primitive pipeline says which polygon a line or point came from
flat in float v_back_facing;
#define FRONT_FACING (v_back_facing < 0.5)
#else
#define FRONT_FACING gl_FrontFacing
#endif

#if FOG
// GL 2.1 section 3.10: the fog factor of the interpolated coordinate, per fragment
// (as Mesa does), in the forms of Mesa's precomputed parameters
float fog_factor(float c) {
#if FOG == FOG_LINEAR
    float f = c * fog_params.x + fog_params.y;
#elif FOG == FOG_EXP
    float f = exp2(-(c * fog_params.z));
#else
    float d = c * fog_params.w;
    float f = exp2(-(d * d));
#endif
    return clamp(f, 0.0, 1.0);
}
#endif

#if ALPHA_FUNC
// GL 2.1 section 4.1.4: alpha and reference compared as 8-bit fixed-point values;
// halves round to even, as llvmpipe converts (GL leaves the direction of ties open)
bool alpha_passes(float alpha) {
    float a = roundEven(clamp(alpha, 0.0, 1.0) * 255.0);
    float r = misc.y;
#if ALPHA_FUNC == CMP_NEVER
    return false;
#elif ALPHA_FUNC == CMP_LESS
    return a < r;
#elif ALPHA_FUNC == CMP_EQUAL
    return a == r;
#elif ALPHA_FUNC == CMP_LEQUAL
    return a <= r;
#elif ALPHA_FUNC == CMP_GREATER
    return a > r;
#elif ALPHA_FUNC == CMP_NOTEQUAL
    return a != r;
#elif ALPHA_FUNC == CMP_GEQUAL
    return a >= r;
#else
    return true;
#endif
}
#endif

void main() {
#if POLYGON_STIPPLE
    if (u_stipple_on) {
        ivec2 p = ivec2(gl_FragCoord.xy) & 31;
        if (((u_polygon_stipple[p.y] >> uint(p.x)) & 1u) == 0u) {
            discard;
        }
    }
#endif
    vec4 primary;
    vec4 secondary;
#if LIT_PER_FRAGMENT
    vec3 P = v_eye.xyz / v_eye.w;
    vec3 n = safe_normalize(v_normal) * v_normal_length;
#if LIGHT_DOTS
    float normal_length = length(v_normal);
    g_dot_scale = normal_length > 0.0 ? v_normal_length / normal_length : 0.0;
#endif
#if BUMP
    n = bump_normal(n, P, v_texcoord);
#endif
#if TWO_SIDE
    if (FRONT_FACING) {
        light_model(0, n, P, v_color, primary, secondary);
    } else {
#if LIGHT_DOTS
        g_dot_scale = -g_dot_scale;
#endif
        light_model(1, -n, P, v_color, primary, secondary);
    }
#else
    light_model(0, n, P, v_color, primary, secondary);
#endif
#elif LIT_TWO_SIDE
    primary = gl_FrontFacing ? v_front : v_back;
    secondary = gl_FrontFacing ? v_front_secondary : v_back_secondary;
#else
    primary = v_front;
    secondary = v_front_secondary;
#endif
#if PIXEL_RECT == PIXELS_COLOR
    primary = texture(u_pixels, v_pixel);
#elif PIXEL_RECT == PIXELS_BITMAP
    if (texture(u_pixels, v_pixel).r < 0.5) {
        discard;
    }
#elif PIXEL_RECT == PIXELS_DEPTH
    gl_FragDepth = texture(u_pixels, v_pixel).r;
#endif

    vec4 color = primary;
#if TEXTURE && HAS_TEXCOORD
    color = texture_units(primary, v_texcoord);
#elif TEXTURE
    color = texture_units(primary, vec4(0.0));
#endif
    // colour sum: the separate specular colour is added after texturing
    vec3 rgb = min(color.rgb + secondary.rgb, 1.0);
#if FOG
    // then fog, rgb only: C = f C_r + (1 - f) C_f
    rgb = mix(fog_color.rgb, rgb, fog_factor(v_fog_coord));
#endif
#if AA_LINE || AA_POINT
    color.a *= aa_coverage();
#endif
#if ALPHA_FUNC
    if (!alpha_passes(color.a)) {
        discard;
    }
#endif
    f_color = vec4(rgb, color.a);
#if DRAW_BOTH_BUFFERS
    f_color_second = f_color;
#endif
}

#endif  // FRAGMENT_SHADER
