"""Scripted-expert success on every simulated variation of a suite, over its manifest seeds.

    python bench/suite_experts.py [--suite artibench-s] [--episodes 50] [--split-seed 0] [--only GLOB] [--expert ID]

State-only simulation (the expert needs no pictures), so it runs in minutes. Prints one row per
variation (split, level, success, failure reasons) and lists the variations with no simulator yet.
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import fnmatch
import time

import numpy as np
from tqdm import tqdm

from artibench.datasets.splits import build_manifest
from artibench.datasets.suite import load_suite
from artibench.envs.experts.runner import run_expert
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for


def run_variation(spec, seeds: list[int]) -> tuple[int, collections.Counter, str]:
    """Successes, failure reasons and the wrist modes: the range of the Panda's joints 5 and 7
    (indices 4, 6) over the plans' grasp poses (a pushing plan's first push pose). Demos in one
    wrist mode span well under π; two modes (the hand turned 180° about its approach) span more
    (what a joint-space policy cannot average)."""
    env = make_env(spec, obs_mode="state_dict")
    expert, reasons, wins, grasps = EXPERTS[spec.expert](), collections.Counter(), 0, []
    for seed in seeds:
        run = run_expert(env, expert, seed)
        wins += run.success
        if run.failure_reason:
            reasons[run.failure_reason] += 1
        plan = getattr(expert, "current_plan", None)
        contact = next((k for k in ("grasp", "push") if plan is not None and k in plan.phases), None)
        if run.steps and contact:  # the hand at the part: grasping a handle, or starting to push
            grasps.append(plan.actions[plan.phases[contact]][[4, 6]])
    env.close()
    g = np.array(grasps)
    mode = (f"j5 {g[:, 0].min():+.1f}..{g[:, 0].max():+.1f}, j7 {g[:, 1].min():+.1f}..{g[:, 1].max():+.1f}"
            if len(g) else "—")
    return wins, reasons, mode


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="artibench-s")
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--split-seed", type=int, default=0)
    ap.add_argument("--only", default="*", help="fnmatch pattern on variation ids")
    ap.add_argument("--expert", default=None,
                    help="run this expert id on every chosen variation instead of the suite's (to compare versions)")
    args = ap.parse_args()
    suite = load_suite(args.suite)
    manifest = build_manifest(suite, args.split_seed, args.episodes, args.episodes)
    rows, missing = [], []
    start = time.time()
    chosen = [v for v in suite.variations.values() if fnmatch.fnmatchcase(v.id, args.only)]
    for v in tqdm(chosen, desc="variations"):
        try:
            spec = task_spec_for(suite, v)
            if args.expert:
                spec = dataclasses.replace(spec, expert=args.expert)
        except UnsupportedVariation as exc:
            missing.append(str(exc))
            continue
        seeds = [r.episode_seed for r in manifest.rows if r.variation == v.id]
        wins, reasons, mode = run_variation(spec, seeds)
        rows.append((v.split, v.level, v.id, spec.expert, wins, len(seeds), dict(reasons), mode))
    print("\n| split | level | variation | expert | success | failures | joints 5, 7 at the grasp (rad) |\n"
          "|---|---|---|---|---|---|---|")
    for split, level, vid, expert, wins, n, reasons, mode in rows:
        rate = f"{wins}/{n} = {100 * wins / n:.0f} %"
        print(f"| {split} | {level} | {vid} | {expert} | {rate} | {reasons or '—'} | {mode} |")
    print(f"\n{len(rows)} variations simulated in {time.time() - start:.0f} s; {len(missing)} not yet:")
    for m in missing:
        print(f"  - {m}")


if __name__ == "__main__":
    main()
