"""`artibench generate`: scripted demonstrations → LeRobot dataset + MCAP sidecars + catalog.

Resumable: every finished episode is staged durably (see ``datasets.store``); a killed run
continues with ``--resume`` and neither repeats nor loses an episode. Without ``--resume`` or
``--overwrite`` an existing dataset is an error that changes nothing on disk.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path

from tqdm import tqdm

from artibench.datasets.episode import EpisodeRecord, episode_uid
from artibench.datasets.features import episode_features
from artibench.datasets.store import (
    DataRoot,
    DatasetExistsError,
    DatasetStore,
    default_home,
    validate_name,
)
from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.registry import EXPERTS


@dataclass
class GenerateConfig:
    """Configuration of one generation run."""

    # --- what
    task: str = "open_drawer"  # task id (see `artibench.datasets.tasks`)
    dataset: str = "quickstart/open_drawer"  # dataset name, '<suite>/<split>'
    episodes: int = 5  # number of episode seeds to attempt
    seed_start: int = 0  # seeds are seed_start .. seed_start + episodes - 1
    # --- where
    home: Path | None = None  # data root; default $ARTIBENCH_HOME or ~/.artibench
    # --- existing data
    resume: bool = False  # add the missing seeds to an existing dataset
    overwrite: bool = False  # replace an existing dataset (the old one stays until the new commits)
    # --- content
    keep_failures: bool = False  # also store the frames of failed demonstrations
    n_points: int = 1024  # fused point-cloud size per frame
    progress: bool = True  # show a progress bar

    def __post_init__(self) -> None:
        if self.episodes < 1:
            raise ValueError(f"episodes must be >= 1, got {self.episodes}")
        if self.seed_start < 0:
            raise ValueError(f"seed_start must be >= 0, got {self.seed_start}")
        if self.resume and self.overwrite:
            raise ValueError("--resume and --overwrite are mutually exclusive")
        validate_name(self.dataset)
        get_task(self.task)
        RecorderConfig(n_points=self.n_points)


@dataclass
class GenerateSummary:
    """What a generation run wrote where."""

    dataset: str
    dataset_path: Path
    catalog_path: Path
    attempted: int
    succeeded: int
    skipped: int
    stored_episodes: int
    frames: int
    seconds: float
    failures: dict[str, int] = field(default_factory=dict)

    @property
    def yield_rate(self) -> float:
        return self.succeeded / self.attempted if self.attempted else float("nan")

    def render(self) -> str:
        lines = [
            f"dataset   {self.dataset}  →  {self.dataset_path}",
            f"episodes  {self.stored_episodes} stored, {self.frames} frames "
            f"(this run: {self.attempted} attempted, {self.succeeded} succeeded, {self.skipped} already there)",
        ]
        if self.attempted:
            lines.append(f"yield     {100 * self.yield_rate:.1f} %  ({self.seconds:.1f} s, "
                         f"{self.seconds / self.attempted:.1f} s/episode)")
        if self.failures:
            lines.append("failures  " + ", ".join(f"{k}: {v}" for k, v in sorted(self.failures.items())))
        lines += [f"sidecars  {self.dataset_path / 'sidecars'}", f"catalog   {self.catalog_path}"]
        return "\n".join(lines)


def check_writable(path: Path) -> None:
    """Raise PermissionError naming ``path`` unless it (or its nearest existing parent) is writable."""
    probe = Path(path)
    while not probe.exists():
        probe = probe.parent
    if not os.access(probe, os.W_OK | os.X_OK) or not probe.is_dir():
        raise PermissionError(f"data root {path} is not writable (checked {probe})")


def generate(cfg: GenerateConfig) -> GenerateSummary:
    """Run the expert on every missing seed, stage each episode, then commit the dataset."""
    spec = get_task(cfg.task)
    home = Path(cfg.home) if cfg.home is not None else default_home()
    check_writable(home)
    root = DataRoot(home)
    rec_cfg = RecorderConfig(n_points=cfg.n_points)
    env = make_env(spec)
    fps = env.unwrapped.control_freq
    cams = list(rec_cfg.cameras)
    size = env.unwrapped.camera_size
    store = DatasetStore(root, cfg.dataset, episode_features(cams, size, cfg.n_points), fps)
    if store.exists() and not (cfg.resume or cfg.overwrite):
        n = len(store.manifest())
        raise DatasetExistsError(
            f"dataset {cfg.dataset!r} already exists at {store.link} ({n} episodes committed, "
            f"{len(store.staged())} staged); pass --resume to add missing seeds or --overwrite to replace it"
        )

    started = time.time()
    run_id = f"generate-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}-{os.getpid()}"
    with store, root.catalog() as catalog:
        catalog.start_run(run_id, "generate", json.dumps(asdict(cfg), default=str))
        if store.link.is_symlink():  # heal a run killed between its swap and its catalog sync
            catalog.sync_dataset(cfg.dataset, str(store.link.relative_to(home)), store.link.resolve().name,
                                 store.manifest())
        if cfg.overwrite:
            store.discard_staged()
        known = set() if cfg.overwrite else store.known_uids()
        seeds = list(range(cfg.seed_start, cfg.seed_start + cfg.episodes))
        todo = [s for s in seeds if episode_uid(spec.env_id, spec.variation, s, "demo") not in known]
        expert = EXPERTS[spec.expert]()
        succeeded, failures = 0, {}
        bar = tqdm(todo, desc=f"generate {cfg.dataset}", unit="ep", disable=not cfg.progress)
        for seed in bar:
            ep = record_episode(env, expert, seed, spec.variation, spec.level, rec_cfg)
            ep.sidecar.metadata = _sidecar_metadata(spec, seed, fps, run_id)
            record = EpisodeRecord(
                uid=episode_uid(spec.env_id, spec.variation, seed, "demo"), dataset=cfg.dataset,
                task=spec.task, instruction=spec.instruction_for(seed), variation=spec.variation,
                level=spec.level, seed=seed, env_id=spec.env_id, env_kwargs=json.dumps(spec.env_kwargs),
                source="demo", run_id=run_id, success=ep.success, failure_reason=ep.failure_reason,
                failed_step=ep.failed_step, predicate=env.unwrapped.predicate.key, frames=ep.num_frames,
                fps=fps, sidecar_path="", sidecar_sha256="",
                created_at=datetime.now(UTC).isoformat(),
            )
            keep = ep.num_frames > 0 and (ep.success or cfg.keep_failures)
            store.stage(record, ep.frames if keep else None, ep.sidecar)
            succeeded += ep.success
            if not ep.success:
                failures[ep.failure_reason] = failures.get(ep.failure_reason, 0) + 1
            bar.set_postfix(success=f"{succeeded}/{bar.n + 1}")
        env.close()
        if todo or store.staged() or cfg.overwrite:
            result = store.commit(catalog, overwrite=cfg.overwrite)
            stored, frames = result.stored_episodes, result.frames
        else:
            committed = [r for r in store.manifest() if r.episode_index is not None]
            stored, frames = len(committed), sum(r.frames for r in committed)
        catalog.finish_run(run_id, "finished")
    return GenerateSummary(
        dataset=cfg.dataset, dataset_path=store.link, catalog_path=root.catalog_path,
        attempted=len(todo), succeeded=succeeded, skipped=len(seeds) - len(todo),
        stored_episodes=stored, frames=frames, seconds=time.time() - started, failures=failures,
    )


def _sidecar_metadata(spec, seed: int, fps: int, run_id: str) -> dict[str, str]:
    return {
        "uid": episode_uid(spec.env_id, spec.variation, seed, "demo"), "task": spec.task,
        "variation": spec.variation, "level": spec.level, "seed": str(seed), "env_id": spec.env_id,
        "env_kwargs": json.dumps(spec.env_kwargs), "expert": spec.expert, "fps": str(fps),
        "run_id": run_id, "instruction": spec.instruction_for(seed),
    }
