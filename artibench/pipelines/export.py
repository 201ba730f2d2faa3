"""`artibench export mcap <uid>`: one self-contained Foxglove file per episode.

For people who live in Foxglove: everything the episode's sidecar holds (depth, segmentation,
calibration, transforms, joint states, events, plan, affordance and its 3D scene, the part's crop and
cloud, the simulator state), plus what the sidecar leaves to the LeRobot dataset, on one timeline
(frame ``t`` at ``t / fps`` seconds):

========================= ========================== =============================================
topic                     schema                     content
========================= ========================== =============================================
/camera/<cam>/image       foxglove.CompressedVideo   the camera's colour, every frame: H.264
                                                     (``--colour jpeg``: CompressedImage, JPEG)
/pointcloud               foxglove.PointCloud        the fused point cloud (x, y, z, red, green,
                                                     blue), every frame, in ``world``
========================= ========================== =============================================

Colour is decoded from the dataset's videos by the stock loader and encoded again per episode as
Foxglove asks of ``CompressedVideo``: Annex B H.264, one frame per message, no B-frames, a keyframe
with its SPS and PPS every second of the episode (libx264 through PyAV). The stored files cannot be
passed on as they are: they hold many episodes, concatenated, with a keyframe every second frame,
so an episode that begins on an odd frame begins between keyframes. An episode
stored without pictures (``--pictures observed``) is rendered again from its seed and actions, as
``view`` does. ``artibench/viewer/foxglove_layout.json`` is a Foxglove layout for these files (3D
scene, both cameras, events, joint states).

The file is written beside its destination and renamed into place: a killed export leaves no half
file.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Literal

import numpy as np
import tyro
from foxglove_schemas_protobuf.CompressedImage_pb2 import CompressedImage
from foxglove_schemas_protobuf.CompressedVideo_pb2 import CompressedVideo
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.PointCloud_pb2 import PointCloud
from mcap.writer import Writer
from PIL import Image
from tqdm.auto import tqdm

from artibench.datasets import features as F
from artibench.datasets.root import DataRoot, default_home
from artibench.datasets.sidecar import stamp, write_sidecar_messages
from artibench.datasets.sidecar_scene import WORLD, identity_pose

LAYOUT = Path(__file__).resolve().parent.parent / "viewer" / "foxglove_layout.json"
#: libx264's constant quality for the colour video (lower is better; 18 looks lossless on these renders)
VIDEO_CRF = 18
_FLOAT, _BYTE = PackedElementField.NumericType.FLOAT32, PackedElementField.NumericType.UINT8
#: the fused cloud's point layout: x, y, z as FLOAT32, then red, green, blue, alpha as UINT8
_CLOUD_FIELDS = [PackedElementField(name=n, offset=4 * i, type=_FLOAT) for i, n in enumerate("xyz")] + [
    PackedElementField(name=n, offset=12 + i, type=_BYTE) for i, n in enumerate(("red", "green", "blue", "alpha"))]


@dataclass
class ExportConfig:
    """Write one stored episode as a self-contained Foxglove MCAP file."""

    format: tyro.conf.Positional[Literal["mcap"]]
    uid: tyro.conf.Positional[str]  # the episode (a unique prefix of at least 6 characters works)
    out: Path | None = None  # default: <home>/exports/<uid>.mcap
    colour: Literal["video", "jpeg"] = "video"  # video: CompressedVideo (H.264); jpeg: a CompressedImage per frame
    jpeg_quality: int = 90  # the colour images' JPEG quality (1–95), with --colour jpeg
    home: Path | None = None
    progress: bool = True

    def __post_init__(self) -> None:
        if not 1 <= self.jpeg_quality <= 95:
            raise ValueError(f"--jpeg-quality must be in [1, 95], got {self.jpeg_quality}")
        if self.out is not None and Path(self.out).suffix != ".mcap":
            raise ValueError(f"--out must name a .mcap file, got {self.out}")


@dataclass
class ExportSummary:
    uid: str
    path: Path
    frames: int
    topics: dict[str, int] = field(default_factory=dict)  # topic → messages

    def render(self) -> str:
        lines = [f"exported episode {self.uid}: {self.frames} frames → {self.path}"]
        lines += [f"  {topic:<32} {n} messages" for topic, n in sorted(self.topics.items())]
        lines.append(f"open it in Foxglove with the layout {LAYOUT}")
        return "\n".join(lines)


def _jpeg(image: np.ndarray, quality: int) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image, dtype=np.uint8)).save(buf, format="JPEG", quality=quality)
    return buf.getvalue()


def h264_frames(images: np.ndarray, fps: int) -> list[bytes]:
    """(n, H, W, 3) RGB frames as n H.264 access units in Annex B, one per frame, as Foxglove's
    ``CompressedVideo`` needs them: no B-frames and no lookahead (``zerolatency``), so each frame's
    packet comes out with it; a keyframe each second, each carrying its SPS and PPS."""
    import av

    codec = av.CodecContext.create("libx264", "w")
    codec.width, codec.height, codec.pix_fmt = images.shape[2], images.shape[1], "yuv420p"
    codec.time_base, codec.framerate = Fraction(1, fps), Fraction(fps, 1)
    codec.gop_size, codec.max_b_frames = fps, 0
    codec.options = {"preset": "veryfast", "tune": "zerolatency", "crf": str(VIDEO_CRF),
                     "x264-params": "repeat-headers=1:bframes=0"}
    out = []
    for i, image in enumerate(images):
        frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(image, dtype=np.uint8), format="rgb24")
        frame = frame.reformat(format="yuv420p")
        frame.pts = i
        out += [bytes(p) for p in codec.encode(frame)]
    out += [bytes(p) for p in codec.encode(None)]
    if len(out) != len(images):
        raise RuntimeError(f"the H.264 encoder gave {len(out)} packets for {len(images)} frames")
    return out


def cloud_message(cloud: np.ndarray, t_ns: int) -> PointCloud:
    """(n, 6) x, y, z, r, g, b (colours in [0, 1]) as a coloured ``foxglove.PointCloud`` in ``world``."""
    n = len(cloud)
    packed = np.zeros(n, dtype=[("xyz", "<f4", 3), ("rgba", "u1", 4)])
    packed["xyz"] = cloud[:, :3]
    packed["rgba"][:, :3] = np.clip(np.round(cloud[:, 3:6] * 255), 0, 255)
    packed["rgba"][:, 3] = 255
    return PointCloud(timestamp=stamp(t_ns), frame_id=WORLD, pose=identity_pose(), point_stride=16,
                      fields=_CLOUD_FIELDS, data=packed.tobytes())


def export(cfg: ExportConfig) -> ExportSummary:
    """Write the episode's Foxglove file (see the module docstring).

    Raises:
        KeyError: the uid is in no dataset of the catalog.
        ValueError: the episode kept no frames (a failed demonstration: only its sidecar exists).
    """
    from artibench.pipelines.view import load_with_pictures

    root = DataRoot(Path(cfg.home) if cfg.home is not None else default_home())
    if not root.catalog_path.is_file():
        raise FileNotFoundError(f"no catalog at {root.catalog_path}: nothing has been stored under {root.path}")
    with root.catalog() as catalog:  # upgrades an older catalog's schema, then reads
        record = catalog.episode(cfg.uid)
    ep = load_with_pictures(root, record)
    if ep.frames is None:
        raise ValueError(f"episode {record.uid}: its frames were not kept (a failed demonstration); its sidecar "
                         f"{root.path / record.sidecar_path} opens in Foxglove as it is")
    side, frames = ep.sidecar, ep.frames
    side.pictures = {}  # every frame's pictures are in this file (rendered again if they were not stored)
    out = Path(cfg.out) if cfg.out is not None else root.path / "exports" / f"{record.uid}.mcap"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp-{os.getpid()}")
    dt_ns = int(round(1e9 / side.fps))
    cams = sorted(k.removeprefix(F.OBS_IMAGE_PREFIX) for k in frames if k.startswith(F.OBS_IMAGE_PREFIX))
    n = len(frames[F.ACTION])
    try:
        with open(tmp, "wb") as f:
            writer = Writer(f)
            writer.start(profile="", library="artibench")
            channels = write_sidecar_messages(writer, side, dt_ns)
            writer.add_metadata("export", {"dataset": record.dataset, "uid": record.uid, "frames": str(n),
                                           "colour": cfg.colour, "layout": LAYOUT.name})
            video = {cam: h264_frames(np.asarray(frames[F.OBS_IMAGE_PREFIX + cam]), int(side.fps))
                     for cam in cams} if cfg.colour == "video" else {}
            for t in tqdm(range(n), desc=f"export {record.uid[:12]}", unit="frame", disable=not cfg.progress):
                tns = t * dt_ns
                for cam in cams:
                    topic = f"/camera/{cam}/image"
                    if cam in video:
                        channels.put(channels.proto(topic, CompressedVideo), t, CompressedVideo(
                            timestamp=stamp(tns), frame_id=f"{cam}_optical", format="h264", data=video[cam][t]))
                        continue
                    img = CompressedImage(timestamp=stamp(tns), frame_id=f"{cam}_optical", format="jpeg",
                                          data=_jpeg(frames[F.OBS_IMAGE_PREFIX + cam][t], cfg.jpeg_quality))
                    channels.put(channels.proto(topic, CompressedImage), t, img)
                if F.OBS_POINTCLOUD in frames:
                    channels.put(channels.proto("/pointcloud", PointCloud), t,
                                 cloud_message(np.asarray(frames[F.OBS_POINTCLOUD][t], dtype=np.float32), tns))
            writer.finish()
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)
    return ExportSummary(record.uid, out, n, dict(channels.counts))
