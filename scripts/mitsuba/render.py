#!/usr/bin/env python3
"""Renders a `.rt` scene with Mitsuba 3 through the converter, to a linear
float32 EXR, in a process of its own:

    render.py SCENE.rt -o OUT.exr [--spp 1024] [--seed 0] [--variant llvm_ad_rgb]
              [--width W] [--height H] [--bounces N] [--threads N] [--albedo] [--blend auto]

`--threads` sets the size of Dr.Jit's thread pool, which Mitsuba renders
with (default: one thread per CPU). `--albedo` renders Mitsuba's albedo AOV (the first hit's diffuse
reflectance) instead of path tracing, for the geometry check against
minirt's classic renderer. It prints one JSON line: the seconds spent on
`import mitsuba` + `set_variant`, on converting and loading the scene, on
rendering (Dr.Jit's kernel compilation included), and the variant. One
process per render keeps variants apart, lets callers time the whole
process, and ends with os._exit once the file is written, so no thread
pool can hold the interpreter at shutdown.
"""

import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)


def render(scene_path: str, out: str, spp: int, seed: int, variant: str, width=None, height=None,
           bounces=None, albedo: bool = False, blend: str = "auto", threads=None) -> dict:
    start = time.perf_counter()
    import mitsuba_load

    mitsuba_load.setup(variant)
    if threads:
        import drjit as dr

        dr.set_thread_count(threads)
    import mitsuba as mi
    import numpy as np

    import convert

    imported = time.perf_counter()
    description = convert.convert_file(scene_path, spp=spp, seed=seed, blend=blend, width=width, height=height,
                                       bounces=bounces)
    if albedo:
        description["integrator"] = {"type": "aov", "aovs": "albedo:albedo"}
    scene = mitsuba_load.load(description)
    loaded = time.perf_counter()
    image = np.array(mi.render(scene), dtype=np.float32)[..., :3]
    rendered = time.perf_counter()
    mi.Bitmap(np.ascontiguousarray(image)).write(out)
    return {"import_s": imported - start, "load_s": loaded - imported, "render_s": rendered - loaded,
            "variant": mi.variant()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--spp", type=int, default=1024)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--variant", default="llvm_ad_rgb")
    parser.add_argument("--width", type=int)
    parser.add_argument("--height", type=int)
    parser.add_argument("--bounces", type=int)
    parser.add_argument("--threads", type=int)
    parser.add_argument("--albedo", action="store_true")
    parser.add_argument("--blend", default="auto", choices=["auto", "blendbsdf", "exactblend"])
    args = parser.parse_args()
    try:
        times = render(args.scene, args.output, args.spp, args.seed, args.variant, args.width, args.height,
                       args.bounces, args.albedo, args.blend, args.threads)
    except Exception as error:  # reported, then the hard exit below
        print(f"render.py: {type(error).__name__}: {error}", file=sys.stderr, flush=True)
        os._exit(1)
    print(json.dumps(times), flush=True)
    sys.stderr.flush()
    os._exit(0)


if __name__ == "__main__":
    main()
