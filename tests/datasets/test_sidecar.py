import numpy as np
import pytest
from mcap.reader import make_reader

from artibench.datasets.sidecar import (
    CameraStream,
    SidecarData,
    SidecarEvent,
    read_part_cloud,
    read_sidecar,
    sha256_file,
    write_sidecar,
)


def _data(T=4, H=6, W=5) -> SidecarData:
    rng = np.random.default_rng(0)
    ext = np.tile(np.concatenate([np.eye(3), [[0.1], [0.2], [0.3]]], axis=1), (T, 1, 1)).astype(np.float32)
    cam = CameraStream(depth=rng.integers(0, 4000, (T, H, W)).astype(np.uint16),
                       segmentation=rng.integers(0, 20, (T, H, W)).astype(np.uint16),
                       intrinsic=np.array([[50.0, 0, 2.5], [0, 50.0, 3.0], [0, 0, 1]]), extrinsic=ext)
    return SidecarData(
        fps=20, cameras={"front": cam}, joint_names=["a", "b"],
        qpos=rng.random((T, 2), dtype=np.float32), qvel=rng.random((T, 2), dtype=np.float32),
        sim_state=rng.random((T, 9), dtype=np.float32),
        tcp_pose=np.tile(np.array([0.1, 0.2, 0.3, 1, 0, 0, 0], np.float32), (T, 1)),
        events=[SidecarEvent(1, "grasp", {"link": "drawer_0"}), SidecarEvent(3, "success")],
        plan={"phases": {"pull": 2}}, affordance={"contact_point": [1.0, 2.0, 3.0], "trajectory": [[1, 2, 3]]},
        metadata={"uid": "abc", "fps": "20"}, segmentation_legend={1: "panda_link0", 17: "drawer_0"},
    )


def test_round_trip(tmp_path):
    data = _data()
    sha = write_sidecar(tmp_path / "e.mcap", data)
    assert sha == sha256_file(tmp_path / "e.mcap") and len(sha) == 64
    back = read_sidecar(tmp_path / "e.mcap")
    assert back.fps == 20 and back.num_frames == 4 and back.joint_names == ["a", "b"]
    np.testing.assert_array_equal(back.cameras["front"].depth, data.cameras["front"].depth)
    np.testing.assert_array_equal(back.cameras["front"].segmentation, data.cameras["front"].segmentation)
    np.testing.assert_allclose(back.cameras["front"].intrinsic, data.cameras["front"].intrinsic)
    np.testing.assert_allclose(back.cameras["front"].extrinsic, data.cameras["front"].extrinsic, atol=1e-6)
    np.testing.assert_allclose(back.qpos, data.qpos, rtol=1e-6)
    np.testing.assert_allclose(back.sim_state, data.sim_state, rtol=1e-6)
    np.testing.assert_allclose(back.tcp_pose, data.tcp_pose, atol=1e-6)
    assert [(e.frame, e.name, e.data) for e in back.events] == [(1, "grasp", {"link": "drawer_0"}), (3, "success", {})]
    assert back.plan == data.plan and back.affordance == data.affordance
    assert back.segmentation_legend == data.segmentation_legend
    assert back.metadata["uid"] == "abc"


def test_an_episode_without_frames_reads_back_as_arrays_of_no_rows(tmp_path):
    """An episode that failed before its first action: every per-frame array is (0, width), as readers index it."""
    empty = np.zeros((0, 0), np.float32)
    write_sidecar(tmp_path / "e.mcap", SidecarData(
        fps=20, cameras={}, joint_names=[], qpos=empty, qvel=empty, sim_state=empty,
        tcp_pose=np.zeros((0, 7), np.float32), events=[SidecarEvent(0, "failure", {"reason": "ik_unreachable"})],
        plan={}, affordance={}, metadata={"uid": "abc"}))
    back = read_sidecar(tmp_path / "e.mcap")
    assert back.num_frames == 0 and back.tcp_pose.shape == (0, 7) and back.qpos.shape == (0, 0)
    assert back.tcp_pose[:, :3].shape == (0, 3) and back.sim_state.ndim == 2
    assert [(e.frame, e.name) for e in back.events] == [(0, "failure")]


def test_standard_schemas_for_the_mcap_reader(tmp_path):
    write_sidecar(tmp_path / "e.mcap", _data())
    with open(tmp_path / "e.mcap", "rb") as f:
        summary = make_reader(f).get_summary()
    schemas = {s.name: s.encoding for s in summary.schemas.values()}
    topics = {c.topic for c in summary.channels.values()}
    assert schemas["foxglove.RawImage"] == "protobuf"
    foxglove = {"foxglove.CameraCalibration", "foxglove.FrameTransforms", "foxglove.JointStates", "foxglove.Log"}
    assert foxglove <= set(schemas)
    expected = {"/camera/front/depth", "/camera/front/segmentation", "/tf", "/joint_states", "/sim/state", "/events"}
    assert expected <= topics
    assert summary.statistics.message_count > 0


