"""Scripted-expert success on every simulated variation of a suite, over its manifest seeds.

    python bench/suite_experts.py [--suite artibench-s] [--episodes 50] [--split-seed 0]

State-only simulation (the expert needs no pictures), so it runs in minutes. Prints one row per
variation (split, level, success, failure reasons) and lists the variations with no simulator yet.
"""

from __future__ import annotations

import argparse
import collections
import fnmatch
import time

from tqdm import tqdm

from artibench.datasets.splits import build_manifest
from artibench.datasets.suite import load_suite
from artibench.envs.experts.runner import run_expert
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for


def run_variation(spec, seeds: list[int]) -> tuple[int, collections.Counter]:
    env = make_env(spec, obs_mode="state_dict")
    expert, reasons, wins = EXPERTS[spec.expert](), collections.Counter(), 0
    for seed in seeds:
        run = run_expert(env, expert, seed)
        wins += run.success
        if run.failure_reason:
            reasons[run.failure_reason] += 1
    env.close()
    return wins, reasons


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="artibench-s")
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--split-seed", type=int, default=0)
    ap.add_argument("--only", default="*", help="fnmatch pattern on variation ids")
    args = ap.parse_args()
    suite = load_suite(args.suite)
    manifest = build_manifest(suite, args.split_seed, args.episodes, args.episodes)
    rows, missing = [], []
    start = time.time()
    chosen = [v for v in suite.variations.values() if fnmatch.fnmatchcase(v.id, args.only)]
    for v in tqdm(chosen, desc="variations"):
        try:
            spec = task_spec_for(suite, v)
        except UnsupportedVariation as exc:
            missing.append(str(exc))
            continue
        seeds = [r.episode_seed for r in manifest.rows if r.variation == v.id]
        wins, reasons = run_variation(spec, seeds)
        rows.append((v.split, v.level, v.id, wins, len(seeds), dict(reasons)))
    print("\n| split | level | variation | success | failures |\n|---|---|---|---|---|")
    for split, level, vid, wins, n, reasons in rows:
        print(f"| {split} | {level} | {vid} | {wins}/{n} = {100 * wins / n:.0f} % | {reasons or '—'} |")
    print(f"\n{len(rows)} variations simulated in {time.time() - start:.0f} s; {len(missing)} not yet:")
    for m in missing:
        print(f"  - {m}")


if __name__ == "__main__":
    main()
