"""The converter's output (convert.py), checked as plain data against
docs/format.md ("Path mode"): camera, film, integrator, lights and their units,
materials and their blends, shapes, emission, textures and refusals. No
Mitsuba needed."""

import math
import random

import pytest

import bsdfs
from convert import Converter
from frames import apply3, cross, dot, length, normalize, rotation_y_to, sub, tangent_frame
from rtscene import RtError, parse_text

HEAD = "A 0.2 255,255,255\nC 0,1,5 0,0,-1 60 16 3\n"


def convert(text, **kw):
    scene = parse_text(HEAD + text if not text.lstrip().startswith(("C ", "R ", "A ")) else text, "test.rt")
    return Converter(scene, kw.pop("blend", "auto")).mitsuba_dict(kw.pop("spp", 16), **kw)


def shapes(d):
    return {k: v for k, v in d.items() if k.startswith("line")}


def column(matrix, j):
    return tuple(matrix[i][j] for i in range(3))


def close(a, b, tol=1e-9):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


# ---- camera, film, integrator ------------------------------------------------------


def test_camera_looking_down_minus_z_has_left_along_minus_x():
    d = convert("R 64 48\nA 0 0,0,0\nC 1,2,3 0,0,-1 70 8 4\n")
    s = d["sensor"]
    assert (s["type"], s["fov_axis"], s["fov"]) == ("perspective", "x", 70.0)
    m = s["to_world"]
    assert close(column(m, 0), (-1, 0, 0)) and close(column(m, 1), (0, 1, 0)) and close(column(m, 2), (0, 0, -1))
    assert close(column(m, 3), (1, 2, 3))
    film = s["film"]
    assert (film["width"], film["height"], film["rfilter"], film["component_format"]) == (
        64, 48, {"type": "box"}, "float32")
    assert d["integrator"] == {"type": "path", "max_depth": 6}
    assert s["sampler"] == {"type": "independent", "sample_count": 16, "seed": 0}


def test_camera_parallel_to_y_takes_z_as_up_and_180_degrees_is_179_9():
    d = convert("A 0 0,0,0\nC 0,5,0 0,-1,0 180\n")
    m = d["sensor"]["to_world"]
    assert close(column(m, 1), (0, 0, 1)) and close(column(m, 2), (0, -1, 0))
    # left = up x forward = Z x -Y = +X (so right, forward x up, is -X).
    assert close(column(m, 0), (1, 0, 0))
    assert d["sensor"]["fov"] == 179.9


def test_oblique_camera_frame_is_orthonormal_with_up_in_the_y_plane():
    d = convert("A 0 0,0,0\nC 0,0,0 0.3,-0.5,-1 60\n")
    m = d["sensor"]["to_world"]
    left, up, forward = column(m, 0), column(m, 1), column(m, 2)
    for a, b in ((left, up), (up, forward), (left, forward)):
        assert abs(dot(a, b)) < 1e-12
    assert close(cross(left, up), forward)  # Mitsuba's camera frame is right-handed
    assert abs(left[1]) < 1e-12 and up[1] > 0  # no roll: left is horizontal


def test_width_alone_keeps_the_aspect_ratio_and_bounces_set_max_depth():
    d = convert("R 120 80\n" + HEAD, width=60, bounces=0)
    assert (d["sensor"]["film"]["width"], d["sensor"]["film"]["height"]) == (60, 40)
    assert d["integrator"]["max_depth"] == 2


def test_dof_is_a_thin_lens_and_a_zero_radius_a_pinhole():
    d = convert("DOF 0.25 4.5\n")
    assert (d["sensor"]["type"], d["sensor"]["aperture_radius"], d["sensor"]["focus_distance"]) == (
        "thinlens", 0.25, 4.5)
    assert convert("DOF 0 4.5\n")["sensor"]["type"] == "perspective"


# ---- lights ----------------------------------------------------------------------


def test_sky_radiance_is_ratio_times_color_and_a_black_sky_is_left_out():
    d = convert("A 0.5 255,51,0\nC 0,0,5 0,0,-1 60\n")
    assert d["sky"] == {"type": "constant", "radiance": {"type": "rgb", "value": [0.5, 0.1, 0.0]}}
    assert "sky" not in convert("A 0 255,255,255\nC 0,0,5 0,0,-1 60\n")
    assert "sky" not in convert("A 1 0,0,0\nC 0,0,5 0,0,-1 60\n")


