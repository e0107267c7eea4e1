# frames: 4
# keys: <NONE>vvv
"""Red Book examples 7-1 (torus.c), 7-2 (list.c) and 2-9..2-11 (varray.c) in PyOpenGL:
a display list of a green triangle that translates, called ten times with glCallList in
a loop and with glCallLists over a numpy index array, beside a torus list; 'v' steps
through varray's modes: glVertexPointer/glColorPointer with glArrayElement, glDrawElements
with a list of indices, then glInterleavedArrays(GL_C3F_V3F) and glDrawArrays."""

import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

listName = 0
torusList = 0
setupMethod = 0

vertices = [25, 25, 100, 325, 175, 25, 175, 325, 250, 25, 325, 325]
colors = [1.0, 0.2, 0.2, 0.2, 0.2, 1.0, 0.8, 1.0, 0.2, 0.75, 0.75, 0.75, 0.35, 0.35, 0.35,
          0.5, 0.5, 0.5]
intertwined = np.array([
    1.0, 0.2, 1.0, 100.0, 100.0, 0.0,
    1.0, 0.2, 0.2, 0.0, 200.0, 0.0,
    1.0, 1.0, 0.2, 100.0, 300.0, 0.0,
    0.2, 1.0, 0.2, 200.0, 300.0, 0.0,
    0.2, 1.0, 1.0, 300.0, 200.0, 0.0,
    0.2, 0.2, 1.0, 200.0, 100.0, 0.0], dtype=np.float32)


def torus(numc, numt):
    twopi = 2 * math.pi
    for i in range(numc):
        glBegin(GL_QUAD_STRIP)
        for j in range(numt + 1):
            for k in (1, 0):
                s = (i + k) % numc + 0.5
                t = j % numt
                x = (1 + .1 * math.cos(s * twopi / numc)) * math.cos(t * twopi / numt)
                y = (1 + .1 * math.cos(s * twopi / numc)) * math.sin(t * twopi / numt)
                z = .1 * math.sin(s * twopi / numc)
                glVertex3f(x, y, z)
        glEnd()


def init():
    global listName, torusList
    listName = glGenLists(1)
    glNewList(listName, GL_COMPILE)
    glColor3f(1.0, 0.0, 0.0)  # current colour red
    glBegin(GL_TRIANGLES)
    glVertex2f(0.0, 0.0)
    glVertex2f(1.0, 0.0)
    glVertex2f(0.0, 1.0)
    glEnd()
    glTranslatef(1.5, 0.0, 0.0)  # move position
    glEndList()
    torusList = glGenLists(1)
    glNewList(torusList, GL_COMPILE)
    torus(8, 25)
    glEndList()
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def drawLine():
    glBegin(GL_LINES)
    glVertex2f(0.0, 0.5)
    glVertex2f(15.0, 0.5)
    glEnd()


def display_list():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 2.0, -0.5, 1.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glPushMatrix()
    glScalef(0.13, 0.13, 1.0)
    glColor3f(0.0, 1.0, 0.0)  # current colour green
    for i in range(10):
        glCallList(listName)
    drawLine()  # is this line green?  NO! -- it is red
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.0, 0.5, 0.0)
    glScalef(0.13, 0.13, 1.0)
    glListBase(listName)
    glCallLists(np.zeros(4, np.uint8))
    glListBase(0)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.0, 1.0, 0.0)
    glScalef(0.4, 0.4, 0.4)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glColor3f(1.0, 1.0, 1.0)
    glCallList(torusList)
    glPopMatrix()
    glFlush()


def display_varray():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 350.0, 0.0, 350.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glShadeModel(GL_SMOOTH)
    if setupMethod == 1:
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(2, GL_INT, 0, vertices)
        glColorPointer(3, GL_FLOAT, 0, colors)
        glBegin(GL_TRIANGLES)
        glArrayElement(2)
        glArrayElement(3)
        glArrayElement(5)
        glEnd()
    elif setupMethod == 2:
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(2, GL_INT, 0, vertices)
        glColorPointer(3, GL_FLOAT, 0, colors)
        glDrawElements(GL_POLYGON, 4, GL_UNSIGNED_INT, [0, 1, 3, 4])
    else:
        glInterleavedArrays(GL_C3F_V3F, 0, intertwined)
        glDrawArrays(GL_POLYGON, 0, 6)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glShadeModel(GL_FLAT)
    glFlush()


def display():
    if setupMethod == 0:
        display_list()
    else:
        display_varray()


def reshape(w, h):
    glViewport(0, 0, w, h)


def keyboard(key, x, y):
    global setupMethod
    if key == b'v':
        setupMethod = setupMethod % 3 + 1
        glutPostRedisplay()


glutInit(sys.argv)
glutInitWindowSize(350, 175)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutCreateWindow(b"list")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
