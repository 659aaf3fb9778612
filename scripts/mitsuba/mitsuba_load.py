"""Turns a converter dict (convert.py) into a Mitsuba 3 scene: `to_world`
matrices become `mi.ScalarAffineTransform4f`, `to_uv` ones
`mi.ScalarAffineTransform3f`, 'minirt_mesh' records `mi.Mesh` objects (with
their BSDF and area emitter), and the `exactblend` plugin (blend.py) is
registered before loading.

`setup(variant)` picks the Mitsuba variant once per process: `llvm_ad_rgb`
needs an LLVM shared library (DRJIT_LIBLLVM_PATH, or one Dr.Jit finds by
itself), `scalar_rgb` runs anywhere.
"""

from typing import Any, Dict

import mitsuba as mi


def setup(variant: str = "scalar_rgb") -> None:
    if mi.variant() != variant:
        mi.set_variant(variant)
    import blend  # registers `exactblend` for this variant

    blend.register()


def _mesh(name: str, record: Dict) -> Any:
    import numpy as np

    props = mi.Properties()
    for key in ("bsdf", "emitter"):
        if key in record:
            props[key] = mi.load_dict(_materialize(record[key]))
    positions = np.asarray(record["positions"], dtype=np.float64)
    faces = np.asarray(record["faces"], dtype=np.uint32)
    normals = record.get("normals")
    mesh = mi.Mesh(name, len(positions), len(faces), props, has_vertex_normals=normals is not None)
    params = mi.traverse(mesh)
    # The buffers are flat (x0, y0, z0, x1, ...), of the variant's own array types.
    for key, array in (("vertex_positions", positions.astype(np.float32)), ("faces", faces),
                       ("vertex_normals", None if normals is None else np.asarray(normals, dtype=np.float32))):
        if array is not None:
            params[key] = type(params[key])(array.ravel())
    params.update()
    return mesh


def _materialize(value: Any, name: str = "shape") -> Any:
    if isinstance(value, dict):
        if value.get("type") == "minirt_mesh":
            return _mesh(name, value)
        out = {}
        for key, item in value.items():
            if key == "to_world":
                out[key] = mi.ScalarAffineTransform4f(item)
            elif key == "to_uv":
                out[key] = mi.ScalarAffineTransform3f(item)
            else:
                out[key] = _materialize(item, key)
        return out
    return value


def load(description: Dict) -> Any:
    """The Mitsuba scene of a converter dict (call `setup` first)."""
    return mi.load_dict(_materialize(description))
