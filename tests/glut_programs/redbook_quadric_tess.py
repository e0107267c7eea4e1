# frames: 2
# keys: <NONE>t
# xfail: 1 -- the self-intersecting star: libGLU's sweep splits edges at each intersection in turn, so later combine callbacks mix earlier combined vertices and its triangles differ; glfixed's tessellator intersects the original edges (same outline, colours up to 11 LSB apart; README, Known limits)
"""The Red Book's quadric.c and tess.c in PyOpenGL: four quadrics in
display lists with gluQuadricDrawStyle(GLU_FILL/GLU_LINE/GLU_SILHOUETTE/GLU_POINT),
gluQuadricNormals(GLU_FLAT/GLU_SMOOTH), gluQuadricOrientation and an error callback;
't' switches to tess.c: a rectangle with a triangular hole and a self-intersecting star
tessellated with GL functions themselves as the callbacks (gluTessCallback(tobj,
GLU_TESS_VERTEX, glVertex3dv), GLU_TESS_BEGIN -> glBegin, GLU_TESS_END -> glEnd), a
combine callback, and GLU_TESS_WINDING_POSITIVE."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

startList = 0
tessList = 0
tess = False


def errorCallback(errorCode):
    print("Quadric Error:", gluErrorString(errorCode))
    sys.exit(0)


def combineCallback(coords, vertex_data, weight):
    return (coords[0], coords[1], coords[2])


def init():
    global startList, tessList
    glClearColor(0.0, 0.0, 0.0, 0.0)
    mat_ambient = [0.5, 0.5, 0.5, 1.0]
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    mat_shininess = [50.0]
    light_position = [1.0, 1.0, 1.0, 0.0]
    model_ambient = [0.5, 0.5, 0.5, 1.0]
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)

    startList = glGenLists(4)
    qobj = gluNewQuadric()
    gluQuadricCallback(qobj, GLU_ERROR, errorCallback)

    gluQuadricDrawStyle(qobj, GLU_FILL)  # smooth shaded
    gluQuadricNormals(qobj, GLU_SMOOTH)
    glNewList(startList, GL_COMPILE)
    gluSphere(qobj, 0.75, 15, 10)
    glEndList()

    gluQuadricDrawStyle(qobj, GLU_FILL)  # flat shaded
    gluQuadricNormals(qobj, GLU_FLAT)
    glNewList(startList + 1, GL_COMPILE)
    gluCylinder(qobj, 0.5, 0.3, 1.0, 15, 5)
    glEndList()

    gluQuadricDrawStyle(qobj, GLU_LINE)  # all polygons wireframe
    gluQuadricNormals(qobj, GLU_NONE)
    glNewList(startList + 2, GL_COMPILE)
    gluDisk(qobj, 0.25, 1.0, 20, 4)
    glEndList()

    gluQuadricDrawStyle(qobj, GLU_SILHOUETTE)  # boundary only
    gluQuadricNormals(qobj, GLU_NONE)
    gluQuadricOrientation(qobj, GLU_INSIDE)
    glNewList(startList + 3, GL_COMPILE)
    gluPartialDisk(qobj, 0.0, 1.0, 20, 4, 0.0, 225.0)
    glEndList()


    # tess.c
    rect = [[50.0, 50.0, 0.0], [200.0, 50.0, 0.0], [200.0, 200.0, 0.0], [50.0, 200.0, 0.0]]
    tri = [[75.0, 75.0, 0.0], [125.0, 175.0, 0.0], [175.0, 75.0, 0.0]]
    star = [[250.0, 50.0, 0.0, 1.0, 0.0, 1.0], [325.0, 200.0, 0.0, 1.0, 1.0, 0.0],
            [400.0, 50.0, 0.0, 0.0, 1.0, 1.0], [250.0, 150.0, 0.0, 1.0, 0.0, 0.0],
            [400.0, 150.0, 0.0, 0.0, 1.0, 0.0]]
    tessList = glGenLists(2)
    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tobj, GLU_TESS_END, glEnd)
    gluTessCallback(tobj, GLU_TESS_ERROR, errorCallback)
    glNewList(tessList, GL_COMPILE)
    glShadeModel(GL_FLAT)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in rect:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessBeginContour(tobj)
    for v in tri:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()

    def vertexCallback(vertex):
        glColor3dv(vertex[3:6])
        glVertex3dv(vertex[0:3])

    def combine(coords, data, weight):
        vertex = [coords[0], coords[1], coords[2]]
        for i in range(3, 6):
            vertex.append(weight[0] * data[0][i] + weight[1] * data[1][i] + weight[2] * data[2][i]
                          + weight[3] * data[3][i])
        return vertex

    gluTessCallback(tobj, GLU_TESS_VERTEX, vertexCallback)
    gluTessCallback(tobj, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tobj, GLU_TESS_END, glEnd)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combine)
    glNewList(tessList + 1, GL_COMPILE)
    glShadeModel(GL_SMOOTH)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in star:
        gluTessVertex(tobj, v[0:3], v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()
    gluDeleteTess(tobj)


def display_quadrics():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glEnable(GL_LIGHTING)
    glShadeModel(GL_SMOOTH)
    glTranslatef(-1.0, -1.0, 0.0)
    glCallList(startList)
    glShadeModel(GL_FLAT)
    glTranslatef(0.0, 2.0, 0.0)
    glPushMatrix()
    glRotatef(300.0, 1.0, 0.0, 0.0)
    glCallList(startList + 1)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 1.0, 1.0)
    glTranslatef(2.0, -2.0, 0.0)
    glCallList(startList + 2)
    glColor3f(1.0, 1.0, 0.0)
    glTranslatef(0.0, 2.0, 0.0)
    glCallList(startList + 3)
    glPopMatrix()
    glFlush()


def display_tess():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0.0, 450.0, 0.0, 250.0)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glColor3f(1.0, 1.0, 1.0)
    glCallList(tessList)
    glCallList(tessList + 1)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glFlush()


def display():
    if tess:
        display_tess()
    else:
        display_quadrics()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global tess
    if key == b't':
        tess = True
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 200)
glutCreateWindow(b"quadric")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
