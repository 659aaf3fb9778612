"""Wavefront OBJ models for `mesh` lines (docs/format.md, "Scene-wide elements", "Objects"): reads `v`,
`vn` and `f` (polygons fanned into triangles from their first corner; `v`,
`v/t`, `v//n`, `v/t/n`; negative indices count from the end), ignores `vt`,
`o`, `g`, `s`, `usemtl`, `mtllib` and comments, and places the model:
each vertex v becomes position + scale * Rot(v), Rot the smallest rotation
taking +Y to the orientation; normals are rotated.

Faces with normals on every corner are smooth (interpolated), the others
flat; `PlacedModel` keeps the two sets apart, since a Mitsuba mesh is either
smooth or flat. Degenerate faces (zero area) are skipped, as minirt does.
"""

from dataclasses import dataclass, field
from typing import List, Optional, Tuple

from frames import Vec3, add, apply3, cross, dot, normalize, rotation_y_to, scale, sub

Corner = Tuple[int, Optional[int]]  # (vertex index, normal index)


@dataclass
class PlacedModel:
    positions: List[Vec3]
    normals: List[Vec3]
    flat: List[Tuple[int, int, int]] = field(default_factory=list)
    smooth: List[Tuple[Corner, Corner, Corner]] = field(default_factory=list)


class ObjError(Exception):
    pass


def _index(text: str, count: int, path: str, line: int) -> int:
    try:
        i = int(text)
    except ValueError:
        raise ObjError(f"{path}:{line}: bad index {text!r}") from None
    resolved = i - 1 if i > 0 else count + i
    if i == 0 or not 0 <= resolved < count:
        raise ObjError(f"{path}:{line}: index {i} out of range")
    return resolved


def load(path: str, position: Vec3, orientation: Vec3, size: float) -> PlacedModel:
    """The model in `path` placed by a `mesh` line."""
    rot = rotation_y_to(orientation)
    positions: List[Vec3] = []
    normals: List[Vec3] = []
    faces: List[Tuple[List[Corner], int]] = []
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, start=1):
            words = raw.split("#", 1)[0].split()
            if not words:
                continue
            tag = words[0]
            if tag == "v":
                x, y, z = (float(w) for w in words[1:4])
                positions.append(add(position, scale(apply3(rot, (x, y, z)), size)))
            elif tag == "vn":
                x, y, z = (float(w) for w in words[1:4])
                normals.append(normalize(apply3(rot, (x, y, z))))
            elif tag == "f":
                corners: List[Corner] = []
                for w in words[1:]:
                    parts = w.split("/")
                    v = _index(parts[0], len(positions), path, number)
                    n = _index(parts[2], len(normals), path, number) if len(parts) > 2 and parts[2] else None
                    corners.append((v, n))
                if len(corners) < 3:
                    raise ObjError(f"{path}:{number}: a face needs 3 corners")
                faces.append((corners, number))
            elif tag not in ("vt", "o", "g", "s", "usemtl", "mtllib", "l", "p"):
                raise ObjError(f"{path}:{number}: unsupported OBJ statement {tag!r}")
    model = PlacedModel(positions, normals)
    for corners, _ in faces:
        for a, b, c in ((corners[0], corners[i], corners[i + 1]) for i in range(1, len(corners) - 1)):
            pa, pb, pc = positions[a[0]], positions[b[0]], positions[c[0]]
            area = cross(sub(pb, pa), sub(pc, pa))
            if dot(area, area) == 0.0:
                continue
            if a[1] is not None and b[1] is not None and c[1] is not None:
                model.smooth.append((a, b, c))
            else:
                model.flat.append((a[0], b[0], c[0]))
    return model
