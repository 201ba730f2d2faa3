"""One demonstration episode, as generation runs it in a worker: simulate, record, stage.

``simulate_chunk`` is what a generation worker runs (in this process or a spawned one, see
``pipelines/executor.py``): each episode of its chunk is simulated by the scripted expert and staged
atomically under its own uid (``DatasetStore.stage``); nothing else is written, so workers never
contend. The scene of a variation is kept between chunks of the same variation in one worker.
``make_record`` and ``sidecar_metadata`` are shared with rollouts and evaluation, so demos and
rollouts are stored, indexed and viewed the same way.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from artibench.datasets.episode import EpisodeRecord, episode_uid
from artibench.datasets.features import episode_features
from artibench.datasets.root import DataRoot
from artibench.datasets.store import DatasetStore
from artibench.datasets.tasks import TaskSpec
from artibench.envs.factory import CAMERA_SIZE, CONTROL_FREQ, DEFAULT_RENDER_BACKEND, make_env, renderer_of
from artibench.envs.physics_gate import PhysicsGateError, require_gate
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.registry import EXPERTS
from artibench.pipelines.stage_writer import background_writer, finish_and_stage


@dataclass(frozen=True)
class Chunk:
    """Episodes for one worker call: consecutive seeds of one variation (picklable)."""

    home: str
    dataset: str
    n_points: int
    keep_failures: bool
    run_id: str
    jobs: tuple[tuple[TaskSpec, int], ...]
    # stage through this process's writer process (``stage_writer``), not in line: for a single
    # in-process worker, whose simulation leaves a core idle
    write_behind: bool = False
    render_backend: str = DEFAULT_RENDER_BACKEND  # where the cameras render (``envs.factory.RENDER_BACKENDS``)


@dataclass(frozen=True)
class Outcome:
    variation: str
    seed: int
    success: bool
    failure_reason: str | None


_SCENE: dict = {}  # this worker's open scene: (variation, render backend) → (env, expert)


def close_scene() -> None:
    """Close the scene this process keeps open (call after the last chunk)."""
    for env, _ in _SCENE.values():
        env.close()
    _SCENE.clear()


def _scene(spec: TaskSpec, render_backend: str):
    key = (spec.variation, render_backend)
    if key not in _SCENE:
        close_scene()
        _SCENE[key] = (make_env(spec, render_backend=render_backend), EXPERTS[spec.expert]())
    return _SCENE[key]


def simulate_chunk(chunk: Chunk) -> list[Outcome]:
    """Simulate and stage every episode of ``chunk``; returns their outcomes in order.

    With ``chunk.write_behind`` the episodes are queued for this process's writer and may still be
    staging when it returns: ``stage_writer.drain_background_writer`` waits for them.
    """
    rec_cfg = RecorderConfig(n_points=chunk.n_points, defer_clouds=chunk.write_behind)
    store = DatasetStore(DataRoot(Path(chunk.home)), chunk.dataset,
                         episode_features(list(rec_cfg.cameras), CAMERA_SIZE, chunk.n_points), fps=CONTROL_FREQ)
    out = []
    for spec, seed in chunk.jobs:
        env, expert = _scene(spec, chunk.render_backend)
        ep = record_episode(env, expert, seed, spec.variation, spec.level, rec_cfg)
        fps = env.unwrapped.control_freq
        record = make_record(spec, seed, ep, dataset=chunk.dataset, source="demo", run_id=chunk.run_id, fps=fps,
                             predicate=env.unwrapped.predicate.key)
        ep.sidecar.metadata = sidecar_metadata(spec, seed, fps, chunk.run_id, record.uid, spec.expert,
                                               renderer=renderer_of(env))
        keep = ep.num_frames > 0 and (ep.success or chunk.keep_failures)
        if chunk.write_behind:
            background_writer().submit(store, record, ep, keep, rec_cfg)
        else:
            finish_and_stage(store, record, ep, keep, rec_cfg)
        out.append(Outcome(spec.variation, seed, bool(ep.success), ep.failure_reason))
    return out


def make_record(spec: TaskSpec, seed: int, ep, *, dataset: str, source: str, run_id: str, fps: int,
                predicate: str) -> EpisodeRecord:
    """The catalog/manifest record of one recorded episode (``ep``: ``envs.recorder.RecordedEpisode``).

    Demos and rollouts share it, so both are stored, indexed and viewed the same way; a rollout's
    uid includes its run id (the same seed under two methods is two episodes).
    """
    uid = episode_uid(spec.env_id, spec.variation, seed, source, "" if source == "demo" else run_id)
    return EpisodeRecord(
        uid=uid, dataset=dataset, task=spec.task, instruction=spec.instruction_for(seed),
        variation=spec.variation, level=spec.level, seed=seed, env_id=spec.env_id,
        env_kwargs=json.dumps(spec.env_kwargs), source=source, run_id=run_id, success=ep.success,
        failure_reason=ep.failure_reason, failed_step=ep.failed_step, predicate=predicate,
        frames=ep.num_frames, fps=fps, sidecar_path="", sidecar_sha256="",
        created_at=datetime.now(UTC).isoformat(), instance=spec.instance, part=spec.part,
        category=spec.category, articulation=spec.articulation, success_any=ep.success_any,
        success_at_reset=ep.success_at_reset,
    )


def sidecar_metadata(spec, seed: int, fps: int, run_id: str, uid: str, controller: str, *, renderer: str
                     ) -> dict[str, str]:
    """The sidecar's ``episode`` metadata record: the episode's identity, readable without the catalog,
    and the renderer its pictures came from (``envs.factory.renderer_of``; absent from
    episodes stored before the GPU renderer existed, which were all rendered on the CPU)."""
    return {
        "uid": uid, "task": spec.task,
        "variation": spec.variation, "level": spec.level, "seed": str(seed), "env_id": spec.env_id,
        "env_kwargs": json.dumps(spec.env_kwargs), "expert": spec.expert, "controller": controller,
        "fps": str(fps),
        "run_id": run_id, "instruction": spec.instruction_for(seed), "renderer": renderer,
    }


def gate_variations(todo: list[tuple], unsupported: list[str], skip_refused: bool = True) -> list[tuple]:
    """``todo`` (tuples of a ``TaskSpec`` first and an episode seed last) without the variations
    the physics gate refuses: an asset enters a dataset or an evaluation only through the gate.

    Each variation is gated once, on its first seed, here in the parent and not in the workers, so
    the verdict cannot depend on how the episodes are sharded. A refused variation is appended to
    ``unsupported`` with the gate's reason (named, never dropped silently), or, with
    ``skip_refused=False``, its ``PhysicsGateError`` is raised.
    """
    refused: set[str] = set()
    firsts: dict[str, tuple] = {}
    for job in todo:
        firsts.setdefault(job[0].variation, job)
    for job in firsts.values():
        try:
            require_gate(job[0], job[-1])
        except PhysicsGateError as exc:
            if not skip_refused:
                raise
            refused.add(job[0].variation)
            unsupported.append(f"{job[0].variation} ({exc})")
    return [j for j in todo if j[0].variation not in refused]
