"""A mismatch as a Python program that shows it: the same calls on glfixed.gl and on PyOpenGL.

Each side prints one line per call: its number, what it returned and the error
after it, so the two halves of the output line up.  Run it from the repository
root (it imports :mod:`fuzz.helpers` from tests/).
"""

from __future__ import annotations

from fuzz.runner import PROBE, WIDTH, HEIGHT, Mismatch, Step, Verdict

_HEAD = '''"""{title}

{detail}
Run from the repository root: .venv/bin/python {{this file}}
"""
import os, sys
os.environ["PYOPENGL_ERROR_CHECKING"] = "0"  # the program reads glGetError itself
sys.path.insert(0, "tests")
import numpy as np
import glfixed
import glfixed.contexts.compat  # before OpenGL.GL
nan, inf = float("nan"), float("inf")

print("glfixed:")
from glfixed.gl import *
from fuzz.helpers import *  # data(), get(), read_pixels(), checker() ...
ctx = glfixed.create_context({width}, {height}, backend={backend!r})
check = checker(glGetError)
{glfixed_lines}
ours = ctx.read_color()

print("Mesa:")
mesa = glfixed.contexts.compat.create_compat_context({width}, {height})
with mesa.current():
    from OpenGL.GL import *
    from fuzz.helpers import *
    check = checker(glGetError)
{mesa_lines}
    theirs = np.frombuffer(read_image({width}, {height}), np.uint8).reshape({height}, {width}, 4)
{tail}'''

_IMAGE_TAIL = '''over = np.abs(ours.astype(int) - theirs.astype(int)).max(axis=2)
rows, cols = np.nonzero(over > 1)
print(f"{len(rows)} pixels differ by more than 1 LSB (row 0 = bottom)")
for r, c in list(zip(rows, cols))[:8]:
    print(f"  ({c}, {r}): glfixed {ours[r, c].tolist()}  Mesa {theirs[r, c].tolist()}")
'''


def _lines(steps: list[Step], side: str, indent: str) -> str:
    out = []
    for i, step in enumerate(steps):
        call = step.call.source(side)
        ask = "" if step.ask else ", ask=False"
        out.append(f"{indent}check({i}, lambda: {call}{ask})")
    return "\n".join(out)


def _shown(verdict: Verdict) -> list[Step]:
    """The steps the program repeats: up to the failing call, or all but the unrelated queries."""
    m: Mismatch = verdict.mismatch
    steps = verdict.steps
    if m.index is None:  # the image, or glfixed raising as it draws the frame
        return [s for s in steps if s.phase != "query"]
    keep = [s for s in steps[: m.index + 1] if s.phase != "query" or s is steps[m.index]]
    return keep


def render(verdict: Verdict, backend: str = "egl") -> str:
    m = verdict.mismatch
    steps = _shown(verdict)
    title = f"glfixed and Mesa differ ({m.kind}): {m.what}"
    detail = "The last call printed is where they part." if m.index is not None else (
        "The calls end with the fuzzer's probe (identity matrices, a few triangles); the images differ."
        if m.kind == "image" else "glfixed raises when it draws them (ctx.read_color()).")
    return _HEAD.format(
        title=title.replace('"""', "'''"), detail=detail, width=WIDTH, height=HEIGHT, backend=backend,
        glfixed_lines=_lines(steps, "glfixed", ""), mesa_lines=_lines(steps, "mesa", "    "),
        tail=_IMAGE_TAIL if m.kind == "image" else "",
    )


__all__ = ["PROBE", "render"]
