"""Articulated steps along the transferred trajectory itself (``motion="trajectory"``), no policy.

The affordance that part-aware transfer produces is a contact point and the trajectory ``τ`` the
source demonstration's hand took from it, both moved onto the target part by the registration
(``transfer.py``). ``TrajectoryStep`` acts on that affordance directly instead of conditioning
ArtiDiffusion on it:

1. the keyframe approach of ``steps.ApproachStep`` (to the transferred pre-grasp, then the grasp;
   or, for a push, to the transferred pre-push pose, the first step's push included);
2. a grasp: the fingers close and hold (``close_frames``); a push keeps them closed throughout;
3. ``τ`` followed by inverse kinematics (``IKExpert.follow``), the hand's grasp orientation
   kept, as the suite's hinge and drawer experts pull (the bar turns in the closed fingers: a hand
   that turns with the part drives the Panda's wrist out of its range, ``hinge_pull.py``). Where
   the arm cannot follow ``τ`` any further, the path ends at its last reachable point;
4. ``hold`` frames for the arm to catch up under load, ``release`` frames with the fingers open
   (pulls only), a straight ``retreat`` back along the hand's approach axis (up, after a push);
5. the verifier judges the step once; unmet, the next retrieved entry is transferred and tried
   (bounded by ``ArtiBrainConfig.retries``), as for the policy.

A step with nothing to follow (the source plan has no grasp or pre-push keyframe, or the
transferred approach has no IK) is acted on by the policy, as ``ApproachStep`` does, and the
log says so. This is the paper's transferred affordance executed open-loop by keyframes; it is a
method of its own (no learned motion), reported beside the policy's numbers, not in place of them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from artibench.agent.steps import ApproachStep
from artibench.envs.experts.base import GRIPPER_CLOSED, GRIPPER_OPEN, ExpertFailure

#: frames the fingers take to close on the handle, the arm to catch up at the end, the fingers to open
CLOSE_FRAMES, HOLD_FRAMES, RELEASE_FRAMES = 10, 5, 8
#: metres the hand backs off once the trajectory is done
RETREAT = 0.08


@dataclass(frozen=True)
class Opening:
    """How a trajectory step opened a part: the hand's rotation (w, x, y, z), the grasp and the end
    of the followed path (world TCP positions), and the path's joint targets (9,) in order."""

    q_hand: np.ndarray
    grasp: np.ndarray
    end: np.ndarray
    path: list[np.ndarray]


