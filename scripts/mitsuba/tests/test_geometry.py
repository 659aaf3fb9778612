"""The converter's geometry against minirt itself, with no path mode needed:
scenes/geometry*.rt are classic scenes in flat colors (ambient 1, no light,
diffuse 1 and no specular), so minirt's classic render shows each object's
color K at every pixel it covers; Mitsuba's albedo AOV of the converted
scene shows the diffuse reflectance K at the same pixels. Both at 256
samples per pixel: the pictures agree up to anti-aliasing noise at edges
(measured: mean |difference| 0.005-0.008, largest pixel 0.07-0.09) when the
camera (orientation, field of view, up), every shape, its placement and the
TC checkerboard are converted right; a one-pixel shift, a mirrored image
or a swapped checker parity puts whole edges or areas off by the color
contrast (0.2-0.9)."""

import harness
import numpy as np
import pytest
from conftest import SCENES


@pytest.fixture(scope="module")
def minirt():
    return harness.minirt_command()


@pytest.mark.parametrize("name", ["geometry", "geometry_down"])
def test_converted_geometry_matches_minirt_classic_render(name, minirt, tmp_path):
    scene = SCENES / f"{name}.rt"
    mode = ["--mode", "classic"] if harness.path_mode_missing(minirt) is None else []
    harness.render_minirt(minirt, scene, tmp_path / "classic.exr", *mode)
    harness.render_mitsuba(scene, tmp_path / "albedo.exr", spp=256, seed=3, albedo=True)
    classic, albedo = harness.read(tmp_path / "classic.exr"), harness.read(tmp_path / "albedo.exr")
    assert classic.shape == albedo.shape
    difference = np.abs(classic - albedo).max(axis=2)
    worst = np.unravel_index(int(np.argmax(difference)), difference.shape)
    assert difference.mean() < 0.02, f"mean |difference| {difference.mean():.4f}"
    assert difference.max() < 0.25, f"|difference| {difference.max():.3f} at pixel (row, column) {worst}"
