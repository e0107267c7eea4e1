"""PyOpenGL's ``OpenGL.GL.SGIS.texture_lod``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("SGIS.texture_lod"))
__all__ = list(family("SGIS.texture_lod"))
