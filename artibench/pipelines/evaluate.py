"""`artibench eval`: an agent over the test variations of a suite's levels, on paired episode seeds.

Episodes come from the split manifest (``<home>/splits/<suite>/seed-<k>/``): each test variation
has ``seeds × episodes`` episode seeds, and evaluation seed ``k`` takes the ``k``-th block of
``episodes`` of them. Every method evaluated with the same suite, split seed, ``seeds`` and
``episodes`` runs the very same scenes, so their numbers pair up.

Every episode is stored exactly like a demonstration: dataset ``eval/<run_id>`` (LeRobot v3 + one
MCAP sidecar each, failures included), a catalog row (success, failure reason, failing frame) and
a catalog run (kind ``eval``). A killed run continues with ``--resume``: finished episodes are
staged durably and never re-run. Results (``pipelines/results.py``) are computed from the catalog
and written to ``runs/<run_id>/results.{md,csv,png}``; the run is tracked in W&B (offline by
default) with per-level metrics.

Variations that cannot be simulated yet are listed, not silently dropped.
"""

from __future__ import annotations

import contextlib
import json
import math
from collections import Counter
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields, replace
from datetime import UTC, datetime
from pathlib import Path

from tqdm.auto import tqdm

from artibench.agent.artibrain import (
    APPROACH_TARGETS,
    DEFAULT_MOTION,
    DEFAULT_PLACE_OPEN,
    DEFAULT_RERANK,
    MOTIONS,
    ArtiBrainConfig,
)
from artibench.agent.controllers import check_lead_gain, default_lead_gain
from artibench.agent.registry import AGENTS, MEMORY_SCOPES, NEEDS_CHECKPOINT, grows_memory
from artibench.datasets.episode import episode_uid
from artibench.datasets.features import LEVELS
from artibench.datasets.provenance import code_version
from artibench.datasets.root import DataRoot, default_home, validate_name
from artibench.datasets.splits import eval_manifest, write_manifest
from artibench.datasets.store import DatasetExistsError, DatasetStore
from artibench.datasets.suite import load_suite
from artibench.envs.factory import CONTROL_FREQ, DEFAULT_RENDER_BACKEND, check_render_backend
from artibench.envs.recorder import PICTURE_MODES, RecorderConfig, dataset_features
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for
from artibench.memory_store.bank import ingest
from artibench.memory_store.embedders import DEFAULT_EMBEDDER, make_embedder
from artibench.pipelines.episodes import gate_variations
from artibench.pipelines.eval_episodes import AgentSetup, EvalChunk, close_eval_scene, evaluate_chunk
from artibench.pipelines.executor import EXECUTORS, chunked, resolve_workers
from artibench.pipelines.results import ResultsTable, method_label, results_for_run, write_results
from artibench.pipelines.runs import settings_diff, stored_run_config
from artibench.pipelines.stage_writer import drain_background_writer
from artibench.pipelines.tracked_run import WandbSpec, check_wandb_mode, tracked_run

#: EvalConfig fields that only --agent artibrain takes (an experiment passes them to its artibrain run only)
ARTIBRAIN_ONLY = ("ablate", "retries", "reasoner", "motion", "approach_to", "memory_scope", "place_open", "rerank")
#: what an episode's outcome depends on: a resume must keep every one of these, or one run id would
#: mix two methods (levels may grow; workers, executor, logging and the data root may change)
EPISODE_FIELDS = ("agent", "ablate", "retries", "reasoner", "motion", "approach_to", "memory_scope", "place_open",
                  "rerank", "instructions", "suite", "seeds", "episodes", "level_episodes", "split_seed", "only",
                  "checkpoint", "affordance", "max_steps", "n_points", "lead_gain", "render_backend", "pictures")
#: where an episode's instruction comes from: the suite, or a part of its language corpus
INSTRUCTIONS = ("suite", "dev", "held-out")
CHUNK_EPISODES = 1  # episodes per worker call (a worker keeps its scene between calls of one variation)


