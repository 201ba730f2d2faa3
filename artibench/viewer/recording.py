"""Rerun recordings of stored episodes, built from the LeRobot dataset and the MCAP sidecar only.

Entities (timelines ``frame`` = frame index, ``sim_time`` = simulated seconds), under an optional
``<prefix>/`` (``view --compare`` logs each episode under its own):

==================================== ===================================================
episode                              TextDocument: identity, outcome, failing step
plan/table                           TextDocument: the plan's steps, frames, verdicts
plan/step                            Scalars: index of the active step (1-based)
plan/log                             TextLog: a line where each step starts, with its verdict
world/cameras/<cam>                  Transform3D (camera in world) + Pinhole
world/cameras/<cam>/rgb              Image (from the LeRobot video)
world/cameras/<cam>/depth            DepthImage (millimetres, from the sidecar)
world/cameras/<cam>/segmentation     SegmentationImage (+ the legend as AnnotationContext)
world/pointcloud                     Points3D (the dataset's fused cloud)
world/tcp                            Points3D (current end effector)
world/ee_path                        LineStrips3D (path so far)
world/affordance/contact|trajectory  Points3D / LineStrips3D (static)
joints/<joint>/position|target       Scalars (actual, from the sidecar, vs commanded)
gripper/target|width                 Scalars (commanded, and finger opening in metres)
articulation/<joint>                 Scalars (the manipulated object's joints)
predicate/success                    Scalars (0/1 per frame)
events/<kind>                        TextLog: phase, contact, grasp, release, slip, success, failure
                                     (one entity per kind: events of one frame never hide each other)
==================================== ===================================================

A failed demonstration whose frames were not kept still has its sidecar: its recording has
depth, segmentation, joints, the end-effector path, the plan and the events, without RGB, cloud,
targets or per-frame predicate. Recording properties (``/__properties/episode``) hold the uid,
the outcome and ``start_frame``, the frame the blueprint's time cursor opens on.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import rerun as rr

from artibench.datasets import features as F
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.lerobot_io import DatasetCorrupt, load_dataset
from artibench.datasets.root import REPO_ORG, DataRoot
from artibench.datasets.sidecar import SidecarData, read_sidecar
from artibench.viewer.blueprints import BLUEPRINTS, compare_blueprint
from artibench.viewer.timeline import failed_plan_step, plan_markdown, plan_steps

APP_ID = "artibench"
#: sidecar (Foxglove) log levels → Rerun's TextLog levels
_LEVELS = {"WARNING": "WARN", "FATAL": "CRITICAL", "UNKNOWN": "INFO"}


@dataclass
class StoredEpisode:
    """One episode read back: its record, its sidecar, and its LeRobot frames (``None`` if not kept)."""

    record: EpisodeRecord
    sidecar: SidecarData
    frames: dict[str, np.ndarray] | None

    @property
    def num_frames(self) -> int:
        return len(self.frames[F.ACTION]) if self.frames is not None else self.sidecar.num_frames


def _rotation_from_extrinsic(extrinsic: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    rot, trans = extrinsic[:3, :3], extrinsic[:3, 3]
    return -rot.T @ trans, rot.T  # camera centre and camera→world rotation (OpenCV axes)


def episode_frames(root: DataRoot, record: EpisodeRecord) -> dict[str, np.ndarray] | None:
    """Read one stored episode's streams through the stock ``LeRobotDataset``.

    Returns:
        key → (T, ...) numpy arrays, images as (T, H, W, 3) uint8; ``None`` when the episode's
        frames were not kept (a failed demonstration: only its sidecar exists).
    """
    if record.episode_index is None:
        return None
    ds_root = root.path / Path(record.sidecar_path).parent.parent
    repo_id = f"{REPO_ORG}/{record.dataset.replace('/', '__')}"
    ds = load_dataset(ds_root, repo_id, episodes=[record.episode_index])
    # an episode stored without pictures (``SidecarData.pictures``) has no image or cloud columns
    keys = [k for k in ds.features if k.startswith(F.OBS_IMAGE_PREFIX)] + [
        k for k in (F.OBS_STATE, F.OBS_POINTCLOUD, F.ACTION, F.SUCCESS) if k in ds.features]
    out: dict[str, list] = {k: [] for k in keys}
    for i in range(len(ds)):
        try:
            item = ds[i]
        except Exception as exc:  # noqa: BLE001 - its files opened (load_dataset): a frame inside is damaged
            raise DatasetCorrupt(ds_root, f"frame {i} of episode {record.uid} cannot be read "
                                 f"({type(exc).__name__})", repo_id) from None
        for k in keys:
            v = item[k].numpy()
            if k.startswith(F.OBS_IMAGE_PREFIX):  # (3, H, W) float in [0, 1] → (H, W, 3) uint8
                v = (np.clip(v.transpose(1, 2, 0), 0, 1) * 255).round().astype(np.uint8)
            out[k].append(v)
    frames = {k: np.stack(v) for k, v in out.items()}
    if F.OBS_POINTCLOUD in frames:
        frames[F.OBS_POINTCLOUD] = F.unflatten_pointcloud(frames[F.OBS_POINTCLOUD], ds.features[F.OBS_POINTCLOUD])
    return frames


def load_episode(root: DataRoot, record: EpisodeRecord) -> StoredEpisode:
    """Sidecar and frames of ``record``.

    Raises:
        FileNotFoundError: the sidecar is missing (the message names it and the uid).
        ValueError: the sidecar is unreadable.
    """
    path = root.path / record.sidecar_path
    if not path.is_file():
        raise FileNotFoundError(f"episode {record.uid}: sidecar missing at {path}")
    return StoredEpisode(record, read_sidecar(path), episode_frames(root, record))


def start_frame_of(record: EpisodeRecord, frames: int) -> int:
    """Where a recording of ``record`` opens: its failing frame, or 0 for a success."""
    if record.success or record.failed_step is None:
        return 0
    return max(0, min(int(record.failed_step), frames - 1))


def log_episode(rec: rr.RecordingStream, ep: StoredEpisode, prefix: str = "") -> None:
    """Log one stored episode into ``rec`` under ``prefix`` (pure: no simulator, no files)."""
    record, frames, sidecar = ep.record, ep.frames, ep.sidecar
    P = (lambda path: f"{prefix}/{path}") if prefix else (lambda path: path)  # noqa: E731
    fps = sidecar.fps or record.fps
    n = ep.num_frames
    steps = plan_steps((sidecar.plan or {}).get("phases"), n, record.success, record.failed_step)
    failed = failed_plan_step(steps)
    rec.log(P("world"), rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    outcome = "success" if record.success else (
        f"FAILED: {record.failure_reason} at frame {record.failed_step}"
        + (f", in step {failed.index + 1} ({failed.name})" if failed else ""))
    controller = sidecar.metadata.get("controller") or sidecar.metadata.get("expert", "")
    rec.log(P("episode"), rr.TextDocument(
        f"## {record.source} {record.uid}\n\n- task: {record.task} ({record.variation}, {record.level})\n"
        f"- instruction: {record.instruction}\n- seed: {record.seed}\n- run: {record.run_id}\n"
        f"- controller: {controller}\n- frames: {n}" + ("" if frames is not None else " (sidecar only)")
        + f"\n- outcome: **{outcome}**", media_type=rr.MediaType.MARKDOWN), static=True)
    rec.log(P("plan/table"), rr.TextDocument(plan_markdown(steps), media_type=rr.MediaType.MARKDOWN), static=True)
    if sidecar.segmentation_legend:
        ctx = rr.AnnotationContext([(i, name) for i, name in sorted(sidecar.segmentation_legend.items())])
        rec.log(P("world/cameras"), ctx, static=True)
    aff = sidecar.affordance or {}
    if aff.get("contact_point"):
        rec.log(P("world/affordance/contact"), rr.Points3D([aff["contact_point"]], radii=0.012,
                                                           colors=[255, 80, 0]), static=True)
    if aff.get("trajectory"):
        rec.log(P("world/affordance/trajectory"), rr.LineStrips3D([aff["trajectory"]], colors=[255, 160, 0]),
                static=True)
    for cam, stream in sidecar.cameras.items():
        h, w = stream.depth.shape[1:]
        rec.log(P(f"world/cameras/{cam}"), rr.Pinhole(image_from_camera=stream.intrinsic, width=w, height=h,
                                                      camera_xyz=rr.ViewCoordinates.RDF), static=True)
    events_at: dict[int, list] = {}
    for ev in sidecar.events:
        events_at.setdefault(ev.frame, []).append(ev)
    step_at = {s.start: s for s in steps}
    joint_index = {name: j for j, name in enumerate(sidecar.joint_names)}
    arm = [name for name in F.PANDA_JOINTS[:7] if name in joint_index]
    fingers = [joint_index[f] for f in F.PANDA_JOINTS[7:] if f in joint_index]
    articulated = [name for name in sidecar.joint_names if name not in F.PANDA_JOINTS]
    path = sidecar.tcp_pose[:, :3]
    active = 0
    for t in range(n):
        rec.set_time("frame", sequence=t)
        rec.set_time("sim_time", duration=t / fps)
        if t in step_at:
            s = step_at[t]
            active = s.index + 1
            rec.log(P("plan/log"), rr.TextLog(s.describe(len(steps)), level="ERROR" if s.verdict == "failed"
                                              else "INFO"))
        rec.log(P("plan/step"), rr.Scalars(float(active)))
        for cam, stream in sidecar.cameras.items():
            centre, rot = _rotation_from_extrinsic(stream.extrinsic[t])
            rec.log(P(f"world/cameras/{cam}"), rr.Transform3D(translation=centre, mat3x3=rot))
            if frames is not None:
                rec.log(P(f"world/cameras/{cam}/rgb"), rr.Image(frames[F.image_key(cam)][t]))
            rec.log(P(f"world/cameras/{cam}/depth"), rr.DepthImage(stream.depth[t], meter=1000.0))
            rec.log(P(f"world/cameras/{cam}/segmentation"), rr.SegmentationImage(stream.segmentation[t]))
        rec.log(P("world/tcp"), rr.Points3D([path[t]], radii=0.015, colors=[0, 200, 255]))
        rec.log(P("world/ee_path"), rr.LineStrips3D([path[: t + 1]], colors=[0, 200, 255]))
        q = sidecar.qpos[t]
        for name in arm:
            rec.log(P(f"joints/{name}/position"), rr.Scalars(float(q[joint_index[name]])))
        if fingers:
            rec.log(P("gripper/width"), rr.Scalars(float(sum(q[i] for i in fingers))))
        for name in articulated:
            rec.log(P(f"articulation/{name}"), rr.Scalars(float(q[joint_index[name]])))
        if frames is not None:
            cloud = frames[F.OBS_POINTCLOUD][t]
            rec.log(P("world/pointcloud"), rr.Points3D(cloud[:, :3], colors=cloud[:, 3:], radii=0.004))
            action = frames[F.ACTION][t]
            for j, name in enumerate(F.PANDA_JOINTS[:7]):
                rec.log(P(f"joints/{name}/target"), rr.Scalars(float(action[j])))
            rec.log(P("gripper/target"), rr.Scalars(float(action[7])))
            rec.log(P("predicate/success"), rr.Scalars(float(frames[F.SUCCESS][t])))
        for ev in events_at.get(t, []):
            detail = ", ".join(f"{k}={v}" for k, v in ev.data.items())
            rec.log(P(f"events/{ev.name}"), rr.TextLog(f"{ev.name}: {detail}" if detail else ev.name,
                                            level=_LEVELS.get(ev.level, ev.level)))
    if n == 0:  # failed before its first action: the events still go on the time line
        rec.set_time("frame", sequence=0)
        for ev in sidecar.events:
            rec.log(P(f"events/{ev.name}"), rr.TextLog(f"{ev.name}: {ev.data}", level=_LEVELS.get(ev.level, ev.level)))


def _properties(record: EpisodeRecord, start_frame: int, layout: str) -> rr.AnyValues:
    return rr.AnyValues(uid=record.uid, dataset=record.dataset, source=record.source, run_id=record.run_id,
                        task=record.task, variation=record.variation, level=record.level, seed=record.seed,
                        success=record.success, failure_reason=record.failure_reason or "",
                        failed_step=-1 if record.failed_step is None else int(record.failed_step),
                        start_frame=int(start_frame), layout=layout)


def _save(out: Path, recording_id: str, blueprint, log) -> Path:
    """Write a recording atomically: into a hidden temporary file, renamed into place when complete."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp")
    rec = rr.RecordingStream(APP_ID, recording_id=recording_id)
    try:
        rec.save(str(tmp), default_blueprint=blueprint)
        log(rec)
        rec.flush()
    finally:
        rec.disconnect()
    tmp.replace(out)
    return out


