# frames: 6
# keys: <NONE>g<SPACE>g<SPACE>l
"""NeHe lessons 16 (fog) and 18 (quadrics) in their PyOpenGL form: a textured, lit
quadric (gluNewQuadric, gluQuadricNormals(GLU_SMOOTH), gluQuadricTexture(GL_TRUE)) in fog
whose mode 'g' cycles (GL_EXP, GL_EXP2, GL_LINEAR, with glFogfv from a list and
glHint(GL_FOG_HINT, GL_DONT_CARE)); space steps through lesson 18's objects: cube,
cylinder, disk, sphere, cone, partial disk; 'l' toggles the light."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot = yrot = 0.0
xspeed, yspeed = 2.0, 3.0
z = -5.0
light = True
LightAmbient = (0.5, 0.5, 0.5, 1.0)
LightDiffuse = (1.0, 1.0, 1.0, 1.0)
LightPosition = (0.0, 0.0, 2.0, 1.0)
fogMode = [GL_EXP, GL_EXP2, GL_LINEAR]
fogfilter = 0
fogColor = [0.5, 0.5, 0.5, 1.0]
quadratic = None
obj = 1
p1 = 0
p2 = 1
texture = 0


def LoadTextures():
    global texture
    data = bytearray()
    for y in range(64):
        for x in range(64):
            v = 255 if ((x // 16) + (y // 16)) % 2 else 96
            data += bytes((v, (x * 4) & 0xFF, 255 - v // 2))
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, bytes(data))


def InitGL(Width, Height):
    global quadratic
    LoadTextures()
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.5, 0.5, 0.5, 1.0)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glLightfv(GL_LIGHT1, GL_AMBIENT, LightAmbient)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, LightDiffuse)
    glLightfv(GL_LIGHT1, GL_POSITION, LightPosition)
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    glFogi(GL_FOG_MODE, fogMode[fogfilter])
    glFogfv(GL_FOG_COLOR, fogColor)
    glFogf(GL_FOG_DENSITY, 0.35)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glEnable(GL_FOG)
    quadratic = gluNewQuadric()
    gluQuadricNormals(quadratic, GLU_SMOOTH)
    gluQuadricTexture(quadratic, GL_TRUE)


def ReSizeGLScene(Width, Height):
    if Height == 0:
        Height = 1
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def glDrawCube():
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    glNormal3f(0.0, 1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glNormal3f(1.0, 0.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glEnd()


def DrawGLScene():
    global xrot, yrot, p1, p2
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, z)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, texture)
    if obj == 0:
        glDrawCube()
    elif obj == 1:
        glTranslatef(0.0, 0.0, -1.5)
        gluCylinder(quadratic, 1.0, 1.0, 3.0, 32, 32)
    elif obj == 2:
        gluDisk(quadratic, 0.5, 1.5, 32, 32)
    elif obj == 3:
        gluSphere(quadratic, 1.3, 32, 32)
    elif obj == 4:
        glTranslatef(0.0, 0.0, -1.5)
        gluCylinder(quadratic, 1.0, 0.0, 3.0, 32, 32)
    elif obj == 5:
        p1 += 10
        p2 = p2 + 20 if p2 < 340 else p2
        gluPartialDisk(quadratic, 0.5, 1.5, 32, 32, p1, p2)
    xrot += xspeed
    yrot += yspeed
    glutSwapBuffers()


def keyPressed(key, x, y):
    global obj, light, fogfilter
    if key == b'\x1b':
        sys.exit()
    elif key == b' ':
        obj = (obj + 1) % 6
    elif key in (b'l', b'L'):
        light = not light
        (glEnable if light else glDisable)(GL_LIGHTING)
    elif key in (b'g', b'G'):
        fogfilter = (fogfilter + 1) % 3
        glFogi(GL_FOG_MODE, fogMode[fogfilter])


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_ALPHA)
glutInitWindowSize(256, 256)
glutInitWindowPosition(0, 0)
window = glutCreateWindow(b"NeHe's Quadratics Tutorial")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(256, 256)
glutMainLoop()
