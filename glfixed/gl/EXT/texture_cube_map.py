"""PyOpenGL's ``OpenGL.GL.EXT.texture_cube_map``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("EXT.texture_cube_map"))
__all__ = list(family("EXT.texture_cube_map"))
