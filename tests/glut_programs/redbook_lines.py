# frames: 1
"""Red Book example 2-5 (lines.c) in PyOpenGL, a colour a row: stippled lines with several patterns and
repeat factors, a wide stippled line, a line strip whose stipple runs on across its
segments, separate lines that restart it, and diagonal stippled lines at 45 degrees."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def drawOneLine(x1, y1, x2, y2):
    glBegin(GL_LINES)
    glVertex2f(x1, y1)
    glVertex2f(x2, y2)
    glEnd()


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glEnable(GL_LINE_STIPPLE)

    # 1st row: 3 lines, each with a different stipple
    glLineStipple(1, 0x0101)  # dotted
    drawOneLine(50.0, 125.0, 150.0, 125.0)
    glLineStipple(1, 0x00FF)  # dashed
    drawOneLine(150.0, 125.0, 250.0, 125.0)
    glLineStipple(1, 0x1C47)  # dash/dot/dash
    drawOneLine(250.0, 125.0, 350.0, 125.0)

    glColor3f(1.0, 0.8, 0.2)
    # 2nd row: 3 wide lines, each with a different stipple
    glLineWidth(5.0)
    glLineStipple(1, 0x0101)
    drawOneLine(50.0, 100.0, 150.0, 100.0)
    glLineStipple(1, 0x00FF)
    drawOneLine(150.0, 100.0, 250.0, 100.0)
    glLineStipple(1, 0x1C47)
    drawOneLine(250.0, 100.0, 350.0, 100.0)
    glLineWidth(1.0)

    glColor3f(0.3, 1.0, 0.5)
    # 3rd row: 6 lines, with dash/dot/dash stipple, as part of a single connected line strip
    glLineStipple(1, 0x1C47)
    glBegin(GL_LINE_STRIP)
    for i in range(7):
        glVertex2f(50.0 + (i * 50.0), 75.0)
    glEnd()

    # 4th row: 6 independent lines with the same stipple
    for i in range(6):
        drawOneLine(50.0 + (i * 50.0), 50.0, 50.0 + ((i + 1) * 50.0), 50.0)

    glColor3f(0.6, 0.6, 1.0)
    # 5th row: 1 line, with dash/dot/dash stipple and a stipple repeat factor of 5
    glLineStipple(5, 0x1C47)
    drawOneLine(50.0, 25.0, 350.0, 25.0)

    # vertical lines
    glLineStipple(2, 0x0F0F)
    drawOneLine(20.0, 20.0, 20.0, 140.0)
    glLineStipple(1, 0x3333)
    drawOneLine(380.0, 140.0, 380.0, 20.0)

    glDisable(GL_LINE_STIPPLE)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(400, 150)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"lines")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
