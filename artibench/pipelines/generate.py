"""`artibench generate`: scripted demonstrations → LeRobot dataset + MCAP sidecars + catalog.

Two sources of episodes: one built-in task (``--task``, seeds ``seed_start …``), or a suite split
(``--suite artibench-s --split train``): the split manifest's rows, written under
``<home>/splits/<suite>/seed-<k>/`` first so the dataset always names the manifest it came from.

Resumable: every finished episode is staged durably (see ``datasets.store``); a killed run
continues with ``--resume`` and neither repeats nor loses an episode. Without ``--resume`` or
``--overwrite`` an existing dataset is an error that changes nothing on disk.

One local worker (the default) simulates in this process while a writer process, at idle
priority, samples each finished episode's point clouds and stages it (``pipelines/stage_writer``);
more workers, or Ray, stage in line in each worker. The dataset is the same bytes either way.
"""

from __future__ import annotations

import contextlib
import fnmatch
import json
import os
import time
from dataclasses import asdict, dataclass, field, fields
from datetime import UTC, datetime
from pathlib import Path

from tqdm import tqdm

from artibench.datasets.episode import episode_uid
from artibench.datasets.features import episode_features
from artibench.datasets.root import DataRoot, default_home, validate_name
from artibench.datasets.splits import build_manifest, manifest_dirname, write_manifest
from artibench.datasets.store import DatasetExistsError, DatasetStore
from artibench.datasets.suite import SPLITS, load_suite
from artibench.datasets.tasks import TaskSpec, get_task
from artibench.envs.factory import CAMERA_SIZE, CONTROL_FREQ, DEFAULT_RENDER_BACKEND, check_render_backend
from artibench.envs.recorder import RecorderConfig
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for
from artibench.memory_store.bank import ingest
from artibench.memory_store.embedders import DEFAULT_EMBEDDER, make_embedder
from artibench.pipelines.dataset_card import describe
from artibench.pipelines.episodes import Chunk, close_scene, gate_variations, simulate_chunk
from artibench.pipelines.executor import EXECUTORS, chunked, resolve_workers
from artibench.pipelines.runs import settings_diff
from artibench.pipelines.stage_writer import drain_background_writer
from artibench.pipelines.tracked_run import tracked_run

#: episodes per worker call: small, so a worker's progress shows and a killed worker loses little
CHUNK_EPISODES = 2


