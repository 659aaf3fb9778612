#!/usr/bin/env python3
"""How the cost of one mesh grows with its triangles: minirt beside POV-Ray 3.7.

Writes the rippled torus of `bench_vs_povray.py`'s mesh-OBJ case at each size
(10k, 100k, 1M, 10M triangles by default) as an OBJ model (vertices, vertex
normals, faces) with its `.rt` scene (one `mesh` line, the same camera, lights
and floor), and the same mesh as a POV-Ray `mesh2` scene; then, size by size,
runs `minirt render` (read + prepare + render + write, 1920x1080, 1 spp) and
POV-Ray alternately, N runs each, measuring each whole process's wall time and
peak memory (its own rusage from wait4, started by a small launcher process so
that this script's memory is not counted in). POV-Ray is left out where it is not
installed, and for the sizes after one of its runs took over --povray-limit
seconds (60). Prints a table: median wall time, peak memory, bytes per
triangle, and the growth exponent log(t2/t1) / log(n2/n1) between successive
sizes beside n log n's; `--json` writes every run, `--chart` draws a log-log
SVG of time and memory against triangles (`docs/scaling.svg`).

The models are written in a temporary folder, deleted at the end, or in
--keep DIR, kept, where a later run finds them and does not write them again.
numpy makes writing them faster when it is installed (10M triangles: about
1.3 GB of OBJ and POV-Ray text).

Usage: scripts/scaling.py [--sizes 10k,100k,1M,10M] [--runs 3] [--minirt PATH] [--povray PATH]
                          [--threads N] [--povray-limit 60] [--json FILE] [--chart FILE] [--keep DIR]
"""

import argparse
import datetime
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_vs_povray as bench  # noqa: E402  (the scene, its POV-Ray translation, /proc/stat steal)

try:
    import numpy
except ImportError:
    numpy = None

WIDTH, HEIGHT = bench.WIDTH, bench.HEIGHT
# The torus of bench.torus_vertices (restated so that 10M triangles can be
# written a block of rings at a time; `check_against_bench` holds the two equal).
MAJOR, MINOR = 4.0, 1.3
BLOCK_VERTICES = 100_000
UNITS = {"": 1, "k": 1_000, "m": 1_000_000, "g": 1_000_000_000}


def parse_size(text):
    """'10k' -> 10000, '1M' -> 1000000, '2.5M', '250000'."""
    match = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([kKmMgG]?)\s*", text)
    if not match:
        raise argparse.ArgumentTypeError(f"not a size: {text!r} (write 10k, 100k, 1M, 10M, ...)")
    n = round(float(match.group(1)) * UNITS[match.group(2).lower()])
    if n < 18:
        raise argparse.ArgumentTypeError(f"{text!r}: at least 18 triangles (a 3 x 3 torus)")
    return n


def label(n):
    """10000 -> '10k', 1000000 -> '1M', 2500000 -> '2.5M'."""
    for unit, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if n >= scale:
            return f"{n / scale:.3g}{unit}"
    return str(n)


def grid(n):
    """(rings, segments) with 2 * rings * segments triangles, about twice as
    many rings as segments (bench's 1000 x 500 at 1M): exactly n where n / 2
    has a divisor within a factor 1.6 of that shape, the nearest grid otherwise."""
    ideal = math.sqrt(n / 4)
    if n % 2 == 0:
        half = n // 2
        best = None
        for s in range(max(3, int(ideal / 1.6)), int(ideal * 1.6) + 1):
            if half % s == 0 and half // s >= 3:
                if best is None or abs(math.log(s / ideal)) < abs(math.log(best / ideal)):
                    best = s
        if best:
            return half // best, best
    segments = max(3, round(ideal))
    return max(3, round(n / (2 * segments))), segments


