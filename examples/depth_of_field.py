"""Depth of field in the accumulation buffer, as the Red Book's dof.c does it.

Five teapots at different depths are drawn eight times, the eye moved each time about
a lens of small aperture while the plane at z = -5 stays fixed in the picture
(acc_perspective's ``focus``); averaged in the accumulation buffer, the teapot in that
plane is sharp and the others blur with their distance from it.  Run it in a window,
or headless:

    GLFIXED_GLUT=headless python examples/depth_of_field.py   # writes out/depth_of_field_000.png
"""

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403

from accum_antialias import J8, acc_perspective

#: (position, ambient, diffuse, specular, shininess): ruby, gold, silver, emerald, cyan
TEAPOTS = (
    ((-1.1, -0.5, -4.5), (0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136), (0.727811, 0.626959, 0.626959), 0.6),
    ((-0.5, -0.5, -5.0), (0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4),
    ((0.2, -0.5, -5.5), (0.19225, 0.19225, 0.19225), (0.50754, 0.50754, 0.50754), (0.508273, 0.508273, 0.508273), 0.4),
    ((1.0, -0.5, -6.0), (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6),
    ((1.8, -0.5, -6.5), (0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078, 0.50196078, 0.50196078), 0.25),
)
teapot_list = 0


def init():
    global teapot_list
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 3.0, 3.0, 0.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0)
    glFrontFace(GL_CW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)
    teapot_list = glGenLists(1)
    glNewList(teapot_list, GL_COMPILE)
    glutSolidTeapot(0.5)
    glEndList()


def teapot(position, ambient, diffuse, specular, shininess):
    glPushMatrix()
    glTranslatef(*position)
    glMaterialfv(GL_FRONT, GL_AMBIENT, (*ambient, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (*diffuse, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (*specular, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, shininess * 128.0)
    glCallList(teapot_list)
    glPopMatrix()


def display():
    viewport = glGetIntegerv(GL_VIEWPORT)
    glClear(GL_ACCUM_BUFFER_BIT)
    for dx, dy in J8:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        # the eye moves 0.33 * jitter in the lens; the plane 5 units away stays in focus
        acc_perspective(45.0, viewport[2] / viewport[3], 1.0, 15.0, 0.0, 0.0, 0.33 * dx, 0.33 * dy, 5.0)
        for args in TEAPOTS:
            teapot(*args)
        glAccum(GL_ACCUM, 1.0 / len(J8))
    glAccum(GL_RETURN, 1.0)
    glFlush()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH)
    glutInitWindowSize(400, 240)
    glutCreateWindow(b"depth of field")
    init()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
