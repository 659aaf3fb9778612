"""The documentation as written: every ```python block of docs/python.md
(the tutorial) and of the README runs, in order, in one interpreter, in a
fresh working directory, with nothing but the standard library and what
`pip install ./crates/minirt-py` installs (`run_snippets.py` refuses other
modules, so Pillow or matplotlib in a snippet fails the run even where they
are installed). The snippets name scenes as `scenes/...` from the
repository root, which the working directory links to."""

import json
import re
import subprocess
import sys
from pathlib import Path
from typing import List, Tuple

import pytest

from conftest import ROOT

RUNNER = Path(__file__).with_name("run_snippets.py")
# Seconds the tutorial may take (it renders a few dozen small pictures).
TIMEOUT = 600

Block = Tuple[int, str]


def python_blocks(text: str) -> List[Block]:
    """Each ```python block of a Markdown text: the line of its first line of
    code (1-based) and its code."""
    blocks: List[Block] = []
    lines = text.splitlines()
    index = 0
    while index < len(lines):
        if re.fullmatch(r"```python\s*", lines[index]):
            start = index + 1
            end = start
            while end < len(lines) and not lines[end].startswith("```"):
                end += 1
            assert end < len(lines), f"the ```python block on line {index + 1} is never closed"
            blocks.append((start + 1, "\n".join(lines[start:end]) + "\n"))
            index = end
        index += 1
    return blocks


def run_snippets(document: Path, blocks: List[Block], folder: Path) -> subprocess.CompletedProcess:
    """Runs `blocks` of `document` with `run_snippets.py` in `folder`, where
    `scenes` links to the repository's."""
    folder.mkdir()
    (folder / "scenes").symlink_to(ROOT / "scenes", target_is_directory=True)
    snippets = folder.parent / f"{folder.name}.json"
    snippets.write_text(json.dumps({"document": str(document), "blocks": blocks}))
    return subprocess.run(
        [sys.executable, str(RUNNER), str(snippets)],
        cwd=folder,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=TIMEOUT,
    )


def ran(done: subprocess.CompletedProcess) -> str:
    return f"status {done.returncode}, output:\n{done.stdout[-6000:]}"


@pytest.mark.parametrize("document", ["docs/python.md", "README.md"])
def test_every_python_snippet_runs_as_written(tmp_path: Path, document: str) -> None:
    path = ROOT / document
    text = path.read_text()
    blocks = python_blocks(text)
    assert blocks, f"{document} has no ```python block"
    folder = tmp_path / "work"
    done = run_snippets(path, blocks, folder)
    assert done.returncode == 0, ran(done)
    assert done.stdout.count(f"--- {path}:") == len(blocks)
    # The files the snippets save are there (so `minirt.save` really ran).
    for name in sorted(set(re.findall(r'minirt\.save\([^)"]*"([\w.]+)"', "\n".join(code for _, code in blocks)))):
        assert (folder / name).is_file() and (folder / name).stat().st_size > 0, name


BROKEN = """\
# A document

```python
import minirt
scene = minirt.load("scenes/showcase.rt")
```

Then:

```python
print(scene.width)
minirt.render(scene, width=0)
```
"""


def test_a_broken_snippet_fails_the_run_at_its_line(tmp_path: Path) -> None:
    document = tmp_path / "broken.md"
    document.write_text(BROKEN)
    blocks = python_blocks(BROKEN)
    assert blocks == [(4, 'import minirt\nscene = minirt.load("scenes/showcase.rt")\n'),
                      (11, "print(scene.width)\nminirt.render(scene, width=0)\n")]
    done = run_snippets(document, blocks, tmp_path / "work")
    assert done.returncode != 0
    # The second block saw the first one's scene, and its error points into the document.
    assert "960\n" in done.stdout
    assert f'File "{document}", line 12' in done.stdout, done.stdout
    assert "width must be an integer from 1 to 16384, got 0" in done.stdout


@pytest.mark.parametrize("module", ["PIL", "matplotlib", "dask"])
def test_a_snippet_may_import_only_what_the_install_line_brings(tmp_path: Path, module: str) -> None:
    done = run_snippets(tmp_path / "doc.md", [(1, f"import {module}\n")], tmp_path / "work")
    assert done.returncode != 0, ran(done)
    assert f"ModuleNotFoundError: No module named '{module}'" in done.stdout or (
        f"ModuleNotFoundError: {module} is not installed by `pip install ./crates/minirt-py`" in done.stdout
    ), done.stdout
    allowed = run_snippets(tmp_path / "doc.md", [(1, "import json, numpy, minirt\n")], tmp_path / "again")
    assert allowed.returncode == 0, ran(allowed)
