"""A stored episode simulated again: its states from its actions, its pictures from its states.

Episodes recorded with ``RecorderConfig(pictures="observed")`` store no pictures but every frame's
full simulator state (``SidecarData.sim_state``, ManiSkill's ``get_state``) and action. Every
episode starts from a rebuilt scene (``recorder._record``), so on the CPU simulator

* ``replay_states`` (reset with the episode's seed, then its actions) reaches the stored states bit
  for bit, in any process: what makes the stored actions a complete record;
* ``render_episode`` replays it and renders every camera on the way, so any frame can be looked at
  as it would have been rendered while the episode ran (``view``, ``failures``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np

from artibench.datasets import features as F
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.sidecar import SidecarData
from artibench.datasets.tasks import TaskSpec
from artibench.envs.factory import make_env
from artibench.envs.observation import deferred_pictures
from artibench.envs.recorder import EpisodeBuffer, RecordedEpisode, RecorderConfig


def env_for(record: EpisodeRecord, render_backend: str = "cpu"):
    """The scene ``record`` ran in (its env id and kwargs), on the CPU simulator."""
    spec = TaskSpec(task=record.task, variation=record.variation, level=record.level, env_id=record.env_id,
                    env_kwargs=json.loads(record.env_kwargs or "{}"),
                    instructions=(record.instruction or record.task,))
    return make_env(spec, render_backend=render_backend)


def replay_states(env, seed: int, actions: np.ndarray) -> np.ndarray:
    """(T, S) float32: the simulator state before each of ``actions`` (T, 8), from a rebuilt scene
    reset with ``seed``: what the recorder stores as ``sim_state``. No camera renders."""
    u = env.unwrapped
    with deferred_pictures(u):
        env.reset(seed=seed, options={"reconfigure": True})
        states = []
        for a in actions:
            states.append(_state(u))
            env.step(np.asarray(a, dtype=np.float32))
    return np.asarray(states, dtype=np.float32).reshape(len(actions), -1)


def _state(u) -> np.ndarray:
    return u.get_state()[0].cpu().numpy().astype(np.float32)


@dataclass
class RenderedEpisode:
    """``render_episode``'s result: the episode as the recorder would have stored it with every
    frame's pictures, and the first frame whose replayed state left the stored one (``None``: none
    did, every picture is the one the episode's run would have rendered)."""

    episode: RecordedEpisode
    diverged_at: int | None


def render_episode(env, seed: int, sidecar: SidecarData, actions: np.ndarray, success: np.ndarray,
                   cfg: RecorderConfig) -> RenderedEpisode:
    """Every frame of a stored episode rendered again: camera images, fused clouds, depth and
    segmentation, as the recorder stores them with ``pictures="all"``.

    The episode is replayed from its seed and actions and each frame rendered on the way, which
    gives the very pictures its run would have rendered. Should the replay leave the stored states
    (another simulator build), each later frame is rendered from its stored state instead
    (``set_state``), which moves the arm's links by float rounding: a few pixels may differ.

    Args:
        env: ``env_for`` the episode's record.
        seed: the episode seed.
        sidecar: the stored sidecar (its ``sim_state``, one row per frame).
        actions: (T, 8) stored actions; success: (T,) stored ``next.success``.
        cfg: cloud settings (``n_points``); every frame's pictures are rendered whatever its ``pictures``.
    """
    u = env.unwrapped
    every = RecorderConfig(n_points=cfg.n_points, voxel_size=cfg.voxel_size, cameras=cfg.cameras)
    with deferred_pictures(u):  # each frame renders once, when the buffer reads it
        env.reset(seed=seed, options={"reconfigure": True})
        ep, diverged_at = _rendered(env, u, EpisodeBuffer(u, every), sidecar, actions, success)
    ep.frames[F.OBS_POINTCLOUD] = ep.frames[F.OBS_POINTCLOUD].reshape(len(actions), cfg.n_points, 6)
    return RenderedEpisode(ep, diverged_at)


def _rendered(env, u, buf: EpisodeBuffer, sidecar: SidecarData, actions: np.ndarray, success: np.ndarray):
    import torch

    diverged_at = None
    for t in range(sidecar.num_frames):
        if diverged_at is None and not np.array_equal(_state(u), sidecar.sim_state[t]):
            diverged_at = t
        if diverged_at is not None:
            u.set_state(torch.as_tensor(sidecar.sim_state[t][None], device=u.device))
        buf.add_observation(u.get_obs(unflattened=True), actions[t])
        buf.success.append(bool(success[t]))
        if diverged_at is None:
            env.step(np.asarray(actions[t], dtype=np.float32))
    return buf.finish("", "", {}, bool(success[-1]) if len(success) else False, None, None), diverged_at
