# frames: 1
"""Red Book example 3-5 (clip.c) in PyOpenGL: a wire sphere cut by two user clip planes
given as a list and as a tuple, then a solid lit sphere clipped by a plane set under a
rotation (eye space at the time of the call)."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    eqn = [0.0, 1.0, 0.0, 0.0]
    eqn2 = (1.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glTranslatef(-1.2, 0.0, -5.0)
    # clip lower half -- y < 0
    glClipPlane(GL_CLIP_PLANE0, eqn)
    glEnable(GL_CLIP_PLANE0)
    # clip left half -- x < 0
    glClipPlane(GL_CLIP_PLANE1, eqn2)
    glEnable(GL_CLIP_PLANE1)
    glRotatef(90.0, 1.0, 0.0, 0.0)
    glutWireSphere(1.0, 20, 16)
    glPopMatrix()
    glDisable(GL_CLIP_PLANE1)

    glPushMatrix()
    glTranslatef(1.2, 0.0, -5.0)
    glRotatef(30.0, 0.0, 0.0, 1.0)
    glClipPlane(GL_CLIP_PLANE0, (0.0, -1.0, 0.0, 0.3))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glutSolidSphere(1.0, 24, 16)
    glDisable(GL_LIGHTING)
    glPopMatrix()
    glDisable(GL_CLIP_PLANE0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(320, 200)
glutCreateWindow(b"clip")
glClearColor(0.0, 0.0, 0.0, 0.0)
glShadeModel(GL_FLAT)
glEnable(GL_DEPTH_TEST)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
