import dataclasses
import json
import shutil

import pytest

from artibench.datasets.features import episode_features
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar, sha256_file
from artibench.datasets.store import DatasetExistsError, DatasetStore
from artibench.envs.factory import CAMERA_SIZE, CONTROL_FREQ
from artibench.envs.recorder import RecorderConfig
from artibench.pipelines.generate import GenerateConfig, generate, require_same_source
from tests.conftest import N_POINTS, tree_digest


def test_generated_rows_match_the_dataset(generated):
    home, summary = generated
    assert (summary.attempted, summary.succeeded, summary.stored_episodes) == (2, 2, 2)
    with DataRoot(home).catalog(read_only=True) as c:
        rows = c.episodes("quickstart/open_drawer")
        runs = c.query("SELECT kind, status FROM runs")
    assert [r.seed for r in rows] == [0, 1]
    for r in rows:
        assert r.success and r.failure_reason is None and r.predicate == "prismatic_open@1"
        assert r.level == "L0" and r.source == "demo" and r.frames > 50 and r.fps == 20
        assert sha256_file(home / r.sidecar_path) == r.sidecar_sha256
    assert summary.frames == sum(r.frames for r in rows)
    assert ("generate", "finished") in runs
    assert "quickstart/open_drawer" in summary.render() and "yield" in summary.render()
    assert summary.workers == 1 and "1 local worker)" in summary.render()  # 2 episodes: auto_workers keeps one


def test_existing_dataset_without_flags_changes_nothing(generated):
    home, _ = generated
    before = tree_digest(home)
    with pytest.raises(DatasetExistsError, match="--resume"):
        generate(GenerateConfig(episodes=2, home=home, n_points=N_POINTS, progress=False))
    assert tree_digest(home) == before


def test_bad_input_touches_nothing(tmp_path):
    with pytest.raises(ValueError, match="unknown task 'fly'"):
        GenerateConfig(task="fly", home=tmp_path / "h")
    with pytest.raises(ValueError, match="invalid dataset name"):
        GenerateConfig(dataset="Bad Name", home=tmp_path / "h")
    with pytest.raises(ValueError, match="mutually exclusive"):
        GenerateConfig(resume=True, overwrite=True)
    with pytest.raises(ValueError, match="episodes"):
        GenerateConfig(episodes=0)
    with pytest.raises(ValueError, match="render_backend 'metal' is not one of cpu \\| gpu"):
        GenerateConfig(render_backend="metal")
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    with pytest.raises(PermissionError, match="not writable"):
        generate(GenerateConfig(episodes=1, home=blocker / "home", progress=False))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]


def test_resume_adds_only_the_missing_seeds(generated, tmp_path):
    src, _ = generated
    home = tmp_path / "home"
    shutil.copytree(src, home, symlinks=True)
    with DataRoot(home).catalog(read_only=True) as c:
        before = {r.uid: r.sidecar_sha256 for r in c.episodes()}
    summary = generate(GenerateConfig(episodes=3, home=home, n_points=N_POINTS, resume=True, progress=False))
    assert (summary.attempted, summary.skipped, summary.stored_episodes) == (1, 2, 3)
    with DataRoot(home).catalog(read_only=True) as c:
        rows = c.episodes("quickstart/open_drawer")
    assert [(r.seed, r.episode_index) for r in rows] == [(0, 0), (1, 1), (2, 2)]
    assert {r.uid: r.sidecar_sha256 for r in rows if r.seed < 2} == before


def test_episodes_name_their_renderer_and_a_resume_keeps_their_source(home):
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        rows = c.episodes("quickstart/open_drawer")
    assert {read_sidecar(home / r.sidecar_path).metadata["renderer"] for r in rows} == {"sapien_cpu"}
    feats = episode_features(list(RecorderConfig(n_points=N_POINTS).cameras), CAMERA_SIZE, N_POINTS)
    store = DatasetStore(root, "quickstart/open_drawer", feats, fps=CONTROL_FREQ)
    same = GenerateConfig(episodes=3, home=home, n_points=N_POINTS, resume=True, progress=False)
    require_same_source(root, store, same)  # the same source: a resume may go on
    # a dataset of another task, from a suite split, or drawn on the GPU, as its run's stored config says,
    # is not resumed otherwise; the message names the run and every field, and nothing is written
    run = rows[0].run_id
    with root.catalog() as c:
        config = json.loads(c.query("SELECT config FROM runs WHERE run_id = ?", [run])[0][0])
        assert (config["render_backend"], config["task"]) == ("cpu", "open_drawer")
        c.con.execute("UPDATE runs SET config = ? WHERE run_id = ?", [json.dumps(
            {**config, "render_backend": "gpu", "suite": "artibench-s", "split_seed": 3, "task": "open_lid"}), run])
    before = tree_digest(home)
    with pytest.raises(ValueError, match=rf"episodes from run {run} were made with other settings.*: "
                                         r"suite \(stored 'artibench-s', now None\); split_seed \(stored 3, now 0\); "
                                         r"render_backend \(stored 'gpu', now 'cpu'\); "
                                         r"task \(stored 'open_lid', now 'open_drawer'\)\. Pass the stored values"):
        generate(same)
    assert tree_digest(home) == before


def test_a_resume_after_a_scene_changed_is_refused_naming_the_variation_and_setting(home, monkeypatch):
    # the code moved the quickstart's cabinet 5 cm back since the two episodes were made: their uids
    # are the same, so a resume would skip them and mix two scenes in one dataset
    import artibench.pipelines.generate as gen

    spec = gen.get_task("open_drawer")
    moved = dataclasses.replace(spec, env_kwargs={**spec.env_kwargs, "cabinet_x": 1.0})
    monkeypatch.setattr(gen, "get_task", lambda task: moved)
    before = tree_digest(home)
    with pytest.raises(ValueError, match=rf"the scene of 1 variation\(s\) changed .*'{spec.variation}': "
                                         r"cabinet_x \(stored None, now 1\.0\)\. Pass --overwrite"):
        generate(GenerateConfig(episodes=3, home=home, n_points=N_POINTS, resume=True, progress=False))
    assert tree_digest(home) == before  # refused before anything is simulated or staged


def test_a_resume_with_another_cloud_size_is_refused_before_it_simulates(home):
    before = tree_digest(home)
    with pytest.raises(ValueError, match=rf"holds 'observation.pointcloud' as float32 of shape \({N_POINTS * 6},\)"
                                         rf".*--n-points {N_POINTS}\), or --overwrite"):
        generate(GenerateConfig(episodes=3, home=home, n_points=2 * N_POINTS, resume=True, progress=False))
    assert tree_digest(home) == before  # nothing simulated, staged or recorded
