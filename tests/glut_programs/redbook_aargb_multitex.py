# frames: 3
# keys: <NONE>rm
"""Red Book examples 6-3 (aargb.c) and 9-10 (multitex.c) in PyOpenGL: two crossing
antialiased lines (GL_LINE_SMOOTH, blending, glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE),
glLineWidth(1.5)), turned by 'r'; 'm' switches to multitex.c: two textures on units 0
and 1 (glActiveTexture, glMultiTexCoord2f), the second under a rotated texture matrix,
combined by GL_MODULATE."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rotAngle = 0.0
multitex = False
texNames = None


def init():
    values = glGetFloatv(GL_LINE_WIDTH_GRANULARITY)
    print("GL_LINE_WIDTH_GRANULARITY value is %3.1f" % values)
    values = glGetFloatv(GL_LINE_WIDTH_RANGE)
    print("GL_LINE_WIDTH_RANGE values are %3.1f %3.1f" % (values[0], values[1]))
    glEnable(GL_LINE_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE)
    glLineWidth(1.5)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def initMultitex():
    global texNames
    texels0 = bytearray()
    texels1 = bytearray()
    for i in range(32):
        for j in range(32):
            texels0 += bytes((i * 8, j * 8, (i * j) & 0xFF, 255))
            texels1 += bytes((255 if (i // 4) % 2 else 64, 255, 255 if (j // 4) % 2 else 64, 255))
    glDisable(GL_LINE_SMOOTH)
    glDisable(GL_BLEND)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    texNames = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, texNames[0])
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(texels0))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glBindTexture(GL_TEXTURE_2D, texNames[1])
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(texels1))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    # Use the two texture objects to define two texture units for use in multitexturing
    glActiveTexture(GL_TEXTURE0)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, texNames[0])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.5, 0.5, 0.0)
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glTranslatef(-0.5, -0.5, 0.0)
    glMatrixMode(GL_MODELVIEW)
    glActiveTexture(GL_TEXTURE1)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, texNames[1])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    if multitex:
        glBegin(GL_TRIANGLES)
        glMultiTexCoord2f(GL_TEXTURE0, 0.0, 0.0)
        glMultiTexCoord2f(GL_TEXTURE1, 1.0, 0.0)
        glVertex2f(0.0, 0.0)
        glMultiTexCoord2f(GL_TEXTURE0, 0.5, 1.0)
        glMultiTexCoord2f(GL_TEXTURE1, 0.5, 0.0)
        glVertex2f(50.0, 100.0)
        glMultiTexCoord2f(GL_TEXTURE0, 1.0, 0.0)
        glMultiTexCoord2f(GL_TEXTURE1, 1.0, 1.0)
        glVertex2f(100.0, 0.0)
        glEnd()
    else:
        glColor3f(0.0, 1.0, 0.0)
        glPushMatrix()
        glRotatef(-rotAngle, 0.0, 0.0, 0.1)
        glBegin(GL_LINES)
        glVertex2f(-0.5, 0.5)
        glVertex2f(0.5, -0.5)
        glEnd()
        glPopMatrix()
        glColor3f(0.0, 0.0, 1.0)
        glPushMatrix()
        glRotatef(rotAngle, 0.0, 0.0, 0.1)
        glBegin(GL_LINES)
        glVertex2f(0.5, 0.5)
        glVertex2f(-0.5, -0.5)
        glEnd()
        glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if multitex:
        gluOrtho2D(0.0, 100.0, 0.0, 100.0 * h / w if w <= h else 100.0)
        if w > h:
            glLoadIdentity()
            gluOrtho2D(0.0, 100.0 * w / h, 0.0, 100.0)
    elif w <= h:
        gluOrtho2D(-1.0, 1.0, -1.0 * h / w, 1.0 * h / w)
    else:
        gluOrtho2D(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global rotAngle, multitex
    if key in (b'r', b'R'):
        rotAngle += 20.0
        if rotAngle >= 360.0:
            rotAngle = 0.0
    elif key == b'm':
        multitex = True
        initMultitex()
        reshape(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(200, 200)
glutCreateWindow(b"aargb")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
