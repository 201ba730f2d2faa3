"""Scripted expert that opens a hinged door or lid by grasping its handle and swinging it on its arc.

Same machinery as the drawer expert (SAPIEN pinocchio IK per waypoint, ``pd_joint_pos``, named
failures), a curved pull. Once the fingers hold the handle, the grasp point's place on the part
is fixed: in the hinge's joint frame it is ``G``, and at angle θ it lies at ``hinge · Rx(θ) · G``.
The hand follows that point but keeps its grasp orientation: the bar (parallel to the hinge on
ovens and lids) turns in the closed fingers. Measured over 4 seeds each: a rigid grasp whose hand
turns with the part drives the Panda's joints 4 and 6 past their ranges along the arc (oven 1/4,
box 0/4); a fixed hand opens both 4/4 (``bench/suite_experts.py`` has the 50-seed table). The plan:
  0. ``retract``: the TCP backs straight away from the object (as the drawer expert);
  1. ``pre_grasp``: 10 cm off the handle along the face normal, fingers open, closing across the bar;
  2. ``grasp``: straight in to the handle;
  3. ``close``: the fingers close and hold;
  4. ``pull``: along the arc, 2° per waypoint, to ``target_fraction`` of the range; if the arm runs
     out of reach first, the arc ends at the last reachable waypoint provided it is past
     ``min_fraction`` (else ``ik_unreachable:pull``); ``hold``: a few steps for the arm to catch up;
  5. ``release``: the fingers open (the hinge holds the part's angle: ``HingedSpec.holds_angle``);
  6. ``retreat``: the hand backs off along its approach axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sapien
from scipy.spatial.transform import Rotation

from artibench.envs.experts.base import (
    GRIPPER_CLOSED,
    GRIPPER_OPEN,
    ExpertFailure,
    IKConfig,
    IKExpert,
    Plan,
    register_expert,
)
from artibench.envs.experts.base import pose_from as _pose


@dataclass(frozen=True)
class HingePullConfig:
    """Tuning of the hinge pulling expert (metres, degrees, control steps)."""

    pre_grasp_distance: float = 0.10
    retract_distance: float = 0.10
    target_fraction: float = 0.7  # of the hinge's range; revolute_open@1 asks for 0.5
    min_fraction: float = 0.58  # the shortest arc worth executing when the arm runs out of reach
    arc_step_deg: float = 2.0
    cartesian_step: float = 0.01
    max_joint_step: float = 0.06
    close_steps: int = 10
    release_steps: int = 8
    retreat: float = 0.08
    settle_steps: int = 5
    ik_iterations: int = 800
    ik_restarts: int = 12  # perturbed IK seeds tried when the plain one leaves the joint ranges
    max_arc_jump: float = 0.35  # rad: the largest joint change between two arc waypoints
    # the approach tilted down about the bar (the fingers still close across it): a level hand at
    # handle height puts the Panda's joint 6 at its limit, and the arc tilts the hand further
    approach_pitch_deg: float = 30.0
    # swing the part shut instead: the arc runs down to ``target_fraction`` (below 0 presses it
    # against its stop) and must get below ``min_fraction``; the hand is the one that would grasp
    # the handle of the shut part (a lid's tab from above), which still holds it when the lid stands open
    closing: bool = False
    # +1 / -1: the finger axis (TCP y) of the grasp points up / down in the world (one wrist mode in
    # every demo, as ``drawer_ik@2``); 0: the sign nearer the hand's current orientation, which
    # depends on the random initial arm pose and splits the demos between two wrist modes
    finger_axis: float = 0.0
    # > 0: the pre-grasp keyframe in one arm posture for every demo (``IKConfig.posture_restarts``)
    posture_restarts: int = 0
    # the share of the part's turn the hand follows along the arc (0: the hand keeps its grasp
    # orientation, as on ovens and lids; 1: a rigid grasp, turning with the part)
    hand_turn: float = 0.0
    # where backing off the handle along the approach axis leaves the arm's reach, back off along it
    # turned toward the arm's base by these weights in turn (``_retreat``); () = no fallback
    retreat_home: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        if self.finger_axis not in (-1.0, 0.0, 1.0):
            raise ValueError(f"HingePullConfig.finger_axis must be -1, 0 or +1, got {self.finger_axis}")
        if not self.arc_step_deg > 0:
            raise ValueError(f"HingePullConfig.arc_step_deg must be > 0, got {self.arc_step_deg}")
        if any(not w > 0 for w in self.retreat_home):
            raise ValueError(f"HingePullConfig.retreat_home weights must be > 0, got {self.retreat_home}")
        if self.closing:
            if not -0.1 <= self.target_fraction < self.min_fraction < 1:
                raise ValueError(f"HingePullConfig(closing=True) needs -0.1 <= target_fraction < min_fraction < 1, "
                                 f"got {self.target_fraction} and {self.min_fraction}")
        elif not 0 < self.min_fraction <= self.target_fraction <= 1:
            raise ValueError(f"HingePullConfig needs 0 < min_fraction <= target_fraction <= 1, got "
                             f"{self.min_fraction} and {self.target_fraction}")


#: a fixed finger-axis sign needs the axis at least this far out of the horizontal (|y·z|): nearer
#: level, "up" and "down" are no longer two clearly different hands
MIN_FINGER_TILT = 0.2
#: a bar whose direction has at least this vertical component (cos 30°) is a side door's: the
#: finger axis is level, and a fixed sign is read toward the door's free edge instead of up; the
#: approach's tilt (``approach_pitch_deg``, about the bar) turns it toward the free edge, since
#: "down" does not choose a sense about a vertical bar (it fell either way by rounding). Turned
#: away from the free edge, the wrist flex (joint 6) reaches its limit along the arc
#: (docs/TUNING.md, "Experts")
VERTICAL_BAR = 0.866


def across_bar(approach: np.ndarray, bar: np.ndarray, current: Rotation, finger_axis: float = 0.0,
               ref: np.ndarray | None = None) -> Rotation:
    """TCP orientation approaching along ``approach`` with the fingers closing across ``bar``.

    TCP z = approach, TCP y (the finger axis) ⟂ bar and approach. Of its two signs: with
    ``finger_axis`` = +1 / -1 the one whose y points along / against ``ref`` (default world up);
    with 0 the one whose hand is nearer ``current``.

    Raises:
        ExpertFailure: ``finger_axis`` is fixed but the axis lies within ``MIN_FINGER_TILT`` of
            perpendicular to ``ref`` (``finger_axis_ambiguous``).
    """
    z = approach / np.linalg.norm(approach)
    y0 = np.cross(bar, z)
    y0 /= np.linalg.norm(y0)
    cands = [Rotation.from_matrix(np.stack([np.cross(s * y0, z), s * y0, z], axis=1)) for s in (1.0, -1.0)]
    if finger_axis:
        along = float(y0[2]) if ref is None else float(y0 @ ref) / float(np.linalg.norm(ref))
        if abs(along) < MIN_FINGER_TILT:
            raise ExpertFailure("finger_axis_ambiguous")
        return cands[0] if (along > 0) == (finger_axis > 0) else cands[1]
    return min(cands, key=lambda r: (r * current.inv()).magnitude())


@register_expert("hinge_pull@1")
class HingePullExpert(IKExpert):
    """Implements ``Controller`` for ``ArtiOpenHinged-v1`` (the IK of ``base.IKExpert``)."""

    def __init__(self, config: HingePullConfig | None = None):
        cfg = config or HingePullConfig()
        super().__init__(IKConfig(ik_iterations=cfg.ik_iterations, max_joint_step=cfg.max_joint_step,
                                  posture_restarts=cfg.posture_restarts))
        self.pull_config = cfg
        # fixed (seeded) perturbations: the same state always gives the same plan
        rng = np.random.default_rng(0)
        self._seed_offsets = [np.zeros(7)] + [rng.uniform(-0.5, 0.5, 7) for _ in range(cfg.ik_restarts)]

    def _ik_near(self, world_pose: sapien.Pose, q: np.ndarray) -> np.ndarray | None:
        """An IK solution inside the joint ranges, near ``q``; ``None`` if there is none.

        SAPIEN's pinocchio IK ignores joint ranges. Seeded at ``q`` it may land outside them, so
        the redundant arm is re-seeded at fixed perturbations of ``q`` (the elbow's self-motion)
        and the in-range solution nearest ``q`` is kept, if no joint moves more than
        ``max_arc_jump``: along an arc a jump to another arm configuration would swing the part.
        """
        target = self.env.agent.robot.pose.sp.inv() * world_pose
        lo, hi = self._qlimits[:7, 0], self._qlimits[:7, 1]
        best, best_d = None, np.inf
        for k, offset in enumerate(self._seed_offsets):
            seed = np.asarray(q, dtype=np.float64).copy()
            seed[:7] += offset
            sol, ok, _ = self._pm.compute_inverse_kinematics(
                self._tcp_index, target, initial_qpos=seed, active_qmask=self._mask,
                max_iterations=self.pull_config.ik_iterations)
            sol = np.asarray(sol, dtype=np.float64)
            if not ok or np.any(sol[:7] < lo) or np.any(sol[:7] > hi):
                continue
            d = float(np.abs(sol[:7] - q[:7]).max())
            if d < best_d:
                best, best_d = sol, d
            if k == 0:
                break  # the plain seed stays in range: the nearest continuation
        return best if best_d <= self.pull_config.max_arc_jump else None

    def _retreat(self, end: sapien.Pose, end_rot: Rotation, q_end: np.ndarray) -> list[np.ndarray]:
        """Back off the released handle along the hand's approach axis; where that line leaves the
        arm's reach, along it turned toward the arm's base by each of ``retreat_home`` in turn
        (the approach axis plus that many times the horizontal unit vector toward the base)."""
        cfg = self.pull_config
        back = -end_rot.as_matrix()[:, 2]
        home = self.env.agent.robot.pose.sp.p - end.p
        home[2] = 0.0
        home /= max(float(np.linalg.norm(home)), 1e-9)
        dirs = [back] + [(back + w * home) / np.linalg.norm(back + w * home) for w in cfg.retreat_home]
        for d in dirs[:-1]:
            try:
                return self._line(end.p, end.p + d * cfg.retreat, end_rot, q_end, cfg.cartesian_step, "retreat")
            except ExpertFailure:
                pass
        return self._line(end.p, end.p + dirs[-1] * cfg.retreat, end_rot, q_end, cfg.cartesian_step, "retreat")

    def plan(self) -> Plan:
        cfg, env = self.pull_config, self.env
        q0 = env.agent.robot.get_qpos()[0].cpu().numpy().astype(np.float64)
        handle = env.handle_pose().p.astype(np.float64)
        out = env.pull_direction().astype(np.float64)
        tcp0 = env.agent.tcp.pose.sp
        now = Rotation.from_quat([*tcp0.q[1:], tcp0.q[0]])
        bar = env.handle_axis()
        hinge = env.hinge_frame()
        theta0 = float(env.cabinet.get_qpos()[0, env.target_qidx])
        limit = env.joint_limit
        if cfg.closing:  # the face normal and bar of the shut part: the hand that opens it, reversed
            h = hinge.to_transformation_matrix()[:3, :3]
            back = h @ Rotation.from_euler("x", -theta0).as_matrix() @ h.T
            out, bar = back @ out, back @ bar
        ref = None  # the finger axis's sign read upward, or toward a side door's free edge
        if abs(bar[2]) / np.linalg.norm(bar) > VERTICAL_BAR:
            ref = handle - hinge.p
            ref = ref - bar * (ref @ bar) / (bar @ bar)
        rot = across_bar(_pitched(-out, bar, cfg.approach_pitch_deg, ref),
                         bar, now, cfg.finger_axis, ref)
        back_off = -rot.as_matrix()[:, 2]  # from the handle back along the approach axis

        rows: list[tuple[np.ndarray, float]] = []
        phases: dict[str, int] = {}

        def add(phase: str, qs: list[np.ndarray], gripper: float) -> None:
            phases.setdefault(phase, len(rows))
            rows.extend((q, gripper) for q in qs)

        start = tcp0.p.astype(np.float64)
        retract = self._line(start, start + out * cfg.retract_distance, now, q0, cfg.cartesian_step, "retract")
        add("retract", retract, GRIPPER_OPEN)
        pre = handle + back_off * cfg.pre_grasp_distance
        q_pre = self._ik_posture(_pose(pre, rot), retract[-1], "pre_grasp")
        add("pre_grasp", self._joint_move(retract[-1], q_pre), GRIPPER_OPEN)
        approach = self._line(pre, handle, rot, q_pre, cfg.cartesian_step, "grasp")
        add("grasp", approach, GRIPPER_OPEN)
        add("close", [approach[-1]] * cfg.close_steps, GRIPPER_CLOSED)

        # the grasp in the hinge's joint frame at angle 0: G = Rx(-θ0) · hinge⁻¹ · T_grasp
        grasp_in_part = sapien.Pose(q=_rx(-theta0)) * hinge.inv() * _pose(handle, rot)
        q, path = approach[-1], []
        step = np.deg2rad(cfg.arc_step_deg) * (-1.0 if cfg.closing else 1.0)
        for th in np.arange(theta0, cfg.target_fraction * limit, step)[1:]:
            held = hinge * sapien.Pose(q=_rx(float(th))) * grasp_in_part
            if cfg.hand_turn:  # the hand turns by a share of the part's turn about the hinge
                turned = Rotation.from_rotvec(hinge.to_transformation_matrix()[:3, 0] * cfg.hand_turn * (th - theta0))
                world = _pose(held.p, turned * rot)
            else:
                world = sapien.Pose(held.p, _pose(held.p, rot).q)  # the hand keeps its grasp orientation
            q_next = self._ik_near(world, q)
            if q_next is None:
                if (th > cfg.min_fraction * limit) if cfg.closing else (th < cfg.min_fraction * limit):
                    raise ExpertFailure("ik_unreachable:pull")
                break  # far enough: stop where the arm can still follow
            q = q_next
            path.append((q, world))
        if not path:
            raise ExpertFailure("ik_unreachable:pull")
        add("pull", [x[0] for x in path], GRIPPER_CLOSED)
        q_end, end = path[-1]
        add("hold", [q_end] * cfg.settle_steps, GRIPPER_CLOSED)  # the arm lags its targets under load
        add("release", [q_end] * cfg.release_steps, GRIPPER_OPEN)
        end_rot = Rotation.from_quat([*end.q[1:], end.q[0]])
        back = self._retreat(end, end_rot, q_end)
        add("retreat", back, GRIPPER_OPEN)
        add("settle", [back[-1]] * cfg.settle_steps, GRIPPER_OPEN)

        actions = np.array([np.concatenate([x[:7], [g]]) for x, g in rows], dtype=np.float32)
        w, x, y, z = _pose(pre, rot).q
        kf = lambda p: np.concatenate([p, [w, x, y, z]]).astype(np.float32)  # noqa: E731
        return Plan(
            actions=actions, phases=phases,
            keyframes={"pre_grasp": kf(pre), "grasp": kf(handle),
                       "pull_end": np.concatenate([end.p, end.q]).astype(np.float32)},
            contact_point=handle.astype(np.float32),
            trajectory=np.array([handle] + [p.p for _, p in path], dtype=np.float32),
        )


def _pitched(approach: np.ndarray, bar: np.ndarray, pitch_deg: float, toward: np.ndarray | None = None) -> np.ndarray:
    """``approach`` turned about ``bar`` by ``pitch_deg`` towards world down (either sense of ``bar``),
    or, given ``toward`` (about a vertical bar, where "down" does not choose), towards ``toward``."""
    a = np.deg2rad(pitch_deg)
    axis = bar / np.linalg.norm(bar)
    cands = [Rotation.from_rotvec(s * a * axis).apply(approach) for s in (1.0, -1.0)]
    if toward is not None:
        return max(cands, key=lambda v: float(v @ toward))
    return min(cands, key=lambda v: v[2])


def _rx(theta: float) -> list[float]:
    """Quaternion (w, x, y, z) of a turn by ``theta`` about x (SAPIEN's revolute axis)."""
    return [float(np.cos(theta / 2)), float(np.sin(theta / 2)), 0.0, 0.0]
