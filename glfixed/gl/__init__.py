"""GL 1.x commands with PyOpenGL's names and signatures.

Replace ``from OpenGL.GL import *`` with ``from glfixed.gl import *``.  Commands
act on the current context (``glfixed.create_context`` or ``glutCreateWindow``)
and follow GL's error rules: a bad enum or value records an error for
``glGetError`` and changes nothing.
"""

from glfixed.constants import *  # noqa: F403
from glfixed.gl.evaluators import *  # noqa: F403
from glfixed.gl.fog import *  # noqa: F403
from glfixed.gl.fragment import *  # noqa: F403
from glfixed.gl.framebuffer import *  # noqa: F403
from glfixed.gl.lighting import *  # noqa: F403
from glfixed.gl.lists import *  # noqa: F403
from glfixed.gl.matrices import *  # noqa: F403
from glfixed.gl.raster import *  # noqa: F403
from glfixed.gl.rasterization import *  # noqa: F403
from glfixed.gl.selection import *  # noqa: F403
from glfixed.gl.state import *  # noqa: F403
from glfixed.gl.texture import *  # noqa: F403
from glfixed.gl.vertices import *  # noqa: F403
from glfixed.gl.types import *  # noqa: F403
from glfixed.gl.integer_attributes import *  # noqa: F403
from glfixed.gl.rect import *  # noqa: F403
from glfixed.gl.client import *  # noqa: F403
from glfixed.gl.pixels import *  # noqa: F403
from glfixed.gl.polymorphic import *  # noqa: F403
from glfixed.gl.multitexture import *  # noqa: F403
from glfixed.gl.extension_names import *  # noqa: F403
