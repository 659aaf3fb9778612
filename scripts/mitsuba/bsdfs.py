"""Surfaces in path mode (docs/format.md, "Path mode") as Mitsuba 3 BSDF dicts.

A `mat` with color c, metallic m, roughness rho, ior eta, transmission t:

    blend(t:      glass   dielectric (rho = 0) / roughdielectric (alpha = rho^2),
                          int_ior eta, specular_transmittance c,
          1 - t:  twosided(blend(m:     metal    conductor / roughconductor,
                                                 material none, specular_reflectance c,
                                 1 - m: plastic  plastic / roughplastic,
                                                 diffuse_reflectance c, int_ior eta,
                                                 nonlinear false)))

A classic material (M, MA or none) with color K, reflection r, diffuse kd,
specular ks, shininess n:

    twosided(blend(r:              mirror   conductor, material none (white),
                   (1 - r) ks:     glossy   roughconductor, material none (white),
                                            alpha = sqrt(2 / (n + 2)),
                   (1 - r)(1 - ks): diffuse diffuse, reflectance kd K))

Every rough lobe is GGX (Mitsuba's default is Beckmann: set explicitly);
every IOR has ext_ior 1 (Mitsuba's default is air, 1.000277: set
explicitly). Mitsuba's `dielectric` defaults int_ior to BK7 and `plastic` to
polypropylene: always set. A blend weight of 0 or 1 keeps only one lobe.

Two cases Mitsuba cannot express as the plugins named and that are mapped
exactly instead: `roughdielectric` refuses int_ior == ext_ior, and at eta = 1
every microfacet refracts straight through, so rough glass of ior 1 is
`dielectric` with int_ior 1 (a pass-through tinted by c). `roughplastic`
refuses eta = 1 too, and there the limit is not obvious: refused.

`blend` names the two-lobe blend plugin: Mitsuba's own `blendbsdf`,
`exactblend` (blend.py), which samples the same linear mixture without the
bias Mitsuba 3.9's `blendbsdf` has when one child is a delta lobe and the
other is not (see blend.py), or 'auto': `blendbsdf` wherever it is exact,
`exactblend` where it is not.
"""

import math
from typing import Dict, Optional, Set

from rtscene import Material

Color = Dict[str, object]  # a Mitsuba texture dict: {'type': 'rgb', ...} or a checkerboard


def rgb(value) -> Color:
    return {"type": "rgb", "value": [float(c) for c in value]}


def scaled(color: Color, factor: float) -> Color:
    """The color (a constant or a checkerboard) times `factor`."""
    if color["type"] == "rgb":
        return rgb([c * factor for c in color["value"]])  # type: ignore
    out = dict(color)
    out["color0"] = scaled(color["color0"], factor)  # type: ignore
    out["color1"] = scaled(color["color1"], factor)  # type: ignore
    return out


# Which BSDF dicts have delta lobes and which have lobes with a density.
_DELTA_ONLY = {"dielectric", "conductor"}
_MIXED = {"plastic"}  # a delta coating over a diffuse base


def lobes(bsdf: Dict) -> Set[str]:
    """{'delta', 'smooth'}: the kinds of lobe a BSDF dict has."""
    kind = bsdf["type"]
    if kind == "twosided":
        return lobes(bsdf["bsdf"])
    if kind in ("blendbsdf", "exactblend"):
        return lobes(bsdf["bsdf_0"]) | lobes(bsdf["bsdf_1"])
    if kind in _DELTA_ONLY:
        return {"delta"}
    if kind in _MIXED:
        return {"delta", "smooth"}
    return {"smooth"}


def needs_exact_blend(first: Dict, second: Dict) -> bool:
    """True when Mitsuba 3.9's `blendbsdf` would be biased: one child can
    return a delta sample while the other has a lobe with a density there."""
    a, b = lobes(first), lobes(second)
    return ("delta" in a and "smooth" in b) or ("delta" in b and "smooth" in a)


