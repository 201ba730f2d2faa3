"""What every scripted expert shares: the gripper's two commands, the failure it raises, the plan it
replays, the pose helper, the IK expert base (``IKExpert``: the arm's IK, joint and straight-line
moves, the plan replayed as a ``Controller``) and the registry of experts by id
(``register_expert``). The drawer, hinge, pick/place and chain experts and the agent's steps import
these from here, not from one another."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial

import numpy as np
import sapien
from scipy.spatial.transform import Rotation

#: expert id (``name@version``, stored with every demo) → controller factory; filled by
#: ``register_expert`` as the expert modules are imported (``envs.registry`` imports them all)
EXPERTS: dict[str, Callable[[], object]] = {}


def register_expert(expert_id: str, config=None):
    """Register an expert under ``expert_id``: as a decorator on its class (``@register_expert("chain@1")``),
    or called with the class and a ``config`` to register a tuned version of it
    (``register_expert("drawer_ik@2", DrawerExpertConfig(finger_axis=-1.0))(DrawerExpert)``). An id is
    registered once: a second registration is an error, as two experts under one stored id would be."""

    def add(cls):
        if expert_id in EXPERTS:
            raise ValueError(f"expert {expert_id!r} is registered twice")
        EXPERTS[expert_id] = cls if config is None else partial(cls, config)
        return cls

    return add

# ManiSkill's Panda gripper controller normalises its action: -1 → finger target -0.01 m
# (below zero, so the fingers keep squeezing a thin bar), +1 → 0.04 m (fully open).
GRIPPER_OPEN = 1.0
GRIPPER_CLOSED = -1.0


class ExpertFailure(RuntimeError):
    """The expert cannot produce a plan; ``reason`` is stored as the episode's failure reason."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


@dataclass
class Plan:
    """A planned action sequence with its phase markers.

    ``actions`` is (T, 8): 7 Panda joint targets + 1 gripper target; ``phases`` maps each phase
    name to the first action index that belongs to it; ``keyframes`` holds the world TCP pose
    (x, y, z, qw, qx, qy, qz) of each keyframe.
    """

    actions: np.ndarray
    phases: dict[str, int] = field(default_factory=dict)
    keyframes: dict[str, np.ndarray] = field(default_factory=dict)
    contact_point: np.ndarray | None = None  # world, on the handle
    trajectory: np.ndarray | None = None  # (K, 3) world TCP positions after contact


def pose_from(p: np.ndarray, rot: Rotation) -> sapien.Pose:
    """SAPIEN pose (w-first quaternion) from a position and a scipy rotation (x, y, z, w)."""
    x, y, z, w = rot.as_quat()
    return sapien.Pose(p=np.asarray(p, dtype=np.float64), q=[w, x, y, z])


@dataclass(frozen=True)
class IKConfig:
    """The IK and interpolation every IK expert shares (metres, radians, control steps)."""

    cartesian_step: float = 0.01  # waypoint spacing on straight-line segments
    max_joint_step: float = 0.06  # rad per control step on joint-space moves
    ik_iterations: int = 200
    # > 0: the pre-grasp keyframe is solved from the rest pose and this many fixed perturbations of
    # it, and of the solutions inside the joint ranges the one nearest the rest pose is kept: one arm
    # posture for the task whatever the random initial pose (seeded at the current pose, the IK lands
    # in a different elbow/wrist posture from seed to seed, some clamped at a joint limit); 0: seeded
    # at the current pose
    posture_restarts: int = 0
    # the 7 arm joints that "nearest" is measured to (Euclidean, rad); None: the rest pose
    posture: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        name = type(self).__name__
        if self.posture is not None and len(self.posture) != 7:
            raise ValueError(f"{name}.posture must hold 7 arm joints, got {len(self.posture)}")
        if self.posture_restarts < 0:
            raise ValueError(f"{name}.posture_restarts must be >= 0, got {self.posture_restarts}")
        for key in ("cartesian_step", "max_joint_step"):
            if getattr(self, key) <= 0:
                raise ValueError(f"{name}.{key} must be > 0, got {getattr(self, key)}")


