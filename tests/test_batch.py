"""glfixed.batch.render_all: in this process, on a ProcessPoolExecutor and on a local Dask
cluster of two workers; the files equal what Renderer.render returns here, a failed job is
reported by index while the others finish, a worker reuses its context, writes are atomic."""

from __future__ import annotations

import logging
import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from glfixed import Camera, Light, Mesh, Renderer, Scene
from glfixed.batch import BatchError, Job, process_pool, render_all, worker_state
from glfixed.scene.output_files import atomic_write, depth_png_values, write_outputs

SIZE = (40, 32)
pytestmark = pytest.mark.needs("egl")


def turntable_scene() -> Scene:
    moon = np.eye(4)
    moon[:3, 3] = (1.2, 0.0, 0.5)
    return Scene(meshes=[Mesh.sphere(1.0, 16, 12), Mesh.sphere(0.4, 12, 8, transform=moon)],
                 lights=[Light.directional((1, 1, 1))], camera=Camera(near=1.0, far=10.0))


def orbit(angle: float) -> Camera:
    return Camera(eye=(5 * np.sin(angle), 1.0, 5 * np.cos(angle)), near=1.0, far=10.0)


def jobs_for(folder: Path, count: int, outputs=("color", "depth", "mask")) -> list[Job]:
    scene = turntable_scene()
    return [Job(scene, orbit(i * 0.5), outputs, folder / f"frame_{i:03d}.png", size=SIZE, backend="egl")
            for i in range(count)]


def expected(job: Job) -> tuple[np.ndarray, ...]:
    with Renderer(*job.size, backend=job.backend) as renderer:
        scene = Scene(**{**job.scene.__dict__, "camera": job.camera})
        return renderer.render(scene, outputs=job.outputs)


def check_files(job: Job) -> None:
    color, depth, mask = expected(job)
    paths = job.paths()
    np.testing.assert_array_equal(np.asarray(Image.open(paths["color"])), color)
    np.testing.assert_array_equal(np.load(paths["depth"]), depth)
    np.testing.assert_array_equal(np.load(paths["mask"]), mask)
    assert not [p for p in Path(job.path).parent.iterdir() if p.name.startswith(".")]  # no temporary left


def bad_job(folder: Path) -> Job:
    """Nine lights: GL has eight, so rendering it raises."""
    return Job(Scene(meshes=[Mesh.sphere()], lights=[Light()] * 9), None, "color", folder / "bad.png", size=SIZE,
               backend="egl")


def test_in_this_process(tmp_path):
    jobs = jobs_for(tmp_path, 3)
    results = render_all(jobs, progress=False)
    assert [r.index for r in results] == [0, 1, 2] and all(r.ok for r in results)
    assert results[0].paths == jobs[0].paths()
    for job in jobs:
        check_files(job)


def test_a_failed_job_is_reported_and_the_others_finish(tmp_path):
    jobs = jobs_for(tmp_path, 2)
    with pytest.raises(BatchError, match=r"1 of 3 jobs failed: job 1: ValueError: at most 8 lights") as caught:
        render_all([jobs[0], bad_job(tmp_path), (jobs[1].scene, jobs[1].camera, jobs[1].outputs, jobs[1].path)],
                   progress=False)
    assert [r.index for r in caught.value.failures] == [1]
    assert caught.value.results[2].ok and Path(jobs[1].path).exists() and not (tmp_path / "bad.png").exists()


def test_process_pool_workers_keep_their_context(tmp_path):
    """One worker: after its first job, four more compile no program; every frame is
    the one Renderer.render gives here; a failure in the pool is reported by index."""
    jobs = jobs_for(tmp_path, 5)
    with process_pool(1) as pool:
        render_all(jobs[:1], executor=pool, progress=False)
        first = pool.submit(worker_state).result()
        with pytest.raises(BatchError) as caught:
            render_all([*jobs[1:3], bad_job(tmp_path), *jobs[3:]], executor=pool, progress=False, in_flight=2)
        after = pool.submit(worker_state).result()
    assert [r.index for r in caught.value.failures] == [2]
    assert first["renderers"] == after["renderers"] == 1 and first["pid"] == after["pid"]
    assert after["jobs"] == 5 and after["programs_built"] == first["programs_built"] > 0
    for job in jobs:
        check_files(job)


def test_any_process_pool_executor(tmp_path):
    jobs = jobs_for(tmp_path, 4, outputs=("color",))
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        results = render_all(jobs, executor=pool, progress=False)
    assert all(r.ok for r in results)
    for job in jobs:
        np.testing.assert_array_equal(np.asarray(Image.open(job.path)), expected(job)[0])


@pytest.fixture
def environment_restored():
    """dask's LocalCluster sets variables for its workers in os.environ (OMP_NUM_THREADS,
    MALLOC_TRIM_THRESHOLD_, ...) and leaves them: every later subprocess of the session
    would inherit them."""
    saved = dict(os.environ)
    yield
    os.environ.clear()
    os.environ.update(saved)


def test_dask_cluster_of_two_workers(tmp_path, environment_restored):
    from dask.distributed import Client, LocalCluster

    jobs = jobs_for(tmp_path, 4)
    logging.getLogger("distributed").setLevel(logging.ERROR)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        with pytest.raises(BatchError) as caught:
            render_all([*jobs[:2], bad_job(tmp_path), *jobs[2:]], executor=client.get_executor(), progress=False)
        workers = client.run(worker_state)
    assert [r.index for r in caught.value.failures] == [2]
    for job in jobs:
        check_files(job)
    assert len(workers) == 2


def test_atomic_write_leaves_nothing_half_written(tmp_path):
    target = tmp_path / "frame.png"
    target.write_bytes(b"the previous frame")

    def fails_halfway(path: Path) -> None:
        path.write_bytes(b"half a fr")
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        atomic_write(target, fails_halfway)
    assert target.read_bytes() == b"the previous frame"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frame.png"]


def test_sixteen_bit_depth_and_mask_pngs(tmp_path):
    depth = np.array([[5.0, np.inf], [0.0012345, 70.0]], np.float32)
    mask = np.array([[0, -1], [3, 65533]], np.int32)
    paths = write_outputs({"depth": depth, "mask": mask},
                          {"depth": tmp_path / "f_depth.png", "mask": tmp_path / "f_mask.png"}, depth_unit=0.001)
    stored = Image.open(paths["depth"])
    assert paths["depth"].read_bytes()[24] == 16 and paths["mask"].read_bytes()[24] == 16  # IHDR bit depth
    assert stored.text["depth_unit"] == "0.001"
    np.testing.assert_array_equal(np.asarray(stored), [[5000, 0], [1, 65535]])  # inf -> 0, 70 clipped
    np.testing.assert_array_equal(np.asarray(Image.open(paths["mask"])), [[1, 0], [4, 65534]])
    np.testing.assert_array_equal(depth_png_values(np.float32([[2.5]]), 0.01), [[250]])
    with pytest.raises(ValueError, match="65534"):
        write_outputs({"mask": np.int32([[70000]])}, {"mask": tmp_path / "big_mask.png"})


def test_jobs_are_checked():
    with pytest.raises(ValueError, match="outputs"):
        Job(Scene(), None, ("normals",), "x.png")
