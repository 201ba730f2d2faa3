"""What the memory bank needs of the target part at the first frame: an RGB crop and a cloud.

The paper's memory stores, per entry, the initial RGB crop of the target part and its initial
point cloud. Both come from the simulator's own segmentation (the target link's id), so they are
exact here; on a real robot a language-guided segmenter would provide the mask.
"""

from __future__ import annotations

import numpy as np
import open3d as o3d
from mani_skill.envs.utils.observations.observations import sensor_data_to_pointcloud
from PIL import Image

from artibench.envs.tasks.articulated import CAMERAS

CROP_SIZE = 64  # pixels, square
CROP_MARGIN = 4  # pixels around the part's bounding box
PART_POINTS = 256


def _np(x) -> np.ndarray:
    return x.cpu().numpy() if hasattr(x, "cpu") else np.asarray(x)


def part_segmentation_id(env) -> int:
    """Segmentation id of the env's target link."""
    return link_segmentation_id(env, env.target_link.name)


def link_segmentation_id(env, link_name: str) -> int:
    """Segmentation id of the link named ``link_name`` (the simulator's per-link segmentation)."""
    ids = [i for i, n in env.object_names().items() if n == link_name]
    if len(ids) != 1:
        raise RuntimeError(f"link {link_name!r} has {len(ids)} segmentation ids")
    return ids[0]


def part_link_of_joint(env, joint_name: str):
    """The link a joint of the scene's articulated object moves (a part, named by its joint)."""
    joints = env.cabinet.joints_map
    if joint_name not in joints:
        raise KeyError(f"the scene's object has no joint {joint_name!r}; joints: {sorted(joints)}")
    return joints[joint_name].child_link


def object_segmentation_ids(env) -> set[int]:
    """Segmentation ids of every link of the scene's articulated object (the whole object, no part mask)."""
    names = {link.name for link in env.cabinet.links}
    return {i for i, n in env.object_names().items() if n in names}


def visible_pixels(obs: dict, seg_ids: set[int]) -> dict[str, int]:
    """Pixels of ``seg_ids`` per camera (what the reasoner's view choice looks at)."""
    return {cam: int(np.isin(_np(obs["sensor_data"][uid]["segmentation"][0, ..., 0]), list(seg_ids)).sum())
            for cam, uid in CAMERAS.items() if uid in obs["sensor_data"]}


def labelled_points(obs: dict, env, cameras: tuple[str, ...] | None = None) -> np.ndarray:
    """Every valid pixel of the observation's cameras as a world point with its segmentation id.

    Returns:
        (N, 4) float64: x, y, z (world, m) and the segmentation id; ``cameras`` (``CAMERAS``
        names) limits the views (default: every camera in ``obs``).
    """
    uids = [CAMERAS[c] for c in cameras] if cameras is not None else list(obs["sensor_data"])
    sensors = {uid: env._sensors[uid] for uid in uids}
    view = {"sensor_data": {k: dict(obs["sensor_data"][k]) for k in uids}, "sensor_param": obs["sensor_param"]}
    pcd = sensor_data_to_pointcloud(view, sensors)["pointcloud"]
    xyzw = _np(pcd["xyzw"][0])
    keep = xyzw[:, 3] > 0  # ManiSkill sets w = 0 where a pixel shows nothing (segmentation 0)
    return np.concatenate([xyzw[keep, :3], _np(pcd["segmentation"][0])[keep, :1]], axis=1).astype(np.float64)


def capture_region(obs: dict, env, seg_ids: set[int], camera: str = "front") -> dict:
    """Crop (from ``camera``) and cloud (every camera) of the pixels whose segmentation is in ``seg_ids``.

    Returns:
        ``crop`` (CROP_SIZE, CROP_SIZE, 3) uint8 (zeros if not visible) and ``cloud`` (PART_POINTS, 3)
        float32 world points (zeros if not visible).
    """
    ids = list(seg_ids)
    data = obs["sensor_data"][CAMERAS[camera]]
    rgb = _np(data["rgb"][0])
    mask = np.isin(_np(data["segmentation"][0, ..., 0]), ids)
    crop = np.zeros((CROP_SIZE, CROP_SIZE, 3), dtype=np.uint8)
    if mask.any():
        rows, cols = np.where(mask)
        h, w = mask.shape
        r0, r1 = max(rows.min() - CROP_MARGIN, 0), min(rows.max() + CROP_MARGIN + 1, h)
        c0, c1 = max(cols.min() - CROP_MARGIN, 0), min(cols.max() + CROP_MARGIN + 1, w)
        crop = np.asarray(Image.fromarray(rgb[r0:r1, c0:c1]).resize((CROP_SIZE, CROP_SIZE), Image.BILINEAR))
    pts = labelled_points(obs, env)
    pts = pts[np.isin(pts[:, 3], ids), :3]
    cloud = np.zeros((PART_POINTS, 3), dtype=np.float32)
    if len(pts):
        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
        if len(pts) > PART_POINTS:
            pc = pc.farthest_point_down_sample(PART_POINTS)
        p = np.asarray(pc.points)
        cloud = p[np.arange(PART_POINTS) % len(p)].astype(np.float32)
    return {"crop": crop, "cloud": cloud}


def capture_part(obs: dict, env, camera: str = "front", link=None) -> dict:
    """Crop, cloud, id and pose of a part (default: the env's target link) in observation ``obs``.

    Returns:
        ``crop`` (CROP_SIZE, CROP_SIZE, 3) uint8 from ``camera`` (zeros if the part is not
        visible), ``cloud`` (PART_POINTS, 3) float32 world points of the part from every camera,
        ``segmentation_id``, ``link`` and ``pose`` (7: x y z qw qx qy qz, world).
    """
    link = link if link is not None else env.target_link
    seg_id = link_segmentation_id(env, link.name)
    out = capture_region(obs, env, {seg_id}, camera)
    pose = link.pose.sp
    return {**out, "segmentation_id": int(seg_id), "link": link.name,
            "pose": np.concatenate([pose.p, pose.q]).astype(np.float32)}