def test_point_light_intensity_is_pi_ratio_rgb_d_squared():
    # Objects' box: the sphere (1..3, -1..1, -1..1) and the cylinder
    # (-1..1 x 0..4 x -1..1 for an upright one of diameter 2, height 4,
    # centre 0,2,0): union -1..3 x -1..4 x -1..1, centre (1, 1.5, 0).
    d = convert("L 1,1.5,6 0.5 255,127.5,0\nsp 2,0,0 2 255,255,255\ncy 0,2,0 0,1,0 2 4 255,255,255\n"
                "pl 0,-50,0 0,1,0 255,255,255\n".replace("127.5", "51"))
    light = d["light0"]
    assert light["type"] == "point" and light["position"] == [1.0, 1.5, 6.0]
    expected = [math.pi * 0.5 * c * 36.0 for c in (1.0, 0.2, 0.0)]
    assert close(light["intensity"]["value"], expected, 1e-9)


def test_without_finite_objects_d_is_the_distance_to_the_camera_and_below_1e6_it_is_1():
    d = convert("L 0,4,5 1 255,255,255\npl 0,0,0 0,1,0 255,255,255\n")
    assert close(d["light0"]["intensity"]["value"], [math.pi * 9.0] * 3)  # camera at 0,1,5
    d = convert("L 0,0,0 1 255,255,255\nsp 0,0,0 2 255,255,255\n")
    assert close(d["light0"]["intensity"]["value"], [math.pi] * 3)


def test_square_bounds_follow_minirt_orbit_rule_the_circle_through_the_corners():
    # docs/format.md says "the exact box"; minirt's scene_bounds (scene/bounds.rs) boxes a
    # square by the circle through its corners. A floor square of side 2 at
    # the origin reaches +-sqrt(2) in x; with a sphere reaching x = 3.5 the
    # centre is x = (3.5 - sqrt 2) / 2, not (3.5 - 1) / 2.
    d = convert("L 0,0,0 1 255,255,255\nsq 0,0,0 0,1,0 2 255,255,255\nsp 3,0,0 1 255,255,255\n")
    center_x = (3.5 - math.sqrt(2)) / 2
    assert close(d["light0"]["intensity"]["value"], [math.pi * center_x ** 2] * 3, 1e-9)


def test_sphere_light_has_radiance_i_over_pi_r_squared_and_reflects_nothing():
    d = convert("L 0,3,0 0.8 255,255,255 0.5\nsp 0,0,0 2 255,255,255\n")
    light = d["light0"]
    i = math.pi * 0.8 * 9.0
    assert (light["type"], light["center"], light["radius"]) == ("sphere", [0.0, 3.0, 0.0], 0.5)
    assert light["emitter"]["type"] == "area"
    assert close(light["emitter"]["radiance"]["value"], [i / (math.pi * 0.25)] * 3, 1e-9)
    assert light["bsdf"] == {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.0, 0.0, 0.0]}}


# ---- materials -----------------------------------------------------------------------


def bsdf_of(text):
    (shape,) = shapes(convert(text)).values()
    return shape["bsdf"]


def test_no_material_is_the_classic_default_diffuse_09_and_glossy_01_of_shininess_5():
    b = bsdf_of("sp 0,0,0 1 255,0,51\n")
    assert b["type"] == "twosided"
    blend = b["bsdf"]
    assert (blend["type"], blend["weight"]) == ("blendbsdf", 0.1)
    assert blend["bsdf_0"]["type"] == "diffuse"
    assert blend["bsdf_0"]["reflectance"]["value"] == pytest.approx([0.9, 0.0, 0.18])
    glossy = blend["bsdf_1"]
    assert (glossy["type"], glossy["material"], glossy["distribution"]) == ("roughconductor", "none", "ggx")
    assert glossy["alpha"] == pytest.approx(math.sqrt(2 / 7))
    assert "specular_reflectance" not in glossy  # white


def test_classic_mirror_part_is_a_white_conductor_blended_exactly():
    b = bsdf_of("sp 0,0,0 1 255,0,0 m\nMA m 0,255,0 0.3 0.6 0.4 198\n")["bsdf"]
    assert (b["type"], b["weight"]) == ("exactblend", 0.3)  # a delta lobe over smooth ones
    assert b["bsdf_1"] == {"type": "conductor", "material": "none"}
    rest = b["bsdf_0"]
    assert (rest["type"], rest["weight"]) == ("blendbsdf", 0.4)
    assert rest["bsdf_0"]["reflectance"]["value"] == [0.0, 0.6, 0.0]  # kd * the material's K, not the object's
    assert rest["bsdf_1"]["alpha"] == pytest.approx(0.1)


