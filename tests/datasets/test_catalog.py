import subprocess
import sys
import textwrap
from pathlib import Path

import duckdb
import pytest

from artibench.datasets.catalog import SCHEMA_VERSION, Catalog, CatalogError
from artibench.datasets.episode import EpisodeRecord, episode_uid


def _record(seed: int, dataset="s/train", index=0) -> EpisodeRecord:
    return EpisodeRecord(
        uid=episode_uid("E-v1", "v", seed, "demo"), dataset=dataset, task="open_drawer", instruction="open it",
        variation="v", level="L0", seed=seed, env_id="E-v1", env_kwargs="{}", source="demo", run_id="r",
        success=True, failure_reason=None, failed_step=None, predicate="prismatic_open@1", frames=10, fps=20,
        sidecar_path=f"datasets/{dataset}/sidecars/{seed}.mcap", sidecar_sha256="0" * 64,
        created_at="2026-01-01T00:00:00+00:00", episode_index=index,
    )


def test_new_catalog_has_the_current_schema(tmp_path):
    with Catalog(tmp_path / "c.duckdb") as c:
        assert c.schema_version() == SCHEMA_VERSION
        tables = {r[0] for r in c.query("SELECT table_name FROM information_schema.tables")}
    assert {"episodes", "datasets", "runs", "schema_version"} <= tables


def test_sync_replaces_a_datasets_rows_idempotently(tmp_path):
    with Catalog(tmp_path / "c.duckdb") as c:
        c.sync_dataset("s/train", "datasets/s/train", "v1", [_record(0, index=0), _record(1, index=1)])
        c.sync_dataset("s/other", "datasets/s/other", "v1", [_record(5, "s/other")])
        c.sync_dataset("s/train", "datasets/s/train", "v2", [_record(0, index=0), _record(1, index=1)])
        assert [r.seed for r in c.episodes("s/train")] == [0, 1]
        c.sync_dataset("s/train", "datasets/s/train", "v3", [_record(1, index=0)])
        assert [r.seed for r in c.episodes("s/train")] == [1]
        assert [r.seed for r in c.episodes("s/other")] == [5]
        assert c.query("SELECT episodes, frames, version FROM datasets WHERE name='s/train'") == [(1, 10, "v3")]


def test_episode_lookup_by_uid_and_prefix(tmp_path):
    rec = _record(3)
    with Catalog(tmp_path / "c.duckdb") as c:
        c.sync_dataset("s/train", "p", "v", [rec])
        assert c.episode(rec.uid).seed == 3
        assert c.episode(rec.uid[:8]).seed == 3
        with pytest.raises(KeyError, match="no episode with uid 'zzzzzz'"):
            c.episode("zzzzzz")


def test_read_only_refuses_writes(tmp_path):
    Catalog(tmp_path / "c.duckdb").close()
    with Catalog(tmp_path / "c.duckdb", read_only=True) as c:
        with pytest.raises(duckdb.Error):
            c.query("DELETE FROM episodes")
    with pytest.raises(CatalogError, match="catalog not found"):
        Catalog(tmp_path / "missing.duckdb", read_only=True)


def test_newer_schema_is_refused_with_a_clear_message(tmp_path):
    Catalog(tmp_path / "c.duckdb").close()
    con = duckdb.connect(str(tmp_path / "c.duckdb"))
    con.execute("INSERT INTO schema_version VALUES (99, now())")
    con.close()
    with pytest.raises(CatalogError, match="schema version 99"):
        Catalog(tmp_path / "c.duckdb")


def test_record_validation_names_the_field():
    with pytest.raises(ValueError, match="level"):
        EpisodeRecord(**{**_record(0).to_dict(), "level": "L9"})
    with pytest.raises(ValueError, match="source"):
        EpisodeRecord(**{**_record(0).to_dict(), "source": "dream"})


def _writer(path, n: int) -> subprocess.Popen:
    """A process appending ``n`` memory entries, opening the catalog for each (as jobs do)."""
    script = textwrap.dedent(f"""
        import time
        from artibench.datasets.catalog import Catalog
        from artibench.memory_store.bank import MemoryBank
        from tests.memory_store.test_bank import _entry
        print("ready", flush=True)
        for i in range({n}):
            with Catalog({str(path)!r}, wait_s=30) as c:
                MemoryBank(c).insert(_entry(f"u{{i:03d}}", [1.0, i]))
            time.sleep(0.1)  # the lock is free most of the time, as between a job's commits
    """)
    return subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                            cwd=Path(__file__).parents[2])


