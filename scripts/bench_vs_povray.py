#!/usr/bin/env python3
"""Side-by-side timing of minirt and POV-Ray 3.7 on equivalent scenes.

Writes each benchmark scene twice, as `.rt` for minirt and as `.pov` for
POV-Ray, then runs the two renderers alternately (N runs each), and prints
the median wall time and the ratio minirt / POV-Ray, the same for CPU time
(user + system, less disturbed by a busy host), minirt's peak memory, and the
share of CPU time the hypervisor stole during the runs (/proc/stat). With
`--baseline OLD_BINARY` a second minirt is run alternately too, for an A/B
of a change. `extra` adds three scenes of other kinds (many spheres, many
cylinders and cones, eight lights) held to the 1-spp target. `tiny` times
start + read + render + write of a 64x48 scene.

Usage: scripts/bench_vs_povray.py [--runs 5] [--mesh-runs N] [--only typical|typical16|mirrors16|mesh|mesh-obj|extra|tiny]
                                  [--minirt PATH] [--baseline PATH] [--keep DIR]
"""

import argparse
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time

WIDTH, HEIGHT = 1920, 1080


def typical_scene(samples):
    """About 15 primitives: two planes (one checkered), five spheres (two
    mirrors at 0.8), two cylinders, two cones, a tetrahedron; three colored
    lights; 4 bounces."""
    rt = f"""A 0.15 255,255,255
C 0,3,-14 0,-0.15,1 60 {samples} 4 2
L -8,10,-6 0.7 255,230,200
L 8,8,-8 0.5 180,200,255
L 0,12,6 0.4 255,255,255
pl 0,0,0 0,1,0 255,255,255 floor check
pl 0,0,20 0,0,-1 120,140,160
sp -3,1.5,2 3 230,40,40
sp 3,1.5,2 3 220,220,220 mirror
sp 0,1,-2 2 40,200,60
sp -5,4,8 4 200,200,230 mirror
sp 5,0.75,-3 1.5 240,200,40
cy -7,1.5,0 0,1,0 1.5 3 60,90,220
cy 7,1,4 0.3,1,0.2 1.2 2 200,90,40
co 0,5,6 0,-1,0 1.5 5 180,60,200
co -2,0.01,-5 0,1,0 1 2 40,200,200
tr 2,0,-6 4,0,-6 3,0,-4 250,250,250
tr 2,0,-6 4,0,-6 3,2,-5.3 250,250,250
tr 4,0,-6 3,0,-4 3,2,-5.3 250,250,250
tr 3,0,-4 2,0,-6 3,2,-5.3 250,250,250
M floor 255,255,255 0
M mirror 220,220,220 0.8
TC check 255,255,255 30,30,30 2
"""
    return rt


def mirrors_scene(samples):
    """The typical scene with half its objects reflective (0.3 to 0.9), for
    the 16-spp target of issue 17: the back wall, the red and green spheres,
    a cylinder, a cone and two faces of the tetrahedron get mirror
    materials besides the two 0.8 mirrors already there."""
    reflective = {
        "pl 0,0,20": "r5", "sp -3,1.5": "r3", "sp 0,1,-2": "r7", "cy 7,1,4": "r9",
        "co 0,5,6": "r5", "tr 2,0,-6 4,0,-6 3,2": "r7", "tr 4,0,-6": "r3",
    }
    lines = []
    for line in typical_scene(samples).splitlines():
        for start, name in reflective.items():
            if line.startswith(start):
                line += " " + name
        lines.append(line)
    lines += ["M r3 255,255,255 0.3", "M r5 255,255,255 0.5", "M r7 255,255,255 0.7", "M r9 255,255,255 0.9"]
    return "\n".join(lines) + "\n"


