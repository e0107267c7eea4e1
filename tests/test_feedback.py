"""GL_FEEDBACK against Mesa's fixed function, value by value, and against the GL 2.1
rules written out by hand.

Each scene runs twice: on Mesa (PyOpenGL, compatibility context) and on glfixed, both
in feedback mode with the same buffer type.  The streams must have the same items with
the same tokens and the same vertices: window x, y to 1e-3 pixel, z and w to 1e-5,
colours and texture coordinates to 3e-5 (Mesa works in float32).

Measured Mesa 22.3.6 behaviours that glfixed does not copy (it follows the spec; the
comparisons below avoid them and the hand-written tests check glfixed's side):

* Mesa writes GL_LINE_RESET_TOKEN only for the first edge of a polygon's outline in
  GL_LINE mode, never for lines; GL writes it for a line that resets the stipple counter
  (the first segment of a strip or loop, every GL_LINES segment too), so the comparisons
  of scenes with lines treat the two line tokens as one (those of outlines alone do not).
* In GL_FEEDBACK (and GL_SELECT) mode Mesa takes edge flags given per vertex (glEdgeFlag
  between glBegin and glEnd, an edge flag array) as false, so such polygons drawn as lines
  or points feed back nothing (its pictures honour the flags); the scenes leave the flags
  at their current value, test_mesa_loses_per_vertex_edge_flags keeps Mesa's behaviour.
* Mesa reports each vertex's own colour under GL_FLAT (clipped vertices their
  interpolated one); glfixed reports the provoking vertex's colour, which is the
  colour the primitive is drawn with.
* Without an enabled, complete texture Mesa reports the *current* texture coordinates
  for every vertex; glfixed reports each vertex's (after texgen and the texture
  matrix), so scenes that look at texture coordinates enable a texture.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import glfixed
from glfixed.constants import (
    GL_3D,
    GL_3D_COLOR,
    GL_3D_COLOR_TEXTURE,
    GL_4D_COLOR_TEXTURE,
    GL_2D,
    GL_BITMAP_TOKEN,
    GL_COPY_PIXEL_TOKEN,
    GL_DRAW_PIXEL_TOKEN,
    GL_LINE_RESET_TOKEN,
    GL_LINE_TOKEN,
    GL_PASS_THROUGH_TOKEN,
    GL_POINT_TOKEN,
    GL_POLYGON_TOKEN,
)
from glfixed.errors import GLError
from mesa_direct import on_glfixed, on_mesa

W, H = 64, 48
TYPES = {GL_2D: (2, 0, 0), GL_3D: (3, 0, 0), GL_3D_COLOR: (3, 4, 0), GL_3D_COLOR_TEXTURE: (3, 4, 4),
         GL_4D_COLOR_TEXTURE: (4, 4, 4)}


# -- scenes: PyOpenGL code, run on both GLs -----------------------------------------------


def _ortho(gl, half_height=1.5):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-2.0, 2.0, -half_height, half_height, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)


def _perspective(gl, glu):
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(50.0, W / H, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -4.0)


def _colour(gl, k: int) -> None:
    gl.glColor4f((k * 0.37) % 1.0, (k * 0.61 + 0.2) % 1.0, (k * 0.13 + 0.5) % 1.0, 1.0 - 0.05 * (k % 5))


def all_modes(gl, glu):
    _ortho(gl)
    rings = {
        gl.GL_POINTS: 5, gl.GL_LINES: 6, gl.GL_LINE_STRIP: 5, gl.GL_LINE_LOOP: 4, gl.GL_TRIANGLES: 6,
        gl.GL_TRIANGLE_STRIP: 6, gl.GL_TRIANGLE_FAN: 6, gl.GL_QUADS: 8, gl.GL_QUAD_STRIP: 6, gl.GL_POLYGON: 5,
    }
    k = 0
    for m, (mode, count) in enumerate(rings.items()):
        cx, cy = -1.5 + (m % 5) * 0.75, 0.6 - (m // 5) * 1.2
        gl.glBegin(mode)
        for i in range(count):
            _colour(gl, k)
            k += 1
            if mode in (gl.GL_TRIANGLE_STRIP, gl.GL_QUAD_STRIP):
                x, y = cx - 0.3 + 0.6 * (i // 2) / (count // 2), cy + (0.25 if i % 2 else -0.25)
            elif mode == gl.GL_QUADS:
                q, c = divmod(i, 4)
                x = cx - 0.3 + 0.3 * q + (0.25 if c in (1, 2) else 0.0)
                y = cy + (0.25 if c >= 2 else -0.25)
            else:
                a = 2 * math.pi * i / count
                x, y = cx + 0.3 * math.cos(a), cy + 0.3 * math.sin(a)
            gl.glVertex3f(x, y, 0.1 * i - 0.2)
        gl.glEnd()


def clipped(gl, glu):
    _perspective(gl, glu)
    gl.glBegin(gl.GL_TRIANGLES)
    for k, (a, b, c) in enumerate((
        ((-1, -1, 0), (4, -0.5, 0), (-1, 1, 0)),       # right
        ((1, -1, 0), (1, 1, 0), (-4, 0.3, 0)),         # left
        ((-1, 0, 0), (1, 0, 0), (0.2, 3, 0)),          # top
        ((-1, 0, 0), (0.3, -3, 0), (1, 0, 0)),         # bottom
        ((-1, -1, 0), (1, -1, 0), (0, 0.5, 3.8)),      # near
        ((-1, 1, 0), (0, -0.5, -9.0), (1, 1, 0)),      # far
        ((-3, -3, 0), (3, -3, 0.5), (0, 3, -0.5)),     # several planes
    )):
        for j, v in enumerate((a, b, c)):
            _colour(gl, 3 * k + j)
            gl.glVertex3f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex3f(-4, 0.2, 0)
    gl.glColor3f(0, 0, 1)
    gl.glVertex3f(4, -0.2, 1)
    gl.glVertex3f(0, 0, 2)
    gl.glVertex3f(0, 0, 5)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    for v in ((0, 0, 0), (5, 0, 0), (0, 0, 3.5), (0.5, 0.5, -0.5)):
        gl.glVertex3f(*v)
    gl.glEnd()


def lit(gl, glu):
    _perspective(gl, glu)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-2.0, 0.5, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.3, 0.6, 0.9, 1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 0.3)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glRotatef(35.0, 1.0, 0.4, 0.0)
    quad = glu.gluNewQuadric()
    glu.gluSphere(quad, 1.0, 6, 4)
    gl.glBegin(gl.GL_TRIANGLES)  # back-facing: lit with the back material
    gl.glNormal3f(0.0, 0.0, 1.0)
    for v in ((-1, -1, 1.2), (-0.5, 1, 1.2), (1, -1, 1.2)):
        gl.glVertex3f(*v)
    gl.glEnd()


def culled(gl, glu):
    _ortho(gl)
    gl.glEnable(gl.GL_CULL_FACE)
    for mode, front in ((gl.GL_BACK, gl.GL_CCW), (gl.GL_FRONT, gl.GL_CCW), (gl.GL_BACK, gl.GL_CW)):
        gl.glCullFace(mode)
        gl.glFrontFace(front)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((0, 0), (1, 0), (0, 1), (0, 0), (0, 1), (-1, 0)):  # CCW then CW
            gl.glVertex2f(*v)
        gl.glEnd()


def textured(gl, glu):
    _perspective(gl, glu)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.25, 0.5, 0.0)
    gl.glScalef(2.0, 0.5, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord4f(s, t, 0.5 * s, 1.0 + 0.5 * t)
        gl.glVertex3f(2 * s - 1, 2 * t - 1, -0.5 * s)
    gl.glEnd()
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.5, 0.25, 0.0, 0.1))
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
    gl.glTexGenfv(gl.GL_T, gl.GL_EYE_PLANE, (0.0, 0.5, 0.5, 1.0))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in ((-1, -1, 0.5), (1, -0.5, 0), (0, 1, -0.5)):
        gl.glVertex3f(*v)
    gl.glEnd()



def _listed_geometry(gl):
    """Quads, a quad strip and a fan, for a display list, which glfixed keeps as a shape
    (glfixed/gl/list_geometry.py): fed back, quads split along b-d as in immediate mode."""
    gl.glBegin(gl.GL_QUADS)
    for k, (x, y) in enumerate(((-1.2, -1.0), (0.2, -0.9), (0.1, 0.3), (-1.1, 0.2))):
        gl.glNormal3f(0.2 * k, 0.1, 1.0)
        gl.glTexCoord2f(0.25 * k, 0.5)
        gl.glVertex3f(x, y, 0.1 * k)
    gl.glEnd()
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k in range(6):
        gl.glNormal3f(0.0, 0.3 * (k % 2), 1.0)
        gl.glVertex3f(0.3 + 0.3 * (k // 2), -0.5 + 0.8 * (k % 2), -0.2 * (k // 2))
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for k in range(5):
        gl.glVertex3f(-0.4 + 0.5 * math.cos(k), 0.8 + 0.3 * math.sin(k), 0.0)
    gl.glEnd()


def quadric(gl, glu):
    """gluCylinder's quad strips with texture coordinates, drawn as a shape (Tracker.draw_primitives),
    fed back as Mesa's GLU feeds back its immediate-mode calls."""
    _perspective(gl, glu)
    quadric = glu.gluNewQuadric()
    glu.gluQuadricTexture(quadric, gl.GL_TRUE)
    gl.glRotatef(60.0, 1.0, 0.0, 0.0)
    glu.gluCylinder(quadric, 0.8, 0.5, 1.2, 5, 2)
    glu.gluDeleteQuadric(quadric)

