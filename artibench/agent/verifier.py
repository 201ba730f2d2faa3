"""The Verifier: is a plan step's success condition met, from observations and simulator cues?

``PREDICATES`` maps a step's success predicate to a check ``(env, step) -> (met, evidence)``:

* ``part_open`` / ``part_closed``: the step's part's joint displacement as a fraction of its range,
  judged by the scene's versioned success predicate (the one episodes are scored by) applied to
  that joint — so a plan that grounds the wrong part is caught on the part it actually moved;
* ``item_grasped`` / ``item_inside``: a chain scene's versioned item predicates (``item_lifted@1``:
  held by ManiSkill's ``is_grasping`` 3 cm above where it rested; ``item_in_part@1``: its centre in
  the receptacle's box, released), with the item's position as evidence.

The agent asks after each attempt; an unmet condition is refined (the next memory entry) and
retried a bounded number of times, then recorded with its evidence as the failure reason.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field


class VerifierError(RuntimeError):
    """The check cannot be made in this scene; ``reason`` names what is missing."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


@dataclass(frozen=True)
class Verdict:
    met: bool
    predicate: str
    evidence: dict = field(default_factory=dict)


def part_state(env, joint: str, primitive: str) -> dict:
    """The step's versioned predicate applied to ``joint`` (the step's part) of the scene's object:
    a chain's own per-step predicate (its ``open`` and its ``close`` differ), else the task's."""
    import torch

    names = [j.name for j in env.cabinet.active_joints]
    if joint not in names:
        raise VerifierError(f"the scene's object has no joint {joint!r} (joints: {names})")
    idx = names.index(joint)
    q = env.cabinet.get_qpos()[:, idx]
    q_max = env.cabinet.get_qlimits()[:, idx, 1]
    predicate = getattr(env, "part_predicates", {}).get(primitive, env.predicate)
    result = predicate(q, q_max.to(q.dtype))
    return {"met": bool(torch.as_tensor(result["success"])[0]),
            "open_fraction": round(float(torch.as_tensor(result["open_fraction"])[0]), 4)}


def _part_check(name: str) -> Callable:
    def check(env, step, joint: str) -> Verdict:
        state = part_state(env, joint, step.primitive)
        key = env.step_keys[step.primitive] if hasattr(env, "step_keys") else env.predicate.key
        return Verdict(state.pop("met"), name, {"joint": joint, **state, "predicate_version": key})

    return check


def _item_check(name: str, cue: str) -> Callable:
    """A chain scene's own item cue (``step_pick``: held above where it rested; ``step_place``: its
    centre inside the receptacle, released), with the item's pose as evidence."""

    def check(env, step, joint: str | None) -> Verdict:
        item = getattr(env, "item", None)
        if item is None:
            raise VerifierError(f"{name}: the scene has no rigid item (not a chain scene)")
        carried = step.item or (step.target if step.primitive == "pick" else None)
        if carried not in (None, env.item_id):  # a plan grounded in another item is caught, not judged
            raise VerifierError(f"{name}: the step's item {carried!r} is not the scene's item {env.item_id!r}")
        met = bool(env.evaluate()[cue][0])
        return Verdict(met, name, {"item": env.item_id, "item_position": [round(float(v), 4) for v in item.pose.p[0]],
                                   "predicate_version": env.step_keys["pick" if cue == "step_pick" else "place"]})

    return check


PREDICATES: dict[str, Callable] = {
    "part_open": _part_check("part_open"),
    "part_closed": _part_check("part_closed"),
    "item_grasped": _item_check("item_grasped", "step_pick"),
    "item_inside": _item_check("item_inside", "step_place"),
}


class Verifier:
    """Checks steps of a plan; every verdict is kept (``history``) for the rollout's sidecar."""

    def __init__(self):
        self.history: list[dict] = []

    def check(self, env, step, joint: str | None, frame: int) -> Verdict:
        """Verdict on ``step`` (a ``reasoner.PlanStep``) whose part moves ``joint``, at ``frame``."""
        predicate = step.success["predicate"]
        if predicate not in PREDICATES:
            raise VerifierError(f"unknown success predicate {predicate!r}; known: {sorted(PREDICATES)}")
        verdict = PREDICATES[predicate](env, step, joint)
        self.history.append({"frame": frame, "predicate": predicate, "met": verdict.met, **verdict.evidence})
        return verdict
