"""PyOpenGL's ``OpenGL.GL.ARB.multitexture``: the extension names of GL's core feature (see glfixed.gl.extension_names)."""

from glfixed.gl.extension_names import family

globals().update(family("ARB.multitexture"))
__all__ = list(family("ARB.multitexture"))
