"""A scene of 100,000 lines for timing `minirt lsp` — spheres, triangles,
materials, comments and ten errors spread through it — and the
measurement itself: the time from `didOpen` to its diagnostics.

    MINIRT_CLI=target/release/minirt python big_scene.py [RUNS]

prints each run's time and the median (docs/benchmarks.md)."""

import asyncio
import pathlib
import statistics
import sys
import tempfile
import time

from lsprotocol import types
from pytest_lsp import LanguageClient, client_capabilities, make_test_lsp_client

LINES = 100_000


def big_scene(lines: int = LINES) -> str:
    """`lines` lines: a valid scene but for ten unknown identifiers."""
    out = ["A 0.2 255,255,255", "C 0,0,-50 0,0,1 70", "L -40,40,-40 0.8", "MA shiny 230,60,60 0.3 0.9 0.5 40"]
    index = 0
    while len(out) < lines:
        x, y = index % 100, index // 100 % 100
        if index % (lines // 10) == 5000:
            out.append(f"sph {x},{y},0 1 255,0,0")
        elif index % 3 == 0:
            out.append(f"sp {x},{y},10 0.5 {index % 256},80,200 shiny")
        elif index % 3 == 1:
            out.append(f"tr {x},{y},12 {x + 1},{y},12 {x},{y + 1},12 200,200,{index % 256}")
        else:
            out.append(f"# row {y}, column {x}")
        index += 1
    return "\n".join(out[:lines]) + "\n"


async def time_to_diagnostics(client: LanguageClient, uri: str, text: str) -> tuple[float, int]:
    """Seconds from opening `text` as `uri` to its diagnostics, and how many there were."""
    began = time.perf_counter()
    client.text_document_did_open(
        types.DidOpenTextDocumentParams(
            text_document=types.TextDocumentItem(uri=uri, language_id="minirt", version=1, text=text)
        )
    )
    while True:
        params = await client.wait_for_notification("textDocument/publishDiagnostics")
        if params.uri == uri:
            return time.perf_counter() - began, len(params.diagnostics)


async def measure(command: list[str], runs: int) -> list[float]:
    text = big_scene()
    client = make_test_lsp_client()
    await client.start_io(*command)
    await client.initialize_session(types.InitializeParams(capabilities=client_capabilities("visual-studio-code")))
    times = []
    with tempfile.TemporaryDirectory() as folder:
        for run in range(runs):
            uri = (pathlib.Path(folder) / f"big_{run}.rt").as_uri()
            seconds, count = await time_to_diagnostics(client, uri, text)
            assert count == 10, count
            times.append(seconds)
    await client.shutdown_session()
    return times


if __name__ == "__main__":
    from conftest import MINIRT

    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    times = asyncio.run(measure([MINIRT, "lsp"], runs))
    for seconds in times:
        print(f"{seconds * 1000:.0f} ms")
    print(f"median {statistics.median(times) * 1000:.0f} ms over {runs} runs of {LINES} lines")
