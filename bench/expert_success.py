"""Success rate of the scripted drawer expert over many seeds (state-only simulation: fast).

    python bench/expert_success.py [--seeds 50] [--drawer 0]

Prints the rate, the failure reasons and the mean episode length; the figure recorded in
docs/BENCHMARKS.md comes from this script.
"""

from __future__ import annotations

import argparse
import collections
import time

import numpy as np
from tqdm import tqdm

from artibench.datasets.tasks import get_task
from artibench.envs.experts.runner import run_expert
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--drawer", type=int, default=0, help="drawer index, 0 = top")
    ap.add_argument("--expert", default=None, help="expert id (default: the open_drawer task's, e.g. drawer_ik@2)")
    args = ap.parse_args()
    spec = get_task("open_drawer")
    env = make_env(spec, obs_mode="state_dict", drawer_index=args.drawer)
    expert_id = args.expert or spec.expert
    print(f"expert {expert_id}")
    expert, reasons, lengths, opened = EXPERTS[expert_id](), collections.Counter(), [], []
    start = time.time()
    for seed in tqdm(range(args.seeds), desc=f"expert drawer {args.drawer}"):
        run = run_expert(env, expert, seed)
        if run.failure_reason:
            reasons[run.failure_reason] += 1
        if run.steps:
            lengths.append(run.steps)
            opened.append(run.open_fraction)
    env.close()
    wins = args.seeds - sum(reasons.values())
    print(f"drawer {args.drawer}: success {wins}/{args.seeds} = {100 * wins / args.seeds:.1f} %")
    print(f"  failures: {dict(reasons) or 'none'}")
    print(f"  episode length: mean {np.mean(lengths):.1f} steps (min {min(lengths)}, max {max(lengths)})")
    print(f"  final open fraction: mean {np.mean(opened):.3f}, min {min(opened):.3f}")
    print(f"  wall time: {time.time() - start:.1f} s (state-only, CPU)")


if __name__ == "__main__":
    main()
