"""The vectorised episode statistics are LeRobot's own, to the bit, and are what datasets store."""

import json
import warnings

import numpy as np
import pyarrow.parquet as pq
import pytest
from lerobot.datasets.compute_stats import compute_episode_stats
from PIL import Image

from artibench.datasets import features as F
from artibench.datasets.episode_stats import episode_stats, image_stats, vector_stats
from artibench.datasets.lerobot_io import load_dataset

ROOT = "datasets/quickstart/open_drawer"
NUMERIC = [F.OBS_STATE, F.ACTION, F.OBS_POINTCLOUD, F.SUCCESS, "timestamp", "frame_index"]


def assert_same(expected: dict, got: dict) -> None:
    """Same keys in the same order, and every statistic of the same dtype, shape and values."""
    assert list(got) == list(expected)
    for key in expected:
        assert list(got[key]) == list(expected[key]), key
        for name, want in expected[key].items():
            have = got[key][name]
            assert (have.dtype, have.shape) == (want.dtype, want.shape), (key, name)
            np.testing.assert_array_equal(have, want, err_msg=f"{key}/{name}")


def quiet(fn, data: dict, features: dict) -> dict:
    with warnings.catch_warnings():  # LeRobot's histogram of a boolean column warns
        warnings.simplefilter("ignore", RuntimeWarning)
        return fn(data, features)


def lerobot_stats(data: dict, features: dict) -> dict:
    return quiet(compute_episode_stats, data, features)


def ours(data: dict, features: dict) -> dict:
    return quiet(episode_stats, data, features)


@pytest.fixture(scope="module")
def recorded(generated):
    """Per episode of the generated quickstart dataset: its numeric columns (T rows) and the
    statistics the dataset stored for it; and the dataset's LeRobot features."""
    home, _ = generated
    root = home / ROOT
    features = json.loads((root / "meta/info.json").read_text())["features"]
    frames = pq.read_table(sorted((root / "data").rglob("*.parquet"))[0]).to_pandas()
    episodes = pq.read_table(sorted((root / "meta/episodes").rglob("*.parquet"))[0]).to_pandas()
    out = []
    for index, group in frames.groupby("episode_index"):
        data = {k: np.stack(group[k].to_numpy()) for k in NUMERIC}
        row = episodes[episodes["episode_index"] == index].iloc[0]
        out.append((data, row))
    return features, out


def test_recorded_episodes_get_lerobots_statistics_to_the_bit(recorded):
    features, episodes = recorded
    assert len(episodes) == 2
    for data, _ in episodes:
        assert data[F.OBS_POINTCLOUD].shape[1] > 1000  # the wide feature the vectorising is for
        assert_same(lerobot_stats(data, features), ours(data, features))


def test_the_dataset_stores_lerobots_statistics_of_its_frames(recorded):
    """What ``save_episode`` wrote (with ``episode_stats`` installed) equals LeRobot's function run
    on the stored frames."""
    features, episodes = recorded
    for data, row in episodes:
        want = lerobot_stats(data, features)
        for key in (F.OBS_POINTCLOUD, F.OBS_STATE, F.ACTION):
            for name in ("min", "max", "mean", "std", "q01", "q10", "q50", "q90", "q99"):
                stored = np.asarray(row[f"stats/{key}/{name}"], dtype=np.float64)
                np.testing.assert_array_equal(stored, want[key][name].astype(np.float64), err_msg=f"{key}/{name}")


def write_frames(folder, frames) -> list[str]:
    """PNG files of uint8 (H, W, 3) frames, the way LeRobot stages an episode's camera frames."""
    folder.mkdir(parents=True)
    paths = []
    for i, frame in enumerate(frames):
        paths.append(str(folder / f"frame-{i:06d}.png"))
        Image.fromarray(frame).save(paths[-1])
    return paths


def test_camera_frames_get_lerobots_statistics_to_the_bit(generated, tmp_path):
    """The first episode's frames of both cameras, staged as PNG files as ``save_episode`` sees them."""
    home, _ = generated
    ds = load_dataset(home / ROOT, "artibench/quickstart__open_drawer")
    features = ds.meta.features
    cameras = [k for k in features if features[k]["dtype"] == "video"]
    assert len(cameras) == 2
    n = int(ds.meta.episodes["dataset_to_index"][0])
    for cam in cameras:
        frames = [(ds[i][cam].numpy().transpose(1, 2, 0) * 255).round().astype(np.uint8) for i in range(n)]
        paths = write_frames(tmp_path / cam, frames)
        for some in (paths, paths[:40], paths[:2]):  # LeRobot samples 100 of longer episodes
            assert_same(lerobot_stats({cam: some}, features), ours({cam: some}, features))


@pytest.mark.parametrize("low,high", [(0, 256), (100, 104), (7, 8)])
def test_synthetic_frames_match_lerobot(low, high, tmp_path):
    frames = np.random.default_rng(low).integers(low, high, size=(12, 24, 32, 3)).astype(np.uint8)
    features = {"v": {"dtype": "image", "shape": (24, 32, 3), "names": None}}
    paths = write_frames(tmp_path / "v", frames)
    assert_same(lerobot_stats({"v": paths}, features), ours({"v": paths}, features))


RNG = np.random.default_rng(0)
CASES = {
    "constant columns": np.full((50, 8), 0.5, np.float32),
    "zeros": np.zeros((7, 5), np.float32),
    "nanometre spread": (RNG.normal(size=(30, 20)) * 1e-9).astype(np.float32),
    "float64": RNG.normal(size=(40, 9)),
    "many ties": RNG.integers(0, 3, size=(64, 16)).astype(np.float32),
    "two frames": RNG.normal(size=(2, 4)).astype(np.float32),
    "constant beside wide": np.concatenate([np.full((33, 3), -2.0), RNG.normal(size=(33, 3)) * 1e4],
                                           1).astype(np.float32),
    "skewed": RNG.exponential(size=(101, 12)).astype(np.float32) ** 4,
}


@pytest.mark.parametrize("name", list(CASES))
def test_edge_cases_match_lerobot(name):
    x = CASES[name]
    features = {"v": {"dtype": str(x.dtype), "shape": (x.shape[1],), "names": None}}
    assert_same(lerobot_stats({"v": x}, features), ours({"v": x}, features))


def test_other_features_are_left_to_lerobot():
    """One frame, 1-D and integer columns take LeRobot's own path, with its results."""
    data = {"one": np.ones((1, 3), np.float32), "flat": np.arange(5, dtype=np.float32),
            "ints": RNG.integers(0, 9, size=(6, 2))}
    features = {k: {"dtype": str(v.dtype), "shape": v.shape[1:] or (1,), "names": None} for k, v in data.items()}
    assert_same(lerobot_stats(data, features), ours(data, features))


@pytest.mark.parametrize("bad", [np.zeros((1, 3), np.float32), np.zeros(4, np.float32), np.zeros((5, 2), np.int64)])
def test_vector_stats_names_what_it_cannot_take(bad):
    with pytest.raises(ValueError, match=rf"got {bad.dtype} \({', '.join(map(str, bad.shape))},?\)"):
        vector_stats(bad)


@pytest.mark.parametrize("bad", [np.zeros((2, 3, 4, 4), np.float32), np.zeros((3, 4, 4), np.uint8)])
def test_image_stats_names_what_it_cannot_take(bad):
    with pytest.raises(ValueError, match=rf"uint8 \(N, C, H, W\) frames are needed, got {bad.dtype}"):
        image_stats(bad)
