"""The CPU reference renderer: the fixed-function pipeline written again in numpy.

It consumes the same :class:`~glfixed.frame.Frame` as the GPU backend and
shares no lighting or texturing code with the shaders, so that comparing the
two catches bugs in either.
"""

from .backend import CpuBackend

__all__ = ["CpuBackend"]
