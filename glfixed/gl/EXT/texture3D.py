"""PyOpenGL's ``OpenGL.GL.EXT.texture3D``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("EXT.texture3D"))
__all__ = list(family("EXT.texture3D"))
