"""The tests import the corticomap of this checkout (bindings/python, with the module built next to
it), not whichever checkout last wrote the venv's corticomap.pth (worktrees that share one .venv).
scripts/test-install.sh sets CORTICOMAP_TEST_INSTALLED=1 to test the pip-installed package instead."""
import os
import sys
from pathlib import Path

if not os.environ.get("CORTICOMAP_TEST_INSTALLED"):
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bindings" / "python"))
