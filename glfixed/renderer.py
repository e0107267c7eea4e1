"""The scene API's renderer now lives in :mod:`glfixed.scene.renderer`; this name stays for old imports."""

from glfixed.scene.renderer import Renderer

__all__ = ["Renderer"]
