"""A second real editor: Debian's Emacs with eglot (`emacs --batch`), set
up with editors/emacs/minirt.el (the lines docs/editors.md shows), opens a
broken scene and receives minirt's diagnostics, which it writes to a file
this test reads. Emacs places them in characters from the server's UTF-16
columns, so an error after `𝄞` lands on its word only if those were right."""

import os
import pathlib
import shutil
import subprocess

from conftest import MINIRT, REPO

SETUP = REPO / "editors" / "emacs" / "minirt.el"
HARNESS = pathlib.Path(__file__).with_name("emacs_diagnostics.el")
SCENE = (
    "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nsph 0,0,0 1 255,0,0\nsp 0,0,0 1 9,9,9 shiny é𝄞x nope\n"
    "TC é𝄞x 0,0,0 9,9,9 1\nM shiny 255,255,255 0\n"
)


def test_emacs_eglot_shows_the_diagnostics_of_a_broken_scene(tmp_path):
    emacs = shutil.which("emacs")
    assert emacs, "emacs is not installed (apt-get install emacs-nox elpa-eglot)"
    scene = tmp_path / "broken.rt"
    scene.write_text(SCENE)
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "minirt").symlink_to(pathlib.Path(MINIRT).resolve())
    out = tmp_path / "diagnostics.txt"
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ.get('PATH', '')}", HOME=str(tmp_path),
               MINIRT_SCENE=str(scene), MINIRT_EMACS_OUT=str(out))
    subprocess.run([emacs, "--batch", "-l", str(SETUP), "-l", str(HARNESS)],
                   cwd=tmp_path, env=env, timeout=60, check=True, capture_output=True)
    lines = out.read_text().splitlines()
    offset = len("sp 0,0,0 1 9,9,9 shiny é𝄞x ")
    assert lines == [
        "3\t0\teglot-error\tminirt [UnknownIdentifier]: unknown identifier `sph`",
        f"4\t{offset}\teglot-error\tminirt [UndefinedName]: sphere texture `nope` is not defined",
    ], lines
