"""Rendering on a Dask cluster: stills cut into tiles, turntables one frame per task.

::

    from dask.distributed import Client
    import minirt
    from minirt import distributed

    client = Client()                          # a LocalCluster here, or Client("tcp://scheduler:8786")
    scene = minirt.load("scenes/showcase.rt")
    image = distributed.render(scene, client, tile=256, width=3840)      # == minirt.render(scene, width=3840)
    cameras = minirt.orbit_cameras(scene, 360, 240)
    distributed.render_frames(scene, client, cameras, out="turn_%04d.png")  # == minirt render --orbit 360 --frames 240

- Workers need no shared file system and no copy of the scene's files: a
  :class:`minirt.Scene` pickles as its text, its name, the bytes of every
  file it read and its camera, and is copied to every worker once per job
  (a worker that joins later fetches it from the others).
- Every task is a pure function of its inputs (the scene, a region or a
  camera, the settings): a task retried after a failure, or recomputed after
  its worker died, gives the same pixels, so the picture is the same bytes
  as :func:`minirt.render`'s whatever happens to the workers. ``retries``
  counts the times a task that raised is tried again; a worker that dies
  mid-job costs only a new run of its tasks (Dask reschedules them), as
  long as one worker holding the scene is left (if every worker dies at
  once, the job raises and can be run again).
- A scene with errors (a path given as ``scene``) raises
  :class:`minirt.SceneError`, and a bad setting ``ValueError`` or
  ``TypeError``, here, before anything is sent to the cluster.
- ``progress``: ``None`` draws a bar on stderr when it is a terminal,
  ``True`` always, ``False`` never; a callable is called as
  ``progress(done, total)`` with tiles (or frames) done, from the calling
  thread, as they complete.
- ``timeout``: seconds to wait for the whole job before ``TimeoutError``
  (``None``: no limit).

Install with the ``dask`` extra: ``pip install "./crates/minirt-py[dask]"``.
"""

from __future__ import annotations

import os
import sys
import uuid
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np

try:
    from dask.distributed import Client, Future, as_completed
except ImportError:  # pragma: no cover - depends on the environment
    raise ImportError(
        'minirt.distributed needs Dask: pip install "./crates/minirt-py[dask]" '
        '(or pip install "dask[distributed]")'
    )

from . import _minirt
from ._minirt import Camera, Scene

__all__ = ["render", "render_frames", "tiles"]

Region = Tuple[int, int, int, int]
Progress = Union[None, bool, Callable[[int, int], object]]
SceneLike = Union[Scene, str, "os.PathLike[str]"]

# The settings a task passes on to minirt.render (region, camera and
# progress are the scheduler's own).
_SETTINGS = ("width", "height", "samples", "bounces", "threads", "dtype", "mode")


def render(
    scene: SceneLike,
    client: Client,
    tile: int = 256,
    retries: int = 2,
    progress: Progress = None,
    timeout: Optional[float] = None,
    **render_kwargs: Any,
) -> np.ndarray:
    """Renders ``scene`` on ``client``'s cluster, cut into ``tile``×``tile``
    regions, and returns the same array as ``minirt.render(scene,
    **render_kwargs)`` (the same bytes for ``uint8``, the same values for
    ``float32``). ``render_kwargs`` are :func:`minirt.render`'s: ``width``,
    ``height``, ``samples``, ``bounces``, ``threads`` (each task's threads on
    its worker; default the worker's CPUs), ``region``, ``dtype``, ``camera``.
    Tiles are placed in the result as they complete."""
    scene = _scene_of(scene)
    _check_client(client)
    tile = _count("tile", tile, 1)
    retries = _count("retries", retries, 0)
    settings = _settings(render_kwargs, allowed=_SETTINGS + ("region", "camera"))
    _, _, region, dtype = _minirt._plan(scene, **settings)
    settings.pop("region", None)
    x0, y0, x1, y1 = region
    image = np.empty((y1 - y0, x1 - x0, 3), dtype=dtype)
    regions = tiles(region, tile)
    reporter = _Reporter(progress, len(regions), "tiles")
    job = _Job(client, scene, retries, "tile")
    with reporter:
        futures = {job.submit(_render_tile, region, settings): region for region in regions}
        for done, (future, pixels) in enumerate(job.results(futures, timeout), 1):
            tx0, ty0, tx1, ty1 = futures[future]
            image[ty0 - y0 : ty1 - y0, tx0 - x0 : tx1 - x0] = pixels
            reporter.advance(done)
    return image