def test_missing_and_corrupt_files_are_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.mcap"):
        read_sidecar(tmp_path / "nope.mcap")
    (tmp_path / "bad.mcap").write_bytes(b"not an mcap file at all")
    with pytest.raises(ValueError, match="bad.mcap"):
        read_sidecar(tmp_path / "bad.mcap")


def test_write_leaves_no_temporary_file(tmp_path):
    write_sidecar(tmp_path / "e.mcap", _data())
    assert [p.name for p in tmp_path.iterdir()] == ["e.mcap"]


JSON_TOPICS = {"/sim/state", "/plan", "/affordance"}  # what no Foxglove schema holds (README, sidecar.py)


def test_every_channel_is_a_foxglove_schema_but_the_listed_json_ones_with_their_json_schema(tmp_path):
    import json

    from mcap_protobuf.decoder import DecoderFactory

    data = _data()
    data.part_cloud = np.random.default_rng(1).random((50, 3)).astype(np.float32)
    data.part_crop = np.zeros((4, 3, 3), np.uint8)
    data.affordance = {"frame": "world", "contact_point": [0.5, 0.1, 0.4],
                       "trajectory": [[0.5, 0.1, 0.4], [0.45, 0.1, 0.4], [0.4, 0.1, 0.4]], "part": "top"}
    write_sidecar(tmp_path / "e.mcap", data)
    with open(tmp_path / "e.mcap", "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert {r.name: dict(r.metadata) for r in reader.iter_metadata()}["layout"] == {"version": "2"}
    for channel in summary.channels.values():
        schema = summary.schemas[channel.schema_id]
        if channel.topic in JSON_TOPICS:
            assert (channel.message_encoding, schema.encoding) == ("json", "jsonschema"), channel.topic
            assert json.loads(schema.data)["type"] == "object"
        else:
            assert schema.name.startswith("foxglove.") and schema.encoding == "protobuf", channel.topic
    topics = {c.topic for c in summary.channels.values()}
    assert {"/part/cloud", "/affordance/scene", "/part/crop"} <= topics
    messages = {}
    with open(tmp_path / "e.mcap", "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(topics=["/part/cloud", "/affordance/scene"]):
            messages[channel.topic] = (schema.name,
                                       DecoderFactory().decoder_for(channel.message_encoding, schema)(message.data))
    assert messages["/part/cloud"][0] == "foxglove.PointCloud"
    cloud = messages["/part/cloud"][1]
    assert cloud.frame_id == "world" and cloud.point_stride == 12 and [x.name for x in cloud.fields] == ["x", "y", "z"]
    name, scene = messages["/affordance/scene"]
    (entity,) = scene.entities
    assert name == "foxglove.SceneUpdate" and entity.id == "affordance"
    assert [entity.spheres[0].pose.position.x, entity.spheres[0].pose.position.z] == pytest.approx([0.5, 0.4])
    np.testing.assert_allclose([(p.x, p.y, p.z) for p in entity.lines[0].points], data.affordance["trajectory"])
    back = read_sidecar(tmp_path / "e.mcap")
    np.testing.assert_array_equal(back.part_cloud, data.part_cloud)
    np.testing.assert_array_equal(read_part_cloud(tmp_path / "e.mcap"), data.part_cloud)
    assert back.affordance == data.affordance  # the full record stays on /affordance


def test_a_layout_1_sidecar_with_its_json_part_cloud_still_reads(tmp_path):
    import json

    from mcap.writer import Writer

    points = [[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]
    with open(tmp_path / "old.mcap", "wb") as f:  # as sidecars were written before layout 2: no layout record
        w = Writer(f)
        w.start(profile="", library="artibench")
        sid = w.register_schema("artibench.PartCloud", "jsonschema", b'{"type": "object"}')
        cid = w.register_channel("/part/cloud", "json", sid)
        w.add_message(cid, log_time=0, data=json.dumps({"points": points}).encode(), publish_time=0)
        w.finish()
    np.testing.assert_allclose(read_part_cloud(tmp_path / "old.mcap"), points)
    np.testing.assert_allclose(read_sidecar(tmp_path / "old.mcap").part_cloud, points)
    with pytest.raises(ValueError, match="holds no /part/cloud"):
        write_sidecar(tmp_path / "none.mcap", _data())
        read_part_cloud(tmp_path / "none.mcap")
