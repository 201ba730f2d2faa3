"""MCAP sidecars: one file per episode for what LeRobot's table does not hold well.

Channels (log time = simulated time, frame ``t`` at ``t / fps`` seconds):

========================================= ======================== ============================
topic                                     schema                   content
========================================= ======================== ============================
/camera/<cam>/calibration                 foxglove.CameraCalibration K, P, size (every frame)
/camera/<cam>/depth                       foxglove.RawImage (16UC1) depth in millimetres
/camera/<cam>/segmentation                foxglove.RawImage (16UC1) per-pixel entity id
/tf                                       foxglove.FrameTransforms world→camera (optical), world→tcp
/joint_states                             foxglove.JointStates     every joint: position, velocity
/sim/state                                JSON (jsonschema)        ManiSkill ``get_state()`` vector
/events                                   foxglove.Log             grasp, contact, success, …
/plan                                     JSON (jsonschema)        phases and keyframes (once)
/affordance                               JSON (jsonschema)        contact point + trajectory, target
                                                                   part id, link and pose (once)
/affordance/scene                         foxglove.SceneUpdate     the contact point (a sphere) and
                                                                   the trajectory (a line) in 3D
/part/crop                                foxglove.RawImage (rgb8) target part's first-frame crop
/part/cloud                               foxglove.PointCloud      target part's first-frame points
========================================= ======================== ============================
JSON is kept for what no Foxglove schema holds: ``/sim/state``, ``/plan`` and ``/affordance``, each
with its JSON Schema in the file (``_JSON_SCHEMAS``). MCAP metadata records: ``layout``
(``version``: ``LAYOUT_VERSION``; a file without it is layout 1, whose ``/part/cloud`` was JSON and
which had no ``/affordance/scene``: the readers read both), ``episode`` (the episode's identity),
``segmentation_legend`` and, for an episode recorded without every frame's pictures, ``pictures``
(``mode`` = ``observed`` and ``frames``, the comma-separated frames whose cameras the controller
read; no ``/camera`` topics).

Writes are atomic: the file is written beside its destination, fsynced and renamed into place,
so a killed writer leaves no half file under the final name.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from foxglove_schemas_protobuf.CameraCalibration_pb2 import CameraCalibration
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.FrameTransforms_pb2 import FrameTransforms
from foxglove_schemas_protobuf.JointState_pb2 import JointState
from foxglove_schemas_protobuf.JointStates_pb2 import JointStates
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.PointCloud_pb2 import PointCloud
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.RawImage_pb2 import RawImage
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3
from google.protobuf.timestamp_pb2 import Timestamp
from mcap.reader import make_reader
from mcap.writer import Writer
from mcap_protobuf.decoder import DecoderFactory
from mcap_protobuf.schema import build_file_descriptor_set
from scipy.spatial.transform import Rotation

from artibench.datasets.sidecar_scene import affordance_scene, point_cloud, points_of

WORLD = "world"
TCP_FRAME = "tcp"
#: 2: ``/part/cloud`` as ``foxglove.PointCloud`` and ``/affordance/scene`` (layout 1: the cloud as JSON)
LAYOUT_VERSION = 2
_JSON_SCHEMAS = {
    "artibench.SimState": {
        "type": "object",
        "properties": {"frame": {"type": "integer"}, "state": {"type": "array", "items": {"type": "number"}}},
    },
    "artibench.Plan": {
        "type": "object",
        "properties": {"phases": {"type": "object"}, "keyframes": {"type": "object"}},
    },
    "artibench.Affordance": {
        "type": "object",
        "properties": {
            "contact_point": {"type": "array"}, "trajectory": {"type": "array"}, "frame": {"type": "string"},
        },
    },
}


@dataclass
class CameraStream:
    """One camera over an episode. T frames, H×W pixels.

    ``depth``: (T, H, W) uint16 millimetres (0 = no hit; the simulator's own resolution, and the
    ROS/Foxglove convention for 16UC1 depth); ``segmentation``: (T, H, W) integer ids;
    ``intrinsic``: (3, 3) OpenCV K; ``extrinsic``: (T, 3, 4) OpenCV world→camera.
    """

    depth: np.ndarray
    segmentation: np.ndarray
    intrinsic: np.ndarray
    extrinsic: np.ndarray


@dataclass
class SidecarEvent:
    """A point event at a frame: ``name`` is the kind (grasp, contact, success, …)."""

    frame: int
    name: str
    data: dict = field(default_factory=dict)
    level: str = "INFO"


@dataclass
class SidecarData:
    """Everything a sidecar holds for one episode. T frames throughout."""

    fps: int
    cameras: dict[str, CameraStream]
    joint_names: list[str]
    qpos: np.ndarray  # (T, J)
    qvel: np.ndarray  # (T, J)
    sim_state: np.ndarray  # (T, S)
    tcp_pose: np.ndarray  # (T, 7) x y z qw qx qy qz, world
    events: list[SidecarEvent] = field(default_factory=list)
    plan: dict = field(default_factory=dict)
    affordance: dict = field(default_factory=dict)
    metadata: dict[str, str] = field(default_factory=dict)
    segmentation_legend: dict[int, str] = field(default_factory=dict)
    part_crop: np.ndarray | None = None  # (h, w, 3) uint8
    part_cloud: np.ndarray | None = None  # (n, 3) float32, world
    #: empty: every frame's pictures are stored; else ``{"mode": "observed", "frames": "0,8,…"}``
    #: (``envs.recorder.PICTURE_MODES``): none are, and a replay renders them (``envs.replay``)
    pictures: dict[str, str] = field(default_factory=dict)

    @property
    def observed_frames(self) -> list[int]:
        """The frames whose pictures the controller read (``pictures`` mode ``observed``; else [])."""
        frames = self.pictures.get("frames", "")
        return [int(f) for f in frames.split(",")] if frames else []

    @property
    def num_frames(self) -> int:
        return int(self.qpos.shape[0])


def stamp(t_ns: int) -> Timestamp:
    ts = Timestamp()
    ts.FromNanoseconds(int(t_ns))
    return ts


def _transform(parent: str, child: str, t_ns: int, p: np.ndarray, q_wxyz: np.ndarray) -> FrameTransform:
    return FrameTransform(
        timestamp=stamp(t_ns), parent_frame_id=parent, child_frame_id=child,
        translation=Vector3(x=float(p[0]), y=float(p[1]), z=float(p[2])),
        rotation=Quaternion(w=float(q_wxyz[0]), x=float(q_wxyz[1]), y=float(q_wxyz[2]), z=float(q_wxyz[3])),
    )


def _camera_pose_in_world(extrinsic: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(3, 4) world→camera (OpenCV) → camera position and wxyz orientation in the world."""
    rot, trans = extrinsic[:3, :3], extrinsic[:3, 3]
    p = -rot.T @ trans
    x, y, z, w = Rotation.from_matrix(rot.T).as_quat()
    return p, np.array([w, x, y, z])


