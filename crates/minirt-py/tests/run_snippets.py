"""Runs a document's Python snippets in order, as a reader pasting them into
one interpreter would, and fails on the first that raises.

    python run_snippets.py SNIPPETS.json

SNIPPETS.json is ``{"document": PATH, "blocks": [[LINE, CODE], ...]}``:
each block is compiled as if it stood at its line of PATH, so a traceback
points into the document. Only the standard library and what ``pip install
./crates/minirt-py`` installs (the package and its requirements) can be
imported: a module found in site-packages beyond those raises
ModuleNotFoundError, so a snippet that needs Pillow, matplotlib or Dask fails
even in a virtual environment that has them."""

import importlib.abc
import importlib.machinery
import importlib.metadata
import json
import re
import site
import sys
from pathlib import Path
from types import ModuleType
from typing import Optional, Sequence, Set, Union

PACKAGE = "minirt"


def installed_with_the_package() -> Set[str]:
    """The top-level modules of the package and of what it requires (extras
    left out): the modules its install line brings."""
    names = {PACKAGE}
    for requirement in importlib.metadata.requires(PACKAGE) or []:
        name, _, marker = requirement.partition(";")
        if "extra" in marker:
            continue
        match = re.match(r"[A-Za-z0-9_.-]+", name.strip())
        if match is None:
            continue
        distribution = importlib.metadata.distribution(match.group(0))
        for file in distribution.files or []:
            top = file.parts[0]
            if not top.endswith((".dist-info", ".data")) and top != "..":
                names.add(top[:-3] if top.endswith(".py") else top)
    return names


class OnlyTheInstalled(importlib.abc.MetaPathFinder):
    """Refuses top-level modules from site-packages other than `allowed`."""

    def __init__(self, allowed: Set[str]) -> None:
        self.allowed = allowed
        folders = list(site.getsitepackages()) + [site.getusersitepackages()]
        self.folders = [str(Path(folder).resolve()) for folder in folders]

    def find_spec(
        self, name: str, path: Optional[Sequence[Union[bytes, str]]] = None, target: Optional[ModuleType] = None
    ) -> None:
        if path is not None or name in self.allowed:
            return None
        spec = importlib.machinery.PathFinder.find_spec(name)
        origin = spec.origin if spec is not None and spec.origin else ""
        if spec is not None and spec.submodule_search_locations and not origin:
            origin = next(iter(spec.submodule_search_locations), "")
        if origin and any(str(Path(origin).resolve()).startswith(folder) for folder in self.folders):
            raise ModuleNotFoundError(
                f"{name} is not installed by `pip install ./crates/minirt-py`: "
                f"the documentation may use only the standard library and {sorted(self.allowed)}",
                name=name,
            )
        return None


def main() -> None:
    (argument,) = sys.argv[1:]
    snippets = json.loads(Path(argument).read_text())
    sys.meta_path.insert(0, OnlyTheInstalled(installed_with_the_package()))
    namespace: dict = {"__name__": "__main__"}
    for line, code in snippets["blocks"]:
        print(f"--- {snippets['document']}:{line}", flush=True)
        # Blank lines before the block put it at its own line of the document.
        exec(compile("\n" * (line - 1) + code, snippets["document"], "exec"), namespace)
        print(flush=True)


if __name__ == "__main__":
    main()