def pass_through(gl, glu):
    _ortho(gl)
    gl.glPassThrough(1.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(0.0, 0.0)
    gl.glEnd()
    gl.glPassThrough(2.5)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPassThrough(-7.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(-1.0, -1.0)
    gl.glVertex2f(1.0, 0.5)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(lst)
    gl.glPassThrough(3.0)
    gl.glDeleteLists(lst, 1)


def evaluator_curve(gl, glu):
    _ortho(gl)
    points = np.array([[-1.5, -1.0, 0.0], [-0.5, 1.2, 0.5], [0.5, -1.2, -0.5], [1.5, 1.0, 0.0]], np.float32)
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 0.5], [0, 0, 1, 1]], np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, points)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 2.0, colours)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glMapGrid1f(7, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 7)
    gl.glEvalMesh1(gl.GL_POINT, 2, 5)
    gl.glBegin(gl.GL_LINE_STRIP)
    for u in (0.1, 0.45, 0.8):
        gl.glEvalCoord1f(u)
    gl.glEvalPoint1(6)
    gl.glEnd()


def _patch(gl):
    ctrl = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            ctrl[i, j] = (1.2 * (i - 1.5) / 1.5, 1.0 * (j - 1.5) / 1.5,
                          0.8 * ((i in (1, 2)) and (j in (1, 2))) - 0.3 * (i == 0))
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, ctrl)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)