class Channels:
    """Registers schemas and channels lazily on one writer, and writes messages at frame times."""

    def __init__(self, writer: Writer, dt_ns: int):
        self.writer, self.dt_ns = writer, dt_ns
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._topics: dict[int, str] = {}
        self.counts: dict[str, int] = {}  # topic → messages written

    def proto(self, topic: str, cls) -> int:
        if topic not in self._channels:
            name = cls.DESCRIPTOR.full_name
            if name not in self._schemas:
                fds = build_file_descriptor_set(cls)
                self._schemas[name] = self.writer.register_schema(name, "protobuf", fds.SerializeToString())
            self._channels[topic] = self.writer.register_channel(topic, "protobuf", self._schemas[name])
            self._topics[self._channels[topic]] = topic
        return self._channels[topic]

    def json(self, topic: str, schema_name: str) -> int:
        if topic not in self._channels:
            if schema_name not in self._schemas:
                data = json.dumps(_JSON_SCHEMAS[schema_name]).encode()
                self._schemas[schema_name] = self.writer.register_schema(schema_name, "jsonschema", data)
            self._channels[topic] = self.writer.register_channel(topic, "json", self._schemas[schema_name])
            self._topics[self._channels[topic]] = topic
        return self._channels[topic]

    def put(self, channel: int, t: int, payload) -> None:
        """Write ``payload`` (bytes, or a protobuf message) on ``channel`` at frame ``t``."""
        data = payload if isinstance(payload, bytes) else payload.SerializeToString()
        self.writer.add_message(channel, log_time=t * self.dt_ns, data=data, publish_time=t * self.dt_ns, sequence=t)
        topic = self._topics[channel]
        self.counts[topic] = self.counts.get(topic, 0) + 1


