"""Enables, raster and per-fragment state, queries, errors and strings."""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import current_context, gl_command, outside_begin_end, tracker
from glfixed.gl.conversions import mapped_to_int, rounded_to_int
from glfixed.tracker import defaults


@gl_command
def glEnable(cap: int) -> None:
    tracker().enable(cap, True)


@gl_command
def glDisable(cap: int) -> None:
    tracker().enable(cap, False)


@outside_begin_end
def glIsEnabled(cap: int) -> bool:
    return tracker().is_enabled(cap)


@gl_command
def glShadeModel(mode: int) -> None:
    """GL_FLAT, GL_SMOOTH, or glfixed's GL_PER_FRAGMENT_GLFIXED (Phong shading)."""
    tracker().set_shade_model(mode)


@gl_command
def glCullFace(mode: int) -> None:
    tracker().set_raster(GL_CULL_FACE_MODE, mode, defaults.FACES)


@gl_command
def glFrontFace(mode: int) -> None:
    tracker().set_raster(GL_FRONT_FACE, mode, (GL_CW, GL_CCW))


@gl_command
def glDepthFunc(func: int) -> None:
    tracker().set_raster(GL_DEPTH_FUNC, func, defaults.DEPTH_FUNCS)


@gl_command
def glAlphaFunc(func: int, ref: float) -> None:
    """The alpha test's comparison and reference value (clamped to [0, 1])."""
    tracker().set_alpha_func(func, ref)


@gl_command
def glDepthMask(flag: bool) -> None:
    tracker().set_raster(GL_DEPTH_WRITEMASK, bool(flag))


@gl_command
def glBlendFunc(sfactor: int, dfactor: int) -> None:
    t = tracker()
    t.check_outside_begin_end("glBlendFunc")
    if sfactor not in defaults.BLEND_FACTORS or dfactor not in defaults.BLEND_FACTORS or dfactor == GL_SRC_ALPHA_SATURATE:
        raise GLError(GL_INVALID_ENUM, "glBlendFunc: unknown factor")
    t.set_raster(GL_BLEND_SRC, sfactor)
    t.set_raster(GL_BLEND_DST, dfactor)


@gl_command
def glPointSize(size: float) -> None:
    tracker().set_point_size(size)


@gl_command
def glLineWidth(width: float) -> None:
    tracker().set_line_width(width)


@gl_command
def glPolygonMode(face: int, mode: int) -> None:
    tracker().set_polygon_mode(face, mode)


@gl_command
def glViewport(x: int, y: int, width: int, height: int) -> None:
    tracker().set_viewport(x, y, width, height)


@gl_command
def glPixelStorei(pname: int, param: int) -> None:
    tracker().set_pixel_store(pname, int(param))


@gl_command
def glPixelStoref(pname: int, param: float) -> None:
    """The value rounded to the nearest integer (halves away from zero, as Mesa does)."""
    tracker().set_pixel_store(pname, int(rounded_to_int(float(param))))


@gl_command
def glHint(target: int, mode: int) -> None:
    """Record a hint (GL_FOG_HINT, GL_PERSPECTIVE_CORRECTION_HINT, ... with GL_FASTEST,
    GL_NICEST or GL_DONT_CARE); hints change neither glfixed's picture nor Mesa's."""
    t = tracker()
    t.check_outside_begin_end("glHint")
    if target not in defaults.HINT_TARGETS or mode not in defaults.HINT_MODES:
        raise GLError(GL_INVALID_ENUM, f"glHint({int(target):#x}, {int(mode):#x})")
    t.set_raster(int(target), int(mode))


@gl_command
def glDepthRange(near: float, far: float) -> None:
    """Map normalised device z to window z = near + (far - near) * (z + 1) / 2; both clamped to [0, 1]."""
    clamp = lambda v: min(max(float(v), 0.0), 1.0)  # noqa: E731 - GLclampd
    tracker().set_raster(GL_DEPTH_RANGE, (clamp(near), clamp(far)))


glDepthRangef = glDepthRange


@gl_command
def glSampleCoverage(value: float, invert: bool) -> None:
    """The multisample coverage value (clamped to [0, 1]) and inversion.  It acts on
    multisample framebuffers only; glfixed's are single-sample (GL_SAMPLE_BUFFERS is 0),
    so, as GL 2.1 section 4.1.3 says, it changes nothing there."""
    t = tracker()
    t.set_raster(GL_SAMPLE_COVERAGE_VALUE, min(max(float(value), 0.0), 1.0))
    t.set_raster(GL_SAMPLE_COVERAGE_INVERT, bool(invert))


