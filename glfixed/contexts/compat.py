"""A compatibility-profile GL context from PyOpenGL, for Mesa's own fixed function.

This is the oracle's context: PyOpenGL on EGL's surfaceless platform
(``EGL_PLATFORM_SURFACELESS_MESA``), ``eglBindAPI(EGL_OPENGL_API)`` and no
profile attribute, which gives Mesa's compatibility profile (glLight,
glMaterial, glTexEnv ... all real), rendering into an FBO with the buffers of a
:class:`~glfixed.frame.FramebufferConfig`: RGBA8 (RGB8 without alpha) colour
attachment 0 (the front buffer) and 1 (the back buffer, when double-buffered),
a DEPTH24_STENCIL8 or DEPTH_COMPONENT32 renderbuffer, all with 4 samples when
multisampled (read through a single-sample twin, :meth:`CompatContext.bind_for_reading`).

Which PyOpenGL platform serves EGL depends on its version:

* PyOpenGL 4.x has one ``LinuxPlatform`` that asks EGL and GLX at run time which
  one holds the current context, so the compatibility context works whatever
  was imported first, even beside a GLX window (a GLUT program's), whose context
  :meth:`CompatContext.current` puts back afterwards.
* PyOpenGL 3.1.x fixes its platform when ``OpenGL.platform`` is first imported,
  from ``PYOPENGL_PLATFORM``.  Importing this module sets that variable to
  ``"egl"`` when nothing has imported PyOpenGL's platform yet, so under 3.1.x
  **import this module before anything imports OpenGL.GL** (it stays out of
  ``glfixed/__init__``, so that a user's own PyOpenGL + GLX program is not
  switched to EGL behind their back).  If PyOpenGL 3.1.x was already loaded
  with another platform, :func:`create_compat_context` raises
  :class:`~glfixed.errors.ContextError` saying so.

The context does not stay current behind other code's back: every
:class:`CompatContext` method that issues GL runs inside :meth:`CompatContext.current`,
which makes it current and afterwards restores whatever EGL context was
current before (a moderngl context, for instance), so the GPU backend and this
one can live in the same thread.
"""

from __future__ import annotations

import contextlib
import ctypes
import importlib.metadata
import os
import sys
from collections.abc import Iterator
from typing import Any

from glfixed.errors import ContextError
from glfixed.frame import FramebufferConfig

EGL_PLATFORM_SURFACELESS_MESA = 0x31DD

_INSTALL_HINT = (
    "install PyOpenGL (pip install PyOpenGL) and Mesa's EGL (Debian: apt install libegl1 "
    "libegl-mesa0 libgl1-mesa-dri)"
)


def _pyopengl_major() -> int | None:
    """PyOpenGL's major version from its metadata (no import), None if not installed."""
    try:
        return int(importlib.metadata.version("PyOpenGL").split(".")[0])
    except (importlib.metadata.PackageNotFoundError, ValueError):
        return None


def _chosen_platform() -> Any:
    """The platform object PyOpenGL already chose, or None if it has not chosen."""
    platform = sys.modules.get("OpenGL.platform")
    return getattr(platform, "PLATFORM", None) if platform is not None else None


def _serves_egl(platform: Any) -> bool:
    """Whether a PyOpenGL platform can drive an EGL context: 3.1.x's EGLPlatform, or
    4.x's LinuxPlatform, which picks EGL or GLX per call from the current context."""
    name = type(platform).__name__
    return "EGL" in name.upper() or name == "LinuxPlatform"


# PyOpenGL 3.1.x: choose EGL before anyone imports OpenGL.GL.  4.x chooses per
# context at run time and a user's GLX program must keep its platform key.
if _chosen_platform() is None and (_pyopengl_major() or 0) < 4:
    os.environ["PYOPENGL_PLATFORM"] = "egl"