@dataclass
class EvalConfig:
    """One evaluation run: an agent, a suite's levels, paired seeds."""

    agent: str = "expert"  # expert | policy | artibrain (see artibench.agent.registry)
    ablate: tuple[str, ...] = ()  # artibrain ablations: reasoner, segmentation
    retries: int = 1  # artibrain: verifier-triggered retries per articulated step
    reasoner: str = "rules"  # artibrain: rules (offline) | chat (a local or hosted model: docs/LANGUAGE.md)
    # artibrain's articulated steps: approach (the default: a keyframe approach to the transferred grasp, then
    # ArtiDiffusion) | policy (ArtiDiffusion from the start) | trajectory (the approach, then the transferred
    # trajectory by keyframes, no policy) | expert (scripted reference); other agents: policy
    motion: str | None = None
    approach_to: str = "grasp"  # --motion approach|trajectory: where the keyframe approach ends: grasp | pre_grasp
    # artibrain's retrieval: run (the demonstrations and this run's verified rollouts) | all (every memory entry)
    memory_scope: str = "run"
    # artibrain: an opening that a later step places an item into goes on to this fraction of the part's
    # range (its condition asks 0.5); None: it ends when its condition holds (ArtiBrainConfig.place_open)
    place_open: float | None = DEFAULT_PLACE_OPEN
    # artibrain: retrieve this many times the entries it keeps, keep those that register best onto the part
    # (1: the embedding's order alone; ArtiBrainConfig.rerank)
    rerank: int = DEFAULT_RERANK
    # the phrasing each episode is given: suite (the variation's own instructions) | dev | held-out (the
    # language corpus's paraphrases of the variation's task, docs/LANGUAGE.md); stored with every episode
    instructions: str = "suite"
    suite: str = "artibench-s"  # the suite whose test split is evaluated
    levels: tuple[str, ...] = ("L0", "L1", "L2", "L3", "L4")  # the generalization levels to evaluate
    seeds: int = 3  # evaluation seeds: the confidence interval is over these
    episodes: int = 2  # episodes per variation and evaluation seed
    # at least this many episodes per level: a level with few variations runs more episodes on each
    # (ceil(level_episodes / (seeds × its variations)) per variation and seed, never fewer than episodes),
    # so every level's interval is as narrow without multiplying the levels that have many. None: episodes
    level_episodes: int | None = None
    split_seed: int = 0  # the split manifest's seed
    only: tuple[str, ...] = ()  # restrict to these variation ids
    checkpoint: Path | None = None  # for --agent policy: a run or checkpoint directory
    affordance: str = "oracle"  # where a policy-alone run's affordance comes from
    # a policy's executed arm targets are q + lead_gain · (target − q) from the frame's joints q (1: as
    # predicted, which a run stored without the setting used); None: agent.controllers.DEFAULT_LEAD_GAIN
    # for --agent policy, 1 for artibrain, whose policy motion was tuned at 1
    lead_gain: float | None = None
    # every episode's frame budget, the same for every agent (the expert's included): after it the episode ends,
    # failed unless its predicate holds. None: its env's max_episode_steps (200 for a part, 800 for a chain)
    max_steps: int | None = None
    n_points: int | None = None  # fused cloud size; default the checkpoint's, else 1024
    run_id: str | None = None  # default: eval-<agent>-<UTC time>
    resume: bool = False  # continue run_id: finished episodes are not re-run
    home: Path | None = None
    # parallel evaluation workers; the stored run is the same for any number. None: executor.auto_workers
    # (one per core, at most one per 4 episodes to run and per 2.5 GiB available); 0: one per core
    workers: int | None = None
    executor: str = "local"  # where the workers run: local processes | ray (see artibench.pipelines.executor)
    ray_address: str | None = None  # --executor ray: a running cluster's address (default: a private local Ray)
    write_behind: bool = True  # one local worker: sample clouds and stage episodes in a writer process meanwhile
    # where the cameras render: cpu (lavapipe, the default) | gpu (the CUDA GPU's Vulkan driver); physics stays
    # on the CPU. The pictures an agent sees differ slightly between the two, so a resume keeps it
    render_backend: str = DEFAULT_RENDER_BACKEND
    # which frames' cameras are rendered and stored (envs.recorder.PICTURE_MODES): observed (the frames the agent
    # reads; every frame's state, action and simulator state are stored, and `view`/`failures` render the rest
    # again from them) | all (every frame rendered, stored as videos and clouds). Outcomes are the same
    pictures: str = "observed"
    wandb_mode: str | None = None  # offline | online | disabled; default: $WANDB_MODE, else offline
    wandb_project: str = "artibench"
    progress: bool = True

    def __post_init__(self) -> None:
        if self.agent not in AGENTS:
            raise ValueError(f"EvalConfig.agent={self.agent!r} is not one of {sorted(AGENTS)}")
        if self.motion is None:
            self.motion = DEFAULT_MOTION if self.agent == "artibrain" else "policy"
        if self.motion not in MOTIONS:
            raise ValueError(f"EvalConfig.motion={self.motion!r} is not one of {' | '.join(MOTIONS)}")
        if self.approach_to not in APPROACH_TARGETS:
            raise ValueError(f"EvalConfig.approach_to={self.approach_to!r} is not {' | '.join(APPROACH_TARGETS)}")
        if self.place_open is not None and not 0.0 < self.place_open <= 1.0:
            raise ValueError(f"EvalConfig.place_open must be in (0, 1] or None, got {self.place_open!r}")
        self.lead_gain = check_lead_gain(default_lead_gain(self.agent) if self.lead_gain is None
                                         else self.lead_gain, "EvalConfig.lead_gain")
        if self.instructions not in INSTRUCTIONS:
            raise ValueError(f"EvalConfig.instructions={self.instructions!r} is not {' | '.join(INSTRUCTIONS)}")
        if self.rerank < 1:
            raise ValueError(f"EvalConfig.rerank must be >= 1, got {self.rerank!r}")
        if self.memory_scope not in MEMORY_SCOPES:
            raise ValueError(f"EvalConfig.memory_scope={self.memory_scope!r} is not {' | '.join(MEMORY_SCOPES)}")
        if self.motion != "policy" and self.agent != "artibrain":
            raise ValueError(f"--motion applies to --agent artibrain, not {self.agent!r}")
        if self.agent in NEEDS_CHECKPOINT and self.checkpoint is None and self.motion != "expert":
            raise ValueError(f"--agent {self.agent} needs --checkpoint <run dir or checkpoint dir>")
        bad = [lv for lv in self.levels if lv not in LEVELS]
        if bad or not self.levels:
            raise ValueError(f"EvalConfig.levels: {bad or 'none'} not in {list(LEVELS)}")
        if self.workers is not None and self.workers < 0:
            raise ValueError(f"EvalConfig.workers must be >= 0 (0: one per core, none: automatic), got {self.workers}")
        if self.executor not in EXECUTORS:
            raise ValueError(f"EvalConfig.executor={self.executor!r} is not one of {sorted(EXECUTORS)}")
        check_render_backend(self.render_backend, "EvalConfig.render_backend")
        if self.pictures not in PICTURE_MODES:
            raise ValueError(f"EvalConfig.pictures={self.pictures!r} is not one of {' | '.join(PICTURE_MODES)}")
        if self.seeds < 1 or self.episodes < 1 or any(v is not None and v < 1 for v in (self.max_steps,
                                                                                          self.level_episodes)):
            raise ValueError("EvalConfig.seeds, episodes, level_episodes and max_steps must be >= 1")
        if self.resume and not self.run_id:
            raise ValueError("--resume needs the --run-id of the evaluation to continue")
        if self.ablate and self.agent != "artibrain":
            raise ValueError(f"--ablate applies to --agent artibrain, not {self.agent!r}")
        from artibench.agent.artibrain import ABLATIONS

        bad = [a for a in self.ablate if a not in ABLATIONS]
        if bad:
            raise ValueError(f"--ablate {bad} not in {list(ABLATIONS)}")
        from artibench.agent.reasoners import REASONERS

        if self.reasoner not in REASONERS:
            raise ValueError(f"--reasoner {self.reasoner!r} is not one of {sorted(REASONERS)}")
        check_wandb_mode("EvalConfig", self.wandb_mode)
        if self.run_id is not None:
            validate_name(f"eval/{self.run_id.lower()}")
        load_suite(self.suite)  # names the file and field of a bad suite before anything is written


