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
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from pathlib import Path

from tqdm.auto import tqdm

from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.registry import AgentConfig, grows_memory
from artibench.datasets.episode import episode_uid
from artibench.datasets.features import LEVELS
from artibench.datasets.provenance import code_version
from artibench.datasets.root import DataRoot, default_home, validate_name
from artibench.datasets.splits import eval_manifest, write_manifest
from artibench.datasets.store import DatasetExistsError, DatasetStore
from artibench.datasets.suite import load_suite
from artibench.envs.factory import CONTROL_FREQ
from artibench.envs.recorder import RecorderConfig, dataset_features
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for
from artibench.memory_store.bank import ingest
from artibench.memory_store.embedders import DEFAULT_EMBEDDER, make_embedder
from artibench.pipelines.dataset_card import describe
from artibench.pipelines.episodes import gate_variations
from artibench.pipelines.eval_config import (
    EvalConfig,
    defaults_of,
    episode_keys,
    flat_run_config,
    run_config,
)
from artibench.pipelines.eval_episodes import AgentSetup, EvalChunk, close_eval_scene, evaluate_chunk
from artibench.pipelines.executor import EXECUTORS, chunked, resolve_workers
from artibench.pipelines.results import ResultsTable, method_label, results_for_run, write_results
from artibench.pipelines.runs import settings_diff, stored_run_config
from artibench.pipelines.stage_writer import drain_background_writer
from artibench.pipelines.tracked_run import WandbSpec, tracked_run

__all__ = ["EvalConfig", "EvalSummary", "evaluate"]

CHUNK_EPISODES = 1  # episodes per worker call (a worker keeps its scene between calls of one variation)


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
    diff = settings_diff(stored, flat_run_config(run_config(cfg)), episode_keys(cfg), defaults_of(cfg))
    if diff:
        raise ValueError(f"--resume {run_id}: the run was made with other settings, its episodes would not be one "
                         f"method's: {'; '.join(diff)}. Pass the stored values, or a new --run-id")
    codes = list(stored.get("code", ["not recorded"]))  # runs from before the code was recorded
    if code_version() not in codes:
        codes.append(code_version())
    return tuple(lv for lv in LEVELS if lv in set(stored.get("levels", ())) | set(cfg.levels)), codes


def agent_for_run(agent: AgentConfig, run_id: str) -> AgentConfig:
    """The agent as run ``run_id`` runs it: ArtiBrain's memory scoped to the run under ``--memory-scope run``."""
    if isinstance(agent, ArtiBrainConfig):
        return replace(agent, memory_run=run_id if agent.memory_scope == "run" else None)
    return agent


def evaluate(cfg: EvalConfig) -> EvalSummary:
    """Run every missing episode, store it, commit, then write the results and log them."""
    home = Path(cfg.home) if cfg.home is not None else default_home()
    root = DataRoot(home)
    name, checkpoint = cfg.agent_name, getattr(cfg.agent, "checkpoint", None)
    run_id = cfg.run_id or f"eval-{name}-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}"
    run_dir = root.runs_dir / run_id
    dataset = validate_name(f"eval/{run_id.lower()}")
    jobs, unsupported, manifest_path, manifest, per_level = plan_episodes(cfg, home)
    n_points = cfg.n_points
    if n_points is None and checkpoint is not None:
        from artibench.models.checkpoint import read_checkpoint_config

        n_points = int(read_checkpoint_config(checkpoint)["meta"].get("cloud_points", 1024))
    recorder = RecorderConfig(n_points=n_points or 1024, pictures=cfg.pictures)
    store = DatasetStore(root, dataset, dataset_features(recorder), fps=CONTROL_FREQ)
    if store.exists() and not cfg.resume:
        raise DatasetExistsError(f"evaluation {run_id!r} already exists at {store.link}; pass --resume to "
                                 "continue it, or another --run-id")
    store.require_features()  # what the run holds is what a resume writes (its n_points is compared below too)
    levels, codes = resumed(cfg, root, run_id) if cfg.resume and store.exists() else (tuple(cfg.levels),
                                                                                        [code_version()])
    run_dir.mkdir(parents=True, exist_ok=True)
    config = {**run_config(cfg), "levels": list(levels), "code": codes,
              "run_id": run_id,
              "dataset": dataset,
              "manifest": str(manifest_path), "manifest_sha256": manifest.sha256, "episodes_per_level": per_level,
              "suite_sha256": manifest.suite_sha256, "unsupported": unsupported}
    (run_dir / "eval_config.json").write_text(json.dumps(config, indent=2))
    flat = flat_run_config(config)
    setup = AgentSetup(str(home), dataset, run_id, agent_for_run(cfg.agent, run_id), cfg.suite, cfg.max_steps,
                       recorder.n_points, cfg.render_backend, cfg.pictures)
    new, wins, memory_added = 0, 0, 0
    tracking = WandbSpec(cfg.wandb_project, cfg.wandb_mode, "eval", run_dir, run_config(cfg))
    with store, tracked_run(root, run_id, "eval", config, str(run_dir.relative_to(home)), tracking) as run:
        known = store.known_uids()
        todo = [j for j in jobs if episode_uid(j[0].env_id, j[0].variation, j[2], "rollout", run_id) not in known]
        todo = gate_variations(todo, unsupported)
        workers = resolve_workers(cfg.workers, len(todo), cfg.executor, cfg.ray_address)
        # one worker runs in this process and leaves a core idle: staging goes to a writer process
        behind = cfg.write_behind and cfg.executor == "local" and workers <= 1
        chunks = [EvalChunk(setup, tuple((spec, seed) for spec, _k, seed in c), behind)
                  for c in chunked(todo, key=lambda j: j[0].variation, size=CHUNK_EPISODES)]
        bar = tqdm(total=len(todo), desc=f"eval {name}", unit="ep", disable=not cfg.progress)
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
            store.describe = describe(root, store.name)  # the card of the version it commits
            pending = store.prepare() if store.staged() else None
            with root.catalog() as catalog:
                if pending is not None:
                    store.install(pending, catalog)
                records = store.manifest()
                # verified articulated successes join the memory (idempotent)
                if grows_memory(name, flat["motion"]):
                    memory_added = len(ingest(catalog, root, records, make_embedder(DEFAULT_EMBEDDER)))
            table = results_for_run(records, manifest, cfg.seeds, per_level,
                                    label=method_label(name, flat["motion"], flat.get("ablate", ())), levels=levels)
            run.metrics = {**table.metrics(), "not_simulated": sorted(set(unsupported))}
        write_results(table, run_dir, title=f"{run_id} ({name}, {cfg.suite}, split seed {cfg.split_seed})")
        if run.wandb is not None:
            run.wandb.log(table.metrics())
    return EvalSummary(run_id, run_dir, store.link, table, len(records), new, sorted(set(unsupported)), memory_added,
                       workers)
