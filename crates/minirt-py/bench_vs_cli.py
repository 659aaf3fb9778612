"""Times `minirt.render` against `minirt render` on the "typical" scene of
scripts/bench_vs_povray.py (15 primitives, 3 lights, 4 bounces) at
1920×1080, 1 sample, the same threads, alternating the two, and checks that
they made the same picture.

    python crates/minirt-py/bench_vs_cli.py --minirt target/release/minirt --runs 3

Needs the package installed (`pip install ./crates/minirt-py`) and Pillow.
For each run: the command's whole process (wall), its read + prepare +
render stages (from `--stats`), and in this process `minirt.load` +
`minirt.render` on a freshly loaded scene (so the BVH is built, as the
command builds it), then a second `minirt.render` of the same scene; and
the CPU time (user + system, all threads) of the command's process and of
the load + first render, which depends less on other processes' load.
"""

import argparse
import importlib.util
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

import minirt

ROOT = Path(__file__).resolve().parents[2]
WIDTH, HEIGHT, SAMPLES = 1920, 1080, 1


def typical_scene() -> str:
    spec = importlib.util.spec_from_file_location("bench_vs_povray", ROOT / "scripts" / "bench_vs_povray.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.typical_scene(SAMPLES)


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
    png = folder / "typical.png"
    settings = dict(width=WIDTH, height=HEIGHT, samples=SAMPLES, threads=args.threads)
    flags = [text for name, value in settings.items() for text in (f"--{name}", str(value))]
    command = [args.minirt, "render", str(scene_path), "-o", str(png), "--stats", *flags]

    cli_wall, cli_stages, py_first, py_again = [], [], [], []
    cli_cpu, py_cpu = [], []
    image = None
    for run in range(args.runs):
        children = resource.getrusage(resource.RUSAGE_CHILDREN)
        started = time.perf_counter()
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=True)
        cli_wall.append(time.perf_counter() - started)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cli_cpu.append(after.ru_utime + after.ru_stime - children.ru_utime - children.ru_stime)
        stage = {name: float(seconds) for name, seconds in re.findall(r"^(read|prepare|render)\s+([\d.]+) s$", done.stdout, re.M)}
        cli_stages.append(stage["read"] + stage["prepare"] + stage["render"])

        cpu = time.process_time()
        started = time.perf_counter()
        scene = minirt.load(scene_path)
        image = minirt.render(scene, **settings)
        py_first.append(time.perf_counter() - started)
        py_cpu.append(time.process_time() - cpu)
        started = time.perf_counter()
        minirt.render(scene, **settings)
        py_again.append(time.perf_counter() - started)
        print(
            f"run {run + 1}: minirt render {cli_wall[-1]:.3f} s (read+prepare+render {cli_stages[-1]:.3f} s, "
            f"CPU {cli_cpu[-1]:.3f} s) | minirt.load+render {py_first[-1]:.3f} s (CPU {py_cpu[-1]:.3f} s), "
            f"render again {py_again[-1]:.3f} s",
            flush=True,
        )

    with Image.open(png) as written:
        same = image is not None and np.array_equal(np.asarray(written), image)
    median = statistics.median
    print(
        f"median: minirt render {median(cli_wall):.3f} s (stages {median(cli_stages):.3f} s, "
        f"CPU {median(cli_cpu):.3f} s); minirt.load+render {median(py_first):.3f} s (CPU {median(py_cpu):.3f} s); "
        f"render again {median(py_again):.3f} s; python / command: stages {median(py_first) / median(cli_stages):.3f}, "
        f"CPU {median(py_cpu) / median(cli_cpu):.3f}; same picture: {same}"
    )
    if not same:
        sys.exit("the pictures differ")


if __name__ == "__main__":
    main()
