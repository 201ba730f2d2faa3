"""Relative actions: windows hold offsets from their current joints, and inference adds them back."""

import numpy as np
import torch

from artibench.datasets import features as F
from artibench.datasets.lerobot_io import load_dataset
from artibench.models.artidiffusion import make_config
from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy
from artibench.models.policy_dataset import PolicyDataset
from artibench.models.relative_actions import relative_range, to_absolute, to_relative
from artibench.models.tcp_actions import kinematics


def _columns(summary):
    raw = load_dataset(summary.dataset_path, "artibench/x")
    state = np.stack([raw[i][F.OBS_STATE].numpy() for i in range(raw.num_frames)])
    action = np.stack([raw[i][F.ACTION].numpy() for i in range(raw.num_frames)])
    episode = np.array([int(raw[i]["episode_index"]) for i in range(raw.num_frames)])
    return state, action, episode


def test_the_conversions_invert_each_other_and_leave_the_gripper():
    rng = np.random.default_rng(0)
    action, state = rng.normal(size=(16, 8)), rng.normal(size=16)
    rel = to_relative(action, state)
    np.testing.assert_allclose(rel[:, :7], action[:, :7] - state[:7], atol=1e-6)
    np.testing.assert_allclose(rel[:, 7], action[:, 7], atol=1e-6)
    np.testing.assert_allclose(to_absolute(rel, state), action, atol=1e-6)
    limits = np.tile([-0.5, 0.5], (7, 1))
    held = to_absolute(rel, state, limits)
    assert held[:, :7].min() == -0.5 and held[:, :7].max() == 0.5
    np.testing.assert_allclose(held[:, 7], action[:, 7], atol=1e-6)


def test_the_range_covers_every_window_and_repeats_the_ends_as_lerobot_pads():
    # two episodes of 3 frames, state = 10 × row, action = row: offsets past the end repeat the last row
    state = np.repeat(10.0 * np.arange(6)[:, None], 16, axis=1)
    action = np.repeat(np.arange(6.0)[:, None], 8, axis=1)
    episode = np.array([0, 0, 0, 1, 1, 1])
    lo, hi = relative_range(state, action, episode, np.ones(6, bool), n_obs_steps=1, horizon=4)
    # window of row 0: actions 0,1,2,2 minus 0 → max 2; row 5 (episode 1's last): 5,5,5,5 minus 50 → min -45
    assert hi[0] == 2.0 and lo[0] == -45.0
    assert (lo[7], hi[7]) == (0.0, 5.0)  # the gripper column is not offset
    lo, hi = relative_range(state, action, episode, np.array([1, 1, 1, 0, 0, 0], bool), 1, 4)
    assert lo[0] == -18.0  # only episode 0's windows: row 2's 2 − 20


def test_a_relative_policy_trains_on_offsets_and_acts_in_joint_targets(generated):
    home, summary = generated
    cfg = make_config("artidiffusion", "tiny", action_space="delta")
    assert cfg.output_dim == cfg.action_dim == 8
    data = PolicyDataset(summary.dataset_path, home, cfg)
    state, action, episode = _columns(summary)
    t = 5
    item = data[t]
    want = action[t:t + cfg.horizon].copy()
    want[:, :7] -= state[t, :7]
    np.testing.assert_allclose(item[F.ACTION].numpy(), want, atol=1e-6)
    norm = data.normalization()
    lo, hi = relative_range(state, action, episode, np.ones(len(episode), bool), cfg.n_obs_steps, cfg.horizon)
    np.testing.assert_allclose(norm.action_min, lo, atol=1e-6)
    np.testing.assert_allclose(norm.action_max, hi, atol=1e-6)
    # the offsets span one chunk's motion, far less than the absolute targets' range
    stats = load_dataset(summary.dataset_path, "artibench/x").meta.stats[F.ACTION]
    assert np.all(hi[:7] - lo[:7] < np.asarray(stats["max"])[:7] - np.asarray(stats["min"])[:7] + 1e-6)
    policy = ArtiDiffusionPolicy(cfg, norm)
    batch = {k: v[None] for k, v in item.items() if torch.is_tensor(v)}
    assert torch.isfinite(policy.compute_loss(batch))
    obs = {F.OBS_STATE: state[t], F.OBS_POINTCLOUD: item[F.OBS_POINTCLOUD][-1].numpy(),
           "affordance": {"contact_point": item[F.AFFORDANCE_CONTACT].numpy(),
                          "trajectory": item[F.AFFORDANCE_TRAJECTORY].numpy()}}
    chunk = policy.predict_action(obs)
    raw = policy.sample_actions({k: v for k, v in batch.items() if k != F.ACTION},
                                generator=torch.Generator().manual_seed(0))[0, :cfg.n_action_steps].numpy()
    np.testing.assert_allclose(chunk, to_absolute(raw, state[t], kinematics().limits[:7]), atol=1e-5)
