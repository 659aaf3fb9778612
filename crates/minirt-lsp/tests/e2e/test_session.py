"""`minirt lsp` driven over stdio by a real client library: diagnostics at
the right lines and UTF-16 columns that clear under incremental edits,
hover, completion, definition, colors, a quick fix, and formatting that
renders the same bytes."""

import pathlib
import shutil

from conftest import REPO, minirt
from helpers import (
    apply_edits,
    change_document,
    diagnostics_of,
    edit,
    messed,
    open_document,
    position_of,
    uri_of,
    utf16_len,
)
from lsprotocol import types
from pytest_lsp import LanguageClient

# Errors after non-ASCII text on their lines: `sph` (line 3), a center with
# `é𝄞` in it (line 4), an undefined texture after the texture `é𝄞` (line 7).
BROKEN = "\n".join(
    [
        "A 0.2 255,255,255",
        "C 0,0,-5 0,0,1 70",
        "L 0,3,-3 0.7 255,255,255",
        "sph 0,0,0 1 255,0,0",
        "sp é𝄞,0,0 1 255,0,0",
        "MA shiny 230,60,60 0.3 0.9 0.5 40",
        "TC é𝄞 0,0,0 255,255,255 1",
        "sp 0,1,0 1 9,9,9 shiny é𝄞 whoops",
        "",
    ]
)


def scene_uri(tmp_path: pathlib.Path, name: str = "broken.rt") -> str:
    return uri_of(tmp_path / name)


def places(diagnostics: list[types.Diagnostic]) -> list[tuple[int, int, int, str]]:
    return [(d.range.start.line, d.range.start.character, d.range.end.character, d.code) for d in diagnostics]


async def test_a_broken_scene_gets_its_errors_at_their_utf16_columns(client: LanguageClient, tmp_path):
    uri = scene_uri(tmp_path)
    open_document(client, uri, BROKEN)
    diagnostics = await diagnostics_of(client, uri)
    whoops = position_of(BROKEN, "whoops")
    assert places(diagnostics) == [
        (3, 0, 3, "UnknownIdentifier"),
        (4, 3, 3 + utf16_len("é𝄞,0,0"), "MalformedVector"),
        (7, whoops.character, whoops.character + 6, "UndefinedName"),
    ]
    assert whoops.character == len("sp 0,1,0 1 9,9,9 shiny é𝄞 ") + 1, "𝄞 counts two UTF-16 units"
    assert all(d.severity == types.DiagnosticSeverity.Error and d.source == "minirt" for d in diagnostics)
    assert "did you mean `sp`?" in diagnostics[0].message
    # The same problems as `minirt check` prints, line and message.
    path = tmp_path / "broken.rt"
    path.write_text(BROKEN)
    printed = minirt("check", str(path)).stderr
    for diagnostic in diagnostics:
        first_line = diagnostic.message.split("\n")[0]
        assert f":{diagnostic.range.start.line + 1}:" in printed and first_line in printed, printed


async def test_incremental_edits_clear_the_diagnostics(client: LanguageClient, tmp_path):
    uri = scene_uri(tmp_path)
    open_document(client, uri, BROKEN)
    assert len(await diagnostics_of(client, uri)) == 3
    # Each edit's positions are in the text as the edits before it left it.
    changes = [
        edit(position_of(BROKEN, "sph", after=2), position_of(BROKEN, "sph", after=3), ""),
        edit(position_of(BROKEN, "é𝄞,0,0"), position_of(BROKEN, "é𝄞,0,0", after=len("é𝄞,0,0")), "0,0,0"),
        edit(position_of(BROKEN, " whoops"), position_of(BROKEN, " whoops", after=7), ""),
    ]
    change_document(client, uri, 2, changes[:1])
    assert [d.code for d in await diagnostics_of(client, uri, version=2)] == ["MalformedVector", "UndefinedName"]
    change_document(client, uri, 3, changes[1:])
    assert await diagnostics_of(client, uri, version=3) == []


async def test_hover_shows_the_element_the_field_and_the_name(client: LanguageClient, tmp_path):
    uri = scene_uri(tmp_path)
    open_document(client, uri, BROKEN)
    await diagnostics_of(client, uri)

    async def hover(at: types.Position) -> str:
        found = await client.text_document_hover_async(
            types.HoverParams(text_document=types.TextDocumentIdentifier(uri=uri), position=at)
        )
        assert found is not None
        return found.contents.value

    element = await hover(position_of(BROKEN, "sp 0,1,0"))
    assert element.startswith("**`sp`** — sphere") and "Example: `sp" in element
    diameter = await hover(position_of(BROKEN, " 1 9,9,9", after=1))
    assert diameter.startswith("**sphere diameter — must be > 0**")
    shiny = await hover(position_of(BROKEN, "shiny", nth=1))
    assert "defined on line 6" in shiny


async def test_completion_offers_identifiers_with_snippets_and_defined_names(client: LanguageClient, tmp_path):
    uri = scene_uri(tmp_path, "complete.rt")
    (tmp_path / "earth.png").write_bytes(b"not really")
    text = "MA shiny 1,1,1 0 1 0 1\n\nsp 0,0,0 1 9,9,9 \nTF earth \n"
    open_document(client, uri, text)

    async def labels(line: int, character: int) -> list[types.CompletionItem]:
        found = await client.text_document_completion_async(
            types.CompletionParams(
                text_document=types.TextDocumentIdentifier(uri=uri),
                position=types.Position(line=line, character=character),
            )
        )
        return found if isinstance(found, list) else found.items

    identifiers = await labels(1, 0)
    sphere = next(item for item in identifiers if item.label == "sp")
    assert sphere.text_edit.new_text == "sp ${1:0,0,0} ${2:1} ${3:255,255,255}"
    assert sphere.insert_text_format == types.InsertTextFormat.Snippet
    assert len(identifiers) >= 19
    assert [item.label for item in await labels(2, 17)] == ["shiny"]
    assert [item.label for item in await labels(3, 9)] == ["earth.png"]


