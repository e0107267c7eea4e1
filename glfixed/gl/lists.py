"""Display lists: glNewList, glEndList, glCallList(s), glGenLists, glDeleteLists, glIsList."""

from __future__ import annotations

import numpy as np

from glfixed.constants import (
    GL_2_BYTES, GL_3_BYTES, GL_4_BYTES, GL_BYTE, GL_FLOAT, GL_INT, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_SHORT,
    GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT,
)
from glfixed.errors import GLError
from glfixed.gl._current import gl_command, outside_begin_end, tracker
from glfixed.gl.list_geometry import compile_calls
from glfixed.tracker.display_lists import MAX_LIST_NESTING

__all__ = [
    "glNewList", "glEndList", "glCallList", "glCallLists",
    "glGenLists", "glDeleteLists", "glIsList", "glListBase",
]

#: glCallLists' name types (GL 2.1 section 5.4): the integer and float ones, and bytes per name
_BYTE_NAMES = {GL_2_BYTES: 2, GL_3_BYTES: 3, GL_4_BYTES: 4}
_NAME_TYPES = {GL_FLOAT: np.float32, GL_BYTE: np.int8, GL_UNSIGNED_BYTE: np.uint8, GL_SHORT: np.int16,
               GL_UNSIGNED_SHORT: np.uint16, GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32}


@outside_begin_end
def glGenLists(range: int) -> int:  # noqa: A002 (GL's parameter name)
    """The first of ``range`` new consecutive list names (0 when ``range`` is 0)."""
    return tracker().lists.gen(int(range))


@outside_begin_end
def glDeleteLists(list: int, range: int) -> None:  # noqa: A002
    tracker().lists.delete(int(list), int(range))


@outside_begin_end
def glIsList(list: int) -> bool:  # noqa: A002
    return tracker().lists.is_list(int(list))


@outside_begin_end
def glNewList(list: int, mode: int) -> None:  # noqa: A002
    """Start recording list ``list``: GL_COMPILE (record only) or GL_COMPILE_AND_EXECUTE."""
    tracker().lists.begin(int(list), int(mode))


@outside_begin_end
def glEndList() -> None:
    tracker().lists.end()


@outside_begin_end
def glListBase(base: int) -> None:
    tracker().lists.base = int(base)


def _run(name: int) -> None:
    lists = tracker().lists
    if lists.depth >= MAX_LIST_NESTING:
        return  # GL ignores calls nested deeper than GL_MAX_LIST_NESTING
    lists.depth += 1
    try:
        # from its second call, a list's runs of plain glBegin/glEnd groups are kept as
        # shapes (:mod:`glfixed.gl.list_geometry`)
        for command, args, kwargs in lists.calls(name, compile_calls):
            command(*args, **kwargs)
    finally:
        lists.depth -= 1


@gl_command
def glCallList(list: int) -> None:  # noqa: A002
    """Run the commands of list ``list``, each with the state current now.

    List 0 is GL_INVALID_VALUE (GL 3.x's rule, which Mesa applies; GL 2.1 is silent),
    except from inside a list being replayed, where Mesa skips it silently.
    """
    if int(list) == 0 and tracker().lists.depth == 0:
        raise GLError(GL_INVALID_VALUE, "glCallList(0): list 0 does not exist")
    _run(int(list))


@gl_command
def glCallLists(n, type: int | None = None, lists=None) -> None:  # noqa: A002
    """Run ``n`` lists whose names (plus glListBase) are in ``lists`` of ``type``.

    PyOpenGL's one-argument form ``glCallLists(names)`` takes bytes as GL_UNSIGNED_BYTE
    names and anything else as GL_UNSIGNED_INT names, all of them."""
    if type is None and lists is None:
        lists = n
        type = GL_UNSIGNED_BYTE if isinstance(lists, (bytes, bytearray)) else GL_UNSIGNED_INT
        n = len(lists) if isinstance(lists, (bytes, bytearray)) else np.asarray(lists).size
    if type not in _NAME_TYPES and type not in _BYTE_NAMES:  # before n, in Mesa's order
        raise GLError(GL_INVALID_ENUM, f"glCallLists: type {int(type):#x}")
    if int(n) < 0:
        raise GLError(GL_INVALID_VALUE, f"glCallLists: n = {int(n)} is negative")
    if type in _BYTE_NAMES:  # GL_2_BYTES ... GL_4_BYTES: big-endian unsigned bytes per name
        width = _BYTE_NAMES[type]
        raw = np.frombuffer(bytes(lists), np.uint8) if isinstance(lists, (bytes, bytearray)) else \
            np.asarray(lists).reshape(-1).astype(np.uint8)
        groups = raw[: len(raw) // width * width].reshape(-1, width).astype(np.int64)
        names = groups @ (256 ** np.arange(width - 1, -1, -1))
    elif isinstance(lists, (bytes, bytearray)):
        names = np.frombuffer(bytes(lists), dtype=_NAME_TYPES[type])
    else:
        names = np.asarray(lists).reshape(-1).astype(_NAME_TYPES[type])
    if type == GL_FLOAT:
        names = np.trunc(np.nan_to_num(names)).astype(np.int64)  # float names truncate, as C converts them
    base = tracker().lists.base
    for name in names[: int(n)]:
        _run(base + int(name))
