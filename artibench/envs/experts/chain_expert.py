"""Scripted expert for the long-horizon chains: the part experts for open/close, keyframes for pick/place.

A chain is planned one step at a time, each from the state the previous step left: the part's
expert (``PART_EXPERTS``: drawers, lids and the oven's door, side doors) for ``open`` and
``close``; for ``pick`` and ``place``, IK keyframes through the same clamped IK as the drawer
expert (``pick_place.PickPlacePlanner``):

  pick:  ``release`` and ``retreat`` (when the hand still holds a handle), ``pre_grasp`` (over
         the item, then to ``hover`` m above it, fingers closing across its narrow side, pointing
         down), then, planned from where the arm settled, ``descend``, ``close``, ``lift``;
  place: ``carry`` (a joint move above the receptacle, the hand leaning ``place_pitch_deg``
         away from the base, fingers across that direction), ``lower`` (until the item's bottom is ``drop`` m above the
         floor, or its rim, whichever is higher), ``release``, ``retreat`` (straight up).

Before planning a step, the one just executed is checked with its own predicate (the env's
``step_<primitive>``); an unmet step ends the episode as ``step_failed:<primitive>`` and an
unreachable keyframe as ``ik_unreachable:<step>.<keyframe>``. The plan stored with the episode
lists the steps (primitive, target, predicate, first and last frame, verdict); the affordance is
the opening step's (contact point and trajectory), as for a short-horizon demo.
"""

from __future__ import annotations

import numpy as np
import sapien

from artibench.envs.experts import part_experts  # noqa: F401  (registers the part experts)
from artibench.envs.experts.base import EXPERTS, ExpertFailure, register_expert
from artibench.envs.experts.pick_place import PickPlaceConfig, PickPlacePlanner, Segment, off_handle

#: (object kind, primitive) → expert id of an articulated step
PART_EXPERTS = {("drawer", "open"): "drawer_ik@1", ("drawer", "close"): "drawer_close_ik@1",
                ("hinged", "open"): "hinge_pull_reach@1", ("hinged", "close"): "hinge_close_pull@1",
                ("side_door", "open"): "hinge_pull_side@2", ("side_door", "close"): "hinge_push_side@1"}
#: presses an oven's half-open door flat before the item is carried in over it
FLATTEN_EXPERT = "hinge_press_open@1"
#: the hand goes from an open side door's outer face round its free edge to its inner side
ROUND_EDGE = "round_edge"


def part_kind(env) -> str:
    """The object kind of ``PART_EXPERTS``' keys: ``drawer``, ``side_door`` or ``hinged`` (lids and
    the oven's door)."""
    spec = getattr(env, "hinged_spec", None)
    if spec is None:
        return "drawer"
    return "side_door" if spec.hinge in ("left", "right") else "hinged"


def open_follow_ups(env) -> list[str]:
    """What an opening step does after its part expert, in order: for a door hinged at its bottom,
    which opens down toward the robot (an oven's: the pull leaves it half open, its top edge where
    the arm passes to the item and back), let go of the handle, then press the door down flat;
    for a side door, round its free edge to its inner side (``PickPlacePlanner.round_door_edge``);
    otherwise nothing."""
    spec = getattr(env, "hinged_spec", None)
    if spec is None:
        return []
    if spec.hinge == "bottom":
        return ["release", FLATTEN_EXPERT]
    return [ROUND_EDGE] if spec.hinge in ("left", "right") else []


def plan_follow_up(env, planner: PickPlacePlanner, what: str) -> Segment:
    """The segment of one of ``open_follow_ups``, planned from the current state (``planner``
    bound to ``env``). Raises ``ExpertFailure``."""
    seg = Segment()
    if what == "release":
        planner.release(seg, off_handle(env))
        return seg
    if what == ROUND_EDGE:
        planner.round_door_edge(seg, env)
        return seg
    expert = EXPERTS[what]()
    expert.reset(env)
    seg.rows.extend(np.asarray(a, dtype=np.float32) for a in expert.current_plan.actions)
    seg.phases.update({f"press_{k}": v for k, v in expert.current_plan.phases.items()})
    return seg