@dataclass
class GenerateConfig:
    """Configuration of one generation run."""

    # --- what: one built-in task ...
    task: str = "open_drawer"  # task id (see `artibench.datasets.tasks`)
    episodes: int = 5  # number of episode seeds to attempt
    seed_start: int = 0  # seeds are seed_start .. seed_start + episodes - 1
    # --- ... or a suite split (then task/episodes/seed_start are unused)
    suite: str | None = None  # suite name or YAML path, e.g. artibench-s
    split: str = "train"  # train | test
    split_seed: int = 0  # the split manifest's seed
    episodes_per_variation: int | None = None  # default: 50 for train, 25 for test (the paper's protocol)
    skip_unsupported: bool = False  # generate the simulated variations, list the others
    only: tuple[str, ...] = ()  # variation id patterns (fnmatch) to restrict a suite split to
    dataset: str | None = None  # dataset name; default '<suite>/<split>' or 'quickstart/<task>'

    # --- where
    home: Path | None = None  # data root; default $ARTIBENCH_HOME or ~/.artibench
    # --- existing data
    resume: bool = False  # add the missing seeds to an existing dataset
    overwrite: bool = False  # replace an existing dataset (the old one stays until the new commits)
    # --- content
    keep_failures: bool = False  # also store the frames of failed demonstrations
    n_points: int = 1024  # fused point-cloud size per frame
    progress: bool = True  # show a progress bar
    embedder: str = DEFAULT_EMBEDDER  # memory-bank embedder for the successful articulated demos
    # --- scale
    # parallel simulation workers; the dataset is the same for any number. None: executor.auto_workers
    # (one per core, at most one per 4 episodes to simulate and per 2.5 GiB available); 0: one per core
    workers: int | None = None
    executor: str = "local"  # where the workers run: local processes | ray (see artibench.pipelines.executor)
    ray_address: str | None = None  # --executor ray: a running cluster's address (default: a private local Ray)
    write_behind: bool = True  # one local worker: sample clouds and stage episodes in a writer process meanwhile
    # where the cameras render: cpu (lavapipe, the default: the same pictures on every machine) | gpu (the
    # CUDA GPU's Vulkan driver); physics stays on the CPU. A resume keeps the dataset's
    render_backend: str = DEFAULT_RENDER_BACKEND

    def __post_init__(self) -> None:
        if self.workers is not None and self.workers < 0:
            raise ValueError(f"workers must be >= 0 (0: one per core, none: automatic), got {self.workers}")
        if self.executor not in EXECUTORS:
            raise ValueError(f"executor {self.executor!r} is not one of {sorted(EXECUTORS)}")
        check_render_backend(self.render_backend)
        if self.episodes < 1:
            raise ValueError(f"episodes must be >= 1, got {self.episodes}")
        if self.seed_start < 0:
            raise ValueError(f"seed_start must be >= 0, got {self.seed_start}")
        if self.resume and self.overwrite:
            raise ValueError("--resume and --overwrite are mutually exclusive")
        if self.split not in SPLITS:
            raise ValueError(f"split must be one of {SPLITS}, got {self.split!r}")
        if self.episodes_per_variation is not None and self.episodes_per_variation < 1:
            raise ValueError(f"episodes_per_variation must be >= 1, got {self.episodes_per_variation}")
        if self.suite is None:
            get_task(self.task)
        else:
            load_suite(self.suite)  # fails here, naming the file and field, before anything is written
        if self.dataset is None:
            stem = self.suite if self.suite is not None and "/" not in self.suite else None
            self.dataset = f"{stem}/{self.split}" if stem else f"quickstart/{self.task}"
        validate_name(self.dataset)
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
    per_variation: dict[str, tuple[int, int]] = field(default_factory=dict)  # id → (attempted, succeeded)
    unsupported: list[str] = field(default_factory=list)
    manifest_path: Path | None = None
    memory_added: int = 0
    workers: int = 1  # how many simulated (auto_workers' pick when none was given)
    executor: str = "local"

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
                         f"{self.seconds / self.attempted:.1f} s/episode, {self.workers} {self.executor} "
                         f"worker{'s' if self.workers > 1 else ''})")
        if self.failures:
            lines.append("failures  " + ", ".join(f"{k}: {v}" for k, v in sorted(self.failures.items())))
        if len(self.per_variation) > 1:
            for vid, (n, ok) in sorted(self.per_variation.items()):
                lines.append(f"  {vid:44s} {ok}/{n}")
        if self.unsupported:
            lines.append(f"skipped   {len(self.unsupported)} variations not simulated yet: "
                         + ", ".join(self.unsupported))
        if self.manifest_path:
            lines.append(f"manifest  {self.manifest_path}")
        lines.append(f"memory    +{self.memory_added} affordance entries (table affordance_memory)")
        lines += [f"sidecars  {self.dataset_path / 'sidecars'}", f"catalog   {self.catalog_path}"]
        return "\n".join(lines)


def check_writable(path: Path) -> None:
    """Raise PermissionError naming ``path`` unless it (or its nearest existing parent) is writable."""
    probe = Path(path)
    while not probe.exists():
        probe = probe.parent
    if not os.access(probe, os.W_OK | os.X_OK) or not probe.is_dir():
        raise PermissionError(f"data root {path} is not writable (checked {probe})")


#: what a dataset's episodes are drawn from and how they are rendered: a resume keeps these (more
#: episodes, another --only, workers or executor may change; the features are ``DatasetStore.require_features``'s)
SOURCE_FIELDS = ("suite", "split", "split_seed", "render_backend")


def require_same_source(root: DataRoot, store: DatasetStore, cfg: GenerateConfig) -> None:
    """Raise ValueError unless every run that made an episode of ``store`` (committed or staged) had
    ``cfg``'s ``SOURCE_FIELDS`` (and, for a task's seeds, its task); reads only.

    Resumed with another split seed, suite or task, one dataset would hold episodes of two sources,
    found only when ``publish`` could not name its manifest; with another renderer, two renderers'
    pictures. The runs are found in the catalog by the episodes' run ids; a field a run predates is
    compared at its default (every run before ``render_backend`` rendered on the CPU).
    """
    records = store.manifest() + [r for _, r in store.staged()]
    run_ids = sorted({r.run_id for r in records})
    if not run_ids:
        return
    with root.catalog(read_only=True) as catalog:
        rows = catalog.run_configs(run_ids)
    now = json.loads(json.dumps(asdict(cfg), default=str))
    defaults = {f.name: f.default for f in fields(GenerateConfig)}
    keys = SOURCE_FIELDS + (("task",) if cfg.suite is None else ())
    for run_id, config in rows:
        diff = settings_diff(config, now, keys, defaults)
        if diff:
            raise ValueError(f"--resume of dataset {store.name!r}: its episodes from run {run_id} were made with other "
                             f"settings, and one dataset would mix two: {'; '.join(diff)}. Pass the stored values, "
                             "or --overwrite")


