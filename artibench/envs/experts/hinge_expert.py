"""Scripted expert that closes a hinged door or lid by pushing its outer face along the hinge arc.

Same machinery as the drawer expert (SAPIEN pinocchio IK per waypoint, ``pd_joint_pos``, named
failures), different path. The push point is fixed on the part (away from its handle); at angle
θ it lies at ``hinge · Rx(θ) · p`` and the face normal turns with it, so the plan is:
  1. ``pre_push``: 10 cm off the face at the current angle, fingers closed (joint-space move);
  2. ``approach``: straight in until the fingertips touch the face;
  3. ``push``: along the arc to a few degrees past shut, the fingertips 5 mm "inside" the face so the
     PD controller keeps pressing;
  4. ``retreat``: straight back off the closed face.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sapien
from scipy.spatial.transform import Rotation

from artibench.envs.experts.base import GRIPPER_CLOSED, ExpertFailure, IKConfig, IKExpert, Plan, register_expert
from artibench.envs.experts.base import pose_from as _pose


@dataclass(frozen=True)
class HingeExpertConfig:
    """Tuning of the hinge pushing expert (metres, degrees)."""

    pre_distance: float = 0.10
    press_depth: float = 0.01  # fingertips this far inside the face while pushing
    width_fraction: float = 0.6  # push point's distance from the hinge, as a fraction of the door width
    push_height: tuple[float, float] = (0.35, 0.65)  # clamp of the push height (m): the Panda's comfort band
    arc_step_deg: float = 2.0
    overshoot_deg: float = 8.0  # the hinge's lower limit stops the part; the arm keeps pressing
    retreat: float = 0.08
    cartesian_step: float = 0.01
    max_joint_step: float = 0.06
    settle_steps: int = 5
    ik_iterations: int = 800
    # when IK from the previous waypoint and from the rest pose both fail, retry from this many
    # fixed perturbations of the previous waypoint (0: fail at once, as version 1 does;
    # docs/TUNING.md, "Experts")
    ik_restarts: int = 0
    # a lid is pressed from above; this tilts the hand's approach away from the arm (fingertips
    # leading, the wrist nearer the base). 0 = straight down, as versions 1 and 2: a raised toilet
    # seat's front rim is out of a straight-down hand's reach, and in a tilted one's along the whole
    # arc (docs/TUNING.md, "Experts")
    lid_press_pitch_deg: float = 0.0
    # press the part further *open* instead, to this fraction of its range (an oven door that the
    # pull left standing half open is pressed down flat by its outer face); None: close it
    press_open_to: float | None = None
    # the joint-space move to the pre-push pose can sweep the hand through the door it is about to
    # push, swinging it further open first (docs/TUNING.md, "Experts").
    # With a margin (m), that move is checked by forward kinematics (link origins against the door
    # panel grown by the margin) and, where it strikes, goes through the first via point of
    # ``via_offsets`` whose two legs are clear. None: no check (versions 1 and 2)
    clear_door_margin: float | None = None
    # via points, each (along the pre-push normal, up, horizontally toward the arm's base) from the
    # pre-push point (m): the hand goes round a door's free edge on the arm's side
    via_offsets: tuple[tuple[float, float, float], ...] = (
        (0.0, 0.0, 0.2), (0.05, 0.05, 0.2), (0.0, 0.0, 0.3), (0.1, 0.0, 0.15), (0.15, 0.0, 0.0), (0.1, 0.15, 0.0))
    # a side door shut by a hand that starts on its inner side (a chain's, after putting an item in
    # through the opening): the move to the pre-push pose first goes in straight lines to this far
    # (m) beyond the door's free edge, then as far out on its outer side. None: no such lead-in
    round_free_edge: float | None = None
    # +1 / -1: the pushing hand's finger axis (TCP y) fixed along / against world up (world x for a
    # lid pressed from above), so every demo of a task holds one wrist mode (as ``drawer_ik@2``);
    # 0: the sign nearest the hand's current orientation, which the random initial pose decides
    finger_axis: float = 0.0

    def __post_init__(self) -> None:
        if self.clear_door_margin is not None and not 0.0 <= self.clear_door_margin < 0.2:
            raise ValueError("HingeExpertConfig.clear_door_margin must be in [0, 0.2) m or None, "
                             f"got {self.clear_door_margin}")
        if self.finger_axis not in (-1.0, 0.0, 1.0):
            raise ValueError(f"HingeExpertConfig.finger_axis must be -1, 0 or +1, got {self.finger_axis}")
        if self.round_free_edge is not None and not 0.0 < self.round_free_edge < 0.4:
            raise ValueError(f"HingeExpertConfig.round_free_edge must be in (0, 0.4) m or None, "
                             f"got {self.round_free_edge}")
        if self.press_open_to is not None and not 0.0 < self.press_open_to <= 1.0:
            raise ValueError(f"HingeExpertConfig.press_open_to must be in (0, 1], got {self.press_open_to}")
        if not 0.0 <= self.lid_press_pitch_deg < 80.0:
            raise ValueError("HingeExpertConfig.lid_press_pitch_deg must be in [0, 80), "
                             f"got {self.lid_press_pitch_deg}")


def _rot_facing(normal: np.ndarray, current: Rotation, finger_axis: float = 0.0) -> Rotation:
    """TCP orientation approaching along ``-normal``; finger axis (TCP y) along world up (world x
    when the approach is near vertical) with ``finger_axis`` = +1, against it with -1, and with 0
    the sign nearest the current hand."""
    z = -normal / np.linalg.norm(normal)
    ref = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    best = None
    for sign in ((finger_axis,) if finger_axis else (1.0, -1.0)):
        y = sign * (ref - z * (ref @ z))
        y /= np.linalg.norm(y)
        r = Rotation.from_matrix(np.stack([np.cross(y, z), y, z], axis=1))
        if best is None or (r * current.inv()).magnitude() < (best * current.inv()).magnitude():
            best = r
    return best


def free_edge(env) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A side door's free edge: (``edge``: the point on it at the hinge's height, world;
    ``along``: the horizontal unit vector from the hinge toward it; ``out``: the horizontal unit
    normal of the door's outer face, at the door's current angle)."""
    hinge = env.hinge_frame().p.astype(np.float64)
    along = env.handle_pose().p.astype(np.float64) - hinge
    out = np.asarray(env.pull_direction(), dtype=np.float64)
    along[2] = out[2] = 0.0
    along, out = along / np.linalg.norm(along), out / np.linalg.norm(out)
    return hinge + along * env.hinged_spec.size[1], along, out


