"""Backends consume frames: ``gpu`` (moderngl + shaders), ``cpu`` (numpy
reference rasterizer) and ``legacy`` (Mesa's own fixed function via PyOpenGL)."""
