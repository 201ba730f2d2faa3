"""Open-loop fit of a trained policy: how far its first action chunk is from the demonstration's.

    python bench/policy_fit.py --home H --checkpoint RUN [RUN ...] [--dataset quickstart/open_drawer] [--every 97]

For every ``--every``-th training sample, samples one chunk (DDIM, seed 0) from the stored
observation and affordance and prints, over the executed ``n_action_steps``, the mean absolute
joint-target error (radians, 7 arm joints) and the distance between the hand poses the executed
and the demonstrated targets put the hand in (cm, by forward kinematics). For a hand-space policy
(``action_space="tcp"``) the executed targets are its chunk after inverse kinematics, as in a rollout;
for relative actions (``"delta"``) its offsets added to the current joints.
A policy that cannot reproduce its own training frames open-loop will not succeed closed-loop; this
separates "does not fit" from "does not generalise".
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from artibench.datasets import features as F
from artibench.datasets.root import DataRoot
from artibench.models.checkpoint import load_policy, resolve_checkpoint
from artibench.models.policy_dataset import PolicyDataset
from artibench.models.relative_actions import to_absolute
from artibench.models.tcp_actions import kinematics

INPUTS = (F.OBS_STATE, F.OBS_POINTCLOUD, F.AFFORDANCE_CONTACT, F.AFFORDANCE_TRAJECTORY)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--checkpoint", nargs="+", required=True)
    ap.add_argument("--dataset", default="quickstart/open_drawer")
    ap.add_argument("--every", type=int, default=97)
    args = ap.parse_args()
    torch.set_num_threads(1)
    root = DataRoot(args.home)
    for ck in args.checkpoint:
        policy = load_policy(ck)
        cfg = policy.config
        data = PolicyDataset(root.dataset_path(args.dataset), args.home, cfg)
        errs, hand = [], []
        kin = kinematics()
        for t in range(0, len(data), args.every):
            item = data[t]
            batch = {k: v[None] for k, v in item.items() if k in INPUTS}
            chunk = policy.sample_actions(batch, generator=torch.Generator().manual_seed(0))[0].numpy()
            start = cfg.n_obs_steps - 1
            sl = slice(start, start + cfg.n_action_steps)
            state = item[F.OBS_STATE][-1].numpy()
            demo = item[F.ACTION][sl].numpy()
            contact = item[F.AFFORDANCE_CONTACT].numpy() if cfg.use_affordance else np.zeros(3)
            done = policy.joint_targets(chunk[sl], state, contact)
            if cfg.action_space == "tcp":
                demo = demo[:, 10:17]
            elif cfg.action_space == "delta":
                demo = to_absolute(demo, state)
            errs.append(np.abs(done[:, :7] - demo[:, :7]).mean())
            fingers = np.tile(state[7:9], (len(demo), 1))
            a, b = (kin.fk(np.concatenate([q[:, :7], fingers], axis=1))[:, :3, 3] for q in (done, demo))
            hand.append(np.linalg.norm(a - b, axis=1).mean() * 100)
        print(f"{resolve_checkpoint(ck)}: mean |joint error| {np.mean(errs):.4f} rad,"
              f" p90 {np.percentile(errs, 90):.4f}; hand {np.mean(hand):.2f} cm, p90 {np.percentile(hand, 90):.2f}"
              f" over {len(errs)} training samples")


if __name__ == "__main__":
    main()