def write_sidecar(path: Path, data: SidecarData) -> str:
    """Write ``data`` to ``path`` atomically and return the file's sha256 (hex).

    Args:
        path: destination ``.mcap`` file; its parent must exist.
        data: the episode's sidecar content.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "wb") as f:
        writer = Writer(f)
        writer.start(profile="", library="artibench")
        write_sidecar_messages(writer, data, int(round(1e9 / data.fps)))
        writer.finish()
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    return sha256_file(path)


def write_sidecar_messages(writer: Writer, data: SidecarData, dt_ns: int) -> Channels:
    """Every metadata record and message of ``data``'s sidecar on a started ``writer`` (frame ``t`` at
    ``t * dt_ns``); returns its channels, for a file that adds its own (``pipelines/export.py``)."""
    ch = Channels(writer, dt_ns)
    writer.add_metadata("layout", {"version": str(LAYOUT_VERSION)})
    writer.add_metadata("episode", {k: str(v) for k, v in data.metadata.items()})
    writer.add_metadata("segmentation_legend", {str(k): v for k, v in data.segmentation_legend.items()})
    if data.pictures:
        writer.add_metadata("pictures", {k: str(v) for k, v in data.pictures.items()})

    put = ch.put
    for t in range(data.num_frames):
        tns = t * dt_ns
        transforms = [_transform(WORLD, TCP_FRAME, tns, data.tcp_pose[t, :3], data.tcp_pose[t, 3:])]
        for cam, s in data.cameras.items():
            h, w = s.depth.shape[1:]
            k = s.intrinsic.astype(np.float64)
            p_mat = np.concatenate([k, np.zeros((3, 1))], axis=1)
            calib = CameraCalibration(timestamp=stamp(tns), frame_id=f"{cam}_optical", width=w, height=h,
                                      distortion_model="plumb_bob", D=[0.0] * 5, K=k.ravel().tolist(),
                                      R=np.eye(3).ravel().tolist(), P=p_mat.ravel().tolist())
            put(ch.proto(f"/camera/{cam}/calibration", CameraCalibration), t, calib.SerializeToString())
            depth = np.ascontiguousarray(s.depth[t], dtype=np.uint16)
            put(ch.proto(f"/camera/{cam}/depth", RawImage), t, RawImage(
                timestamp=stamp(tns), frame_id=f"{cam}_optical", width=w, height=h, encoding="16UC1",
                step=2 * w, data=depth.tobytes()).SerializeToString())
            seg = np.ascontiguousarray(s.segmentation[t], dtype=np.uint16)
            put(ch.proto(f"/camera/{cam}/segmentation", RawImage), t, RawImage(
                timestamp=stamp(tns), frame_id=f"{cam}_optical", width=w, height=h, encoding="16UC1",
                step=2 * w, data=seg.tobytes()).SerializeToString())
            cp, cq = _camera_pose_in_world(s.extrinsic[t])
            transforms.append(_transform(WORLD, f"{cam}_optical", tns, cp, cq))
        put(ch.proto("/tf", FrameTransforms), t, FrameTransforms(transforms=transforms).SerializeToString())
        joints = [JointState(name=n, position=float(data.qpos[t, j]), velocity=float(data.qvel[t, j]))
                  for j, n in enumerate(data.joint_names)]
        put(ch.proto("/joint_states", JointStates), t,
            JointStates(timestamp=stamp(tns), joints=joints).SerializeToString())
        put(ch.json("/sim/state", "artibench.SimState"), t,
            json.dumps({"frame": t, "state": data.sim_state[t].tolist()}).encode())
    for ev in data.events:
        log = Log(timestamp=stamp(ev.frame * dt_ns), level=Log.Level.Value(ev.level), name=ev.name,
                  message=json.dumps({"frame": ev.frame, **ev.data}))
        put(ch.proto("/events", Log), ev.frame, log.SerializeToString())
    put(ch.json("/plan", "artibench.Plan"), 0, json.dumps(data.plan).encode())
    put(ch.json("/affordance", "artibench.Affordance"), 0, json.dumps(data.affordance).encode())
    scene = affordance_scene(data.affordance, stamp(0))
    if scene is not None:
        put(ch.proto("/affordance/scene", SceneUpdate), 0, scene.SerializeToString())
    if data.part_crop is not None:
        h, w = data.part_crop.shape[:2]
        put(ch.proto("/part/crop", RawImage), 0, RawImage(
            timestamp=stamp(0), frame_id="front_optical", width=w, height=h, encoding="rgb8", step=3 * w,
            data=np.ascontiguousarray(data.part_crop, dtype=np.uint8).tobytes()).SerializeToString())
    if data.part_cloud is not None:
        put(ch.proto("/part/cloud", PointCloud), 0, point_cloud(data.part_cloud, stamp(0)).SerializeToString())
    return ch


def sha256_file(path: Path) -> str:
    """Hex sha256 of a file, streamed."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _per_frame(rows: list, width: int) -> np.ndarray:
    """(frames, width) float32, also for an episode that failed before its first action
    (``np.array([])`` is 1-D, and every reader indexes ``[t, j]``)."""
    a = np.array(rows, dtype=np.float32)
    return a if a.ndim == 2 else a.reshape(len(rows), width)


