"""PyOpenGL's ``OpenGL.GL.SGIS.generate_mipmap``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("SGIS.generate_mipmap"))
__all__ = list(family("SGIS.generate_mipmap"))
