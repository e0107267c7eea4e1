"""``glfixed view TARGET``: look at a GLUT program or a scene script in a window.

The target runs unchanged with :mod:`glfixed.glut` redirected to the viewer's
window.  The program renders offscreen at a size with its own aspect ratio
(its reshape callback gets that size) and the viewer copies the image into
the window, centred, with black bars (letterbox) when the window has another shape.

Mouse (the viewer's; hold Ctrl to send mouse events to the program instead):

* left drag: orbit (arcball) about the pivot;  Shift + left drag or right drag: pan;
* wheel or middle drag: zoom (dolly towards the pivot);
* left click (no drag): the click goes to the program, and when its mouse callback
  picks with GL_SELECT the viewer prints the hit records, nearest first.

Keys the viewer owns (every other key goes to the program's keyboard/special
callback, so ex7_6's x/y/z/X/Y/Z still turn its cube; ``--pass-keys`` hands
some of these to the program too):

====  ==========================================================
0-7   light 0-7 forced off / back to the program's setting
l     lighting forced on/off / back to the program's setting
s     shading: flat -> smooth -> per fragment -> ...
p     specular model: Blinn <-> Phong
t     texturing forced off / back
w     wireframe on/off
r     reset the view (orbit, zoom, pan)
c F12 screenshot: ``<out>/<name>_view_<nnn>.png`` (the rendered image)
h     this help
F2    the lighting lab: a panel over the GL state (every value an override),
      light markers to drag, a click on the picture explains its pixel
====  ==========================================================

The lab (F2, :mod:`glfixed.lab`; its panel needs ``pip install 'glfixed[viewer]'``):
the panel shows the state as the program left it after its frame, with the
overrides on top; each section has a Reset.  Drag a light's marker to move it; a
left click (press and release without moving) on the picture prints and shows the
pixel inspector's breakdown of that pixel (``glfixed explain`` does it headless).

The view is ``T(zoom * pivot + pan) R T(-pivot)`` in eye space, set as
``tracker.overrides.view`` (premultiplied onto every draw's modelview, so the
program's lights stay where it put them in eye space).  The pivot is the
centroid of the eye-space vertices of the first frame's draws unless
``--pivot X Y Z`` (eye space) is given.

A *scene script* (a file that does not mention ``glutMainLoop``) defines
``draw()`` issuing GL (or scene API) commands on the current context, and
optionally ``init()``, ``reshape(width, height)`` and ``SIZE = (width, height)``;
it is run with ``__name__ == "__glfixed_view__"`` so its ``__main__`` block does not run.
"""

from __future__ import annotations

import math
import runpy
import sys
import time
from pathlib import Path

import numpy as np
import pyrr

from glfixed import constants as gl
from glfixed import glut
from glfixed.context import Context
from glfixed.frame import Draw

HELP = __doc__.split("Mouse (", 1)[1].split("The lab (F2", 1)[0]
HELP = "glfixed view -- mouse (" + HELP.replace("``", "").rstrip() + "\n"

VIEWER_KEYS = set("01234567lsptwrch")
#: window pixels the lab's panel takes right of the picture (the window widens by this)
LAB_PANEL_SPACE = 436
LAB_RESIZE_SETTLE_S = 1.0
_SHADING = (gl.GL_FLAT, gl.GL_SMOOTH, gl.GL_PER_FRAGMENT_GLFIXED)
_SHADING_NAMES = {gl.GL_FLAT: "flat", gl.GL_SMOOTH: "smooth", gl.GL_PER_FRAGMENT_GLFIXED: "per fragment"}


# -- maths (column-vector float64 matrices, as glfixed.frame) -----------------------------


def sphere_point(x: float, y: float, width: int, height: int) -> np.ndarray:
    """The arcball point under window pixel (x, y) (origin top left): on the unit
    sphere inside the ball, on its rim outside."""
    scale = min(width, height) / 2.0
    px = (x - width / 2.0) / scale
    py = (height / 2.0 - y) / scale
    r2 = px * px + py * py
    if r2 <= 1.0:
        return np.array([px, py, math.sqrt(1.0 - r2)])
    r = math.sqrt(r2)
    return np.array([px / r, py / r, 0.0])


