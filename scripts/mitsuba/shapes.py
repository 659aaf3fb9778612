"""The `.rt` objects as Mitsuba 3 shape dicts (docs/format.md, "Scene-wide elements", "Objects"; "Path mode").

- `sp`: Mitsuba's `sphere` (center, radius = diameter / 2), exact.
- `pl`: a `rectangle` of half-size `plane_half_size` in the plane's tangent
  frame (crates/minirt/src/geometry/frame.rs), its normal as written. The
  converter picks the size so that the missing rim is far below a pixel at
  the horizon (see convert.py); opaque lobes are two-sided anyway.
- `cy`: Mitsuba's open `cylinder` from center - axis h/2 to center + axis
  h/2, plus two `disk` caps facing outward: exact.
- `co`: the side tessellated into CONE_SEGMENTS triangles from the apex to
  a ring inscribed in the base circle, with vertex normals of the true cone
  (a per-triangle apex vertex carries the normal of the triangle's middle
  generator), plus an exact `disk` base facing outward. Tessellation error:
  the side lies inside the true cone by at most r (1 - cos(pi / N)), i.e.
  1.9e-5 r for N = 512; interpolated normals are off by O((pi / N)^2) rad
  between generators (exact on them); the base disk reaches past the side's
  inscribed ring by the same 1.9e-5 r sliver.
- `tr`: a one-triangle mesh, face normal (v2 - v1) x (v3 - v1) (Mitsuba's
  own face normal), flat.
- `sq`: a `rectangle` of half-size side / 2 along the tangent frame, normal
  as written.
- `mesh`: the placed OBJ model (objmesh.py): one flat and one smooth mesh.

Meshes are returned as {'type': 'minirt_mesh', 'positions', 'faces',
'normals'} records, which mitsuba_load.py turns into `mi.Mesh` objects.
"""

import math
from typing import Dict, List, Optional, Tuple

import objmesh
from frames import Vec3, add, affine, cross, dot, normalize, scale, sub, tangent_frame

CONE_SEGMENTS = 512


def _with(shape: Dict, bsdf: Dict, emitter: Optional[Dict]) -> Dict:
    shape["bsdf"] = bsdf
    if emitter is not None:
        shape["emitter"] = emitter
    return shape


def sphere(center: Vec3, radius: float, bsdf: Dict, emitter: Optional[Dict] = None) -> Dict:
    return _with({"type": "sphere", "center": list(center), "radius": float(radius)}, bsdf, emitter)


def rectangle(center: Vec3, normal: Vec3, half_size: float, bsdf: Dict, emitter: Optional[Dict] = None) -> Dict:
    """A square of half-size `half_size` centered on `center`, its edges along
    tangent_frame(normal): local (x, y) in [-1, 1]^2 map to
    center + x half_size tangent + y half_size bitangent."""
    tangent, bitangent = tangent_frame(normal)
    matrix = affine(scale(tangent, half_size), scale(bitangent, half_size), normal, center)
    return _with({"type": "rectangle", "to_world": matrix}, bsdf, emitter)


def disk(center: Vec3, normal: Vec3, radius: float, bsdf: Dict, emitter: Optional[Dict] = None) -> Dict:
    tangent, bitangent = tangent_frame(normal)
    matrix = affine(scale(tangent, radius), scale(bitangent, radius), normal, center)
    return _with({"type": "disk", "to_world": matrix}, bsdf, emitter)


def cylinder(center: Vec3, axis: Vec3, diameter: float, height: float, bsdf: Dict,
             emitter: Optional[Dict] = None) -> List[Dict]:
    radius = diameter / 2
    top = add(center, scale(axis, height / 2))
    bottom = sub(center, scale(axis, height / 2))
    side = _with({"type": "cylinder", "p0": list(bottom), "p1": list(top), "radius": float(radius)}, bsdf, emitter)
    return [side, disk(top, axis, radius, bsdf, emitter), disk(bottom, scale(axis, -1.0), radius, bsdf, emitter)]


def mesh_record(positions: List[Vec3], faces: List[Tuple[int, int, int]], normals: Optional[List[Vec3]],
                bsdf: Dict, emitter: Optional[Dict] = None) -> Dict:
    return _with({"type": "minirt_mesh", "positions": positions, "faces": faces, "normals": normals}, bsdf, emitter)


def _oriented(positions: List[Vec3], face: Tuple[int, int, int], outward: Vec3) -> Tuple[int, int, int]:
    """The face wound so that (p1 - p0) x (p2 - p0) points along `outward`."""
    a, b, c = (positions[i] for i in face)
    return face if dot(cross(sub(b, a), sub(c, a)), outward) > 0 else (face[0], face[2], face[1])


def cone(apex: Vec3, axis: Vec3, radius: float, height: float, bsdf: Dict, emitter: Optional[Dict] = None,
         segments: int = CONE_SEGMENTS) -> List[Dict]:
    base = add(apex, scale(axis, height))
    tangent, bitangent = tangent_frame(axis)
    slant = math.hypot(radius, height)
    # The outward normal along the generator at angle phi: radial * h/s - axis * r/s.

    def radial(phi: float) -> Vec3:
        return add(scale(tangent, math.cos(phi)), scale(bitangent, math.sin(phi)))

    def normal(phi: float) -> Vec3:
        return normalize(sub(scale(radial(phi), height / slant), scale(axis, radius / slant)))

    positions: List[Vec3] = []
    normals: List[Vec3] = []
    for k in range(segments):
        phi = 2 * math.pi * k / segments
        positions.append(add(base, scale(radial(phi), radius)))
        normals.append(normal(phi))
    faces = []
    for k in range(segments):
        middle = 2 * math.pi * (k + 0.5) / segments
        positions.append(apex)
        normals.append(normal(middle))
        face = (segments + k, k, (k + 1) % segments)
        faces.append(_oriented(positions, face, normal(middle)))
    side = mesh_record(positions, faces, normals, bsdf, emitter)
    return [side, disk(base, axis, radius, bsdf, emitter)]


def triangle(v1: Vec3, v2: Vec3, v3: Vec3, bsdf: Dict, emitter: Optional[Dict] = None) -> Dict:
    return mesh_record([v1, v2, v3], [(0, 1, 2)], None, bsdf, emitter)


def obj_model(model: objmesh.PlacedModel, bsdf: Dict, emitter: Optional[Dict] = None) -> List[Dict]:
    out = []
    if model.flat:
        used = sorted({i for face in model.flat for i in face})
        remap = {old: new for new, old in enumerate(used)}
        out.append(mesh_record([model.positions[i] for i in used],
                               [tuple(remap[i] for i in face) for face in model.flat],  # type: ignore
                               None, bsdf, emitter))
    if model.smooth:
        corners = sorted({corner for face in model.smooth for corner in face})
        remap = {corner: new for new, corner in enumerate(corners)}
        out.append(mesh_record([model.positions[v] for v, _ in corners],
                               [tuple(remap[c] for c in face) for face in model.smooth],  # type: ignore
                               [model.normals[n] for _, n in corners], bsdf, emitter))  # type: ignore
    return out
