"""Scripted-expert success on every simulated variation of a suite, over its manifest seeds.

    python bench/suite_experts.py [--suite artibench-s] [--episodes 50] [--split-seed 0] [--only GLOB ...]
                                  [--expert ID] [--out results.csv [--table-only] [--redo GLOB ...]] [--gate]
                                  [--plot experts.png]

State-only simulation (the expert needs no pictures), so it runs in minutes. Prints one row per
variation (split, level, success, failure reasons) and lists the variations with no simulator yet.
With ``--out``, each variation's row is appended to the CSV as it ends, and a rerun skips the
variations the file already holds for the same suite file, split seed, episode count and expert:
the full suite's sweep (hours) runs in parts that resume; ``--redo`` runs the variations it names again
(their scene changed, not their id or expert). ``--gate`` also runs the physics gate
(rest stability, no interpenetration, reachable keyframes) on each variation, at its first seed, and
reports what it finds. ``--plot`` draws every row's success rate by category, the 95 % bar marked.
"""

from __future__ import annotations

import argparse
import collections
import csv
import dataclasses
import fnmatch
import json
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from artibench.datasets.splits import build_manifest
from artibench.datasets.suite import load_suite
from artibench.envs.experts.runner import run_expert
from artibench.envs.factory import make_env
from artibench.envs.physics_gate import physics_gate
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
    ap.add_argument("--only", nargs="+", default=["*"], help="fnmatch patterns on variation ids")
    ap.add_argument("--redo", nargs="+", default=[],
                    help="fnmatch patterns: run these variations again though --out holds them (after a change "
                         "to their scene or expert that their id does not show); the newer row is the one kept")
    ap.add_argument("--expert", default=None,
                    help="run this expert id on every chosen variation instead of the suite's (to compare versions)")
    ap.add_argument("--levels", nargs="+", default=None, help="only the variations of these levels (train is L0)")
    ap.add_argument("--reverse", action="store_true",
                    help="from the last variation back: a second process on the same --out meets the first midway")
    ap.add_argument("--gate", action="store_true", help="run the physics gate on each variation first")
    ap.add_argument("--table-only", action="store_true",
                    help="simulate nothing: print the rows --out holds and name the variations it lacks")
    ap.add_argument("--plot", type=Path, default=None, help="write a PNG of the success rates by category")
    ap.add_argument("--by-category", action="store_true",
                    help="also print a table by category: how many at the bar, the lowest, each one under it")
    ap.add_argument("--out", type=Path, default=None,
                    help="append each variation's row to this CSV; a rerun skips the rows it holds")
    args = ap.parse_args()
    suite = load_suite(args.suite)
    manifest = build_manifest(suite, args.split_seed, args.episodes, args.episodes)
    key = {"suite_sha256": suite.sha256, "split_seed": str(args.split_seed), "episodes": str(args.episodes)}
    done = _done_rows(args.out, key)
    rows, missing, not_run = [], [], []
    start = time.time()
    chosen = [v for v in suite.variations.values() if any(fnmatch.fnmatchcase(v.id, p) for p in args.only)
              and (args.levels is None or v.level in args.levels)]
    for v in tqdm(chosen[::-1] if args.reverse else chosen, desc="variations"):
        try:
            spec = task_spec_for(suite, v)
            if args.expert:
                spec = dataclasses.replace(spec, expert=args.expert)
        except UnsupportedVariation as exc:
            missing.append(str(exc))
            continue
        redo = any(fnmatch.fnmatchcase(v.id, p) for p in args.redo)
        if args.out and (v.id, spec.expert) not in done:  # another process on the same file may have run it
            done = _done_rows(args.out, key)
        if (v.id, spec.expert) in done and not redo:
            rows.append(done[(v.id, spec.expert)])
            continue
        if args.table_only:
            not_run.append(v.id)
            continue
        seeds = [r.episode_seed for r in manifest.rows if r.variation == v.id]
        wins, reasons, mode = run_variation(spec, seeds)
        if args.gate:
            gate = physics_gate(spec, seed=seeds[0])
            mode += "; gate " + ("passed" if gate.passed else "FAILED: " + "; ".join(gate.problems))
        rows.append((v.split, v.level, v.id, spec.expert, wins, len(seeds), dict(reasons), mode))
        if args.out:
            _append_row(args.out, key, rows[-1])
    print("\n| split | level | variation | expert | success | failures | joints 5, 7 at the grasp (rad)"
          f"{'; physics gate' if args.gate else ''} |\n"
          "|---|---|---|---|---|---|---|")
    for split, level, vid, expert, wins, n, reasons, mode in rows:
        rate = f"{wins}/{n} = {100 * wins / n:.0f} %"
        print(f"| {split} | {level} | {vid} | {expert} | {rate} | {reasons or '—'} | {mode} |")
    if args.by_category:
        print_by_category(suite, rows)
    if args.plot:
        plot(suite, rows, args.plot)
    print(f"\n{len(rows)} variations in the table ({time.time() - start:.0f} s); {len(missing)} with no simulator yet:")
    for m in missing:
        print(f"  - {m}")
    if not_run:
        print(f"{len(not_run)} variations not run yet at these settings: {', '.join(not_run)}")


