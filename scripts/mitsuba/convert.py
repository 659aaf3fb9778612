"""Converts a `.rt` scene into a Mitsuba 3 scene description, following
docs/format.md ("Path mode") exactly. The result is a plain-Python dict in the shape
of `mi.load_dict`'s input (transforms as nested lists, meshes as
'minirt_mesh' records), so it can be checked without Mitsuba; `mitsuba_load`
turns it into a Mitsuba scene.

- Camera: `perspective` (or `thinlens` with `DOF radius distance`:
  aperture_radius, focus_distance) with fov_axis 'x' and the camera's
  horizontal FOV (180 is 179.9, as minirt renders it); to_world is
  Mitsuba's look_at frame (local +x = up x forward = the image's left, +y =
  up, +z = forward), up being world +Y made perpendicular to the view, or
  +Z when the view is parallel to +-Y. far_clip is set past the planes'
  rectangles.
- Film: `hdrfilm`, linear float32 RGB, box filter (one pixel); `R` or the
  given size.
- Sampler: `independent` with the given seed and samples per pixel.
- Integrator: `path`, max_depth = bounces + 2 (Mitsuba's default Russian
  roulette from depth 5, which changes noise only).
- `A ratio RGB`: a `constant` sky of radiance ratio RGB/255 (none when black).
- `L P ratio RGB`: a `point` light of intensity I = pi ratio RGB/255 D^2
  (bounds.py for D); with a radius r > 0 a `sphere` of that radius with an
  `area` emitter of radiance I / (pi r^2) and a black `diffuse` BSDF (it
  reflects nothing and blocks light).
- Objects: shapes.py; materials: bsdfs.py; `TC` on axis-aligned planes and
  squares: textures.py. A `mat` with emission strength e > 0 adds an `area`
  emitter of radiance e RGB/255 on every piece of the object (Mitsuba emits
  on the side the normal faces).
- Refused, with the line named: any other texture (TF, TUC, B, TC
  elsewhere), an emissive plane (an infinite area light has no exact
  Mitsuba form), rough plastic of ior 1.
"""

import math
import os
from typing import Dict, List, Optional

import bsdfs
import objmesh
import shapes
import textures
from bounds import light_distance, scene_bounds
from frames import Vec3, affine, camera_right_up, cross, length, scale, sub
from rtscene import Object, RtError, Scene, parse_file, resolve_path

# A plane's rectangle reaches this many times the largest distance from the
# plane's point to the camera, a light or the objects' box (at least 1):
# seen from a height h <= R the missing rim is within h / S = 1e-3 rad of
# the horizon (an eighth of a pixel at 128 pixels over 60 degrees).
PLANE_REACH = 1000.0