def extra_scenes():
    """Three scenes beside the issue's, standing in for scenes not in the
    repository (no target of their own; judged against the 1-spp 0.25):
    1000 spheres (every tenth a mirror) over a checkered floor; 200 cylinders
    and 200 cones; the typical scene with eight lights. Seeded, so the same
    scenes every run."""
    rng = random.Random(7)
    head = ("A 0.15 255,255,255\nC 0,6,-22 0,-0.2,1 60 1 4 2\nL -8,10,-6 0.7 255,230,200\n"
            "L 8,8,-8 0.5 180,200,255\nL 0,12,6 0.4 255,255,255\npl 0,0,0 0,1,0 255,255,255 floor check\n"
            "M floor 255,255,255 0\nM mirror 220,220,220 0.8\nTC check 255,255,255 30,30,30 2\n")

    def point(low_y, high_y):
        return f"{rng.uniform(-15, 15):.3f},{rng.uniform(low_y, high_y):.3f},{rng.uniform(-5, 25):.3f}"

    def color():
        return ",".join(str(rng.randint(30, 250)) for _ in range(3))

    spheres = [head] + [f"sp {point(0.3, 8)} {rng.uniform(0.3, 1.2):.3f} {color()}" + (" mirror" if i % 10 == 0 else "")
                        + "\n" for i in range(1000)]
    solids = [head]
    for _ in range(200):
        axis = ",".join(f"{rng.uniform(-1, 1):.3f}" for _ in range(3))
        for kind in ("cy", "co"):
            solids.append(f"{kind} {point(0.5, 6)} {axis} {rng.uniform(0.3, 1):.3f} {rng.uniform(0.5, 2):.3f} {color()}\n")
    lights = "".join(f"L {x},9,{z} 0.2 255,255,255\n" for x, z in [(-10, -10), (10, -10), (-10, 10), (10, 10), (0, -12)])
    return [("spheres1000", "".join(spheres)), ("cy-co400", "".join(solids)), ("lights8", typical_scene(1) + lights)]


def rt_to_pov(rt, samples):
    """Translates the small subset of .rt used by the benchmark scenes into an
    equivalent POV-Ray scene (same geometry, lights, Phong-like finish, no
    fall-off, 4 bounces). POV-Ray is left-handed, so x is mirrored."""
    materials, textures, lines = {}, {}, []
    for line in rt.splitlines():
        f = line.split()
        if not f:
            continue
        if f[0] == "M":
            materials[f[1]] = float(f[3])
        elif f[0] == "TC":
            textures[f[1]] = (f[2], f[3], float(f[4]))

    def vec(text):
        x, y, z = (float(c) for c in text.split(","))
        return f"<{-x},{y},{z}>"

    def rgb(text):
        r, g, b = (int(c) / 255 for c in text.split(","))
        return f"rgb <{r:.4f},{g:.4f},{b:.4f}>"

    def unit(text):
        x, y, z = (float(c) for c in text.split(","))
        n = math.sqrt(x * x + y * y + z * z)
        return (-x / n, y / n, z / n)

    def surface(color, names):
        reflection = 0.0
        pigment = f"pigment {{ {rgb(color)} }}"
        for name in names:
            if name in materials:
                reflection = materials[name]
            if name in textures:
                a, b, s = textures[name]
                pigment = f"pigment {{ checker {rgb(a)} {rgb(b)} scale {s} }}"
        return (f"{pigment} finish {{ ambient {ambient:.4f} diffuse 0.9 specular 0.1 roughness 0.2 "
                f"reflection {{ {reflection} }} }}")

    ambient = 0.15
    out = ["#version 3.7;", "global_settings { assumed_gamma 1.0 max_trace_level 5 ambient_light rgb 1 }",
           "background { rgb 0 }"]
    for line in rt.splitlines():
        f = line.split()
        if not f:
            continue
        kind = f[0]
        if kind == "A":
            ambient = float(f[1])
        elif kind == "C":
            pos, look = vec(f[1]), unit(f[2])
            px, py, pz = (float(c) for c in f[1].split(","))
            target = f"<{-px + look[0]},{py + look[1]},{pz + look[2]}>"
            fov = float(f[3])
            out.append(f"camera {{ perspective location {pos} look_at {target} right x*{WIDTH / HEIGHT:.6f} "
                       f"angle {fov} }}")
        elif kind == "L":
            r, g, b = (int(c) / 255 * float(f[2]) for c in f[3].split(","))
            out.append(f"light_source {{ {vec(f[1])} color rgb <{r:.4f},{g:.4f},{b:.4f}> }}")
        elif kind == "sp":
            out.append(f"sphere {{ {vec(f[1])}, {float(f[2]) / 2} {surface(f[3], f[4:])} }}")
        elif kind == "pl":
            n = unit(f[2])
            px, py, pz = (float(c) for c in f[1].split(","))
            d = -px * n[0] + py * n[1] + pz * n[2]
            out.append(f"plane {{ <{n[0]},{n[1]},{n[2]}>, {d} {surface(f[3], f[4:])} }}")
        elif kind == "cy":
            a = unit(f[2])
            cx, cy, cz = (float(c) for c in f[1].split(","))
            c = (-cx, cy, cz)
            h = float(f[4]) / 2
            base = f"<{c[0] - a[0] * h},{c[1] - a[1] * h},{c[2] - a[2] * h}>"
            cap = f"<{c[0] + a[0] * h},{c[1] + a[1] * h},{c[2] + a[2] * h}>"
            out.append(f"cylinder {{ {base}, {cap}, {float(f[3]) / 2} {surface(f[5], f[6:])} }}")
        elif kind == "co":
            a = unit(f[2])
            ax, ay, az = (float(c) for c in f[1].split(","))
            apex = (-ax, ay, az)
            h = float(f[4])
            base = f"<{apex[0] + a[0] * h},{apex[1] + a[1] * h},{apex[2] + a[2] * h}>"
            out.append(f"cone {{ {base}, {float(f[3])}, <{apex[0]},{apex[1]},{apex[2]}>, 0 "
                       f"{surface(f[5], f[6:])} }}")
        elif kind == "tr":
            out.append(f"triangle {{ {vec(f[1])}, {vec(f[2])}, {vec(f[3])} {surface(f[4], f[5:])} }}")
    return "\n".join(out) + "\n"


