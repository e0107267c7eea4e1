"""PyOpenGL's ``OpenGL.GL.ARB.texture_border_clamp``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("ARB.texture_border_clamp"))
__all__ = list(family("ARB.texture_border_clamp"))
