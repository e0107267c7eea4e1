"""Legacy programs run by changing their imports.

Each program below is PyOpenGL code as a legacy user writes it.  It runs twice:
as written, on Mesa's own fixed function (PyOpenGL, compatibility profile), and
with its imports changed to glfixed.  Same rasterizer, so the two images agree
within 1 LSB.
"""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from glfixed.contexts.compat import create_compat_context  # before OpenGL.GL
import glfixed
from glfixed.testing import assert_images_close

pytestmark = pytest.mark.needs("legacy")

SIZE = 96
IMPORTS = "from OpenGL.GL import *\nfrom OpenGL.GLU import *\n"
SWAPPED = "from glfixed.gl import *\nfrom glfixed.glu import *\n"

PROGRAMS = {
    # Red Book style: four spheres with different materials, two lights, a display list
    "materials": """
        def draw():
            glClearColor(0.1, 0.1, 0.2, 1.0)
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            glEnable(GL_DEPTH_TEST)
            glEnable(GL_LIGHTING)
            glEnable(GL_LIGHT0)
            glEnable(GL_LIGHT1)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            gluPerspective(40.0, 1.0, 1.0, 20.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
            glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
            glLightfv(GL_LIGHT1, GL_POSITION, [-2.0, 0.5, 1.0, 1.0])
            glLightfv(GL_LIGHT1, GL_DIFFUSE, [0.2, 0.3, 0.8, 1.0])
            glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2)
            glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
            quadric = gluNewQuadric()
            sphere = glGenLists(1)
            glNewList(sphere, GL_COMPILE)
            gluSphere(quadric, 0.6, 24, 16)
            glEndList()
            materials = [
                ([0.8, 0.2, 0.2, 1.0], [0.0, 0.0, 0.0, 1.0], 0.0),
                ([0.2, 0.8, 0.2, 1.0], [1.0, 1.0, 1.0, 1.0], 5.0),
                ([0.2, 0.2, 0.8, 1.0], [1.0, 1.0, 1.0, 1.0], 60.0),
                ([0.8, 0.8, 0.2, 1.0], [0.5, 0.5, 0.5, 1.0], 128.0),
            ]
            for i, (diffuse, specular, shininess) in enumerate(materials):
                glPushMatrix()
                glTranslatef(-1.5 + i, 0.0, -0.5 * i)
                glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
                glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
                glMaterialf(GL_FRONT, GL_SHININESS, shininess)
                glCallList(sphere)
                glPopMatrix()
            glFinish()
    """,
    # immediate-mode quads, flat shading, colour material, two-sided lighting, culling
    "immediate_mode": """
        def draw():
            glClearColor(0.0, 0.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            glEnable(GL_DEPTH_TEST)
            glEnable(GL_LIGHTING)
            glEnable(GL_LIGHT0)
            glEnable(GL_COLOR_MATERIAL)
            glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glTranslatef(0.0, -0.4, -3.5)
            glRotatef(25.0, 1.0, 0.0, 0.0)
            glRotatef(-20.0, 0.0, 1.0, 0.0)
            glShadeModel(GL_FLAT)
            glBegin(GL_QUADS)
            for i in range(4):
                for j in range(4):
                    glColor3f(i / 3.0, j / 3.0, 0.5)
                    glNormal3f(0.2 * (i - 1.5), 1.0, 0.2 * (j - 1.5))
                    x, z = -1.0 + 0.5 * i, -1.0 + 0.5 * j
                    glVertex3f(x, 0.0, z)
                    glVertex3f(x, 0.0, z + 0.5)
                    glVertex3f(x + 0.5, 0.0, z + 0.5)
                    glVertex3f(x + 0.5, 0.0, z)
            glEnd()
            glShadeModel(GL_SMOOTH)
            glBegin(GL_TRIANGLE_STRIP)
            for k in range(9):
                glColor3ub(255, 40 * k, 0)  # k > 6: past 255, wraps like a C GLubyte
                glNormal3f(0.0, 0.0, 1.0)
                glVertex3f(-1.0 + 0.25 * k, 0.3 + 0.1 * (k % 2), 0.8)
                glVertex3f(-1.0 + 0.25 * k, 1.0, 0.8)
            glEnd()
            glFinish()
    """,
    # a texture from a numpy array, modulated by lighting, with a texture matrix
    "textured": """
        import numpy as np

        def draw():
            glClearColor(0.8, 0.8, 1.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            i, j = np.indices((32, 32))
            checker = np.where(((i & 8) == 0) ^ ((j & 8) == 0), 255, 40).astype(np.uint8)
            image = np.stack([checker, checker // 2, 255 - checker], axis=-1)
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
            texture = glGenTextures(1)
            glBindTexture(GL_TEXTURE_2D, texture)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
            glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
            glEnable(GL_TEXTURE_2D)
            glEnable(GL_LIGHTING)
            glEnable(GL_LIGHT0)
            glEnable(GL_DEPTH_TEST)
            glMatrixMode(GL_TEXTURE)
            glLoadIdentity()
            glScalef(2.0, 2.0, 1.0)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            glFrustum(-2.5, 2.5, -2.5, 2.5, 5.0, 20.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            gluLookAt(0.0, 0.0, 5.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
            glNormal3f(0.0, 0.0, 1.0)
            glBegin(GL_QUADS)
            glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
            glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0)
            glTexCoord2f(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0)
            glTexCoord2f(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0)
            glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
            glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
            glTexCoord2f(1.0, 1.0); glVertex3f(2.41421, 1.0, -1.41421)
            glTexCoord2f(1.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
            glEnd()
            glFinish()
    """,
    # PyOpenGL's conveniences: short names, ctypes arrays, glRect, hints, 3-value colours
    "pyopengl_style": """
        def draw():
            glClearColor(0.1, 0.1, 0.15, 1.0)
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
            glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST)
            glEnable(GL_DEPTH_TEST)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            gluPerspective(45.0, 1.0, 1.0, 20.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glTranslate(0.0, 0.0, -6.0)
            glEnable(GL_LIGHTING)
            glEnable(GL_LIGHT0)
            glLight(GL_LIGHT0, GL_POSITION, GLfloat_4(1.0, 1.0, 2.0, 0.0))
            glLightfv(GL_LIGHT0, GL_DIFFUSE, (GLfloat * 4)(1.0, 0.9, 0.8, 1.0))
            glLightfv(GL_LIGHT0, GL_AMBIENT, (0.2, 0.1, 0.3))
            glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.1, 0.2, 0.1])
            glMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, GLfloat_4(0.8, 0.3, 0.2, 1.0))
            glMaterial(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.9))
            glMaterial(GL_FRONT, GL_SHININESS, 40.0)
            glPushMatrix()
            glRotate(30.0, 1.0, 1.0, 0.0)
            glScale(1.2, 1.2, 1.2)
            glNormal(0.0, 0.0, 1.0)
            glRectf(-1.0, -1.0, 1.0, 1.0)
            glPopMatrix()
            glDisable(GL_LIGHTING)
            glColor(0.2, 0.8, 0.3)
            glRecti(1, 1, 2, 2)
            glColor((0.9, 0.9, 0.1))
            glRectdv((-2.0, -2.0), (-1.2, -1.4))
            glColor(GLfloat_3(0.3, 0.5, 0.9))
            glRects(2, -1, 1, -2)  # clockwise: still drawn (no culling)
            glBegin(GL_TRIANGLES)
            glColor(1.0, 0.0, 1.0, 1.0)
            glVertex(-0.5, 1.5)
            glVertex((0.5, 1.5, 0.0))
            glColor([0.2, 1.0, 1.0])
            glVertex(0.0, 2.2, 0.0, 1.0)
            glEnd()
            glFinish()
    """,
    # glColor and glNormal with every integer component type, lit with colour material
    "integer_attributes": """
        def draw():
            glClearColor(0.0, 0.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            glOrtho(-4.0, 4.0, -4.0, 4.0, -1.0, 1.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glEnable(GL_LIGHTING)
            glEnable(GL_LIGHT0)
            glEnable(GL_NORMALIZE)
            glEnable(GL_COLOR_MATERIAL)
            glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 0.4, 1.0, 0.0))
            colours = [
                lambda: glColor3b(100, 20, -50), lambda: glColor4b(127, 60, 0, 127),
                lambda: glColor3s(30000, 8000, -100), lambda: glColor4sv((2000, 30000, 16000, 32767)),
                lambda: glColor3i(2**31 - 1, 2**30, 0), lambda: glColor3iv((2**29, 2**30, 2**31 - 1)),
                lambda: glColor3ub(250, 100, 10), lambda: glColor4ubv((30, 200, 90, 255)),
                lambda: glColor3us(65535, 20000, 40000), lambda: glColor4us(1000, 65535, 30000, 65535),
                lambda: glColor3ui(2**32 - 1, 2**31, 2**30), lambda: glColor3uiv((2**28, 2**31, 2**32 - 1)),
            ]
            normals = [
                lambda: glNormal3b(20, 30, 100), lambda: glNormal3bv((-40, 10, 120)),
                lambda: glNormal3s(3000, -4000, 30000), lambda: glNormal3sv((10000, 10000, 20000)),
                lambda: glNormal3i(2**29, 2**28, 2**30), lambda: glNormal3iv((-2**28, 2**27, 2**30)),
            ]
            for k, colour in enumerate(colours):
                x, y = -4.0 + 2.0 * (k % 4), -4.0 + 8.0 / 3.0 * (k // 4)
                colour()
                normals[k % len(normals)]()
                glBegin(GL_TRIANGLES)
                glVertex2f(x + 0.1, y + 0.1)
                glVertex2f(x + 1.9, y + 0.1)
                glVertex2f(x + 1.0, y + 2.5)
                glEnd()
            glFinish()
    """,
    # glInterleavedArrays, glArrayElement (immediate and compiled), glDrawRangeElements,
    # PyOpenGL's typed pointers, the client attribute stack
    "client_arrays": """
        import numpy as np

        def draw():
            glClearColor(0.05, 0.05, 0.05, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            glOrtho(-3.0, 3.0, -3.0, 3.0, -1.0, 1.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            # C4UB_V3F: four bytes of colour, then three floats of position
            raw = bytearray()
            for (r, g, b), (x, y) in zip(((255, 0, 0), (0, 255, 0), (0, 0, 255)), ((-3, -3), (-1, -3), (-2, -1))):
                raw += bytes((r, g, b, 255)) + np.array((x, y, 0.0), np.float32).tobytes()
            glInterleavedArrays(GL_C4UB_V3F, 0, bytes(raw))
            glDrawArrays(GL_TRIANGLES, 0, 3)
            # T2F_C3F_V3F with a stride, drawn element by element
            data = np.array([[0, 0, 1, 1, 0, 0, -3, 1, 0], [1, 0, 0, 1, 1, 1, -1, 1, 0],
                             [0, 1, 1, 0, 1, 0, -2, 3, 0]], np.float32)
            glInterleavedArrays(GL_T2F_C3F_V3F, 36, data)
            glBegin(GL_TRIANGLES)
            for i in (0, 1, 2):
                glArrayElement(i)
            glEnd()
            # compiled: the list keeps the values of compile time
            name = glGenLists(1)
            glNewList(name, GL_COMPILE)
            glBegin(GL_TRIANGLES)
            for i in (2, 1, 0):
                glArrayElement(i)
            glEnd()
            glEndList()
            glPushMatrix()
            glTranslatef(2.0, 0.0, 0.0)
            glCallList(name)
            glPopMatrix()
            # typed pointers and glDrawElementsus / glDrawRangeElements
            glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
            glInterleavedArrays(GL_V2F, 0, np.zeros(2, np.float32))
            glVertexPointerf(np.array([[1, -3], [3, -3], [2, -1], [3, -1]], np.float32))
            glColorPointerub(np.array([[255, 255, 0], [0, 255, 255], [255, 0, 255], [255, 255, 255]], np.uint8))
            glEnableClientState(GL_COLOR_ARRAY)
            glDrawElementsus(GL_TRIANGLES, np.array([0, 1, 2], np.uint16))
            glDrawRangeElements(GL_TRIANGLES, 1, 3, 3, GL_UNSIGNED_INT, np.array([1, 3, 2], np.uint32))
            glPopClientAttrib()
            # after the pop: T2F_C3F_V3F's arrays again, the typed pointers gone
            assert glIsEnabled(GL_COLOR_ARRAY) and glIsEnabled(GL_TEXTURE_COORD_ARRAY)
            glFinish()
    """,
    # glDepthRange: the far object in the front half of the depth range hides a nearer one;
    # transposed matrices
    "depth_range_transpose": """
        import numpy as np

        def draw():
            glClearColor(0.0, 0.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            glEnable(GL_DEPTH_TEST)
            projection = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, -1.2, -2.2], [0, 0, -1.0, 0]])
            glMatrixMode(GL_PROJECTION)
            glLoadTransposeMatrixf(projection)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glMultTransposeMatrixd(np.array([[1.0, 0, 0, 0.2], [0, 1.0, 0, 0], [0, 0, 1.0, -3.0], [0, 0, 0, 1.0]]))
            glDepthRange(0.0, 0.5)
            glColor3f(0.9, 0.2, 0.2)
            glBegin(GL_TRIANGLES)
            glVertex3f(-3.75, -3.75, -4.0)
            glVertex3f(3.75, -3.75, -4.0)
            glVertex3f(0.0, 3.75, -4.0)
            glEnd()
            glDepthRange(0.5, 1.0)
            glColor3f(0.2, 0.9, 0.2)
            glBegin(GL_TRIANGLES)
            glVertex3f(-2.5, -2.5, 0.0)
            glVertex3f(2.5, -2.5, 0.0)
            glVertex3f(0.0, 2.5, 0.0)
            glEnd()
            glDepthRange(0.25, 0.75)
            glColor3f(0.2, 0.3, 0.9)
            glBegin(GL_TRIANGLES)
            glVertex3f(-0.5, -4.5, -2.0)
            glVertex3f(4.5, -4.5, -2.0)
            glVertex3f(2.0, 0.0, -2.0)
            glEnd()
            glFinish()
    """,
    # glCopyTexImage2D / glCopyTexSubImage2D / glCopyTexImage1D: draw, copy, draw with the copies
    "copy_textures": """
        def draw():
            glViewport(0, 0, 96, 96)
            glClearColor(0.1, 0.2, 0.3, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            glOrtho(0.0, 96.0, 0.0, 96.0, -1.0, 1.0)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glShadeModel(GL_SMOOTH)
            glBegin(GL_TRIANGLES)
            glColor3f(1.0, 0.0, 0.0); glVertex2f(0.0, 0.0)
            glColor3f(0.0, 1.0, 0.0); glVertex2f(32.0, 0.0)
            glColor3f(0.0, 0.0, 1.0); glVertex2f(0.0, 32.0)
            glEnd()
            texture = glGenTextures(1)
            glBindTexture(GL_TEXTURE_2D, texture)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
            glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 32, 32, 0)
            glColor3f(1.0, 1.0, 0.0)
            glRectf(40.0, 0.0, 48.0, 16.0)
            glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 16, 0, 36, 0, 16, 16)
            line = glGenTextures(1)
            glBindTexture(GL_TEXTURE_1D, line)
            glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
            glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
            glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 4, 32, 0)
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
            glEnable(GL_TEXTURE_2D)
            glBindTexture(GL_TEXTURE_2D, texture)
            glBegin(GL_TRIANGLES)
            glTexCoord2f(0.0, 0.0); glVertex2f(48.0, 40.0)
            glTexCoord2f(1.0, 0.0); glVertex2f(96.0, 40.0)
            glTexCoord2f(1.0, 1.0); glVertex2f(96.0, 88.0)
            glTexCoord2f(0.0, 0.0); glVertex2f(48.0, 40.0)
            glTexCoord2f(1.0, 1.0); glVertex2f(96.0, 88.0)
            glTexCoord2f(0.0, 1.0); glVertex2f(48.0, 88.0)
            glEnd()
            glDisable(GL_TEXTURE_2D)
            glEnable(GL_TEXTURE_1D)
            glBegin(GL_TRIANGLES)
            glTexCoord1f(0.0); glVertex2f(0.0, 48.0)
            glTexCoord1f(1.0); glVertex2f(40.0, 48.0)
            glTexCoord1f(1.0); glVertex2f(40.0, 88.0)
            glEnd()
            glFinish()
    """,
}


