# frames: 4
# keys: <NONE>wcp
"""A cutaway model, as PyOpenGL course programs draw one: a lit torus and teapot sliced
open by a clip plane, their inner faces two-side lit, with a stippled wireframe over
them (glPolygonOffset pushes the solid back) and their vertices as points pulled
forward (GL_POLYGON_OFFSET_POINT); a globe whose outer faces are outlined and inner
faces filled (glPolygonMode per face), cut by the same plane; a dashed floor grid and
a screen-door (polygon-stippled) backdrop.

Keys: w toggles the wireframe overlay, c the clip plane, p the polygon-stippled backdrop;
the idle callback turns the model."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 20.0
wireframe = True
clipping = True
backdrop = True
model = 0

SCREEN_DOOR = bytes((0xAA if row % 2 else 0x55) for row in range(32) for _ in range(4))


def build_model():
    global model
    model = glGenLists(1)
    glNewList(model, GL_COMPILE)
    glPushMatrix()
    glTranslatef(-0.6, 0.0, 0.0)
    glutSolidTorus(0.3, 0.8, 12, 24)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.9, -0.2, 0.0)
    glFrontFace(GL_CW)  # freeglut's teapot winds clockwise
    glutSolidTeapot(0.55)
    glFrontFace(GL_CCW)
    glPopMatrix()
    glEndList()


def floor_grid():
    glPushAttrib(GL_LINE_BIT | GL_LIGHTING_BIT | GL_ENABLE_BIT)
    glDisable(GL_LIGHTING)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(2, 0x00FF)
    glColor3f(0.4, 0.8, 0.4)
    glBegin(GL_LINES)
    for i in range(-5, 6):
        glVertex3f(i * 0.5, -1.2, -2.5)
        glVertex3f(i * 0.5, -1.2, 2.5)
        glVertex3f(-2.5, -1.2, i * 0.5)
        glVertex3f(2.5, -1.2, i * 0.5)
    glEnd()
    glLineStipple(1, 0x1C47)
    glColor3f(0.9, 0.9, 0.3)
    glBegin(GL_LINE_LOOP)
    for x, z in ((-2.5, -2.5), (2.5, -2.5), (2.5, 2.5), (-2.5, 2.5)):
        glVertex3f(x, -1.2, z)
    glEnd()
    glPopAttrib()


def screen_door_backdrop():
    glPushAttrib(GL_POLYGON_BIT | GL_POLYGON_STIPPLE_BIT | GL_LIGHTING_BIT)
    glDisable(GL_LIGHTING)
    glPolygonStipple(SCREEN_DOOR)
    glEnable(GL_POLYGON_STIPPLE)
    glColor3f(0.25, 0.25, 0.45)
    glBegin(GL_QUADS)
    glVertex3f(-3.0, -1.5, -3.0)
    glVertex3f(3.0, -1.5, -3.0)
    glVertex3f(3.0, 2.5, -3.0)
    glVertex3f(-3.0, 2.5, -3.0)
    glEnd()
    glPopAttrib()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    if backdrop:
        screen_door_backdrop()
    floor_grid()

    glPushMatrix()
    glRotatef(angle, 0.0, 1.0, 0.0)
    if clipping:
        # the plane is given in the model's frame: it turns with it
        glClipPlane(GL_CLIP_PLANE0, (0.0, -1.0, -0.6, 0.35))
        glEnable(GL_CLIP_PLANE0)
    # the solid, pushed back so that the lines drawn over it win the depth test
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(1.0, 1.0)
    glCallList(model)
    glDisable(GL_POLYGON_OFFSET_FILL)
    # a globe: outer faces outlined, inner faces filled, seen through the cut
    glPushMatrix()
    glTranslatef(0.2, 1.1, -0.9)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_FILL)
    glutSolidSphere(0.45, 14, 10)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPopMatrix()
    if wireframe:
        glPushAttrib(GL_LIGHTING_BIT | GL_LINE_BIT | GL_POLYGON_BIT)
        glDisable(GL_LIGHTING)
        glColor3f(1.0, 1.0, 1.0)
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(1, 0x3333)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glEnable(GL_CULL_FACE)
        glCallList(model)
        glPopAttrib()
    if clipping:
        # the front half's vertices as points, pulled in front of the lines ending there
        glPushAttrib(GL_POLYGON_BIT | GL_POINT_BIT | GL_LIGHTING_BIT)
        glDisable(GL_LIGHTING)
        glClipPlane(GL_CLIP_PLANE1, (0.0, 0.0, 1.0, 0.0))
        glEnable(GL_CLIP_PLANE1)
        glColor3f(1.0, 0.3, 0.3)
        glPointSize(2.0)
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
        glEnable(GL_POLYGON_OFFSET_POINT)
        glPolygonOffset(0.0, -4.0)
        glEnable(GL_CULL_FACE)
        glCallList(model)
        glDisable(GL_CLIP_PLANE1)
        glPopAttrib()
        glDisable(GL_CLIP_PLANE0)
    glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle = (angle + 7.0) % 360.0
    glutPostRedisplay()


def key(k, x, y):
    global wireframe, clipping, backdrop
    if k == b"w":
        wireframe = not wireframe
    elif k == b"c":
        clipping = not clipping
    elif k == b"p":
        backdrop = not backdrop
    elif k == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(width) / float(height), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def init():
    glClearColor(0.08, 0.08, 0.12, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 4.0, 3.0, 0.0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.85, 0.55, 0.2, 1.0))
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, (0.2, 0.45, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glEnable(GL_NORMALIZE)
    build_model()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowPosition(0, 0)
glutInitWindowSize(320, 240)
glutCreateWindow(b"Cutaway")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(key)
glutIdleFunc(idle)
glutMainLoop()
