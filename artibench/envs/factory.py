"""Build the simulated scene of a task variation."""

from __future__ import annotations

import gymnasium as gym
import sapien
from mani_skill.render.utils import can_render

import artibench.envs.registry  # noqa: F401  (registers the ArtiBench envs)
from artibench.datasets.tasks import TaskSpec
from artibench.envs.tasks.drawer import CAMERA_SIZE, CONTROL_FREQ  # noqa: F401  (re-exported)

#: every texture the recorder stores, rendered in one pass per camera
OBS_MODE = "rgb+depth+segmentation+position"
CONTROL_MODE = "pd_joint_pos"

#: one idle render system per render device, held for the life of the process (see ``keep_renderer_warm``)
_WARM: dict[str, sapien.render.RenderSystem] = {}


def make_env(spec: TaskSpec, obs_mode: str = OBS_MODE, **overrides):
    """``gym.make`` the variation's env on the CPU simulator, with its kwargs.

    Args:
        spec: the task variation.
        obs_mode: ManiSkill observation mode (``state_dict`` for fast, image-free runs).
        overrides: extra env kwargs (they win over the spec's).
    """
    kwargs = {**spec.env_kwargs, **overrides}
    env = gym.make(spec.env_id, obs_mode=obs_mode, control_mode=CONTROL_MODE,
                   sim_backend="cpu", render_backend="cpu", **kwargs)
    keep_renderer_warm(env.unwrapped.backend.render_device)
    return env


def keep_renderer_warm(device) -> None:
    """Hold an idle ``RenderSystem`` on ``device`` so that SAPIEN's renderer outlives every scene.

    Why: when the last scene on a device is freed, SAPIEN tears its renderer down, and the next
    scene's first picture builds it again, compiling the camera shaders (on lavapipe, the CPU
    rasteriser, ~6.5 s). Generation and evaluation close one variation's scene before building the
    next, so each new variation paid that: 12 of them 91 s of a 7.5-minute run
    (``bench/generation_profile.py``, "scene builds"); with the renderer held, a scene builds in
    ~0.5 s (``bench/scene_builds.py``). Pictures are unchanged (the renderer is the same, only not
    rebuilt). ``None`` (no render device) does nothing.
    """
    if device is not None and str(device) not in _WARM and can_render(device):
        _WARM[str(device)] = sapien.render.RenderSystem(device)
