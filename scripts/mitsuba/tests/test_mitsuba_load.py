"""Every reference scene converts and loads in Mitsuba 3, and the loaded
scene has what the converter meant: the shapes' total area, the emitters,
the camera's field of view; a converted mesh keeps its vertices, faces and
emitting side (scalar_rgb, in this process)."""

import math

import pytest
from conftest import SCENES

import convert

mi = pytest.importorskip("mitsuba")  # the venv of .ci/run always has it


@pytest.fixture(scope="module", autouse=True)
def scalar_variant():
    import mitsuba_load

    mitsuba_load.setup("scalar_rgb")


def _norm(matrix, j):
    return math.sqrt(sum(matrix[i][j] ** 2 for i in range(3)))


def area(shape) -> float:
    """The surface area a converter shape dict means."""
    kind = shape["type"]
    if kind == "sphere":
        return 4 * math.pi * shape["radius"] ** 2
    if kind == "rectangle":
        return 4 * _norm(shape["to_world"], 0) * _norm(shape["to_world"], 1)
    if kind == "disk":
        return math.pi * _norm(shape["to_world"], 0) * _norm(shape["to_world"], 1)
    if kind == "cylinder":
        length = math.dist(shape["p0"], shape["p1"])
        return 2 * math.pi * shape["radius"] * length
    assert kind == "minirt_mesh"
    total = 0.0
    for face in shape["faces"]:
        a, b, c = (shape["positions"][i] for i in face)
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        total += 0.5 * math.sqrt((u[1] * v[2] - u[2] * v[1]) ** 2 + (u[2] * v[0] - u[0] * v[2]) ** 2
                                 + (u[0] * v[1] - u[1] * v[0]) ** 2)
    return total


@pytest.mark.parametrize("path", sorted(SCENES.glob("*.rt")), ids=lambda p: p.stem)
def test_every_reference_scene_loads(path):
    import mitsuba_load

    description = convert.convert_file(str(path), spp=4)
    scene = mitsuba_load.load(description)
    # Mitsuba merges meshes that share a BSDF, so compare total areas, not counts.
    wanted_area = sum(area(v) for v in description.values() if isinstance(v, dict) and "bsdf" in v)
    assert sum(shape.surface_area() for shape in scene.shapes()) == pytest.approx(wanted_area, rel=1e-5)
    wanted_emitters = sum(1 for v in description.values() if isinstance(v, dict) and v.get("type") in
                          ("constant", "point") or isinstance(v, dict) and "emitter" in v)
    assert len(scene.emitters()) == wanted_emitters
    sensor = scene.sensors()[0]
    params = mi.traverse(sensor)
    assert params["x_fov"] == pytest.approx(description["sensor"]["fov"], rel=1e-5)


def test_a_loaded_mesh_keeps_its_vertices_faces_and_emitter():
    import mitsuba_load

    description = {"type": "scene", "tri": {
        "type": "minirt_mesh", "positions": [(0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (0.0, 1.0, 0.0)],
        "faces": [(0, 1, 2)], "normals": None, "bsdf": {"type": "diffuse"},
        "emitter": {"type": "area", "radiance": {"type": "rgb", "value": [1.0, 2.0, 3.0]}}}}
    scene = mitsuba_load.load(description)
    (mesh,) = scene.shapes()
    assert mesh.surface_area() == pytest.approx(1.0)
    params = mi.traverse(mesh)
    assert list(params["vertex_positions"]) == [0, 0, 0, 2, 0, 0, 0, 1, 0]
    assert mesh.emitter() is not None and len(scene.emitters()) == 1
    # The face normal is (v2 - v1) x (v3 - v1) = +Z: the side the area light emits from.
    si = mi.SurfaceInteraction3f()
    ray = mi.Ray3f([0.5, 0.25, 1.0], [0.0, 0.0, -1.0])
    si = scene.ray_intersect(ray)
    assert si.is_valid() and si.n[2] == pytest.approx(1.0)
    assert math.isclose(mesh.emitter().eval(si)[2], 3.0)
