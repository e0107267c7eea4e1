# frames: 3
# keys: <NONE><LEFT>r
"""A planar mirror with the stencil buffer, the way the classic reflection demos do it:
the floor is drawn into the stencil buffer only (colour and depth writes off), the
object is drawn mirrored through the floor plane where the stencil says floor, then the
checkered floor is blended over the reflection and the object drawn for real.  The
arrow keys turn the view, r toggles the reflection, an idle callback spins the object."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 20.0
view_y = 30.0
reflect = True
checker = 0
LIGHT = (2.0, 5.0, 3.0, 0.0)


def make_checker():
    size = 32
    texels = bytearray()
    for j in range(size):
        for i in range(size):
            light = ((i // 4) + (j // 4)) % 2 == 0
            texels += bytes((230, 230, 220) if light else (60, 70, 120))
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(texels))
    return name


def floor():
    """The mirror: a square at y = 0, as triangles, counter-clockwise seen from above."""
    corners = ((-3.0, 3.0), (3.0, 3.0), (3.0, -3.0), (-3.0, -3.0))
    glNormal3f(0.0, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    for k in (0, 1, 2, 0, 2, 3):
        x, z = corners[k]
        glTexCoord2f((x + 3.0) / 3.0, (z + 3.0) / 3.0)
        glVertex3f(x, 0.0, z)
    glEnd()


def thing():
    glPushMatrix()
    glTranslatef(0.0, 1.3, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    glutSolidTeapot(1.0)
    glTranslatef(0.0, 0.0, 1.6)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.2, 0.7, 0.3, 1.0))
    glutSolidSphere(0.35, 20, 12)
    glPopMatrix()


def display():
    glClearColor(0.15, 0.15, 0.2, 1.0)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 3.2, 6.5, 0.0, 0.4, 0.0, 0.0, 1.0, 0.0)
    glRotatef(view_y, 0.0, 1.0, 0.0)

    if reflect:
        # 1. the floor into the stencil buffer only
        glDisable(GL_LIGHTING)
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        glDepthMask(GL_FALSE)
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(GL_ALWAYS, 1, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
        floor()
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        glDepthMask(GL_TRUE)

        # 2. the reflection, where the floor is
        glStencilFunc(GL_EQUAL, 1, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glPushMatrix()
        glScalef(1.0, -1.0, 1.0)
        glFrontFace(GL_CW)  # the mirror turns the winding around (for culling and two-sided lighting)
        glEnable(GL_LIGHTING)
        glLightfv(GL_LIGHT0, GL_POSITION, LIGHT)
        thing()
        glFrontFace(GL_CCW)
        glPopMatrix()
        glDisable(GL_STENCIL_TEST)

    # 3. the floor, translucent over the reflection
    glLightfv(GL_LIGHT0, GL_POSITION, LIGHT)
    glDisable(GL_LIGHTING)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor4f(1.0, 1.0, 1.0, 0.45)
    floor()
    glDisable(GL_TEXTURE_2D)
    glDisable(GL_BLEND)

    # 4. the object itself
    glEnable(GL_LIGHTING)
    thing()
    glutSwapBuffers()


def idle():
    global angle
    angle = (angle + 12.0) % 360.0
    glutPostRedisplay()


def special(key, x, y):
    global view_y
    if key == GLUT_KEY_LEFT:
        view_y -= 15.0
    elif key == GLUT_KEY_RIGHT:
        view_y += 15.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global reflect
    if key == b"r":
        reflect = not reflect
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / max(height, 1), 1.0, 40.0)
    glMatrixMode(GL_MODELVIEW)


def init():
    global checker
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_NORMALIZE)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    checker = make_checker()
    print("stencil", glGetIntegerv(GL_STENCIL_BITS), "samples", glGetIntegerv(GL_SAMPLES))


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(320, 240)
glutCreateWindow(b"Stencil reflection")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutIdleFunc(idle)
glutMainLoop()
