"""The `minirt lsp` server under a real client library (pytest-lsp, on
pygls), over stdio: the `minirt` binary of $MINIRT_CLI (default the
release build in the workspace's target folder)."""

import os
import pathlib
import subprocess

import pytest
import pytest_lsp
from lsprotocol import types
from pytest_lsp import ClientServerConfig, LanguageClient, client_capabilities

REPO = pathlib.Path(__file__).resolve().parents[4]
MINIRT = os.environ.get("MINIRT_CLI", str(REPO / "target" / "release" / "minirt"))


def minirt(*args: str, cwd: pathlib.Path | None = None) -> subprocess.CompletedProcess:
    """Runs the `minirt` command."""
    return subprocess.run([MINIRT, *args], capture_output=True, text=True, cwd=cwd, timeout=300)


async def started(lsp_client: LanguageClient, capabilities: types.ClientCapabilities) -> None:
    await lsp_client.initialize_session(
        types.InitializeParams(capabilities=capabilities, initialization_options={"debounceMs": 20})
    )


@pytest_lsp.fixture(config=ClientServerConfig(server_command=[MINIRT, "lsp"]))
async def client(lsp_client: LanguageClient):
    """A session as VS Code's client would hold it (UTF-16 positions, snippets)."""
    await started(lsp_client, client_capabilities("visual-studio-code"))
    yield
    await lsp_client.shutdown_session()


@pytest_lsp.fixture(config=ClientServerConfig(server_command=[MINIRT, "lsp"]))
async def neovim_client(lsp_client: LanguageClient):
    """A session as Neovim 0.10's client would hold it."""
    await started(lsp_client, client_capabilities("neovim"))
    yield
    await lsp_client.shutdown_session()
