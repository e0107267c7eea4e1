# frames: 5
# keys: <NONE>dyr<NONE>
"""Red Book examples 3-6 (planet.c) and 3-7 (robot.c) in PyOpenGL: a sun and a planet
with a moon, 'd' and 'y' advance the day and the year; 'r' switches to the robot arm
(shoulder and elbow, glPushMatrix/glPopMatrix around scaled wire cubes), whose joints
the idle callback bends."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

year = 0
day = 0
shoulder = 0
elbow = 0
robot = False


def display_planet():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glutWireSphere(1.0, 20, 16)  # draw sun
    glRotatef(year, 0.0, 1.0, 0.0)
    glTranslatef(2.0, 0.0, 0.0)
    glRotatef(day, 0.0, 1.0, 0.0)
    glColor3f(0.3, 0.6, 1.0)
    glutWireSphere(0.2, 10, 8)  # draw smaller planet
    glPushMatrix()
    glTranslatef(0.4, 0.0, 0.0)
    glColor3f(0.8, 0.8, 0.6)
    glutSolidSphere(0.08, 8, 6)  # and its moon
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def display_robot():
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-1.0, 0.0, 0.0)
    glRotatef(shoulder, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)
    glColor3f(1.0, 0.4, 0.4)
    glutWireCube(1.0)
    glPopMatrix()

    glTranslatef(1.0, 0.0, 0.0)
    glRotatef(elbow, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)
    glColor3f(0.4, 1.0, 0.4)
    glutWireCube(1.0)
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def display():
    if robot:
        display_robot()
    else:
        display_planet()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, float(w) / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def idle():
    global shoulder, elbow
    if robot:
        shoulder = (shoulder + 5) % 360
        elbow = (elbow + 10) % 360
        glutPostRedisplay()


def keyboard(key, x, y):
    global day, year, robot
    if key == b'd':
        day = (day + 10) % 360
    elif key == b'D':
        day = (day - 10) % 360
    elif key == b'y':
        year = (year + 5) % 360
    elif key == b'r':
        robot = not robot
        glLoadIdentity()
        glTranslatef(0.0, 0.0, -5.0) if robot else gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(300, 240)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"planet")
glClearColor(0.0, 0.0, 0.0, 0.0)
glShadeModel(GL_FLAT)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
