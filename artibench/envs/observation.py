"""Observations whose pictures are rendered only when a controller reads them.

An episode's cameras cost most of its simulation (two 128² cameras ≈ 35 ms a frame on lavapipe,
physics ≈ 1 ms), yet a policy looks at one frame of each action chunk and a keyframe motion at its
plan points. Inside ``deferred_pictures(env)`` the env's ``get_obs`` (what ``reset`` and ``step``
return, and what a controller may call) gives a ``LazyObservation``: the robot's state at once, the
cameras (``sensor_data``, ``sensor_param``) rendered on first access. A picture depends only on the
simulator state, so a rendered picture is the very one an eager observation of that frame holds;
reading it after the state has changed raises ``StaleObservation`` instead of showing a newer one.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Mapping

import torch

#: the keys of ManiSkill's observation with sensor data (``BaseEnv._get_obs_with_sensor_data``)
STATE_KEYS = ("agent", "extra")
PICTURE_KEYS = ("sensor_param", "sensor_data")


class StaleObservation(RuntimeError):
    """A deferred observation's pictures were read after the simulator moved on."""


class PictureLog:
    """The frames (``env.elapsed_steps`` at render time) whose pictures were rendered."""

    def __init__(self) -> None:
        self.frames: set[int] = set()


class LazyObservation(Mapping):
    """One frame's observation; ``sensor_data`` and ``sensor_param`` are rendered on first access."""

    def __init__(self, env, info: dict | None, log: PictureLog):
        info = env.get_info() if info is None else info
        self._env, self._log = env, log
        self._state = env.get_state()  # what the pictures must show
        self._data = {"agent": env._get_obs_agent(), "extra": env._get_obs_extra(info)}

    @property
    def rendered(self) -> bool:
        return "sensor_data" in self._data

    def __getitem__(self, key: str):
        if key in PICTURE_KEYS and key not in self._data:
            self._render()
        return self._data[key]

    def __iter__(self) -> Iterator[str]:
        return iter(STATE_KEYS + PICTURE_KEYS)

    def __len__(self) -> int:
        return len(STATE_KEYS) + len(PICTURE_KEYS)

    def _render(self) -> None:
        env = self._env
        if not torch.equal(env.get_state(), self._state):
            raise StaleObservation("the pictures of an earlier frame were read after the simulator moved on; "
                                   "read obs['sensor_data'] in the act() call that received obs")
        self._data["sensor_param"] = env.get_sensor_params()
        self._data["sensor_data"] = env._get_obs_sensor_data()
        self._log.frames.add(int(env.elapsed_steps[0]) if torch.is_tensor(env.elapsed_steps) else
                             int(env.elapsed_steps))


@contextlib.contextmanager
def deferred_pictures(env):
    """Within the block, ``env`` (a ManiSkill env, unwrapped) returns ``LazyObservation``s from
    ``get_obs``, hence from ``reset`` and ``step``; yields the ``PictureLog`` of rendered frames.

    The env must be in a visual observation mode, so that a rendered observation holds what an
    eager one would (the same textures)."""
    if not env.obs_mode_struct.visual.rgb:
        raise ValueError(f"deferred_pictures needs a visual obs_mode, the env has {env.obs_mode!r}")
    log = PictureLog()

    def get_obs(info: dict | None = None, unflattened: bool = False):
        return LazyObservation(env, info, log)

    env.get_obs = get_obs  # an instance attribute: shadows BaseEnv.get_obs for this env only
    try:
        yield log
    finally:
        del env.get_obs
