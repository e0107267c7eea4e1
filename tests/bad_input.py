"""Bad Python input to every public function of glfixed: no crash, no hang, no corrupted state.

Run as a program (tests/test_bad_input.py starts it in a subprocess, so that a
segfault ends the child, not the test session, and is reported with the call
that caused it):

    .venv/bin/python tests/bad_input.py --backend egl [--full]

It calls every public function of ``glfixed.gl``, ``glfixed.glu``, the scene API
(``Light``, ``Material``, ``Mesh``, ``Camera``, ``Scene``, ``Texture``,
``Renderer``) and ``glfixed.image`` with wrong values in each argument: strings,
None, nested lists, numpy arrays of the wrong dtype or shape, non-contiguous
arrays, empty buffers, huge and negative numbers, NaN.  Then a list of chosen
cases: short buffers, absurd sizes, no current context.

Every outcome must be one of:

* the call returns (GL may record an error: then the state must be as before);
* it raises one of :data:`DOCUMENTED` (and the state is as before).

Anything else is a violation: another exception type, a changed state after an
error, a call that runs past :data:`CALL_SECONDS`.  The child prints one JSON
line with the counts and the violations; before each call it writes the call to
``--log`` so that a crash can be traced to it.
"""

from __future__ import annotations

import argparse
import dataclasses
import inspect
import json
import math
import os
import signal
import sys
import traceback
from pathlib import Path

import numpy as np

import glfixed
import glfixed.gl as gl
import glfixed.glu as glu
import glfixed.image as image
from glfixed.errors import ContextError, GLError, NoCurrentContextError
from glfixed.gl import _current

#: the exception types glfixed documents for bad Python input (README, "Bad input")
DOCUMENTED = (TypeError, ValueError, OverflowError, MemoryError, GLError, ContextError, NoCurrentContextError,
              FileNotFoundError)
#: a call that takes longer has hung
CALL_SECONDS = 10


def bad_values() -> list[tuple[str, object]]:
    """(label, value) pairs; made afresh for every call, so no call sees another's mutation."""
    return [
        ("None", None), ("str", "GL_LIGHT0"), ("bytes", b"\x00\x01\x02"), ("float", 1.5), ("negative", -1),
        ("zero", 0), ("int32 max+1", 2**31), ("2**64", 2**64), ("-2**63", -(2**63)), ("nan", math.nan),
        ("inf", math.inf), ("bool", True), ("nested list", [1, [2, 3]]), ("empty list", []), ("tuple of str", ("a", "b")),
        ("dict", {"a": 1}), ("object", object()), ("np.float64", np.float64(1.0)), ("np.int64", np.int64(7)),
        ("int8 array", np.array([1, 2, 3], np.int8)), ("2x3 float64", np.zeros((2, 3), np.float64)),
        ("complex array", np.zeros(4, np.complex64)), ("str array", np.array(["a", "b"])),
        ("non-contiguous", np.arange(32, dtype=np.float32)[::2]), ("empty array", np.zeros(0, np.float32)),
        ("Fortran 4x4", np.asfortranarray(np.arange(16, dtype=np.float64).reshape(4, 4))),
        ("object array", np.array([None, 1], dtype=object)), ("memoryview", memoryview(b"abcd")),
        ("bytearray", bytearray(3)), ("function", lambda: None), ("3-d array", np.zeros((2, 2, 2, 2), np.uint8)),
    ]


