"""A studio around a model: the default three-light rig, a camera fitted to the bounds, turntables.

``glfixed render model.obj`` uses these; scripts may too::

    meshes = Mesh.load("model.obj")
    scene = studio_scene(meshes, aspect=1.0, elevation=20.0)
    frames = turntable(scene, 36)            # the model turns, camera and lights stay

The rig is the photographer's: a key light from the upper left in front, a dimmer
fill from the right and a rim light from behind and above, all directional and
placed relative to the camera (so the model is lit the same from any viewpoint).
"""

from __future__ import annotations

import copy
import dataclasses
import math

import numpy as np

from glfixed import transforms
from glfixed.scene.objects import Camera, Light, Mesh, Scene

#: (direction towards the light in camera space: right, up, back), brightness
RIG = (((-1.0, 1.0, 1.0), 0.8), ((1.0, 0.2, 0.6), 0.35), ((0.0, 1.0, -1.0), 0.45))
_FOVY = 30.0
_MARGIN = 1.1


def bounds(meshes: list[Mesh]) -> tuple[np.ndarray, np.ndarray]:
    """(low corner, high corner) of the meshes' transformed vertices, world space."""
    points = []
    for mesh in meshes:
        p = np.asarray(mesh.position, np.float64) @ np.asarray(mesh.transform, np.float64).T
        w = p[:, 3:4]
        ok = np.abs(w[:, 0]) > 1e-12
        points.append(p[ok, :3] / w[ok])
    points = [p for p in points if len(p)]
    if not points:
        raise ValueError("the meshes have no vertices to fit a camera to")
    allp = np.concatenate(points)
    return allp.min(axis=0), allp.max(axis=0)


def fitted_camera(meshes: list[Mesh], aspect: float, elevation: float = 20.0, azimuth: float = 0.0,
                  fovy: float = _FOVY) -> Camera:
    """A perspective camera looking at the centre of the bounds from ``azimuth`` degrees
    around +y (0: from +z) and ``elevation`` degrees up, far enough back for the bounding
    sphere to fit the narrower field of view with a 10% margin."""
    low, high = bounds(meshes)
    centre = (low + high) / 2.0
    radius = max(float(np.linalg.norm(high - low)) / 2.0, 1e-6)
    half = math.radians(fovy) / 2.0
    narrow = min(half, math.atan(math.tan(half) * aspect))
    distance = radius * _MARGIN / math.sin(narrow)
    e, a = math.radians(elevation), math.radians(azimuth)
    direction = np.array([math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a)])
    eye = centre + distance * direction
    up = (0.0, 1.0, 0.0) if abs(math.sin(e)) < 0.999 else (0.0, 0.0, -math.copysign(1.0, math.sin(e)))
    return Camera(eye=tuple(eye), target=tuple(centre), up=up, fovy=fovy,
                  near=max(distance - radius * 1.5, distance * 1e-3), far=distance + radius * 1.5)


def rig_lights(camera: Camera) -> list[Light]:
    """The three-light rig (see the module) for ``camera``, as world-space directional lights."""
    view = camera.view()
    to_world = view[:3, :3].T  # the camera's right, up and back axes as columns
    lights = []
    for direction, brightness in RIG:
        world = to_world @ np.asarray(direction, np.float64)
        color = (brightness, brightness, brightness, 1.0)
        lights.append(Light.directional(world / np.linalg.norm(world), color=color))
    return lights


def studio_scene(meshes: list[Mesh], aspect: float = 1.0, elevation: float = 20.0, **scene_fields) -> Scene:
    """``meshes`` with a fitted camera and the three-light rig."""
    camera = fitted_camera(meshes, aspect, elevation)
    fields = {"ambient": (0.25, 0.25, 0.25, 1.0), "background": (0.0, 0.0, 0.0, 0.0), **scene_fields}
    return Scene(meshes=list(meshes), lights=rig_lights(camera), camera=camera, **fields)


def raised(camera: Camera, degrees: float, pivot=None) -> Camera:
    """``camera`` moved up by ``degrees`` on the circle about ``pivot`` (default: its target)."""
    if not degrees:
        return camera
    pivot = np.asarray(camera.target if pivot is None else pivot, np.float64)
    eye, target = np.asarray(camera.eye, np.float64), np.asarray(camera.target, np.float64)
    forward = target - eye
    right = np.cross(forward, np.asarray(camera.up, np.float64))
    if np.linalg.norm(right) < 1e-12:
        return camera
    turn = transforms.rotate(-degrees, *(right / np.linalg.norm(right)))[:3, :3]
    return dataclasses.replace(camera, eye=tuple(pivot + turn @ (eye - pivot)),
                               target=tuple(pivot + turn @ (target - pivot)))


def turntable(scene: Scene, frames: int, pivot=None) -> list[Scene]:
    """``frames`` scenes with the meshes turned 360/frames degrees apart about the vertical
    axis (the camera's up) through ``pivot`` (default: the camera's target); camera and lights
    stay.  The turned meshes share their arrays (and upload) with the originals."""
    if frames < 1:
        raise ValueError(f"a turntable has at least one frame, not {frames}")
    pivot = np.asarray(scene.camera.target if pivot is None else pivot, np.float64)
    axis = np.asarray(scene.camera.up, np.float64)
    axis = axis / np.linalg.norm(axis)
    out = []
    for i in range(frames):
        turn = transforms.translate(*pivot) @ transforms.rotate(360.0 * i / frames, *axis) @ transforms.translate(*-pivot)
        meshes = []
        for mesh in scene.meshes:
            turned = copy.copy(mesh)  # same arrays, same key: the backend keeps one upload
            turned.transform = turn @ mesh.transform
            meshes.append(turned)
        out.append(dataclasses.replace(scene, meshes=meshes))
    return out
