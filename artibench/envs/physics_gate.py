"""The physics gate: an asset enters a split only if it behaves like furniture.

Three checks on a variation's scene, state-only (no rendering):
  * rest: with the arm holding still and nothing touching the object, no joint drifts by more
    than ``max_drift`` over ``rest_seconds`` (nor does a chain's rigid item move that far);
  * reset: no two bodies interpenetrate by more than ``max_penetration`` right after reset;
  * reach: the variation's scripted expert can solve IK for every keyframe (so the part's
    range is reachable by the Panda from its base) for at least one of ``reach_seeds`` placements
    (a single unreachable placement is an expert failure, recorded per episode, not an asset fault).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from artibench.datasets.tasks import TaskSpec
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS


class PhysicsGateError(RuntimeError):
    """A variation's asset failed the gate; the message names the variation and the check."""


@dataclass
class GateReport:
    """What the gate measured for one variation and seed."""

    variation: str
    seed: int
    rest_drift_m: float
    max_penetration_m: float
    reachable: bool
    problems: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return not self.problems


def physics_gate(spec: TaskSpec, seed: int = 0, rest_seconds: float = 2.0, max_drift: float = 1e-3,
                 max_penetration: float = 2e-3, reach_seeds: int = 3) -> GateReport:
    """Run the three checks on ``spec``'s scene reset with ``seed``."""
    env = make_env(spec, obs_mode="state_dict")
    try:
        env.reset(seed=seed)
        u = env.unwrapped
        hold = np.concatenate([u.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
        q0 = u.cabinet.get_qpos()[0].numpy().copy()
        env.step(hold)  # contacts exist only once the solver has run
        worst_pen = 0.0
        for contact in u.scene.sub_scenes[0].get_contacts():
            for point in contact.points:
                worst_pen = max(worst_pen, -float(point.separation))
        problems = []
        if worst_pen > max_penetration:
            problems.append(f"bodies interpenetrate by {worst_pen * 1000:.1f} mm at reset")
        reachable, reasons = False, []
        for k in range(reach_seeds):
            env.reset(seed=seed + k)
            try:
                EXPERTS[spec.expert]().reset(u)
                reachable = True
                break
            except Exception as exc:  # ExpertFailure names the unreachable keyframe
                reasons.append(str(getattr(exc, "reason", exc)))
        if not reachable:
            problems.append(f"not reachable on {reach_seeds} placements: {reasons[0]}")
        env.reset(seed=seed)
        env.step(hold)
        item = getattr(u, "item", None)  # a chain's rigid item must rest where it was put, too
        p0 = item.pose.p[0].numpy().copy() if item is not None else None
        drift = item_drift = 0.0
        for _ in range(int(rest_seconds * u.control_freq)):
            env.step(hold)
            drift = max(drift, float(np.abs(u.cabinet.get_qpos()[0].numpy() - q0).max()))
            if item is not None:
                item_drift = max(item_drift, float(np.linalg.norm(item.pose.p[0].numpy() - p0)))
        if drift > max_drift:
            problems.append(f"a joint drifts {drift * 1000:.2f} mm (or mrad) at rest")
        if item_drift > max_drift:
            problems.append(f"the item {item.name!r} moves {item_drift * 1000:.2f} mm at rest")
    finally:
        env.close()
    return GateReport(spec.variation, seed, drift, worst_pen, reachable, problems)


def require_gate(spec: TaskSpec, seed: int = 0) -> GateReport:
    """``physics_gate`` that raises PhysicsGateError when a check fails."""
    report = physics_gate(spec, seed)
    if not report.passed:
        raise PhysicsGateError(f"variation {spec.variation!r} fails the physics gate (seed {seed}): "
                               + "; ".join(report.problems))
    return report
