"""glEnd hands the frame's commands to a GPU backend once enough glBegin/glEnd vertices
are recorded (glfixed.context.SUBMIT_VERTICES), and has it start on them (a glFlush),
so that llvmpipe's threads rasterize them while Python computes the next vertices.

Handing over early must not change a pixel: each scene is drawn on two GPU contexts,
one submitting early and one holding its commands to the end of the frame
(``Context.hold_commands``), and the images compared exactly.  The scenes change state
between primitives (materials, matrices, blending over what was drawn before, lines and
points, polygons as lines), replay a display list compiled with GL_COMPILE_AND_EXECUTE
and flush in the middle.  The counts of hand-overs are the vertices' own arithmetic.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

import glfixed
from glfixed.bench_scenes import create_sphere
from glfixed.context import SUBMIT_VERTICES
from glfixed.gl import *  # noqa: F403
from glfixed.testing import assert_images_close

from lit_frame import begin_lit_frame

SIZE = 64
STRIP = 82  # vertices of a quad strip of 40 quads


def _setup(lights: int = 1) -> None:
    begin_lit_frame(SIZE, lights, (0.1, 0.1, 0.2, 1.0))


def _band(y: float, count: int = STRIP // 2, width: float = 1.6, height: float = 0.12) -> None:
    glBegin(GL_QUAD_STRIP)
    for k in range(count):
        x = -width / 2 + width * k / (count - 1)
        glNormal3f(0.3 * math.sin(3 * x), 0.0, 1.0)
        glVertex3f(x, y, 0.2 * math.cos(2 * x))
        glVertex3f(x, y + height, 0.2 * math.cos(2 * x))
    glEnd()


def lit_sphere() -> None:
    _setup(2)
    create_sphere(glfixed.gl, 1.0, 40)  # 40 strips of 82 vertices


def state_between_primitives() -> None:
    _setup(1)
    for i in range(24):
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2 + 0.03 * i, 0.9 - 0.03 * i, 0.5, 1.0))
        glPushMatrix()
        glTranslatef(0.0, 0.0, 0.02 * (i % 3))
        _band(-0.9 + 0.075 * i)
        glPopMatrix()


def blended_over_earlier_draws() -> None:
    _setup(1)
    create_sphere(glfixed.gl, 0.8, 20)
    glDisable(GL_LIGHTING)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glDepthFunc(GL_LEQUAL)
    for i in range(12):  # each band blends over the sphere and the bands before it
        glColor4f(1.0, 0.3 + 0.05 * i, 0.2, 0.35)
        _band(-0.9 + 0.12 * i, height=0.3)


def lines_points_and_outlines() -> None:
    _setup(1)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    for i in range(8):
        _band(-0.9 + 0.22 * i)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glDisable(GL_LIGHTING)
    glBegin(GL_LINE_STRIP)
    for k in range(400):
        glColor3f(k / 400.0, 1.0 - k / 400.0, 0.5)
        glVertex3f(math.cos(k * 0.05) * k / 400.0, math.sin(k * 0.05) * k / 400.0, 0.3)
    glEnd()
    glPointSize(2.0)
    glBegin(GL_POINTS)
    for k in range(300):
        glVertex3f(-0.9 + 1.8 * (k * 37 % 300) / 300.0, -0.9 + 1.8 * (k * 91 % 300) / 300.0, 0.4)
    glEnd()


def list_and_a_flush() -> None:
    _setup(3)
    bands = glGenLists(1)
    glNewList(bands, GL_COMPILE_AND_EXECUTE)  # drawn now, as the bands are recorded
    for i in range(10):
        _band(-0.9 + 0.15 * i)
    glEndList()
    glFlush()
    glRotatef(30.0, 0.0, 0.0, 1.0)
    glCallList(bands)  # the first call replays the calls as recorded, glEnd by glEnd
    glDeleteLists(bands, 1)


SCENES: dict[str, Callable[[], None]] = {
    "lit-sphere": lit_sphere,
    "state-between-primitives": state_between_primitives,
    "blended-over-earlier-draws": blended_over_earlier_draws,
    "lines-points-and-outlines": lines_points_and_outlines,
    "list-and-a-flush": list_and_a_flush,
}


def _count_calls(ctx) -> dict[str, int]:
    """From now on, the number of calls of the context's backend's ``execute`` and ``flush``."""
    counts = {"execute": 0, "flush": 0}
    backend = ctx.backend
    execute, flush = backend.execute, backend.flush

    def counted_execute(frame):
        counts["execute"] += 1
        execute(frame)

    def counted_flush():
        counts["flush"] += 1
        flush()

    backend.execute, backend.flush = counted_execute, counted_flush
    return counts


def _image(scene: Callable[[], None], hold: bool) -> tuple[np.ndarray, int]:
    """The scene's image (two frames, the second read) and how often commands went to
    the backend in the second frame."""
    ctx = glfixed.create_context(SIZE, SIZE, backend="egl")
    try:
        if hold:
            ctx.hold_commands()
        scene()
        ctx.image()
        counts = _count_calls(ctx)
        scene()
        image = ctx.image()
        return image, counts["execute"]
    finally:
        ctx.release()


@pytest.mark.needs("egl")
@pytest.mark.parametrize("name", list(SCENES))
def test_submitting_early_draws_the_picture_of_one_submission(name):
    early, early_executes = _image(SCENES[name], hold=False)
    held, held_executes = _image(SCENES[name], hold=True)
    assert (np.abs(held[..., :3].astype(int) - (25, 25, 51)) > 12).any(axis=2).mean() > 0.05  # something drawn
    assert_images_close(held, early, name=f"early-submission-{name}", atol=0)
    assert early_executes > held_executes >= 1  # the frame really went over in parts


@pytest.fixture
def counted(request):
    """A context on the backend the test's ``needs`` mark names, and the counts of its
    backend's ``execute`` and ``flush`` calls."""
    backend = request.node.get_closest_marker("needs").args[0]
    ctx = glfixed.create_context(SIZE, SIZE, backend=backend)
    yield ctx, _count_calls(ctx)
    ctx.release()


