"""The arrays are the `minirt` command's pictures: byte for byte for uint8,
before quantisation for float32, whole or by regions, through any camera."""

from pathlib import Path

import numpy as np
import pytest

import minirt
from conftest import EXAMPLE_SCENES, ROOT, SCENES, CliRender, quantise


@pytest.mark.parametrize("scene_path", EXAMPLE_SCENES, ids=lambda p: str(p.relative_to(SCENES)))
def test_every_example_scene_equals_the_cli_png(scene_path: Path, cli_render: CliRender) -> None:
    scene = minirt.load(scene_path)
    image = minirt.render(scene, width=96)
    expected = cli_render(scene_path, "--width", "96")
    assert image.dtype == np.uint8
    assert image.shape == expected.shape
    assert image.shape[1] == 96 and image.shape[2] == 3
    assert np.array_equal(image, expected)


def test_every_setting_means_what_the_cli_flag_means(cli_render: CliRender) -> None:
    scene = minirt.load(SCENES / "mirrors.rt")
    settings = dict(width=90, height=70, samples=3, bounces=1, threads=1)
    image = minirt.render(scene, **settings)
    flags = [text for name, value in settings.items() for text in (f"--{name}", str(value))]
    assert image.shape == (70, 90, 3)
    assert np.array_equal(image, cli_render(SCENES / "mirrors.rt", *flags))


def test_one_side_keeps_the_scene_aspect_ratio(cli_render: CliRender) -> None:
    scene = minirt.load(SCENES / "showcase.rt")  # R 960 540
    assert minirt.render(scene, height=27, samples=1).shape == (27, 48, 3)
    image = minirt.render(scene, width=100, samples=1)
    assert image.shape == (56, 100, 3)  # 100 · 540 / 960 = 56.25
    assert np.array_equal(image, cli_render(SCENES / "showcase.rt", "--width", "100", "--samples", "1"))


def test_the_array_is_c_contiguous_height_width_rgb() -> None:
    scene = minirt.load(SCENES / "shapes.rt")
    for dtype, numpy_type in (("uint8", np.uint8), ("float32", np.float32)):
        image = minirt.render(scene, width=40, height=30, samples=1, dtype=dtype)
        assert image.shape == (30, 40, 3)
        assert image.dtype == numpy_type
        assert image.flags["C_CONTIGUOUS"] and image.flags["WRITEABLE"]
    assert minirt.render(scene, width=8, height=6, samples=1, dtype=np.float32).dtype == np.float32
    assert minirt.render(scene, width=8, height=6, samples=1, dtype=np.dtype("uint8")).dtype == np.uint8


def test_regions_stitch_to_the_whole_picture() -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    whole = minirt.render(scene, width=150)  # 150 × 84
    height, width, _ = whole.shape
    # Cuts that fall inside the library's 32-pixel tiles.
    xs = [0, 37, 70, width]
    ys = [0, 23, height]
    rows = []
    for y0, y1 in zip(ys, ys[1:]):
        row = []
        for x0, x1 in zip(xs, xs[1:]):
            part = minirt.render(scene, width=150, region=(x0, y0, x1, y1))
            assert part.shape == (y1 - y0, x1 - x0, 3)
            assert part.flags["C_CONTIGUOUS"]
            assert np.array_equal(part, whole[y0:y1, x0:x1])
            row.append(part)
        rows.append(row)
    stitched = np.concatenate([np.concatenate(row, axis=1) for row in rows], axis=0)
    assert np.array_equal(stitched, whole)


def test_a_one_pixel_region_and_a_float32_region() -> None:
    scene = minirt.load(SCENES / "colored_lights.rt")
    whole = minirt.render(scene, width=64, dtype="float32")
    assert np.array_equal(minirt.render(scene, width=64, region=(5, 7, 6, 8), dtype="float32"), whole[7:8, 5:6])
    assert np.array_equal(minirt.render(scene, width=64, region=[10, 0, 64, 40], dtype="float32"), whole[0:40, 10:64])


@pytest.mark.parametrize("scene_path", [SCENES / "showcase.rt", SCENES / "textures" / "all_textures.rt"], ids=lambda p: p.name)
def test_float32_agrees_with_uint8_after_clamping_and_quantisation(scene_path: Path) -> None:
    scene = minirt.load(scene_path)
    linear = minirt.render(scene, width=120, dtype="float32")
    image = minirt.render(scene, width=120)
    assert linear.dtype == np.float32
    assert np.array_equal(quantise(linear), image)
    # Linear and unclamped: the values are not bytes scaled down.
    assert linear.max() > 0.0
    assert not np.array_equal(linear, image.astype(np.float32) / 255)


