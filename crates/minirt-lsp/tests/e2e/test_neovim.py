"""A real editor: Debian's Neovim, headless, with the set-up of
editors/neovim/minirt-0.7.lua (the one docs/editors.md shows), opens a
broken scene, receives minirt's diagnostics and a hover, and writes them
to a file this test reads. The `minirt` it starts is $MINIRT_CLI, put
first on PATH as a user's would be."""

import os
import pathlib
import shutil
import subprocess

from conftest import MINIRT, REPO

SETUP = REPO / "editors" / "neovim" / "minirt-0.7.lua"
HARNESS = pathlib.Path(__file__).with_name("nvim_diagnostics.lua")

# `sph` on line 2; on line 3 an undefined texture after `é𝄞x` (a texture
# name), whose column Neovim keeps in bytes: the server's UTF-16 columns
# must have been right for it to land on the word.
SCENE = (
    "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nsph 0,0,0 1 255,0,0\nsp 0,0,0 1 9,9,9 shiny é𝄞x nope\n"
    "TC é𝄞x 0,0,0 9,9,9 1\nM shiny 255,255,255 0\n"
)


def test_neovim_shows_the_diagnostics_of_a_broken_scene(tmp_path):
    nvim = shutil.which("nvim")
    assert nvim, "nvim is not installed (apt-get install neovim)"
    assert SETUP.read_text() in (REPO / "docs" / "editors.md").read_text(), "docs/editors.md shows another set-up"
    scene = tmp_path / "broken.rt"
    scene.write_text(SCENE)
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "minirt").symlink_to(pathlib.Path(MINIRT).resolve())
    out = tmp_path / "diagnostics.txt"
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ.get('PATH', '')}", MINIRT_NVIM_OUT=str(out),
               XDG_CONFIG_HOME=str(tmp_path / "config"), XDG_DATA_HOME=str(tmp_path / "data"),
               XDG_STATE_HOME=str(tmp_path / "state"))
    subprocess.run(
        [nvim, "--headless", "--clean", "-c", f"luafile {SETUP}", "-c", "edit broken.rt", "-c", f"luafile {HARNESS}"],
        cwd=tmp_path, env=env, timeout=60, check=True, capture_output=True,
    )
    lines = out.read_text().splitlines()
    byte_column = len("sp 0,0,0 1 9,9,9 shiny é𝄞x ".encode())
    assert lines[:2] == [
        "2\t0\t1\tUnknownIdentifier\tunknown identifier `sph`",
        f"3\t{byte_column}\t1\tUndefinedName\tsphere texture `nope` is not defined",
    ], lines
    assert lines[2] == "hover\t**`A`** — ambient light", lines
