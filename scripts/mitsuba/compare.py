"""Compares a candidate render (minirt's) with two Mitsuba renders of the
same scene made with different seeds, on block-averaged linear images.

With A and B the two Mitsuba renders and M the candidate, all averaged over
BLOCK x BLOCK pixel blocks, per block and channel:

    R = (A + B) / 2                       the reference
    s = R + 0.05 * mean(R)                the scale (keeps dark blocks finite)
    e_M  = |M - R| / s                    the candidate's relative error
    e_AB = |A - B| / s                    Mitsuba's own seed-to-seed error

and the candidate passes when

    mean(e_M) <= K_MEAN * mean(e_AB) + M_MEAN   and
    max(e_M)  <= K_MAX  * max(e_AB)  + M_MAX

(mean and max over all blocks and channels). For a candidate as noisy as
Mitsuba and unbiased, E|M - R| / E|A - B| = sqrt(1.5 / 2) = 0.87; the
factors and margins are set from measured renders (README.md in this
folder says how), so that a correct renderer up to about twice Mitsuba's
noise variance passes and a bias of a few percent anywhere fails.
"""

import os
from dataclasses import dataclass
from typing import Optional

import numpy as np

BLOCK = 8
FLOOR = 0.05
K_MEAN, M_MEAN = 1.25, 0.002
K_MAX, M_MAX = 1.6, 0.01


def read_exr(path: str) -> np.ndarray:
    """An EXR file's first three channels as an (H, W, 3) float32 array."""
    import mitsuba as mi

    if not mi.variant():
        mi.set_variant("scalar_rgb")
    bitmap = mi.Bitmap(path)
    return np.array(bitmap, dtype=np.float32)[..., :3]


def block_average(image: np.ndarray, block: int = BLOCK) -> np.ndarray:
    """Means over block x block tiles (a partial last row or column of
    tiles is dropped)."""
    h, w = image.shape[0] // block, image.shape[1] // block
    tiles = image[: h * block, : w * block].reshape(h, block, w, block, -1)
    return tiles.mean(axis=(1, 3), dtype=np.float64)


@dataclass
class Verdict:
    mean_error: float  # mean(e_M)
    max_error: float  # max(e_M)
    mean_spread: float  # mean(e_AB)
    max_spread: float  # max(e_AB)
    worst_block: tuple  # (row, column, channel) of max(e_M)

    @property
    def mean_limit(self) -> float:
        return K_MEAN * self.mean_spread + M_MEAN

    @property
    def max_limit(self) -> float:
        return K_MAX * self.max_spread + M_MAX

    @property
    def passed(self) -> bool:
        return self.mean_error <= self.mean_limit and self.max_error <= self.max_limit

    def __str__(self) -> str:
        row, column, channel = self.worst_block
        return (f"mean error {self.mean_error:.4f} (limit {self.mean_limit:.4f} = {K_MEAN} x Mitsuba's seed spread "
                f"{self.mean_spread:.4f} + {M_MEAN}); max error {self.max_error:.4f} (limit {self.max_limit:.4f} = "
                f"{K_MAX} x {self.max_spread:.4f} + {M_MAX}) at block row {row}, column {column}, channel "
                f"{'RGB'[channel]} ({BLOCK}x{BLOCK} pixels)")


def errors(candidate: np.ndarray, first: np.ndarray, second: np.ndarray, block: int = BLOCK):
    """(e_M, e_AB) per block and channel, as in the module's docstring."""
    a, b, m = (block_average(x, block) for x in (first, second, candidate))
    reference = 0.5 * (a + b)
    scale = reference + FLOOR * max(float(reference.mean()), 1e-6)
    return np.abs(m - reference) / scale, np.abs(a - b) / scale


def judge(candidate: np.ndarray, first: np.ndarray, second: np.ndarray, block: int = BLOCK) -> Verdict:
    if not candidate.shape == first.shape == second.shape:
        raise ValueError(f"image sizes differ: {candidate.shape}, {first.shape}, {second.shape}")
    e_m, e_ab = errors(candidate, first, second, block)
    worst = np.unravel_index(int(np.argmax(e_m)), e_m.shape)
    return Verdict(float(e_m.mean()), float(e_m.max()), float(e_ab.mean()), float(e_ab.max()),
                   tuple(int(i) for i in worst))


def _srgb8(image: np.ndarray) -> np.ndarray:
    x = np.clip(image, 0.0, 1.0)
    x = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    return (x * 255 + 0.5).astype(np.uint8)


def write_png(path: str, image: np.ndarray, zoom: int = 4) -> None:
    import mitsuba as mi

    if not mi.variant():
        mi.set_variant("scalar_rgb")
    big = np.repeat(np.repeat(_srgb8(image), zoom, axis=0), zoom, axis=1)
    mi.Bitmap(np.ascontiguousarray(big)).write(path)


def write_diagnostics(folder: str, name: str, candidate: np.ndarray, first: np.ndarray, second: np.ndarray,
                      block: int = BLOCK, candidate_name: str = "minirt") -> Optional[str]:
    """Writes NAME-minirt.png, NAME-mitsuba.png (seed A), NAME-diff.png (|M - R|
    per pixel, x4) and NAME-blocks.png (e_M per block, scaled so 0.1 is white)
    into `folder`, plus the three EXRs; returns the folder."""
    import mitsuba as mi

    os.makedirs(folder, exist_ok=True)
    reference = 0.5 * (first + second)
    write_png(os.path.join(folder, f"{name}-{candidate_name}.png"), candidate)
    write_png(os.path.join(folder, f"{name}-mitsuba.png"), reference)
    write_png(os.path.join(folder, f"{name}-diff.png"), 4.0 * np.abs(candidate - reference))
    e_m, _ = errors(candidate, first, second, block)
    blocks = np.repeat(np.repeat(np.clip(e_m / 0.1, 0, 1), block, axis=0), block, axis=1).astype(np.float32)
    write_png(os.path.join(folder, f"{name}-blocks.png"), blocks)
    for tag, image in ((candidate_name, candidate), ("mitsuba-a", first), ("mitsuba-b", second)):
        mi.Bitmap(np.ascontiguousarray(image.astype(np.float32))).write(os.path.join(folder, f"{name}-{tag}.exr"))
    return folder
