"""Randomised differential test: random valid lighting states, drawn through
``glfixed.gl`` on the GPU backend, the CPU reference and (where Mesa can draw
the state exactly) Mesa's fixed function, and compared with the corpus'
tolerances (tests/test_corpus.py).

Reproducible: the cases come from ``random.Random(seed)`` with the seed from
``GLFIXED_DIFF_SEED`` (default below) and the count from ``GLFIXED_DIFF_CASES``
(default 200), so CI always runs the same states.  Set ``GLFIXED_DIFF_SEED`` to
explore others; a failure names its seed and case.

A failing case is shrunk before it is reported: lights, flags and parameters
are put back to GL's defaults one at a time while the same comparison still
fails, and the smallest such state is printed as a Python dict (``apply``
turns it back into GL calls) with its images written to the diff dir.
"""

from __future__ import annotations

import os
import pprint
import random
from typing import Any

import pytest

from glfixed.gl import *  # noqa: F403
from glfixed.glu import gluDeleteQuadric, gluNewQuadric, gluSphere
from glfixed.testing import compare_images, write_diff_images

SEED = int(os.environ.get("GLFIXED_DIFF_SEED", "20240607"))
CASES = int(os.environ.get("GLFIXED_DIFF_CASES", "200"))
SIZE = 48
EXTENT = 1.6  # ortho half-width
DEPTH = 4.0  # the objects' eye-space depth

State = dict[str, Any]

# -- random valid states -----------------------------------------------------------------


def _color(rng: random.Random, alpha: float = 1.0) -> tuple[float, ...]:
    return (round(rng.random(), 3), round(rng.random(), 3), round(rng.random(), 3), alpha)


def _random_light(rng: random.Random) -> dict[str, Any]:
    kind = rng.choice(["directional", "positional", "spot", "spot_directional"])
    li: dict[str, Any] = {"ambient": _color(rng) if rng.random() < 0.4 else None,
                          "diffuse": _color(rng), "specular": _color(rng) if rng.random() < 0.7 else None}
    if kind in ("directional", "spot_directional"):
        d = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.3, 1)]
        li["position"] = (round(d[0], 3), round(d[1], 3), round(d[2], 3), 0.0)
    else:
        w = rng.choice([1.0, 1.0, 1.0, 2.0, 0.5])
        # outside the objects (z in [-4.8, -3.2]) and not too close to them
        p = (rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.4, 1.0))
        li["position"] = tuple(round(c * w, 3) for c in p) + (w,)
        if rng.random() < 0.6:
            # kc > 0 keeps the denominator away from 0 at any distance
            li["kc"] = round(rng.uniform(0.2, 2.0), 3)
            li["kl"] = round(rng.uniform(0.0, 1.0), 3) if rng.random() < 0.6 else 0.0
            li["kq"] = round(rng.uniform(0.0, 0.5), 3) if rng.random() < 0.6 else 0.0
    if kind.startswith("spot"):
        target = (rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), -DEPTH)
        if kind == "spot":
            pos = [c / li["position"][3] for c in li["position"][:3]]
            d = [t - p for t, p in zip(target, pos)]
        else:
            d = [-c for c in li["position"][:3]]
        li["spot_direction"] = tuple(round(c + rng.uniform(-0.2, 0.2), 3) for c in d)
        li["spot_cutoff"] = round(rng.uniform(5.0, 90.0), 2)
        li["spot_exponent"] = round(rng.uniform(0.0, 128.0), 2) if rng.random() < 0.7 else 0.0
    return {k: v for k, v in li.items() if v is not None}


def _random_material(rng: random.Random) -> dict[str, Any]:
    m = {"ambient": _color(rng), "diffuse": _color(rng, round(rng.uniform(0.25, 1.0), 3)),
         "specular": _color(rng), "emission": _color(rng) if rng.random() < 0.3 else None,
         "shininess": 0.0 if rng.random() < 0.15 else round(rng.uniform(0.5, 128.0), 2)}
    return {k: v for k, v in m.items() if v is not None}


