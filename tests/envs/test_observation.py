"""Deferred pictures: a controller that reads an observation's cameras gets the very pictures an
eager observation holds; episodes recorded either way are the same episode."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from artibench.datasets import features as F
from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.observation import LazyObservation, StaleObservation, deferred_pictures
from artibench.envs.recorder import RecorderConfig, dataset_features, record_episode
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import task_spec_for

VARIATION = "open_drawer/drawer/top@L0"  # two distractors: more than the cabinet in every picture


@pytest.fixture(scope="module")
def scene():
    suite = load_suite("artibench-s")
    spec = task_spec_for(suite, suite.variations[VARIATION])
    env = make_env(spec)
    yield spec, env
    env.close()


def _same_tree(a, b) -> bool:
    if isinstance(a, dict):
        return set(a) == set(b) and all(_same_tree(a[k], b[k]) for k in a)
    return torch.equal(a, b)


def test_a_lazy_observation_renders_only_when_read_and_then_as_an_eager_one(scene):
    _, env = scene
    u = env.unwrapped
    eager, _ = env.reset(seed=3, options={"reconfigure": True})
    eager = {k: eager[k] for k in ("agent", "extra", "sensor_param", "sensor_data")}
    with deferred_pictures(u) as log:
        lazy = u.get_obs()
        assert isinstance(lazy, LazyObservation) and not lazy.rendered and log.frames == set()
        assert _same_tree(lazy["agent"], eager["agent"]) and not lazy.rendered  # state needs no camera
        assert _same_tree(lazy["sensor_data"], eager["sensor_data"])
        assert _same_tree(lazy["sensor_param"], eager["sensor_param"])
        assert lazy.rendered and log.frames == {0}
        assert set(lazy) == set(eager)
    assert not isinstance(u.get_obs(), LazyObservation)  # the env is itself again after the block


def test_pictures_read_after_the_simulator_moved_on_are_refused(scene):
    _, env = scene
    u = env.unwrapped
    with deferred_pictures(u):
        obs, _ = env.reset(seed=3, options={"reconfigure": True})
        q = obs["agent"]["qpos"][0].numpy()
        env.step(np.concatenate([q[:7] + 0.1, [0.04]]).astype(np.float32))
        with pytest.raises(StaleObservation, match="act\\(\\) call"):
            obs["sensor_data"]


def test_deferred_pictures_need_a_visual_observation_mode(scene):
    spec, _ = scene
    env = make_env(spec, obs_mode="state_dict")
    try:
        with pytest.raises(ValueError, match="visual obs_mode"), deferred_pictures(env.unwrapped):
            pass
    finally:
        env.close()


def test_an_episode_recorded_with_observed_pictures_is_the_same_episode(scene):
    spec, env = scene
    full = record_episode(env, EXPERTS[spec.expert](), 5, spec.variation, spec.level, RecorderConfig(n_points=64))
    lean_cfg = RecorderConfig(n_points=64, pictures="observed")
    lean = record_episode(env, EXPERTS[spec.expert](), 5, spec.variation, spec.level, lean_cfg)
    assert lean.num_frames == full.num_frames > 50
    assert (lean.success, lean.failure_reason) == (full.success, full.failure_reason)
    for key in (F.ACTION, F.OBS_STATE, F.SUCCESS):
        np.testing.assert_array_equal(lean.frames[key], full.frames[key])
    np.testing.assert_array_equal(lean.sidecar.sim_state, full.sidecar.sim_state)
    np.testing.assert_array_equal(lean.sidecar.qpos, full.sidecar.qpos)
    assert [(e.frame, e.name) for e in lean.events] == [(e.frame, e.name) for e in full.events]
    # the expert plans from simulator state: only the first frame (the part's view) was rendered
    assert lean.sidecar.observed_frames == [0] and lean.sidecar.cameras == {}
    assert lean.sidecar.pictures["mode"] == "observed" and not full.sidecar.pictures
    np.testing.assert_array_equal(lean.sidecar.part_crop, full.sidecar.part_crop)
    assert set(lean.frames) == set(dataset_features(lean_cfg))
    assert not any(k.startswith(F.OBS_IMAGE_PREFIX) for k in dataset_features(lean_cfg))


def test_the_same_seed_gives_the_same_episode_after_other_episodes_in_the_scene(scene):
    # PhysX kept solver state across a plain reset: the third same-seed episode in one scene left the
    # first's states from frame 1 on; each episode now starts from a rebuilt scene
    spec, env = scene
    cfg = RecorderConfig(n_points=64, pictures="observed")
    states = [record_episode(env, EXPERTS[spec.expert](), 7, spec.variation, spec.level, cfg).sidecar.sim_state
              for _ in range(3)]
    np.testing.assert_array_equal(states[2], states[0])
    np.testing.assert_array_equal(states[1], states[0])


def test_a_bad_picture_mode_is_named():
    with pytest.raises(ValueError, match="pictures='some'"):
        RecorderConfig(pictures="some")