@dataclass
class EvalSummary:
    run_id: str
    run_dir: Path
    dataset_path: Path
    table: ResultsTable
    episodes: int
    new_episodes: int
    unsupported: list[str] = field(default_factory=list)
    memory_added: int = 0
    workers: int = 1  # how many ran this call's episodes (auto_workers' pick when none was given)

    def render(self) -> str:
        lines = [f"eval {self.run_id}: {self.episodes} episodes ({self.new_episodes} run now on {self.workers} "
                 f"worker{'s' if self.workers > 1 else ''})", self.table.markdown()]
        if self.memory_added:
            lines.append(f"memory    +{self.memory_added} verified successes appended (table affordance_memory)")
        if self.unsupported:
            lines.append(f"not simulated ({len(self.unsupported)}): " + ", ".join(self.unsupported))
        lines += [f"dataset   {self.dataset_path}", f"results   {self.run_dir}/results.md, results.csv, results.png",
                  f"failures  artibench failures --run {self.run_id}"]
        return "\n".join(lines)


def episodes_by_level(episodes: int, level_episodes: int | None, seeds: int,
                      variations: Mapping[str, int]) -> dict[str, int]:
    """Episodes per variation and evaluation seed at each level of ``variations`` (level → how many
    variations it runs): ``episodes``, or more where ``level_episodes`` asks for at least that many
    episodes at the level."""
    if level_episodes is None:
        return {lv: episodes for lv in variations}
    return {lv: max(episodes, math.ceil(level_episodes / (seeds * n))) for lv, n in variations.items() if n}


