# frames: 3
# keys: <NONE><CLICK:60,100><CLICK:130,70>
"""Red Book example 13-3 (pickdepth.c) in PyOpenGL: three overlapping rectangles at
different depths, picked with gluPickMatrix in GL_SELECT mode; each click processes the
hit records (names and depths) and the nearest hit rectangle is then drawn highlighted."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

highlight = None
BUFSIZE = 512


def drawRects(mode):
    if mode == GL_SELECT:
        glLoadName(1)
    glBegin(GL_QUADS)
    glColor3f(1.0, 1.0, 0.0) if highlight != 1 else glColor3f(1.0, 1.0, 1.0)
    glVertex3i(2, 0, 0)
    glVertex3i(2, 6, 0)
    glVertex3i(6, 6, 0)
    glVertex3i(6, 0, 0)
    glEnd()
    if mode == GL_SELECT:
        glLoadName(2)
    glBegin(GL_QUADS)
    glColor3f(0.0, 1.0, 1.0) if highlight != 2 else glColor3f(1.0, 1.0, 1.0)
    glVertex3i(3, 2, -1)
    glVertex3i(3, 8, -1)
    glVertex3i(8, 8, -1)
    glVertex3i(8, 2, -1)
    glEnd()
    if mode == GL_SELECT:
        glLoadName(3)
    glBegin(GL_QUADS)
    glColor3f(1.0, 0.0, 1.0) if highlight != 3 else glColor3f(1.0, 1.0, 1.0)
    glVertex3i(0, 2, -2)
    glVertex3i(0, 7, -2)
    glVertex3i(5, 7, -2)
    glVertex3i(5, 2, -2)
    glEnd()


def processHits(hits):
    global highlight
    best = None
    for record in hits:
        near, far, names = record.near, record.far, record.names
        if names and (best is None or near < best[0]):
            best = (near, names[-1])
    highlight = best[1] if best else None


def pickRects(button, state, x, y):
    if button != GLUT_LEFT_BUTTON or state != GLUT_DOWN:
        return
    viewport = glGetIntegerv(GL_VIEWPORT)
    glSelectBuffer(BUFSIZE)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    # create 5x5 pixel picking region near cursor location
    gluPickMatrix(x, viewport[3] - y, 5.0, 5.0, viewport)
    glOrtho(0.0, 8.0, 0.0, 8.0, -0.5, 2.5)
    drawRects(GL_SELECT)
    glPopMatrix()
    glFlush()
    hits = glRenderMode(GL_RENDER)
    processHits(hits)
    glutPostRedisplay()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    drawRects(GL_RENDER)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 8.0, 0.0, 8.0, -0.5, 2.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"pickdepth")
glClearColor(0.0, 0.0, 0.0, 0.0)
glEnable(GL_DEPTH_TEST)
glShadeModel(GL_FLAT)
glDepthRange(0.0, 1.0)
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMouseFunc(pickRects)
glutMainLoop()
