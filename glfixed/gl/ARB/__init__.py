"""The ARB extension modules PyOpenGL programs import (``OpenGL.GL.ARB.*``), as glfixed provides them."""