def test_m_is_reflection_over_the_defaults_and_a_full_mirror_is_one_conductor():
    b = bsdf_of("sp 0,0,0 1 255,0,0 m\nM m 255,255,255 1\n")
    assert b == {"type": "twosided", "bsdf": {"type": "conductor", "material": "none"}}


def test_mat_opaque_blend_is_plastic_and_metal_in_twosided():
    b = bsdf_of("sp 0,0,0 1 255,0,0 m\nmat m 51,102,255 0.25 0 1.4 0 0 0,0,0\n")
    assert b["type"] == "twosided"
    blend = b["bsdf"]
    assert (blend["type"], blend["weight"]) == ("exactblend", 0.25)
    color = {"type": "rgb", "value": [0.2, 0.4, 1.0]}
    assert blend["bsdf_0"] == {"type": "plastic", "diffuse_reflectance": color, "int_ior": 1.4, "ext_ior": 1.0,
                               "nonlinear": False}
    assert blend["bsdf_1"] == {"type": "conductor", "material": "none", "specular_reflectance": color}


def test_rough_mat_lobes_are_ggx_with_alpha_roughness_squared_and_blend_in_blendbsdf():
    b = bsdf_of("sp 0,0,0 1 255,0,0 m\nmat m 255,255,255 0.5 0.6 1.7 0.3 0 0,0,0\n")
    assert (b["type"], b["weight"]) == ("blendbsdf", 0.3)
    glass = b["bsdf_1"]
    assert glass == {"type": "roughdielectric", "distribution": "ggx", "alpha": pytest.approx(0.36),
                     "int_ior": 1.7, "ext_ior": 1.0, "specular_transmittance": {"type": "rgb", "value": [1, 1, 1]}}
    opaque = b["bsdf_0"]
    assert opaque["type"] == "twosided"  # only around the opaque lobes
    plastic, metal = opaque["bsdf"]["bsdf_0"], opaque["bsdf"]["bsdf_1"]
    assert (plastic["type"], plastic["alpha"], plastic["distribution"]) == ("roughplastic", pytest.approx(0.36), "ggx")
    assert (metal["type"], metal["alpha"], metal["material"]) == ("roughconductor", pytest.approx(0.36), "none")


def test_pure_glass_is_one_dielectric_and_rough_glass_of_ior_1_is_a_dielectric_too():
    assert bsdf_of("sp 0,0,0 1 255,0,0 m\nmat m 255,255,255 0 0 1.5 1 0 0,0,0\n") == {
        "type": "dielectric", "int_ior": 1.5, "ext_ior": 1.0,
        "specular_transmittance": {"type": "rgb", "value": [1.0, 1.0, 1.0]}}
    assert bsdf_of("sp 0,0,0 1 255,0,0 m\nmat m 255,255,255 0 0.5 1 1 0 0,0,0\n")["type"] == "dielectric"


def test_rough_plastic_of_ior_1_is_refused_with_its_line():
    with pytest.raises(RtError, match=r"test.rt:3: .*roughplastic needs ior > 1"):
        convert("sp 0,0,0 1 255,0,0 m\nmat m 255,255,255 0 0.5 1 0 0 0,0,0\n")


def test_blend_choice_auto_only_avoids_blendbsdf_where_it_is_biased():
    smooth = {"type": "diffuse"}
    assert not bsdfs.needs_exact_blend(smooth, {"type": "roughconductor"})
    assert bsdfs.needs_exact_blend(smooth, {"type": "conductor"})
    assert bsdfs.needs_exact_blend({"type": "plastic"}, {"type": "conductor"})  # plastic has a diffuse base
    assert not bsdfs.needs_exact_blend({"type": "conductor"}, {"type": "dielectric"})
    assert bsdfs.needs_exact_blend({"type": "twosided", "bsdf": smooth}, {"type": "dielectric"})


# ---- emission --------------------------------------------------------------------------


def test_emissive_mat_puts_an_area_emitter_of_e_rgb_on_every_piece():
    d = convert("cy 0,0,0 0,1,0 1 2 255,255,255 lamp\nmat lamp 255,255,255 0 1 1.5 0 4 255,127.5,0\n"
                .replace("127.5", "51"))
    pieces = list(shapes(d).values())
    assert [p["type"] for p in pieces] == ["cylinder", "disk", "disk"]
    for p in pieces:
        assert p["emitter"] == {"type": "area", "radiance": {"type": "rgb", "value": [4.0, 0.8, 0.0]}}