def test_a_reader_in_another_process_waits_and_sees_only_committed_states(tmp_path):
    path = tmp_path / "c.duckdb"
    Catalog(path).close()
    proc = _writer(path, 15)
    assert proc.stdout.readline().strip() == "ready"
    counts = []
    while proc.poll() is None:
        with Catalog(path, read_only=True, wait_s=30) as c:
            n, bad = c.query("SELECT count(*), count(*) FILTER (WHERE len(embedding) <> 2) FROM affordance_memory")[0]
        counts.append(n)
        assert bad == 0  # never a half-written row
    assert proc.returncode == 0
    with Catalog(path, read_only=True) as c:
        counts.append(c.query("SELECT count(*) FROM affordance_memory")[0][0])
    assert counts == sorted(counts) and counts[-1] == 15  # states only move forward
    assert len(set(counts)) >= 3  # the reads interleaved with the writes


def test_waiting_for_a_held_catalog_is_bounded_and_named(tmp_path):
    path = tmp_path / "c.duckdb"
    Catalog(path).close()
    holder = subprocess.Popen([sys.executable, "-c", f"import duckdb, time; c = duckdb.connect({str(path)!r}); "
                               "print('held', flush=True); time.sleep(30)"], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(CatalogError, match=r"another process held it for more than 0.3 s.*PID"):
            Catalog(path, read_only=True, wait_s=0.3)
    finally:
        holder.kill()
        holder.wait()
    with Catalog(path, read_only=True, wait_s=5) as c:  # released: opens at once
        assert c.schema_version() == SCHEMA_VERSION


def test_a_bad_wait_setting_is_named(tmp_path, monkeypatch):
    monkeypatch.setenv("ARTIBENCH_CATALOG_WAIT", "soon")
    with pytest.raises(CatalogError, match="ARTIBENCH_CATALOG_WAIT.*'soon'"):
        Catalog(tmp_path / "c.duckdb")
    assert not (tmp_path / "c.duckdb").exists()


def test_a_sync_killed_inside_its_transaction_keeps_the_committed_rows(tmp_path):
    """SIGKILL after ``sync_dataset`` deleted a dataset's rows and began inserting the new ones:
    the catalog reopens with the last committed rows, none of the new ones."""
    path = tmp_path / "c.duckdb"
    with Catalog(path) as c:
        c.sync_dataset("s/train", "datasets/s/train", "v1", [_record(s, index=s) for s in range(3)])
    script = textwrap.dedent(f"""
        import os
        from artibench.datasets.catalog import Catalog
        from tests.datasets.test_catalog import _record

        class Dies(dict):  # a row that kills the process when the insert reads its third column
            def __getitem__(self, key):
                if key == "task":
                    os.kill(os.getpid(), 9)
                return super().__getitem__(key)

        class Record:
            def __init__(self, r):
                self.r = r
            def to_dict(self):
                return Dies(self.r.to_dict())

        cat = Catalog({str(path)!r})
        cat.sync_dataset("s/train", "datasets/s/train", "v2", [Record(_record(s, index=s - 7)) for s in (7, 8)])
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, cwd=Path(__file__).parents[2])
    assert proc.returncode == -9, proc.stderr.decode()[-2000:]
    with Catalog(path, read_only=True) as c:
        assert [r.seed for r in c.episodes("s/train")] == [0, 1, 2]
        assert c.query("SELECT episodes, version FROM datasets WHERE name = 's/train'") == [(3, "v1")]


def test_the_run_and_episode_queries_other_rooms_use(tmp_path):
    from dataclasses import replace

    with Catalog(tmp_path / "c.duckdb") as c:
        c.start_run("a", "eval", '{"agent": "expert"}')
        c.start_run("b", "train", '{"steps": 3}')
        c.finish_run("a", "finished", {"not_simulated": ["x"]})
        failed = replace(_record(1, index=1), success=False, failure_reason="budget_exhausted")
        c.sync_dataset("s/train", "datasets/s/train", "v1", [_record(0), failed])
        assert c.run_record("a", "eval") == ({"agent": "expert"}, "finished", {"not_simulated": ["x"]})
        assert c.run_record("a", "train") is None
        assert c.runs_of("train") == [("b", {"steps": 3}, "running")]
        assert c.run_configs(["b", "a", "zzz"]) == [("a", {"agent": "expert"}), ("b", {"steps": 3})]
        assert c.dataset_names() == ["s/train"] and c.episode_runs() == ["r"]
        assert c.run_failures("r") == (2, [failed.uid]) and c.run_failures("r", level="L1") == (0, [])
