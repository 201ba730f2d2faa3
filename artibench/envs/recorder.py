"""Run a controller in an ArtiBench env and record everything an episode stores.

Frame convention (LeRobot's): frame ``t`` holds observation ``o_t``, the action ``a_t`` chosen at
``o_t``, and ``next.success`` = the success predicate after ``a_t``. The observation after the last
action is not stored.

Outputs of ``record_episode``: the LeRobot streams (``features.episode_features`` keys), the MCAP
sidecar content (depth, segmentation, calibration, full simulator state, joints, events, plan,
affordance) and the outcome (success, failure reason, failed step).

Events (frame, name): ``phase`` (a controller step starts), ``contact`` (a finger starts touching
the target part, ≥ 0.5 N), ``grasp`` / ``release`` (ManiSkill's ``is_grasping`` changes, on the
part and on a chain's item), ``slip`` (the part's grasp is lost before the task or, in a chain, the
part's step succeeded: the episode fails with ``grasp_lost``; the item let go of outside its
receptacle: ``item_dropped``), ``success``
(the predicate first holds) and ``failure`` (with its reason); a controller may add its own
(the agent's ``verify`` and ``retry``).
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
import open3d as o3d
import torch
from mani_skill.envs.utils.observations.observations import sensor_data_to_pointcloud

from artibench.datasets import features as F
from artibench.datasets.sidecar import CameraStream, SidecarData, SidecarEvent
from artibench.envs.observation import deferred_pictures
from artibench.envs.part_view import capture_part
from artibench.envs.tasks.articulated import CAMERA_SIZE, CAMERAS

#: points kept in the fused cloud lie in this world box (metres): the robot's workspace
WORKSPACE_LOW = np.array([-0.3, -0.9, 0.005])
WORKSPACE_HIGH = np.array([1.6, 0.9, 1.6])


class Controller(Protocol):
    """What the recorder drives: an expert, a policy, or an agent. It may also offer what
    ``ControllerReport`` lists; the recorder reads each of those where the controller has it
    (``report_of``)."""

    def reset(self, env) -> None:
        """Prepare for a new episode (e.g. plan). May raise ``ExpertFailure``."""

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        """Action (8,) for frame ``t``, or ``None`` when the controller is done."""


class ControllerReport(Protocol):
    """The optional part of a controller that the recorder reads into the episode it stores."""

    phases: dict[str, int]  # phase → its first frame, read every frame (a chain adds phases as it goes)
    events: list  # SidecarEvents of its own (an agent's verifier verdicts and retries), read at the end
    failure_reason: str | None  # why it stopped early (a chain's unmet step), where it did

    def summary(self) -> dict:
        """What the sidecar's ``/plan`` stores of its decisions (keyframes, retrieval, steps)."""


#: what ``report_of`` gives for a part of ``ControllerReport`` that a controller does not have
_REPORT_DEFAULTS = {"phases": dict, "events": list, "failure_reason": lambda: None, "summary": dict}


def report_of(controller, name: str):
    """``ControllerReport``'s ``name`` of ``controller``: its value (``summary`` called), or the empty one."""
    value = getattr(controller, name, None)
    if name == "summary":
        return value() if callable(value) else {}
    return value if value is not None else _REPORT_DEFAULTS[name]()


#: ``RecorderConfig.pictures``: ``all`` renders and stores every frame's cameras (demonstrations: a
#: policy trains on them); ``observed`` renders only the frames a controller reads
#: (``envs.observation``) and stores every frame's state, action, joints and full simulator state,
#: from which any frame's pictures are rendered again on demand (``envs.replay``)
PICTURE_MODES = ("all", "observed")


@dataclass(frozen=True)
class RecorderConfig:
    """What to record and how."""

    n_points: int = 1024  # fused point-cloud size per frame
    voxel_size: float = 0.01  # metres; voxel pass before farthest-point sampling (speed)
    cameras: tuple[str, ...] = tuple(CAMERAS)
    # keep each frame's projected points and sample the clouds later (``complete_clouds``), e.g. in
    # a writer process: the sampling is most of the fusion's cost and needs no simulator
    defer_clouds: bool = False
    # which frames' cameras are rendered and stored (``PICTURE_MODES``): ``all``, or ``observed``, only
    # those the controller reads (and the first, for the part's view), stored as state and actions only
    pictures: str = "all"

    def __post_init__(self) -> None:
        if self.n_points < 1:
            raise ValueError(f"RecorderConfig.n_points must be >= 1, got {self.n_points}")
        if self.pictures not in PICTURE_MODES:
            raise ValueError(f"RecorderConfig.pictures={self.pictures!r} is not one of {' | '.join(PICTURE_MODES)}")
        unknown = set(self.cameras) - set(CAMERAS)
        if unknown:
            raise ValueError(f"RecorderConfig.cameras: unknown {sorted(unknown)}; known {sorted(CAMERAS)}")