def angle_tables(rings, segments):
    """cos u, sin u, sin 12u per ring and cos v, sin v, sin 9v per segment,
    computed as bench.torus_vertices computes them."""
    us = [2 * math.pi * i / rings for i in range(rings)]
    vs = [2 * math.pi * j / segments for j in range(segments)]
    return ([math.cos(u) for u in us], [math.sin(u) for u in us], [math.sin(12 * u) for u in us],
            [math.cos(v) for v in vs], [math.sin(v) for v in vs], [math.sin(9 * v) for v in vs])


def geometry_python(rings, segments):
    """Yields (positions, normals) as flat lists, a block of whole rings at a
    time: the torus's vertices and their area-weighted normals (the sum of the
    six faces' (b - a) x (c - a) around each vertex, normalized)."""
    cu, su, s12, cv, sv, s9 = angle_tables(rings, segments)

    def ring(i):
        i %= rings
        c, s, w = cu[i], su[i], s12[i]
        out = []
        for j in range(segments):
            r = MINOR * (1 + 0.08 * w * s9[j])
            across = MAJOR + r * cv[j]
            out.append((across * c, 1.5 + r * sv[j], across * s))
        return out

    def cells(here, ahead):
        """Normals of the two faces of each cell between ring `here` and the next:
        (a, b, c) and (a, c, d) with a = here[j], b = ahead[j], c = ahead[j + 1], d = here[j + 1]."""
        first, second = [], []
        ahead1, here1 = ahead[1:] + ahead[:1], here[1:] + here[:1]
        for (ax, ay, az), (bx, by, bz), (cx, cy, cz), (dx, dy, dz) in zip(here, ahead, ahead1, here1):
            ux, uy, uz, vx, vy, vz = bx - ax, by - ay, bz - az, cx - ax, cy - ay, cz - az
            wx, wy, wz = dx - ax, dy - ay, dz - az
            first.append((uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx))
            second.append((vy * wz - vz * wy, vz * wx - vx * wz, vx * wy - vy * wx))
        return first, second

    rows = max(1, BLOCK_VERTICES // segments)
    here = ring(0)
    before = cells(ring(-1), here)
    positions, normals = [], []
    for i in range(rings):
        ahead = ring(i + 1)
        now = cells(here, ahead)
        (f_now, s_now), (f_before, s_before) = now, before
        for j, p in enumerate(here):
            k = j - 1  # -1 wraps to the last segment
            x = f_now[j][0] + s_now[j][0] + f_before[j][0] + f_before[k][0] + s_before[k][0] + s_now[k][0]
            y = f_now[j][1] + s_now[j][1] + f_before[j][1] + f_before[k][1] + s_before[k][1] + s_now[k][1]
            z = f_now[j][2] + s_now[j][2] + f_before[j][2] + f_before[k][2] + s_before[k][2] + s_now[k][2]
            length = math.sqrt(x * x + y * y + z * z) or 1.0
            positions += p
            normals += (x / length, y / length, z / length)
        here, before = ahead, now
        if (i + 1) % rows == 0 or i + 1 == rings:
            yield positions, normals
            positions, normals = [], []


def geometry_numpy(rings, segments):
    """`geometry_python` with numpy, a block of rings at a time."""
    cu, su, s12, cv, sv, s9 = (numpy.array(t) for t in angle_tables(rings, segments))
    rows = max(1, BLOCK_VERTICES // segments)
    for i0 in range(0, rings, rows):
        i1 = min(rings, i0 + rows)
        index = numpy.arange(i0 - 1, i1 + 1) % rings  # one ring before and one after the block
        r = MINOR * (1 + 0.08 * s12[index][:, None] * s9[None, :])
        across = MAJOR + r * cv[None, :]
        p = numpy.stack([across * cu[index][:, None], 1.5 + r * sv[None, :], across * su[index][:, None]], axis=-1)
        a, b = p[:-1], p[1:]
        c, d = numpy.roll(b, -1, axis=1), numpy.roll(a, -1, axis=1)
        first = numpy.cross(b - a, c - a)
        second = numpy.cross(c - a, d - a)
        n = (first[1:] + second[1:] + first[:-1]
             + numpy.roll(first[:-1] + second[:-1] + second[1:], 1, axis=1))
        length = numpy.sqrt((n * n).sum(axis=-1, keepdims=True))
        n /= numpy.where(length > 0, length, 1.0)
        yield p[1:-1].ravel().tolist(), n.ravel().tolist()


def faces(rings, segments):
    """Yields the faces as flat lists of 0-based indices (a, b, c, a, c, d per
    cell, as bench.torus_vertices orders them), a block of rings at a time."""
    rows = max(1, BLOCK_VERTICES // segments)
    block = []
    for i in range(rings):
        here, ahead = i * segments, ((i + 1) % rings) * segments
        a = list(range(here, here + segments))
        b = list(range(ahead, ahead + segments))
        c, d = b[1:] + b[:1], a[1:] + a[:1]
        row = [0] * (6 * segments)
        row[0::6], row[1::6], row[2::6], row[3::6], row[4::6], row[5::6] = a, b, c, a, c, d
        block += row
        if (i + 1) % rows == 0 or i + 1 == rings:
            yield block
            block = []


def templates():
    """The mesh-OBJ scene of bench_vs_povray as text around the model: the
    `.rt` scene (its `mesh` line naming MODEL) and the POV-Ray scene before and
    after the mesh2's lists."""
    _, rt, pov = bench.torus_obj(3, 3)
    before, after = pov.split("mesh2 {", 1)[0], pov.rsplit("} pigment", 1)[-1]
    if "mesh torus.obj " not in rt or before == pov or after == pov:
        sys.exit("bench_vs_povray.torus_obj's scene has changed shape: update scaling.templates()")
    return rt.replace("mesh torus.obj ", "mesh MODEL "), before, "} pigment" + after


def write_torus(directory, rings, segments):
    """Writes torus-RxS.obj, .pov and .rt in `directory` unless all three are
    there (each is written under a temporary name and renamed when complete).
    Returns (stem, seconds spent writing, or None when found)."""
    stem = f"torus-{rings}x{segments}"
    paths = {ext: os.path.join(directory, stem + ext) for ext in (".obj", ".pov", ".rt")}
    if all(os.path.exists(p) for p in paths.values()):
        return stem, None
    if rings * segments >= 2 ** 32:
        sys.exit(f"{rings} x {segments} vertices do not fit u32 indices")
    start = time.perf_counter()
    rt, pov_before, pov_after = templates()
    vertices, triangles = rings * segments, 2 * rings * segments
    part = {key: path + ".part" for key, path in paths.items()}
    part["obj normals"], part["pov normals"] = paths[".obj"] + ".vn.part", paths[".pov"] + ".vn.part"
    files = {key: open(path, "w+" if "normals" in key else "w") for key, path in part.items() if key != ".rt"}
    obj, obj_n, pov, pov_n = files[".obj"], files["obj normals"], files[".pov"], files["pov normals"]
    obj.write("# rippled torus: %d vertices, %d triangles\n" % (vertices, triangles))
    pov.write(pov_before + "mesh2 { vertex_vectors { %d,\n" % vertices)
    pov_n.write("\n} normal_vectors { %d,\n" % vertices)
    separator = ""
    for positions, normals in (geometry_numpy if numpy else geometry_python)(rings, segments):
        count = len(positions) // 3
        obj.write(("v %.5f %.5f %.5f\n" * count) % tuple(positions))
        obj_n.write(("vn %.5f %.5f %.5f\n" * count) % tuple(normals))
        positions[0::3] = [-x for x in positions[0::3]]  # POV-Ray is left-handed: x mirrored
        normals[0::3] = [-x for x in normals[0::3]]
        vector = ",".join(["<%.5f,%.5f,%.5f>"] * count)
        pov.write(separator + vector % tuple(positions))
        pov_n.write(separator + vector % tuple(normals))
        separator = ",\n"
    pov_n.write("\n} face_indices { %d,\n" % triangles)
    for f in (obj_n, pov_n):
        f.seek(0)
    shutil.copyfileobj(obj_n, obj, 1 << 24)
    shutil.copyfileobj(pov_n, pov, 1 << 24)
    separator = ""
    for block in faces(rings, segments):
        count = len(block) // 3
        pov.write(separator + ",".join(["<%d,%d,%d>"] * count) % tuple(block))
        separator = ",\n"
        one_based = [k + 1 for k in block]
        twice = [0] * (2 * len(block))
        twice[0::2] = twice[1::2] = one_based
        obj.write(("f %d//%d %d//%d %d//%d\n" * count) % tuple(twice))
    pov.write("\n" + pov_after)
    for f in files.values():
        f.close()
    os.remove(part["obj normals"])
    os.remove(part["pov normals"])
    with open(part[".rt"], "w") as f:
        f.write(rt.replace("MODEL", stem + ".obj"))
    for ext in (".obj", ".pov", ".rt"):  # the .rt last: its presence says the three are complete
        os.replace(part[ext], paths[ext])
    return stem, time.perf_counter() - start


def same_numbers(mine, theirs, tolerance=2.5e-5):
    """Whether two texts are the same but for whitespace and numbers that
    differ by at most `tolerance` (the last digit of a %.5f rounded the other way)."""
    number = re.compile(r"-?\d+(?:\.\d+)?")
    if "".join(number.sub("#", mine).split()) != "".join(number.sub("#", theirs).split()):
        return False
    a, b = number.findall(mine), number.findall(theirs)
    return len(a) == len(b) and all(abs(float(x) - float(y)) <= tolerance for x, y in zip(a, b))


def check_against_bench(directory):
    """A 12 x 5 torus written here equals bench_vs_povray.torus_obj's (OBJ and POV-Ray scene)."""
    folder = os.path.join(directory, "check")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    stem, _ = write_torus(folder, 12, 5)
    obj, rt, pov = bench.torus_obj(12, 5)
    with open(os.path.join(folder, stem + ".obj")) as f1, open(os.path.join(folder, stem + ".pov")) as f2:
        if not (same_numbers(f1.read(), obj) and same_numbers(f2.read(), pov)):
            sys.exit("the torus written here differs from bench_vs_povray.torus_obj's: fix one of them")
    shutil.rmtree(folder)


def warm(path):
    """Reads a file once, so that no run pays for the disk."""
    with open(path, "rb") as f:
        while f.read(1 << 24):
            pass


# The process that starts the renderers. A child's peak RSS (ru_maxrss) starts
# at its parent's when it execs: after vfork (subprocess's and posix_spawn's
# way) at the parent's own peak so far, after fork at the anonymous memory the
# parent has then. So this script, which has held the models' text, must not
# start them itself: a small Python of its own (about 5 MB) forks each
# renderer and reads that child's own rusage from wait4 (per child, unlike
# RUSAGE_CHILDREN's maximum over all children so far). Protocol: one line per
# run, "cwd NUL log NUL arg0 NUL arg1 ..."; answer "exit wall_s cpu_s peak_kb".
LAUNCHER = r"""
import os, sys, time
for line in sys.stdin:
    cwd, log, *cmd = line.rstrip("\n").split("\0")
    err = os.open(log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    start = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        try:
            os.chdir(cwd)
            null = os.open(os.devnull, os.O_RDWR)
            os.dup2(null, 0)
            os.dup2(null, 1)
            os.dup2(err, 2)
            os.execv(cmd[0], cmd)
        except OSError as error:
            os.write(2, f"cannot run {cmd[0]}: {error}\n".encode())
        finally:
            os._exit(127)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - start
    os.close(err)
    print(os.waitstatus_to_exitcode(status), wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss, flush=True)
"""


class Launcher:
    """Runs commands through LAUNCHER, one at a time."""

    def __init__(self):
        self.proc = subprocess.Popen([sys.executable, "-S", "-c", LAUNCHER], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, text=True)

    def run(self, cmd, cwd, log_path):
        """Runs `cmd` (its path absolute) in `cwd`, standard error to `log_path`; returns
        its exit code (127: could not start), wall time (s), CPU time (user + system, s)
        and peak RSS (MB)."""
        if any("\0" in part or "\n" in part for part in [cwd, log_path] + cmd):
            raise ValueError(f"no NUL or newline in a command: {cmd}")
        self.proc.stdin.write("\0".join([cwd, log_path] + cmd) + "\n")
        self.proc.stdin.flush()
        code, wall, cpu, peak_kb = self.proc.stdout.readline().split()
        return int(code), float(wall), float(cpu), int(peak_kb) / 1024

    def close(self):
        self.proc.stdin.close()
        self.proc.wait()


def povray_version(povray):
    """'POV-Ray 3.7.0.10...' as `povray --version` says it, or None when it does not run."""
    try:
        proc = subprocess.run([povray, "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    match = re.search(r"POV-Ray\s+\d\S*", proc.stdout)
    return match.group(0) if match else None


def exponent(n1, t1, n2, t2):
    """Growth exponent log(t2 / t1) / log(n2 / n1)."""
    return math.log(t2 / t1) / math.log(n2 / n1)


def n_log_n_exponent(n1, n2):
    """The exponent n log n shows between n1 and n2: 1 + log(log n2 / log n1) / log(n2 / n1)."""
    return math.log((n2 * math.log(n2)) / (n1 * math.log(n1))) / math.log(n2 / n1)


def summary(runs):
    """Median wall and CPU time and maximum peak memory of a list of runs, or None."""
    if not runs:
        return None
    return {"wall_s": statistics.median(r["wall_s"] for r in runs),
            "cpu_s": statistics.median(r["cpu_s"] for r in runs),
            "peak_mb": max(r["peak_mb"] for r in runs), "runs": runs}


def measure(args, directory, launcher):
    """Writes each size's models and runs the renderers; returns the results."""
    minirt = shutil.which(args.minirt) if os.sep not in args.minirt else os.path.abspath(args.minirt)
    if not minirt or not os.access(minirt, os.X_OK):
        sys.exit(f"no minirt at {args.minirt} (build it: cargo build --release -p minirt-cli, or give --minirt)")
    povray = shutil.which(args.povray)
    pov_version = povray_version(povray) if povray else None
    pov_stopped = None
    if not pov_version:
        pov_stopped = f"POV-Ray not found ({args.povray}; Debian: apt-get install povray)"
        print(pov_stopped + ": its columns are left empty")
    print(f"minirt {minirt}; POV-Ray {pov_version or '-'}; {args.threads} threads, {WIDTH}x{HEIGHT}, 1 spp; "
          f"{args.runs} alternating runs per size; models in {directory} "
          f"(written with {'numpy' if numpy else 'plain Python'})")
    check_against_bench(directory)
    floor = launcher.run([shutil.which("true") or "/bin/true"], directory, os.devnull)[3]
    print(f"peak memory is each renderer's own, read to within {floor:.1f} MB (what /bin/true reads as)")
    results = []
    for n in args.sizes:
        rings, segments = grid(n)
        triangles = 2 * rings * segments
        stem, seconds = write_torus(directory, rings, segments)
        obj, pov = (os.path.join(directory, stem + ext) for ext in (".obj", ".pov"))
        sizes = f"OBJ {os.path.getsize(obj) / 1e6:.1f} MB, mesh2 scene {os.path.getsize(pov) / 1e6:.1f} MB"
        how = "found" if seconds is None else f"written in {seconds:.1f} s"
        print(f"{label(n)}: torus {rings} x {segments} = {triangles:,} triangles, {sizes}, {how}")
        warm(obj)
        minirt_cmd = [minirt, "render", stem + ".rt", "-o", stem + "-minirt.png", "--quiet",
                      "--width", str(WIDTH), "--height", str(HEIGHT), "--samples", "1",
                      "--threads", str(args.threads)]
        pov_cmd = [povray, "-D", f"+WT{args.threads}", "-V", "-GR", f"+W{WIDTH}", f"+H{HEIGHT}",
                   f"+I{stem}.pov", f"+O{stem}-povray.png", "-A"]
        runs = {"minirt": [], "povray": []}
        before = bench.cpu_counters()
        for run in range(args.runs):
            line = f"  run {run + 1}/{args.runs}:"
            for name, cmd in (("minirt", minirt_cmd), ("povray", pov_cmd)):
                if name == "povray" and pov_stopped:
                    continue
                if name == "povray" and run == 0:
                    warm(pov)
                log = os.path.join(directory, f"{stem}-{name}.log")
                code, wall, cpu, peak = launcher.run(cmd, directory, log)
                if code != 0:
                    with open(log, errors="replace") as f:
                        sys.exit(f"{name} failed (exit {code}): {' '.join(cmd)} in {directory}\n{f.read()[-3000:]}")
                runs[name].append({"wall_s": wall, "cpu_s": cpu, "peak_mb": peak})
                line += f"  {name} {wall:.3f} s, CPU {cpu:.3f} s, {peak:.0f} MB"
                if name == "povray" and wall > args.povray_limit:
                    pov_stopped = (f"POV-Ray took {wall:.0f} s (over {args.povray_limit:g} s) on {label(n)} "
                                   "triangles: not run after that")
                    line += "\n  " + pov_stopped
            print(line, flush=True)
        steal = bench.steal_share(before, bench.cpu_counters())
        results.append({"label": label(n), "triangles": triangles, "rings": rings, "segments": segments,
                        "obj_bytes": os.path.getsize(obj), "pov_bytes": os.path.getsize(pov), "steal": steal,
                        "minirt": summary(runs["minirt"]), "povray": summary(runs["povray"])})
    return {"minirt": minirt, "povray": pov_version, "povray_limit_s": args.povray_limit,
            "peak_memory_floor_mb": floor}, results


def growth(results):
    """Per size after the first: time and memory exponents against the size before."""
    rows = [{}]
    for prev, cur in zip(results, results[1:]):
        n1, n2 = prev["triangles"], cur["triangles"]
        row = {"n_log_n": n_log_n_exponent(n1, n2)}
        for name in ("minirt", "povray"):
            if prev[name] and cur[name]:
                row[name + "_time"] = exponent(n1, prev[name]["wall_s"], n2, cur[name]["wall_s"])
                row[name + "_memory"] = exponent(n1, prev[name]["peak_mb"], n2, cur[name]["peak_mb"])
        m1, m2 = prev["minirt"]["peak_mb"], cur["minirt"]["peak_mb"]
        row["minirt_bytes_per_added_triangle"] = (m2 - m1) * 2 ** 20 / (n2 - n1)
        rows.append(row)
    return rows


def print_table(results, rates):
    def cell(value, spec, width):
        return format(value, spec).rjust(width) if value is not None else "-".rjust(width)

    print()
    print(f"{'triangles':>11} {'minirt s':>9} {'minirt MB':>10} {'B/tri':>7} {'POV-Ray s':>10} {'POV-Ray MB':>11}"
          f"   {'growth of time: minirt':>22} {'POV-Ray':>8} {'n log n':>8}")
    for r, g in zip(results, rates):
        m, p = r["minirt"], r["povray"]
        note = f" ({len(p['runs'])} run)" if p and len(p["runs"]) < len(m["runs"]) else ""
        print(f"{r['triangles']:>11,} {m['wall_s']:>9.3f} {m['peak_mb']:>10.0f} "
              f"{m['peak_mb'] * 2 ** 20 / r['triangles']:>7.0f} {cell(p and p['wall_s'], '.3f', 10)} "
              f"{cell(p and p['peak_mb'], '.0f', 11)}   {cell(g.get('minirt_time'), '.2f', 22)} "
              f"{cell(g.get('povray_time'), '.2f', 8)} {cell(g.get('n_log_n'), '.2f', 8)}{note}")
    worse = [f"{a['label']} -> {b['label']}" for a, b, g in zip(results, results[1:], rates[1:])
             if g["minirt_time"] > g["n_log_n"]]
    if len(results) > 1:
        print("minirt's time grows faster than n log n between " + ", ".join(worse) if worse
              else "minirt's time grows no faster than n log n between any two sizes")
    added = [f"{a['label']} -> {b['label']} {g['minirt_bytes_per_added_triangle']:.0f}"
             for a, b, g in zip(results, results[1:], rates[1:])]
    if added:
        print("minirt's peak memory per added triangle (bytes): " + ", ".join(added))


def svg_chart(results, path):
    """Two log-log panels, wall time and peak memory against triangles, for
    both renderers, with an n log n (time) and n (memory) guide through
    minirt's largest size, within the measured range; 700 x 360, text 12-14 px."""
    colors = {"minirt": "#d9480f", "povray": "#1c7ed6"}
    names = {"minirt": "minirt", "povray": "POV-Ray 3.7"}
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<svg xmlns="http://www.w3.org/2000/svg" width="700" height="360" viewBox="0 0 700 360" '
           'font-family="DejaVu Sans, Arial, sans-serif" font-size="12">',
           '<rect width="700" height="360" fill="white"/>',
           '<text x="350" y="20" text-anchor="middle" font-size="14" font-weight="bold">'
           f'One torus mesh, read + prepare + render {WIDTH}\u00d7{HEIGHT} at 1 spp</text>']
    legend = [(names[k], colors[k], "") for k in ("minirt", "povray") if any(r[k] for r in results)]
    legend.append(("guides: n log n (time), n (memory)", "#868e96", ' stroke-dasharray="5,4"'))
    x = 40
    for text, color, dash in legend:
        out.append(f'<line x1="{x}" y1="40" x2="{x + 24}" y2="40" stroke="{color}" stroke-width="2"{dash}/>')
        if not dash:
            out.append(f'<circle cx="{x + 12}" cy="40" r="3.5" fill="{color}" stroke="white"/>')
        out.append(f'<text x="{x + 30}" y="44">{text}</text>')
        x += 30 + 7.2 * len(text) + 22
    ns = [r["triangles"] for r in results]
    big = results[-1]

    def panel(left, key, title, guide):
        top, bottom, width = 62, 300, 268
        series = {k: [(r["triangles"], r[k][key]) for r in results if r[k]] for k in ("minirt", "povray")}
        values = [v for points in series.values() for _, v in points]  # the guide is clipped to them

        def span(lo, hi):
            lo, hi = math.log10(lo) - 0.12, math.log10(hi) + 0.12
            if hi - lo < 1:
                mid = (hi + lo) / 2
                lo, hi = mid - 0.5, mid + 0.5
            return lo, hi
        xlo, xhi = span(min(ns), max(ns))
        ylo, yhi = span(min(values), max(values))

        def px(n):
            return left + (math.log10(n) - xlo) / (xhi - xlo) * width

        def py(v):
            return bottom - (math.log10(v) - ylo) / (yhi - ylo) * (bottom - top)

        def ticks(lo, hi):
            steps = (1, 2, 5) if hi - lo < 2.5 else (1,)
            return [m * 10.0 ** k for k in range(math.floor(lo), math.ceil(hi) + 1) for m in steps
                    if lo <= math.log10(m * 10.0 ** k) <= hi]

        out.append(f'<rect x="{left}" y="{top}" width="{width}" height="{bottom - top}" fill="none" stroke="#495057"/>')
        for t in ticks(xlo, xhi):
            out.append(f'<line x1="{px(t):.1f}" y1="{top}" x2="{px(t):.1f}" y2="{bottom}" stroke="#e9ecef"/>')
            out.append(f'<text x="{px(t):.1f}" y="{bottom + 16}" text-anchor="middle">{label(round(t))}</text>')
        for t in ticks(ylo, yhi):
            out.append(f'<line x1="{left}" y1="{py(t):.1f}" x2="{left + width}" y2="{py(t):.1f}" stroke="#e9ecef"/>')
            out.append(f'<text x="{left - 5}" y="{py(t) + 4:.1f}" text-anchor="end">{t:g}</text>')
        out.append(f'<text x="{left + width / 2}" y="{bottom + 36}" text-anchor="middle">triangles</text>')
        out.append(f'<text transform="translate({left - 44},{(top + bottom) / 2}) rotate(-90)" '
                   f'text-anchor="middle">{title}</text>')
        if len(ns) > 1:  # sampled finely and cut where it leaves the panel (no clipPath: not all renderers have it)
            samples = (10 ** (xlo + (xhi - xlo) * i / 200) for i in range(201))
            guided = ((n, guide(n) * big["minirt"][key] / guide(big["triangles"])) for n in samples)
            points = " ".join(f"{px(n):.1f},{py(v):.1f}" for n, v in guided if ylo <= math.log10(v) <= yhi)
            if points.count(",") > 1:
                out.append(f'<polyline points="{points}" fill="none" stroke="#868e96" stroke-width="1.5" '
                           'stroke-dasharray="5,4"/>')
        for k, pts in series.items():
            if pts:
                points = " ".join(f"{px(n):.1f},{py(v):.1f}" for n, v in pts)
                out.append(f'<polyline points="{points}" fill="none" stroke="{colors[k]}" stroke-width="2"/>')
                for n, v in pts:
                    out.append(f'<g><title>{names[k]}, {n:,} triangles: {v:.3g}</title><circle '
                               f'cx="{px(n):.1f}" cy="{py(v):.1f}" r="3.5" fill="{colors[k]}" stroke="white"/></g>')

    panel(62, "wall_s", "wall time (s)", lambda n: n * math.log(n))
    panel(412, "peak_mb", "peak memory (MB)", lambda n: n)
    out.append("</svg>")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


def repository_commit():
    """The checkout's commit (with -dirty when files differ), or None."""
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty"], cwd=os.path.dirname(__file__),
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="10k,100k,1M,10M",
                        type=lambda text: sorted({parse_size(s) for s in text.split(",") if s.strip()}),
                        help="triangle counts, comma-separated (default 10k,100k,1M,10M)")
    parser.add_argument("--runs", type=int, default=3, help="runs of each renderer per size (default 3)")
    parser.add_argument("--minirt", default="target/release/minirt")
    parser.add_argument("--povray", default="povray")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1,
                        help="render threads of both renderers (default: one per CPU)")
    parser.add_argument("--povray-limit", type=float, default=60,
                        help="seconds: after a POV-Ray run over this, POV-Ray is not run again (default 60)")
    parser.add_argument("--json", help="write the sizes, every run and the exponents here")
    parser.add_argument("--chart", help="draw the log-log chart here (SVG), e.g. docs/scaling.svg")
    parser.add_argument("--keep", help="write models, scenes and pictures here and keep them (found ones are "
                        "reused); default a temporary folder, deleted at the end")
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs must be at least 1")
    directory = os.path.abspath(args.keep) if args.keep else tempfile.mkdtemp(prefix="minirt-scaling-")
    os.makedirs(directory, exist_ok=True)
    started = datetime.datetime.now().astimezone()
    print(f"{started:%Y-%m-%d %H:%M %Z}, commit {repository_commit()}, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.1f}")
    launcher = Launcher()  # first, while this process is small (it is not the renderers' parent anyway)
    try:
        tools, results = measure(args, directory, launcher)
    finally:
        launcher.close()
        if not args.keep:
            shutil.rmtree(directory, ignore_errors=True)
    rates = growth(results)
    print_table(results, rates)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"date": started.isoformat(timespec="seconds"), "commit": repository_commit(),
                       "command": " ".join(sys.argv), "cpus": os.cpu_count(), "threads": args.threads,
                       "width": WIDTH, "height": HEIGHT, "samples": 1, **tools,
                       "sizes": results, "growth": rates}, f, indent=1)
            f.write("\n")
        print(f"wrote {args.json}")
    if args.chart:
        svg_chart(results, args.chart)
        print(f"wrote {args.chart}")


if __name__ == "__main__":
    main()
