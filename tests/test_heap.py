"""A GPU context fixes glibc's heap thresholds (glfixed.backends.heap), so that llvmpipe's
per-draw vertex buffers are not given back to the kernel and faulted in again every frame."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from glfixed.backends import heap


def _recording(monkeypatch) -> list[tuple[int, int]]:
    calls: list[tuple[int, int]] = []

    def mallopt(param: int, value: int) -> int:
        calls.append((param, value))
        return 1

    mallopt.argtypes = None
    mallopt.restype = None
    monkeypatch.setattr(heap, "_kept", None)
    monkeypatch.setattr(heap, "_mallopt", lambda: mallopt)
    return calls


def _clean(monkeypatch) -> None:
    for name in (heap.ENVIRONMENT, *heap.MALLOC_VARIABLES, "GLIBC_TUNABLES"):
        monkeypatch.delenv(name, raising=False)


def test_keep_sets_the_thresholds_once(monkeypatch):
    _clean(monkeypatch)
    calls = _recording(monkeypatch)
    assert heap.keep() and heap.keep()
    assert calls == [(heap.M_MMAP_THRESHOLD, 32 << 20), (heap.M_TRIM_THRESHOLD, 64 << 20)]


def test_the_environment_variable_leaves_glibc_alone(monkeypatch):
    monkeypatch.setenv(heap.ENVIRONMENT, "0")
    calls = _recording(monkeypatch)
    assert not heap.keep()
    assert calls == []


@pytest.mark.parametrize("name, value", [("MALLOC_TRIM_THRESHOLD_", "131072"),
                                         ("GLIBC_TUNABLES", "glibc.malloc.top_pad=0")])
def test_thresholds_the_process_chose_are_left_alone(monkeypatch, name, value):
    _clean(monkeypatch)
    monkeypatch.setenv(name, value)
    calls = _recording(monkeypatch)
    assert not heap.keep()
    assert calls == []


def test_another_c_library_is_left_alone(monkeypatch):
    _clean(monkeypatch)
    monkeypatch.setattr(heap, "_kept", None)
    monkeypatch.setattr(heap, "_mallopt", lambda: None)
    assert not heap.keep()


_FAULTS = """
import json, resource, statistics
from glfixed.cli.bench import GlfixedScene
from glfixed.bench_scenes import Case
scene = GlfixedScene(Case("sphere", "sphere", 1), 512, 512)
for _ in range(20):
    scene.frame()
faults = []
for _ in range(60):
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    scene.frame()
    faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
print(json.dumps([statistics.median(faults), max(faults)]))
scene.close()
"""


@pytest.mark.needs("egl")
@pytest.mark.skipif(not heap.available(), reason="glibc only: another C library keeps its own heap policy")
def test_a_frame_of_the_sphere_faults_no_pages_in():
    # with glibc's defaults this process faulted about 200 pages (800 KB) in again every
    # frame: the buffer llvmpipe shades the sphere's vertices into
    env = {k: v for k, v in os.environ.items()
           if k not in (heap.ENVIRONMENT, *heap.MALLOC_VARIABLES, "GLIBC_TUNABLES")}
    done = subprocess.run([sys.executable, "-c", _FAULTS], env=env, capture_output=True, text=True, check=True)
    # the median frame: the machine itself may fault a process's pages in now and then
    median, most = json.loads(done.stdout.strip().splitlines()[-1])
    assert median < 20, f"{median:.0f} page faults in the median frame (the most in one: {most})"
