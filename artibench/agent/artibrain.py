"""ArtiBrain closed-loop: reasoner → per-step hybrid controller → verifier, over every step of the plan.

Per episode (a ``Controller`` of ``envs.recorder.record_episode``):

1. **Reason**: the instruction and the scene's objects (the articulated object and its items) →
   a plan of steps (``reasoner.py``): ``open``/``close`` a part, ``pick`` an item, ``place`` it in a part.
2. **Act** on each step in turn with its runner (``steps.py``), built on a ``StepContext`` and
   started on the observation the step begins from; the runner's ``StepReport`` (its log, phases,
   events, timing, affordance) is merged into the episode's sidecar (``step_context.py``):
   * articulated steps: the part is segmented (``SEGMENTERS``; ``sim`` = the simulator's per-link
     segmentation, the default; a learned segmenter registers under another name) in the camera
     that sees most of it; the top-``k`` memory entries of the part's bucket that did the same
     primitive are retrieved by the embedding of that view (``memory_store.bank.MemoryBank.query``);
     the best entry's contact point and trajectory are transferred onto the part (``transfer.py``);
     ArtiDiffusion acts conditioned on that affordance (``controllers.PolicyController``);
   * rigid steps: GeoKeyframe (``geokeyframe.py``): grasps scored on the item's segmented cloud,
     the receptacle's floor found in its cloud, keyframes through the arm's IK.
3. **Verify** after each step (``verifier.py``): an unmet articulated step is refined (the next
   retrieved entry) and retried, an unmet pick is planned again, each up to ``retries`` times;
   then the episode ends with ``step_failed:<primitive>`` (or the planner's own reason, e.g.
   ``pick.not_seen``). Every step met: done.

``motion="approach"`` (the default) moves the arm by keyframes to the transferred pre-grasp pose,
then in a straight line to the transferred grasp, before ArtiDiffusion takes over
(``steps.ApproachStep``): keyframes for free-space motion, the policy for the contact-rich part.
``motion="policy"`` has ArtiDiffusion act from the episode's first frame. ``motion="trajectory"``
follows the transferred trajectory by keyframes after the approach (``trajectory_step.py``; the
policy acts only where there is no grasp to follow from). ``motion="expert"``
swaps ArtiDiffusion for the part's scripted expert: a reference that isolates the reasoner,
GeoKeyframe and the verifier from the policy (it needs no checkpoint).

Ablations (the paper's): ``reasoner`` — no plan: the agent acts on the part that is most visible
(it cannot tell which part the instruction means, nor that items are to be moved);
``segmentation`` — no part mask: retrieval and registration see the whole object. Every
intermediate (plan, per step: view, hits with similarities, registration fitness, contact
correction, grasp candidates, place goal, verdicts; timings) goes to the sidecar's ``/plan`` and
``/affordance``; retries and verdicts are episode events.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tyro.conf import Suppress

from artibench.agent.controllers import PolicyController, check_lead_gain, default_lead_gain
from artibench.agent.geokeyframe import GeoKeyframe, GeoKeyframeConfig
from artibench.agent.reasoner import SUCCESS, PlanStep, SceneObject, Ungroundable
from artibench.agent.reasoners import REASONERS, make_reasoner
from artibench.agent.segmenters import SEGMENTERS
from artibench.agent.step_context import StepContext, StepReport
from artibench.agent.steps import AgentFailure, ApproachStep, ArticulatedStep, RigidStep, ScriptedStep
from artibench.agent.trajectory_step import TrajectoryStep
from artibench.agent.transfer import TransferConfig
from artibench.agent.verifier import Verifier, part_state
from artibench.datasets.sidecar import SidecarEvent
from artibench.envs.experts.chain_expert import PART_EXPERTS, part_kind
from artibench.envs.part_view import (
    link_segmentation_id,
    part_link_of_joint,
    visible_pixels,
)

ABLATIONS = ("reasoner", "segmentation")
#: primitive → step runner class, by the articulated motion's source (``ArtiBrainConfig.motion``)
RUNNERS = {"policy": {"open": ArticulatedStep, "close": ArticulatedStep, "pick": RigidStep, "place": RigidStep},
           "approach": {"open": ApproachStep, "close": ApproachStep, "pick": RigidStep, "place": RigidStep},
           "trajectory": {"open": TrajectoryStep, "close": TrajectoryStep, "pick": RigidStep, "place": RigidStep},
           "expert": {"open": ScriptedStep, "close": ScriptedStep, "pick": RigidStep, "place": RigidStep}}
#: ArtiBrain's sources of articulated motion: every one but ``expert`` runs the policy
#: (``trajectory`` only where it has no transferred grasp to follow the trajectory from)
MOTIONS = tuple(RUNNERS)
#: ArtiBrain's motion unless one is named: keyframes to the transferred grasp, then the policy
DEFAULT_MOTION = "approach"
#: how far (a fraction of the part's range) ArtiBrain opens a part that a later step puts an item into
#: (``--place-open``; the condition asks 0.5): the experts open drawers to 0.75, doors and lids to 0.6-0.7
DEFAULT_PLACE_OPEN = 0.7
#: how many times ``k`` memory entries ArtiBrain retrieves by embedding before it keeps the ``k`` that
#: register best onto the part (``--rerank``; 1: the embedding's order alone)
DEFAULT_RERANK = 1
#: where the keyframe approach hands over to the policy (``--approach-to``)
APPROACH_TARGETS = ("grasp", "pre_grasp")
#: which memory entries an evaluation retrieves: ``run`` the demonstrations and its own verified
#: rollouts (runs in one data root stay independent: an ablation does not draw on the full agent's
#: growth), ``all`` every entry of the bank (memory accumulated over evaluations)
MEMORY_SCOPES = ("run", "all")


@dataclass(frozen=True)
class ArtiBrainConfig:
    """ArtiBrain: the reasoner plans the steps, each part is segmented, its affordance retrieved from the
    memory and transferred, ArtiDiffusion and GeoKeyframe act, the verifier checks every step."""

    # a run or checkpoint directory of an affordance-conditioned policy (artidiffusion); not needed by
    # --motion expert
    checkpoint: Path | None = None
    # the articulated steps: approach (a keyframe approach to the transferred grasp, then ArtiDiffusion) |
    # policy (ArtiDiffusion from the start) | trajectory (the approach, then the transferred trajectory by
    # keyframes, no policy) | expert (the part's scripted expert: a reference, no checkpoint needed)
    motion: str = DEFAULT_MOTION
    # where the keyframe approach (--motion approach | trajectory) ends: grasp (the contact; the policy
    # closes the hand and pulls) | pre_grasp (10 cm before it: the policy also does the last approach)
    approach_to: str = "grasp"
    reasoner: str = "rules"  # the task reasoner: rules (offline) | chat (a local or hosted model: docs/LANGUAGE.md)
    retries: int = 1  # verifier-triggered retries of a step (articulated: the next memory entry; pick: a new grasp)
    # the memory it retrieves from: run (the demonstrations and this run's verified rollouts) | all (every entry)
    memory_scope: str = "run"
    # an opening that a later step places an item into goes on to this fraction of the part's range (its
    # condition asks 0.5; an item placed into a drawer half open was dropped in front of it), or until the part
    # stalls. None: every opening ends when its condition holds
    place_open: float | None = DEFAULT_PLACE_OPEN
    # retrieve this many times the entries it keeps and keep those that register best onto the part (the
    # embedding of a crop can rank an oven door above a box lid; the part's shape tells them apart). 1: the
    # embedding's order alone
    rerank: int = DEFAULT_RERANK
    ablate: tuple[str, ...] = ()  # the paper's ablations: reasoner (no plan), segmentation (no part mask)
    # the policy's executed arm targets are q + lead_gain · (target − q) from the frame's joints q: 1, as
    # ArtiBrain's policy motion was tuned (the policy alone runs at controllers.DEFAULT_LEAD_GAIN)
    lead_gain: float = default_lead_gain("artibrain")
    # what follows is the agent's own tuning, not a command-line setting
    segmenter: Suppress[str] = "sim"  # the part segmenter (SEGMENTERS)
    # memory entries kept per step (the ones after the first serve the retries); None: max(3, retries + 1)
    k: Suppress[int | None] = None
    approach_retract: Suppress[float] = 0.10  # metres the hand backs out of the body before the approach's joint move
    place_open_frames: Suppress[int] = 30
    # retrieve only the demonstrations and this run's rollouts (set from memory_scope by the evaluation; None:
    # every memory entry)
    memory_run: Suppress[str | None] = None
    transfer: Suppress[TransferConfig] = field(default_factory=TransferConfig)
    geo: Suppress[GeoKeyframeConfig] = field(default_factory=GeoKeyframeConfig)

    def __post_init__(self) -> None:
        if self.k is None:
            object.__setattr__(self, "k", max(3, self.retries + 1))
        if self.reasoner not in REASONERS:
            raise ValueError(f"ArtiBrainConfig.reasoner={self.reasoner!r} is not one of {sorted(REASONERS)}")
        if self.segmenter not in SEGMENTERS:
            raise ValueError(f"ArtiBrainConfig.segmenter={self.segmenter!r} is not one of {sorted(SEGMENTERS)}")
        if self.motion not in MOTIONS:
            raise ValueError(f"ArtiBrainConfig.motion={self.motion!r} is not one of {list(MOTIONS)}")
        bad = [a for a in self.ablate if a not in ABLATIONS]
        if bad:
            raise ValueError(f"ArtiBrainConfig.ablate: {bad} not in {list(ABLATIONS)}")
        if self.approach_to not in APPROACH_TARGETS:
            raise ValueError(f"ArtiBrainConfig.approach_to={self.approach_to!r} is not {' | '.join(APPROACH_TARGETS)}")
        if self.place_open is not None and not 0.0 < self.place_open <= 1.0:
            raise ValueError(f"ArtiBrainConfig.place_open must be in (0, 1] or None, got {self.place_open!r}")
        check_lead_gain(self.lead_gain, "ArtiBrainConfig.lead_gain")
        if self.place_open_frames < 1:
            raise ValueError(f"ArtiBrainConfig.place_open_frames must be >= 1, got {self.place_open_frames!r}")
        if not self.approach_retract >= 0:
            raise ValueError(f"ArtiBrainConfig.approach_retract must be >= 0 m, got {self.approach_retract!r}")
        if self.rerank < 1:
            raise ValueError(f"ArtiBrainConfig.rerank must be >= 1, got {self.rerank!r}")
        if self.memory_scope not in MEMORY_SCOPES:
            raise ValueError(f"ArtiBrainConfig.memory_scope={self.memory_scope!r} is not {' | '.join(MEMORY_SCOPES)}")
        if self.k < 1 or self.retries < 0 or self.retries >= self.k:
            raise ValueError(f"ArtiBrainConfig needs k >= 1 and 0 <= retries < k, got k={self.k}, "
                             f"retries={self.retries}")


class ArtiBrainController:
    """See the module docstring. ``scene``: the objects the reasoner may ground in; ``joints``: part id →
    joint name of the scene's articulated object; ``articulation``: the parts' memory bucket;
    ``policy``: ``None`` with ``motion="expert"``; ``expert``: the variation's expert id (the
    scripted motion of a short-horizon task; a chain's steps use ``PART_EXPERTS``)."""

    def __init__(self, policy, cfg: ArtiBrainConfig, suite, scene: list[SceneObject], joints: dict[str, str],
                 articulation: str, root, embedder, recorder, max_steps: int, expert: str | None = None):
        self.policy, self.cfg, self.scene, self.joints = policy, cfg, scene, joints
        self.articulation, self.root, self.embedder, self.expert = articulation, root, embedder, expert
        self.reasoner = make_reasoner(cfg.reasoner, suite)
        self.budget = max(1, max_steps // (cfg.retries + 1))  # frames per attempt of an articulated step
        self.policy_ctl = None if policy is None else PolicyController(
            policy, lambda env: self._acting_on(), recorder, max_steps=10**9, name="artidiffusion",
            lead_gain=cfg.lead_gain)
        # a memory entry's primitive, by its task (a chain's entry holds its opening step)
        self._primitives = {tid: t.steps[0].primitive for tid, t in suite.tasks.items()}
        self.instruction = ""
        self.reports: list[StepReport] = []  # one per step started, in plan order
        self.runner = None

    def set_episode(self, seed: int, instruction: str) -> None:
        self.instruction = instruction

    # ------------------------------------------------------------------ what the steps report
    @property
    def events(self) -> list[SidecarEvent]:
        """Every step's verdicts and retries, in frame order (``recorder.ControllerReport``)."""
        return [e for r in self.reports for e in r.events]

    @property
    def phases(self) -> dict[str, int]:
        """Every step's phases: name → first frame (``recorder.ControllerReport``)."""
        return {name: t for r in self.reports for name, t in r.phases.items()}

    def _acting_on(self) -> dict | None:
        """The affordance the step acting now conditions the policy on."""
        return self.runner.report.affordance if self.runner is not None else None

    # ------------------------------------------------------------------ what the runners are given
    def primitive_of(self, task: str) -> str | None:
        return self._primitives.get(task)

    def part_expert(self, env, primitive: str) -> str:
        if self.expert and self.expert not in ("chain@1",):
            return self.expert  # a short-horizon task's own expert
        return PART_EXPERTS[(part_kind(env), primitive)]

    def holding(self) -> bool:
        """The last action closed the gripper (an articulated step ended on its handle)."""
        return self.last_action is not None and float(self.last_action[7]) < 0

    # ------------------------------------------------------------------ planning
    def _plan(self, obs, env) -> list[PlanStep]:
        if "reasoner" in self.cfg.ablate:  # no plan: the most visible part of the object
            target = next(o for o in self.scene if not o.is_item)
            pixels = {p: sum(visible_pixels(obs, {link_segmentation_id(env, part_link_of_joint(env, j).name)})
                             .values()) for p, j in self.joints.items()}
            part = max(pixels, key=pixels.get)
            primitive = "open" if "open" in env.predicate.key else "close"  # the motion the policy was asked for
            return [PlanStep(primitive, target.id, part, None, {"predicate": SUCCESS[primitive], "part": part})]
        target = next(o for o in self.scene if not o.is_item)
        # the parts' open fractions: what "the drawer that is open" is grounded in
        state = {target.id: {p: part_state(env, j, "open")["open_fraction"] for p, j in self.joints.items()}}
        try:
            plan = self.reasoner.plan(self.instruction, self.scene, state)
        except Ungroundable as exc:
            raise AgentFailure(f"reasoner:{exc.reason}") from None
        self.log["reasoner"] = plan.to_json()
        return list(plan.steps)

    def _start(self, obs: dict, t: int) -> None:
        self.k += 1
        step = self.plan[self.k]
        ctx = StepContext(cfg=self.cfg, plan=tuple(self.plan), index=self.k, joints=self.joints, budget=self.budget,
                          verifier=self.verifier, geo=self.geo, policy=self.policy_ctl, root=self.root,
                          embedder=self.embedder, articulation=self.articulation, primitive_of=self.primitive_of,
                          part_expert=self.part_expert, holding=self.holding, opened=dict(self.opened))
        self.runner = RUNNERS[self.cfg.motion][step.primitive](ctx, step, self.joints.get(step.part))
        self.runner.log["start"] = t
        self.reports.append(self.runner.report)
        self.runner.start(self.env, obs, t)

    def reset(self, env) -> None:
        t0 = time.perf_counter()
        self.env, self.k, self.runner, self.reports = env, -1, None, []
        self.reason_ms = 0.0
        self.log: dict = {"ablate": list(self.cfg.ablate), "motion": self.cfg.motion, "memory_run": self.cfg.memory_run}
        self.last_action = self.failure_reason = None
        self.opened: dict = {}  # part → how a trajectory step opened it (``trajectory_step.Opening``)
        self.verifier, self.geo = Verifier(), GeoKeyframe(self.cfg.geo)
        self._first_chunk = len(self.policy_ctl.chunk_ms) if self.policy_ctl is not None else 0
        if self.policy_ctl is None and self.cfg.motion != "expert":
            raise AgentFailure("no_policy: articulated steps by the policy need a checkpoint")
        obs = env.get_obs()
        self.plan = self._plan(obs, env)
        self.reason_ms = (time.perf_counter() - t0) * 1000
        self._start(obs, 0)

    # ------------------------------------------------------------------ acting
    def act(self, t: int, obs: dict) -> np.ndarray | None:
        from artibench.agent.geokeyframe import GeoFailure

        while self.runner is not None:
            action = self.runner.act(t, obs)
            if action is not None:
                self.last_action = action
                return action
            runner = self.runner
            runner.log.update(end=t - 1, verdict="met" if runner.met else "unmet")
            if runner.met and runner.report.opening is not None:  # a later close of the part may undo it
                self.opened[runner.step.part] = runner.report.opening
            if not runner.met:
                self.failure_reason, self.runner = runner.failure or f"step_failed:{runner.step.primitive}", None
            elif self.k + 1 == len(self.plan):
                self.runner = None  # every step met
            else:
                try:
                    self._start(obs, t)
                except (AgentFailure, GeoFailure) as exc:
                    self.step_logs[-1].update(verdict="unplanned", failure=exc.reason)
                    self.failure_reason, self.runner = exc.reason, None
        return None

    def summary(self) -> dict:
        ctl, reports = self.policy_ctl, getattr(self, "reports", [])
        # the policy controller is reset per step attempt: the episode's chunks start where this reset found them
        policy_ms = float(np.sum(ctl.chunk_ms[getattr(self, "_first_chunk", 0):])) if ctl is not None else 0.0
        timing = {"reason_ms": getattr(self, "reason_ms", 0.0)}
        for stage in ("retrieve_ms", "transfer_ms", "geo_ms"):
            timing[stage] = sum(r.timing.get(stage, 0.0) for r in reports)
        # the sidecar's affordance and keyframes are the first step's: what a memory entry of this episode holds
        first = reports[0] if reports else None
        plan = {"phases": self.phases, "controller": "artibrain", **getattr(self, "log", {}),
                "steps": [dict(r.log) for r in reports],
                "keyframes": dict(first.keyframes) if first is not None else {},
                "verifier": list(getattr(getattr(self, "verifier", None), "history", [])),
                "timing": {**{k: round(v, 2) for k, v in timing.items()}, "policy_ms": round(policy_ms, 2)}}
        return {"plan": plan, "affordance": dict(first.affordance or {}) if first is not None else {}}
