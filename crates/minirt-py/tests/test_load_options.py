"""`load` and `loads` take the command's scene flags: `camera=N` is
`--camera N`, `strict=True` is `--strict`, `width`/`height` are
`--width`/`--height` (so an `R` above 16384 loads): the same pictures, and
the same reports in their `SceneError`s as the command prints."""

import os
import pickle
import subprocess
from pathlib import Path
from typing import List

import numpy as np
import pytest

import minirt
from conftest import CliRender

# Three old-style cameras, each looking at the ball from another side.
CAMERAS = """\
A 0.2 255,255,255
c 0,1,-6 0,0,1 60
c 6,1,0 -1,0,0 50
c 0,7,-0.5 0,-1,0.1 70
L -3,4,-3 0.8 255,255,255
sp 0,0,0 2 255,0,0
cy 1.5,0,0.5 0,1,0 0.5 1.5 0,120,255
pl 0,-1,0 0,1,0 200,200,200
"""

# A field of view of 180 is a warning (179.9 is used), an error under --strict.
WIDE = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 180\nL 0,5,-5 0.7\nsp 0,0,0 2 255,0,0\n"

# A poster's resolution, above the 16384 a side a render allows.
POSTER = "R 20000 20000\nA 0.2 255,255,255\nC 0,1,-6 0,0,1 60\nL -3,4,-3 0.8\nsp 0,0,0 2 255,0,0\npl 0,-1,0 0,1,0 200,200,200\n"


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text)
    return path


def cli_failure(cli: Path, *arguments: str) -> str:
    """What `minirt ARGUMENTS` prints on stderr when it fails on the scene (status 1)."""
    command: List[str] = [str(cli), *arguments]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          env={**os.environ, "NO_COLOR": "1"})
    assert done.returncode == 1, f"{' '.join(command)}: status {done.returncode}\n{done.stderr}"
    return done.stderr


def cli_png(cli: Path, scene: Path, out: Path, *flags: str) -> bytes:
    command: List[str] = [str(cli), "render", str(scene), "--quiet", "-o", str(out), *flags]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert done.returncode == 0, f"{' '.join(command)} failed:\n{done.stderr}"
    return out.read_bytes()


def saved(image: np.ndarray, path: Path) -> bytes:
    minirt.save(image, path)
    return path.read_bytes()


@pytest.mark.parametrize("number", [1, 2, 3])
def test_camera_n_looks_through_the_command_s_camera_n(tmp_path: Path, cli_render: CliRender, number: int) -> None:
    path = write(tmp_path, "cameras.rt", CAMERAS)
    scene = minirt.load(path, camera=number)
    expected = cli_render(path, "--camera", str(number), "--width", "64")
    assert np.array_equal(minirt.render(scene, width=64), expected)
    assert np.array_equal(minirt.render(minirt.loads(CAMERAS, "cameras.rt", camera=number), width=64), expected)
    assert scene.camera.fov == [60, 50, 70][number - 1]
    # The default is the first camera.
    if number == 1:
        assert minirt.load(path).camera == scene.camera


def test_a_camera_the_scene_lacks_is_the_command_s_error(tmp_path: Path, cli: Path) -> None:
    path = write(tmp_path, "cameras.rt", CAMERAS)
    with pytest.raises(minirt.SceneError) as raised:
        minirt.load(path, camera=4)
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.kind, diagnostic.line) == ("no_such_camera", None)
    assert diagnostic.message == "camera 4 was asked for, but the scene has 3 cameras"
    assert str(raised.value) + "\n" == cli_failure(cli, "render", str(path), "--camera", "4", "-o", str(tmp_path / "x.png"))
    with pytest.raises(minirt.SceneError, match="inline.rt: error: camera 2 was asked for, but the scene has 1 camera\n"):
        minirt.loads(WIDE, camera=2)


@pytest.mark.parametrize("number", [0, -1])
def test_cameras_are_numbered_from_1(number: int) -> None:
    with pytest.raises(ValueError, match=rf"^camera must be an integer from 1 .*got {number}$"):
        minirt.loads(CAMERAS, camera=number)


def test_strict_makes_warnings_the_command_s_errors(tmp_path: Path, cli: Path) -> None:
    path = write(tmp_path, "wide.rt", WIDE)
    assert [w.kind for w in minirt.load(path).warnings] == ["fov_clamped"]
    with pytest.raises(minirt.SceneError) as raised:
        minirt.load(path, strict=True)
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.severity, diagnostic.kind, diagnostic.line, diagnostic.column) == ("error", "fov_clamped", 2, 16)
    report = str(raised.value)
    assert report.startswith(f"Error\n{path}:2:16: error: camera field of view 180")
    assert report + "\n" == cli_failure(cli, "render", str(path), "--strict", "-o", str(tmp_path / "x.png"))
    assert report + "\n" == cli_failure(cli, "check", str(path), "--strict").split(f"{path}: 1 error")[0]
    with pytest.raises(minirt.SceneError) as from_text:
        minirt.loads(WIDE, name=str(path), strict=True)
    assert str(from_text.value) == report
    # A scene without warnings loads as it does without `strict`.
    assert minirt.loads(CAMERAS, strict=True).warnings == []


