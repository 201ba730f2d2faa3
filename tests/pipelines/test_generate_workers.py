"""`generate --workers N`: shards simulated in spawned worker processes, merged into the same dataset."""

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from artibench.datasets.root import DataRoot, read_manifest
from artibench.pipelines.executor import (
    EPISODES_PER_WORKER,
    WORKER_MEMORY_GIB,
    auto_workers,
    chunked,
    default_workers,
    resolve_workers,
)
from artibench.pipelines.generate import GenerateConfig, generate
from tests.conftest import N_POINTS

NAME = "quickstart/open_drawer"


def _data(home):
    d = DataRoot(home).dataset_path(NAME).resolve()
    table = pq.read_table(next((d / "data").rglob("*.parquet"))).to_pydict()
    return read_manifest(d), table


def test_two_workers_write_the_same_dataset_as_one(tmp_path):
    one = generate(GenerateConfig(episodes=3, home=tmp_path / "one", n_points=N_POINTS, progress=False))
    two = generate(GenerateConfig(episodes=3, workers=2, home=tmp_path / "two", n_points=N_POINTS, progress=False))
    assert (one.attempted, one.stored_episodes, one.frames) == (two.attempted, two.stored_episodes, two.frames)
    (ra, ta), (rb, tb) = _data(tmp_path / "one"), _data(tmp_path / "two")
    assert [(r.uid, r.episode_index, r.frames, r.success, r.sidecar_sha256 != "") for r in ra] == \
           [(r.uid, r.episode_index, r.frames, r.success, r.sidecar_sha256 != "") for r in rb]
    assert ta.keys() == tb.keys()
    # one worker stages through a writer process, which samples the clouds there (``stage_writer``);
    # two stage in line: the clouds are the same bits
    for key in ("episode_index", "frame_index", "index", "observation.state", "action", "next.success",
                "observation.pointcloud"):
        np.testing.assert_array_equal(np.asarray(ta[key], dtype=float), np.asarray(tb[key], dtype=float), err_msg=key)
    for home in (tmp_path / "one", tmp_path / "two"):
        with DataRoot(home).catalog(read_only=True) as c:
            assert [r.uid for r in c.episodes(NAME)] == [r.uid for r in ra]


def test_chunks_are_consecutive_runs_of_one_variation():
    jobs = [("a", 1), ("a", 2), ("a", 3), ("b", 4), ("a", 5)]
    assert chunked(jobs, key=lambda j: j[0], size=2) == [[("a", 1), ("a", 2)], [("a", 3)], [("b", 4)], [("a", 5)]]


def test_the_automatic_worker_count_pays_back_start_up_and_fits_in_memory():
    assert GenerateConfig().workers is None  # automatic unless given
    plenty = 64.0
    assert auto_workers(1, cores=2, memory_gib=plenty) == 1
    assert auto_workers(2 * EPISODES_PER_WORKER - 1, cores=2, memory_gib=plenty) == 1
    assert auto_workers(2 * EPISODES_PER_WORKER, cores=2, memory_gib=plenty) == 2
    assert auto_workers(600, cores=2, memory_gib=plenty) == 2  # never more than the cores
    assert auto_workers(600, cores=16, memory_gib=3 * WORKER_MEMORY_GIB + 0.1) == 3  # nor than memory holds
    assert auto_workers(600, cores=16, memory_gib=0.5) == 1  # at least one
    assert auto_workers(0, cores=8, memory_gib=plenty) == 1
    assert 1 <= auto_workers(100) <= os.cpu_count()  # this machine's cores and memory


def test_on_a_ray_cluster_the_automatic_count_is_the_clusters():
    """A real Ray head with 5 CPUs and memory for 3 workers, not this machine's cores and memory."""
    with _ray_head(cpus=5, memory_gib=3 * WORKER_MEMORY_GIB + 0.1) as address:
        assert resolve_workers(None, 600, "ray", address) == 3  # its memory bounds it
        assert resolve_workers(None, 8, "ray", address) == 2  # one per 4 episodes
        assert resolve_workers(0, 600, "ray", address) == 5  # 0: one per core, the cluster's
        assert resolve_workers(7, 600, "ray", address) == 7  # as given
    import ray

    assert not ray.is_initialized()  # each question disconnected again
    assert resolve_workers(0, 600) == default_workers() != 5  # locally: this machine's cores


