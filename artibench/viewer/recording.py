"""Rerun recordings of stored episodes, built from the LeRobot dataset and the MCAP sidecar only.

Entities (timelines ``frame`` = frame index, ``sim_time`` = simulated seconds):

==================================== ===================================================
world/cameras/<cam>                  Transform3D (camera in world) + Pinhole
world/cameras/<cam>/rgb              Image (from the LeRobot video)
world/cameras/<cam>/depth            DepthImage (millimetres, from the sidecar)
world/cameras/<cam>/segmentation     SegmentationImage (+ the legend as AnnotationContext)
world/pointcloud                     Points3D (the dataset's fused cloud)
world/tcp                            Points3D (current end effector)
world/ee_path                        LineStrips3D (path so far)
world/affordance/contact|trajectory  Points3D / LineStrips3D (static)
joints/<joint>/position|target       Scalars (actual vs commanded)
gripper/target                       Scalars
predicate/success                    Scalars (0/1 per frame)
events                               TextLog (phase, grasp, release, success, failure)
==================================== ===================================================
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rerun as rr

from artibench.datasets import features as F
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.lerobot_io import load_dataset
from artibench.datasets.sidecar import SidecarData, read_sidecar
from artibench.datasets.store import REPO_ORG, DataRoot

APP_ID = "artibench"


def _rotation_from_extrinsic(extrinsic: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    rot, trans = extrinsic[:3, :3], extrinsic[:3, 3]
    return -rot.T @ trans, rot.T  # camera centre and camera→world rotation (OpenCV axes)


def episode_frames(root: DataRoot, record: EpisodeRecord) -> dict[str, np.ndarray]:
    """Read one stored episode's streams through the stock ``LeRobotDataset``.

    Returns:
        key → (T, ...) numpy arrays; images as (T, H, W, 3) uint8.
    """
    if record.episode_index is None:
        raise ValueError(f"episode {record.uid} has no stored frames (a failed demonstration); "
                         "its sidecar holds its events")
    ds_root = root.path / Path(record.sidecar_path).parent.parent
    repo_id = f"{REPO_ORG}/{record.dataset.replace('/', '__')}"
    ds = load_dataset(ds_root, repo_id, episodes=[record.episode_index])
    keys = [k for k in ds.features if k.startswith(F.OBS_IMAGE_PREFIX)] + [F.OBS_STATE, F.OBS_POINTCLOUD,
                                                                           F.ACTION, F.SUCCESS]
    out: dict[str, list] = {k: [] for k in keys}
    for i in range(len(ds)):
        item = ds[i]
        for k in keys:
            v = item[k].numpy()
            if k.startswith(F.OBS_IMAGE_PREFIX):  # (3, H, W) float in [0, 1] → (H, W, 3) uint8
                v = (np.clip(v.transpose(1, 2, 0), 0, 1) * 255).round().astype(np.uint8)
            out[k].append(v)
    frames = {k: np.stack(v) for k, v in out.items()}
    frames[F.OBS_POINTCLOUD] = F.unflatten_pointcloud(frames[F.OBS_POINTCLOUD], ds.features[F.OBS_POINTCLOUD])
    return frames


def log_episode(rec: rr.RecordingStream, record: EpisodeRecord, frames: dict[str, np.ndarray],
                sidecar: SidecarData) -> None:
    """Log one episode into ``rec`` (pure: no simulator, no files)."""
    fps = sidecar.fps or record.fps
    n = len(frames[F.ACTION])
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    rec.log("episode", rr.TextDocument(
        f"uid {record.uid}\ntask {record.task} ({record.variation}, {record.level})\n"
        f"instruction: {record.instruction}\nseed {record.seed}\nsuccess {record.success}"
        + (f" — {record.failure_reason} at frame {record.failed_step}" if not record.success else "")
    ), static=True)
    if sidecar.segmentation_legend:
        ctx = rr.AnnotationContext([(i, name) for i, name in sorted(sidecar.segmentation_legend.items())])
        rec.log("world/cameras", ctx, static=True)
    aff = sidecar.affordance or {}
    if aff.get("contact_point"):
        rec.log("world/affordance/contact", rr.Points3D([aff["contact_point"]], radii=0.012,
                                                        colors=[255, 80, 0]), static=True)
    if aff.get("trajectory"):
        rec.log("world/affordance/trajectory", rr.LineStrips3D([aff["trajectory"]], colors=[255, 160, 0]),
                static=True)
    for cam, stream in sidecar.cameras.items():
        h, w = stream.depth.shape[1:]
        rec.log(f"world/cameras/{cam}", rr.Pinhole(image_from_camera=stream.intrinsic, width=w, height=h,
                                                   camera_xyz=rr.ViewCoordinates.RDF), static=True)
    events_at: dict[int, list] = {}
    for ev in sidecar.events:
        events_at.setdefault(ev.frame, []).append(ev)
    joint_names = F.PANDA_JOINTS[:7]
    path = sidecar.tcp_pose[:, :3] if len(sidecar.tcp_pose) else frames[F.OBS_STATE][:, 9:12]
    for t in range(n):
        rec.set_time("frame", sequence=t)
        rec.set_time("sim_time", duration=t / fps)
        for cam, stream in sidecar.cameras.items():
            centre, rot = _rotation_from_extrinsic(stream.extrinsic[t])
            rec.log(f"world/cameras/{cam}", rr.Transform3D(translation=centre, mat3x3=rot))
            rec.log(f"world/cameras/{cam}/rgb", rr.Image(frames[F.image_key(cam)][t]))
            rec.log(f"world/cameras/{cam}/depth", rr.DepthImage(stream.depth[t], meter=1000.0))
            rec.log(f"world/cameras/{cam}/segmentation", rr.SegmentationImage(stream.segmentation[t]))
        cloud = frames[F.OBS_POINTCLOUD][t]
        rec.log("world/pointcloud", rr.Points3D(cloud[:, :3], colors=cloud[:, 3:], radii=0.004))
        rec.log("world/tcp", rr.Points3D([path[t]], radii=0.015, colors=[0, 200, 255]))
        rec.log("world/ee_path", rr.LineStrips3D([path[: t + 1]], colors=[0, 200, 255]))
        state, action = frames[F.OBS_STATE][t], frames[F.ACTION][t]
        for j, name in enumerate(joint_names):
            rec.log(f"joints/{name}/position", rr.Scalars(float(state[j])))
            rec.log(f"joints/{name}/target", rr.Scalars(float(action[j])))
        rec.log("gripper/target", rr.Scalars(float(action[7])))
        rec.log("predicate/success", rr.Scalars(float(frames[F.SUCCESS][t])))
        for ev in events_at.get(t, []):
            detail = ", ".join(f"{k}={v}" for k, v in ev.data.items())
            rec.log("events", rr.TextLog(f"{ev.name}: {detail}" if detail else ev.name, level=ev.level))


def write_recording(root: DataRoot, record: EpisodeRecord, out: Path) -> Path:
    """Build the ``.rrd`` of a stored episode at ``out`` (written atomically) and return it.

    Raises:
        FileNotFoundError: the sidecar is missing (named in the message).
        ValueError: the episode has no stored frames or its sidecar is unreadable.
    """
    sidecar = read_sidecar(root.path / record.sidecar_path)
    frames = episode_frames(root, record)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp")
    rec = rr.RecordingStream(APP_ID, recording_id=record.uid)
    rec.save(str(tmp))
    log_episode(rec, record, frames, sidecar)
    rec.flush()
    rec.disconnect()
    tmp.replace(out)
    return out
