"""Type stubs for minirt's compiled module (re-exported by ``minirt``)."""

import os
from typing import Callable, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Type, Union, final, overload

import numpy as np
import numpy.typing as npt

__version__: str
__all__ = ["Camera", "Diagnostic", "Scene", "SceneError", "__version__", "load", "loads", "orbit_cameras", "render", "save"]

_Vector = Union[Sequence[float], npt.NDArray[np.floating]]
"""Three numbers (x, y, z): a tuple, a list or a numpy array."""

class SceneError(Exception):
    """A scene that cannot be loaded: a missing or unreadable file, or errors in it.

    ``str(error)`` is the report the ``minirt`` command prints: ``Error``,
    then each problem as ``FILE:LINE:COLUMN: error: MESSAGE`` with its source
    line, a caret under the field, its help and notes.
    """

    diagnostics: list[Diagnostic]
    """Every problem found, errors and warnings, sorted by position."""
    file: str
    """The scene's name: the path given to ``load``, or ``loads``'s ``name``."""

@final
class Diagnostic:
    """One problem found in a scene (``str(d)`` is ``FILE:LINE:COLUMN: SEVERITY: MESSAGE``)."""

    @property
    def severity(self) -> Literal["error", "warning"]:
        """``"error"`` (the scene cannot be rendered) or ``"warning"`` (it renders anyway)."""
    @property
    def kind(self) -> str:
        """The kind of problem in snake case: ``"unknown_identifier"``, ``"out_of_range"``, ``"asset"``, ``"io"``, …"""
    @property
    def file(self) -> str:
        """The scene's name: the path given to ``load``, or ``loads``'s ``name``."""
    @property
    def line(self) -> Optional[int]:
        """1-based line, or ``None`` for a problem of the whole file."""
    @property
    def column(self) -> Optional[int]:
        """1-based column in characters, or ``None`` for a problem of the whole file."""
    @property
    def length(self) -> Optional[int]:
        """Length in characters of the field pointed at (0: the end of the line), or ``None``."""
    @property
    def message(self) -> str:
        """What is wrong, naming the element, the field and the value found."""
    @property
    def help(self) -> Optional[str]:
        """A likely fix, or ``None``."""
    @property
    def notes(self) -> list[str]:
        """Remarks pointing elsewhere (where a name is defined), as ``FILE:LINE:COLUMN: note: TEXT``."""
    def __eq__(self, value: object, /) -> bool: ...

@final
class Camera:
    """A camera, like a scene's ``C`` line: ``Camera(position, orientation, fov)``.

    ``orientation`` is any non-zero vector (normalized as the scene format
    does); ``fov`` is the horizontal field of view in degrees, 0 < fov < 180.
    Up on the picture is world +Y. Cameras are immutable.
    """

    def __new__(cls, position: _Vector, orientation: _Vector, fov: float) -> Camera: ...
    @property
    def position(self) -> Tuple[float, float, float]:
        """The eye position (x, y, z)."""
    @property
    def orientation(self) -> Tuple[float, float, float]:
        """The unit viewing direction (x, y, z)."""
    @property
    def fov(self) -> float:
        """The horizontal field of view in degrees."""
    def replace(
        self,
        *,
        position: Optional[_Vector] = None,
        orientation: Optional[_Vector] = None,
        fov: Optional[float] = None,
    ) -> Camera:
        """A copy with the given fields changed."""
    def __eq__(self, value: object, /) -> bool: ...
    def __reduce__(self) -> Tuple[Callable[..., Camera], Tuple[Tuple[float, float, float], Tuple[float, float, float], float]]:
        """Pickles bit for bit (the orientation is not normalized again)."""

@final
class Scene:
    """A loaded scene (from :func:`load` or :func:`loads`), ready for :func:`render`."""

    @property
    def width(self) -> int:
        """Picture width in pixels: ``R``'s, or 1200 (the ``width``/``height`` it was loaded with instead)."""
    @property
    def height(self) -> int:
        """Picture height in pixels: ``R``'s, or 800 (the ``width``/``height`` it was loaded with instead)."""
    @property
    def samples(self) -> int:
        """Samples per pixel: the camera's, or 100."""
    @property
    def bounces(self) -> int:
        """Mirror bounces: the camera's, or 3."""
    @property
    def threads(self) -> int:
        """Render threads: the camera's, at most the CPUs available (all of them without)."""
    @property
    def name(self) -> str:
        """The path given to ``load``, or ``loads``'s ``name``."""
    @property
    def warnings(self) -> list[Diagnostic]:
        """Warnings found while loading (the scene renders anyway)."""
    @property
    def camera(self) -> Camera:
        """The camera renders look through; assign a :class:`Camera` to move it
        (the scene's samples, bounces and threads stay)."""
    @camera.setter
    def camera(self, camera: Camera) -> None: ...
    def __reduce__(self) -> Tuple[Callable[..., Scene], Tuple[str, str, Dict[str, bytes]], Optional[Camera]]:
        """Pickles as ``loads(text, name, assets)`` with the bytes of every file
        the scene read (and the ``camera``, ``width`` and ``height`` it was
        loaded with), and its camera if it was moved: the copy needs no files."""
    def __setstate__(self, camera: Camera, /) -> None:
        """Restores the camera of a pickled scene."""

