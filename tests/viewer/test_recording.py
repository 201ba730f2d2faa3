"""Recordings built from stored data: entities, frames, the plan/predicate timeline, the blueprint cursor."""

import re
import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest
import rerun.dataframe as rd

from artibench.datasets.root import DataRoot
from artibench.pipelines.view import ViewConfig, view
from artibench.viewer.recording import write_recording

EXPECTED = [
    "/world/cameras/front/rgb", "/world/cameras/wrist/rgb", "/world/cameras/front/depth",
    "/world/cameras/wrist/segmentation", "/world/pointcloud", "/world/ee_path", "/world/tcp",
    "/joints/panda_joint1/position", "/joints/panda_joint1/target", "/gripper/target", "/gripper/width",
    "/articulation/drawer_0_joint", "/predicate/success", "/events/contact", "/events/grasp", "/events/success",
    "/world/affordance/contact",
    "/world/affordance/trajectory", "/plan/step", "/plan/log", "/plan/table", "/episode",
]


def entities(path: Path) -> set[str]:
    return {c.entity_path for c in rd.load_recording(str(path)).schema().component_columns()}


def properties(path: Path, name: str = "episode") -> dict:
    table = rd.load_recording(str(path)).view(index=None, contents="/__properties/**").select_static().read_all()
    prefix = f"property:{name}:"
    row = table.to_pylist()[0]
    return {k[len(prefix):]: v[0] if len(v) == 1 else v for k, v in row.items() if k.startswith(prefix)}


def blueprint_cursor(path: Path) -> int:
    """The time cursor of the blueprint shipped in ``path``, as the installed ``rerun`` CLI prints it."""
    exe = Path(sys.executable).parent / "rerun"
    out = subprocess.run([str(exe), "rrd", "print", "-vvv", str(path)], capture_output=True, text=True,
                         check=True).stdout
    chunk = out[out.index("TimePanelBlueprint:time "):]
    return int(re.search(r"row_\w+\s+┆\s+\[(\d+)\]", chunk).group(1))


def column_values(path: Path, entity: str, suffix: str) -> list:
    table = rd.load_recording(str(path)).view(index="frame", contents=entity).select().read_all()
    col = [c for c in table.column_names if c.startswith(f"{entity}:") and c.endswith(suffix)][0]
    return [v[0] if v else None for v in table.column(col).to_pylist()]


@pytest.fixture(scope="module")
def recording(generated, tmp_path_factory):
    home, _ = generated
    with DataRoot(home).catalog(read_only=True) as c:
        rec = c.episodes("quickstart/open_drawer")[0]
    out = view(ViewConfig(episode=rec.uid, out=tmp_path_factory.mktemp("rrd") / "e.rrd", home=home))
    return rec, out


def test_recording_has_every_entity_and_frame(recording):
    rec, out = recording
    missing = [e for e in EXPECTED if e not in entities(out)]
    assert not missing, f"missing entities {missing}"
    table = rd.load_recording(str(out)).view(index="frame", contents="/world/cameras/front/rgb").select().read_all()
    assert table.num_rows == rec.frames
    frames = table.column("frame").to_pylist()
    assert frames[0] == 0 and frames[-1] == rec.frames - 1


def test_plan_and_predicate_are_on_the_timeline(recording):
    rec, out = recording
    step = column_values(out, "/plan/step", "scalars")
    assert len(step) == rec.frames and step[0] == 1 and step[-1] > 1  # the expert's steps advance
    assert step == sorted(step)
    log = [t for t in column_values(out, "/plan/log", "text") if t]
    assert log[0].startswith("step 1/") and log[-1].endswith("succeeded")
    predicate = column_values(out, "/predicate/success", "scalars")
    assert predicate[0] == 0 and predicate[-1] == 1


def event_frames(path: Path, kind: str) -> list[int]:
    table = rd.load_recording(str(path)).view(index="frame", contents=f"/events/{kind}").select().read_all()
    return table.column("frame").to_pylist()


def test_events_are_on_the_timeline(recording):
    _, out = recording
    contact, grasp, success = (event_frames(out, k) for k in ("contact", "grasp", "success"))
    assert contact and grasp and len(success) == 1
    assert contact[0] <= grasp[0] < success[0]  # touch, then hold, then the drawer is open


