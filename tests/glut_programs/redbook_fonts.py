# frames: 2
# keys: <NONE>s
"""Red Book examples 8-1 (drawf.c), 8-2 (font.c, rasterfont) and GLUT stroke text in
PyOpenGL: an 'F' bitmap drawn three times with glBitmap advancing the raster position,
a font of display lists built from glBitmap glyphs (glGenLists(128), glListBase, glCallLists
of bytes), and 's' adds a GLUT stroke-font caption scaled and rotated, in two fonts."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rasters = bytes([
    0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00,
    0xff, 0x00, 0xff, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00,
    0xff, 0xc0, 0xff, 0xc0])

# a 5x7 font for the few letters used, rows bottom first
GLYPHS = {
    'A': [0x88, 0x88, 0xf8, 0x88, 0x88, 0x50, 0x20],
    'B': [0xf0, 0x88, 0x88, 0xf0, 0x88, 0x88, 0xf0],
    'C': [0x70, 0x88, 0x80, 0x80, 0x80, 0x88, 0x70],
    'E': [0xf8, 0x80, 0x80, 0xf0, 0x80, 0x80, 0xf8],
    'L': [0xf8, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80],
    'O': [0x70, 0x88, 0x88, 0x88, 0x88, 0x88, 0x70],
    'R': [0x88, 0x90, 0xa0, 0xf0, 0x88, 0x88, 0xf0],
    'T': [0x20, 0x20, 0x20, 0x20, 0x20, 0x20, 0xf8],
    'D': [0xf0, 0x88, 0x88, 0x88, 0x88, 0x88, 0xf0],
    ' ': [0, 0, 0, 0, 0, 0, 0],
}
fontOffset = 0
stroke = False


def makeRasterFont():
    global fontOffset
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    fontOffset = glGenLists(128)
    for ch, rows in GLYPHS.items():
        glNewList(fontOffset + ord(ch), GL_COMPILE)
        glBitmap(8, 7, 0.0, 0.0, 8.0, 0.0, bytes(rows))
        glEndList()


def printString(s):
    glPushAttrib(GL_LIST_BIT)
    glListBase(fontOffset)
    glCallLists(len(s), GL_UNSIGNED_BYTE, s.encode("ascii"))
    glPopAttrib()


def init():
    glClearColor(0.0, 0.0, 0.2, 0.0)
    glShadeModel(GL_FLAT)
    makeRasterFont()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glRasterPos2i(20, 20)
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, rasters)
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, rasters)
    glColor3f(1.0, 0.5, 0.0)
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, rasters)

    glColor3f(0.4, 1.0, 0.4)
    glRasterPos2i(20, 60)
    printString("ABCDE")
    glRasterPos2i(20, 40)
    printString("BOLD TREE")
    glRasterPos2f(120.5, 20.5)
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, b"glut 12")

    if stroke:
        glPushMatrix()
        glTranslatef(20.0, 100.0, 0.0)
        glScalef(0.2, 0.2, 0.2)
        glColor3f(1.0, 1.0, 0.3)
        for ch in "Roman":
            glutStrokeCharacter(GLUT_STROKE_ROMAN, ord(ch))
        glPopMatrix()
        glPushMatrix()
        glTranslatef(40.0, 150.0, 0.0)
        glRotatef(-10.0, 0.0, 0.0, 1.0)
        glScalef(0.15, 0.25, 1.0)
        glLineWidth(2.0)
        glColor3f(0.3, 0.9, 1.0)
        glutStrokeString(GLUT_STROKE_MONO_ROMAN, b"Mono!")
        glLineWidth(1.0)
        glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, w, 0, h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global stroke
    if key == b's':
        stroke = True
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 200)
glutCreateWindow(b"fonts")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
