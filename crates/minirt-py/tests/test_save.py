"""`minirt.save` writes the files `minirt render` writes for the same
picture, byte for byte: PNG and PPM of a uint8 render, EXR of a float32
render (the GIF of an orbit is in test_orbit.py); a picture of the wrong
kind for the format, or a path that cannot be written, says so."""

import subprocess
from pathlib import Path
from typing import List

import numpy as np
import pytest

import minirt
from conftest import SCENES

SCENE = SCENES / "showcase.rt"


def cli_file(cli: Path, out: Path, *flags: str) -> bytes:
    command: List[str] = [str(cli), "render", str(SCENE), "--quiet", "-o", str(out), *flags]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert done.returncode == 0, f"{' '.join(command)} failed:\n{done.stderr}"
    return out.read_bytes()


@pytest.mark.parametrize("extension, dtype", [("png", "uint8"), ("ppm", "uint8"), ("exr", "float32"), ("PNG", "uint8")])
def test_a_saved_render_is_the_command_s_file(cli: Path, tmp_path: Path, extension: str, dtype: str) -> None:
    scene = minirt.load(SCENE)
    # Wide enough for 15 of EXR's 64×64 tiles, compressed on several threads.
    image = minirt.render(scene, width=320, samples=1, dtype=dtype)
    minirt.save(image, tmp_path / f"py.{extension}")
    expected = cli_file(cli, tmp_path / f"cli.{extension}", "--width", "320", "--samples", "1")
    assert (tmp_path / f"py.{extension}").read_bytes() == expected


def test_path_mode_pictures_save_as_the_command_writes_them(cli: Path, tmp_path: Path) -> None:
    scene = minirt.load(SCENES / "path" / "both_modes.rt")
    minirt.save(minirt.render(scene, width=48, samples=2, mode="path"), str(tmp_path / "py.png"))
    command = [str(cli), "render", str(SCENES / "path" / "both_modes.rt"), "--quiet", "--width", "48",
               "--samples", "2", "--mode", "path", "-o", str(tmp_path / "cli.png")]
    subprocess.run(command, check=True)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()


def test_any_layout_of_the_same_pixels_saves_the_same_file(tmp_path: Path) -> None:
    image = minirt.render(minirt.load(SCENE), width=40, samples=1)
    minirt.save(image, tmp_path / "a.ppm")
    # A Fortran-ordered copy and a view with steps are the same picture.
    minirt.save(np.asfortranarray(image), tmp_path / "b.ppm")
    doubled = np.repeat(image, 2, axis=1)
    minirt.save(doubled[:, ::2], tmp_path / "c.ppm")
    data = (tmp_path / "a.ppm").read_bytes()
    assert data == (tmp_path / "b.ppm").read_bytes() == (tmp_path / "c.ppm").read_bytes()
    assert data == b"P6\n40 23\n255\n" + image.tobytes()


PICTURE = np.zeros((4, 6, 3), np.uint8)


@pytest.mark.parametrize(
    "image, name, error, message",
    [
        (PICTURE, "x.jpg", ValueError, r"^path must end in \.png, \.ppm, \.exr or \.gif"),
        (PICTURE, "x", ValueError, r"^path must end in"),
        (PICTURE.astype(np.float32), "x.png", ValueError, r"^image must be a uint8 array .*\.exr.*, got float32$"),
        (PICTURE, "x.exr", ValueError, r'^image must be a float32 array .*dtype="float32"'),
        (PICTURE[..., :2], "x.png", ValueError, r"^image must have shape \(height, width, 3\), got \[4, 6, 2\]"),
        (PICTURE[0], "x.ppm", ValueError, r"^image must have shape"),
        (np.zeros((0, 6, 3), np.uint8), "x.png", ValueError, r"^image must have shape"),
        ([PICTURE, PICTURE], "x.png", ValueError, r"^image must be one picture for a \.png file, got a list of 2"),
        ("picture", "x.png", TypeError, r"^image must be a numpy array"),
        ([], "x.gif", ValueError, r"^image must hold at least one frame"),
        ([PICTURE, PICTURE[:2]], "x.gif", ValueError, r"^image\[1\] must have the size of image\[0\], 6×4, got 6×2"),
        ([PICTURE, PICTURE.astype(np.float32)], "x.gif", ValueError, r"^image\[1\] must be a uint8 array"),
        (5, "x.gif", TypeError, r"^image must be the frames of a GIF"),
    ],
)
def test_a_picture_that_does_not_fit_says_why(tmp_path: Path, image: object, name: str, error: type,
                                             message: str) -> None:
    with pytest.raises(error, match=message):
        minirt.save(image, tmp_path / name)  # type: ignore[arg-type]
    assert not (tmp_path / name).exists()


def test_fps_is_for_gifs_and_in_the_command_s_range(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"^fps is for \.gif files only, got a path ending in \.png"):
        minirt.save(PICTURE, tmp_path / "x.png", fps=10)
    for fps in (0, 101):
        with pytest.raises(ValueError, match=r"^fps must be an integer from 1 to 100, got"):
            minirt.save([PICTURE], tmp_path / "x.gif", fps=fps)
    # One picture is a GIF of one frame.
    minirt.save(PICTURE, tmp_path / "one.gif")
    minirt.save([PICTURE], tmp_path / "list.gif")
    assert (tmp_path / "one.gif").read_bytes() == (tmp_path / "list.gif").read_bytes()
    assert (tmp_path / "one.gif").read_bytes().startswith(b"GIF89a\x06\x00\x04\x00")


def test_a_path_that_cannot_be_written_is_an_os_error_naming_it(tmp_path: Path) -> None:
    missing = tmp_path / "no" / "such" / "folder" / "x.png"
    with pytest.raises(FileNotFoundError) as raised:
        minirt.save(PICTURE, missing)
    assert raised.value.filename == str(missing)
    assert raised.value.strerror
    folder = tmp_path / "folder.png"
    folder.mkdir()
    with pytest.raises(IsADirectoryError):
        minirt.save(PICTURE, folder)
