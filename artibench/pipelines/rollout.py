"""`artibench rollout`: a trained policy closed-loop in the simulator, on held-out seeds of a task.

This measures what the loss cannot: whether the policy opens the drawer. Each episode is the
recorder's loop (``envs/recorder.record_episode``) driven by a ``PolicyController``
(``agent/controllers.py``), which calls the
policy's one evaluation contract, ``predict_action(observation) -> (n_action_steps, Da)``, every
``n_action_steps`` frames on the same streams the dataset stores (state, fused point cloud).

The affordance of an artidiffusion rollout comes from ``AFFORDANCE_SOURCES``. ``oracle`` is the
scripted expert's plan for the episode's scene (its contact point and post-contact trajectory,
computed from simulator state): it isolates the policy's quality from retrieval and transfer. The
agent (ArtiBrain) supplies retrieved-and-transferred affordances through the same observation key.

Every episode is stored exactly like a demonstration, failures included (their frames are what
failure inspection looks at): dataset ``rollouts/<run id>`` (LeRobot v3 + one MCAP sidecar per
episode, whose plan says which controller ran), a catalog row per episode (``source = 'rollout'``,
success, failure reason, failed step) and a catalog run (kind ``rollout``, metrics = success rate).
``artibench failures --run <run id>`` and ``artibench view`` read them back. A results summary also
goes to ``<train run dir>/rollouts/<task>-<seed range>.jsonl`` (one line per episode).
"""

from __future__ import annotations

import contextlib
import json
from dataclasses import asdict, dataclass, field, fields, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import Annotated

import numpy as np
import tyro
from tqdm.auto import tqdm

from artibench.agent.controllers import AFFORDANCE_SOURCES, PolicyController
from artibench.agent.registry import PolicyAgentConfig
from artibench.datasets.atomic import write_bytes_atomic
from artibench.datasets.episode import episode_uid
from artibench.datasets.root import DataRoot, default_home, validate_name
from artibench.datasets.store import DatasetExistsError, DatasetStore
from artibench.datasets.tasks import get_task
from artibench.envs.factory import (
    CONTROL_FREQ,
    DEFAULT_RENDER_BACKEND,
    check_render_backend,
    make_env,
    renderer_of,
)
from artibench.envs.recorder import PICTURE_MODES, RecorderConfig, dataset_features, record_episode
from artibench.models.checkpoint import load_policy, read_checkpoint_config, resolve_checkpoint
from artibench.pipelines.dataset_card import describe
from artibench.pipelines.episodes import make_record, sidecar_metadata
from artibench.pipelines.runs import settings_diff, stored_run_config
from artibench.pipelines.stage_writer import background_writer, drain_background_writer
from artibench.pipelines.tracked_run import tracked_run

#: held-out seeds start here by default: generation uses seeds 0 … episodes-1
HELD_OUT_SEED = 100_000
#: the settings that make a rollout run's episodes one policy's: a ``--resume`` must repeat them
#: (the seed range may change: a resume adds seeds)
EPISODE_FIELDS = ("task", "checkpoint", "affordance", "sampler", "num_steps", "max_steps", "lead_gain",
                  "render_backend", "pictures")


@dataclass
class RolloutConfig:
    """Roll a trained policy out closed-loop on held-out seeds of a task."""

    # the policy and how it acts: the settings of ``eval policy`` (checkpoint, affordance, lead gain)
    policy: Annotated[PolicyAgentConfig, tyro.conf.arg(name="")]
    task: str = "open_drawer"  # task id (see `artibench.datasets.tasks`)
    episodes: int = 5
    seed_start: int = HELD_OUT_SEED  # held out: generation uses seeds from 0
    max_steps: int = 200  # frames before an episode counts as failed (demos take ~110)
    sampler: str = "ddim"  # ddim (the checkpoint's inference steps) | ddpm (every training step)
    num_steps: int | None = None  # denoising steps (default: the checkpoint's num_inference_steps)
    run_id: str | None = None  # default: rollout-<train run>-<UTC time>; the dataset is rollouts/<run_id>
    resume: bool = False  # add the missing seeds to an existing rollout run (its settings; others are refused)
    home: Path | None = None  # data root; default: the one holding the checkpoint, else $ARTIBENCH_HOME
    render_backend: str = DEFAULT_RENDER_BACKEND  # where the cameras render: cpu (lavapipe) | gpu (CUDA's Vulkan)
    # which frames' cameras are rendered and stored: observed (those the policy reads; `view` renders the rest
    # from the stored states) | all (every frame, stored as videos and clouds: rollouts to train on)
    pictures: str = "observed"
    progress: bool = True  # progress bars on stderr

    def __post_init__(self) -> None:
        if self.episodes < 1 or self.max_steps < 1:
            raise ValueError("RolloutConfig.episodes and max_steps must be >= 1")
        if self.seed_start < 0:
            raise ValueError(f"RolloutConfig.seed_start must be >= 0, got {self.seed_start}")
        if self.resume and not self.run_id:
            raise ValueError("RolloutConfig.resume needs the run_id of the rollout run to continue")
        if self.run_id is not None:
            validate_name(f"rollouts/{self.run_id.lower()}")
        check_render_backend(self.render_backend, "RolloutConfig.render_backend")
        if self.pictures not in PICTURE_MODES:
            raise ValueError(f"RolloutConfig.pictures={self.pictures!r} is not one of {' | '.join(PICTURE_MODES)}")
        get_task(self.task)  # KeyError naming the task

    def flat(self) -> dict:
        """The settings as one flat JSON-able dict, the policy's among them: how a run stores them."""
        doc = json.loads(json.dumps(asdict(self), default=str))
        return {**{k: v for k, v in doc.items() if k != "policy"}, **doc["policy"]}