def evaluator_surface(gl, glu):
    _perspective(gl, glu)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    _patch(gl)
    gl.glMapGrid2f(5, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 5, 0, 4)
    gl.glEvalMesh2(gl.GL_LINE, 1, 3, 0, 2)
    gl.glEvalMesh2(gl.GL_POINT, 0, 2, 3, 4)


def evaluator_attributes(gl, glu):
    _ortho(gl, 2.3)  # no vertex on a clip plane, where float32 rounding decides
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    rational = np.array([[[-1.5, -1.0, 0.0, 1.0], [-1.0, 1.0, 0.0, 2.0]],
                         [[1.0, -1.0, 0.5, 0.5], [1.5, 1.0, 0.0, 1.0]]], np.float32)
    colour = np.array([[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 0, 0.5]]], np.float32)
    texture = np.array([[[0, 0, 0], [0, 1, 0.5]], [[2, 0, 1], [1, 1, 0.25]]], np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_4, -1.0, 1.0, 0.0, 2.0, rational)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, colour)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_3, -1.0, 1.0, 0.0, 2.0, texture)
    for cap in (gl.GL_MAP2_VERTEX_4, gl.GL_MAP2_COLOR_4, gl.GL_MAP2_TEXTURE_COORD_3):
        gl.glEnable(cap)
    gl.glMapGrid2f(3, -1.0, 1.0, 2, 0.0, 2.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 3, 0, 2)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEvalCoord2f(-0.5, 0.5)
    gl.glEvalPoint2(3, 0)
    gl.glEvalCoord2fv((0.25, 1.75))
    gl.glEnd()


def raster_commands(gl, glu):
    """glBitmap, glDrawPixels and glCopyPixels at raster positions set by glRasterPos (moved
    by glBitmap) and glWindowPos, between primitives and pass-through markers; nothing
    at an invalid raster position.  Colours stay in [0, 1] (Mesa feeds glRasterPos's back
    unclamped: see test_mesa_feeds_back_the_raster_colour_unclamped)."""
    _perspective(gl, glu)
    gl.glColor4f(0.2, 0.4, 0.6, 0.8)
    gl.glTexCoord4f(0.1, 0.2, 0.3, 0.4)
    gl.glRasterPos3f(0.5, 0.25, 0.5)
    gl.glBitmap(0, 0, 0.0, 0.0, 3.5, -2.0, None)
    gl.glBitmap(8, 1, 2.0, 1.0, -1.25, 0.5, b"\xa5")
    gl.glPassThrough(1.0)
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\x01\x02\x03\x04")
    gl.glBegin(gl.GL_TRIANGLES)
    for v in ((-1, -1, 0), (1, -1, 0.5), (0, 1, -0.5)):
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glColor4f(0.9, 0.1, 0.5, 1.0)
    gl.glMultiTexCoord4f(gl.GL_TEXTURE1, 0.7, 0.7, 0.7, 0.7)  # feedback reports unit 0's only
    gl.glWindowPos3f(10.25, 20.5, 0.3)
    gl.glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None)
    gl.glDrawPixels(2, 1, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, b"\x10\x20")
    gl.glRasterPos3f(50.0, 0.0, 0.0)  # outside the view volume: invalid
    gl.glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None)
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\x01\x02\x03\x04")
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glPassThrough(2.0)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glRasterPos4f(-0.5, 0.5, 0.25, 2.0)
    gl.glCopyPixels(1, 1, 3, 2, gl.GL_DEPTH)


