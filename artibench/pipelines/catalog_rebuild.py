"""`artibench doctor --rebuild-catalog`: a lost or damaged catalog rebuilt from the files.

The catalog is an index; the truth is on disk. A new catalog is built under a temporary name from:

  episodes  every dataset's manifest (``datasets/<name>/artibench/episodes.jsonl``);
  runs      every run folder's stored config (``runs/<id>/eval_config.json``, ``train_config.json``),
            with status ``recovered`` (the run's end state and metrics were only in the catalog);
  memory    the affordance-memory entries of every verified success that should have one
            (``doctor.memory_expected``), embedded again from its sidecar by the default embedder.

It then replaces the catalog in one rename; a catalog that was there is kept beside it as
``catalog.duckdb.replaced-<UTC time>``, so nothing is lost. What cannot be recovered — generation and
rollout runs (they store no config file), publications, pipeline lineage, entries made by another
embedder — is listed in the report. A pipeline run afterwards finds no finished stage and runs them
again; their outputs are named by their keys, so generation and evaluation resume their episodes.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

from artibench.datasets.catalog import Catalog
from artibench.datasets.root import DataRoot, read_manifest
from artibench.memory_store.bank import ingest
from artibench.memory_store.embedders import DEFAULT_EMBEDDER, make_embedder

#: run folders' config files → the run kind they record
RUN_CONFIGS = {"eval_config.json": "eval", "train_config.json": "train"}


@dataclass
class RebuildReport:
    datasets: dict[str, int] = field(default_factory=dict)  # name → episode rows
    runs: list[str] = field(default_factory=list)
    memory: int = 0
    kept_old: Path | None = None
    not_recovered: list[str] = field(default_factory=list)

    def render(self) -> str:
        lines = [f"catalog rebuilt: {sum(self.datasets.values())} episode rows of {len(self.datasets)} dataset(s), "
                 f"{len(self.runs)} run(s) (status recovered), {self.memory} memory entries"]
        if self.kept_old is not None:
            lines.append(f"the previous catalog is kept as {self.kept_old}")
        lines += [f"not recovered: {n}" for n in self.not_recovered]
        return "\n".join(lines)


def rebuild_catalog(root: DataRoot, memory_expected) -> RebuildReport:
    """Build a catalog from the root's files and swap it in (see the module docstring).

    ``memory_expected(record, runs_dir) -> bool`` says which episodes the memory holds.
    """
    report = RebuildReport()
    tmp = root.catalog_path.with_name(f".{root.catalog_path.name}.tmp-{os.getpid()}")
    tmp.unlink(missing_ok=True)
    try:
        with Catalog(tmp) as c:
            for name in root.dataset_names():
                link = root.dataset_path(name)
                records = read_manifest(link)
                report.datasets[name] = c.sync_dataset(name, str(link.relative_to(root.path)), link.resolve().name,
                                                       records)
            for run_dir in sorted(root.runs_dir.glob("*")) if root.runs_dir.is_dir() else []:
                for fname, kind in RUN_CONFIGS.items():
                    if (run_dir / fname).is_file():
                        c.start_run(run_dir.name, kind, json.dumps(json.loads((run_dir / fname).read_text())),
                                    str(run_dir.relative_to(root.path)))
                        c.finish_run(run_dir.name, "recovered")
                        report.runs.append(run_dir.name)
            embedder = make_embedder(DEFAULT_EMBEDDER)
            for name in report.datasets:
                records = [r for r in c.episodes(name) if memory_expected(r, root.runs_dir)]
                report.memory += len(ingest(c, root, records, embedder))
            known = {r.run_id for r in c.episodes() if r.run_id}
        lost = sorted(known - set(report.runs))
        if lost:
            report.not_recovered.append(f"{len(lost)} generation/rollout run row(s) ({', '.join(lost[:4])}"
                                        f"{', …' if len(lost) > 4 else ''}): they store no config file; their "
                                        "episodes are all back")
        report.not_recovered.append("publications, pipeline lineage and run metrics (kept only in the catalog)")
        if root.catalog_path.exists():
            report.kept_old = root.catalog_path.with_name(
                f"{root.catalog_path.name}.replaced-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}")
            os.replace(root.catalog_path, report.kept_old)
        os.replace(tmp, root.catalog_path)
    finally:
        tmp.unlink(missing_ok=True)
        tmp.with_name(tmp.name + ".wal").unlink(missing_ok=True)
    return report
