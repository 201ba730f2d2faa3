"""Agents by name: what ``artibench eval --agent NAME`` builds for each task variation.

An agent factory takes an ``AgentContext`` (what the evaluation knows: the suite, the data root,
the checkpoint, the recorder settings) and a variation's ``TaskSpec`` and returns a
controller for ``envs.recorder.record_episode``. Every method is evaluated through the same loop
on the same paired episode seeds, so their numbers compare.

* ``expert``: the variation's scripted expert (the upper reference; it plans from simulator state).
* ``policy``: a trained checkpoint alone. An affordance-conditioned checkpoint gets the expert's
  (oracle) affordance; a ``dp`` checkpoint needs none.
* ``artibrain``: the agent (``agent/artibrain.py``): reasoner, part segmentation, memory retrieval,
  part-aware transfer, ArtiDiffusion, GeoKeyframe and the verifier; ``artibrain.ablate`` switches
  off the reasoner and/or the part segmentation; ``artibrain.motion == "expert"`` moves the parts
  with their scripted experts instead of the policy (a reference; no checkpoint needed).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from artibench.agent.artibrain import ArtiBrainConfig, ArtiBrainController
from artibench.agent.controllers import AFFORDANCE_SOURCES, PolicyController, default_lead_gain
from artibench.datasets.root import DataRoot
from artibench.datasets.suite import Suite
from artibench.datasets.tasks import TaskSpec
from artibench.envs.recorder import RecorderConfig
from artibench.envs.registry import EXPERTS
from artibench.memory_store.embedders import DEFAULT_EMBEDDER


@dataclass
class AgentContext:
    """What an agent factory may use; ``cache`` keeps loaded models across variations."""

    checkpoint: Path | None = None
    recorder: RecorderConfig = field(default_factory=RecorderConfig)
    max_steps: int = 200
    affordance: str = "oracle"
    # the policy controller's gain on the arm's targets; None: controllers.default_lead_gain(agent)
    # (DEFAULT_LEAD_GAIN for the policy alone, 1 for artibrain)
    lead_gain: float | None = None
    suite: Suite | None = None  # artibrain: the suite its reasoner and memory speak
    root: DataRoot | None = None  # artibrain: the data root its memory lives in
    artibrain: ArtiBrainConfig | None = None  # artibrain: its settings (None: the defaults)
    embedder: str = DEFAULT_EMBEDDER  # artibrain: the memory's embedder
    cache: dict = field(default_factory=dict)

    def policy(self):
        """The checkpoint's policy, loaded once."""
        if self.checkpoint is None:
            raise ValueError("this agent needs --checkpoint <run dir or checkpoint dir>")
        if "policy" not in self.cache:
            from artibench.models.checkpoint import load_policy  # torch: only when a policy is used

            self.cache["policy"] = load_policy(self.checkpoint)
        return self.cache["policy"]


def _expert(ctx: AgentContext, spec: TaskSpec):
    return EXPERTS[spec.expert]()


def _policy(ctx: AgentContext, spec: TaskSpec):
    policy = ctx.policy()
    source = AFFORDANCE_SOURCES[ctx.affordance](spec) if policy.config.use_affordance else None
    return PolicyController(policy, source, ctx.recorder, ctx.max_steps, name=policy.config.policy_name,
                            lead_gain=default_lead_gain("policy") if ctx.lead_gain is None else ctx.lead_gain)


def _artibrain(ctx: AgentContext, spec: TaskSpec):
    from artibench.agent.reasoner import scene_from_variation, scene_of
    from artibench.memory_store.embedders import make_embedder

    cfg = ctx.artibrain or ArtiBrainConfig(
        lead_gain=default_lead_gain("artibrain") if ctx.lead_gain is None else ctx.lead_gain)
    policy = ctx.policy() if cfg.motion != "expert" or ctx.checkpoint is not None else None
    if policy is not None and not policy.config.use_affordance:
        raise ValueError("--agent artibrain needs an affordance-conditioned checkpoint (policy artidiffusion), "
                         f"{ctx.checkpoint} is {policy.config.policy_name}")
    suite, root = ctx.suite, ctx.root
    if suite is None or root is None:
        raise ValueError("--agent artibrain needs the suite and the data root in its AgentContext")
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


#: agent name → factory(context, spec) → controller
AGENTS: dict[str, Callable[[AgentContext, TaskSpec], object]] = {"expert": _expert, "policy": _policy,
                                                                 "artibrain": _artibrain}

#: which memory entries an evaluation retrieves: ``run`` the demonstrations and its own verified
#: rollouts (runs in one data root stay independent: an ablation does not draw on the full agent's
#: growth), ``all`` every entry of the bank (memory accumulated over evaluations)
MEMORY_SCOPES = ("run", "all")

#: agents that need a checkpoint
NEEDS_CHECKPOINT = {"policy", "artibrain"}
#: agents whose verified successes are appended to the memory bank during evaluation (as in the paper)
GROWS_MEMORY = {"artibrain"}


def grows_memory(agent: str, motion: str | None) -> bool:
    """Whether an evaluation of ``agent`` with ``motion`` adds its verified successes to the memory: a
    scripted-motion reference (``motion = "expert"``) acted with the experts' affordances, not the
    agent's, so it does not (the one rule evaluation and ``doctor`` both apply)."""
    return agent in GROWS_MEMORY and motion != "expert"


def make_agent(name: str, ctx: AgentContext, spec: TaskSpec):
    """A controller of agent ``name`` for ``spec``; an unknown name lists the known ones."""
    if name not in AGENTS:
        raise ValueError(f"unknown agent {name!r}; known: {sorted(AGENTS)}")
    return AGENTS[name](ctx, spec)
