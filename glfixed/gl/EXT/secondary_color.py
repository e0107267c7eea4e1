"""PyOpenGL's ``OpenGL.GL.EXT.secondary_color``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("EXT.secondary_color"))
__all__ = list(family("EXT.secondary_color"))
