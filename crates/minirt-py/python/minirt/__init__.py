"""minirt: a fast, exact CPU ray tracer for ``.rt`` (42 miniRT) scenes.

Scenes in, numpy pictures out, with the ``minirt`` command's exact bytes::

    import minirt

    scene = minirt.load("scenes/showcase.rt")
    image = minirt.render(scene, width=480)      # (270, 480, 3) uint8
    minirt.save(image, "showcase.png")           # the PNG `minirt render` writes
    scene.camera = minirt.Camera((0, 2, -12), (0, 0, 1), 70)
    linear = minirt.render(scene, width=480, dtype="float32")

- :func:`load` reads a scene file (textures beside it, then in the working
  directory); :func:`loads` reads scene text, with images from ``assets``.
  Both take the command's flags: ``camera=N``, ``strict=True``, and
  ``width``/``height`` (so an ``R`` above 16384 loads).
- :func:`render` returns a C-contiguous (height, width, 3) array: ``uint8``
  equal to the PNG ``minirt render`` writes with the same settings, or
  ``float32`` linear values; ``region`` renders part of the picture;
  ``progress`` is called as it goes; Ctrl-C stops it. The GIL is released
  while rendering.
- :func:`save` writes a picture as the command writes it: ``.png`` or
  ``.ppm`` (uint8), ``.exr`` (float32), or frames as an animated ``.gif``.
- :func:`orbit_cameras` gives the cameras of a turntable (``minirt render
  --orbit``'s); :mod:`minirt.distributed` renders stills by tiles and
  frames on a Dask cluster (``pip install "./crates/minirt-py[dask]"``).
- A scene with errors raises :class:`SceneError`, whose ``diagnostics`` are
  :class:`Diagnostic` values with ``severity``, ``file``, ``line``,
  ``column``, ``message`` and ``help``.

See ``docs/python.md`` in the repository for a tutorial.
"""

from ._minirt import (
    Camera,
    Diagnostic,
    Scene,
    SceneError,
    __version__,
    load,
    loads,
    orbit_cameras,
    render,
    save,
)

__all__ = [
    "Camera",
    "Diagnostic",
    "Scene",
    "SceneError",
    "__version__",
    "load",
    "loads",
    "orbit_cameras",
    "render",
    "save",
]
