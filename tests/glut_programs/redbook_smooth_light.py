# frames: 2
# keys: <NONE>l
"""Red Book examples 4-1 (smooth.c) and 5-1 (light.c) in PyOpenGL: a Gouraud-shaded
triangle in gluOrtho2D, then ('l') a lit solid sphere with a specular highlight, the
light and material given as Python lists and GLfloat arrays."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

lit = False


def init():
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    mat_shininess = [50.0]
    light_position = (GLfloat * 4)(1.0, 1.0, 1.0, 0.0)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)


def triangle():
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.0, 0.0)
    glVertex2f(5.0, 5.0)
    glColor3f(0.0, 1.0, 0.0)
    glVertex2f(25.0, 5.0)
    glColor3f(0.0, 0.0, 1.0)
    glVertex2f(5.0, 25.0)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if lit:
        glutSolidSphere(1.0, 20, 16)
    else:
        triangle()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if lit:
        if w <= h:
            glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
        else:
            glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    elif w <= h:
        gluOrtho2D(0.0, 30.0, 0.0, 30.0 * h / w)
    else:
        gluOrtho2D(0.0, 30.0 * w / h, 0.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global lit
    if key == b'l':
        lit = not lit
        if lit:
            glEnable(GL_LIGHTING)
            glEnable(GL_LIGHT0)
            glEnable(GL_DEPTH_TEST)
        reshape(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutCreateWindow(b"smooth")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