def read_sidecar(path: Path) -> SidecarData:
    """Read a sidecar back into a ``SidecarData`` (the inverse of ``write_sidecar``).

    Raises:
        FileNotFoundError: naming the missing path.
        ValueError: the file is not a readable ArtiBench sidecar.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"sidecar not found: {path}")
    decoder = DecoderFactory()
    meta: dict[str, dict[str, str]] = {}
    per_topic: dict[str, list] = {}
    try:
        with open(path, "rb") as f:
            reader = make_reader(f)
            for record in reader.iter_metadata():
                meta[record.name] = dict(record.metadata)
            for schema, channel, message in reader.iter_messages(log_time_order=True):
                if schema.encoding == "protobuf":
                    value = decoder.decoder_for(channel.message_encoding, schema)(message.data)
                else:
                    value = json.loads(message.data)
                per_topic.setdefault(channel.topic, []).append(value)
    except Exception as exc:  # mcap raises several exception types for corrupt files
        raise ValueError(f"{path}: not a readable MCAP sidecar ({exc})") from exc

    fps_meta = meta.get("episode", {}).get("fps")
    crop_msg = (per_topic.get("/part/crop") or [None])[0]
    cloud_msg = (per_topic.get("/part/cloud") or [None])[0]
    cams = sorted({t.split("/")[2] for t in per_topic if t.startswith("/camera/")})
    cameras = {}
    for cam in cams:
        def stack(topic: str, dtype) -> np.ndarray:
            return np.stack([np.frombuffer(m.data, dtype=dtype).reshape(m.height, m.width)
                             for m in per_topic[topic]])
        calib = per_topic[f"/camera/{cam}/calibration"]
        ext = []
        for tf in per_topic["/tf"]:
            (frame,) = [x for x in tf.transforms if x.child_frame_id == f"{cam}_optical"]
            r = Rotation.from_quat([frame.rotation.x, frame.rotation.y, frame.rotation.z, frame.rotation.w])
            p = np.array([frame.translation.x, frame.translation.y, frame.translation.z])
            rot_wc = r.as_matrix().T
            ext.append(np.concatenate([rot_wc, (-rot_wc @ p)[:, None]], axis=1))
        cameras[cam] = CameraStream(
            depth=stack(f"/camera/{cam}/depth", np.uint16),
            segmentation=stack(f"/camera/{cam}/segmentation", np.uint16),
            intrinsic=np.array(calib[0].K).reshape(3, 3), extrinsic=np.stack(ext),
        )
    joint_msgs = per_topic.get("/joint_states", [])
    tcp = []
    for tf in per_topic.get("/tf", []):
        (x,) = [x for x in tf.transforms if x.child_frame_id == TCP_FRAME]
        tcp.append([x.translation.x, x.translation.y, x.translation.z,
                    x.rotation.w, x.rotation.x, x.rotation.y, x.rotation.z])
    events = []
    for log in per_topic.get("/events", []):
        payload = json.loads(log.message)
        frame = int(payload.pop("frame"))
        events.append(SidecarEvent(frame=frame, name=log.name, data=payload, level=Log.Level.Name(log.level)))
    joint_names = [j.name for j in joint_msgs[0].joints] if joint_msgs else []
    return SidecarData(
        fps=int(fps_meta) if fps_meta else 0,
        cameras=cameras,
        joint_names=joint_names,
        qpos=_per_frame([[j.position for j in m.joints] for m in joint_msgs], len(joint_names)),
        qvel=_per_frame([[j.velocity for j in m.joints] for m in joint_msgs], len(joint_names)),
        sim_state=_per_frame([m["state"] for m in per_topic.get("/sim/state", [])], 0),
        tcp_pose=_per_frame(tcp, 7),
        events=events,
        plan=(per_topic.get("/plan") or [{}])[0],
        affordance=(per_topic.get("/affordance") or [{}])[0],
        metadata=meta.get("episode", {}),
        segmentation_legend={int(k): v for k, v in meta.get("segmentation_legend", {}).items()},
        pictures=dict(meta.get("pictures", {})),
        part_crop=(np.frombuffer(crop_msg.data, np.uint8).reshape(crop_msg.height, crop_msg.width, 3)
                   if crop_msg is not None else None),
        part_cloud=points_of(cloud_msg) if cloud_msg is not None else None,
    )


def read_json_topic(path: Path, topic: str) -> dict:
    """The first message of one JSON topic of a sidecar (``/plan``, ``/affordance``), without decoding
    the camera streams; ``{}`` when the topic is absent.

    Raises:
        FileNotFoundError: naming the missing path.
        ValueError: the file is unreadable.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"sidecar not found: {path}")
    try:
        with open(path, "rb") as f:
            for _, _, message in make_reader(f).iter_messages(topics=[topic]):
                return json.loads(message.data)
    except Exception as exc:  # mcap raises several exception types for corrupt files
        raise ValueError(f"{path}: not a readable MCAP sidecar ({exc})") from exc
    return {}


