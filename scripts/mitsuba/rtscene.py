"""Reads a `.rt` scene file (docs/format.md ("Lexical rules"; "Scene-wide elements", "Objects"), with the
path-mode extensions of section 5) into plain Python records, for the
Mitsuba 3 converter (`convert.py`).

This is not a second validator: minirt's own parser is the one that checks
scenes. It reads well-formed files exactly (numbers, V3, RGB, defaults,
trailing comments, `l`/`c` aliases) and raises `RtError` naming the file and
line of anything it cannot read, so a malformed test scene fails loudly
instead of converting into something else.
"""

import math
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

Vec3 = Tuple[float, float, float]


class RtError(Exception):
    """A line the converter cannot read or cannot convert exactly:
    `FILE:LINE: message`."""

    def __init__(self, path: str, line: int, message: str):
        super().__init__(f"{path}:{line}: {message}")
        self.path, self.line, self.message = path, line, message


@dataclass
class Camera:
    position: Vec3
    direction: Vec3  # unit length
    fov: float  # horizontal, degrees
    samples: int = 100
    bounces: int = 3
    line: int = 0


@dataclass
class Light:
    position: Vec3
    ratio: float
    rgb: Vec3  # file values / 255
    radius: float = 0.0
    line: int = 0


@dataclass
class Material:
    """`M`, `MA` (kind 'classic') or `mat` (kind 'pbr'); colors / 255."""

    name: str
    kind: str
    rgb: Vec3
    reflection: float = 0.0
    diffuse: float = 0.9
    specular: float = 0.1
    shininess: float = 5.0
    metallic: float = 0.0
    roughness: float = 0.0
    ior: float = 1.5
    transmission: float = 0.0
    emission_strength: float = 0.0
    emission_rgb: Vec3 = (0.0, 0.0, 0.0)
    line: int = 0


@dataclass
class Texture:
    """`TC`, `TF`, `TUC` or `B`: kind is the identifier."""

    name: str
    kind: str
    fields: List[str]
    line: int = 0


@dataclass
class Object:
    """One object line: kind is its identifier, `geometry` its parsed shape
    fields (by name), `rgb` its color / 255, `names` the trailing material and
    texture names."""

    kind: str
    geometry: Dict[str, object]
    rgb: Vec3
    names: List[str]
    line: int = 0


@dataclass
class Scene:
    path: str
    camera: Optional[Camera] = None
    ambient: Optional[Tuple[float, Vec3]] = None  # (ratio, rgb / 255)
    resolution: Tuple[int, int] = (1200, 800)
    path_mode: bool = False
    dof: Optional[Tuple[float, float]] = None  # (aperture radius, focus distance)
    lights: List[Light] = field(default_factory=list)
    objects: List[Object] = field(default_factory=list)
    materials: Dict[str, Material] = field(default_factory=dict)
    textures: Dict[str, Texture] = field(default_factory=dict)


def number(text: str, path: str, line: int, what: str) -> float:
    """A finite decimal number (docs/format.md, "Lexical rules")."""
    lowered = text.lower()
    if any(word in lowered for word in ("nan", "inf", "0x")):
        raise RtError(path, line, f"{what}: {text!r} is not a finite decimal number")
    try:
        value = float(text)
    except ValueError:
        raise RtError(path, line, f"{what}: {text!r} is not a number") from None
    if not math.isfinite(value) or abs(value) > 2147483648.0:
        raise RtError(path, line, f"{what}: {text!r} is out of range")
    return value


def vector(text: str, path: str, line: int, what: str) -> Vec3:
    parts = text.split(",")
    if len(parts) != 3:
        raise RtError(path, line, f"{what}: expected x,y,z, found {text!r}")
    x, y, z = (number(p, path, line, what) for p in parts)
    return (x, y, z)


