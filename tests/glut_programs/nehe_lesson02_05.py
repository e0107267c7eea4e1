# frames: 2
# keys: <NONE>n
"""NeHe lessons 2-5 in their PyOpenGL form (Jeff Molofee's tutorial, ported by Tony
Colston): the triangle and the quad, coloured (lesson 3), rotating from the idle
callback, which draws the scene itself (lesson 4), and 'n' moving on to the lesson 5
pyramid and cube; glutFullScreen asks for the whole screen, the reshape callback
guards a zero height."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ESCAPE = b'\x1b'
window = 0
rtri = 0.0
rquad = 0.0
lesson = 4


def InitGL(Width, Height):
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def ReSizeGLScene(Width, Height):
    if Height == 0:
        Height = 1
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def DrawLesson4():
    glLoadIdentity()
    glTranslatef(-1.5, 0.0, -6.0)
    glRotatef(rtri, 0.0, 1.0, 0.0)
    glBegin(GL_POLYGON)
    glColor3f(1.0, 0.0, 0.0)
    glVertex3f(0.0, 1.0, 0.0)
    glColor3f(0.0, 1.0, 0.0)
    glVertex3f(1.0, -1.0, 0)
    glColor3f(0.0, 0.0, 1.0)
    glVertex3f(-1.0, -1.0, 0)
    glEnd()
    glLoadIdentity()
    glTranslatef(1.5, 0.0, -6.0)
    glRotatef(rquad, 1.0, 0.0, 0.0)
    glColor3f(0.3, 0.5, 1.0)
    glBegin(GL_QUADS)
    glVertex3f(-1.0, 1.0, 0.0)
    glVertex3f(1.0, 1.0, 0.0)
    glVertex3f(1.0, -1.0, 0.0)
    glVertex3f(-1.0, -1.0, 0.0)
    glEnd()


def DrawLesson5():
    glLoadIdentity()
    glTranslatef(-1.5, 0.0, -6.0)
    glRotatef(rtri, 0.0, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    for (a, b) in (((1.0, 1.0), (-1.0, 1.0)), ((1.0, 1.0), (1.0, -1.0)), ((1.0, -1.0), (-1.0, -1.0)),
                   ((-1.0, -1.0), (-1.0, 1.0))):
        glColor3f(1.0, 0.0, 0.0)
        glVertex3f(0.0, 1.0, 0.0)
        glColor3f(0.0, 0.0, 1.0)
        glVertex3f(a[0] * (1 if a[1] > 0 else 1), -1.0, a[1])
        glColor3f(0.0, 1.0, 0.0)
        glVertex3f(b[0], -1.0, b[1])
    glEnd()
    glLoadIdentity()
    glTranslatef(1.5, 0.0, -7.0)
    glRotatef(rquad, 1.0, 1.0, 1.0)
    glBegin(GL_QUADS)
    glColor3f(0.0, 1.0, 0.0)
    glVertex3f(1.0, 1.0, -1.0)
    glVertex3f(-1.0, 1.0, -1.0)
    glVertex3f(-1.0, 1.0, 1.0)
    glVertex3f(1.0, 1.0, 1.0)
    glColor3f(1.0, 0.5, 0.0)
    glVertex3f(1.0, -1.0, 1.0)
    glVertex3f(-1.0, -1.0, 1.0)
    glVertex3f(-1.0, -1.0, -1.0)
    glVertex3f(1.0, -1.0, -1.0)
    glColor3f(1.0, 0.0, 0.0)
    glVertex3f(1.0, 1.0, 1.0)
    glVertex3f(-1.0, 1.0, 1.0)
    glVertex3f(-1.0, -1.0, 1.0)
    glVertex3f(1.0, -1.0, 1.0)
    glColor3f(1.0, 1.0, 0.0)
    glVertex3f(1.0, -1.0, -1.0)
    glVertex3f(-1.0, -1.0, -1.0)
    glVertex3f(-1.0, 1.0, -1.0)
    glVertex3f(1.0, 1.0, -1.0)
    glColor3f(0.0, 0.0, 1.0)
    glVertex3f(-1.0, 1.0, 1.0)
    glVertex3f(-1.0, 1.0, -1.0)
    glVertex3f(-1.0, -1.0, -1.0)
    glVertex3f(-1.0, -1.0, 1.0)
    glColor3f(1.0, 0.0, 1.0)
    glVertex3f(1.0, 1.0, -1.0)
    glVertex3f(1.0, 1.0, 1.0)
    glVertex3f(1.0, -1.0, 1.0)
    glVertex3f(1.0, -1.0, -1.0)
    glEnd()


def DrawGLScene():
    global rtri, rquad
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if lesson == 4:
        DrawLesson4()
    else:
        DrawLesson5()
    rtri = rtri + 7.0
    rquad = rquad - 5.0
    glutSwapBuffers()


def keyPressed(*args):
    global lesson
    if args[0] == ESCAPE:
        glutDestroyWindow(window)
        sys.exit()
    if args[0] == b'n':
        lesson = 5 if lesson == 4 else 4


def main():
    global window
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutInitWindowPosition(0, 0)
    window = glutCreateWindow("Jeff Molofee's GL Code Tutorial ... NeHe '99")
    glutDisplayFunc(DrawGLScene)
    glutFullScreen()
    glutIdleFunc(DrawGLScene)
    glutReshapeFunc(ReSizeGLScene)
    glutKeyboardFunc(keyPressed)
    InitGL(320, 240)
    glutMainLoop()


print("Hit ESC key to quit.")
main()
