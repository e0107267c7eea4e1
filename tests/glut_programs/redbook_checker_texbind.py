# frames: 3
# keys: <NONE>wt
"""Red Book examples 9-1 (checker.c), 9-5 (texbind.c) and 9-4's wrap modes (wrap.c) in
PyOpenGL: a checkerboard built with numpy and loaded with glTexImage2D, drawn on a square
and on a tilted quad; a second, striped texture from glGenTextures(2) bound with
glBindTexture; 'w' switches S to GL_CLAMP and T to GL_REPEAT with coordinates up to 3,
't' swaps GL_DECAL for GL_MODULATE under a coloured quad."""

import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

checkImageWidth = 64
checkImageHeight = 64
texName = None
texScale = 1.0
env = GL_DECAL


def makeCheckImages():
    checkImage = np.zeros((checkImageHeight, checkImageWidth, 4), np.uint8)
    otherImage = np.zeros((checkImageHeight, checkImageWidth, 4), np.uint8)
    for i in range(checkImageHeight):
        for j in range(checkImageWidth):
            c = 255 if ((i & 0x8) == 0) ^ ((j & 0x8) == 0) else 0
            checkImage[i][j] = (c, c, c, 255)
            c = 255 if ((i & 0x10) == 0) ^ ((j & 0x10) == 0) else 0
            otherImage[i][j] = (c, 0, 0, 255)
    return checkImage, otherImage


def init():
    global texName
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)
    checkImage, otherImage = makeCheckImages()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    texName = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, texName[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, checkImageWidth, checkImageHeight, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, checkImage)
    glBindTexture(GL_TEXTURE_2D, texName[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, checkImageWidth, checkImageHeight, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, otherImage.tobytes())
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
    glColor3f(0.3, 0.8, 1.0)
    glBindTexture(GL_TEXTURE_2D, texName[0])
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, texScale); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(texScale, texScale); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord2f(texScale, 0.0); glVertex3f(0.0, -1.0, 0.0)
    glEnd()
    glBindTexture(GL_TEXTURE_2D, texName[1])
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, texScale); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(texScale, texScale); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(texScale, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, float(w) / float(h), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


def keyboard(key, x, y):
    global texScale, env
    if key == b'w':
        texScale = 3.0
        for name in texName:
            glBindTexture(GL_TEXTURE_2D, name)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    elif key == b't':
        env = GL_MODULATE
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"texbind")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
