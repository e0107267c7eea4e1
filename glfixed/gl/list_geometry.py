"""The glBegin/glEnd groups of a display list, drawn as one cached shape.

A list that holds the textbook's ``createSphere`` replays thousands of
``glNormal3f``/``glVertex3f`` calls at every ``glCallList``, each one Python.
At the list's second glCallList (a list compiled anew for every call is left
as it is) each run of groups made only of vertices, normals, texture
coordinates and colours becomes one call that draws them through the path
GLU's shapes take (:meth:`~glfixed.tracker.state.Tracker.draw_primitives`),
whose assembly and upload are kept while the current values they take stay
the same: as Mesa's lists keep their vertices in buffers.

The run draws what its calls draw.  Each vertex gets the normal, texture
coordinates and colour GL's current-value rules give it: the run's own last
ones, or, where none came before in the run, the current ones at the call (a
group that mixes the two replays as recorded).  After the run the current
values are its last ones.  A colour is only a vertex attribute here: with
GL_COLOR_MATERIAL the shader takes the tracked material from it, and the
tracker writes the current colour into the material when GL reads it, as for
immediate mode.  Any other call ends a run and replays as recorded (edge
flags, materials, evaluators, a glBegin whose glEnd is in another list), as
does a run called between glBegin and glEnd, so that its glBegin reports GL's
error.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from numbers import Real

import numpy as np

from glfixed.gl import vertices
from glfixed.gl._current import gl_command, tracker
from glfixed.shapes import Primitive
from glfixed.tracker.assembly import VERTICES_PER_PRIMITIVE
from glfixed.tracker.state import ShapeCache

Call = tuple  # (command, args, kwargs), as display lists record them


def _forms(base: str, counts: tuple[int, ...], suffixes: str) -> dict[object, tuple[int, bool]]:
    """The recorded command objects of ``base``'s forms -> (components, takes a sequence)."""
    forms = {}
    for n in counts:
        for suffix in suffixes:
            for vector in (False, True):
                command = getattr(vertices, f"{base}{n}{suffix}{'v' if vector else ''}", None)
                if command is not None:
                    forms[command] = (n, vector)
    return forms


_VERTEX = _forms("glVertex", (2, 3, 4), "fdis")
_NORMAL = _forms("glNormal", (3,), "fd")  # integer normals map to [-1, 1]: not these
_TEXCOORD = _forms("glTexCoord", (1, 2, 3, 4), "fdis")
_COLOR = _forms("glColor", (3, 4), "fd")
_COLOR_UB = {getattr(vertices, f"glColor{n}ub{'v' if vector else ''}"): (n, vector)
             for n in (3, 4) for vector in (False, True)}


def _values(args: tuple, kwargs: dict, n: int, vector: bool) -> tuple[float, ...] | None:
    """The call's ``n`` numbers as floats, or None where they are not plain numbers."""
    if kwargs:
        return None
    if vector:
        if len(args) != 1 or not isinstance(args[0], (tuple, list, np.ndarray)):
            return None
        args = tuple(np.asarray(args[0]).reshape(-1)) if isinstance(args[0], np.ndarray) else tuple(args[0])
    if len(args) != n or not all(isinstance(a, (Real, np.number)) and not isinstance(a, bool) for a in args):
        return None
    return tuple(float(a) for a in args)


@dataclass(frozen=True, eq=False)
class Geometry:
    """A run of glBegin/glEnd groups, as shape primitives and as the calls they came from."""

    primitives: tuple[Primitive, ...]
    calls: tuple[Call, ...]
    #: what the run leaves current, by attribute (None: unchanged)
    last: dict[str, tuple[float, ...] | None]
    #: its assembly and upload key for the current values it was drawn with, kept with the list
    cache: ShapeCache = field(default_factory=ShapeCache)


@gl_command
def _draw_geometry(geometry: Geometry) -> None:
    """A list's run of groups: one shape draw, or its own calls between glBegin and glEnd."""
    t = tracker()
    if t.vertices.mode is not None:
        for command, args, kwargs in geometry.calls:
            command(*args, **kwargs)
        return
    t.draw_primitives(geometry.primitives, geometry.cache)
    v = t.vertices
    for attribute, value in geometry.last.items():
        if value is not None:
            setattr(v, attribute, value)


