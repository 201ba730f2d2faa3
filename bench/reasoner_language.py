"""Score a task reasoner on the language benchmark: right, silent wrong and refused, per phrasing.

    python bench/reasoner_language.py [--split held-out] [--reasoner rules|chat] [--failures]

The corpus is ``artibench/datasets/suites/<suite>.language.csv`` (docs/LANGUAGE.md). ``--reasoner
chat`` scores a local or hosted model through its OpenAI-compatible server (``ARTIBENCH_LLM_BASE_URL``,
``ARTIBENCH_LLM_MODEL``), with the same rows and the same scoring. Prints a markdown table per split,
the planning time per instruction (median and p95) and, with ``--failures``, every row it got wrong.
"""

import argparse
import statistics

from tqdm import tqdm

from artibench.agent.language_bench import SPLITS, load_corpus, score
from artibench.agent.reasoners import REASONERS, make_reasoner
from artibench.datasets.suite import load_suite


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--suite", default="artibench-s")
    ap.add_argument("--split", choices=SPLITS, action="append", help="default: both")
    ap.add_argument("--reasoner", default="rules", choices=sorted(REASONERS))
    ap.add_argument("--failures", action="store_true", help="list every row not right")
    args = ap.parse_args()
    suite = load_suite(args.suite)
    reasoner = make_reasoner(args.reasoner, suite)
    for split in args.split or SPLITS:
        rows = load_corpus(suite, split=split)
        scores = score(reasoner, suite, tqdm(rows, desc=f"{args.reasoner} on {split}", leave=False))
        ms = sorted(scores.plan_ms)
        print(f"\n## {split}: {len(rows)} instructions, reasoner {args.reasoner}\n")
        print(scores.table())
        print(f"\nplanning: median {statistics.median(ms):.2f} ms, p95 {ms[int(0.95 * (len(ms) - 1))]:.2f} ms, "
              f"max {ms[-1]:.2f} ms per instruction (goal < 5 ms)")
        if args.failures:
            for row, got in scores.all.failures:
                print(f"- line {row.line} [{row.category}] {row.variation}: {row.instruction!r} → {got}")


if __name__ == "__main__":
    main()
