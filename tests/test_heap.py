"""A GPU context fixes glibc's heap thresholds (glfixed.backends.heap), so that llvmpipe's
per-draw vertex buffers are not given back to the kernel and faulted in again every frame."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from glfixed.backends import heap
from glfixed.bench_scenes import Case
from glfixed.cli.bench import ROWS
from glfixed.cli.bench_alone import run_alone


def _recording(monkeypatch) -> list[tuple[int, int]]:
    calls: list[tuple[int, int]] = []

    def mallopt(param: int, value: int) -> int:
        calls.append((param, value))
        return 1

    monkeypatch.setattr(heap, "_kept", None)
    monkeypatch.setattr(heap, "_mallopt", lambda: mallopt)
    monkeypatch.setattr(heap, "_startup_environment", lambda: {})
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
def test_thresholds_the_process_started_with_are_left_alone(monkeypatch, name, value):
    _clean(monkeypatch)
    calls = _recording(monkeypatch)
    monkeypatch.setattr(heap, "_startup_environment", lambda: {name: value})
    assert not heap.keep()
    assert calls == []


def test_one_sets_them_even_over_the_process_own(monkeypatch):
    _clean(monkeypatch)
    monkeypatch.setenv(heap.ENVIRONMENT, "1")
    calls = _recording(monkeypatch)
    monkeypatch.setattr(heap, "_startup_environment", lambda: {"MALLOC_TRIM_THRESHOLD_": "65536"})
    assert heap.keep()
    assert len(calls) == 2


def test_a_variable_set_after_the_start_is_not_the_process_own(monkeypatch):
    # glibc read its thresholds when the process started: dask's LocalCluster sets
    # MALLOC_TRIM_THRESHOLD_ in os.environ later, for its workers
    _clean(monkeypatch)
    calls = _recording(monkeypatch)
    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "65536")
    assert heap.keep()
    assert len(calls) == 2


_STARTUP = """
import os
from glfixed.backends import heap
os.environ.pop("MALLOC_TRIM_THRESHOLD_", None)
os.environ["MALLOC_TOP_PAD_"] = "0"
print(sorted(k for k in heap._startup_environment() if k.startswith("MALLOC_")))
"""


def test_the_startup_environment_is_the_one_the_process_started_with():
    env = {**heap.without_settings(os.environ), "MALLOC_TRIM_THRESHOLD_": "131072"}
    done = subprocess.run([sys.executable, "-c", _STARTUP], env=env,
                          capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["['MALLOC_TRIM_THRESHOLD_']"]


def test_an_environment_without_settings():
    env = {"PATH": "/bin", "MALLOC_TOP_PAD_": "0", heap.ENVIRONMENT: "1",
           "GLIBC_TUNABLES": "glibc.malloc.tcache_count=0"}
    assert heap.without_settings(env) == {"PATH": "/bin"}
    assert heap.without_settings({"GLIBC_TUNABLES": "glibc.rtld.nns=2"}) == {"GLIBC_TUNABLES": "glibc.rtld.nns=2"}


def test_another_c_library_is_left_alone(monkeypatch):
    _clean(monkeypatch)
    monkeypatch.setattr(heap, "_kept", None)
    monkeypatch.setattr(heap, "_mallopt", lambda: None)
    assert not heap.keep()


@pytest.mark.needs("egl")
@pytest.mark.skipif(not heap.available(), reason="glibc only: another C library keeps its own heap policy")
def test_a_frame_of_the_sphere_faults_no_pages_in():
    # with glibc's defaults this process faulted about 200 pages (800 KB) in again every
    # frame: the buffer llvmpipe shades the sphere's vertices into (and 360-400 started
    # with MALLOC_TRIM_THRESHOLD_=65536, as a test before it may leave in os.environ;
    # run_alone starts the process without such settings)
    row = next(i for i, r in enumerate(ROWS) if r.case == Case(r.case.name, "sphere", 1))
    result = run_alone("glfixed", row, seconds=0.3)
    assert result["heap_kept"]
    assert result["faults"] < 20, f"{result['faults']:.0f} page faults a frame"
