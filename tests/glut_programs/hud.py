# frames: 3
# keys: <NONE>r<RIGHT>
"""A lit torus under a heads-up display, as PyOpenGL GLUT programs draw one: bitmap
text in several fonts placed with glRasterPos2i in an orthographic overlay and with
glWindowPos2i, a stroke-font label, a glDrawPixels icon (zoomed, and mirrored with a
negative zoom), a frame counter right-aligned with glutBitmapWidth, and the
icon copied with glCopyPixels.  'r' toggles the rotation axis, the arrows turn it."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 320, 240
angle = 30.0
axis = (0.0, 1.0, 0.0)
frame = 0


def make_icon():
    # a 16x8 RGBA gradient with a dark border, rows bottom first, 4-byte aligned rows
    data = bytearray()
    for y in range(8):
        for x in range(16):
            border = x in (0, 15) or y in (0, 7)
            data += bytes((20, 20, 60, 255) if border else (16 * x, 255 - 30 * y, 128, 255))
    return bytes(data)


ICON = make_icon()


def init():
    glClearColor(0.1, 0.12, 0.2, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def text(x, y, font, string):
    glRasterPos2i(x, y)
    for ch in string:
        glutBitmapCharacter(font, ord(ch))


def overlay():
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, HEIGHT)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)

    glColor3f(1.0, 1.0, 0.3)
    text(10, HEIGHT - 22, GLUT_BITMAP_HELVETICA_18, "Torus HUD")
    glColor3f(0.8, 0.9, 1.0)
    text(10, HEIGHT - 40, GLUT_BITMAP_9_BY_15, "angle %5.1f" % angle)
    text(10, HEIGHT - 56, GLUT_BITMAP_8_BY_13, "axis %s" % ("y" if axis[1] else "x"))
    glColor3f(0.6, 1.0, 0.6)
    text(10, 12, GLUT_BITMAP_TIMES_ROMAN_24, "Times 24")
    glColor3f(1.0, 0.6, 0.6)
    text(140, 12, GLUT_BITMAP_HELVETICA_12, "Helvetica 12")
    text(140, 28, GLUT_BITMAP_HELVETICA_10, "Helvetica 10")
    text(240, 28, GLUT_BITMAP_TIMES_ROMAN_10, "Times 10")

    label = b"frame %d" % frame
    glColor3f(1.0, 1.0, 1.0)
    width = sum(glutBitmapWidth(GLUT_BITMAP_9_BY_15, c) for c in label)
    glWindowPos2i(WIDTH - 8 - width, HEIGHT - 20)
    glutBitmapString(GLUT_BITMAP_9_BY_15, label)

    # a stroke label, scaled down to about 20 pixels
    glColor3f(0.3, 0.9, 1.0)
    glLineWidth(2.0)
    glPushMatrix()
    glTranslatef(190.0, 200.0, 0.0)
    glScalef(0.12, 0.12, 0.12)
    glutStrokeString(GLUT_STROKE_ROMAN, b"Stroke")
    glPopMatrix()
    glLineWidth(1.0)

    glRasterPos2i(WIDTH - 60, 50)
    glPixelZoom(3.0, 2.0)
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, ICON)
    glRasterPos2i(WIDTH - 12, 110)
    glPixelZoom(-2.0, 1.0)
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, ICON)
    glPixelZoom(1.0, 1.0)
    glRasterPos2i(WIDTH - 60, 124)
    glCopyPixels(WIDTH - 60, 50, 48, 16, GL_COLOR)

    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glPopMatrix()


def display():
    global frame
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glPushMatrix()
    glRotatef(angle, *axis)
    glutSolidTorus(0.4, 1.0, 24, 32)
    glPopMatrix()
    # a label at a 3D point: the lit raster colour, hidden by the torus where it is behind
    glColor3f(1.0, 1.0, 1.0)
    glRasterPos3f(-0.2, 0.0, 0.0)
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, b"centre")
    overlay()
    glutSwapBuffers()
    frame += 1


def keyboard(key, x, y):
    global axis
    if key == b"r":
        axis = (1.0, 0.0, 0.0) if axis[1] else (0.0, 1.0, 0.0)
    elif key == b"\x1b":
        sys.exit(0)


def special(key, x, y):
    global angle
    if key == GLUT_KEY_RIGHT:
        angle += 15.0
    elif key == GLUT_KEY_LEFT:
        angle -= 15.0


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(WIDTH, HEIGHT)
    glutCreateWindow(b"HUD")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    glutMainLoop()


main()
