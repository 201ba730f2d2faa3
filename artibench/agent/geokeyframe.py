"""GeoKeyframe: the hybrid controller's rigid pick and place, from segmented point clouds.

Nothing here reads an object's pose from the simulator: the item and the receptacle are what the
segmenter labels in the cameras' views (the simulator's per-actor / per-link segmentation by
default, as for the articulated parts), turned into world points with the cameras' depth.

* **pick** — ``locate``: the item's points in the current views give its rough place;
  ``look``: the hand goes ``look_height`` m above it, pointing down, so the wrist camera sees it
  from above (the front camera sees a lying pen as ~6 pixels at 128², measured); ``grasp``: from
  the fused item cloud, ``grasp_candidates`` scores top-down grasps (finger axis every
  180°/``yaw_candidates`` and along the cloud's principal axes: the item's width across the
  fingers, which must leave ``width_margin`` of the gripper's span; the open fingers' descent
  boxes must hold no point of another object; narrower is better, ties to the wrist's least
  turn) and the best whose approach IK reaches is
  executed: a straight descent from ``hover`` above, close, lift (``PickPlacePlanner``).
* **place** — the wrist camera looks into the receptacle from above and in front (before the
  pick, with the hand still empty, when the plan says where the item goes); ``place_goal`` finds
  the receptacle's floor in its cloud: the most populated
  layer of upward-facing points under its rim, less the points that have another part of the
  object above them (the body over a drawer's inner half, a lid over a box's back); the item is
  carried above the middle of that free floor, lowered until its bottom is just above it (never
  deeper under the rim than the hand fits) and released. A receptacle that opens at the front (an
  oven's door: ``env.opening``) is entered through it instead: ``front_goal.front_goal`` finds
  its front plane and floor in the current views, and the item is carried in over the open door.

The held item's offset in the hand and its height come from the cloud the grasp was planned on.
Keyframes become joint targets through the Panda's IK (``PickPlacePlanner``: the dataset's action
space is ``pd_joint_pos``). Written here: the grasp scoring and floor finding (no installed
library plans parallel-jaw grasps from a partial cloud; open3d gives the normals).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from artibench.agent.front_goal import FrontGoalError, front_goal, side_door_goal, upward
from artibench.envs.experts.base import GRIPPER_CLOSED, GRIPPER_OPEN, ExpertFailure
from artibench.envs.experts.pick_place import PickPlaceConfig, PickPlacePlanner, Segment, off_handle, top_down
from artibench.envs.part_view import labelled_points, link_segmentation_id

GRIPPER_SPAN = 0.08  # m: the Panda's fingers fully open


class GeoFailure(RuntimeError):
    """A rigid step cannot be planned; ``reason`` (``pick.<why>`` / ``place.<why>``) is recorded."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


@dataclass(frozen=True)
class GeoKeyframeConfig:
    look_height: float = 0.30  # TCP height when the wrist camera looks down at the item
    # where the wrist camera looks for an item no camera sees (world x, y; the floor in front of
    # the robot, right then left), from this height
    survey: tuple[tuple[float, float], ...] = ((0.35, -0.30), (0.35, 0.30))
    survey_height: float = 0.45
    place_look_height: float = 0.15  # above the receptacle's rim, where the wrist camera looks into it
    place_look_back: float = 0.10  # ... from this far in front of its middle (toward the robot)
    width_margin: float = 0.012  # the item's width across the fingers leaves at least this of the span
    yaw_candidates: int = 12
    pad_width: float = 0.022  # a finger's extent across the finger axis (the descent box)
    pad_thickness: float = 0.02  # ... and along it, outside the open span
    turn_weight: float = 0.004  # m of width a radian of wrist turn is worth (ties between round items)
    min_points: int = 8  # fewer labelled points than this: the object is not seen
    floor_band: float = 0.012  # m: the floor layer's thickness
    roof_radius: float = 0.025  # a floor point with another part this close above it (xy) is covered
    normal_z: float = 0.8  # |n_z| above this: an upward-facing point
    # the column a downward hand fills above its TCP (the wrist camera's mount included), and how
    # often / how far the look into a receptacle backs off toward the robot to keep it clear
    hand_radius: float = 0.08
    hand_height: float = 0.25
    look_backoffs: int = 4
    look_backoff: float = 0.05
    front_inside: float = 0.08  # through a front opening, the item rests this far behind the floor's near edge
    # ... through a side door, this far from the opening's middle away from the door standing open
    # beside it and this far behind its face, the hand entering level with it (the chain expert's
    # measured placement: ``ArtiChainHingedEnv.SIDE_SHIFT``, ``INSIDE_SIDE_DOOR``)
    side_door_shift: float = 0.12
    side_door_inside: float = 0.035
    pick: PickPlaceConfig = field(default_factory=PickPlaceConfig)

    def __post_init__(self) -> None:
        for name in ("look_height", "survey_height", "place_look_height", "width_margin", "pad_width",
                     "pad_thickness", "floor_band", "roof_radius", "front_inside", "hand_radius", "hand_height",
                     "look_backoff", "side_door_shift", "side_door_inside"):
            if not getattr(self, name) > 0:
                raise ValueError(f"GeoKeyframeConfig.{name} must be > 0, got {getattr(self, name)!r}")
        if self.yaw_candidates < 2 or self.min_points < 3:
            raise ValueError(f"GeoKeyframeConfig needs yaw_candidates >= 2 and min_points >= 3, got "
                             f"{self.yaw_candidates}, {self.min_points}")
        if not 0 < self.normal_z < 1:
            raise ValueError(f"GeoKeyframeConfig.normal_z must be in (0, 1), got {self.normal_z}")


