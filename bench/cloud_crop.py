"""What a ``crop_radius`` keeps of the clouds a policy sees: object points, and distractor points.

    python bench/cloud_crop.py [--levels L0] [--split test] [--episodes 4] [--radii 0.15 0.2 0.25 0.3]
                               [--only 'open_*'] [--n-points 256]

For the first ``--episodes`` manifest seeds of every matching variation it resets the scene,
fuses the cloud the policy would be given at its first frame (the recorder's settings) and the
oracle affordance (the scripted expert's contact point and trajectory), and prints per radius:
the points within the radius of the contact point or a trajectory waypoint (what
``processor.crop_points`` keeps; the policy reads the first ``--n-points`` of them), and how many
of those lie on a distractor box (inside its box grown by 1 cm). The last column is the distance
from the nearest distractor box to the crop's centres, the radius below which no distractor
point is kept. Nothing is stored. About 3 s per scene here.
"""

from __future__ import annotations

import argparse
import fnmatch

import numpy as np
import torch

from artibench.agent.controllers import oracle_affordance
from artibench.datasets.splits import build_manifest
from artibench.datasets.suite import load_suite
from artibench.envs.factory import make_env
from artibench.envs.recorder import RecorderConfig, fuse_pointcloud, ground_ids
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for
from artibench.models.artidiffusion.processor import affordance_arrays, crop_centers

#: a point this close to a distractor box (m) counts as the box's
BOX_MARGIN = 0.01


def box_distance(points: np.ndarray, center: np.ndarray, half: np.ndarray) -> np.ndarray:
    """(N, 3) points → (N,) distance to an axis-aligned box (0 inside)."""
    return np.linalg.norm(np.maximum(np.abs(points - center) - half, 0.0), axis=-1)


def scene(spec, seed: int, recorder: RecorderConfig, traj_len: int):
    """One reset scene → (cloud xyz (M, 3), crop centres (L+1, 3), [(box centre, half size)])."""
    env = make_env(spec)
    try:
        obs, _ = env.reset(seed=seed)
        u = env.unwrapped  # what record_episode hands the recorder and the controller
        cloud = fuse_pointcloud(obs, u, recorder, ground_ids(u))[:, :3]
        contact, traj = affordance_arrays(oracle_affordance(spec)(u), traj_len)
        centers = crop_centers(torch.from_numpy(contact), torch.from_numpy(traj)).numpy()
        boxes = [(actor.pose.p[0].numpy(), np.asarray(half)) for actor, half in u.distractors]
        return cloud, centers, boxes
    finally:
        env.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="artibench-s")
    ap.add_argument("--levels", nargs="*", default=["L0"])
    ap.add_argument("--split", default="test", choices=["train", "test"])
    ap.add_argument("--episodes", type=int, default=4, help="manifest seeds per variation")
    ap.add_argument("--only", nargs="*", default=["*"], help="variation patterns (fnmatch)")
    ap.add_argument("--radii", type=float, nargs="*", default=[0.15, 0.2, 0.25, 0.3])
    ap.add_argument("--n-points", type=int, default=256, help="the model's n_points")
    ap.add_argument("--traj-len", type=int, default=16, help="the model's traj_len")
    args = ap.parse_args()

    suite, recorder = load_suite(args.suite), RecorderConfig()
    rows = [r for r in build_manifest(suite, 0).rows_of(args.split)
            if r.level in args.levels and any(fnmatch.fnmatch(r.variation, p) for p in args.only)]
    by_var: dict[str, list[int]] = {}
    for r in rows:
        by_var.setdefault(r.variation, []).append(r.episode_seed)
    head = " ".join(f"{f'r={r:.2f} kept/dis':>16s}" for r in args.radii)
    print(f"{args.split} {args.levels}, {args.episodes} seeds per variation; cloud {recorder.n_points} points")
    print(f"{'variation':34s} {'seed':>10s} {head}  box gap (m)")
    kept: dict[float, list[int]] = {r: [] for r in args.radii}
    dis: dict[float, list[int]] = {r: [] for r in args.radii}
    for vid, seeds in sorted(by_var.items()):
        try:
            spec = task_spec_for(suite, suite.variations[vid])
        except UnsupportedVariation:
            continue
        for seed in seeds[: args.episodes]:
            cloud, centers, boxes = scene(spec, seed, recorder, args.traj_len)
            near = np.linalg.norm(cloud[:, None] - centers[None], axis=-1).min(axis=1)  # (M,)
            on_box = np.zeros(len(cloud), dtype=bool)
            gap = np.inf
            for c, half in boxes:
                on_box |= box_distance(cloud, c, half) <= BOX_MARGIN
                gap = min(gap, float(box_distance(centers, c, half).min()))
            cells = []
            for r in args.radii:
                k, d = int((near <= r).sum()), int(((near <= r) & on_box).sum())
                kept[r].append(k)
                dis[r].append(d)
                cells.append(f"{f'{k}/{d}':>16s}")
            print(f"{vid:34s} {seed:>10d} {' '.join(cells)}  {gap:.3f}", flush=True)
    if not kept[args.radii[0]]:
        raise SystemExit(f"no supported variation of {args.levels} matches {args.only}")
    for r in args.radii:
        k = np.asarray(kept[r])
        print(f"r={r:.2f}: points kept min {k.min()}, median {int(np.median(k))}; scenes under --n-points "
              f"{int((k < args.n_points).sum())}/{len(k)}; with a distractor point kept "
              f"{int((np.asarray(dis[r]) > 0).sum())}/{len(k)}")


if __name__ == "__main__":
    main()
