"""Example 7-6: a cube with six image textures, turned with the x/y/z and X/Y/Z keys.

The face images (a colour and a digit each) come from assets/make_assets.py.
Runs in a window; headless (``GLFIXED_GLUT=headless``, what ``make demo`` does) at a fixed rotation
it writes out/ex7_6_textured_cube_000.png.
"""

import sys
from pathlib import Path

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403
from glfixed.image import load_image_rgba

sys.path.insert(0, str(Path(__file__).resolve().parent / "assets"))
import make_assets  # noqa: E402

theta = [30.0, -40.0, 0.0]  # rotation about x, y, z in degrees
texNames = []

# faces: four corners (counter-clockwise seen from outside) of the unit cube
vertices = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
faces = [(4, 5, 6, 7), (1, 0, 3, 2), (5, 1, 2, 6), (0, 4, 7, 3), (7, 6, 2, 3), (0, 1, 5, 4)]
texCoords = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]


def init():
    global texNames
    glClearColor(0.2, 0.2, 0.2, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)

    texNames = glGenTextures(6)
    for name, path in zip(texNames, make_assets.cube_face_paths()):
        width, height, data = load_image_rgba(path)
        glBindTexture(GL_TEXTURE_2D, int(name))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, data)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_2D)

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(theta[0], 1.0, 0.0, 0.0)
    glRotatef(theta[1], 0.0, 1.0, 0.0)
    glRotatef(theta[2], 0.0, 0.0, 1.0)
    for name, face in zip(texNames, faces):
        glBindTexture(GL_TEXTURE_2D, int(name))
        glBegin(GL_QUADS)
        for (s, t), index in zip(texCoords, face):
            glTexCoord2f(s, t)
            glVertex3f(*vertices[index])
        glEnd()
    glFlush()


def keyboard(key, x, y):
    key = key.decode() if isinstance(key, bytes) else key
    if key == "\x1b":
        raise SystemExit(0)
    axis = "xyz".find(key.lower())
    if axis >= 0:
        theta[axis] += 5.0 if key.islower() else -5.0
        glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(500, 500)
    glutCreateWindow(b"Example 7-6: textured cube (x/y/z, X/Y/Z rotate)")
    init()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
