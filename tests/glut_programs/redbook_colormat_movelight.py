# frames: 5
# keys: <NONE>rg<CLICK:10,10>m
# xfail: 0 -- Mesa 22.3 keeps the glMaterial diffuse (0.5) when GL_COLOR_MATERIAL is enabled after it, until a glColor changes the current colour; glfixed tracks the current colour at once as GL 2.1 section 2.14.3 says (README, Known limits)
"""Red Book examples 5-3 (colormat.c) and 5-6 (movelight.c) in PyOpenGL: a sphere whose
diffuse colour glColorMaterial tracks, changed by 'r'/'g' and a mouse click as colormat's
mouse handler does; 'm' switches to a torus lit by a light whose position is rotated by the
modelview matrix, marked by an unlit wire cube."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

diffuseMaterial = [0.5, 0.5, 0.5, 1.0]
spin = 30
movelight = False


def init():
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    light_position = [1.0, 1.0, 1.0, 0.0]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuseMaterial)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if not movelight:
        glutSolidSphere(1.0, 20, 16)
    else:
        position = (0.0, 0.0, 1.5, 1.0)
        glPushMatrix()
        gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        glPushMatrix()
        glRotated(spin, 1.0, 0.0, 0.0)
        glLightfv(GL_LIGHT0, GL_POSITION, position)
        glTranslated(0.0, 0.0, 1.5)
        glDisable(GL_LIGHTING)
        glColor3f(0.0, 1.0, 1.0)
        glutWireCube(0.1)
        glEnable(GL_LIGHTING)
        glPopMatrix()
        glColor3f(0.8, 0.6, 0.3)
        glutSolidTorus(0.275, 0.85, 8, 15)
        glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if movelight:
        gluPerspective(40.0, w / h, 1.0, 20.0)
    elif w <= h:
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        diffuseMaterial[2] += 0.3
        if diffuseMaterial[2] > 1.0:
            diffuseMaterial[2] = 0.0
        glColor4fv(diffuseMaterial)
        glutPostRedisplay()


def keyboard(key, x, y):
    global movelight, spin
    if key == b'r':
        diffuseMaterial[0] = (diffuseMaterial[0] + 0.3) % 1.0
        glColor4fv(diffuseMaterial)
    elif key == b'g':
        diffuseMaterial[1] = 0.9
        glColor4f(*diffuseMaterial)
    elif key == b'm':
        movelight = True
        spin = (spin + 30) % 360
        reshape(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutCreateWindow(b"colormat")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutKeyboardFunc(keyboard)
glutMainLoop()