def torus_vertices(rings, segments):
    """The rippled torus's vertices and faces (index triples)."""
    major, minor = 4.0, 1.3
    verts = []
    for i in range(rings):
        u = 2 * math.pi * i / rings
        for j in range(segments):
            v = 2 * math.pi * j / segments
            r = minor * (1 + 0.08 * math.sin(12 * u) * math.sin(9 * v))
            x = (major + r * math.cos(v)) * math.cos(u)
            z = (major + r * math.cos(v)) * math.sin(u)
            y = 1.5 + r * math.sin(v)
            verts.append((x, y, z))
    faces = []
    for i in range(rings):
        for j in range(segments):
            a = i * segments + j
            b = ((i + 1) % rings) * segments + j
            c = ((i + 1) % rings) * segments + (j + 1) % segments
            d = i * segments + (j + 1) % segments
            faces.append((a, b, c))
            faces.append((a, c, d))
    return verts, faces


def torus_mesh(rings, segments):
    """A rippled torus on a floor as `tr` lines and as a POV-Ray mesh2.
    Triangles: 2 * rings * segments."""
    verts, faces = torus_vertices(rings, segments)
    header = "A 0.2 255,255,255\nC 0,9,-13 0,-0.6,1 60 1 0 2\nL -10,15,-10 0.7 255,255,255\nL 10,12,-5 0.4 200,220,255\n"
    header += "pl 0,0,0 0,1,0 180,180,180\n"
    lines = [header]
    fmt = "{:.5f},{:.5f},{:.5f}"
    for a, b, c in faces:
        lines.append("tr " + fmt.format(*verts[a]) + " " + fmt.format(*verts[b]) + " " + fmt.format(*verts[c])
                     + " 200,120,60\n")
    rt = "".join(lines)
    pov = [rt_to_pov(header, 1).rstrip("\n")]
    pov.append("mesh2 { vertex_vectors { %d," % len(verts))
    pov.append(",".join(f"<{-x:.5f},{y:.5f},{z:.5f}>" for x, y, z in verts))
    pov.append("} face_indices { %d," % len(faces))
    pov.append(",".join(f"<{a},{b},{c}>" for a, b, c in faces))
    pov.append("} pigment { rgb <0.784,0.471,0.235> } finish { ambient 0.2 diffuse 0.9 specular 0.1 roughness 0.2 } }")
    return rt, "\n".join(pov) + "\n"


