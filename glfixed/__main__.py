"""``python -m glfixed``: the ``glfixed`` command (see :mod:`glfixed.cli`)."""

import sys

from glfixed.cli import main

if __name__ == "__main__":
    sys.exit(main())