def render_frames(
    scene: SceneLike,
    client: Client,
    cameras: Sequence[Camera],
    out: Optional[str] = None,
    retries: int = 2,
    progress: Progress = None,
    timeout: Optional[float] = None,
    **render_kwargs: Any,
) -> Union[List[np.ndarray], List[str]]:
    """Renders one frame per camera in ``cameras`` (such as
    :func:`minirt.orbit_cameras`'s), one task each. Without ``out``, returns
    the frames as arrays, each equal to ``minirt.render(scene, camera=camera,
    **render_kwargs)``. With ``out``, a pattern with one ``%d``-style number
    (``"turn_%04d.png"``, ``.png`` or ``.ppm``), frame ``k`` is written to
    ``out % k`` as it completes — the same bytes as ``minirt render`` writes
    for that camera (``--orbit … --frame k``) — and the file names are
    returned. ``render_kwargs``: ``width``, ``height``, ``samples``,
    ``bounces``, ``threads``, ``dtype``."""
    scene = _scene_of(scene)
    _check_client(client)
    retries = _count("retries", retries, 0)
    if isinstance(cameras, Camera):
        raise TypeError("cameras must be a list of minirt.Camera, one per frame, got one Camera: write [camera]")
    cameras = list(cameras)
    for index, camera in enumerate(cameras):
        if not isinstance(camera, Camera):
            raise TypeError(f"cameras[{index}] must be a minirt.Camera, got {camera!r}")
    settings = _settings(render_kwargs, allowed=_SETTINGS)
    for camera in cameras[:1]:
        _minirt._plan(scene, camera=camera, **settings)
    names = _frame_names(out, len(cameras), settings) if out is not None else None
    frames: List[Any] = [None] * len(cameras)
    if not cameras:
        return frames
    reporter = _Reporter(progress, len(cameras), "frames")
    job = _Job(client, scene, retries, "frame")
    with reporter:
        if names is None:
            futures = {job.submit(_render_frame, camera, settings): k for k, camera in enumerate(cameras)}
        else:
            file_format = os.path.splitext(names[0])[1][1:].lower()
            futures = {
                job.submit(_render_frame_file, camera, file_format, settings): k for k, camera in enumerate(cameras)
            }
        for done, (future, result) in enumerate(job.results(futures, timeout), 1):
            index = futures[future]
            if names is None:
                frames[index] = result
            else:
                _write_whole(names[index], result)
                frames[index] = names[index]
            reporter.advance(done)
    return frames


def tiles(region: Region, tile: int) -> List[Region]:
    """The ``tile``×``tile`` regions covering ``region = (x0, y0, x1, y1)``,
    row by row (the last column and row narrower when ``tile`` does not
    divide the size)."""
    x0, y0, x1, y1 = region
    return [
        (x, y, min(x + tile, x1), min(y + tile, y1)) for y in range(y0, y1, tile) for x in range(x0, x1, tile)
    ]


# The tasks: pure functions of their arguments, importable on the workers.


def _render_tile(scene: Scene, region: Region, settings: Dict[str, Any]) -> np.ndarray:
    return _minirt.render(scene, region=region, **settings)


def _render_frame(scene: Scene, camera: Camera, settings: Dict[str, Any]) -> np.ndarray:
    return _minirt.render(scene, camera=camera, **settings)


def _render_frame_file(scene: Scene, camera: Camera, file_format: str, settings: Dict[str, Any]) -> bytes:
    return _minirt._render_file(scene, file_format, camera=camera, **settings)


