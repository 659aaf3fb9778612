"""`minirt lsp` under abuse: a thousand random edits (any text, positions
past the ends, halves of surrogate pairs) with requests between them, an
unknown method, a document never opened, and the ways a session ends —
the exit status the protocol asks for, and no hang when the client dies."""

import json
import random
import subprocess
import time

from conftest import MINIRT
from helpers import change_document, diagnostics_of, open_document, uri_of
from lsprotocol import types
from pytest_lsp import LanguageClient

PIECES = ["sp", "MA", " ", "\t", "\n", "\r\n", ",", "0", "1.5", "-", "#", "é", "𝄞", "255,0,0", "shiny", "x", "nan"]


def random_text(rng: random.Random) -> str:
    return "".join(rng.choice(PIECES) for _ in range(rng.randint(0, 6)))


def random_position(rng: random.Random, lines: int) -> types.Position:
    # Lines and characters past the text's end on purpose, and odd
    # characters that fall inside a surrogate pair.
    return types.Position(line=rng.randint(0, lines + 2), character=rng.randint(0, 40))


async def test_a_thousand_random_edits_do_not_crash_the_server(client: LanguageClient, tmp_path):
    rng = random.Random(24)
    uri = uri_of(tmp_path / "random.rt")
    start = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nsp 0,0,0 1 9,9,9 shiny\nMA shiny 1,1,1 0 1 0 1\n"
    open_document(client, uri, start)
    lines = 4
    document = types.TextDocumentIdentifier(uri=uri)
    for version in range(2, 1002):
        changes = []
        for _ in range(rng.randint(1, 3)):
            if rng.random() < 0.02:
                changes.append(types.TextDocumentContentChangeWholeDocument(text=random_text(rng) * 20))
            else:
                a, b = random_position(rng, lines), random_position(rng, lines)
                changes.append(
                    types.TextDocumentContentChangePartial(range=types.Range(start=a, end=b), text=random_text(rng))
                )
        change_document(client, uri, version, changes)
        lines += sum(change.text.count("\n") for change in changes)
        if version % 10 == 0:
            at = random_position(rng, lines)
            await client.text_document_hover_async(types.HoverParams(text_document=document, position=at))
            await client.text_document_completion_async(types.CompletionParams(text_document=document, position=at))
            await client.text_document_definition_async(types.DefinitionParams(text_document=document, position=at))
            await client.text_document_document_symbol_async(types.DocumentSymbolParams(text_document=document))
            await client.text_document_document_color_async(types.DocumentColorParams(text_document=document))
            await client.text_document_formatting_async(
                types.DocumentFormattingParams(
                    text_document=document, options=types.FormattingOptions(tab_size=4, insert_spaces=True)
                )
            )
            await client.text_document_code_action_async(
                types.CodeActionParams(
                    text_document=document,
                    range=types.Range(start=at, end=random_position(rng, lines)),
                    context=types.CodeActionContext(diagnostics=[]),
                )
            )
    # Still answering, and still checking: a known text gets its diagnostics.
    change_document(client, uri, 2000, [types.TextDocumentContentChangeWholeDocument(text="sph 1\n")])
    codes = [d.code for d in await diagnostics_of(client, uri, version=2000)]
    assert "UnknownIdentifier" in codes


def framed(message: dict) -> bytes:
    body = json.dumps(message).encode()
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


def session(*messages: dict, extra: bytes = b"", timeout: float = 20) -> tuple[int, list[dict]]:
    """Runs `minirt lsp` on `messages` (then `extra` bytes, then the end of
    its input): its exit status and the messages it wrote."""
    data = b"".join(framed(m) for m in messages) + extra
    done = subprocess.run([MINIRT, "lsp"], input=data, capture_output=True, timeout=timeout)
    out, replies = done.stdout, []
    while out:
        header, _, rest = out.partition(b"\r\n\r\n")
        length = int(header.split(b":")[1])
        replies.append(json.loads(rest[:length]))
        out = rest[length:]
    return done.returncode, replies


INITIALIZE = {"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}}}
INITIALIZED = {"jsonrpc": "2.0", "method": "initialized", "params": {}}
SHUTDOWN = {"jsonrpc": "2.0", "id": 99, "method": "shutdown"}
EXIT = {"jsonrpc": "2.0", "method": "exit"}


def test_exit_after_shutdown_is_status_0_and_without_it_1():
    status, replies = session(INITIALIZE, INITIALIZED, SHUTDOWN, EXIT)
    assert status == 0
    assert {"jsonrpc": "2.0", "id": 99, "result": None} in replies
    status, _ = session(INITIALIZE, INITIALIZED, EXIT)
    assert status == 1


def test_errors_for_unknown_methods_unopened_documents_and_requests_after_shutdown():
    hover = {
        "jsonrpc": "2.0",
        "id": 2,
        "method": "textDocument/hover",
        "params": {"textDocument": {"uri": "file:///never/opened.rt"}, "position": {"line": 0, "character": 0}},
    }
    unknown = {"jsonrpc": "2.0", "id": 3, "method": "minirt/noSuchMethod", "params": {}}
    late = dict(hover, id=100)
    status, replies = session(INITIALIZE, INITIALIZED, hover, unknown, SHUTDOWN, late, EXIT)
    errors = {reply["id"]: reply["error"]["code"] for reply in replies if "error" in reply}
    assert errors == {2: -32602, 3: -32601, 100: -32600}
    assert status == 0


def test_a_client_that_dies_or_writes_garbage_ends_the_server_without_a_hang():
    started = time.monotonic()
    status, replies = session(INITIALIZE, INITIALIZED)
    assert status == 1 and replies[0]["id"] == 1
    status, _ = session(INITIALIZE, extra=b"Content-Length: 5\r\n\r\n{oops")
    assert status == 1
    status, _ = session(extra=b"\x00\xff garbage without a header\r\n\r\n")
    assert status == 1
    status, _ = session(INITIALIZE, extra=b"Content-Length: 100\r\n\r\n{}")
    assert status == 1
    assert time.monotonic() - started < 20
