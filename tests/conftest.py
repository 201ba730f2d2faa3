"""Shared fixtures: a small real data root generated once per test session."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("WANDB_MODE", "offline")

from artibench.pipelines.generate import GenerateConfig, GenerateSummary, generate  # noqa: E402

N_POINTS = 256  # small clouds keep the fixture fast; the shape contract is the same


@pytest.fixture(scope="session")
def generated(tmp_path_factory) -> tuple[Path, GenerateSummary]:
    """Two real demonstrations of the quickstart task in a fresh data root."""
    home = tmp_path_factory.mktemp("home")
    summary = generate(GenerateConfig(episodes=2, home=home, n_points=N_POINTS, progress=False))
    return home, summary


def tree_digest(root: Path) -> str:
    """A digest of every path, symlink target and file content under ``root``."""
    h = hashlib.sha256()
    for p in sorted(Path(root).rglob("*")):
        h.update(str(p.relative_to(root)).encode())
        if p.is_symlink():
            h.update(os.readlink(p).encode())
        elif p.is_file():
            h.update(p.read_bytes())
    return h.hexdigest()
