"""minirt's path mode against Mitsuba 3 (issue 23): each reference scene
(scenes/*.rt, see the comment at the top of each) is rendered by Mitsuba
with two seeds and by `minirt render --mode path`, at the same samples per
pixel, and minirt's block-averaged linear image must lie within Mitsuba's
own seed-to-seed difference plus a small margin (compare.py; README.md in
this folder says how the factors were measured). Each prints its errors
and the renderers' times (pytest -rA or -s shows them).

Nothing is cached: both Mitsuba references are rendered in this run. On a
failure the pictures (both renders, the difference, the per-block error)
go to $MITSUBA_DIAGNOSTICS or target/mitsuba-compare/, and the message
says where. Until minirt has path mode these tests fail, saying so.
"""

import json
import os
from pathlib import Path

import compare
import harness
import pytest
from conftest import REPO, SCENES

# Samples per pixel: (Mitsuba's, minirt's). The tolerances were measured at
# 2048 (README.md); a minirt with more than about twice Mitsuba's variance
# per sample in some scene may take more samples there, never fewer.
SAMPLES = {
    "cornell": (2048, 2048),
    "emissive": (2048, 2048),
    "glass_metal": (2048, 2048),
    "plastic": (2048, 2048),
    "classic_ma": (2048, 2048),
    "point_light": (2048, 2048),
    "dof": (2048, 2048),
    "sky": (2048, 2048),
}


def diagnostics_folder() -> Path:
    return Path(os.environ.get("MITSUBA_DIAGNOSTICS", REPO / "target" / "mitsuba-compare"))


@pytest.fixture(scope="module")
def minirt():
    return harness.minirt_command()


@pytest.mark.parametrize("name", list(SAMPLES))
def test_path_mode_matches_mitsuba(name, minirt, tmp_path):
    missing = harness.path_mode_missing(minirt)
    if missing:
        pytest.fail("\n" + "=" * 78 + f"\nNO PATH MODE: {missing}\n" + "=" * 78, pytrace=False)
    scene, (spp, minirt_spp) = SCENES / f"{name}.rt", SAMPLES[name]
    times = {}
    for seed in (1, 2):
        times[f"mitsuba_seed{seed}"] = harness.render_mitsuba(scene, tmp_path / f"mitsuba{seed}.exr", spp, seed)
    times["minirt_s"] = harness.render_minirt(minirt, scene, tmp_path / "minirt.exr", "--mode", "path",
                                              "--samples", str(minirt_spp))
    first, second = harness.read(tmp_path / "mitsuba1.exr"), harness.read(tmp_path / "mitsuba2.exr")
    candidate = harness.read(tmp_path / "minirt.exr")
    assert candidate.shape == first.shape, f"minirt wrote {candidate.shape[:2]}, Mitsuba {first.shape[:2]}"
    verdict = compare.judge(candidate, first, second)
    summary = {"scene": name, "spp": spp, "minirt_spp": minirt_spp, "passed": verdict.passed,
               "mean_error": verdict.mean_error, "max_error": verdict.max_error,
               "mean_spread": verdict.mean_spread, "max_spread": verdict.max_spread, "times": times}
    print(f"\n{name}: {verdict}\n  times: {json.dumps(times)}")
    if not verdict.passed:
        folder = diagnostics_folder() / name
        compare.write_diagnostics(str(folder), name, candidate, first, second)
        (folder / "summary.json").write_text(json.dumps(summary, indent=2))
        pytest.fail(f"{name}: minirt differs from Mitsuba 3 by more than Mitsuba's own noise allows: {verdict}.\n"
                    f"Pictures (minirt, Mitsuba, |difference| x4, per-block error) in {folder}", pytrace=False)