def _polygon_modes(gl, z=0.0):
    """Every polygon primitive, small, side by side: triangles, strips, fans, quads, quad
    strips, a polygon; each with a front and a back face."""
    shapes = {
        gl.GL_TRIANGLES: ((0, 0), (0.5, 0), (0, 0.5), (0.6, 0.1), (0.6, 0.6), (1.0, 0.2)),
        gl.GL_TRIANGLE_STRIP: ((0, 0), (0, 0.5), (0.4, 0.1), (0.4, 0.6), (0.9, 0.0)),
        gl.GL_TRIANGLE_FAN: ((0.4, 0.3), (0, 0), (0.8, 0), (0.8, 0.6), (0.1, 0.7)),
        gl.GL_QUADS: ((0, 0), (0.4, 0), (0.4, 0.4), (0, 0.4), (0.5, 0.0), (0.5, 0.5), (0.9, 0.5), (0.9, 0.1)),
        gl.GL_QUAD_STRIP: ((0, 0), (0, 0.5), (0.4, 0.1), (0.4, 0.6), (0.9, 0.0), (0.7, 0.5)),
        gl.GL_POLYGON: ((0.3, 0), (0.8, 0.1), (0.9, 0.5), (0.4, 0.7), (0.0, 0.4)),
    }
    for m, (mode, corners) in enumerate(shapes.items()):
        x0, y0 = -1.6 + (m % 3) * 1.1, -0.9 + (m // 3) * 0.95
        gl.glBegin(mode)
        for k, (x, y) in enumerate(corners):
            _colour(gl, 3 * m + k)
            gl.glVertex3f(x0 + x, y0 + y, z + 0.1 * k - 0.2)
        gl.glEnd()


def unfilled_polygons(gl, glu):
    """Every polygon primitive drawn as lines, as points, front and back in different
    modes, culled, lit on both sides, and cut by the view volume (GL 2.1 section 5.3)."""
    _perspective(gl, glu)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _polygon_modes(gl)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)  # front points, back lines
    _polygon_modes(gl, 0.3)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_FILL)  # front filled, back lines
    _polygon_modes(gl, -0.3)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
    gl.glPushMatrix()
    gl.glRotatef(25.0, 0.3, 1.0, 0.0)
    gl.glNormal3f(0.2, 0.3, 0.9)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    _polygon_modes(gl, 0.5)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    for mode in (gl.GL_BACK, gl.GL_FRONT):
        gl.glCullFace(mode)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((0, 0), (1, 0), (0, 1), (0, 0), (0, 1), (-1, 0)):  # CCW then CW
            gl.glVertex2f(*v)
        gl.glEnd()
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glBegin(gl.GL_TRIANGLES)  # cut by the right and the near plane
    for v in ((-1.0, -1.0, 0.0), (4.0, -0.5, 0.1), (-1.0, 1.0, 0.0), (-1.0, -1.0, 0.0), (1.0, -1.0, 0.0),
              (0.0, 0.5, 3.8)):
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glBegin(gl.GL_POLYGON)  # cut by the left and the top plane: the corners on them are no points
    for v in ((-0.5, -0.5, 0.0), (0.5, -0.6, 0.2), (0.3, 3.0, 0.0), (-4.0, 0.2, 0.1)):
        gl.glVertex3f(*v)
    gl.glEnd()


def unfilled_textured(gl, glu):
    """Outlines and corners of textured, texgen'd polygons: every value of GL_4D_COLOR_TEXTURE."""
    textured(gl, glu)  # enables the texture, the texture matrix, then texgen
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1), (0, 0), (0, 1), (1, 1), (1, 0)):
        gl.glColor4f(s, t, 0.5, 0.25 + 0.5 * s)
        gl.glVertex3f(1.6 * s - 0.8, 1.6 * t - 0.8, 0.3 * s * t)
    gl.glEnd()


def user_clip_planes(gl, glu):
    """Two user clip planes (given under their own modelviews) cut triangles, lines, points
    and outlines; a primitive wholly outside one is gone."""
    _perspective(gl, glu)
    gl.glPushMatrix()
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.4))
    gl.glPopMatrix()
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (-0.2, -1.0, 0.1, 0.7))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE3)
    all_modes_perspective = [((-1.2, -1.1, 0.0), (1.1, -0.9, 0.3), (0.1, 1.2, -0.2)),
                             ((-1.6, -0.2, 0.0), (-1.3, -0.1, 0.0), (-1.5, 0.3, 0.0))]  # the second: outside
    gl.glBegin(gl.GL_TRIANGLES)
    for k, v in enumerate(v for tri in all_modes_perspective for v in tri):
        _colour(gl, k)
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    for k, v in enumerate(((-1.5, 0.1, 0.2), (1.4, 0.4, -0.3), (-1.4, 0.8, 0.0), (-0.9, 0.9, 0.0))):
        _colour(gl, k)
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    for v in ((-1.5, 0.1, 0.2), (0.4, 0.1, 0.0), (0.2, 1.1, 0.0)):
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glTranslatef(0.1, 0.0, 0.2)
    gl.glBegin(gl.GL_QUADS)  # the edges along a user plane are outline edges
    for v in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
        gl.glVertex2f(*v)
    gl.glEnd()


SCENES = {f.__name__: f for f in (all_modes, clipped, lit, culled, textured, quadric, pass_through, evaluator_curve,
                                  evaluator_surface, evaluator_attributes, raster_commands, unfilled_polygons,
                                  unfilled_textured, user_clip_planes)}
#: scenes without GL_LINES-like primitives, whose line tokens must match Mesa's exactly
OUTLINES_ONLY = {"unfilled_polygons", "unfilled_textured"}
SCENE_TYPES = {"textured": GL_4D_COLOR_TEXTURE, "quadric": GL_4D_COLOR_TEXTURE, "evaluator_attributes": GL_4D_COLOR_TEXTURE,
               "clipped": GL_4D_COLOR_TEXTURE, "all_modes": GL_3D_COLOR, "lit": GL_3D_COLOR,
               "culled": GL_2D, "pass_through": GL_3D, "evaluator_curve": GL_3D_COLOR,
               "evaluator_surface": GL_3D_COLOR, "raster_commands": GL_4D_COLOR_TEXTURE,
               "unfilled_polygons": GL_3D_COLOR, "unfilled_textured": GL_4D_COLOR_TEXTURE,
               "user_clip_planes": GL_4D_COLOR_TEXTURE}


# -- running and comparing ------------------------------------------------------------------


def feedback_of(scene, feedback_type, size=1 << 16):
    def run(gl, glu):
        buf = gl.glFeedbackBuffer(size, feedback_type)
        gl.glRenderMode(gl.GL_FEEDBACK)
        scene(gl, glu)
        gl.glRenderMode(gl.GL_RENDER)
        return np.array(buf, np.float64)

    return run


