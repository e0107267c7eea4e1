"""The SGIS extension modules PyOpenGL programs import (``OpenGL.GL.SGIS.*``), as glfixed provides them."""
