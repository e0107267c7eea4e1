# frames: 3
# keys: <NONE>t<NONE>
"""Red Book examples 6-1 (alpha.c) and 6-2 (alpha3D.c) in PyOpenGL: two overlapping
blended triangles whose drawing order 't' swaps, then a lit opaque sphere and a
translucent cube drawn with glDepthMask(GL_FALSE) and glBlendFunc(GL_SRC_ALPHA, GL_ONE),
the cube moved by the idle callback."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

leftFirst = True
solidZ = -1.0
transparentZ = 1.0


def drawLeftTriangle():
    glBegin(GL_TRIANGLES)
    glColor4f(1.0, 1.0, 0.0, 0.75)
    glVertex3f(0.1, 0.9, 0.0)
    glVertex3f(0.1, 0.1, 0.0)
    glVertex3f(0.7, 0.5, 0.0)
    glEnd()


def drawRightTriangle():
    glBegin(GL_TRIANGLES)
    glColor4f(0.0, 1.0, 1.0, 0.75)
    glVertex3f(0.9, 0.9, 0.0)
    glVertex3f(0.3, 0.5, 0.0)
    glVertex3f(0.9, 0.1, 0.0)
    glEnd()


def alpha3d():
    mat_solid = [0.75, 0.75, 0.0, 1.0]
    mat_zero = [0.0, 0.0, 0.0, 1.0]
    mat_transparent = [0.0, 0.8, 0.8, 0.6]
    mat_emission = [0.0, 0.3, 0.3, 0.6]
    glEnable(GL_LIGHTING)
    glEnable(GL_DEPTH_TEST)
    glPushMatrix()
    glTranslatef(-0.15, -0.15, solidZ)
    glMaterialfv(GL_FRONT, GL_EMISSION, mat_zero)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_solid)
    glutSolidSphere(0.4, 16, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.15, 0.15, transparentZ)
    glRotatef(15.0, 1.0, 1.0, 0.0)
    glRotatef(30.0, 0.0, 1.0, 0.0)
    glMaterialfv(GL_FRONT, GL_EMISSION, mat_emission)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_transparent)
    glEnable(GL_BLEND)
    glDepthMask(GL_FALSE)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glutSolidCube(0.6)
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 1.0, 0.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glViewport(0, 0, 150, 150)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    if leftFirst:
        drawLeftTriangle()
        drawRightTriangle()
    else:
        drawRightTriangle()
        drawLeftTriangle()
    glDisable(GL_BLEND)

    glViewport(150, 0, 150, 150)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    alpha3d()
    glutSwapBuffers()


def animate():
    global solidZ, transparentZ
    if solidZ < 0.9:
        solidZ += 0.3
        transparentZ -= 0.3
        glutPostRedisplay()


def keyboard(key, x, y):
    global leftFirst
    if key in (b't', b'T'):
        leftFirst = not leftFirst
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 150)
glutCreateWindow(b"alpha")
glClearColor(0.0, 0.0, 0.0, 0.0)
glShadeModel(GL_FLAT)
glLightfv(GL_LIGHT0, GL_POSITION, [0.5, 0.5, 1.0, 0.0])
glEnable(GL_LIGHT0)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutIdleFunc(animate)
glutMainLoop()
