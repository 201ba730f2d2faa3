"""Articulated steps along the transferred trajectory itself (``motion="trajectory"``), no policy.

The affordance that part-aware transfer produces is a contact point and the trajectory ``τ`` the
source demonstration's hand took from it, both moved onto the target part by the registration
(``transfer.py``). ``TrajectoryStep`` acts on that affordance directly instead of conditioning
ArtiDiffusion on it:

1. the keyframe approach of ``steps.ApproachStep`` (to the transferred pre-grasp, then the grasp;
   or, for a push after another step, to the transferred pre-push pose);
2. a grasp: the fingers close and hold (``close_frames``); a push keeps them closed throughout;
3. ``τ`` followed by inverse kinematics (``DrawerExpert.follow``), the hand's grasp orientation
   kept, as the suite's hinge and drawer experts pull (the bar turns in the closed fingers: a hand
   that turns with the part drives the Panda's wrist out of its range, ``hinge_pull.py``). Where
   the arm cannot follow ``τ`` any further, the path ends at its last reachable point;
4. ``hold`` frames for the arm to catch up under load, ``release`` frames with the fingers open
   (pulls only), a straight ``retreat`` back along the hand's approach axis (up, after a push);
5. the verifier judges the step once; unmet, the next retrieved entry is transferred and tried
   (bounded by ``ArtiBrainConfig.retries``), as for the policy.

A step with nothing to follow (the source plan has no grasp keyframe, e.g. a first-step push; or
the transferred approach has no IK) is acted on by the policy, as ``ApproachStep`` does, and the
log says so. This is the paper's transferred affordance executed open-loop by keyframes; it is a
method of its own (no learned motion), reported beside the policy's numbers, not in place of them.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from artibench.agent.steps import ApproachStep
from artibench.envs.experts.drawer_expert import GRIPPER_CLOSED, GRIPPER_OPEN

#: frames the fingers take to close on the handle, the arm to catch up at the end, the fingers to open
CLOSE_FRAMES, HOLD_FRAMES, RELEASE_FRAMES = 10, 5, 8
#: metres the hand backs off once the trajectory is done
RETREAT = 0.08


class TrajectoryStep(ApproachStep):
    """``ApproachStep`` whose contact motion is the transferred trajectory, by keyframes (module docstring)."""

    def _transfer(self, rank: int) -> None:
        super()._transfer(rank)
        self.replay = False
        entry = self.log["approach"][-1]
        if self.approach_end is None:
            entry["trajectory"] = {"skipped": "no approach: the policy acts"}
            return
        push = entry["to"] == "pre_push"
        if not push and "grasp" not in entry:  # handed over 10 cm short of the contact: nothing to hold
            entry["trajectory"] = {"skipped": "no grasp keyframe: the policy acts"}
            return
        traj = np.asarray(self.result.trajectory, dtype=np.float64)
        pose = entry["pre_push" if push else "grasp"]
        q_hand = np.asarray(pose[3:], dtype=np.float64)  # w, x, y, z
        # the hand holds the contact at an offset that the trajectory keeps (the hand does not turn)
        offset = np.zeros(3) if push else np.asarray(pose[:3]) - traj[0]
        points = traj + offset if push else traj[1:] + offset
        expert, q0 = self.approach_expert, self.approach_end
        path = expert.follow(points, q_hand, q0)
        end = path[-1] if path else q0
        back = -Rotation.from_quat([*q_hand[1:], q_hand[0]]).as_matrix()[:, 2]  # out along the approach axis
        if push:
            back = np.array([0.0, 0.0, 1.0])
        retreat = expert.follow(expert.tcp_position(end)[None] + back[None] * RETREAT, q_hand, end)
        hand = GRIPPER_CLOSED
        rows: list[tuple[np.ndarray, float]] = []
        if not push:
            rows += [(q0, GRIPPER_CLOSED)] * CLOSE_FRAMES
        rows += [(q, hand) for q in path] + [(end, hand)] * HOLD_FRAMES
        if not push:
            rows += [(end, GRIPPER_OPEN)] * RELEASE_FRAMES
        rows += [(q, GRIPPER_CLOSED if push else GRIPPER_OPEN) for q in retreat]
        self.queue += [np.concatenate([q[:7], [g]]).astype(np.float32) for q, g in rows]
        reached = len(path) / max(1, _waypoints(expert, points, q0))
        entry["trajectory"] = {"points": len(points), "frames": len(rows), "reached": round(reached, 3),
                               "retreat_frames": len(retreat)}
        name = f"{self.step.primitive} {self.step.part}"
        self.brain.phases[f"{name}: trajectory {rank + 1}"] = self.start + len(self.queue) - len(rows)
        self.brain.phases.pop(f"{name}: policy {rank + 1}", None)
        self.replay = True

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        if not self.replay:
            return super().act(t, obs)
        if self.queue and t - self.start < self.brain.budget:
            return self.queue.pop(0)
        # the trajectory is done (or the attempt's frames are spent): the verifier judges it once
        if self._verdict(self.env, t, attempt=self.attempt + 1).met:
            self.met = True
            return None
        if not self._retry(t):
            self.failure = f"step_failed:{self.step.primitive}"
            return None
        return self.act(t, obs)


def _waypoints(expert, points: np.ndarray, q0: np.ndarray) -> int:
    """How many IK waypoints ``DrawerExpert.follow`` takes along all of ``points`` from ``q0``."""
    at, n = expert.tcp_position(q0), 0
    for goal in np.asarray(points, dtype=np.float64):
        n += max(1, int(np.ceil(np.linalg.norm(goal - at) / expert.config.cartesian_step)))
        at = goal
    return n