@dataclass(frozen=True)
class GraspCandidate:
    """A top-down grasp: the TCP's point (world), the fingers' closing axis, and its score."""

    centre: np.ndarray  # (3,)
    finger_dir: np.ndarray  # (3,) unit, horizontal
    width: float  # the item's extent along ``finger_dir``
    score: float  # lower is better
    rejected: str | None = None  # why it cannot be used (``too_wide`` / ``collision``)

    def log(self) -> dict:
        return {"centre": np.round(self.centre, 4).tolist(), "finger_dir": np.round(self.finger_dir, 4).tolist(),
                "width": round(self.width, 4), "score": round(self.score, 4), "rejected": self.rejected}


@dataclass(frozen=True)
class PlaceGoal:
    target: np.ndarray  # (3,) world point on the receptacle's floor
    rim: float  # world height of the receptacle's rim
    floor_points: int  # free floor cells (1 cm) the target is the middle of
    alternates: tuple[np.ndarray, ...] = ()  # targets to try, in order, when the arm cannot reach ``target``

    def log(self) -> dict:
        return {"target": np.round(self.target, 4).tolist(), "rim": round(self.rim, 4),
                "floor_points": self.floor_points, "alternates": [np.round(a, 4).tolist() for a in self.alternates]}


def grasp_candidates(item: np.ndarray, obstacles: np.ndarray, ground_z: float, cfg: GeoKeyframeConfig,
                     preferred_dir: np.ndarray | None = None) -> list[GraspCandidate]:
    """Top-down grasps of a cloud ``item`` (N, 3), best first; rejected ones last, with the reason.

    The grasp point is the middle of the item's extent in the grasp's own axes, at half its
    height above ``ground_z``. ``obstacles`` (M, 3): points of everything else that the open fingers
    must not meet on the way down; ``preferred_dir``: the finger axis the wrist turns least to reach.
    """
    if len(item) < cfg.min_points:
        raise GeoFailure(f"pick.not_seen: {len(item)} item points (< {cfg.min_points})")
    top = float(np.percentile(item[:, 2], 95))
    z = (top + ground_z) / 2
    xy = item[:, :2]
    # the cloud's own axes besides the fixed yaws: a long item's narrow side off the grid by half a
    # step is wider than the span (the notebook's grasp failed so)
    _, vecs = np.linalg.eigh(np.cov((xy - xy.mean(axis=0)).T))
    angles = [np.pi * k / cfg.yaw_candidates for k in range(cfg.yaw_candidates)]
    angles += [float(np.arctan2(v[1], v[0]) % np.pi) for v in vecs.T]
    out = []
    for a in angles:
        d, e = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
        s, t = xy @ d, xy @ e
        width = float(s.max() - s.min())
        c_xy = d * (s.max() + s.min()) / 2 + e * (t.max() + t.min()) / 2
        turn = 0.0 if preferred_dir is None else float(np.arccos(min(1.0, abs(float(d @ preferred_dir[:2])))))
        rejected = None
        if width > GRIPPER_SPAN - cfg.width_margin:
            rejected = "too_wide"
        elif len(obstacles):
            rel = obstacles[:, :2] - c_xy
            along, across = np.abs(rel @ d), np.abs(rel @ e)
            # the open fingers sweep down to the grasp height just outside the span
            inside = ((along > GRIPPER_SPAN / 2 - 0.005) & (along < GRIPPER_SPAN / 2 + cfg.pad_thickness)
                      & (across < cfg.pad_width / 2) & (obstacles[:, 2] > ground_z + 0.004))
            if inside.any():
                rejected = "collision"
        out.append(GraspCandidate(np.array([c_xy[0], c_xy[1], z]), np.array([d[0], d[1], 0.0]), width,
                                  width + cfg.turn_weight * turn, rejected))
    return sorted(out, key=lambda c: (c.rejected is not None, c.score))