def random_state(rng: random.Random) -> State:
    """One valid lighting state, as a plain dict of what differs from GL's defaults."""
    n = rng.randint(0, 8)
    slots = sorted(rng.sample(range(8), n))
    s: State = {"lights": {i: _random_light(rng) for i in slots}}
    if rng.random() < 0.5:
        s["model_ambient"] = _color(rng)
    for flag in ("local_viewer", "two_side", "separate_specular"):
        if rng.random() < 0.3:
            s[flag] = True
    if rng.random() < 0.25:
        s["specular_model"] = "phong_reflection"
    s["shade"] = rng.choice(["smooth", "smooth", "flat", "per_fragment"])
    s["front"] = _random_material(rng)
    if rng.random() < 0.5:
        s["back"] = _random_material(rng)
    if rng.random() < 0.35:
        s["color_material"] = (rng.choice(["FRONT", "BACK", "FRONT_AND_BACK"]),
                               rng.choice(["EMISSION", "AMBIENT", "DIFFUSE", "SPECULAR", "AMBIENT_AND_DIFFUSE"]))
    s["color"] = _color(rng, round(rng.uniform(0.25, 1.0), 3))
    normals = rng.choice(["plain", "normalize", "rescale"])
    if normals == "rescale":
        s["rescale_normal"] = True
        s["scale"] = round(rng.uniform(0.6, 1.6), 3)
    elif normals == "normalize":
        s["normalize"] = True
        s["scale"] = (round(rng.uniform(0.6, 1.2), 3), round(rng.uniform(0.6, 1.2), 3), round(rng.uniform(0.5, 1.5), 3))
    elif rng.random() < 0.3:
        s["scale"] = round(rng.uniform(0.7, 1.4), 3)
    if rng.random() < 0.5:
        s["quad_back_facing"] = True
    return s


# -- the state as GL calls ----------------------------------------------------------------

_LIGHT_PARAMS = {
    "ambient": GL_AMBIENT, "diffuse": GL_DIFFUSE, "specular": GL_SPECULAR, "position": GL_POSITION,
    "spot_direction": GL_SPOT_DIRECTION, "spot_exponent": GL_SPOT_EXPONENT, "spot_cutoff": GL_SPOT_CUTOFF,
    "kc": GL_CONSTANT_ATTENUATION, "kl": GL_LINEAR_ATTENUATION, "kq": GL_QUADRATIC_ATTENUATION,
}
_MATERIAL_PARAMS = {"ambient": GL_AMBIENT, "diffuse": GL_DIFFUSE, "specular": GL_SPECULAR, "emission": GL_EMISSION}
_SHADES = {"smooth": GL_SMOOTH, "flat": GL_FLAT, "per_fragment": GL_PER_FRAGMENT_GLFIXED}
_FACES = {"FRONT": GL_FRONT, "BACK": GL_BACK, "FRONT_AND_BACK": GL_FRONT_AND_BACK}
_CM_MODES = {"EMISSION": GL_EMISSION, "AMBIENT": GL_AMBIENT, "DIFFUSE": GL_DIFFUSE, "SPECULAR": GL_SPECULAR,
             "AMBIENT_AND_DIFFUSE": GL_AMBIENT_AND_DIFFUSE}