@register_expert("hinge_push@1")
class HingePushExpert(IKExpert):
    """Implements ``Controller`` for ``ArtiCloseHinged-v1`` (the IK of ``base.IKExpert``)."""

    def __init__(self, config: HingeExpertConfig | None = None):
        # arcs visit wrist orientations far from the IK seeds: allow the solver more iterations
        super().__init__(IKConfig(ik_iterations=(config or HingeExpertConfig()).ik_iterations))
        self.hinge_config = config or HingeExpertConfig()
        rng = np.random.default_rng(0)  # fixed perturbations: the same state gives the same plan
        self._restarts = [rng.uniform(-0.5, 0.5, 7) for _ in range(self.hinge_config.ik_restarts)]

    def _ik(self, world_pose: sapien.Pose, q_init: np.ndarray, name: str) -> np.ndarray:
        try:
            return super()._ik(world_pose, q_init, name)
        except ExpertFailure:
            for offset in self._restarts:  # only where the plain seeds failed: plans that worked are unchanged
                try:
                    return super()._ik(world_pose, np.asarray(q_init, dtype=np.float64) + np.r_[offset, 0.0, 0.0], name)
                except ExpertFailure:
                    continue
            raise

    def _push_point(self, spec, part: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Push point and outward face normal of the closed ``part``, object (body) frame."""
        d, w, h = spec.size
        cfg = self.hinge_config
        t, z0 = spec.thickness, spec.plinth_height
        # rigid panels: any point pushes; nearer the hinge means a shorter arc for the arm, and the
        # handle (6 cm from the free edge) stays clear at 60 % of the width
        z = float(np.clip(z0 + h / 2, *cfg.push_height))
        if spec.hinge == "left":  # hinge at +y, free edge at -y
            return np.array([d / 2 + t, w / 2 - cfg.width_fraction * w, z]), np.array([1.0, 0, 0])
        if spec.hinge == "right":
            return np.array([d / 2 + t, -w / 2 + cfg.width_fraction * w, z]), np.array([1.0, 0, 0])
        if spec.hinge == "back_top":  # on the top face (a seat's front rim)
            x0, depth, bottom, t = spec.panel(part)
            # a seat is a ring: the middle of its front rim (a panel's 78 % of the depth is its hole)
            x = depth - spec.seat_ring / 2 if part == "seat" else cfg.width_fraction * depth * 1.3
            return np.array([x0 + x, 0.0, bottom + t]), np.array([0, 0, 1.0])
        if spec.hinge == "bottom" and cfg.press_open_to is not None:
            # pressed further open by its inner face (which faces up once the door is down), near
            # its top edge
            return np.array([d / 2, 0.0, z0 + cfg.width_fraction * 1.3 * h]), np.array([-1.0, 0, 0])
        raise ExpertFailure(f"unsupported_hinge:{spec.hinge}")

    def _strikes(self, path: list[np.ndarray], door: sapien.Pose, half: np.ndarray) -> bool:
        """Whether a link origin of the arm's distal links comes within ``clear_door_margin`` of the
        door panel (pose ``door``, half size ``half``) at any waypoint of ``path``. Origins, not
        meshes: the margin stands for the links' size."""
        to_door = door.inv() * self.env.agent.robot.pose.sp
        grown = half + self.hinge_config.clear_door_margin
        for q in path:
            self._pm.compute_forward_kinematics(np.r_[q[:7], self._rest[7:]].astype(np.float64))
            for j in self._distal:
                if np.all(np.abs((to_door * self._pm.get_link_pose(j)).p) <= grown):
                    return True
        return False

    def _clear_move(self, q0: np.ndarray, q_pre: np.ndarray, p_pre: np.ndarray, n0: np.ndarray,
                    rot0: Rotation, theta0: float) -> list[np.ndarray]:
        """The joint-space move to the pre-push pose; with ``clear_door_margin``, through the first
        via point whose legs clear the door where the direct move strikes it (the direct move when
        none does: the plan is then version 2's)."""
        direct = self._joint_move(q0, q_pre)
        cfg, env = self.hinge_config, self.env
        if cfg.clear_door_margin is None:
            return direct
        if not hasattr(self, "_distal"):
            names = [link.name for link in env.agent.robot.get_links()]
            self._distal = [i for i, n in enumerate(names) if n not in ("panda_link0", "panda_link1", "panda_link2")]
        center, half = env.hinged_spec.door_box(getattr(env, "part", None))
        turned = sapien.Pose(q=[np.cos(theta0 / 2), np.sin(theta0 / 2), 0.0, 0.0])  # the door's angle about x
        door = env.hinge_frame() * turned * sapien.Pose(center)
        if not self._strikes(direct, door, half):
            return direct
        home = env.agent.robot.pose.sp.p - p_pre
        home[2] = 0.0
        home /= max(float(np.linalg.norm(home)), 1e-9)
        for out, up, back in cfg.via_offsets:
            try:
                via = p_pre + n0 * out + np.array([0.0, 0.0, up]) + home * back
                q_via = self._ik(_pose(via, rot0), q0, "pre_push_via")
            except ExpertFailure:
                continue
            path = self._joint_move(q0, q_via) + self._joint_move(q_via, q_pre)
            if not self._strikes(path, door, half):
                return path
        return direct

    def _round_edge(self, q0: np.ndarray, current: Rotation) -> list[np.ndarray]:
        """Straight TCP lines (the hand's orientation kept) from where it is to ``round_free_edge``
        beyond the side door's free edge, then as far out on its outer side: a hand inside the
        opening reaches the outer face round the edge instead of through the door."""
        env, c = self.env, self.hinge_config.round_free_edge
        edge, along, out = free_edge(env)
        start = env.agent.tcp.pose.sp.p.astype(np.float64)
        beyond = np.array([*(edge + along * c)[:2], start[2]])
        outside = beyond + out * c
        path = self._line(start, beyond, current, q0, self.hinge_config.cartesian_step, "pre_push_round")
        return path + self._line(beyond, outside, current, path[-1], self.hinge_config.cartesian_step,
                                 "pre_push_round")

    def plan(self) -> Plan:
        cfg, env = self.hinge_config, self.env
        spec = env.hinged_spec
        hinge = env.hinge_frame()
        part = getattr(env, "part", None)
        jp_inv = spec.joint_pose(part).inv()
        p_body, n_body = self._push_point(spec, part)
        p_local = (jp_inv * sapien.Pose(p_body)).p
        n_local = jp_inv.to_transformation_matrix()[:3, :3] @ n_body
        h_mat = hinge.to_transformation_matrix()
        # lids, and a door pressed further open (its inner face turns up), are pressed from above
        lid = spec.hinge == "back_top" or cfg.press_open_to is not None
        pitch = np.deg2rad(cfg.lid_press_pitch_deg)
        front = env.cabinet.pose.sp.to_transformation_matrix()[:3, 0]  # the body's +x: toward the arm
        press_normal = np.cos(pitch) * np.array([0.0, 0.0, 1.0]) + np.sin(pitch) * front

        def at(theta: float, off: float) -> tuple[np.ndarray, np.ndarray]:
            """Push point offset ``off`` along the approach normal, and that normal, at ``theta``.

            A lid's outer face turns away from the arm as it opens, so a lid is pressed from
            above (world up, tilted by ``lid_press_pitch_deg`` toward the arm) instead of along its
            face normal."""
            rx = Rotation.from_euler("x", theta).as_matrix()
            n = press_normal if lid else h_mat[:3, :3] @ rx @ n_local
            p = h_mat[:3, :3] @ (rx @ p_local) + h_mat[:3, 3]
            return p + n * off, n

        q0 = env.agent.robot.get_qpos()[0].cpu().numpy().astype(np.float64)
        theta0 = float(env.cabinet.get_qpos()[0, env.target_qidx])
        tcp_q = env.agent.tcp.pose.sp.q
        current = Rotation.from_quat([*tcp_q[1:], tcp_q[0]])
        rows: list[np.ndarray] = []
        phases: dict[str, int] = {}

        def add(phase: str, qs: list[np.ndarray]) -> None:
            phases.setdefault(phase, len(rows))
            rows.extend(qs)

        p_pre, n0 = at(theta0, cfg.pre_distance)
        rot0 = _rot_facing(n0, current, cfg.finger_axis)  # the arc then keeps its sign (nearest)
        q_pre = self._ik(_pose(p_pre, rot0), q0, "pre_push")
        if cfg.round_free_edge is not None and spec.hinge in ("left", "right"):
            lead = self._round_edge(q0, current)
            add("pre_push", lead + self._joint_move(lead[-1], q_pre))
        else:
            add("pre_push", self._clear_move(q0, q_pre, p_pre, n0, rot0, theta0))
        p_touch, _ = at(theta0, 0.0)
        approach = self._line(p_pre, p_touch, rot0, q_pre, cfg.cartesian_step, "approach")
        add("approach", approach)
        q = approach[-1]
        if cfg.press_open_to is None:  # shut, a few degrees into the stop
            end = -np.deg2rad(cfg.overshoot_deg)
            thetas = list(np.arange(theta0, end, -np.deg2rad(cfg.arc_step_deg))[1:]) + [end]
        else:  # further open, to the asked fraction (the upper stop holds the part there)
            end = cfg.press_open_to * env.joint_limit
            thetas = list(np.arange(theta0, end, np.deg2rad(cfg.arc_step_deg))[1:]) + [end]
        path, rot = [], rot0
        for th in thetas:
            p, n = at(float(th), -cfg.press_depth)
            rot = _rot_facing(n, rot)
            q = self._ik(_pose(p, rot), q, "push")
            path.append((q, p))
        add("push", [x[0] for x in path])
        p_end = path[-1][1]
        _, n_end = at(0.0 if cfg.press_open_to is None else thetas[-1], 0.0)
        back = self._line(p_end, p_end + n_end * cfg.retreat, rot, q, cfg.cartesian_step, "retreat")
        add("retreat", back)
        add("settle", [back[-1]] * cfg.settle_steps)
        actions = np.array([np.concatenate([x[:7], [GRIPPER_CLOSED]]) for x in rows], dtype=np.float32)
        w, x, y, z = _pose(p_pre, rot0).q
        contact, _ = at(theta0, 0.0)
        return Plan(
            actions=actions, phases=phases,
            keyframes={"pre_push": np.concatenate([p_pre, [w, x, y, z]]).astype(np.float32)},
            contact_point=contact.astype(np.float32),
            trajectory=np.array([p for _, p in path], dtype=np.float32),
        )
