"""What every scripted expert shares: the gripper's two commands, the failure it raises, the plan it
replays and the pose helper. The drawer, hinge, pick/place and chain experts and the agent's steps
import these from here, not from one another."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import sapien
from scipy.spatial.transform import Rotation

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
