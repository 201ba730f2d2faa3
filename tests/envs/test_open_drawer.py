import gymnasium as gym
import numpy as np
import pytest
import torch

from artibench.envs.predicates import PRISMATIC_OPEN_FRACTION, get_predicate
from artibench.envs.registry import ENVS

ENV_IDS = list(ENVS)


def _make(env_id, **kw):
    return gym.make(env_id, obs_mode="state_dict", control_mode="pd_joint_pos", **kw)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_reset_is_deterministic_per_seed(env_id):
    env = _make(env_id)
    env.reset(seed=7)
    s1 = env.unwrapped.get_state().clone()
    env.reset(seed=8)
    s_other = env.unwrapped.get_state().clone()
    env.reset(seed=7)
    s2 = env.unwrapped.get_state().clone()
    env.close()
    assert torch.equal(s1, s2)
    assert not torch.allclose(s1, s_other)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_nan_free_steps_and_info(env_id):
    env = _make(env_id)
    env.reset(seed=0)
    a = np.concatenate([env.unwrapped.agent.robot.get_qpos()[0, :7].numpy(), [1.0]])
    obs, reward, _, _, info = env.step(a)
    env.close()
    assert torch.isfinite(reward).all()
    assert {"success", "open_fraction", "drawer_qpos"} <= set(info)
    assert not bool(info["success"][0])


def test_placement_is_randomised_within_bounds():
    env = _make("ArtiOpenDrawer-v1")
    xs, yaws = [], []
    for seed in range(6):
        env.reset(seed=seed)
        pose = env.unwrapped.cabinet.pose
        xs.append(float(pose.p[0, 0]))
        q = pose.q[0].numpy()
        yaws.append(2 * np.arctan2(q[3], q[0]))
    env.close()
    assert np.ptp(xs) > 0.005
    assert all(abs(x - 0.95) <= 0.04 + 1e-6 for x in xs)
    assert all(abs(abs(y) - np.pi) <= np.deg2rad(10) + 1e-5 for y in yaws)


def test_prismatic_open_v1_threshold():
    pred = get_predicate("prismatic_open@1")
    q_max = torch.tensor([0.3, 0.3, 0.3])
    out = pred(torch.tensor([0.0, 0.3 * PRISMATIC_OPEN_FRACTION - 1e-4, 0.3 * PRISMATIC_OPEN_FRACTION]), q_max)
    assert out["success"].tolist() == [False, False, True]
    assert torch.allclose(out["open_fraction"], torch.tensor([0.0, 0.4997, 0.5]), atol=1e-3)


def test_unknown_predicate_and_drawer_are_clear_errors():
    with pytest.raises(ValueError, match="unknown success predicate 'nope@1'"):
        get_predicate("nope@1")
    with pytest.raises(ValueError, match="drawer_index 5"):
        _make("ArtiOpenDrawer-v1", drawer_index=5)
