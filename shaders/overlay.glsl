// Images drawn over a window's picture (the GLUT pop-up menus; see
// glfixed/contexts/overlay.py).  Positions are window pixels, origin top left;
// texel (0, 0) is the image's top-left pixel.  Stages are split by
// VERTEX_SHADER / FRAGMENT_SHADER.

#if defined VERTEX_SHADER
uniform vec2 u_screen;
in vec2 in_position;
in vec2 in_texcoord;
out vec2 v_texcoord;

void main() {
    v_texcoord = in_texcoord;
    gl_Position = vec4(2.0 * in_position.x / u_screen.x - 1.0, 1.0 - 2.0 * in_position.y / u_screen.y, 0.0, 1.0);
}
#endif

#if defined FRAGMENT_SHADER
uniform sampler2D u_image;
in vec2 v_texcoord;
out vec4 color;

void main() {
    color = texture(u_image, v_texcoord);
}
#endif
