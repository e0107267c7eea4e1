# frames: 3
# keys: <NONE>xr
"""The Utah teapot drawn the way the original SGI GLUT drew it: ten bicubic Bezier
patches through GL's evaluators (glMap2f, glMapGrid2f, glEvalMesh2), each mirrored into
the teapot's other quarters, normals from GL_AUTO_NORMAL, texture coordinates from a
second map.  x turns it, r switches between the filled and the wire mesh."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

PATCHES = (
    (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
    (12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27),
    (24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39),
    (40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51),
    (48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63),
    (64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36),
    (73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88),
    (85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100),
    (101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116),
    (113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128),
)
POINTS = (
    (1.4, 0.0, 2.4), (1.4, -0.784, 2.4), (0.784, -1.4, 2.4), (0.0, -1.4, 2.4),
    (1.3375, 0.0, 2.53125), (1.3375, -0.749, 2.53125), (0.749, -1.3375, 2.53125), (0.0, -1.3375, 2.53125),
    (1.4375, 0.0, 2.53125), (1.4375, -0.805, 2.53125), (0.805, -1.4375, 2.53125), (0.0, -1.4375, 2.53125),
    (1.5, 0.0, 2.4), (1.5, -0.84, 2.4), (0.84, -1.5, 2.4), (0.0, -1.5, 2.4),
    (1.75, 0.0, 1.875), (1.75, -0.98, 1.875), (0.98, -1.75, 1.875), (0.0, -1.75, 1.875),
    (2.0, 0.0, 1.35), (2.0, -1.12, 1.35), (1.12, -2.0, 1.35), (0.0, -2.0, 1.35),
    (2.0, 0.0, 0.9), (2.0, -1.12, 0.9), (1.12, -2.0, 0.9), (0.0, -2.0, 0.9),
    (2.0, 0.0, 0.45), (2.0, -1.12, 0.45), (1.12, -2.0, 0.45), (0.0, -2.0, 0.45),
    (1.5, 0.0, 0.225), (1.5, -0.84, 0.225), (0.84, -1.5, 0.225), (0.0, -1.5, 0.225),
    (1.5, 0.0, 0.15), (1.5, -0.84, 0.15), (0.84, -1.5, 0.15), (0.0, -1.5, 0.15),
    (0.0, 0.0, 3.15), (0.0, -0.002, 3.15), (0.002, 0.0, 3.15), (0.8, 0.0, 3.15),
    (0.8, -0.45, 3.15), (0.45, -0.8, 3.15), (0.0, -0.8, 3.15), (0.0, 0.0, 2.85),
    (0.2, 0.0, 2.7), (0.2, -0.112, 2.7), (0.112, -0.2, 2.7), (0.0, -0.2, 2.7),
    (0.4, 0.0, 2.55), (0.4, -0.224, 2.55), (0.224, -0.4, 2.55), (0.0, -0.4, 2.55),
    (1.3, 0.0, 2.55), (1.3, -0.728, 2.55), (0.728, -1.3, 2.55), (0.0, -1.3, 2.55),
    (1.3, 0.0, 2.4), (1.3, -0.728, 2.4), (0.728, -1.3, 2.4), (0.0, -1.3, 2.4),
    (0.0, 0.0, 0.0), (0.0, -1.425, 0.0), (0.798, -1.425, 0.0), (1.425, -0.798, 0.0),
    (1.425, 0.0, 0.0), (0.0, -1.5, 0.075), (0.84, -1.5, 0.075), (1.5, -0.84, 0.075),
    (1.5, 0.0, 0.075), (-1.6, 0.0, 2.025), (-1.6, -0.3, 2.025), (-1.5, -0.3, 2.25),
    (-1.5, 0.0, 2.25), (-2.3, 0.0, 2.025), (-2.3, -0.3, 2.025), (-2.5, -0.3, 2.25),
    (-2.5, 0.0, 2.25), (-2.7, 0.0, 2.025), (-2.7, -0.3, 2.025), (-3.0, -0.3, 2.25),
    (-3.0, 0.0, 2.25), (-2.7, 0.0, 1.8), (-2.7, -0.3, 1.8), (-3.0, -0.3, 1.8),
    (-3.0, 0.0, 1.8), (-2.7, 0.0, 1.575), (-2.7, -0.3, 1.575), (-3.0, -0.3, 1.35),
    (-3.0, 0.0, 1.35), (-2.5, 0.0, 1.125), (-2.5, -0.3, 1.125), (-2.65, -0.3, 0.9375),
    (-2.65, 0.0, 0.9375), (-2.0, 0.0, 0.9), (-2.0, -0.3, 0.9), (-1.9, -0.3, 0.6),
    (-1.9, 0.0, 0.6), (1.7, 0.0, 1.425), (1.7, -0.66, 1.425), (1.7, -0.66, 0.6),
    (1.7, 0.0, 0.6), (2.6, 0.0, 1.425), (2.6, -0.66, 1.425), (3.1, -0.66, 0.825),
    (3.1, 0.0, 0.825), (2.3, 0.0, 2.1), (2.3, -0.25, 2.1), (2.4, -0.25, 2.025),
    (2.4, 0.0, 2.025), (2.7, 0.0, 2.4), (2.7, -0.25, 2.4), (3.3, -0.25, 2.4),
    (3.3, 0.0, 2.4), (2.8, 0.0, 2.475), (2.8, -0.25, 2.475), (3.525, -0.25, 2.49375),
    (3.525, 0.0, 2.49375), (2.9, 0.0, 2.475), (2.9, -0.15, 2.475), (3.45, -0.15, 2.5125),
    (3.45, 0.0, 2.5125), (2.8, 0.0, 2.4), (2.8, -0.15, 2.4), (3.2, -0.15, 2.4),
    (3.2, 0.0, 2.4),
)

TEX = ((((0.0, 0.0), (1.0, 0.0)), ((0.0, 1.0), (1.0, 1.0))))
angle = 20.0
mesh = GL_FILL


def patch(points, order):
    return [[list(points[order[k * 4 + j]]) for k in range(4)] for j in range(4)]


def teapot(grid, scale, kind):
    glPushAttrib(GL_ENABLE_BIT | GL_EVAL_BIT)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_MAP2_TEXTURE_COORD_2)
    glPushMatrix()
    glRotatef(270.0, 1.0, 0.0, 0.0)
    glScalef(0.5 * scale, 0.5 * scale, 0.5 * scale)
    glTranslatef(0.0, 0.0, -1.5)
    for i, order in enumerate(PATCHES):
        p = patch(POINTS, order)
        q = [[[v[0], -v[1], v[2]] for v in reversed(row)] for row in p]
        glMap2f(GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, TEX)
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, p)
        glMapGrid2f(grid, 0.0, 1.0, grid, 0.0, 1.0)
        glEvalMesh2(kind, 0, grid, 0, grid)
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, q)
        glEvalMesh2(kind, 0, grid, 0, grid)
        if i < 6:
            r = [[[-v[0], v[1], v[2]] for v in reversed(row)] for row in p]
            s = [[[-v[0], -v[1], v[2]] for v in row] for row in p]
            glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, r)
            glEvalMesh2(kind, 0, grid, 0, grid)
            glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, s)
            glEvalMesh2(kind, 0, grid, 0, grid)
    glPopMatrix()
    glPopAttrib()


def init():
    glClearColor(0.1, 0.1, 0.2, 1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-2.0, -1.0, 1.0, 0.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.3, 0.3, 0.5, 1.0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.55, 0.2, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(angle, 0.0, 1.0, 0.0)
    glRotatef(15.0, 1.0, 0.0, 0.0)
    glFrontFace(GL_CW)
    teapot(10, 1.0, mesh)
    glFrontFace(GL_CCW)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)


def keyboard(key, x, y):
    global angle, mesh
    if key == b"x":
        angle += 50.0
    elif key == b"r":
        mesh = GL_LINE if mesh == GL_FILL else GL_FILL
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 240)
glutCreateWindow(b"bezier teapot")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
