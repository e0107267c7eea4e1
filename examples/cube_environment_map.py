"""Environment mapping with a cube map (GL 1.3) beside the sphere map of Figure 7-12.

Both mirror balls reflect the same surroundings, sky above a checkered floor:

* left, ``GL_SPHERE_MAP`` (examples/environment_map.py): one picture of the
  surroundings as a mirror ball shows them *from one direction*; texgen turns the
  eye-space reflection vector into (s, t) in that picture.  It is tied to the eye: seen
  from above, the ball still shows the view from the front, sky on top;
* right, ``GL_TEXTURE_CUBE_MAP`` with ``GL_REFLECTION_MAP`` texgen on S, T and R: the
  surroundings as six faces of a cube, looked up by the reflection vector itself.  The
  texture matrix turns the eye-space vector back into world space (the inverse of the
  view's rotation), so the reflection is right from any viewpoint: seen from above, the
  view direction reflects upward over most of the ball, so its horizon sits low.

Both textures are mipmapped by GL 1.4's ``GL_GENERATE_MIPMAP`` (the floor's checkers
shrink toward the horizon).

Keys: ``a``/``d`` orbit the camera, ``w``/``s`` raise and lower it.  Runs in a window;
headless (``GLFIXED_GLUT=headless``, what ``make demo`` does) it writes
out/cube_environment_map_000.png.
"""

import math

import numpy as np

from environment_map import makeSphereMap
from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403

WIDTH, HEIGHT = 800, 400
sphereName = cubeName = 0
azimuth, elevation = 0.0, 30.0

#: each face's direction for its (sc, tc) in [-1, 1]: GL 2.1 table 3.21 read backwards
FACE_DIRECTIONS = {
    GL_TEXTURE_CUBE_MAP_POSITIVE_X: lambda sc, tc: (np.ones_like(sc), -tc, -sc),
    GL_TEXTURE_CUBE_MAP_NEGATIVE_X: lambda sc, tc: (-np.ones_like(sc), -tc, sc),
    GL_TEXTURE_CUBE_MAP_POSITIVE_Y: lambda sc, tc: (sc, np.ones_like(sc), tc),
    GL_TEXTURE_CUBE_MAP_NEGATIVE_Y: lambda sc, tc: (sc, -np.ones_like(sc), -tc),
    GL_TEXTURE_CUBE_MAP_POSITIVE_Z: lambda sc, tc: (sc, -tc, np.ones_like(sc)),
    GL_TEXTURE_CUBE_MAP_NEGATIVE_Z: lambda sc, tc: (-sc, -tc, -np.ones_like(sc)),
}


def surroundings(rx, ry, rz):
    """The world seen in direction r (world space): the sky, or the floor y = -1, checkered
    (the same world makeSphereMap pictures)."""
    sky = np.stack([0.3 + 0.4 * (1 - ry), 0.5 + 0.3 * (1 - ry), np.ones_like(ry)], -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        fx, fz = rx / np.where(ry < 0, -ry, 1.0), rz / np.where(ry < 0, -ry, 1.0)
    checker = ((np.floor(fx * 2) + np.floor(fz * 2)) % 2)[..., None]
    floor = checker * np.array([0.9, 0.9, 0.85]) + (1 - checker) * np.array([0.2, 0.25, 0.2])
    return np.clip(np.where((ry < 0)[..., None], floor, sky), 0.0, 1.0)


def makeCubeFace(face, size=128):
    """One face: the surroundings in the direction of each texel's centre (row 0 at tc = -1)."""
    c = (np.arange(size) + 0.5) / size * 2.0 - 1.0
    sc, tc = np.meshgrid(c, c)
    rx, ry, rz = FACE_DIRECTIONS[face](sc, tc)
    length = np.sqrt(rx * rx + ry * ry + rz * rz)
    return (surroundings(rx / length, ry / length, rz / length) * 255).astype(np.uint8)


def init():
    global sphereName, cubeName
    glClearColor(0.3, 0.3, 0.3, 0.0)
    glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    image = makeSphereMap()
    sphereName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, sphereName)
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, image.shape[1], image.shape[0], 0, GL_RGB, GL_UNSIGNED_BYTE, image)

    cubeName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, cubeName)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE)
    for face in FACE_DIRECTIONS:
        image = makeCubeFace(face)
        glTexImage2D(face, 0, GL_RGB, image.shape[1], image.shape[0], 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    for wrap in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.6, 0.6, 0.6, 1.0))

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def view():
    """The camera orbiting the ball; returns the view's rotation (world -> eye), 3x3."""
    a, e = math.radians(azimuth), math.radians(elevation)
    eye = (4.0 * math.cos(e) * math.sin(a), 4.0 * math.sin(e), 4.0 * math.cos(e) * math.cos(a))
    glLoadIdentity()
    gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    return np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4).T[:3, :3]


def sphere_mapped():
    glBindTexture(GL_TEXTURE_2D, sphereName)
    glEnable(GL_TEXTURE_2D)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glutSolidSphere(1.0, 64, 64)
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_GEN_T)
    glDisable(GL_TEXTURE_2D)


def cube_mapped(rotation):
    glBindTexture(GL_TEXTURE_CUBE_MAP, cubeName)
    glEnable(GL_TEXTURE_CUBE_MAP)
    for coord in (GL_S, GL_T, GL_R):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R):
        glEnable(cap)
    # eye-space reflection vectors back to world space: the inverse (transpose) of the view's rotation
    to_world = np.eye(4)
    to_world[:3, :3] = rotation.T
    glMatrixMode(GL_TEXTURE)
    glLoadMatrixf(np.ascontiguousarray(to_world.T, np.float32))  # column-major, as GL reads it
    glMatrixMode(GL_MODELVIEW)
    glutSolidSphere(1.0, 64, 64)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_CUBE_MAP):
        glDisable(cap)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glViewport(0, 0, WIDTH // 2, HEIGHT)
    view()
    sphere_mapped()
    glViewport(WIDTH // 2, 0, WIDTH // 2, HEIGHT)
    cube_mapped(view())
    glFlush()


def keyboard(key, x, y):
    global azimuth, elevation
    key = key.decode() if isinstance(key, bytes) else key
    if key == "\x1b":
        raise SystemExit(0)
    steps = {"a": (-10.0, 0.0), "d": (10.0, 0.0), "w": (0.0, 10.0), "s": (0.0, -10.0)}
    if key in steps:
        azimuth += steps[key][0]
        elevation = min(max(elevation + steps[key][1], -80.0), 80.0)
        glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(WIDTH, HEIGHT)
    glutCreateWindow(b"Environment mapping: sphere map (left), cube map (right)")
    init()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
