"""The commit protocol: staged episodes are durable, commits are atomic, debris is removed."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from artibench.datasets import features as F
from artibench.datasets import store as store_mod
from artibench.datasets.episode import EpisodeRecord, episode_uid
from artibench.datasets.root import DataRoot, validate_name
from artibench.datasets.sidecar import SidecarData, sha256_file
from artibench.datasets.store import DatasetStore

T, SIZE, NPTS = 6, 64, 4
FEATS = F.episode_features(["front"], SIZE, NPTS)


def _episode(seed: int, success=True):
    rng = np.random.default_rng(seed)
    frames = {
        F.image_key("front"): rng.integers(0, 255, (T, SIZE, SIZE, 3), dtype=np.uint8),
        F.OBS_STATE: rng.random((T, 16), dtype=np.float32),
        F.OBS_POINTCLOUD: rng.random((T, NPTS * 6), dtype=np.float32),
        F.ACTION: np.full((T, 8), seed, np.float32), F.VARIATION: np.array(["v"] * T, dtype=object),
        F.LEVEL: np.array(["L0"] * T, dtype=object), F.SUCCESS: np.zeros(T, bool),
    }
    sidecar = SidecarData(fps=20, cameras={}, joint_names=["j"], qpos=np.zeros((T, 1), np.float32),
                          qvel=np.zeros((T, 1), np.float32), sim_state=np.zeros((T, 2), np.float32),
                          tcp_pose=np.tile(np.array([0, 0, 0, 1, 0, 0, 0], np.float32), (T, 1)))
    record = EpisodeRecord(
        uid=episode_uid("E-v1", "v", seed, "demo"), dataset="s/train", task="t", instruction="do it",
        variation="v", level="L0", seed=seed, env_id="E-v1", env_kwargs="{}", source="demo", run_id="r",
        success=success, failure_reason=None if success else "predicate_false_at_end", failed_step=None,
        predicate="p@1", frames=T, fps=20, sidecar_path="", sidecar_sha256="", created_at="2026-01-01T00:00:00",
    )
    return record, frames, sidecar


def _store(home):
    return DatasetStore(DataRoot(home), "s/train", FEATS, fps=20)


def test_stage_commit_append(tmp_path):
    root = DataRoot(tmp_path)
    with _store(tmp_path) as store, root.catalog() as cat:
        for seed in (0, 1):
            rec, frames, side = _episode(seed)
            store.stage(rec, frames, side)
        rec, _, side = _episode(2, success=False)
        store.stage(rec, None, side)  # a failed demo: record and sidecar only
        first = store.commit(cat)
        assert (first.stored_episodes, first.attempts, first.frames) == (2, 3, 2 * T)
        rec, frames, side = _episode(3)
        store.stage(rec, frames, side)
        second = store.commit(cat)
        rows = cat.episodes("s/train")
    assert second.stored_episodes == 3 and second.version != first.version
    assert [(r.seed, r.episode_index) for r in rows] == [(0, 0), (1, 1), (3, 2), (2, None)]
    ds = LeRobotDataset(store.repo_id, root=tmp_path / "datasets/s/train")
    assert ds.num_episodes == 3 and ds.num_frames == 3 * T
    assert float(ds[2 * T][F.ACTION][0]) == 3.0  # the appended episode's frames are its own
    for r in rows:
        assert sha256_file(tmp_path / r.sidecar_path) == r.sidecar_sha256
    versions = list((tmp_path / "datasets/.versions").iterdir())
    assert len(versions) == 1 and (tmp_path / "datasets/s/train").resolve() == versions[0]
    assert store.staged() == []


def test_a_merged_version_needs_no_catalog_and_is_invisible_until_installed(tmp_path):
    root = DataRoot(tmp_path)
    with _store(tmp_path) as store:
        for seed in (0, 1):
            store.stage(*_episode(seed))
        pending = store.prepare()  # the long merge: the catalog is not open, other processes may take it
        assert pending.tmp.is_dir() and pending.new_episodes == 2
        assert not (tmp_path / "datasets/s/train").exists() and len(store.staged()) == 2
        with root.catalog() as cat:
            assert cat.episodes("s/train") == []
            result = store.install(pending, cat)
            rows = cat.episodes("s/train")
    assert (result.stored_episodes, result.new_episodes) == (2, 2) and not pending.tmp.exists()
    assert [r.seed for r in rows] == [0, 1] and store.staged() == []
    assert LeRobotDataset(store.repo_id, root=tmp_path / "datasets/s/train").num_episodes == 2


def test_staged_episodes_survive_a_kill_and_debris_is_removed(tmp_path):
    with _store(tmp_path) as store:
        rec, frames, side = _episode(0)
        store.stage(rec, frames, side)
    # what a killed run leaves: a half-written staging folder, a version being merged (and its
    # merge groups), a version renamed into place whose link was not swapped yet
    (tmp_path / "staging/s/train/.tmp-deadbeef-123").mkdir()
    versions = tmp_path / "datasets/.versions"
    debris = [".tmp-s__train-20260101T000000-123456789", ".tmp-s__train-20260101T000000-123456789-merge0",
              "s__train-20260101T000001-000000001"]
    for name in debris:
        (versions / name).mkdir(parents=True)
    with _store(tmp_path) as store, DataRoot(tmp_path).catalog() as cat:
        assert [r.seed for _, r in store.staged()] == [0]
        assert not (tmp_path / "staging/s/train/.tmp-deadbeef-123").exists()
        assert not any((versions / name).exists() for name in debris)
        assert store.commit(cat).stored_episodes == 1


def test_debris_removal_keeps_a_dataset_whose_name_extends_this_one(tmp_path):
    """"s/train-2"'s versions also start "s__train-": opening "s/train" must not touch them."""
    with DatasetStore(DataRoot(tmp_path), "s/train-2", FEATS, fps=20) as other, DataRoot(tmp_path).catalog() as cat:
        rec, frames, side = _episode(0)
        other.stage(rec, frames, side)
        kept = other.commit(cat).version
    (tmp_path / "datasets/.versions/.tmp-s__train-2-20260101T000000-123456789").mkdir()
    with _store(tmp_path):
        pass
    assert (tmp_path / "datasets/.versions" / kept).is_dir()
    assert (tmp_path / "datasets/.versions/.tmp-s__train-2-20260101T000000-123456789").is_dir()
    ds = LeRobotDataset("artibench/s__train-2", root=tmp_path / "datasets/s/train-2")
    assert ds.num_episodes == 1


