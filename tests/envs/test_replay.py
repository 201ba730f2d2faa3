"""A stored episode simulated again: its actions reach its states bit for bit in a new process, and
its pictures rendered again are the ones its run would have stored."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from artibench.datasets import features as F
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, record_episode
from artibench.envs.registry import EXPERTS
from artibench.envs.replay import render_episode
from artibench.envs.suite_envs import task_spec_for

VARIATION = "close_drawer/drawer/bottom@L0"


@pytest.fixture(scope="module")
def episodes():
    """The same expert episode recorded with every frame's pictures and with the observed ones only."""
    suite = load_suite("artibench-s")
    spec = task_spec_for(suite, suite.variations[VARIATION])
    env = make_env(spec)
    full = record_episode(env, EXPERTS[spec.expert](), 2, spec.variation, spec.level, RecorderConfig(n_points=64))
    lean = record_episode(env, EXPERTS[spec.expert](), 2, spec.variation, spec.level,
                          RecorderConfig(n_points=64, pictures="observed"))
    yield spec, env, full, lean
    env.close()


REPLAY = """
import json, sys
import numpy as np
from artibench.datasets.episode import EpisodeRecord
from artibench.envs.replay import env_for, replay_states
data = np.load(sys.argv[1])
record = EpisodeRecord(**json.loads(sys.argv[2]))
env = env_for(record)
np.save(sys.argv[3], replay_states(env, int(data["seed"]), data["actions"]))
"""


def _record(spec, seed: int) -> EpisodeRecord:
    import json

    return EpisodeRecord(uid="u", dataset="d", task=spec.task, instruction=spec.instruction_for(seed),
                         variation=spec.variation, level=spec.level, seed=seed, env_id=spec.env_id,
                         env_kwargs=json.dumps(spec.env_kwargs), source="rollout", run_id="r", success=True,
                         failure_reason=None, failed_step=None, predicate="p@1", frames=0, fps=20, sidecar_path="",
                         sidecar_sha256="", created_at="")


def test_a_stored_episode_replayed_in_a_new_process_reaches_its_states_bit_for_bit(episodes, tmp_path):
    import dataclasses
    import json

    spec, _, _, lean = episodes
    np.savez(tmp_path / "ep.npz", seed=2, actions=lean.frames[F.ACTION])
    record = json.dumps(dataclasses.asdict(_record(spec, 2)))
    subprocess.run([sys.executable, "-c", REPLAY, str(tmp_path / "ep.npz"), record, str(tmp_path / "states.npy")],
                   check=True, timeout=300)
    replayed = np.load(tmp_path / "states.npy")
    assert replayed.shape == lean.sidecar.sim_state.shape and len(replayed) > 50
    np.testing.assert_array_equal(replayed, lean.sidecar.sim_state)


def test_pictures_rendered_again_are_those_of_the_episodes_run(episodes):
    _, env, full, lean = episodes
    rendered = render_episode(env, 2, lean.sidecar, lean.frames[F.ACTION], lean.frames[F.SUCCESS],
                              RecorderConfig(n_points=64))
    assert rendered.diverged_at is None
    ep = rendered.episode
    for cam in full.sidecar.cameras:
        np.testing.assert_array_equal(ep.frames[F.image_key(cam)], full.frames[F.image_key(cam)])
        np.testing.assert_array_equal(ep.sidecar.cameras[cam].depth, full.sidecar.cameras[cam].depth)
        np.testing.assert_array_equal(ep.sidecar.cameras[cam].segmentation, full.sidecar.cameras[cam].segmentation)
    np.testing.assert_array_equal(ep.frames[F.OBS_POINTCLOUD].reshape(full.frames[F.OBS_POINTCLOUD].shape),
                                  full.frames[F.OBS_POINTCLOUD])


def test_a_replay_that_leaves_the_stored_states_says_where_and_renders_the_stored_states(episodes):
    _, env, full, lean = episodes
    actions = lean.frames[F.ACTION].copy()
    actions[10:, 0] += 0.2  # another simulator build, as far as the replay can tell
    rendered = render_episode(env, 2, lean.sidecar, actions, lean.frames[F.SUCCESS], RecorderConfig(n_points=64))
    assert rendered.diverged_at is not None and 10 < rendered.diverged_at <= 12
    seg = rendered.episode.sidecar.cameras["front"].segmentation
    # set back to the stored states, the scene shows what the episode showed (up to the links' rounding)
    agree = (seg == full.sidecar.cameras["front"].segmentation).mean(axis=(1, 2))
    assert agree.min() > 0.99
