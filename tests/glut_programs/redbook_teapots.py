# frames: 1
"""The Red Book's teapots.c in PyOpenGL: teapots of twelve of the book's
materials (emerald ... gold, plastics and rubbers), each set with glMaterialfv from a
tuple and glMaterialf for shininess * 128, lit by one light with a local viewer and
front-and-back lighting off, in display lists."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

teapotList = 0
MATERIALS = [
    (0.0215, 0.1745, 0.0215, 0.07568, 0.61424, 0.07568, 0.633, 0.727811, 0.633, 0.6),
    (0.135, 0.2225, 0.1575, 0.54, 0.89, 0.63, 0.316228, 0.316228, 0.316228, 0.1),
    (0.05375, 0.05, 0.06625, 0.18275, 0.17, 0.22525, 0.332741, 0.328634, 0.346435, 0.3),
    (0.25, 0.20725, 0.20725, 1, 0.829, 0.829, 0.296648, 0.296648, 0.296648, 0.088),
    (0.1745, 0.01175, 0.01175, 0.61424, 0.04136, 0.04136, 0.727811, 0.626959, 0.626959, 0.6),
    (0.1, 0.18725, 0.1745, 0.396, 0.74151, 0.69102, 0.297254, 0.30829, 0.306678, 0.1),
    (0.329412, 0.223529, 0.027451, 0.780392, 0.568627, 0.113725, 0.992157, 0.941176, 0.807843, 0.21794872),
    (0.2125, 0.1275, 0.054, 0.714, 0.4284, 0.18144, 0.393548, 0.271906, 0.166721, 0.2),
    (0.25, 0.25, 0.25, 0.4, 0.4, 0.4, 0.774597, 0.774597, 0.774597, 0.6),
    (0.24725, 0.1995, 0.0745, 0.75164, 0.60648, 0.22648, 0.628281, 0.555802, 0.366065, 0.4),
    (0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.7, 0.6, 0.6, 0.25),
    (0.0, 0.05, 0.0, 0.4, 0.5, 0.4, 0.04, 0.7, 0.04, 0.078125),
]


def init():
    global teapotList
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 3.0, 0.0]
    lmodel_ambient = [0.2, 0.2, 0.2, 1.0]
    local_view = [0.0]
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)
    glFrontFace(GL_CW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_DEPTH_TEST)
    teapotList = glGenLists(1)
    glNewList(teapotList, GL_COMPILE)
    glutSolidTeapot(1.0)
    glEndList()


def renderTeapot(x, y, m):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, m[0:3])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (m[3], m[4], m[5], 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, m[6:9])
    glMaterialf(GL_FRONT, GL_SHININESS, m[9] * 128.0)
    glCallList(teapotList)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for i, m in enumerate(MATERIALS):
        renderTeapot(2.0 + 4.0 * (i // 4), 2.0 + 3.0 * (3 - i % 4), m)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(0.0, 12.0, 0.0, 12.0 * h / w, -10.0, 10.0)
    else:
        glOrtho(0.0, 12.0 * w / h, 0.0, 12.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 250)
glutInitWindowPosition(50, 50)
glutCreateWindow(b"teapots")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
