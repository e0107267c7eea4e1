"""glAccum under the framebuffer's other state (GL 2.1 section 4.2.4): the read buffer,
the draw buffers, the colour mask and the scissor box, as GL calls any GL module can run
(PyOpenGL on a freeglut window, or glfixed.gl), and GL's result computed here in numpy.

Each case starts from two random pictures drawn into the front and the back buffer of a
double-buffered framebuffer and an accumulation buffer cleared to 0, runs its steps and
reads both buffers back.  This module imports no glfixed: the oracle script of
tests/test_accum.py runs it on Mesa's own accumulation buffer in a GLX window.
"""

from __future__ import annotations

import numpy as np

WIDTH, HEIGHT = 16, 12
FULL = None  # a step's scissor box None: the test is off

#: (name, steps): ("read", buffer), ("draw", buffer), ("mask", (r, g, b, a)),
#: ("scissor", (x, y, w, h) or None), ("clear", (r, g, b, a)) clears the accumulation
#: buffer to that value, (op, value) for op in LOAD, ACCUM, ADD, MULT, RETURN
CASES = [
    ("load-front-return-back", [("read", "FRONT"), ("LOAD", 1.0), ("RETURN", 1.0)]),
    ("scissored-accum-of-two-buffers", [
        ("read", "FRONT"), ("LOAD", 0.6), ("read", "BACK"), ("scissor", (3, 2, 7, 5)), ("ACCUM", 0.4),
        ("scissor", FULL), ("RETURN", 1.0)]),
    ("scissored-mult-add-return-front-masked", [
        ("LOAD", 1.0), ("scissor", (2, 1, 9, 6)), ("MULT", 0.5), ("scissor", (-3, 4, 10, 20)), ("ADD", -0.3),
        ("scissor", FULL), ("draw", "FRONT"), ("mask", (True, False, True, True)), ("RETURN", 1.0)]),
    ("scissored-clear-and-return", [
        ("read", "FRONT"), ("LOAD", 0.5), ("scissor", (5, 3, 6, 6)), ("mask", (False, True, False, True)),
        ("clear", (0.3, -0.2, 0.9, 0.7)), ("scissor", (1, 1, 12, 8)), ("RETURN", 1.5)]),
    ("return-scissored-outside", [("LOAD", 1.0), ("read", "FRONT"), ("scissor", (20, 20, 4, 4)),
                                  ("ACCUM", 1.0), ("draw", "FRONT"), ("RETURN", 1.0)]),
    ("return-to-no-buffer", [("read", "FRONT"), ("LOAD", 1.0), ("draw", "NONE"), ("RETURN", 1.0)]),
]
#: GL_RETURN into GL_FRONT_AND_BACK (Mesa 22.3.6 writes the back buffer wrong: see test_accum)
BOTH_BUFFERS = ("return-front-and-back", [
    ("read", "FRONT"), ("LOAD", 0.7), ("scissor", (4, 2, 8, 7)), ("mask", (True, True, False, True)),
    ("draw", "FRONT_AND_BACK"), ("RETURN", 1.0)])


