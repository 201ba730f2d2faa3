"""The catalog: one DuckDB file (``catalog.duckdb``) indexing every episode, run and dataset.

The catalog is an index, not the only copy: each dataset's manifest is the source of truth for
its episodes, and ``sync_dataset`` replaces a dataset's rows from its manifest in one transaction
(idempotent, so a run killed between writing a dataset and indexing it is healed by the next).

DuckDB lets one process open the file read-write, or several read-only, never both at once. So
jobs hold the catalog only around their short transactions (a run's start, its commit, its
memory appends), never while they simulate, and opening waits (``wait_s``, default
``ARTIBENCH_CATALOG_WAIT`` or 60 s) while another process holds the lock: a reader in another
terminal sees the catalog as of the last commit, never a half-written one.
Schema changes are numbered migrations (``migrations.py``) recorded in ``schema_version``.

This module is the catalog's core (connection, lock, migrations) and the datasets room's own
tables (``episodes``, ``datasets``, ``runs``). The other rooms' statements live in their rooms:
``memory_store.bank``/``resident``/``hnsw``/``revision`` (the memory), ``pipelines.pipeline_log``
(pipeline runs) and ``pipelines.publications``. All tables' DDL stays here, in one numbered history,
because views cross rooms (``memory_growth`` joins the memory with its episodes) and one schema
version is what lets a read-only opener refuse an outdated catalog.
"""

from __future__ import annotations

import itertools
import json
import os
import time
from collections.abc import Iterable
from pathlib import Path

import duckdb

from artibench.datasets.episode import COLUMNS, EpisodeRecord
from artibench.datasets.migrations import MIGRATIONS, SCHEMA_VERSION

# a number per opened handle (``memory_store.revision`` tells a snapshot's handle by it)
_HANDLES = itertools.count()


def _wait_seconds(wait_s: float | None) -> float:
    if wait_s is not None:
        return float(wait_s)
    raw = os.environ.get("ARTIBENCH_CATALOG_WAIT", "60")
    try:
        value = float(raw)
    except ValueError:
        raise CatalogError(f"ARTIBENCH_CATALOG_WAIT must be a number of seconds, got {raw!r}") from None
    if value < 0:
        raise CatalogError(f"ARTIBENCH_CATALOG_WAIT must be >= 0, got {raw!r}")
    return value


class CatalogError(RuntimeError):
    """The catalog cannot be opened or upgraded; the message names the file."""


