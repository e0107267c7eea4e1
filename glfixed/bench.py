"""``python -m glfixed.bench``: the benchmark, which lives in :mod:`glfixed.cli.bench`; this
name stays for the command lines that run it."""

from glfixed.cli.bench import main

__all__ = ["main"]

if __name__ == "__main__":
    main()
