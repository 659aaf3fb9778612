#!/usr/bin/env python3
"""A stand-in for `minirt` with path mode, for trying the comparison harness
before minirt has one: `fake_minirt.py render SCENE -o OUT.exr --quiet
--mode path --samples N [--width W --height H --threads T]` renders SCENE
with Mitsuba (render.py) with a seed of its own, optionally scaled by
$FAKE_MINIRT_SCALE (say 1.03, to see a biased renderer fail);
`render --help` mentions `--mode` as minirt's will. Classic mode, and
anything else, is handed to the real minirt in $FAKE_MINIRT_REAL.

    FAKE_MINIRT_PYTHON=VENV/bin/python MINIRT_CLI=scripts/mitsuba/fake_minirt.py \
        VENV/bin/python -m pytest scripts/mitsuba/tests

(VENV: one with requirements.txt installed) is a dry run of the whole test, timings included (Mitsuba standing in for
minirt). Not used by CI.
"""

import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def main() -> None:
    args = sys.argv[1:]
    if args[:2] == ["render", "--help"]:
        print("fake minirt: render SCENE -o OUT --mode classic|path --samples N")
        return
    if args[:1] != ["render"] or "path" not in args:
        real = os.environ.get("FAKE_MINIRT_REAL", os.path.join(HERE, "..", "..", "target", "release", "minirt"))
        args = [a for i, a in enumerate(args) if a != "--mode" and (i == 0 or args[i - 1] != "--mode")]
        os.execv(real, [real] + args)
    scene = args[1]
    out = args[args.index("-o") + 1]
    options = {"--samples": "--spp", "--width": "--width", "--height": "--height", "--threads": "--threads"}
    python = os.environ.get("FAKE_MINIRT_PYTHON", sys.executable)
    cmd = [python, os.path.join(HERE, "render.py"), scene, "-o", out, "--seed", "77"]
    for flag, option in options.items():
        if flag in args:
            cmd += [option, args[args.index(flag) + 1]]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    scale = os.environ.get("FAKE_MINIRT_SCALE")
    if scale:
        rescale = ("import sys, numpy as np, mitsuba as mi; mi.set_variant('scalar_rgb'); "
                   "b = np.array(mi.Bitmap(sys.argv[1]), dtype=np.float32)[..., :3] * float(sys.argv[2]); "
                   "mi.Bitmap(b).write(sys.argv[1])")
        subprocess.run([python, "-c", rescale, out, scale], check=True)


if __name__ == "__main__":
    main()