def torus_obj(rings, segments):
    """The torus of `torus_mesh` as an OBJ model with area-weighted vertex
    normals, its `.rt` scene (one `mesh` line) and the POV-Ray scene with the
    same mesh2 and the same normals."""
    rt, pov = torus_mesh(rings, segments)
    header = rt.split("tr ", 1)[0]
    verts, faces = torus_vertices(rings, segments)
    normals = [[0.0, 0.0, 0.0] for _ in verts]
    for a, b, c in faces:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = verts[a], verts[b], verts[c]
        ux, uy, uz, vx, vy, vz = bx - ax, by - ay, bz - az, cx - ax, cy - ay, cz - az
        n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
        for k in (a, b, c):
            acc = normals[k]
            acc[0] += n[0]; acc[1] += n[1]; acc[2] += n[2]
    unit = []
    for x, y, z in normals:
        length = math.sqrt(x * x + y * y + z * z) or 1.0
        unit.append((x / length, y / length, z / length))
    obj = ["# rippled torus: %d vertices, %d triangles" % (len(verts), len(faces))]
    obj += ["v %.5f %.5f %.5f" % v for v in verts]
    obj += ["vn %.5f %.5f %.5f" % n for n in unit]
    obj += ["f %d//%d %d//%d %d//%d" % (a + 1, a + 1, b + 1, b + 1, c + 1, c + 1) for a, b, c in faces]
    rt_obj = header + "mesh torus.obj 0,0,0 0,1,0 1 200,120,60\n"
    pov_lines = pov.split("mesh2 {", 1)[0]
    pov_obj = pov_lines + "mesh2 { vertex_vectors { %d," % len(verts)
    pov_obj += ",".join("<%.5f,%.5f,%.5f>" % (-x, y, z) for x, y, z in verts)
    pov_obj += "} normal_vectors { %d," % len(unit)
    pov_obj += ",".join("<%.5f,%.5f,%.5f>" % (-x, y, z) for x, y, z in unit)
    pov_obj += "} face_indices { %d," % len(faces)
    pov_obj += ",".join("<%d,%d,%d>" % f for f in faces)
    pov_obj += ("} pigment { rgb <0.784,0.471,0.235> } finish { ambient 0.2 diffuse 0.9 specular 0.1 "
                "roughness 0.2 } }\n")
    return "\n".join(obj) + "\n", rt_obj, pov_obj


