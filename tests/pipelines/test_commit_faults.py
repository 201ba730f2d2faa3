"""A real `generate` SIGKILLed at each step of its commit (``ARTIBENCH_KILL_AT``,
``datasets.store.KILL_POINTS``): `doctor` names what the kill left, and both ways on — `doctor
--repair`, or the run's own `--resume` — end with every finished episode stored once, the catalog
and the memory complete, and no folder of the killed step left behind."""

import json
import os
import subprocess
import sys

import pytest

from artibench.datasets.root import DataRoot, read_manifest
from artibench.datasets.store import KILL_POINTS
from artibench.pipelines.doctor import DoctorConfig, doctor
from artibench.pipelines.generate import GenerateConfig, generate
from tests.conftest import N_POINTS

NAME = "quickstart/open_drawer"
EPISODES = 2
#: what doctor finds after a kill at each step (the first commit of the dataset: no older version)
FOUND = {"staged": {"staging"}, "merged": {"staging", "debris"}, "renamed": {"staging", "debris"},
         "linked": {"staging", "debris"}, "swapped": {"catalog", "staging", "memory"},
         "synced": {"staging", "memory"}}


def _killed_at(home, step):
    out = subprocess.run([sys.executable, "-m", "artibench.cli", "generate", "--episodes", str(EPISODES), "--home",
                          str(home), "--n-points", str(N_POINTS), "--no-progress"], capture_output=True, text=True,
                         timeout=600, env={**os.environ, "OMP_NUM_THREADS": "1", "ARTIBENCH_KILL_AT": step},
                         start_new_session=True)  # its own process group: the kill takes the run, not pytest
    assert out.returncode == -9, out.stderr[-1500:]
    staging = home / "staging" / "quickstart" / "open_drawer"
    return {json.loads(p.read_text())["uid"]: json.loads(p.read_text())["created_at"]
            for p in staging.glob("[!.]*/record.json")}


def _assert_whole(home, uids):
    root = DataRoot(home)
    records = read_manifest(root.dataset_path(NAME).resolve())
    assert sorted(r.uid for r in records) == sorted(uids) and len(records) == EPISODES
    with root.catalog(read_only=True) as c:
        assert sorted(r.uid for r in c.episodes(NAME)) == sorted(uids)
        held = {u for (u,) in c.query("SELECT source_episode FROM affordance_memory")}
    assert held == {r.uid for r in records if r.success}
    assert doctor(DoctorConfig(NAME, home=home)).problems == []
    versions = list(root.versions_dir.iterdir())
    assert versions == [root.dataset_path(NAME).resolve()], versions  # no other version, no .tmp-*
    assert not list((home / "staging" / "quickstart" / "open_drawer").glob("[!.]*"))  # nothing left staged
    assert not list(root.dataset_path(NAME).parent.glob(".open_drawer.tmp-*"))


@pytest.mark.parametrize("step", [s for s in KILL_POINTS if s != "staged"])
def test_a_kill_inside_the_commit_is_named_by_doctor_and_repaired_without_loss(tmp_path, step):
    home = tmp_path / "home"
    staged = _killed_at(home, step)
    assert len(staged) == EPISODES  # the commit runs after every episode was staged
    staged = list(staged)
    report = doctor(DoctorConfig(NAME, home=home))
    assert {p.check for p in report.problems} == FOUND[step], report.render()
    assert report.exit_code == 1
    doctor(DoctorConfig(NAME, repair=True, home=home))
    _assert_whole(home, staged)


@pytest.mark.parametrize("step", ["staged", "swapped"])
def test_a_killed_run_resumed_ends_whole_and_simulates_nothing_twice(tmp_path, step):
    home = tmp_path / "home"
    staged = _killed_at(home, step)
    generate(GenerateConfig(episodes=EPISODES, home=home, n_points=N_POINTS, resume=True, progress=False))
    records = {r.uid: r.created_at for r in read_manifest(DataRoot(home).dataset_path(NAME).resolve())}
    # what was staged before the kill is what is stored, not simulated again
    assert {u: records.get(u) for u in staged} == staged
    _assert_whole(home, list(records))
