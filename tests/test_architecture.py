"""The rooms import one way: cli → pipelines → agent → {models, envs, memory_store, viewer} → datasets,
and inside each room no module imports, directly or through others, one that imports it."""

import ast
import os
import re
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


SQL = re.compile(r"^\s*(SELECT|WITH|INSERT (INTO|OR REPLACE)|UPDATE \w+ SET|DELETE FROM|CREATE|ALTER TABLE|DROP)\b")
#: the modules that own tables and may hold SQL: the catalog's core and the datasets room, the memory
#: room, and the pipeline and publishing rooms' repositories
REPOSITORIES = ("datasets/", "memory_store/", "pipelines/pipeline_log.py", "pipelines/publications.py")


def sql_literals(path: Path) -> list[str]:
    """The string literals of ``path`` (f-strings' text included, docstrings left out) that start an SQL
    statement."""
    tree = ast.parse(path.read_text())
    docstrings = {id(node.body[0].value) for node in ast.walk(tree)
                  if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef)
                  and node.body and isinstance(node.body[0], ast.Expr)}
    return [node.value for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings
            and SQL.match(node.value)]


def test_sql_lives_only_in_the_rooms_repositories():
    package = ROOT / "artibench"
    stray = {str(p.relative_to(package)): found for p in package.rglob("*.py")
             if not str(p.relative_to(package)).startswith(REPOSITORIES) and (found := sql_literals(p))}
    assert not stray, stray
    # the detector sees the statements where they do live
    assert any(s.startswith("INSERT INTO pipeline_runs") for s in sql_literals(package / "pipelines/pipeline_log.py"))
    assert any("FROM publications" in s for s in sql_literals(package / "pipelines/publications.py"))
