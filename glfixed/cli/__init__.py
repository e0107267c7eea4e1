"""The ``glfixed`` command: ``glfixed view TARGET`` (see :mod:`glfixed.cli.viewer`),
``glfixed render TARGET`` (see :mod:`glfixed.cli.render`) and ``glfixed explain TARGET
--pixel X Y`` (see :mod:`glfixed.cli.explain`)."""

from __future__ import annotations

import argparse
import sys

from glfixed.cli import explain, render


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="glfixed", description="glfixed command-line tools")
    commands = parser.add_subparsers(dest="command", required=True)
    view = commands.add_parser(
        "view", help="look at a GLUT program or scene script in a window (orbit, toggles, F2: the lighting lab)",
        description="Run a GLUT program or scene script in an interactive viewer window. "
                    "Press h in the window for the keys, F2 for the lighting lab.")
    view.add_argument("target", help="a .py file, or an example's name (ex7_6)")
    view.add_argument("--pivot", nargs=3, type=float, metavar=("X", "Y", "Z"),
                      help="orbit pivot in eye space (default: centroid of the first frame)")
    view.add_argument("--pass-keys", default="", metavar="KEYS",
                      help="viewer keys to hand to the program instead (e.g. 'sl')")
    view.add_argument("--out", default=".", help="folder for screenshots (default: .)")
    render.add_parser(commands)
    explain.add_parser(commands)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    if args.command == "view":
        from glfixed.contexts.window import NoDisplayError
        from glfixed.cli.viewer import view

        try:
            view(args.target, pivot=args.pivot, pass_keys=args.pass_keys, out=args.out)
        except (NoDisplayError, FileNotFoundError) as error:
            print(f"glfixed view: {error}", file=sys.stderr)
            return 2
    elif args.command == "render":
        return render.run(args)
    elif args.command == "explain":
        return explain.run(args)
    return 0


