"""`TC` checkerboards on axis-aligned planes and squares as Mitsuba's
`checkerboard` texture, exactly (docs/textures.md).

minirt picks the first color where floor(x/s) + floor(y/s) + floor(z/s) is
even, (x, y, z) being the hit point nudged by 1e-3 s along the plane's
normal as written. On a plane whose normal is a coordinate axis k, the
k term is one constant K = floor((c_k + 1e-3 s n_k) / s), and the other two
coordinates are affine in the rectangle's (u, v) (shapes.rectangle: world
point = center + (2u - 1) S tangent + (2v - 1) S bitangent). Mitsuba's
checkerboard shows color0 where (frac(u') > 1/2) == (frac(v') > 1/2); with
u' = x_i / 2s and v' = x_j / 2s that is floor(x_i/s) + floor(x_j/s) even.
So `to_uv` maps (u, v) to (x_i / 2s, x_j / 2s), and color0 is the first
color when K is even, the second when it is odd. Tilted planes, other
shapes and the other texture kinds (TF, TUC, B) are refused.
"""

import math
from typing import Dict, List, Optional

from bsdfs import rgb
from frames import Vec3, tangent_frame
from rtscene import RtError, Scene, Texture
from rtscene import number as read_number
from rtscene import rgb as read_rgb


def axis_of(normal: Vec3) -> Optional[int]:
    """The axis a unit normal lies along, or None."""
    for k in range(3):
        if abs(normal[k]) == 1.0:
            return k
    return None


def checkerboard(scene: Scene, texture: Texture, kind: str, center: Vec3, normal: Vec3, half_size: float,
                 line: int) -> Dict:
    """The color texture of a `TC` on a plane or square drawn as
    shapes.rectangle(center, normal, half_size)."""
    if texture.kind != "TC":
        raise RtError(scene.path, line, f"texture `{texture.name}` ({texture.kind}) cannot be converted exactly; "
                      "only TC checkerboards on axis-aligned planes and squares are supported")
    k = axis_of(normal)
    if k is None:
        raise RtError(scene.path, line, f"TC `{texture.name}` on a tilted {kind} cannot be converted exactly; "
                      "only planes and squares whose normal is a coordinate axis are supported")
    if len(texture.fields) != 3:
        raise RtError(scene.path, texture.line, "TC takes name, RGB, RGB, scale")
    first = read_rgb(texture.fields[0], scene.path, texture.line, "TC color")
    second = read_rgb(texture.fields[1], scene.path, texture.line, "TC color")
    s = read_number(texture.fields[2], scene.path, texture.line, "TC scale")
    constant = math.floor((center[k] + 1e-3 * s * normal[k]) / s)
    tangent, bitangent = tangent_frame(normal)
    rows: List[List[float]] = []
    for axis in (i for i in range(3) if i != k):
        # x_axis = c + (2u - 1) S t + (2v - 1) S b, over 2s.
        t, b = tangent[axis] * half_size, bitangent[axis] * half_size
        rows.append([2 * t / (2 * s), 2 * b / (2 * s), (center[axis] - t - b) / (2 * s)])
    rows.append([0.0, 0.0, 1.0])
    color0, color1 = (first, second) if constant % 2 == 0 else (second, first)
    return {"type": "checkerboard", "color0": rgb(color0), "color1": rgb(color1), "to_uv": rows}