class _Job:
    """One job's tasks on the cluster: the scene copied once to every worker,
    then tasks that take it; everything left is cancelled, and the scene
    released, when the job ends, however it ends.

    The scene is scattered to all workers (not computed by a task on one of
    them) so that the scheduler, which sends a task where its inputs are,
    spreads the tasks over all of them, few or many; a worker that dies
    takes only its copy, and a worker that joins fetches one from the
    others."""

    def __init__(self, client: Client, scene: Scene, retries: int, kind: str) -> None:
        self.client = client
        self.retries = retries
        job = uuid.uuid4().hex[:12]
        self.name = f"minirt-{kind}-{job}"
        self.futures: List[Future[Any]] = []
        scene_key = f"minirt-scene-{job}"
        self.scene = client.scatter({scene_key: scene}, broadcast=True)[scene_key]
        self.futures.append(self.scene)

    def submit(self, function: Callable[..., Any], *arguments: Any) -> Future[Any]:
        key = f"{self.name}-{len(self.futures) - 1}"
        future = self.client.submit(function, self.scene, *arguments, key=key, retries=self.retries)
        self.futures.append(future)
        return future

    def results(self, futures: Iterable[Future[Any]], timeout: Optional[float]) -> Iterable[Tuple[Future[Any], Any]]:
        """(future, result) as each completes; a task's exception is raised."""
        futures = list(futures)
        done = 0
        try:
            for future, result in as_completed(futures, with_results=True, timeout=timeout):
                yield future, result
                future.release()
                done += 1
                if done == len(futures):
                    break  # (as_completed's timer may fire once nothing is left)
        except TimeoutError:
            raise TimeoutError(f"{self.name}: {done} of {len(futures)} tasks done in {timeout} s") from None
        finally:
            self.client.cancel(self.futures)


class _Reporter:
    """Progress: a callback, or a bar on stderr, or nothing."""

    def __init__(self, progress: Progress, total: int, what: str) -> None:
        if progress is not None and not isinstance(progress, bool) and not callable(progress):
            raise TypeError(f"progress must be None, True, False or a callable taking (done, total), got {progress!r}")
        self.callback = progress if callable(progress) else None
        stderr_is_terminal = sys.stderr is not None and sys.stderr.isatty()
        self.bar = progress is True or (progress is None and stderr_is_terminal)
        self.total = total
        self.what = what
        self.drawn = False

    def __enter__(self) -> "_Reporter":
        self.advance(0)
        return self

    def advance(self, done: int) -> None:
        if self.callback is not None:
            self.callback(done, self.total)
        if self.bar:
            filled = 30 * done // max(self.total, 1)
            line = f"\rminirt: {self.what} {done}/{self.total} [{'=' * filled}{' ' * (30 - filled)}]"
            sys.stderr.write(line)
            sys.stderr.flush()
            self.drawn = True

    def __exit__(self, *exception: object) -> None:
        if self.drawn:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _scene_of(scene: SceneLike) -> Scene:
    """A scene, loaded here (SceneError raised here) when a path is given."""
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, (str, os.PathLike)):
        return _minirt.load(scene)
    raise TypeError(f"scene must be a minirt.Scene or the path of a scene file, got {scene!r}")


def _check_client(client: object) -> None:
    if not isinstance(client, Client):
        raise TypeError(f"client must be a dask.distributed.Client (such as Client() or Client(\"tcp://host:8786\")), got {client!r}")


def _count(name: str, value: object, least: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise ValueError(f"{name} must be an integer of at least {least}, got {value!r}")
    return value


def _settings(render_kwargs: Dict[str, Any], allowed: Sequence[str]) -> Dict[str, Any]:
    unknown = sorted(set(render_kwargs) - set(allowed))
    if unknown:
        raise TypeError(f"unexpected keyword argument {unknown[0]!r} (render settings are {', '.join(allowed)})")
    return {name: value for name, value in render_kwargs.items() if value is not None}


def _frame_names(out: str, count: int, settings: Dict[str, Any]) -> List[str]:
    """``out % k`` for every frame, checked: one number that tells frames
    apart, a .png or .ppm name, uint8 pixels, an existing folder."""
    usage = f"out must be a file name with one frame number such as turn_%04d.png, got {out!r}"
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(usage)
    out = os.fspath(out)
    try:
        if out % 0 == out % 1:
            raise ValueError(usage)
    except (TypeError, ValueError):
        raise ValueError(usage) from None
    names = [out % index for index in range(count)]
    if os.path.splitext(out)[1].lower() not in (".png", ".ppm"):
        raise ValueError(f"out must name .png or .ppm files, got {out!r}")
    if settings.get("dtype", "uint8") not in ("uint8", np.uint8):
        raise ValueError("out writes 8-bit pictures: leave dtype out (or \"uint8\") with out")
    folder = os.path.dirname(os.path.abspath(out % 0))
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"cannot write {out}: no folder {folder}")
    return names


def _write_whole(path: str, data: bytes) -> None:
    """Writes ``data`` to ``path`` through a temporary name beside it, so a
    frame is never seen half-written."""
    temporary = f"{path}.{uuid.uuid4().hex[:8]}.partial"
    try:
        with open(temporary, "wb") as file:
            file.write(data)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
