# frames: 2
# keys: <NONE>s
"""Red Book examples 9-6 (mipmap.c) and 9-3 (texsub.c) in PyOpenGL: a long receding
polygon textured with six explicitly given mipmap levels of different solid colours
(GL_NEAREST_MIPMAP_NEAREST), and a checkerboard on a square beside it; 's' replaces part
of the checkerboard with glTexSubImage2D and one mipmap level with a sub-image too."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

mipmapTex = 0
checkTex = 0


def solid(size, r, g, b):
    return bytes([r, g, b, 255]) * (size * size)


def makeCheck():
    data = bytearray()
    for i in range(32):
        for j in range(32):
            c = 255 if ((i & 0x4) == 0) ^ ((j & 0x4) == 0) else 0
            data += bytes((c, c, c, 255))
    return bytes(data)


def makeSub():
    data = bytearray()
    for i in range(16):
        for j in range(16):
            c = 255 if ((i & 0x2) == 0) ^ ((j & 0x2) == 0) else 0
            data += bytes((c, 0, 0, 255))
    return bytes(data)


def init():
    global mipmapTex, checkTex
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glTranslatef(0.0, 0.0, -3.6)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    mipmapTex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, mipmapTex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    levels = [(32, 255, 255, 0), (16, 255, 0, 255), (8, 255, 0, 0), (4, 0, 255, 0), (2, 0, 0, 255),
              (1, 255, 255, 255)]
    for level, (size, r, g, b) in enumerate(levels):
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     solid(size, r, g, b))

    checkTex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, checkTex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, makeCheck())
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, mipmapTex)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 8.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(8.0, 8.0); glVertex3f(2000.0, 1.0, -6000.0)
    glTexCoord2f(8.0, 0.0); glVertex3f(2000.0, -1.0, -6000.0)
    glEnd()
    glBindTexture(GL_TEXTURE_2D, checkTex)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, 1.2, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 2.2, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, 2.2, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, 1.2, 0.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, float(w) / float(h), 1.0, 30000.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


def keyboard(key, x, y):
    if key in (b's', b'S'):
        glBindTexture(GL_TEXTURE_2D, checkTex)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 12, 44 - 32, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, makeSub())
        glBindTexture(GL_TEXTURE_2D, mipmapTex)
        glTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, solid(4, 0, 255, 255))
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(256, 256)
glutCreateWindow(b"mipmap")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