def read_part_cloud(path: Path) -> np.ndarray:
    """Only the ``/part/cloud`` points of a sidecar, (n, 3) float32 world, in either layout (what
    transfer registers a retrieved entry by).

    Raises:
        FileNotFoundError: naming the missing path.
        ValueError: the file is unreadable or holds no part cloud.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"sidecar not found: {path}")
    try:
        with open(path, "rb") as f:
            for schema, channel, message in make_reader(f).iter_messages(topics=["/part/cloud"]):
                if schema.encoding == "protobuf":
                    return points_of(DecoderFactory().decoder_for(channel.message_encoding, schema)(message.data))
                return points_of(json.loads(message.data))
    except Exception as exc:  # mcap raises several exception types for corrupt files
        raise ValueError(f"{path}: not a readable MCAP sidecar ({exc})") from exc
    raise ValueError(f"{path}: the sidecar holds no /part/cloud message")


def read_affordance(path: Path) -> dict:
    """Only the ``/affordance`` message of a sidecar (contact point, trajectory, part) — what a
    policy's training loader joins per episode.

    Raises:
        FileNotFoundError: naming the missing path.
        ValueError: the file is unreadable or holds no affordance.
    """
    aff = read_json_topic(path, "/affordance")
    if not aff:
        raise ValueError(f"{path}: the sidecar holds no /affordance message")
    return aff
