"""Runs of consecutive draws the GPU backend issues as one batch (its ``_draw_run``).

A legacy program draws many small objects as ``glPushMatrix``; ``glTranslate``;
``glMaterial``; ``gluSphere``; ``glPopMatrix``: one draw per object, each with its
own modelview and material but otherwise the same state.  Drawn one by one, each
draw would look its program up, set the raster state, bind its textures and work
out its matrices in numpy on its own.  A run does all of that once: the program,
raster state and textures of the run, the matrices of every draw in one numpy
pass (the same IEEE operations, so the same floats), and per draw only its
uniform block (found by its base state and materials) and its matrices.

Draws join a run only when nothing else differs: states with the same
:attr:`~glfixed.frame.RenderState.base` (or the same snapshot), so they differ in
their materials at most and every field a later change adds to RenderState is
covered; the same primitive kind; the same projection and texture matrices (every unit's).

(Merging such a run into one instanced draw call, with per-draw matrices and
materials in a uniform buffer indexed by ``gl_InstanceID``, measured no faster on
llvmpipe with one light and slower with eight: its vertex stage loads every
per-draw value for every vertex, where a plain uniform is loaded once a draw.)
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

import numpy as np

from glfixed.frame import Draw


def _same_matrix(a: np.ndarray, b: np.ndarray) -> bool:
    return a is b or np.array_equal(a, b)


def same_run(first: Draw, draw: Draw) -> bool:
    """Whether ``draw`` may join the run ``first`` opened: everything but the
    modelview, the materials and the vertex data the same."""
    return (
        (draw.state.base or draw.state) is (first.state.base or first.state)
        and draw.vertices_per_primitive == first.vertices_per_primitive
        and _same_matrix(draw.projection, first.projection)
        and _same_matrix(draw.texture_matrix, first.texture_matrix)
        and len(draw.texture_matrices) == len(first.texture_matrices)
        and all(_same_matrix(a, b) for a, b in zip(draw.texture_matrices, first.texture_matrices))
    )


def batches(commands: Iterable[object]) -> Iterator[object]:
    """The commands in order, with each run of two or more draws that may share a
    batch as one list (commands of other kinds pass through, closing any run)."""
    run: list[Draw] = []
    for command in commands:
        if run and isinstance(command, Draw) and same_run(run[0], command):
            run.append(command)
            continue
        if run:
            yield run if len(run) > 1 else run[0]
            run = []
        if isinstance(command, Draw):
            run = [command]
        else:
            yield command
    if run:
        yield run if len(run) > 1 else run[0]
