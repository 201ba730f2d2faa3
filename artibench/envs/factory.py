"""Build the simulated scene of a task variation."""

from __future__ import annotations

import gymnasium as gym

import artibench.envs.registry  # noqa: F401  (registers the ArtiBench envs)
from artibench.datasets.tasks import TaskSpec
from artibench.envs.tasks.drawer import CAMERA_SIZE, CONTROL_FREQ  # noqa: F401  (re-exported)

#: every texture the recorder stores, rendered in one pass per camera
OBS_MODE = "rgb+depth+segmentation+position"
CONTROL_MODE = "pd_joint_pos"


def make_env(spec: TaskSpec, obs_mode: str = OBS_MODE, **overrides):
    """``gym.make`` the variation's env on the CPU simulator, with its kwargs.

    Args:
        spec: the task variation.
        obs_mode: ManiSkill observation mode (``state_dict`` for fast, image-free runs).
        overrides: extra env kwargs (they win over the spec's).
    """
    kwargs = {**spec.env_kwargs, **overrides}
    return gym.make(spec.env_id, obs_mode=obs_mode, control_mode=CONTROL_MODE,
                    sim_backend="cpu", render_backend="cpu", **kwargs)
