"""Shared fixtures: the repository's paths, the `minirt` command to compare
with, and a helper that renders a scene with it and reads the picture back
(as a PPM, whose bytes are the PNG's pixels: no image library needed)."""

import json
import os
import subprocess
from pathlib import Path
from typing import Callable, List, Union

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]
SCENES = ROOT / "scenes"
# Every example scene, the textured ones included.
EXAMPLE_SCENES = sorted(SCENES.glob("*.rt")) + sorted((SCENES / "textures").glob("*.rt"))


def build_cli() -> Path:
    """`cargo build --release -p minirt-cli` from the repository root (so
    CARGO_TARGET_DIR is honoured), and the path of the `minirt` it built."""
    built = subprocess.run(
        ["cargo", "build", "--release", "-p", "minirt-cli", "--message-format=json-render-diagnostics"],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        text=True,
        check=True,
    )
    for line in built.stdout.splitlines():
        message = json.loads(line)
        if message.get("reason") == "compiler-artifact" and message.get("executable"):
            if message["target"]["name"] == "minirt":
                return Path(message["executable"])
    raise RuntimeError("cargo built no `minirt` executable")


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `minirt` command: $MINIRT_CLI if set (.ci/run sets it), else built now."""
    explicit = os.environ.get("MINIRT_CLI")
    path = Path(explicit) if explicit else build_cli()
    assert path.is_file(), f"no minirt command at {path}"
    return path


CliRender = Callable[..., np.ndarray]


def read_ppm(path: Path) -> np.ndarray:
    """The pixels of a binary PPM `minirt render` wrote (`P6\\nW H\\n255\\n`,
    then the rows), as an (H, W, 3) uint8 array."""
    data = path.read_bytes()
    magic, size, depth, pixels = data.split(b"\n", 3)
    width, height = (int(side) for side in size.split())
    assert (magic, depth, len(pixels)) == (b"P6", b"255", width * height * 3), path
    return np.frombuffer(pixels, np.uint8).reshape(height, width, 3).copy()


@pytest.fixture
def cli_render(cli: Path, tmp_path: Path) -> CliRender:
    """`cli_render(scene, "--width", "96", ...)`: the picture `minirt render`
    writes for `scene` with those flags (the PNG's pixels, read from the
    PPM it writes), as an (H, W, 3) uint8 array."""
    count = [0]

    def render(scene: Union[str, Path], *flags: str) -> np.ndarray:
        count[0] += 1
        out = tmp_path / f"cli-{count[0]}.ppm"
        command: List[str] = [str(cli), "render", str(scene), "--quiet", "-o", str(out), *flags]
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        assert done.returncode == 0, f"{' '.join(command)} failed:\n{done.stderr}"
        return read_ppm(out)

    return render


def quantise(linear: np.ndarray) -> np.ndarray:
    """The library's float → byte rule: clamp to [0, 1], ×255 in float32,
    round halves away from zero (NaN → 0)."""
    scaled = np.clip(np.nan_to_num(linear, nan=0.0), 0.0, 1.0).astype(np.float32) * np.float32(255.0)
    # In float64 the + 0.5 is exact, so floor gives round-half-up of the float32 value.
    return np.floor(scaled.astype(np.float64) + 0.5).astype(np.uint8)