class _Group:
    """One glBegin ... glEnd being read: its vertices, and each one's normal, texture
    coordinates and colour (None: the current one at the call, not known yet)."""

    def __init__(self, mode: int, current: dict[str, tuple | None]) -> None:
        self.mode = mode
        self.current = dict(current)
        self.positions: list[tuple[float, float, float]] = []
        self.values: dict[str, list] = {attribute: [] for attribute in _ATTRIBUTES}
        self.plain = True  # only calls this module can draw

    def read(self, command, args: tuple, kwargs: dict) -> None:
        if command in _VERTEX:
            xyzw = _values(args, kwargs, *_VERTEX[command])
            if xyzw is None or (len(xyzw) == 4 and xyzw[3] != 1.0):
                self.plain = False
                return
            self.positions.append((xyzw + (0.0,))[:3])
            for attribute, values in self.values.items():
                values.append(self.current[attribute])
            return
        attribute, value = _current_value(command, args, kwargs)
        if attribute is None or value is None:
            self.plain = False
        else:
            self.current[attribute] = value

    def primitive(self) -> Primitive | None:
        """The group as a shape primitive; None where its vertices mix known and current values."""
        columns = {attribute: _column(self.values[attribute], width) for attribute, width in _ATTRIBUTES.items()}
        if any(c is False for c in columns.values()):
            return None
        position = np.array(self.positions, dtype=np.float32).reshape(-1, 3)
        for a in (position, *columns.values()):
            if a is not None:
                a.flags.writeable = False
        return Primitive(self.mode, position, columns["normal"], columns["texcoord"], columns["color"])


#: the current values a run gives its vertices, and the columns a shape keeps of each
_ATTRIBUTES = {"normal": 3, "texcoord": 2, "color": 4}


def _current_value(command, args: tuple, kwargs: dict) -> tuple[str | None, tuple | None]:
    """(the attribute, its new current value) a glNormal, glTexCoord or glColor call sets
    (the value None where this module cannot keep it); (None, None) for other commands."""
    if command in _NORMAL:
        return "normal", _values(args, kwargs, *_NORMAL[command])
    if command in _TEXCOORD:
        return "texcoord", _texcoord(args, kwargs, *_TEXCOORD[command])
    if command in _COLOR:
        rgba = _values(args, kwargs, *_COLOR[command])
        return "color", None if rgba is None else (rgba + (1.0,))[:4]
    if command in _COLOR_UB:
        n, vector = _COLOR_UB[command]
        if kwargs or (vector and (len(args) != 1 or not isinstance(args[0], (tuple, list, bytes)))):
            return "color", None
        values = tuple(args[0]) if vector else args
        if len(values) != n or not all(isinstance(x, int) and not isinstance(x, bool) for x in values):
            return "color", None
        return "color", vertices.ubyte_color(*values)
    return None, None


def _texcoord(args: tuple, kwargs: dict, n: int, vector: bool) -> tuple[float, float, float, float] | None:
    """glTexCoord's (s, t, r, q); None unless r = 0 and q = 1 (a shape keeps s and t only)."""
    values = _values(args, kwargs, n, vector)
    if values is None:
        return None
    strq = (values + (0.0, 0.0, 1.0)[n - 1:])[:4] if n < 4 else values
    return strq if strq[2:] == (0.0, 1.0) else None


def _column(values: list, width: int):
    """(n, width) float32 of the vertices' values; None when every one is the current
    value; False when some are and some are not."""
    unknown = sum(v is None for v in values)
    if unknown == len(values):
        return None
    if unknown:
        return False
    return np.array([v[:width] for v in values], dtype=np.float32).reshape(-1, width)


class _Run:
    """Consecutive groups of one kind (points, lines or triangles) with the calls between them."""

    def __init__(self) -> None:
        self.calls: list[Call] = []
        self.primitives: list[Primitive] = []
        self.kind: int | None = None
        #: the last value the run gave each attribute (None: none yet)
        self.current: dict[str, tuple | None] = dict.fromkeys(_ATTRIBUTES)

    def end(self, out: list[Call]) -> None:
        if self.primitives:
            out.append((_draw_geometry, (Geometry(tuple(self.primitives), tuple(self.calls), self.current),), {}))
        else:
            out.extend(self.calls)
        self.__init__()


def compile_calls(calls: list[Call]) -> list[Call]:
    """A list's recorded calls with each run of plain glBegin/glEnd groups made one call."""
    out: list[Call] = []
    run = _Run()
    group: _Group | None = None
    group_calls: list[Call] = []
    for call in calls:
        command, args, kwargs = call
        if group is not None:
            group_calls.append(call)
            if command is vertices.glEnd and not args and not kwargs:
                primitive = group.primitive() if group.plain else None
                if primitive is None:
                    run.end(out)
                    out.extend(group_calls)
                else:
                    run.calls.extend(group_calls)
                    if len(primitive.position):
                        run.primitives.append(primitive)
                    run.current = group.current
                group = None
            else:
                group.read(command, args, kwargs)
            continue
        mode = args[0] if command is vertices.glBegin and len(args) == 1 and not kwargs else None
        if isinstance(mode, (int, np.integer)) and int(mode) in VERTICES_PER_PRIMITIVE:
            kind = VERTICES_PER_PRIMITIVE[int(mode)]
            if run.kind not in (None, kind):
                run.end(out)
            run.kind = kind
            group, group_calls = _Group(int(mode), run.current), [call]
            continue
        attribute, value = _current_value(command, args, kwargs)
        if value is not None:
            run.calls.append(call)
            run.current[attribute] = value
        else:
            run.end(out)
            out.append(call)
    run.end(out)
    out.extend(group_calls if group is not None else ())  # a glBegin whose glEnd is not in this list
    return out
