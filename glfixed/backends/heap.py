"""glibc's heap kept between frames: fixed trim and mmap thresholds for the process.

llvmpipe's draw module shades a draw's vertices on the calling thread into a buffer it
allocates per draw and frees when the frame is flushed.  With glibc's default (dynamic)
thresholds, that free often leaves enough at the top of the heap for glibc to give it
back to the kernel, and the next frame faults the same pages in again: for the 64x64
sphere of ``make bench``, drawn in a process of its own, 200 page faults a frame and
about a quarter of the main thread's time (``python -m glfixed.cli.bench_alone``).
Mesa's own fixed function draws gluSphere in 64 small draws and mostly escapes it.

:func:`keep` sets the thresholds glibc's dynamic policy would reach for allocations of
32 MiB, from the start: allocations below 32 MiB come from the heap, and the heap is
trimmed once 64 MiB lie free at its top.  A process keeps at most that much memory it
freed.  Other C libraries are left alone.

``GLFIXED_KEEP_HEAP``: ``0`` leaves glibc's thresholds alone; unset, they are left alone
too where the process was started with thresholds of its own (``MALLOC_TRIM_THRESHOLD_``,
``MALLOC_MMAP_THRESHOLD_``, ``MALLOC_TOP_PAD_`` or a ``glibc.malloc`` tunable in
``GLIBC_TUNABLES``; dask starts its workers with ``MALLOC_TRIM_THRESHOLD_=65536``, with
which the sphere faults 360-400 pages a frame in); ``1`` sets them even then.
"""

from __future__ import annotations

import ctypes
import os
from collections.abc import Mapping

#: glibc's ``mallopt`` parameters (malloc.h)
M_TRIM_THRESHOLD = -1
M_MMAP_THRESHOLD = -3
#: glibc's own maximum for the dynamic mmap threshold on 64-bit machines (32 MiB);
#: the dynamic trim threshold is twice the mmap threshold
MMAP_THRESHOLD = 32 << 20
TRIM_THRESHOLD = 2 * MMAP_THRESHOLD
#: the environment variable: "0" never, "1" always, unset: unless the process chose
ENVIRONMENT = "GLFIXED_KEEP_HEAP"
#: glibc's own environment variables for these thresholds, read when a process starts
MALLOC_VARIABLES = ("MALLOC_TRIM_THRESHOLD_", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TOP_PAD_")

_kept: bool | None = None  # None: not tried yet in this process


def sets_thresholds(environment: Mapping[str, str]) -> bool:
    """Whether a process started with ``environment`` has glibc heap thresholds of its own."""
    return (any(name in environment for name in MALLOC_VARIABLES)
            or "glibc.malloc." in environment.get("GLIBC_TUNABLES", ""))


def without_settings(environment: Mapping[str, str]) -> dict[str, str]:
    """``environment`` without glibc's heap thresholds and ``GLFIXED_KEEP_HEAP``: what a
    process to be started from glibc's defaults gets."""
    env = {name: value for name, value in environment.items() if name not in (*MALLOC_VARIABLES, ENVIRONMENT)}
    if sets_thresholds(env):  # a glibc.malloc tunable
        del env["GLIBC_TUNABLES"]
    return env


def _startup_environment() -> Mapping[str, str]:
    """The environment this process started with, which glibc read (``os.environ`` may have
    changed since: dask's LocalCluster sets ``MALLOC_TRIM_THRESHOLD_`` in it for its
    workers); ``os.environ`` where /proc is not there."""
    try:
        with open("/proc/self/environ", "rb") as f:
            entries = f.read().split(b"\0")
    except OSError:
        return os.environ
    pairs = (entry.decode(errors="replace").partition("=") for entry in entries if b"=" in entry)
    return {name: value for name, _, value in pairs}


def _mallopt():
    """glibc's ``mallopt``, or None on another C library."""
    try:
        if not (os.confstr("CS_GNU_LIBC_VERSION") or "").startswith("glibc"):
            return None
    except (ValueError, OSError, AttributeError):  # no such name: not glibc
        return None
    try:
        return ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):
        return None


def available() -> bool:
    """Whether this process's C library is glibc (whose thresholds :func:`keep` sets)."""
    return _mallopt() is not None


def kept() -> bool:
    """Whether :func:`keep` set the thresholds in this process."""
    return bool(_kept)


def keep() -> bool:
    """Fix glibc's thresholds for this process (once); True if they are set."""
    global _kept
    if _kept is None:
        _kept = False
        choice = os.environ.get(ENVIRONMENT, "").strip()
        if choice == "1" or (choice != "0" and not sets_thresholds(_startup_environment())):
            mallopt = _mallopt()
            if mallopt is not None:
                mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
                mallopt.restype = ctypes.c_int
                _kept = (bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD))
                         and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD)))
    return _kept
