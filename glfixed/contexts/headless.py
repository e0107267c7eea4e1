"""Headless moderngl contexts on Mesa: EGL (default) or OSMesa.

EGL goes through glcontext's surfaceless/device display; OSMesa through a small
ctypes loader that moderngl accepts as its context (``load_opengl_function``).
OSMesa left Mesa in 25.1, so it is optional; the errors say what to install.
"""

from __future__ import annotations

import ctypes
import ctypes.util

import moderngl

from glfixed.errors import ContextError

_REQUIRE = 330

EGL_HELP = (
    "install Mesa's EGL and software renderer: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri "
    "(or try backend='osmesa' with libosmesa6, or backend='cpu' which needs no GL)"
)
OSMESA_HELP = "install OSMesa: apt-get install libosmesa6 (or use backend='egl', the default)"


def create_egl() -> moderngl.Context:
    try:
        return moderngl.create_context(standalone=True, backend="egl", require=_REQUIRE)
    except Exception as error:  # glcontext raises bare Exceptions with terse messages
        raise ContextError(f"could not create an EGL context ({error}); {EGL_HELP}") from error


class OSMesaLoader:
    """A moderngl context loader for an OSMesa core-profile context."""

    OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE = 0x22, 0x1908, 0x33, 0x34
    OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION = 0x36, 0x37
    GL_UNSIGNED_BYTE = 0x1401

    def __init__(self) -> None:
        name = ctypes.util.find_library("OSMesa") or "libOSMesa.so.8"
        try:
            self.lib = ctypes.CDLL(name)
        except OSError as error:
            raise ContextError(f"libOSMesa not found ({error}); {OSMESA_HELP}") from error
        lib = self.lib
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        lib.OSMesaGetCurrentContext.restype = ctypes.c_void_p
        self._saved: list[int | None] = []
        attributes = (ctypes.c_int * 11)(
            self.OSMESA_FORMAT, self.OSMESA_RGBA, self.OSMESA_PROFILE, self.OSMESA_CORE_PROFILE,
            self.OSMESA_CONTEXT_MAJOR_VERSION, 3, self.OSMESA_CONTEXT_MINOR_VERSION, 3, 0, 0, 0)
        self.handle = lib.OSMesaCreateContextAttribs(attributes, None)
        if not self.handle:
            raise ContextError("OSMesaCreateContextAttribs failed to make a GL 3.3 core context; " + OSMESA_HELP)
        # glfixed renders into its own framebuffer object; OSMesa only needs some buffer
        self._buffer = (ctypes.c_ubyte * 4)()
        if not lib.OSMesaMakeCurrent(self.handle, self._buffer, self.GL_UNSIGNED_BYTE, 1, 1):
            raise ContextError("OSMesaMakeCurrent failed; " + OSMESA_HELP)

    def __enter__(self) -> OSMesaLoader:
        """Make this context current (moderngl enters its context around GL work)."""
        self._saved.append(self.lib.OSMesaGetCurrentContext())
        self.lib.OSMesaMakeCurrent(self.handle, self._buffer, self.GL_UNSIGNED_BYTE, 1, 1)
        return self

    def __exit__(self, *exc) -> None:
        previous = self._saved.pop() if self._saved else None
        if previous and previous != self.handle:
            # OSMesa needs a buffer to make a context current; glfixed's own OSMesa
            # contexts never draw to it, so this loader's buffer serves
            self.lib.OSMesaMakeCurrent(previous, self._buffer, self.GL_UNSIGNED_BYTE, 1, 1)

    def load_opengl_function(self, name: str) -> int:
        return self.lib.OSMesaGetProcAddress(name.encode()) or 0

    def load(self, name: str) -> int:
        return self.load_opengl_function(name)

    def release(self) -> None:
        if self.handle:
            self.lib.OSMesaDestroyContext(self.handle)
            self.handle = None


def create_osmesa() -> moderngl.Context:
    loader = OSMesaLoader()
    ctx = moderngl.create_context(context=loader, require=_REQUIRE)
    ctx._glfixed_loader = loader  # keep the OSMesa context alive with the moderngl one
    return ctx


def create_headless(backend: str = "auto") -> tuple[moderngl.Context, str]:
    """A moderngl context and the name of the platform that made it."""
    if backend == "egl":
        return create_egl(), "egl"
    if backend == "osmesa":
        return create_osmesa(), "osmesa"
    if backend != "auto":
        raise ValueError(f"unknown headless platform {backend!r}: use 'auto', 'egl' or 'osmesa'")
    errors = []
    for name, create in (("egl", create_egl), ("osmesa", create_osmesa)):
        try:
            return create(), name
        except ContextError as error:
            errors.append(str(error))
    raise ContextError("no headless GL context could be made:\n  " + "\n  ".join(errors))
