"""Validation before publishing: each failure is caught on a deliberately broken copy, named, and
stops the publication before anything is written."""

import json
from dataclasses import replace

import av
import pytest

from artibench.datasets.root import MANIFEST, DataRoot, read_manifest
from artibench.datasets.validation import DatasetInvalid, sidecar_frame_count, video_frame_count
from artibench.pipelines.publish import PublishConfig, publish
from tests.conftest import tree_digest

NAME = "quickstart/open_drawer"


def _dataset_dir(home):
    return DataRoot(home).dataset_path(NAME).resolve()


def _rewrite_records(home, fn):
    """Apply ``fn`` to the records in the dataset manifest and re-sync the catalog from it."""
    d = _dataset_dir(home)
    records = [fn(i, r) for i, r in enumerate(read_manifest(d))]
    (d / MANIFEST).write_text("".join(json.dumps(r.to_dict()) + "\n" for r in records))
    with DataRoot(home).catalog() as c:
        c.sync_dataset(NAME, f"datasets/{NAME}", d.name, records)
    return records


def _truncate_video(path):
    """Re-encode a video without its last frame."""
    with av.open(str(path)) as src:
        s = src.streams.video[0]
        frames = [f.to_ndarray(format="rgb24") for f in src.decode(s)]
        fps = int(s.average_rate)
    tmp = path.with_suffix(".tmp.mp4")
    with av.open(str(tmp), "w") as out:
        st = out.add_stream("mpeg4", rate=fps)
        st.width, st.height, st.pix_fmt = frames[0].shape[1], frames[0].shape[0], "yuv420p"
        for img in frames[:-1]:
            for packet in st.encode(av.VideoFrame.from_ndarray(img, format="rgb24")):
                out.mux(packet)
        for packet in st.encode():
            out.mux(packet)
    tmp.replace(path)


def _break_sidecar_missing(home):
    r = read_manifest(_dataset_dir(home))[0]
    (_dataset_dir(home) / "sidecars" / f"{r.uid}.mcap").unlink()
    return ["[sidecars]", r.uid, "missing"]


def _break_sidecar_changed(home):
    r = read_manifest(_dataset_dir(home))[1]
    with open(_dataset_dir(home) / "sidecars" / f"{r.uid}.mcap", "ab") as f:
        f.write(b"tampered")
    return ["[sidecars]", f"{r.uid}.mcap", "differs from the catalog"]


def _break_video(home):
    path = next((_dataset_dir(home) / "videos" / "observation.images.front").rglob("*.mp4"))
    _truncate_video(path)
    return ["[frames]", "observation.images.front", "video frames"]


def _break_sidecar_frames(home):
    """Swap the two episodes' sidecars (hashes updated, so only the frame counts can tell)."""
    d = _dataset_dir(home) / "sidecars"
    a, b = read_manifest(_dataset_dir(home))[:2]
    assert a.frames != b.frames
    (d / f"{a.uid}.mcap").rename(d / "swap")
    (d / f"{b.uid}.mcap").rename(d / f"{a.uid}.mcap")
    (d / "swap").rename(d / f"{b.uid}.mcap")
    shas = {a.uid: b.sidecar_sha256, b.uid: a.sidecar_sha256}
    _rewrite_records(home, lambda i, r: replace(r, sidecar_sha256=shas.get(r.uid, r.sidecar_sha256)))
    return ["[frames]", a.uid, "frame counts disagree", f"sidecar /joint_states {b.frames}"]


def _break_leakage(home):
    records = _rewrite_records(home, lambda i, r: replace(r, part="middle") if i == 0 else r)
    return ["[leakage]", records[0].uid, "drawer.middle", "L1 test part"]


def _break_loader(home):
    (_dataset_dir(home) / "meta" / "info.json").write_text("{")
    return ["[loader]", "/meta: the episode metadata is unreadable"]


BREAKAGES = {"sidecar missing": _break_sidecar_missing, "sidecar changed": _break_sidecar_changed,
             "video truncated": _break_video, "sidecar frame count": _break_sidecar_frames,
             "test part in training data": _break_leakage, "loader fails": _break_loader}


def test_the_intact_copy_passes(home):
    s = publish(PublishConfig(NAME, repo_id="org/ok", dry_run=True, home=home, progress=False))
    assert s.files > 0


@pytest.mark.parametrize("breakage", list(BREAKAGES))
def test_validation_names_each_failure_and_writes_nothing(home, breakage):
    expected = BREAKAGES[breakage](home)
    before = tree_digest(home / "datasets")
    with pytest.raises(DatasetInvalid) as err:
        publish(PublishConfig(NAME, repo_id="org/broken", dry_run=True, home=home, progress=False))
    for part in expected:
        assert part in str(err.value), (part, str(err.value))
    assert "nothing was uploaded" in str(err.value)
    assert tree_digest(home / "datasets") == before
    assert not (home / "publish").exists()


def test_frame_counters_read_the_files(home):
    d = _dataset_dir(home)
    records = read_manifest(d)
    total = sum(r.frames for r in records if r.episode_index is not None)
    assert video_frame_count(next((d / "videos").rglob("*.mp4"))) == total
    for r in records:
        assert sidecar_frame_count(d / "sidecars" / f"{r.uid}.mcap") == r.frames


@pytest.mark.parametrize("repo_id", ["", "no-namespace", "a/b/c", "org/bad name", "org/--x"])
def test_malformed_repo_ids_are_refused(repo_id):
    with pytest.raises(ValueError, match="repo-id"):
        PublishConfig(NAME, repo_id=repo_id, dry_run=True)
