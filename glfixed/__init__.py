"""glfixed: OpenGL 1.x fixed-function lighting and texturing on modern shaders.

Three faces over one state tracker:

* ``glfixed.gl`` / ``glfixed.glu`` / ``glfixed.glut``: the GL 1.x API with
  PyOpenGL's names, for legacy programs;
* the scene API (:class:`Renderer`, :class:`Scene`, :class:`Light`,
  :class:`Material`, :class:`Mesh`, :class:`Camera`) for scripts;
* :func:`create_context` to pick the backend: GPU shaders on Mesa (EGL or
  OSMesa), the numpy CPU reference, or Mesa's legacy fixed function.
"""

from glfixed.context import BACKENDS, Context, create_context
from glfixed.errors import ContextError, GLError
from glfixed.frame import BACK, FRONT, FramebufferConfig
from glfixed.scene import Camera, CubeTexture, Light, Material, Mesh, Renderer, Scene, Texture

__all__ = [
    "BACK", "BACKENDS", "Camera", "Context", "CubeTexture", "ContextError", "FRONT", "FramebufferConfig", "GLError", "Light",
    "Material", "Mesh", "Renderer", "Scene", "Texture", "create_context",
]
__version__ = "0.1.0"