def test_strict_reports_the_warnings_of_a_broken_scene_as_errors(tmp_path: Path, cli: Path) -> None:
    path = write(tmp_path, "both.rt", WIDE + "sp 0,0,0 -1 0,0,255\n")
    with pytest.raises(minirt.SceneError) as lenient:
        minirt.load(path)
    assert [d.severity for d in lenient.value.diagnostics] == ["warning", "error"]
    with pytest.raises(minirt.SceneError) as raised:
        minirt.load(path, strict=True)
    assert [d.severity for d in raised.value.diagnostics] == ["error", "error"]
    assert str(raised.value) + "\n" == cli_failure(cli, "render", str(path), "--strict", "-o", str(tmp_path / "x.png"))
    assert str(lenient.value) + "\n" == cli_failure(cli, "render", str(path), "-o", str(tmp_path / "x.png"))


def test_an_r_above_16384_is_the_command_s_error_without_a_size(tmp_path: Path, cli: Path) -> None:
    path = write(tmp_path, "poster.rt", POSTER)
    with pytest.raises(minirt.SceneError) as raised:
        minirt.load(path)
    assert [(d.line, d.kind) for d in raised.value.diagnostics] == [(1, "out_of_range"), (1, "out_of_range")]
    assert str(raised.value) + "\n" == cli_failure(cli, "render", str(path), "-o", str(tmp_path / "x.png"))


@pytest.mark.parametrize(
    "size, flags, shape",
    [
        (dict(width=64), ["--width", "64"], (64, 64)),
        (dict(height=40), ["--height", "40"], (40, 40)),
        (dict(width=80, height=50), ["--width", "80", "--height", "50"], (50, 80)),
    ],
)
def test_an_r_above_16384_loads_with_a_size_and_renders_the_command_s_bytes(
    tmp_path: Path, cli: Path, size: dict, flags: List[str], shape: tuple
) -> None:
    path = write(tmp_path, "poster.rt", POSTER)
    scene = minirt.load(path, **size)
    assert (scene.height, scene.width) == shape
    assert f"{shape[1]}×{shape[0]}" in repr(scene)
    image = minirt.render(scene, samples=2)
    assert image.shape == (*shape, 3)
    expected = cli_png(cli, path, tmp_path / "cli.png", *flags, "--samples", "2")
    assert saved(image, tmp_path / "py.png") == expected
    assert saved(minirt.render(minirt.loads(POSTER, **size), samples=2), tmp_path / "text.png") == expected
    # A size given to render replaces the loaded one, as the flags replace R.
    smaller = cli_png(cli, path, tmp_path / "cli-32.png", "--width", "32", "--samples", "2")
    assert saved(minirt.render(scene, width=32, samples=2), tmp_path / "py-32.png") == smaller


def test_a_size_replaces_r_on_any_scene(tmp_path: Path, cli_render: CliRender) -> None:
    path = write(tmp_path, "cameras.rt", "R 300 200\n" + CAMERAS)
    scene = minirt.load(path, width=90, camera=2)
    assert (scene.width, scene.height) == (90, 60)
    assert np.array_equal(minirt.render(scene), cli_render(path, "--width", "90", "--camera", "2"))


@pytest.mark.parametrize(
    "arguments, named",
    [(dict(width=0), "width"), (dict(width=16385), "width"), (dict(height=-2), "height")],
)
def test_a_bad_size_is_a_value_error_naming_it(arguments: dict, named: str) -> None:
    with pytest.raises(ValueError, match=f"^{named} must be an integer from 1 to 16384, got"):
        minirt.loads(POSTER, **arguments)


def test_a_scene_pickles_with_its_camera_number_and_size(tmp_path: Path) -> None:
    scene = minirt.loads(POSTER.replace("C 0,1,-6 0,0,1 60", "c 0,1,-6 0,0,1 60\nc 5,1,-5 -1,0,1 40"),
                         "poster.rt", camera=2, width=48)
    copy = pickle.loads(pickle.dumps(scene))
    assert (copy.width, copy.height, copy.camera) == (48, 48, scene.camera)
    assert np.array_equal(minirt.render(copy, samples=1), minirt.render(scene, samples=1))
