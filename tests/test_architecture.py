"""The rooms import one way: cli → pipelines → agent → {models, envs, memory_store, viewer} → datasets,
and inside each room no module imports, directly or through others, one that imports it."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_import_contracts_hold():
    lint = Path(sys.executable).parent / "lint-imports"
    proc = subprocess.run([str(lint)], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Contracts: 2 kept, 0 broken" in proc.stdout and "No import circles" in proc.stdout


def test_no_module_over_450_lines():
    big = [(p, n) for p in (ROOT / "artibench").rglob("*.py")
           if (n := len(p.read_text().splitlines())) > 450]
    assert not big, big


def test_the_cycle_contract_fails_on_a_circle(tmp_path):
    """A copy of the package with one import added back (the results table importing the evaluation)
    breaks the contract: it can fail."""
    pkg = tmp_path / "artibench"
    shutil.copytree(ROOT / "artibench", pkg, ignore=shutil.ignore_patterns("__pycache__"))
    results = pkg / "pipelines" / "results.py"
    results.write_text(results.read_text() + "\n\ndef _circle():\n    from artibench.pipelines import evaluate\n")
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    lint = Path(sys.executable).parent / "lint-imports"
    proc = subprocess.run([str(lint), "--no-cache"], cwd=tmp_path, capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(tmp_path)})
    assert proc.returncode != 0 and "No cycles are allowed in artibench.pipelines" in proc.stdout
