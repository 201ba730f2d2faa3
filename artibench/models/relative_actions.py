"""Relative actions: a chunk's joint targets as offsets from the arm's joints when it was predicted.

With ``ArtiDiffusionConfig.action_space == "delta"`` the policy predicts, for every step ``k`` of a
chunk taken at frame ``t``, ``a[t+k][:7] − q[t][:7]`` for the seven arm joints and the gripper target
as stored: the same (8,) width as the dataset's actions. The stored action stream and the
``pd_joint_pos`` controller are unchanged; the offsets are added back at inference.

Why: while the arm moves, the stored targets lead it by a median 0.15 rad (norm over the seven
joints, p90 0.22; the PD controller's lag, 2.5 frames of motion; measured over the 14 346 moving
frames of ArtiBench-S's 180-demo training split), and min/max normalisation of absolute
targets spreads each joint's whole workspace (several radians) over [−1, 1]. The suite policy of
run ``ad-tcp`` under-predicted that lead on its own training frames (its first executed target's
lead projected on the demonstrated one: median 0.80; docs/BENCHMARKS.md), and a lead too short on
every chunk is an approach too slow. Offsets from the current joints span only the motion of
one chunk, so the same normalised error is several times fewer radians. This is the relative
action representation of Chi et al., "Universal Manipulation Interface" (2024).

Measured on that split (docs/BENCHMARKS.md, "Relative actions"): the first step's lead ratio is
0.89 against the joint-space policy's 0.85, and the openings on the demos' own scenes are 4/12
against its 5/12, so the option is off by default.

Written here: LeRobot's dataset returns absolute windows and its normalisation is per stored
column, while these offsets depend on the window's current frame.
"""

from __future__ import annotations

import numpy as np

ARM = slice(0, 7)  # the arm's joints, in observation.state and in the action alike


def window_offsets(n_obs_steps: int, horizon: int) -> range:
    """Frame offsets, from the current frame, of a chunk's actions (LeRobot's action window)."""
    return range(1 - n_obs_steps, horizon - n_obs_steps + 1)


def to_relative(action: np.ndarray, current_state: np.ndarray) -> np.ndarray:
    """(H, Da) absolute actions of one window → relative; ``current_state`` (Ds,) is the window's
    current frame (the last observation step). Returns a new array."""
    out = np.array(action, dtype=np.float32, copy=True)
    out[:, ARM] -= np.asarray(current_state, dtype=np.float32)[ARM]
    return out


def to_absolute(chunk: np.ndarray, current_state: np.ndarray, arm_limits: np.ndarray | None = None) -> np.ndarray:
    """(n, Da) relative actions → the joint targets + gripper the controller takes, float32.

    ``arm_limits`` (7, 2), when given, holds a target past a joint's limit at the limit: an offset
    within the training range can still carry a joint that starts near its limit past it.
    """
    out = np.array(chunk, dtype=np.float32, copy=True)
    out[:, ARM] += np.asarray(current_state, dtype=np.float32)[ARM]
    if arm_limits is not None:
        out[:, ARM] = np.clip(out[:, ARM], arm_limits[:, 0], arm_limits[:, 1])
    return out


def relative_range(state: np.ndarray, action: np.ndarray, episode: np.ndarray, kept: np.ndarray,
                   n_obs_steps: int, horizon: int) -> tuple[np.ndarray, np.ndarray]:
    """Min and max, per action dim, of every relative action a training window can hold.

    Args:
        state, action: (N, Ds), (N, Da) every row of the table, in table order (episodes contiguous).
        episode: (N,) each row's episode index.
        kept: (N,) bool, the rows of the episodes trained on (windows start only there).
        n_obs_steps, horizon: the model's windows.
    Windows past an episode's ends repeat its first or last action, as LeRobot's padding does.
    """
    n = len(episode)
    change = np.flatnonzero(np.diff(episode)) + 1
    starts, ends = np.r_[0, change], np.r_[change, n]
    length = ends - starts
    first = np.repeat(starts, length)  # each row's episode's first and last row
    last = np.repeat(ends - 1, length)
    rows = np.flatnonzero(kept)
    lo = np.full(action.shape[1], np.inf)
    hi = np.full(action.shape[1], -np.inf)
    for k in window_offsets(n_obs_steps, horizon):
        idx = np.clip(rows + k, first[rows], last[rows])
        rel = np.asarray(action[idx], dtype=np.float64)
        rel[:, ARM] -= state[rows][:, ARM]
        lo, hi = np.minimum(lo, rel.min(axis=0)), np.maximum(hi, rel.max(axis=0))
    return lo, hi
