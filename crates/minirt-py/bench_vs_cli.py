"""Times `minirt.render` against `minirt render` on the "typical" scene of
scripts/bench_vs_povray.py (15 primitives, 3 lights, 4 bounces) at
1920×1080, 1 sample, the same threads, alternating the two, and checks that
they made the same picture.

    python crates/minirt-py/bench_vs_cli.py --minirt target/release/minirt --runs 3

Needs the package installed (`pip install ./crates/minirt-py`) and Pillow.
Each run starts a fresh process for both, since a process's first render
pays for fresh memory and threads that later ones do not:

- the command, `minirt render typical.rt -o typical.ppm --stats ...` and
  the same with `-o typical.png`: its read + prepare + render stages (from
  `--stats`; the command streams rows to the file as bands finish, so its
  render stage includes quantising them, and for PNG compressing them) and
  the whole process's wall and CPU time. The PPM run does the work
  `minirt.render` does (render, quantise to bytes); the PNG run adds the
  compression a user of the command also waits for;
- a Python process that times, inside itself (half a second after
  `import numpy`, whose OpenBLAS threads spin for a while after import),
  `minirt.load` + `minirt.render`
  (the first render builds the BVH, as the command does), then a second
  `minirt.render` of the same scene; and its CPU time for load + first render.
"""

import argparse
import importlib.util
import json
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[2]
WIDTH, HEIGHT, SAMPLES = 1920, 1080, 1

# Run in a fresh interpreter: load + first render, then a second render.
CHILD = """
import json, sys, time
import numpy as np
import minirt
# numpy's bundled OpenBLAS starts a thread per CPU on import, which spins
# for about 0.1 s (50 ms of CPU here): let it settle before timing.
time.sleep(0.5)
path, out, width, height, samples, threads = sys.argv[1:]
settings = dict(width=int(width), height=int(height), samples=int(samples), threads=int(threads))
cpu, started = time.process_time(), time.perf_counter()
scene = minirt.load(path)
image = minirt.render(scene, **settings)
first, first_cpu = time.perf_counter() - started, time.process_time() - cpu
started = time.perf_counter()
minirt.render(scene, **settings)
again = time.perf_counter() - started
np.save(out, image)
print(json.dumps(dict(first=first, first_cpu=first_cpu, again=again)))
"""


def typical_scene() -> str:
    spec = importlib.util.spec_from_file_location("bench_vs_povray", ROOT / "scripts" / "bench_vs_povray.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.typical_scene(SAMPLES)


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minirt", default=str(ROOT / "target" / "release" / "minirt"))
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--keep", help="write the scene and pictures here instead of a temporary folder")
    args = parser.parse_args()

    folder = Path(args.keep or tempfile.mkdtemp(prefix="minirt-py-bench-"))
    folder.mkdir(parents=True, exist_ok=True)
    scene_path = folder / "typical.rt"
    scene_path.write_text(typical_scene())
    array = folder / "typical.npy"
    settings = dict(width=WIDTH, height=HEIGHT, samples=SAMPLES, threads=args.threads)
    flags = [text for name, value in settings.items() for text in (f"--{name}", str(value))]
    outputs = {kind: folder / f"typical.{kind}" for kind in ("ppm", "png")}
    commands = {kind: [args.minirt, "render", str(scene_path), "-o", str(out), "--stats", *flags] for kind, out in outputs.items()}
    child = [sys.executable, "-c", CHILD, str(scene_path), str(array), *(str(v) for v in settings.values())]

    cli = {kind: dict(stages=[], wall=[], cpu=[]) for kind in commands}
    py = dict(first=[], first_cpu=[], again=[])
    for run in range(args.runs):
        line = [f"run {run + 1}:"]
        for kind, command in commands.items():
            cpu, started = children_cpu(), time.perf_counter()
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=True)
            cli[kind]["wall"].append(time.perf_counter() - started)
            cli[kind]["cpu"].append(children_cpu() - cpu)
            stage = dict(re.findall(r"^(read|prepare|render)\s+([\d.]+) s$", done.stdout, re.M))
            cli[kind]["stages"].append(sum(float(stage[name]) for name in ("read", "prepare", "render")))
            line.append(
                f"minirt render -o .{kind} {cli[kind]['stages'][-1]:.3f} s "
                f"(process {cli[kind]['wall'][-1]:.3f} s, CPU {cli[kind]['cpu'][-1]:.3f} s) |"
            )
        timings = json.loads(subprocess.run(child, stdout=subprocess.PIPE, text=True, check=True).stdout)
        for key in py:
            py[key].append(timings[key])
        line.append(f"minirt.load+render {py['first'][-1]:.3f} s (CPU {py['first_cpu'][-1]:.3f} s), again {py['again'][-1]:.3f} s")
        print(" ".join(line), flush=True)

    image = np.load(array)
    with Image.open(outputs["png"]) as png, Image.open(outputs["ppm"]) as ppm:
        same = np.array_equal(np.asarray(png), image) and np.array_equal(np.asarray(ppm), image)
    median = statistics.median
    summary = ["median:"]
    for kind, times in cli.items():
        summary.append(
            f"minirt render -o .{kind} {median(times['stages']):.3f} s (process {median(times['wall']):.3f} s, "
            f"CPU {median(times['cpu']):.3f} s);"
        )
    summary.append(
        f"minirt.load+render {median(py['first']):.3f} s (CPU {median(py['first_cpu']):.3f} s), "
        f"again {median(py['again']):.3f} s;"
    )
    for kind, times in cli.items():
        summary.append(f"python / .{kind} = {median(py['first']) / median(times['stages']):.3f};")
    summary.append(f"same picture: {same}")
    print(" ".join(summary))
    if not same:
        sys.exit("the pictures differ")


if __name__ == "__main__":
    main()
