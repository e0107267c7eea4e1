"""GLU 1.3 for glfixed, PyOpenGL-compatible names and signatures.

Replace ``from OpenGL.GLU import *`` with ``from glfixed.glu import *``.  By chapter:
:mod:`~glfixed.glu.quadrics` (gluSphere, gluCylinder, gluDisk ...),
:mod:`~glfixed.glu.matrices` (gluLookAt, gluPerspective, gluOrtho2D, gluPickMatrix,
gluProject, gluUnProject), :mod:`~glfixed.glu.mipmaps` (gluBuild*Mipmaps,
gluBuild*MipmapLevels, gluScaleImage), :mod:`~glfixed.glu.nurbs` (the NURBS renderer),
:mod:`~glfixed.glu.tess` (the polygon tessellator), :mod:`~glfixed.glu.info`
(gluErrorString, gluGetString, gluCheckExtension).  The ``GLU_*`` constants live in
:mod:`glfixed.constants`.
"""

from glfixed import constants as _constants
from glfixed.errors import GLError, GLUTError
from glfixed.gl.types import GLboolean, GLdouble, GLenum, GLfloat, GLint, GLsizei, GLubyte, GLvoid
from glfixed.glu.info import *  # noqa: F403
from glfixed.glu.matrices import *  # noqa: F403
from glfixed.glu.matrices import look_at_matrices, ortho_matrix, perspective_matrix  # noqa: F401
from glfixed.glu.mipmaps import *  # noqa: F403
from glfixed.glu.nurbs import *  # noqa: F403
from glfixed.glu.quadrics import *  # noqa: F403
from glfixed.glu.tess import *  # noqa: F403

globals().update({_name: getattr(_constants, _name) for _name in dir(_constants) if _name.startswith("GLU_")})
GLUTerror = GLUTError  # PyOpenGL's GLU namespace carries GLUT's error names too

__all__ = [_name for _name in dir() if _name.startswith(("glu", "GLU"))] + [
    "GLError", "GLboolean", "GLdouble", "GLenum", "GLfloat", "GLint", "GLsizei", "GLubyte", "GLvoid"]
