"""Generation killed with SIGKILL at random moments: every episode whose save had returned is kept
(readable ÷ returned = 1.0, not re-simulated), the dataset stays aligned, and --resume finishes
the job with no duplicate."""

import json
import os
import random
import signal
import subprocess
import sys
import time

from artibench.datasets.catalog import Catalog
from artibench.datasets.root import DataRoot, read_manifest
from artibench.pipelines.doctor import DoctorConfig, doctor
from artibench.pipelines.generate import GenerateConfig, generate
from tests.conftest import N_POINTS

NAME = "quickstart/open_drawer"
EPISODES = 3


def _returned(home) -> dict[str, str]:
    """uid → created_at of every episode whose save returned (staged, or committed)."""
    out = {}
    staging = home / "staging" / "quickstart" / "open_drawer"
    for d in staging.glob("*") if staging.is_dir() else []:
        if not d.name.startswith(".") and (d / "record.json").is_file():
            rec = json.loads((d / "record.json").read_text())
            out[rec["uid"]] = rec["created_at"]
    link = DataRoot(home).dataset_path(NAME)
    if link.exists():
        out.update({r.uid: r.created_at for r in read_manifest(link.resolve())})
    return out


def test_random_kills_lose_nothing_that_was_saved(tmp_path):
    rng = random.Random(0)
    reads = 0
    for trial in range(3):
        home = tmp_path / f"t{trial}"
        cmd = [sys.executable, "-m", "artibench.cli", "generate", "--episodes", str(EPISODES), "--home", str(home),
               "--n-points", str(N_POINTS), "--no-progress"]
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                env={**os.environ, "OMP_NUM_THREADS": "1"})
        time.sleep(rng.uniform(8.0, 22.0))  # import takes ~8 s; then any moment of simulation or commit
        catalog = DataRoot(home).catalog_path
        if catalog.exists():  # the running job holds no lock while it simulates: a reader gets in at once
            with Catalog(catalog, read_only=True, wait_s=5) as c:
                running = c.query("SELECT count(*) FROM runs WHERE kind = 'generate' AND status = 'running'")
            reads += 1
            assert running == [(1,)], trial
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        saved = _returned(home)
        generate(GenerateConfig(episodes=EPISODES, home=home, n_points=N_POINTS, resume=True, progress=False))
        final = read_manifest(DataRoot(home).dataset_path(NAME).resolve())
        uids = [r.uid for r in final]
        assert len(uids) == len(set(uids)) == EPISODES, (trial, uids)
        kept = {r.uid: r.created_at for r in final}
        assert all(kept.get(u) == t for u, t in saved.items()), (trial, saved, kept)  # kept, not re-simulated
        assert doctor(DoctorConfig(NAME, home=home)).problems == [], trial
    assert reads >= 1  # the catalog was read while a generation was running