def dataset_features(cfg: RecorderConfig, image_size: int = CAMERA_SIZE) -> dict:
    """The LeRobot features of episodes recorded with ``cfg``: with ``pictures="observed"`` no
    camera videos and no fused cloud (neither exists for most frames)."""
    every = cfg.pictures == "all"
    return F.episode_features(list(cfg.cameras) if every else [], image_size, cfg.n_points, pointcloud=every)


@dataclass
class RecordedEpisode:
    """One recorded episode (T frames)."""

    frames: dict[str, np.ndarray]
    sidecar: SidecarData
    success: bool
    failure_reason: str | None
    failed_step: int | None
    events: list[SidecarEvent] = field(default_factory=list)
    #: ``defer_clouds``: each frame's projected (points, colours), float32 (N_t, 3) each, until
    #: ``complete_clouds`` samples them into ``frames[observation.pointcloud]``
    raw_clouds: list[tuple[np.ndarray, np.ndarray]] | None = None
    success_any: bool = False  # the success predicate held after some action (``success``: after the last)
    success_at_reset: bool = False  # it held before the first action: the episode is never a success

    @property
    def num_frames(self) -> int:
        return len(self.frames[F.ACTION])


def complete_clouds(ep: RecordedEpisode, cfg: RecorderConfig) -> RecordedEpisode:
    """Sample a deferred episode's clouds into ``ep.frames`` (in place; a no-op when not deferred).

    The result is the same, bit for bit, as recording with ``defer_clouds=False``: both run
    ``sample_cloud`` on the same projected points.
    """
    if ep.raw_clouds is not None:
        n = ep.num_frames
        clouds = [sample_cloud(p, c, cfg).ravel() for p, c in ep.raw_clouds]
        ep.frames[F.OBS_POINTCLOUD] = np.asarray(clouds, dtype=np.float32).reshape(n, cfg.n_points * 6)
        ep.raw_clouds = None
    return ep


def fuse_pointcloud(obs: dict, env, cfg: RecorderConfig, exclude_ids: set[int]) -> np.ndarray:
    """Fused world-frame point cloud of every camera, (n_points, 6) = xyz + rgb in [0, 1].

    ``project_cloud`` (ManiSkill's camera-to-world fusion, masked) then ``sample_cloud``.
    """
    return sample_cloud(*project_cloud(obs, env, exclude_ids), cfg)


def project_cloud(obs: dict, env, exclude_ids: set[int]) -> tuple[np.ndarray, np.ndarray]:
    """The valid world-frame points of every camera inside the workspace and not ``exclude_ids``
    (the ground): (points (N, 3), colours in [0, 1] (N, 3)), float32, by ManiSkill's own fusion."""
    sensors = {uid: env._sensors[uid] for uid in obs["sensor_data"]}
    view = {"sensor_data": {k: dict(v) for k, v in obs["sensor_data"].items()},
            "sensor_param": obs["sensor_param"]}
    pcd = sensor_data_to_pointcloud(view, sensors)["pointcloud"]
    xyzw = pcd["xyzw"][0].cpu().numpy()
    rgb = pcd["rgb"][0].cpu().numpy().astype(np.float32) / 255.0
    seg = pcd["segmentation"][0, :, 0].cpu().numpy()
    keep = (xyzw[:, 3] > 0) & ~np.isin(seg, list(exclude_ids))
    keep &= np.all((xyzw[:, :3] >= WORKSPACE_LOW) & (xyzw[:, :3] <= WORKSPACE_HIGH), axis=1)
    return np.ascontiguousarray(xyzw[keep, :3]), rgb[keep]


def sample_cloud(pts: np.ndarray, cols: np.ndarray, cfg: RecorderConfig) -> np.ndarray:
    """``project_cloud``'s points voxel-downsampled then farthest-point sampled by open3d to
    (n_points, 6) float32; fewer points than asked for are repeated (deterministically)."""
    out = np.zeros((cfg.n_points, 6), dtype=np.float32)
    if len(pts) == 0:
        return out
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts.astype(np.float64)))
    cloud.colors = o3d.utility.Vector3dVector(cols.astype(np.float64))
    cloud = cloud.voxel_down_sample(cfg.voxel_size)
    if len(cloud.points) > cfg.n_points:
        cloud = cloud.farthest_point_down_sample(cfg.n_points)
    p, c = np.asarray(cloud.points), np.asarray(cloud.colors)
    idx = np.arange(cfg.n_points) % len(p)
    out[:, :3], out[:, 3:] = p[idx], c[idx]
    return out


