"""Keeping the commands a context's backend executed, so a shown frame can be explained."""

from __future__ import annotations

from typing import Any

from glfixed.context import Context
from glfixed.frame import Frame


class CommandLog:
    """Stands in for ``context.backend`` and keeps the commands of every frame it
    executes since :meth:`start` (everything else goes to the real backend)."""

    def __init__(self, context: Context) -> None:
        self.inner = context.backend
        self.commands: list = []
        context.backend = self  # type: ignore[assignment]

    def start(self) -> None:
        """Forget the commands kept so far."""
        self.commands = []

    def take(self) -> list:
        """The commands kept since :meth:`start`, and start again."""
        commands, self.commands = self.commands, []
        return commands

    def execute(self, frame: Frame) -> None:
        self.commands.extend(frame.commands)
        self.inner.execute(frame)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)