def parse(buf: np.ndarray, feedback_type: int) -> list[tuple[int, np.ndarray]]:
    """(token, values) per item of a raw feedback buffer (zeros after the stream end it)."""
    n_pos, n_col, n_tex = TYPES[feedback_type]
    size = n_pos + n_col + n_tex
    items, i = [], 0
    while i < len(buf) and buf[i] != 0:
        token = int(buf[i])
        if token == GL_PASS_THROUGH_TOKEN:
            items.append((token, buf[i + 1:i + 2]))
            i += 2
            continue
        count = {GL_POINT_TOKEN: 1, GL_LINE_TOKEN: 2, GL_LINE_RESET_TOKEN: 2, GL_BITMAP_TOKEN: 1,
                 GL_DRAW_PIXEL_TOKEN: 1, GL_COPY_PIXEL_TOKEN: 1}.get(token)
        start = i + 1
        if token == GL_POLYGON_TOKEN:
            count, start = int(buf[i + 1]), i + 2
        assert count is not None, f"unknown token {token} at {i}"
        items.append((token, buf[start:start + count * size].reshape(count, size)))
        i = start + count * size
    return items


@pytest.fixture(scope="module")
def glfixed_context():
    ctx = glfixed.create_context(W, H, backend="cpu")
    yield ctx
    ctx.release()


def compare(expected, actual, feedback_type, same_line_tokens=True) -> None:
    n_pos = TYPES[feedback_type][0]
    assert len(expected) > 0
    def tokens(items):
        return [GL_LINE_TOKEN if same_line_tokens and t == GL_LINE_RESET_TOKEN else t for t, _ in items]

    assert tokens(actual) == tokens(expected), f"tokens: ours {[t for t, _ in actual]}, Mesa {[t for t, _ in expected]}"
    for k, ((token, e), (_, a)) in enumerate(zip(expected, actual)):
        assert e.shape == a.shape, f"item {k}: shape {a.shape}, Mesa {e.shape}"
        if token == GL_PASS_THROUGH_TOKEN:
            np.testing.assert_array_equal(a, e)
            continue
        checks = [(slice(0, 2), 1e-3, "window x, y")]
        if n_pos > 2:
            checks.append((slice(2, n_pos), 1e-5, "z, w"))
        if e.shape[1] > n_pos:
            checks.append((slice(n_pos, None), 3e-5, "colour, texture"))
        for cols, atol, what in checks:
            np.testing.assert_allclose(a[:, cols], e[:, cols], atol=atol, rtol=0,
                                       err_msg=f"item {k} ({token:#x}) {what}: ours vs Mesa")


@pytest.mark.needs("legacy")
@pytest.mark.parametrize("name", list(SCENES))
def test_feedback_matches_mesa(glfixed_context, name):
    feedback_type = SCENE_TYPES[name]
    run = feedback_of(SCENES[name], feedback_type)
    expected = parse(on_mesa(run, W, H)[0], feedback_type)
    actual = parse(on_glfixed(glfixed_context, run)[0], feedback_type)
    compare(expected, actual, feedback_type, same_line_tokens=name not in OUTLINES_ONLY)
    if name.startswith("unfilled"):
        tokens = {t for t, _ in expected}
        assert {GL_LINE_RESET_TOKEN, GL_POINT_TOKEN} <= tokens, "the scene feeds back no outline or corner"


def test_feedback_of_a_display_list_is_that_of_its_calls(glfixed_context):
    """Not against Mesa: Mesa 22 crashes calling a display list in GL_FEEDBACK mode.  Its
    own calls (immediate mode, which matches Mesa above) are the reference."""
    def run(listed):
        def scene(gl, glu):
            _perspective(gl, glu)
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            if listed:
                name = gl.glGenLists(1)
                gl.glNewList(name, gl.GL_COMPILE)
                _listed_geometry(gl)
                gl.glEndList()
                gl.glCallList(name)  # its first call replays it; from the second it is a shape
                gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            buf = gl.glFeedbackBuffer(1 << 12, GL_4D_COLOR_TEXTURE)
            gl.glRenderMode(gl.GL_FEEDBACK)
            gl.glCallList(name) if listed else _listed_geometry(gl)
            gl.glRenderMode(gl.GL_RENDER)
            return np.array(buf, np.float64)

        return parse(on_glfixed(glfixed_context, scene)[0], GL_4D_COLOR_TEXTURE)

    direct, listed = run(False), run(True)
    assert sum(t == GL_POLYGON_TOKEN for t, _ in direct) == 2 + 4 + 3
    assert [t for t, _ in listed] == [t for t, _ in direct]
    for (_, a), (_, b) in zip(listed, direct):
        np.testing.assert_array_equal(a, b)


# -- GL's rules, by hand --------------------------------------------------------------------------


@pytest.fixture
def gl(glfixed_context):
    import glfixed.gl as gl

    glfixed_context.make_current()
    glfixed_context.reset_state()
    gl.glViewport(8, 4, 40, 20)
    yield gl
    assert gl.glGetError() == gl.GL_NO_ERROR


def _feedback(gl, feedback_type, draw, size=256):
    buf = gl.glFeedbackBuffer(size, feedback_type)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw()
    items = gl.glRenderMode(gl.GL_RENDER)
    return buf, items


