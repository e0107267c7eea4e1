"""Example 7-1: a sphere lit by two directional lights (the textbook's lighting example).

The book's init()/display() translated line for line; only the imports changed
(``OpenGL.GL`` -> ``glfixed.gl`` ...).  Run it in a window, or headless:

    GLFIXED_GLUT=headless python examples/ex7_1_lit_sphere.py   # writes out/ex7_1_lit_sphere_000.png

Both lights shine from behind the sphere (negative z), so the book's view down
-z shows a lit rim; ``ex7_1_lit_sphere_front.py`` puts the camera behind the
sphere, facing its lit hemisphere.
"""

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403


def init():
    light0_position = [1.0, 1.0, -1.0, 0.0]  # w = 0: a directional light
    light0_diffuse = [1.0, 1.0, 1.0, 1.0]
    light0_specular = [1.0, 1.0, 1.0, 1.0]
    light1_position = [-1.0, -0.5, -1.0, 0.0]
    light1_diffuse = [0.3, 0.4, 1.0, 1.0]
    light1_specular = [0.3, 0.4, 1.0, 1.0]
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    mat_shininess = [50.0]

    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)

    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess)
    glLightfv(GL_LIGHT0, GL_POSITION, light0_position)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light0_diffuse)
    glLightfv(GL_LIGHT0, GL_SPECULAR, light0_specular)
    glLightfv(GL_LIGHT1, GL_POSITION, light1_position)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_diffuse)
    glLightfv(GL_LIGHT1, GL_SPECULAR, light1_specular)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_DEPTH_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glutSolidSphere(0.5, 64, 64)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main(display_func=display, reshape_func=reshape):
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(500, 500)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"Example 7-1: a lit sphere")
    init()
    glutDisplayFunc(display_func)
    glutReshapeFunc(reshape_func)
    glutMainLoop()


if __name__ == "__main__":
    main()
