#!/usr/bin/env python3
"""Side-by-side timing of minirt's path mode and Mitsuba 3 on the same
scenes (issue 23), and their errors at equal time.

The scenes are the Mitsuba reference scenes scripts/mitsuba/scenes/cornell.rt
and glass_metal.rt, rendered at each size (default 320x240 and 1280x720) at
256 samples per pixel with 2 threads: minirt (`minirt render --mode path`)
and Mitsuba through scripts/mitsuba/render.py, in the variants asked for
(default llvm_ad_rgb, the vectorised JIT-compiled one a user would pick,
and scalar_rgb), run alternately N times each. It prints the median
whole-process wall time (start, parse or import and JIT, render, write the
EXR), the ratio minirt / Mitsuba (target <= 0.5), CPU time (user + system)
and peak memory, and the share of CPU time the hypervisor stole.

Then, for each scene and size, the error at equal time: a 4096-spp Mitsuba
llvm_ad_rgb reference; minirt at 256 spp (its median time T); Mitsuba
llvm_ad_rgb at the sample count that takes it T (from its times at 256 and
16 spp, fitted as a + b * spp, the fixed cost a being start-up and JIT); both images' RMSE and relative MSE
(mean of (x - ref)^2 / (ref^2 + 0.01)) against the reference. minirt's
target: the smaller error.

Usage: scripts/bench_path_vs_mitsuba.py [--runs 5] [--sizes 320x240,1280x720] [--spp 256]
           [--only cornell|glass_metal] [--variants llvm_ad_rgb,scalar_rgb] [--reference-spp 4096]
           [--no-equal-time] [--minirt PATH] [--python VENV_PYTHON] [--keep DIR]

Run it from a venv with scripts/mitsuba/requirements.txt installed (or
name that venv's python with --python), on a quiet machine; set
DRJIT_LIBLLVM_PATH for llvm_ad_rgb (scripts/mitsuba/README.md). Until
minirt has path mode, `--minirt scripts/mitsuba/fake_minirt.py` (with
FAKE_MINIRT_PYTHON set to that venv's python) tries the script with
Mitsuba standing in for minirt; the numbers then mean nothing.
"""

import argparse
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
MITSUBA = os.path.join(HERE, "mitsuba")
sys.path.insert(0, MITSUBA)
from bench_vs_povray import cpu_counters, steal_share, timed  # noqa: E402

SCENES = ["cornell", "glass_metal"]
THREADS = 2


def minirt_cmd(args, scene, out, width, height, spp):
    return [args.minirt, "render", scene, "-o", out, "--quiet", "--width", str(width), "--height", str(height),
            "--samples", str(spp), "--threads", str(THREADS), "--mode", "path"]


def mitsuba_cmd(args, scene, out, width, height, spp, variant, seed=0):
    return [args.python, os.path.join(MITSUBA, "render.py"), scene, "-o", out, "--spp", str(spp), "--seed",
            str(seed), "--variant", variant, "--width", str(width), "--height", str(height), "--threads",
            str(THREADS)]


def compare_times(args, name, scene, width, height):
    """Alternating runs; prints medians; returns minirt's median wall time."""
    out = args.keep
    label = f"{name}-{width}x{height}"
    commands = {"minirt": minirt_cmd(args, scene, os.path.join(out, f"{label}-minirt.exr"), width, height,
                                     args.spp)}
    for variant in args.variants:
        commands[variant] = mitsuba_cmd(args, scene, os.path.join(out, f"{label}-{variant}.exr"), width, height,
                                        args.spp, variant)
    results = {key: [] for key in commands}
    before = cpu_counters()
    for _ in range(args.runs):
        for key, cmd in commands.items():
            results[key].append(timed(cmd))
    steal = steal_share(before, cpu_counters())

    def median(key, column):
        return statistics.median(run[column] for run in results[key])

    m, m_cpu = median("minirt", 0), median("minirt", 1)
    line = f"{label:<22} minirt {m:7.2f} s (CPU {m_cpu:7.2f} s, peak {max(r[2] for r in results['minirt']):5.0f} MB)"
    for variant in args.variants:
        t, t_cpu = median(variant, 0), median(variant, 1)
        verdict = "" if variant != "llvm_ad_rgb" else (" ok" if m / t <= 0.5 else " MISSED")
        line += (f"   | {variant} {t:7.2f} s (CPU {t_cpu:7.2f} s, peak "
                 f"{max(r[2] for r in results[variant]):5.0f} MB): ratio {m / t:5.3f}{verdict}")
    print(line + f"   | steal {steal:4.0%}", flush=True)
    return m