def place_goal(receptacle: np.ndarray, others: np.ndarray, cfg: GeoKeyframeConfig) -> PlaceGoal:
    """Where to put an item in a receptacle seen as ``receptacle`` (N, 3); ``others`` (M, 3): the
    object's other parts, whose points above a floor point mean it is covered."""
    if len(receptacle) < cfg.min_points:
        raise GeoFailure(f"place.not_seen: {len(receptacle)} receptacle points (< {cfg.min_points})")
    rim = float(np.percentile(receptacle[:, 2], 98))
    up = upward(receptacle, cfg.normal_z) & (receptacle[:, 2] < rim - 2 * cfg.floor_band)
    if up.sum() < cfg.min_points:
        raise GeoFailure(f"place.no_floor: {int(up.sum())} upward points under the rim at z={rim:.3f}")
    z = receptacle[up, 2]
    bins = np.floor((z - z.min()) / cfg.floor_band).astype(int)
    floor_z = float(np.median(z[bins == np.bincount(bins).argmax()]))
    floor = receptacle[up & (np.abs(receptacle[:, 2] - floor_z) < cfg.floor_band)]
    if len(others):
        high = others[others[:, 2] > floor_z + 2 * cfg.floor_band]
        d2 = ((floor[:, None, :2] - high[None, :, :2]) ** 2).sum(-1) if len(high) else np.full((len(floor), 1), np.inf)
        floor = floor[d2.min(axis=1) > cfg.roof_radius ** 2]
    # one point per 1 cm cell: the views overlap unevenly (the front camera sees a drawer's right
    # side densely), and a median over raw points drifts toward the densest view
    floor = floor[np.unique(np.floor(floor[:, :2] / 0.01).astype(int), axis=0, return_index=True)[1]]
    if len(floor) < cfg.min_points:
        raise GeoFailure(f"place.floor_covered: {len(floor)} uncovered floor points at z={floor_z:.3f}")
    # the middle of the free floor's extent (2nd-98th percentile along its principal axes), not a
    # mean: what the held item hides from the wrist camera leaves a hole, not a bias
    xy = floor[:, :2]
    _, vecs = np.linalg.eigh(np.cov((xy - xy.mean(axis=0)).T))
    proj = xy @ vecs
    lo, hi = np.percentile(proj, 2, axis=0), np.percentile(proj, 98, axis=0)
    mid = vecs @ ((lo + hi) / 2)
    # fallbacks nearer the robot, still 3 cm inside that extent: the arm may not reach over the
    # middle of a deep drawer with the item held
    radial = mid / np.linalg.norm(mid)
    alternates = tuple(np.array([*(mid - radial * d), floor_z]) for d in (0.03, 0.06)
                       if np.all(((mid - radial * d) @ vecs >= lo + 0.03) & ((mid - radial * d) @ vecs <= hi - 0.03)))
    return PlaceGoal(np.array([*mid, floor_z]), rim, len(floor), alternates)


