# frames: 8
# keys: <NONE><MENU:RIGHT:Shape/Torus><MENU:RIGHT:Colour/3><MENU:RIGHT:Lighting: on><MENU:RIGHT:Wireframe: off><MENU:RIGHT:Lighting: off><MENU:RIGHT:Shape/Teapot><MENU:RIGHT:5>
"""A lit shape under a right-button menu, as GLUT demos build one: a "Shape" and a
"Colour" submenu, entries that switch lighting and wireframe and rename themselves
(glutChangeToMenuEntry) to say the state they are in, and an entry that removes
itself.  The keyboard turns the shape."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SHAPES = ["Sphere", "Cube", "Torus", "Teapot"]
COLOURS = [("Red", (0.8, 0.1, 0.1, 1.0)), ("Green", (0.1, 0.7, 0.2, 1.0)),
           ("Gold", (0.8, 0.6, 0.1, 1.0)), ("Blue", (0.2, 0.3, 0.9, 1.0))]
LIGHTING, WIREFRAME, SPIN_ONCE = 100, 101, 102

state = {"shape": 0, "colour": 1, "lighting": True, "wireframe": False, "angle": 20.0}
main_menu = 0


def draw_shape():
    wire = state["wireframe"]
    shape = SHAPES[state["shape"]]
    if shape == "Sphere":
        (glutWireSphere if wire else glutSolidSphere)(1.0, 24, 16)
    elif shape == "Cube":
        (glutWireCube if wire else glutSolidCube)(1.4)
    elif shape == "Torus":
        (glutWireTorus if wire else glutSolidTorus)(0.35, 0.9, 16, 24)
    else:
        (glutWireTeapot if wire else glutSolidTeapot)(0.9)


def draw_floor():
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    glColor3f(0.3, 0.3, 0.35)
    glVertex3f(-2.0, -1.2, 2.0)
    glVertex3f(2.0, -1.2, 2.0)
    glColor3f(0.1, 0.1, 0.12)
    glVertex3f(2.0, -1.2, -2.0)
    glVertex3f(-2.0, -1.2, -2.0)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 4.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    draw_floor()
    glRotatef(state["angle"], 0.0, 1.0, 0.0)
    diffuse = COLOURS[state["colour"]][1]
    if state["lighting"]:
        glEnable(GL_LIGHTING)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
    else:
        glDisable(GL_LIGHTING)
        glColor3f(*diffuse[:3])
    draw_shape()
    glutSwapBuffers()


def shape_menu(value):
    state["shape"] = value
    glutPostRedisplay()


def colour_menu(value):
    state["colour"] = value
    glutPostRedisplay()


def main_menu_chosen(value):
    # the entries rename themselves: the callback runs with its menu current
    if value == LIGHTING:
        state["lighting"] = not state["lighting"]
        glutChangeToMenuEntry(3, "Lighting: on" if state["lighting"] else "Lighting: off", LIGHTING)
    elif value == WIREFRAME:
        state["wireframe"] = not state["wireframe"]
        glutChangeToMenuEntry(4, "Wireframe: on" if state["wireframe"] else "Wireframe: off", WIREFRAME)
    elif value == SPIN_ONCE:
        state["angle"] += 45.0
        glutRemoveMenuItem(glutGet(GLUT_MENU_NUM_ITEMS))
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"x":
        state["angle"] += 30.0
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / float(height), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def make_menus():
    global main_menu
    shapes = glutCreateMenu(shape_menu)
    for value, name in enumerate(SHAPES):
        glutAddMenuEntry(name, value)
    colours = glutCreateMenu(colour_menu)
    for value, (name, _) in enumerate(COLOURS):
        glutAddMenuEntry(name, value)
    main_menu = glutCreateMenu(main_menu_chosen)
    glutAddSubMenu("Shape", shapes)
    glutAddSubMenu("Colour", colours)
    glutAddMenuEntry("Lighting: on", LIGHTING)
    glutAddMenuEntry("Wireframe: off", WIREFRAME)
    glutAddMenuEntry("Spin once", SPIN_ONCE)
    glutAttachMenu(GLUT_RIGHT_BUTTON)


def init():
    glClearColor(0.15, 0.15, 0.2, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(240, 200)
    glutCreateWindow(b"menus")
    init()
    make_menus()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


main()
