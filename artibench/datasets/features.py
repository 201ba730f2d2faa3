"""The typed features dict: the contract between the rooms.

``datasets/`` writes these features, ``models/`` reads them, ``viewer/`` and ``memory_store/``
index them. Key names live here and nowhere else.

Per-frame streams of an ArtiBench LeRobot dataset (T frames per episode, at ``fps``):

=========================== ============ ============== ===========================================
key                         dtype        shape          meaning
=========================== ============ ============== ===========================================
observation.images.<cam>    video        (H, W, 3)      camera RGB, uint8
observation.state           float32      (16,)          9 Panda joint positions + TCP pose (7)
observation.pointcloud      float32      (N * 6,)       fused cloud, point-major: reshape to (N, 6)
                                                        = xyz (world, m) + rgb in [0, 1]
action                      float32      (8,)           7 joint targets (rad) + gripper in [-1, 1]
variation                   string       (1,)           suite variation id
level                       string       (1,)           L0 … L4
next.success                bool         (1,)           the episode's success predicate after
                                                        this frame's action
=========================== ============ ============== ===========================================
The instruction is LeRobot's ``task`` (stored as ``task_index``).

Why the point cloud is flat: LeRobot's ``aggregate_datasets`` (how episodes are merged) cannot
carry 2-D ``Array2D`` columns through its pandas round trip, while 1-D sequences work everywhere
LeRobot does. ``pointcloud_shape`` / ``unflatten_pointcloud`` restore the (N, 6) view.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

# ---------------------------------------------------------------- key names (the one place)
OBS_IMAGE_PREFIX = "observation.images."
OBS_STATE = "observation.state"
OBS_POINTCLOUD = "observation.pointcloud"
ACTION = "action"
VARIATION = "variation"
LEVEL = "level"
SUCCESS = "next.success"
TASK = "task"
#: the affordance a policy is conditioned on; not a per-frame stream of the dataset but joined
#: per episode from its sidecar (training) or from memory retrieval (evaluation)
AFFORDANCE_CONTACT = "affordance.contact_point"  # (3,) world, m
AFFORDANCE_TRAJECTORY = "affordance.trajectory"  # (L, 3) world, m

LEVELS = ("L0", "L1", "L2", "L3", "L4")

PANDA_JOINTS = [f"panda_joint{i}" for i in range(1, 8)] + ["panda_finger_joint1", "panda_finger_joint2"]
TCP_POSE_NAMES = ["tcp_x", "tcp_y", "tcp_z", "tcp_qw", "tcp_qx", "tcp_qy", "tcp_qz"]
STATE_NAMES = PANDA_JOINTS + TCP_POSE_NAMES
ACTION_NAMES = [f"panda_joint{i}.target" for i in range(1, 8)] + ["gripper.target"]
POINT_NAMES = ["x", "y", "z", "r", "g", "b"]


class FeatureType(str, Enum):
    """What a stream is, so consumers can select by role rather than by key."""

    VISUAL = "VISUAL"
    STATE = "STATE"
    POINTCLOUD = "POINTCLOUD"
    ACTION = "ACTION"
    LABEL = "LABEL"


class NormalizationMode(str, Enum):
    """How a model normalises a stream (read by ``models/``)."""

    MIN_MAX = "MIN_MAX"
    MEAN_STD = "MEAN_STD"
    IDENTITY = "IDENTITY"


@dataclass(frozen=True)
class Feature:
    """One stream: its role, LeRobot dtype, per-frame shape and axis names."""

    type: FeatureType
    dtype: str
    shape: tuple[int, ...]
    names: list[str] | dict | None = None

    def to_lerobot(self) -> dict:
        """The entry of LeRobot's ``features`` dict."""
        return {"dtype": self.dtype, "shape": tuple(self.shape), "names": self.names}


def image_key(camera: str) -> str:
    """Dataset key of a camera's RGB stream."""
    return f"{OBS_IMAGE_PREFIX}{camera}"


def episode_features(cameras: list[str], image_size: int, n_points: int, pointcloud: bool = True
                     ) -> dict[str, Feature]:
    """The features of an ArtiBench episode stream.

    Args:
        cameras: camera keys (e.g. ``["front", "wrist"]``).
        image_size: square image side in pixels.
        n_points: points in the fused point cloud per frame.
        pointcloud: whether the fused cloud is a feature (not for episodes stored without pictures).
    """
    feats: dict[str, Feature] = {
        image_key(cam): Feature(FeatureType.VISUAL, "video", (image_size, image_size, 3),
                                ["height", "width", "channels"])
        for cam in cameras
    }
    feats[OBS_STATE] = Feature(FeatureType.STATE, "float32", (len(STATE_NAMES),), list(STATE_NAMES))
    if pointcloud:
        feats[OBS_POINTCLOUD] = Feature(FeatureType.POINTCLOUD, "float32", (n_points * len(POINT_NAMES),),
                                        {"points": n_points, "channels": list(POINT_NAMES)})
    feats[ACTION] = Feature(FeatureType.ACTION, "float32", (len(ACTION_NAMES),), list(ACTION_NAMES))
    feats[VARIATION] = Feature(FeatureType.LABEL, "string", (1,), None)
    feats[LEVEL] = Feature(FeatureType.LABEL, "string", (1,), None)
    feats[SUCCESS] = Feature(FeatureType.LABEL, "bool", (1,), None)
    return feats


def to_lerobot_features(features: dict[str, Feature]) -> dict[str, dict]:
    """LeRobot's ``features`` dict for ``LeRobotDataset.create``."""
    return {k: f.to_lerobot() for k, f in features.items()}


def pointcloud_shape(feature: dict) -> tuple[int, int]:
    """(N, C) of a stored point-cloud feature (a LeRobot ``features`` entry)."""
    names = feature.get("names") or {}
    channels = len(names.get("channels", POINT_NAMES))
    return int(feature["shape"][0]) // channels, channels


def unflatten_pointcloud(flat, feature: dict):
    """(..., N * C) → (..., N, C), for numpy arrays or torch tensors."""
    n, c = pointcloud_shape(feature)
    return flat.reshape(*flat.shape[:-1], n, c)
