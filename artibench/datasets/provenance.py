"""Identity of the code that produced an artifact: a human-readable version and a content hash.

``code_version`` names the installed package and the git commit (``.dirty`` with local changes) —
what cards and results print. ``lock_sha256`` is the hash of ``requirements.lock``, the exact
versions of every dependency that ``scripts/setup.sh`` installs (``make lock`` refreshes it): with
the code version it names the environment a run ran in (``environment``, stored with every catalog
run). ``source_hash`` is the sha256 of the package's own source files
(``*.py`` and the suite/data files), independent of git: the pipeline runner keys stages by it, so
editing docs or tests never invalidates a stage, and editing the code always does.
"""

from __future__ import annotations

import hashlib
import subprocess
from functools import cache
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent.parent
#: the exact dependency versions CI passed with, beside pyproject.toml (absent in an installed wheel)
LOCK_FILE = PACKAGE_DIR.parent / "requirements.lock"
SOURCE_SUFFIXES = (".py", ".yaml", ".toml", ".json")


def package_version() -> str:
    try:
        return version("artibench")
    except PackageNotFoundError:
        return "0+unknown"


def code_version() -> str:
    """``<package version>+g<git short sha>`` (``.dirty`` when the tree has changes), or the package version."""
    try:
        sha = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                             cwd=PACKAGE_DIR, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                               text=True, cwd=PACKAGE_DIR, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return package_version()
    return f"{package_version()}+g{sha}" + (".dirty" if dirty else "")


@cache
def source_hash() -> str:
    """sha256 over (relative path, bytes) of every source file of the ``artibench`` package."""
    h = hashlib.sha256()
    for p in sorted(PACKAGE_DIR.rglob("*")):
        if p.suffix in SOURCE_SUFFIXES and p.is_file() and "__pycache__" not in p.parts:
            h.update(p.relative_to(PACKAGE_DIR).as_posix().encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


@cache
def lock_sha256() -> str | None:
    """sha256 of ``requirements.lock``, or None where the package runs without it (a wheel)."""
    return hashlib.sha256(LOCK_FILE.read_bytes()).hexdigest() if LOCK_FILE.is_file() else None


def environment() -> dict:
    """What a run ran with: the code version and the lock file's hash."""
    return {"code_version": code_version(), "lock_sha256": lock_sha256()}
