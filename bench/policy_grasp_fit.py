"""Open-loop precision at the grasp: where a policy's targets put the hand when its demo closes the gripper.

    python bench/policy_grasp_fit.py --home H --checkpoint RUN [RUN ...] [--dataset artibench-s/train]
                                     [--only 'open_*'] [--offsets 8 4 1] [--sampler ddim|ddpm] [--num-steps K]

``bench/policy_fit.py`` averages the fit over every training frame, most of them free-space motion
that tolerates centimetres. An opening succeeds or fails in the frames around the grasp, where the
fingers must close round a handle. For every stored demo whose gripper closes (the variations
matching ``--only``), this takes the windows that start ``k`` frames before the demo's first
closing action, for each ``k`` in ``--offsets``, samples one chunk from the stored observation and
affordance (seed 0), and prints, per ``k``:

- ``target``: the distance between where the policy's target at chunk step ``k`` puts the hand and
  where the demo's target does (cm, forward kinematics of the Panda from the frame's state), its
  median and 90th percentile, and the mean of that offset along world x, y, z (a bias shows there);
- ``close step``: the chunk step at which the policy's gripper target first goes below zero
  (the demo's is ``k``), its median, and how many chunks do not close at all.

It reads only the dataset and the checkpoint; nothing is written. One checkpoint takes about 15 s
on the ArtiBench-S training split (90 opening demos, three offsets, one core).
"""

from __future__ import annotations

import argparse
import fnmatch
from pathlib import Path

import numpy as np
import torch

from artibench.datasets import features as F
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_affordance
from artibench.models.checkpoint import load_policy, resolve_checkpoint
from artibench.models.policy_dataset import PolicyDataset
from artibench.models.tcp_actions import joint_to_tcp

INPUTS = (F.OBS_STATE, F.OBS_POINTCLOUD, F.AFFORDANCE_CONTACT, F.AFFORDANCE_TRAJECTORY)


def stored_actions(data: PolicyDataset) -> np.ndarray:
    """(rows, 8) the table's stored joint targets + gripper (not a hand-space or relative conversion)."""
    return np.stack(data.lerobot.hf_dataset.data.column(F.ACTION).to_numpy(zero_copy_only=False))


def grasp_frames(data: PolicyDataset, stored: np.ndarray, only: list[str]) -> list[tuple[str, int, np.ndarray]]:
    """(variation, episode index, the episode's table rows) up to and including its first closing
    action, for every kept demo of a variation matching ``only`` whose gripper closes."""
    episode = np.asarray(data.lerobot.hf_dataset.data.column("episode_index").to_numpy())
    gripper = stored[:, 7]
    out = []
    for r in sorted(data.records, key=lambda r: r.episode_index):
        if not any(fnmatch.fnmatch(r.variation, p) for p in only):
            continue
        rows = np.flatnonzero(episode == r.episode_index)
        closing = np.flatnonzero(gripper[rows] < 0)
        if len(closing):
            out.append((r.variation, r.episode_index, rows[: closing[0] + 1]))
    return out


def measure(policy, data: PolicyDataset, stored: np.ndarray, frames, offsets: list[int], sampler: str,
            num_steps: int | None, contacts: dict[int, np.ndarray]) -> dict[int, np.ndarray]:
    """offset k → (N, 5) rows of: target distance (m), offset x, y, z (m), the policy's close step (-1: none)."""
    cfg = policy.config
    out: dict[int, list] = {k: [] for k in offsets}
    for _variation, ep, rows in frames:
        contact = contacts[ep]
        for k in offsets:
            if len(rows) <= k:
                continue
            row = int(rows[-1 - k])  # the window whose step k is the demo's first closing action
            item = data[row]
            batch = {key: v[None] for key, v in item.items() if key in INPUTS}
            chunk = policy.sample_actions(batch, sampler, num_steps,
                                          generator=torch.Generator().manual_seed(0))[0].numpy()
            state = item[F.OBS_STATE][-1].numpy()
            start = cfg.n_obs_steps - 1  # chunk step 0 is the window's current frame
            done = policy.joint_targets(chunk[start:], state, contact if cfg.use_affordance else np.zeros(3))
            demo = stored[row: row + k + 1]
            both = np.stack([done[k], demo[k]])
            hand = joint_to_tcp(np.tile(state, (2, 1)), both, np.zeros((2, 3)))[:, :3]
            closes = np.flatnonzero(done[:, 7] < 0)
            out[k].append([np.linalg.norm(hand[0] - hand[1]), *(hand[0] - hand[1]),
                           closes[0] if len(closes) else -1])
    return {k: np.asarray(v, dtype=float) for k, v in out.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--checkpoint", nargs="+", required=True)
    ap.add_argument("--dataset", default="artibench-s/train")
    ap.add_argument("--only", nargs="*", default=["open_*"], help="variation patterns (fnmatch)")
    ap.add_argument("--offsets", nargs="+", type=int, default=[8, 4, 1],
                    help="frames between the window's start and the demo's first closing action")
    ap.add_argument("--sampler", default="ddim", choices=["ddim", "ddpm"])
    ap.add_argument("--num-steps", type=int, default=None, help="denoising steps (default: the model's)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    root = DataRoot(args.home)
    for ck in args.checkpoint:
        policy = load_policy(ck)
        if max(args.offsets) >= policy.config.horizon - policy.config.n_obs_steps + 1:
            raise SystemExit(f"--offsets {args.offsets}: the largest must be below the chunk's "
                             f"{policy.config.horizon - policy.config.n_obs_steps + 1} steps")
        data = PolicyDataset(root.dataset_path(args.dataset), args.home, policy.config)
        stored = stored_actions(data)
        frames = grasp_frames(data, stored, args.only)
        if not frames:
            raise SystemExit(f"{args.dataset}: no kept demo of {args.only} closes its gripper")
        wanted = {ep for _v, ep, _rows in frames}
        contacts = {r.episode_index: np.asarray(read_affordance(args.home / r.sidecar_path)["contact_point"],
                                                dtype=np.float32) for r in data.records if r.episode_index in wanted}
        result = measure(policy, data, stored, frames, args.offsets, args.sampler, args.num_steps, contacts)
        print(f"{resolve_checkpoint(ck)} ({args.sampler}), {len(frames)} demos of {args.only}:")
        for k, a in result.items():
            never = int((a[:, 4] < 0).sum())
            closing = a[a[:, 4] >= 0, 4]
            print(f"  k={k}: target {np.median(a[:, 0]) * 100:.1f} cm (p90 {np.percentile(a[:, 0], 90) * 100:.1f}),"
                  f" mean offset x {a[:, 1].mean() * 100:+.1f} y {a[:, 2].mean() * 100:+.1f}"
                  f" z {a[:, 3].mean() * 100:+.1f} cm; close step median"
                  f" {np.median(closing) if len(closing) else float('nan'):.0f} (the demo's {k}), never {never}")


if __name__ == "__main__":
    main()
