"""PyOpenGL's ``OpenGL.GL.ARB.texture_env_dot3``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("ARB.texture_env_dot3"))
__all__ = list(family("ARB.texture_env_dot3"))