def test_the_thread_count_never_changes_the_picture() -> None:
    scene = minirt.load(SCENES / "shapes.rt")
    one = minirt.render(scene, width=100, threads=1)
    assert np.array_equal(one, minirt.render(scene, width=100, threads=2))
    assert np.array_equal(one, minirt.render(scene, width=100, threads=7))


def test_the_scene_tells_its_settings() -> None:
    showcase = minirt.load(SCENES / "showcase.rt")  # R 960 540; C … 50 4 4
    assert (showcase.width, showcase.height, showcase.samples, showcase.bounces) == (960, 540, 4, 4)
    assert showcase.threads >= 1
    assert showcase.name.endswith("showcase.rt")
    assert showcase.warnings == []
    bare = minirt.loads("A 0.2 255,255,255\nC 0,0,-5 0,0,1 60\nsp 0,0,0 2 255,0,0\n")
    assert (bare.width, bare.height, bare.samples, bare.bounces) == (1200, 800, 100, 3)
    assert bare.name == "inline.rt"


def test_a_new_camera_renders_as_the_same_c_line_does(tmp_path: Path, cli_render: CliRender) -> None:
    text = (SCENES / "showcase.rt").read_text()
    original_line = next(line for line in text.splitlines() if line.startswith("C "))
    moved = tmp_path / "moved.rt"
    moved.write_text(text.replace(original_line, "C 6,4,10 -0.5,-0.3,-0.8 60 4 4"))

    scene = minirt.load(SCENES / "showcase.rt")
    before = minirt.render(scene, width=96)
    original = scene.camera
    scene.camera = minirt.Camera((6, 4, 10), (-0.5, -0.3, -0.8), 60)
    assert scene.camera.position == (6.0, 4.0, 10.0)
    assert scene.camera.fov == 60.0
    assert abs(np.linalg.norm(scene.camera.orientation) - 1.0) < 1e-12
    # Samples and bounces are the scene's, not the camera's.
    assert (scene.samples, scene.bounces) == (4, 4)
    after = minirt.render(scene, width=96)
    assert np.array_equal(after, cli_render(moved, "--width", "96"))
    assert np.array_equal(minirt.render(scene, width=96), after)
    # Back to the first camera: the first picture again.
    scene.camera = original
    assert scene.camera == original
    assert np.array_equal(minirt.render(scene, width=96), before)


def test_cameras_are_values() -> None:
    camera = minirt.Camera([0, 2, -12], np.array([0.0, 0.0, 2.0]), 70)
    assert camera.orientation == (0.0, 0.0, 1.0)
    assert camera == minirt.Camera((0, 2, -12), (0, 0, 1), 70.0)
    wider = camera.replace(fov=90)
    assert (wider.fov, wider.position, camera.fov) == (90.0, camera.position, 70.0)
    assert "minirt.Camera(position=(0.0, 2.0, -12.0)" in repr(camera)
    with pytest.raises(AttributeError):
        camera.fov = 10  # type: ignore[misc]


def test_the_readme_command_works() -> None:
    image = minirt.render(minirt.load(ROOT / "scenes" / "showcase.rt"), width=64, samples=1)
    assert image.shape == (36, 64, 3)


def test_a_picture_of_several_bands_is_the_whole_picture(cli_render: CliRender) -> None:
    # 8-bit pictures are rendered in bands of about 262,144 pixels (224 rows
    # at width 1200): these cover several, a region starting mid-band too.
    scene = minirt.load(SCENES / "shapes.rt")
    settings = dict(width=1200, height=600, samples=1, bounces=1)
    calls = []
    image = minirt.render(scene, **settings, progress=lambda done, total: calls.append((done, total)))
    linear = minirt.render(scene, **settings, dtype="float32")
    assert np.array_equal(image, quantise(linear))
    flags = [text for name, value in settings.items() for text in (f"--{name}", str(value))]
    assert np.array_equal(image, cli_render(SCENES / "shapes.rt", *flags))
    part = minirt.render(scene, **settings, region=(100, 150, 1100, 530))
    assert np.array_equal(part, image[150:530, 100:1100])
    dones = [done for done, _ in calls]
    assert dones == sorted(dones) and calls[-1] == (1200 * 600, 1200 * 600)
