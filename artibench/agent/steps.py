"""The hybrid controller's step runners: one per plan step, each says when its step is done.

A runner is built on a ``StepContext`` (the agent's settings, the plan and the step's place in it,
the memory, the frame budget, the verifier, GeoKeyframe and the policy: ``step_context.py``),
started on the observation its step begins from (``start``), then asked for an action every frame
(``act``) until it returns ``None``; by then it has asked the verifier, and its ``StepReport`` says
how the step ended (``met``, ``failure``) with its log, phases, events, timing, affordance and
keyframes. It reads nothing else of the agent and writes nothing but its report. Frames are the
episode's.

* ``ArticulatedStep`` — ArtiDiffusion on the transferred affordance: segment the step's part,
  retrieve the most similar memory entries of its bucket that did the same primitive, transfer
  the best one's contact and trajectory onto the part, run the policy; the step is met as soon as
  its condition holds; when an attempt's frame budget is spent unmet, the next entry is
  transferred and the policy retries (bounded).
* ``ApproachStep`` — the same, with a keyframe approach first (``motion="approach"``): the best
  entry's pre-grasp keyframe (its source plan's, in the source scene) is moved onto the part as the
  contact point was (``transfer.transfer_pose``), and the arm goes there as the part's expert
  would (a straight retreat, then a joint-space move in the task's posture); ArtiDiffusion then
  takes over for the contact-rich motion (grasp, pull). Free-space motion by keyframes, contact by
  the policy: the policy's measured shortfall is the approach (docs/BENCHMARKS.md). A push (a lid
  or door shut by its face) that follows another step goes to the entry's pre-push pose instead:
  the hand starts where that step left it (over an item just put in), not where demos start.
* An opening that a later step puts an item into is pulled on to ``ArtiBrainConfig.place_open``
  of the part's range (or until the part stalls), not just to its condition.
* ``ScriptedStep`` — the part's scripted expert instead of the policy (``motion="expert"``): a
  reference that isolates the rest of the agent (plan, rigid steps, verifier) from the policy.
* ``RigidStep`` — GeoKeyframe pick or place (``geokeyframe.py``); an unmet pick is planned again
  from what the cameras then show (bounded); an unmet place is final (the item is not in hand).
"""

from __future__ import annotations

import time

import numpy as np
import sapien

from artibench.agent.geokeyframe import GeoFailure, door_of, receptacle_of
from artibench.agent.segmenters import SEGMENTERS
from artibench.agent.step_context import StepContext, StepReport
from artibench.agent.verifier import PREDICATES, part_state
from artibench.datasets.sidecar import SidecarEvent, read_json_topic, read_part_cloud
from artibench.envs.experts.base import GRIPPER_CLOSED, GRIPPER_OPEN, ExpertFailure
from artibench.envs.experts.chain_expert import open_follow_ups, plan_follow_up
from artibench.envs.experts.pick_place import PickPlacePlanner
from artibench.envs.part_view import link_segmentation_id, object_segmentation_ids, part_link_of_joint, visible_pixels
from artibench.memory_store.bank import MemoryBank

#: the open fraction a wide opening must gain within ``place_open_frames`` to keep going
PLACE_OPEN_GAIN = 0.01


class AgentFailure(RuntimeError):
    """The agent cannot act on this episode; ``reason`` is recorded as the failure reason."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


class _Runner:
    """A step's runner: reads its ``StepContext`` only, writes its ``StepReport`` only (``step_context.py``)."""

    def __init__(self, ctx: StepContext, step, joint: str | None):
        self.ctx, self.step, self.joint = ctx, step, joint
        self.report = StepReport({"primitive": step.primitive, "target": step.target, "part": step.part,
                                  "item": step.item})

    # how the step ended and its log: the report's
    met = property(lambda self: self.report.met, lambda self, v: setattr(self.report, "met", v))
    failure = property(lambda self: self.report.failure, lambda self, v: setattr(self.report, "failure", v))
    log = property(lambda self: self.report.log)

    def _verdict(self, env, t: int, **extra):
        verdict = self.ctx.verifier.check(env, self.step, self.joint, t)
        self.report.events.append(SidecarEvent(t, "verify", {"met": verdict.met, "step": self.step.primitive, **extra,
                                                            **verdict.evidence},
                                              level="INFO" if verdict.met else "WARNING"))
        return verdict

    def _holds(self, env) -> bool:
        """The step's condition, polled every frame (not logged: the final verdict is)."""
        return PREDICATES[self.step.success["predicate"]](env, self.step, self.joint).met


