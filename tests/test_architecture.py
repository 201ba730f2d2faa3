"""The rooms import one way: cli → pipelines → agent → {models, envs, memory_store, viewer} → datasets."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_import_contracts_hold():
    lint = Path(sys.executable).parent / "lint-imports"
    proc = subprocess.run([str(lint)], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Contracts: 1 kept, 0 broken" in proc.stdout


def test_no_module_over_600_lines():
    big = [(p, n) for p in (ROOT / "artibench").rglob("*.py")
           if (n := len(p.read_text().splitlines())) > 600]
    assert not big, big