def _blend(first: Dict, second: Dict, weight_of_second: float, blend: str) -> Dict:
    """(1 - w) first + w second; a weight of 0 or 1 keeps one lobe. `blend`
    'auto' is Mitsuba's `blendbsdf` except where it is biased (then
    `exactblend`)."""
    if weight_of_second <= 0.0:
        return first
    if weight_of_second >= 1.0:
        return second
    if blend == "auto":
        blend = "exactblend" if needs_exact_blend(first, second) else "blendbsdf"
    return {"type": blend, "weight": float(weight_of_second), "bsdf_0": first, "bsdf_1": second}


def _ior(eta: float) -> Dict[str, float]:
    return {"int_ior": float(eta), "ext_ior": 1.0}


def glass(color: Color, roughness: float, eta: float) -> Dict:
    if roughness == 0.0 or eta == 1.0:
        return {"type": "dielectric", **_ior(eta), "specular_transmittance": color}
    return {"type": "roughdielectric", "distribution": "ggx", "alpha": roughness ** 2, **_ior(eta),
            "specular_transmittance": color}


def metal(color: Optional[Color], alpha: Optional[float]) -> Dict:
    """A conductor of `material none` (a perfect reflector times the color);
    rough (GGX) when alpha is given. No color: white."""
    out: Dict = {"type": "conductor", "material": "none"} if alpha is None else {
        "type": "roughconductor", "material": "none", "distribution": "ggx", "alpha": float(alpha)}
    if color is not None:
        out["specular_reflectance"] = color
    return out


def plastic(color: Color, roughness: float, eta: float) -> Dict:
    if roughness == 0.0:
        return {"type": "plastic", "diffuse_reflectance": color, **_ior(eta), "nonlinear": False}
    if eta == 1.0:
        raise ValueError("roughplastic needs ior > 1 (Mitsuba refuses int_ior == ext_ior)")
    return {"type": "roughplastic", "distribution": "ggx", "alpha": roughness ** 2, "diffuse_reflectance": color,
            **_ior(eta), "nonlinear": False}


def pbr_bsdf(mat: Material, color: Color, blend: str) -> Dict:
    """The BSDF of a `mat` whose color at the hit is `color`."""
    rho, eta = mat.roughness, mat.ior
    opaque = None
    if mat.transmission < 1.0:
        metal_lobe = metal(color, None if rho == 0.0 else rho ** 2) if mat.metallic > 0.0 else None
        plastic_lobe = plastic(color, rho, eta) if mat.metallic < 1.0 else None
        if metal_lobe is None:
            opaque = plastic_lobe
        elif plastic_lobe is None:
            opaque = metal_lobe
        else:
            opaque = _blend(plastic_lobe, metal_lobe, mat.metallic, blend)
        opaque = {"type": "twosided", "bsdf": opaque}
    if mat.transmission <= 0.0:
        return opaque  # type: ignore
    glass_lobe = glass(color, rho, eta)
    return glass_lobe if opaque is None else _blend(opaque, glass_lobe, mat.transmission, blend)


def phong_alpha(shininess: float) -> float:
    """The GGX roughness matching a Phong exponent n: sqrt(2 / (n + 2))."""
    return math.sqrt(2.0 / (shininess + 2.0))


def classic_bsdf(mat: Material, color: Color, blend: str) -> Dict:
    """The BSDF of a classic material (M, MA, or the defaults) whose base color
    at the hit is `color`."""
    r, kd, ks = mat.reflection, mat.diffuse, mat.specular
    diffuse = {"type": "diffuse", "reflectance": scaled(color, kd)}
    glossy = metal(None, phong_alpha(mat.shininess))
    non_mirror = _blend(diffuse, glossy, ks, blend)
    return {"type": "twosided", "bsdf": _blend(non_mirror, metal(None, None), r, blend)}


# The material of an object that names none (docs/format.md, "Scene-wide elements", "Objects").
DEFAULT_CLASSIC = Material(name="<default>", kind="classic", rgb=(0.0, 0.0, 0.0))
