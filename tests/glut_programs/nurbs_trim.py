# frames: 2
# keys: <NONE>x
"""A trimmed NURBS surface, after the Red Book's trim.c: a bicubic hill with a hole cut by
a NURBS trimming curve closed by a polyline, and the outline of the domain as the outer
trimming loop.  The polylines are given finely (libGLU joins trimming vertices by
straight chords), the sampling tolerance is 10 pixels.  x turns the surface."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

KNOTS = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
turn = 0.0
nurb = None


def control_points():
    points = []
    for u in range(4):
        row = []
        for v in range(4):
            row.append([2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if u in (1, 2) and v in (1, 2) else -3.0])
        points.append(row)
    return points


def square(n):
    side = [i / n for i in range(n)]
    return ([[t, 0.0] for t in side] + [[1.0, t] for t in side] + [[1.0 - t, 1.0] for t in side]
            + [[0.0, 1.0 - t] for t in side] + [[0.0, 0.0]])


def vee(n):
    a, b, c = (0.75, 0.5), (0.5, 0.25), (0.25, 0.5)
    first = [[a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n] for i in range(n)]
    return first + [[b[0] + (c[0] - b[0]) * i / n, b[1] + (c[1] - b[1]) * i / n] for i in range(n + 1)]


def init():
    global nurb
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 10.0)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glRotatef(turn, 0.0, 0.0, 1.0)
    glScalef(0.5, 0.5, 0.5)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, KNOTS, KNOTS, control_points(), GL_MAP2_VERTEX_3)
    gluBeginTrim(nurb)
    gluPwlCurve(nurb, square(32), GLU_MAP1_TRIM_2)
    gluEndTrim(nurb)
    gluBeginTrim(nurb)
    gluNurbsCurve(nurb, KNOTS, [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]], GLU_MAP1_TRIM_2)
    gluPwlCurve(nurb, vee(16), GLU_MAP1_TRIM_2)
    gluEndTrim(nurb)
    gluEndSurface(nurb)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 8.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global turn
    if key == b"x":
        turn += 25.0
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"trimmed nurbs")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
