# frames: 5
# keys: <NONE><CLICK:40,40><CLICK:150,150><CLICK:150,152><CLICK:299,0>
"""The Red Book's picksquare: nine squares; clicking one picks it with gluPickMatrix in
GL_SELECT mode and steps its colour.  The clicks are scripted (frame 1 picks the top-left
square, frames 2 and 3 the centre one twice, frame 4 a corner outside every square); the
picked names are printed and drawn as a strip of bars along the bottom."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

board = [[0, 0, 0] for _ in range(3)]
picks = []


def draw_squares(mode):
    for i in range(3):
        if mode == GL_SELECT:
            glLoadName(i)
        for j in range(3):
            if mode == GL_SELECT:
                glPushName(j)
            glColor3f(i / 3.0, j / 3.0, board[i][j] / 3.0)
            square(i, j)
            if mode == GL_SELECT:
                glPopName()


def square(i, j):
    glBegin(GL_QUADS)
    glVertex2i(i, j)
    glVertex2i(i + 1, j)
    glVertex2i(i + 1, j + 1)
    glVertex2i(i, j + 1)
    glEnd()


def process_hits(hits):
    for record in hits:
        names = [int(n) for n in record.names]
        print("hit", names, round(record.near, 4), round(record.far, 4))
        if len(names) == 2:
            i, j = names
            board[i][j] = (board[i][j] + 1) % 3
            picks.append(3 * i + j)
    if not hits:
        picks.append(9)


def pick_squares(button, state, x, y):
    if button != GLUT_LEFT_BUTTON or state != GLUT_DOWN:
        return
    viewport = glGetIntegerv(GL_VIEWPORT)
    glSelectBuffer(512)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluPickMatrix(x, viewport[3] - y, 5.0, 5.0, viewport)
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    draw_squares(GL_SELECT)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glFlush()
    process_hits(glRenderMode(GL_RENDER))
    glutPostRedisplay()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    draw_squares(GL_RENDER)
    for k, p in enumerate(picks):  # what was picked, as bars at the bottom
        glColor3f(1.0, 1.0 - p / 9.0, 0.2)
        square_at = (0.2 * k, 0.0)
        glBegin(GL_QUADS)
        glVertex2f(square_at[0], 0.0)
        glVertex2f(square_at[0] + 0.15, 0.0)
        glVertex2f(square_at[0] + 0.15, 0.1 + 0.05 * p)
        glVertex2f(square_at[0], 0.1 + 0.05 * p)
        glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(300, 300)
glutCreateWindow(b"pick squares")
glClearColor(0.0, 0.0, 0.0, 0.0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(pick_squares)
glutMainLoop()
