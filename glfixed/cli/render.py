"""``glfixed render TARGET``: a GLUT program, a scene script or a mesh file to images.

Targets:

* a GLUT program (a ``.py`` file that calls ``glutMainLoop``): run headless for
  ``--frames N`` frames with ``--keys`` typed one per frame (the rules of
  ``GLFIXED_GLUT_FRAMES`` / ``GLFIXED_GLUT_KEYS``, see :mod:`glfixed.glut`);
* a scene script (any other ``.py``): it defines ``scene`` (a :class:`~glfixed.Scene`)
  or ``frames()`` yielding scenes, and runs with ``__name__ == "__glfixed_render__"``;
  ``SIZE = (w, h)`` in it is the default size;
* a mesh file (``.obj`` with its MTL and textures, ``.ply``, ``.stl``, ``.off``,
  ``.gltf``, ``.glb``; needs ``glfixed[mesh]``): lit by the three-light rig, the
  camera fitted to its bounds (:mod:`glfixed.scene.studio`).

Frame ``i`` goes to ``<out>/<name>_<iii>.png`` (``--out``, default ``out``; with only
``--gif``/``--mp4`` the PNGs are temporary), its depth beside it with ``--depth``.
A progress bar goes to stderr when more than one frame is rendered and stderr is a
terminal.  A bad target, an unknown format or an unreadable file prints one line and
exits with status 2; an error inside the program or script prints its traceback.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import runpy
import shutil
import sys
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path

from glfixed.context import BACKENDS
from glfixed.errors import ContextError

_SHADINGS = ("flat", "smooth", "fragment")
_DEFAULT_SIZE = (512, 512)
_MESH_ELEVATION = 20.0


class TargetError(Exception):
    """Something about the target or the options: printed as one line, exit status 2."""


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size is WIDTHxHEIGHT, e.g. 640x480, not {text!r}") from None
    if w <= 0 or h <= 0:
        raise argparse.ArgumentTypeError(f"size must be positive, not {text!r}")
    return w, h


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def add_parser(commands) -> argparse.ArgumentParser:
    p = commands.add_parser(
        "render", help="render a GLUT program, scene script or mesh file to PNGs, a GIF or an MP4 (headless)",
        description="Render a GLUT program (.py calling glutMainLoop), a scene script (.py defining `scene` "
                    "or `frames()`) or a mesh file (.obj .ply .stl .off .gltf .glb) headless.")
    p.add_argument("target", help="the file, or an example's name (ex7_6)")
    p.add_argument("--size", type=_size, metavar="WxH",
                   help="image size (default: the program's window; 512x512 for scenes and meshes)")
    p.add_argument("--backend", choices=BACKENDS, default="auto", help="what renders (default: auto, EGL else OSMesa)")
    p.add_argument("--shading", choices=_SHADINGS, help="force flat, smooth (per vertex) or per-fragment shading")
    p.add_argument("--frames", type=_positive, metavar="N",
                   help="GLUT programs: frames to run (default: one per key, at least 1); frames(): at most N")
    p.add_argument("--keys", default="", metavar="KEYS",
                   help="GLUT programs: keys typed one per frame, e.g. 'xxY' or '<LEFT><NONE>x'")
    p.add_argument("--turntable", type=_positive, metavar="N", help="N frames of the model turning once about the pivot")
    p.add_argument("--elevation", type=float, metavar="DEG",
                   help=f"camera raised this many degrees about the pivot (default: {_MESH_ELEVATION:g} for meshes, 0 else)")
    p.add_argument("--out", type=Path, metavar="DIR", help="folder for the numbered PNGs (default: out)")
    p.add_argument("--name", help="file name stem of the frames (default: the target's)")
    p.add_argument("--gif", type=Path, metavar="FILE", help="also write the frames as an animated GIF")
    p.add_argument("--mp4", type=Path, metavar="FILE", help="also write the frames as an MP4 (needs glfixed[mp4])")
    p.add_argument("--fps", type=float, default=24.0, help="frames per second of --gif and --mp4 (default 24)")
    p.add_argument("--depth", nargs="?", const="png", choices=("png", "npy"),
                   help="write each frame's depth beside it: 16-bit PNG (default) or float32 .npy")
    p.add_argument("--depth-unit", type=float, default=0.001, metavar="U",
                   help="scene units per step of a 16-bit depth PNG (default 0.001)")
    p.add_argument("--workers", type=_positive, default=1, metavar="N",
                   help="render scenes and meshes in N processes (default 1)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    return p


def resolve_target(target: str) -> Path:
    """A file path, or an example's name (``ex7_6`` -> examples/ex7_6_*.py)."""
    path = Path(target)
    if path.is_file():
        return path
    if path.exists():
        raise TargetError(f"{target} is not a file")
    if not path.suffix:
        for folder in (Path("examples"), Path(__file__).resolve().parents[2] / "examples"):
            matches = sorted(folder.glob(f"{target}*.py")) if folder.is_dir() else []
            if matches:
                return matches[0]
    raise TargetError(f"no such file or example: {target}")