def plan_episodes(cfg: EvalConfig, home: Path):
    """The (spec, eval seed index, episode seed) jobs, the unsupported variation ids, the manifest path,
    the manifest and the episodes per variation and seed at each level."""
    suite = load_suite(cfg.suite)
    specs, unsupported = {}, []
    for v in suite.variations_of("test"):
        if not cfg.only or v.id in cfg.only:
            try:
                specs[v.id] = task_spec_for(suite, v)
                if cfg.instructions != "suite":
                    from artibench.agent.language_bench import phrasings

                    specs[v.id] = replace(specs[v.id], instructions=phrasings(suite, v.id, cfg.instructions))
            except UnsupportedVariation:
                unsupported += [v.id] if v.level in cfg.levels else []
    run = {vid for vid in specs if suite.variations[vid].level in cfg.levels}
    if cfg.only and not run and not unsupported:
        raise ValueError(f"--only {list(cfg.only)} matches no test variation of levels {list(cfg.levels)}")
    # counted over every level (not only cfg.levels), so a resume that adds levels keeps the same
    # episodes, manifest and seed blocks
    per_level = episodes_by_level(cfg.episodes, cfg.level_episodes, cfg.seeds,
                                  Counter(suite.variations[vid].level for vid in specs))
    most = max(per_level.values(), default=cfg.episodes)
    manifest = eval_manifest(suite, cfg.split_seed, cfg.seeds, most)
    name = f"seed-{cfg.split_seed}" if len(manifest.rows_of("test")) == 25 * len(suite.variations_of("test")) \
        else f"seed-{cfg.split_seed}-test{cfg.seeds * most}"
    path = write_manifest(manifest, home / "splits" / suite.name / name)
    by_var: dict[str, list[int]] = {}
    for r in manifest.rows_of("test"):
        if r.variation in run:
            by_var.setdefault(r.variation, []).append(r.episode_seed)
    jobs = []
    for vid, seeds in by_var.items():
        n = per_level[suite.variations[vid].level]
        for k in range(cfg.seeds):
            jobs += [(specs[vid], k, s) for s in seeds[k * n:(k + 1) * n]]
    return jobs, unsupported, path, manifest, per_level


