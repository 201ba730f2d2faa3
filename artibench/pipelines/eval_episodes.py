"""Evaluation episodes as a worker runs them: build the agent, simulate, record, stage.

``evaluate_chunk`` is what an evaluation worker runs (in this process or a spawned one, see
``pipelines/executor.py``), the counterpart of ``episodes.simulate_chunk`` for agents: every
episode of its chunk is run by the chunk's agent and staged atomically under its own uid; nothing
else is written, so workers never contend, and the caller commits the staged episodes in a fixed
order — the evaluation dataset is the same for any number of workers.

A worker keeps its agent context (the loaded policy) across chunks of the same run, and the scene
and agent of a variation across consecutive chunks of that variation. Memory retrieval (ArtiBrain)
opens the catalog read-only per episode; the memory only grows after the run's episodes are
committed, so what a worker retrieves does not depend on the order the chunks ran in.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from artibench.agent.registry import AgentConfig, AgentContext, agent_name, make_agent
from artibench.datasets.root import DataRoot
from artibench.datasets.store import DatasetStore
from artibench.datasets.suite import load_suite
from artibench.datasets.tasks import TaskSpec
from artibench.envs.factory import CONTROL_FREQ, DEFAULT_RENDER_BACKEND, episode_budget, make_env, renderer_of
from artibench.envs.recorder import RecorderConfig, dataset_features, record_episode
from artibench.pipelines.episodes import make_record, sidecar_metadata
from artibench.pipelines.stage_writer import background_writer, finish_and_stage


@dataclass(frozen=True)
class AgentSetup:
    """What every worker of one evaluation needs to build its agents (picklable, hashable): the agent's
    config as the evaluation resolved it, and where its episodes go."""

    home: str
    dataset: str
    run_id: str
    agent: AgentConfig
    suite: str
    max_steps: int | None  # every episode's frame budget; None: its env's (``envs.factory.episode_budget``)
    n_points: int
    render_backend: str = DEFAULT_RENDER_BACKEND  # where the cameras render (``envs.factory.RENDER_BACKENDS``)
    pictures: str = "all"  # which frames' cameras are rendered and stored (``envs.recorder.PICTURE_MODES``)

    def context(self) -> AgentContext:
        return AgentContext(agent=self.agent, recorder=RecorderConfig(n_points=self.n_points),
                            suite=load_suite(self.suite), root=DataRoot(Path(self.home)))


@dataclass(frozen=True)
class EvalChunk:
    """Episodes for one worker call: consecutive (spec, episode seed) jobs of one variation."""

    setup: AgentSetup
    jobs: tuple[tuple[TaskSpec, int], ...]
    write_behind: bool = False  # stage through this process's writer process (``stage_writer``)


@dataclass(frozen=True)
class EvalOutcome:
    variation: str
    seed: int
    success: bool
    failure_reason: str | None


_CONTEXT: dict[AgentSetup, AgentContext] = {}  # this worker's agent context (its loaded policy)
_SCENE: dict = {}  # this worker's open scene: (setup, variation) → (env, agent)


def close_eval_scene() -> None:
    """Close the scene this process keeps open and forget its agent context (after the last chunk)."""
    for env, _ in _SCENE.values():
        env.close()
    _SCENE.clear()
    _CONTEXT.clear()


def _scene(setup: AgentSetup, spec: TaskSpec):
    key = (setup, spec.variation)
    if key not in _SCENE:
        for env, _ in _SCENE.values():
            env.close()
        _SCENE.clear()
        if setup not in _CONTEXT:
            _CONTEXT.clear()
            _CONTEXT[setup] = setup.context()
        # the agent's own budget is the episode's (its loaded policy is shared through the context's cache)
        ctx = replace(_CONTEXT[setup], max_steps=episode_budget(spec, setup.max_steps))
        _SCENE[key] = (make_env(spec, render_backend=setup.render_backend), make_agent(ctx, spec))
    return _SCENE[key]


def evaluate_chunk(chunk: EvalChunk) -> list[EvalOutcome]:
    """Run and stage every episode of ``chunk``; returns their outcomes in order.

    With ``chunk.write_behind`` the episodes may still be staging when it returns
    (``stage_writer.drain_background_writer`` waits for them).
    """
    setup = chunk.setup
    recorder = RecorderConfig(n_points=setup.n_points, defer_clouds=chunk.write_behind, pictures=setup.pictures)
    store = DatasetStore(DataRoot(Path(setup.home)), setup.dataset, dataset_features(recorder), fps=CONTROL_FREQ)
    out = []
    for spec, seed in chunk.jobs:
        env, agent = _scene(setup, spec)
        if hasattr(agent, "set_episode"):  # an agent that reads the instruction
            agent.set_episode(seed, spec.instruction_for(seed))
        ep = record_episode(env, agent, seed, spec.variation, spec.level, recorder,
                            max_frames=episode_budget(spec, setup.max_steps))
        fps = env.unwrapped.control_freq
        record = make_record(spec, seed, ep, dataset=setup.dataset, source="rollout", run_id=setup.run_id, fps=fps,
                             predicate=env.unwrapped.predicate.key)
        ep.sidecar.metadata = sidecar_metadata(spec, seed, fps, setup.run_id, record.uid, agent_name(setup.agent),
                                               renderer=renderer_of(env))
        if chunk.write_behind:
            background_writer().submit(store, record, ep, ep.num_frames > 0, recorder)
        else:
            finish_and_stage(store, record, ep, ep.num_frames > 0, recorder)
        out.append(EvalOutcome(spec.variation, seed, bool(ep.success), ep.failure_reason))
    return out
