"""Image comparison for glfixed's tests and for users' CI.

The rules, and why:

* **Same rasterizer: 1 LSB per channel** (``atol=1``, ``max_fraction=0``).
  glfixed's GPU path and Mesa's own fixed function both run on llvmpipe, so the
  same triangles cover the same pixels; only float rounding of the colour
  differs.  ANGLE's GLES1 tests (EXPECT_PIXEL_COLOR_NEAR with 1) and the ES1
  conformance suite (1 LSB + 2^-13) use the same bound.
* **Per-channel tolerance plus a cap on the share of differing pixels.**  A
  pixel fails when any channel differs by more than ``atol``; the image fails
  when more than ``max_fraction`` of the compared pixels fail (and, with
  ``max_abs``, when any pixel differs by more than that).  A mean or RMS alone
  hides local failures: one wrong triangle in a 512x512 image moves the RMS by
  a fraction of an LSB.
* **Edges are masked only between different rasterizers** (``mask_edges``,
  e.g. GPU vs the numpy reference).  Two rasterizers may disagree about which
  pixels a silhouette or a texel boundary covers by one pixel; inside a
  surface they must agree.  Never mask edges between two llvmpipe images: there
  a shifted edge is a real bug.
* **A failing comparison writes images**: ``expected.png``, ``actual.png`` and
  ``diff.png`` (differences amplified x32), so the failure can be seen.

Images are (H, W, 4) or (H, W, 3) uint8 arrays, written in the orientation
given (GL's row 0 = bottom stays the first PNG row: pass ``np.flipud(img)`` for
an upright picture).
"""

from __future__ import annotations

import math
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: the factor by which ``diff.png`` amplifies differences
DIFF_AMPLIFY = 32
#: colour jump (LSB, any channel) between neighbours that ``mask_edges`` treats
#: as an edge when no coverage is given; smooth shading moves a few LSB a pixel
EDGE_THRESHOLD = 8


@dataclass(frozen=True)
class ImageDiff:
    """The result of :func:`compare_images`."""

    shape: tuple[int, ...]
    atol: int
    max_fraction: float
    max_abs: int | None
    #: largest channel difference over the compared (unmasked) pixels
    max_abs_diff: int
    #: mean absolute channel difference over the compared pixels
    mean_abs_diff: float
    rms: float
    #: pixels with some channel differing by more than ``atol``
    over_count: int
    over_fraction: float
    compared: int
    masked: int
    #: (row, column) of the largest difference, or None if the images are equal
    worst: tuple[int, int] | None
    passed: bool

    def summary(self) -> str:
        """One paragraph a failing test can print."""
        verdict = "PASS" if self.passed else "FAIL"
        worst = f" at (row {self.worst[0]}, col {self.worst[1]})" if self.worst else ""
        cap = f", max_abs={self.max_abs}" if self.max_abs is not None else ""
        return (
            f"{verdict}: {self.over_count} of {self.compared} pixels ({self.over_fraction:.4%}) differ by "
            f"more than atol={self.atol} (allowed {self.max_fraction:.4%}{cap}); "
            f"max diff {self.max_abs_diff}{worst}, mean {self.mean_abs_diff:.3f}, rms {self.rms:.3f}; "
            f"{self.masked} edge pixels masked; image {self.shape}"
        )


def _as_image(a: np.ndarray, what: str) -> np.ndarray:
    a = np.asarray(a)
    if a.ndim != 3 or a.shape[2] not in (3, 4):
        raise ValueError(f"{what} must be (H, W, 3) or (H, W, 4), got shape {a.shape}")
    if a.dtype != np.uint8:
        raise ValueError(f"{what} must be uint8, got {a.dtype}")
    return a