def apply(s: State) -> None:
    """Issue the GL calls for state ``s`` and draw the test mesh: gluSphere(0.8, 12, 8)
    (scaled as ``s`` says) and a quad with per-vertex colours, facing the eye or not."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-EXTENT, EXTENT, -EXTENT, EXTENT, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glShadeModel(_SHADES[s.get("shade", "smooth")])
    for i, li in s.get("lights", {}).items():
        glEnable(GL_LIGHT0 + i)
        for key, value in li.items():
            if isinstance(value, tuple):
                glLightfv(GL_LIGHT0 + i, _LIGHT_PARAMS[key], value)
            else:
                glLightf(GL_LIGHT0 + i, _LIGHT_PARAMS[key], value)
    if "model_ambient" in s:
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s["model_ambient"])
    if s.get("local_viewer"):
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    if s.get("two_side"):
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    if s.get("separate_specular"):
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    if s.get("specular_model") == "phong_reflection":
        glLightModeli(GL_LIGHT_MODEL_SPECULAR_GLFIXED, GL_PHONG_REFLECTION_GLFIXED)
    for face, key in ((GL_FRONT if "back" in s else GL_FRONT_AND_BACK, "front"), (GL_BACK, "back")):
        for param, value in s.get(key, {}).items():
            if param == "shininess":
                glMaterialf(face, GL_SHININESS, value)
            else:
                glMaterialfv(face, _MATERIAL_PARAMS[param], value)
    color = s.get("color", (1.0, 1.0, 1.0, 1.0))
    glColor4f(*color)
    if "color_material" in s:
        face, mode = s["color_material"]
        glColorMaterial(_FACES[face], _CM_MODES[mode])
        glEnable(GL_COLOR_MATERIAL)
    if s.get("normalize"):
        glEnable(GL_NORMALIZE)
    if s.get("rescale_normal"):
        glEnable(GL_RESCALE_NORMAL)
    glTranslatef(0.0, 0.0, -DEPTH)
    # the sphere, upper left; the scale changes its normals (the geometry only when not uniform)
    glPushMatrix()
    glTranslatef(-0.55, 0.45, 0.0)
    scale = s.get("scale", 1.0)
    radius = 0.8
    if isinstance(scale, tuple):
        glScalef(*scale)
    else:
        glScalef(scale, scale, scale)
        radius = 0.8 / scale
    quad = gluNewQuadric()
    gluSphere(quad, radius, 12, 8)
    gluDeleteQuadric(quad)
    glPopMatrix()
    # the quad, lower right, tilted; per-vertex colours for colour material
    glPushMatrix()
    glTranslatef(0.7, -0.7, 0.0)
    glRotatef(35.0, 1.0, 1.0, 0.0)
    corners = [(-0.75, -0.75), (0.75, -0.75), (0.75, 0.75), (-0.75, 0.75)]
    if s.get("quad_back_facing"):
        corners.reverse()
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for k, (x, y) in enumerate(corners):
        glColor4f(color[0], (color[1] + 0.3 * k) % 1.0, 1.0 - color[2] * (k % 2), color[3])
        glVertex3f(x, y, 0.0)
    glEnd()
    glPopMatrix()
    error = glGetError()
    assert error == GL_NO_ERROR, f"state {s} is not valid GL: error {error:#x}"


# -- what may be compared with what --------------------------------------------------------


def mesa_exclusion(s: State) -> str | None:
    """Why Mesa's image of ``s`` is not expected to match (None: it is)."""
    if s.get("specular_model") == "phong_reflection":
        return "GL_PHONG_REFLECTION_GLFIXED: no Mesa equivalent"
    if s.get("shade") == "per_fragment":
        return "per-fragment lighting: Mesa lights per vertex"
    materials = [s.get("front", {})] + ([s["back"]] if "back" in s else [])
    if any(m.get("shininess", 0.0) == 0.0 for m in materials):
        for li in s.get("lights", {}).values():
            spot = li.get("spot_cutoff", 180.0) != 180.0
            attenuated = li.get("position", (0, 0, 1, 0))[3] != 0.0 and (
                li.get("kc", 1.0) != 1.0 or li.get("kl", 0.0) != 0.0 or li.get("kq", 0.0) != 0.0)
            if spot or attenuated:
                return "Mesa quirk: shininess 0 with a spot or attenuated light uses (n.L)^(n.L)"
    if s.get("color_material", ("", ""))[0] == "BACK":
        return "Mesa quirk: glColorMaterial(GL_BACK) alone does not track per-vertex colours into the back material"
    return None


def known_bug(s: State) -> str | None:
    """A confirmed, reported glfixed bug the state would hit (see test_corpus.KNOWN_BUGS); none now."""
    return None


# -- comparing, and shrinking a failure ------------------------------------------------------


def _compare(pair: str, ref, gpu):
    uncovered = ~(ref.covered | gpu.covered)
    if pair == "cpu":
        return compare_images(ref.image, gpu.image, atol=2, max_fraction=0.005, mask_edges=True,
                              coverage=(ref.covered, gpu.covered), mask=uncovered)
    return compare_images(ref.image, gpu.image, atol=1, max_fraction=0.001, max_abs=3, mask=uncovered)


class Runner:
    """Draws a state on the backends and says which comparisons fail."""

    def __init__(self, render) -> None:
        self.render = render
        self.skipped: dict[str, int] = {}

    def draw(self, backend: str, s: State):
        return self.render(backend, lambda: apply(s), SIZE, check=lambda states: None)

    def failures(self, s: State, only: str | None = None) -> dict[str, tuple]:
        """{pair: (report, reference image, gpu image)} for the failing comparisons."""
        out = {}
        if known_bug(s):
            self.skipped["known bug"] = self.skipped.get("known bug", 0) + 1
            return out
        gpu = self.draw("egl", s)
        pairs = ["cpu", "legacy"] if only is None else [only]
        for pair in pairs:
            if pair == "legacy":
                reason = mesa_exclusion(s)
                if reason:
                    self.skipped[reason] = self.skipped.get(reason, 0) + 1
                    continue
            ref = self.draw(pair, s)
            report = _compare(pair, ref, gpu)
            if not report.passed:
                out[pair] = (report, ref.image, gpu.image)
        return out


