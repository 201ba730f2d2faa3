"""ArtiBrain closed-loop: reasoner → segment → retrieve → transfer → ArtiDiffusion, checked by the verifier.

Per episode (a ``Controller`` of ``envs.recorder.record_episode``):

1. **Reason**: the instruction and the scene's objects → a plan (``reasoner.py``); the articulated
   step's part is named by the plan, and its view is the camera that sees most of it.
2. **Segment** the part (``SEGMENTERS``; ``sim`` = the simulator's per-link segmentation, the
   default; a learned segmenter registers under another name) → its first-frame crop and cloud.
3. **Retrieve** the top-``k`` memory entries of the part's articulation bucket by the embedding of
   that view (``memory_store.bank.MemoryBank.query``).
4. **Transfer** the best entry's contact point and trajectory onto the part (``transfer.py``).
5. **Act**: ArtiDiffusion conditioned on the transferred affordance (``controllers.PolicyController``).
6. **Verify**: when an attempt's frame budget is spent the verifier checks the step's condition on
   the part's joint; unmet → the next retrieved entry is transferred and the policy retries, up
   to ``retries`` times; met (the task's predicate holds) → done.

Ablations (the paper's): ``reasoner`` — no plan: the agent acts on the part that is most visible
(it cannot tell which part the instruction means); ``segmentation`` — no part mask: retrieval and
registration see the whole object. Every intermediate (plan, view, hits with similarities,
registration fitness, contact correction, verifier verdicts, timings) goes to the sidecar's
``/plan`` and ``/affordance``; retries and verdicts are episode events.

Rigid pick/place (GeoKeyframe) is not built: a plan with such a step fails with reason
``no_rigid_controller``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from artibench.agent.controllers import PolicyController
from artibench.agent.reasoner import (
    REASONERS,
    SUCCESS,
    PlanStep,
    SceneObject,
    Ungroundable,
    choose_view,
    make_reasoner,
)
from artibench.agent.transfer import TransferConfig, transfer_affordance
from artibench.agent.verifier import Verifier
from artibench.datasets.sidecar import SidecarEvent, read_json_topic
from artibench.envs.part_view import (
    capture_region,
    link_segmentation_id,
    object_segmentation_ids,
    part_link_of_joint,
    visible_pixels,
)
from artibench.memory_store.bank import MemoryBank

ABLATIONS = ("reasoner", "segmentation")


def _sim_segmenter(obs: dict, env, link, camera: str, whole_object: bool) -> dict:
    """The simulator's segmentation: the part's link (or, ablated, every link of the object)."""
    ids = object_segmentation_ids(env) if whole_object else {link_segmentation_id(env, link.name)}
    return {**capture_region(obs, env, ids, camera), "segmentation_ids": sorted(ids)}


#: segmenter name → fn(obs, env, part link, camera, whole_object) → {crop, cloud, segmentation_ids}
SEGMENTERS = {"sim": _sim_segmenter}


class AgentFailure(RuntimeError):
    """The agent cannot act on this episode; ``reason`` is recorded as the failure reason."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


@dataclass(frozen=True)
class ArtiBrainConfig:
    reasoner: str = "rules"
    segmenter: str = "sim"
    k: int = 3  # memory entries retrieved; the ones after the first serve the retries
    retries: int = 1  # verifier-triggered retries of an articulated step
    transfer: TransferConfig = field(default_factory=TransferConfig)
    ablate: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.reasoner not in REASONERS:
            raise ValueError(f"ArtiBrainConfig.reasoner={self.reasoner!r} is not one of {sorted(REASONERS)}")
        if self.segmenter not in SEGMENTERS:
            raise ValueError(f"ArtiBrainConfig.segmenter={self.segmenter!r} is not one of {sorted(SEGMENTERS)}")
        bad = [a for a in self.ablate if a not in ABLATIONS]
        if bad:
            raise ValueError(f"ArtiBrainConfig.ablate: {bad} not in {list(ABLATIONS)}")
        if self.k < 1 or self.retries < 0 or self.retries >= self.k:
            raise ValueError(f"ArtiBrainConfig needs k >= 1 and 0 <= retries < k, got k={self.k}, "
                             f"retries={self.retries}")


