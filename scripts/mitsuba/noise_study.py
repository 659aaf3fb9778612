#!/usr/bin/env python3
"""Measures what compare.py's tolerances rest on: for each reference scene,
Mitsuba renders with several seeds, then the comparison statistics for
candidates whose truth is known:

- `seed`: another Mitsuba seed at the same samples (a correct renderer as
  noisy as Mitsuba: must pass);
- `half`: another seed at half the samples (a correct renderer with twice
  Mitsuba's variance: should pass);
- `x1.03`: another seed times 1.03 (a 3% bias everywhere: must fail);
- `spot`: another seed with one 16x16-pixel patch times 1.1 (a local 10%
  bias, as a wrong object or lobe gives: must fail);
- `blendbsdf`: the scene with Mitsuba's own blendbsdf, where that is biased
  (a real bug of the kind the test is for: must fail).

Usage: noise_study.py [--spp 1024] [--seeds 6] [--variant llvm_ad_rgb] [--only NAME] [--keep DIR]
Prints one line per scene and candidate: the median (lowest to highest)
over reference pairs and candidate seeds of mean(e_M) / mean(e_AB) and of
max(e_M) / max(e_AB) (compare.py), and how many comparisons passed.
"""

import argparse
import itertools
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import compare  # noqa: E402

REFERENCE_SCENES = ["cornell", "emissive", "glass_metal", "plastic", "classic_ma", "point_light", "dof", "sky"]


def mitsuba(scene: str, out: str, spp: int, seed: int, variant: str, blend: str = "auto") -> np.ndarray:
    cmd = [sys.executable, os.path.join(HERE, "render.py"), scene, "-o", out, "--spp", str(spp), "--seed",
           str(seed), "--variant", variant, "--blend", blend]
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{done.stderr}")
    json.loads(done.stdout.strip().splitlines()[-1])
    return compare.read_exr(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spp", type=int, default=1024)
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--variant", default="llvm_ad_rgb")
    parser.add_argument("--only")
    parser.add_argument("--keep")
    args = parser.parse_args()
    folder = args.keep or tempfile.mkdtemp(prefix="mitsuba-noise-")
    os.makedirs(folder, exist_ok=True)
    for name in REFERENCE_SCENES:
        if args.only and name != args.only:
            continue
        scene = os.path.join(HERE, "scenes", name + ".rt")
        renders = [mitsuba(scene, os.path.join(folder, f"{name}-{s}.exr"), args.spp, s, args.variant)
                   for s in range(args.seeds)]
        half = mitsuba(scene, os.path.join(folder, f"{name}-half.exr"), args.spp // 2, 100, args.variant)
        candidates = {}
        biased = mitsuba(scene, os.path.join(folder, f"{name}-blendbsdf.exr"), args.spp, 200, args.variant,
                         "blendbsdf")
        if not np.array_equal(biased, mitsuba(scene, os.path.join(folder, f"{name}-auto200.exr"), args.spp, 200,
                                              args.variant)):
            candidates["blendbsdf"] = lambda _: biased
        candidates["seed"] = lambda other: other
        candidates["half"] = lambda _: half
        candidates["x1.03"] = lambda other: other * 1.03
        def spot(other):
            out = other.copy()
            h, w = out.shape[:2]
            out[h // 2 - 8: h // 2 + 8, w // 2 - 8: w // 2 + 8] *= 1.1
            return out
        candidates["spot"] = spot
        for label, make in candidates.items():
            ratios_mean, ratios_max, verdicts = [], [], []
            for a, b in itertools.combinations(range(args.seeds), 2):
                others = [i for i in range(args.seeds) if i not in (a, b)]
                for c in others[:2]:
                    v = compare.judge(make(renders[c]), renders[a], renders[b])
                    ratios_mean.append(v.mean_error / v.mean_spread)
                    ratios_max.append(v.max_error / v.max_spread)
                    verdicts.append(v.passed)
            print(f"{name:12} {label:9} mean ratio {np.median(ratios_mean):5.2f} ({min(ratios_mean):5.2f} to "
                  f"{max(ratios_mean):5.2f})  max ratio {np.median(ratios_max):5.2f} ({min(ratios_max):5.2f} to "
                  f"{max(ratios_max):5.2f})  "
                  f"passed {sum(verdicts)}/{len(verdicts)}  spread mean {v.mean_spread:.4f} max {v.max_spread:.4f}",
                  flush=True)


if __name__ == "__main__":
    main()
