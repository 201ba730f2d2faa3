"""Hand-space actions: the kinematics agree with the simulator's, and the two conversions invert each other."""

import numpy as np
import pytest
import torch

from artibench.datasets import features as F
from artibench.datasets.lerobot_io import load_dataset
from artibench.models.artidiffusion import make_config
from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy
from artibench.models.policy_dataset import PolicyDataset
from artibench.models.tcp_actions import (
    base_poses,
    from_rot6d,
    joint_to_tcp,
    kinematics,
    quat_to_matrix,
    rot6d,
    tcp_to_joint,
    world_tcp,
)


def _columns(summary):
    raw = load_dataset(summary.dataset_path, "artibench/x")
    state = np.stack([raw[i][F.OBS_STATE].numpy() for i in range(raw.num_frames)])
    action = np.stack([raw[i][F.ACTION].numpy() for i in range(raw.num_frames)])
    return raw, state, action


def test_forward_kinematics_reproduces_the_simulators_hand_pose(generated):
    """The state's joints, as targets, give the hand pose ManiSkill recorded beside them; the base the
    conversion recovers is the same in every frame (the robot does not move)."""
    _, summary = generated
    _, state, _ = _columns(summary)
    kin = kinematics()
    base = base_poses(state, kin)
    assert np.abs(base - base[0]).max() < 2e-3  # float32 state: sub-millimetre, sub-milliradian
    hand = joint_to_tcp(state, np.concatenate([state[:, :7], state[:, 7:8]], axis=1), np.zeros((len(state), 3)))
    np.testing.assert_allclose(hand[:, :3], state[:, 9:12], atol=1e-3)
    np.testing.assert_allclose(from_rot6d(hand[:, 3:9]), world_tcp(state)[:, :3, :3], atol=2e-3)


def test_inverse_kinematics_returns_the_targets_pose(generated):
    """Stored joint targets → hand space → joint targets: the hand poses agree within a millimetre, and
    IK seeded at the predicted joints lands on the demo's own joint targets (the same arm posture)."""
    _, summary = generated
    _, state, action = _columns(summary)
    contact = np.array([0.1, -0.2, 0.5])
    rows = np.arange(0, len(state) - 8, 7)
    for t in rows:
        hand = joint_to_tcp(state[t:t + 8], action[t:t + 8], np.tile(contact, (8, 1)))
        back = tcp_to_joint(hand, state[t], contact)
        assert back.shape == (8, 8) and back.dtype == np.float32
        again = joint_to_tcp(np.tile(state[t], (8, 1)), back, np.tile(contact, (8, 1)))
        np.testing.assert_allclose(again[:, :3], hand[:, :3], atol=1e-3)
        np.testing.assert_allclose(again[:, 3:9], hand[:, 3:9], atol=5e-3)
        np.testing.assert_array_equal(back[:, 7], action[t:t + 8, 7])  # the gripper passes through
        # seeded at the demo's targets, IK keeps their posture along the arm's redundant direction
        assert np.abs(back[:, :7] - action[t:t + 8, :7]).max() < 0.01
    # seeded elsewhere, the pose still wins: joints 0.05 rad off give the target hand pose
    hand = joint_to_tcp(state[:8], action[:8], np.tile(contact, (8, 1)))
    hand[:, 10:17] += 0.05
    again = joint_to_tcp(state[:8], tcp_to_joint(hand, state[0], contact), np.tile(contact, (8, 1)))
    np.testing.assert_allclose(again[:, :3], hand[:, :3], atol=1e-3)


def test_rotation_helpers_invert_each_other():
    rng = np.random.default_rng(0)
    q = rng.normal(size=(20, 4))
    R = quat_to_matrix(q)
    np.testing.assert_allclose(R @ R.transpose(0, 2, 1), np.tile(np.eye(3), (20, 1, 1)), atol=1e-12)
    np.testing.assert_allclose(from_rot6d(rot6d(R)), R, atol=1e-12)
    # two non-orthogonal, unnormalised columns still give a rotation (what a network's output is)
    out = from_rot6d(rot6d(R) * 3 + rng.normal(scale=0.1, size=(20, 6)))
    np.testing.assert_allclose(np.linalg.det(out), 1.0, atol=1e-12)


def test_a_hand_space_policy_trains_on_converted_windows_and_acts_in_joint_space(generated):
    home, summary = generated
    cfg = make_config("artidiffusion", "tiny", action_space="tcp")
    assert cfg.output_dim == 17 and cfg.action_dim == 8
    data = PolicyDataset(summary.dataset_path, home, cfg)
    _, state, action = _columns(summary)
    t = 5
    item = data[t]
    assert item[F.ACTION].shape == (cfg.horizon, 17)
    contact = item[F.AFFORDANCE_CONTACT].numpy()
    want = joint_to_tcp(state[t:t + cfg.horizon], action[t:t + cfg.horizon], np.tile(contact, (cfg.horizon, 1)))
    np.testing.assert_allclose(item[F.ACTION].numpy(), want, atol=1e-5)
    norm = data.normalization()
    assert len(norm.action_min) == 17 and len(norm.state_min) == 16
    assert all(lo <= w <= hi for lo, w, hi in zip(norm.action_min, want[0], norm.action_max, strict=True))
    policy = ArtiDiffusionPolicy(cfg, norm)
    batch = {k: v[None] for k, v in item.items() if torch.is_tensor(v)}
    assert torch.isfinite(policy.compute_loss(batch))
    obs = {F.OBS_STATE: state[t], F.OBS_POINTCLOUD: item[F.OBS_POINTCLOUD][-1].numpy(),
           "affordance": {"contact_point": contact, "trajectory": item[F.AFFORDANCE_TRAJECTORY].numpy()}}
    chunk = policy.predict_action(obs)
    assert chunk.shape == (cfg.n_action_steps, 8)
    lo, hi = kinematics()._limits[:7].T
    assert np.all((chunk[:, :7] >= lo - 1e-6) & (chunk[:, :7] <= hi + 1e-6))


def test_dp_in_hand_space_uses_world_positions_and_a_bad_space_is_named(generated):
    home, summary = generated
    data = PolicyDataset(summary.dataset_path, home, make_config("dp", "tiny", action_space="tcp"))
    _, state, action = _columns(summary)
    np.testing.assert_allclose(data[0][F.ACTION][0].numpy(),
                               joint_to_tcp(state[:1], action[:1], np.zeros((1, 3)))[0], atol=1e-5)
    with pytest.raises(ValueError, match="action_space='ee' is not one of"):
        make_config("artidiffusion", "tiny", action_space="ee")