class ArtiBrainController:
    """See the module docstring. ``scene``: the objects the reasoner may ground in; ``joints``: part id →
    joint name of the scene's articulated object; ``articulation``: the part's memory bucket."""

    def __init__(self, policy, cfg: ArtiBrainConfig, suite, scene: list[SceneObject], joints: dict[str, str],
                 articulation: str, root, embedder, recorder, max_steps: int):
        self.policy, self.cfg, self.scene, self.joints = policy, cfg, scene, joints
        self.articulation, self.root, self.embedder = articulation, root, embedder
        self.reasoner = make_reasoner(cfg.reasoner, suite)
        self.budget = max(1, max_steps // (cfg.retries + 1))
        self.max_steps = self.budget * (cfg.retries + 1)
        self.inner = PolicyController(policy, lambda env: self.affordance, recorder, max_steps=10**9,
                                      name="artibrain")
        self.instruction = ""
        self.events: list[SidecarEvent] = []

    def set_episode(self, seed: int, instruction: str) -> None:
        self.instruction = instruction

    # ------------------------------------------------------------------ planning
    def _step(self, obs, env) -> PlanStep:
        target = next(o for o in self.scene if not o.is_item)
        if "reasoner" in self.cfg.ablate:  # no plan: the most visible part of the object
            pixels = {p: sum(visible_pixels(obs, {link_segmentation_id(env, part_link_of_joint(env, j).name)})
                             .values()) for p, j in self.joints.items()}
            part = max(pixels, key=pixels.get)
            primitive = "open" if "open" in env.predicate.key else "close"  # the motion the policy was asked for
            return PlanStep(primitive, target.id, part, None, {"predicate": SUCCESS[primitive], "part": part})
        try:
            plan = self.reasoner.plan(self.instruction, self.scene)
        except Ungroundable as exc:
            raise AgentFailure(f"reasoner:{exc.reason}") from None
        self.log["reasoner"] = plan.to_json()
        if any(s.primitive in ("pick", "place") for s in plan.steps):
            raise AgentFailure("no_rigid_controller: pick/place (GeoKeyframe) is not built yet")
        return plan.steps[0]

    def _transfer(self, rank: int, env) -> None:
        hit = self.hits[rank]
        t = time.perf_counter()
        source = read_json_topic(self.root.path / hit.entry.cloud_ref.split("#", 1)[0], "/part/cloud")
        result = transfer_affordance(np.asarray(source["points"], dtype=np.float32).reshape(-1, 3),
                                     hit.entry.contact_point_world, hit.entry.trajectory, self.view["cloud"],
                                     self.cfg.transfer)
        self.timing["transfer_ms"] += (time.perf_counter() - t) * 1000
        self.affordance = {"frame": "world", "contact_point": result.contact_point.tolist(),
                           "trajectory": result.trajectory.tolist(), "source_entry": hit.entry.uid}
        self.log["transfer"].append({"rank": rank, "entry": hit.entry.uid, **result.log()})

    def reset(self, env) -> None:
        t0 = time.perf_counter()
        self.events, self.attempt, self.start = [], 0, 0
        self.timing = {"reason_ms": 0.0, "transfer_ms": 0.0, "retrieve_ms": 0.0}
        self.log: dict = {"transfer": [], "ablate": list(self.cfg.ablate)}
        self.affordance = None
        self.verifier = Verifier()
        obs = env.get_obs()
        self.step = self._step(obs, env)
        self.link = part_link_of_joint(env, self.joints[self.step.part])
        pixels = visible_pixels(obs, {link_segmentation_id(env, self.link.name)})
        view = choose_view(pixels) if max(pixels.values()) > 0 else "front"
        self.timing["reason_ms"] = (time.perf_counter() - t0) * 1000
        self.view = SEGMENTERS[self.cfg.segmenter](obs, env, self.link, view, "segmentation" in self.cfg.ablate)
        t = time.perf_counter()
        # the catalog is opened per retrieval, read-only: the run holds no lock while it simulates, and
        # the resident snapshot outlives the handle (it reloads only if the memory changed)
        with self.root.catalog(read_only=True) as catalog:
            self.hits = MemoryBank(catalog).query(self.embedder.embed(self.view["crop"], self.view["cloud"]),
                                                  self.embedder.name, self.embedder.version, self.articulation,
                                                  self.cfg.k)
        self.timing["retrieve_ms"] = (time.perf_counter() - t) * 1000
        self.log.update(step={"primitive": self.step.primitive, "part": self.step.part, "link": self.link.name},
                        view=view, pixels=pixels, segmentation_ids=self.view["segmentation_ids"],
                        retrieval=[{"rank": i, "entry": h.entry.uid, "similarity": round(h.similarity, 5),
                                    "variation": h.entry.variation, "object": h.entry.object, "part": h.entry.part}
                                   for i, h in enumerate(self.hits)])
        if not self.hits:
            raise AgentFailure(f"memory_empty: no {self.articulation} entry for embedder {self.embedder.name}")
        self._transfer(0, env)
        self.inner.reset(env)
        self.phases = {f"attempt 1: {self.step.primitive} {self.step.part} (memory {self.hits[0].entry.uid[:8]})": 0}

    # ------------------------------------------------------------------ acting
    def act(self, t: int, obs: dict) -> np.ndarray | None:
        env = self.inner.env
        if t > 0 and bool(env.evaluate()["success"][0]):
            self.verifier.check(env, self.step, self.joints[self.step.part], t)
            self.events.append(SidecarEvent(t, "verify", {"met": True, "attempt": self.attempt + 1}))
            return None
        if t - self.start >= self.budget:
            verdict = self.verifier.check(env, self.step, self.joints[self.step.part], t)
            self.events.append(SidecarEvent(t, "verify", {"met": verdict.met, "attempt": self.attempt + 1,
                                                          **verdict.evidence}, level="WARNING"))
            if self.attempt + 1 > self.cfg.retries or self.attempt + 1 >= len(self.hits):
                return None
            self.attempt, self.start = self.attempt + 1, t
            self._transfer(self.attempt, env)
            self.inner.reset(env)
            self.events.append(SidecarEvent(t, "retry", {"attempt": self.attempt + 1,
                                                         "entry": self.hits[self.attempt].entry.uid}, level="WARNING"))
            self.phases[f"attempt {self.attempt + 1}: {self.step.primitive} {self.step.part} "
                        f"(memory {self.hits[self.attempt].entry.uid[:8]})"] = t
        return self.inner.act(t, obs)

    def summary(self) -> dict:
        policy_ms = float(np.sum(self.inner.chunk_ms)) if self.inner.chunk_ms else 0.0
        plan = {"phases": dict(getattr(self, "phases", {})), "controller": "artibrain", **getattr(self, "log", {}),
                "verifier": list(getattr(getattr(self, "verifier", None), "history", [])),
                "timing": {**getattr(self, "timing", {}), "policy_ms": round(policy_ms, 2)}}
        return {"plan": plan, "affordance": dict(self.affordance or {})}
