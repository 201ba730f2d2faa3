"""Write-behind staging (``pipelines/stage_writer``): the same staged episode as staging in line,
errors raised to the caller with nothing staged, and a writer that dies with its parent."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pyarrow.parquet as pq
import pytest

from artibench.datasets import features as F
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.root import DataRoot
from artibench.datasets.store import DatasetStore
from artibench.envs.recorder import RecordedEpisode, RecorderConfig, sample_cloud
from artibench.pipelines.stage_writer import StageWriter, finish_and_stage
from tests.datasets.test_store import FEATS, NPTS, T, _episode

CFG = RecorderConfig(n_points=NPTS, defer_clouds=True)


def _deferred(seed: int, frames_ok: bool = True) -> tuple[EpisodeRecord, RecordedEpisode]:
    """A recorded episode as ``defer_clouds`` leaves it: projected points per frame, no cloud yet."""
    record, frames, sidecar = _episode(seed)
    rng = np.random.default_rng(seed)
    del frames[F.OBS_POINTCLOUD]
    if not frames_ok:
        frames[F.ACTION] = frames[F.ACTION][:, :5]
    raw = [(rng.random((200 + 10 * t, 3), dtype=np.float32), rng.random((200 + 10 * t, 3), dtype=np.float32))
           for t in range(T)]
    return record, RecordedEpisode(frames, sidecar, True, None, None, raw_clouds=raw)


def _store(home) -> DatasetStore:
    return DatasetStore(DataRoot(home), "s/train", FEATS, fps=20)


def _staged(home, uid: str) -> tuple[dict, np.ndarray]:
    d = _store(home).staging / uid
    cloud = pq.read_table(next((d / "lerobot" / "data").rglob("*.parquet"))).column(F.OBS_POINTCLOUD).to_pylist()
    return json.loads((d / "record.json").read_text()), np.asarray(cloud, dtype=np.float32)


def test_the_writer_stages_what_staging_in_line_stages(tmp_path):
    writer = StageWriter()
    try:
        for seed in (0, 1):
            rec, ep = _deferred(seed)
            writer.submit(_store(tmp_path / "behind"), rec, ep, True, CFG)
        writer.drain()
    finally:
        writer.close()
    for seed in (0, 1):
        rec, ep = _deferred(seed)
        finish_and_stage(_store(tmp_path / "inline"), rec, ep, True, CFG)
        # the clouds were sampled from the projected points, as recording without deferral does
        want = np.stack([sample_cloud(p, c, CFG).ravel() for p, c in _deferred(seed)[1].raw_clouds])
        np.testing.assert_array_equal(ep.frames[F.OBS_POINTCLOUD], want)
        a, cloud_a = _staged(tmp_path / "behind", rec.uid)
        b, cloud_b = _staged(tmp_path / "inline", rec.uid)
        assert a == b and a["sidecar_sha256"]
        np.testing.assert_array_equal(cloud_a, cloud_b)
        np.testing.assert_array_equal(cloud_a, want)


def test_a_staging_error_reaches_the_caller_and_stages_nothing(tmp_path):
    rec_bad, ep_bad = _deferred(0, frames_ok=False)  # an action of 5 values where the features say 8
    rec_ok, ep_ok = _deferred(1)
    writer = StageWriter()
    try:
        writer.submit(_store(tmp_path), rec_bad, ep_bad, True, CFG)
        writer.submit(_store(tmp_path), rec_ok, ep_ok, True, CFG)
        with pytest.raises(Exception, match="action"):
            writer.drain()
        writer.drain()  # raised once; the queue is empty now
    finally:
        writer.close()
    staging = _store(tmp_path).staging
    assert not (staging / rec_bad.uid).exists()
    assert (staging / rec_ok.uid / "record.json").is_file()  # the episode after it was still staged
    with pytest.raises(ValueError, match="max_pending"):
        StageWriter(max_pending=0)


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def test_the_writer_dies_with_the_process_that_started_it():
    code = ("from artibench.pipelines.stage_writer import StageWriter; import time; "
            "w = StageWriter(); print(w.start(), flush=True); time.sleep(120)")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        pid = int(proc.stdout.readline())
        assert pid != proc.pid and _alive(pid)
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    deadline = time.monotonic() + 10
    while _alive(pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _alive(pid), f"writer {pid} outlived its parent"


def _start_background_writer() -> int:
    from artibench.pipelines.stage_writer import background_writer

    return background_writer().start()


def test_a_multiprocessing_child_with_a_writer_exits():
    """A child joins its children at exit; the writer is one, so it must be stopped before that."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    pool = ProcessPoolExecutor(1, mp_context=mp.get_context("spawn"))
    pid = pool.submit(_start_background_writer).result(timeout=120)
    child = next(iter(pool._processes.values()))
    pool.shutdown(wait=False)  # sends the child home; it must not then wait on its writer for ever
    child.join(timeout=60)
    try:
        assert child.exitcode is not None, "the pool's process did not exit"
        deadline = time.monotonic() + 10
        while _alive(pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not _alive(pid)
    finally:
        for p in (child.pid, pid):
            if _alive(p):
                os.kill(p, signal.SIGKILL)