def equal_time(args, name, scene, width, height, minirt_wall):
    """Errors of minirt (256 spp) and of Mitsuba at the same wall time, against a high-spp reference."""
    import harness
    import numpy as np

    out, label, variant = args.keep, f"{name}-{width}x{height}", "llvm_ad_rgb"
    reference = os.path.join(out, f"{label}-reference.exr")
    timed(mitsuba_cmd(args, scene, reference, width, height, args.reference_spp, variant, seed=7))
    low = max(1, args.spp // 16)
    fits = {}
    for spp in (low, args.spp):
        fits[spp] = statistics.median(
            timed(mitsuba_cmd(args, scene, os.path.join(out, f"{label}-fit{spp}.exr"), width, height, spp, variant,
                              seed=9))[0] for _ in range(max(1, args.runs // 2)))
    slope = (fits[args.spp] - fits[low]) / max(args.spp - low, 1)
    fixed = fits[low] - low * slope
    spp_equal = max(1, int(round((minirt_wall - fixed) / slope))) if slope > 0 else args.spp
    mitsuba_equal = os.path.join(out, f"{label}-mitsuba-equal.exr")
    wall = timed(mitsuba_cmd(args, scene, mitsuba_equal, width, height, spp_equal, variant, seed=11))[0]
    ref = harness.read(reference)

    def errors(path):
        image = harness.read(path)
        rmse = float(np.sqrt(np.mean((image - ref) ** 2)))
        rel = float(np.mean((image - ref) ** 2 / (ref ** 2 + 0.01)))
        return rmse, rel

    m_rmse, m_rel = errors(os.path.join(out, f"{label}-minirt.exr"))
    t_rmse, t_rel = errors(mitsuba_equal)
    verdict = "ok" if m_rel < t_rel else "MISSED"
    print(f"{label:<22} equal time {minirt_wall:6.2f} s: minirt {args.spp} spp RMSE {m_rmse:.5f} relMSE {m_rel:.6f}"
          f"   | Mitsuba {variant} {spp_equal} spp ({wall:6.2f} s) RMSE {t_rmse:.5f} relMSE {t_rel:.6f}"
          f"   | reference {args.reference_spp} spp   {verdict}", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--sizes", default="320x240,1280x720")
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--only", choices=SCENES)
    parser.add_argument("--variants", default="llvm_ad_rgb,scalar_rgb")
    parser.add_argument("--reference-spp", type=int, default=4096)
    parser.add_argument("--no-equal-time", action="store_true")
    parser.add_argument("--minirt", default="target/release/minirt")
    parser.add_argument("--python", default=sys.executable, help="the python of a venv with Mitsuba 3")
    parser.add_argument("--keep", help="write the pictures here instead of a temporary folder")
    args = parser.parse_args()
    args.variants = [v for v in args.variants.split(",") if v]
    args.keep = args.keep or tempfile.mkdtemp(prefix="minirt-bench-path-")
    os.makedirs(args.keep, exist_ok=True)
    import harness

    missing = harness.path_mode_missing(os.path.abspath(args.minirt))
    if missing:
        sys.exit(missing)
    print(f"pictures in {args.keep}; {args.runs} alternating runs each, {args.spp} spp, {THREADS} threads, "
          "median whole-process wall time")
    sizes = [tuple(int(v) for v in size.split("x")) for size in args.sizes.split(",")]
    for name in [args.only] if args.only else SCENES:
        scene = os.path.join(MITSUBA, "scenes", name + ".rt")
        for width, height in sizes:
            minirt_wall = compare_times(args, name, scene, width, height)
            if not args.no_equal_time and "llvm_ad_rgb" in args.variants + ["llvm_ad_rgb"]:
                equal_time(args, name, scene, width, height, minirt_wall)


if __name__ == "__main__":
    main()
