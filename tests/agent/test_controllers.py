"""The policy controller gives a multi-frame policy the consecutive frames its training windows held."""

from pathlib import Path

import numpy as np
import pytest
import torch

from artibench.agent.controllers import PolicyController, check_lead_gain, default_lead_gain
from artibench.agent.registry import PolicyAgentConfig
from artibench.datasets import features as F
from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, robot_state
from artibench.models.artidiffusion import Normalization, make_config
from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy

NORM = Normalization([-3.0] * 16, [3.0] * 16, [-3.0] * 8, [3.0] * 8)


def test_the_condition_of_every_chunk_holds_the_frames_just_before_it():
    """``n_obs_steps`` = 3, 4 actions per chunk: each chunk after the first is conditioned on the two
    frames before its own (as LeRobot's observation window at training), not on the frames the
    earlier chunks started from."""
    cfg = make_config("dp", "tiny", n_obs_steps=3, horizon=8, n_action_steps=4)
    torch.manual_seed(0)
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    conditions: list[list[np.ndarray]] = []
    predict = policy.predict_action

    def recording(observation, *args, **kwargs):
        chunk = predict(observation, *args, **kwargs)
        conditions.append([h[F.OBS_STATE].numpy().copy() for h in policy._history])
        return chunk

    policy.predict_action = recording
    env = make_env(get_task("open_drawer"))
    try:
        obs, _ = env.reset(seed=0)
        ctl = PolicyController(policy, None, RecorderConfig(n_points=cfg.n_points), max_steps=9)
        ctl.reset(env.unwrapped)
        states = []
        for t in range(9):
            states.append(robot_state(obs).astype(np.float32))
            action = ctl.act(t, obs)
            obs, *_ = env.step(action)
    finally:
        env.close()
    assert len(conditions) == 3  # chunks planned at frames 0, 4 and 8
    np.testing.assert_array_equal(np.stack(conditions[0]), np.stack([states[0]] * 3))  # LeRobot's start padding
    for chunk, t in ((1, 4), (2, 8)):
        np.testing.assert_array_equal(np.stack(conditions[chunk]), np.stack(states[t - 2: t + 1]))
    assert not np.array_equal(states[3], states[4])  # the arm moved: the frames are told apart


def test_the_lead_gain_pushes_the_arm_targets_past_the_policys_and_leaves_the_gripper():
    """Two controllers on the same frame and the same deterministic chunk: with gain g the arm's
    targets are ``q + g (target − q)`` from the frame's joints, the gripper command is the policy's,
    the sidecar's plan records g, and a gain outside (0, 3] is refused, naming the field."""
    cfg = make_config("dp", "tiny")
    torch.manual_seed(0)
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    env = make_env(get_task("open_drawer"))
    try:
        obs, _ = env.reset(seed=0)
        actions = {}
        for gain in (1.0, 1.5):
            ctl = PolicyController(policy, None, RecorderConfig(n_points=cfg.n_points), max_steps=9, lead_gain=gain)
            ctl.reset(env.unwrapped)
            actions[gain] = np.asarray(ctl.act(0, obs), dtype=np.float64)
            assert ctl.summary()["plan"]["lead_gain"] == gain
    finally:
        env.close()
    q = robot_state(obs)[:7].astype(np.float64)
    assert np.abs(actions[1.0][:7] - q).max() > 1e-3  # the policy's targets differ from the joints
    np.testing.assert_allclose(actions[1.5][:7], q + 1.5 * (actions[1.0][:7] - q), atol=1e-5)
    assert actions[1.5][7] == actions[1.0][7]
    for bad in (0.0, -1.0, 4.0):
        with pytest.raises(ValueError, match=r"PolicyController.lead_gain must be in \(0, 3\]"):
            PolicyController(policy, None, RecorderConfig(n_points=cfg.n_points), max_steps=9, lead_gain=bad)


def test_every_config_refuses_a_gain_outside_the_range_and_names_its_field():
    from artibench.agent.artibrain import ArtiBrainConfig
    from artibench.pipelines.rollout import RolloutConfig

    assert check_lead_gain(np.float32(1.5), "x") == 1.5 and isinstance(check_lead_gain(2, "x"), float)
    for bad in (0, -0.5, 3.01, float("nan"), "1.2", True, None):
        with pytest.raises(ValueError, match=r"Some.gain must be in \(0, 3\], got"):
            check_lead_gain(bad, "Some.gain")
    with pytest.raises(ValueError, match=r"ArtiBrainConfig.lead_gain must be in"):
        ArtiBrainConfig(lead_gain=0.0)
    with pytest.raises(ValueError, match=r"PolicyAgentConfig.lead_gain must be in"):  # rollout's as eval's
        RolloutConfig(PolicyAgentConfig(Path("c"), lead_gain=5.0))
    assert default_lead_gain("policy") == 1.2 and default_lead_gain("artibrain") == 1.0
    assert ArtiBrainConfig().lead_gain == 1.0
