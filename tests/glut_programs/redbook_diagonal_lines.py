# frames: 1
"""Diagonal stippled and wide lines, as line demos draw a fan of them: stippled lines at
45 degrees in all four directions, a stippled strip turning corners, a wide diagonal line
and smooth-shaded diagonals, in a glOrtho window."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x00FF)
    glColor3f(1.0, 1.0, 0.0)
    glBegin(GL_LINES)
    glVertex2f(10.5, 10.5)
    glVertex2f(110.5, 110.5)
    glVertex2f(240.0, 10.0)
    glVertex2f(140.0, 110.0)
    glEnd()
    glLineStipple(2, 0x1C47)
    glColor3f(0.0, 1.0, 1.0)
    glBegin(GL_LINES)
    glVertex2f(110.0, 240.0)
    glVertex2f(10.0, 140.0)
    glVertex2f(140.0, 240.0)
    glVertex2f(240.0, 140.0)
    glEnd()
    glLineStipple(1, 0x3F07)
    glColor3f(1.0, 0.5, 0.5)
    glBegin(GL_LINE_LOOP)
    glVertex2f(128.0, 60.0)
    glVertex2f(196.0, 128.0)
    glVertex2f(128.0, 196.0)
    glVertex2f(60.0, 128.0)
    glEnd()
    glDisable(GL_LINE_STIPPLE)
    glLineWidth(3.0)
    glShadeModel(GL_SMOOTH)
    glBegin(GL_LINES)
    glColor3f(1.0, 0.0, 0.0)
    glVertex2f(20.0, 60.0)
    glColor3f(0.0, 0.0, 1.0)
    glVertex2f(60.0, 20.0)
    glEnd()
    glLineWidth(1.0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 256)
glutCreateWindow(b"diagonal lines")
glClearColor(0.0, 0.0, 0.0, 0.0)
glShadeModel(GL_FLAT)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