def _np(x) -> np.ndarray:
    return x.cpu().numpy() if isinstance(x, torch.Tensor) else np.asarray(x)


def robot_state(obs: dict) -> np.ndarray:
    """``observation.state`` of a frame: 9 Panda joint positions + TCP pose (7), float32 (16,)."""
    return np.concatenate([_np(obs["agent"]["qpos"][0]), _np(obs["extra"]["tcp_pose"][0])]).astype(np.float32)


#: newtons of finger–part contact force that count as touching (ManiSkill's own grasp threshold)
CONTACT_FORCE_N = 0.5


def finger_contact_force(env) -> float:
    """The larger finger–target-part contact force (N) after the last step: the ``contact`` cue."""
    agent, link = env.agent, env.target_link
    forces = [env.scene.get_pairwise_contact_forces(f, link) for f in (agent.finger1_link, agent.finger2_link)]
    return float(max(torch.linalg.norm(f, axis=1)[0] for f in forces))


def ground_ids(env) -> set[int]:
    """Segmentation ids of the ground, which fused clouds leave out."""
    return {i for i, n in env.object_names().items() if n == "ground"}


class EpisodeBuffer:
    """Per-frame lists, turned into arrays by ``finish``."""

    def __init__(self, env, cfg: RecorderConfig, pictures=None):
        self.u, self.cfg = env, cfg
        self.legend = env.object_names()
        self.ground = ground_ids(env)
        self.joint_names = [j.name for j in env.agent.robot.active_joints] + [
            j.name for j in env.cabinet.active_joints]
        self.state, self.cloud, self.action, self.success = [], [], [], []
        self.rgb = {c: [] for c in cfg.cameras}
        self.depth = {c: [] for c in cfg.cameras}
        self.seg = {c: [] for c in cfg.cameras}
        self.extr = {c: [] for c in cfg.cameras}
        self.qpos, self.qvel, self.sim_state, self.tcp = [], [], [], []
        self.events: list[SidecarEvent] = []
        # ``pictures="observed"``: the frames whose cameras were rendered (``observation.PictureLog``)
        self.observed: set[int] = pictures.frames if pictures is not None else set()
        self.part: dict | None = None  # the target part's first-frame view (part_view.capture_part)

    def add_observation(self, obs: dict, action: np.ndarray) -> None:
        u = self.u
        if self.part is None:
            self.part = capture_part(obs, u)
        self.add_state(obs, action)
        if self.cfg.pictures != "all":
            return
        for cam in self.cfg.cameras:
            d = obs["sensor_data"][CAMERAS[cam]]
            self.rgb[cam].append(_np(d["rgb"][0]))
            self.depth[cam].append(_np(d["depth"][0, ..., 0]).clip(0).astype(np.uint16))
            self.seg[cam].append(_np(d["segmentation"][0, ..., 0]).astype(np.uint16))
            self.extr[cam].append(_np(obs["sensor_param"][CAMERAS[cam]]["extrinsic_cv"][0]))
        if self.cfg.defer_clouds:
            self.cloud.append(project_cloud(obs, u, self.ground))
        else:
            self.cloud.append(fuse_pointcloud(obs, u, self.cfg, self.ground).ravel())

    def add_state(self, obs: dict, action: np.ndarray) -> None:
        """What every frame stores, whatever ``RecorderConfig.pictures``: no camera is read."""
        u = self.u
        q = _np(obs["agent"]["qpos"][0])
        tcp_pose = _np(obs["extra"]["tcp_pose"][0])
        self.state.append(robot_state(obs))
        self.action.append(np.asarray(action, dtype=np.float32))
        self.qpos.append(np.concatenate([q, _np(u.cabinet.get_qpos()[0])]))
        self.qvel.append(np.concatenate([_np(obs["agent"]["qvel"][0]), _np(u.cabinet.get_qvel()[0])]))
        self.sim_state.append(_np(u.get_state()[0]).astype(np.float32))
        self.tcp.append(tcp_pose)

    def finish(self, variation: str, level: str, plan: dict, success: bool,
               failure_reason: str | None, failed_step: int | None) -> RecordedEpisode:
        u, cfg, n = self.u, self.cfg, len(self.action)
        j = len(self.joint_names)
        every = cfg.pictures == "all"
        stored = cfg.cameras if every else ()
        frames = {F.image_key(c): np.asarray(self.rgb[c], dtype=np.uint8).reshape(n, *_shape(u, c), 3)
                  for c in stored}
        frames[F.OBS_STATE] = np.asarray(self.state, dtype=np.float32).reshape(n, len(F.STATE_NAMES))
        if every and not cfg.defer_clouds:
            frames[F.OBS_POINTCLOUD] = np.asarray(self.cloud, dtype=np.float32).reshape(n, cfg.n_points * 6)
        frames[F.ACTION] = np.asarray(self.action, dtype=np.float32).reshape(n, len(F.ACTION_NAMES))
        frames[F.VARIATION] = np.array([variation] * n, dtype=object)
        frames[F.LEVEL] = np.array([level] * n, dtype=object)
        frames[F.SUCCESS] = np.asarray(self.success, dtype=bool).reshape(n)
        cams = {}
        for c in stored:
            h, w = _shape(u, c)
            cams[c] = CameraStream(
                depth=np.asarray(self.depth[c], dtype=np.uint16).reshape(n, h, w),
                segmentation=np.asarray(self.seg[c], dtype=np.uint16).reshape(n, h, w),
                intrinsic=_np(u._sensors[CAMERAS[c]].get_params()["intrinsic_cv"][0]),
                extrinsic=np.asarray(self.extr[c], dtype=np.float32).reshape(n, 3, 4),
            )
        sim = np.asarray(self.sim_state, dtype=np.float32)
        sidecar = SidecarData(
            fps=u.control_freq, cameras=cams, joint_names=self.joint_names,
            qpos=np.asarray(self.qpos, dtype=np.float32).reshape(n, j),
            qvel=np.asarray(self.qvel, dtype=np.float32).reshape(n, j),
            sim_state=sim.reshape(n, -1) if n else np.zeros((0, 0), np.float32),
            tcp_pose=np.asarray(self.tcp, dtype=np.float32).reshape(n, 7),
            events=self.events, plan=plan.get("plan", {}), affordance=dict(plan.get("affordance", {})),
            segmentation_legend=self.legend,
            pictures={} if every else {"mode": cfg.pictures, "n_points": str(cfg.n_points),
                                       "frames": ",".join(str(f) for f in sorted(self.observed) if f < n)},
        )
        if self.part is not None:
            sidecar.part_crop, sidecar.part_cloud = self.part["crop"], self.part["cloud"]
            sidecar.affordance.update(segmentation_id=self.part["segmentation_id"], part_link=self.part["link"],
                                      part_pose=self.part["pose"].tolist())
        return RecordedEpisode(frames, sidecar, success, failure_reason, failed_step, self.events,
                               raw_clouds=self.cloud if every and cfg.defer_clouds else None)