def require_same_scenes(store: DatasetStore, jobs: list[tuple[TaskSpec, int]]) -> None:
    """Raise ValueError unless every episode of ``store`` (committed or staged) that this run would
    otherwise skip was made in the scene this run plans for it: the same ``env_kwargs``; reads only.

    Why: a resume skips an episode by its uid (env, variation, seed), which a change to a variation's
    scene (an object placed elsewhere, another instance's parameters) leaves the same. Resumed after
    such a change, one dataset would hold one variation's episodes from two scenes, and nothing in it
    would say so.
    """
    planned = {episode_uid(spec.env_id, spec.variation, seed, "demo"): spec for spec, seed in jobs}
    changed: dict[str, list[str]] = {}
    for record in store.manifest() + [r for _, r in store.staged()]:
        spec = planned.get(record.uid)
        if spec is None:
            continue
        stored, now = json.loads(record.env_kwargs), json.loads(json.dumps(spec.env_kwargs))
        if stored != now:
            keys = sorted(k for k in stored.keys() | now.keys() if stored.get(k) != now.get(k))
            changed.setdefault(record.variation, [f"{k} (stored {stored.get(k)!r}, now {now.get(k)!r})"
                                                  for k in keys])
    if changed:
        first = next(iter(changed))
        raise ValueError(f"--resume of dataset {store.name!r}: the scene of {len(changed)} variation(s) changed "
                         f"since their episodes were made, e.g. {first!r}: {'; '.join(changed[first])}. "
                         "Pass --overwrite to make the dataset again")


def plan_jobs(cfg: GenerateConfig, home: Path) -> tuple[list[tuple[TaskSpec, int]], list[str], Path | None]:
    """The (spec, seed) episodes to attempt, the unsupported variation ids, and the manifest path.

    Raises:
        UnsupportedVariation: a variation of the split has no simulator and skip_unsupported is off.
    """
    if cfg.suite is None:
        spec = get_task(cfg.task)
        return [(spec, s) for s in range(cfg.seed_start, cfg.seed_start + cfg.episodes)], [], None
    suite = load_suite(cfg.suite)
    n = cfg.episodes_per_variation
    manifest = build_manifest(suite, cfg.split_seed, train_episodes=n or 50, test_episodes=n or 25)
    rows = manifest.rows_of(cfg.split)
    if cfg.only:
        rows = [r for r in rows if any(fnmatch.fnmatchcase(r.variation, pat) for pat in cfg.only)]
        if not rows:
            raise ValueError(f"--only {list(cfg.only)} matches no {cfg.split} variation of suite {suite.name!r}")
    specs, unsupported, reasons = {}, [], []
    for vid in dict.fromkeys(r.variation for r in rows):
        try:
            specs[vid] = task_spec_for(suite, suite.variations[vid])
        except UnsupportedVariation as exc:
            unsupported.append(vid)
            reasons.append(str(exc))
    if unsupported and not cfg.skip_unsupported:
        raise UnsupportedVariation(
            f"{len(unsupported)} of {len(specs) + len(unsupported)} {cfg.split} variations cannot be simulated yet; "
            f"pass --skip-unsupported to generate the others. First: {reasons[0]}"
        )
    path = None
    if specs:
        path = write_manifest(manifest, home / "splits" / suite.name / manifest_dirname(cfg.split_seed, n))
    jobs = [(specs[r.variation], r.episode_seed) for r in rows if r.variation in specs]
    return jobs, unsupported, path