def direction(text: str, path: str, line: int, what: str) -> Vec3:
    """An orientation, normal or axis: components in [-1, 1], not all zero;
    normalized."""
    v = vector(text, path, line, what)
    if any(abs(c) > 1.0 for c in v) or all(c == 0.0 for c in v):
        raise RtError(path, line, f"{what}: {text!r} must have components in [-1,1], not all zero")
    length = math.sqrt(sum(c * c for c in v))
    return (v[0] / length, v[1] / length, v[2] / length)


def rgb(text: str, path: str, line: int, what: str) -> Vec3:
    """Three whole numbers in 0..=255 (within 0.01 of an integer), / 255."""
    parts = text.split(",")
    if len(parts) != 3:
        raise RtError(path, line, f"{what}: expected R,G,B, found {text!r}")
    out = []
    for p in parts:
        value = number(p, path, line, what)
        whole = round(value)
        if abs(value - whole) > 0.01 or not 0 <= whole <= 255:
            raise RtError(path, line, f"{what}: {p!r} is not a whole number in 0..=255")
        out.append(whole / 255.0)
    return (out[0], out[1], out[2])


# Object identifiers: the geometry fields after the id, as (name, reader).
_GEOMETRY = {
    "sp": [("center", "v3"), ("diameter", "pos")],
    "pl": [("point", "v3"), ("normal", "dir")],
    "cy": [("center", "v3"), ("axis", "dir"), ("diameter", "pos"), ("height", "pos")],
    "co": [("apex", "v3"), ("axis", "dir"), ("radius", "pos"), ("height", "pos")],
    "tr": [("v1", "v3"), ("v2", "v3"), ("v3", "v3")],
    "sq": [("center", "v3"), ("normal", "dir"), ("side", "pos")],
    "mesh": [("path", "str"), ("position", "v3"), ("orientation", "dir"), ("scale", "pos")],
}


def _strip_comment(raw: str) -> str:
    text = raw.strip()
    if text.startswith("#"):
        return ""
    for i, ch in enumerate(text):
        if ch == "#" and i > 0 and text[i - 1] in " \t":
            return text[:i].strip()
    return text


def parse_text(text: str, path: str = "<text>") -> Scene:
    """Parses the text of a `.rt` file; `path` names it in errors and is the
    directory relative paths (meshes) are found against."""
    scene = Scene(path=path)
    for number_, raw in enumerate(text.splitlines(), start=1):
        fields = _strip_comment(raw).split()
        if fields:
            _element(scene, fields, path, number_)
    if scene.camera is None:
        raise RtError(path, 0, "the scene has no camera (C)")
    if scene.ambient is None:
        raise RtError(path, 0, "the scene has no ambient light (A)")
    return scene


def parse_file(path: str) -> Scene:
    with open(path, encoding="utf-8") as f:
        return parse_text(f.read(), path)


def _count(fields: List[str], low: int, high: int, path: str, line: int) -> None:
    given = len(fields) - 1
    if not low <= given <= high:
        want = str(low) if low == high else f"{low} to {high}"
        raise RtError(path, line, f"`{fields[0]}` takes {want} fields, found {given}")


