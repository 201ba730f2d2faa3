"""`artibench doctor`: a healthy dataset passes; a cut sidecar is reported, and --repair keeps every
verified episode; a catalog that disagrees is re-synced, a lost one rebuilt; staged episodes are
reported and committed; what cannot be repaired changes nothing."""


import pytest

from artibench.datasets.root import DataRoot, read_manifest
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


def _frames_of(home, uid):
    """The stored actions of episode ``uid``, read through the stock loader."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    (rec,) = [r for r in read_manifest(_dir(home)) if r.uid == uid]
    ds = LeRobotDataset("artibench/quickstart__open_drawer", root=_dir(home), episodes=[rec.episode_index])
    return [ds.hf_dataset[i]["action"].tolist() for i in range(len(ds.hf_dataset))]


def test_a_broken_first_episode_is_dropped_and_every_later_one_kept(home):
    first, last = read_manifest(_dir(home))
    actions = _frames_of(home, last.uid)
    path = _dir(home) / "sidecars" / f"{first.uid}.mcap"
    path.write_bytes(path.read_bytes()[:-7])  # cut: the summary is gone
    report = doctor(DoctorConfig(NAME, home=home))
    assert {p.uid for p in report.problems if p.uid} == {first.uid} and report.exit_code == 1
    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert fixed.removed == [first.uid] and fixed.episodes == 1 and fixed.frames == last.frames
    (kept,) = read_manifest(_dir(home))
    assert kept.uid == last.uid and kept.episode_index == 0  # renumbered as LeRobot renumbered its data
    assert _frames_of(home, last.uid) == actions  # the kept episode's frames, unchanged
    assert doctor(DoctorConfig(NAME, home=home)).problems == []


def test_a_missing_video_names_the_file_and_each_episode_in_it(home):
    video = next((_dir(home) / "videos").rglob("*.mp4"))
    video.unlink()
    report = doctor(DoctorConfig(NAME, home=home))
    at_fault = [p for p in report.problems if p.where == str(video) and p.check == "frames"]
    assert {p.uid for p in at_fault} == {r.uid for r in read_manifest(_dir(home))}, report.render()
    before = tree_digest(home / "datasets")
    with pytest.raises(RuntimeError, match="cannot repair automatically|no episode verifies"):
        doctor(DoctorConfig(NAME, repair=True, home=home))
    assert tree_digest(home / "datasets") == before


def _memory(home):
    with DataRoot(home).catalog(read_only=True) as c:
        return sorted(c.query("SELECT source_episode, embedding FROM affordance_memory"))


def test_a_deleted_catalog_is_reported_and_rebuilt_with_every_row_and_memory_entry(home):
    with DataRoot(home).catalog(read_only=True) as c:
        episodes = [r.to_dict() for r in c.episodes(NAME)]
    memory = _memory(home)
    assert memory, "the fixture's demos are in memory"
    DataRoot(home).catalog_path.unlink()
    report = doctor(DoctorConfig(NAME, home=home))
    assert [p.check for p in report.problems] == ["catalog"] and "catalog is missing" in report.render()
    assert report.exit_code == 1 and not DataRoot(home).catalog_path.exists()  # a check writes nothing
    from artibench.pipelines.memory import MemorySyncConfig, sync_memory

    with pytest.raises(FileNotFoundError, match="no catalog at .* --repair` \\(nothing was created\\)"):
        sync_memory(MemorySyncConfig(home=home))  # not a new, empty catalog hiding the data
    assert not DataRoot(home).catalog_path.exists()
    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert fixed.repaired and fixed.removed == [] and "catalog rebuilt: 2 episode rows" in fixed.render()
    with DataRoot(home).catalog(read_only=True) as c:
        assert [r.to_dict() for r in c.episodes(NAME)] == episodes
    assert _memory(home) == memory  # the same entries, embedded again to the same vectors
    assert doctor(DoctorConfig(NAME, home=home)).problems == []


def test_rebuild_catalog_keeps_the_old_one_beside_it(home):
    fixed = doctor(DoctorConfig(NAME, rebuild_catalog=True, home=home))
    kept = list(home.glob("catalog.duckdb.replaced-*"))
    assert len(kept) == 1 and str(kept[0]) in fixed.render() and fixed.problems == []


def test_a_staged_copy_of_a_committed_episode_and_debris_are_reported_then_removed(home):
    import json
    import shutil

    first, _ = read_manifest(_dir(home))
    staging = home / "staging" / "quickstart" / "open_drawer"
    copy = staging / first.uid  # what a kill after the commit's swap, before the clean-up, leaves
    copy.mkdir(parents=True)
    shutil.copy2(_dir(home) / "sidecars" / f"{first.uid}.mcap", copy / "sidecar.mcap")
    (copy / "record.json").write_text(json.dumps(first.to_dict()))
    (staging / ".tmp-x-1").mkdir()
    report = doctor(DoctorConfig(NAME, home=home))
    assert {(p.check, p.where) for p in report.problems} == {("staging", str(copy)),
                                                             ("debris", str(staging / ".tmp-x-1"))}
    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert fixed.removed == [] and fixed.episodes == 2
    assert not copy.exists() and not (staging / ".tmp-x-1").exists()
    assert doctor(DoctorConfig(NAME, home=home)).problems == []


def test_episodes_staged_by_a_killed_generation_are_reported_and_committed(tmp_path):
    from tests.conftest import N_POINTS, kill_once_staged

    home = tmp_path / "home"
    staged = set(kill_once_staged(["generate", "--episodes", "3", "--home", str(home), "--n-points", str(N_POINTS),
                                   "--no-progress"], home / "staging" / "quickstart" / "open_drawer"))
    assert 1 <= len(staged) < 3 and not DataRoot(home).dataset_path(NAME).exists()
    report = doctor(DoctorConfig(NAME, home=home))  # no committed version yet: the staged episodes are named
    assert [p.check for p in report.problems] == ["staging"] and report.exit_code == 1
    assert f"{len(staged)} finished episode(s) staged but not committed" in report.render()
    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert f"committed {len(staged)} staged episode(s)" in fixed.render()
    assert {r.uid for r in read_manifest(_dir(home))} == staged and fixed.episodes == len(staged)
    assert {u for u, _ in _memory(home)} == {r.uid for r in read_manifest(_dir(home)) if r.success}
    assert doctor(DoctorConfig(NAME, home=home)).problems == []


def test_a_missing_memory_entry_is_reported_and_added_again(home):
    memory = _memory(home)
    first, _ = read_manifest(_dir(home))
    with DataRoot(home).catalog() as c:  # what a kill between a commit and the memory insert leaves
        c.con.execute("DELETE FROM affordance_memory WHERE source_episode = ?", [first.uid])
    report = doctor(DoctorConfig(NAME, home=home))
    assert [p.check for p in report.problems] == ["memory"] and first.uid in report.render()
    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert "added 1 memory entries" in fixed.render() and fixed.removed == []
    assert _memory(home) == memory


def test_a_deleted_manifest_line_is_named_and_left_alone(home):
    manifest = _dir(home) / "artibench" / "episodes.jsonl"
    lines = manifest.read_text().splitlines(keepends=True)
    manifest.write_text(lines[1])  # the first episode's record is gone; its frames are still in the data
    before = tree_digest(home / "datasets")
    report = doctor(DoctorConfig(NAME, home=home))
    checks = {p.check for p in report.problems}
    assert {"index", "frames", "catalog"} <= checks and report.exit_code == 1, report.render()
    assert any("not in artibench/episodes.jsonl" in p.message for p in report.problems)
    with pytest.raises(RuntimeError, match="cannot repair automatically"):
        doctor(DoctorConfig(NAME, repair=True, home=home))
    assert tree_digest(home / "datasets") == before


def test_a_bit_flipped_sidecar_is_named_and_only_its_episode_dropped(home):
    first, last = read_manifest(_dir(home))
    path = _dir(home) / "sidecars" / f"{first.uid}.mcap"
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x01  # one bit: the file still parses, its sha256 does not match
    path.write_bytes(bytes(data))
    report = doctor(DoctorConfig(NAME, home=home))
    assert [(p.check, p.where, p.uid) for p in report.problems] == [("sidecars", str(path), first.uid)]
    fixed = doctor(DoctorConfig(NAME, repair=True, home=home))
    assert fixed.removed == [first.uid] and [r.uid for r in read_manifest(_dir(home))] == [last.uid]


def test_a_truncated_video_names_the_file_and_each_episode_in_it(home):
    video = next((_dir(home) / "videos").rglob("*.mp4"))
    video.write_bytes(video.read_bytes()[: video.stat().st_size // 2])
    report = doctor(DoctorConfig(NAME, home=home))
    assert {p.uid for p in report.problems if p.where == str(video) and p.check == "frames"} == {
        r.uid for r in read_manifest(_dir(home))}, report.render()
    assert report.exit_code == 1
