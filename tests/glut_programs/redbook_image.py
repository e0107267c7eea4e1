# frames: 4
# keys: <NONE><CLICK:150,60>z<CLICK:40,150>
"""Red Book example 8-4 (image.c) in PyOpenGL: a checkerboard image made with numpy and
drawn with glDrawPixels at the lower left; a click copies it with glCopyPixels to the
mouse position (the copies are kept and redrawn, as the driver redisplays every frame),
'z' raises glPixelZoom for later copies and adds a mirrored (negative-zoom) half image,
and a GL_LUMINANCE ramp is drawn with glPixelTransferf scaling its red."""

import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

checkImageWidth = 64
checkImageHeight = 64
checkImage = None
zoomFactor = 1.0
height = 0
copies = []
mirrored = False


def makeCheckImage():
    i = np.arange(checkImageHeight)[:, None]
    j = np.arange(checkImageWidth)[None, :]
    c = np.where(((i & 0x8) == 0) ^ ((j & 0x8) == 0), 255, 0).astype(np.uint8)
    image = np.zeros((checkImageHeight, checkImageWidth, 3), np.uint8)
    image[..., 0] = c
    image[..., 1] = c
    image[..., 2] = np.where(c == 0, 128, 255)
    return image


def init():
    global checkImage
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    checkImage = makeCheckImage()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glRasterPos2i(0, 0)
    glDrawPixels(checkImageWidth, checkImageHeight, GL_RGB, GL_UNSIGNED_BYTE, checkImage)
    ramp = bytes(range(0, 256, 4)) * 8
    glRasterPos2i(180, 10)
    glPixelTransferf(GL_RED_SCALE, 0.5)
    glDrawPixels(64, 8, GL_LUMINANCE, GL_UNSIGNED_BYTE, ramp)
    glPixelTransferf(GL_RED_SCALE, 1.0)
    for x, y, zoom in copies:
        glRasterPos2i(x, y)
        glPixelZoom(zoom, zoom)
        glCopyPixels(0, 0, checkImageWidth, checkImageHeight, GL_COLOR)
    glPixelZoom(1.0, 1.0)
    if mirrored:
        glRasterPos2i(250, 120)
        glPixelZoom(-1.0, 1.0)
        glDrawPixels(checkImageWidth, 32, GL_RGB, GL_UNSIGNED_BYTE, checkImage)
        glPixelZoom(1.0, 1.0)
    glFlush()


def reshape(w, h):
    global height
    glViewport(0, 0, w, h)
    height = h
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def motion(x, y):
    screeny = height - y
    copies.append((x, screeny, zoomFactor))
    glutPostRedisplay()


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        motion(x, y)


def keyboard(key, x, y):
    global zoomFactor, mirrored
    if key in (b'z', b'Z'):
        zoomFactor += 0.5
        if zoomFactor >= 3.0:
            zoomFactor = 3.0
        mirrored = True
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 256)
glutCreateWindow(b"image")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutMainLoop()
