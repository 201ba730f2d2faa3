"""Shared fixtures: a small real data root generated once per test session."""

from __future__ import annotations

import atexit
import hashlib
import os
import shutil
import tempfile
from pathlib import Path

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("WANDB_MODE", "offline")
# derived artifacts (decimated meshes) go to a private cache, not the user's ~/.cache
if "ARTIBENCH_CACHE" not in os.environ:
    os.environ["ARTIBENCH_CACHE"] = tempfile.mkdtemp(prefix="artibench-test-cache-")
    atexit.register(shutil.rmtree, os.environ["ARTIBENCH_CACHE"], True)  # ours: gone with the session

from artibench.agent.registry import PolicyAgentConfig
from artibench.models.artidiffusion.configuration import CHOICES
from artibench.pipelines.generate import GenerateConfig, GenerateSummary, generate  # noqa: E402

TINY = CHOICES["artidiffusion-tiny"]  # the test-sized ArtiDiffusion

N_POINTS = 256  # small clouds keep the fixture fast; the shape contract is the same
SUITE_FILE = Path(__file__).resolve().parents[1] / "artibench" / "datasets" / "suites" / "artibench-s.yaml"


def deep_box_suite(tmp_path: Path) -> Path:
    """A copy of ArtiBench-S whose box is 0.55 m deep, beyond the lid-opening expert: its opening
    variations (train, L0) and its two chains cannot be simulated."""
    box = "size: [0.35, 0.45, 0.22], hinge: back_top"
    edited = SUITE_FILE.read_text().replace(box, box.replace("0.35", "0.55"), 1)
    assert edited != SUITE_FILE.read_text()
    path = tmp_path / "deep-box.yaml"
    path.write_text(edited)
    return path


@pytest.fixture(scope="session")
def generated(tmp_path_factory) -> tuple[Path, GenerateSummary]:
    """Two real demonstrations of the quickstart task in a fresh data root."""
    home = tmp_path_factory.mktemp("home")
    summary = generate(GenerateConfig(episodes=2, home=home, n_points=N_POINTS, progress=False))
    return home, summary


@pytest.fixture
def home(generated, tmp_path) -> Path:
    """A private copy of the generated data root (2 stored episodes), for a test that changes it."""
    src, _ = generated
    shutil.copytree(src, tmp_path / "home", symlinks=True)
    return tmp_path / "home"


@pytest.fixture(scope="session")
def trained(generated, tmp_path_factory) -> Path:
    """A copy of the generated root holding a tiny policy trained for 3 steps (run ``r``); returns its run dir."""
    from artibench.pipelines.train import TrainConfig, train

    src, _ = generated
    home = tmp_path_factory.mktemp("trained") / "home"
    shutil.copytree(src, home, symlinks=True)
    s = train(TrainConfig(policy=TINY, steps=3, batch_size=4, run_id="r", num_workers=0, home=home,
                          progress=False, wandb_mode="disabled"))
    return s.run_dir


@pytest.fixture(scope="session")
def rolled_out(trained):
    """One stored rollout of the tiny policy on seed 0 (the seed of the first demo), run ``ro``: 8 frames,
    a known failure (``predicate_false_at_end`` at frame 7). Returns (home, summary)."""
    from artibench.pipelines.rollout import RolloutConfig, rollout

    s = rollout(RolloutConfig(PolicyAgentConfig(trained), episodes=1, seed_start=0, max_steps=8, run_id="ro",
                              progress=False))
    return trained.parent.parent, s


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


def kill_once_staged(cli_args: list[str], staging: Path) -> dict[str, dict]:
    """Run ``artibench <cli_args>`` and SIGKILL it as soon as an episode is staged under ``staging``
    (a renamed folder: ``.tmp-*`` ones are unfinished); returns the staged records by folder name."""
    import json
    import signal
    import subprocess
    import sys
    import time

    proc = subprocess.Popen([sys.executable, "-m", "artibench.cli", *cli_args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, env={**os.environ, "OMP_NUM_THREADS": "1"})
    deadline = time.time() + 600
    while time.time() < deadline and not list(staging.glob("[!.]*/record.json")):
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    return {p.parent.name: json.loads(p.read_text()) for p in staging.glob("[!.]*/record.json")}
