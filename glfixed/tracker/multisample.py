"""The multisample fragment operations in effect (GL 2.1 section 4.1.3): what
GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE and GL_SAMPLE_COVERAGE with
glSampleCoverage do to a draw, as RenderState fields.

They act only while GL_MULTISAMPLE is enabled on a multisampled framebuffer, so the
fields say False otherwise.  They come between the scissor test and the alpha test:
with alpha-to-one in effect the alpha test compares alpha 1, so its outcome is the same
for every fragment, and the snapshot carries that outcome as the alpha test (off, or
GL_NEVER).
"""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_ALWAYS, GL_EQUAL, GL_GEQUAL, GL_GREATER, GL_LEQUAL, GL_LESS, GL_MULTISAMPLE, GL_NEVER, GL_NOTEQUAL,
    GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_SAMPLE_COVERAGE_INVERT,
    GL_SAMPLE_COVERAGE_VALUE,
)
from glfixed.frame import FramebufferConfig


def multisample_fields(caps: dict, raster: dict, config: FramebufferConfig) -> dict:
    """The RenderState fields of the multisample fragment operations in effect."""
    active = bool(caps[GL_MULTISAMPLE]) and config.samples > 0
    return {
        "sample_alpha_to_coverage": active and bool(caps[GL_SAMPLE_ALPHA_TO_COVERAGE]),
        "sample_alpha_to_one": active and bool(caps[GL_SAMPLE_ALPHA_TO_ONE]),
        "sample_coverage": active and bool(caps[GL_SAMPLE_COVERAGE]),
        "sample_coverage_value": float(raster[GL_SAMPLE_COVERAGE_VALUE]),
        "sample_coverage_invert": bool(raster[GL_SAMPLE_COVERAGE_INVERT]),
    }


def _passes(func: int, alpha: int, ref: int) -> bool:
    return {GL_NEVER: False, GL_LESS: alpha < ref, GL_EQUAL: alpha == ref, GL_LEQUAL: alpha <= ref,
            GL_GREATER: alpha > ref, GL_NOTEQUAL: alpha != ref, GL_GEQUAL: alpha >= ref, GL_ALWAYS: True}[func]


def alpha_test_fields(alpha_test: bool, func: int, ref: float, alpha_to_one: bool) -> dict:
    """``alpha_test`` and ``alpha_func`` as they act: with alpha-to-one in effect the test
    sees alpha 1 (255 against the reference's 8-bit value, as the test compares them), so
    it keeps every fragment (off) or none (GL_NEVER)."""
    if not (alpha_test and alpha_to_one):
        return {"alpha_test": alpha_test, "alpha_func": func}
    ref8 = int(np.rint(np.float32(min(max(ref, 0.0), 1.0)) * np.float32(255.0)))
    if _passes(func, 255, ref8):
        return {"alpha_test": False, "alpha_func": func}
    return {"alpha_test": True, "alpha_func": GL_NEVER}