def classify(path: Path) -> str:
    """"glut", "script" or "mesh" (TargetError for anything else)."""
    from glfixed.scene.mesh_files import MESH_SUFFIXES

    suffix = path.suffix.lower()
    if suffix == ".py":
        try:
            text = path.read_text(encoding="utf-8", errors="replace")
        except OSError as error:
            raise TargetError(f"cannot read {path}: {error.strerror or error}") from None
        return "glut" if "glutMainLoop" in text else "script"
    if suffix in MESH_SUFFIXES:
        return "mesh"
    raise TargetError(f"{path}: unknown kind of target {suffix or '(no suffix)'!r}: give a GLUT program or scene "
                      f"script (.py) or a mesh file ({' '.join(MESH_SUFFIXES)})")


def run(args: argparse.Namespace) -> int:
    from glfixed.scene.batch import BatchError

    try:
        return _render(args)
    except (TargetError, ContextError) as error:
        print(f"glfixed render: {error}", file=sys.stderr)
        return 2
    except BatchError as error:
        print(f"glfixed render: {error}", file=sys.stderr)
        return 1


def _render(args: argparse.Namespace) -> int:
    from glfixed.cli import movies

    path = resolve_target(args.target)
    kind = classify(path)
    name = args.name or path.stem
    if args.mp4 is not None:
        try:
            movies.check_mp4()
        except ImportError as error:
            raise TargetError(str(error)) from None
    if kind == "glut" and args.workers > 1:
        raise TargetError("--workers needs a scene or mesh target: a GLUT program runs in one process")
    if kind != "glut" and args.keys:
        raise TargetError("--keys is for GLUT programs")
    keep_frames = args.out is not None or args.depth is not None or (args.gif is None and args.mp4 is None)
    out = (args.out or Path("out")) if keep_frames else Path(tempfile.mkdtemp(prefix="glfixed-render-"))
    try:
        if kind == "glut":
            frames = _render_program(path, out, name, args)
        else:
            scenes, total, size = _scenes(path, kind, args)
            frames = _render_scenes(scenes, total, size, out, name, args)
        if not frames:
            raise TargetError(f"{path}: rendered no frames")
        if args.gif is not None:
            movies.write_gif(args.gif, frames, args.fps)
        if args.mp4 is not None:
            movies.write_mp4(args.mp4, frames, args.fps)
        if not args.quiet:
            _summary(frames if keep_frames else [], args)
    finally:
        if not keep_frames:
            shutil.rmtree(out, ignore_errors=True)
    return 0


def _summary(frames: list[Path], args: argparse.Namespace) -> None:
    written = []
    if frames:
        written.append(str(frames[0]) if len(frames) == 1 else f"{frames[0]} ... {frames[-1]}")
    written += [str(p) for p in (args.gif, args.mp4) if p is not None]
    count = len(frames) or "all"
    print(f"glfixed render: {count} frame{'s' if count != 1 else ''} -> {', '.join(written)}")


def _progress(total: int | None, quiet: bool):
    from tqdm import tqdm

    many = total is None or total > 1
    return tqdm(total=total, disable=None if (many and not quiet) else True, unit="frame", file=sys.stderr,
                desc="glfixed render")


# -- GLUT programs --------------------------------------------------------------------------


def _render_program(path: Path, out: Path, name: str, args: argparse.Namespace) -> list[Path]:
    from glfixed import constants, glut
    from glfixed.cli.glut_capture import GlutRecorder, run_program

    if args.frames is not None and args.turntable is not None and args.frames != args.turntable:
        raise TargetError("--frames and --turntable disagree on the number of frames")
    try:
        keys = glut.parse_keys(args.keys)
    except ValueError as error:
        raise TargetError(str(error).replace("GLFIXED_GLUT_KEYS", "--keys")) from None
    frames = args.turntable or args.frames or max(1, len(keys))
    shade = {"flat": constants.GL_FLAT, "smooth": constants.GL_SMOOTH,
             "fragment": constants.GL_PER_FRAGMENT_GLFIXED}.get(args.shading)
    written: list[Path] = []
    with _progress(frames, args.quiet) as bar:
        def sink(frame: int, paths: dict[str, Path]) -> None:
            written.append(paths["color"])
            bar.update()

        recorder = GlutRecorder(args.size, args.backend, shade, args.turntable, args.elevation or 0.0,
                                args.depth, args.depth_unit, sink)
        run_program(path, out, name, frames, args.keys, recorder)
    return written


