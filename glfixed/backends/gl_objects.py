"""Counting the live GL objects of a context by asking GL itself (``glIs*``).

For the memory check of ``make bench``: the count does not rely on glfixed's own
bookkeeping.  Each kind's names are scanned from 1 up to a freshly generated
name (Mesa hands out increasing names, so that bounds every name ever used) or
:data:`MIN_SCAN`, whichever is larger.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from typing import Any

#: scan at least this many names of each kind
MIN_SCAN = 4096

_GLuint = ctypes.c_uint
_IS = ctypes.CFUNCTYPE(ctypes.c_ubyte, _GLuint)
_GEN = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.POINTER(_GLuint))
_CREATE = ctypes.CFUNCTYPE(_GLuint)
_DELETE_ONE = ctypes.CFUNCTYPE(None, _GLuint)

#: kind -> (glIs*, glGen* or glCreate*, glDelete*)
_KINDS = {
    "buffers": ("glIsBuffer", "glGenBuffers", "glDeleteBuffers"),
    "vertex arrays": ("glIsVertexArray", "glGenVertexArrays", "glDeleteVertexArrays"),
    "textures": ("glIsTexture", "glGenTextures", "glDeleteTextures"),
    "samplers": ("glIsSampler", "glGenSamplers", "glDeleteSamplers"),
    "framebuffers": ("glIsFramebuffer", "glGenFramebuffers", "glDeleteFramebuffers"),
    "renderbuffers": ("glIsRenderbuffer", "glGenRenderbuffers", "glDeleteRenderbuffers"),
    "programs": ("glIsProgram", "glCreateProgram", "glDeleteProgram"),
}


def _loader() -> Any:
    name = ctypes.util.find_library("EGL") or "libEGL.so.1"
    egl = ctypes.CDLL(name)
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    return egl.eglGetProcAddress


def live_objects(ctx) -> dict[str, int]:
    """Live GL objects of each kind in the moderngl context ``ctx`` (an EGL context), made current here."""
    ctx.__enter__()
    proc = _loader()
    counts = {}
    for kind, (is_name, gen_name, delete_name) in _KINDS.items():
        is_object = _IS(proc(is_name.encode()))
        if gen_name.startswith("glCreate"):
            probe = int(_CREATE(proc(gen_name.encode()))())
            _DELETE_ONE(proc(delete_name.encode()))(probe)
        else:
            name = _GLuint(0)
            _GEN(proc(gen_name.encode()))(1, ctypes.byref(name))
            probe = int(name.value)
            _GEN(proc(delete_name.encode()))(1, ctypes.byref(name))
        counts[kind] = sum(1 for n in range(1, max(probe, MIN_SCAN) + 1) if is_object(n))
    return counts
