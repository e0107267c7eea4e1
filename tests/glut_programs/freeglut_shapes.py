# frames: 3
# keys: <NONE>+-
"""freeglut's shapes demo in PyOpenGL: every GLUT solid and wire object (cube, sphere,
cone, torus, dodecahedron, octahedron, tetrahedron, icosahedron, rhombic dodecahedron,
Sierpinski sponge, cylinder, teapot) in a lit grid, spun by a glutTimerFunc clock that
reads glutGet(GLUT_ELAPSED_TIME); '+' and '-' change the slices and stacks."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

slices = 16
stacks = 16
angle = 0.0

light_ambient = [0.0, 0.0, 0.0, 1.0]
light_diffuse = [1.0, 1.0, 1.0, 1.0]
light_specular = [1.0, 1.0, 1.0, 1.0]
light_position = [2.0, 5.0, 5.0, 0.0]
mat_ambient = [0.7, 0.7, 0.7, 1.0]
mat_diffuse = [0.8, 0.8, 0.8, 1.0]
mat_specular = [1.0, 1.0, 1.0, 1.0]
high_shininess = [100.0]


def resize(width, height):
    ar = float(width) / float(height)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-ar, ar, -1.0, 1.0, 2.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def place(x, y, solid, wire):
    a = angle
    glPushMatrix()
    glTranslated(x, y + 1.2, -6)
    glRotated(60, 1, 0, 0)
    glRotated(a, 0, 0, 1)
    solid()
    glPopMatrix()
    glPushMatrix()
    glTranslated(x, y - 1.2, -6)
    glRotated(60, 1, 0, 0)
    glRotated(a, 0, 0, 1)
    wire()
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3d(1, 0, 0)
    place(-2.4, 0, lambda: glutSolidSphere(0.5, slices, stacks), lambda: glutWireSphere(0.5, slices, stacks))
    glColor3d(1, 1, 0)
    place(-1.2, 0, lambda: glutSolidCone(0.5, 1, slices, stacks), lambda: glutWireCone(0.5, 1, slices, stacks))
    glColor3d(0, 1, 0)
    place(0, 0, lambda: glutSolidTorus(0.2, 0.4, slices, stacks), lambda: glutWireTorus(0.2, 0.4, slices, stacks))
    glColor3d(0, 1, 1)
    place(1.2, 0, lambda: glutSolidCylinder(0.4, 0.8, slices, stacks),
          lambda: glutWireCylinder(0.4, 0.8, slices, stacks))
    glColor3d(0, 0, 1)
    place(2.4, 0, lambda: glutSolidTeapot(0.4), lambda: glutWireTeapot(0.4))
    glColor3d(1, 0, 1)
    glPushMatrix()
    glTranslated(-2.4, -3.0, -6)
    glScaled(0.35, 0.35, 0.35)
    glRotated(angle, 1, 1, 0)
    glutSolidDodecahedron()
    glPopMatrix()
    glPushMatrix()
    glTranslated(-1.2, -3.0, -6)
    glScaled(0.5, 0.5, 0.5)
    glRotated(angle, 1, 1, 0)
    glutWireOctahedron()
    glPopMatrix()
    glPushMatrix()
    glTranslated(0.0, -3.0, -6)
    glScaled(0.6, 0.6, 0.6)
    glRotated(angle, 1, 1, 0)
    glutSolidTetrahedron()
    glPopMatrix()
    glPushMatrix()
    glTranslated(1.2, -3.0, -6)
    glScaled(0.5, 0.5, 0.5)
    glRotated(angle, 1, 1, 0)
    glutSolidIcosahedron()
    glPopMatrix()
    glPushMatrix()
    glTranslated(2.4, -3.0, -6)
    glScaled(0.4, 0.4, 0.4)
    glRotated(angle, 1, 1, 0)
    glutSolidRhombicDodecahedron()
    glPopMatrix()
    glPushMatrix()
    glTranslated(0.0, 3.0, -6)
    glRotated(angle, 1, 1, 0)
    glutSolidSierpinskiSponge(3, (0.0, 0.0, 0.0), 0.6)
    glPopMatrix()
    glPushMatrix()
    glTranslated(1.8, 3.0, -6)
    glRotated(angle, 0, 1, 1)
    glutWireCube(0.7)
    glPopMatrix()
    glutSwapBuffers()


def key(key, x, y):
    global slices, stacks
    if key in (b'\x1b', b'q'):
        sys.exit(0)
    elif key == b'+':
        slices += 1
        stacks += 1
    elif key == b'-':
        if slices > 3 and stacks > 3:
            slices -= 3
            stacks -= 3
    glutPostRedisplay()


def timer(value):
    global angle
    angle = glutGet(GLUT_ELAPSED_TIME) / 1000.0 * 90.0 + 20.0
    glutPostRedisplay()
    glutTimerFunc(16, timer, value + 1)


glutInit(sys.argv)
glutInitWindowSize(320, 320)
glutInitWindowPosition(40, 40)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutCreateWindow("FreeGLUT Shapes")
glutReshapeFunc(resize)
glutDisplayFunc(display)
glutKeyboardFunc(key)
glutTimerFunc(0, timer, 0)
glClearColor(1, 1, 1, 1)
glEnable(GL_CULL_FACE)
glCullFace(GL_BACK)
glEnable(GL_DEPTH_TEST)
glDepthFunc(GL_LESS)
glEnable(GL_LIGHT0)
glEnable(GL_NORMALIZE)
glEnable(GL_COLOR_MATERIAL)
glEnable(GL_LIGHTING)
glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient)
glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse)
glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular)
glLightfv(GL_LIGHT0, GL_POSITION, light_position)
glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient)
glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse)
glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
glMaterialfv(GL_FRONT, GL_SHININESS, high_shininess)
glutMainLoop()
