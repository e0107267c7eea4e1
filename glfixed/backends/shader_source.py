"""Loading GLSL sources from ``shaders/``: an ``#include "file.glsl"`` step and
``#define`` injection, so one source yields every program variant."""

from __future__ import annotations

import re
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path

GLSL_VERSION = "#version 330 core"

_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')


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
    lines.append(expand_includes(name, directory))
    return "\n".join(lines) + "\n"