def write_recording(root: DataRoot, record: EpisodeRecord, out: Path, layout: str | None = None,
                    start_frame: int | None = None, loader=load_episode) -> Path:
    """Build the ``.rrd`` of a stored episode at ``out`` (written atomically) and return it.

    Args:
        layout: a ``BLUEPRINTS`` name; default ``failure`` for a failed episode, else ``demo``.
        start_frame: where the time cursor opens; default the failing frame (0 for a success).
        loader: ``(root, record) → StoredEpisode``; a pipeline passes one that renders the pictures
            of an episode stored without them (``pipelines.view.load_with_pictures``).

    Raises:
        FileNotFoundError: the sidecar is missing (named in the message, with the uid).
        ValueError: an unknown layout, a start frame outside the episode, or an unreadable sidecar.
    """
    layout = layout or ("demo" if record.success else "failure")
    if layout not in BLUEPRINTS:
        raise ValueError(f"unknown layout {layout!r}; known: {sorted(BLUEPRINTS)}")
    ep = loader(root, record)
    start = _check_frame(ep, start_frame)
    blueprint = BLUEPRINTS[layout]("", list(ep.sidecar.cameras), start)

    def log(rec: rr.RecordingStream) -> None:
        rec.send_recording_name(f"{record.source} {record.uid} ({record.task}, seed {record.seed})")
        rec.send_property("episode", _properties(record, start, layout))
        log_episode(rec, ep)

    return _save(out, record.uid, blueprint, log)