def edge_mask(image: np.ndarray, width: int = 1, threshold: float = 0) -> np.ndarray:
    """Pixels within ``width`` pixels of a discontinuity, as an (H, W) bool array.

    ``image`` is (H, W) -- a coverage mask, object ids, alpha or a depth buffer
    -- or (H, W, C) colour.  A pixel is marked when its (2 * width + 1)^2
    neighbourhood holds two values that differ by more than ``threshold`` in
    some channel (bool inputs: any change).  Both sides of an edge are marked,
    so an edge that moved by up to ``width`` pixels stays inside the mask.

    Useful sources: ``depth < 1`` or the alpha of a frame cleared to alpha 0
    (silhouettes), a depth buffer with a threshold (occlusion boundaries).
    """
    a = np.asarray(image)
    if a.ndim == 2:
        a = a[..., None]
    if a.ndim != 3:
        raise ValueError(f"edge_mask needs (H, W) or (H, W, C), got shape {np.shape(image)}")
    if width < 1:
        return np.zeros(a.shape[:2], bool)
    a = a.astype(np.float64) if a.dtype != np.float64 else a
    lo, hi = a.copy(), a.copy()
    h, w = a.shape[:2]
    padded = np.pad(a, ((width, width), (width, width), (0, 0)), mode="edge")
    for dy in range(2 * width + 1):
        for dx in range(2 * width + 1):
            window = padded[dy : dy + h, dx : dx + w]
            np.minimum(lo, window, out=lo)
            np.maximum(hi, window, out=hi)
    return ((hi - lo) > threshold).any(axis=2)


def _excluded(
    expected: np.ndarray,
    mask: np.ndarray | None,
    mask_edges: bool,
    edge_width: int,
    coverage: tuple[np.ndarray, np.ndarray] | None,
) -> np.ndarray:
    """The (H, W) bool array of pixels :func:`compare_images` leaves out."""
    leave_out = np.zeros(expected.shape[:2], bool)
    if mask is not None:
        leave_out |= np.asarray(mask, bool)
    if mask_edges:
        if coverage is not None:
            for cov in coverage:
                leave_out |= edge_mask(cov, edge_width)
        else:
            leave_out |= edge_mask(expected, edge_width, EDGE_THRESHOLD)
    return leave_out


def compare_images(
    expected: np.ndarray,
    actual: np.ndarray,
    *,
    atol: int = 1,
    max_fraction: float = 0.0,
    max_abs: int | None = None,
    mask_edges: bool = False,
    edge_width: int = 1,
    coverage: tuple[np.ndarray, np.ndarray] | None = None,
    mask: np.ndarray | None = None,
) -> ImageDiff:
    """Compare two uint8 images channel by channel.

    Args:
        atol: largest per-channel difference (LSB) a pixel may have and still match.
        max_fraction: share of compared pixels allowed to exceed ``atol``.
        max_abs: if given, any compared pixel differing by more fails the image.
        mask_edges: leave out pixels near edges (for different rasterizers only).
            Edges come from ``coverage`` when given -- a pair of (H, W) label
            arrays (bool or ids) for the expected and actual image, e.g.
            ``depth < 1`` of each -- taking the edges of both; otherwise from colour jumps of more than
            :data:`EDGE_THRESHOLD` LSB in the *expected* image only, so that a
            stray wrong pixel in the actual image cannot mask itself.
        edge_width: how far (pixels) from an edge the mask reaches.
        mask: extra (H, W) bool array of pixels to leave out.
    """
    exp = _as_image(expected, "expected")
    act = _as_image(actual, "actual")
    if exp.shape != act.shape:
        raise ValueError(f"image shapes differ: expected {exp.shape}, actual {act.shape}")
    diff = np.abs(exp.astype(np.int16) - act.astype(np.int16))
    per_pixel = diff.max(axis=2)

    leave_out = _excluded(exp, mask, mask_edges, edge_width, coverage)
    keep = ~leave_out
    compared = int(keep.sum())

    kept = per_pixel[keep]
    over = kept > atol
    over_count = int(over.sum())
    over_fraction = over_count / compared if compared else 0.0
    kept_channels = diff[keep].astype(np.float64)
    max_abs_diff = int(kept.max()) if compared else 0
    mean = float(kept_channels.mean()) if compared else 0.0
    rms = float(np.sqrt((kept_channels**2).mean())) if compared else 0.0
    worst = None
    if max_abs_diff > 0:
        masked_pp = np.where(keep, per_pixel, -1)
        r, c = np.unravel_index(int(np.argmax(masked_pp)), masked_pp.shape)
        worst = (int(r), int(c))
    # "a share of f lets exactly floor(f * n) pixels through"; the epsilon keeps
    # 0.01 * 100 from rounding to 0.99999...
    allowed = math.floor(max_fraction * compared + 1e-9)
    passed = over_count <= allowed and (max_abs is None or max_abs_diff <= max_abs)
    return ImageDiff(
        shape=tuple(exp.shape),
        atol=atol,
        max_fraction=max_fraction,
        max_abs=max_abs,
        max_abs_diff=max_abs_diff,
        mean_abs_diff=mean,
        rms=rms,
        over_count=over_count,
        over_fraction=over_fraction,
        compared=compared,
        masked=int(leave_out.sum()),
        worst=worst,
        passed=passed,
    )