def record_episode(env, controller: Controller, seed: int, variation: str, level: str,
                   cfg: RecorderConfig | None = None, max_frames: int | None = None) -> RecordedEpisode:
    """Reset ``env`` with ``seed``, run ``controller`` to its end, and record the episode.

    Args:
        env: a ``gym.make``'d ArtiBench env with ``obs_mode="rgb+depth+segmentation+position"``
            and ``control_mode="pd_joint_pos"``.
        controller: see ``Controller``; an optional ``phases`` attribute (name → first frame)
            becomes ``phase`` events, an optional ``summary()`` the sidecar's plan and affordance,
            an optional ``events`` list (``SidecarEvent``) is added to the episode's events.
        seed: the episode seed.
        variation: variation id, stored per frame.
        level: generalization level, stored per frame.
        cfg: recorder options.
        max_frames: the episode's budget, the same for every controller: after this many actions
            the episode ends; a controller that would act on is cut off, failed with
            ``budget_exhausted`` unless the predicate holds (None: the controller's own end).

    An episode whose predicate already holds at reset fails with ``success_at_reset``, whatever
    the controller does: it shows nothing of the controller.
    """
    cfg = cfg or RecorderConfig()
    u = env.unwrapped
    deferred = deferred_pictures(u) if cfg.pictures == "observed" else contextlib.nullcontext()
    with deferred as pictures:
        ep, at_reset = _record(env, controller, seed, variation, level, cfg, pictures, max_frames)
    ep.success_any = bool(ep.frames[F.SUCCESS].any()) if ep.num_frames else False
    ep.success_at_reset = at_reset
    if at_reset:
        ep.success, ep.failure_reason, ep.failed_step = False, "success_at_reset", 0
    return ep


