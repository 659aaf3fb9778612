"""Shared setup for the Mitsuba reference tests: the converter's folder on
sys.path, and the paths of the reference scenes."""

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
FOLDER = HERE.parent
SCENES = FOLDER / "scenes"
REPO = FOLDER.parents[1]
if str(FOLDER) not in sys.path:
    sys.path.insert(0, str(FOLDER))
os.environ.setdefault("PYTHONDONTWRITEBYTECODE", "1")
