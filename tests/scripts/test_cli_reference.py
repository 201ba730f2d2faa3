"""docs/CLI.md is the command's own help, regenerated: a changed flag without a regenerated reference fails."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_command_reference_is_current():
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "cli_reference.py"), "--check"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_the_reference_names_every_verb_and_flag():
    from artibench.cli import VERBS

    text = (ROOT / "docs" / "CLI.md").read_text()
    assert all(f"## artibench {v}\n" in text for v in VERBS)
    assert "--level-episodes" in text and "## artibench memory sql" in text
