"""The EXT extension modules PyOpenGL programs import (``OpenGL.GL.EXT.*``), as glfixed provides them."""
