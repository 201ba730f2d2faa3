"""Where an item goes into a receptacle that opens at the front (an oven's door), from its points.

A lidded receptacle is entered from above (``geokeyframe.place_goal``); one whose part is a door
(``env.opening == "front"``: the category's fact, not a pose) is entered through its front, under
its own top. From the receptacle body's labelled points (the simulator's per-link segmentation by
default) alone:

* the **approach direction** ``r``: from the robot's base to the middle of the body's points
  (the object faces the robot, give or take its placement yaw);
* the **front plane**: the 2nd percentile of the points along ``r`` (the front frame's face);
* the **floor**: the most populated layer of upward-facing points behind that plane and below the
  body's top (open3d normals; the top's own upper face is excluded by height);
* the **target**: ``inside`` m behind the floor's near edge, on the floor's lateral middle;
  the **mouth**: the front plane at that lateral offset, half way up from the floor to the top.

Through a side door (a microwave's, a cabinet's) ``side_door_goal`` places it beside the middle of
the opening's face, away from the door standing open there (the door's own labelled points), as
the chain expert's placement does.

Written here (no library finds an opening in a labelled cloud); measured on the oven chain's
first frame after the door is pressed flat: 634 upward points in the floor layer, the front plane
2 cm from the builder's, the target 1 cm from the chain expert's.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import open3d as o3d
from scipy.spatial import ConvexHull


def upward(points: np.ndarray, normal_z: float) -> np.ndarray:
    """(N,) bool: the points whose estimated normal is within ``acos(normal_z)`` of vertical."""
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=0.03, max_nn=20))
    return np.abs(np.asarray(pc.normals)[:, 2]) > normal_z


class FrontGoalError(ValueError):
    """The points do not show a front opening's floor; the message says what is missing."""


@dataclass(frozen=True)
class FrontGoal:
    target: np.ndarray  # (3,) world point on the cavity's floor
    mouth: np.ndarray  # (3,) world centre of the opening the hand goes in through
    normal: np.ndarray  # (3,) horizontal unit vector, out of the opening toward the robot
    top: float  # world height of the body's top
    floor_points: int

    def log(self) -> dict:
        return {"target": np.round(self.target, 4).tolist(), "mouth": np.round(self.mouth, 4).tolist(),
                "normal": np.round(self.normal, 4).tolist(), "top": round(self.top, 4),
                "floor_points": self.floor_points, "opening": "front"}


def side_door_goal(body: np.ndarray, door: np.ndarray, goal: FrontGoal, shift: float, inside: float,
                   min_points: int = 8) -> FrontGoal | None:
    """The goal through an opening with a door standing open at its side (a microwave's, a
    cabinet's); ``None`` where ``door`` (N, 3: the opened part's points) does not stand beside it
    (an oven's door lies below the opening: its points span less than half the opening's height)
    or is too little seen.

    The body's footprint is the minimum-area rectangle round its points in the ground plane (a
    box-shaped body: its sides give the object's yaw, which the base-to-middle direction of
    ``front_goal`` misses by up to 17°, measured); the target is ``inside`` m behind the
    rectangle's side facing the robot and ``shift`` m from its middle away from the door, on
    ``goal``'s floor. Measured on a microwave chain's frame: 0.4 cm from the chain expert's target,
    the facing to 0.1°. The visible floor's middle is not used: the open door hides the floor on its
    own side, which pulls that middle toward the free edge (10 cm there).
    """
    if len(door) < min_points or len(body) < min_points:
        return None
    floor_z = float(goal.target[2])
    if float(np.percentile(door[:, 2], 95) - np.percentile(door[:, 2], 5)) < (goal.top - floor_z) / 2:
        return None
    xy = body[:, :2]
    hull = xy[ConvexHull(xy).vertices]
    edges = np.roll(hull, -1, axis=0) - hull
    best, axes = np.inf, None
    for e in edges / np.linalg.norm(edges, axis=1, keepdims=True):  # rotating calipers: a side on a hull edge
        f = np.array([-e[1], e[0]])
        area = np.ptp(xy @ e) * np.ptp(xy @ f)
        if area < best:
            best, axes = area, (e, f)
    r = -goal.normal[:2]
    depth = max(axes, key=lambda v: abs(v @ r))  # the rectangle's axis into the opening
    depth = depth if depth @ r > 0 else -depth
    lateral = np.array([-depth[1], depth[0]])
    front = float(np.percentile(xy @ depth, 1))
    middle = float(np.mean(np.percentile(xy @ lateral, [1, 99])))
    side = 1.0 if float(np.median(door[:, :2] @ lateral)) > middle else -1.0
    centre = depth * front + lateral * (middle - side * shift)
    return replace(goal, target=np.array([*(centre + depth * inside), floor_z]),
                   mouth=np.array([*centre, (floor_z + goal.top) / 2]), normal=np.array([-depth[0], -depth[1], 0.0]))


def front_goal(body: np.ndarray, min_points: int = 8, normal_z: float = 0.8, floor_band: float = 0.012,
               inside: float = 0.08) -> FrontGoal:
    """The goal for ``body`` (N, 3): the receptacle's points, world frame. Raises ``FrontGoalError``."""
    if len(body) < min_points:
        raise FrontGoalError(f"place.not_seen: {len(body)} receptacle points (< {min_points})")
    r = np.median(body[:, :2], axis=0)
    r /= np.linalg.norm(r)
    perp = np.array([-r[1], r[0]])
    along = body[:, :2] @ r
    front = float(np.percentile(along, 2))
    top = float(np.percentile(body[:, 2], 98))
    up = upward(body, normal_z) & (body[:, 2] < top - 4 * floor_band) & (along > front)
    if up.sum() < min_points:
        raise FrontGoalError(f"place.no_floor: {int(up.sum())} upward points behind the front under the top "
                             f"at z={top:.3f}")
    z = body[up, 2]
    bins = np.floor((z - z.min()) / floor_band).astype(int)
    floor_z = float(np.median(z[bins == np.bincount(bins).argmax()]))
    floor = body[up & (np.abs(body[:, 2] - floor_z) < floor_band)]
    lateral = float(np.median(floor[:, :2] @ perp))
    near = float(np.percentile(floor[:, :2] @ r, 2))
    target = np.array([*(r * (near + inside) + perp * lateral), floor_z])
    mouth = np.array([*(r * front + perp * lateral), (floor_z + top) / 2])
    return FrontGoal(target, mouth, np.array([-r[0], -r[1], 0.0]), top, len(floor))
