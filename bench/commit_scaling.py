"""Committing a split: LeRobot's aggregation of N one-episode datasets, in one call and in groups.

    python bench/commit_scaling.py [--episodes 25 50 100 200] [--groups 0 8]

Generates one real quickstart episode (1024-point clouds, both 128×128 cameras), copies its
single-episode LeRobot dataset N times (the shape of what ``DatasetStore.commit`` merges: one
finalized dataset per staged episode) and times ``lerobot_io.aggregate`` over the N copies, for
each group size (0: one ``aggregate_datasets`` call over all N, LeRobot's own way; k: k at a time,
then the groups, the project's default ``GROUP``). Each merged dataset is opened with the stock
``LeRobotDataset`` and its episode and frame counts are checked.
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

from artibench.datasets.lerobot_io import aggregate, load_dataset
from artibench.datasets.root import DataRoot
from artibench.pipelines.generate import GenerateConfig, generate

REPO = "artibench/quickstart__open_drawer"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, nargs="+", default=[25, 50, 100, 200])
    ap.add_argument("--groups", type=int, nargs="+", default=[0, 8])
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        home = Path(tmp) / "home"
        generate(GenerateConfig(episodes=1, home=home, progress=False))
        one = DataRoot(home).dataset_path("quickstart/open_drawer").resolve()
        frames = load_dataset(one, REPO).num_frames
        copies = []
        for i in range(max(args.episodes)):
            copies.append(Path(tmp) / f"ep{i:04d}")
            shutil.copytree(one, copies[-1], ignore=shutil.ignore_patterns("sidecars", "manifest*", "artibench*"))
        size = sum(f.stat().st_size for f in copies[0].rglob("*") if f.is_file())
        print(f"one episode: {frames} frames, {size / 1e6:.1f} MB")
        print(f"{'episodes':>9} {'group':>6} {'seconds':>9} {'s/episode':>10}")
        for n in args.episodes:
            for g in args.groups:
                dest = Path(tmp) / f"merged-{n}-{g}"
                t = time.perf_counter()
                aggregate(copies[:n], dest, REPO, group=g or n + 1)
                dt = time.perf_counter() - t
                ds = load_dataset(dest, REPO)
                assert (ds.num_episodes, ds.num_frames) == (n, n * frames), (ds.num_episodes, ds.num_frames)
                print(f"{n:9d} {g or 'all':>6} {dt:9.1f} {dt / n:10.2f}", flush=True)
                shutil.rmtree(dest)


if __name__ == "__main__":
    main()
