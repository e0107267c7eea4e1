# frames: 6
# keys: <NONE>l<PAGE_UP>f<UP>b
"""NeHe lessons 6-8 in their PyOpenGL form: a textured cube rotating in the idle
callback; the texture is built in code (a brick-like pattern as bytes, as the ports build
one from PIL's tostring output) and loaded with glTexImage2D(..., 3, ...) as NeHe's C
does, and with gluBuild2DMipmaps; textures = glGenTextures(3) for the three filters
(nearest, linear, mipmapped), 'f' cycling them, 'l' toggling lighting (ambient and a
positional light from lists), Page Up/Down moving the cube, the arrows spinning it, and
'b' lesson 8's additive blending with depth testing off."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ESCAPE = b'\x1b'
window = 0
light = False
blend = False
xrot = yrot = 0.0
xspeed = yspeed = 0.0
z = -5.0
LightAmbient = [0.5, 0.5, 0.5, 1.0]
LightDiffuse = [1.0, 1.0, 1.0, 1.0]
LightPosition = [0.0, 0.0, 2.0, 1.0]
filter = 0
textures = None


def MakeImage():
    # 64x64 RGBX texels, rows of offset "bricks" with mortar lines
    ix, iy = 64, 64
    data = bytearray()
    for y in range(iy):
        for x in range(ix):
            shift = 8 if (y // 8) % 2 else 0
            mortar = y % 8 == 0 or (x + shift) % 16 == 0
            if mortar:
                data += bytes((200, 200, 190, 255))
            else:
                data += bytes((150 + (x * 3) % 60, 60 + (y * 5) % 40, 40, 255))
    return ix, iy, bytes(data)


def LoadTextures():
    global textures
    ix, iy, image = MakeImage()
    textures = glGenTextures(3)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    # Create Nearest Filtered Texture
    glBindTexture(GL_TEXTURE_2D, int(textures[0]))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, ix, iy, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
    # Create Linear Filtered Texture
    glBindTexture(GL_TEXTURE_2D, int(textures[1]))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, ix, iy, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
    # Create MipMapped Texture
    glBindTexture(GL_TEXTURE_2D, int(textures[2]))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, ix, iy, GL_RGBA, GL_UNSIGNED_BYTE, image)


def InitGL(Width, Height):
    LoadTextures()
    glEnable(GL_TEXTURE_2D)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLightfv(GL_LIGHT1, GL_AMBIENT, LightAmbient)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, LightDiffuse)
    glLightfv(GL_LIGHT1, GL_POSITION, LightPosition)
    glEnable(GL_LIGHT1)
    glColor4f(1.0, 1.0, 1.0, 0.5)  # Full Brightness.  50% Alpha (lesson 8)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)


def ReSizeGLScene(Width, Height):
    if Height == 0:
        Height = 1
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def DrawGLScene():
    global xrot, yrot
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, z)
    glRotatef(xrot + 20.0, 1.0, 0.0, 0.0)
    glRotatef(yrot + 30.0, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, int(textures[filter]))
    glBegin(GL_QUADS)
    # Front Face
    glNormal3f(0.0, 0.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    # Back Face
    glNormal3f(0.0, 0.0, -1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, -1.0)
    # Top Face
    glNormal3f(0.0, 1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    # Bottom Face
    glNormal3f(0.0, -1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, -1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    # Right face
    glNormal3f(1.0, 0.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    # Left Face
    glNormal3f(-1.0, 0.0, 0.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glEnd()
    xrot = xrot + xspeed
    yrot = yrot + yspeed
    glutSwapBuffers()


def keyPressed(*args):
    global light, filter, blend
    key = args[0]
    if key == ESCAPE:
        sys.exit()
    elif key in (b'l', b'L'):
        light = not light
        if light:
            glEnable(GL_LIGHTING)
        else:
            glDisable(GL_LIGHTING)
    elif key in (b'f', b'F'):
        filter = filter + 1
        if filter > 2:
            filter = 0
    elif key in (b'b', b'B'):
        blend = not blend
        if blend:
            glEnable(GL_BLEND)
            glDisable(GL_DEPTH_TEST)
        else:
            glDisable(GL_BLEND)
            glEnable(GL_DEPTH_TEST)


def specialKeyPressed(*args):
    global z, xspeed, yspeed
    key = args[0]
    if key == GLUT_KEY_PAGE_UP:
        z = z - 0.5
    elif key == GLUT_KEY_PAGE_DOWN:
        z = z + 0.5
    elif key == GLUT_KEY_UP:
        xspeed = xspeed - 3.0
    elif key == GLUT_KEY_DOWN:
        xspeed = xspeed + 3.0
    elif key == GLUT_KEY_RIGHT:
        yspeed = yspeed + 3.0
    elif key == GLUT_KEY_LEFT:
        yspeed = yspeed - 3.0


def main():
    global window
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutInitWindowPosition(0, 0)
    window = glutCreateWindow(b"Jeff Molofee's GL Code Tutorial ... NeHe '99")
    glutDisplayFunc(DrawGLScene)
    glutIdleFunc(DrawGLScene)
    glutReshapeFunc(ReSizeGLScene)
    glutKeyboardFunc(keyPressed)
    glutSpecialFunc(specialKeyPressed)
    InitGL(320, 240)
    glutMainLoop()


main()