class IKExpert:
    """A scripted expert that plans joint targets through the arm's IK at ``reset`` and replays them in
    ``act`` (an ``envs.recorder.Controller``). A subclass plans (``plan``); this class holds the IK
    (clamped to the joint ranges), the canonical-posture IK, joint and straight-line moves, and the
    replay.

    Args:
        config: the IK's tuning (a subclass's config extends ``IKConfig``).
    """

    def __init__(self, config: IKConfig | None = None):
        self.config = config or IKConfig()
        self.env = None
        self.current_plan: Plan | None = None

    def plan(self) -> Plan:
        """The full action sequence from the env's current state (``ExpertFailure`` if there is none)."""
        raise NotImplementedError

    def reset(self, env) -> None:
        """Plan from the env's current state. Raises ``ExpertFailure`` if a keyframe is unreachable."""
        self.bind(env)
        self.current_plan = None
        self.current_plan = self.plan()

    def bind(self, env) -> None:
        """Set up the IK model for ``env``'s robot (once per env)."""
        if self.env is not env:
            robot = env.agent.robot
            self._pm = robot.create_pinocchio_model()
            self._tcp_index = [link.name for link in robot.get_links()].index(env.agent.ee_link_name)
            self._mask = [1] * 7 + [0, 0]
            self._qlimits = robot.get_qlimits()[0].cpu().numpy().astype(np.float64)  # (9, 2)
            self._rest = np.asarray(env.agent.keyframes["rest"].qpos, dtype=np.float64)
            rng = np.random.default_rng(0)  # fixed perturbations: the same state always gives the same plan
            ref = self.config.posture
            self._posture = self._rest[:7] if ref is None else np.asarray(ref, dtype=np.float64)
            self._posture_seeds = [self._rest] + [
                np.concatenate([self._rest[:7] + rng.uniform(-0.8, 0.8, 7), self._rest[7:]])
                for _ in range(self.config.posture_restarts)]
            self.env = env

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        """The planned action for frame ``t``, or ``None`` after the last one."""
        actions = self.current_plan.actions
        return actions[t] if t < len(actions) else None

    @property
    def phases(self) -> dict[str, int]:
        return self.current_plan.phases if self.current_plan else {}

    def summary(self) -> dict:
        """The plan and the affordance (contact point + post-contact trajectory), JSON-ready."""
        p = self.current_plan
        if p is None:
            return {}
        return {
            "plan": {"phases": p.phases, "keyframes": {k: v.tolist() for k, v in p.keyframes.items()}},
            "affordance": {"frame": "world", "contact_point": p.contact_point.tolist(),
                           "trajectory": p.trajectory.tolist()},
        }

    # ------------------------------------------------------------------ IK
    def _ik(self, world_pose: sapien.Pose, q_init: np.ndarray, name: str) -> np.ndarray:
        """IK from ``q_init``, then from the rest pose; an ``ik_unreachable`` failure if neither converges.

        SAPIEN's pinocchio IK does not respect joint limits. The solution is clamped to them, which
        is what the PD controller would do with an out-of-range target: the action sent is always
        one the arm can hold. (Rejecting clamped solutions by forward kinematics was measured to
        refuse plans that succeed physically: 60–86 % instead of 100 % on the opening variations.)
        """
        root = self.env.agent.robot.pose.sp
        target = root.inv() * world_pose
        for seed in (q_init, self._rest):
            q, ok, _err = self._pm.compute_inverse_kinematics(
                self._tcp_index, target, initial_qpos=np.asarray(seed, dtype=np.float64),
                active_qmask=self._mask, max_iterations=self.config.ik_iterations,
            )
            if ok:
                q = np.asarray(q, dtype=np.float64)
                q[:7] = np.clip(q[:7], self._qlimits[:7, 0], self._qlimits[:7, 1])
                return q
        raise ExpertFailure(f"ik_unreachable:{name}")

    def _ik_posture(self, world_pose: sapien.Pose, q_init: np.ndarray, name: str) -> np.ndarray:
        """IK for a keyframe in the task's canonical arm posture (``posture_restarts``).

        Of the converged solutions inside the joint ranges from the rest pose and its perturbations,
        the one nearest ``posture`` (Euclidean over the 7 joints); with none in range, or with
        ``posture_restarts`` = 0, ``_ik`` from ``q_init``.
        """
        if not self.config.posture_restarts:
            return self._ik(world_pose, q_init, name)
        target = self.env.agent.robot.pose.sp.inv() * world_pose
        lo, hi = self._qlimits[:7, 0], self._qlimits[:7, 1]
        best, best_d = None, np.inf
        for seed in self._posture_seeds:
            q, ok, _err = self._pm.compute_inverse_kinematics(
                self._tcp_index, target, initial_qpos=np.asarray(seed, dtype=np.float64),
                active_qmask=self._mask, max_iterations=self.config.ik_iterations)
            q = np.asarray(q, dtype=np.float64)
            if not ok or np.any(q[:7] < lo) or np.any(q[:7] > hi):
                continue
            d = float(np.linalg.norm(q[:7] - self._posture))
            if d < best_d:
                best, best_d = q, d
        return best if best is not None else self._ik(world_pose, q_init, name)

    def move_to(self, pose: sapien.Pose, away: np.ndarray, retract: float, name: str,
                then: np.ndarray | None = None) -> list[np.ndarray]:
        """Joint targets (9,) from the current state to ``pose`` (world), planned as this expert plans its
        own approach: the hand backs ``retract`` m along ``away`` in a straight line, then a joint-space
        move to the IK solution in the task's posture (``posture_restarts``); with ``then`` (3,), on in a
        straight line to that position, the hand's rotation kept (the expert's ``grasp`` phase). Call
        ``bind`` first.

        Raises:
            ExpertFailure: ``ik_unreachable:<name>.retract``, ``<name>.pre_grasp`` or ``<name>.grasp``;
                also when the IK converged only outside the joint ranges and, clamped as ``_ik`` does,
                leaves the hand more than ``reach_tolerance`` from the goal (measured: 13.7 cm, a level
                hand at a middle drawer).
        """
        q0 = self.env.agent.robot.get_qpos()[0].cpu().numpy().astype(np.float64)
        tcp0 = self.env.agent.tcp.pose.sp
        start, rot0 = tcp0.p.astype(np.float64), Rotation.from_quat([*tcp0.q[1:], tcp0.q[0]])
        away = np.asarray(away, dtype=np.float64) / max(float(np.linalg.norm(away)), 1e-9)
        back = self._line(start, start + away * retract, rot0, q0, self.config.cartesian_step, f"{name}.retract")
        q_pre = self._ik_posture(pose, back[-1], f"{name}.pre_grasp")
        rows = back + self._joint_move(back[-1], q_pre)
        self._check_reach(q_pre, pose.p, f"{name}.pre_grasp")
        if then is None:
            return rows
        rot = Rotation.from_quat([*pose.q[1:], pose.q[0]])
        line = self._line(np.asarray(pose.p, dtype=np.float64), np.asarray(then, dtype=np.float64), rot, q_pre,
                          self.config.cartesian_step, f"{name}.grasp")
        self._check_reach(line[-1], then, f"{name}.grasp")
        return rows + line

    def follow(self, points: np.ndarray, q_wxyz, q_init: np.ndarray, max_jump: float = 0.35) -> list[np.ndarray]:
        """Joint targets (9,) along world positions ``points`` (N, 3), the hand's rotation ``q_wxyz``
        kept, in steps of at most ``cartesian_step`` m, each IK seeded at the previous solution.
        Stops at the first position with no solution within ``max_jump`` rad of the previous one on
        every arm joint (a jump to another arm configuration would swing a held part): returns the
        reachable prefix, possibly empty. Call ``bind`` first."""
        root = self.env.agent.robot.pose.sp.inv()
        lo, hi = self._qlimits[:7, 0], self._qlimits[:7, 1]
        q = np.asarray(q_init, dtype=np.float64)
        at = self.tcp_position(q)
        out: list[np.ndarray] = []
        for goal in np.asarray(points, dtype=np.float64):
            n = max(1, int(np.ceil(np.linalg.norm(goal - at) / self.config.cartesian_step)))
            for i in range(1, n + 1):
                target = root * sapien.Pose(at + (goal - at) * i / n, q_wxyz)
                sol, ok, _ = self._pm.compute_inverse_kinematics(
                    self._tcp_index, target, initial_qpos=q, active_qmask=self._mask,
                    max_iterations=self.config.ik_iterations)
                sol = np.asarray(sol, dtype=np.float64)
                sol[:7] = np.clip(sol[:7], lo, hi)  # as ``_ik``: the target the PD controller would hold
                if not ok or float(np.abs(sol[:7] - q[:7]).max()) > max_jump:
                    return out
                q = sol
                out.append(q)
            at = goal
        return out

    def tcp_position(self, q: np.ndarray) -> np.ndarray:
        """World TCP position (3,) of joint configuration ``q`` (forward kinematics). Call ``bind`` first."""
        self._pm.compute_forward_kinematics(np.asarray(q, dtype=np.float64))
        return np.asarray((self.env.agent.robot.pose.sp * self._pm.get_link_pose(self._tcp_index)).p, dtype=np.float64)

    def _check_reach(self, q: np.ndarray, goal, name: str, reach_tolerance: float = 0.02) -> None:
        """ExpertFailure unless joint targets ``q`` put the TCP within ``reach_tolerance`` m of ``goal`` (world)."""
        self._pm.compute_forward_kinematics(np.asarray(q, dtype=np.float64))
        tcp = self.env.agent.robot.pose.sp * self._pm.get_link_pose(self._tcp_index)
        if np.linalg.norm(np.asarray(tcp.p) - np.asarray(goal, dtype=np.float64)) > reach_tolerance:
            raise ExpertFailure(f"ik_unreachable:{name}")

    def _line(self, start: np.ndarray, end: np.ndarray, rot: Rotation, q: np.ndarray,
              step: float, name: str) -> list[np.ndarray]:
        n = max(1, int(np.ceil(np.linalg.norm(end - start) / step)))
        out = []
        for i in range(1, n + 1):
            q = self._ik(pose_from(start + (end - start) * i / n, rot), q, name)
            out.append(q)
        return out

    def _joint_move(self, q0: np.ndarray, q1: np.ndarray) -> list[np.ndarray]:
        n = max(1, int(np.ceil(np.max(np.abs(q1[:7] - q0[:7])) / self.config.max_joint_step)))
        return [q0 + (q1 - q0) * i / n for i in range(1, n + 1)]