async def test_definition_goes_to_the_material_line(client: LanguageClient, tmp_path):
    uri = scene_uri(tmp_path)
    open_document(client, uri, BROKEN)
    found = await client.text_document_definition_async(
        types.DefinitionParams(
            text_document=types.TextDocumentIdentifier(uri=uri), position=position_of(BROKEN, "shiny", nth=1)
        )
    )
    location = found[0] if isinstance(found, list) else found
    assert location.uri == uri
    assert (location.range.start.line, location.range.start.character) == (5, 3)


async def test_colors_are_swatches_and_the_picker_writes_r_g_b(client: LanguageClient, tmp_path):
    uri = scene_uri(tmp_path)
    open_document(client, uri, BROKEN)
    colors = await client.text_document_document_color_async(
        types.DocumentColorParams(text_document=types.TextDocumentIdentifier(uri=uri))
    )
    starts = [(c.range.start.line, c.range.start.character) for c in colors]
    assert starts == [(0, 6), (2, 13), (4, 13), (5, 9), (6, 7), (6, 13), (7, 11)], "not on the unknown `sph` line"
    assert abs(colors[3].color.red - 230 / 255) < 1e-6 and colors[3].color.alpha == 1
    presented = await client.text_document_color_presentation_async(
        types.ColorPresentationParams(
            text_document=types.TextDocumentIdentifier(uri=uri),
            color=types.Color(red=1.0, green=0.5, blue=0.0, alpha=1.0),
            range=colors[3].range,
        )
    )
    assert presented[0].label == "255,128,0"
    assert apply_edits(BROKEN, [presented[0].text_edit]).split("\n")[5] == "MA shiny 255,128,0 0.3 0.9 0.5 40"


async def test_the_quick_fix_of_did_you_mean_replaces_the_word(client: LanguageClient, tmp_path):
    uri = scene_uri(tmp_path)
    open_document(client, uri, BROKEN)
    diagnostics = await diagnostics_of(client, uri)
    actions = await client.text_document_code_action_async(
        types.CodeActionParams(
            text_document=types.TextDocumentIdentifier(uri=uri),
            range=diagnostics[0].range,
            context=types.CodeActionContext(diagnostics=[diagnostics[0]]),
        )
    )
    assert [action.title for action in actions] == ["Replace `sph` with `sp`"]
    assert actions[0].kind == types.CodeActionKind.QuickFix
    fixed = apply_edits(BROKEN, actions[0].edit.changes[uri])
    assert fixed.split("\n")[3] == "sp 0,0,0 1 255,0,0"
    change_document(client, uri, 2, [types.TextDocumentContentChangeWholeDocument(text=fixed)])
    assert "UnknownIdentifier" not in [d.code for d in await diagnostics_of(client, uri, version=2)]


def scene_files() -> list[pathlib.Path]:
    return sorted((REPO / "scenes").glob("**/*.rt"))


def render(scene: pathlib.Path, output: pathlib.Path, cwd: pathlib.Path) -> bytes:
    done = minirt("render", str(scene), "--width", "48", "--samples", "1", "--quiet", "-o", str(output), cwd=cwd)
    assert done.returncode == 0, done.stderr
    return output.read_bytes()


async def test_formatting_changes_blanks_only_and_renders_the_same_bytes(client: LanguageClient, tmp_path):
    assert len(scene_files()) >= 5
    for number, scene in enumerate(scene_files()):
        original = scene.read_text()
        messy = messed(original, seed=number)
        assert messy != original
        copy = tmp_path / f"messy_{number}.rt"
        copy.write_text(messy)
        uri = uri_of(copy)
        open_document(client, uri, messy)
        edits = await client.text_document_formatting_async(
            types.DocumentFormattingParams(
                text_document=types.TextDocumentIdentifier(uri=uri),
                options=types.FormattingOptions(tab_size=4, insert_spaces=True),
            )
        )
        formatted = apply_edits(messy, edits or [])
        assert "\t" not in formatted.replace("\t#", "")
        formatted_file = tmp_path / f"formatted_{number}.rt"
        formatted_file.write_text(formatted)
        # Textures and models are found from the working directory: the scene's folder.
        pictures = [
            render(path, tmp_path / f"{path.stem}.png", cwd=scene.parent)
            for path in (scene, copy, formatted_file)
        ]
        assert pictures[0] == pictures[1] == pictures[2], f"{scene.name}: the pictures differ"
        open_document(client, uri_of(formatted_file), formatted)
        again = await client.text_document_formatting_async(
            types.DocumentFormattingParams(
                text_document=types.TextDocumentIdentifier(uri=uri_of(formatted_file)),
                options=types.FormattingOptions(tab_size=4, insert_spaces=True),
            )
        )
        assert not again, f"{scene.name}: formatting a formatted scene changes it again"
    shutil.rmtree(tmp_path, ignore_errors=True)
