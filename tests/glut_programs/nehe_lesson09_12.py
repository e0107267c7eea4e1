# frames: 5
# keys: <NONE>t<NONE>w<NONE>
"""NeHe lessons 9, 11 and 12 in their PyOpenGL form: lesson 9's twinkling stars (a
radial-falloff star texture made with numpy, additive blending, per-star colours from a
seeded generator, spinning in the idle callback); 't' toggles twinkle; 'w' moves on to
lesson 11's waving flag (a 45x45 grid of points in a numpy array, textured quads drawn
with glPolygonMode(GL_BACK, GL_FILL) / (GL_FRONT, GL_LINE), its striped texture from a
list of ints) and lesson 12's lit boxes built with two display lists (glGenLists(2),
box and top), side by side in two viewports."""

import math
import random
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

window = 0
twinkle = False
lesson = 9
num = 25
stars = []
zoom = -15.0
tilt = 90.0
spin = 0.0
texture = 0
flag_texture = 0
points = np.zeros((45, 45, 3), np.float32)
wiggle_count = 0
xrot = yrot = zrot = 0.0
box = top = 0
boxcol = [[1.0, 0.0, 0.0], [1.0, 0.5, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 1.0]]
topcol = [[.5, 0.0, 0.0], [0.5, 0.25, 0.0], [0.5, 0.5, 0.0], [0.0, 0.5, 0.0], [0.0, 0.5, 0.5]]


class Star:
    def __init__(self, r, g, b, dist, angle):
        self.r, self.g, self.b, self.dist, self.angle = r, g, b, dist, angle


def LoadTextures():
    global texture, flag_texture
    size = 32
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32)
    d = np.sqrt((xx - 15.5) ** 2 + (yy - 15.5) ** 2) / 16.0
    lum = np.clip(1.0 - d, 0.0, 1.0) ** 2
    image = np.empty((size, size, 3), np.uint8)
    image[..., 0] = (lum * 255).astype(np.uint8)
    image[..., 1] = (lum * 230).astype(np.uint8)
    image[..., 2] = (lum * 200).astype(np.uint8)
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    # the flag: blue and white stripes with a red canton, as a flat list of ints
    flag = []
    for y in range(32):
        for x in range(32):
            if x < 12 and y >= 20:
                flag += [200, 30, 40]
            elif (y // 4) % 2:
                flag += [240, 240, 255]
            else:
                flag += [30, 60, 180]
    flag_texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, flag_texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(flag))


def BuildLists():
    global box, top
    box = glGenLists(2)
    glNewList(box, GL_COMPILE)
    glBegin(GL_QUADS)
    glNormal3f(0.0, -1.0, 0.0)
    glVertex3f(-1.0, -1.0, -1.0); glVertex3f(1.0, -1.0, -1.0)
    glVertex3f(1.0, -1.0, 1.0); glVertex3f(-1.0, -1.0, 1.0)
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(-1.0, -1.0, 1.0); glVertex3f(1.0, -1.0, 1.0)
    glVertex3f(1.0, 1.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    glNormal3f(0.0, 0.0, -1.0)
    glVertex3f(-1.0, -1.0, -1.0); glVertex3f(-1.0, 1.0, -1.0)
    glVertex3f(1.0, 1.0, -1.0); glVertex3f(1.0, -1.0, -1.0)
    glNormal3f(1.0, 0.0, 0.0)
    glVertex3f(1.0, -1.0, -1.0); glVertex3f(1.0, 1.0, -1.0)
    glVertex3f(1.0, 1.0, 1.0); glVertex3f(1.0, -1.0, 1.0)
    glNormal3f(-1.0, 0.0, 0.0)
    glVertex3f(-1.0, -1.0, -1.0); glVertex3f(-1.0, -1.0, 1.0)
    glVertex3f(-1.0, 1.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glEnd()
    glEndList()
    top = box + 1
    glNewList(top, GL_COMPILE)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    glVertex3f(-1.0, 1.0, -1.0); glVertex3f(-1.0, 1.0, 1.0)
    glVertex3f(1.0, 1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glEnd()
    glEndList()


def InitGL(Width, Height):
    LoadTextures()
    BuildLists()
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glEnable(GL_BLEND)
    rng = random.Random(9)
    for loop in range(num):
        stars.append(Star(rng.randrange(256), rng.randrange(256), rng.randrange(256),
                          (float(loop) / num) * 5.0, 0.0))
    for x in range(45):
        for y in range(45):
            points[x][y][0] = float((x / 5.0) - 4.5)
            points[x][y][1] = float((y / 5.0) - 4.5)
            points[x][y][2] = float(math.sin((((x / 5.0) * 40.0) / 360.0) * math.pi * 2.0))
    ReSizeGLScene(Width, Height)


def ReSizeGLScene(Width, Height):
    if Height == 0:
        Height = 1
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def DrawStars():
    global spin
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, texture)
    for loop, star in enumerate(stars):
        glLoadIdentity()
        glTranslatef(0.0, 0.0, zoom)
        glRotatef(tilt, 1.0, 0.0, 0.0)
        glRotatef(star.angle, 0.0, 1.0, 0.0)
        glTranslatef(star.dist, 0.0, 0.0)
        glRotatef(-star.angle, 0.0, 1.0, 0.0)
        glRotatef(-tilt, 1.0, 0.0, 0.0)
        if twinkle:
            other = stars[num - loop - 1]
            glColor4ub(other.r, other.g, other.b, 255)
            glBegin(GL_QUADS)
            glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 0.0)
            glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
            glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
            glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 0.0)
            glEnd()
        glRotatef(spin, 0.0, 0.0, 1.0)
        glColor4ub(star.r, star.g, star.b, 255)
        glBegin(GL_QUADS)
        glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 0.0)
        glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
        glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
        glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 0.0)
        glEnd()
        spin += 0.01
        star.angle += float(loop) / num
        star.dist -= 0.01
        if star.dist < 0.0:
            star.dist += 5.0