class TrajectoryStep(ApproachStep):
    """``ApproachStep`` whose contact motion is the transferred trajectory, by keyframes (module docstring).

    A close step whose part this episode's plan opened by a trajectory step is, on its first
    attempt, that opening undone: the hand takes the handle where it let go of it (approached as
    any step after another: straight up, a joint move, 8 cm in along the grasp axis), the fingers
    close, and the opening's own path is followed back to where it began (the chain experts close a
    lid they opened the same way; the memory holds no closing of a box lid). The undoing takes the
    first attempt's place: a retry uses the second retrieved entry."""

    push_first = True  # a first-step push follows the transferred push from its pre-push pose

    def _transfer(self, rank: int) -> None:
        own = self.ctx.opened.get(self.step.part)
        if rank == 0 and self.step.primitive == "close" and own is not None:
            self._undo(own, rank)
            return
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
        if self.step.primitive == "open":
            self.opening = Opening(q_hand, expert.tcp_position(q0), expert.tcp_position(end), [q0, *path])
        back = -Rotation.from_quat([*q_hand[1:], q_hand[0]]).as_matrix()[:, 2]  # out along the approach axis
        if push:
            back = np.array([0.0, 0.0, 1.0])
        retreat = expert.follow(expert.tcp_position(end)[None] + back[None] * RETREAT, q_hand, end)
        rows: list[tuple[np.ndarray, float]] = []
        if not push:
            rows += [(q0, GRIPPER_CLOSED)] * CLOSE_FRAMES
        rows += [(q, GRIPPER_CLOSED) for q in path] + [(end, GRIPPER_CLOSED)] * HOLD_FRAMES
        if not push:
            rows += [(end, GRIPPER_OPEN)] * RELEASE_FRAMES
        rows += [(q, GRIPPER_CLOSED if push else GRIPPER_OPEN) for q in retreat]
        self.queue += [np.concatenate([q[:7], [g]]).astype(np.float32) for q, g in rows]
        reached = len(path) / max(1, _waypoints(expert, points, q0))
        entry["trajectory"] = {"points": len(points), "frames": len(rows), "reached": round(reached, 3),
                               "retreat_frames": len(retreat)}
        name = f"{self.step.primitive} {self.step.part}"
        self.report.phases[f"{name}: trajectory {rank + 1}"] = self.start + len(self.queue) - len(rows)
        self.report.phases.pop(f"{name}: policy {rank + 1}", None)
        self.replay = True

    def _undo(self, own: Opening, rank: int) -> None:
        """Queue the undoing of this episode's opening ``own`` of the part (class docstring)."""
        import sapien

        from artibench.envs.registry import EXPERTS

        ctx = self.ctx
        self.queue, self.replay, self.result = [], False, None
        entry: dict = {"rank": rank, "frames": 0, "to": "grasp", "source": "this episode's opening"}
        self.log.setdefault("approach", []).append(entry)
        axis = Rotation.from_quat([*own.q_hand[1:], own.q_hand[0]]).as_matrix()[:, 2]
        pre = own.end - axis * RETREAT  # where the opening's retreat left the hand
        expert = EXPERTS[ctx.part_expert(self.env, "open")]()  # the opening's planner: its IK posture
        expert.bind(self.env)
        try:
            qs = expert.move_to(sapien.Pose(pre, own.q_hand), np.array([0.0, 0.0, 1.0]), ctx.cfg.approach_retract,
                                "approach", then=own.end)
        except ExpertFailure as exc:
            entry["skipped"] = exc.reason
            entry["trajectory"] = {"skipped": "no approach to the opened handle: the retrieved entries act"}
            if not self._retry(self.start):  # the next retrieved entry acts from the same frame
                self.replay = True  # none left: an empty queue, judged (unmet) next frame
            return
        back = list(reversed(own.path))
        rows = [(q, GRIPPER_OPEN) for q in qs] + [(qs[-1], GRIPPER_CLOSED)] * CLOSE_FRAMES
        rows += [(q, GRIPPER_CLOSED) for q in back] + [(back[-1], GRIPPER_CLOSED)] * HOLD_FRAMES
        rows += [(back[-1], GRIPPER_OPEN)] * RELEASE_FRAMES
        retreat = expert.follow(own.grasp[None] - axis[None] * RETREAT, own.q_hand, back[-1])
        rows += [(q, GRIPPER_OPEN) for q in retreat]
        self.queue = [np.concatenate([q[:7], [g]]).astype(np.float32) for q, g in rows]
        entry.update(frames=len(qs), pre_grasp=[*pre.tolist(), *own.q_hand.tolist()],
                     grasp=[*own.end.tolist(), *own.q_hand.tolist()],
                     trajectory={"points": len(back), "frames": len(rows) - len(qs), "reached": 1.0,
                                 "retreat_frames": len(retreat)})
        self.report.phases[f"{self.step.primitive} {self.step.part}: undo the opening"] = self.start
        self.replay = True

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        if not self.replay:
            return super().act(t, obs)
        if self.queue and t - self.start < self.ctx.budget:
            return self.queue.pop(0)
        # the trajectory is done (or the attempt's frames are spent): the verifier judges it once
        if self._verdict(self.env, t, attempt=self.attempt + 1).met:
            self.met = True
            if self.step.primitive == "open" and getattr(self, "opening", None) is not None:
                self.report.opening = self.opening  # a later close of the part may undo it
            return None
        if not self._retry(t):
            self.failure = f"step_failed:{self.step.primitive}"
            return None
        return self.act(t, obs)


def _waypoints(expert, points: np.ndarray, q0: np.ndarray) -> int:
    """How many IK waypoints ``IKExpert.follow`` takes along all of ``points`` from ``q0``."""
    at, n = expert.tcp_position(q0), 0
    for goal in np.asarray(points, dtype=np.float64):
        n += max(1, int(np.ceil(np.linalg.norm(goal - at) / expert.config.cartesian_step)))
        at = goal
    return n
