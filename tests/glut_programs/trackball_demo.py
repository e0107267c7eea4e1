# frames: 6
# keys: <NONE><PRESS:LEFT:100,100><MOVE:140,110><MOVE:170,150><RELEASE:LEFT:170,150><CLICK:WHEEL_UP:100,100>
"""A trackball viewer in the style of many PyOpenGL demos: the object's rotation is kept
as the 4x4 numpy array glGetFloatv(GL_MODELVIEW_MATRIX) returns and fed back with
glMultMatrixf / glLoadMatrixf; mouse press, drag (motion callback) and release rotate
it; the wheel zooms (as freeglut reports it, buttons 3/4 to the mouse callback); a
glutPassiveMotionFunc and glutEntryFunc are installed; gluLookAt takes numpy values and
the title changes with glutSetWindowTitle."""

import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rotation = None
last = None
zoom = 6.0
width, height = 256, 256
eye = np.array([0.0, 0.0, 1.0])


def init():
    global rotation
    glClearColor(0.15, 0.15, 0.2, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
    glLightfv(GL_LIGHT0, GL_POSITION, np.array([1.0, 1.0, 2.0, 0.0], np.float32))
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glRotatef(20.0, 1.0, 0.0, 0.0)
    rotation = glGetFloatv(GL_MODELVIEW_MATRIX)
    glPopMatrix()


def reshape(w, h):
    global width, height
    width, height = w, h
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 0.5, 50.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    e = eye * zoom
    gluLookAt(e[0], e[1], e[2], 0, 0, 0, 0, 1, 0)
    glMultMatrixf(rotation)
    glColor3f(0.9, 0.5, 0.2)
    glutSolidTorus(0.35, 1.0, 24, 32)
    glColor3ub(80, 160, 255)
    glutSolidCube(0.8)
    glDisable(GL_LIGHTING)
    glBegin(GL_LINES)
    for axis, colour in ((np.eye(3)[0], (1, 0, 0)), (np.eye(3)[1], (0, 1, 0)), (np.eye(3)[2], (0, 0, 1))):
        glColor3fv(colour)
        glVertex3fv(np.zeros(3))
        glVertex3fv(axis * 1.8)
    glEnd()
    glEnable(GL_LIGHTING)
    glutSwapBuffers()


def rotate_by(dx, dy):
    global rotation
    angle = math.hypot(dx, dy) * 0.5
    if angle == 0.0:
        return
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glRotatef(angle, dy, dx, 0.0)
    glMultMatrixf(rotation)
    rotation = glGetFloatv(GL_MODELVIEW_MATRIX)
    glPopMatrix()


def mouse(button, state, x, y):
    global last, zoom
    if button == GLUT_LEFT_BUTTON:
        last = (x, y) if state == GLUT_DOWN else None
    elif button == 3 and state == GLUT_DOWN:
        zoom = max(2.5, zoom - 0.5)
    elif button == 4 and state == GLUT_DOWN:
        zoom = zoom + 0.5
    glutPostRedisplay()


def motion(x, y):
    global last
    if last is not None:
        rotate_by(x - last[0], y - last[1])
        last = (x, y)
        glutSetWindowTitle("trackball %d,%d" % (x, y))
        glutPostRedisplay()


def passive(x, y):
    pass


def entry(state):
    pass


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(width, height)
glutCreateWindow("trackball")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutPassiveMotionFunc(passive)
glutEntryFunc(entry)
glutMainLoop()
