"""The benchmark compares like with like: both sides draw the same picture."""

from __future__ import annotations

import pytest

from glfixed.cli.bench import COLOUR_CASE, ROWS, GlfixedScene, alternate, compare, memory_check
from glfixed.bench_scenes import Case
from glfixed.testing import assert_images_close

CASES = [row.case for row in ROWS if row.agree] + [COLOUR_CASE]


@pytest.mark.needs("legacy", "egl")
@pytest.mark.parametrize("case", CASES, ids=[f"{c.geometry}-{c.lights}{'-colour' if c.change_color else ''}" for c in CASES])
def test_glfixed_and_mesa_draw_the_same_picture(case: Case):
    from glfixed.backends.legacy_bench import MesaScene

    ours, mesa = GlfixedScene(case, 96, 96), MesaScene(case, 96, 96)
    try:
        for _ in range(3):  # the colour-changing run moves on each frame, on both sides
            ours.frame()
            mesa.frame(full=True)
        expected, actual = mesa.read_color(), ours.read_color()
        assert (expected[..., 0] > 30).mean() > 0.02  # something lit is there
        assert_images_close(expected, actual, name=f"bench_{case.geometry}_{case.lights}", atol=1, max_fraction=0.001)
        fps, mesa_fps, ratio = compare(lambda: ours.frame(), lambda: mesa.frame(), seconds=0.1, rounds=2)
        assert fps > 0 and mesa_fps > 0 and ratio > 0
    finally:
        ours.close()
        mesa.close()


@pytest.mark.needs("egl")
def test_the_floor_draws_the_sphere_the_full_readback_returns_the_frame():
    from glfixed.backends.floor_bench import FloorSphere

    floor, depth_only = FloorSphere(64, 64), FloorSphere(64, 64, stencil=False)
    try:
        pixel, frame = floor.frame(), floor.frame(full=True)
        assert len(pixel) == 4 and len(frame) == 64 * 64 * 4
        assert pixel[3] == 255 and pixel[:3] != b"\0\0\0"  # the sphere covers the centre
        # glfixed's buffers (packed depth-stencil) or a depth-only one: the same picture
        assert depth_only.frame(full=True) == frame
        rates = alternate({"floor": floor.frame}, seconds=0.05, rounds=2, warmup=1)
        assert len(rates["floor"]) == 2 and min(rates["floor"]) > 0
    finally:
        floor.close()
        depth_only.close()


@pytest.mark.needs("egl")
def test_live_gl_objects_are_counted_by_gl():
    from glfixed.backends.gl_objects import live_objects

    side = GlfixedScene(Case("count", "objects", 1), 32, 32)
    try:
        ctx = side.ctx.backend.ctx
        before = live_objects(ctx)
        extra = ctx.buffer(reserve=16)
        assert live_objects(ctx)["buffers"] == before["buffers"] + 1
        extra.release()
        assert live_objects(ctx) == before
    finally:
        side.close()


@pytest.mark.needs("egl")
def test_memory_check_reports_growth_and_counts():
    growth, before, after = memory_check(frames=3, warmup=2, size=32)
    assert before["programs"] >= 1 and before["buffers"] >= 1
    assert set(after) == set(before)
    assert abs(growth) < 100  # MB: a sanity bound on the figure, not the benchmark's target
