"""Batch rendering: ``glfixed.batch.render_all(jobs, executor=None, progress=True)``.

The code lives in :mod:`glfixed.scene.batch` (the scene API's family); this is its public name.
"""

from glfixed.scene.batch import BatchError, Job, JobResult, process_pool, render_all, run_job, worker_state

__all__ = ["BatchError", "Job", "JobResult", "process_pool", "render_all", "run_job", "worker_state"]
