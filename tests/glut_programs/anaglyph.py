# frames: 3
# keys: <NONE>+<RIGHT>
"""Red/cyan anaglyph stereo: the scene drawn once per eye through an off-axis
(asymmetric) frustum, the left eye into the red channel only and the right eye into
green and blue (glColorMask), the depth buffer cleared between the eyes.  + and -
change the eye separation, the arrow keys turn the scene, an idle callback spins it."""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 320, 240
FOCAL = 6.0  # distance of the zero-parallax plane
NEAR, FAR = 1.0, 30.0
APERTURE = 50.0  # vertical field of view, degrees

separation = 0.3
spin = 0.0
turn_x, turn_y = 15.0, 0.0
scene_list = 0


def eye_frustum(eye):
    """The off-axis frustum of an eye at x = eye * separation / 2 (Bourke's method)."""
    aspect = WIDTH / HEIGHT
    top = NEAR * math.tan(math.radians(APERTURE) / 2.0)
    shift = 0.5 * separation * NEAR / FOCAL
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-aspect * top - eye * shift, aspect * top - eye * shift, -top, top, NEAR, FAR)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(eye * separation / 2.0, 0.0, FOCAL, eye * separation / 2.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def draw_scene():
    glLightfv(GL_LIGHT0, GL_POSITION, (3.0, 4.0, 5.0, 0.0))
    glPushMatrix()
    glRotatef(turn_x, 1.0, 0.0, 0.0)
    glRotatef(turn_y, 0.0, 1.0, 0.0)
    glPushMatrix()
    glRotatef(spin, 0.0, 1.0, 0.0)
    glCallList(scene_list)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(2.2, 0.5, -2.5)
    glRotatef(2.0 * spin, 1.0, 0.0, 0.0)
    glutSolidTorus(0.3, 0.8, 16, 32)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(-2.0, -0.6, 1.5)
    glutSolidSphere(0.6, 24, 16)
    glPopMatrix()
    glPopMatrix()


def display():
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

    # left eye: red
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE)
    eye_frustum(-1.0)
    draw_scene()

    # right eye: cyan, with a depth buffer of its own
    glClear(GL_DEPTH_BUFFER_BIT)
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE)
    eye_frustum(1.0)
    draw_scene()

    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glutSwapBuffers()


def idle():
    global spin
    spin = (spin + 7.0) % 360.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global separation
    if key == b"+":
        separation += 0.2
    elif key == b"-":
        separation = max(0.0, separation - 0.2)
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def special(key, x, y):
    global turn_x, turn_y
    if key == GLUT_KEY_LEFT:
        turn_y -= 10.0
    elif key == GLUT_KEY_RIGHT:
        turn_y += 10.0
    elif key == GLUT_KEY_UP:
        turn_x -= 10.0
    elif key == GLUT_KEY_DOWN:
        turn_x += 10.0
    glutPostRedisplay()


def reshape(width, height):
    global WIDTH, HEIGHT
    WIDTH, HEIGHT = width, max(height, 1)
    glViewport(0, 0, width, height)


def init():
    global scene_list
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    # grey materials: each eye sees luminance, the colour comes from the masks
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.25, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.8, 0.8, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    scene_list = glGenLists(1)
    glNewList(scene_list, GL_COMPILE)
    glutSolidTeapot(1.2)
    glEndList()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(WIDTH, HEIGHT)
glutCreateWindow(b"Anaglyph stereo")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutIdleFunc(idle)
glutMainLoop()
