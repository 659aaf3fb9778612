"""Running the two renderers: Mitsuba 3 through render.py (a process per
render) and the `minirt` command, each to a linear EXR, timed as whole
processes. Shared by the tests and scripts/bench_path_vs_mitsuba.py.

- `minirt_command()`: $MINIRT_CLI (as .ci/run sets it), else the release
  build in the repository's target folder (built with cargo when missing).
- `path_mode_missing(minirt)`: why `minirt render` cannot render path mode
  (no `--mode` in its help), or None.
- `mitsuba_variant()`: $MITSUBA_VARIANT if set, else `llvm_ad_rgb` when a
  tiny render with it works (it needs an LLVM library; see README.md),
  else `scalar_rgb`.
"""

import json
import os
import subprocess
import sys
import time
from functools import lru_cache
from pathlib import Path
from typing import Dict, List, Optional, Tuple

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
RENDER = HERE / "render.py"


def minirt_command() -> Path:
    explicit = os.environ.get("MINIRT_CLI")
    if explicit:
        return Path(explicit)
    built = REPO / "target" / "release" / "minirt"
    if not built.is_file():
        subprocess.run(["cargo", "build", "--release", "-p", "minirt-cli"], cwd=REPO, check=True)
    return built


@lru_cache(maxsize=None)
def path_mode_missing(minirt: Path) -> Optional[str]:
    done = subprocess.run([str(minirt), "render", "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    if "--mode" not in done.stdout:
        return (f"{minirt} has no path mode yet: `minirt render --help` lists no `--mode` option "
                "(issue 23). The Mitsuba comparison needs `minirt render SCENE --mode path`.")
    return None


@lru_cache(maxsize=None)
def mitsuba_variant() -> str:
    chosen = os.environ.get("MITSUBA_VARIANT")
    if chosen:
        return chosen
    probe = ("import mitsuba as mi; mi.set_variant('llvm_ad_rgb'); import drjit as dr; "
             "print(float(dr.sum(dr.arange(mi.Float, 4) * 2)[0]))")
    done = subprocess.run([sys.executable, "-c", probe], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=300)
    return "llvm_ad_rgb" if done.returncode == 0 and done.stdout.strip() == "12.0" else "scalar_rgb"


def run_timed(cmd: List[str], cwd: Optional[Path] = None) -> Tuple[float, str]:
    """(wall seconds, stdout) of a command that must succeed."""
    start = time.perf_counter()
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"failed ({done.returncode}): {' '.join(map(str, cmd))}\n{done.stderr[-3000:]}")
    return wall, done.stdout


def render_mitsuba(scene: Path, out: Path, spp: int, seed: int, variant: Optional[str] = None,
                   **options) -> Dict:
    """Renders with render.py; returns its timings plus the process's wall time."""
    cmd = [sys.executable, str(RENDER), str(scene), "-o", str(out), "--spp", str(spp), "--seed", str(seed),
           "--variant", variant or mitsuba_variant()]
    for key, value in options.items():
        if value is True:
            cmd.append(f"--{key}")
        elif value is not None and value is not False:
            cmd += [f"--{key}", str(value)]
    wall, stdout = run_timed(cmd)
    times = json.loads(stdout.strip().splitlines()[-1])
    times["wall_s"] = wall
    return times


def render_minirt(minirt: Path, scene: Path, out: Path, *flags: str) -> float:
    """`minirt render SCENE -o OUT --quiet FLAGS...`; returns the wall time."""
    wall, _ = run_timed([str(minirt), "render", str(scene), "-o", str(out), "--quiet", *flags])
    return wall


def read(path: Path) -> np.ndarray:
    import compare

    return compare.read_exr(str(path))