@pytest.mark.needs("egl")
def test_glend_submits_once_the_vertices_recorded_reach_the_limit(counted):
    ctx, counts = counted
    assert ctx.submit_vertices == SUBMIT_VERTICES == 512
    glClear(GL_COLOR_BUFFER_BIT)
    per_submission = math.ceil(SUBMIT_VERTICES / STRIP)  # 7 strips: 574 vertices
    for strip in range(1, 2 * per_submission + 3):
        _band(0.0)
        submitted = strip // per_submission
        assert counts == {"execute": submitted, "flush": submitted}, strip
        assert ctx.tracker.vertices_recorded == STRIP * (strip % per_submission)
    assert ctx.tracker.commands == [] and ctx.tracker.pending_commands()  # the last 2 strips wait
    glFlush()  # glFlush hands them over and starts the GPU on them
    assert counts == {"execute": 3, "flush": 3}
    assert ctx.tracker.vertices_recorded == 0


@pytest.mark.needs("egl")
def test_held_commands_wait_for_a_read_and_release_resumes_submission(counted):
    ctx, counts = counted
    ctx.hold_commands()
    for _ in range(20):
        _band(0.0)
    assert counts["execute"] == 0 and ctx.tracker.vertices_recorded == 20 * STRIP
    ctx.hold_commands(False)
    _band(0.0)  # the next glEnd finds more than enough recorded
    assert counts == {"execute": 1, "flush": 1} and ctx.tracker.vertices_recorded == 0


@pytest.mark.needs("egl")
def test_selection_and_feedback_record_no_vertices_to_submit(counted):
    ctx, counts = counted
    glSelectBuffer(64)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(1)
    for _ in range(20):
        _band(0.0)
    assert len(glRenderMode(GL_RENDER)) == 1
    glFeedbackBuffer(20000, GL_3D)
    glRenderMode(GL_FEEDBACK)
    for _ in range(8):  # 656 vertices
        _band(0.0)
    assert len(glRenderMode(GL_RENDER)) > 0
    assert counts["execute"] == 0 and ctx.tracker.vertices_recorded == 0


@pytest.mark.needs("cpu")
def test_a_backend_on_the_calling_thread_gets_its_commands_at_the_end(counted):
    ctx, counts = counted
    assert ctx.submit_vertices is None
    for _ in range(20):
        _band(0.0)
    assert counts["execute"] == 0
    ctx.image()
    assert counts["execute"] == 1
