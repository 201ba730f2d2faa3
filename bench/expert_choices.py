"""Each expert version the suite now picks against the versions of the same expert it replaced, pooled
over the variations where the sweep's CSV holds both (the same 50 seeds each).

    python bench/expert_choices.py [--suite artibench] [--csv docs/ARTIBENCH-EXPERTS.csv]

Prints, per (replaced, chosen) pair: the variations, each version's successes with a Wilson 95 %
interval, and Fisher's exact test of the difference (scipy.stats).
"""

from __future__ import annotations

import argparse
import collections
import csv

from scipy.stats import binomtest, fisher_exact

from artibench.datasets.suite import load_suite
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="artibench")
    ap.add_argument("--csv", default="docs/ARTIBENCH-EXPERTS.csv")
    args = ap.parse_args()
    suite = load_suite(args.suite)
    got: dict[str, dict[str, tuple[int, int]]] = collections.defaultdict(dict)
    with open(args.csv, newline="") as f:
        for r in csv.DictReader(f):
            if r["suite_sha256"] == suite.sha256:  # a later row of one key replaces an earlier (--redo)
                got[r["variation"]][r["expert"]] = (int(r["successes"]), int(r["seeds"]))
    pairs: dict[tuple[str, str], list[str]] = collections.defaultdict(list)
    for vid, by_expert in got.items():
        try:
            chosen = task_spec_for(suite, suite.variations[vid]).expert
        except UnsupportedVariation:
            continue
        family = chosen.split("@")[0]
        for other in by_expert:
            if other != chosen and other.split("@")[0] == family and chosen in by_expert:
                pairs[(other, chosen)].append(vid)
    print("| replaced → chosen | variations | replaced | chosen | Fisher p |\n|---|---|---|---|---|")
    for (old, new), vids in sorted(pairs.items()):
        a = [sum(got[v][e][i] for v in vids) for e in (old, new) for i in (0, 1)]
        cells = []
        for wins, n in ((a[0], a[1]), (a[2], a[3])):
            ci = binomtest(wins, n).proportion_ci(method="wilson")
            cells.append(f"{wins}/{n} [{ci.low:.2f}, {ci.high:.2f}]")
        p = fisher_exact([[a[0], a[1] - a[0]], [a[2], a[3] - a[2]]])[1]
        print(f"| `{old}` → `{new}` | {len(vids)} | {cells[0]} | {cells[1]} | {p:.1g} |")


if __name__ == "__main__":
    main()
