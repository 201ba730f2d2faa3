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
from scipy.spatial.transform import Rotation

from artibench.envs.experts.base import (
    GRIPPER_CLOSED,
    GRIPPER_OPEN,
    IKConfig,
    IKExpert,
    Plan,
    pose_from,
    register_expert,
)


@dataclass(frozen=True)
class DrawerExpertConfig(IKConfig):
    """Tuning of the drawer expert (metres, radians, control steps), beyond the IK's."""

    pre_grasp_distance: float = 0.10  # stand-off in front of the handle before the approach
    retract_distance: float = 0.15  # first move: straight back from the cabinet
    pull_step: float = 0.008  # slower while pulling, so the grasp holds
    close_steps: int = 10  # control steps to close the gripper and settle
    settle_steps: int = 5  # steps holding still after the pull
    # where to move the drawer, as a fraction of its travel: 0.75 opens it (prismatic_open@1 asks
    # for 0.5); a value <= 0 closes it
    target_fraction: float = 0.75
    # approach tilted down by this angle (the fingers still close across a horizontal bar); a
    # level hand needs the Panda's joint 6 at its limit for low or near handles
    approach_pitch_deg: float = 0.0
    # +1 / -1: fixed finger-axis sign (one wrist mode in every demo); 0: nearest the current hand
    finger_axis: float = 0.0
    # the fingers open while the arm holds still at the end (``settle``), the hand where the push
    # left it: closing a drawer, fingers still closed on the handle once it met its stop lever it
    # a few per cent back open (docs/TUNING.md, "Experts")
    release_at_end: bool = False

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.finger_axis not in (-1.0, 0.0, 1.0):
            raise ValueError(f"DrawerExpertConfig.finger_axis must be -1, 0 or +1, got {self.finger_axis}")
        if not -0.1 <= self.target_fraction <= 1:
            raise ValueError(f"DrawerExpertConfig.target_fraction must be in [-0.1, 1], got {self.target_fraction}")
        for name in ("pre_grasp_distance", "pull_step"):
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



@register_expert("drawer_ik@1")
class DrawerExpert(IKExpert):
    """Plans an opening (or closing) of the env's target drawer at ``reset`` and replays it in ``act``.

    Implements ``artibench.envs.recorder.Controller``.

    Args:
        config: tuning.
    """

    def __init__(self, config: DrawerExpertConfig | None = None):
        super().__init__(config or DrawerExpertConfig())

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
        q_pre = self._ik_posture(pose_from(pre, rot), retract[-1], "pre_grasp")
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
        w, x, y, z = pose_from(pre, rot).q
        kf = lambda p: np.concatenate([p, [w, x, y, z]]).astype(np.float32)  # noqa: E731
        return Plan(
            actions=actions, phases=phases,
            keyframes={"pre_grasp": kf(pre), "grasp": kf(handle), "pull_end": kf(end)},
            contact_point=handle.astype(np.float32), trajectory=trajectory.astype(np.float32),
        )
