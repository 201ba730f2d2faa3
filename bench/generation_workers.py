"""Generation throughput with N workers ÷ 1 worker, measured in one run on this machine.

    python bench/generation_workers.py [--episodes 8] [--workers 2]

Generates the same episodes of the quickstart task twice into fresh data roots — once with one
worker (in-process), once with ``--workers`` spawned worker processes — and prints episodes per
second for each, their ratio (the issue's goal: ≥ 1.8 with 2 workers on 2 cores) and whether the
two datasets hold the same episodes in the same order. Worker start-up (spawn + imports) is
included: it is what a user pays.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from artibench.datasets.store import DataRoot, read_manifest
from artibench.pipelines.generate import GenerateConfig, generate


def run(home: Path, episodes: int, workers: int) -> tuple[float, list[str]]:
    t = time.perf_counter()
    generate(GenerateConfig(episodes=episodes, workers=workers, home=home, progress=False))
    seconds = time.perf_counter() - t
    uids = [r.uid for r in read_manifest(DataRoot(home).dataset_path("quickstart/open_drawer").resolve())]
    return seconds, uids


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--episodes", type=int, default=8)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        s1, u1 = run(Path(tmp) / "one", args.episodes, 1)
        sn, un = run(Path(tmp) / "many", args.episodes, args.workers)
    print(f"episodes            {args.episodes} (quickstart open_drawer, 1024-point clouds, 2 cameras)")
    print(f"1 worker            {s1:7.1f} s   {args.episodes / s1:.3f} episodes/s")
    print(f"{args.workers} workers           {sn:7.1f} s   {args.episodes / sn:.3f} episodes/s")
    print(f"throughput ratio    {s1 / sn:.2f}  ({args.workers} workers ÷ 1 worker)")
    print(f"same dataset        {u1 == un}  (episode uids in commit order)")


if __name__ == "__main__":
    main()
