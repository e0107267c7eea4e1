"""Headless moderngl contexts on Mesa: EGL (default) or OSMesa.

EGL goes through glcontext's surfaceless/device display; OSMesa through a small
ctypes loader that moderngl accepts as its context (``load_opengl_function``).
OSMesa left Mesa in 25.1, so it is optional; the errors say what to install.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import threading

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
        _osmesa_bound.value = True

    def __enter__(self) -> OSMesaLoader:
        """Make this context current (moderngl enters its context around GL work)."""
        _osmesa_bound.value = True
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


# -- reuse: moderngl 5.13 does not free everything it allocates for a context (about 40 KB
# per create/release, measured on EGL and OSMesa alike), so glfixed keeps the contexts its
# released glfixed contexts leave and hands them out again, per thread (a context current
# in one thread cannot be made current in another).  The GPU backend frees every GL object
# it made before it gives its context back, and sets all the state it needs at each draw.
_POOL_SIZE = 4
_pool: dict[tuple[str, int], list[moderngl.Context]] = {}
_pool_lock = threading.Lock()


def _reused(platform: str) -> moderngl.Context | None:
    with _pool_lock:
        contexts = _pool.get((platform, threading.get_ident()))
        return contexts.pop() if contexts else None


def give_back(ctx: moderngl.Context) -> None:
    """Done with ``ctx``: keep it for the next context this thread makes, or release it."""
    platform = getattr(ctx, "_glfixed_platform", None)
    with _pool_lock:
        if any(ctx is kept for kept in (k for pooled in _pool.values() for k in pooled)):
            return  # given back twice (a context released twice): it must not be handed out twice
        contexts = _pool.setdefault((platform, threading.get_ident()), [])
        if platform is not None and len(contexts) < _POOL_SIZE:
            contexts.append(ctx)
            return
    loader = getattr(ctx, "_glfixed_loader", None)
    ctx.release()
    if loader is not None:
        loader.release()


def _made(ctx: moderngl.Context, platform: str) -> tuple[moderngl.Context, str]:
    """A context as a new one comes: current (a reused one may not be), marked with its platform."""
    ctx._glfixed_platform = platform
    enter(ctx)
    return ctx, platform


# -- making a context current: Mesa's EGL and OSMesa share one "current context" per thread
# (libglapi), but EGL keeps its own record too and does nothing when asked to make current
# the context it thinks is current.  After an OSMesa context was current, that record is
# stale: GL commands would go to the OSMesa context (measured: an EGL context's image came
# back as another context's pixels).  So the first EGL context entered after OSMesa is
# released from EGL first, which makes the next make-current real.
_osmesa_bound = threading.local()


def enter(ctx: moderngl.Context) -> None:
    """Make ``ctx`` current in this thread, whatever platform was current before."""
    if getattr(ctx, "_glfixed_loader", None) is None and getattr(_osmesa_bound, "value", False):
        egl = _egl_library()
        display = egl.eglGetCurrentDisplay()
        if display:
            egl.eglMakeCurrent(display, None, None, None)
        _osmesa_bound.value = False
    ctx.__enter__()


_egl = None


def _egl_library() -> ctypes.CDLL:
    global _egl
    if _egl is None:
        _egl = ctypes.CDLL("libEGL.so.1")
        _egl.eglGetCurrentDisplay.restype = ctypes.c_void_p
        _egl.eglMakeCurrent.argtypes = [ctypes.c_void_p] * 4
    return _egl


def create_headless(backend: str = "auto") -> tuple[moderngl.Context, str]:
    """A moderngl context and the name of the platform that made it."""
    creators = {"egl": create_egl, "osmesa": create_osmesa}
    if backend in creators:
        return _made(_reused(backend) or creators[backend](), backend)
    if backend != "auto":
        raise ValueError(f"unknown headless platform {backend!r}: use 'auto', 'egl' or 'osmesa'")
    errors = []
    for name, create in creators.items():
        try:
            return _made(_reused(name) or create(), name)
        except ContextError as error:
            errors.append(str(error))
    raise ContextError("no headless GL context could be made:\n  " + "\n  ".join(errors))