class Converter:
    """One scene's conversion: `mitsuba_dict(...)`."""

    def __init__(self, scene: Scene, blend: str = "auto"):
        self.scene = scene
        self.blend = blend
        self._models: Dict[int, objmesh.PlacedModel] = {}
        self.bounds = scene_bounds(scene, self.mesh_vertices)

    def fail(self, line: int, message: str) -> RtError:
        return RtError(self.scene.path, line, message)

    def model(self, obj: Object) -> objmesh.PlacedModel:
        if obj.line not in self._models:
            g = obj.geometry
            path = resolve_path(self.scene, str(g["path"]))
            try:
                self._models[obj.line] = objmesh.load(path, g["position"], g["orientation"], g["scale"])
            except (OSError, objmesh.ObjError) as error:
                raise self.fail(obj.line, f"mesh: {error}") from None
        return self._models[obj.line]

    def mesh_vertices(self, obj: Object) -> List[Vec3]:
        model = self.model(obj)
        used = {v for face in model.flat for v in face} | {c[0] for face in model.smooth for c in face}
        return [model.positions[v] for v in sorted(used)]

    # ---- camera, film, integrator -------------------------------------------------

    def plane_half_size(self, point: Vec3) -> float:
        cam = self.scene.camera
        assert cam is not None
        far = [cam.position] + [light.position for light in self.scene.lights]
        if self.bounds is not None:
            low, high = self.bounds
            far += [(x, y, z) for x in (low[0], high[0]) for y in (low[1], high[1]) for z in (low[2], high[2])]
        return PLANE_REACH * max(1.0, max(length(sub(p, point)) for p in far))

    def sensor(self, width: int, height: int, spp: int, seed: int) -> Dict:
        cam = self.scene.camera
        assert cam is not None
        right, up = camera_right_up(cam.direction)
        left = scale(right, -1.0)
        planes = [o for o in self.scene.objects if o.kind == "pl"]
        reach = max([self.plane_half_size(o.geometry["point"]) for o in planes] + [1e4])
        sensor: Dict = {
            "type": "perspective",
            "fov_axis": "x",
            "fov": min(cam.fov, 179.9),
            "near_clip": 1e-4,
            "far_clip": 10.0 * reach,
            "to_world": affine(left, up, cam.direction, cam.position),
            "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "box"},
                     "pixel_format": "rgb", "component_format": "float32"},
            "sampler": {"type": "independent", "sample_count": spp, "seed": seed},
        }
        if self.scene.dof is not None and self.scene.dof[0] > 0.0:
            sensor["type"] = "thinlens"
            sensor["aperture_radius"] = float(self.scene.dof[0])
            sensor["focus_distance"] = float(self.scene.dof[1])
        return sensor

    # ---- lights -----------------------------------------------------------------

    def light_intensity(self, light) -> Vec3:
        d = light_distance(self.scene, light.position, self.mesh_vertices)
        return scale(light.rgb, math.pi * light.ratio * d * d)

    def emitters(self) -> Dict[str, Dict]:
        out: Dict[str, Dict] = {}
        assert self.scene.ambient is not None
        ratio, color = self.scene.ambient
        sky = scale(color, ratio)
        if any(c > 0.0 for c in sky):
            out["sky"] = {"type": "constant", "radiance": bsdfs.rgb(sky)}
        for i, light in enumerate(self.scene.lights):
            intensity = self.light_intensity(light)
            if light.radius > 0.0:
                radiance = scale(intensity, 1.0 / (math.pi * light.radius ** 2))
                black = {"type": "diffuse", "reflectance": bsdfs.rgb((0.0, 0.0, 0.0))}
                out[f"light{i}"] = shapes.sphere(light.position, light.radius, black,
                                                 {"type": "area", "radiance": bsdfs.rgb(radiance)})
            else:
                out[f"light{i}"] = {"type": "point", "position": list(light.position),
                                    "intensity": bsdfs.rgb(intensity)}
        return out

    # ---- objects ----------------------------------------------------------------

    def appearance(self, obj: Object, half_size: Optional[float] = None):
        """(material, color texture dict) of an object; `half_size` is the
        rectangle's for planes and squares (textures need it)."""
        names = list(obj.names)
        material = bsdfs.DEFAULT_CLASSIC
        if names:
            name = names.pop(0)
            if name not in self.scene.materials:
                what = "a texture" if name in self.scene.textures else "not defined"
                raise self.fail(obj.line, f"material `{name}` is {what} (the first name must be a material)")
            material = self.scene.materials[name]
        color = bsdfs.rgb(material.rgb if material is not bsdfs.DEFAULT_CLASSIC else obj.rgb)
        for name in names:
            texture = self.scene.textures.get(name)
            if texture is None:
                raise self.fail(obj.line, f"texture `{name}` is not defined")
            if texture.kind == "TC" and obj.kind in ("pl", "sq") and half_size is not None:
                g = obj.geometry
                center = g["point"] if obj.kind == "pl" else g["center"]
                color = textures.checkerboard(self.scene, texture, obj.kind, center, g["normal"], half_size,
                                              obj.line)
            else:
                raise self.fail(obj.line, f"texture `{name}` ({texture.kind}) on `{obj.kind}` cannot be converted "
                                "exactly; only TC checkerboards on axis-aligned planes and squares are supported")
        return material, color

    def bsdf_and_emitter(self, obj: Object, half_size: Optional[float] = None):
        material, color = self.appearance(obj, half_size)
        emitter = None
        try:
            if material.kind == "pbr":
                bsdf = bsdfs.pbr_bsdf(material, color, self.blend)
            else:
                bsdf = bsdfs.classic_bsdf(material, color, self.blend)
        except ValueError as error:
            raise self.fail(obj.line, f"material `{material.name}`: {error}") from None
        if material.kind == "pbr" and material.emission_strength > 0.0:
            radiance = scale(material.emission_rgb, material.emission_strength)
            emitter = {"type": "area", "radiance": bsdfs.rgb(radiance)}
        return bsdf, emitter

    def shapes_of(self, obj: Object) -> List[Dict]:
        g = obj.geometry
        if obj.kind == "pl":
            half = self.plane_half_size(g["point"])
            bsdf, emitter = self.bsdf_and_emitter(obj, half)
            if emitter is not None:
                raise self.fail(obj.line, "an emissive plane (an infinite area light) cannot be converted exactly")
            return [shapes.rectangle(g["point"], g["normal"], half, bsdf)]
        if obj.kind == "sq":
            bsdf, emitter = self.bsdf_and_emitter(obj, g["side"] / 2)
            return [shapes.rectangle(g["center"], g["normal"], g["side"] / 2, bsdf, emitter)]
        bsdf, emitter = self.bsdf_and_emitter(obj)
        if obj.kind == "sp":
            return [shapes.sphere(g["center"], g["diameter"] / 2, bsdf, emitter)]
        if obj.kind == "cy":
            return shapes.cylinder(g["center"], g["axis"], g["diameter"], g["height"], bsdf, emitter)
        if obj.kind == "co":
            return shapes.cone(g["apex"], g["axis"], g["radius"], g["height"], bsdf, emitter)
        if obj.kind == "tr":
            v1, v2, v3 = g["v1"], g["v2"], g["v3"]
            if length(cross(sub(v2, v1), sub(v3, v1))) == 0.0:
                raise self.fail(obj.line, "a triangle of zero area")
            return [shapes.triangle(v1, v2, v3, bsdf, emitter)]
        if obj.kind == "mesh":
            return shapes.obj_model(self.model(obj), bsdf, emitter)
        raise self.fail(obj.line, f"`{obj.kind}` is not supported")

    # ---- the whole scene ----------------------------------------------------------

    def mitsuba_dict(self, spp: int, seed: int = 0, width: Optional[int] = None, height: Optional[int] = None,
                     bounces: Optional[int] = None) -> Dict:
        cam = self.scene.camera
        assert cam is not None
        w, h = self.scene.resolution
        if width is not None:
            w, h = width, (height if height is not None else max(1, round(h * width / w)))
        elif height is not None:
            w, h = max(1, round(w * height / h)), height
        depth = (cam.bounces if bounces is None else bounces) + 2
        out: Dict = {
            "type": "scene",
            "integrator": {"type": "path", "max_depth": depth},
            "sensor": self.sensor(w, h, spp, seed),
        }
        out.update(self.emitters())
        for obj in self.scene.objects:
            for i, shape in enumerate(self.shapes_of(obj)):
                out[f"line{obj.line}_{obj.kind}{i}"] = shape
        return out


def convert_file(path: str, spp: int, seed: int = 0, blend: str = "auto", **size) -> Dict:
    """The Mitsuba dict of the `.rt` file at `path` (see `Converter.mitsuba_dict`)."""
    return Converter(parse_file(os.fspath(path)), blend).mitsuba_dict(spp, seed, **size)