def plausible(index: int) -> object:
    """A value that is right for many arguments, for the positions not under test."""
    return (gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\0\0\0\0")[index % 9]


# -- what the state is --------------------------------------------------------------------
#: what PyOpenGL's glReadPixels and glGetTexImage set before GL sees the call (glfixed does the
#: same, README Known limits), whether GL then accepts the call or not
PYOPENGL_PACK_SETUP = frozenset({gl.GL_PACK_SWAP_BYTES, gl.GL_PACK_LSB_FIRST, gl.GL_PACK_ALIGNMENT,
                                 gl.GL_PACK_SKIP_IMAGES, gl.GL_PACK_IMAGE_HEIGHT, gl.GL_PACK_ROW_LENGTH,
                                 gl.GL_PACK_SKIP_ROWS, gl.GL_PACK_SKIP_PIXELS})
PYOPENGL_READS = ("glReadPixels", "glGetTexImage")


def fingerprint(ctx: glfixed.Context, pack: bool = True) -> bytes:
    """Everything the tracker holds that a failed call must leave alone, as bytes (``pack``: the
    pack state too)."""
    t = ctx.tracker
    snapshot = t._build_snapshot()
    parts = [
        repr([(f.name, getattr(snapshot, f.name)) for f in dataclasses.fields(snapshot) if f.name != "serial"]),
        repr({m: [s.tobytes() for s in stack] for m, stack in t.matrices.stacks.items()}), repr(t.matrices.mode),
        repr((t.vertices.color, t.vertices.normal, t.vertices.texcoord, t.vertices.mode, sorted(t.vertices.enabled_arrays))),
        repr({a: (c.size, c.type, c.stride, c.data.tobytes()) for a, c in t.vertices.arrays.items()}),
        repr((sorted(t.lists.lists), t.lists.compiling, t.lists.base)),
        repr((sorted(t.caps.items()), sorted((k, repr(v)) for k, v in t.raster.items()),
              # booleans by value: PyOpenGL's set-up writes 0 over a False that was there
              sorted((k, int(v) if isinstance(v, bool) else v) for k, v in t.pixel_store.items()
                     if pack or k not in PYOPENGL_PACK_SETUP))),
        repr((t.lighting.lights, t.lighting.materials, t.lighting.model)),
        repr([(u.bindings, u.enables, vars(u.env), u.texgen) for u in t.textures.units]),
        repr((t.textures.active, sorted(t.textures.reserved))),
        repr({n: (o.target, sorted(o.params.items(), key=str),
                  [{lv: (l.data.shape, l.internal_format) for lv, l in face.items()} for face in o.faces])
              for n, o in sorted(t.textures.objects.items())}),
        repr(len(t.attributes.entries)),
    ]
    return "\n".join(parts).encode()


# -- the functions --------------------------------------------------------------------------
def public_functions() -> list[tuple[str, object]]:
    out = []
    for module, prefix in ((gl, "gl"), (glu, "glu")):
        for name in sorted(dir(module)):
            fn = getattr(module, name)
            if name.startswith(prefix) and callable(fn) and not isinstance(fn, type) and name != "gl_command":
                out.append((f"{module.__name__}.{name}", fn))
    from glfixed import scene

    for cls in (scene.Light, scene.Material, scene.Camera, scene.Scene, scene.Mesh, scene.Texture):
        out.append((f"scene.{cls.__name__}", cls))
    out += [("scene.Light.directional", scene.Light.directional), ("scene.Light.point", scene.Light.point),
            ("scene.Light.spot", scene.Light.spot), ("scene.Mesh.sphere", scene.Mesh.sphere),
            ("scene.Mesh.from_shape", scene.Mesh.from_shape), ("scene.Texture.from_file", scene.Texture.from_file),
            ("image.load_image", image.load_image), ("image.load_image_rgba", image.load_image_rgba)]
    return out


def arities(fn) -> list[int]:
    """The argument counts to try: every count the signature allows (1 to 4 for *args)."""
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return [1, 2, 3]
    params = [p for p in sig.parameters.values() if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if any(p.kind == p.VAR_POSITIONAL for p in sig.parameters.values()):
        return [1, 2, 3, 4]
    required = sum(p.default is p.empty for p in params)
    return sorted({required, len(params)}) if params else [0]


class Hung(Exception):
    pass


def _alarm(signum, frame):
    raise Hung(f"the call ran past {CALL_SECONDS} s")


class Driver:
    def __init__(self, backend: str, log: Path) -> None:
        self.backend = backend
        self.ctx = glfixed.create_context(16, 16, backend=backend)
        self.log = log.open("w", buffering=1)
        self.calls = 0
        self.outcomes: dict[str, int] = {}
        self.violations: list[str] = []
        #: which calls ran out of memory (should be none: glfixed refuses absurd sizes first)
        self.memory_errors: list[str] = []
        signal.signal(signal.SIGALRM, _alarm)

    def reset(self) -> None:
        self.ctx.make_current()
        self.ctx.reset_state()

    def call(self, label: str, fn, args: tuple, kwargs: dict | None = None, expect_state: bool = True) -> None:
        """Make one call and judge its outcome."""
        self.calls += 1
        self.log.write(f"{label}\n")
        t = self.ctx.tracker
        t.get_error()
        pack = not getattr(fn, "__name__", "").startswith(PYOPENGL_READS)
        before = fingerprint(self.ctx, pack) if expect_state else None
        signal.alarm(CALL_SECONDS)
        try:
            fn(*args, **(kwargs or {}))
            outcome = "returned"
        except Hung as error:
            outcome = "hung"
            self.violations.append(f"{label}: {error}")
        except DOCUMENTED as error:
            outcome = type(error).__name__
        except Exception as error:  # noqa: BLE001 - the violations this driver looks for
            outcome = "undocumented"
            where = traceback.extract_tb(error.__traceback__)[-1]
            self.violations.append(f"{label}: {type(error).__name__}: {error} ({where.filename}:{where.lineno})")
        finally:
            signal.alarm(0)
        if _current.current_or_none() is not self.ctx:
            self.reset()  # a scene Renderer or create_context made its own context current
            return
        code = t.get_error() if self.ctx.tracker is t else 0
        if code:
            outcome = f"GL error {code:#x}"
        self.outcomes[outcome] = self.outcomes.get(outcome, 0) + 1
        if outcome == "MemoryError" and len(self.memory_errors) < 20:
            self.memory_errors.append(label)
        changed = expect_state and outcome != "returned" and self.ctx.tracker is t and fingerprint(self.ctx, pack) != before
        if changed:
            self.violations.append(f"{label}: {outcome}, and the state changed")
        if changed or t.vertices.inside_begin_end or t.lists.compiling is not None:
            self.reset()

    # -- every function, one bad argument at a time ------------------------------------------
    def sweep(self, full: bool) -> None:
        """Each bad value in each position of each function (--full); by default a third of the
        values per position, a different third for each function and position, so that every
        value meets every function somewhere and the run stays short."""
        for index, (name, fn) in enumerate(public_functions()):
            for n in arities(fn):
                for position in range(n):
                    labels = [label for label, _ in bad_values()]
                    if not full:
                        labels = labels[(index + position) % 3::3]
                    for value_label in labels:
                        values = bad_values()
                        args = tuple(values[[v for v, _ in values].index(value_label)][1] if i == position
                                     else plausible(i) for i in range(n))
                        self.call(f"{name} arg {position} of {n} = {value_label}", fn, args)
                if full:  # every argument bad at once
                    for value_label, value in bad_values():
                        self.call(f"{name} all {n} = {value_label}", fn, (value,) * n)

    # -- chosen cases ------------------------------------------------------------------------------
    def chosen(self) -> None:
        from glfixed import scene
        from glfixed.constants import (GL_FLOAT, GL_RGB, GL_RGBA, GL_TEXTURE_2D, GL_TRIANGLES, GL_UNSIGNED_BYTE,
                                       GL_UNSIGNED_INT, GL_VERTEX_ARRAY)

        big = 100_000
        cases = [
            ("a 100000x100000 glReadPixels", gl.glReadPixels, (0, 0, big, big, GL_RGBA, GL_UNSIGNED_BYTE)),
            ("a 100000x100000 float glReadPixels", gl.glReadPixels, (0, 0, big, big, GL_RGBA, GL_FLOAT)),
            ("a 100000x100000 texture", gl.glTexImage2D, (GL_TEXTURE_2D, 0, GL_RGBA, big, big, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)),
            ("a 16384x16384 RGBA texture (4 GiB as floats)", gl.glTexImage2D,
             (GL_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)),
            ("a 100000x100000 gluBuild2DMipmaps", glu.gluBuild2DMipmaps, (GL_TEXTURE_2D, GL_RGBA, big, big, GL_RGBA, GL_UNSIGNED_BYTE, b"\0" * 16)),
            ("a 100000x100000 viewport", gl.glViewport, (0, 0, big, big)),
            ("glGenTextures(10**9)", gl.glGenTextures, (10**9,)),
            ("glGenLists(10**9)", gl.glGenLists, (10**9,)),
            ("glDeleteLists over 10**9 names", gl.glDeleteLists, (1, 10**9)),
            ("a short texture buffer", gl.glTexImage2D, (GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, b"\0" * 5)),
            ("a short sub-image buffer", gl.glTexSubImage2D, (GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, b"")),
            ("a short index buffer", gl.glDrawElements, (GL_TRIANGLES, 6, GL_UNSIGNED_INT, np.zeros(2, np.uint32))),
            ("glDrawArrays past a short vertex array", gl.glDrawArrays, (GL_TRIANGLES, 0, 30), None, self._short_array),
            ("glCallLists past its buffer", gl.glCallLists, (10, GL_UNSIGNED_BYTE, b"\x01")),
            ("glLightfv with 2 values", gl.glLightfv, (gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0))),
            ("glLoadMatrixf with 15 values", gl.glLoadMatrixf, (tuple(range(15)),)),
            ("glLoadMatrixf with a 3x3", gl.glLoadMatrixf, (np.eye(3),)),
            ("glMultMatrixd with a str", gl.glMultMatrixd, ("1" * 16,)),
            ("a vertex pointer of strings", gl.glVertexPointer, (3, GL_FLOAT, 0, ["a", "b", "c"])),
            ("a vertex pointer of None", gl.glVertexPointer, (3, GL_FLOAT, 0, None)),
            ("a non-contiguous vertex pointer", gl.glVertexPointer, (2, GL_FLOAT, 0, np.zeros((8, 4), np.float32)[:, ::2])),
            ("a renderer of 100000x100000", glfixed.Renderer, (big, big), {"backend": self.backend}),
            ("a context of 100000x100000", glfixed.create_context, (big, big), {"backend": self.backend}),
            ("a mesh of strings", scene.Mesh, ("abc",)),
            ("a mesh of 2-d positions and 4 indices", scene.Mesh, (np.zeros((3, 2)),), {"indices": [0, 1, 2, 3]}),
            ("a mesh with indices past its vertices", lambda: self._render(scene.Mesh(np.zeros((3, 3)), indices=[0, 1, 7])), ()),
            ("a mesh with NaN positions", lambda: self._render(scene.Mesh(np.full((3, 3), np.nan))), ()),
            ("a light at a string", lambda: self._render_light(scene.Light(position="abcd")), ()),
            ("a material with shininess 500", lambda: self._render_material(scene.Material(shininess=500.0)), ()),
            ("a texture of strings", scene.Texture, (np.array([["a"]]),)),
            ("a texture of 0x0", scene.Texture, (np.zeros((0, 0, 3), np.uint8),)),
            ("a texture with a bad wrap", scene.Texture, (np.zeros((2, 2, 3), np.uint8),), {"wrap": "sideways"}),
            ("a camera at None", lambda: self._render_camera(scene.Camera(eye=None)), ()),
            ("render(None)", self._render_scene, (None,)),
        ]
        for case in cases:
            label, fn, args = case[:3]
            kwargs = case[3] if len(case) > 3 else None
            if len(case) > 4:
                case[4]()  # set-up, outside the judged call
            self.call(label, fn, args, kwargs, expect_state=fn not in (glfixed.Renderer, glfixed.create_context))
            self.reset()
        self.no_context()

    def _short_array(self) -> None:
        from glfixed.constants import GL_FLOAT, GL_VERTEX_ARRAY

        gl.glVertexPointer(3, GL_FLOAT, 0, np.zeros(4, np.float32))
        gl.glEnableClientState(GL_VERTEX_ARRAY)

    def _renderer(self):
        return glfixed.Renderer(8, 8, backend=self.backend)

    def _render(self, mesh) -> None:
        from glfixed import scene

        with self._renderer() as renderer:
            renderer.render(scene.Scene(meshes=[mesh]))

    def _render_light(self, light) -> None:
        from glfixed import scene

        with self._renderer() as renderer:
            renderer.render(scene.Scene(meshes=[scene.Mesh.sphere(1.0, 4, 4)], lights=[light]))

    def _render_material(self, material) -> None:
        from glfixed import scene

        self._render(scene.Mesh.sphere(1.0, 4, 4, material=material))

    def _render_camera(self, camera) -> None:
        from glfixed import scene

        with self._renderer() as renderer:
            renderer.render(scene.Scene(meshes=[scene.Mesh.sphere(1.0, 4, 4)], camera=camera))

    def _render_scene(self, value) -> None:
        with self._renderer() as renderer:
            renderer.render(value)

    @staticmethod
    def _without_context(name: str, fn, quadric) -> None:
        """Call ``fn`` with plausible arguments; where their number is wrong (a TypeError before GL
        is reached: variadic and PyOpenGL-style signatures), with the next count up to ten."""
        if name in _GLU_DRAWING:
            fn(*(quadric if a is _QUADRIC else a for a in _GLU_DRAWING[name]))
            return
        counts = list(dict.fromkeys([*arities(fn), *range(11)]))
        for k, n in enumerate(counts):
            try:
                fn(*(plausible(i) for i in range(n)))
                return
            except TypeError:
                if k == len(counts) - 1:
                    raise

    def no_context(self) -> None:
        """Every GL and GLU command with no current context: NoCurrentContextError naming the fix."""
        _current.make_current(None)
        try:
            quadric = glu.gluNewQuadric()
            for name, fn in public_functions():
                if not name.startswith("glfixed.gl.") and name not in _GLU_DRAWING:
                    continue  # the other GLU calls keep their own state and need no context
                if name.startswith("glfixed.gl.glInit"):
                    continue  # glInit<extension>() says what glfixed provides: no GL state, no context
                self.log.write(f"{name} with no current context\n")
                self.calls += 1
                try:
                    self._without_context(name, fn, quadric)
                except NoCurrentContextError as error:
                    if "create_context" not in str(error):
                        self.violations.append(f"{name} with no context: the message names no fix: {error}")
                except DOCUMENTED:
                    pass  # the plausible arguments were wrong for it: Python's error comes before GL's
                except Exception as error:  # noqa: BLE001
                    self.violations.append(f"{name} with no context raised {type(error).__name__}: {error}")
                else:
                    self.violations.append(f"{name} with no current context returned instead of raising")
        finally:
            self.reset()


_QUADRIC = object()
#: GLU calls that draw or change GL state, so they need a context, with valid arguments
_GLU_DRAWING = {
    "glfixed.glu.gluSphere": (_QUADRIC, 1.0, 8, 8), "glfixed.glu.gluCylinder": (_QUADRIC, 1.0, 1.0, 1.0, 8, 8),
    "glfixed.glu.gluDisk": (_QUADRIC, 0.5, 1.0, 8, 2), "glfixed.glu.gluPartialDisk": (_QUADRIC, 0.5, 1.0, 8, 2, 0.0, 90.0),
    "glfixed.glu.gluLookAt": (0, 0, 5, 0, 0, 0, 0, 1, 0), "glfixed.glu.gluPerspective": (45.0, 1.0, 0.5, 10.0),
    "glfixed.glu.gluOrtho2D": (-1, 1, -1, 1),
    "glfixed.glu.gluBuild2DMipmaps": (0x0DE1, 0x1908, 1, 1, 0x1908, 0x1401, b"\0\0\0\0"),
    "glfixed.glu.gluBuild1DMipmaps": (0x0DE0, 0x1908, 1, 0x1908, 0x1401, b"\0\0\0\0"),
}


#: the child's heap limit: an allocation glfixed should have refused fails with MemoryError
#: (a violation only if it escapes as another type) instead of swapping or waking the OOM killer
HEAP_LIMIT = 3 * 2**30


def main() -> int:
    import resource

    resource.setrlimit(resource.RLIMIT_DATA, (HEAP_LIMIT, HEAP_LIMIT))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--backend", default="egl")
    parser.add_argument("--full", action="store_true", help="also every argument bad at once")
    parser.add_argument("--log", type=Path, default=Path(os.environ.get("TMPDIR", "/tmp")) / "glfixed_bad_input.log")
    args = parser.parse_args()
    driver = Driver(args.backend, args.log)
    driver.sweep(args.full)
    driver.chosen()
    print(json.dumps({"backend": args.backend, "calls": driver.calls, "outcomes": driver.outcomes,
                      "memory_errors": driver.memory_errors, "violations": driver.violations}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