def load(
    path: Union[str, os.PathLike[str]],
    *,
    camera: Optional[int] = None,
    strict: bool = False,
    width: Optional[int] = None,
    height: Optional[int] = None,
) -> Scene:
    """Loads the scene file at ``path``; images are found beside it, then in the
    working directory. Raises :class:`SceneError` when the file is missing or
    unreadable or the scene has errors.

    The keywords are the command's flags: ``camera=N`` uses the Nth camera
    (``--camera N``, numbered from 1 in file order; N above their number is
    a :class:`SceneError`); ``strict=True`` makes warnings errors
    (``--strict``); ``width``/``height`` (1-16384) are the size renders
    default to instead of ``R``'s (``--width``/``--height``: one alone keeps
    ``R``'s aspect ratio, and with either an ``R`` above 16384 loads)."""

def loads(
    text: str,
    name: str = "inline.rt",
    assets: Optional[Mapping[str, Union[bytes, bytearray, memoryview]]] = None,
    *,
    camera: Optional[int] = None,
    strict: bool = False,
    width: Optional[int] = None,
    height: Optional[int] = None,
) -> Scene:
    """Loads a scene from its text; ``name`` is used in messages; ``assets``
    maps image file names to their bytes (``{"earth.png": data}`` also serves
    ``textures/earth.png``). Nothing is read from disk. Raises
    :class:`SceneError` when the scene has errors, including a missing image.
    ``camera``, ``strict``, ``width`` and ``height`` are :func:`load`'s."""

_Region = Tuple[int, int, int, int]
_Progress = Callable[[int, int], object]

@overload
def render(
    scene: Scene,
    width: Optional[int] = None,
    height: Optional[int] = None,
    samples: Optional[int] = None,
    bounces: Optional[int] = None,
    threads: Optional[int] = None,
    region: Optional[_Region] = None,
    dtype: Union[Literal["uint8"], Type[np.uint8]] = "uint8",
    progress: Optional[_Progress] = None,
    camera: Optional[Camera] = None,
    mode: Optional[Literal["classic", "path"]] = None,
) -> npt.NDArray[np.uint8]:
    """Renders ``scene`` to a C-contiguous (height, width, 3) array.

    ``uint8`` is exactly the PNG ``minirt render`` writes with the same
    settings; ``dtype="float32"`` gives the linear values before clamping
    and quantisation. ``width``/``height`` (one alone keeps the aspect
    ratio), ``samples`` (1-4096), ``bounces`` (0-64) and ``threads``
    (1-32) default to the scene's. ``region=(x0, y0, x1, y1)`` renders that
    part of the full picture (equal to ``full[y0:y1, x0:x1]``).
    ``progress(done, total)`` is called from the calling thread as pixels
    finish; an exception it raises stops the render and is re-raised.
    ``camera`` looks through that camera instead of ``scene.camera`` (the
    scene is not changed). The GIL is released while rendering; Ctrl-C
    raises KeyboardInterrupt within a fraction of a second. ``mode``:
    ``"classic"`` or ``"path"`` (the path tracer; its uint8 pictures are
    sRGB-encoded, its float32 values linear radiance), default the scene's.
    A bad argument raises ValueError naming it.
    """
@overload
def render(
    scene: Scene,
    width: Optional[int] = None,
    height: Optional[int] = None,
    samples: Optional[int] = None,
    bounces: Optional[int] = None,
    threads: Optional[int] = None,
    region: Optional[_Region] = None,
    *,
    dtype: Union[Literal["float32"], Type[np.float32]],
    progress: Optional[_Progress] = None,
    camera: Optional[Camera] = None,
    mode: Optional[Literal["classic", "path"]] = None,
) -> npt.NDArray[np.float32]: ...

def orbit_cameras(scene: Scene, degrees: float, frames: int, pivot: Optional[_Vector] = None) -> List[Camera]:
    """The ``frames`` cameras of a turntable of ``degrees`` about the vertical
    (+Y) through ``pivot``: camera ``k`` is ``scene.camera`` turned by
    ``degrees * k / frames``, position and orientation, so it keeps looking
    at the pivot (positive turns +Z towards +X). Without ``pivot``: the
    point on the camera's viewing axis nearest to the centre of the bounding
    box of the scene's objects, planes left out (ValueError for a scene of
    planes alone). The cameras of ``minirt render --orbit DEGREES --frames N``."""

_Picture = Union[npt.NDArray[np.uint8], npt.NDArray[np.float32]]

def save(
    image: Union[_Picture, Sequence[npt.NDArray[np.uint8]]],
    path: Union[str, os.PathLike[str]],
    *,
    fps: Optional[int] = None,
) -> None:
    """Writes a picture of :func:`render` to ``path`` as ``minirt render`` writes
    it, in the format of the extension: ``.png`` or ``.ppm`` (a uint8
    picture), ``.exr`` (a float32 picture, linear), or ``.gif`` (uint8 frames
    of one size, a list or a (frames, height, width, 3) array, looping at
    ``fps`` frames per second, 1-100, default 24: the bytes of ``--orbit …
    -o FILE.gif --fps N``). A picture of the wrong kind for the format is a
    ValueError; a file that cannot be written an OSError."""

# For minirt.distributed: render's keywords (``_plan`` all but ``progress``;
# ``_render_file`` width, height, samples, bounces, threads, camera, mode).
def _plan(scene: Scene, **settings: object) -> Tuple[int, int, Tuple[int, int, int, int], Literal["uint8", "float32"]]:
    """(width, height, region, dtype) of a render with these settings, checked as ``render`` checks them."""
def _render_file(scene: Scene, format: str, **settings: object) -> bytes:
    """The bytes of the file ``minirt render`` writes with these settings (``format``: ``"png"`` or ``"ppm"``)."""
def _camera(position: Sequence[float], direction: Sequence[float], fov: float) -> Camera:
    """A pickled camera's exact numbers back into a Camera."""
