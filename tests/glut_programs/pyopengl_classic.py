# frames: 3
# keys: <NONE>a<UP>
"""A program in classic PyOpenGL style: lights and materials given as ctypes arrays
(GLfloat_4, GLfloat * 4) and three-value tuples, PyOpenGL's short names (glColor, glVertex,
glNormal, glRotate, glTranslate, glScale, glLight, glMaterial), glRect for a floor and a HUD
bar, a display list, hints, and a key that turns the pyramid."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 20.0
tilt = 0.0
pyramid = 0
LIGHT_POSITION = GLfloat_4(1.0, 2.0, 3.0, 0.0)


def init():
    global pyramid
    glClearColor(0.1, 0.1, 0.2, 1.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (GLfloat * 4)(1.0, 0.95, 0.9, 1.0))
    glLight(GL_LIGHT0, GL_SPECULAR, GLfloat_4(1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.15, 0.15, 0.2))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, GLfloat_4(0.2, 0.2, 0.2, 1.0))
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glMaterial(GL_FRONT, GL_SPECULAR, GLfloat_4(0.7, 0.7, 0.7, 1.0))
    glMaterial(GL_FRONT, GL_SHININESS, 40.0)

    pyramid = glGenLists(1)
    glNewList(pyramid, GL_COMPILE)
    glBegin(GL_TRIANGLES)
    faces = (((1.0, 0.2, 0.2), (0.0, 0.5, 0.8)), ((0.2, 1.0, 0.2), (0.8, 0.5, 0.0)),
             ((0.2, 0.4, 1.0), (0.0, 0.5, -0.8)), ((1.0, 1.0, 0.3), (-0.8, 0.5, 0.0)))
    corners = ((-1.0, -1.0, 1.0), (1.0, -1.0, 1.0), (1.0, -1.0, -1.0), (-1.0, -1.0, -1.0))
    for k, (colour, normal) in enumerate(faces):
        glColor(colour)
        glNormal(*normal)
        glVertex(0.0, 1.0, 0.0)
        glVertex(corners[k])
        glVertex(corners[(k + 1) % 4])
    glEnd()
    glEndList()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslate(0.0, -0.3, -7.0)
    glRotate(tilt, 1.0, 0.0, 0.0)
    glLight(GL_LIGHT0, GL_POSITION, LIGHT_POSITION)

    # the floor: a rectangle in the z = 0 plane, turned to lie flat
    glPushMatrix()
    glTranslate(0.0, -1.0, 0.0)
    glRotate(-90.0, 1.0, 0.0, 0.0)
    glNormal(0.0, 0.0, 1.0)
    glColor(0.35, 0.55, 0.35)
    glRectf(-1.8, -1.5, 1.8, 1.5)
    glPopMatrix()

    glPushMatrix()
    glRotate(angle, 0.0, 1.0, 0.0)
    glScale(0.9, 0.9, 0.9)
    glCallList(pyramid)
    glPopMatrix()

    glPushMatrix()
    glTranslate(1.6, -0.45, 0.6)
    glColor3ub(200, 160, 60)
    glutSolidTeapot(0.45)
    glPopMatrix()

    # a HUD bar in window coordinates
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0.0, 200.0, 0.0, 150.0)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glColor(0.9, 0.2, 0.2)
    glRecti(10, 10, 10 + int(angle) % 120, 18)
    glColor((0.9, 0.9, 0.9, 1.0))
    glRectdv((10.0, 130.0), (60.0, 140.0))
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)

    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / float(height), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global angle
    if key == b"a":
        angle += 35.0
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def special(key, x, y):
    global tilt
    if key == GLUT_KEY_UP:
        tilt += 15.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(200, 150)
glutCreateWindow(b"PyOpenGL classic")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutMainLoop()
