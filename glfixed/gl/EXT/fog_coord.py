"""PyOpenGL's ``OpenGL.GL.EXT.fog_coord``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("EXT.fog_coord"))
__all__ = list(family("EXT.fog_coord"))
