// The pass-through vertex stage of the GPU backend's primitive pipeline
// (glfixed/backends/gpu_primitives.py).  Its vertices were lit by the fixed-function
// vertex stage above, captured by transform feedback, then clipped, culled and
// turned into the lines, points and triangles of GL's polygon modes and line
// stipple on the CPU; this stage hands them, unchanged, to the fragment stage.
// Included by fixed.glsl inside its vertex stage when PASSTHROUGH is defined.

in vec4 a_position;  // clip coordinates
#if LIT_PER_FRAGMENT
in vec4 a_eye;
in vec3 a_normal;
in float a_normal_length;
in vec4 a_color;
#if TWO_SIDE
in float a_back_facing;
flat out float v_back_facing;
#endif
#else
in vec4 a_front;
in vec4 a_front_secondary;
#if LIT_TWO_SIDE
in vec4 a_back;
in vec4 a_back_secondary;
#endif
#endif
#if HAS_TEXCOORD
in vec4 a_texcoord;
#endif
// @for_each_unit
#if U@_TARGET && @ > 0
in vec4 a_texcoord@;  // units 1..7 (their v_texcoord@ are texture.glsl's)
#endif
// @end_for_each_unit
#if FOG
in float a_fog_coord;
#endif

void main() {
    gl_Position = a_position;
    if (u_point_size > 0.0) {
        gl_Position = snap_point(gl_Position);
    }
#if LIT_PER_FRAGMENT
    v_eye = a_eye;
    v_normal = a_normal;
    v_normal_length = a_normal_length;
    v_color = a_color;
#if TWO_SIDE
    v_back_facing = a_back_facing;
#endif
#else
    v_front = a_front;
    v_front_secondary = a_front_secondary;
#if LIT_TWO_SIDE
    v_back = a_back;
    v_back_secondary = a_back_secondary;
#endif
#endif
#if HAS_TEXCOORD
    v_texcoord = a_texcoord;
#endif
// @for_each_unit
#if U@_TARGET && @ > 0
    v_texcoord@ = a_texcoord@;
#endif
// @end_for_each_unit
#if FOG
    v_fog_coord = a_fog_coord;
#endif
}
