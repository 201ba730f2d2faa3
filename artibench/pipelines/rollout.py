"""`artibench rollout`: a trained policy closed-loop in the simulator, on held-out seeds of a task.

This measures what the loss cannot: whether the policy opens the drawer. Each episode is the
recorder's loop (``envs/recorder.record_episode``) driven by a ``PolicyController``, which calls the
policy's one evaluation contract, ``predict_action(observation) -> (n_action_steps, Da)``, every
``n_action_steps`` frames on the same streams the dataset stores (state, fused point cloud).

The affordance of an artidiffusion rollout comes from ``AFFORDANCE_SOURCES``. ``oracle`` is the
scripted expert's plan for the episode's scene (its contact point and post-contact trajectory,
computed from simulator state): it isolates the policy's quality from retrieval and transfer. The
agent (ArtiBrain) supplies retrieved-and-transferred affordances through the same observation key.

Writes ``<run dir>/rollouts/<task>-<seed range>.jsonl`` (one line per episode) and returns a summary.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from artibench.datasets import features as F
from artibench.datasets.atomic import write_bytes_atomic
from artibench.datasets.tasks import get_task
from artibench.envs.experts.drawer_expert import ExpertFailure
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, fuse_pointcloud, ground_ids, record_episode, robot_state
from artibench.envs.registry import EXPERTS
from artibench.models.checkpoint import load_policy, read_checkpoint_config, resolve_checkpoint

#: held-out seeds start here by default: generation uses seeds 0 … episodes-1
HELD_OUT_SEED = 100_000


def oracle_affordance(spec) -> Callable:
    """The scripted expert's affordance for the current scene of ``env`` (see the module docstring)."""
    expert = EXPERTS[spec.expert]()

    def source(env) -> dict:
        expert.reset(env)
        return dict(expert.summary()["affordance"])

    return source


AFFORDANCE_SOURCES: dict[str, Callable] = {"oracle": oracle_affordance}


class PolicyController:
    """Drives an env with a policy; the ``Controller`` protocol of ``record_episode``.

    Args:
        policy: an ``ArtiDiffusionPolicy`` in eval mode.
        affordance: env → affordance dict, or ``None`` for a policy without affordance conditioning.
        recorder: the cloud settings (the same as the training dataset's, so inputs match).
        max_steps: frames before the controller gives up.
        sampler / num_steps: the denoising schedule of ``predict_action``.
    """

    def __init__(self, policy, affordance: Callable | None, recorder: RecorderConfig, max_steps: int,
                 sampler: str = "ddim", num_steps: int | None = None):
        self.policy, self.affordance_source, self.recorder = policy, affordance, recorder
        self.max_steps, self.sampler, self.num_steps = max_steps, sampler, num_steps
        self.chunk_ms: list[float] = []

    def reset(self, env) -> None:
        self.env, self.ground, self.queue = env, ground_ids(env), []
        self.policy.reset()
        self.affordance = self.affordance_source(env) if self.affordance_source else None

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        if t >= self.max_steps or (t > 0 and bool(self.env.evaluate()["success"][0])):
            return None  # stop once the task's predicate holds, like ManiSkill's evaluation
        if not self.queue:
            observation = {F.OBS_STATE: robot_state(obs),
                           F.OBS_POINTCLOUD: fuse_pointcloud(obs, self.env, self.recorder, self.ground)}
            if self.affordance is not None:
                observation["affordance"] = self.affordance
            start = time.perf_counter()
            self.queue = list(self.policy.predict_action(observation, self.sampler, self.num_steps, seed=t))
            self.chunk_ms.append((time.perf_counter() - start) * 1000)
        return self.queue.pop(0)


@dataclass
class RolloutConfig:
    """Roll a trained policy out closed-loop on held-out seeds of a task."""

    checkpoint: Path  # a checkpoint directory, or a run directory (its last checkpoint)
    task: str = "open_drawer"  # task id (see `artibench.datasets.tasks`)
    episodes: int = 5
    seed_start: int = HELD_OUT_SEED  # held out: generation uses seeds from 0
    max_steps: int = 200  # frames before an episode counts as failed (demos take ~110)
    affordance: str = "oracle"  # where an artidiffusion policy's affordance comes from
    sampler: str = "ddim"
    num_steps: int | None = None  # denoising steps (default: the checkpoint's num_inference_steps)
    progress: bool = True

    def __post_init__(self) -> None:
        if self.episodes < 1 or self.max_steps < 1:
            raise ValueError("RolloutConfig.episodes and max_steps must be >= 1")
        if self.affordance not in AFFORDANCE_SOURCES:
            raise ValueError(f"RolloutConfig.affordance={self.affordance!r} is not one of {sorted(AFFORDANCE_SOURCES)}")
        get_task(self.task)  # KeyError naming the task


@dataclass
class RolloutSummary:
    checkpoint: Path
    task: str
    episodes: list[dict] = field(default_factory=list)
    results_path: Path | None = None
    chunk_ms: float = float("nan")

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
            f"results     {self.results_path}",
        ])


def rollout(cfg: RolloutConfig) -> RolloutSummary:
    """Run ``cfg.episodes`` closed-loop episodes and write one result line per episode."""
    ckpt = resolve_checkpoint(cfg.checkpoint)
    doc = read_checkpoint_config(ckpt)
    policy = load_policy(ckpt)
    spec = get_task(cfg.task)
    recorder = RecorderConfig(n_points=int(doc["meta"].get("cloud_points", 1024)))
    source = AFFORDANCE_SOURCES[cfg.affordance](spec) if policy.config.use_affordance else None
    controller = PolicyController(policy, source, recorder, cfg.max_steps, cfg.sampler, cfg.num_steps)
    env = make_env(spec)
    rows = []
    try:
        for seed in tqdm(range(cfg.seed_start, cfg.seed_start + cfg.episodes), desc=f"rollout {cfg.task}",
                         unit="ep", disable=not cfg.progress):
            try:
                ep = record_episode(env, controller, seed, spec.variation, spec.level, recorder)
                row = {"seed": seed, "success": ep.success, "failure_reason": ep.failure_reason,
                       "failed_step": ep.failed_step, "frames": ep.num_frames}
            except ExpertFailure as exc:  # the oracle could not plan this scene: no affordance to give
                row = {"seed": seed, "success": False, "failure_reason": f"no_affordance:{exc.reason}",
                       "failed_step": 0, "frames": 0}
            rows.append(row)
    finally:
        env.close()
    run_dir = ckpt.parent.parent
    out = run_dir / "rollouts" / f"{cfg.task}-{cfg.seed_start}-{cfg.seed_start + cfg.episodes - 1}.jsonl"
    out.parent.mkdir(parents=True, exist_ok=True)
    meta = {"checkpoint": str(ckpt), "affordance": cfg.affordance, "sampler": cfg.sampler}
    write_bytes_atomic(out, "".join(json.dumps({**r, **meta}) + "\n" for r in rows).encode())
    return RolloutSummary(ckpt, cfg.task, rows, out, float(np.mean(controller.chunk_ms)) if controller.chunk_ms
                          else float("nan"))
