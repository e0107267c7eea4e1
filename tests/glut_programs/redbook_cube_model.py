# frames: 2
# keys: <NONE>m
"""Red Book examples 3-1 (cube.c) and 3-2 (model.c) in PyOpenGL: a wire cube scaled and
viewed with gluLookAt (around an unscaled white one) through glFrustum; 'm' switches to model.c's triangle moved by
glTranslatef, glScalef and glRotatef, with a stippled copy each time."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

mode = "cube"


def draw_triangle():
    glBegin(GL_LINE_LOOP)
    glVertex2f(0.0, 25.0)
    glVertex2f(25.0, -25.0)
    glVertex2f(-25.0, -25.0)
    glEnd()


def display_cube():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glutWireCube(0.5)
    glColor3f(0.5, 0.8, 1.0)
    glScalef(1.0, 2.0, 1.0)
    glutWireCube(1.0)
    glFlush()


def display_model():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 1.0)
    draw_triangle()
    glEnable(GL_LINE_STIPPLE)
    glColor3f(1.0, 1.0, 0.0)
    glLineStipple(1, 0xF0F0)
    glLoadIdentity()
    glTranslatef(-20.0, 0.0, 0.0)
    draw_triangle()
    glLineStipple(1, 0xF00F)
    glLoadIdentity()
    glScalef(1.5, 0.5, 1.0)
    draw_triangle()
    glLineStipple(1, 0x8888)
    glLoadIdentity()
    glRotatef(90.0, 0.0, 0.0, 1.0)
    draw_triangle()
    glDisable(GL_LINE_STIPPLE)
    glFlush()


def display():
    if mode == "cube":
        display_cube()
    else:
        display_model()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if mode == "cube":
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0)
    else:
        if w <= h:
            glOrtho(-50.0, 50.0, -50.0 * h / w, 50.0 * h / w, -1.0, 1.0)
        else:
            glOrtho(-50.0 * w / h, 50.0 * w / h, -50.0, 50.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global mode
    if key == b'm':
        mode = "model" if mode == "cube" else "cube"
        reshape(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(300, 300)
glutCreateWindow(b"cube")
glClearColor(0.0, 0.0, 0.0, 0.0)
glShadeModel(GL_FLAT)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