def test_values_by_hand(gl):
    def draw():
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glTexCoord4f(0.1, 0.2, 0.3, 2.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex4f(-1.0, -1.0, 0.0, 1.0)
        gl.glVertex4f(2.0, -2.0, 1.0, 2.0)  # (1, -1, 0.5) after the divide
        gl.glVertex3f(0.0, 1.0, -1.0)
        gl.glEnd()

    buf, items = _feedback(gl, GL_4D_COLOR_TEXTURE, draw)
    colour, tex = [0.25, 0.5, 0.75, 1.0], [0.1, 0.2, 0.3, 2.0]
    # window x = (x_ndc + 1) * 40 / 2 + 8, y = (y_ndc + 1) * 20 / 2 + 4, z = (z_ndc + 1) / 2; w = clip w
    expected = [GL_POLYGON_TOKEN, 3, 8, 4, 0.5, 1, *colour, *tex, 48, 4, 0.75, 2, *colour, *tex,
                28, 24, 0.0, 1, *colour, *tex]
    np.testing.assert_allclose(buf[:len(expected)], expected, atol=1e-6)
    assert len(items) == 1 and items[0][0] == GL_POLYGON_TOKEN and len(items[0]) == 4
    np.testing.assert_allclose(items[0][2].vertex, [48, 4, 0.75, 2], atol=1e-6)
    np.testing.assert_allclose(items[0][2].texture, tex, atol=1e-7)
    buf, _ = _feedback(gl, GL_2D, draw)
    np.testing.assert_allclose(buf[:8], [GL_POLYGON_TOKEN, 3, 8, 4, 48, 4, 28, 24], atol=1e-6)


def test_line_reset_token_where_the_stipple_counter_resets(gl):
    def draw():
        gl.glBegin(gl.GL_LINE_STRIP)
        for x in (-0.5, 0.0, 0.5):
            gl.glVertex2f(x, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        for x in (-0.5, 0.0, 0.1, 0.5):
            gl.glVertex2f(x, 0.5)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_LOOP)
        for x, y in ((0, 0), (0.5, 0), (0, 0.5)):
            gl.glVertex2f(x, y)
        gl.glEnd()

    _, items = _feedback(gl, GL_2D, draw)
    assert [i[0] for i in items] == [GL_LINE_RESET_TOKEN, GL_LINE_TOKEN, GL_LINE_RESET_TOKEN, GL_LINE_RESET_TOKEN,
                                     GL_LINE_RESET_TOKEN, GL_LINE_TOKEN, GL_LINE_TOKEN]


def test_flat_shading_reports_the_provoking_colour(gl):
    def draw():
        gl.glShadeModel(gl.GL_FLAT)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, v in enumerate(((-1, -1), (3, -1), (-1, 1))):  # the second vertex is clipped away
            gl.glColor3f(k == 0, k == 1, k == 2)
            gl.glVertex2f(*v)
        gl.glEnd()

    _, items = _feedback(gl, GL_3D_COLOR, draw)
    assert len(items) == 2  # the clipped triangle is a quadrilateral, sent as two triangles
    for item in items:
        for vertex in item[1:]:
            np.testing.assert_allclose(vertex.color, [0, 0, 1, 1])


def test_pass_through_only_in_feedback_mode_and_overflow(gl, glfixed_context):
    gl.glPassThrough(5.0)  # ignored in GL_RENDER
    buf = gl.glFeedbackBuffer(7, gl.GL_2D, np.full(7, 99.0, np.float32))

    def triangle():
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((0, 0), (0.5, 0), (0, 0.5)):
            gl.glVertex2f(*v)
        gl.glEnd()

    gl.glRenderMode(gl.GL_FEEDBACK)
    triangle()
    with pytest.raises(GLError):
        gl.glRenderMode(gl.GL_RENDER)
    np.testing.assert_allclose(buf, [GL_POLYGON_TOKEN, 3, 28, 14, 38, 14, 28], atol=1e-5)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glPassThrough(1.5)
    assert glfixed_context.tracker.set_render_mode(gl.GL_RENDER) == 2
    np.testing.assert_allclose(buf[:2], [GL_PASS_THROUGH_TOKEN, 1.5])


def test_feedback_draws_nothing(gl, glfixed_context):
    gl.glClearColor(0.0, 1.0, 0.0, 1.0)
    gl.glFeedbackBuffer(64, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in ((-1, -1), (1, -1), (0, 1)):
        gl.glVertex2f(*v)
    gl.glEnd()
    assert len(gl.glRenderMode(gl.GL_RENDER)) >= 1
    assert not glfixed_context.image()[..., :3].any()


@pytest.mark.needs("legacy")
def test_comparison_catches_a_small_difference(glfixed_context):
    run = feedback_of(lit, GL_3D_COLOR)
    expected = parse(on_mesa(run, W, H)[0], GL_3D_COLOR)
    actual = parse(on_glfixed(glfixed_context, run)[0], GL_3D_COLOR)
    compare(expected, actual, GL_3D_COLOR)
    for column, delta in ((0, 2e-3), (4, 5e-5)):
        bad = [(t, v.copy()) for t, v in actual]
        bad[3][1][1, column] += delta
        with pytest.raises(AssertionError):
            compare(expected, bad, GL_3D_COLOR)


# -- pixel commands in feedback mode (GL 2.1 section 5.3) -----------------------------------------


def test_pixel_commands_feed_back_the_raster_position_by_hand(gl, glfixed_context):
    """Each of glBitmap, glDrawPixels, glCopyPixels writes its token and the raster
    position's vertex in the buffer's format (window x, y, z, clip w, the raster colour,
    unit 0's texture coordinates); glBitmap still moves the raster position; nothing is
    drawn, nothing is written at an invalid raster position."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-2.0, 2.0, -1.0, 1.0, -4.0, 4.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)

    def draw():
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glTexCoord4f(0.5, 0.25, 0.0, 1.0)
        gl.glRasterPos4f(1.0, -0.5, 2.0, 2.0)  # (0.5, -0.25, 1) after the divide
        gl.glBitmap(8, 1, 0.0, 0.0, 2.0, 3.0, b"\xff")
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_FLOAT, np.ones(4, np.float32))
        gl.glRasterPos2f(5.0, 0.0)  # invalid
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_FLOAT, np.ones(4, np.float32))
        gl.glWindowPos3f(1.5, 2.5, 0.75)
        gl.glCopyPixels(0, 0, 0, 0, gl.GL_COLOR)  # no pixels, still a command (Mesa writes nothing)

    buf, items = _feedback(gl, GL_4D_COLOR_TEXTURE, draw)
    colour, tex = [0.25, 0.5, 0.75, 1.0], [0.5, 0.25, 0.0, 1.0]
    # eye (0.5, -0.25, 1), clip w 2; glOrtho: ndc (0.25, -0.25, -0.25); viewport (8, 4, 40, 20):
    # x = (0.25 + 1) * 20 + 8 = 33, y = (-0.25 + 1) * 10 + 4 = 11.5, z = (-0.25 + 1) / 2 = 0.375;
    # the bitmap moves it by (2, 3)
    expected = [GL_BITMAP_TOKEN, 33, 11.5, 0.375, 2, *colour, *tex,
                GL_DRAW_PIXEL_TOKEN, 35, 14.5, 0.375, 2, *colour, *tex,
                GL_COPY_PIXEL_TOKEN, 1.5, 2.5, 0.75, 1, *colour, *tex]
    np.testing.assert_allclose(buf[:len(expected) + 1], [*expected, 0], atol=1e-6)
    assert [i[0] for i in items] == [GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN]
    np.testing.assert_allclose(items[1][1].vertex, [35, 14.5, 0.375, 2], atol=1e-6)
    np.testing.assert_allclose(items[1][1].color, colour)
    np.testing.assert_allclose(items[1][1].texture, tex)
    buf, items = _feedback(gl, GL_2D, draw)
    np.testing.assert_allclose(buf[:10], [GL_BITMAP_TOKEN, 33, 11.5, GL_DRAW_PIXEL_TOKEN, 35, 14.5,
                                          GL_COPY_PIXEL_TOKEN, 1.5, 2.5, 0], atol=1e-6)
    buf, _ = _feedback(gl, GL_3D_COLOR, draw)
    np.testing.assert_allclose(buf[:9], [GL_BITMAP_TOKEN, 33, 11.5, 0.375, *colour, GL_DRAW_PIXEL_TOKEN],
                               atol=1e-6)
    assert not glfixed_context.image()[..., :3].any(), "a pixel command drew in feedback mode"


def _mesa_feedback(scene, feedback_type=GL_3D_COLOR):
    return parse(on_mesa(feedback_of(scene, feedback_type), W, H)[0], feedback_type)


@pytest.mark.needs("legacy")
def test_mesa_writes_no_token_for_an_empty_copy_pixels():
    """Measured on Mesa 22.3.6: glCopyPixels of no pixels writes nothing in feedback mode
    (glDrawPixels of none writes its token); GL 2.1 section 5.3 gives every glCopyPixels at a
    valid raster position its token, as glfixed writes it (test above)."""
    def scene(gl, glu):
        gl.glRasterPos2f(0.0, 0.0)
        gl.glCopyPixels(0, 0, 0, 0, gl.GL_COLOR)
        gl.glDrawPixels(0, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"")
        gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)

    assert [t for t, _ in _mesa_feedback(scene)] == [GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN]


@pytest.mark.needs("legacy")
def test_mesa_feeds_back_the_raster_colour_unclamped(glfixed_context):
    """Measured on Mesa 22.3.6: glRasterPos keeps the current colour unclamped and feeds it
    back so (glWindowPos clamps it); GL clamps the raster colour as a vertex's (glfixed)."""
    def scene(gl, glu):
        gl.glColor4f(2.0, -1.0, 0.5, 1.0)
        gl.glRasterPos2f(0.0, 0.0)
        gl.glBitmap(0, 0, 0.0, 0.0, 0.0, 0.0, None)
        gl.glWindowPos2f(3.0, 4.0)
        gl.glBitmap(0, 0, 0.0, 0.0, 0.0, 0.0, None)

    mesa = _mesa_feedback(scene)
    ours = parse(on_glfixed(glfixed_context, feedback_of(scene, GL_3D_COLOR))[0], GL_3D_COLOR)
    np.testing.assert_allclose(mesa[0][1][0, 3:], [2.0, -1.0, 0.5, 1.0])
    np.testing.assert_allclose(ours[0][1][0, 3:], [1.0, 0.0, 0.5, 1.0])
    np.testing.assert_allclose(mesa[1][1], ours[1][1], atol=1e-6)


# -- polygons drawn as lines or points (GL 2.1 section 5.3) ---------------------------------------


def _edge_flagged_quad(gl, flags, colours=None):
    """The square (-0.5, -0.5) .. (0.5, 0.5) as one GL_QUADS quad with per-vertex edge flags
    (and colours)."""
    gl.glBegin(gl.GL_QUADS)
    for k, (flag, (x, y)) in enumerate(zip(flags, ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)))):
        if colours is not None:
            gl.glColor3f(*colours[k])
        gl.glEdgeFlag(flag)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEdgeFlag(True)