def retrieve_for_primitive(bank: MemoryBank, embedding, embedder, bucket: str, primitive: str, primitive_of,
                           k: int, run: str | None = None) -> list:
    """The ``k`` entries of ``bucket`` most similar to ``embedding`` whose task did ``primitive``
    (``primitive_of(task)``; ``None`` counts as any): an entry that did the other motion (closing,
    for an open step) would move the part backwards. With ``run``, only demonstrations and that
    run's own rollouts count. The query widens (×4) until ``k`` remain or the bucket is exhausted:
    measured, the 12 nearest of a revolute bucket holding 100 closing and 40 opening demos were all
    closing ones for an oven, and a fixed 4·k left the open step nothing."""
    n = 4 * k
    while True:
        hits = bank.query(embedding, embedder.name, embedder.version, bucket, n)
        kept = [h for h in hits if primitive_of(h.entry.task) in (None, primitive)
                and (run is None or h.entry.origin == "demo" or h.entry.source_run == run)]
        if len(kept) >= k or len(hits) < n:
            return kept[:k]
        n *= 4


def approach_keyframes(keyframes: dict, approach_to: str, later: bool) -> tuple[str, list | None, list | None]:
    """Where ``ApproachStep`` takes the hand, from a source plan's ``keyframes``: ``(to, keyframe,
    grasp)`` — ``("grasp", pre_grasp, grasp)``, ``("pre_grasp", pre_grasp, None)`` (``approach_to``),
    or, for a step ``later`` than the plan's first whose source pushed (no ``pre_grasp``, a
    ``pre_push``), ``("pre_push", pre_push, None)``: a step after another starts where that one left
    the hand (a close: over the item just put in), not at the rest pose the demos start from, so
    the arm goes to the pre-push pose and the policy makes the approach and the push. ``keyframe``
    is ``None`` when the plan has none of these (the policy acts alone)."""
    pre, grasp = keyframes.get("pre_grasp"), keyframes.get("grasp")
    if pre is None and later and keyframes.get("pre_push") is not None:
        return "pre_push", keyframes["pre_push"], None
    if pre is None or (approach_to == "grasp" and grasp is None):
        return approach_to, None, None
    return approach_to, pre, grasp if approach_to == "grasp" else None