BAR = 0.95  # the expert's success rate every variation should reach


def print_by_category(suite, rows: list[tuple]) -> None:
    """One markdown row per articulated category (grouped by domain): variations run of those in the
    suite, how many reach ``BAR`` and pass the gate, the lowest success, and each one that does not."""
    by_cat: dict[str, list[tuple]] = collections.defaultdict(list)
    for r in rows:
        by_cat[suite.category_of(suite.variations[r[2]]).id].append(r)
    in_suite = collections.Counter(suite.category_of(v).id for v in suite.variations.values())
    print(f"\n| domain | category | variations run / in the suite | at ≥ {BAR:.0%} and through the gate | lowest "
          "| under the bar or failing the gate: variation, success, failure reasons |\n|---|---|---|---|---|---|")
    for c in sorted(by_cat, key=lambda c: (suite.categories[c].domain, c)):
        cat_rows = by_cat[c]
        bad = []
        for _, _, vid, _, wins, n, reasons, mode in cat_rows:
            gate = mode.split("gate FAILED: ", 1)[1] if "gate FAILED: " in mode else None
            if wins / n < BAR or gate:
                why = ", ".join(f"{k} {x}" for k, x in sorted(reasons.items()))
                bad.append(f"`{vid}` {wins}/{n}" + (f" {why}" if why else "") + (f"; gate: {gate}" if gate else ""))
        low = min(cat_rows, key=lambda r: r[4] / r[5])
        print(f"| {suite.categories[c].domain} | {c} | {len(cat_rows)} / {in_suite[c]} | {len(cat_rows) - len(bad)} "
              f"| {low[4]}/{low[5]} | {'; '.join(bad) or '—'} |")


def plot(suite, rows: list[tuple], path: Path) -> None:
    """One line per articulated category (grouped by domain), a dot per variation at its success rate."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by_cat: dict[str, list[float]] = collections.defaultdict(list)
    for _, _, vid, _, wins, n, _, _ in rows:
        by_cat[suite.category_of(suite.variations[vid]).id].append(100 * wins / n)
    cats = sorted(by_cat, key=lambda c: (suite.categories[c].domain, c))
    fig, ax = plt.subplots(figsize=(8, 0.28 * len(cats) + 1.2))
    for y, c in enumerate(cats):
        xs = np.array(by_cat[c])
        ax.scatter(xs, np.full(len(xs), y), s=14, c=np.where(xs >= 100 * BAR, "tab:blue", "tab:red"), alpha=0.7)
    ax.axvline(100 * BAR, color="grey", ls="--", lw=1)
    ax.set_xlim(-2, 102)
    ax.set_yticks(range(len(cats)), [f"{c} ({suite.categories[c].domain})" for c in cats], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("expert success over the variation's seeds (%); red: under the 95 % bar")
    below = sum(r[4] / r[5] < BAR for r in rows)
    ax.set_title(f"{suite.name}: {len(rows)} variations, {below} under {BAR:.0%}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


FIELDS = ("suite_sha256", "split_seed", "episodes", "split", "level", "variation", "expert", "successes",
          "seeds", "failures", "grasp_joints")


def _done_rows(path: Path | None, key: dict) -> dict:
    """(variation, expert) → row, for the rows of ``path`` made with the same suite file, split seed
    and episode count; of two rows with one key (a ``--redo``), the later."""
    if path is None or not path.is_file():
        return {}
    out = {}
    with path.open(newline="") as f:
        for r in csv.DictReader(f):
            if not all(r.get(k) == x for k, x in key.items()):
                continue
            try:  # a line cut short by a stopped run is run again
                out[(r["variation"], r["expert"])] = (r["split"], r["level"], r["variation"], r["expert"],
                                                      int(r["successes"]), int(r["seeds"]),
                                                      json.loads(r["failures"]), r["grasp_joints"] or "—")
            except (TypeError, ValueError):
                continue
    return out


def _append_row(path: Path, key: dict, row: tuple) -> None:
    """One finished variation, appended and flushed (a stopped sweep loses at most the variation it was on)."""
    new = not path.is_file()
    with path.open("a", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        if new:
            w.writerow(FIELDS)
        split, level, vid, expert, wins, n, reasons, mode = row
        w.writerow([*key.values(), split, level, vid, expert, wins, n, json.dumps(reasons, sort_keys=True), mode])


if __name__ == "__main__":
    main()