def test_manifest_is_the_source_of_truth(tmp_path):
    with _store(tmp_path) as store, DataRoot(tmp_path).catalog() as cat:
        rec, frames, side = _episode(0)
        store.stage(rec, frames, side)
        store.commit(cat)
        lines = (tmp_path / "datasets/s/train/artibench/episodes.jsonl").read_text().splitlines()
        assert [json.loads(x)["uid"] for x in lines] == [rec.uid]
        cat.query("DELETE FROM episodes")  # a catalog that lost its rows is rebuilt from the manifest
        cat.sync_dataset("s/train", "datasets/s/train", "v", store.manifest())
        assert [r.uid for r in cat.episodes("s/train")] == [rec.uid]


def test_one_writer_at_a_time(tmp_path, monkeypatch):
    monkeypatch.setattr(store_mod, "LOCK_WAIT_S", 0.5)  # the refusal comes after the wait
    with _store(tmp_path):
        with pytest.raises(RuntimeError, match="another process"):
            _store(tmp_path).__enter__()


def test_the_lock_is_not_inherited_by_forked_children(tmp_path, monkeypatch):
    """A child forked while a store is open (LeRobot's video encoders are) does not keep the dataset
    locked once its parent is gone: the lock is the writer process's own."""
    monkeypatch.setattr(store_mod, "LOCK_WAIT_S", 0.5)
    code = ("import os, sys, time; from pathlib import Path; from artibench.datasets.store import "
            "DatasetStore; from artibench.datasets.root import DataRoot\n"
            "s = DatasetStore(DataRoot(Path(sys.argv[1])), 's/train', {}, 20).__enter__(); "
            "pid = os.fork()\n"
            "if pid == 0: time.sleep(30); os._exit(0)\n"
            "print(pid, flush=True); time.sleep(30)")
    proc = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    child = int(proc.stdout.readline())
    try:
        with pytest.raises(RuntimeError, match="another process"):  # the writer is alive: busy
            _store(tmp_path).__enter__()
        proc.kill()
        proc.wait()
        os.kill(child, 0)  # the forked child still lives, with the lock file open ...
        with _store(tmp_path):  # ... and the dataset is free
            pass
    finally:
        proc.kill()
        os.kill(child, signal.SIGKILL)


