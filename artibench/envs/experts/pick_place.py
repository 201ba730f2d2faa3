"""Pick and place keyframes for the long-horizon chains, planned from the current state.

Through the clamped IK every expert shares (``base.IKExpert``): ``pick`` (over the item, then
``hover`` m above it, fingers closing across its narrow side, pointing down; ``pick_grasp`` then
descends from where the arm settled, closes and lifts), ``place`` (over a receptacle that opens
upward, lowered, released, straight up), ``place_through`` (in through a front opening: an oven's
or a side door's), ``release`` (off a handle) and ``round_door_edge`` (from an open side door's
outer face to its inner side). Each adds its phases to a ``Segment``; an unreachable keyframe
raises ``ExpertFailure("ik_unreachable:<name>")``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sapien
from scipy.spatial.transform import Rotation, Slerp

from artibench.envs.experts.base import GRIPPER_CLOSED, GRIPPER_OPEN, ExpertFailure, IKExpert, pose_from
from artibench.envs.experts.hinge_expert import free_edge


@dataclass(frozen=True)
class PickPlaceConfig:
    """Tuning of the pick and place keyframes (metres, control steps)."""

    hover: float = 0.12  # above the grasp / release point before the straight descent
    lift: float = 0.20  # straight up after closing on the item
    drop: float = 0.02  # item bottom above the receptacle floor when released
    rim_margin: float = 0.06  # ... but never lower than this under the receptacle's rim (hand clearance)
    retreat: float = 0.10  # off a handle (along the part's normal) or up from a released item
    grasp_min_z: float = 0.012  # TCP height floor: thin items are grasped above their centre
    place_pitch_deg: float = 30.0  # the placing hand leans away from the base (reach)
    place_nearer: float = 0.0  # m: the release point moved this far from the receptacle's toward the base
    settle_steps: int = 8  # holds at the end of every approach (the arm catches up with its target)
    close_steps: int = 12
    ik_restarts: int = 12  # perturbed IK seeds tried when the plain one leaves the joint ranges
    ik_tolerance: float = 0.005  # m: a range-clamped IK solution is kept only this close to its target
    transit_tolerance: float = 0.03  # ... on the way to the item, where the path need not be exact
    transit_max_z: float = 0.60  # the hand crosses to above the item no higher than this (reach)
    release_steps: int = 8
    # through a front opening (an oven door): the hand crosses over the open door to this far in
    # front of the opening, then in along a straight line to ``inside_lift`` above the release
    front_clearance: float = 0.25
    inside_lift: float = 0.06
    # ... through a side door, the hand goes down in front of the opening and in level with it,
    # leaning this far from vertical toward the opening, ``side_inside_lift`` above the release:
    # nearer vertical the cavity (0.9 m out) is out of reach, further the forearm swings onto the
    # open door (docs/TUNING.md, "Experts")
    side_door_pitch_deg: float = 45.0
    side_inside_lift: float = 0.03
    # after opening a side door, the hand goes round its free edge this far beyond it, then this far
    # inside it (``round_door_edge``)
    side_round_edge: float = 0.10
    side_round_out: float = 0.10

    def __post_init__(self) -> None:
        for name in ("hover", "lift", "retreat", "grasp_min_z", "settle_steps", "close_steps", "release_steps",
                     "side_round_edge", "side_round_out"):
            if not getattr(self, name) > 0:
                raise ValueError(f"PickPlaceConfig.{name} must be > 0, got {getattr(self, name)!r}")
        if self.drop < 0 or self.rim_margin < 0:
            raise ValueError(f"PickPlaceConfig.drop and rim_margin must be >= 0, got {self.drop}, {self.rim_margin}")


def top_down(finger_dir: np.ndarray, current: Rotation | None, pitch_deg: float = 0.0):
    """Hand pointing down with the fingers closing along ``finger_dir`` (made horizontal), tilted
    ``pitch_deg`` about the finger axis (the TCP z leans toward ``finger_dir`` × up); of the two
    symmetric finger signs, the one nearer the hand's ``current`` orientation (both, for ``None``).

    A pitched hand reaches higher and farther: a level top-down hand reaches a TCP 0.55 m high
    at 0.65 m from the base, pitched 30° 0.70 m high (SAPIEN IK on the Panda, measured).
    """
    y = np.array([finger_dir[0], finger_dir[1], 0.0])
    y /= np.linalg.norm(y)
    lean = np.cross(y, [0.0, 0.0, 1.0])
    p = np.deg2rad(pitch_deg)
    z = np.cos(p) * np.array([0.0, 0.0, -1.0]) + np.sin(p) * lean
    cands = [Rotation.from_matrix(np.stack([np.cross(s * y, z), s * y, z], axis=1)) for s in (1.0, -1.0)]
    return cands if current is None else min(cands, key=lambda r: (r * current.inv()).magnitude())


def _rot(pose) -> Rotation:
    w, x, y, z = pose.q
    return Rotation.from_quat([x, y, z, w])


def off_handle(env) -> np.ndarray:
    """Unit direction to back off a released handle: out along the part's normal and as much up
    (straight out from a low drawer folds the arm against its elbow limit: measured on the bottom
    drawer, where the next move then had no IK solution)."""
    d = np.asarray(env.pull_direction(), dtype=np.float64) + np.array([0.0, 0.0, 1.0])
    return d / np.linalg.norm(d)


class Segment:
    """Actions and phases of one planned step (phase names local to the step)."""

    def __init__(self):
        self.rows: list[np.ndarray] = []
        self.phases: dict[str, int] = {}

    def add(self, phase: str, qs: list[np.ndarray], gripper: float) -> None:
        self.phases.setdefault(phase, len(self.rows))
        self.rows.extend(np.concatenate([q[:7], [gripper]]).astype(np.float32) for q in qs)


class PickPlacePlanner(IKExpert):
    """Pick and place keyframes from the current state (``base.IKExpert``'s IK and interpolation)."""

    def __init__(self, config: PickPlaceConfig | None = None):
        super().__init__()
        self.pp = config or PickPlaceConfig()
        rng = np.random.default_rng(0)  # fixed perturbations: the same state gives the same plan
        self._offsets = [rng.uniform(-0.6, 0.6, 7) for _ in range(self.pp.ik_restarts)]

    def _ik(self, world_pose: sapien.Pose, q_init: np.ndarray, name: str, tolerance: float | None = None) -> np.ndarray:
        """An IK solution inside the joint ranges, the nearest to ``q_init``.

        SAPIEN's IK ignores joint ranges; the drawer expert clamps its solution, which near the
        floor put the hand 10–18 cm from the item (measured). Here the plain seed, then the rest
        pose and fixed perturbations of ``q_init`` are tried, and an out-of-range solution is
        accepted only if, clamped, it still puts the TCP within ``ik_tolerance``.
        """
        target = self.env.agent.robot.pose.sp.inv() * world_pose
        lo, hi = self._qlimits[:7, 0], self._qlimits[:7, 1]
        q_init = np.asarray(q_init, dtype=np.float64)
        best, best_d = None, np.inf
        for k, seed in enumerate([q_init, self._rest] + [q_init + np.r_[o, 0.0, 0.0] for o in self._offsets]):
            sol, ok, _ = self._pm.compute_inverse_kinematics(
                self._tcp_index, target, initial_qpos=np.asarray(seed, dtype=np.float64),
                active_qmask=self._mask, max_iterations=self.config.ik_iterations)
            if not ok:
                continue
            sol = np.asarray(sol, dtype=np.float64)
            if np.any(sol[:7] < lo) or np.any(sol[:7] > hi):
                sol[:7] = np.clip(sol[:7], lo, hi)
                self._pm.compute_forward_kinematics(sol)
                tol = self.pp.ik_tolerance if tolerance is None else tolerance
                if np.linalg.norm(self._pm.get_link_pose(self._tcp_index).p - target.p) > tol:
                    continue
            d = float(np.abs(sol[:7] - q_init[:7]).max())
            if d < best_d:
                best, best_d = sol, d
            if k == 0:
                break  # the plain seed is good: the nearest continuation of the line
        if best is None:
            raise ExpertFailure(f"ik_unreachable:{name}")
        return best

    def _state(self):
        q = self.env.agent.robot.get_qpos()[0].cpu().numpy().astype(np.float64)
        tcp = self.env.agent.tcp.pose.sp
        return q, tcp.p.astype(np.float64), _rot(tcp)

    def _sweep(self, start: np.ndarray, end: np.ndarray, r0: Rotation, r1: Rotation, q: np.ndarray,
               name: str, tolerance: float | None = None) -> list[np.ndarray]:
        """A straight TCP line that turns the hand from ``r0`` to ``r1`` on the way (slerp), with
        IK at every ``cartesian_step``: transit moves stay where the line is, clear of the object,
        which a joint-space move between the two ends does not (it swung the arm through drawers)."""
        n = max(2, int(np.ceil(max(np.linalg.norm(end - start) / self.config.cartesian_step,
                                   (r1 * r0.inv()).magnitude() / 0.05))))
        slerp = Slerp([0.0, 1.0], Rotation.concatenate([r0, r1]))
        out = []
        for s in np.linspace(0.0, 1.0, n + 1)[1:]:
            # a transit waypoint need not be exact (the end is: ``tolerance`` applies before it)
            tol = tolerance if tolerance is not None and s < 1.0 else None
            q = self._ik(pose_from(start + (end - start) * s, slerp([s])[0]), q, name, tol)
            out.append(q)
        return out

    def release(self, seg: Segment, away: np.ndarray) -> np.ndarray:
        """Open the hand where it is, then back off along ``away``; returns the last joint target."""
        q, p, rot = self._state()
        seg.add("release", [q] * self.pp.release_steps, GRIPPER_OPEN)
        # off the handle with the part expert's own (clamped) IK: the hand starts where that IK put
        # it, often against a joint limit, where a range-strict solution does not exist
        back, n = [], max(1, int(np.ceil(self.pp.retreat / self.config.cartesian_step)))
        for i in range(1, n + 1):
            q = IKExpert._ik(self, pose_from(p + away * self.pp.retreat * i / n, rot), q, "pick.retreat")
            back.append(q)
        seg.add("retreat", back, GRIPPER_OPEN)
        return back[-1]

    def round_door_edge(self, seg: Segment, env) -> np.ndarray:
        """From an open side door's outer face (the pull's retreat left the hand off the handle) to
        its inner side, round the free edge in straight lines at the hand's height and orientation:
        along the door (as far off it as the hand is) to ``side_round_edge`` beyond the free edge,
        then across to ``side_round_out`` inside it. A door taller than the transit height stands
        between its outer face and the item on the free edge's side, and the pick's sweep pushed
        it shut (measured: a 0.70 m cabinet door from 63 % to 23–43 % open). Where that is out of
        reach and the door's top is lower than ``transit_max_z`` (a microwave's: the pick goes over
        it), nothing is added. Returns the last joint target.

        Raises:
            ExpertFailure: ``ik_unreachable:round_edge``, past a door as tall as the transit height.
        """
        cfg, spec = self.pp, env.hinged_spec
        q, p, rot = self._state()
        top = float(env.cabinet.pose.sp.p[2]) + spec.plinth_height + spec.size[2]
        edge, along, out = free_edge(env)
        edge = edge + along * cfg.side_round_edge
        off = max(float((p - edge) @ out), cfg.side_round_out)
        beyond = np.array([*(edge + out * off)[:2], p[2]])
        inside = np.array([*(edge - out * cfg.side_round_out)[:2], p[2]])
        trial = Segment()
        try:
            q = self._legs(trial, p, q, rot, [("round_edge", beyond, "round_edge", GRIPPER_OPEN, False),
                                              ("round_edge", inside, "round_edge", GRIPPER_OPEN, True)])
        except ExpertFailure:
            if top >= cfg.transit_max_z:
                raise
            return q
        seg.phases.setdefault("round_edge", len(seg.rows))
        seg.rows.extend(trial.rows)
        return q

    def pick(self, seg: Segment, q: np.ndarray, tcp_p: np.ndarray, tcp_rot: Rotation, grasp: np.ndarray,
             finger_dir: np.ndarray, name: str = "pick.pre_grasp", high: bool = False):
        """To ``hover`` m above ``grasp`` (the TCP's grasp point, world) in a floor-pick posture, the
        fingers to close along ``finger_dir`` (horizontal part used); returns (hover, grasp, rotation).
        ``high``: up to ``transit_max_z`` first and across at that height (from a side door's handle)."""
        cfg = self.pp
        grasp = np.array(grasp, dtype=np.float64)
        grasp[2] = max(grasp[2], cfg.grasp_min_z)
        hover = grasp + [0.0, 0.0, cfg.hover]
        # high above the item first, then down: a straight line from a lid's top or a drawer's
        # handle to the floor cuts through the object's front corner (measured on the box)
        above = np.array([hover[0], hover[1], min(max(hover[2], tcp_p[2]), cfg.transit_max_z)])
        lead: list[np.ndarray] = []
        if high:  # a side door's handle at mid-height, near the base: across low, the wrist ran out of range
            above[2] = cfg.transit_max_z
            up = np.array([tcp_p[0], tcp_p[1], max(tcp_p[2], above[2])])
            lead = self._sweep(tcp_p, up, tcp_rot, tcp_rot, q, name, cfg.transit_tolerance)
            tcp_p, q = up, lead[-1]
        # over the item, change to the arm posture of a floor pick (the rest pose turned toward the
        # item): the posture inherited from a lid's handle kept the forearm low beside the item,
        # where it struck the box on the way down (measured: panda_link5 against the body). Of the
        # two finger signs, the one whose posture stays nearest that pose (the other can need the
        # shoulder turned round: joint 1 at -2.3 rad, the forearm on the toolbox, measured).
        canonical = self._rest.copy()
        canonical[0] = np.arctan2(grasp[1], grasp[0])
        options = []
        for rot in top_down(np.asarray(finger_dir, dtype=np.float64), None):
            try:
                q_c = self._ik(pose_from(above, rot), canonical, name)
            except ExpertFailure:
                continue
            options.append((float(np.abs(q_c[:7] - canonical[:7]).max()), rot, q_c))
        if not options:
            raise ExpertFailure(f"ik_unreachable:{name}")
        _, rot, q_can = min(options, key=lambda o: o[0])
        try:
            to_item = lead + self._sweep(tcp_p, above, tcp_rot, rot, q, name, cfg.transit_tolerance)
        except ExpertFailure:
            # from an arm folded near its elbow and wrist limits (a bottom drawer's handle: joints 4
            # and 5 within 0.3 rad of their ranges' ends) the turning sweep has no IK on its first
            # centimetres; straight up to the transit height instead, the hand as it is, then in
            # joint space to the pick's posture over the item (seen on bottom-drawer chains)
            up = np.array([tcp_p[0], tcp_p[1], max(tcp_p[2], cfg.transit_max_z)])
            to_item = lead + self._sweep(tcp_p, up, tcp_rot, tcp_rot, q, name, cfg.transit_tolerance)
        to_item += self._joint_move(to_item[-1], q_can)
        if above[2] > hover[2]:
            to_item += self._line(above, hover, rot, to_item[-1], self.config.cartesian_step, name)
        seg.add("pre_grasp", to_item + [to_item[-1]] * cfg.settle_steps, GRIPPER_OPEN)
        return hover, grasp, rot

    def pick_grasp(self, seg: Segment, hover: np.ndarray, grasp: np.ndarray, rot: Rotation) -> None:
        """From the hover pose as the arm really holds it: descend, close, lift.

        The PD-driven arm settles up to 1.6 cm beside its target (measured over the box; enough to
        squeeze a sphere out of the fingers), so the rest of the pick is commanded shifted by the
        error it shows now: the fingers close centred on the item."""
        cfg = self.pp
        q, p, _ = self._state()
        err = p - hover
        hover_c, grasp_c = hover - err, grasp - err
        down = self._line(hover_c, grasp_c, rot, q, self.config.cartesian_step, "pick.descend")
        # the arm lags its targets while moving: wait at the bottom before closing
        seg.add("descend", down + [down[-1]] * cfg.settle_steps, GRIPPER_OPEN)
        seg.add("close", [down[-1]] * cfg.close_steps, GRIPPER_CLOSED)
        seg.add("lift", self._line(grasp_c, grasp_c + [0.0, 0.0, cfg.lift], rot, down[-1], self.config.cartesian_step,
                                   "pick.lift"), GRIPPER_CLOSED)

    def place(self, seg: Segment, held: np.ndarray, half: float, target: np.ndarray, rim: float) -> None:
        """Carry the held item over ``target`` (world, on the receptacle's floor), lower it and let go.

        ``held``: the item's centre in the hand's frame; ``half``: its half height; ``rim``: the
        world height of the receptacle's rim (the item is released no lower than ``drop`` above
        the floor, and the hand stays ``rim_margin`` under the rim at most)."""
        cfg = self.pp
        q, p, rot_now = self._state()
        target = np.asarray(target)
        radial = target[:2] / np.linalg.norm(target[:2])
        target = target - np.r_[radial, 0.0] * cfg.place_nearer
        # fingers across the way from the base to the receptacle, the hand leaning away from the base
        rot = top_down(np.array([-radial[1], radial[0], 0.0]), rot_now, cfg.place_pitch_deg)
        floor = target[2]
        centre = target + [0.0, 0.0, max(half + cfg.drop, rim - floor + half - cfg.rim_margin)]
        tcp_goal = centre - rot.apply(held)
        hover = tcp_goal + [0.0, 0.0, cfg.hover]
        # up first, then across in a straight line at the hover height: a joint-space move from
        # the floor swings the arm through the receptacle's front (measured: it pushed drawers shut)
        top = np.array([p[0], p[1], max(p[2], hover[2])])
        up = self._sweep(p, top, rot_now, rot, q, "place.carry")
        seg.add("carry", up, GRIPPER_CLOSED)
        q = self._legs(seg, top, up[-1], rot, [("across", hover, "place.carry", GRIPPER_CLOSED, True),
                                               ("lower", tcp_goal, "place.lower", GRIPPER_CLOSED, True)])
        seg.add("release", [q] * cfg.release_steps, GRIPPER_OPEN)
        self._legs(seg, tcp_goal, q, rot, [("retreat", tcp_goal + [0.0, 0.0, cfg.retreat], "place.retreat",
                                            GRIPPER_OPEN, False)])

    def _legs(self, seg: Segment, start: np.ndarray, q: np.ndarray, rot: Rotation, legs: list) -> np.ndarray:
        """Straight TCP lines from ``start`` through each leg's end, the hand at ``rot``; a leg is
        (phase, end, IK failure name, gripper, settle: hold ``settle_steps`` at its end). Returns
        the last joint target."""
        for phase, end, name, gripper, settle in legs:
            qs = self._line(start, end, rot, q, self.config.cartesian_step, name)
            seg.add(phase, qs + [qs[-1]] * (self.pp.settle_steps if settle else 0), gripper)
            start, q = end, qs[-1]
        return q

    def place_through(self, seg: Segment, held: np.ndarray, half: float, target: np.ndarray,
                      mouth: np.ndarray, normal: np.ndarray, pitch_deg: float | None = None,
                      level_entry: bool = False) -> None:
        """Carry the held item in through a front opening (``mouth``: its centre, ``normal``: out of
        it, world) to ``target`` on the cavity's floor, lower it, let go, and come back out.

        The hand keeps ``place``'s posture (top-down, leaning away from the base); it crosses over
        the open door at the transit height to ``front_clearance`` in front of the opening, then
        goes in along one straight line, so the forearm follows the hand through the opening.
        ``pitch_deg``: the hand's lean instead of ``place_pitch_deg``; ``level_entry``: the hand goes
        down in front of the opening and in level (a door in a side, under the body's top), instead
        of in and down from the transit height over a door that lies open below the opening."""
        cfg = self.pp
        q, p, rot_now = self._state()
        target = np.asarray(target, dtype=np.float64)
        radial = target[:2] / np.linalg.norm(target[:2])
        pitch = cfg.place_pitch_deg if pitch_deg is None else pitch_deg
        rot = top_down(np.array([-radial[1], radial[0], 0.0]), rot_now, pitch)
        tcp_goal = target + [0.0, 0.0, half + cfg.drop] - rot.apply(held)
        inside = tcp_goal + [0.0, 0.0, cfg.side_inside_lift if level_entry else cfg.inside_lift]
        outside = np.asarray(mouth, dtype=np.float64) + np.asarray(normal) * cfg.front_clearance
        outside[2] = max(cfg.transit_max_z, inside[2])
        top = np.array([p[0], p[1], max(p[2], outside[2])])
        up = self._sweep(p, top, rot_now, rot, q, "place.carry")
        seg.add("carry", up, GRIPPER_CLOSED)
        legs = [("across", outside, "place.carry", GRIPPER_CLOSED, True)]
        if level_entry:  # down in front of the opening first: the body's top is lower than the transit
            outside = np.array([outside[0], outside[1], inside[2]])
            legs.append(("down", outside, "place.carry", GRIPPER_CLOSED, True))
        q = self._legs(seg, top, up[-1], rot, legs + [("enter", inside, "place.enter", GRIPPER_CLOSED, True),
                                                      ("lower", tcp_goal, "place.lower", GRIPPER_CLOSED, True)])
        seg.add("release", [q] * cfg.release_steps, GRIPPER_OPEN)
        self._legs(seg, tcp_goal, q, rot, [("retreat", inside, "place.retreat", GRIPPER_OPEN, False),
                                            ("retreat", outside, "place.retreat", GRIPPER_OPEN, False)])
