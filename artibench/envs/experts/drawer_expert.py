"""Scripted expert for opening a drawer: IK keyframes, interpolated, driving ``pd_joint_pos``.

Why not mplib or ``pd_ee_pose``: mplib 0.1.1 segfaults under numpy 2, and ``pd_ee_pose`` silently
holds its previous target when its IK fails. Here every keyframe is solved with SAPIEN's
pinocchio IK, whose success flag we check: an unreachable keyframe becomes a recorded failure
reason (``ik_unreachable:<keyframe>``), never a silent hold.

The plan (all poses in the world frame, converted to the robot root frame for IK):
  0. ``retract``: the TCP backs away from the cabinet in a straight line, so the joint-space move
     that follows sweeps through free space, not across the other drawers' handles;
  1. ``pre_grasp``: 10 cm in front of the handle, hand level, fingers open (joint-space move);
  2. ``grasp``: the TCP on the handle axis (straight line, IK at each 1 cm waypoint);
  3. ``close``: the gripper closes and holds;
  4. ``pull`` (or ``push``): straight along the drawer's axis to ``target_fraction`` of its travel.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sapien
from scipy.spatial.transform import Rotation

from artibench.envs.experts.base import GRIPPER_CLOSED, GRIPPER_OPEN, ExpertFailure, Plan, pose_from


@dataclass(frozen=True)
class DrawerExpertConfig:
    """Tuning of the drawer expert (metres, radians, control steps)."""

    pre_grasp_distance: float = 0.10  # stand-off in front of the handle before the approach
    retract_distance: float = 0.15  # first move: straight back from the cabinet
    cartesian_step: float = 0.01  # waypoint spacing on straight-line segments
    pull_step: float = 0.008  # slower while pulling, so the grasp holds
    max_joint_step: float = 0.06  # rad per control step on joint-space moves
    close_steps: int = 10  # control steps to close the gripper and settle
    settle_steps: int = 5  # steps holding still after the pull
    # where to move the drawer, as a fraction of its travel: 0.75 opens it (prismatic_open@1 asks
    # for 0.5); a value <= 0 closes it
    target_fraction: float = 0.75
    ik_iterations: int = 200
    # approach tilted down by this angle (the fingers still close across a horizontal bar); a
    # level hand needs the Panda's joint 6 at its limit for low or near handles
    approach_pitch_deg: float = 0.0
    # +1 / -1: fixed finger-axis sign (one wrist mode in every demo); 0: nearest the current hand
    finger_axis: float = 0.0
    # > 0: the pre-grasp keyframe is solved from the rest pose and this many fixed perturbations of
    # it, and of the solutions inside the joint ranges the one nearest the rest pose is kept: one arm
    # posture for the task whatever the random initial pose (seeded at the current pose, the IK lands
    # in a different elbow/wrist posture from seed to seed, some clamped at a joint limit: measured
    # in docs/BENCHMARKS.md); 0: seeded at the current pose
    posture_restarts: int = 0
    # the 7 arm joints that "nearest" is measured to (Euclidean, rad); None: the rest pose
    posture: tuple[float, ...] | None = None
    # the fingers open while the arm holds still at the end (``settle``), the hand where the push
    # left it: closing a drawer, fingers still closed on the handle once it met its stop levered
    # it 4–5 % back open (measured on a bottom drawer: 1.9 % → 6.6 % in the last 6 steps)
    release_at_end: bool = False

    def __post_init__(self) -> None:
        if self.posture is not None and len(self.posture) != 7:
            raise ValueError(f"DrawerExpertConfig.posture must hold 7 arm joints, got {len(self.posture)}")
        if self.finger_axis not in (-1.0, 0.0, 1.0):
            raise ValueError(f"DrawerExpertConfig.finger_axis must be -1, 0 or +1, got {self.finger_axis}")
        if self.posture_restarts < 0:
            raise ValueError(f"DrawerExpertConfig.posture_restarts must be >= 0, got {self.posture_restarts}")
        if not -0.1 <= self.target_fraction <= 1:
            raise ValueError(f"DrawerExpertConfig.target_fraction must be in [-0.1, 1], got {self.target_fraction}")
        for name in ("pre_grasp_distance", "cartesian_step", "pull_step", "max_joint_step"):
            if getattr(self, name) <= 0:
                raise ValueError(f"DrawerExpertConfig.{name} must be > 0, got {getattr(self, name)}")


def grasp_rotation(pull_dir: np.ndarray, current: Rotation, pitch_deg: float = 0.0,
                   finger_axis: float = 0.0) -> Rotation:
    """Hand orientation for a horizontal bar: approach (TCP z) into the cabinet, fingers
    closing vertically (TCP y = ±world z), so they close across the bar.

    The gripper is symmetric, so either finger-axis sign grasps. ``finger_axis`` = +1 or -1 fixes
    the sign (TCP y along +z or -z); 0 takes the one nearer the hand's ``current`` orientation. The
    nearer sign depends on the random initial arm pose, and the two signs put the Panda's wrist in
    opposite modes (joint 5 ≈ +2.5 or -2.5 rad), so demonstrations of one task are split between
    two joint-space solutions; a fixed sign gives every demonstration the same one."""
    z = -pull_dir / np.linalg.norm(pull_dir)
    if pitch_deg:
        z = z * np.cos(np.deg2rad(pitch_deg)) - np.array([0.0, 0.0, 1.0]) * np.sin(np.deg2rad(pitch_deg))
        z /= np.linalg.norm(z)
    candidates = []
    for sign in (1.0, -1.0):
        y = np.array([0.0, 0.0, sign])
        y = y - z * (y @ z)
        y /= np.linalg.norm(y)
        candidates.append(Rotation.from_matrix(np.stack([np.cross(y, z), y, z], axis=1)))
    if finger_axis:
        return candidates[0] if finger_axis > 0 else candidates[1]
    return min(candidates, key=lambda r: (r * current.inv()).magnitude())


_pose = pose_from


class DrawerExpert:
    """Plans an opening of the env's target drawer at ``reset`` and replays it in ``act``.

    Implements ``artibench.envs.recorder.Controller``.

    Args:
        config: tuning.
    """

    def __init__(self, config: DrawerExpertConfig | None = None):
        self.config = config or DrawerExpertConfig()
        self.env = None
        self.current_plan: Plan | None = None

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
            q = self._ik(_pose(start + (end - start) * i / n, rot), q, name)
            out.append(q)
        return out

    def _joint_move(self, q0: np.ndarray, q1: np.ndarray) -> list[np.ndarray]:
        n = max(1, int(np.ceil(np.max(np.abs(q1[:7] - q0[:7])) / self.config.max_joint_step)))
        return [q0 + (q1 - q0) * i / n for i in range(1, n + 1)]

    # ------------------------------------------------------------------ plan
    def plan(self) -> Plan:
        """Compute the full action sequence from the current state.

        Raises:
            ExpertFailure: a keyframe has no IK solution.
        """
        cfg, env = self.config, self.env
        q0 = env.agent.robot.get_qpos()[0].cpu().numpy().astype(np.float64)
        handle = env.handle_pose().p.astype(np.float64)
        pull = env.pull_direction().astype(np.float64)
        tcp_q = env.agent.tcp.pose.sp.q  # w, x, y, z
        rot = grasp_rotation(pull, Rotation.from_quat([*tcp_q[1:], tcp_q[0]]), cfg.approach_pitch_deg,
                             cfg.finger_axis)
        pre = handle + pull * cfg.pre_grasp_distance
        limit = env.cabinet_spec.joint_limit
        q_now = float(env.cabinet.get_qpos()[0, env.target_qidx])
        travel = cfg.target_fraction * limit - q_now  # > 0 pulls out, < 0 pushes in
        end = handle + pull * travel

        rows: list[tuple[np.ndarray, float]] = []
        phases: dict[str, int] = {}

        def add(phase: str, qs: list[np.ndarray], gripper: float) -> None:
            phases.setdefault(phase, len(rows))
            rows.extend((q, gripper) for q in qs)

        tcp0 = env.agent.tcp.pose.sp
        start = tcp0.p.astype(np.float64)
        away = start + pull * cfg.retract_distance
        rot0 = Rotation.from_quat([*tcp0.q[1:], tcp0.q[0]])
        retract = self._line(start, away, rot0, q0, cfg.cartesian_step, "retract")
        add("retract", retract, GRIPPER_OPEN)
        q_pre = self._ik_posture(_pose(pre, rot), retract[-1], "pre_grasp")
        add("pre_grasp", self._joint_move(retract[-1], q_pre), GRIPPER_OPEN)
        approach = self._line(pre, handle, rot, q_pre, cfg.cartesian_step, "grasp")
        add("grasp", approach, GRIPPER_OPEN)
        add("close", [approach[-1]] * cfg.close_steps, GRIPPER_CLOSED)
        move = "pull" if travel > 0 else "push"
        pull_qs = self._line(handle, end, rot, approach[-1], cfg.pull_step, move)
        add(move, pull_qs, GRIPPER_CLOSED)
        add("settle", [pull_qs[-1]] * cfg.settle_steps, GRIPPER_OPEN if cfg.release_at_end else GRIPPER_CLOSED)

        actions = np.array([np.concatenate([q[:7], [g]]) for q, g in rows], dtype=np.float32)
        n_traj = len(pull_qs) + 1
        trajectory = handle[None] + pull[None] * np.linspace(0.0, travel, n_traj)[:, None]
        w, x, y, z = _pose(pre, rot).q
        kf = lambda p: np.concatenate([p, [w, x, y, z]]).astype(np.float32)  # noqa: E731
        return Plan(
            actions=actions, phases=phases,
            keyframes={"pre_grasp": kf(pre), "grasp": kf(handle), "pull_end": kf(end)},
            contact_point=handle.astype(np.float32), trajectory=trajectory.astype(np.float32),
        )