def _load() -> tuple[Any, Any]:
    """Import PyOpenGL's EGL and GL modules, or raise ContextError saying why not."""
    platform = _chosen_platform()
    if platform is not None and not _serves_egl(platform):
        raise ContextError(
            f"PyOpenGL was already imported with the {type(platform).__name__} platform; the "
            "compatibility context needs PYOPENGL_PLATFORM=egl. Import glfixed.contexts.compat (or "
            "glfixed.backends.legacy) before anything imports OpenGL.GL, run with "
            "PYOPENGL_PLATFORM=egl in the environment, or install PyOpenGL 4, which "
            "picks EGL or GLX at run time."
        )
    try:
        from OpenGL import EGL, GL
    except ImportError as exc:
        raise ContextError(f"PyOpenGL with EGL is not available ({exc}); {_INSTALL_HINT}") from exc
    except Exception as exc:  # PyOpenGL raises assorted errors when libEGL/libGL is missing
        raise ContextError(f"PyOpenGL could not load EGL/GL ({exc}); {_INSTALL_HINT}") from exc
    return EGL, GL


def _ptr(handle: Any) -> int:
    """An EGL handle as an int (0 for EGL_NO_*), for comparisons."""
    if handle is None:
        return 0
    return ctypes.cast(handle, ctypes.c_void_p).value or 0


class _GlxBinding:
    """The GLX context current in this thread, released so that EGL can bind its own."""

    def __init__(self, lib: ctypes.CDLL, display: int, draw: int, read: int, context: int) -> None:
        self.lib, self.display, self.draw, self.read, self.context = lib, display, draw, read, context

    @staticmethod
    def _library() -> ctypes.CDLL | None:
        """libGLX if this process loaded it (no GLX context can be current otherwise)."""
        for name in ("libGLX.so.0", "libGL.so.1"):
            try:
                lib = ctypes.CDLL(name, mode=os.RTLD_NOLOAD | ctypes.RTLD_GLOBAL)
            except OSError:
                continue
            if hasattr(lib, "glXGetCurrentContext"):
                for fn in ("glXGetCurrentContext", "glXGetCurrentDisplay"):
                    getattr(lib, fn).restype = ctypes.c_void_p
                for fn in ("glXGetCurrentDrawable", "glXGetCurrentReadDrawable"):
                    getattr(lib, fn).restype = ctypes.c_ulong
                lib.glXMakeContextCurrent.argtypes = (ctypes.c_void_p, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_void_p)
                return lib
        return None

    @classmethod
    def take(cls) -> _GlxBinding | None:
        """Release the current GLX context and return how to restore it (None: none was current)."""
        lib = cls._library()
        if lib is None or not lib.glXGetCurrentContext():
            return None
        binding = cls(lib, lib.glXGetCurrentDisplay(), lib.glXGetCurrentDrawable(),
                      lib.glXGetCurrentReadDrawable(), lib.glXGetCurrentContext())
        lib.glXMakeContextCurrent(binding.display, 0, 0, None)
        return binding

    def restore(self) -> None:
        self.lib.glXMakeContextCurrent(self.display, self.draw, self.read, self.context)


