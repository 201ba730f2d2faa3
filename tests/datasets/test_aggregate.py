"""Merging in groups gives the dataset that one LeRobot aggregation call gives."""

import numpy as np
import pytest
import torch

from artibench.datasets import features as F
from artibench.datasets.lerobot_io import aggregate, load_dataset, write_episode_dataset

REPO = "artibench/merge-test"
FEATURES = F.episode_features(["front", "wrist"], 16, 8)


def episode(seed: int, frames: int) -> dict[str, np.ndarray]:
    """A small episode whose every stream differs from the other seeds'."""
    rng = np.random.default_rng(seed)
    out = {}
    for key, feat in FEATURES.items():
        if feat.dtype == "video":  # smooth pictures, so that H.264 keeps them close
            base = np.linspace(0, 200, 16 * 16 * 3).reshape(16, 16, 3)
            out[key] = np.stack([(base + 5 * seed + t) for t in range(frames)]).astype(np.uint8)
        elif feat.dtype == "string":
            out[key] = np.array([f"v{seed}"] * frames)
        elif feat.dtype == "bool":
            out[key] = np.arange(frames) == frames - 1
        else:
            out[key] = rng.normal(size=(frames, *feat.shape)).astype(np.float32)
    return out


@pytest.fixture(scope="module")
def sources(tmp_path_factory):
    root = tmp_path_factory.mktemp("sources")
    paths = []
    for seed, frames in enumerate([3, 5, 2, 4, 6]):
        paths.append(root / f"ep{seed}")
        write_episode_dataset(paths[-1], REPO, 20, FEATURES, episode(seed, frames), f"task {seed % 2}")
    return paths


def test_groups_give_the_same_episodes_frames_and_order(sources, tmp_path):
    aggregate(sources, tmp_path / "flat", REPO, group=len(sources))
    aggregate(sources, tmp_path / "grouped", REPO, group=2)  # three levels: 5 → 3 → 2 → 1
    flat, grouped = load_dataset(tmp_path / "flat", REPO), load_dataset(tmp_path / "grouped", REPO)
    assert (grouped.num_episodes, grouped.num_frames) == (flat.num_episodes, flat.num_frames) == (5, 20)
    for col in ("dataset_from_index", "dataset_to_index", "length"):
        assert list(grouped.meta.episodes[col]) == list(flat.meta.episodes[col]), col
    assert list(grouped.meta.tasks.index) == list(flat.meta.tasks.index)
    for i in range(flat.num_frames):
        a, b = flat[i], grouped[i]
        assert a.keys() == b.keys()
        for key in a:
            if isinstance(a[key], torch.Tensor):
                assert torch.equal(a[key], b[key]), (i, key)
            else:
                assert a[key] == b[key], (i, key)
    # the order is the sources' order: episode k holds seed k's streams
    first = int(grouped.meta.episodes["dataset_from_index"][3])
    assert grouped[first][F.VARIATION] == "v3"
    np.testing.assert_array_equal(grouped[first][F.ACTION].numpy(), episode(3, 4)[F.ACTION][0])
    for key in (F.OBS_STATE, F.ACTION, F.OBS_POINTCLOUD):
        for stat in ("min", "max", "mean"):
            np.testing.assert_allclose(grouped.meta.stats[key][stat], flat.meta.stats[key][stat], rtol=1e-6)


def test_groups_leave_nothing_beside_the_result(sources, tmp_path):
    aggregate(sources, tmp_path / "out", REPO, group=2)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_group_under_two_is_refused(sources, tmp_path):
    with pytest.raises(ValueError, match="group must be >= 2, got 1"):
        aggregate(sources, tmp_path / "out", REPO, group=1)
    assert not (tmp_path / "out").exists()


def test_merge_calls_counts_what_aggregate_calls(sources, tmp_path, monkeypatch):
    import artibench.datasets.lerobot_io as io

    calls = []
    real = io._aggregate
    monkeypatch.setattr(io, "_aggregate", lambda *a: calls.append(a) or real(*a))
    aggregate(sources, tmp_path / "out", REPO, group=2)  # 5 → 3 → 2 → 1
    assert len(calls) == io.merge_calls(5, 2) == 6
    assert [io.merge_calls(n, 8) for n in (1, 8, 9, 64, 65)] == [1, 1, 3, 9, 12]


def test_lerobot_prints_no_progress_bars_of_its_own_and_its_state_is_restored(sources, tmp_path, capfd):
    """Saving an episode (Hugging Face datasets' "Map") and merging ("Validate all meta data", "Copy
    data and videos") print nothing to the console; a job's own bar stays one line."""
    import lerobot.datasets.aggregate as lerobot_aggregate
    import tqdm
    from datasets.utils import logging as hf_logging

    hf_logging.enable_progress_bar()  # as by default: the bars would print
    capfd.readouterr()
    write_episode_dataset(tmp_path / "ep", REPO, 20, FEATURES, episode(7, 4), "task")
    aggregate(sources[:3], tmp_path / "out", REPO, group=2)
    err = capfd.readouterr().err
    for bar in ("Map", "Validate all meta data", "Copy data and videos"):
        assert bar not in err, err[-500:]
    assert hf_logging.is_progress_bar_enabled() and lerobot_aggregate.tqdm is tqdm  # as they were
