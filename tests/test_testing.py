"""glfixed.testing: image comparison rules, diff images and the pytest fixture."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from importlib.metadata import entry_points
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from glfixed.testing import DIFF_AMPLIFY, assert_images_close, compare_images, edge_mask, write_diff_images


def gradient(h: int = 16, w: int = 16, channels: int = 4) -> np.ndarray:
    """A smooth image: neighbours differ by at most 2 LSB."""
    y, x = np.mgrid[0:h, 0:w]
    img = np.zeros((h, w, channels), np.uint8)
    img[..., 0] = 40 + 2 * x
    img[..., 1] = 60 + y
    img[..., 2] = 90
    if channels == 4:
        img[..., 3] = 255
    return img


def test_identical_images_pass():
    img = gradient()
    report = compare_images(img, img.copy())
    assert report.passed
    assert report.max_abs_diff == 0 and report.over_count == 0 and report.worst is None
    assert report.compared == 16 * 16
    assert "PASS" in report.summary()
    assert assert_images_close(img, img.copy(), name="same").passed


def test_one_lsb_passes_two_fail_and_writes_images(tmp_path: Path):
    exp = gradient()
    act = exp.copy()
    act[3, 7, 1] += 1
    assert compare_images(exp, act, atol=1).passed
    act[3, 7, 1] += 1  # now off by 2
    report = compare_images(exp, act, atol=1)
    assert not report.passed
    assert (report.max_abs_diff, report.over_count, report.worst) == (2, 1, (3, 7))

    with pytest.raises(AssertionError) as err:
        assert_images_close(exp, act, name="tests/x.py::test_y[a-1]", atol=1, diff_dir=tmp_path)
    message = str(err.value)
    assert "FAIL" in message and "1 of 256" in message
    folder = tmp_path / "tests_x.py_test_y_a-1"
    assert str(folder) in message
    for f in ("expected.png", "actual.png", "diff.png"):
        assert (folder / f).is_file(), f
    np.testing.assert_array_equal(np.asarray(Image.open(folder / "expected.png")), exp)
    np.testing.assert_array_equal(np.asarray(Image.open(folder / "actual.png")), act)
    diff = np.array(Image.open(folder / "diff.png"))
    assert diff.shape == (16, 16, 3)
    assert diff[3, 7].tolist() == [0, 2 * DIFF_AMPLIFY, 0]  # amplified, in its channel
    diff[3, 7] = 0
    assert not diff.any()


def test_default_diff_dir_is_a_temporary_folder():
    exp = gradient()
    act = exp.copy()
    act[0, 0, 0] = 0
    with pytest.raises(AssertionError, match="written to (.+)") as err:
        assert_images_close(exp, act, name="tmp")
    folder = Path(str(err.value).rsplit("written to ", 1)[1].strip())
    assert (folder / "diff.png").is_file()


def test_alpha_difference_shows_in_diff(tmp_path: Path):
    exp = gradient()
    act = exp.copy()
    act[1, 1, 3] = 250
    assert not compare_images(exp, act).passed
    diff = write_diff_images(exp, act, tmp_path, "alpha")["diff"]
    assert np.asarray(Image.open(diff))[1, 1].tolist() == [5 * DIFF_AMPLIFY] * 3


def test_max_fraction_lets_exactly_that_share_through():
    exp = gradient(10, 10, 3)  # 100 pixels
    act = exp.copy()
    act[2, 2, 0] += 5
    act[7, 4, 2] += 9
    assert compare_images(exp, act, max_fraction=0.02).passed  # 2 of 100
    assert not compare_images(exp, act, max_fraction=0.019).passed
    assert not compare_images(exp, act, max_fraction=0.01).passed
    act[5, 5, 1] += 3
    assert not compare_images(exp, act, max_fraction=0.02).passed  # 3 of 100
    assert compare_images(exp, act, max_fraction=0.03).passed


def test_max_abs_caps_the_allowed_pixels():
    exp = gradient(10, 10, 3)
    act = exp.copy()
    act[2, 2, 0] += 40
    assert compare_images(exp, act, max_fraction=0.05).passed
    assert not compare_images(exp, act, max_fraction=0.05, max_abs=3).passed


def _object(h: int, w: int, first_col: int) -> np.ndarray:
    """A flat grey object from column ``first_col`` on, over a black background."""
    img = np.zeros((h, w, 4), np.uint8)
    img[..., 3] = 255
    img[:, first_col:, :3] = 200
    return img


def test_edge_mask_excludes_a_shifted_edge_not_an_interior_difference():
    exp = _object(16, 16, 6)
    for shift in (-1, 1):
        act = _object(16, 16, 6 + shift)
        assert not compare_images(exp, act).passed
        report = compare_images(exp, act, mask_edges=True)
        assert report.passed, report.summary()
        assert report.masked == 16 * 2  # columns 5 and 6 of the expected image

    act = _object(16, 16, 7)
    act[8, 12, 0] -= 2  # inside the object, far from the edge
    report = compare_images(exp, act, mask_edges=True)
    assert not report.passed and report.worst == (8, 12)


def test_a_stray_pixel_cannot_mask_itself():
    exp = _object(16, 16, 6)
    act = exp.copy()
    act[8, 12, :3] = 0  # a 200 LSB hole: an "edge" in the actual image only
    assert not compare_images(exp, act, mask_edges=True).passed


def test_mask_from_coverage_of_both_images():
    exp = _object(16, 16, 6)
    act = _object(16, 16, 8)  # moved by 2: a width-1 mask of one image is not enough
    cov = (exp[..., 0] > 0, act[..., 0] > 0)
    assert not compare_images(exp, act, mask_edges=True).passed
    assert compare_images(exp, act, mask_edges=True, coverage=cov).passed
    act[3, 13, 1] = 190  # interior
    assert not compare_images(exp, act, mask_edges=True, coverage=cov).passed


def test_edge_mask_definition():
    cov = np.zeros((7, 7), bool)
    cov[2:5, 2:5] = True
    m1 = edge_mask(cov)
    expected = np.zeros((7, 7), bool)
    expected[1:6, 1:6] = True
    expected[3, 3] = False  # the centre's whole 3x3 is covered
    np.testing.assert_array_equal(m1, expected)
    assert edge_mask(cov, width=2).sum() == 49
    assert not edge_mask(cov, width=0).any()
    smooth = gradient()
    assert not edge_mask(smooth, threshold=8).any()
    assert edge_mask(smooth).any()  # threshold 0: every change is an edge


def test_shape_and_dtype_errors():
    with pytest.raises(ValueError, match="shapes differ"):
        compare_images(gradient(4, 4), gradient(4, 5))
    with pytest.raises(ValueError, match="uint8"):
        compare_images(gradient().astype(np.float32), gradient())
    with pytest.raises(ValueError, match=r"\(H, W, 3\)"):
        compare_images(np.zeros((4, 4), np.uint8), np.zeros((4, 4), np.uint8))


def test_pytest_fixture_and_option(tmp_path: Path):
    (tmp_path / "test_inner.py").write_text(
        textwrap.dedent(
            """
            import numpy as np

            def test_ok(image_compare):
                a = np.zeros((4, 4, 3), np.uint8)
                assert image_compare(a, a.copy()).passed

            def test_bad(image_compare):
                a = np.zeros((4, 4, 3), np.uint8)
                b = a.copy(); b[1, 2] = 9
                image_compare(a, a.copy())
                image_compare(a, b, atol=1)
            """
        )
    )
    diffs = tmp_path / "diffs"
    root = Path(__file__).resolve().parents[1]
    # installed glfixed registers the plugin by its pytest11 entry point; a second
    # registration under the module's name would be refused by pytest
    installed = any(ep.value == "glfixed.testing.pytest_plugin" for ep in entry_points(group="pytest11"))
    load = [] if installed else ["-p", "glfixed.testing.pytest_plugin"]
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", *load, "-p", "no:cacheprovider",
         f"--glfixed-diff-dir={diffs}", "--rootdir", str(tmp_path), str(tmp_path / "test_inner.py")],
        capture_output=True, text=True, cwd=tmp_path, timeout=120,
        env={**os.environ, "PYTHONPATH": str(root)},
    )
    assert "1 failed, 1 passed" in result.stdout, result.stdout + result.stderr
    folder = diffs / "test_bad-2"
    assert str(folder) in result.stdout
    assert sorted(p.name for p in folder.iterdir()) == ["actual.png", "diff.png", "expected.png"]
