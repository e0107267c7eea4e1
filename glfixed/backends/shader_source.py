"""Loading GLSL sources from ``shaders/``: an ``#include "file.glsl"`` step, a
per-texture-unit repetition step and ``#define`` injection, so one source yields every
program variant.

Lines between ``// @for_each_unit`` and ``// @end_for_each_unit`` are written once per
texture unit (0 .. ``TEXTURE_UNITS`` - 1) with every ``@`` replaced by the unit number
(GLSL's preprocessor cannot paste tokens), so ``U@_TARGET`` reads ``U3_TARGET`` in
unit 3's copy."""

from __future__ import annotations

import re
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path

GLSL_VERSION = "#version 330 core"

_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
_UNIT_BEGIN, _UNIT_END = "// @for_each_unit", "// @end_for_each_unit"
#: the texture units the shaders are written for (GL_MAX_TEXTURE_UNITS)
TEXTURE_UNITS = 8


def shader_dir() -> Path:
    """The directory holding the ``.glsl`` files.

    Installed packages carry them as ``glfixed/shaders``; a source checkout has
    them in the repository's top-level ``shaders/`` next to the package.
    """
    package = Path(__file__).resolve().parent.parent  # the glfixed package directory
    for candidate in (package / "shaders", package.parent / "shaders"):
        if candidate.is_dir() and any(candidate.glob("*.glsl")):
            return candidate
    raise FileNotFoundError(
        f"glfixed's GLSL shaders were not found in {package / 'shaders'} or "
        f"{package.parent / 'shaders'}; reinstall glfixed (pip install glfixed) "
        "so that its package data is present"
    )


@lru_cache(maxsize=None)
def _read(path: Path) -> str:
    return path.read_text(encoding="utf-8")


def expand_includes(name: str, directory: Path | None = None, _stack: tuple[str, ...] = ()) -> str:
    """The text of ``name`` with every ``#include "x.glsl"`` line replaced by
    that file's (recursively expanded) text.  Each file is included once."""
    directory = directory or shader_dir()
    return _expand(name, directory, _stack, set())


def _expand(name: str, directory: Path, stack: tuple[str, ...], seen: set[str]) -> str:
    if name in stack:
        raise ValueError(f"shader include cycle: {' -> '.join(stack + (name,))}")
    path = directory / name
    if not path.is_file():
        raise FileNotFoundError(f"shader source {path} does not exist")
    seen.add(name)
    out: list[str] = []
    for lineno, line in enumerate(_read(path).splitlines(), start=1):
        match = _INCLUDE.match(line)
        if match:
            child = match.group(1)
            if child not in seen:
                out.append(_expand(child, directory, stack + (name,), seen))
            # restore line numbers of the including file for compiler messages
            out.append(f"#line {lineno + 1}")
        else:
            out.append(line)
    return "\n".join(out)


def format_define(key: str, value: object) -> str:
    """``#define key value``; booleans become 1/0, None a bare ``#define key``."""
    if value is None:
        return f"#define {key}"
    if isinstance(value, bool):
        value = int(value)
    return f"#define {key} {value}"


def build_source(name: str, stage: str, defines: Mapping[str, object] | None = None,
                 directory: Path | None = None) -> str:
    """A complete shader for ``stage`` ("VERTEX_SHADER" or "FRAGMENT_SHADER"):
    the ``#version`` line, the stage define, ``defines``, then the expanded file."""
    lines = [GLSL_VERSION, format_define(stage, None)]
    lines += [format_define(k, v) for k, v in (defines or {}).items()]
    lines.append("#line 1")
    lines.append(expand_units(expand_includes(name, directory)))
    return "\n".join(lines) + "\n"


def expand_units(text: str, units: int = TEXTURE_UNITS) -> str:
    """Repeat each ``@for_each_unit`` block once per texture unit, ``@`` -> the unit."""
    out: list[str] = []
    block: list[str] | None = None
    for line in text.split("\n"):
        stripped = line.strip()
        if stripped == _UNIT_BEGIN:
            if block is not None:
                raise ValueError("nested @for_each_unit blocks")
            block = []
        elif stripped == _UNIT_END:
            if block is None:
                raise ValueError("@end_for_each_unit without @for_each_unit")
            out += [b.replace("@", str(unit)) for unit in range(units) for b in block]
            block = None
        elif block is not None:
            block.append(line)
        else:
            out.append(line)
    if block is not None:
        raise ValueError("@for_each_unit without @end_for_each_unit")
    return "\n".join(out)
