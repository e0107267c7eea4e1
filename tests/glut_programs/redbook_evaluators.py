# frames: 3
# keys: <NONE>mt
"""Red Book examples 12-1 (bezcurve.c), 12-3 (bezmesh.c) and 12-4 (texturesurf.c) in
PyOpenGL: a Bezier curve from glMap1f with PyOpenGL's short form (the points as a nested
list) drawn with glEvalCoord1f and its control points; 'm' switches to a lit Bezier
mesh (glMap2f, glMapGrid2f, glEvalMesh2, GL_AUTO_NORMAL); 't' to a textured surface
(GL_MAP2_TEXTURE_COORD_2 from a numpy array, a procedural texture)."""

import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ctrlpoints = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]
mesh = [[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
        [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
        [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
        [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]]
texpts = np.array([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]], np.float32)
mode = "curve"


def makeImage():
    image = bytearray()
    for i in range(64):
        ti = 2.0 * math.pi * i / 64.0
        for j in range(64):
            tj = 2.0 * math.pi * j / 64.0
            image += bytes((int(127 * (1.0 + math.sin(ti))), int(127 * (1.0 + math.cos(2 * tj))),
                            int(127 * (1.0 + math.cos(ti + tj)))))
    return bytes(image)


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, ctrlpoints)
    glEnable(GL_MAP1_VERTEX_3)


def initMesh():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, mesh)
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_AUTO_NORMAL)
    glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 2.0, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.6, 0.6, 0.6, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SHININESS, [50.0])


def initTexture():
    glDisable(GL_LIGHTING)
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, texpts)
    glEnable(GL_MAP2_TEXTURE_COORD_2)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, makeImage())
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if mode == "curve":
        glColor3f(1.0, 1.0, 1.0)
        glBegin(GL_LINE_STRIP)
        for i in range(31):
            glEvalCoord1f(float(i) / 30.0)
        glEnd()
        # the control points
        glPointSize(5.0)
        glColor3f(1.0, 1.0, 0.0)
        glBegin(GL_POINTS)
        for point in ctrlpoints:
            glVertex3fv(point)
        glEnd()
    else:
        glPushMatrix()
        glRotatef(85.0, 1.0, 1.0, 1.0)
        glEvalMesh2(GL_FILL, 0, 20, 0, 20)
        glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if mode == "curve":
        if w <= h:
            glOrtho(-5.0, 5.0, -5.0 * h / w, 5.0 * h / w, -5.0, 5.0)
        else:
            glOrtho(-5.0 * w / h, 5.0 * w / h, -5.0, 5.0, -5.0, 5.0)
    elif w <= h:
        glOrtho(-4.0, 4.0, -4.0 * h / w, 4.0 * h / w, -4.0, 4.0)
    else:
        glOrtho(-4.0 * w / h, 4.0 * w / h, -4.0, 4.0, -4.0, 4.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global mode
    if key == b'm':
        mode = "mesh"
        initMesh()
    elif key == b't':
        mode = "texture"
        initTexture()
    reshape(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(256, 256)
glutCreateWindow(b"evaluators")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