def test_outlines_and_corners_by_hand(gl):
    """A quad in GL_LINE mode is its boundary edges from its last corner d: d->a (the reset
    token: the stipple counter restarts at each polygon), a->b, b->c, c->d, less the edges
    whose starting vertex has its edge flag off; in GL_POINT mode its flagged corners
    (a, d, b, c: those of the triangles a, b, d and b, c, d); a back face takes its
    face's mode; a culled one is nothing; under GL_FLAT the provoking (last) vertex's colour."""
    # identity matrices, viewport (8, 4, 40, 20): x = (x_ndc + 1) * 20 + 8, y = (y_ndc + 1) * 10 + 4
    a, b, c, d = (18, 9), (38, 9), (38, 19), (18, 19)

    def draw():
        gl.glShadeModel(gl.GL_FLAT)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
        _edge_flagged_quad(gl, (True, False, True, True),  # b starts no edge; d provokes
                           ((0.0, 0.0, 1.0), (0.0, 1.0, 1.0), (1.0, 1.0, 0.0), (1.0, 0.0, 0.0)))
        gl.glColor3f(0.0, 1.0, 0.0)
        gl.glFrontFace(gl.GL_CW)  # the same quad is a back face now
        _edge_flagged_quad(gl, (True, True, True, False))  # d: no corner
        gl.glEnable(gl.GL_CULL_FACE)  # culls the back face
        _edge_flagged_quad(gl, (True, True, True, True))

    _, items = _feedback(gl, GL_3D_COLOR, draw)
    tokens = [i[0] for i in items]
    assert tokens == [GL_LINE_RESET_TOKEN, GL_LINE_TOKEN, GL_LINE_TOKEN, GL_POINT_TOKEN, GL_POINT_TOKEN,
                      GL_POINT_TOKEN]
    ends = [[tuple(np.round(v.vertex[:2], 6)) for v in item[1:]] for item in items]
    assert ends == [[d, a], [a, b], [c, d], [a], [b], [c]]
    for item in items:
        for vertex in item[1:]:
            np.testing.assert_allclose(vertex.vertex[2], 0.5)
            np.testing.assert_allclose(vertex.color, [1, 0, 0, 1] if item[0] != GL_POINT_TOKEN else [0, 1, 0, 1])


