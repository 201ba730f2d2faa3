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

from artibench.envs.tasks.drawer import CAMERAS

CROP_SIZE = 64  # pixels, square
CROP_MARGIN = 4  # pixels around the part's bounding box
PART_POINTS = 256


def _np(x) -> np.ndarray:
    return x.cpu().numpy() if hasattr(x, "cpu") else np.asarray(x)


def part_segmentation_id(env) -> int:
    """Segmentation id of the env's target link."""
    name = env.target_link.name
    ids = [i for i, n in env.object_names().items() if n == name]
    if len(ids) != 1:
        raise RuntimeError(f"target link {name!r} has {len(ids)} segmentation ids")
    return ids[0]


def capture_part(obs: dict, env, camera: str = "front") -> dict:
    """Crop, cloud, id and pose of the target part in observation ``obs``.

    Returns:
        ``crop`` (CROP_SIZE, CROP_SIZE, 3) uint8 from ``camera`` (zeros if the part is not
        visible), ``cloud`` (PART_POINTS, 3) float32 world points of the part from every camera,
        ``segmentation_id``, ``link`` and ``pose`` (7: x y z qw qx qy qz, world).
    """
    seg_id = part_segmentation_id(env)
    data = obs["sensor_data"][CAMERAS[camera]]
    rgb = _np(data["rgb"][0])
    mask = _np(data["segmentation"][0, ..., 0]) == seg_id
    crop = np.zeros((CROP_SIZE, CROP_SIZE, 3), dtype=np.uint8)
    if mask.any():
        rows, cols = np.where(mask)
        h, w = mask.shape
        r0, r1 = max(rows.min() - CROP_MARGIN, 0), min(rows.max() + CROP_MARGIN + 1, h)
        c0, c1 = max(cols.min() - CROP_MARGIN, 0), min(cols.max() + CROP_MARGIN + 1, w)
        crop = np.asarray(Image.fromarray(rgb[r0:r1, c0:c1]).resize((CROP_SIZE, CROP_SIZE), Image.BILINEAR))
    sensors = {uid: env._sensors[uid] for uid in obs["sensor_data"]}
    view = {"sensor_data": {k: dict(v) for k, v in obs["sensor_data"].items()}, "sensor_param": obs["sensor_param"]}
    pcd = sensor_data_to_pointcloud(view, sensors)["pointcloud"]
    xyz = _np(pcd["xyzw"][0])[:, :3]
    sel = _np(pcd["segmentation"][0, :, 0]) == seg_id
    pts = xyz[sel].astype(np.float64)
    cloud = np.zeros((PART_POINTS, 3), dtype=np.float32)
    if len(pts):
        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
        if len(pts) > PART_POINTS:
            pc = pc.farthest_point_down_sample(PART_POINTS)
        p = np.asarray(pc.points)
        cloud = p[np.arange(PART_POINTS) % len(p)].astype(np.float32)
    pose = env.target_link.pose.sp
    return {"crop": crop, "cloud": cloud, "segmentation_id": int(seg_id), "link": env.target_link.name,
            "pose": np.concatenate([pose.p, pose.q]).astype(np.float32)}
