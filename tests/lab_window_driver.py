"""Drives ``glfixed view`` on example 7-1 with the lab open (tests/test_lab_window.py).

Run with ``GLFIXED_GLUT_KEYS="<F2><NONE>..."`` (the lab opens before frame 0) and
``GLFIXED_GLUT_OUT``; after each recorded frame it changes one thing, so frame i+1
shows it:

* after frame 0: the front shininess, through the panel's override API;
* after frame 1: light 0's position, through the override API;
* after frame 2: a click on the panel's "Phong (r.v)" radio button, by pointer events
  through pyglet's dispatch (as the X server delivers them);
* after frame 3: light 1's marker dragged 30 pixels right, by pointer events;
* after frame 4: a click on the picture (the pixel inspector), and more pixels inspected.

It prints one ``LAB {json}`` line with what it did and saw.
"""

from __future__ import annotations

import json
import sys

import glfixed.cli.viewer as v
from glfixed.__main__ import main

plain_frame = v.ViewerHost.frame
report: dict = {"inspected": []}
count = [0]


def pointer(host, steps) -> None:
    """("move", x, y), ("press", x, y), ("release", x, y) in window pixels; the viewer
    polls (and so redraws the panel) after each."""
    for kind, x, y in steps:
        if kind == "move":
            host.window.mouse_move(x, y)
        else:
            host.window.mouse_button(0, kind == "press", x, y)
        host.poll()


def after(host, frame: int) -> None:
    controls = host.lab_controls
    if frame == 0:
        controls.set_material("front", shininess=5.0)
    elif frame == 1:
        controls.set_light(0, position=(0.3, 0.8, 1.0, 0.0))
    elif frame == 2:
        host.poll()
        x, y, w, h = host.lab.items["Phong (r.v)"]
        cx, cy = int(x + h / 2), int(y + h / 2)  # the radio's circle
        pointer(host, [("move", cx, cy), ("press", cx, cy), ("release", cx, cy), ("move", cx + 1, cy)])
        report["specular_model"] = host.context.tracker.render_state().specular_model
    elif frame == 3:
        markers = {index: (x, y) for index, x, y, _ in host.lab.markers}
        report["marker1"] = markers[1]
        report["centre"] = host._lab_placement().centre_pixel()
        x, y = (int(round(c)) for c in markers[1])
        pointer(host, [("move", x, y), ("press", x, y), ("move", x + 10, y), ("move", x + 30, y),
                       ("release", x + 30, y)])
        report["light1"] = host.lab_controls.effective().lights[1].position
        report["rect"] = host.rect
    elif frame == 4:
        rx, _, _, _ = host.rect
        pointer(host, [("move", rx + 300, 200), ("press", rx + 300, 200), ("release", rx + 300, 200)])
        e = host.lab.explanation
        report["clicked"] = [e.x, e.y, e.source, e.difference]
        for x, y in ((300, 200), (250, 250), (330, 180), (180, 300), (10, 10)):
            e = host.inspect(x, y)
            report["inspected"].append([x, y, e.source, e.difference, e.mismatch])
        report["overrides"] = {
            "materials": host.context.tracker.overrides.materials,
            "lights": {str(k): val for k, val in host.context.tracker.overrides.lights.items()},
            "specular_model": host.context.tracker.overrides.specular_model,
        }


def frame(self, session, number):
    plain_frame(self, session, number)
    if number is not None:
        after(self, number)
        if number == 4:
            print("LAB " + json.dumps(report, default=lambda o: list(o) if hasattr(o, "__iter__") else str(o)),
                  flush=True)


v.ViewerHost.frame = frame
sys.exit(main(["view", sys.argv[1], "--out", sys.argv[2]]))