def arcball_quaternion(p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    """pyrr quaternion (x, y, z, w) turning sphere point p0 onto p1."""
    axis = np.cross(p0, p1)
    n = float(np.linalg.norm(axis))
    if n < 1e-12:
        return pyrr.quaternion.create()
    angle = math.atan2(n, float(np.dot(p0, p1)))
    return pyrr.quaternion.create_from_axis_rotation(axis / n, angle)


def translation(v) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = v
    return m


def view_matrix(pivot: np.ndarray, rotation: np.ndarray, zoom: float, pan: np.ndarray) -> np.ndarray:
    """T(zoom * pivot + pan) R T(-pivot); ``rotation`` a pyrr quaternion."""
    r = np.eye(4)
    r[:3, :3] = pyrr.matrix33.create_from_quaternion(rotation)
    return translation(zoom * pivot + pan) @ r @ translation(-pivot)


def eye_centroid(commands) -> np.ndarray | None:
    """Centroid of the eye-space positions of the drawn vertices of ``commands``."""
    total, count = np.zeros(3), 0
    for command in commands:
        if not isinstance(command, Draw) or len(command.indices) == 0:
            continue
        used = np.unique(np.asarray(command.indices))
        eye = np.asarray(command.position, np.float64)[used] @ np.asarray(command.modelview, np.float64).T
        w = eye[:, 3:4]
        ok = np.abs(w[:, 0]) > 1e-12
        if ok.any():
            total += (eye[ok, :3] / w[ok]).sum(axis=0)
            count += int(ok.sum())
    return total / count if count else None


def letterbox(width: int, height: int, aspect: float) -> tuple[int, int, int, int]:
    """The largest (x, y, w, h) of aspect ``aspect`` centred in width x height."""
    w = min(width, max(1, round(height * aspect)))
    h = min(height, max(1, round(w / aspect)))
    return (width - w) // 2, (height - h) // 2, w, h


# -- the host ------------------------------------------------------------------------------


class ViewerHost(glut.WindowHost):
    """A GLUT window host with orbit/zoom/pan and state toggles on top."""

    def __init__(self, name: str, out: Path, pivot=None, pass_keys: str = "") -> None:
        super().__init__()
        self.name = name
        self.out = Path(out)
        self.user_pivot = None if pivot is None else np.asarray(pivot, np.float64)
        self.pivot: np.ndarray | None = self.user_pivot
        self.owned = VIEWER_KEYS - set(pass_keys)
        self.shots = 0
        self.reset_view()
        self._drag: tuple[str, int, int] | None = None
        self._drag_start_rotation = self.rotation
        self._click: tuple[int, int] | None = None  # a left press that has not dragged (yet)
        self.lab = None  # the LabPanel, made when F2 first opens it
        self.lab_open = False
        self.lab_log = None  # a CommandLog on the context while the lab is open
        self.lab_commands: list = []  # the shown frame's commands
        self.lab_controls = None
        self._lab_press: tuple[int, int] | None = None
        self._light_drag: int | None = None
        #: (size asked for, size before, when) while the lab's resize settles
        self._asked_size: tuple[tuple[int, int], tuple[int, int], float] | None = None

    def reset_view(self) -> None:
        self.rotation = pyrr.quaternion.create()
        self.zoom = 1.0
        self.pan = np.zeros(3)

    # -- window and frames --------------------------------------------------------------
    def open(self, session, title, width, height, position) -> Context:
        from glfixed.backends.gpu import GpuBackend

        self._open_window(session, f"glfixed view: {title}", width, height, position)
        self.aspect = width / height
        ctx = self.window.ctx
        self.rect = (0, 0, width, height)
        config = session.framebuffer_config()
        self.context = Context(GpuBackend(ctx, width, height, config=config), "window", width, height, config=config)
        if self.pivot is None:  # until it is known: the centre of a whole frame's draws
            self.context.hold_commands()
        self.context.make_current()
        print(HELP, flush=True)
        return self.context

    def on_resize(self, width: int, height: int) -> None:
        size = tuple(self.window.size)
        if self._asked_size is not None:
            asked, before, when = self._asked_size
            if time.monotonic() - when > LAB_RESIZE_SETTLE_S:
                self._asked_size = None
            elif size == before:
                # on X11 the old size can be reported again after the new one (measured on
                # Xvfb): keep laying out for the size the lab asked for
                size = asked
        self._layout(*size)

    def _layout(self, width: int, height: int) -> None:
        """Letterbox the picture in the window (left of the lab's panel while it is open)."""
        if self.lab_open:
            width = max(1, width - LAB_PANEL_SPACE)
        self.rect = letterbox(width, height, self.aspect)
        size = self.rect[2:]
        if size != self.size:
            self.context.resize(*size)
            self.session.reshape(*size)
        self.session.redisplay = True

    def show(self, session, swap: bool) -> None:
        if self.pivot is None:
            tracker = self.context.tracker
            self.pivot = eye_centroid(tracker.pending_commands())
            if self.pivot is not None:
                self.context.hold_commands(False)
                self.apply_view()
        super().show(session, swap)

    def present(self) -> None:
        self.window.present(self.context.backend.displayed_framebuffer(), self.rect)
        if self.lab_open:
            self.lab_present()
        self.show_with_menus()

    def menu_origin(self) -> tuple[int, int]:
        rx, ry, rw, rh = self.rect
        return rx, self.window.size[1] - (ry + rh)

    def apply_view(self) -> None:
        tracker = self.context.tracker
        if self.pivot is None:
            return
        view = view_matrix(self.pivot, self.rotation, self.zoom, self.pan)
        tracker.overrides.view = None if np.allclose(view, np.eye(4), atol=1e-15) else view
        tracker.changed()
        self.session.redisplay = True

    # -- keys ---------------------------------------------------------------------------------
    def on_char(self, ch: str, x: int, y: int) -> None:
        if ch in self.owned:
            self.key(ch)
        else:
            super().on_char(ch, *self._program_xy(x, y))

    def on_special(self, name: str, x: int, y: int) -> None:
        if name == "F12" and "c" in self.owned:
            self.key("c")
        elif name == "F2":
            self.toggle_lab()
        else:
            super().on_special(name, *self._program_xy(x, y))

    def key(self, ch: str) -> None:
        """Act on viewer key ``ch``."""
        tracker = self.context.tracker
        o = tracker.overrides
        message = None
        if ch.isdigit():
            i = int(ch)
            o.lights_off = o.lights_off ^ {i}
            message = f"light {i}: {'forced off' if i in o.lights_off else 'as the program sets it'}"
        elif ch == "l":
            o.lighting = (not tracker.caps[gl.GL_LIGHTING]) if o.lighting is None else None
            message = f"lighting: {'program' if o.lighting is None else ('on' if o.lighting else 'off')}"
        elif ch == "s":
            current = o.shade_model if o.shade_model is not None else tracker.raster[gl.GL_SHADE_MODEL]
            o.shade_model = _SHADING[(_SHADING.index(current) + 1) % 3] if current in _SHADING else gl.GL_SMOOTH
            message = f"shading: {_SHADING_NAMES[o.shade_model]}"
        elif ch == "p":
            program = int(tracker.lighting.model[gl.GL_LIGHT_MODEL_SPECULAR_GLFIXED][0])
            current = o.specular_model if o.specular_model is not None else program
            o.specular_model = gl.GL_PHONG_REFLECTION_GLFIXED if current == gl.GL_BLINN_GLFIXED else gl.GL_BLINN_GLFIXED
            message = f"specular: {'Phong' if o.specular_model == gl.GL_PHONG_REFLECTION_GLFIXED else 'Blinn'}"
        elif ch == "t":
            o.texturing = False if o.texturing is None else None
            message = f"texturing: {'forced off' if o.texturing is False else 'as the program sets it'}"
        elif ch == "w":
            o.wireframe = not o.wireframe
            message = f"wireframe: {'on' if o.wireframe else 'off'}"
        elif ch == "r":
            self.reset_view()
            self.pivot = self.user_pivot if self.user_pivot is not None else self.pivot
            self.apply_view()
            message = "view reset"
        elif ch == "c":
            self.shots += 1
            path = self.context.save(self.out / f"{self.name}_view_{self.shots:03d}.png")
            message = f"screenshot: {path}"
        elif ch == "h":
            print(HELP, flush=True)
        tracker.changed()
        self.session.redisplay = True
        if message:
            print(message, flush=True)

    # -- mouse --------------------------------------------------------------------------------
    def _program_xy(self, x: int, y: int) -> tuple[int, int]:
        """Window pixel -> the program's (letterboxed) pixel, origin top left."""
        rx, ry, rw, rh = self.rect
        top = self.window.size[1] - (ry + rh)
        return x - rx, y - top

    def _ctrl(self) -> bool:
        return self.window.modifiers[1]

    def on_mouse(self, button: int, pressed: bool, x: int, y: int) -> None:
        if self.lab_open and self.lab_mouse(button, pressed, x, y):
            return
        if self._ctrl():
            super().on_mouse(button, pressed, *self._program_xy(x, y))
            return
        if button in (3, 4):
            if pressed:
                self.zoom_by(0.9 if button == 3 else 1 / 0.9)
            return
        if not pressed:
            self._drag = None
            if button == 0 and self._click is not None:
                self._deliver_click(*self._click)
            self._click = None
            return
        shift = self.window.modifiers[0]
        self._click = (x, y) if button == 0 and not shift else None
        mode = {0: "pan" if shift else "orbit", 1: "zoom", 2: "pan"}[button]
        self._drag = (mode, x, y)
        self._drag_start_rotation = self.rotation.copy()
        self._drag_start_pan = self.pan.copy()
        self._drag_start_zoom = self.zoom

    def on_motion(self, x: int, y: int, dragging: bool) -> None:
        if self.lab_open and self.lab_motion(x, y, dragging):
            return
        if self._drag is None or not dragging:
            if self._ctrl() or self._drag is None:
                super().on_motion(*self._program_xy(x, y), dragging)
            return
        mode, x0, y0 = self._drag
        if self._click is not None and max(abs(x - x0), abs(y - y0)) < 3:
            return  # not a drag yet: it may still be a click
        self._click = None
        _, _, rw, rh = self.rect
        if mode == "orbit":
            ox, oy = self._program_xy(x0, y0)
            nx, ny = self._program_xy(x, y)
            q = arcball_quaternion(sphere_point(ox, oy, rw, rh), sphere_point(nx, ny, rw, rh))
            # the drag's turn applies after the turn the drag started from
            self.rotation = pyrr.quaternion.normalize(pyrr.quaternion.cross(q, self._drag_start_rotation))
        elif mode == "pan":
            distance = float(np.linalg.norm(self.pivot)) * self.zoom if self.pivot is not None else 1.0
            per_pixel = 2.0 * max(distance, 1e-3) / rh * math.tan(math.radians(22.5))
            self.pan = self._drag_start_pan + np.array([(x - x0) * per_pixel, (y0 - y) * per_pixel, 0.0])
        else:
            self.zoom = self._drag_start_zoom * math.exp((y - y0) / 200.0)
        self.apply_view()

    def _deliver_click(self, x: int, y: int) -> None:
        """A click without a drag: the program's mouse callback gets it; report its picks."""
        modes = self.context.tracker.render_modes
        seen: list[list] = []
        modes.on_select_end = seen.append
        px, py = self._program_xy(x, y)
        try:
            super().on_mouse(0, True, px, py)
            super().on_mouse(0, False, px, py)
        finally:
            modes.on_select_end = None
        print(pick_report(px, py, seen), flush=True)

    def zoom_by(self, factor: float) -> None:
        self.zoom = min(max(self.zoom * factor, 0.02), 50.0)
        self.apply_view()


    # -- the lighting lab (glfixed.lab) --------------------------------------------------------
    def toggle_lab(self) -> None:
        """F2: open or close the lab.  Closed, nothing of it runs in a frame."""
        from glfixed.lab.controls import LabControls
        from glfixed.lab.frames import CommandLog
        from glfixed.lab.panel import LabPanel, panel_problem

        if self.lab_open:
            self.lab_open = False
            if self.lab_log is not None:
                self.context.backend = self.lab_log.inner
                self.lab_log = None
        else:
            problem = panel_problem()
            if problem:
                print(f"{problem}; `glfixed explain TARGET --pixel X Y` explains a pixel without it", flush=True)
                return
            if self.lab_controls is None:
                self.lab_controls = LabControls(lambda: self.context.tracker, self._lab_changed)
            if self.lab is None:
                self.lab = LabPanel(self.window, self.lab_controls)
            self.lab_log = CommandLog(self.context)
            self.lab_open = True
        # the window reports a new size only once the window system has applied it
        before = self._asked_size[0] if self._asked_size is not None else tuple(self.window.size)
        w, h = before
        w = w + LAB_PANEL_SPACE if self.lab_open else max(1, w - LAB_PANEL_SPACE)
        self.window.size = (w, h)
        self._asked_size = ((w, h), before, time.monotonic())
        self._layout(w, h)
        print(f"lab: {'open' if self.lab_open else 'closed'}", flush=True)
        self.session.redisplay = True

    def _lab_changed(self) -> None:
        self.session.redisplay = True

    def frame(self, session, frame) -> None:
        if self.lab_log is not None:
            self.lab_log.start()
        super().frame(session, frame)

    def lab_present(self) -> None:
        """Keep the shown frame's commands, place the markers, draw the panel."""
        if self.lab_log.commands:
            self.lab_commands = list(self.lab_log.commands)
        self.lab.markers = self.lab_markers()
        self.lab.draw(self.window.size)

    def poll(self) -> None:
        super().poll()
        if self.lab_open and self.lab.dirty and self.window is not None and not self.window.closing:
            # the panel changed (hover, a click in progress): show it again over the same picture
            self.window.present(self.context.backend.displayed_framebuffer(), self.rect)
            self.lab_present()
            self.show_with_menus()

    def _lab_placement(self):
        from glfixed.lab.markers import Markers

        draws = [c for c in self.lab_commands if isinstance(c, Draw)]
        if not draws:
            return None
        last = draws[-1]
        _, _, w, h = self.rect
        return Markers(last.projection, last.state.viewport, h, eye_centroid(draws), 0.35 * min(w, h))

    def lab_markers(self) -> list[tuple[int, float, float, bool]]:
        """(light, x, y, facing) in window pixels for each enabled light."""
        placement = self._lab_placement()
        if placement is None:
            return []
        ox, oy = self.menu_origin()
        out = []
        for i, light in enumerate(self.lab_controls.effective().lights):
            if light.enabled:
                spot = placement.place(light.position)
                if spot is not None:
                    out.append((i, spot[0] + ox, spot[1] + oy, spot[2]))
        return out

    def lab_mouse(self, button: int, pressed: bool, x: int, y: int) -> bool:
        """The lab's share of a button event: the panel's, a marker drag, a click to inspect."""
        if self.lab.mouse_button(button, pressed, x, y):
            return True
        if button != 0 or self._ctrl():
            return False
        from glfixed.lab.panel import MARKER_RADIUS

        if pressed:
            self._lab_press = (x, y)
            for index, mx, my, _ in self.lab.markers:
                if (mx - x) ** 2 + (my - y) ** 2 <= (MARKER_RADIUS + 3) ** 2:
                    self._light_drag = index
                    return True
            return False
        if self._light_drag is not None:
            self._light_drag = None
            return True
        press, self._lab_press = self._lab_press, None
        if press is not None and abs(press[0] - x) <= 2 and abs(press[1] - y) <= 2:
            self.inspect(*self._program_xy(x, y))
        return False

    def lab_motion(self, x: int, y: int, dragging: bool) -> bool:
        if self.lab.mouse_motion(x, y):
            return True
        if self._light_drag is None or not dragging:
            return False
        placement = self._lab_placement()
        if placement is not None:
            px, py = self._program_xy(x, y)
            light = self.lab_controls.effective().lights[self._light_drag]
            self.lab_controls.set_light(self._light_drag, position=placement.drag(light.position, px, py))
        return True

    def close(self) -> None:
        if self.lab is not None:
            self.lab.release()
            self.lab = None
        super().close()

    def inspect(self, x: int, y: int):
        """Explain the shown picture's pixel (x, y) (origin top left): printed, and shown in the panel."""
        from glfixed.frame import FRONT
        from glfixed.lab.inspector import explain_pixel
        from glfixed.lab.report import format_explanation

        w, h = self.size
        if not (0 <= x < w and 0 <= y < h):
            return None
        shown = self.context.read_color(FRONT)[h - 1 - y, x]
        explanation = explain_pixel(self.lab_commands, w, h, x, y, self.context.config, shown=shown)
        print(format_explanation(explanation, self.name), flush=True)
        if self.lab is not None:
            ox, oy = self.menu_origin()
            self.lab.explanation, self.lab.probe = explanation, (x + ox, y + oy)
            self.lab.dirty = True
        return explanation


def pick_report(x: int, y: int, selections: list[list]) -> str:
    """What a click picked: the hit records of the program's last GL_SELECT pass, nearest first."""
    if not selections:
        return f"pick at ({x}, {y}): the program made no selection (GL_SELECT) for this click"
    records = sorted(selections[-1], key=lambda r: r[0])
    if not records:
        return f"pick at ({x}, {y}): nothing"
    scale = float(2**32 - 1)
    hits = "; ".join(f"names {list(names)} z {zmin / scale:.4f}-{zmax / scale:.4f}" for zmin, zmax, names in records)
    return f"pick at ({x}, {y}): {len(records)} hit{'s' if len(records) > 1 else ''}, nearest first: {hits}"


# -- running a target ---------------------------------------------------------------------------


def resolve_target(target: str) -> Path:
    """A file path, or an example's name (``ex7_6`` -> examples/ex7_6_*.py)."""
    path = Path(target)
    if path.is_file():
        return path
    for folder in (Path("examples"), Path(__file__).resolve().parents[2] / "examples"):
        matches = sorted(folder.glob(f"{target}*.py")) if folder.is_dir() else []
        if matches:
            return matches[0]
    raise FileNotFoundError(f"glfixed view: no such file or example: {target}")


def _run_scene(namespace: dict, name: str) -> None:
    draw = namespace.get("draw")
    if not callable(draw):
        raise SystemExit(f"glfixed view: {name} neither runs glutMainLoop nor defines draw()")
    width, height = namespace.get("SIZE", (640, 480))
    glut.glutInit()
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGBA | glut.GLUT_DEPTH)
    glut.glutInitWindowSize(int(width), int(height))
    glut.glutCreateWindow(name)
    if callable(namespace.get("init")):
        namespace["init"]()

    def display() -> None:
        draw()
        glut.glutSwapBuffers()

    glut.glutDisplayFunc(display)
    if callable(namespace.get("reshape")):
        glut.glutReshapeFunc(namespace["reshape"])
    glut.glutMainLoop()


def view(target: str, *, pivot=None, pass_keys: str = "", out: str | Path = ".") -> None:
    """Run ``target`` (a GLUT program or scene script) in the viewer's window."""
    path = resolve_target(target)
    name = path.stem
    host = ViewerHost(name, Path(out), pivot=pivot, pass_keys=pass_keys)
    saved_factory, saved_argv = glut.host_factory, sys.argv[:]
    glut.host_factory = lambda: host
    sys.argv = [str(path)]
    sys.path.insert(0, str(path.parent.resolve()))
    try:
        if "glutMainLoop" in path.read_text(encoding="utf-8", errors="replace"):
            runpy.run_path(str(path), run_name="__main__")
        else:
            _run_scene(runpy.run_path(str(path), run_name="__glfixed_view__"), name)
    finally:
        glut.host_factory = saved_factory
        sys.argv = saved_argv
