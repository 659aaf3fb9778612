"""The scene's bounds and the point-light distance D of docs/format.md ("Path mode").

`scene_bounds` is minirt's own box, the one `--orbit` and the light units use
(crates/minirt/src/scene/bounds.rs `shape_bounds`): exact for spheres, cylinders,
cones, triangles and meshes; for a square the box of the circle through its
corners (exact when its edges are diagonal to the axes, a little larger
otherwise, with the same centre); planes are unbounded and left out; lights
(sphere lights included) are not objects and are left out too.

`light_distance` is D: from the light to the box's centre; with no bounded
object, to the camera position; D < 1e-6 counts as 1.
"""

import math
from typing import Callable, List, Optional, Sequence, Tuple

from frames import Vec3, add, length, scale, sub
from rtscene import Object, Scene

Box = Tuple[Vec3, Vec3]


def _around(center: Sequence[float], reach: Sequence[float]) -> Box:
    return (sub(center, reach), add(center, reach))


def _disk_reach(normal: Vec3, radius: float) -> Vec3:
    def across(c: float) -> float:
        return math.sqrt(max(1.0 - c * c, 0.0)) * radius

    return (across(normal[0]), across(normal[1]), across(normal[2]))


def _union(a: Box, b: Box) -> Box:
    return (tuple(map(min, a[0], b[0])), tuple(map(max, a[1], b[1])))  # type: ignore


def _points_box(points: List[Vec3]) -> Box:
    box = (points[0], points[0])
    for p in points[1:]:
        box = _union(box, (p, p))
    return box


def object_bounds(obj: Object, mesh_vertices: Callable[[Object], List[Vec3]]) -> Optional[Box]:
    """The box of one object (None for a plane); `mesh_vertices(obj)` gives a
    `mesh` object's placed vertices."""
    g = obj.geometry
    if obj.kind == "sp":
        return _around(g["center"], (g["diameter"] / 2,) * 3)
    if obj.kind == "pl":
        return None
    if obj.kind == "cy":
        axis, radius = g["axis"], g["diameter"] / 2
        half = tuple(abs(c) * g["height"] / 2 for c in axis)
        return _around(g["center"], add(half, _disk_reach(axis, radius)))
    if obj.kind == "co":
        base = add(g["apex"], scale(g["axis"], g["height"]))
        return _union(_around(base, _disk_reach(g["axis"], g["radius"])), (g["apex"], g["apex"]))
    if obj.kind == "tr":
        return _points_box([g["v1"], g["v2"], g["v3"]])
    if obj.kind == "sq":
        return _around(g["center"], _disk_reach(g["normal"], g["side"] * math.sqrt(0.5)))
    if obj.kind == "mesh":
        vertices = mesh_vertices(obj)  # the corners of its faces, as minirt's extent
        return _points_box(vertices) if vertices else None
    raise ValueError(obj.kind)


def scene_bounds(scene: Scene, mesh_vertices: Callable[[Object], List[Vec3]]) -> Optional[Box]:
    box: Optional[Box] = None
    for obj in scene.objects:
        b = object_bounds(obj, mesh_vertices)
        if b is not None:
            box = b if box is None else _union(box, b)
    return box


def light_distance(scene: Scene, light_position: Vec3, mesh_vertices: Callable[[Object], List[Vec3]]) -> float:
    box = scene_bounds(scene, mesh_vertices)
    assert scene.camera is not None
    center = scene.camera.position if box is None else scale(add(box[0], box[1]), 0.5)
    d = length(sub(light_position, center))
    return 1.0 if d < 1e-6 else d
