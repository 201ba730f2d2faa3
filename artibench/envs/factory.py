"""Build the simulated scene of a task variation."""

from __future__ import annotations

import gc

import gymnasium as gym
import sapien
from mani_skill.render.utils import can_render

import artibench.envs.registry  # noqa: F401  (registers the ArtiBench envs)
from artibench.datasets.tasks import TaskSpec
from artibench.envs.tasks.articulated import CAMERA_SIZE, CONTROL_FREQ  # noqa: F401  (re-exported)

#: every texture the recorder stores, rendered in one pass per camera
OBS_MODE = "rgb+depth+segmentation+position"
CONTROL_MODE = "pd_joint_pos"

#: one idle render system per render device, held for the life of the process (see ``keep_renderer_warm``)
_WARM: dict[str, sapien.render.RenderSystem] = {}

#: ``--render-backend`` → ManiSkill's render backend. ``cpu``: SAPIEN's Vulkan renderer on the CPU
#: (Mesa's lavapipe, every machine; the default, so a dataset's pictures do not depend on the host's
#: GPU). ``gpu``: the same renderer and shaders on the CUDA GPU's Vulkan driver. Physics runs on the
#: CPU either way (``physx_cpu``): the pictures are the only thing that moves.
RENDER_BACKENDS = {"cpu": "sapien_cpu", "gpu": "sapien_cuda"}
DEFAULT_RENDER_BACKEND = "cpu"


def check_render_backend(name: str, field: str = "render_backend") -> str:
    """``name`` if it is a render backend this machine has; else ValueError naming ``field``.

    ``gpu`` is checked by asking SAPIEN for its CUDA render device, before any scene is built: asked
    for one that is missing, ManiSkill falls back to the CPU with a warning, and a run meant for the
    GPU would go on rendering on the CPU, which the user asked not to.
    """
    if name not in RENDER_BACKENDS:
        raise ValueError(f"{field} {name!r} is not one of {' | '.join(RENDER_BACKENDS)}")
    if RENDER_BACKENDS[name] == "sapien_cuda":
        try:
            sapien.Device("cuda")
        except RuntimeError as exc:
            raise ValueError(f"{field} {name!r} needs a CUDA GPU that SAPIEN can render on (a Vulkan driver for "
                             f"it); SAPIEN found none: {exc}. Use 'cpu'") from None
    return name


def make_env(spec: TaskSpec, obs_mode: str = OBS_MODE, render_backend: str = DEFAULT_RENDER_BACKEND, **overrides):
    """``gym.make`` the variation's env on the CPU simulator, with its kwargs.

    Args:
        spec: the task variation.
        obs_mode: ManiSkill observation mode (``state_dict`` for fast, image-free runs).
        render_backend: a key of ``RENDER_BACKENDS`` (checked by ``check_render_backend``).
        overrides: extra env kwargs (they win over the spec's).

    Raises:
        ValueError: an unknown render backend, or ``gpu`` on a machine without one.
    """
    backend = RENDER_BACKENDS[check_render_backend(render_backend)]
    freeze_startup_objects()
    kwargs = {**spec.env_kwargs, **overrides}
    env = gym.make(spec.env_id, obs_mode=obs_mode, control_mode=CONTROL_MODE,
                   sim_backend="cpu", render_backend=backend, **kwargs)
    if env.unwrapped.backend.render_backend != backend:  # ManiSkill's silent fallback, had the check missed it
        env.close()
        raise ValueError(f"render_backend {render_backend!r}: ManiSkill built the scene on "
                         f"{env.unwrapped.backend.render_backend!r} instead of {backend!r}")
    keep_renderer_warm(env.unwrapped.backend.render_device)
    return env


def episode_budget(spec: TaskSpec, max_steps: int | None = None) -> int:
    """The frames an episode of ``spec`` may take: ``max_steps`` when given, else its env's
    ``max_episode_steps`` in ManiSkill's registry (200 for a part's motion, 800 for a chain)."""
    from mani_skill.utils.registration import REGISTERED_ENVS

    return int(max_steps) if max_steps is not None else int(REGISTERED_ENVS[spec.env_id].max_episode_steps)


_FROZEN: list[bool] = []


def freeze_startup_objects() -> None:
    """Exempt what is alive before the process's first scene (modules, a loaded policy) from the
    cyclic garbage collector, once per process.

    Why: every episode starts from a rebuilt scene (``recorder._record``), and ManiSkill ends the old
    one with ``gc.collect()``, which walks every object alive, and once torch and LeRobot are
    imported those are most of a rebuild's cost (docs/BENCHMARKS.md, "Pictures where the agent
    looks"). Frozen objects are still freed when their last reference goes; only a cycle that was
    already garbage at the freeze stays.
    """
    if not _FROZEN:
        gc.collect()  # what is garbage now is freed, not frozen
        gc.freeze()
        _FROZEN.append(True)


def renderer_of(env) -> str:
    """The ManiSkill render backend ``env`` renders with (``sapien_cpu`` | ``sapien_cuda``): what a
    sidecar records of where its pictures came from."""
    return str(env.unwrapped.backend.render_backend)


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
