"""`artibench doctor`: a healthy dataset passes; a cut sidecar is reported, and --repair keeps the
verified episodes; a catalog that disagrees is re-synced; what cannot be repaired changes nothing."""


import pytest

from artibench.datasets.store import DataRoot, read_manifest
from artibench.memory_store.bank import MemoryBank
from artibench.pipelines.doctor import DoctorConfig, doctor
from tests.conftest import tree_digest

NAME = "quickstart/open_drawer"


def _dir(home):
    return DataRoot(home).dataset_path(NAME).resolve()


def test_a_healthy_dataset_passes(home):
    r = doctor(DoctorConfig(NAME, home=home))
    assert r.problems == [] and r.episodes == 2 and "healthy" in r.render()


def test_a_cut_sidecar_is_reported_then_repaired_to_the_verified_prefix(home):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    first, last = read_manifest(_dir(home))
    with DataRoot(home).catalog(read_only=True) as c:  # a memory snapshot of this process, before the repair
        bank = MemoryBank(c)
        probe = bank.get(last.uid)
        assert last.uid in [h.entry.uid for h in bank.query(probe.embedding, probe.embedder, probe.embedder_version,
                                                            probe.articulation, k=5)]
    path = _dir(home) / "sidecars" / f"{last.uid}.mcap"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])  # cut mid-write
    before = tree_digest(home / "datasets")
    report = doctor(DoctorConfig(NAME, home=home))
    assert {p.check for p in report.problems} >= {"sidecars", "frames"}
    assert all(p.uid == last.uid for p in report.problems if p.check == "sidecars")
    assert "nothing changed" in report.render() and tree_digest(home / "datasets") == before

    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert fixed.repaired and fixed.removed == [last.uid] and fixed.episodes == 1
    assert f"removed 1 episode(s) ({last.uid})" in fixed.render()
    ds = LeRobotDataset("artibench/quickstart__open_drawer", root=_dir(home))
    assert ds.num_episodes == 1 and len(ds) == first.frames
    assert [r.uid for r in read_manifest(_dir(home))] == [first.uid]
    with DataRoot(home).catalog(read_only=True) as c:
        assert [r.uid for r in c.episodes(NAME)] == [first.uid]
        assert c.query("SELECT count(*) FROM affordance_memory WHERE source_episode = ?", [last.uid]) == [(0,)]
        hits = MemoryBank(c).query(probe.embedding, probe.embedder, probe.embedder_version, probe.articulation, k=5)
        assert last.uid not in [h.entry.uid for h in hits]  # the repair replaced the revision: no stale snapshot
    assert doctor(DoctorConfig(NAME, home=home)).problems == []


def test_a_catalog_that_disagrees_is_resynced_from_the_manifest(home):
    uid = read_manifest(_dir(home))[0].uid
    with DataRoot(home).catalog() as c:
        c.con.execute("DELETE FROM episodes WHERE uid = ?", [uid])
    report = doctor(DoctorConfig(NAME, home=home))
    assert [(p.check, p.message) for p in report.problems] == [
        ("catalog", "in the dataset manifest but not in the catalog")]
    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert fixed.repaired and fixed.removed == []
    assert doctor(DoctorConfig(NAME, home=home)).problems == []


def test_what_cannot_be_repaired_is_named_and_left_alone(home):
    (_dir(home) / "meta" / "info.json").write_text("{")
    before = tree_digest(home / "datasets")
    with pytest.raises(RuntimeError, match="cannot repair automatically .*loader.*nothing was changed"):
        doctor(DoctorConfig(NAME, repair=True, home=home))
    assert tree_digest(home / "datasets") == before
    with pytest.raises(FileNotFoundError, match="no dataset 'none/such'"):
        doctor(DoctorConfig("none/such", home=home))


def test_a_corrupted_parquet_is_named_and_left_alone(home):
    path = next((_dir(home) / "data").rglob("*.parquet"))
    path.write_bytes(path.read_bytes()[:100])  # cut: no footer
    before = tree_digest(home / "datasets")
    report = doctor(DoctorConfig(NAME, home=home))
    assert any(p.check == "index" and str(path) in p.where for p in report.problems), report.render()
    with pytest.raises(RuntimeError, match="cannot repair automatically"):
        doctor(DoctorConfig(NAME, repair=True, home=home))
    assert tree_digest(home / "datasets") == before


def test_the_doctor_command_exits_non_zero_while_a_problem_is_left(home):
    import subprocess
    import sys

    def run(*extra):
        return subprocess.run([sys.executable, "-m", "artibench.cli", "doctor", NAME, "--home", str(home), *extra],
                              capture_output=True, text=True, timeout=300)

    healthy = run()
    assert healthy.returncode == 0 and "healthy" in healthy.stdout
    _, last = read_manifest(_dir(home))
    path = _dir(home) / "sidecars" / f"{last.uid}.mcap"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    found = run()
    assert found.returncode == 1 and "problem(s)" in found.stdout and "nothing changed" in found.stdout
    repaired = run("--repair")
    assert repaired.returncode == 0 and "repaired: removed 1 episode(s)" in repaired.stdout
