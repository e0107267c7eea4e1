// The accumulation buffer's passes (glfixed/backends/gpu_accum.py): one triangle that
// covers the framebuffer.  MODE 0 writes u_value * the source texel (GL_ACCUM, GL_LOAD:
// the source is a copy of the colour buffer), MODE 1 writes u_value (GL_ADD, GL_MULT),
// MODE 2 writes clamp(u_value * the source texel) (GL_RETURN: the source is the
// float32 accumulation buffer).  Blending does the adding and multiplying.

#if defined VERTEX_SHADER

void main() {
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}

#else

uniform sampler2D u_source;
uniform float u_value;
out vec4 frag_color;

void main() {
#if MODE == 1
    frag_color = vec4(u_value);
#else
    vec4 texel = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0);
#if MODE == 0
    frag_color = u_value * texel;
#else
    frag_color = clamp(u_value * texel, 0.0, 1.0);
#endif
#endif
}

#endif
