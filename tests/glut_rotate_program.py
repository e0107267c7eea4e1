"""A tiny GLUT program for the window/headless tests: a lit cube that turns 20
degrees about x on 'x' (y on 'y', z on 'z'; upper case turns back); 'e' raises
in the keyboard callback; 'q' leaves the main loop; 'r' resizes the window to
200x100; Esc calls sys.exit(3).  It prints the backend, the reshapes and the keys
it saw.  ROTATE_CLOSE_AFTER_MS=n: a timer asks the window system to close the
window after n ms (a real WM_DELETE_WINDOW)."""

import os
import sys

from glfixed.gl._current import current_context

from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluPerspective
from glfixed.glut import *  # noqa: F403

angles = [30.0, 40.0, 0.0]
seen = []
special = []


def cube() -> None:
    faces = (((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
             ((0, 0, -1), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
             ((1, 0, 0), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
             ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
             ((0, 1, 0), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
             ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]))
    glBegin(GL_QUADS)
    for normal, corners in faces:
        glNormal3f(*normal)
        for c in corners:
            glVertex3f(*c)
    glEnd()


def display() -> None:
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -6.0)
    glRotatef(angles[0], 1, 0, 0)
    glRotatef(angles[1], 0, 1, 0)
    glRotatef(angles[2], 0, 0, 1)
    cube()
    glutSwapBuffers()


def reshape(w: int, h: int) -> None:
    print("reshape", w, h, glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), flush=True)
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)


def keyboard(key: bytes, x: int, y: int) -> None:
    seen.append(key)
    assert isinstance(key, bytes) and len(key) == 1
    axis = {b"x": 0, b"y": 1, b"z": 2}.get(key.lower())
    if axis is not None:
        angles[axis] += 20.0 if key.islower() else -20.0
        glutPostRedisplay()
    elif key == b"e":
        raise RuntimeError("boom from the keyboard callback")
    elif key == b"q":
        glutLeaveMainLoop()
    elif key == b"r":
        glutReshapeWindow(200, 100)
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(3)


def on_special(key: int, x: int, y: int) -> None:
    assert isinstance(key, int)
    special.append(key)


def close_window(value: int) -> None:
    import glfixed.glut

    glfixed.glut._session.host.window.request_close()


def main() -> None:
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(160, 120)
    glutCreateWindow(b"rotate on x")
    glClearColor(0.1, 0.2, 0.3, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(on_special)
    print("backend:", current_context().backend_name, flush=True)
    if os.environ.get("ROTATE_CLOSE_AFTER_MS"):
        glutTimerFunc(int(os.environ["ROTATE_CLOSE_AFTER_MS"]), close_window, 0)
    glutMainLoop()
    print("main loop returned; keys seen:", b"".join(seen), "special:", special)


if __name__ == "__main__":
    main()