def DrawFlag():
    global wiggle_count, xrot, yrot, zrot
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -12.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glRotatef(zrot, 0.0, 0.0, 1.0)
    glBindTexture(GL_TEXTURE_2D, flag_texture)
    glBegin(GL_QUADS)
    for x in range(44):
        for y in range(44):
            float_x = float(x) / 44.0
            float_y = float(y) / 44.0
            float_xb = float(x + 1) / 44.0
            float_yb = float(y + 1) / 44.0
            glTexCoord2f(float_x, float_y)
            glVertex3f(points[x][y][0], points[x][y][1], points[x][y][2])
            glTexCoord2f(float_x, float_yb)
            glVertex3f(points[x][y + 1][0], points[x][y + 1][1], points[x][y + 1][2])
            glTexCoord2f(float_xb, float_yb)
            glVertex3fv(points[x + 1][y + 1])
            glTexCoord2f(float_xb, float_y)
            glVertex3fv(points[x + 1][y])
    glEnd()
    if wiggle_count == 2:
        for y in range(45):
            hold = points[0][y][2]
            for x in range(44):
                points[x][y][2] = points[x + 1][y][2]
            points[44][y][2] = hold
        wiggle_count = 0
    wiggle_count += 1
    xrot += 0.3
    yrot += 0.2
    zrot += 0.4


def DrawGLScene():
    if lesson == 9:
        DrawStars()
    else:
        glViewport(0, 0, 160, 240)
        DrawFlag()
        glViewport(160, 0, 160, 240)
        glEnable(GL_LIGHTING)
        DrawBoxes()
        glDisable(GL_LIGHTING)
        glViewport(0, 0, 320, 240)
    glutSwapBuffers()


def DrawBoxes():
    glDisable(GL_TEXTURE_2D)
    for yloop in range(1, 4):
        for xloop in range(yloop):
            glLoadIdentity()
            glTranslatef(1.4 + (float(xloop) * 2.8) - (float(yloop) * 1.4),
                         ((6.0 - float(yloop)) * 2.4) - 7.0, -20.0)
            glRotatef(45.0 - (2.0 * yloop) + xrot, 1.0, 0.0, 0.0)
            glRotatef(45.0 + yrot, 0.0, 1.0, 0.0)
            glColor3fv(boxcol[yloop - 1])
            glCallList(box)
            glColor3fv(topcol[yloop - 1])
            glCallList(top)
    glEnable(GL_TEXTURE_2D)


def keyPressed(key, x, y):
    global twinkle, lesson
    if key == b'\x1b':
        sys.exit()
    elif key in (b't', b'T'):
        twinkle = not twinkle
    elif key in (b'w', b'W'):
        lesson = 11
        glDisable(GL_BLEND)
        glEnable(GL_DEPTH_TEST)
        glDepthFunc(GL_LEQUAL)
        glPolygonMode(GL_BACK, GL_FILL)
        glPolygonMode(GL_FRONT, GL_LINE)
        glEnable(GL_LIGHT0)
        glEnable(GL_COLOR_MATERIAL)
        glColor3f(1.0, 1.0, 1.0)


def main():
    global window
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutInitWindowPosition(0, 0)
    window = glutCreateWindow("NeHe lessons 9-12")
    glutDisplayFunc(DrawGLScene)
    glutIdleFunc(DrawGLScene)
    glutReshapeFunc(ReSizeGLScene)
    glutKeyboardFunc(keyPressed)
    InitGL(320, 240)
    glutMainLoop()


main()
