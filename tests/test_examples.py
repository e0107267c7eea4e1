"""The examples run headless as `make demo` runs them, and draw what the book shows.

Each example runs in a subprocess, unchanged, with GLFIXED_GLUT=headless; its
frame must be a real picture, and the GPU frame must agree with the CPU
reference's frame of the same program (GLFIXED_BACKEND=cpu).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image


EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
NAMES = [
    "ex7_1_lit_sphere", "ex7_1_lit_sphere_front", "ex7_4_checker_quads", "ex7_5_earth_sphere",
    "ex7_6_textured_cube", "bump_map", "environment_map", "cube_environment_map", "accum_antialias",
    "depth_of_field",
]


def run_example(name: str, out: Path, backend: str, keys: str = "") -> np.ndarray:
    env = {**os.environ, "GLFIXED_GLUT": "headless", "GLFIXED_GLUT_OUT": str(out), "GLFIXED_BACKEND": backend}
    if keys:
        env["GLFIXED_GLUT_KEYS"] = keys
    result = subprocess.run([sys.executable, str(EXAMPLES / f"{name}.py")], env=env, cwd=EXAMPLES,
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    frames = sorted(out.glob(f"{name}_*.png"))
    assert frames, f"{name} wrote no PNG into {out}"
    return np.asarray(Image.open(frames[-1]).convert("RGBA"))


@pytest.mark.parametrize("name", NAMES)
def test_example_renders_headless_and_matches_the_reference(name, tmp_path, image_compare):
    gpu = run_example(name, tmp_path / "gpu", "egl")
    background = gpu[0, 0]
    drawn = np.any(gpu != background, axis=-1)
    assert drawn.mean() > 0.05, f"{name}: almost nothing drawn"
    cpu = run_example(name, tmp_path / "cpu", "cpu")
    # different rasterizers: edges masked; the checkerboard of 7-4 is minified, where
    # the two renderers may pick neighbouring texels (see test_texture_images)
    image_compare(cpu, gpu, atol=2, max_fraction=0.005, mask_edges=True)


def test_ex7_1_front_view_shows_the_lit_hemisphere(tmp_path):
    """The book's view looks at the sphere's dark side (both lights behind it);
    the variant's camera faces the lights: far more of the sphere is lit."""
    book = run_example("ex7_1_lit_sphere", tmp_path / "book", "egl").astype(int)
    front = run_example("ex7_1_lit_sphere_front", tmp_path / "front", "egl").astype(int)

    def bright_share(image):
        return (image[..., :3].max(axis=-1) > 128).mean()

    assert bright_share(front) > 5 * bright_share(book)


def test_accumulation_examples_blend_their_passes():
    """accum_antialias's edges take colours in between those of the objects (many more
    colours than one pass of the same program draws); depth_of_field's passes blur the
    teapots out of focus (less gradient energy than one pass)."""
    import importlib

    import glfixed

    sys.path.insert(0, str(EXAMPLES))
    try:
        for name, size in (("accum_antialias", (320, 320)), ("depth_of_field", (400, 240))):
            module = importlib.import_module(name)
            all_passes = module.J8
            images = []
            for passes in (all_passes[:1], all_passes):
                with glfixed.create_context(*size, accum=True) as ctx:
                    module.J8 = passes
                    module.init()
                    module.display()
                    images.append(ctx.image()[..., :3].astype(int))
            module.J8 = all_passes
            if name == "accum_antialias":
                one, many = (len(np.unique(i.reshape(-1, 3), axis=0)) for i in images)
                assert many > 2 * one, f"{name}: {many} colours, one pass has {one}"
            else:
                one, many = (np.abs(np.diff(i, axis=1)).sum() for i in images)
                assert many < 0.85 * one, f"{name}: gradient energy {many}, one pass {one}"
    finally:
        sys.path.remove(str(EXAMPLES))