def pictures(seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The front and back pictures a case starts from, (HEIGHT, WIDTH, 4) uint8, row 0 at the bottom."""
    rng = np.random.default_rng(seed)
    front, back = rng.integers(0, 256, size=(2, HEIGHT, WIDTH, 4), dtype=np.uint8)
    return front, back


def _read(gl, buffer: int) -> np.ndarray:
    gl.glReadBuffer(buffer)
    raw = gl.glReadPixels(0, 0, WIDTH, HEIGHT, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    data = raw if isinstance(raw, (bytes, bytearray)) else np.ascontiguousarray(raw, np.uint8).tobytes()
    return np.frombuffer(data, np.uint8).reshape(HEIGHT, WIDTH, 4).copy()


def run_case(gl, steps, front: np.ndarray, back: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Draw the pictures, run ``steps`` with ``gl``, return (front, back) as read back."""
    buffers = {"FRONT": gl.GL_FRONT, "BACK": gl.GL_BACK, "NONE": gl.GL_NONE, "FRONT_AND_BACK": gl.GL_FRONT_AND_BACK}
    ops = {"LOAD": gl.GL_LOAD, "ACCUM": gl.GL_ACCUM, "ADD": gl.GL_ADD, "MULT": gl.GL_MULT, "RETURN": gl.GL_RETURN}
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glColorMask(True, True, True, True)
    for buffer, picture in ((gl.GL_FRONT, front), (gl.GL_BACK, back)):
        gl.glDrawBuffer(buffer)
        gl.glWindowPos2i(0, 0)
        gl.glDrawPixels(WIDTH, HEIGHT, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(picture))
    gl.glDrawBuffer(gl.GL_BACK)
    gl.glReadBuffer(gl.GL_BACK)
    gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for step, arg in steps:
        if step == "read":
            gl.glReadBuffer(buffers[arg])
        elif step == "draw":
            gl.glDrawBuffer(buffers[arg])
        elif step == "mask":
            gl.glColorMask(*arg)
        elif step == "scissor":
            if arg is None:
                gl.glDisable(gl.GL_SCISSOR_TEST)
            else:
                gl.glEnable(gl.GL_SCISSOR_TEST)
                gl.glScissor(*arg)
        elif step == "clear":
            gl.glClearAccum(*arg)
            gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
        else:
            gl.glAccum(ops[step], arg)
    gl.glFinish()
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glColorMask(True, True, True, True)
    gl.glDrawBuffer(gl.GL_BACK)
    result = _read(gl, gl.GL_FRONT), _read(gl, gl.GL_BACK)
    gl.glReadBuffer(gl.GL_BACK)
    return result


def expected(steps, front: np.ndarray, back: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """GL 2.1's result of ``steps`` as exact values on the 8-bit scale (float64, before the
    colour buffer rounds them: a result may be either integer next to a half)."""
    colors = {"FRONT": front.astype(np.float64), "BACK": back.astype(np.float64)}
    accum = np.zeros((HEIGHT, WIDTH, 4), np.float64)
    read, draw, mask, inside = "BACK", ("BACK",), np.ones(4, bool), np.ones((HEIGHT, WIDTH), bool)
    ys, xs = np.mgrid[0:HEIGHT, 0:WIDTH]
    for step, arg in steps:
        if step == "read":
            read = arg
        elif step == "draw":
            draw = {"NONE": (), "FRONT_AND_BACK": ("FRONT", "BACK")}.get(arg, (arg,))
        elif step == "mask":
            mask = np.asarray(arg, bool)
        elif step == "scissor":
            if arg is None:
                inside = np.ones((HEIGHT, WIDTH), bool)
            else:
                x, y, w, h = arg
                inside = (xs >= x) & (xs < x + w) & (ys >= y) & (ys < y + h)
        elif step == "clear":
            accum[inside] = np.clip(np.asarray(arg, np.float64), -1.0, 1.0)
        elif step == "RETURN":
            result = np.clip(arg * accum, 0.0, 1.0) * 255.0
            written = inside[..., None] & mask
            for name in draw:
                colors[name] = np.where(written, result, colors[name])
        else:
            # the colour buffer's value of the read buffer is the stored integer's
            source = np.round(colors[read]) / 255.0
            new = {"LOAD": lambda: arg * source, "ACCUM": lambda: accum + arg * source,
                   "ADD": lambda: accum + arg, "MULT": lambda: accum * arg}[step]()
            accum[inside] = new[inside]
    return colors["FRONT"], colors["BACK"]


def rounding_error(got: np.ndarray, exact: np.ndarray) -> float:
    """How far the stored 8-bit values lie from the exact ones (0.5 at most when rounded)."""
    return float(np.abs(got.astype(np.float64) - exact).max())
