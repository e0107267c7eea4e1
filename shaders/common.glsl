// Shared declarations of the fixed-function programs: enum values, the state
// uniform block and small numeric helpers.  Every number of the state lives in
// the FixedState block; every structural fact is a #define set by the backend.

// GL enum values (GLSL reserves the GL_ prefix for macros, hence the names).
#define FMT_ALPHA 6406            // GL_ALPHA
#define FMT_RGB 6407              // GL_RGB
#define FMT_RGBA 6408             // GL_RGBA
#define FMT_LUMINANCE 6409        // GL_LUMINANCE
#define FMT_LUMINANCE_ALPHA 6410  // GL_LUMINANCE_ALPHA
#define FMT_INTENSITY 32841       // GL_INTENSITY
#define ENV_ADD 260               // GL_ADD
#define ENV_BLEND 3042            // GL_BLEND
#define ENV_REPLACE 7681          // GL_REPLACE
#define ENV_MODULATE 8448         // GL_MODULATE
#define ENV_DECAL 8449            // GL_DECAL
#define ENV_COMBINE 34160        // GL_COMBINE
#define GEN_NONE 0
#define GEN_EYE_LINEAR 9216       // GL_EYE_LINEAR
#define GEN_OBJECT_LINEAR 9217    // GL_OBJECT_LINEAR
#define GEN_SPHERE_MAP 9218       // GL_SPHERE_MAP
#define GEN_NORMAL_MAP 34065      // GL_NORMAL_MAP
#define GEN_REFLECTION_MAP 34066  // GL_REFLECTION_MAP
#define TGT_1D 1                  // a texture unit's target (0: no texture)
#define TGT_2D 2
#define TGT_3D 3
#define TGT_CUBE 4
#define CMB_REPLACE 7681          // GL_COMBINE's functions: GL_REPLACE
#define CMB_MODULATE 8448         // GL_MODULATE
#define CMB_ADD 260               // GL_ADD
#define CMB_ADD_SIGNED 34164      // GL_ADD_SIGNED
#define CMB_INTERPOLATE 34165     // GL_INTERPOLATE
#define CMB_SUBTRACT 34023        // GL_SUBTRACT
#define CMB_DOT3_RGB 34478        // GL_DOT3_RGB
#define CMB_DOT3_RGBA 34479       // GL_DOT3_RGBA
#define SRC_TEXTURE 5890          // its sources: GL_TEXTURE
#define SRC_CONSTANT 34166        // GL_CONSTANT
#define SRC_PRIMARY_COLOR 34167   // GL_PRIMARY_COLOR
#define SRC_PREVIOUS 34168        // GL_PREVIOUS
#define SRC_TEXTURE0 33984        // GL_TEXTURE0 (+ i: GL_TEXTUREi)
#define OP_SRC_COLOR 768          // its operands: GL_SRC_COLOR
#define OP_ONE_MINUS_SRC_COLOR 769
#define OP_SRC_ALPHA 770
#define OP_ONE_MINUS_SRC_ALPHA 771
#define WRAP_HW 0                 // the sampler does it
#define WRAP_MIRROR 1             // GL_MIRRORED_REPEAT folded in the shader
#define WRAP_CLAMP 2              // GL 1.x GL_CLAMP: clamp to [0,1], border sampler
#define FOG_LINEAR 9729           // GL_LINEAR
#define FOG_EXP 2048              // GL_EXP
#define FOG_EXP2 2049             // GL_EXP2
#define CMP_NEVER 512             // GL_NEVER .. GL_ALWAYS (alpha test functions)
#define CMP_LESS 513
#define CMP_EQUAL 514
#define CMP_LEQUAL 515
#define CMP_GREATER 516
#define CMP_NOTEQUAL 517
#define CMP_GEQUAL 518
#define CMP_ALWAYS 519

// Defaults so that a source compiles even if a define is missing.
#ifndef LIGHTING
#define LIGHTING 0
#endif
#ifndef NUM_LIGHTS
#define NUM_LIGHTS 0
#endif
#ifndef PER_FRAGMENT
#define PER_FRAGMENT 0
#endif
#ifndef FLAT
#define FLAT 0
#endif
#ifndef TEXTURE
#define TEXTURE 0
#endif
#ifndef BUMP
#define BUMP 0
#endif
#ifndef FOG
#define FOG 0                     // else the fog mode
#endif
#ifndef ALPHA_FUNC
#define ALPHA_FUNC 0              // else the alpha test's comparison
#endif
#ifndef CLIP_PLANES
#define CLIP_PLANES 0             // else how many user clip planes are enabled
#endif
#ifndef POLYGON_STIPPLE
#define POLYGON_STIPPLE 0
#endif
#ifndef PASSTHROUGH
#define PASSTHROUGH 0             // the pass-through vertex stage of gpu_primitives.py
#endif
#ifndef SECONDARY_COLOR
#define SECONDARY_COLOR 0         // 1: lighting off, GL_COLOR_SUM on: the vertices' secondary colours
#endif
#ifndef FOG_COORD_SOURCE
#define FOG_COORD_SOURCE 0        // 1: GL_FOG_COORD_SRC is GL_FOG_COORD: the vertices' fog coordinates
#endif
#ifndef U0_TARGET
#define U0_TARGET 0               // texture unit 0's target (see texture.glsl)
#endif

struct Material {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 base;        // emission + ambient * scene ambient (precomputed)
    vec4 shininess;   // x
};

struct Light {
    vec4 position;      // eye space; directional: normalised direction, w = 0
    vec4 spot;          // xyz: normalised spot direction, w: cos(cutoff)
    vec4 params;        // x: spot exponent, y: kc, z: kl, w: kq
    vec4 ambient;       // a_cli (used when COLOR_MATERIAL tracks the ambient)
    vec4 diffuse;       // d_cli
    vec4 specular;      // s_cli
    vec4 prod_ambient[2];   // a_cm * a_cli for the front [0] and back [1] material
    vec4 prod_diffuse[2];   // d_cm * d_cli
    vec4 prod_specular[2];  // s_cm * s_cli
};

layout(std140) uniform FixedState {
    Material materials[2];  // [0] front, [1] back
    vec4 scene_ambient;     // a_cs
    vec4 env_color[8];      // GL_TEXTURE_ENV_COLOR of each texture unit
    vec4 misc;              // x: bump scale, y: alpha test reference in 8-bit steps (0..255)
    vec4 unit_params[8];    // per texture unit x: GL_RGB_SCALE, y: GL_ALPHA_SCALE
    vec4 texgen_object[32]; // S, T, R, Q object planes of unit i at 4 i ..
    vec4 texgen_eye[32];    // S, T, R, Q eye planes of unit i at 4 i ..
    Light lights[8];        // the enabled lights, packed in index order
    vec4 fog_params;        // x: -1/(end-start), y: end/(end-start), z: density/ln 2, w: density/sqrt(ln 2)
    vec4 fog_color;         // C_f, clamped to [0, 1]
};

// x^e with GL's conventions: x^0 = 1 (even for x = 0), 0 for x <= 0 otherwise.
// GLSL leaves pow(0, 0) and pow(x < 0, y) undefined.
float safe_pow(float x, float e) {
    if (e == 0.0) return 1.0;
    if (x <= 0.0) return 0.0;
    return pow(x, e);
}

vec3 safe_normalize(vec3 v) {
    float len = length(v);
    return len > 0.0 ? v / len : v;
}
