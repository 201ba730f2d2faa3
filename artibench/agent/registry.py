"""Agents by name: what ``artibench eval NAME`` builds for each task variation.

Each agent registers its settings' type (``ExpertAgentConfig``, ``PolicyAgentConfig``,
``ArtiBrainConfig``: defined, defaulted and validated there only) and a factory. The factory takes
an ``AgentContext`` (the agent's config and what the evaluation knows: the suite, the data root,
the recorder settings) and a variation's ``TaskSpec`` and returns a
controller for ``envs.recorder.record_episode``. Every method is evaluated through the same loop
on the same paired episode seeds, so their numbers compare.

* ``expert``: the variation's scripted expert (the upper reference; it plans from simulator state).
* ``policy``: a trained checkpoint alone. An affordance-conditioned checkpoint gets the expert's
  (oracle) affordance; a ``dp`` checkpoint needs none.
* ``artibrain``: the agent (``agent/artibrain.py``): reasoner, part segmentation, memory retrieval,
  part-aware transfer, ArtiDiffusion, GeoKeyframe and the verifier; ``ArtiBrainConfig.ablate`` switches
  off the reasoner and/or the part segmentation; ``motion == "expert"`` moves the parts
  with their scripted experts instead of the policy (a reference; no checkpoint needed).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from artibench.agent.artibrain import ArtiBrainConfig, ArtiBrainController
from artibench.agent.controllers import AFFORDANCE_SOURCES, DEFAULT_LEAD_GAIN, PolicyController, check_lead_gain
from artibench.datasets.root import DataRoot
from artibench.datasets.suite import Suite
from artibench.datasets.tasks import TaskSpec
from artibench.envs.recorder import RecorderConfig
from artibench.envs.registry import EXPERTS
from artibench.memory_store.embedders import DEFAULT_EMBEDDER


@dataclass(frozen=True)
class ExpertAgentConfig:
    """The variation's scripted expert: the upper reference (it plans from the simulator's state)."""


@dataclass(frozen=True)
class PolicyAgentConfig:
    """A trained checkpoint alone: an affordance-conditioned one (artidiffusion) is given the expert's
    affordance, a dp checkpoint none; it plans no chain."""

    checkpoint: Path  # a run or checkpoint directory, or hf:<org>/<name>[@revision] (a model repo on the Hub)
    affordance: str = "oracle"  # where its affordance comes from (agent.controllers.AFFORDANCE_SOURCES)
    # the executed arm targets are q + lead_gain · (target − q) from the frame's joints q (1: as predicted)
    lead_gain: float = DEFAULT_LEAD_GAIN

    def __post_init__(self) -> None:
        if self.affordance not in AFFORDANCE_SOURCES:
            raise ValueError(f"PolicyAgentConfig.affordance={self.affordance!r} is not one of "
                             f"{sorted(AFFORDANCE_SOURCES)}")
        check_lead_gain(self.lead_gain, "PolicyAgentConfig.lead_gain")


#: an agent's settings: one of the registered configs
AgentConfig = ExpertAgentConfig | PolicyAgentConfig | ArtiBrainConfig


@dataclass
class AgentContext:
    """What an agent factory may use; ``cache`` keeps loaded models across variations."""

    agent: AgentConfig = field(default_factory=ExpertAgentConfig)  # the agent and its settings
    recorder: RecorderConfig = field(default_factory=RecorderConfig)
    max_steps: int = 200
    suite: Suite | None = None  # artibrain: the suite its reasoner and memory speak
    root: DataRoot | None = None  # artibrain: the data root its memory lives in
    embedder: str = DEFAULT_EMBEDDER  # artibrain: the memory's embedder
    cache: dict = field(default_factory=dict)

    def policy(self):
        """The checkpoint's policy, loaded once."""
        checkpoint = getattr(self.agent, "checkpoint", None)
        if checkpoint is None:
            raise ValueError("this agent needs --checkpoint <run dir or checkpoint dir>")
        if "policy" not in self.cache:
            from artibench.models.checkpoint import load_policy  # torch: only when a policy is used

            self.cache["policy"] = load_policy(Path(checkpoint))
        return self.cache["policy"]


def _expert(ctx: AgentContext, spec: TaskSpec):
    return EXPERTS[spec.expert]()


def _policy(ctx: AgentContext, spec: TaskSpec):
    policy, cfg = ctx.policy(), ctx.agent
    source = AFFORDANCE_SOURCES[cfg.affordance](spec) if policy.config.use_affordance else None
    return PolicyController(policy, source, ctx.recorder, ctx.max_steps, name=policy.config.policy_name,
                            lead_gain=cfg.lead_gain)


def _artibrain(ctx: AgentContext, spec: TaskSpec):
    from artibench.agent.reasoner import scene_from_variation, scene_of
    from artibench.memory_store.embedders import make_embedder

    cfg = ctx.agent
    policy = ctx.policy() if cfg.motion != "expert" or cfg.checkpoint is not None else None
    if policy is not None and not policy.config.use_affordance:
        raise ValueError("the artibrain agent needs an affordance-conditioned checkpoint (policy artidiffusion), "
                         f"{cfg.checkpoint} is {policy.config.policy_name}")
    suite, root = ctx.suite, ctx.root
    if suite is None or root is None:
        raise ValueError("the artibrain agent needs the suite and the data root in its AgentContext")
    if spec.instance not in suite.instances:
        raise ValueError(f"task {spec.task!r}: instance {spec.instance!r} is not in suite {suite.name!r}")
    if "embedder" not in ctx.cache:
        ctx.cache["embedder"] = make_embedder(ctx.embedder)
    inst = suite.instances[spec.instance]
    # the scene as the reasoner sees it: the articulated object and the variation's items
    scene = (scene_from_variation(suite, suite.variations[spec.variation]) if spec.variation in suite.variations
             else scene_of(suite, spec.instance))
    return ArtiBrainController(policy, cfg, suite, scene, {p.id: p.joint for p in inst.parts}, spec.articulation,
                               root, ctx.cache["embedder"], ctx.recorder, ctx.max_steps, expert=spec.expert)


@dataclass(frozen=True)
class Agent:
    """A registered agent: its settings' type and the factory(context, spec) → controller."""

    config: type
    build: Callable[[AgentContext, TaskSpec], object]
    # its verified successes are appended to the memory bank during evaluation (as in the paper)
    grows_memory: bool = False


#: agent name → its config type and factory; the name is the `artibench eval <agent>` subcommand
AGENTS: dict[str, Agent] = {"expert": Agent(ExpertAgentConfig, _expert),
                            "policy": Agent(PolicyAgentConfig, _policy),
                            "artibrain": Agent(ArtiBrainConfig, _artibrain, grows_memory=True)}


def agent_name(cfg: AgentConfig) -> str:
    """The registered name of the agent ``cfg`` configures."""
    for name, agent in AGENTS.items():
        if type(cfg) is agent.config:
            return name
    raise ValueError(f"{type(cfg).__name__} is not a registered agent config; known: {sorted(AGENTS)}")


def grows_memory(agent: str, motion: str | None) -> bool:
    """Whether an evaluation of ``agent`` with ``motion`` adds its verified successes to the memory: a
    scripted-motion reference (``motion = "expert"``) acted with the experts' affordances, not the
    agent's, so it does not (the one rule evaluation and ``doctor`` both apply)."""
    return agent in AGENTS and AGENTS[agent].grows_memory and motion != "expert"


def make_agent(ctx: AgentContext, spec: TaskSpec):
    """A controller of the agent ``ctx.agent`` configures, for ``spec``."""
    return AGENTS[agent_name(ctx.agent)].build(ctx, spec)
