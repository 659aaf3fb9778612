"""Scenes with problems raise `minirt.SceneError` with every diagnostic where
the command puts it; bad arguments raise `ValueError` naming the argument."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import minirt
from conftest import SCENES, CliRender

BROKEN = (
    "A 0.2 255,255,255\n"
    "C 0,0,-5 0,0,1 60\n"
    "sph 0,0,0 2 255,0,0\n"
    "sp 0,0,0 -2 255,0,0\n"
    "L 0,5,0 1.5\n"
    "pl 0,0,0 0,x,0 255,255,255\n"
    "cy 0,0,0 0,1,0 1 2 255,0,0 nowhere\n"
)

# (line, column, kind, start of the message), as `minirt check` reports them.
BROKEN_DIAGNOSTICS = [
    (3, 1, "unknown_identifier", "unknown identifier `sph`"),
    (4, 10, "out_of_range", "sphere diameter must be > 0, found -2"),
    (5, 9, "out_of_range", "light intensity must be in [0, 1], found 1.5"),
    (6, 10, "malformed_vector", "plane normal must be three numbers"),
    (7, 28, "undefined_name", "cylinder material `nowhere` is not defined"),
]


def check_broken(error: minirt.SceneError, file: str) -> None:
    found = [(d.line, d.column, d.kind, d.message) for d in error.diagnostics]
    assert len(found) == len(BROKEN_DIAGNOSTICS), found
    for (line, column, kind, message), expected in zip(found, BROKEN_DIAGNOSTICS):
        assert (line, column, kind) == expected[:3]
        assert message.startswith(expected[3])
    for diagnostic in error.diagnostics:
        assert diagnostic.severity == "error"
        assert diagnostic.file == file
        assert f"{file}:{diagnostic.line}:{diagnostic.column}: error: {diagnostic.message}" in str(error)
        assert str(diagnostic) == f"{file}:{diagnostic.line}:{diagnostic.column}: error: {diagnostic.message}"
    assert error.diagnostics[0].help == "did you mean `sp`?"
    assert error.diagnostics[1].help is None
    assert error.file == file


def test_a_broken_scene_lists_every_error_with_its_line_and_column() -> None:
    with pytest.raises(minirt.SceneError) as raised:
        minirt.loads(BROKEN, name="broken.rt")
    check_broken(raised.value, "broken.rt")
    assert isinstance(raised.value, Exception)
    assert str(raised.value).startswith(
        "Error\nbroken.rt:3:1: error: unknown identifier `sph`\n3 | sph 0,0,0 2 255,0,0\n  | ^^^\n  = help: did you mean `sp`?\n"
    )


def test_a_broken_scene_file_says_what_the_command_prints(tmp_path: Path, cli: Path) -> None:
    path = tmp_path / "broken.rt"
    path.write_text(BROKEN)
    with pytest.raises(minirt.SceneError) as raised:
        minirt.load(path)
    check_broken(raised.value, str(path))
    command = [str(cli), "render", str(path), "-o", str(tmp_path / "never.png")]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env={**os.environ, "NO_COLOR": "1"})
    assert done.returncode == 1
    assert str(raised.value) + "\n" == done.stderr


def test_a_missing_file() -> None:
    with pytest.raises(minirt.SceneError) as raised:
        minirt.load("no/such/scene.rt")
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.severity, diagnostic.kind, diagnostic.file) == ("error", "io", "no/such/scene.rt")
    assert (diagnostic.line, diagnostic.column) == (None, None)
    assert "no such file" in diagnostic.message
    assert str(raised.value) == "Error\nno/such/scene.rt: error: cannot read `no/such/scene.rt`: no such file"


def test_a_directory_is_no_scene(tmp_path: Path) -> None:
    with pytest.raises(minirt.SceneError, match="is a directory"):
        minirt.load(tmp_path)


def test_warnings_are_kept_on_a_scene_that_loads() -> None:
    scene = minirt.loads("A 0.2 255,255,255\nC 0,0,-5 0,0,1 180\nsp 0,0,0 2 255,0,0\n", name="wide.rt")
    (warning,) = scene.warnings
    assert (warning.severity, warning.kind, warning.file) == ("warning", "fov_clamped", "wide.rt")
    assert (warning.line, warning.column) == (2, 16)
    assert warning.help is not None and "179.9" in warning.help
    assert scene.camera.fov == 179.9
    assert minirt.render(scene, width=8, height=4, samples=1).shape == (4, 8, 3)


def test_textures_are_found_beside_the_scene_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, cli_render: CliRender) -> None:
    monkeypatch.chdir(tmp_path)  # not beside the scene
    scene = minirt.load(SCENES / "textures" / "earth.rt")
    assert np.array_equal(minirt.render(scene, width=64), cli_render(SCENES / "textures" / "earth.rt", "--width", "64"))


def test_loads_takes_textures_from_assets(cli_render: CliRender) -> None:
    folder = SCENES / "textures"
    text = (folder / "earth.rt").read_text()
    assets = {
        "earth_day.jpg": (folder / "earth_day.jpg").read_bytes(),
        "earth_relief.jpg": bytearray((folder / "earth_relief.jpg").read_bytes()),
    }
    scene = minirt.loads(text, name="earth.rt", assets=assets)
    assert scene.warnings == []
    assert np.array_equal(minirt.render(scene, width=64), cli_render(folder / "earth.rt", "--width", "64"))
    # A name without a folder serves the same file under a folder in the scene.
    in_folder = text.replace("earth_day.jpg", "textures/earth_day.jpg")
    assets_view = {"earth_day.jpg": memoryview(assets["earth_day.jpg"]), "earth_relief.jpg": assets["earth_relief.jpg"]}
    assert np.array_equal(minirt.render(minirt.loads(in_folder, assets=assets_view), width=64), minirt.render(scene, width=64))


def test_loads_says_which_texture_assets_lack() -> None:
    folder = SCENES / "textures"
    text = (folder / "earth.rt").read_text()
    with pytest.raises(minirt.SceneError) as raised:
        minirt.loads(text, name="earth.rt", assets={"earth_day.jpg": (folder / "earth_day.jpg").read_bytes()})
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.kind, diagnostic.line, diagnostic.column) == ("asset", 10, 16)
    assert "earth_relief.jpg" in diagnostic.message
    assert str(raised.value).startswith("Error\nearth.rt:10:16: error: bump map `earth_relief`")
    # Nothing is read from disk, even where the file exists.
    with pytest.raises(minirt.SceneError) as raised:
        minirt.loads(text, name=str(folder / "earth.rt"))
    assert [d.line for d in raised.value.diagnostics] == [9, 10]


def test_assets_must_be_bytes() -> None:
    with pytest.raises(TypeError, match=r"assets\['earth_day.jpg'\]|assets\[\"earth_day.jpg\"\]"):
        minirt.loads("A 0.2 255,255,255\nC 0,0,-5 0,0,1 60\n", assets={"earth_day.jpg": "not bytes"})


SCENE_TEXT = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 60\nsp 0,0,0 2 255,0,0\n"


@pytest.mark.parametrize(
    "arguments, named",
    [
        (dict(width=-5), "width"),
        (dict(width=0), "width"),
        (dict(height=16385), "height"),
        (dict(samples=0), "samples"),
        (dict(samples=4097), "samples"),
        (dict(bounces=-1), "bounces"),
        (dict(bounces=65), "bounces"),
        (dict(threads=0), "threads"),
        (dict(threads=33), "threads"),
        (dict(dtype="float64"), "dtype"),
        (dict(dtype="rgb"), "dtype"),
        (dict(region=(0, 0, 0, 4)), "region"),
        (dict(region=(0, 0, 9, 4)), "region"),
        (dict(region=(-1, 0, 4, 4)), "region"),
        (dict(region=(0, 0, 4)), "region"),
        (dict(region="0,0,4,4"), "region"),
    ],
)
def test_a_bad_argument_is_a_value_error_naming_it(arguments: dict, named: str) -> None:
    scene = minirt.loads(SCENE_TEXT)
    with pytest.raises(ValueError, match=f"^{named} "):
        minirt.render(scene, width=arguments.pop("width", 8), height=arguments.pop("height", 6), **arguments)


def test_a_progress_that_cannot_be_called_is_a_type_error() -> None:
    with pytest.raises(TypeError, match="^progress "):
        minirt.render(minirt.loads(SCENE_TEXT), width=8, height=6, progress=5)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "position, orientation, fov, named",
    [
        ((0, 0, 0), (0, 0, 0), 60, "orientation"),
        ((0, 0, 0), (0, 0, 1), 0, "fov"),
        ((0, 0, 0), (0, 0, 1), 180, "fov"),
        ((0, 0, 0), (0, 0, 1), float("nan"), "fov"),
        ((0, 0), (0, 0, 1), 60, "position"),
        ((0, 0, float("inf")), (0, 0, 1), 60, "position"),
        ((0, 0, 0), (0, 0, 1, 0), 60, "orientation"),
    ],
)
def test_a_bad_camera_is_a_value_error_naming_the_field(position, orientation, fov, named: str) -> None:
    with pytest.raises(ValueError, match=f"^{named} "):
        minirt.Camera(position, orientation, fov)
