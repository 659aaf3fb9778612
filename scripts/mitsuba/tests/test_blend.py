"""The reason for blend.py: in a white furnace (sky radiance 1, nothing
else), a sphere that is half a white mirror and half a 0.5 diffuse reflects
exactly 0.5 * 1 + 0.5 * 0.5 = 0.75 everywhere. `exactblend` gives that;
Mitsuba 3.9's `blendbsdf` gives about 0.69 at the sphere's centre (its
delta sample's weight mixes in the diffuse lobe's eval/pdf). If a later
Mitsuba gets this right, the second assertion says so and the converter
can use `blendbsdf` everywhere."""

import harness
import numpy as np
import pytest

FURNACE = """R 32 32
A 1 255,255,255
C 0,0,-4 0,0,1 40 64 3
sp 0,0,0 2 255,255,255 half
MA half 255,255,255 0.5 0.5 0 5
"""


@pytest.fixture(scope="module")
def furnace(tmp_path_factory):
    folder = tmp_path_factory.mktemp("furnace")
    scene = folder / "furnace.rt"
    scene.write_text(FURNACE)

    def render(blend):
        out = folder / f"{blend}.exr"
        harness.render_mitsuba(scene, out, spp=256, seed=1, blend=blend)
        # The sphere covers the centre; its middle 8 x 8 pixels see it face on.
        return float(np.mean(harness.read(out)[12:20, 12:20]))

    return render


def test_exactblend_reflects_the_mixture_in_a_white_furnace(furnace):
    assert furnace("exactblend") == pytest.approx(0.75, abs=0.01)


def test_mitsuba_blendbsdf_is_biased_when_a_delta_lobe_is_blended_with_a_diffuse_one(furnace):
    assert furnace("blendbsdf") < 0.72, "Mitsuba's blendbsdf is exact here now: blend.py may be retired"