class ArticulatedStep(_Runner):
    """ArtiDiffusion (``StepContext.policy``) on a transferred affordance."""

    def start(self, env, obs: dict, t: int) -> None:
        from artibench.agent.reasoner import choose_view

        ctx, cfg = self.ctx, self.ctx.cfg
        self.env, self.attempt, self.t0 = env, 0, t
        self.link = part_link_of_joint(env, self.joint)
        pixels = visible_pixels(obs, {link_segmentation_id(env, self.link.name)})
        view = choose_view(pixels) if max(pixels.values()) > 0 else "front"
        self.view = SEGMENTERS[cfg.segmenter](obs, env, self.link, view, "segmentation" in cfg.ablate)
        start = time.perf_counter()
        # the catalog is opened per retrieval, read-only: the run holds no lock while it simulates, and
        # the resident snapshot outlives the handle (it reloads only if the memory changed)
        with ctx.root.catalog(read_only=True) as catalog:
            embedding = ctx.embedder.embed(self.view["crop"], self.view["cloud"])
            self.hits = retrieve_for_primitive(MemoryBank(catalog), embedding, ctx.embedder, ctx.articulation,
                                               self.step.primitive, ctx.primitive_of, cfg.k * cfg.rerank,
                                               cfg.memory_run)
        self.report.spend("retrieve_ms", (time.perf_counter() - start) * 1000)
        self.transfers: dict[str, object] = {}  # entry uid → its TransferResult onto this part
        self.log.update(controller="artidiffusion", link=self.link.name, view=view, pixels=pixels,
                        segmentation_ids=self.view["segmentation_ids"], transfer=[])
        if self.hits and cfg.rerank > 1:
            self._rerank()
        # the entries the attempts use, in order (after a re-rank: by registration fitness)
        self.log["retrieval"] = [{"rank": i, "entry": h.entry.uid, "similarity": round(h.similarity, 5),
                                  "variation": h.entry.variation, "object": h.entry.object, "part": h.entry.part,
                                  "task": h.entry.task} for i, h in enumerate(self.hits)]
        if not self.hits:
            raise AgentFailure(f"memory_empty: no {ctx.articulation} entry for {self.step.primitive} by embedder "
                               f"{ctx.embedder.name}")
        self.start = t
        self.aim(t)
        self._transfer(0)

    def _rerank(self) -> None:
        """Keep the ``k`` hits whose part registers best onto the target part (ICP fitness, then the
        embedding's order): every hit is transferred once, its result kept for the attempt that uses
        it. The log's ``rerank`` lists each candidate's fitness in the embedding's order."""
        fitness = []
        for hit in self.hits:
            try:
                fitness.append(self._transfer_result(hit).fitness)
            except ValueError:  # a source cloud too small to register: last
                fitness.append(-1.0)
        order = sorted(range(len(self.hits)), key=lambda i: (-fitness[i], i))[:self.ctx.cfg.k]
        self.log["rerank"] = [{"entry": h.entry.uid, "task": h.entry.task, "fitness": round(f, 4)}
                              for h, f in zip(self.hits, fitness, strict=True)]
        self.hits = [self.hits[i] for i in order]

    def _transfer_result(self, hit):
        """``hit``'s affordance transferred onto the part (computed once per entry and step)."""
        from artibench.agent.transfer import transfer_affordance

        if hit.entry.uid not in self.transfers:
            start = time.perf_counter()
            sidecar = self.ctx.root.path / hit.entry.cloud_ref.split("#", 1)[0]
            self.transfers[hit.entry.uid] = transfer_affordance(
                read_part_cloud(sidecar), hit.entry.contact_point_world,
                hit.entry.trajectory, self.view["cloud"], self.ctx.cfg.transfer)
            self.report.spend("transfer_ms", (time.perf_counter() - start) * 1000)
        return self.transfers[hit.entry.uid]

    def aim(self, t: int) -> None:
        """How far to open (``wide_to``, logged as ``place_open``): ``cfg.place_open`` when a later
        step of the plan places an item into this step's part, else ``None`` (the condition)."""
        into = any(s.primitive == "place" and s.part == self.step.part for s in self.ctx.later)
        self.wide_to = self.ctx.cfg.place_open if into and self.step.primitive == "open" else None
        self.best, self.best_t = -1.0, t
        self.log["place_open"] = self.wide_to

    def _transfer(self, rank: int) -> None:
        hit = self.hits[rank]
        self.source_sidecar = self.ctx.root.path / hit.entry.cloud_ref.split("#", 1)[0]
        self.result = result = self._transfer_result(hit)
        self.report.affordance = {"frame": "world", "contact_point": result.contact_point.tolist(),
                                  "trajectory": result.trajectory.tolist(), "source_entry": hit.entry.uid}
        self.log["transfer"].append({"rank": rank, "entry": hit.entry.uid, **result.log()})
        self.ctx.policy.reset(self.env)  # reads ``report.affordance``
        phase = f"{self.step.primitive} {self.step.part}: attempt {rank + 1} (memory {hit.entry.uid[:8]})"
        self.report.phases[phase] = self.start

    def _motion(self, t: int, obs: dict) -> np.ndarray | None:
        return self.ctx.policy.act(t, obs)

    def _wide_enough(self, t: int) -> bool:
        """The step's condition holds: is the part open enough to end the step? Yes, unless a later
        step of the plan puts an item into it (``ArtiBrainConfig.place_open``): then the policy goes
        on pulling until that fraction of the range, or until the part has gained under
        ``PLACE_OPEN_GAIN`` in ``place_open_frames`` frames (a drawer at its stop, a hand slipping)."""
        if self.wide_to is None:
            return True
        fraction = part_state(self.env, self.joint, self.step.primitive)["open_fraction"]
        if fraction >= self.wide_to:
            return True
        if fraction > self.best + PLACE_OPEN_GAIN:
            self.best, self.best_t = fraction, t
        return t - self.best_t >= self.ctx.cfg.place_open_frames

    def _retry(self, t: int) -> bool:
        """Start the next attempt from frame ``t`` on the next retrieved entry; False when none is left."""
        if self.attempt + 1 > self.ctx.cfg.retries or self.attempt + 1 >= len(self.hits):
            return False
        self.attempt, self.start = self.attempt + 1, t
        self._transfer(self.attempt)
        self.report.events.append(SidecarEvent(t, "retry", {"step": self.step.primitive, "attempt": self.attempt + 1,
                                                            "entry": self.hits[self.attempt].entry.uid},
                                               level="WARNING"))
        return True

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        if t > self.start and self._holds(self.env) and self._wide_enough(t):
            self.met = self._verdict(self.env, t, attempt=self.attempt + 1).met
            return None
        if t - self.start >= self.ctx.budget:
            if self._holds(self.env):  # opened, not as wide as a place would like: still met
                self.met = self._verdict(self.env, t, attempt=self.attempt + 1).met
                return None
            self._verdict(self.env, t, attempt=self.attempt + 1)
            if not self._retry(t):
                self.failure = f"step_failed:{self.step.primitive}"
                return None
        action = self._motion(t, obs)
        if action is None:  # the policy controller stops once the task's predicate holds
            self.met = self._verdict(self.env, t, attempt=self.attempt + 1).met
            self.failure = None if self.met else f"step_failed:{self.step.primitive}"
        return action


