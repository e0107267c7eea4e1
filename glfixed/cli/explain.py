"""``glfixed explain TARGET --pixel X Y [--frame N]``: how one pixel's colour was made.

The target (a GLUT program, or a scene script: ``scene``/``frames()`` as for
``glfixed render``, or ``draw()`` as for ``glfixed view``) runs headless up to frame
``N`` (default 0; ``--keys`` typed one per frame as ``GLFIXED_GLUT_KEYS``); that frame's
commands are re-evaluated for pixel (X, Y) (origin at the top left of the frame's
PNG) by :func:`glfixed.lab.inspector.explain_pixel`, and the breakdown is printed as a
table (:mod:`glfixed.lab.report`).  The exit status is 0, or 1 when the picture the
backend rendered differs from the recomputed colour by more than 1 LSB there, 2 for a
bad target or pixel.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from glfixed.context import BACKENDS, Context
from glfixed.frame import FramebufferConfig


@dataclass
class CapturedFrame:
    """One frame of a target: its commands, the picture the backend made, where it was read."""

    commands: list
    image: np.ndarray  # (h, w, 4) uint8, row 0 at the top
    config: FramebufferConfig
    buffer: int

    @property
    def size(self) -> tuple[int, int]:
        return self.image.shape[1], self.image.shape[0]


def add_parser(commands) -> argparse.ArgumentParser:
    p = commands.add_parser(
        "explain", help="print how a pixel's colour was made, term by term (headless)",
        description="Run a GLUT program or scene script headless and print how pixel X Y (origin top left) "
                    "of frame N got its colour: emission, ambient, each light's terms, texturing, fog.")
    p.add_argument("target", help="a .py file, or an example's name (ex7_1)")
    p.add_argument("--pixel", nargs=2, type=int, metavar=("X", "Y"), required=True,
                   help="the pixel, origin at the top left (as in the frame's PNG)")
    p.add_argument("--frame", type=int, default=0, metavar="N", help="which frame (default 0)")
    p.add_argument("--keys", default="", metavar="KEYS", help="GLUT programs: keys typed one per frame")
    p.add_argument("--size", metavar="WxH", help="window size (default: the program's; scenes 512x512)")
    p.add_argument("--backend", choices=BACKENDS, default="auto",
                   help="what renders the picture compared with the recomputed colour (default: auto)")
    return p


def run(args: argparse.Namespace) -> int:
    from glfixed.cli.render import TargetError, _size, classify, resolve_target
    from glfixed.errors import ContextError
    from glfixed.lab.inspector import explain_pixel
    from glfixed.lab.report import format_explanation

    try:
        if args.frame < 0:
            raise TargetError(f"--frame must be 0 or more, not {args.frame}")
        size = _size(args.size) if args.size else None
        path = resolve_target(args.target)
        kind = classify(path)
        if kind == "mesh":
            raise TargetError("glfixed explain takes a GLUT program or a scene script")
        if kind == "glut":
            frame = capture_program(path, args.frame, args.keys, size, args.backend)
        else:
            if args.keys:
                raise TargetError("--keys is for GLUT programs")
            frame = capture_script(path, args.frame, size, args.backend)
        x, y = args.pixel
        width, height = frame.size
        if not (0 <= x < width and 0 <= y < height):
            raise TargetError(f"pixel ({x}, {y}) is outside the {width}x{height} frame")
        explanation = explain_pixel(frame.commands, width, height, x, y, frame.config, shown=frame.image[y, x],
                                    buffer=frame.buffer)
    except (TargetError, ContextError, argparse.ArgumentTypeError) as error:
        print(f"glfixed explain: {error}", file=sys.stderr)
        return 2
    print(format_explanation(explanation, f"{path.name} frame {args.frame}"))
    return 1 if explanation.mismatch else 0


# -- running targets -------------------------------------------------------------------------


class _ExplainContext(Context):
    """Keeps each recorded frame (GLUT's capture calls ``save``) instead of writing it."""

    def __init__(self, *args, **kwargs) -> None:
        from glfixed.lab.frames import CommandLog

        super().__init__(*args, **kwargs)
        self.log = CommandLog(self)
        self.captured: list[CapturedFrame] = []

    def save(self, path, buffer: int | None = None) -> Path:
        self.flush()
        buffer = self.tracker.read_buffer() if buffer is None else buffer
        self.captured.append(CapturedFrame(self.log.take(), self.image(buffer), self.config, buffer))
        return Path(path)


def _host_class(size: tuple[int, int] | None, backend: str, contexts: list):
    """A headless GLUT host whose context keeps its frames (appended to ``contexts``)."""
    from glfixed import glut
    from glfixed.context import create_backend

    class Host(glut.HeadlessHost):
        def open(self, session, title, width, height, position) -> Context:
            self.session = session
            w, h = size or (width, height)
            config = session.framebuffer_config()
            impl, name = create_backend(w, h, backend, config)
            self.context = _ExplainContext(impl, name, w, h, config=config)
            contexts.append(self.context)
            return self.context

    return Host


def capture_program(path: Path, frame: int, keys: str, size: tuple[int, int] | None, backend: str) -> CapturedFrame:
    """Frame ``frame`` of the GLUT program at ``path``, run headless."""
    from glfixed import glut
    from glfixed.cli.glut_capture import _environment
    from glfixed.cli.render import TargetError

    contexts: list[_ExplainContext] = []
    Host = _host_class(size, backend, contexts)
    try:
        parsed = glut.parse_keys(keys)
    except ValueError as error:
        raise TargetError(str(error).replace("GLFIXED_GLUT_KEYS", "--keys")) from None
    frames = max(frame + 1, len(parsed))
    _run_glut(path, Host, {"GLFIXED_GLUT": "headless", "GLFIXED_GLUT_FRAMES": str(frames),
                           "GLFIXED_GLUT_KEYS": keys, "GLFIXED_GLUT_OUT": ".", "GLFIXED_GLUT_NAME": path.stem},
              _environment)
    captured = contexts[0].captured if contexts else []
    if frame >= len(captured):
        raise TargetError(f"{path} recorded {len(captured)} frame(s): there is no frame {frame}")
    return captured[frame]


def _run_glut(path: Path, host_class, env: dict, environment, runner=None) -> None:
    import runpy

    from glfixed import glut

    saved_factory, saved_argv, saved_path = glut.host_factory, sys.argv[:], sys.path[:]
    glut.host_factory = host_class
    sys.argv = [str(path)]
    sys.path.insert(0, str(path.parent.resolve()))
    try:
        with environment(env):
            if runner is None:
                runpy.run_path(str(path), run_name="__main__")
            else:
                runner()
    except SystemExit as stop:
        if stop.code not in (None, 0):
            raise
    finally:
        glut.host_factory = saved_factory
        sys.argv = saved_argv
        sys.path[:] = saved_path


def capture_script(path: Path, frame: int, size: tuple[int, int] | None, backend: str) -> CapturedFrame:
    """Frame ``frame`` of a scene script: ``scene`` / ``frames()`` (rendered by
    :class:`glfixed.Renderer`) or ``draw()`` (run as ``glfixed view`` runs it, headless)."""
    import itertools

    from glfixed.cli.render import TargetError, _run_script
    from glfixed.scene.objects import Scene

    namespace = _run_script(path)
    scene, frames_fn = namespace.get("scene"), namespace.get("frames")
    if isinstance(scene, Scene) or callable(frames_fn):
        if isinstance(scene, Scene):
            if frame != 0:
                raise TargetError(f"{path} defines one scene: there is only frame 0")
            chosen = scene
        else:
            chosen = next(itertools.islice(iter(frames_fn()), frame, None), None)
            if chosen is None:
                raise TargetError(f"{path}: frames() yields no frame {frame}")
        return _render_scene(chosen, size or tuple(namespace.get("SIZE", (512, 512))), backend)
    if callable(namespace.get("draw")):
        return _draw_script(path, frame, size, backend)
    raise TargetError(f"{path} defines neither `scene`, `frames()` nor `draw()`, and runs no glutMainLoop")


def _render_scene(scene, size: tuple[int, int], backend: str) -> CapturedFrame:
    from glfixed.lab.frames import CommandLog
    from glfixed.scene.renderer import Renderer

    with Renderer(*size, backend=backend) as renderer:
        log = CommandLog(renderer.context)
        image = renderer.render(scene)
        config = renderer.context.config
        return CapturedFrame(log.take(), image, config, renderer.context.tracker.read_buffer())


def _draw_script(path: Path, frame: int, size, backend: str) -> CapturedFrame:
    """A ``draw()`` script through GLUT, as the viewer runs it."""
    from glfixed import glut
    from glfixed.cli.glut_capture import _environment
    from glfixed.cli.render import TargetError
    from glfixed.cli.viewer import _run_scene

    contexts: list[_ExplainContext] = []
    Host = _host_class(size, backend, contexts)
    import runpy

    namespace = runpy.run_path(str(path), run_name="__glfixed_view__")
    _run_glut(path, Host, {"GLFIXED_GLUT": "headless", "GLFIXED_GLUT_FRAMES": str(frame + 1),
                           "GLFIXED_GLUT_KEYS": "", "GLFIXED_GLUT_OUT": "."}, _environment,
              runner=lambda: _run_scene(namespace, path.stem))
    captured = contexts[0].captured if contexts else []
    if frame >= len(captured):
        raise TargetError(f"{path} recorded {len(captured)} frame(s): there is no frame {frame}")
    return captured[frame]
