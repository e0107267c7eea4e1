"""Running a GLUT program headless for ``glfixed render``: its frames, depth beside them, a turntable.

The program runs unchanged in this process through :data:`glfixed.glut.host_factory`
and the ``GLFIXED_GLUT_*`` rules (set here from the command's flags while it runs):
frame ``i`` gets key ``i`` and is written to ``<out>/<name>_<iii>.png``.

* ``size``: the window size the program asked for is replaced (its reshape callback gets this one);
* ``shading``: forced as the viewer's ``s`` key does (``tracker.overrides``);
* ``turntable``: the world turns about the vertical axis of the eye through the pivot,
  the centroid of frame 0's vertices in eye space (the viewer's rule), with
  ``elevation`` degrees of tilt towards the eye; the program's lights stay where it
  put them in eye space;
* ``depth``: the depth buffer converted with the projection and viewport of the
  frame's last depth-tested draw (:func:`glfixed.scene.depth.eye_depth`).
"""

from __future__ import annotations

import os
import runpy
import sys
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from glfixed import glut, transforms
from glfixed.context import Context, create_backend
from glfixed.frame import Draw
from glfixed.scene.depth import eye_depth
from glfixed.scene.output_files import save_image, write_outputs

#: called with (frame index, {output: path}) after each frame is written
FrameSink = Callable[[int, dict[str, Path]], None]


class RecordingContext(Context):
    """A context that turns its GLUT session's ``save`` of each frame into the command's files."""

    def __init__(self, *args, recorder: GlutRecorder, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.recorder = recorder
        self._depth_draw: Draw | None = None
        if recorder.turntable:
            self.hold_commands()  # the pivot is the centre of the whole first frame's draws

    def flush(self) -> None:
        commands = self.tracker.pending_commands()
        self.recorder.before_flush(self, commands)
        for command in commands:
            if isinstance(command, Draw) and command.state.depth_test:
                self._depth_draw = command
        super().flush()

    def save(self, path: str | Path, buffer: int | None = None) -> Path:
        """GLUT's capture of a frame (``buffer``: the colour buffer the window shows):
        the colour image and, when asked, its depth."""
        path = Path(path)
        paths = {"color": save_image(path, self.image(buffer))}
        if self.recorder.depth_format is not None:
            draw = self._depth_draw
            depth_path = path.with_name(f"{path.stem}_depth.{self.recorder.depth_format}")
            if draw is None:
                depth = np.full((self.height, self.width), np.inf, np.float32)
            else:
                depth = eye_depth(self.read_depth(), draw.projection, draw.state.viewport)[::-1]
            paths.update(write_outputs({"depth": np.ascontiguousarray(depth)}, {"depth": depth_path},
                                       self.recorder.depth_unit))
        self._depth_draw = None
        self.recorder.after_frame(self, paths)
        return path


class GlutRecorder:
    """The host factory and per-frame bookkeeping of one recorded run."""

    def __init__(self, size: tuple[int, int] | None, backend: str, shade_model: int | None,
                 turntable: int | None, elevation: float, depth_format: str | None, depth_unit: float,
                 sink: FrameSink) -> None:
        self.size, self.backend, self.shade_model = size, backend, shade_model
        self.turntable, self.elevation = turntable, elevation
        self.depth_format, self.depth_unit = depth_format, depth_unit
        self.sink = sink
        self.frame = 0
        self.pivot: np.ndarray | None = None

    def host(self) -> glut.Host:
        recorder = self

        class RecordingHost(glut.HeadlessHost):
            def open(self, session, title, width, height, position) -> Context:
                self.session = session
                w, h = recorder.size or (width, height)
                config = session.framebuffer_config()
                impl, name = create_backend(w, h, recorder.backend, config)
                self.context = RecordingContext(impl, name, w, h, config=config, recorder=recorder)
                if recorder.shade_model is not None:
                    self.context.tracker.overrides.shade_model = recorder.shade_model
                    self.context.tracker.changed()
                return self.context

        return RecordingHost()

    def view(self, frame: int) -> np.ndarray:
        """The eye-space turn of turntable frame ``frame`` about the pivot."""
        p = self.pivot
        turn = transforms.rotate(self.elevation, 1.0, 0.0, 0.0) @ transforms.rotate(360.0 * frame / self.turntable, 0.0, 1.0, 0.0)
        return transforms.translate(*p) @ turn @ transforms.translate(*-p)

    def before_flush(self, context: RecordingContext, commands) -> None:
        if not self.turntable or self.pivot is not None:
            return
        from glfixed.cli.viewer import eye_centroid

        self.pivot = eye_centroid(commands)
        if self.pivot is None:
            return
        view = self.view(self.frame)
        for command in commands:  # frame 0's draws so far, recorded before the pivot was known
            if isinstance(command, Draw):
                command.modelview = view @ command.modelview
        context.tracker.overrides.view = view
        context.tracker.changed()
        context.hold_commands(False)

    def after_frame(self, context: RecordingContext, paths: dict[str, Path]) -> None:
        self.sink(self.frame, paths)
        self.frame += 1
        if self.turntable and self.pivot is not None:
            context.tracker.overrides.view = self.view(self.frame)
            context.tracker.changed()


@contextmanager
def _environment(values: dict[str, str]):
    saved = {k: os.environ.get(k) for k in values}
    os.environ.update(values)
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def run_program(path: Path, out: Path, name: str, frames: int, keys: str, recorder: GlutRecorder) -> None:
    """Run the GLUT program at ``path`` headless for ``frames`` frames (see the module)."""
    saved_factory, saved_argv, saved_path = glut.host_factory, sys.argv[:], sys.path[:]
    glut.host_factory = recorder.host
    sys.argv = [str(path)]
    sys.path.insert(0, str(path.parent.resolve()))
    env = {"GLFIXED_GLUT": "headless", "GLFIXED_GLUT_FRAMES": str(frames), "GLFIXED_GLUT_KEYS": keys,
           "GLFIXED_GLUT_OUT": str(out), "GLFIXED_GLUT_NAME": name}
    try:
        with _environment(env):
            runpy.run_path(str(path), run_name="__main__")
    except SystemExit as stop:
        if stop.code not in (None, 0):
            raise
    finally:
        glut.host_factory = saved_factory
        sys.argv = saved_argv
        sys.path[:] = saved_path
