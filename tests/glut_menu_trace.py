"""A GLUT program for the menu tests: it builds menus, then works its own mouse
with real X events (XTEST) from a timer, and prints what its callbacks saw.

    MENU_TRACE_GLUT=freeglut|glfixed  MENU_SETUP=basic|edited|destroyed  MENU_STEPS="..."  python glut_menu_trace.py

``freeglut`` runs it on PyOpenGL's GLUT (real freeglut), ``glfixed`` on glfixed.glut
in a window; both need ``$DISPLAY`` (an Xvfb) and print the same lines when they
behave alike.  ``MENU_STATUS=0`` registers no menu status callbacks.  ``MENU_STEPS``,
one step per 50 ms:

* ``at:X,Y`` moves the pointer to window pixel (X, Y);
* ``entry:X,Y:PATH`` moves it to the middle of the left part of an entry, for the
  menu opened at (X, Y): PATH is item numbers from 1, ``2/1`` item 1 of the submenu
  of item 2 (the geometry is freeglut's: 2-pixel border, entries 25 pixels apart,
  submenus at the menu's right, widths from each GLUT's own font);
* ``press:B`` / ``release:B`` X button B (1 left, 2 middle, 3 right);
* ``esc`` types Escape;
* ``shot:NAME`` saves the window's pixels as NAME.png in ``$MENU_SHOTS``.

After the last step the program leaves the main loop.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

if os.environ.get("MENU_TRACE_GLUT") == "glfixed":
    from glfixed.gl import *  # noqa: F403
    from glfixed.glut import *  # noqa: F403
    from glfixed.glut.menu_popup import MenuFont

    label_width = MenuFont().width
else:
    from OpenGL.GL import *  # noqa: F403
    from OpenGL.GLUT import *  # noqa: F403

    def label_width(text):
        return sum(glutBitmapWidth(GLUT_BITMAP_HELVETICA_18, ord(c)) for c in text)

from _glut_helpers import XServer  # noqa: E402


def log(*items):
    print(*items, flush=True)


#: where the last step put the pointer (window pixels) and that step, as written
pointer = {"at": None, "step": None}


def where(x, y):
    """A position the callbacks got: the step that moved the pointer there (each
    GLUT's menus have their own widths, so entries of submenus lie apart), else x,y."""
    return pointer["step"] if (x, y) == pointer["at"] else f"{x},{y}"


glutInit(sys.argv)
glutInitWindowPosition(0, 0)
glutInitWindowSize(300, 240)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutCreateWindow(b"menus")
glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)

menu_open = [False]
colour = [0.1, 0.2, 0.5]


def on_menu(name):
    def chosen(value):
        log("menu", name, value, "current", glutGetMenu())
        colour[:] = [0.2 + 0.1 * (value % 5), 0.3, 0.4]
        glutPostRedisplay()
        return 0
    return chosen


# -- the menus: a root with a submenu, or the same edited after it was built ---------
sub = glutCreateMenu(on_menu("sub"))
glutAddMenuEntry("Sub one", 11)
glutAddMenuEntry(b"Sub two", 12)
root = glutCreateMenu(on_menu("root"))
glutAddMenuEntry("First", 1)
glutAddSubMenu("More", sub)
glutAddMenuEntry("Third", 3)
labels = {root: ["First", "More", "Third"], sub: ["Sub one", "Sub two"]}
submenus = {(root, 2): sub}
if os.environ.get("MENU_SETUP") == "edited":
    glutChangeToMenuEntry(1, "Uno", 101)   # root: Uno(101) More(sub) Third(3)
    glutRemoveMenuItem(3)                  # root: Uno(101) More(sub)
    glutAddMenuEntry("Fourth", 4)          # root: Uno(101) More(sub) Fourth(4)
    glutChangeToSubMenu(3, "Sub again", sub)  # root: Uno(101) More(sub) Sub again(sub)
    glutSetMenu(sub)
    glutChangeToMenuEntry(2, "Second", 22)
    glutSetMenu(root)
    labels = {root: ["Uno", "More", "Sub again"], sub: ["Sub one", "Second"]}
    submenus = {(root, 2): sub, (root, 3): sub}
elif os.environ.get("MENU_SETUP") == "destroyed":
    glutDestroyMenu(sub)                   # root: First(1) More(-1) Third(3)
    submenus = {}
glutAttachMenu(GLUT_RIGHT_BUTTON)
log("menus", sub, root, "current", glutGetMenu(), "items", glutGet(GLUT_MENU_NUM_ITEMS))


def on_status(state, x, y):
    menu_open[0] = state == GLUT_MENU_IN_USE
    log("status", int(state), where(x, y), "current", glutGetMenu())


if os.environ.get("MENU_STATUS") != "0":
    glutMenuStatusFunc(on_status)
    glutMenuStateFunc(lambda state: log("state", int(state)))
glutMouseFunc(lambda button, state, x, y: log("mouse", button, state, where(x, y)))
glutKeyboardFunc(lambda key, x, y: log("key", key))


def on_motion(x, y):
    if menu_open[0]:
        log("motion reached the program while a menu was open")


glutMotionFunc(on_motion)
glutPassiveMotionFunc(on_motion)


def display():
    glClearColor(colour[0], colour[1], colour[2], 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()


glutDisplayFunc(display)


# -- the pointer -------------------------------------------------------------------------
def menu_width(menu):
    arrow = label_width("_")
    return max(label_width(t) + (arrow if (menu, i) in submenus else 0)
               for i, t in enumerate(labels[menu], start=1)) + 8


def entry_point(x, y, path):
    menu = root
    for depth, item in enumerate(path):
        if depth:
            x, y = x + menu_width(menu), y + (path[depth - 1] - 1) * 25
            menu = submenus[(menu, path[depth - 1])]
        target = (x + 10, y + 2 + (item - 1) * 25 + 12)
    return target


server = XServer()
steps = [step for step in os.environ.get("MENU_STEPS", "").split() if step]


def window_origin():
    return glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y)


def run_step(step):
    kind, _, arg = step.partition(":")
    ox, oy = window_origin()
    if kind in ("at", "entry"):
        if kind == "at":
            x, y = map(int, arg.split(","))
        else:
            anchor, _, path = arg.partition(":")
            x, y = entry_point(*map(int, anchor.split(",")), [int(p) for p in path.split("/")])
        pointer["at"], pointer["step"] = (x, y), step
        server.move(ox + x, oy + y)
    elif kind in ("press", "release"):
        server.button(int(arg), kind == "press")
    elif kind == "esc":
        server.key(0xFF1B)
    elif kind == "shot":
        from PIL import Image

        w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
        Image.fromarray(server.screenshot(ox, oy, w, h)).save(os.path.join(os.environ["MENU_SHOTS"], arg + ".png"))
    else:
        raise ValueError(f"MENU_STEPS: unknown step {step!r}")


def tick(index):
    if index >= len(steps):
        glutLeaveMainLoop()
        return
    run_step(steps[index])
    glutTimerFunc(50, tick, index + 1)


glutTimerFunc(300, tick, 0)
glutMainLoop()
log("done")
sys.stdout.flush()
os._exit(0)  # freeglut keeps the process for its windows otherwise