# -- scene scripts and mesh files ----------------------------------------------------------


def _scenes(path: Path, kind: str, args: argparse.Namespace) -> tuple[Iterable, int | None, tuple[int, int]]:
    """The scenes to render, how many (None: unknown), and the image size."""
    from glfixed.scene import studio
    from glfixed.scene.objects import Scene

    if kind == "mesh":
        if args.frames is not None:
            raise TargetError("--frames is for GLUT programs and frames() scripts; use --turntable N")
        meshes = _load_meshes(path)
        size = args.size or _DEFAULT_SIZE
        elevation = _MESH_ELEVATION if args.elevation is None else args.elevation
        scene = studio.studio_scene(meshes, aspect=size[0] / size[1], elevation=elevation)
        return _turn(scene, args), args.turntable or 1, size
    namespace = _run_script(path)
    size = args.size or tuple(namespace.get("SIZE", _DEFAULT_SIZE))
    scene, frames = namespace.get("scene"), namespace.get("frames")
    if isinstance(scene, Scene):
        if args.frames is not None:
            raise TargetError("--frames is for GLUT programs and frames() scripts; use --turntable N")
        if args.elevation:
            scene = dataclasses.replace(scene, camera=studio.raised(scene.camera, args.elevation))
        return _turn(scene, args), args.turntable or 1, size
    if callable(frames):
        if args.turntable is not None:
            raise TargetError("--turntable needs a script that defines one `scene`, not frames()")
        scenes: Iterator = iter(frames())
        if args.frames is not None:
            scenes = itertools.islice(scenes, args.frames)
        return (_checked(s, path, args) for s in scenes), args.frames, size
    raise TargetError(f"{path} defines neither `scene` (a glfixed.Scene) nor `frames()`, and runs no glutMainLoop")


def _turn(scene, args: argparse.Namespace) -> list:
    from glfixed.scene import studio

    if args.shading:
        scene = dataclasses.replace(scene, shading=args.shading)
    return studio.turntable(scene, args.turntable) if args.turntable else [scene]


def _checked(scene, path: Path, args: argparse.Namespace):
    from glfixed.scene.objects import Scene

    if not isinstance(scene, Scene):
        raise TargetError(f"{path}: frames() yielded {type(scene).__name__}, not a glfixed.Scene")
    return dataclasses.replace(scene, shading=args.shading) if args.shading else scene


def _load_meshes(path: Path) -> list:
    from glfixed.scene.mesh_files import MeshFileError, load

    try:
        return load(path)
    except (MeshFileError, ImportError, FileNotFoundError) as error:
        raise TargetError(str(error)) from None
    except OSError as error:
        raise TargetError(f"cannot read {path}: {error.strerror or error}") from None


def _run_script(path: Path) -> dict:
    saved_argv, saved_path = sys.argv[:], sys.path[:]
    sys.argv = [str(path)]
    sys.path.insert(0, str(path.parent.resolve()))
    try:
        return runpy.run_path(str(path), run_name="__glfixed_render__")
    finally:
        sys.argv = saved_argv
        sys.path[:] = saved_path


def _render_scenes(scenes: Iterable, total: int | None, size: tuple[int, int], out: Path, name: str,
                   args: argparse.Namespace) -> list[Path]:
    from glfixed.scene.batch import Job, process_pool, render_all

    outputs = ("color", "depth") if args.depth else ("color",)
    digits = max(3, len(str(total - 1))) if total else 3
    jobs = (Job(scene, None, outputs, out / f"{name}_{i:0{digits}d}.png", size=size, backend=args.backend,
                array_format=args.depth or "npy", depth_unit=args.depth_unit) for i, scene in enumerate(scenes))
    if total is not None:
        jobs = list(jobs)
    progress = not args.quiet and (total is None or total > 1)
    if args.workers > 1:
        with process_pool(args.workers) as pool:
            results = render_all(jobs, executor=pool, progress=progress)
    else:
        results = render_all(jobs, progress=progress)
    return [r.paths["color"] for r in results]
