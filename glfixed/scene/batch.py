"""Many renders: :func:`render_all` runs jobs here or on any ``concurrent.futures.Executor``.

A :class:`Job` is a scene, an optional camera that replaces the scene's, the outputs
to render and the colour image's path (depth and mask go beside it, see
:mod:`glfixed.scene.output_files`); a plain tuple ``(scene, camera, outputs, path)``
is a job too.  Where the jobs run is the executor's business, glfixed has no
scheduler of its own:

* ``executor=None``: one after the other in this process;
* :func:`process_pool` ``(n)`` (a ``ProcessPoolExecutor`` that starts its workers
  with ``spawn``, since a forked copy of a process that holds a GL context is not
  safe) on one machine;
* ``dask.distributed.Client(...).get_executor()`` on a cluster (``pip install
  'glfixed[dask]'``; give the workers one thread each, ``threads_per_worker=1``,
  or each thread makes its own context).

Every worker thread keeps one :class:`~glfixed.scene.renderer.Renderer` per (size,
backend) for all the jobs it runs, so compiled programs and uploaded meshes (keyed
by :attr:`Mesh.key`, which survives pickling) are reused from job to job.  A job
that fails is reported by index with its error after the others have finished;
its files are either complete or absent (written under a temporary name, then renamed).
"""

from __future__ import annotations

import dataclasses
import sys
import threading
from collections.abc import Iterable, Sequence
from concurrent.futures import FIRST_COMPLETED, Executor, Future, wait
from dataclasses import dataclass, field
from pathlib import Path

from glfixed.scene.objects import Camera, Scene
from glfixed.scene.output_files import output_paths, write_outputs
from glfixed.scene.renderer import OUTPUTS, Renderer


@dataclass
class Job:
    """One render: ``scene`` (seen through ``camera`` when given) to ``path``."""

    scene: Scene
    camera: Camera | None
    outputs: Sequence[str]
    path: str | Path
    size: tuple[int, int] = (512, 512)
    backend: str = "auto"
    #: depth and mask as .npy arrays or 16-bit PNGs (see glfixed.scene.output_files)
    array_format: str = "npy"
    depth_unit: float = 0.001

    def __post_init__(self) -> None:
        self.outputs = (self.outputs,) if isinstance(self.outputs, str) else tuple(self.outputs)
        unknown = [o for o in self.outputs if o not in OUTPUTS]
        if unknown or not self.outputs:
            raise ValueError(f"a job's outputs are some of {OUTPUTS}, not {self.outputs!r}")
        self.size = (int(self.size[0]), int(self.size[1]))

    def paths(self) -> dict[str, Path]:
        return output_paths(self.path, self.outputs, self.array_format)


@dataclass
class JobResult:
    """What became of job ``index``: the files it wrote, or its error."""

    index: int
    paths: dict[str, Path] = field(default_factory=dict)
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


class BatchError(RuntimeError):
    """Some jobs failed; ``results`` holds every job's :class:`JobResult`, ``failures`` the failed ones."""

    def __init__(self, results: list[JobResult]) -> None:
        self.results = results
        self.failures = [r for r in results if not r.ok]
        shown = "; ".join(f"job {r.index}: {r.error}" for r in self.failures[:5])
        more = f"; and {len(self.failures) - 5} more" if len(self.failures) > 5 else ""
        super().__init__(f"{len(self.failures)} of {len(results)} jobs failed: {shown}{more}")


# -- in each worker -------------------------------------------------------------------------

_worker = threading.local()
_MAX_RENDERERS = 4


def _renderer(size: tuple[int, int], backend: str) -> Renderer:
    """This thread's renderer for ``size`` and ``backend``, made on first use."""
    renderers: dict = getattr(_worker, "renderers", None)
    if renderers is None:
        renderers = _worker.renderers = {}
        _worker.jobs = 0
    key = (size, backend)
    renderer = renderers.pop(key, None)
    if renderer is None:
        renderer = Renderer(size[0], size[1], backend=backend)
        while len(renderers) >= _MAX_RENDERERS:
            renderers.pop(next(iter(renderers))).release()
    renderers[key] = renderer  # most recently used last
    return renderer


def run_job(job: Job) -> dict[str, Path]:
    """Render one job in this thread's renderer and write its files (what workers run)."""
    renderer = _renderer(job.size, job.backend)
    scene = job.scene if job.camera is None else dataclasses.replace(job.scene, camera=job.camera)
    arrays = renderer.render(scene, outputs=job.outputs)
    _worker.jobs += 1
    return write_outputs(dict(zip(job.outputs, arrays)), job.paths(), job.depth_unit)


def worker_state() -> dict[str, object]:
    """This worker thread's renderers and what they did (for tests and profiling)."""
    import os

    renderers = getattr(_worker, "renderers", {})
    stats: dict[str, int] = {}
    for renderer in renderers.values():
        for name, value in getattr(renderer.context.backend, "stats", {}).items():
            stats[name] = stats.get(name, 0) + value
    return {"pid": os.getpid(), "renderers": len(renderers), "jobs": getattr(_worker, "jobs", 0), **stats}


# -- the caller's side ----------------------------------------------------------------------


def process_pool(workers: int):
    """A ``ProcessPoolExecutor`` of ``workers`` processes started with ``spawn``."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))


def _as_job(job) -> Job:
    return job if isinstance(job, Job) else Job(*job)


def _error(error: BaseException) -> str:
    return f"{type(error).__name__}: {error}"


def render_all(jobs: Iterable[Job | tuple], executor: Executor | None = None, progress: bool = True,
               in_flight: int = 64) -> list[JobResult]:
    """Render every job (see the module); returns one :class:`JobResult` per job, in order.

    ``progress``: a tqdm bar on stderr (shown only when stderr is a terminal).
    ``in_flight``: how many jobs are handed to the executor ahead of the results, so
    a generator of 100,000 jobs is never all in memory.  Raises :class:`BatchError`
    after the last job when any failed.
    """
    from tqdm import tqdm

    total = len(jobs) if hasattr(jobs, "__len__") else None
    results: dict[int, JobResult] = {}
    with tqdm(total=total, disable=None if progress else True, unit="frame", file=sys.stderr,
              desc="glfixed render") as bar:
        if executor is None:
            for index, job in enumerate(jobs):
                try:
                    results[index] = JobResult(index, run_job(_as_job(job)))
                except Exception as error:  # noqa: BLE001 -- a failed job is reported, the others go on
                    results[index] = JobResult(index, error=_error(error))
                bar.update()
        else:
            pending: dict[Future, int] = {}
            source = enumerate(jobs)
            exhausted = False
            while pending or not exhausted:
                while not exhausted and len(pending) < max(1, in_flight):
                    item = next(source, None)
                    if item is None:
                        exhausted = True
                        break
                    index, job = item
                    try:
                        pending[executor.submit(run_job, _as_job(job))] = index
                    except Exception as error:  # noqa: BLE001 -- e.g. a job that does not pickle
                        results[index] = JobResult(index, error=_error(error))
                        bar.update()
                if not pending:
                    continue
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    index = pending.pop(future)
                    try:
                        results[index] = JobResult(index, future.result())
                    except Exception as error:  # noqa: BLE001
                        results[index] = JobResult(index, error=_error(error))
                    bar.update()
    ordered = [results[i] for i in sorted(results)]
    if any(not r.ok for r in ordered):
        raise BatchError(ordered)
    return ordered
