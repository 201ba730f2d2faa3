"""Do a dataset's demonstrations of each variation agree in joint space? One row per variation.

    python bench/dataset_modes.py --home H [--dataset artibench-s/train] [--at 0.66]

Reads the stored dataset with the stock ``LeRobotDataset`` and takes each episode's action (the
7 Panda joint targets) at fraction ``--at`` of its length — for the scripted experts, while the
hand holds the part. Per variation: the number of demos, joints 5 and 7 (indices 4, 6) as ranges,
and the widest empty gap between the sorted values of any joint. Demos of one task split between
two wrist postures leave a gap of ≥ 1.5 rad, which a joint-space policy averages into neither
(docs/BENCHMARKS.md, "One wrist mode per task"); demos in one posture leave well under 1 rad.
"""

from __future__ import annotations

import argparse
import collections
from pathlib import Path

import numpy as np

from artibench.datasets.features import ACTION, VARIATION
from artibench.datasets.lerobot_io import load_dataset
from artibench.datasets.root import REPO_ORG, DataRoot


def largest_gap(values: np.ndarray) -> float:
    """The widest empty interval between the sorted values of any column of ``values`` (N, J)."""
    if len(values) < 2:
        return 0.0
    return float(max(np.diff(np.sort(values[:, j])).max() for j in range(values.shape[1])))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--home", type=Path, required=True)
    ap.add_argument("--dataset", default="artibench-s/train")
    ap.add_argument("--at", type=float, default=0.66, help="where in each episode to read the action (0–1)")
    args = ap.parse_args()
    if not 0 <= args.at <= 1:
        raise SystemExit(f"--at must be in [0, 1], got {args.at}")
    root = DataRoot(args.home)
    path = root.dataset_path(args.dataset)
    if not path.exists():
        raise SystemExit(f"no dataset {args.dataset!r} under {args.home} (looked for {path})")
    repo_id = f"{REPO_ORG}/{args.dataset.replace('/', '__')}"
    table = load_dataset(path, repo_id).hf_dataset.select_columns([ACTION, VARIATION, "episode_index"])
    episodes = np.asarray(table["episode_index"])
    actions = np.stack([np.asarray(a) for a in table[ACTION]])
    variations = np.asarray(table[VARIATION])
    per_var: dict[str, list[np.ndarray]] = collections.defaultdict(list)
    for ep in np.unique(episodes):
        rows = np.nonzero(episodes == ep)[0]
        row = rows[min(len(rows) - 1, int(round(args.at * (len(rows) - 1))))]
        per_var[str(variations[row])].append(actions[row, :7])
    print(f"\n{args.dataset}: {len(np.unique(episodes))} episodes, action at {args.at:.2f} of each\n")
    print("| variation | demos | joint 5 (rad) | joint 7 (rad) | widest gap (rad) |\n|---|---|---|---|---|")
    for vid in sorted(per_var):
        q = np.array(per_var[vid])
        print(f"| {vid} | {len(q)} | {q[:, 4].min():+.1f}..{q[:, 4].max():+.1f} | "
              f"{q[:, 6].min():+.1f}..{q[:, 6].max():+.1f} | {largest_gap(q):.2f} |")


if __name__ == "__main__":
    main()