def run(source: str, imports: str):
    namespace: dict = {}
    exec(compile(imports + textwrap.dedent(source), "<program>", "exec"), namespace)  # noqa: S102
    return namespace["draw"]


def on_mesa(source: str) -> np.ndarray:
    ctx = create_compat_context(SIZE, SIZE)
    try:
        with ctx.current():
            ctx.GL.glViewport(0, 0, SIZE, SIZE)
            run(source, IMPORTS)()
            data = ctx.GL.glReadPixels(0, 0, SIZE, SIZE, ctx.GL.GL_RGBA, ctx.GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(bytes(data), dtype=np.uint8).reshape(SIZE, SIZE, 4)
    finally:
        ctx.release()


def on_glfixed(source: str) -> np.ndarray:
    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    try:
        run(source, SWAPPED)()
        return ctx.read_color()
    finally:
        ctx.release()


@pytest.mark.parametrize("name", list(PROGRAMS))
def test_program_runs_the_same_with_glfixed_imports(name):
    expected, actual = on_mesa(PROGRAMS[name]), on_glfixed(PROGRAMS[name])
    background = np.all(expected == expected[0, 0], axis=-1)
    assert background.mean() < 0.9 and len(np.unique(expected.reshape(-1, 4), axis=0)) > 2  # a real picture
    assert_images_close(expected, actual, name=f"import_swap_{name}", atol=1, max_fraction=0.001)


HINTED = """
    import numpy as np

    def draw():
        for target in (GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                       GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_TEXTURE_COMPRESSION_HINT):
            glHint(target, HINT_VALUE)
        glClearColor(0.2, 0.2, 0.3, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(50.0, 1.0, 1.0, 20.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glEnable(GL_FOG)
        glFogi(GL_FOG_MODE, GL_LINEAR)
        glFogf(GL_FOG_START, 2.0)
        glFogf(GL_FOG_END, 9.0)
        glFogfv(GL_FOG_COLOR, (0.6, 0.6, 0.7, 1.0))
        i, j = np.indices((16, 16))
        texels = np.where((i + j) % 2 == 0, 230, 40).astype(np.uint8)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels)
        glEnable(GL_TEXTURE_2D)
        glBegin(GL_TRIANGLES)
        for (s, t), (x, y, z) in zip(((0, 0), (4, 0), (4, 4), (0, 0), (4, 4), (0, 4)),
                                     ((-2, -1.5, -2.5), (2, -1.5, -2.5), (2, 1.5, -10), (-2, -1.5, -2.5),
                                      (2, 1.5, -10), (-2, 1.5, -10))):
            glTexCoord2f(s, t)
            glVertex3f(x, y, z)
        glEnd()
        glDisable(GL_TEXTURE_2D)
        glColor3f(1.0, 0.8, 0.2)
        glLineWidth(2.0)
        glBegin(GL_LINES)
        glVertex3f(-1.5, -1.0, -3.0)
        glVertex3f(1.5, 1.0, -6.0)
        glEnd()
        glFinish()
"""


def test_hints_change_neither_picture():
    """Every hint at GL_FASTEST or at GL_NICEST: Mesa draws the same picture, and glfixed draws it."""
    fastest = on_mesa(HINTED.replace("HINT_VALUE", "GL_FASTEST"))
    nicest = on_mesa(HINTED.replace("HINT_VALUE", "GL_NICEST"))
    assert len(np.unique(nicest.reshape(-1, 4), axis=0)) > 10
    np.testing.assert_array_equal(fastest, nicest)
    for mode in ("GL_FASTEST", "GL_NICEST"):
        assert_images_close(nicest, on_glfixed(HINTED.replace("HINT_VALUE", mode)), name=f"hints_{mode}", atol=1,
                            max_fraction=0.001)