@contextlib.contextmanager
def _ray_head(cpus: int, memory_gib: float):
    """``ray start --head --block`` in its own session and temp dir; stopped (its reaper with it) on exit.
    Not ``ray stop``: that would stop every Ray of this user on the machine."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    temp = tempfile.mkdtemp(prefix="ray", dir="/tmp")  # short: Ray's socket paths live under it
    log = Path(temp) / "start.log"
    ray_cli = str(Path(sys.executable).parent / "ray")
    # Ray 2.61 starts a head with token authentication on and refuses to make the token itself; this
    # makes ~/.ray/auth_token where it is missing (what a local ``ray.init`` does) and keeps one that
    # is there, so the head and this process's client read the same token
    subprocess.run([ray_cli, "get-auth-token", "--generate"], check=True, capture_output=True, timeout=120)
    cmd = [ray_cli, "start", "--head", "--block", f"--port={port}",
           f"--num-cpus={cpus}", f"--memory={int(memory_gib * 2**30)}", "--object-store-memory=100000000",
           "--include-dashboard=false", "--disable-usage-stats", f"--temp-dir={temp}"]
    with open(log, "w") as out:
        head = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.time() + 120
        while "Ray runtime started" not in log.read_text():
            assert head.poll() is None and time.time() < deadline, log.read_text()[-2000:]
            time.sleep(0.5)
        yield f"127.0.0.1:{port}"
    finally:
        with contextlib.suppress(ProcessLookupError):  # a head that failed to start is gone already
            os.killpg(head.pid, signal.SIGTERM)
        head.wait(60)
        shutil.rmtree(temp, ignore_errors=True)


def test_bad_worker_settings_are_named():
    with pytest.raises(ValueError, match="workers must be >= 0"):
        GenerateConfig(workers=-1)
    with pytest.raises(ValueError, match="executor 'dask' is not one of"):
        GenerateConfig(executor="dask")


def test_the_ray_executor_writes_the_same_dataset(tmp_path):
    """Ray in local mode with 2 workers (a private Ray started and stopped by the run)."""
    one = generate(GenerateConfig(episodes=2, home=tmp_path / "one", n_points=N_POINTS, progress=False))
    ray = generate(GenerateConfig(episodes=2, workers=2, executor="ray", home=tmp_path / "ray", n_points=N_POINTS,
                                  progress=False))
    assert (one.stored_episodes, one.frames) == (ray.stored_episodes, ray.frames)
    (ra, ta), (rb, tb) = _data(tmp_path / "one"), _data(tmp_path / "ray")
    assert [(r.uid, r.episode_index, r.frames) for r in ra] == [(r.uid, r.episode_index, r.frames) for r in rb]
    np.testing.assert_allclose(np.asarray(ta["action"]), np.asarray(tb["action"]))


def _children(pid: int) -> list[int]:
    """Live (not zombie) processes whose parent is ``pid``, from /proc."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z" and int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def test_workers_die_with_a_killed_job_and_stage_nothing_after_it(tmp_path):
    home = tmp_path / "h"
    cmd = [sys.executable, "-m", "artibench.cli", "generate", "--episodes", "4", "--workers", "2", "--home", str(home),
           "--n-points", str(N_POINTS), "--no-progress"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline, workers = time.monotonic() + 120, []
        while len(workers) < 2 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.5)
            workers = [c for c in _children(proc.pid) if "multiprocessing.spawn" in _cmdline(c)]
        assert len(workers) == 2, "the job never started its two workers"
        time.sleep(3.0)  # the workers are importing or simulating their first chunk
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    deadline = time.monotonic() + 10
    while any(_cmdline(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [w for w in workers if _cmdline(w)], "a worker outlived the killed job"
    staging = home / "staging" / "quickstart" / "open_drawer"
    staged = sorted(staging.glob("*")) if staging.is_dir() else []
    time.sleep(3.0)
    assert (sorted(staging.glob("*")) if staging.is_dir() else []) == staged  # nothing staged after the kill