@dataclass
class RolloutSummary:
    checkpoint: Path
    task: str
    episodes: list[dict] = field(default_factory=list)
    results_path: Path | None = None
    chunk_ms: float = float("nan")
    run_id: str = ""
    dataset: str = ""
    dataset_path: Path | None = None
    catalog_path: Path | None = None

    @property
    def success_rate(self) -> float:
        return sum(e["success"] for e in self.episodes) / max(len(self.episodes), 1)

    def render(self) -> str:
        reasons: dict[str, int] = {}
        for e in self.episodes:
            if not e["success"]:
                reasons[e["failure_reason"]] = reasons.get(e["failure_reason"], 0) + 1
        seeds = [e["seed"] for e in self.episodes]
        return "\n".join([
            f"checkpoint  {self.checkpoint}",
            f"task        {self.task}, seeds {min(seeds)}…{max(seeds)}",
            f"success     {sum(e['success'] for e in self.episodes)}/{len(self.episodes)} "
            f"({100 * self.success_rate:.0f} %)" + (f"; failures {reasons}" if reasons else ""),
            f"policy      {self.chunk_ms:.1f} ms per action chunk (mean)",
            f"run         {self.run_id}  (inspect: artibench failures --run {self.run_id})",
            f"dataset     {self.dataset}  →  {self.dataset_path}",
            f"catalog     {self.catalog_path}",
            f"results     {self.results_path}",
        ])


def _home_of(ckpt: Path, cfg: RolloutConfig) -> Path:
    """The data root: as given, else the one whose ``runs/`` holds the checkpoint, else the default."""
    if cfg.home is not None:
        return Path(cfg.home)
    run_dir = ckpt.parent.parent
    return run_dir.parent.parent if run_dir.parent.name == "runs" else default_home()


def require_same_settings(cfg: RolloutConfig, root: DataRoot, run_id: str, ckpt: Path, num_steps: int) -> None:
    """Refuse to resume rollout run ``run_id`` with settings other than those its episodes ran with.

    ``ckpt`` is the resolved checkpoint and ``num_steps`` the denoising steps this call uses (the
    checkpoint's own when ``cfg.num_steps`` is None): a stored run compares as it ran, a field it
    predates at the value it ran with.

    Raises:
        ValueError: a field of ``EPISODE_FIELDS`` differs; the message names each with both values.
            Nothing is written.
    """
    stored = stored_run_config(root, run_id, "rollout")
    if stored is None:  # killed before its catalog row was written: nothing to compare with
        return
    if stored.get("num_steps") is None:  # it ran with its checkpoint's steps; a changed checkpoint is named anyway
        stored["num_steps"] = num_steps
    now = {**cfg.flat(), "checkpoint": str(ckpt), "num_steps": num_steps}
    defaults = {f.name: f.default for f in (*fields(RolloutConfig), *fields(PolicyAgentConfig))}
    diff = settings_diff(stored, now, EPISODE_FIELDS, defaults)
    if diff:
        raise ValueError(f"--resume {run_id}: the rollout run was made with other settings, its episodes would not "
                         f"be one policy's: {'; '.join(diff)}. Pass the stored values, or a new --run-id")