def test_a_lock_released_within_the_wait_is_taken_and_a_held_one_is_refused(tmp_path, monkeypatch):
    """A writer that lets go of the lock within ``LOCK_WAIT_S`` (a just-killed job's last process)
    does not make the dataset busy; one that keeps holding it does, once the wait is over."""
    monkeypatch.setattr(store_mod, "LOCK_WAIT_S", 4.0)
    lock = DataRoot(tmp_path).staging_path("s/train") / ".lock"
    lock.parent.mkdir(parents=True)
    holder = ("import fcntl, sys, time; f = open(sys.argv[1], 'w'); fcntl.lockf(f, fcntl.LOCK_EX); "
              "print('held', flush=True); time.sleep(float(sys.argv[2]))")
    for hold_s, taken in ((1.0, True), (30.0, False)):
        proc = subprocess.Popen([sys.executable, "-c", holder, str(lock), str(hold_s)], stdout=subprocess.PIPE,
                                text=True)
        try:
            assert proc.stdout.readline().strip() == "held"
            start = time.monotonic()
            if taken:
                with _store(tmp_path):
                    waited = time.monotonic() - start
                assert 0.5 < waited < 4.0, f"waited {waited:.2f} s for a lock held 1 s"
            else:
                with pytest.raises(RuntimeError, match="being written by another process"):
                    _store(tmp_path).__enter__()
                assert time.monotonic() - start >= 4.0 and proc.poll() is None
        finally:
            proc.kill()
            proc.wait()


def test_dataset_names_are_validated():
    for bad in ("", "UPPER/x", "a/b/c", "../x", "a b"):
        with pytest.raises(ValueError, match="invalid dataset name"):
            validate_name(bad)
    assert validate_name("artibench-s/train") == "artibench-s/train"


def test_a_locked_store_pickles_without_its_lock(tmp_path):
    """What a writer process receives: the same dataset, which stages, without the lock."""
    import pickle

    with _store(tmp_path) as store:
        copy = pickle.loads(pickle.dumps(store))
        assert copy._lock_file is None and store._lock_file is not None
        rec, frames, side = _episode(0)
        copy.stage(rec, frames, side)
    assert [r.uid for _, r in _store(tmp_path).staged()] == [rec.uid]


def test_a_store_whose_features_differ_from_the_datasets_is_named_before_it_writes(tmp_path):
    root = DataRoot(tmp_path)
    with _store(tmp_path) as store, root.catalog() as cat:
        rec, frames, side = _episode(0)
        store.stage(rec, frames, side)
        store.commit(cat)
        store.require_features()  # the same features: nothing to say
    other = DatasetStore(root, "s/train", F.episode_features(["front"], SIZE, 2 * NPTS), fps=20)
    with pytest.raises(ValueError, match=rf"info.json holds 'observation.pointcloud' as float32 of shape "
                                         rf"\({NPTS * 6},\), this run writes float32 of shape \({2 * NPTS * 6},\); "
                                         rf".*--n-points {NPTS}\)"):
        other.require_features()
    # a staged episode (nothing committed yet) of another camera set is named by its own folder
    with DatasetStore(root, "s/fresh", FEATS, fps=20) as store:
        rec, frames, side = _episode(1)
        store.stage(rec, frames, side)
    staged = DatasetStore(root, "s/fresh", F.episode_features(["front", "wrist"], SIZE, NPTS), fps=20)
    with pytest.raises(ValueError, match=r"holds 'observation.images.wrist' as no such feature.*or remove "
                                         r".*staging/s/fresh/\w+ to discard that staged episode"):
        staged.require_features()


def test_a_data_root_takes_a_string_as_users_write_it(tmp_path):
    root = DataRoot(str(tmp_path))
    assert root.path == tmp_path and root.catalog_path == tmp_path / "catalog.duckdb"
    with root.catalog() as c:
        assert c.episodes() == []
