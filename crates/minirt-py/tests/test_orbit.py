"""Turntables: `minirt.orbit_cameras` gives the cameras of `minirt render
--orbit`, frame for frame; the command's GIF is `minirt.save` of those
frames; and scenes and cameras pickle exactly (what `minirt.distributed`
sends to workers)."""

import pickle
import subprocess
from pathlib import Path
from typing import List, Optional

import numpy as np
import pytest

import minirt
from conftest import SCENES, read_ppm

# A sphere at the origin and a cylinder beside it on a floor; the camera
# looks along +Z. The box of the bounded objects has its centre at z = 0, so
# the default pivot is (0, 1, 0), exactly.
BALL = """\
A 0.2 255,255,255
C 0,1,-6 0,0,1 60 2 1
L -3,4,-3 0.8 255,255,255
sp 0,0,0 2 255,0,0
cy 1.5,0,0.5 0,1,0 0.5 1.5 0,120,255
pl 0,-1,0 0,1,0 200,200,200
"""


def run_cli(cli: Path, folder: Path, *arguments: str) -> None:
    command: List[str] = [str(cli), "render", *arguments, "--quiet"]
    done = subprocess.run(command, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert done.returncode == 0, f"{' '.join(command)} failed:\n{done.stderr}"


def test_each_orbit_camera_renders_the_cli_frame(cli: Path, tmp_path: Path) -> None:
    scene_path = SCENES / "showcase.rt"
    scene = minirt.load(scene_path)
    cameras = minirt.orbit_cameras(scene, 360, 4)
    assert len(cameras) == 4 and cameras[0] == scene.camera
    for k, camera in enumerate(cameras):
        run_cli(cli, tmp_path, str(scene_path), "--orbit", "360", "--frames", "4", "--frame", str(k),
                "--width", "96", "-o", "f_%04d.ppm")
        picture = minirt.render(scene, camera=camera, width=96)
        assert np.array_equal(picture, read_ppm(tmp_path / f"f_{k:04d}.ppm")), f"frame {k}"
    # Rendering through a camera leaves the scene's own alone.
    assert scene.camera == cameras[0]


def test_orbit_360_in_4_frames_has_frame_2_the_camera_turned_180_degrees_by_hand(cli: Path, tmp_path: Path) -> None:
    (tmp_path / "ball.rt").write_text(BALL)
    run_cli(cli, tmp_path, "ball.rt", "--orbit", "360", "--frames", "4", "--width", "80", "-o", "t_%d.ppm")
    scene = minirt.loads(BALL, "ball.rt")
    cameras = minirt.orbit_cameras(scene, 360, 4)
    turned = minirt.Camera((0, 1, 6), (0, 0, -1), 60)
    assert cameras[2] == turned
    by_hand = minirt.render(scene, camera=turned, width=80)
    assert np.array_equal(read_ppm(tmp_path / "t_2.ppm"), by_hand)
    assert not np.array_equal(read_ppm(tmp_path / "t_0.ppm"), by_hand)


@pytest.mark.parametrize("fps", [None, 10])
def test_the_gif_is_the_orbit_s_frames_saved(cli: Path, tmp_path: Path, fps: Optional[int]) -> None:
    (tmp_path / "ball.rt").write_text(BALL)
    timing = [] if fps is None else ["--fps", str(fps)]
    run_cli(cli, tmp_path, "ball.rt", "--orbit", "90", "--frames", "5", "--width", "64", "-o", "turn.gif", *timing)
    scene = minirt.loads(BALL, "ball.rt")
    frames = [minirt.render(scene, camera=camera, width=64) for camera in minirt.orbit_cameras(scene, 90, 5)]
    assert frames[0].shape == (43, 64, 3)
    timed = {} if fps is None else {"fps": fps}
    minirt.save(frames, tmp_path / "py.gif", **timed)
    assert (tmp_path / "py.gif").read_bytes() == (tmp_path / "turn.gif").read_bytes()
    # The frames stacked in one array make the same file.
    minirt.save(np.stack(frames), tmp_path / "stacked.gif", **timed)
    assert (tmp_path / "stacked.gif").read_bytes() == (tmp_path / "turn.gif").read_bytes()


def test_a_pivot_can_be_given_and_planes_alone_need_one() -> None:
    floor = minirt.loads("A 0.2 255,255,255\nC 0,1,-5 0,0,1 60\npl 0,0,0 0,1,0 200,200,200\n", "floor.rt")
    with pytest.raises(ValueError, match="floor.rt: the scene has no bounded object"):
        minirt.orbit_cameras(floor, 90, 3)
    spun = minirt.orbit_cameras(floor, 360, 4, pivot=(0, 1, -5))
    assert spun[2] == minirt.Camera((0, 1, -5), (0, 0, -1), 60)
    with pytest.raises(ValueError, match="frames must be an integer from 1"):
        minirt.orbit_cameras(floor, 90, 0, pivot=(0, 0, 0))
    with pytest.raises(ValueError, match="pivot must be"):
        minirt.orbit_cameras(floor, 90, 2, pivot=(0, 0))
    with pytest.raises(ValueError, match="finite number of degrees"):
        minirt.orbit_cameras(floor, float("nan"), 2, pivot=(0, 0, 0))


def test_the_orbit_starts_from_the_camera_as_it_is_now() -> None:
    scene = minirt.loads(BALL, "ball.rt")
    scene.camera = scene.camera.replace(position=(0, 3, -8))
    cameras = minirt.orbit_cameras(scene, 180, 2)
    assert cameras[0] == scene.camera


def test_a_scene_pickles_with_its_images_and_its_camera(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    scene = minirt.load(SCENES / "textures" / "earth.rt")
    scene.camera = minirt.orbit_cameras(scene, 360, 7)[3]
    data = pickle.dumps(scene)
    expected = minirt.render(scene, width=120)
    # Far from the scene's folder, nothing on disk to find its images by.
    monkeypatch.chdir(tmp_path)
    copy = pickle.loads(data)
    assert copy.name == scene.name and copy.camera == scene.camera
    assert np.array_equal(minirt.render(copy, width=120), expected)
    # A scene whose camera was never moved pickles without a camera.
    fresh = pickle.loads(pickle.dumps(minirt.loads(BALL, "ball.rt")))
    assert fresh.camera == minirt.loads(BALL, "ball.rt").camera


def test_a_camera_pickles_bit_for_bit() -> None:
    scene = minirt.loads(BALL, "ball.rt")
    for camera in minirt.orbit_cameras(scene, 100, 9):
        copy = pickle.loads(pickle.dumps(camera))
        assert copy == camera and copy.orientation == camera.orientation


def test_render_file_gives_the_cli_s_bytes(cli: Path, tmp_path: Path) -> None:
    (tmp_path / "ball.rt").write_text(BALL)
    run_cli(cli, tmp_path, "ball.rt", "--width", "50", "-o", "ball.png")
    run_cli(cli, tmp_path, "ball.rt", "--width", "50", "-o", "ball.ppm")
    scene = minirt.load(tmp_path / "ball.rt")
    assert minirt._minirt._render_file(scene, "png", width=50) == (tmp_path / "ball.png").read_bytes()
    assert minirt._minirt._render_file(scene, "ppm", width=50) == (tmp_path / "ball.ppm").read_bytes()
    with pytest.raises(ValueError, match="format must be"):
        minirt._minirt._render_file(scene, "jpg")
