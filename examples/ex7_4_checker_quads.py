"""Example 7-4: a procedural 256 x 256 checkerboard on two quads (DECAL, NEAREST, REPEAT).

One quad faces the viewer, the other is tilted 45 degrees away (the classic
Red Book ``checker.c`` layout).  Runs in a window; headless (``GLFIXED_GLUT=headless``, what ``make demo`` does)
it writes out/ex7_4_checker_quads_000.png.
"""

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403

import numpy as np

checkImageWidth = 256
checkImageHeight = 256
checkImage = np.zeros((checkImageHeight, checkImageWidth, 4), dtype=np.uint8)
texName = 0


def getBoard():
    """The book's getBoard: 16-texel squares, ((i & 16) == 0) ^ ((j & 16) == 0)."""
    for i in range(checkImageHeight):
        for j in range(checkImageWidth):
            c = (((i & 16) == 0) ^ ((j & 16) == 0)) * 255
            checkImage[i][j][0] = c
            checkImage[i][j][1] = c
            checkImage[i][j][2] = c
            checkImage[i][j][3] = 255


def init():
    global texName
    glClearColor(0.8, 0.8, 1.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)

    getBoard()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texName)

    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, checkImageWidth, checkImageHeight,
                 0, GL_RGBA, GL_UNSIGNED_BYTE, checkImage)

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-2.5, 2.5, -2.5, 2.5, 5.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glBindTexture(GL_TEXTURE_2D, texName)

    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0)

    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(1.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
    glEnd()
    glFlush()
    glDisable(GL_TEXTURE_2D)


def keyboard(key, x, y):
    if key in (b"\x1b", "\x1b"):
        raise SystemExit(0)


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(500, 500)
    glutCreateWindow(b"Example 7-4: checkerboard texture")
    init()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
