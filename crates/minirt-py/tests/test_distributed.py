"""`minirt.distributed` on a real Dask cluster on loopback (a LocalCluster of
two single-threaded worker processes): stills by tiles and frames by tasks
are `minirt.render`'s and the `minirt` command's bytes, a worker killed by
PID mid-job changes nothing, and a broken scene sends nothing.

Every test runs under a faulthandler alarm, so a cluster that hangs fails
the run with the stacks printed instead of blocking CI."""

import faulthandler
import logging
import os
import signal
import subprocess
import time
from pathlib import Path
from typing import Any, Dict, Iterator, List

import numpy as np
import pytest

import minirt
from conftest import SCENES

# No skip without Dask: .ci/run installs the [dask] extra, and its absence is a failure.
from dask.distributed import Client, LocalCluster
from distributed.diagnostics.plugin import SchedulerPlugin

from minirt import distributed

# Seconds any one test may take before the run is stopped with the stacks printed.
ALARM = 240
# Seconds a render may wait for its tasks.
JOB_TIMEOUT = 120


@pytest.fixture(autouse=True)
def alarm() -> Iterator[None]:
    faulthandler.dump_traceback_later(ALARM, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


def new_cluster() -> LocalCluster:
    return LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
        silence_logs=logging.ERROR,
    )


class CountSubmissions(SchedulerPlugin):
    """Counts, on the scheduler, the graphs submitted and the keys scattered."""

    name = "minirt-test-count-submissions"

    def __init__(self) -> None:
        self.graphs = 0
        self.transitions = 0

    def update_graph(self, scheduler: Any, **kwargs: Any) -> None:
        self.graphs += 1

    def transition(self, key: Any, start: str, finish: str, *args: Any, **kwargs: Any) -> None:
        self.transitions += 1


def submissions(client: Client) -> Dict[str, int]:
    def read(dask_scheduler: Any) -> Dict[str, int]:
        plugin = dask_scheduler.plugins[CountSubmissions.name]
        known = sum(1 for key in dask_scheduler.tasks if str(key).startswith("minirt-"))
        return {"graphs": plugin.graphs, "transitions": plugin.transitions, "minirt_keys": known}

    return client.run_on_scheduler(read)


@pytest.fixture(scope="module")
def client() -> Iterator[Client]:
    with new_cluster() as cluster, Client(cluster, timeout="60s") as client:
        client.register_plugin(CountSubmissions())
        yield client


def test_a_still_by_tiles_is_minirt_render_s_bytes(client: Client) -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    settings = dict(width=200, samples=2)  # 200×113: tiles of 48 divide neither side
    image = distributed.render(scene, client, tile=48, timeout=JOB_TIMEOUT, **settings)
    expected = minirt.render(scene, **settings)
    assert image.dtype == np.uint8 and image.shape == (113, 200, 3)
    assert np.array_equal(image, expected)
    assert len(distributed.tiles((0, 0, 200, 113), 48)) == 5 * 3


def test_float_pictures_regions_cameras_and_textures_travel_too(client: Client) -> None:
    scene = minirt.load(SCENES / "textures" / "earth.rt")  # its images go with it
    camera = minirt.orbit_cameras(scene, 90, 3)[1]
    settings: Dict[str, Any] = dict(width=90, samples=1, region=(7, 5, 83, 61), dtype="float32", camera=camera)
    image = distributed.render(scene, client, tile=25, timeout=JOB_TIMEOUT, **settings)
    expected = minirt.render(scene, **settings)
    assert image.dtype == np.float32 and image.shape == (56, 76, 3)
    assert np.array_equal(image, expected)