def _element(scene: Scene, f: List[str], path: str, line: int) -> None:
    kind = f[0]
    if kind in ("C", "c"):
        _count(f, 3, 6, path, line)
        if scene.camera is not None:
            if kind == "c":
                return  # older subject: the first camera is used
            raise RtError(path, line, "a second camera")
        cam = Camera(vector(f[1], path, line, "camera position"), direction(f[2], path, line, "camera orientation"),
                     number(f[3], path, line, "FOV"), line=line)
        if not 0 < cam.fov <= 180:
            raise RtError(path, line, f"FOV must be in (0, 180], found {f[3]}")
        if len(f) > 4:
            cam.samples = int(number(f[4], path, line, "samples"))
        if len(f) > 5:
            cam.bounces = int(number(f[5], path, line, "bounces"))
        scene.camera = cam
    elif kind == "A":
        _count(f, 2, 2, path, line)
        scene.ambient = (number(f[1], path, line, "ambient ratio"), rgb(f[2], path, line, "ambient color"))
    elif kind in ("L", "l"):
        _count(f, 2, 4, path, line)
        light = Light(vector(f[1], path, line, "light position"), number(f[2], path, line, "light intensity"),
                      rgb(f[3], path, line, "light color") if len(f) > 3 else (1.0, 1.0, 1.0), line=line)
        if len(f) > 4:
            light.radius = number(f[4], path, line, "light radius")
            if light.radius < 0:
                raise RtError(path, line, f"light radius must be >= 0, found {f[4]}")
        scene.lights.append(light)
    elif kind == "R":
        _count(f, 2, 2, path, line)
        scene.resolution = (int(number(f[1], path, line, "width")), int(number(f[2], path, line, "height")))
    elif kind == "PT":
        _count(f, 0, 0, path, line)
        scene.path_mode = True
    elif kind == "DOF":
        _count(f, 2, 2, path, line)
        scene.dof = (number(f[1], path, line, "aperture radius"), number(f[2], path, line, "focus distance"))
    elif kind in ("M", "MA", "mat"):
        _material(scene, f, path, line)
    elif kind in ("TC", "TF", "TUC", "B"):
        if len(f) < 3:
            raise RtError(path, line, f"`{kind}` needs a name and its fields")
        scene.textures[f[1]] = Texture(f[1], kind, f[2:], line)
    elif kind in _GEOMETRY:
        _object(scene, f, path, line)
    else:
        raise RtError(path, line, f"unknown identifier `{kind}`")


def _material(scene: Scene, f: List[str], path: str, line: int) -> None:
    kind = f[0]
    counts = {"M": 3, "MA": 6, "mat": 8}
    _count(f, counts[kind], counts[kind], path, line)
    name = f[1]
    if name in scene.materials:
        raise RtError(path, line, f"material `{name}` is defined twice")
    color = rgb(f[2], path, line, "material color")
    last = 8 if kind == "mat" else len(f)
    nums = [number(v, path, line, f"material {name}") for v in f[3:last]]
    if kind == "mat":
        emission_rgb = rgb(f[8], path, line, "emission color")
        scene.materials[name] = Material(name, "pbr", color, metallic=nums[0], roughness=nums[1], ior=nums[2],
                                         transmission=nums[3], emission_strength=nums[4],
                                         emission_rgb=emission_rgb, line=line)
    elif kind == "M":
        scene.materials[name] = Material(name, "classic", color, reflection=nums[0], line=line)
    else:
        scene.materials[name] = Material(name, "classic", color, reflection=nums[0], diffuse=nums[1],
                                         specular=nums[2], shininess=nums[3], line=line)


def _object(scene: Scene, f: List[str], path: str, line: int) -> None:
    kind = f[0]
    spec = _GEOMETRY[kind]
    if len(f) < len(spec) + 2:
        raise RtError(path, line, f"`{kind}` needs {len(spec)} geometry fields and a color")
    if len(f) > len(spec) + 5:
        raise RtError(path, line, f"`{kind}` has too many fields")
    geometry: Dict[str, object] = {}
    for (name, reader), text in zip(spec, f[1:]):
        what = f"{kind} {name}"
        if reader == "v3":
            geometry[name] = vector(text, path, line, what)
        elif reader == "dir":
            geometry[name] = direction(text, path, line, what)
        elif reader == "pos":
            value = number(text, path, line, what)
            if value <= 0:
                raise RtError(path, line, f"{what} must be > 0, found {text}")
            geometry[name] = value
        else:
            geometry[name] = text
    color = rgb(f[len(spec) + 1], path, line, f"{kind} color")
    scene.objects.append(Object(kind, geometry, color, f[len(spec) + 2:], line))


def resolve_path(scene: Scene, relative: str) -> str:
    """A file named in the scene: against the scene's directory, then the
    working directory (docs/format.md, "Scene-wide elements", "Objects")."""
    if os.path.isabs(relative):
        return relative
    beside = os.path.join(os.path.dirname(os.path.abspath(scene.path)), relative)
    return beside if os.path.exists(beside) else os.path.abspath(relative)