class ApproachStep(ArticulatedStep):
    """``ArticulatedStep`` with a keyframe approach to the transferred pre-grasp pose before the policy.

    An entry whose source plan has no ``pre_grasp`` keyframe (a closing's push, a rollout entry), or
    whose transferred pre-grasp has no IK solution, is acted on by the policy alone; the log says why.
    Where the straight retreat has no IK (a retry: the last attempt left the hand against the part),
    the joint-space move starts where the hand is (``retract`` in the log says so).
    ``push_first``: a first step whose source pushed goes to the pre-push pose too (a subclass that
    follows the push itself; the policy, trained from the demos' rest pose, makes its own approach).
    Every step is then approached as a step after another, so the first one's back-off is straight
    up too (not along the part's first motion).
    """

    push_first = False

    def _transfer(self, rank: int) -> None:
        from artibench.agent.transfer import transfer_pose
        from artibench.envs.registry import EXPERTS

        super()._transfer(rank)
        self.queue: list[np.ndarray] = []
        self.approach_end, self.approach_expert = None, None  # the arm's joints at the approach's end, its planner
        keyframes = read_json_topic(self.source_sidecar, "/plan").get("keyframes", {})
        later = self.ctx.index > 0 or self.push_first
        to, keyframe, grasp = approach_keyframes(keyframes, self.ctx.cfg.approach_to, later)
        entry = {"rank": rank, "frames": 0, "to": to}
        self.report.keyframes = {}  # the keyframes of the attempt the affordance is from
        if keyframe is None:
            entry["skipped"] = "no pre_grasp/grasp keyframe in the source plan" + (" (nor pre_push)" if later else "")
        else:
            ctx = self.ctx
            p, q = transfer_pose(np.asarray(keyframe, dtype=np.float64), self.result)
            traj = self.result.trajectory
            # the hand backs off first: out of the part's body along its first motion (an opening), or
            # straight up off the receptacle a place left it over (a step after another; with
            # ``push_first``, every step: the trajectory motion's were measured so, docs/BENCHMARKS.md)
            away = np.array([0.0, 0.0, 1.0]) if later else traj[min(1, len(traj) - 1)] - traj[0]
            expert = EXPERTS[ctx.part_expert(self.env, self.step.primitive)]()
            expert.bind(self.env)
            # on to the contact: the grasp keyframe's position, moved as the pre-grasp was
            then = transfer_pose(np.asarray(grasp, dtype=np.float64), self.result)[0] if grasp is not None else None
            try:
                try:
                    qs = expert.move_to(sapien.Pose(p, q), away, ctx.cfg.approach_retract, "approach", then=then)
                except ExpertFailure as exc:
                    if not exc.reason.endswith(".retract"):
                        raise
                    # no straight way back (a retry: the hand ends the last attempt up against the part)
                    qs = expert.move_to(sapien.Pose(p, q), away, 0.0, "approach", then=then)
                    entry["retract"] = f"none: {exc.reason}"
            except ExpertFailure as exc:
                entry["skipped"] = exc.reason
            else:
                push = to == "pre_push"  # the push experts move with the fingers closed
                hand = GRIPPER_CLOSED if push else GRIPPER_OPEN
                self.queue = [np.concatenate([x[:7], [hand]]).astype(np.float32) for x in qs]
                self.approach_end, self.approach_expert = qs[-1], expert
                entry.update({"frames": len(self.queue),
                              "pre_push" if push else "pre_grasp": [*p.tolist(), *q.tolist()]})
                if then is not None:
                    entry["grasp"] = [*then.tolist(), *q.tolist()]
                self.report.keyframes = {k: entry[k] for k in ("pre_grasp", "grasp") if k in entry}
                self.report.phases[f"{self.step.primitive} {self.step.part}: approach {rank + 1}"] = self.start
                self.report.phases[f"{self.step.primitive} {self.step.part}: policy {rank + 1}"] = \
                    self.start + len(self.queue)
        self.log.setdefault("approach", []).append(entry)

    def _motion(self, t: int, obs: dict) -> np.ndarray | None:
        if self.queue:
            return self.queue.pop(0)
        return self.ctx.policy.act(t, obs)


