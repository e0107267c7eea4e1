"""Image tests, for glfixed's suite and for your own CI: :mod:`glfixed.testing.images`
compares images by the suite's rules (the rules and their reasons are there) and writes
diff images; :mod:`glfixed.testing.pytest_plugin` is the pytest plugin (the
``image_compare`` fixture, ``--glfixed-diff-dir``) an installed glfixed registers through
its ``pytest11`` entry point."""

from glfixed.testing.images import (
    DIFF_AMPLIFY,
    EDGE_THRESHOLD,
    ImageDiff,
    assert_images_close,
    compare_images,
    diff_image,
    edge_mask,
    write_diff_images,
)

__all__ = [
    "DIFF_AMPLIFY", "EDGE_THRESHOLD", "ImageDiff", "assert_images_close", "compare_images", "diff_image",
    "edge_mask", "write_diff_images",
]