def rollout(cfg: RolloutConfig) -> RolloutSummary:
    """Run ``cfg.episodes`` closed-loop episodes, store each one, and write one result line per episode."""
    ckpt = resolve_checkpoint(cfg.policy.checkpoint)
    doc = read_checkpoint_config(ckpt)
    home = _home_of(ckpt, cfg)
    root = DataRoot(home)
    train_run = str(doc["meta"].get("run_id", ckpt.parent.parent.name))
    run_id = cfg.run_id or f"rollout-{train_run}-{datetime.now(UTC).strftime('%Y%m%dT%H%M%S')}"
    dataset = validate_name(f"rollouts/{run_id.lower()}")
    spec = get_task(cfg.task)
    recorder = RecorderConfig(n_points=int(doc["meta"].get("cloud_points", 1024)), pictures=cfg.pictures)
    store = DatasetStore(root, dataset, dataset_features(recorder), fps=CONTROL_FREQ)
    if store.exists() and not cfg.resume:
        raise DatasetExistsError(f"rollout run {run_id!r} already exists at {store.link}; pass --resume to add "
                                 "missing seeds, or another --run-id")
    store.require_features()  # a resume with another checkpoint's cloud size fails here, not at the merge
    policy = load_policy(ckpt)
    if cfg.resume:
        require_same_settings(cfg, root, run_id, ckpt, policy.denoising_steps(cfg.sampler, cfg.num_steps))
    source = AFFORDANCE_SOURCES[cfg.policy.affordance](spec) if policy.config.use_affordance else None
    name = policy.config.policy_name
    controller = PolicyController(policy, source, recorder, cfg.max_steps, cfg.sampler, cfg.num_steps, name,
                                  lead_gain=cfg.policy.lead_gain)
    seeds = range(cfg.seed_start, cfg.seed_start + cfg.episodes)
    meta = {"checkpoint": str(ckpt), "affordance": cfg.policy.affordance, "sampler": cfg.sampler,
            "lead_gain": cfg.policy.lead_gain}
    rows = []
    config = {**cfg.flat(), **meta, "train_run": train_run}
    with store, tracked_run(root, run_id, "rollout", config, str(store.link.relative_to(home))) as run:
        known = store.known_uids()
        env = make_env(spec, render_backend=cfg.render_backend)
        behind = replace(recorder, defer_clouds=True)  # the clouds are sampled in the writer
        try:
            for seed in tqdm(seeds, desc=f"rollout {cfg.task}", unit="ep", disable=not cfg.progress):
                if episode_uid(spec.env_id, spec.variation, seed, "rollout", run_id) in known:
                    continue
                ep = record_episode(env, controller, seed, spec.variation, spec.level, behind, max_frames=cfg.max_steps)
                if ep.failure_reason and ep.num_frames == 0 and source is not None and not controller.affordance:
                    ep.failure_reason = f"no_affordance:{ep.failure_reason}"  # the oracle could not plan it
                fps = env.unwrapped.control_freq
                record = make_record(spec, seed, ep, dataset=dataset, source="rollout", run_id=run_id, fps=fps,
                                     predicate=env.unwrapped.predicate.key)
                ep.sidecar.metadata = sidecar_metadata(spec, seed, fps, run_id, record.uid, f"{name}:{ckpt}",
                                                       renderer=renderer_of(env))
                # staged by the writer process while the next episode runs (``stage_writer``)
                background_writer().submit(store, record, ep, ep.num_frames > 0, behind)
            drain_background_writer()
        finally:
            with contextlib.suppress(Exception):  # staged before the merge; none lands after it
                drain_background_writer()
            env.close()
            # what finished is kept, even when a later episode crashed (merged outside the catalog's lock)
            store.describe = describe(root, store.name)  # the card of the version it commits
            pending = store.prepare() if store.staged() else None
            with root.catalog() as catalog:
                if pending is not None:
                    store.install(pending, catalog)
                records = store.manifest()  # the run's episodes: this call's seeds and any a resume kept
            rows = [{"seed": r.seed, "success": r.success, "failure_reason": r.failure_reason,
                     "failed_step": r.failed_step, "frames": r.frames, "uid": r.uid}
                    for r in records if r.seed in seeds]
            wins = sum(r.success for r in records)
            run.metrics = {"episodes": len(records), "successes": wins, "success_rate": wins / max(len(records), 1)}
    out = ckpt.parent.parent / "rollouts" / f"{cfg.task}-{seeds[0]}-{seeds[-1]}.jsonl"
    out.parent.mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(out, "".join(json.dumps({**r, **meta, "run_id": run_id}) + "\n" for r in rows).encode())
    chunk = float(np.mean(controller.chunk_ms)) if controller.chunk_ms else float("nan")
    return RolloutSummary(ckpt, cfg.task, rows, out, chunk, run_id, dataset, store.link, root.catalog_path)
