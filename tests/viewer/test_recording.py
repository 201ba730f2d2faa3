import shutil

import pytest
import rerun.dataframe as rd

from artibench.datasets.store import DataRoot
from artibench.pipelines.view import ViewConfig, view

EXPECTED = [
    "/world/cameras/front/rgb", "/world/cameras/wrist/rgb", "/world/cameras/front/depth",
    "/world/cameras/wrist/segmentation", "/world/pointcloud", "/world/ee_path", "/world/tcp",
    "/joints/panda_joint1/position", "/joints/panda_joint1/target", "/gripper/target",
    "/predicate/success", "/events", "/world/affordance/contact", "/world/affordance/trajectory",
]


@pytest.fixture(scope="module")
def recording(generated, tmp_path_factory):
    home, _ = generated
    with DataRoot(home).catalog(read_only=True) as c:
        rec = c.episodes("quickstart/open_drawer")[0]
    out = view(ViewConfig(episode=rec.uid, out=tmp_path_factory.mktemp("rrd") / "e.rrd", home=home))
    return rec, out


def test_recording_has_every_entity_and_frame(recording):
    rec, out = recording
    r = rd.load_recording(str(out))
    entities = {c.entity_path for c in r.schema().component_columns()}
    missing = [e for e in EXPECTED if e not in entities]
    assert not missing, f"missing entities {missing}"
    table = r.view(index="frame", contents="/world/cameras/front/rgb").select().read_all()
    assert table.num_rows == rec.frames
    frames = table.column("frame").to_pylist()
    assert frames[0] == 0 and frames[-1] == rec.frames - 1


def test_events_are_on_the_timeline(recording):
    rec, out = recording
    table = rd.load_recording(str(out)).view(index="frame", contents="/events").select().read_all()
    text_col = [c for c in table.column_names if c.startswith("/events:") and c.endswith("text")][0]
    texts = [t[0] for t in table.column(text_col).to_pylist() if t]
    assert any(t.startswith("grasp") for t in texts) and any(t.startswith("success") for t in texts)


def test_unknown_uid_and_missing_sidecar_are_named(generated, tmp_path):
    home, _ = generated
    with pytest.raises(KeyError, match="no episode with uid 'doesnotexist'"):
        view(ViewConfig(episode="doesnotexist", home=home))
    copy = tmp_path / "home"
    shutil.copytree(home, copy, symlinks=True)
    with DataRoot(copy).catalog(read_only=True) as c:
        rec = c.episodes()[0]
    (copy / rec.sidecar_path).unlink()
    with pytest.raises(FileNotFoundError, match=rec.uid):
        view(ViewConfig(episode=rec.uid, out=tmp_path / "x.rrd", home=copy))
    assert not (tmp_path / "x.rrd").exists()