class CompatContext:
    """A compatibility-profile context made current without a surface, plus an FBO."""

    def __init__(self, width: int, height: int, config: FramebufferConfig | None = None) -> None:
        self.EGL, self.GL = _load()
        EGL = self.EGL
        self.width = int(width)
        self.height = int(height)
        self.config = config if config is not None else FramebufferConfig()
        self._fbo = 0
        self._resolve_fbo = 0
        self._renderbuffers: list[int] = []
        self.context = None
        try:
            self.display = EGL.eglGetPlatformDisplayEXT(
                EGL_PLATFORM_SURFACELESS_MESA, EGL.EGL_DEFAULT_DISPLAY, None
            )
        except Exception as exc:
            raise ContextError(
                f"EGL has no surfaceless platform (eglGetPlatformDisplayEXT failed: {exc}); "
                f"Mesa's EGL is needed: {_INSTALL_HINT}"
            ) from exc
        if not _ptr(self.display):
            raise ContextError(f"EGL surfaceless display unavailable; {_INSTALL_HINT}")
        major, minor = EGL.EGLint(), EGL.EGLint()
        if not EGL.eglInitialize(self.display, ctypes.pointer(major), ctypes.pointer(minor)):
            raise ContextError(f"eglInitialize failed on the surfaceless display; {_INSTALL_HINT}")
        if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
            raise ContextError("eglBindAPI(EGL_OPENGL_API) failed: this EGL offers no desktop OpenGL")
        # EGL_SURFACE_TYPE defaults to WINDOW_BIT, which the surfaceless platform lacks
        attrs = (EGL.EGLint * 5)(
            EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_NONE
        )
        config = EGL.EGLConfig()
        count = EGL.EGLint()
        if not EGL.eglChooseConfig(self.display, attrs, ctypes.pointer(config), 1, ctypes.pointer(count)) or count.value < 1:
            raise ContextError("EGL has no config with EGL_OPENGL_BIT (desktop OpenGL) on this system")
        # no EGL_CONTEXT_OPENGL_PROFILE_MASK: Mesa then gives the compatibility profile
        self.context = EGL.eglCreateContext(self.display, config, EGL.EGL_NO_CONTEXT, None)
        if not _ptr(self.context):
            raise ContextError("eglCreateContext failed: no compatibility-profile OpenGL context")
        with self.current():
            version = self.GL.glGetString(self.GL.GL_VERSION) or b""
            if b"Compatibility" not in version and not version.startswith((b"1.", b"2.", b"3.0")):
                raise ContextError(
                    f"EGL gave a core-profile context ({version.decode(errors='replace')}); "
                    "Mesa's fixed function needs a compatibility profile"
                )
            self._make_fbo()

    @contextlib.contextmanager
    def current(self) -> Iterator[None]:
        """Make this context current (and its FBO bound); restore the previous one after.

        A GLX context current in this thread (a GLUT or pyglet window's) is released
        first, since EGL refuses to make a context current over another API's
        (EGL_BAD_ACCESS), and made current again afterwards.
        """
        EGL = self.EGL
        prev_ctx = EGL.eglGetCurrentContext()
        if _ptr(prev_ctx) == _ptr(self.context):
            yield
            return
        prev = (
            EGL.eglGetCurrentDisplay(),
            EGL.eglGetCurrentSurface(EGL.EGL_DRAW),
            EGL.eglGetCurrentSurface(EGL.EGL_READ),
            prev_ctx,
        )
        glx = _GlxBinding.take() if not _ptr(prev_ctx) else None
        if not EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, self.context):
            if glx is not None:
                glx.restore()
            raise ContextError("eglMakeCurrent failed for the compatibility context")
        try:
            if self._fbo:
                self.GL.glBindFramebuffer(self.GL.GL_FRAMEBUFFER, self._fbo)
            yield
        finally:
            # Another library's context was current: put it back.  None was: leave
            # ours current (cheaper for the next call, harmless to others).
            if glx is not None:
                EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
                glx.restore()
            elif _ptr(prev[3]):
                try:
                    EGL.eglMakeCurrent(*prev)
                except Exception:  # noqa: BLE001
                    # the previous context was destroyed while current (EGL
                    # defers that until it is released): nothing to restore
                    pass

    def _make_fbo(self) -> None:
        GL = self.GL
        if self.config.samples:
            self._resolve_fbo = self._storage(0)
        self._fbo = self._storage(self.config.samples)
        default = self.attachment(self.config.default_buffer)
        GL.glDrawBuffer(default)
        GL.glReadBuffer(default)

    def _storage(self, samples: int) -> int:
        """A framebuffer object with this context's buffers, left bound."""
        GL, config = self.GL, self.config
        fbo = int(GL.glGenFramebuffers(1))
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        color = GL.GL_RGBA8 if config.alpha else GL.GL_RGB8
        parts = [(color, GL.GL_COLOR_ATTACHMENT0 + k) for k in range(len(config.color_buffers))]
        if config.depth_bits == 32:
            parts.append((GL.GL_DEPTH_COMPONENT32, GL.GL_DEPTH_ATTACHMENT))
        elif config.depth_bits or config.stencil_bits:
            parts.append((GL.GL_DEPTH24_STENCIL8, GL.GL_DEPTH_STENCIL_ATTACHMENT))
        for fmt, attachment in parts:
            rb = int(GL.glGenRenderbuffers(1))
            self._renderbuffers.append(rb)
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
            GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, samples, fmt, self.width, self.height)
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, rb)
        status = GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER)
        if status != GL.GL_FRAMEBUFFER_COMPLETE:
            raise ContextError(f"compatibility context FBO incomplete (status 0x{int(status):04X}) for {config}")
        return fbo

    def attachment(self, buffer: int) -> int:
        """The colour attachment that holds ``buffer`` (FRONT: 0, BACK: 1)."""
        return self.GL.GL_COLOR_ATTACHMENT0 + self.config.color_buffers.index(buffer)

    def bind_for_reading(self, buffer: int | None, bits: int) -> None:
        """Bind the read framebuffer for glReadPixels of ``buffer`` (a colour buffer, or
        None for depth/stencil ``bits``): the FBO itself, or for a multisampled one its
        single-sample twin after a resolving blit.  Call :meth:`rebind` after reading."""
        GL = self.GL
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._fbo)
        if buffer is not None:
            GL.glReadBuffer(self.attachment(buffer))
        if not self._resolve_fbo:
            return
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, self._resolve_fbo)
        if buffer is not None:
            GL.glDrawBuffer(self.attachment(buffer))
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glColorMask(True, True, True, True)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glStencilMask(0xFF)
        w, h = self.width, self.height
        GL.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, bits, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._resolve_fbo)
        if buffer is not None:
            GL.glReadBuffer(self.attachment(buffer))

    def rebind(self) -> None:
        """Bind the FBO again for drawing and reading."""
        self.GL.glBindFramebuffer(self.GL.GL_FRAMEBUFFER, self._fbo)

    def _free_fbo(self) -> None:
        GL = self.GL
        if self._fbo:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            GL.glDeleteFramebuffers(1, [self._fbo])
            if self._resolve_fbo:
                GL.glDeleteFramebuffers(1, [self._resolve_fbo])
            GL.glDeleteRenderbuffers(len(self._renderbuffers), self._renderbuffers)
        self._fbo = self._resolve_fbo = 0
        self._renderbuffers = []

    def resize(self, width: int, height: int) -> None:
        """Reallocate the FBO at a new size (contents become undefined)."""
        with self.current():
            self._free_fbo()
            self.width, self.height = int(width), int(height)
            self._make_fbo()

    def info(self) -> dict[str, str]:
        """GL_VENDOR, GL_RENDERER and GL_VERSION of the compatibility context."""
        GL = self.GL
        with self.current():
            return {
                key: (GL.glGetString(enum) or b"").decode(errors="replace")
                for key, enum in (("GL_VENDOR", GL.GL_VENDOR), ("GL_RENDERER", GL.GL_RENDERER), ("GL_VERSION", GL.GL_VERSION))
            }

    def release(self) -> None:
        """Destroy the FBO and the context.  The display is left initialised: it is
        shared by every context on the surfaceless platform in this process."""
        if not _ptr(self.context):
            return
        EGL = self.EGL
        with self.current():
            self._free_fbo()
        if _ptr(EGL.eglGetCurrentContext()) == _ptr(self.context):
            EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
        EGL.eglDestroyContext(self.display, self.context)
        self.context = None


def create_compat_context(width: int, height: int, config: FramebufferConfig | None = None) -> CompatContext:
    """A compatibility-profile context with a ``width`` x ``height`` FBO with ``config``'s
    buffers (default: RGBA8 colour, 24-bit depth, 8-bit stencil).

    Raises:
        ContextError: PyOpenGL or Mesa's EGL is missing, or no compatibility
            profile can be made; the message says what to install or do.
    """
    return CompatContext(width, height, config)


_available: tuple[bool, str] | None = None


def compat_available() -> tuple[bool, str]:
    """(True, renderer) if a compatibility context can be made here, else (False, reason).

    The probe runs once per process; tests use the reason for ``pytest.skip``.
    """
    global _available
    if _available is None:
        try:
            ctx = create_compat_context(4, 4)
        except ContextError as exc:
            _available = (False, str(exc))
        else:
            _available = (True, ctx.info()["GL_RENDERER"])
            ctx.release()
    return _available
