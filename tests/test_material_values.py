"""The forms a glMaterialfv/glLightfv colour comes in (tuples and lists of four values
take a path without numpy): each read back by glGetMaterialfv/glGetLightfv as the
values given, by hand."""

from __future__ import annotations

import numpy as np
import pytest

import glfixed
from glfixed.gl import *  # noqa: F403


@pytest.fixture
def ctx():
    context = glfixed.create_context(8, 8, backend="cpu")
    yield context
    context.release()


@pytest.mark.parametrize("given, expected", [
    ((0.25, 0.5, 0.75, 0.125), (0.25, 0.5, 0.75, 0.125)),
    ([0.25, 0.5, 0.75, 0.125, 9.0], (0.25, 0.5, 0.75, 0.125)),  # the first four
    ((1, 0, 1, 0), (1.0, 0.0, 1.0, 0.0)),  # integers as floats (the f form)
    ((0.25, 0.5, 0.75), (0.25, 0.5, 0.75, 1.0)),  # three values: opaque (README, Known limits)
    (((0.25, 0.5), (0.75, 0.125)), (0.25, 0.5, 0.75, 0.125)),  # nested: flattened
    ([(0.25, 0.5), (0.75, 0.125), (2.0, 2.0), (3.0, 3.0)], (0.25, 0.5, 0.75, 0.125)),  # four nested
    (np.array([0.25, 0.5, 0.75, 0.125]), (0.25, 0.5, 0.75, 0.125)),
])
def test_colour_forms(ctx, given, expected):
    glMaterialfv(GL_FRONT, GL_DIFFUSE, given)
    glLightfv(GL_LIGHT1, GL_SPECULAR, given)
    assert glGetError() == GL_NO_ERROR
    assert tuple(float(v) for v in glGetMaterialfv(GL_FRONT, GL_DIFFUSE)) == pytest.approx(expected, abs=0)
    assert tuple(float(v) for v in glGetLightfv(GL_LIGHT1, GL_SPECULAR)) == pytest.approx(expected, abs=0)


def test_too_few_values_is_invalid_value_and_changes_nothing(ctx):
    before = tuple(glGetMaterialfv(GL_FRONT, GL_DIFFUSE))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5))
    assert glGetError() == GL_INVALID_VALUE
    assert tuple(glGetMaterialfv(GL_FRONT, GL_DIFFUSE)) == before
