"""Full-scene antialiasing in the accumulation buffer, as the Red Book's accpersp.c does it.

The scene is drawn eight times, each time through a perspective projection moved by a
fraction of a pixel (the Red Book's jitter table), and glAccum averages the eight
pictures: edges come out with the colour of the share of the pixel each object covers.
The window asks for an accumulation buffer with GLUT_ACCUM; glfixed keeps it in float32,
so the average has no rounding but the final one.  Run it in a window, or headless:

    GLFIXED_GLUT=headless python examples/accum_antialias.py   # writes out/accum_antialias_000.png
"""

import math

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403

# the Red Book's jitter.h: eight sample positions in the pixel, in pixels
J8 = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540), (-0.414498, -0.192829),
      (-0.183790, 0.082102), (-0.079263, -0.317383), (0.102254, 0.299133), (0.164216, -0.054399))


def acc_frustum(left, right, bottom, top, near, far, pixdx, pixdy, eyedx=0.0, eyedy=0.0, focus=1.0):
    """glFrustum moved by (pixdx, pixdy) pixels, the eye by (eyedx, eyedy) in the focal plane."""
    viewport = glGetIntegerv(GL_VIEWPORT)
    dx = -(pixdx * (right - left) / viewport[2] + eyedx * near / focus)
    dy = -(pixdy * (top - bottom) / viewport[3] + eyedy * near / focus)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-eyedx, -eyedy, 0.0)


def acc_perspective(fovy, aspect, near, far, pixdx, pixdy, eyedx=0.0, eyedy=0.0, focus=1.0):
    top = near * math.tan(math.radians(fovy) / 2.0)
    acc_frustum(-top * aspect, top * aspect, -top, top, near, far, pixdx, pixdy, eyedx, eyedy, focus)


def init():
    glMaterialfv(GL_FRONT, GL_AMBIENT, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 10.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)


def objects():
    glPushMatrix()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    for (x, y, z), colour, draw in (
        ((-0.80, 0.35, 0.0), (0.7, 0.7, 0.0, 1.0), lambda: (glRotatef(100.0, 1.0, 0.0, 0.0), glutSolidTorus(0.275, 0.85, 16, 16))),
        ((-0.75, -0.50, 0.0), (0.0, 0.7, 0.7, 1.0), lambda: (glRotatef(45.0, 0.0, 0.0, 1.0), glRotatef(45.0, 1.0, 0.0, 0.0), glutSolidCube(1.5))),
        ((0.75, 0.60, 0.0), (0.7, 0.0, 0.7, 1.0), lambda: (glRotatef(30.0, 1.0, 0.0, 0.0), glutSolidSphere(1.0, 16, 16))),
        ((0.70, -0.90, 0.25), (0.7, 0.4, 0.4, 1.0), glutSolidOctahedron),
    ):
        glPushMatrix()
        glTranslatef(x, y, z)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, colour)
        draw()
        glPopMatrix()
    glPopMatrix()


def display():
    viewport = glGetIntegerv(GL_VIEWPORT)
    glClear(GL_ACCUM_BUFFER_BIT)
    for dx, dy in J8:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        acc_perspective(50.0, viewport[2] / viewport[3], 1.0, 15.0, dx, dy)
        objects()
        glAccum(GL_ACCUM, 1.0 / len(J8))
    glAccum(GL_RETURN, 1.0)
    glFlush()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH)
    glutInitWindowSize(320, 320)
    glutCreateWindow(b"accumulation antialiasing")
    init()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
