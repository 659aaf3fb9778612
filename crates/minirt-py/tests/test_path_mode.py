"""Path mode from Python: `minirt.render(..., mode=)` gives the bytes of
`minirt render --mode` (sRGB-encoded uint8, linear float32), a `PT` scene
renders in path mode by default, and a wrong mode is a ValueError."""

import numpy as np
import pytest

import minirt
from conftest import SCENES, CliRender

CORNELL = SCENES / "path" / "cornell.rt"
BOTH = SCENES / "path" / "both_modes.rt"


def test_path_mode_is_the_command_s_bytes(cli_render: CliRender) -> None:
    scene = minirt.load(BOTH)
    image = minirt.render(scene, width=64, samples=4, mode="path")
    assert np.array_equal(image, cli_render(BOTH, "--width", "64", "--samples", "4", "--mode", "path"))
    classic = minirt.render(scene, width=64, samples=4)
    assert np.array_equal(classic, cli_render(BOTH, "--width", "64", "--samples", "4"))
    assert not np.array_equal(image, classic)


def test_a_pt_scene_renders_in_path_mode_unless_told_otherwise(cli_render: CliRender) -> None:
    scene = minirt.load(CORNELL)
    default = minirt.render(scene, width=40, samples=2, threads=2)
    assert np.array_equal(default, cli_render(CORNELL, "--width", "40", "--samples", "2"))
    classic = minirt.render(scene, width=40, samples=2, mode="classic")
    assert np.array_equal(classic, cli_render(CORNELL, "--width", "40", "--samples", "2", "--mode", "classic"))
    assert not np.array_equal(default, classic)


def test_path_mode_floats_are_linear_and_bytes_srgb() -> None:
    scene = minirt.load(CORNELL)
    linear = minirt.render(scene, width=24, samples=2, dtype="float32")
    encoded = minirt.render(scene, width=24, samples=2)
    x = np.clip(linear, 0.0, 1.0).astype(np.float64)
    srgb = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    assert np.max(np.abs(np.round(srgb * 255) - encoded.astype(np.float64))) <= 1
    assert np.mean(encoded) > np.mean(np.round(x * 255)), "sRGB brightens the mid tones"


def test_a_wrong_mode_is_a_value_error() -> None:
    scene = minirt.load(CORNELL)
    with pytest.raises(ValueError, match='mode must be "classic" or "path"'):
        minirt.render(scene, width=8, mode="pathtraced")