def _simulate(cfg: GenerateConfig, todo: list[tuple[TaskSpec, int]], home: Path, run_id: str, workers: int,
              behind: bool) -> tuple[int, dict[str, int], dict[str, tuple[int, int]]]:
    """Simulate and stage ``todo`` on ``workers``: (successes, failure reason → count, variation →
    (attempted, succeeded)). Returns once every episode is staged; on an error, once none is left
    in flight (no write may land after the run lets go of the dataset's lock)."""
    succeeded, failures, per_var = 0, {}, {}
    chunks = [Chunk(str(home), cfg.dataset, cfg.n_points, cfg.keep_failures, run_id, tuple(c), behind,
                    cfg.render_backend)
              for c in chunked(todo, key=lambda j: j[0].variation, size=CHUNK_EPISODES)]
    bar = tqdm(total=len(todo), desc=f"generate {cfg.dataset}", unit="ep", disable=not cfg.progress)
    try:
        for _, outcomes in EXECUTORS[cfg.executor](simulate_chunk, chunks, workers, address=cfg.ray_address):
            for o in outcomes:
                succeeded += o.success
                n, ok = per_var.get(o.variation, (0, 0))
                per_var[o.variation] = (n + 1, ok + o.success)
                if not o.success:
                    failures[o.failure_reason] = failures.get(o.failure_reason, 0) + 1
            bar.update(len(outcomes))
            bar.set_postfix(success=f"{succeeded}/{bar.n}")
        drain_background_writer()  # every episode staged before the merge reads staging
    finally:
        if behind:
            with contextlib.suppress(Exception):
                drain_background_writer()
        close_scene()
        bar.close()
    return succeeded, failures, per_var


def generate(cfg: GenerateConfig) -> GenerateSummary:
    """Run the expert on every missing episode, stage each one, then commit the dataset."""
    home = Path(cfg.home) if cfg.home is not None else default_home()
    check_writable(home)
    root = DataRoot(home)
    rec_cfg = RecorderConfig(n_points=cfg.n_points)
    jobs, unsupported, manifest_path = plan_jobs(cfg, home)
    if not jobs:
        raise UnsupportedVariation(f"nothing to generate: no variation of split {cfg.split!r} can be simulated yet")
    cams = list(rec_cfg.cameras)
    store = DatasetStore(root, cfg.dataset, episode_features(cams, CAMERA_SIZE, cfg.n_points),
                         fps=CONTROL_FREQ)
    if store.exists() and not (cfg.resume or cfg.overwrite):
        n = len(store.manifest())
        raise DatasetExistsError(
            f"dataset {cfg.dataset!r} already exists at {store.link} ({n} episodes committed, "
            f"{len(store.staged())} staged); pass --resume to add missing seeds or --overwrite to replace it"
        )
    if cfg.resume:  # what the dataset holds is what this run must write: checked before anything is written
        store.require_features()
        require_same_source(root, store, cfg)
        require_same_scenes(store, jobs)

    started = time.time()
    run_id = f"generate-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}-{os.getpid()}"
    with store, tracked_run(root, run_id, "generate", asdict(cfg)):
        if store.link.is_symlink():  # heal a run killed between its swap and its catalog sync
            with root.catalog() as catalog:
                catalog.sync_dataset(cfg.dataset, str(store.link.relative_to(home)), store.link.resolve().name,
                                     store.manifest())
        if cfg.overwrite:
            store.discard_staged()
        known = set() if cfg.overwrite else store.known_uids()
        todo = [(spec, s) for spec, s in jobs if episode_uid(spec.env_id, spec.variation, s, "demo") not in known]
        todo = gate_variations(todo, unsupported, skip_refused=cfg.skip_unsupported)
        workers = resolve_workers(cfg.workers, len(todo), cfg.executor, cfg.ray_address)
        # one worker simulates in this process and leaves part of the cores idle: staging goes to
        # a writer process that runs in that idle time (``stage_writer``)
        behind = cfg.write_behind and cfg.executor == "local" and workers <= 1
        succeeded, failures, per_var = _simulate(cfg, todo, home, run_id, workers, behind)
        # the merge runs before the catalog is opened: other runs of the root are not kept waiting for it
        store.describe = describe(root, store.name)  # the card of the version it commits
        pending = store.prepare(overwrite=cfg.overwrite) if todo or store.staged() or cfg.overwrite else None
        with root.catalog() as catalog:
            if pending is not None:
                result = store.install(pending, catalog)
                stored, frames = result.stored_episodes, result.frames
            else:
                committed = [r for r in store.manifest() if r.episode_index is not None]
                stored, frames = len(committed), sum(r.frames for r in committed)
            # after the commit, so memory only ever points at committed episodes; idempotent, so a
            # run killed before this line is healed by the next one
            added = ingest(catalog, root, store.manifest(), make_embedder(cfg.embedder))
    return GenerateSummary(
        dataset=cfg.dataset, dataset_path=store.link, catalog_path=root.catalog_path,
        attempted=sum(n for n, _ in per_var.values()), succeeded=succeeded, skipped=len(jobs) - len(todo),
        stored_episodes=stored, frames=frames, seconds=time.time() - started, failures=failures,
        per_variation=per_var, unsupported=unsupported, manifest_path=manifest_path, memory_added=len(added),
        workers=workers, executor=cfg.executor,
    )
