"""The GIL is released while rendering; progress is reported and can stop a
render; Ctrl-C stops one within a fraction of a second."""

import hashlib
import os
import signal
import threading
import time
from typing import Callable, List, Tuple

import numpy as np
import pytest

import minirt
from conftest import SCENES


def cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


# About half a second on one core of the machines this was written on.
ONE_THREAD = dict(width=320, samples=12, threads=1)


def alone_and_together(work: Callable[[], object]) -> Tuple[float, float]:
    """Seconds for `work()` once, then for two `work()`s in two threads."""
    started = time.perf_counter()
    work()
    alone = time.perf_counter() - started
    threads = [threading.Thread(target=work) for _ in range(2)]
    started = time.perf_counter()
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return alone, time.perf_counter() - started


def hash_for_a_while() -> None:
    """Work that releases the GIL (hashlib does for large buffers): what
    two threads can do side by side on this machine right now."""
    data = bytes(16 << 20)
    for _ in range(36):  # about as long as a render
        hashlib.sha256(data).digest()


@pytest.mark.skipif(cpus() < 2, reason="needs two CPUs")
def test_two_renders_in_two_threads_take_about_the_time_of_one() -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    results: List[np.ndarray] = []
    minirt.render(scene, **ONE_THREAD)  # prepared once, caches warm
    tries = []
    # Other processes may share the machine: up to five tries, each beside
    # a reference (two hashing threads), so that a busy machine, where
    # nothing gets two cores, does not fail the test; whether the renders
    # overlap at all is checked whatever the load, below.
    for _ in range(5):
        alone, together = alone_and_together(lambda: results.append(minirt.render(scene, **ONE_THREAD)))
        reference_alone, reference_together = alone_and_together(hash_for_a_while)
        ratio, reference = together / alone, reference_together / reference_alone
        tries.append((round(ratio, 2), round(reference, 2)))
        if ratio < 1.6 or ratio < 1.2 * reference:
            break
    else:
        pytest.fail(f"two renders took (ratio, hashing's ratio) {tries} times one (with the GIL held: 2)")
    assert all(np.array_equal(results[0], result) for result in results)


def test_renders_in_two_threads_overlap() -> None:
    # Whatever the load on the machine: with the GIL held for a whole
    # render, the second could not progress until the first had finished.
    scene = minirt.load(SCENES / "showcase.rt")
    minirt.render(scene, width=8, samples=1)
    calls: List[Tuple[str, float]] = []

    def render(name: str) -> None:
        minirt.render(scene, **ONE_THREAD, progress=lambda done, total: calls.append((name, time.perf_counter())))

    threads = [threading.Thread(target=render, args=(name,)) for name in ("a", "b")]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    names = [name for name, _ in sorted(calls, key=lambda call: call[1])]
    assert set(names) == {"a", "b"}
    first, other = names[0], ({"a", "b"} - {names[0]}).pop()
    first_finished = len(names) - 1 - names[::-1].index(first)
    assert other in names[:first_finished], f"the renders did not overlap: {names}"


def test_a_python_thread_keeps_running_during_a_render() -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    minirt.render(scene, width=8, samples=1)  # prepared before timing
    ticks: List[float] = []
    stop = threading.Event()

    def tick() -> None:
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        time.sleep(0.05)
        started = time.perf_counter()
        minirt.render(scene, **ONE_THREAD)
        ended = time.perf_counter()
    finally:
        stop.set()
        ticker.join()
    during = [t for t in ticks if started <= t <= ended]
    # Ticks every ~5 ms; with the GIL held for the render there would be none.
    assert ended - started > 0.1
    assert len(during) >= 0.25 * (ended - started) / 0.005, f"{len(during)} ticks in {ended - started:.2f} s"
    gaps = np.diff([started, *during, ended])
    assert gaps.max() < 0.2, f"the thread stood still for {gaps.max():.3f} s"


def test_progress_is_called_and_monotone() -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    calls: List[Tuple[int, int]] = []
    image = minirt.render(scene, width=320, samples=8, progress=lambda done, total: calls.append((done, total)))
    total = 320 * 180
    assert calls, "progress was never called"
    assert all(t == total for _, t in calls)
    dones = [done for done, _ in calls]
    assert dones == sorted(dones) and len(set(dones)) == len(dones)
    assert 0 < dones[0] and dones[-1] == total
    assert image.shape == (180, 320, 3)


def test_progress_of_a_region_counts_its_pixels() -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    calls: List[Tuple[int, int]] = []
    minirt.render(scene, width=320, samples=1, region=(10, 20, 110, 70), progress=lambda *call: calls.append(call))
    assert calls[-1] == (100 * 50, 100 * 50)


class Stop(Exception):
    pass


def test_an_exception_in_progress_stops_the_render_and_reaches_the_caller() -> None:
    scene = minirt.load(SCENES / "showcase.rt")
    calls: List[Tuple[int, int]] = []
    raised_at: List[float] = []

    def progress(done: int, total: int) -> None:
        calls.append((done, total))
        raised_at.append(time.perf_counter())
        raise Stop(f"stopped at {done}/{total}")

    # Whole, this render takes many seconds.
    with pytest.raises(Stop, match="stopped at"):
        minirt.render(scene, samples=64, progress=progress)
    stopped = time.perf_counter()
    assert len(calls) == 1, "progress was called again after it raised"
    assert calls[0][0] < calls[0][1]
    assert stopped - raised_at[0] < 0.5
    # The scene still renders afterwards.
    assert minirt.render(scene, width=16, samples=1).shape == (9, 16, 3)


@pytest.mark.skipif(not hasattr(signal, "SIGINT") or os.name != "posix", reason="needs POSIX signals")
def test_ctrl_c_stops_a_render_within_half_a_second() -> None:
    assert threading.current_thread() is threading.main_thread()
    scene = minirt.load(SCENES / "showcase.rt")
    minirt.render(scene, width=8, samples=1)  # prepared before timing
    sent: List[float] = []

    def interrupt() -> None:
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.3, interrupt)
    started = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            minirt.render(scene, samples=256)  # whole, a minute or more
        stopped = time.perf_counter()
    finally:
        timer.cancel()
    assert sent, "the interrupt came after the render"
    assert stopped - sent[0] < 0.5, f"stopped {stopped - sent[0]:.3f} s after Ctrl-C"
    assert stopped - started < 2
    assert minirt.render(scene, width=16, samples=1).shape == (9, 16, 3)


def test_renders_of_one_scene_through_different_cameras_at_once() -> None:
    scene = minirt.load(SCENES / "shapes.rt")
    first = scene.camera
    second = first.replace(fov=30)
    expected = {}
    for camera in (first, second):
        scene.camera = camera
        expected[camera.fov] = minirt.render(scene, width=120, samples=2)
    assert not np.array_equal(expected[first.fov], expected[second.fov])
    results = {}
    errors: List[BaseException] = []

    def render_through(camera: minirt.Camera) -> None:
        try:
            for _ in range(3):
                scene.camera = camera
                results.setdefault(camera.fov, []).append(minirt.render(scene, width=120, samples=2, threads=1))
        except BaseException as error:  # pragma: no cover - reported below
            errors.append(error)

    threads = [threading.Thread(target=render_through, args=(camera,)) for camera in (first, second)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors
    # Each render uses the camera the scene had when it started: with two
    # threads assigning cameras, each picture is one of the two.
    for pictures in results.values():
        for picture in pictures:
            assert any(np.array_equal(picture, e) for e in expected.values())
