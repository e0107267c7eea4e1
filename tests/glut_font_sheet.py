# frames: 9
"""Every character of every GLUT font, one font a frame, and their metrics printed as
JSON lines: a PyOpenGL GLUT program that tests/test_glut_fonts.py runs on real freeglut
and again with glfixed's imports.  Frames 0-6: the bitmap fonts, characters 1-255 with
glutBitmapCharacter (newlines by glRasterPos) and a glutBitmapString with newlines;
frames 7-8: the stroke fonts, characters 32-127 scaled down, and a glutStrokeString."""

import ctypes
import json
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 480, 360
BITMAP_FONTS = ["GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
                "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12",
                "GLUT_BITMAP_HELVETICA_18"]
STROKE_FONTS = ["GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN"]
SAMPLE = b"Hello, GLUT!\nglyphs & metrics\n\n~{}|"
frame = 0

if "glutStrokeWidthf" not in globals():  # PyOpenGL does not wrap freeglut's float metrics
    from OpenGL.platform import PLATFORM

    _freeglut = PLATFORM.GLUT
    for _name, _args in (("glutStrokeWidthf", (ctypes.c_void_p, ctypes.c_int)),
                         ("glutStrokeLengthf", (ctypes.c_void_p, ctypes.c_char_p))):
        _fn = getattr(_freeglut, _name)
        _fn.restype, _fn.argtypes = ctypes.c_float, _args
    glutStrokeWidthf = lambda font, c: _freeglut.glutStrokeWidthf(font.value, c)  # noqa: E731
    glutStrokeLengthf = lambda font, s: _freeglut.glutStrokeLengthf(font.value, s)  # noqa: E731


def c_string(data):
    return (ctypes.c_ubyte * (len(data) + 1))(*data, 0)


def metrics(name):
    font = globals()[name]
    if name.startswith("GLUT_BITMAP"):
        return {"font": name, "height": glutBitmapHeight(font),
                "widths": [glutBitmapWidth(font, c) for c in range(-1, 258)],
                "length": glutBitmapLength(font, c_string(SAMPLE))}
    return {"font": name, "height": round(float(glutStrokeHeight(font)), 4),
            "widths": [glutStrokeWidth(font, c) for c in range(-1, 130)],
            "widthsf": [round(float(glutStrokeWidthf(font, c)), 4) for c in range(-1, 130)],
            "length": glutStrokeLength(font, c_string(SAMPLE)),
            "lengthf": round(float(glutStrokeLengthf(font, SAMPLE)), 3)}


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, w, 0, h)
    glMatrixMode(GL_MODELVIEW)


def display():
    global frame
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 1.0)
    if frame < len(BITMAP_FONTS):
        name = BITMAP_FONTS[frame]
        font = globals()[name]
        height = glutBitmapHeight(font)
        for c in range(1, 256):
            if (c - 1) % 32 == 0:
                glRasterPos2i(4, HEIGHT - height * (1 + (c - 1) // 32))
            glutBitmapCharacter(font, c)
        glColor3f(1.0, 0.8, 0.2)
        glRasterPos2f(4.0, 4.0 + 3 * height)
        glutBitmapString(font, SAMPLE)
    else:
        name = STROKE_FONTS[frame - len(BITMAP_FONTS)]
        font = globals()[name]
        for c in range(32, 128):
            if c % 16 == 0:
                glLoadIdentity()
                glTranslatef(4.0, HEIGHT - 30.0 * (1 + (c - 32) // 16), 0.0)
                glScalef(0.15, 0.15, 0.15)
            glutStrokeCharacter(font, c)
        glLoadIdentity()
        glTranslatef(4.0, 60.0, 0.0)
        glScalef(0.1, 0.1, 0.1)
        glColor3f(1.0, 0.8, 0.2)
        glutStrokeString(font, SAMPLE)
    print(json.dumps(metrics(name)))
    sys.stdout.flush()
    frame += 1
    glFlush()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
    glutInitWindowSize(WIDTH, HEIGHT)
    glutCreateWindow(b"fonts")
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


main()
