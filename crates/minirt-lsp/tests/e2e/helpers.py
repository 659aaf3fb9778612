"""Helpers of the end-to-end tests: documents opened and changed through
the client, diagnostics awaited, edits applied to text as a client applies
them (positions in UTF-16 code units), scenes messed up and rendered."""

import pathlib
import random

from lsprotocol import types
from pytest_lsp import LanguageClient


def utf16_len(text: str) -> int:
    """The length of `text` in UTF-16 code units."""
    return len(text.encode("utf-16-le")) // 2


def position_of(text: str, needle: str, nth: int = 0, after: int = 0) -> types.Position:
    """The protocol position (UTF-16) of the `nth` `needle` in `text`, moved `after` characters on."""
    at = -1
    for _ in range(nth + 1):
        at = text.index(needle, at + 1)
    at += after
    line = text.count("\n", 0, at)
    start = text.rfind("\n", 0, at) + 1
    return types.Position(line=line, character=utf16_len(text[start:at]))


def offset_of(text: str, position: types.Position) -> int:
    """The index in `text` of a UTF-16 protocol position (which must be in the text)."""
    lines = text.split("\n")
    start = sum(len(line) + 1 for line in lines[: position.line])
    line = lines[position.line] if position.line < len(lines) else ""
    units = 0
    for index, char in enumerate(line):
        if units >= position.character:
            return start + index
        units += utf16_len(char)
    return start + len(line)


def apply_edits(text: str, edits: list[types.TextEdit]) -> str:
    """`text` with `edits` applied (they do not overlap), as a client applies them."""
    placed = sorted(
        ((offset_of(text, e.range.start), offset_of(text, e.range.end), e.new_text) for e in edits),
        reverse=True,
    )
    for start, end, new in placed:
        text = text[:start] + new + text[end:]
    return text


def uri_of(path: pathlib.Path) -> str:
    return path.resolve().as_uri()


def open_document(client: LanguageClient, uri: str, text: str, version: int = 1) -> None:
    client.text_document_did_open(
        types.DidOpenTextDocumentParams(
            text_document=types.TextDocumentItem(uri=uri, language_id="minirt", version=version, text=text)
        )
    )


def change_document(client: LanguageClient, uri: str, version: int, changes: list) -> None:
    client.text_document_did_change(
        types.DidChangeTextDocumentParams(
            text_document=types.VersionedTextDocumentIdentifier(uri=uri, version=version),
            content_changes=changes,
        )
    )


def edit(start: types.Position, end: types.Position, text: str) -> types.TextDocumentContentChangePartial:
    return types.TextDocumentContentChangePartial(range=types.Range(start=start, end=end), text=text)


async def diagnostics_of(client: LanguageClient, uri: str, version: int | None = None) -> list[types.Diagnostic]:
    """The next diagnostics published for `uri` (of `version`, when given)."""
    while True:
        params = await client.wait_for_notification("textDocument/publishDiagnostics")
        if params.uri == uri and (version is None or params.version == version):
            return list(params.diagnostics)


def fields_and_comment(line: str) -> tuple[list[str], str | None]:
    """A line's blank-separated fields and its comment (from a `#` at the
    start or after a blank), as minirt's lexer cuts it."""
    fields: list[str] = []
    at = 0
    while at < len(line):
        while at < len(line) and line[at] in " \t":
            at += 1
        if at >= len(line):
            break
        if line[at] == "#":
            return fields, line[at:]
        end = at
        while end < len(line) and line[end] not in " \t":
            end += 1
        fields.append(line[at:end])
        at = end
    return fields, None


def messed(text: str, seed: int) -> str:
    """`text` with other blanks: random runs of spaces and tabs before,
    between and after the fields of each line (no field changed)."""
    rng = random.Random(seed)
    blanks = lambda least: "".join(rng.choice(" \t") for _ in range(rng.randint(least, 4)))
    out = []
    for raw in text.split("\n"):
        ending = "\r" if raw.endswith("\r") else ""
        line = raw[: len(raw) - len(ending)]
        fields, comment = fields_and_comment(line)
        if not fields:
            out.append(raw)
            continue
        messy = blanks(0) + "".join(field + blanks(1) for field in fields[:-1]) + fields[-1]
        if comment is not None:
            messy += blanks(1) + comment
        out.append(messy + blanks(0) + ending)
    return "\n".join(out)
