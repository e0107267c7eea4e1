# frames: 4
# keys: <NONE>fff
"""Red Book examples 6-7 (fog.c) and 6-9 (fogcoord.c) in PyOpenGL: five lit red spheres
at increasing depth in GL_EXP fog, 'f' cycling to GL_EXP2 and GL_LINEAR, then to
fogcoord's triangles fogged by explicit glFogCoordf values
(GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE)."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

fogMode = GL_EXP
fogcoord = False
f1, f2, f3 = 1.0, 5.0, 10.0


def init():
    position = [0.5, 0.5, 3.0, 0.0]
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    mat = [0.1745, 0.01175, 0.01175]
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat)
    mat[0] = 0.61424
    mat[1] = 0.04136
    mat[2] = 0.04136
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat)
    mat[0] = 0.727811
    mat[1] = 0.626959
    mat[2] = 0.626959
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat)
    glMaterialf(GL_FRONT, GL_SHININESS, 0.6 * 128.0)

    glEnable(GL_FOG)
    fogColor = [0.5, 0.5, 0.5, 1.0]
    glFogi(GL_FOG_MODE, fogMode)
    glFogfv(GL_FOG_COLOR, fogColor)
    glFogf(GL_FOG_DENSITY, 0.35)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glClearColor(0.5, 0.5, 0.5, 1.0)


def renderSphere(x, y, z):
    glPushMatrix()
    glTranslatef(x, y, z)
    glutSolidSphere(0.4, 16, 16)
    glPopMatrix()


def display_fogcoord():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 0.75, 0.0)
    glBegin(GL_TRIANGLES)
    glFogCoordf(f1)
    glVertex3f(2.0, -2.0, 0.0)
    glFogCoordf(f2)
    glVertex3f(-2.0, 0.0, -5.0)
    glFogCoordf(f3)
    glVertex3f(0.0, 2.0, -10.0)
    glEnd()


def display():
    if fogcoord:
        display_fogcoord()
    else:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        renderSphere(-2., -0.5, -1.0)
        renderSphere(-1., -0.5, -2.0)
        renderSphere(0., -0.5, -3.0)
        renderSphere(1., -0.5, -4.0)
        renderSphere(2., -0.5, -5.0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global fogMode, fogcoord
    if key in (b'f', b'F'):
        if fogMode == GL_EXP:
            fogMode = GL_EXP2
        elif fogMode == GL_EXP2:
            fogMode = GL_LINEAR
        else:
            fogcoord = True
            glDisable(GL_LIGHTING)
            glFogi(GL_FOG_MODE, GL_EXP)
            glFogf(GL_FOG_DENSITY, 0.25)
            glFogfv(GL_FOG_COLOR, (0.0, 0.25, 0.25, 1.0))
            glClearColor(0.0, 0.25, 0.25, 1.0)
            glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            gluPerspective(45.0, 1.0, 0.25, 25.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glTranslatef(0.0, 0.0, -5.0)
        glFogi(GL_FOG_MODE, fogMode)
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutCreateWindow(b"fog")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
