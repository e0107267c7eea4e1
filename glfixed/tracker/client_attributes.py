"""glPushClientAttrib / glPopClientAttrib: the client attribute stack (GL 2.1 section 6.1.14).

Two groups: GL_CLIENT_PIXEL_STORE_BIT (every glPixelStore parameter) and
GL_CLIENT_VERTEX_ARRAY_BIT (the client arrays: their pointers, enables).
"""

from __future__ import annotations

from glfixed.constants import (
    GL_CLIENT_PIXEL_STORE_BIT,
    GL_CLIENT_VERTEX_ARRAY_BIT,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
)
from glfixed.errors import GLError
from glfixed.tracker import defaults


class ClientAttribStack:
    """The stack glPushClientAttrib pushes onto."""

    def __init__(self) -> None:
        self.entries: list[dict] = []

    def push(self, tracker, mask: int) -> None:
        if len(self.entries) >= defaults.MAX_CLIENT_ATTRIB_STACK_DEPTH:
            raise GLError(GL_STACK_OVERFLOW, "glPushClientAttrib: the client attribute stack is full")
        saved: dict = {}
        if mask & GL_CLIENT_PIXEL_STORE_BIT:
            saved["pixel_store"] = dict(tracker.pixel_store)
        if mask & GL_CLIENT_VERTEX_ARRAY_BIT:
            v = tracker.vertices
            # a glXPointer call replaces its ClientArray, so the objects themselves can be kept
            saved["arrays"] = (dict(v.arrays), set(v.enabled_arrays), v.client_unit)
        self.entries.append(saved)

    def pop(self, tracker) -> None:
        if not self.entries:
            raise GLError(GL_STACK_UNDERFLOW, "glPopClientAttrib: the client attribute stack is empty")
        saved = self.entries.pop()
        if "pixel_store" in saved:
            tracker.pixel_store.update(saved["pixel_store"])
        if "arrays" in saved:
            arrays, enabled, tracker.vertices.client_unit = saved["arrays"]
            tracker.vertices.arrays = dict(arrays)
            tracker.vertices.enabled_arrays = set(enabled)