def write_comparison(root: DataRoot, records: list[EpisodeRecord], out: Path, start_frame: int = 0,
                     loader=load_episode) -> Path:
    """One recording of several episodes side by side, each under the prefix ``<source>-<uid[:8]>``
    (``loader``: as ``write_recording``'s).

    Raises:
        ValueError: fewer than two episodes, or episodes of different seeds or variations (a
            comparison is only fair on the same scene).
    """
    if len(records) < 2:
        raise ValueError("a comparison needs at least two episodes")
    scenes = {(r.variation, r.seed) for r in records}
    if len(scenes) > 1:
        raise ValueError("episodes to compare must share variation and seed; got "
                         + ", ".join(f"{r.uid}: {r.variation} seed {r.seed}" for r in records))
    eps = [loader(root, r) for r in records]
    prefixes = [f"{r.source}-{r.uid[:8]}" for r in records]
    start = min(_check_frame(ep, start_frame) for ep in eps)
    blueprint = compare_blueprint(prefixes, list(eps[0].sidecar.cameras), start)

    def log(rec: rr.RecordingStream) -> None:
        rec.send_recording_name("compare " + " vs ".join(prefixes))
        rec.send_property("comparison", rr.AnyValues(uids=[r.uid for r in records], prefixes=prefixes,
                                                     start_frame=start))
        for ep, prefix in zip(eps, prefixes, strict=True):
            log_episode(rec, ep, prefix)

    return _save(out, "compare-" + "-".join(r.uid for r in records), blueprint, log)


def _check_frame(ep: StoredEpisode, frame: int | None) -> int:
    n = ep.num_frames
    if frame is None:
        return start_frame_of(ep.record, n)
    if not 0 <= frame < max(n, 1):
        raise ValueError(f"frame {frame} is outside episode {ep.record.uid} (frames 0…{max(n - 1, 0)})")
    return int(frame)