def test_clipped_outline_has_no_edge_along_the_view_volume(gl):
    """A triangle cut by x = 1 keeps its own edges up to the cut, and no edge along it."""
    def draw():
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((-0.5, -0.5), (2.5, -0.5), (-0.5, 0.5)):
            gl.glVertex2f(*v)
        gl.glEnd()

    _, items = _feedback(gl, GL_2D, draw)
    ends = [[tuple(np.round(v.vertex[:2], 4)) for v in item[1:]] for item in items]
    # x = 1 is window x 48; the edge (2.5, -0.5) -> (-0.5, 0.5) crosses it at y = 0.5 - 1.5 / 3 = 0
    assert [i[0] for i in items] == [GL_LINE_RESET_TOKEN, GL_LINE_TOKEN, GL_LINE_TOKEN]
    assert ends == [[(18, 9), (48, 9)], [(48, 14), (18, 19)], [(18, 19), (18, 9)]]


@pytest.mark.needs("legacy")
def test_mesa_loses_per_vertex_edge_flags(glfixed_context):
    """Measured on Mesa 22.3.6: in feedback mode edge flags given per vertex count as off,
    even when every one is on: such a polygon drawn as lines or points feeds back nothing
    (the same polygon without per-vertex flags, and Mesa's drawing, honour them).  glfixed
    feeds back the flagged edges, as GL 2.1 section 5.3 says."""
    def scene(gl, glu):
        for mode in (gl.GL_LINE, gl.GL_POINT):
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
            _edge_flagged_quad(gl, (True, True, True, True))
            _edge_flagged_quad(gl, (True, False, True, True))
            gl.glPassThrough(1.0)

    mesa = [t for t, _ in _mesa_feedback(scene, GL_2D)]
    ours = [t for t, _ in parse(on_glfixed(glfixed_context, feedback_of(scene, GL_2D))[0], GL_2D)]
    assert mesa == [GL_PASS_THROUGH_TOKEN, GL_PASS_THROUGH_TOKEN]
    assert ours == [GL_LINE_RESET_TOKEN, *[GL_LINE_TOKEN] * 3, GL_LINE_RESET_TOKEN, *[GL_LINE_TOKEN] * 2,
                    GL_PASS_THROUGH_TOKEN, *[GL_POINT_TOKEN] * 4, *[GL_POINT_TOKEN] * 3, GL_PASS_THROUGH_TOKEN]
