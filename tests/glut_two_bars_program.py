"""Two bars of 600 vertices each, the left one tall: a frame whose first glEnd hands
its commands to the GPU before the frame ends (the tests of the turntable's and the
viewer's pivot, which is the centre of the whole first frame: x = 0, between the bars)."""

from glfixed.gl import *  # noqa: F403
from glfixed.glut import *  # noqa: F403


def bar(x0: float, x1: float, height: float) -> None:
    """A quad strip of 600 vertices: more than glEnd submits after."""
    glBegin(GL_QUAD_STRIP)
    for k in range(300):
        y = -height + 2 * height * k / 299
        glVertex2f(x0, y)
        glVertex2f(x1, y)
    glEnd()


def display() -> None:
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -3)
    bar(-0.9, -0.3, 0.8)
    bar(0.3, 0.9, 0.3)
    glutSwapBuffers()


glutInit()
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_ALPHA)
glutInitWindowSize(40, 40)
glutCreateWindow("bars")
glutDisplayFunc(display)
glutMainLoop()
