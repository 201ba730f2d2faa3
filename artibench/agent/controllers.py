"""Controllers the recorder drives (``envs.recorder.Controller``): the scripted expert and a trained policy.

``record_episode`` calls ``reset(env)`` once, then ``act(t, obs)`` until it returns ``None``; an
optional ``summary()`` becomes the sidecar's plan (its ``phases`` are the steps of the viewer's
plan timeline) and affordance. ArtiBrain (``agent/artibrain.py``) is a third controller of the
same shape.
"""

from __future__ import annotations

import numbers
import time
from collections.abc import Callable

import numpy as np

from artibench.datasets import features as F
from artibench.envs.recorder import RecorderConfig, fuse_pointcloud, ground_ids, robot_state
from artibench.envs.registry import EXPERTS


def oracle_affordance(spec) -> Callable:
    """The scripted expert's affordance (contact point + post-contact trajectory) for the current scene:
    computed from simulator state, it isolates a policy's quality from retrieval and transfer."""
    expert = EXPERTS[spec.expert]()

    def source(env) -> dict:
        expert.reset(env)
        return dict(expert.summary()["affordance"])

    return source


AFFORDANCE_SOURCES: dict[str, Callable] = {"oracle": oracle_affordance}

#: How far past the policy's arm targets the controller commands, from the current joints. The
#: demonstrations' joint targets lead the arm by the PD controller's lag (a median 0.15 rad while it
#: moves), and a trained policy under-predicts that lead: it approaches too slowly and closes the
#: gripper short of the handle. 1.2 ≈ 1 / 0.85 restores the demonstrations' lead (the measurements:
#: docs/BENCHMARKS.md, "Relative actions" and "A lead gain on the arm's targets").
DEFAULT_LEAD_GAIN = 1.2
#: the gains a controller accepts: above 0 (0 would freeze the arm), at most 3 (beyond any measured use)
LEAD_GAIN_RANGE = (0.0, 3.0)


def check_lead_gain(gain: float, field: str) -> float:
    """``gain`` as a float if it is in ``LEAD_GAIN_RANGE`` (low exclusive); else a ``ValueError``
    naming ``field`` (e.g. ``"EvalConfig.lead_gain"``)."""
    low, high = LEAD_GAIN_RANGE
    if isinstance(gain, bool) or not isinstance(gain, numbers.Real) or not low < gain <= high:
        raise ValueError(f"{field} must be in ({low:g}, {high:g}], got {gain!r}")
    return float(gain)


def default_lead_gain(agent: str) -> float:
    """The gain an agent runs at when none is given: ``DEFAULT_LEAD_GAIN`` for the policy alone,
    1.0 for every other agent (ArtiBrain's policy motion has only been measured at 1)."""
    return DEFAULT_LEAD_GAIN if agent == "policy" else 1.0


def lead(action: np.ndarray, joints: np.ndarray, gain: float) -> np.ndarray:
    """``action`` (8,: 7 Panda joint targets + gripper) with its arm targets moved to
    ``joints + gain · (targets − joints)``; the gripper command is left as it is. A new array. A led
    target may pass a joint's limit, where the simulator's limit holds the joint (not clipped: the
    gain was measured so, docs/BENCHMARKS.md "A lead gain on the arm's targets")."""
    out = np.array(action, dtype=np.float32, copy=True)
    arm = np.asarray(joints, dtype=np.float32)[:7]
    out[:7] = arm + gain * (out[:7] - arm)
    return out


class PolicyController:
    """Drives an env with a policy; the ``Controller`` protocol of ``record_episode``.

    Args:
        policy: an ``ArtiDiffusionPolicy`` in eval mode.
        affordance: env → affordance dict, or ``None`` for a policy without affordance conditioning.
        recorder: the cloud settings (the same as the training dataset's, so inputs match).
        max_steps: frames before the controller gives up.
        sampler / num_steps: the denoising schedule of ``predict_action``.
        lead_gain: each executed arm target is ``q + lead_gain · (target − q)`` from the frame's
            joints ``q`` (``DEFAULT_LEAD_GAIN``; 1.0 executes the policy's targets as predicted).
    """

    def __init__(self, policy, affordance: Callable | None, recorder: RecorderConfig, max_steps: int,
                 sampler: str = "ddim", num_steps: int | None = None, name: str = "policy",
                 lead_gain: float = DEFAULT_LEAD_GAIN):
        self.policy, self.affordance_source, self.recorder = policy, affordance, recorder
        self.max_steps, self.sampler, self.num_steps, self.name = max_steps, sampler, num_steps, name
        self.lead_gain = check_lead_gain(lead_gain, "PolicyController.lead_gain")
        self.chunk_ms: list[float] = []  # every chunk this controller predicted, over its episodes
        self._episode_start = 0  # where the current episode's chunks start in ``chunk_ms``
        self.affordance: dict | None = None

    def reset(self, env) -> None:
        self.env, self.ground, self.queue = env, ground_ids(env), []
        self._episode_start = len(self.chunk_ms)
        self.policy.reset()
        self.affordance = None  # an oracle that cannot plan this scene raises: the episode records why
        self.affordance = self.affordance_source(env) if self.affordance_source else None

    def act(self, t: int, obs: dict) -> np.ndarray | None:
        if t >= self.max_steps or (t > 0 and bool(self.env.evaluate()["success"][0])):
            return None  # stop once the task's predicate holds, like ManiSkill's evaluation
        if not self.queue:
            observation = self._observation(obs)
            if self.affordance is not None:
                observation["affordance"] = self.affordance
            start = time.perf_counter()
            self.queue = list(self.policy.predict_action(observation, self.sampler, self.num_steps, seed=t))
            self.chunk_ms.append((time.perf_counter() - start) * 1000)
        elif len(self.queue) < self.policy.config.n_obs_steps:
            # a frame the next chunk's condition holds (the last n_obs_steps - 1 before it): the
            # training windows are consecutive frames; fusing only these saves the other frames' fusion
            self.policy.observe(self._observation(obs))
        action = self.queue.pop(0)
        return action if self.lead_gain == 1.0 else lead(action, robot_state(obs), self.lead_gain)

    def _observation(self, obs: dict) -> dict:
        return {F.OBS_STATE: robot_state(obs),
                F.OBS_POINTCLOUD: fuse_pointcloud(obs, self.env, self.recorder, self.ground)}

    @property
    def episode_chunk_ms(self) -> list[float]:
        """Milliseconds of each chunk predicted in the current episode (a controller drives many)."""
        return self.chunk_ms[self._episode_start:]

    def summary(self) -> dict:
        """The sidecar's plan (one policy step over the whole episode) and the affordance it was given."""
        plan = {"phases": {f"{self.name} ({self.sampler})": 0}, "controller": self.name, "sampler": self.sampler,
                "lead_gain": self.lead_gain, "chunk_ms": [round(x, 2) for x in self.episode_chunk_ms]}
        return {"plan": plan, "affordance": dict(self.affordance or {})}
