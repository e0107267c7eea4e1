"""The multisample fragment operations of GL 2.1 section 4.1.3 for one sample of the CPU
reference's multisampled framebuffer: which fragments keep that sample, and alpha-to-one.

GL leaves the samples a coverage value or an alpha selects to the implementation; these
are llvmpipe's, measured on Mesa 22.3.6 (its sample i at ``SAMPLE_POSITIONS_4X[i]``):

* glSampleCoverage(value, invert): the lowest floor(value x 4) samples (value in single
  precision), the others when inverted;
* GL_SAMPLE_ALPHA_TO_COVERAGE: sample i where alpha > i / 4 (single precision), the same
  at every pixel (no dithering).
"""

from __future__ import annotations

import numpy as np


def coverage_mask(value: float, invert: bool, samples: int) -> int:
    """glSampleCoverage's mask: bit i set where sample i is kept."""
    count = int(np.float32(value) * np.float32(samples))
    mask = (1 << min(max(count, 0), samples)) - 1
    return mask ^ ((1 << samples) - 1) if invert else mask


def sample_ops_apply(st) -> bool:
    """Whether any multisample fragment operation is in effect for the draw."""
    return st.sample_alpha_to_coverage or st.sample_alpha_to_one or st.sample_coverage


def keeps_sample(st, sample: int, samples: int, alpha: np.ndarray) -> np.ndarray:
    """Which fragments (of fragment alpha ``alpha``) cover sample ``sample`` after the
    coverage mask and alpha-to-coverage."""
    keep = np.ones(len(alpha), bool)
    if st.sample_coverage and not coverage_mask(st.sample_coverage_value, st.sample_coverage_invert, samples) >> sample & 1:
        keep[:] = False
    if st.sample_alpha_to_coverage:
        keep &= np.asarray(alpha, np.float32) > np.float32(sample / samples)
    return keep
