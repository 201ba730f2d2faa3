"""The training view reads LeRobot's windows and joins each episode's own affordance."""

import pickle

import numpy as np
import pytest
import torch
from lerobot.datasets.lerobot_dataset import LeRobotDataset
from torch.utils.data import DataLoader

from artibench.datasets import features as F
from artibench.datasets.lerobot_io import load_dataset
from artibench.datasets.root import read_manifest
from artibench.datasets.sidecar import read_affordance
from artibench.models.artidiffusion import make_config
from artibench.models.artidiffusion.processor import crop_centers, crop_points, resample_trajectory
from artibench.models.policy_dataset import PolicyDataset, SampleCache, _FramesOnly, delta_timestamps


def test_items_are_lerobot_windows_with_the_episode_affordance(generated):
    home, summary = generated
    cfg = make_config("artidiffusion", "tiny", n_obs_steps=2, horizon=8, n_action_steps=4)
    data = PolicyDataset(summary.dataset_path, home, cfg)
    raw = load_dataset(summary.dataset_path, "artibench/x")
    assert len(data) == raw.num_frames and data.num_episodes == raw.num_episodes == 2
    t = 5
    item = data[t]
    assert item[F.OBS_STATE].shape == (2, 16) and item[F.ACTION].shape == (8, 8)
    assert torch.equal(item[F.OBS_STATE][1], raw[t][F.OBS_STATE])
    assert torch.equal(item[F.OBS_STATE][0], raw[t - 1][F.OBS_STATE])
    # the cloud is cut to the prefix the model reads (n_points of the stored points)
    assert torch.equal(item[F.OBS_POINTCLOUD][1], raw[t][F.OBS_POINTCLOUD][: cfg.n_points * 6])
    # the window starts at the oldest observation step: action index 1 is the action at frame t
    assert torch.equal(item[F.ACTION][1], raw[t][F.ACTION])
    assert torch.equal(item[F.ACTION][7], raw[t + 6][F.ACTION])
    assert not item["action_is_pad"].any()
    last = data[raw.meta.episodes["length"][0] - 1]
    assert last["action_is_pad"][-1] and not last["action_is_pad"][1]
    rec = next(r for r in read_manifest(summary.dataset_path) if r.episode_index == 0)
    aff = read_affordance(home / rec.sidecar_path)
    np.testing.assert_allclose(item[F.AFFORDANCE_CONTACT].numpy(), aff["contact_point"], rtol=1e-6)
    np.testing.assert_allclose(item[F.AFFORDANCE_TRAJECTORY].numpy(), resample_trajectory(aff["trajectory"], 8))
    norm = data.normalization()
    np.testing.assert_allclose(norm.action_max, raw.meta.stats[F.ACTION]["max"], rtol=1e-6)


def test_a_cropped_window_is_the_neighbourhood_the_model_reads(generated):
    """With ``crop_radius`` each frame's cloud is cut, from all stored points, to those near the episode's
    contact point and trajectory: what the model's own crop gives on the full stored cloud."""
    home, summary = generated
    cfg = make_config("artidiffusion", "tiny", n_obs_steps=2, crop_radius=0.2)
    data = PolicyDataset(summary.dataset_path, home, cfg)
    raw = load_dataset(summary.dataset_path, "artibench/x")
    item = data[5]
    assert item[F.OBS_POINTCLOUD].shape == (2, cfg.n_points * 6)
    centers = crop_centers(item[F.AFFORDANCE_CONTACT], item[F.AFFORDANCE_TRAJECTORY])
    want = crop_points(raw[5][F.OBS_POINTCLOUD], centers, 0.2, cfg.n_points).flatten()
    assert torch.equal(item[F.OBS_POINTCLOUD][1], want)
    xyz = item[F.OBS_POINTCLOUD][1].reshape(-1, 6)[:, :3]
    assert torch.cdist(xyz, centers).amin(dim=-1).max() <= 0.2 + 1e-6  # the scene holds points that near
    assert not torch.equal(item[F.OBS_POINTCLOUD][1], raw[5][F.OBS_POINTCLOUD][: cfg.n_points * 6])