class Catalog:
    """A handle on ``catalog.duckdb``. Use as a context manager.

    Args:
        path: the DuckDB file (created, with the current schema, if missing and not read-only).
        read_only: open without write access (many readers may do so at once).
        wait_s: how long to wait while another process holds the file's lock (None: the
            ``ARTIBENCH_CATALOG_WAIT`` environment variable, else 60 s).
    """

    def __init__(self, path: Path, read_only: bool = False, wait_s: float | None = None):
        self.path = Path(path)
        self.key = str(self.path.resolve())
        self.handle = next(_HANDLES)
        if read_only and not self.path.exists():
            raise CatalogError(f"catalog not found: {self.path}")
        self.con = self._connect(read_only, _wait_seconds(wait_s))
        if not read_only:
            self._migrate()
        elif self.schema_version() != SCHEMA_VERSION:
            raise CatalogError(
                f"catalog {self.path} has schema version {self.schema_version()}, this code expects "
                f"{SCHEMA_VERSION}: open it once read-write to upgrade it"
            )

    def _connect(self, read_only: bool, wait_s: float) -> duckdb.DuckDBPyConnection:
        deadline, pause = time.monotonic() + wait_s, 0.02
        while True:
            try:
                return duckdb.connect(str(self.path), read_only=read_only)
            except duckdb.IOException as exc:
                if "Could not set lock" not in str(exc):
                    raise CatalogError(f"cannot open catalog {self.path}: {exc}") from exc
                if time.monotonic() >= deadline:
                    raise CatalogError(f"cannot open catalog {self.path}: another process held it for more than "
                                       f"{wait_s:g} s (ARTIBENCH_CATALOG_WAIT): {exc}") from exc
                time.sleep(pause)
                pause = min(pause * 2, 0.25)
            except duckdb.Error as exc:
                raise CatalogError(f"cannot open catalog {self.path}: {exc}") from exc

    def __enter__(self) -> Catalog:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self.con.close()

    # ------------------------------------------------------------------ schema
    def schema_version(self) -> int:
        exists = self.con.execute(
            "SELECT count(*) FROM information_schema.tables WHERE table_name = 'schema_version'"
        ).fetchone()[0]
        if not exists:
            return 0
        return int(self.con.execute("SELECT coalesce(max(version), 0) FROM schema_version").fetchone()[0])

    def _migrate(self) -> None:
        current = self.schema_version()
        if current > SCHEMA_VERSION:
            raise CatalogError(
                f"catalog {self.path} has schema version {current}, newer than this code's "
                f"{SCHEMA_VERSION}: upgrade artibench"
            )
        if current == SCHEMA_VERSION:
            return
        self.con.execute("BEGIN TRANSACTION")
        try:
            self.con.execute(
                "CREATE TABLE IF NOT EXISTS schema_version (version INTEGER, applied_at TIMESTAMP)"
            )
            for version in range(current, SCHEMA_VERSION):
                self.con.execute(MIGRATIONS[version])
                self.con.execute("INSERT INTO schema_version VALUES (?, now())", [version + 1])
            self.con.execute("COMMIT")
        except duckdb.Error as exc:
            self.con.execute("ROLLBACK")
            raise CatalogError(f"cannot upgrade catalog {self.path} from version {current}: {exc}") from exc

    # ------------------------------------------------------------------ runs
    def start_run(self, run_id: str, kind: str, config_json: str, path: str = "") -> None:
        """Record a run as started (its config is stored as given; ``path`` is its output folder)."""
        self.con.execute("INSERT OR REPLACE INTO runs (run_id, kind, config, status, started_at, finished_at, path, "
                         "metrics) VALUES (?, ?, ?, 'running', now(), NULL, ?, '{}')",
                         [run_id, kind, config_json, path])

    def finish_run(self, run_id: str, status: str, metrics: dict | None = None) -> None:
        """Mark a run finished with ``status`` (finished | failed | killed) and its headline ``metrics``."""
        self.con.execute("UPDATE runs SET status = ?, finished_at = now(), metrics = ? WHERE run_id = ?",
                         [status, json.dumps(metrics or {}), run_id])

    def run_record(self, run_id: str, kind: str) -> tuple[dict, str, dict] | None:
        """A run's (config, status, metrics), or None when no run of ``kind`` has that id."""
        rows = self.query("SELECT config, status, metrics FROM runs WHERE run_id = ? AND kind = ?", [run_id, kind])
        return (json.loads(rows[0][0]), rows[0][1], json.loads(rows[0][2] or "{}")) if rows else None

    def runs_of(self, kind: str) -> list[tuple[str, dict, str]]:
        """(run id, config, status) of every run of ``kind``, in the order they started."""
        return [(r, json.loads(c), st) for r, c, st in self.query(
            "SELECT run_id, config, status FROM runs WHERE kind = ? ORDER BY started_at", [kind])]

    def run_configs(self, run_ids: list[str]) -> list[tuple[str, dict]]:
        """(run id, config) of those of ``run_ids`` that are stored, in the order they started."""
        if not run_ids:
            return []
        rows = self.query(f"SELECT run_id, config FROM runs WHERE run_id IN ({', '.join('?' * len(run_ids))}) "
                          "ORDER BY started_at", list(run_ids))
        return [(r, json.loads(c)) for r, c in rows]

    # ------------------------------------------------------------------ episodes
    def sync_dataset(self, name: str, path: str, version: str, records: Iterable[EpisodeRecord]) -> int:
        """Make the catalog's rows for dataset ``name`` exactly ``records``, atomically.

        Returns:
            The number of episode rows written.
        """
        rows = [r.to_dict() for r in records]
        placeholders = ", ".join("?" for _ in COLUMNS)
        self.con.execute("BEGIN TRANSACTION")
        try:
            self.con.execute("DELETE FROM episodes WHERE dataset = ?", [name])
            if rows:
                self.con.executemany(
                    f"INSERT INTO episodes ({', '.join(COLUMNS)}) VALUES ({placeholders})",
                    [[row[c] for c in COLUMNS] for row in rows],
                )
            stored = [r for r in rows if r["episode_index"] is not None]
            self.con.execute(
                "INSERT OR REPLACE INTO datasets VALUES (?, ?, ?, ?, ?, now())",
                [name, path, version, len(stored), sum(r["frames"] for r in stored)],
            )
            self.con.execute("COMMIT")
        except duckdb.Error:
            self.con.execute("ROLLBACK")
            raise
        return len(rows)

    def episodes(self, dataset: str | None = None) -> list[EpisodeRecord]:
        """Episode records, ordered by dataset then episode index (unstored last), then seed."""
        sql = f"SELECT {', '.join(COLUMNS)} FROM episodes"
        args: list = []
        if dataset is not None:
            sql += " WHERE dataset = ?"
            args.append(dataset)
        sql += " ORDER BY dataset, episode_index NULLS LAST, seed"
        out = []
        for row in self.con.execute(sql, args).fetchall():
            d = dict(zip(COLUMNS, row, strict=True))
            d["created_at"] = d["created_at"].isoformat()
            out.append(EpisodeRecord.from_dict(d))
        return out

    def dataset_names(self) -> list[str]:
        return [n for (n,) in self.query("SELECT name FROM datasets ORDER BY name")]

    def episode_runs(self) -> list[str]:
        """The runs that stored episodes, sorted."""
        return [r for (r,) in self.query("SELECT DISTINCT run_id FROM episodes ORDER BY run_id")]

    def run_failures(self, run_id: str, level: str | None = None, task: str | None = None) -> tuple[int, list[str]]:
        """(episodes of the run, the uids of its failures ordered by level, task and seed), optionally of one
        level and task."""
        where, args = ["run_id = ?"], [run_id]
        for col, val in (("level", level), ("task", task)):
            if val is not None:
                where.append(f"{col} = ?")
                args.append(val)
        cond = " AND ".join(where)
        (total,) = self.query(f"SELECT count(*) FROM episodes WHERE {cond}", args)[0]
        return total, [u for (u,) in self.query(f"SELECT uid FROM failures WHERE {cond} ORDER BY level, task, seed",
                                                args)]

    def episode(self, uid: str) -> EpisodeRecord:
        """One episode by uid (a unique prefix of at least 6 characters also works).

        Raises:
            KeyError: naming the uid, when no (or more than one) episode matches.
        """
        hits = [r for r in self.episodes() if r.uid == uid or (len(uid) >= 6 and r.uid.startswith(uid))]
        if len(hits) != 1:
            what = "no episode" if not hits else f"{len(hits)} episodes"
            raise KeyError(f"{what} with uid {uid!r} in catalog {self.path}")
        return hits[0]

    def confine_to(self, directories: list[Path]) -> None:
        """Let this connection read files only under ``directories``, for good: DuckDB's own sandbox
        (``allowed_directories``, then ``enable_external_access = false``, then ``lock_configuration``;
        DuckDB refuses the other order). Writes inside those folders would still work, so a caller
        that runs a user's SQL also lets only queries through (``pipelines.memory.memory_sql``)."""
        dirs = ", ".join("'" + str(Path(d).resolve()).replace("'", "''") + "/'" for d in directories)
        self.con.execute(f"SET allowed_directories = [{dirs}]")
        self.con.execute("SET enable_external_access = false")
        self.con.execute("SET lock_configuration = true")

    def query(self, sql: str, params: list | None = None) -> list[tuple]:
        """Run SQL and return all rows."""
        return self.con.execute(sql, params or []).fetchall()