@outside_begin_end
def glPushAttrib(mask: int) -> None:
    """Save the attribute groups in ``mask`` (GL_LIGHTING_BIT, GL_ENABLE_BIT, ...)."""
    t = tracker()
    if int(mask) & GL_LIGHTING_BIT:
        # the tracked material properties hold the current colour (GL 2.1 section 2.14.3)
        t.lighting.apply_color(t.tracked_material(), t.current_color)
    t.attributes.push(t, int(mask))


@outside_begin_end
def glPopAttrib() -> None:
    t = tracker()
    t.attributes.pop(t)


# -- queries ------------------------------------------------------------------
def _get(pname: int) -> tuple:
    return tracker().get(pname)


@outside_begin_end
def glGetFloatv(pname: int):
    """A matrix comes back as a 4x4 array in GL's memory layout (row i = column i), like PyOpenGL."""
    values = np.array(_get(pname), dtype=np.float32)
    if values.size == 16:
        return values.reshape(4, 4)
    return values if values.size != 1 else float(values[0])


@outside_begin_end
def glGetDoublev(pname: int):
    """glGetFloatv's values (GL keeps this state in single precision, as Mesa does) as
    float64 arrays, the type PyOpenGL's glGetDoublev returns."""
    values = np.array(_get(pname), dtype=np.float32).astype(np.float64)
    if values.size == 16:
        return values.reshape(4, 4)
    return values if values.size != 1 else float(values[0])


@outside_begin_end
def glGetIntegerv(pname: int):
    values = np.array(_get(pname), dtype=np.float64)
    if pname in _MAPPED_TO_INTEGERS:
        # colours, normals and depths map to the full integer range (GL 2.1 section 6.1.2),
        # truncated, from the value as Mesa keeps it: single precision but the clear depth
        ints = mapped_to_int(values, single_precision=pname != GL_DEPTH_CLEAR_VALUE)
    else:
        ints = rounded_to_int(values)  # nearest, halves away from zero, saturated
    return ints.astype(np.int32) if ints.size != 1 else int(ints[0])  # GLint, as PyOpenGL's arrays


_MAPPED_TO_INTEGERS = frozenset({
    GL_COLOR_CLEAR_VALUE, GL_CURRENT_COLOR, GL_LIGHT_MODEL_AMBIENT, GL_FOG_COLOR, GL_ALPHA_TEST_REF,
    GL_CURRENT_NORMAL, GL_DEPTH_RANGE, GL_DEPTH_CLEAR_VALUE, GL_CURRENT_RASTER_COLOR,
    GL_ACCUM_CLEAR_VALUE, GL_CURRENT_SECONDARY_COLOR, GL_CURRENT_RASTER_SECONDARY_COLOR,
})


@outside_begin_end
def glGetBooleanv(pname: int):
    values = np.array(_get(pname), dtype=np.float64) != 0
    return values.astype(np.uint8) if values.size != 1 else bool(values[0])  # GLboolean arrays, as PyOpenGL's


def glGetError() -> int:
    """Return and clear the first error recorded since the last call.

    Between glBegin and glEnd it is itself an error: it records GL_INVALID_OPERATION
    and returns 0 (GL 2.1 section 2.5).
    """
    t = tracker()
    if t.vertices.inside_begin_end:
        t.record_error(GLError(GL_INVALID_OPERATION, "glGetError between glBegin and glEnd"))
        return GL_NO_ERROR
    return t.get_error()


@outside_begin_end
def glGetString(name: int) -> bytes:
    info = current_context().info()
    strings = {
        GL_VENDOR: info.get("GL_VENDOR", "glfixed"),
        GL_RENDERER: f"glfixed ({current_context().backend_name}) on {info.get('GL_RENDERER', 'numpy')}",
        GL_VERSION: "2.1 glfixed",
        GL_EXTENSIONS: "GL_glfixed_per_fragment GL_glfixed_specular_model GL_glfixed_bump_map",
    }
    if name not in strings:
        raise GLError(GL_INVALID_ENUM, f"glGetString: {int(name):#x}")
    return strings[name].encode()


@outside_begin_end
def glFlush() -> None:
    """Submit the commands issued so far and start the GPU on them; returns without waiting."""
    current_context().submit()


@outside_begin_end
def glFinish() -> None:
    """Submit the commands issued so far and block until they have completed."""
    current_context().finish()
