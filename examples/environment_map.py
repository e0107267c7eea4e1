"""Environment mapping (the chapter's Figure 7-12): sphere-map texgen on a reflective sphere.

GL_SPHERE_MAP generates (s, t) from the eye-space reflection vector; the
texture is a sphere-map picture of a surrounding scene (sky above a
checkered floor), computed here.  Runs in a window; headless (``GLFIXED_GLUT=headless``, what ``make demo`` does)
it writes out/environment_map_000.png.
"""

import numpy as np

from glfixed.gl import *  # noqa: F403
from glfixed.glu import *  # noqa: F403
from glfixed.glut import *  # noqa: F403

envName = 0


def makeSphereMap(size=256):
    """What a mirror ball at the origin shows, looking down -z: the reflection
    direction r of texel (s, t) inverts GL's s = rx/m + 1/2, t = ry/m + 1/2."""
    s = (np.arange(size) + 0.5) / size
    sx, ty = np.meshgrid(2.0 * s - 1.0, 2.0 * s - 1.0)  # row 0 = t near 0 (GL order)
    d2 = sx * sx + ty * ty
    inside = d2 <= 1.0
    nz = np.sqrt(np.clip(1.0 - d2, 0.0, 1.0))
    # mirror-ball normal (sx, ty, nz); r = 2 (n.v) n - v with v = (0, 0, 1)
    rx, ry, rz = 2 * nz * sx, 2 * nz * ty, 2 * nz * nz - 1.0
    sky = np.stack([0.3 + 0.4 * (1 - ry), 0.5 + 0.3 * (1 - ry), np.ones_like(ry)], -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        fx, fz = rx / np.where(ry < 0, -ry, 1.0), rz / np.where(ry < 0, -ry, 1.0)
    checker = ((np.floor(fx * 2) + np.floor(fz * 2)) % 2)[..., None]
    floor = checker * np.array([0.9, 0.9, 0.85]) + (1 - checker) * np.array([0.2, 0.25, 0.2])
    image = np.where((ry < 0)[..., None], floor, sky)
    image[~inside] = (0.0, 0.0, 0.0)
    return (np.clip(image, 0, 1) * 255).astype(np.uint8)


def init():
    global envName
    glClearColor(0.3, 0.3, 0.3, 0.0)
    glEnable(GL_DEPTH_TEST)

    image = makeSphereMap()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    envName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, envName)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, image.shape[1], image.shape[0], 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)

    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.6, 0.6, 0.6, 1.0))

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glutSolidSphere(1.0, 64, 64)
    glFlush()


def keyboard(key, x, y):
    if key in (b"\x1b", "\x1b"):
        raise SystemExit(0)


def main():
    glutInit()
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(500, 500)
    glutCreateWindow(b"Environment mapping")
    init()
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
