"""glFog* (GL 2.1 section 3.10): the fog mode, density, start, end and colour."""

from __future__ import annotations

import numpy as np

from glfixed.constants import *  # noqa: F403
from glfixed.errors import GLError
from glfixed.gl._current import outside_begin_end, tracker
from glfixed.tracker.vertices import normalized_integers

__all__ = ["glFogf", "glFogfv", "glFogi", "glFogiv"]


def _scalar(pname: int, param) -> tuple[float]:
    # glFogf/glFogi take single-valued parameters only (glFog.xml)
    if pname == GL_FOG_COLOR:
        raise GLError(GL_INVALID_ENUM, "glFogf/glFogi: GL_FOG_COLOR needs glFogfv/glFogiv")
    return (float(param),)


@outside_begin_end
def glFogf(pname: int, param: float) -> None:
    tracker().set_fog(pname, _scalar(pname, param))


@outside_begin_end
def glFogi(pname: int, param: int) -> None:
    tracker().set_fog(pname, _scalar(pname, param))


@outside_begin_end
def glFogfv(pname: int, params) -> None:
    tracker().set_fog(pname, np.asarray(params, dtype=np.float64).reshape(-1))


@outside_begin_end
def glFogiv(pname: int, params) -> None:
    """Integer colours map linearly to [-1, 1], like every GL colour; other values convert directly."""
    values = np.asarray(params).reshape(-1)
    if pname == GL_FOG_COLOR:
        values = normalized_integers(values.astype(np.int64).clip(-(2**31), 2**31 - 1).astype(np.int32), np.int32)
    tracker().set_fog(pname, np.asarray(values, dtype=np.float64))