def _simpler(s: State):
    """States one step simpler than ``s`` (one light, flag or parameter back to its default)."""
    for i in list(s.get("lights", {})):
        t = {**s, "lights": {k: v for k, v in s["lights"].items() if k != i}}
        yield t
    for key in [k for k in s if k != "lights"]:
        yield {k: v for k, v in s.items() if k != key}
    for i, li in s.get("lights", {}).items():
        for param in li:
            if param == "spot_direction" and "spot_cutoff" in li:
                continue  # keep a spot a spot until its cutoff goes
            t_li = {k: v for k, v in li.items() if k != param}
            yield {**s, "lights": {**s["lights"], i: t_li}}
    for key in ("front", "back"):
        for param in s.get(key, {}):
            yield {**s, key: {k: v for k, v in s[key].items() if k != param}}


def shrink(runner: Runner, s: State, pair: str) -> State:
    """The smallest state reached by one-step simplifications that still fails ``pair``."""
    progress = True
    while progress:
        progress = False
        for t in _simpler(s):
            if pair == "legacy" and mesa_exclusion(t):
                continue
            if runner.failures(t, only=pair):
                s, progress = t, True
                break
    return s


def test_random_lighting_states_agree(render, glfixed_diff_dir):
    # the three backends must be there; the legacy one may be missing (then only GPU vs CPU)
    runner = Runner(render)
    runner.draw("egl", {})
    runner.draw("cpu", {})
    try:
        runner.draw("legacy", {})
        have_legacy = True
    except pytest.skip.Exception:
        have_legacy = False
    rng = random.Random(SEED)
    failing = []
    compared = {"cpu": 0, "legacy": 0}
    for case in range(CASES):
        s = random_state(rng)
        if not have_legacy:
            fails = runner.failures(s, only="cpu")
        else:
            fails = runner.failures(s)
        compared["cpu"] += not known_bug(s)
        compared["legacy"] += have_legacy and not known_bug(s) and not mesa_exclusion(s)
        for pair in fails:
            failing.append((case, pair, s))
    print(f"\nseed {SEED}: {CASES} states; compared GPU vs CPU {compared['cpu']}, GPU vs Mesa {compared['legacy']}; "
          f"left out: {runner.skipped}")
    assert compared["cpu"] >= 0.8 * CASES
    if not failing:
        return
    case, pair, s = failing[0]
    small = shrink(runner, s, pair)
    report, ref, gpu = runner.failures(small, only=pair)[pair]
    name = f"differential-seed{SEED}-case{case}-gpu-vs-{pair}"
    paths = write_diff_images(ref, gpu, glfixed_diff_dir, name)
    others = ", ".join(f"case {c} ({p})" for c, p, _ in failing[1:11])
    pytest.fail(
        f"{len(failing)} of {CASES} random states differ (seed {SEED}); first: case {case}, GPU vs {pair}.\n"
        f"Smallest failing state (tests/test_differential.apply(state) draws it):\n{pprint.pformat(small, sort_dicts=False)}\n"
        f"{report.summary()}\nimages: {paths['diff'].parent}\n"
        f"rerun: GLFIXED_DIFF_SEED={SEED} GLFIXED_DIFF_CASES={case + 1} pytest tests/test_differential.py\n"
        f"original state:\n{pprint.pformat(s, sort_dicts=False)}\nother failures: {others or 'none'}",
        pytrace=False,
    )


def test_shrinking_finds_the_culprit():
    """The shrinker itself: a fake failure that needs light 3's spot cutoff and
    two-side shrinks to exactly those."""

    class Fake(Runner):
        def __init__(self):
            self.skipped = {}

        def failures(self, s, only=None):
            li = s.get("lights", {}).get(3, {})
            return {"cpu": None} if s.get("two_side") and "spot_cutoff" in li else {}

    rng = random.Random(7)
    s = random_state(rng)
    s["two_side"] = True
    s["lights"][3] = {**_random_light(rng), "spot_cutoff": 30.0, "spot_direction": (0.0, 0.0, -1.0)}
    small = shrink(Fake(), s, "cpu")
    assert small == {"lights": {3: {"spot_cutoff": 30.0, "spot_direction": (0.0, 0.0, -1.0)}}, "two_side": True}
