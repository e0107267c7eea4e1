"""Bump mapping (the chapter's Figure 7-11), two ways side by side.

Left, the classic fixed-function way (GL 1.3): a normal map dotted with the light
direction by the texture combiner.  Unit 0 holds the normal map (normals encoded as
(n + 1) / 2), the light direction comes in as the primary colour (encoded the same
way) and ``GL_COMBINE_RGB = GL_DOT3_RGB`` forms 4 ((n - 1/2).(l - 1/2)) = n.l; unit 1
multiplies by the surface colour (its base texture, ``GL_MODULATE``).  Lighting is off:
the combiner is the lighting.

Right, glfixed's extension: ``glBumpMapTextureGLFIXED(name, scale)`` names a
LUMINANCE texture as the height map and ``glEnable(GL_BUMP_MAP_GLFIXED)`` turns it on;
the lighting equation runs per fragment (``glShadeModel(GL_PER_FRAGMENT_GLFIXED)``) on
Blinn's perturbed normals.

Both use the same grid of round bumps (the normal map is made from the height map by
central differences) and the same directional light, with no ambient or specular
term, so both show diffuse n.l x colour: what differs is where the normal comes from.
Runs in a window; headless (``GLFIXED_GLUT=headless``, what ``make demo`` does) it writes
out/bump_map_000.png.
"""

import numpy as np

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403

WIDTH, HEIGHT = 800, 400
LIGHT = np.array([-1.0, 1.0, 1.0]) / np.sqrt(3.0)  # the directional light, toward it
COLOR = (0.8, 0.6, 0.4, 1.0)
BUMP_SCALE = 4.0
heightName = normalName = colorName = 0


def makeBumps(size=128, cells=8):
    """Heights in [0, 255]: a dome in each of cells x cells squares."""
    u = (np.arange(size) + 0.5) / size * cells
    fx, fy = np.meshgrid(u % 1.0 - 0.5, u % 1.0 - 0.5)
    r2 = (fx * fx + fy * fy) / 0.16
    return (np.sqrt(np.clip(1.0 - r2, 0.0, 1.0)) * 255).astype(np.uint8)


def makeNormalMap(heights, scale=BUMP_SCALE, side=2.4):
    """The normals (-dh/dx, -dh/dy, 1) of the surface h = scale x height / 255 over a quad
    ``side`` wide (central differences, as the bump map extension takes them), normalised and
    encoded as (n + 1) / 2."""
    h = heights.astype(np.float64) / 255.0 * scale
    texel = side / heights.shape[0]
    dx = (np.roll(h, -1, axis=1) - np.roll(h, 1, axis=1)) / (2.0 * texel)
    dy = (np.roll(h, -1, axis=0) - np.roll(h, 1, axis=0)) / (2.0 * texel)
    n = np.stack([-dx, -dy, np.ones_like(h)], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return np.rint((n + 1.0) / 2.0 * 255.0).astype(np.uint8)


def texture(image, fmt):
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, fmt, image.shape[1], image.shape[0], 0, fmt, GL_UNSIGNED_BYTE, image)
    return name


def init():
    global heightName, normalName, colorName
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    bumps = makeBumps()
    heightName = texture(bumps, GL_LUMINANCE)
    normalName = texture(makeNormalMap(bumps), GL_RGB)
    colorName = texture(np.array([[np.rint(np.array(COLOR[:3]) * 255)]], np.uint8), GL_RGB)  # the base colour
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, COLOR)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def surface():
    """The bumped quad in the z = 0 plane, texture (s, t) along (x, y): its tangent space is
    the object space, so the light direction needs no transform."""
    glBegin(GL_TRIANGLES)
    glNormal3f(0.0, 0.0, 1.0)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)):
        glMultiTexCoord2f(GL_TEXTURE0, s, t)
        glMultiTexCoord2f(GL_TEXTURE1, s, t)
        glVertex3f(2.4 * s - 1.2, 2.4 * t - 1.2, 0.0)
    glEnd()


def dot3():
    """The combiner: unit 0 n.l (DOT3_RGB of the normal map and the primary colour), unit 1
    that times the surface colour (a one-texel base texture, MODULATE)."""
    glShadeModel(GL_SMOOTH)
    glDisable(GL_LIGHTING)
    glActiveTexture(GL_TEXTURE0)
    glBindTexture(GL_TEXTURE_2D, normalName)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR)
    glActiveTexture(GL_TEXTURE1)
    glBindTexture(GL_TEXTURE_2D, colorName)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor3f(*((LIGHT + 1.0) / 2.0))  # the light direction, encoded
    surface()
    glDisable(GL_TEXTURE_2D)
    glActiveTexture(GL_TEXTURE0)
    glDisable(GL_TEXTURE_2D)


def per_fragment():
    """glfixed's bump map extension: the lighting equation per fragment on perturbed normals."""
    glShadeModel(GL_PER_FRAGMENT_GLFIXED)
    glLightfv(GL_LIGHT0, GL_POSITION, (*LIGHT, 0.0))  # under the view: in the quad's frame, as on the left
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glBumpMapTextureGLFIXED(heightName, BUMP_SCALE)
    glEnable(GL_BUMP_MAP_GLFIXED)
    surface()
    glDisable(GL_BUMP_MAP_GLFIXED)
    glDisable(GL_LIGHTING)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for k, draw in enumerate((dot3, per_fragment)):
        glViewport(k * WIDTH // 2, 0, WIDTH // 2, HEIGHT)
        glLoadIdentity()
        gluLookAt(0.0, -1.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        draw()
    glFlush()


def keyboard(key, x, y):
    if key in (b"\x1b", "\x1b"):
        raise SystemExit(0)


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(WIDTH, HEIGHT)
    glutCreateWindow(b"Bump mapping: DOT3 combiner (left), per fragment (right)")
    init()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
