# frames: 4
# keys: <NONE><NONE><NONE>
"""Red Book example 1-3 (double.c) and 1-2 (hello.c), ported to PyOpenGL: a white
rectangle spun by the idle callback in a double-buffered window with glOrtho set up in
the reshape callback, over the hello square drawn with glBegin(GL_POLYGON)."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

spin = 0.0


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    # hello.c's square, in the same 0..1 coordinates scaled to the window
    glPushMatrix()
    glTranslatef(-50.0, -50.0, 0.0)
    glScalef(100.0, 100.0, 1.0)
    glColor3f(0.2, 0.4, 0.9)
    glBegin(GL_POLYGON)
    glVertex3f(0.25, 0.25, 0.0)
    glVertex3f(0.75, 0.25, 0.0)
    glVertex3f(0.75, 0.75, 0.0)
    glVertex3f(0.25, 0.75, 0.0)
    glEnd()
    glPopMatrix()
    glPushMatrix()
    glRotatef(spin, 0.0, 0.0, 1.0)
    glColor3f(1.0, 1.0, 1.0)
    glRectf(-25.0, -25.0, 25.0, 25.0)
    glPopMatrix()
    glutSwapBuffers()


def spinDisplay():
    global spin
    spin = spin + 2.0
    if spin > 360.0:
        spin = spin - 360.0
    glutPostRedisplay()


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-50.0, 50.0, -50.0, 50.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        glutIdleFunc(spinDisplay)
    elif button == GLUT_MIDDLE_BUTTON and state == GLUT_DOWN:
        glutIdleFunc(None)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
    glutInitWindowSize(250, 250)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"double")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMouseFunc(mouse)
    glutIdleFunc(spinDisplay)
    glutMainLoop()


main()
