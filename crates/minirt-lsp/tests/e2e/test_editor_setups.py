"""The editor set-ups in editors/ are the ones docs/editors.md shows, word
for word, and each is well-formed for its editor (the Neovim 0.7 one is
also run, by test_neovim.py)."""

import tomllib

from conftest import REPO

EDITORS = REPO / "editors"
SETUPS = [
    EDITORS / "neovim" / "minirt-0.7.lua",
    EDITORS / "neovim" / "minirt.lua",
    EDITORS / "helix" / "languages.toml",
    EDITORS / "emacs" / "minirt.el",
]


def test_the_docs_show_every_setup_as_it_is():
    docs = (REPO / "docs" / "editors.md").read_text()
    for setup in SETUPS:
        assert setup.read_text() in docs, f"docs/editors.md does not show {setup.relative_to(REPO)}"


def test_the_helix_setup_names_the_server_and_the_files():
    config = tomllib.loads((EDITORS / "helix" / "languages.toml").read_text())
    assert config["language-server"]["minirt"] == {"command": "minirt", "args": ["lsp"]}
    [language] = config["language"]
    assert language["file-types"] == ["rt"] and language["language-servers"] == ["minirt"]
    assert language["comment-token"] == "#"


def test_the_emacs_setup_is_balanced_and_runs_minirt_lsp():
    text = (EDITORS / "emacs" / "minirt.el").read_text()
    code = "\n".join(line.split(";;")[0] for line in text.splitlines())
    depth = 0
    for char in code:
        depth += {"(": 1, ")": -1}.get(char, 0)
        assert depth >= 0
    assert depth == 0
    assert '("minirt" "lsp")' in text and "eglot-ensure" in text


def test_vscode_starts_minirt_lsp_on_rt_files():
    import json

    manifest = json.loads((EDITORS / "vscode" / "package.json").read_text())
    assert manifest["contributes"]["languages"][0]["extensions"] == [".rt"]
    assert "args: ['lsp']" in (EDITORS / "vscode" / "server-options.js").read_text()
