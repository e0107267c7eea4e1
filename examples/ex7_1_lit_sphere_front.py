"""Example 7-1 with the camera in front of the lit hemisphere.

The same init() as ``ex7_1_lit_sphere.py``; reshape() uses a perspective camera
placed on the lights' side (gluLookAt from negative z), so the two
highlights and the blue fill light show.
"""

from ex7_1_lit_sphere import main  # the same init() and display()

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, -3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    # lights were placed in init() under an identity modelview, i.e. in eye space of the
    # book's view; place them again in world space under this camera
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, -1.0, 0.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [-1.0, -0.5, -1.0, 0.0])


if __name__ == "__main__":
    main(reshape_func=reshape)
