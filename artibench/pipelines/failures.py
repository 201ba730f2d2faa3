"""`artibench failures`: the failed episodes of a run, each with a recording that opens where it failed.

Reads the catalog's ``failures`` view (one row per failed episode: reason and failing frame),
filtered by run and optionally level and task, and writes one ``.rrd`` per failure under
``<home>/recordings/failures/<run_id>/<uid>.rrd`` with the ``failure`` blueprint (see
``viewer.blueprints``): its time cursor starts on the failing frame. Recordings are built from
stored data only (LeRobot dataset + sidecar), never from a live simulator.

The same rows are one SQL query away (docs/INSPECTING.md)::

    artibench memory sql "SELECT uid, failure_reason, failed_step FROM failures WHERE run_id = '<run>'"
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from tqdm.auto import tqdm

from artibench.datasets.features import LEVELS
from artibench.datasets.root import DataRoot, default_home
from artibench.datasets.sidecar import read_json_topic
from artibench.pipelines.view import load_with_pictures, open_in_viewer
from artibench.viewer.recording import write_recording
from artibench.viewer.timeline import failed_plan_step, plan_steps


@dataclass
class FailuresConfig:
    """Which run's failures to list and record."""

    run: str  # run id (the catalog's runs.run_id, e.g. from `artibench rollout`)
    level: str | None = None  # only this level (L0 … L4)
    task: str | None = None  # only this task id
    limit: int | None = None  # record at most this many (all are listed)
    record: bool = True  # write the recordings (--no-record: list only)
    out: Path | None = None  # default: <home>/recordings/failures/<run>/
    spawn: bool = False  # open the recordings in the rerun viewer
    home: Path | None = None  # data root; default $ARTIBENCH_HOME or ~/.artibench
    progress: bool = True

    def __post_init__(self) -> None:
        if not self.run:
            raise ValueError("--run is required (a run id from the catalog's runs table)")
        if self.level is not None and self.level not in LEVELS:
            raise ValueError(f"--level {self.level!r} is not one of {list(LEVELS)}")
        if self.limit is not None and self.limit < 1:
            raise ValueError(f"--limit must be >= 1, got {self.limit}")


@dataclass
class Failure:
    """One failed episode and where its recording went."""

    uid: str
    task: str
    level: str
    seed: int
    reason: str
    failed_step: int | None
    frames: int
    stored: bool  # its LeRobot frames exist (else: a sidecar-only recording)
    plan_step: str = ""  # the plan step that failed
    recording: Path | None = None


@dataclass
class FailuresSummary:
    run: str
    episodes: int  # episodes of the run matching the filters
    failures: list[Failure] = field(default_factory=list)
    out_dir: Path | None = None

    def render(self) -> str:
        lines = [f"run {self.run}: {len(self.failures)} failed of {self.episodes} episodes"]
        if self.failures:
            lines.append(f"{'uid':16s}  {'level':5s}  {'task':14s}  {'seed':>7s}  {'frame':>5s}  {'step':28s}  reason")
        for f in self.failures:
            step = "-" if f.failed_step is None else str(f.failed_step)
            lines.append(f"{f.uid:16s}  {f.level:5s}  {f.task:14s}  {f.seed:7d}  {step:>5s}  {f.plan_step[:28]:28s}  "
                         f"{f.reason}" + ("" if f.stored else "  (frames not kept: sidecar only)"))
        written = [f.recording for f in self.failures if f.recording]
        if written:
            lines.append(f"recordings  {len(written)} in {self.out_dir}  (open one: rerun {written[0]})")
        return "\n".join(lines)


def failures(cfg: FailuresConfig) -> FailuresSummary:
    """List the run's failures and write a recording of each.

    Raises:
        KeyError: the run is not in the catalog (the message lists the runs that have episodes).
    """
    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    with root.catalog(read_only=True) as catalog:
        runs = catalog.episode_runs()
        if cfg.run not in runs:
            raise KeyError(f"no episodes of run {cfg.run!r} in catalog {root.catalog_path}; runs with episodes: "
                           + (", ".join(runs) or "none"))
        total, uids = catalog.run_failures(cfg.run, cfg.level, cfg.task)
        records = [catalog.episode(u) for u in uids]
    out_dir = Path(cfg.out) if cfg.out is not None else root.path / "recordings" / "failures" / cfg.run
    found = []
    for rec in records:
        plan = read_json_topic(root.path / rec.sidecar_path, "/plan") if (root.path / rec.sidecar_path).is_file() \
            else {}
        step = failed_plan_step(plan_steps(plan.get("phases"), rec.frames, rec.success, rec.failed_step))
        found.append(Failure(rec.uid, rec.task, rec.level, rec.seed, rec.failure_reason or "", rec.failed_step,
                             rec.frames, rec.episode_index is not None, step.name if step else ""))
    todo = list(zip(records, found, strict=True))[: cfg.limit] if cfg.record else []
    missing = [rec for rec, _ in todo if not (root.path / rec.sidecar_path).is_file()]
    if missing:  # before writing anything: a bad store changes nothing on disk
        raise FileNotFoundError("sidecar missing for " + ", ".join(f"episode {r.uid} ({root.path / r.sidecar_path})"
                                                                   for r in missing))
    for rec, f in tqdm(todo, desc=f"record failures of {cfg.run}", unit="rrd", disable=not cfg.progress):
        # the failure layout opens on the failing frame (write_recording's default start)
        f.recording = write_recording(root, rec, out_dir / f"{rec.uid}.rrd", layout="failure",
                                      loader=load_with_pictures)
    if cfg.spawn and todo:
        open_in_viewer([f.recording for _, f in todo])
    return FailuresSummary(cfg.run, int(total), found, out_dir if todo else None)
