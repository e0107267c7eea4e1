"""GL contexts: headless EGL (default) and OSMesa, a compatibility context for
the legacy oracle, and windows (moderngl-window)."""