def test_path_mode_tiles_and_frames_are_a_local_render_s_bytes(client: Client, cli: Path, tmp_path: Path) -> None:
    scene_path = SCENES / "path" / "both_modes.rt"
    scene = minirt.load(scene_path)
    settings: Dict[str, Any] = dict(width=72, samples=3, mode="path")
    image = distributed.render(scene, client, tile=20, timeout=JOB_TIMEOUT, **settings)
    assert np.array_equal(image, minirt.render(scene, **settings))
    cameras = minirt.orbit_cameras(scene, 90, 2)
    frames = distributed.render_frames(scene, client, cameras, timeout=JOB_TIMEOUT, **settings)
    run_cli(cli, tmp_path, str(scene_path), "--orbit", "90", "--frames", "2", "--frame", "1",
            "--width", "72", "--samples", "3", "--mode", "path", "-o", "cli_%04d.png")
    minirt.save(frames[1], tmp_path / "py.png")
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli_0001.png").read_bytes()


def test_progress_counts_tiles_as_they_complete(client: Client) -> None:
    scene = minirt.load(SCENES / "shapes.rt")
    calls: List[tuple] = []
    distributed.render(scene, client, tile=20, width=60, samples=1, progress=lambda *a: calls.append(a),
                       timeout=JOB_TIMEOUT)
    total = len(distributed.tiles((0, 0, 60, 40), 20))
    assert calls == [(done, total) for done in range(total + 1)]


def test_an_exception_in_progress_cancels_the_job(client: Client) -> None:
    scene = minirt.load(SCENES / "showcase.rt")

    def stop(done: int, total: int) -> None:
        if done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        distributed.render(scene, client, tile=16, width=160, samples=4, progress=stop, timeout=JOB_TIMEOUT)
    # Nothing of the job is left on the cluster (the scheduler forgets
    # cancelled keys within moments).
    deadline = time.monotonic() + 30
    while submissions(client)["minirt_keys"] and time.monotonic() < deadline:
        time.sleep(0.1)
    assert submissions(client)["minirt_keys"] == 0


def test_a_job_past_its_timeout_raises_and_says_how_far_it_got(client: Client) -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    with pytest.raises(TimeoutError, match=r"minirt-tile-\w+: \d+ of 60 tasks done in 0.3 s"):
        distributed.render(scene, client, tile=32, width=320, samples=64, threads=1, timeout=0.3)


