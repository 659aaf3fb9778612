"""Small vector helpers and minirt's frame conventions, in double precision:
the camera's right/up (docs/format.md, "Scene-wide elements", "Objects"), the tangent frame of planes and
squares (crates/minirt/src/geometry/frame.rs), the smallest rotation taking
+Y to a direction (mesh placement, crates/minirt/src/mesh/placement.rs), and
4x4 matrices as nested lists (row-major, column vectors)."""

import math
from typing import List, Sequence, Tuple

Vec3 = Tuple[float, float, float]
Matrix = List[List[float]]


def add(a: Sequence[float], b: Sequence[float]) -> Vec3:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a: Sequence[float], b: Sequence[float]) -> Vec3:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a: Sequence[float], s: float) -> Vec3:
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a: Sequence[float], b: Sequence[float]) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a: Sequence[float], b: Sequence[float]) -> Vec3:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def length(a: Sequence[float]) -> float:
    return math.sqrt(dot(a, a))


def normalize(a: Sequence[float]) -> Vec3:
    n = length(a)
    return (a[0] / n, a[1] / n, a[2] / n)


def camera_right_up(forward: Vec3) -> Tuple[Vec3, Vec3]:
    """The image's (right, up) for a unit viewing direction: up is world +Y
    made perpendicular to it, or +Z when it is parallel to +-Y; right =
    forward x up (crates/minirt/src/render/camera.rs `right_and_up`)."""
    world_up = (0.0, 0.0, 1.0) if dot(c := cross(forward, (0.0, 1.0, 0.0)), c) < 1e-12 else (0.0, 1.0, 0.0)
    up = normalize(sub(world_up, scale(forward, dot(world_up, forward))))
    return cross(forward, up), up


def tangent_frame(normal: Vec3) -> Tuple[Vec3, Vec3]:
    """(tangent, bitangent) of a plane or square with unit `normal`:
    tangent = normalize(+Y x n), or normalize(-Z x n) when n is parallel to
    +-Y (squared length below 1e-8); bitangent = n x tangent."""
    tangent = cross((0.0, 1.0, 0.0), normal)
    if dot(tangent, tangent) < 1e-8:
        tangent = cross((0.0, 0.0, -1.0), normal)
    tangent = normalize(tangent)
    return tangent, normalize(cross(normal, tangent))


def rotation_y_to(direction: Vec3) -> Matrix:
    """3x3 matrix of the smallest rotation taking +Y to the unit `direction`
    (a half turn about +X when it is -Y)."""
    c = direction[1]
    if c < -1.0 + 1e-12:
        return [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    k = cross((0.0, 1.0, 0.0), direction)  # sin(angle) * axis
    kx = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]]
    kx2 = [[sum(kx[i][m] * kx[m][j] for m in range(3)) for j in range(3)] for i in range(3)]
    f = 1.0 / (1.0 + c)
    return [[(1.0 if i == j else 0.0) + kx[i][j] + kx2[i][j] * f for j in range(3)] for i in range(3)]


def apply3(m: Matrix, v: Sequence[float]) -> Vec3:
    return (dot(m[0], v), dot(m[1], v), dot(m[2], v))


def affine(x_axis: Vec3, y_axis: Vec3, z_axis: Vec3, origin: Vec3) -> Matrix:
    """The 4x4 matrix mapping local (x, y, z) to origin + x*x_axis + y*y_axis + z*z_axis."""
    return [
        [x_axis[0], y_axis[0], z_axis[0], origin[0]],
        [x_axis[1], y_axis[1], z_axis[1], origin[1]],
        [x_axis[2], y_axis[2], z_axis[2], origin[2]],
        [0.0, 0.0, 0.0, 1.0],
    ]


def transform_point(m: Matrix, p: Sequence[float]) -> Vec3:
    return tuple(m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] for i in range(3))  # type: ignore