@register_expert("chain@1")
class ChainExpert:
    """Implements ``artibench.envs.recorder.Controller`` for ``ArtiChain*`` envs (``env.chain_steps``)."""

    def __init__(self, config: PickPlaceConfig | None = None):
        self.planner = PickPlacePlanner(config)
        self.env = None

    # ------------------------------------------------------------------ controller
    def reset(self, env) -> None:
        """Plan the first step; raises ``ExpertFailure`` when its keyframes are unreachable."""
        self.env, self.k = env, 0
        self.actions: list[np.ndarray] = []
        self.phases: dict[str, int] = {}
        self.steps: list[dict] = []
        self.affordance: dict = {}
        self.failure_reason: str | None = None
        self._then = None  # (hover, grasp, rotation) of a pick whose grasp is still to plan
        # what the opening step still does once its part is open (``open_follow_ups``), and whether
        # they were scheduled
        self._follow_ups: list[str] = []
        self._followed = False
        self.planner.bind(env)
        self._plan(0)

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        while t >= len(self.actions):
            if not self._advance():
                return None
        return self.actions[t]

    def summary(self) -> dict:
        return {"plan": {"phases": dict(self.phases), "steps": [dict(s) for s in self.steps]},
                "affordance": dict(self.affordance)}

    # ------------------------------------------------------------------ steps
    def _kind(self) -> str:
        return part_kind(self.env)

    def _append(self, primitive: str, target: str, seg: Segment, extend: bool = False) -> None:
        start = len(self.actions)
        for name, i in seg.phases.items():
            self.phases[f"{primitive}.{name}"] = start + i
        self.actions.extend(seg.rows)
        if extend:  # the second half of a step planned in two (the pick's grasp)
            self.steps[-1]["end"] = len(self.actions) - 1
            return
        self.steps.append({"primitive": primitive, "target": target, "predicate": self.env.step_keys[primitive],
                           "start": start, "end": len(self.actions) - 1, "verdict": None})

    def _plan(self, k: int) -> None:
        env, primitive = self.env, self.env.chain_steps[k]
        seg = Segment()
        if primitive in ("open", "close"):
            # a part step starts with the hand free: first in the chain, or after a place's retreat
            expert = EXPERTS[PART_EXPERTS[(self._kind(), primitive)]]()
            try:
                expert.reset(env)
            except ExpertFailure as exc:
                raise ExpertFailure(exc.reason.replace("ik_unreachable:", f"ik_unreachable:{primitive}.")) from None
            plan = expert.current_plan
            seg.rows.extend(np.asarray(a, dtype=np.float32) for a in plan.actions)
            seg.phases.update(plan.phases)
            if primitive == "open":
                self.affordance = dict(expert.summary().get("affordance", {}))
            self._append(primitive, env.target_link.name, seg)
        elif primitive == "pick":
            q, p, rot = self.planner._state()
            if self.actions and self.actions[-1][7] < 0:  # the part expert ended holding the handle
                away = off_handle(env)
                q = self.planner.release(seg, away)
                p = p + away * self.planner.pp.retreat  # the retreat keeps the hand's orientation
            item = env.item.pose.sp  # privileged: the expert grasps at the item's centre, across its y axis
            # the grasp is planned once the arm is there
            self._then = self.planner.pick(seg, q, p, rot, item.p, item.to_transformation_matrix()[:3, 1],
                                           high=self._kind() == "side_door")
            self._append("pick", env.item.name, seg)
        else:
            _, p, rot_now = self.planner._state()
            frame = env.receptacle_pose().sp
            rim = (frame * sapien.Pose([0.0, 0.0, float(env.receptacle_box()[1][2])])).p[2]
            held = rot_now.inv().apply(env.item.pose.sp.p - p)  # the item's centre as it is really held
            if getattr(env, "opening", "top") == "front":
                side = self._kind() == "side_door"
                self.planner.place_through(seg, held, env.item_spec.half_height, env.place_target(), *env.mouth(),
                                           pitch_deg=self.planner.pp.side_door_pitch_deg if side else None,
                                           level_entry=side)
            else:
                self.planner.place(seg, held, env.item_spec.half_height, env.place_target(), rim)
            self._append("place", env.target_link.name, seg)

    def _follow_up(self) -> bool:
        """Plan the next of the opening step's follow-ups from the current state, as its rest."""
        what = self._follow_ups.pop(0)
        try:
            seg = plan_follow_up(self.env, self.planner, what)
        except ExpertFailure as exc:
            self.failure_reason = exc.reason.replace("ik_unreachable:", "ik_unreachable:open.")
            return False
        self._append("open", self.env.target_link.name, seg, extend=True)
        return True

    def _advance(self) -> bool:
        """Judge the step just executed and plan the next; False: stop."""
        if self._then is not None:  # the pick's grasp, from where the arm really is
            seg, args, self._then = Segment(), self._then, None
            try:
                self.planner.pick_grasp(seg, *args)
            except ExpertFailure as exc:
                self.failure_reason = exc.reason
                return False
            self._append("pick", self.env.item.name, seg, extend=True)
            return True
        if self._follow_ups:  # each planned from where the previous one left the arm
            return self._follow_up()
        step = self.steps[-1]
        met = bool(self.env.evaluate()[f"step_{step['primitive']}"][0])
        step["verdict"] = "met" if met else "unmet"
        if not met:
            self.failure_reason = f"step_failed:{step['primitive']}"
            return False
        if step["primitive"] == "open" and not self._followed:
            self._followed, self._follow_ups = True, open_follow_ups(self.env)
            if self._follow_ups:
                return self._follow_up()
        if self.k + 1 == len(self.env.chain_steps):
            # done; a closing step ends holding the shut part's handle, as a close_drawer demo does
            # (backing off it can drag a just-closed drawer open again)
            return False
        self.k += 1
        try:
            self._plan(self.k)
        except ExpertFailure as exc:
            self.failure_reason = exc.reason
            return False
        return True


#: a chain into a drawer 0.6 m high or more (``suite_envs.HIGH_DRAWER``): the placing hand leans 45°
#: away from the base, not 30°; at 30° the carry up to above a 4-drawer unit's open top drawer left
#: the arm's reach on every seed (desk pedestals 0/50). Screened on 18 seeds of two of them: 15 placed
#: (docs/TUNING.md, "Experts")
register_expert("chain@2", PickPlaceConfig(place_pitch_deg=45.0))(ChainExpert)
#: chain@2 releasing the item 4 cm nearer the base than the middle of the drawer's pulled-out part:
#: above a 4-drawer desk pedestal's open top drawer (0.68 m), @2's hover over the middle (0.67 m out,
#: 0.80 m up) was out of the arm's reach on 9–15 of 50 seeds (``ik_unreachable:place.carry``)
#: (docs/TUNING.md, "Experts")
register_expert("chain@3", PickPlaceConfig(place_pitch_deg=45.0, place_nearer=0.04))(ChainExpert)