def resumed(cfg: EvalConfig, root: DataRoot, run_id: str) -> tuple[tuple[str, ...], list[str]]:
    """The levels and code versions of run ``run_id`` resumed with ``cfg``: its stored levels and
    ``cfg.levels``, in level order (a resume may add levels: the new ones run, the finished ones are
    kept), and the code versions its episodes came from (this one appended if it is new).

    Raises:
        ValueError: ``cfg`` differs from the stored run in a field of ``EPISODE_FIELDS``; the message
            names each such field with both values. Nothing is written.
    """
    stored = stored_run_config(root, run_id, "eval")  # a run from before a setting existed: as it ran then
    if stored is None:  # killed before its catalog row was written: nothing to compare with
        return tuple(cfg.levels), [code_version()]
    now = json.loads(json.dumps(asdict(cfg), default=str))
    defaults = {f.name: f.default for f in fields(EvalConfig)}
    # another agent ignores artibrain's settings, and the scripted expert the policy's lead gain: they do not
    # split its run
    keys = [k for k in EPISODE_FIELDS if (cfg.agent == "artibrain" or k not in ARTIBRAIN_ONLY)
            and (cfg.agent != "expert" or k != "lead_gain")]
    diff = settings_diff(stored, now, keys, defaults)
    if diff:
        raise ValueError(f"--resume {run_id}: the run was made with other settings, its episodes would not be one "
                         f"method's: {'; '.join(diff)}. Pass the stored values, or a new --run-id")
    codes = list(stored.get("code", ["not recorded"]))  # runs from before the code was recorded
    if code_version() not in codes:
        codes.append(code_version())
    return tuple(lv for lv in LEVELS if lv in set(stored.get("levels", ())) | set(cfg.levels)), codes


def artibrain_config(cfg: EvalConfig, run_id: str) -> ArtiBrainConfig:
    """The agent's settings from an evaluation's: its memory scoped to ``run_id`` under ``--memory-scope
    run``, one memory entry per attempt (at least 3)."""
    return ArtiBrainConfig(reasoner=cfg.reasoner, ablate=tuple(cfg.ablate), retries=cfg.retries, motion=cfg.motion,
                           approach_to=cfg.approach_to, place_open=cfg.place_open, rerank=cfg.rerank,
                           memory_run=run_id if cfg.memory_scope == "run" else None, k=max(3, cfg.retries + 1),
                           lead_gain=cfg.lead_gain)