def _safe_name(name: str) -> str:
    """A test id as one folder name: ``tests/a.py::test_x[p1-2]`` -> ``tests_a.py_test_x_p1-2``."""
    cleaned = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._")
    return cleaned[:150] or "image"


def diff_image(expected: np.ndarray, actual: np.ndarray, amplify: int = DIFF_AMPLIFY) -> np.ndarray:
    """(H, W, 3) uint8: |expected - actual| * ``amplify``, clipped.

    RGB differences show in their own channel; an alpha difference shows as grey.
    """
    exp = _as_image(expected, "expected").astype(np.int32)
    act = _as_image(actual, "actual").astype(np.int32)
    d = np.abs(exp - act) * amplify
    out = d[..., :3]
    if d.shape[2] == 4:
        out = np.maximum(out, d[..., 3:4])
    return np.clip(out, 0, 255).astype(np.uint8)


def write_diff_images(
    expected: np.ndarray, actual: np.ndarray, folder: str | Path, name: str, *, mask: np.ndarray | None = None
) -> dict[str, Path]:
    """Write ``expected.png``, ``actual.png`` and ``diff.png`` (and ``mask.png`` if
    a mask is given) into ``folder/<name>/``; return their paths by kind."""
    from PIL import Image

    out = Path(folder) / _safe_name(name)
    out.mkdir(parents=True, exist_ok=True)
    exp = _as_image(expected, "expected")
    act = _as_image(actual, "actual")
    paths = {"expected": out / "expected.png", "actual": out / "actual.png", "diff": out / "diff.png"}
    Image.fromarray(np.ascontiguousarray(exp)).save(paths["expected"])
    Image.fromarray(np.ascontiguousarray(act)).save(paths["actual"])
    Image.fromarray(diff_image(exp, act)).save(paths["diff"])
    if mask is not None:
        paths["mask"] = out / "mask.png"
        Image.fromarray(np.asarray(mask, bool).astype(np.uint8) * 255).save(paths["mask"])
    return paths


def assert_images_close(
    expected: np.ndarray,
    actual: np.ndarray,
    *,
    name: str = "image",
    atol: int = 1,
    max_fraction: float = 0.0,
    max_abs: int | None = None,
    mask_edges: bool = False,
    edge_width: int = 1,
    coverage: tuple[np.ndarray, np.ndarray] | None = None,
    mask: np.ndarray | None = None,
    diff_dir: str | Path | None = None,
) -> ImageDiff:
    """:func:`compare_images`, raising AssertionError with the report and the
    folder of the written images when the comparison fails.

    ``diff_dir`` defaults to a new temporary folder.  Returns the report on success.
    """
    report = compare_images(
        expected, actual, atol=atol, max_fraction=max_fraction, max_abs=max_abs,
        mask_edges=mask_edges, edge_width=edge_width, coverage=coverage, mask=mask,
    )
    if report.passed:
        return report
    folder = Path(diff_dir) if diff_dir is not None else Path(tempfile.mkdtemp(prefix="glfixed-diff-"))
    leave_out = None
    if mask_edges or mask is not None:
        leave_out = _excluded(np.asarray(expected), mask, mask_edges, edge_width, coverage)
    paths = write_diff_images(expected, actual, folder, name, mask=leave_out)
    raise AssertionError(
        f"images differ ({name}): {report.summary()}\n"
        f"expected/actual/diff images written to {paths['diff'].parent}"
    )
