"""Bump mapping (the chapter's Figure 7-11): normals perturbed per fragment by a height map.

glfixed extension: ``glBumpMapTextureGLFIXED(name, scale)`` names a LUMINANCE
texture as the height map and ``glEnable(GL_BUMP_MAP_GLFIXED)`` turns it on;
the lighting is evaluated per fragment (``glShadeModel(GL_PER_FRAGMENT_GLFIXED)``).
The height map here is a grid of round bumps.  Runs in a window; headless (``GLFIXED_GLUT=headless``, what ``make demo`` does)
it writes out/bump_map_000.png.
"""

import numpy as np

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403

heightName = 0


def makeBumps(size=128, cells=8):
    """Heights in [0, 255]: a dome in each of cells x cells squares."""
    u = (np.arange(size) + 0.5) / size * cells
    fx, fy = np.meshgrid(u % 1.0 - 0.5, u % 1.0 - 0.5)
    r2 = (fx * fx + fy * fy) / 0.16
    return (np.sqrt(np.clip(1.0 - r2, 0.0, 1.0)) * 255).astype(np.uint8)


def init():
    global heightName
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_PER_FRAGMENT_GLFIXED)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 1.0, 1.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.6, 0.4, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0)

    bumps = makeBumps()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    heightName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, heightName)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, bumps.shape[1], bumps.shape[0], 0,
                 GL_LUMINANCE, GL_UNSIGNED_BYTE, bumps)
    glBumpMapTextureGLFIXED(heightName, 4.0)
    glEnable(GL_BUMP_MAP_GLFIXED)

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, -1.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.2, -1.2, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.2, -1.2, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.2, 1.2, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.2, 1.2, 0.0)
    glEnd()
    glFlush()


def keyboard(key, x, y):
    if key in (b"\x1b", "\x1b"):
        raise SystemExit(0)


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(500, 500)
    glutCreateWindow(b"Bump mapping")
    init()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
