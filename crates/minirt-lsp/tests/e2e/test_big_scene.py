"""The diagnostics of a 100,000-line scene arrive within a second of
opening it (the issue's bound; docs/benchmarks.md has the measured time,
from big_scene.py)."""

from big_scene import LINES, big_scene, time_to_diagnostics
from helpers import uri_of
from pytest_lsp import LanguageClient


async def test_a_100000_line_scene_gets_its_diagnostics_within_a_second(client: LanguageClient, tmp_path):
    text = big_scene()
    assert text.count("\n") == LINES
    # The best of three openings: a busy machine may stall one.
    times = []
    for run in range(3):
        seconds, count = await time_to_diagnostics(client, uri_of(tmp_path / f"big_{run}.rt"), text)
        assert count == 10
        times.append(seconds)
    print(f"100,000 lines: diagnostics after {min(times) * 1000:.0f} ms (best of {times})")
    assert min(times) < 1.0, times