def run_cli(cli: Path, folder: Path, *arguments: str) -> None:
    command = [str(cli), "render", *arguments, "--quiet"]
    done = subprocess.run(command, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert done.returncode == 0, f"{' '.join(command)} failed:\n{done.stderr}"


def test_frames_of_an_orbit_are_the_cli_s_frame_k_renders(client: Client, cli: Path, tmp_path: Path) -> None:
    scene_path = SCENES / "showcase.rt"
    scene = minirt.load(scene_path)
    cameras = minirt.orbit_cameras(scene, 360, 4)
    frames = distributed.render_frames(scene, client, cameras, width=96, samples=2, timeout=JOB_TIMEOUT)
    written = distributed.render_frames(
        scene, client, cameras, out=str(tmp_path / "py_%04d.png"), width=96, samples=2, timeout=JOB_TIMEOUT
    )
    assert written == [str(tmp_path / f"py_{k:04d}.png") for k in range(4)]
    for k in range(4):
        run_cli(cli, tmp_path, str(scene_path), "--orbit", "360", "--frames", "4", "--frame", str(k),
                "--width", "96", "--samples", "2", "-o", "cli_%04d.png")
        cli_png = tmp_path / f"cli_{k:04d}.png"
        minirt.save(frames[k], tmp_path / "frame.png")
        assert (tmp_path / "frame.png").read_bytes() == cli_png.read_bytes(), f"frame {k}"
        # The files written by the workers: the same bytes as the command's.
        assert Path(written[k]).read_bytes() == cli_png.read_bytes(), f"file of frame {k}"
    assert not np.array_equal(frames[0], frames[2])


def test_a_broken_scene_raises_here_and_sends_nothing(client: Client, tmp_path: Path) -> None:
    broken = tmp_path / "broken.rt"
    broken.write_text("A 0.2 255,255,255\nC 0,0,-5 0,0,1 60\nsp 0,0,0 -2 255,0,0\n")
    scene = minirt.load(SCENES / "shapes.rt")
    cameras = minirt.orbit_cameras(scene, 90, 2)
    before = submissions(client)
    with pytest.raises(minirt.SceneError) as error:
        distributed.render(broken, client)
    assert "broken.rt:3:" in str(error.value)
    with pytest.raises(minirt.SceneError):
        distributed.render_frames(broken, client, cameras)
    with pytest.raises(ValueError, match="width must be"):
        distributed.render(scene, client, width=0)
    with pytest.raises(ValueError, match="tile must be"):
        distributed.render(scene, client, tile=0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'colour'"):
        distributed.render(scene, client, colour="red")
    with pytest.raises(ValueError, match="out must be a file name with one frame number"):
        distributed.render_frames(scene, client, cameras, out=str(tmp_path / "same.png"))
    with pytest.raises(TypeError, match="progress must be"):
        distributed.render(scene, client, progress="yes")
    with pytest.raises(TypeError, match="cameras\\[1\\] must be a minirt.Camera"):
        distributed.render_frames(scene, client, [cameras[0], "camera"])
    assert submissions(client) == before, "something reached the scheduler"
    # And the count does move when a job is sent (the check can fail).
    distributed.render(scene, client, width=30, samples=1, timeout=JOB_TIMEOUT)
    after = submissions(client)
    assert after["graphs"] > before["graphs"] and after["transitions"] > before["transitions"]


def executing(client: Client, address: str) -> List[str]:
    """The keys of the tasks running now on the worker at `address`."""
    def keys(dask_worker: Any) -> List[str]:
        return sorted(str(task.key) for task in dask_worker.state.executing)

    return client.run(keys, workers=[address])[address]


def test_a_worker_killed_mid_job_costs_a_retry_not_the_job() -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    # 84 tiles of about 50 ms each on one thread: a job of a few seconds.
    settings = dict(width=480, samples=64, threads=1)
    expected = minirt.render(scene, **settings)
    with new_cluster() as cluster, Client(cluster, timeout="60s") as client:
        pids = client.run(os.getpid)
        killed: Dict[str, Any] = {}

        def kill_one_worker(done: int, total: int) -> None:
            if done < 8 or killed:
                return
            # A worker running a tile now: kill its process by PID.
            for address, pid in pids.items():
                running = executing(client, address)
                if running:
                    killed.update(address=address, pid=pid, running=running, done=done, total=total)
                    os.kill(pid, signal.SIGKILL)
                    return

        image = distributed.render(scene, client, tile=40, progress=kill_one_worker, timeout=JOB_TIMEOUT, **settings)
        assert killed, "no worker was running a tile when the job was a few tiles in"
        print(f"killed worker {killed['address']} (PID {killed['pid']}) running {killed['running']} "
              f"with {killed['done']} of {killed['total']} tiles done")
        assert 8 <= killed["done"] < killed["total"], killed
        assert all(key.startswith("minirt-tile-") for key in killed["running"]), killed
        # The killed process is gone (its nanny started a new one, with a new PID).
        assert killed["pid"] not in client.run(os.getpid).values()

        def story(dask_scheduler: Any, key: str = killed["running"][0]) -> List[tuple]:
            return [(start, finish, stimulus) for _, start, finish, _, stimulus, *_ in dask_scheduler.story(key)]

        # The tile that was running on the killed worker was released when
        # the worker was lost, and computed again to the end.
        transitions = [t[:2] for t in client.run_on_scheduler(story)]
        assert ("processing", "released") in transitions, transitions
        lost = transitions.index(("processing", "released"))
        assert ("processing", "memory") in transitions[lost:], transitions
        print(f"story of {killed['running'][0]}: {transitions}")
    assert np.array_equal(image, expected)