def test_an_emissive_plane_is_refused():
    with pytest.raises(RtError, match=r"test.rt:3: an emissive plane"):
        convert("pl 0,0,0 0,1,0 255,255,255 lamp\nmat lamp 255,255,255 0 1 1.5 0 4 255,255,255\n")


# ---- shapes ----------------------------------------------------------------------------


def test_plane_is_a_large_rectangle_in_its_tangent_frame_with_its_normal_as_written():
    d = convert("L 0,10,0 1 255,255,255\npl 0,-1,0 0,-1,0 255,255,255\n")
    (rect,) = shapes(d).values()
    m = rect["to_world"]
    tangent, bitangent = tangent_frame((0.0, -1.0, 0.0))
    half = length(column(m, 0))
    assert half == pytest.approx(1000.0 * 11.0)  # 1000 x the farthest of camera, light and objects
    assert close(normalize(column(m, 0)), tangent) and close(normalize(column(m, 1)), bitangent)
    assert close(column(m, 2), (0.0, -1.0, 0.0)) and close(column(m, 3), (0.0, -1.0, 0.0))
    assert d["sensor"]["far_clip"] > 2 * half


def test_square_is_a_rectangle_of_half_its_side_and_triangle_one_face_in_file_order():
    d = convert("sq 1,2,3 1,0,0 4 255,255,255\ntr 0,0,0 1,0,0 0,1,0 255,255,255\n")
    rect, tri = shapes(d).values()
    assert length(column(rect["to_world"], 0)) == pytest.approx(2.0)
    assert close(column(rect["to_world"], 2), (1.0, 0.0, 0.0)) and close(column(rect["to_world"], 3), (1, 2, 3))
    assert tri["type"] == "minirt_mesh" and tri["faces"] == [(0, 1, 2)] and tri["normals"] is None
    assert tri["positions"] == [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]


def test_cylinder_is_a_tube_between_its_ends_and_two_outward_caps():
    d = convert("cy 1,1,1 0,0,1 2 4 255,255,255\n")
    tube, top, bottom = shapes(d).values()
    assert (tube["p0"], tube["p1"], tube["radius"]) == ([1.0, 1.0, -1.0], [1.0, 1.0, 3.0], 1.0)
    assert close(column(top["to_world"], 3), (1, 1, 3)) and close(column(top["to_world"], 2), (0, 0, 1))
    assert close(column(bottom["to_world"], 3), (1, 1, -1)) and close(column(bottom["to_world"], 2), (0, 0, -1))
    assert length(column(top["to_world"], 0)) == pytest.approx(1.0)


def test_cone_side_lies_on_the_cone_faces_outward_and_the_base_disk_faces_along_the_axis():
    apex, axis, r, h = (0.5, 2.0, -1.0), normalize((0.2, -1.0, 0.3)), 0.8, 1.5
    d = convert(f"co {apex[0]},{apex[1]},{apex[2]} 0.2,-1,0.3 {r} {h} 255,255,255\n")
    side, base = shapes(d).values()
    positions = side["positions"]
    for p in positions:
        along = dot(sub(p, apex), axis)
        radial = length(sub(sub(p, apex), tuple(along * a for a in axis)))
        assert along == pytest.approx(h) and radial == pytest.approx(r) or length(sub(p, apex)) < 1e-12
    for face in side["faces"]:
        a, b, c = (positions[i] for i in face)
        normal = cross(sub(b, a), sub(c, a))
        centroid = tuple((x + y + z) / 3 for x, y, z in zip(a, b, c))
        middle_axis = tuple(apex[i] + axis[i] * dot(sub(centroid, apex), axis) for i in range(3))
        assert dot(normal, sub(centroid, middle_axis)) > 0  # outward
    for n in side["normals"]:
        assert dot(n, axis) == pytest.approx(-r / math.hypot(r, h))  # the true cone normal's tilt
    assert close(column(base["to_world"], 2), axis) and length(column(base["to_world"], 0)) == pytest.approx(r)


def test_mesh_vertices_are_position_plus_scale_times_the_rotation_of_y_onto_the_orientation(tmp_path):
    obj = tmp_path / "m.obj"
    obj.write_text("v 0 1 0\nv 1 0 0\nv 0 0 1\nv 0 0 0\nvn 1 0 0\nf 1 2 3\nf 1 2 4\nf 1//1 3//1 4//1\n")
    scene = parse_text(HEAD + f"mesh {obj} 1,2,3 0,0,1 2 255,255,255\n", str(tmp_path / "s.rt"))
    d = Converter(scene).mitsuba_dict(4)
    flat, smooth = shapes(d).values()
    assert flat["normals"] is None and len(flat["faces"]) == 2
    assert (1.0, 2.0, 5.0) in [tuple(round(c, 12) for c in p) for p in flat["positions"]]  # +Y -> +Z, x2, moved
    rotation = rotation_y_to((0.0, 0.0, 1.0))
    assert close(smooth["normals"][0], apply3(rotation, (1.0, 0.0, 0.0)))
    assert len(smooth["faces"]) == 1