def timed(cmd):
    """Wall time (s), CPU time (user + system, s) and peak RSS (MB) of one run of `cmd`."""
    start = time.perf_counter()
    proc = subprocess.run(["/usr/bin/time", "-f", "%M %U %S"] + cmd, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        sys.exit(f"failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr[-2000:]}")
    peak_kb, user, system = proc.stderr.strip().splitlines()[-1].split()
    return wall, float(user) + float(system), int(peak_kb) / 1024


def cpu_counters():
    """(steal, total) jiffies of all CPUs from /proc/stat (zeros where unreadable)."""
    try:
        with open("/proc/stat") as f:
            fields = [int(v) for v in f.readline().split()[1:]]
    except (OSError, ValueError):
        return 0, 0
    return (fields[7] if len(fields) > 7 else 0), sum(fields)


def steal_share(before, after):
    """Share of CPU time the hypervisor took from this machine between two `cpu_counters()`."""
    total = after[1] - before[1]
    return (after[0] - before[0]) / total if total > 0 else 0.0


def compare(name, rt_path, pov_path, samples, runs, minirt, out_dir, target, baseline=None):
    """Alternates minirt (and `baseline`, another minirt binary, when given) with POV-Ray."""
    def mini_cmd(binary, tag):
        return [binary, "render", rt_path, "-o", os.path.join(out_dir, f"{name}-{tag}.png"), "--quiet",
                "--width", str(WIDTH), "--height", str(HEIGHT), "--samples", str(samples), "--threads", "2"]
    aa = ["+A0.0", "+AM1", "+R4"] if samples > 1 else ["-A"]
    pov_cmd = ["povray", "-D", "+WT2", "-V", "-GR", f"+W{WIDTH}", f"+H{HEIGHT}", f"+I{pov_path}",
               "+O" + os.path.join(out_dir, name + "-povray.png")] + aa
    commands = {"minirt": mini_cmd(minirt, "minirt"), "povray": pov_cmd}
    if baseline:
        commands["baseline"] = mini_cmd(baseline, "baseline")
    results = {key: [] for key in commands}
    before = cpu_counters()
    for _ in range(runs):
        for key, cmd in commands.items():
            results[key].append(timed(cmd))
    steal = steal_share(before, cpu_counters())

    def median(key, column):
        return statistics.median(run[column] for run in results[key])
    m, p = median("minirt", 0), median("povray", 0)
    m_cpu, p_cpu = median("minirt", 1), median("povray", 1)
    peak = max(run[2] for run in results["minirt"])
    verdict = "ok" if m / p <= target else "MISSED"
    print(f"{name:<16} minirt {m:7.3f} s   povray {p:7.3f} s   ratio {m / p:5.3f} (target <= {target}) {verdict}"
          f"   | CPU {m_cpu:7.3f} s vs {p_cpu:7.3f} s, ratio {m_cpu / p_cpu:5.3f}"
          f"   | minirt peak {peak:6.0f} MB   | steal {steal:4.0%}")
    if baseline:
        b, b_cpu = median("baseline", 0), median("baseline", 1)
        print(f"{'':<16} baseline {b:7.3f} s (CPU {b_cpu:7.3f} s): minirt / baseline = {m / b:5.3f} wall, "
              f"{m_cpu / b_cpu:5.3f} CPU")


def fixed_cost(runs, minirt, out_dir):
    """Target 4: start, read, render and write a tiny scene (one sphere, 64 x 48 pixels)."""
    path = os.path.join(out_dir, "tiny.rt")
    with open(path, "w") as f:
        f.write("R 64 48\nA 0.2 255,255,255\nC 0,0,-5 0,0,1 60\nL 2,3,-4 0.7 255,255,255\n"
                "sp 0,0,0 2 200,60,60\n")
    cmd = [minirt, "render", path, "-o", os.path.join(out_dir, "tiny.png"), "--quiet", "--samples", "1"]
    walls = sorted(timed(cmd)[0] for _ in range(runs))
    m = statistics.median(walls)
    verdict = "ok" if m <= 0.1 else "MISSED"
    print(f"{'tiny (fixed)':<16} minirt {m:7.3f} s   (min {walls[0]:.3f}, max {walls[-1]:.3f}; target <= 0.1 s) "
          f"{verdict}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--only", help="typical, typical16, mirrors16, mesh, mesh-obj, extra or tiny")
    parser.add_argument("--baseline", help="a second minirt binary, run alternately too (A/B of a change)")
    parser.add_argument("--minirt", default="target/release/minirt")
    parser.add_argument("--keep", help="write scenes and pictures here instead of a temporary folder")
    parser.add_argument("--mesh-rings", type=int, default=1000, help="torus rings (triangles = 2*rings*segments)")
    parser.add_argument("--mesh-segments", type=int, default=500)
    parser.add_argument("--mesh-runs", type=int, help="runs for the mesh (POV-Ray needs minutes per run on 2 cores); "
                        "default --runs")
    args = parser.parse_args()
    out_dir = args.keep or tempfile.mkdtemp(prefix="minirt-bench-")
    os.makedirs(out_dir, exist_ok=True)
    print(f"scenes and pictures in {out_dir}; {args.runs} alternating runs each, median wall time")

    def write(name, text):
        path = os.path.join(out_dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    if args.only in (None, "typical"):
        rt = write("typical.rt", typical_scene(1))
        pov = write("typical.pov", rt_to_pov(typical_scene(1), 1))
        compare("typical-1spp", rt, pov, 1, args.runs, args.minirt, out_dir, 0.25, args.baseline)
    if args.only in (None, "typical16"):
        rt = write("typical16.rt", typical_scene(16))
        pov = write("typical16.pov", rt_to_pov(typical_scene(16), 16))
        compare("typical-16spp", rt, pov, 16, args.runs, args.minirt, out_dir, 0.33, args.baseline)
    if args.only in (None, "mirrors16"):
        rt = write("mirrors16.rt", mirrors_scene(16))
        pov = write("mirrors16.pov", rt_to_pov(mirrors_scene(16), 16))
        compare("mirrors-16spp", rt, pov, 16, args.runs, args.minirt, out_dir, 0.20, args.baseline)
    if args.only in (None, "mesh"):
        rt_text, pov_text = torus_mesh(args.mesh_rings, args.mesh_segments)
        rt = write("mesh.rt", rt_text)
        pov = write("mesh.pov", pov_text)
        compare("mesh-1M", rt, pov, 1, args.mesh_runs or args.runs, args.minirt, out_dir, 0.3, args.baseline)
    if args.only in (None, "mesh-obj"):
        obj_text, rt_text, pov_text = torus_obj(args.mesh_rings, args.mesh_segments)
        write("torus.obj", obj_text)
        rt = write("mesh-obj.rt", rt_text)
        pov = write("mesh-obj.pov", pov_text)
        compare("mesh-obj-1M", rt, pov, 1, args.mesh_runs or args.runs, args.minirt, out_dir, 0.15, args.baseline)
    if args.only in (None, "extra"):
        for name, text in extra_scenes():
            rt = write(name + ".rt", text)
            pov = write(name + ".pov", rt_to_pov(text, 1))
            compare(name, rt, pov, 1, args.runs, args.minirt, out_dir, 0.25, args.baseline)
    if args.only in (None, "tiny"):
        fixed_cost(max(args.runs, 5), args.minirt, out_dir)


if __name__ == "__main__":
    main()