def evaluate(cfg: EvalConfig) -> EvalSummary:
    """Run every missing episode, store it, commit, then write the results and log them."""
    home = Path(cfg.home) if cfg.home is not None else default_home()
    root = DataRoot(home)
    run_id = cfg.run_id or f"eval-{cfg.agent}-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}"
    run_dir = root.runs_dir / run_id
    dataset = validate_name(f"eval/{run_id.lower()}")
    jobs, unsupported, manifest_path, manifest, per_level = plan_episodes(cfg, home)
    n_points = cfg.n_points
    if n_points is None and cfg.checkpoint is not None:
        from artibench.models.checkpoint import read_checkpoint_config

        n_points = int(read_checkpoint_config(cfg.checkpoint)["meta"].get("cloud_points", 1024))
    recorder = RecorderConfig(n_points=n_points or 1024, pictures=cfg.pictures)
    store = DatasetStore(root, dataset, dataset_features(recorder), fps=CONTROL_FREQ)
    if store.exists() and not cfg.resume:
        raise DatasetExistsError(f"evaluation {run_id!r} already exists at {store.link}; pass --resume to "
                                 "continue it, or another --run-id")
    store.require_features()  # what the run holds is what a resume writes (its n_points is compared below too)
    levels, codes = resumed(cfg, root, run_id) if cfg.resume and store.exists() else (tuple(cfg.levels),
                                                                                        [code_version()])
    run_dir.mkdir(parents=True, exist_ok=True)
    config = {**json.loads(json.dumps(asdict(cfg), default=str)), "levels": list(levels), "code": codes,
              "run_id": run_id,
              "dataset": dataset,
              "manifest": str(manifest_path), "manifest_sha256": manifest.sha256, "episodes_per_level": per_level,
              "suite_sha256": manifest.suite_sha256, "unsupported": unsupported}
    (run_dir / "eval_config.json").write_text(json.dumps(config, indent=2))
    setup = AgentSetup(str(home), dataset, run_id, cfg.agent, cfg.suite,
                       str(cfg.checkpoint) if cfg.checkpoint else None, cfg.affordance, cfg.max_steps,
                       recorder.n_points, artibrain_config(cfg, run_id) if cfg.agent == "artibrain" else None,
                       cfg.lead_gain, cfg.render_backend, cfg.pictures)
    new, wins, memory_added = 0, 0, 0
    tracking = WandbSpec(cfg.wandb_project, cfg.wandb_mode, "eval", run_dir, asdict(cfg))
    with store, tracked_run(root, run_id, "eval", config, str(run_dir.relative_to(home)), tracking) as run:
        known = store.known_uids()
        todo = [j for j in jobs if episode_uid(j[0].env_id, j[0].variation, j[2], "rollout", run_id) not in known]
        todo = gate_variations(todo, unsupported)
        workers = resolve_workers(cfg.workers, len(todo), cfg.executor, cfg.ray_address)
        # one worker runs in this process and leaves a core idle: staging goes to a writer process
        behind = cfg.write_behind and cfg.executor == "local" and workers <= 1
        chunks = [EvalChunk(setup, tuple((spec, seed) for spec, _k, seed in c), behind)
                  for c in chunked(todo, key=lambda j: j[0].variation, size=CHUNK_EPISODES)]
        bar = tqdm(total=len(todo), desc=f"eval {cfg.agent}", unit="ep", disable=not cfg.progress)
        try:
            for _, outcomes in EXECUTORS[cfg.executor](evaluate_chunk, chunks, workers, address=cfg.ray_address):
                new += len(outcomes)
                wins += sum(o.success for o in outcomes)
                bar.update(len(outcomes))
                bar.set_postfix(success=f"{wins}/{new}")
            drain_background_writer()  # every episode staged (or its error raised) before the merge
        finally:
            if behind:  # what the writer holds is staged before the merge, and none lands after it
                with contextlib.suppress(Exception):
                    drain_background_writer()
            close_eval_scene()
            bar.close()
            # what finished is kept, even when a later episode crashed; merged before the catalog is
            # opened, so other runs of the root are not kept waiting for it meanwhile
            pending = store.prepare() if store.staged() else None
            with root.catalog() as catalog:
                if pending is not None:
                    store.install(pending, catalog)
                records = store.manifest()
                # verified articulated successes join the memory (idempotent)
                if grows_memory(cfg.agent, cfg.motion):
                    memory_added = len(ingest(catalog, root, records, make_embedder(DEFAULT_EMBEDDER)))
            table = results_for_run(records, manifest, cfg.seeds, per_level,
                                    label=method_label(cfg.agent, cfg.motion, cfg.ablate), levels=levels)
            run.metrics = {**table.metrics(), "not_simulated": sorted(set(unsupported))}
        write_results(table, run_dir, title=f"{run_id} ({cfg.agent}, {cfg.suite}, split seed {cfg.split_seed})")
        if run.wandb is not None:
            run.wandb.log(table.metrics())
    return EvalSummary(run_id, run_dir, store.link, table, len(records), new, sorted(set(unsupported)), memory_added,
                       workers)
