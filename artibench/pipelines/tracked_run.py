"""One lifecycle for every job that the catalog's ``runs`` table records (generate, train, rollout,
eval, publish): started, then finished, killed (Ctrl-C, or SIGTERM through the CLI) or failed,
with its headline metrics, and its W&B run (train, eval) closed the same way.

    with tracked_run(root, run_id, "eval", config, path, wandb=WandbSpec(...)) as run:
        ...                       # the job; run.wandb logs as it goes
        run.metrics = {...}       # stored with the final status, also when the body raised
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from artibench.datasets.provenance import environment
from artibench.datasets.root import DataRoot

WANDB_MODES = ("offline", "online", "disabled")


def wandb_mode(mode: str | None) -> str:
    """The W&B mode a job runs in: ``mode``, else ``$WANDB_MODE``, else offline (no network)."""
    return mode or os.environ.get("WANDB_MODE") or "offline"


def check_wandb_mode(owner: str, mode: str | None) -> None:
    if mode is not None and mode not in WANDB_MODES:
        raise ValueError(f"{owner}.wandb_mode={mode!r} is not one of {' | '.join(WANDB_MODES)}")


@dataclass(frozen=True)
class WandbSpec:
    """A W&B run for a job: its id is the job's run id, its files go under ``dir``/wandb."""

    project: str
    mode: str | None  # None: ``wandb_mode``'s default
    job_type: str
    dir: Path
    config: dict


@dataclass
class TrackedRun:
    run_id: str
    wandb: object | None = None  # the W&B run, None when disabled
    metrics: dict = field(default_factory=dict)
    status: str = "running"


def _start_wandb(run_id: str, spec: WandbSpec):
    mode = wandb_mode(spec.mode)
    if mode == "disabled":
        return None
    import wandb

    os.environ.setdefault("WANDB_SILENT", "true")  # no banner over the progress bar
    return wandb.init(project=spec.project, id=run_id, name=run_id, dir=str(spec.dir), mode=mode,
                      job_type=spec.job_type, config=json.loads(json.dumps(spec.config, default=str)),
                      resume="allow")


@contextmanager
def tracked_run(root: DataRoot, run_id: str, kind: str, config: dict, path: str = "",
                wandb: WandbSpec | None = None) -> Iterator[TrackedRun]:
    """Record the run as started, yield it, and on the way out store its status and ``run.metrics``
    in the catalog and close its W&B run (exit code 1 unless it finished). The catalog is opened
    only for these two writes, so other jobs and readers of the root use it meanwhile."""
    with root.catalog() as catalog:  # the config as given, and the environment it ran in
        catalog.start_run(run_id, kind, json.dumps({**config, "environment": environment()}, default=str), path)
    run = TrackedRun(run_id, _start_wandb(run_id, wandb) if wandb is not None else None)
    run.status = "failed"
    try:
        yield run
        run.status = "finished"
    except KeyboardInterrupt:
        run.status = "killed"
        raise
    finally:
        if run.wandb is not None:
            run.wandb.summary.update(run.metrics)
            run.wandb.finish(exit_code=0 if run.status == "finished" else 1)
        with root.catalog() as catalog:
            catalog.finish_run(run_id, run.status, run.metrics)
