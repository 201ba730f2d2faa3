"""The pipeline room's tables, ``pipeline_runs`` and ``pipeline_stages``: every statement on them.

``artibench run`` writes a run's row and one row per stage (``start_run``, ``record_stage``,
``finish_run``), finds a finished stage by its key to reuse it (``finished_stage``), and ``runs``,
``publish`` and ``doctor`` read them back through the other functions here. Each takes an open
``datasets.catalog.Catalog``; the catalog core owns the connection, the lock and the migrations
that create these tables.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from datetime import datetime


@dataclass(frozen=True)
class RunRow:
    run_id: str
    name: str
    experiment_path: str
    experiment_sha256: str
    source_hash: str
    code_version: str
    status: str
    started_at: datetime
    finished_at: datetime | None


@dataclass(frozen=True)
class StageRow:
    stage: str
    key: str
    inputs: dict
    status: str
    output_ref: str | None
    output_hash: str | None
    outputs: dict
    metrics: dict
    seconds: float | None


_RUN = ("run_id, name, experiment_path, experiment_sha256, source_hash, code_version, status, started_at, "
        "finished_at")
_STAGE = "stage, key, inputs, status, output_ref, output_hash, outputs, metrics, seconds"


def _stage(row) -> StageRow:
    stage, key, inputs, status, ref, digest, outputs, metrics, seconds = row
    return StageRow(stage, key, json.loads(inputs or "{}"), status, ref, digest, json.loads(outputs or "{}"),
                    json.loads(metrics or "{}"), seconds)


def start_run(catalog, run_id: str, name: str, experiment_path: str, experiment_sha256: str, source_hash: str,
              code_version: str) -> None:
    catalog.con.execute("INSERT INTO pipeline_runs VALUES (?, ?, ?, ?, ?, ?, 'running', now(), NULL)",
                        [run_id, name, experiment_path, experiment_sha256, source_hash, code_version])


def record_stage(catalog, run_id: str, stage: str, position: int, key: str, inputs: str, status: str,
                 output_ref: str | None = None, output_hash: str | None = None, outputs: dict | None = None,
                 metrics: dict | None = None, seconds: float | None = None) -> None:
    """Write (or rewrite) a stage's row; its start time is kept from its first row of this run."""
    catalog.con.execute(
        "INSERT OR REPLACE INTO pipeline_stages VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
        "coalesce((SELECT started_at FROM pipeline_stages WHERE run_id = ? AND stage = ?), now()), "
        "CASE WHEN ? = 'running' THEN NULL ELSE now() END, ?)",
        [run_id, stage, position, key, inputs, status, output_ref, output_hash,
         None if outputs is None else json.dumps(outputs), None if metrics is None else json.dumps(metrics),
         run_id, stage, status, seconds])


def finish_run(catalog, run_id: str, status: str) -> None:
    catalog.con.execute("UPDATE pipeline_runs SET status = ?, finished_at = now() WHERE run_id = ?", [status, run_id])


def finished_stage(catalog, key: str) -> StageRow | None:
    """The newest finished stage with ``key`` (any run), or None."""
    rows = catalog.query(f"SELECT {_STAGE} FROM pipeline_stages WHERE key = ? AND status = 'finished' "
                         "ORDER BY finished_at DESC LIMIT 1", [key])
    return _stage(rows[0]) if rows else None


def recent_runs(catalog, limit: int) -> list[RunRow]:
    return [RunRow(*r) for r in catalog.query(f"SELECT {_RUN} FROM pipeline_runs ORDER BY started_at DESC LIMIT ?",
                                              [limit])]


def runs_matching(catalog, prefix: str) -> list[RunRow]:
    """The runs whose id starts with ``prefix``."""
    return [RunRow(*r) for r in catalog.query(f"SELECT {_RUN} FROM pipeline_runs WHERE run_id LIKE ? || '%'",
                                              [prefix])]


def stages_of(catalog, run_id: str) -> list[StageRow]:
    """A run's stages in the order they run."""
    return [_stage(r) for r in catalog.query(f"SELECT {_STAGE} FROM pipeline_stages WHERE run_id = ? "
                                             "ORDER BY position", [run_id])]


def producing_stage(catalog, output_ref: str) -> tuple[str, StageRow] | None:
    """The (run id, stage) that last finished producing ``output_ref`` (a dataset name, a run), or None."""
    rows = catalog.query(f"SELECT run_id, {_STAGE} FROM pipeline_stages WHERE output_ref = ? AND status = 'finished' "
                         "ORDER BY finished_at DESC LIMIT 1", [output_ref])
    return (rows[0][0], _stage(rows[0][1:])) if rows else None