class GeoKeyframe:
    """Rigid pick and place from what the cameras see; one instance per episode (it remembers the grasp).

    ``pick(env, item_name, holding_handle)`` and ``place(env, receptacle_link, others)`` are
    generators: each yields a ``Segment`` of actions to execute and is sent the observation once
    they are done (first ``send``: the observation the step starts from); ``log`` keeps every
    intermediate (points seen, candidates, chosen grasp, place goal) for the rollout's sidecar.
    """

    def __init__(self, cfg: GeoKeyframeConfig | None = None):
        self.cfg = cfg or GeoKeyframeConfig()
        self.planner = PickPlacePlanner(self.cfg.pick)
        self.log: dict = {}
        self.held: tuple[np.ndarray, float] | None = None  # (item centre in the hand frame, half height)
        self.goal: PlaceGoal | None = None  # where the next place puts the item, if already looked into

    def _split(self, obs: dict, env, ids: set[int]) -> tuple[np.ndarray, np.ndarray, float]:
        """(points with ``ids``, points of other objects, ground height) of the current views."""
        pts = labelled_points(obs, env)
        names = env.object_names()
        robot = {i for i, n in names.items() if n in {link.name for link in env.agent.robot.links}}
        ground = {i for i, n in names.items() if n == "ground"}
        mine = np.isin(pts[:, 3], list(ids))
        floor = pts[np.isin(pts[:, 3], list(ground)), 2]
        other = ~mine & ~np.isin(pts[:, 3], list(robot | ground))
        return pts[mine, :3], pts[other, :3], float(np.median(floor)) if len(floor) else 0.0

    def _move(self, seg: Segment, q: np.ndarray, p: np.ndarray, rot, goal: np.ndarray, phase: str) -> Segment:
        """Add a straight TCP line to ``goal`` with the hand turning to point down, then a settle."""
        down = top_down(np.array([-goal[1], goal[0], 0.0]), rot)
        try:
            qs = self.planner._sweep(p, goal, rot, down, q, f"pick.{phase}", self.cfg.pick.transit_tolerance)
        except ExpertFailure as exc:
            raise GeoFailure(exc.reason.replace("ik_unreachable:", "pick.ik_unreachable:")) from None
        seg.add(phase, qs + [qs[-1]] * self.cfg.pick.settle_steps, GRIPPER_OPEN)
        return seg

    def pick(self, env, item_name: str, holding_handle: bool, receptacle: tuple[str, set[int]] | None = None):
        """``receptacle``: (link, the object's segmentation ids) of the place that follows: it is
        looked into first, with the hand still empty (the held item hides much of the wrist view:
        a 15 cm notebook left the near half of a drawer's floor unseen, measured)."""
        cfg, planner = self.cfg, self.planner
        planner.bind(env)
        self.log["pick"] = {}
        ids = {link_segmentation_id(env, item_name)}
        obs = yield None
        seg = Segment()
        q, p, rot = planner._state()
        if holding_handle:  # an articulated step ended holding its handle
            away = off_handle(env)
            try:
                q = planner.release(seg, away)
            except ExpertFailure as exc:
                raise GeoFailure(exc.reason) from None  # ik_unreachable:pick.retreat
            p = p + away * cfg.pick.retreat
        if receptacle is not None and self.goal is None and getattr(env, "opening", "top") == "top":
            try:
                self.goal, obs = yield from self._inspect(env, obs, *receptacle, GRIPPER_OPEN, seg, q, p, rot)
                seg, (q, p, rot) = Segment(), planner._state()
            except GeoFailure as exc:  # from where a lid's opening left the hand: look again when placing
                self.log["pick"]["inspect_failed"] = exc.reason
                if "inspect" in seg.phases:  # the look was executed (its floor not found): go on from there
                    seg, (q, p, rot) = Segment(), planner._state()
        item, _, ground_z = self._split(obs, env, ids)
        surveyed = []
        for xy in cfg.survey:
            if len(item) >= 2:  # enough to know where to look from closer
                break
            # not in view (the front camera's field ends about where items lie): look down on the
            # floor in front of the robot with the wrist camera, one survey pose after another
            seg = self._move(seg, q, p, rot, np.array([xy[0], xy[1], ground_z + cfg.survey_height]), "survey")
            obs = yield seg
            seg, (q, p, rot) = Segment(), planner._state()
            item, _, ground_z = self._split(obs, env, ids)
            surveyed.append([*xy, len(item)])
        self.log["pick"]["survey"] = surveyed
        if len(item) < 2:
            raise GeoFailure(f"pick.not_seen: {len(item)} points of {item_name} in the views"
                             + (f" and from {len(surveyed)} survey poses" if surveyed else ""))
        rough = np.median(item, axis=0)
        self.log["pick"]["rough"] = np.round(rough, 4).tolist()
        obs = yield self._move(seg, q, p, rot, np.array([rough[0], rough[1], ground_z + cfg.look_height]), "look")

        item, others, ground_z = self._split(obs, env, ids)
        cands = grasp_candidates(item, others, ground_z, cfg, preferred_dir=np.array([-rough[1], rough[0], 0.0])
                                 / np.linalg.norm(rough[:2]))
        self.log["pick"].update(points=len(item), ground_z=round(ground_z, 4), candidates=[c.log() for c in cands])
        q, p, rot = planner._state()
        seg, chosen = Segment(), None
        for c in (c for c in cands if c.rejected is None):
            try:
                plan = planner.pick(seg, q, p, rot, c.centre, c.finger_dir, "pick.pre_grasp")
            except ExpertFailure:
                continue
            chosen = c
            break
        if chosen is None:
            why = sorted({c.rejected or "ik_unreachable" for c in cands})
            raise GeoFailure(f"pick.no_grasp: every candidate rejected ({', '.join(why)})")
        top = float(np.percentile(item[:, 2], 95))
        grasp_z = max(chosen.centre[2], cfg.pick.grasp_min_z)
        self.log["pick"]["chosen"] = chosen.log()
        obs = yield seg

        seg = Segment()
        try:
            planner.pick_grasp(seg, *plan)
        except ExpertFailure as exc:
            raise GeoFailure(exc.reason.replace("ik_unreachable:", "pick.ik_unreachable:")) from None
        # what the hand holds, as the cloud showed it: its centre this far above the fingers' middle
        self.held = (plan[2].inv().apply([0.0, 0.0, chosen.centre[2] - grasp_z]), (top - ground_z) / 2)
        yield seg

    def _inspect(self, env, obs: dict, receptacle_link: str, others: set[int], gripper: float, seg: Segment,
                 q: np.ndarray, p: np.ndarray, rot):
        """Look into the receptacle from above and in front with the wrist camera (after ``seg``,
        which leaves the arm at ``q``/``p``/``rot``); returns (its ``PlaceGoal``, the observation)."""
        cfg, planner = self.cfg, self.planner
        rec_ids = {link_segmentation_id(env, receptacle_link)}
        rec, _, _ = self._split(obs, env, rec_ids)
        cover, _, _ = self._split(obs, env, others - rec_ids)
        if len(rec) < cfg.min_points:
            raise GeoFailure(f"place.not_seen: {len(rec)} points of {receptacle_link} in the views")
        # the front camera sees into a receptacle only past its front wall (a drawer's front panel,
        # a box's front side): its floor near the robot is hidden (measured: the box's visible floor
        # lay all under the open lid)
        rough, rim = np.median(rec[:, :2], axis=0), float(np.percentile(rec[:, 2], 98))
        radial = rough / np.linalg.norm(rough)
        look = np.array([*(rough - radial * cfg.place_look_back), rim + cfg.place_look_height])
        # the hand above the look point must miss the object's other parts (an open lid leaning over
        # the body, which the look would press down): back off
        # toward the robot until the column it fills holds none of their points
        backs = 0
        while backs < cfg.look_backoffs and _in_hand_column(look, cover, cfg):
            look[:2] -= radial * cfg.look_backoff
            backs += 1
        lean = top_down(np.array([-radial[1], radial[0], 0.0]), rot, cfg.pick.place_pitch_deg)
        top = np.array([p[0], p[1], max(p[2], look[2])])
        try:
            qs = planner._sweep(p, top, rot, lean, q, "place.look", cfg.pick.transit_tolerance)
            qs += planner._line(top, look, lean, qs[-1], planner.config.cartesian_step, "place.look")
        except ExpertFailure as exc:
            raise GeoFailure(exc.reason.replace("ik_unreachable:", "place.ik_unreachable:")) from None
        seg.add("inspect", qs + [qs[-1]] * cfg.pick.settle_steps, gripper)
        obs = yield seg
        rec2, _, _ = self._split(obs, env, rec_ids)
        cover2, _, _ = self._split(obs, env, others - rec_ids)
        goal = place_goal(np.concatenate([rec, rec2]), np.concatenate([cover, cover2]), cfg)
        self.log["place"] = {"points": len(rec) + len(rec2), "cover_points": len(cover) + len(cover2),
                             "look": np.round(look, 4).tolist(), "look_backoffs": backs,
                             "hand": "empty" if gripper > 0 else "holding",
                             **goal.log()}
        return goal, obs

    def place(self, env, receptacle_link: str, others: set[int], door_link: str | None = None):
        """``others``: segmentation ids of the object's other parts (what may cover the floor);
        ``door_link``: the part that was opened to reach the receptacle, if it is a door or lid."""
        if self.held is None:
            raise GeoFailure("place.nothing_held: no pick before this place")
        self.planner.bind(env)
        obs = yield None
        if getattr(env, "opening", "top") == "front":
            yield from self._place_through(env, obs, receptacle_link, door_link)
            return
        goal = self.goal
        if goal is None:  # not looked into before the pick: now, holding the item
            q, p, rot = self.planner._state()
            goal, obs = yield from self._inspect(env, obs, receptacle_link, others, GRIPPER_CLOSED, Segment(),
                                                 q, p, rot)
        reason = None
        for i, target in enumerate((goal.target, *goal.alternates)):
            seg = Segment()
            try:
                self.planner.place(seg, self.held[0], self.held[1], target, goal.rim)
            except ExpertFailure as exc:
                reason = reason or exc.reason.replace("ik_unreachable:", "place.ik_unreachable:")
                continue
            self.log["place"]["used"] = i  # 0: the target, k: alternate k
            self.held = self.goal = None
            yield seg
            return
        raise GeoFailure(reason)


    def _place_through(self, env, obs: dict, receptacle_link: str, door_link: str | None = None):
        """Into a receptacle that opens at the front: ``front_goal`` on its points in the current
        views (the front camera sees into an oven whose door lies open), then in through the front:
        over a door lying open below the opening, or, beside a door standing open at its side
        (``side_door_goal`` on ``door_link``'s points), level with the opening, away from the door."""
        cfg = self.cfg
        body, _, _ = self._split(obs, env, {link_segmentation_id(env, receptacle_link)})
        try:
            goal = front_goal(body, cfg.min_points, cfg.normal_z, cfg.floor_band, cfg.front_inside)
        except FrontGoalError as exc:
            raise GeoFailure(str(exc)) from None
        side = None
        if door_link is not None:
            door, _, _ = self._split(obs, env, {link_segmentation_id(env, door_link)})
            side = side_door_goal(body, door, goal, cfg.side_door_shift, cfg.side_door_inside,
                                  min_points=cfg.min_points)
        goal = side or goal
        self.log["place"] = {"points": len(body), **goal.log(), "side_door": side is not None}
        seg = Segment()
        try:
            self.planner.place_through(seg, self.held[0], self.held[1], goal.target, goal.mouth, goal.normal,
                                       pitch_deg=None if side is None else cfg.pick.side_door_pitch_deg,
                                       level_entry=side is not None)
        except ExpertFailure as exc:
            raise GeoFailure(exc.reason.replace("ik_unreachable:", "place.ik_unreachable:")) from None
        self.held = self.goal = None
        yield seg


def _in_hand_column(tcp: np.ndarray, points: np.ndarray, cfg: GeoKeyframeConfig) -> bool:
    """Whether any of ``points`` lies where a hand at ``tcp`` (pointing down) would be: within
    ``hand_radius`` of it horizontally, from just under the fingertips to ``hand_height`` above."""
    if not len(points):
        return False
    near = np.linalg.norm(points[:, :2] - tcp[:2], axis=1) < cfg.hand_radius
    return bool(np.any(near & (points[:, 2] > tcp[2] - 0.02) & (points[:, 2] < tcp[2] + cfg.hand_height)))


def receptacle_of(env, joint_name: str):
    """The link a part's contents rest in: a drawer (prismatic) holds them itself; a door or lid
    (revolute) closes the body it hangs on."""
    joint = env.cabinet.joints_map[joint_name]
    return joint.child_link if joint.type[0] == "prismatic" else joint.parent_link


def door_of(env, joint_name: str) -> str | None:
    """The link name of a part that swings out of the way of its receptacle's opening (a door or
    lid: revolute), else None (a drawer is the receptacle itself)."""
    joint = env.cabinet.joints_map[joint_name]
    return joint.child_link.name if joint.type[0] == "revolute" else None