def _record(env, controller: Controller, seed: int, variation: str, level: str, cfg: RecorderConfig,
            pictures, max_frames: int | None) -> tuple[RecordedEpisode, bool]:
    u = env.unwrapped
    # a freshly built scene every episode: PhysX keeps solver and contact state across a plain reset,
    # so the same seed and actions gave other states (from the first step on) after earlier episodes
    # in the scene; rebuilt, an episode is the same whatever ran before it, in any worker, and its
    # actions replay it bit for bit in a new process (``envs.replay``)
    obs, _ = env.reset(seed=seed, options={"reconfigure": True})
    at_reset = bool(u.evaluate()["success"][0])
    buf = EpisodeBuffer(u, cfg, pictures)
    summary = lambda: report_of(controller, "summary")  # noqa: E731
    try:
        controller.reset(u)
    except Exception as exc:  # ExpertFailure and planner errors: a recorded failure, not a crash
        reason = getattr(exc, "reason", f"controller_error:{type(exc).__name__}: {exc}")
        buf.events.append(SidecarEvent(0, "failure", {"reason": reason}, level="ERROR"))
        return buf.finish(variation, level, summary(), False, reason, 0), at_reset
    # read every frame: a controller that plans step by step (a chain) adds phases as it goes
    phases_now = lambda: report_of(controller, "phases")  # noqa: E731

    grasping = touching = success_seen = success = holding_item = False
    item = getattr(u, "item", None)  # a chain's rigid item: its grasps and drops are events too
    failure_reason: str | None = None
    failed_step: int | None = None
    t, exhausted = 0, False
    while (action := controller.act(t, obs)) is not None:
        # asked once past the budget, a controller that ends there itself (its verdict logged) is not cut
        if exhausted := max_frames is not None and t >= max_frames:
            break
        buf.add_observation(obs, action)
        for name in (k for k, v in phases_now().items() if v == t):
            buf.events.append(SidecarEvent(t, "phase", {"phase": name}))
        obs, _, _, _, info = env.step(action)
        success = bool(info["success"][0])
        buf.success.append(success)
        force = finger_contact_force(u)
        if (force >= CONTACT_FORCE_N) != touching:  # fingers start or stop touching the target part
            touching = not touching
            if touching:
                buf.events.append(SidecarEvent(t, "contact", {"link": u.target_link.name, "force_n": round(force, 2)}))
        now_grasping = bool(u.agent.is_grasping(u.target_link)[0])
        if now_grasping != grasping:
            buf.events.append(SidecarEvent(t, "grasp" if now_grasping else "release",
                                           {"link": u.target_link.name}))
            # letting go is a slip unless the task (or, in a chain, the part's step) is done
            release_ok = success or bool(info.get("release_ok", [False])[0])
            if grasping and not release_ok and failure_reason is None:
                failure_reason, failed_step = "grasp_lost", t  # slipped before the part was open
                buf.events.append(SidecarEvent(t, "slip", {"link": u.target_link.name}, level="WARNING"))
        grasping = now_grasping
        if item is not None and (held := bool(u.agent.is_grasping(item)[0])) != holding_item:
            buf.events.append(SidecarEvent(t, "grasp" if held else "release", {"link": item.name}))
            if holding_item and not bool(info["step_place"][0]) and failure_reason is None:
                failure_reason, failed_step = "item_dropped", t  # let go of outside the receptacle
                buf.events.append(SidecarEvent(t, "slip", {"link": item.name}, level="WARNING"))
            holding_item = held
        if success and not success_seen:
            buf.events.append(SidecarEvent(t, "success", {"open_fraction": float(info["open_fraction"][0])}))
            success_seen = True
        t += 1

    # events the controller itself reports (an agent's verifier verdicts and retries)
    last = max(t - 1, 0)  # a verdict taken after the last action belongs to the last stored frame
    buf.events.extend(SidecarEvent(min(e.frame, last), e.name, e.data, e.level)
                      for e in report_of(controller, "events"))
    buf.events.sort(key=lambda e: e.frame)
    if success:
        failure_reason, failed_step = None, None
    elif failure_reason is None:
        # a controller that stopped early says why (a chain's unmet step, an unreachable keyframe)
        failure_reason = ("budget_exhausted" if exhausted else
                          report_of(controller, "failure_reason") or "predicate_false_at_end")
        failed_step = max(t - 1, 0)
    if failure_reason:
        buf.events.append(SidecarEvent(failed_step or 0, "failure", {"reason": failure_reason}, level="ERROR"))
    return buf.finish(variation, level, summary(), success, failure_reason, failed_step), at_reset


def _shape(u, cam: str) -> tuple[int, int]:
    c = u._sensors[CAMERAS[cam]].config
    return int(c.height), int(c.width)