def test_rotation_y_to_is_the_smallest_rotation():
    for target in [(1.0, 0.0, 0.0), (0.0, -1.0, 0.0), normalize((0.3, 0.5, -0.8)), (0.0, 1.0, 0.0)]:
        m = rotation_y_to(target)
        assert close(apply3(m, (0.0, 1.0, 0.0)), target)
        # the rotation axis (Y x target) is left in place
        k = cross((0.0, 1.0, 0.0), target)
        if length(k) > 0:
            assert close(apply3(m, k), k)


# ---- textures ------------------------------------------------------------------------


def minirt_parity(point, normal, s):
    nudged = [p + 1e-3 * s * n for p, n in zip(point, normal)]
    return sum(math.floor(c / s) for c in nudged) % 2


def mitsuba_checker_first(texture, uv):
    (a, b, c), (d, e, f), _ = texture["to_uv"]
    u, v = a * uv[0] + b * uv[1] + c, d * uv[0] + e * uv[1] + f
    return (u - math.floor(u) > 0.5) == (v - math.floor(v) > 0.5)  # color0


@pytest.mark.parametrize("normal, point", [((0, 1, 0), (0.3, 0.0, -0.2)), ((0, -1, 0), (0, 2.2, 0)),
                                           ((1, 0, 0), (-1.3, 0, 0)), ((0, 0, -1), (0.1, 0.2, 3.5))])
def test_tc_on_an_axis_aligned_plane_gives_minirt_parity_at_every_point(normal, point):
    s = 0.7
    text = (f"pl {point[0]},{point[1]},{point[2]} {normal[0]},{normal[1]},{normal[2]} 255,255,255 m t\n"
            "MA m 255,255,255 0 1 0 1\nTC t 255,0,0 0,0,255 0.7\n")
    (rect,) = shapes(convert(text)).values()
    texture = rect["bsdf"]["bsdf"]["reflectance"]
    m = rect["to_world"]
    tangent, bitangent, half = normalize(column(m, 0)), normalize(column(m, 1)), length(column(m, 0))
    rng = random.Random(3)
    for _ in range(2000):
        u, v = 0.5 + rng.uniform(-1e-3, 1e-3), 0.5 + rng.uniform(-1e-3, 1e-3)
        world = tuple(point[i] + (2 * u - 1) * half * tangent[i] + (2 * v - 1) * half * bitangent[i]
                      for i in range(3))
        first = minirt_parity(world, normal, s) == 0
        color0_is_first = texture["color0"]["value"] == [1.0, 0.0, 0.0]
        assert mitsuba_checker_first(texture, (u, v)) == (first == color0_is_first)


def test_other_textures_and_tilted_planes_are_refused_naming_the_line():
    with pytest.raises(RtError, match=r"test.rt:3: .*TC `t` on a tilted pl"):
        convert("pl 0,0,0 0,1,0.1 255,255,255 m t\nMA m 255,255,255 0 1 0 1\nTC t 255,0,0 0,0,255 1\n")
    with pytest.raises(RtError, match=r"test.rt:3: texture `t` \(TC\) on `sp`"):
        convert("sp 0,0,0 1 255,255,255 m t\nMA m 255,255,255 0 1 0 1\nTC t 255,0,0 0,0,255 1\n")
    with pytest.raises(RtError, match=r"test.rt:3: .*\(TF\)"):
        convert("pl 0,0,0 0,1,0 255,255,255 m t\nMA m 255,255,255 0 1 0 1\nTF t img.png\n")


# ---- the reader ------------------------------------------------------------------------


def test_reader_errors_name_the_line_and_comments_and_aliases_are_read():
    with pytest.raises(RtError, match=r"test.rt:3: unknown identifier `sph`"):
        convert("sph 0,0,0 1 255,255,255\n")
    with pytest.raises(RtError, match=r"test.rt:3: material `nope` is not defined"):
        convert("sp 0,0,0 1 255,255,255 nope\n")
    d = convert("# a comment\nl 0,3,0 0.5 # trailing\nsp 0,0,0 2 255,255,255\n")
    assert close(d["light0"]["intensity"]["value"], [math.pi * 0.5 * 9.0] * 3)