class ScriptedStep(_Runner):
    """The scene's part expert for an articulated step (a reference: it plans from simulator state)."""

    def start(self, env, obs: dict, t: int) -> None:
        from artibench.envs.registry import EXPERTS

        if self.joint != env.target_joint.name:
            raise AgentFailure(f"scripted_motion: the plan's part {self.step.part!r} is not the scene's target part "
                               f"(the experts move only that one)")
        expert = EXPERTS[self.ctx.part_expert(env, self.step.primitive)]()
        try:
            expert.reset(env)
        except ExpertFailure as exc:
            raise AgentFailure(exc.reason) from None
        self.env, self.queue = env, [np.asarray(a, dtype=np.float32) for a in expert.current_plan.actions]
        # a chain's door that opens toward the robot (an oven's) is then let go of and pressed down
        # flat, as the chain expert does: half open, it stands where the arm passes
        self.more = open_follow_ups(env) if self.step.primitive == "open" else []
        self.report.affordance = dict(expert.summary().get("affordance", {}))
        self.report.phases[f"{self.step.primitive} {self.step.part}: scripted"] = t
        self.log.update(controller="scripted", expert=type(expert).__name__)

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        while not self.queue and self.more:  # the next part of the step, planned from where the arm is
            what = self.more.pop(0)
            try:
                planner = PickPlacePlanner()
                planner.bind(self.env)
                self.queue = list(plan_follow_up(self.env, planner, what).rows)
            except ExpertFailure as exc:  # the step ends unmet, named by what could not be planned
                self.failure = f"{self.step.primitive}.{what}.{exc.reason}"
                return None
            self.report.phases[f"{self.step.primitive} {self.step.part}: {what}"] = t
        if self.queue:
            return self.queue.pop(0)
        self.met = self._verdict(self.env, t).met
        self.failure = None if self.met else f"step_failed:{self.step.primitive}"
        return None


class RigidStep(_Runner):
    """GeoKeyframe pick or place."""

    def start(self, env, obs: dict, t: int) -> None:
        self.env, self.tries, self.queue, self.gen = env, 0, [], None
        self.log.update(controller="geokeyframe", tries=[])
        self._begin(obs, t)

    def _begin(self, obs: dict, t: int) -> None:
        ctx, step = self.ctx, self.step
        if step.primitive == "pick":
            name = f"item_{step.target}"
            if name not in set(self.env.object_names().values()):
                raise GeoFailure(f"pick.not_in_scene: no {name!r} in the segmentation")
            then = ctx.later[0] if ctx.later else None
            receptacle = None
            if then is not None and then.primitive == "place" and then.part in ctx.joints:
                receptacle = (receptacle_of(self.env, ctx.joints[then.part]).name, object_segmentation_ids(self.env))
            self.gen = ctx.geo.pick(self.env, name, holding_handle=ctx.holding(), receptacle=receptacle)
        else:
            joint = ctx.joints[step.part]
            self.gen = ctx.geo.place(self.env, receptacle_of(self.env, joint).name,
                                   object_segmentation_ids(self.env), door_link=door_of(self.env, joint))
        next(self.gen)
        self._send(obs, t)

    def _send(self, obs: dict, t: int) -> bool:
        """Plan the next segment from ``obs``; False when the step has no more."""
        start = time.perf_counter()
        try:
            seg = self.gen.send(obs)
        except StopIteration:
            return False
        finally:
            self.report.spend("geo_ms", (time.perf_counter() - start) * 1000)
        for name, i in seg.phases.items():
            self.report.phases[f"{self.step.primitive} {self.step.target}: {name}"] = t + i
        self.queue = list(seg.rows)
        return True

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        try:
            while not self.queue:
                if not self._send(obs, t):
                    return self._finish(t, obs)
        except GeoFailure as exc:
            self.log["tries"].append(dict(self.ctx.geo.log.get(self.step.primitive, {})))
            self.failure = exc.reason
            return None
        return self.queue.pop(0)

    def _finish(self, t: int, obs: dict) -> np.ndarray | None:
        self.log["tries"].append(dict(self.ctx.geo.log.get(self.step.primitive, {})))
        self.met = self._verdict(self.env, t, attempt=self.tries + 1).met
        if self.met:
            return None
        if self.step.primitive == "pick" and self.tries < self.ctx.cfg.retries:
            self.tries += 1  # look again and grasp what the cameras show now
            self.report.events.append(SidecarEvent(t, "retry", {"step": "pick", "attempt": self.tries + 1},
                                                   level="WARNING"))
            try:
                self._begin(obs, t)
            except GeoFailure as exc:
                self.failure = exc.reason
                return None
            return self.act(t, obs)
        self.failure = f"step_failed:{self.step.primitive}"
        return None
