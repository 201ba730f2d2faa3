"""`artibench export mcap`: one Foxglove file per episode, every channel decoded with the mcap reader."""

import io
import json
import subprocess
import sys

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory
from PIL import Image

from artibench.datasets import features as F
from artibench.datasets.root import DataRoot
from artibench.pipelines.export import LAYOUT, ExportConfig, export
from artibench.viewer.recording import episode_frames

JSON_TOPICS = {"/sim/state", "/plan", "/affordance"}


def _decode(path):
    """topic → (schema name, [decoded messages in log-time order])."""
    out: dict = {}
    decoder = DecoderFactory()
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(log_time_order=True):
            value = (decoder.decoder_for(channel.message_encoding, schema)(message.data)
                     if schema.encoding == "protobuf" else json.loads(message.data))
            out.setdefault(channel.topic, (schema.name, []))[1].append(value)
    return out


def test_an_exported_episode_holds_colour_cloud_and_affordance_frame_for_frame(home, tmp_path):
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        record = next(r for r in c.episodes() if r.episode_index is not None)
    s = export(ExportConfig("mcap", record.uid[:8], home=home, progress=False))
    assert s.path == home / "exports" / f"{record.uid}.mcap" and s.path.is_file()
    frames = episode_frames(root, record)
    n = len(frames[F.ACTION])
    assert s.frames == n == record.frames
    topics = _decode(s.path)
    for topic, (schema, _) in topics.items():  # a Foxglove schema everywhere but the three JSON channels
        assert schema.startswith("foxglove.") or topic in JSON_TOPICS, (topic, schema)
    for cam in ("front", "wrist"):
        schema, video = topics[f"/camera/{cam}/image"]
        assert schema == "foxglove.CompressedVideo" and len(video) == n and {v.format for v in video} == {"h264"}
        decoded = _h264(video)
        stored = np.asarray(frames[F.OBS_IMAGE_PREFIX + cam])
        assert decoded.shape == stored.shape and np.abs(decoded.astype(int) - stored).mean() < 3  # those frames
        assert len(topics[f"/camera/{cam}/depth"][1]) == n
    schema, clouds = topics["/pointcloud"]
    assert schema == "foxglove.PointCloud" and len(clouds) == n
    cloud = frames[F.OBS_POINTCLOUD][n - 1]
    last = np.frombuffer(clouds[-1].data, dtype=[("xyz", "<f4", 3), ("rgba", "u1", 4)])
    assert len(last) == len(cloud) and [f.name for f in clouds[-1].fields] == ["x", "y", "z", "red", "green",
                                                                                "blue", "alpha"]
    np.testing.assert_allclose(last["xyz"], cloud[:, :3])
    assert np.abs(last["rgba"][:, :3] / 255.0 - cloud[:, 3:6]).max() <= 0.5 / 255 + 1e-6
    assert topics["/affordance/scene"][0] == "foxglove.SceneUpdate" and len(topics["/affordance/scene"][1]) == 1
    assert topics["/part/cloud"][0] == "foxglove.PointCloud"
    assert len(topics["/joint_states"][1]) == n and topics["/events"][0] == "foxglove.Log"
    assert s.topics["/pointcloud"] == n
    layout = json.loads(LAYOUT.read_text())  # the shipped layout names only topics such a file has
    named = {cfg[k] for cfg in layout["configById"].values() for k in ("imageTopic",) if k in cfg}
    named |= {m["imageTopic"] for cfg in layout["configById"].values() if "imageMode" in cfg
              for m in [cfg["imageMode"]] if "imageTopic" in m}
    named |= {t for cfg in layout["configById"].values() for t in cfg.get("topics", {})}
    named |= {cfg["topicToRender"] for cfg in layout["configById"].values() if "topicToRender" in cfg}
    assert named and named <= set(topics), named - set(topics)


def _nal_types(data: bytes) -> list[int]:
    return [data[i + 3] & 0x1F for i in range(len(data) - 3) if data[i:i + 3] == b"\x00\x00\x01"]


def _h264(messages) -> np.ndarray:
    """Foxglove's rules for h264 checked message by message: Annex B, each message exactly one frame
    (decoded as it arrives, so no B-frames), a keyframe with its SPS first; the frames as RGB."""
    import av

    assert {5, 7} <= set(_nal_types(messages[0].data))  # IDR slice and SPS
    codec = av.CodecContext.create("h264", "r")
    out = []
    for m in messages:
        got = codec.decode(av.Packet(m.data))
        assert len(got) == 1
        out.append(got[0].to_ndarray(format="rgb24"))
    keyframes = [i for i, m in enumerate(messages) if 5 in _nal_types(m.data)]
    assert all(7 in _nal_types(messages[i].data) for i in keyframes) and len(keyframes) > 1
    return np.stack(out)


def test_colour_as_jpeg_images(home, tmp_path):
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        record = next(r for r in c.episodes() if r.episode_index is not None)
    s = export(ExportConfig("mcap", record.uid, out=tmp_path / "j.mcap", colour="jpeg", home=home, progress=False))
    schema, images = _decode(s.path)["/camera/front/image"]
    assert schema == "foxglove.CompressedImage" and len(images) == s.frames and images[0].format == "jpeg"
    first = np.asarray(Image.open(io.BytesIO(images[0].data)))
    stored = episode_frames(root, record)[F.OBS_IMAGE_PREFIX + "front"][0]
    assert first.shape == stored.shape and np.abs(first.astype(int) - stored).mean() < 8  # JPEG of that frame


def test_bad_exports_are_named_and_write_nothing(home, tmp_path):
    with pytest.raises(KeyError, match="no episode with uid 'nosuchuid'"):
        export(ExportConfig("mcap", "nosuchuid", home=home, progress=False))
    with pytest.raises(ValueError, match="--out must name a .mcap file"):
        ExportConfig("mcap", "abc", out=tmp_path / "x.txt")
    got = subprocess.run([sys.executable, "-m", "artibench.cli", "export", "mcap", "nosuchuid", "--home", str(home)],
                         capture_output=True, text=True, timeout=120)
    assert got.returncode != 0 and "nosuchuid" in got.stderr and "Traceback" not in got.stderr
    assert not (home / "exports").exists()
