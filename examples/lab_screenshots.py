"""Screenshots of the viewer's lighting lab on example 7-1 (``make demo`` runs this under
Xvfb when it can): ``<out>/lab_panel.png`` (the panel: light 0 and the material open,
the shininess dragged to 12 and light 0 moved in front of the sphere) and
``<out>/lab_inspector.png`` (a clicked pixel's breakdown with its bar chart).

    xvfb-run -a -s "-screen 0 1280x1024x24" python examples/lab_screenshots.py --out out

Needs a display (or Xvfb) and ``pip install 'glfixed[viewer]'``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from PIL import Image

import glfixed.cli.viewer as v
from glfixed.lab.panel import panel_problem

HERE = Path(__file__).resolve().parent


def shoot(host, path: Path) -> None:
    """The whole window as drawn now: the picture, the markers and the panel."""
    for _ in range(3):  # let the panel settle (ImGui lays out sections it opened over a frame)
        host.window.present(host.context.backend.displayed_framebuffer(), host.rect)
        host.lab_present()
        host.window.swap()
    host.window.present(host.context.backend.displayed_framebuffer(), host.rect)
    host.lab_present()
    w, h = host.window.size
    data = host.window.ctx.screen.read(viewport=(0, 0, w, h), components=3)
    host.window.swap()
    image = np.frombuffer(data, np.uint8).reshape(h, w, 3)[::-1]
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path)
    print(f"wrote {path}", flush=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=Path("out"), help="folder for the PNGs (default: out)")
    args = parser.parse_args()
    problem = panel_problem()
    if problem:
        print(f"lab screenshots: skipped ({problem})")
        return 0
    plain_frame = v.ViewerHost.frame

    def frame(self, session, number):
        plain_frame(self, session, number)
        if number == 0:
            self.lab_controls.set_material("front", shininess=12.0)
            self.lab_controls.set_light(0, position=(0.6, 0.7, 1.0, 0.0))
            self.lab.expand |= {"lights", "light 0"}
            self.lab.collapse |= {"shading"}
        elif number == 1:
            shoot(self, args.out / "lab_panel.png")
            self.lab.collapse |= {"lights", "material", "light 0"}
            self.inspect(268, 196)
        elif number == 2:
            shoot(self, args.out / "lab_inspector.png")

    v.ViewerHost.frame = frame
    import os

    os.environ.update(GLFIXED_GLUT_KEYS="<F2><NONE><NONE>", GLFIXED_GLUT_OUT=str(args.out / "lab_frames"))
    v.view(str(HERE / "ex7_1_lit_sphere.py"), out=args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
