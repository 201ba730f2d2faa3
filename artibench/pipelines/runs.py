"""`artibench runs`: past pipeline runs from the catalog (`runs`, `runs show <id>`)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import tyro

from artibench.datasets.root import DataRoot, default_home
from artibench.pipelines import pipeline_log
from artibench.pipelines.eval_config import flat_run_config


@dataclass
class RunsConfig:
    """List pipeline runs, or show one in full."""

    action: tyro.conf.Positional[Literal["list", "show"]] = "list"
    run_id: tyro.conf.Positional[str | None] = None  # for `show`: a pipeline run id (a unique prefix works)
    limit: int = 20
    home: Path | None = None

    def __post_init__(self) -> None:
        if self.action == "show" and not self.run_id:
            raise ValueError("`artibench runs show` needs a pipeline run id (see `artibench runs`)")


def stored_run_config(root: DataRoot, run_id: str, kind: str) -> dict | None:
    """The stored config of catalog run ``run_id`` of ``kind`` as it ran, in the flat layout
    (``eval_config.flat_run_config``), or None where there is none (a run killed before its catalog
    row was written). What a ``--resume`` compares with ``settings_diff``."""
    with root.catalog(read_only=True) as catalog:
        record = catalog.run_record(run_id, kind)
    return flat_run_config(record[0]) if record else None


def settings_diff(stored: dict, now: dict, keys, defaults: dict) -> list[str]:
    """``"<key> (stored <v>, now <v>)"`` for each of ``keys`` where a stored run config and ``now``
    (a config as JSON, ``json.loads(json.dumps(asdict(cfg), default=str))``) differ; a key the stored
    run predates is compared at ``defaults[key]``. What a ``--resume`` names when it refuses."""
    def as_json(v):
        return json.loads(json.dumps(v, default=str))

    return [f"{k} (stored {stored.get(k, defaults[k])!r}, now {now[k]!r})" for k in keys
            if as_json(stored.get(k, defaults[k])) != now[k]]


def _root(cfg: RunsConfig) -> DataRoot:
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    if not root.catalog_path.is_file():
        raise FileNotFoundError(f"no catalog at {root.catalog_path}: no pipeline has run under {root.path}")
    with root.catalog():  # upgrades an older catalog's schema (the pipeline tables) before reading
        pass
    return root


def _headline(metrics: dict) -> str:
    return ", ".join(f"{k} {100 * v:.0f}%" for k, v in sorted(metrics.items()) if "success/" in k) or "—"


def list_runs(cfg: RunsConfig) -> str:
    with _root(cfg).catalog(read_only=True) as c:
        runs = pipeline_log.recent_runs(c, cfg.limit)
        lines = [f"{'run':<36} {'status':<9} {'ran':>3} {'cached':>6} {'seconds':>8}  headline"]
        for run in runs:
            stages = pipeline_log.stages_of(c, run.run_id)
            ran = sum(s.status in ("finished", "failed", "running") for s in stages)
            cached = sum(s.status == "cached" for s in stages)
            took = (run.finished_at - run.started_at).total_seconds() if run.finished_at else float("nan")
            results = next((s.metrics for s in stages if s.stage == "results"), {})
            lines.append(f"{run.run_id:<36} {run.status:<9} {ran:>3} {cached:>6} {took:>8.0f}  {_headline(results)}")
    if not runs:
        return "no pipeline runs yet: `artibench run <experiment.toml>`"
    return "\n".join(lines)


def show_run(cfg: RunsConfig) -> str:
    with _root(cfg).catalog(read_only=True) as c:
        hits = pipeline_log.runs_matching(c, cfg.run_id)
        if len(hits) != 1:
            known = [r.run_id for r in pipeline_log.recent_runs(c, 10)]
            raise KeyError(f"{'no' if not hits else len(hits)} pipeline run(s) match {cfg.run_id!r}; recent: {known}")
        run = hits[0]
        stages = pipeline_log.stages_of(c, run.run_id)
    out = [f"pipeline run {run.run_id} ({run.name}): {run.status}",
           f"experiment  {run.experiment_path}  (sha256 {run.experiment_sha256[:16]})",
           f"code        {run.code_version}  (source sha256 {run.source_hash[:16]})",
           f"started     {run.started_at}  finished {run.finished_at or '—'}", ""]
    for s in stages:
        deps = s.inputs.get("deps", {})
        out.append(f"{s.stage}  [{s.status}]  key {s.key[:16]}" + (f"  {s.seconds:.1f} s" if s.seconds else ""))
        out.append("  inputs   " + (", ".join(f"{d} {h[:12]}" for d, h in deps.items()) or "config only"))
        if s.output_ref:
            out.append(f"  output   {s.output_ref}  (sha256 {s.output_hash[:16]})")
        for k, v in s.outputs.items():
            if v:
                out.append(f"  {k:<8} " + (", ".join(v) if isinstance(v, list) else str(v)))
        if s.metrics:
            out.append("  metrics  " + ", ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                                                 for k, v in s.metrics.items()))
    return "\n".join(out)


def runs(cfg: RunsConfig) -> str:
    return show_run(cfg) if cfg.action == "show" else list_runs(cfg)