def test_windows_match_stock_lerobot_on_an_episode_subset(generated):
    """The column views (zero-copy Arrow reads) give LeRobot's own windows, padding included, when only
    some episodes are loaded (LeRobot's absolute → relative row mapping)."""
    home, summary = generated
    cfg = make_config("artidiffusion", "tiny", n_obs_steps=2, horizon=8, n_action_steps=4)
    windows = delta_timestamps(cfg, PolicyDataset(summary.dataset_path, home, cfg).fps)
    stock = LeRobotDataset("artibench/x", root=summary.dataset_path, episodes=[1], delta_timestamps=windows)
    fast = _FramesOnly("artibench/x", root=summary.dataset_path, episodes=[1], delta_timestamps=windows)
    assert len(fast) == len(stock) > 0
    for i in range(len(stock)):
        want, got = stock[i], fast[i]
        for key in (F.OBS_STATE, F.OBS_POINTCLOUD, F.ACTION, "action_is_pad", "episode_index"):
            assert torch.equal(got[key], want[key]), (i, key)


def test_dp_needs_no_affordance_and_bad_inputs_are_named(generated, tmp_path):
    home, summary = generated
    data = PolicyDataset(summary.dataset_path, home, make_config("dp", "tiny"))
    assert F.AFFORDANCE_CONTACT not in data[0]
    with pytest.raises(FileNotFoundError, match="holds no committed ArtiBench dataset"):
        PolicyDataset(tmp_path, home, make_config("dp", "tiny"))
    with pytest.raises(ValueError, match="clouds hold 256 points; the model config asks n_points=512"):
        PolicyDataset(summary.dataset_path, home, make_config("dp", "default", n_points=512))


@pytest.mark.parametrize("space", ["joint", "tcp"])
def test_a_spawned_loader_worker_reads_the_same_items_without_copying_the_columns(generated, space):
    """Under the ``spawn`` start method (macOS' default) the dataset is pickled into each worker: the
    stored columns travel as the memory-mapped dataset, not as arrays; a converted one as its rows."""
    home, summary = generated
    cfg = make_config("artidiffusion", "tiny", n_obs_steps=2, horizon=8, n_action_steps=4, action_space=space)
    data = PolicyDataset(summary.dataset_path, home, cfg)
    column_bytes = sum(c.nbytes for c in data.lerobot._views[F.OBS_POINTCLOUD].chunks)
    assert len(pickle.dumps(data)) < column_bytes / 4
    loader = DataLoader(data, batch_size=6, shuffle=False, num_workers=1, multiprocessing_context="spawn")
    got = next(iter(loader))
    for i in range(6):
        want = data[i]
        for key, value in want.items():
            assert torch.equal(got[key][i], value), (space, i, key)


@pytest.mark.parametrize("space", ["joint", "delta"])
def test_the_sample_cache_gives_the_loaders_batches(generated, space):
    """Gathered from the cache, a batch holds what the DataLoader's default collate builds from the same
    indices: every key, shape, dtype and value."""
    home, summary = generated
    cfg = make_config("artidiffusion", "tiny", n_obs_steps=2, horizon=8, n_action_steps=4, action_space=space)
    data = PolicyDataset(summary.dataset_path, home, cfg)
    cache = SampleCache(data)
    assert len(cache) == len(data) and cache.nbytes > 0
    order = [len(data) - 1, 0, 7, 7, 3]
    want = next(iter(DataLoader(data, batch_size=len(order), sampler=order, num_workers=0)))
    got = cache.batch(order)
    assert set(got) == set(want)
    for key, value in want.items():
        assert got[key].dtype == value.dtype and torch.equal(got[key], value), (space, key)
    # a sample order in batches of 2, the incomplete last batch dropped as drop_last does
    streamed = list(DataLoader(data, batch_size=2, sampler=order, drop_last=True))
    gathered = list(cache.batches(order, 2))
    assert len(gathered) == len(streamed) == 2
    assert all(torch.equal(g[k], s[k]) for g, s in zip(gathered, streamed, strict=True) for k in s)
