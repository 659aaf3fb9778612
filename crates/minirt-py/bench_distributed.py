"""Times a big still with `minirt render` against `minirt.distributed.render`
on a LocalCluster of single-threaded workers on this machine, checks that
they made the same picture, and measures the cost of one tile.

    python crates/minirt-py/bench_distributed.py --minirt target/release/minirt

Needs the package with its [dask] extra and Pillow. In one run, so both
see the same machine (the load average is printed before and after):

1. `minirt render SCENE --width W -o big.png --stats`: the whole process's
   wall time, and its render stage from `--stats` (again at the end, to
   see whether the machine stayed as quiet).
2. A LocalCluster(n_workers, threads_per_worker=1, processes=True) is
   started (timed apart) and warmed up with a small job (the workers import
   minirt and receive the scene once).
3. `distributed.render(scene, client, tile=T, width=W, threads=1)` for each
   tile size T: wall time in the caller, from the call to the assembled
   array; the first one is compared with the command's PNG, pixel for pixel.
4. Per-tile overhead: a picture small enough to render in milliseconds,
   cut into one tile and then into many; (time with many − time with one)
   / (extra tiles) is what a tile costs beyond its pixels: scheduling, the
   task's trip to a worker and back, placing the tile.
"""

import argparse
import logging
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image

import minirt
from minirt import distributed
from dask.distributed import Client, LocalCluster

ROOT = Path(__file__).resolve().parents[2]


def load_average() -> str:
    return " ".join(f"{value:.2f}" for value in os.getloadavg())


def time_command(command: list) -> tuple:
    started = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=True)
    wall = time.perf_counter() - started
    stage = next(line for line in done.stdout.splitlines() if line.startswith("render"))
    return wall, float(stage.split()[1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minirt", required=True, help="the minirt command (a release build)")
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "showcase.rt"))
    parser.add_argument("--width", type=int, default=3840)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--tiles", default="256,512,128,64")
    args = parser.parse_args()
    scene = minirt.load(args.scene)
    print(f"load average before: {load_average()} ({os.cpu_count()} CPUs)")

    folder = tempfile.TemporaryDirectory()
    png = Path(folder.name) / "big.png"
    command = [args.minirt, "render", args.scene, "--width", str(args.width), "-o", str(png), "--stats", "-q"]
    wall, stage = time_command(command)
    print(f"minirt render --width {args.width}: {wall:.2f} s wall, render stage {stage:.2f} s")
    with Image.open(png) as image:
        expected = np.asarray(image).copy()

    started = time.perf_counter()
    cluster = LocalCluster(
        n_workers=args.workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
        silence_logs=logging.ERROR,
    )
    client = Client(cluster)
    print(f"LocalCluster of {args.workers} single-threaded workers started in {time.perf_counter() - started:.2f} s")
    distributed.render(scene, client, tile=64, width=128, samples=1, threads=1, progress=False)

    for index, tile in enumerate(int(text) for text in args.tiles.split(",")):
        started = time.perf_counter()
        image = distributed.render(scene, client, tile=tile, width=args.width, threads=1, progress=False)
        wall = time.perf_counter() - started
        count = len(distributed.tiles((0, 0, image.shape[1], image.shape[0]), tile))
        same = "same pixels as the PNG" if index > 0 or np.array_equal(image, expected) else "DIFFERENT PICTURE"
        print(f"distributed.render tile={tile} ({count} tiles): {wall:.2f} s wall" + (f", {same}" if index == 0 else ""))
        if index == 0 and same == "DIFFERENT PICTURE":
            sys.exit(1)
        del image

    small = dict(width=256, samples=1, threads=1, progress=False)
    timings = {}
    for tile in (256, 8):
        best = float("inf")
        for _ in range(3):
            started = time.perf_counter()
            distributed.render(scene, client, tile=tile, **small)
            best = min(best, time.perf_counter() - started)
        timings[tile] = best
    extra = len(distributed.tiles((0, 0, 256, 144), 8)) - 1
    per_tile = (timings[8] - timings[256]) / extra
    print(
        f"per-tile overhead: 256x144 at 1 sample in 1 tile {timings[256] * 1e3:.0f} ms, in {extra + 1} tiles of 8x8 "
        f"{timings[8] * 1e3:.0f} ms: {per_tile * 1e3:.2f} ms per extra tile (best of 3)"
    )
    client.close()
    cluster.close()
    wall, stage = time_command(command)
    print(f"minirt render --width {args.width} again: {wall:.2f} s wall, render stage {stage:.2f} s")
    folder.cleanup()
    print(f"load average after: {load_average()}")


if __name__ == "__main__":
    main()
