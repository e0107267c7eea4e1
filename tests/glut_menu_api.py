"""The GLUT menu calls with what freeglut answers observable: ids, the current
menu, glutGet(GLUT_MENU_NUM_ITEMS), a new menu's data, a destroy callback, after each of
a sequence of calls (valid ones and ones freeglut ignores).  Prints one line per
step.  ``MENU_TRACE_GLUT=glfixed`` runs it on glfixed.glut, else on PyOpenGL's
GLUT (freeglut, needs ``$DISPLAY``)."""

import os
import sys

if os.environ.get("MENU_TRACE_GLUT") == "glfixed":
    from glfixed.glut import *  # noqa: F403
else:
    from OpenGL.GLUT import *  # noqa: F403


def show(step):
    print(f"{step}: current {glutGetMenu()} items {glutGet(GLUT_MENU_NUM_ITEMS)}", flush=True)


def chosen(value):
    return 0


glutInit(sys.argv)
glutInitWindowSize(64, 64)
glutCreateWindow(b"menu api")
show("start")
glutAddMenuEntry("no menu yet", 1)
glutRemoveMenuItem(1)
glutAttachMenu(GLUT_RIGHT_BUTTON)
show("entry, remove and attach without a current menu")
a = glutCreateMenu(chosen)
print("created", a, flush=True)
glutAddMenuEntry("a one", 1)
glutAddMenuEntry(b"a two", 2)
glutAddMenuEntry("a three", 3)
show("three entries")
b = glutCreateMenu(chosen)
print("created", b, flush=True)
glutAddSubMenu("to a", a)
glutAddSubMenu("to no menu", 99)
show("a submenu entry and one to an unknown menu")
for item in (0, -1, 2, 5):
    glutChangeToMenuEntry(item, "changed", 7)
    glutChangeToSubMenu(item, "changed", a)
    glutRemoveMenuItem(item)
    show(f"change and remove item {item}")
glutChangeToSubMenu(1, "to nothing", 1234)
show("change to an unknown submenu")
glutSetMenu(4321)
show("set an unknown menu")
glutSetMenu(a)
show("set a")
glutRemoveMenuItem(2)
show("removed item 2 of a")
glutChangeToSubMenu(1, "to b", b)
glutChangeToMenuEntry(2, "a three again", 33)
show("changed items 1 and 2 of a")
glutAttachMenu(GLUT_LEFT_BUTTON)
glutAttachMenu(7)
glutAttachMenu(-1)
glutDetachMenu(GLUT_LEFT_BUTTON)
glutDetachMenu(5)
show("attached and detached")
c = glutCreateMenu(chosen)
print("created", c, flush=True)
print("menu data of a new menu", glutGetMenuData(), flush=True)
glutDestroyMenu(b)
show("destroyed b (c current)")
glutDestroyMenu(b)
glutDestroyMenu(0)
show("destroyed b again and menu 0")
glutSetMenu(a)
show("a after b went (its entry to b stays)")
glutDestroyMenu(a)
show("destroyed a, the current menu")
glutAddMenuEntry("nowhere", 1)
show("an entry with no current menu")
d = glutCreateMenu(chosen)
print("created", d, "(ids are not reused)", flush=True)
glutSetMenu(c)
glutMenuDestroyFunc(lambda: print("destroy callback: current", glutGetMenu(), flush=True))
glutSetMenu(d)
glutDestroyMenu(c)
show("destroyed c from d")
sys.stdout.flush()
os._exit(0)