def test_a_demo_opens_on_frame_zero_and_frame_moves_the_cursor(recording, generated, tmp_path):
    rec, out = recording
    assert properties(out)["start_frame"] == 0 and properties(out)["layout"] == "demo"
    assert blueprint_cursor(out) == 0
    home, _ = generated
    at = view(ViewConfig(episode=rec.uid, frame=40, out=tmp_path / "f.rrd", home=home))
    assert blueprint_cursor(at) == 40 and properties(at)["start_frame"] == 40
    with pytest.raises(ValueError, match=f"frame {rec.frames} is outside episode {rec.uid}"):
        view(ViewConfig(episode=rec.uid, frame=rec.frames, out=tmp_path / "g.rrd", home=home))
    assert not (tmp_path / "g.rrd").exists()


def test_a_failure_without_stored_frames_is_recorded_from_its_sidecar(generated, tmp_path):
    home, _ = generated
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        rec = c.episodes("quickstart/open_drawer")[0]
    # the shape of a failed demonstration whose frames were not kept: only its sidecar is stored
    failed = replace(rec, success=False, failure_reason="grasp_lost", failed_step=55, episode_index=None)
    out = write_recording(root, failed, tmp_path / "s.rrd")
    got = entities(out)
    assert {"/world/cameras/front/depth", "/joints/panda_joint1/position", "/plan/step", "/events/grasp"} <= got
    assert "/world/cameras/front/rgb" not in got and "/predicate/success" not in got
    assert properties(out)["start_frame"] == 55 and blueprint_cursor(out) == 55
    verdicts = [t for t in column_values(out, "/plan/log", "text") if t]
    assert any(t.endswith("failed") for t in verdicts) and any(t.endswith("not reached") for t in verdicts)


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


def test_bad_view_arguments_are_named():
    with pytest.raises(ValueError, match="exactly one of --episode"):
        ViewConfig()
    with pytest.raises(ValueError, match="at least two uids"):
        ViewConfig(compare=("abcdef",))
    with pytest.raises(ValueError, match="--layout 'grid' is not one of"):
        ViewConfig(episode="abcdef", layout="grid")


def test_an_episode_stored_without_pictures_is_recorded_with_every_frames_pictures(rolled_out, tmp_path):
    """A rollout stores only state and actions (``--pictures observed``); its recording replays it and
    shows every camera on every frame, as a recording of an episode stored with pictures does."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from artibench.datasets.sidecar import read_sidecar

    home, summary = rolled_out
    with DataRoot(home).catalog(read_only=True) as c:
        (rec,) = c.episodes(summary.dataset)
    sidecar = read_sidecar(home / rec.sidecar_path)
    assert sidecar.pictures["mode"] == "observed" and sidecar.cameras == {} and 0 in sidecar.observed_frames
    ds = LeRobotDataset(f"artibench/{summary.dataset.replace('/', '__')}", root=summary.dataset_path)
    assert not any(k.startswith("observation.images") for k in ds.features) and len(ds) == rec.frames
    out = view(ViewConfig(episode=rec.uid, out=tmp_path / "lean.rrd", home=home))
    missing = [e for e in EXPECTED if e not in entities(out) and not e.startswith(("/events", "/world/affordance"))]
    assert not missing, f"missing entities {missing}"
    for cam in ("/world/cameras/front/rgb", "/world/cameras/wrist/depth", "/world/pointcloud"):
        table = rd.load_recording(str(out)).view(index="frame", contents=cam).select().read_all()
        assert table.num_rows == rec.frames


@pytest.mark.parametrize("damage", ["flipped parquet", "missing video"])
def test_view_on_damaged_data_names_the_file_and_the_doctor_in_one_line(generated, tmp_path, damage):
    import subprocess
    import sys

    home, _ = generated
    copy = tmp_path / "home"
    shutil.copytree(home, copy, symlinks=True)
    with DataRoot(copy).catalog(read_only=True) as c:
        rec = [r for r in c.episodes() if r.episode_index is not None][0]
    version = DataRoot(copy).dataset_path(rec.dataset).resolve()
    if damage == "flipped parquet":
        path = next((version / "data").rglob("*.parquet"))
        data = bytearray(path.read_bytes())
        for i in range(len(data) - 40, len(data) - 8):  # flipped bytes in the footer: the file cannot be read
            data[i] ^= 0xFF
        path.write_bytes(bytes(data))
    else:
        path = next((version / "videos").rglob("*.mp4"))
        path.unlink()
    out = subprocess.run([sys.executable, "-m", "artibench.cli", "view", "--episode", rec.uid, "--out",
                          str(tmp_path / "x.rrd"), "--home", str(copy)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr[-2000:]
    (line,) = [ln for ln in out.stderr.splitlines() if ln.startswith("artibench: error:")]
    assert str(path.relative_to(version)) in line and f"artibench doctor {rec.dataset}" in line, line
    assert not (tmp_path / "x.rrd").exists()
